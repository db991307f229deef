//! Every term of the lighting equation for one vertex (§2.14.1), evaluated straight from the
//! state. This is the reference the batch path is tested against, and what `glimmer explain`
//! prints.

use crate::attenuation::{distance_attenuation, is_unattenuated};
use crate::clamp::clamp_lit4;
use crate::color_material::material_for_vertex;
use crate::specular::{shininess_is_zero, specular_factor};
use crate::spot::{cos_cutoff, spot_factor};
use glimmer_state::{
    ColorControl, Light, LightingState, MAX_LIGHTS, Material, Vec3, Vec4, VertexColors, dp3, normalize_dp3,
};
use std::fmt;

/// The terms one light contributes to one face. The three colour contributions already
/// include att·spot (§2.14.1: attenuation and spot scale the whole bracket, ambient included).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FaceLightTerms {
    /// n·VP̂ (with −n for the back face), before clamping.
    pub n_dot_vp: f32,
    /// f_i of eq. 2.2: 1 if n·VP̂ > 0, else 0.
    pub f: f32,
    /// n·ĥ, before clamping (0 when ĥ is not used).
    pub n_dot_h: f32,
    /// f_i·(n⊙ĥ)^srm with Mesa's 0^0 rules ([`specular_factor`]).
    pub specular_factor: f32,
    /// att·spot·acm*acli
    pub ambient: Vec3,
    /// att·spot·(n⊙VP̂)·dcm*dcli
    pub diffuse: Vec3,
    /// att·spot·f·(n⊙ĥ)^srm·scm*scli
    pub specular: Vec3,
}

/// The face-independent geometry of one enabled light, and its terms for each face.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightTerms {
    /// Which light (0..8).
    pub light: usize,
    pub positional: bool,
    /// VP̂pli: the unit vector from the vertex to the light.
    pub vp: Vec3,
    /// ‖VPpli‖ for a positional light.
    pub distance: Option<f32>,
    /// att_i (eq. 2.4).
    pub attenuation: f32,
    /// spot_i (eq. 2.5).
    pub spot: f32,
    /// ĥ_i (eq. 2.3); None when no specular term can arise (all shininess 0, Mesa's shortcut).
    pub half: Option<Vec3>,
    pub front: FaceLightTerms,
    /// Only meaningful with two-sided lighting.
    pub back: FaceLightTerms,
}

/// The sums of one face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaceExplanation {
    /// The material used (state material with COLOR_MATERIAL replacements applied).
    pub material: Material,
    /// ecm
    pub emission: Vec3,
    /// acm*acs
    pub scene_ambient: Vec3,
    /// Unclamped primary RGB: emission + scene ambient + Σ(ambient + diffuse) (+ Σ specular with SINGLE_COLOR).
    pub primary_sum: Vec3,
    /// Unclamped secondary RGB: Σ specular with SEPARATE_SPECULAR_COLOR, else 0.
    pub secondary_sum: Vec3,
    /// Unclamped alpha: the alpha of dcm.
    pub alpha: f32,
    /// Clamped primary colour (§2.14.6).
    pub primary: Vec4,
    /// Clamped secondary colour; its alpha is 1.
    pub secondary: Vec4,
}

/// Everything that went into one vertex's colours.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Explanation {
    pub eye: Vec4,
    /// The vertex as a 3D point, V/w (§1.1: VP is between homogeneous points).
    pub vertex: Vec3,
    pub normal: Vec3,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
    /// Mesa's `material_shininess_is_zero` ([`shininess_is_zero`]).
    pub all_shininess_zero: bool,
    lights: [LightTerms; MAX_LIGHTS],
    light_count: usize,
    pub front: FaceExplanation,
    /// Present with two-sided lighting.
    pub back: Option<FaceExplanation>,
    /// The clamped result, exactly what [`light_vertex`](crate::light_vertex) returns.
    pub colors: VertexColors,
}

impl Explanation {
    /// The enabled lights, in index order.
    pub fn lights(&self) -> &[LightTerms] {
        &self.lights[..self.light_count]
    }
}

/// The vertex as a point: V/w for w ≠ 0 (§2.14.1 uses homogeneous points). w = 0 is undefined
/// by the spec; we then use V.xyz as is.
/// Note: Mesa llvmpipe ignores the vertex w altogether (it subtracts V.xyz from the light
/// position); for w = 1, the usual case, both agree.
#[inline]
pub(crate) fn vertex_point(eye: Vec4) -> Vec3 {
    if eye.w != 0.0 && eye.w != 1.0 {
        eye.truncate() / eye.w
    } else {
        eye.truncate()
    }
}

/// The light-dependent, face-independent part of one light's terms.
fn light_geometry(
    light: &Light,
    index: usize,
    v: Vec3,
    local_viewer: bool,
    need_half: bool,
) -> LightTerms {
    let mut t = LightTerms {
        light: index,
        positional: light.is_positional(),
        attenuation: 1.0,
        spot: 1.0,
        ..Default::default()
    };
    if t.positional {
        let p = light.position.truncate() / light.position.w;
        let to_light = p - v;
        // Mesa llvmpipe's vertex program: d² = VP·VP, VP̂ = VP·(1/√d²) (not VP/d).
        let d2 = dp3(to_light, to_light);
        let d = d2.sqrt();
        t.vp = if d > 0.0 { to_light * (1.0 / d) } else { Vec3::ZERO };
        t.distance = Some(d);
        let k = [
            light.constant_attenuation,
            light.linear_attenuation,
            light.quadratic_attenuation,
        ];
        if !is_unattenuated(k) {
            t.attenuation = distance_attenuation(k, d2);
        }
    } else {
        t.vp = light.position.truncate().normalize_or_zero();
    }
    if light.is_spot() {
        // x = P̂pliV · ŝdli, and P̂pliV = −VP̂pli. The spot factor applies to directional lights too.
        // (The spot direction is normalised on the CPU in Mesa, the product in its program.)
        let x = dp3(-t.vp, crate::setup::mesa_spot_direction(light.spot_direction));
        t.spot = spot_factor(x, cos_cutoff(light.spot_cutoff), light.spot_exponent);
    }
    if need_half {
        // eq. 2.3: the eye direction is VP̂e = normalize(−V) with a local viewer, else (0,0,1).
        let eye_dir = if local_viewer {
            normalize_dp3(-v)
        } else {
            Vec3::Z
        };
        t.half = Some(if t.positional || local_viewer {
            normalize_dp3(t.vp + eye_dir)
        } else {
            // A directional light's half vector with an infinite viewer: made on the CPU.
            (t.vp + eye_dir).normalize_or_zero()
        });
    }
    t
}

fn face_terms(
    light: &Light,
    t: &LightTerms,
    m: &Material,
    n: Vec3,
    all_zero: bool,
) -> FaceLightTerms {
    let n_dot_vp = dp3(n, t.vp);
    let n_dot_h = t.half.map_or(0.0, |h| dp3(n, h));
    let sf = specular_factor(n_dot_vp, n_dot_h, m.shininess, all_zero);
    let scale = t.attenuation * t.spot;
    let rgb = |c: Vec4| c.truncate();
    FaceLightTerms {
        n_dot_vp,
        f: if n_dot_vp > 0.0 { 1.0 } else { 0.0 },
        n_dot_h,
        specular_factor: sf,
        ambient: rgb(light.ambient) * rgb(m.ambient) * scale,
        diffuse: rgb(light.diffuse) * rgb(m.diffuse) * (scale * n_dot_vp.max(0.0)),
        specular: rgb(light.specular) * rgb(m.specular) * (scale * sf),
    }
}

fn face_sums(
    state: &LightingState,
    m: Material,
    terms: &[LightTerms],
    front: bool,
) -> FaceExplanation {
    let separate = state.model.color_control == ColorControl::SeparateSpecularColor;
    let emission = m.emission.truncate();
    let scene_ambient = m.ambient.truncate() * state.model.ambient.truncate();
    let mut primary = emission + scene_ambient;
    let mut specular = Vec3::ZERO;
    // Mesa llvmpipe's order: each light's ambient, diffuse and specular terms added to the
    // running sum one after the other, the specular ones to a sum of their own only with
    // SEPARATE_SPECULAR_COLOR.
    for t in terms {
        let ft = if front { &t.front } else { &t.back };
        primary += ft.ambient;
        primary += ft.diffuse;
        if separate {
            specular += ft.specular;
        } else {
            primary += ft.specular;
        }
    }
    let secondary_sum = specular;
    let alpha = m.diffuse.w;
    FaceExplanation {
        material: m,
        emission,
        scene_ambient,
        primary_sum: primary,
        secondary_sum,
        alpha,
        primary: clamp_lit4(primary.extend(alpha)),
        secondary: clamp_lit4(secondary_sum.extend(1.0)),
    }
}

/// Evaluate every term of §2.14.1 for one vertex: `eye` is its eye-space position, `normal`
/// its eye-space normal (already transformed and, if asked for, normalised by the caller),
/// `color` its current colour (used only where COLOR_MATERIAL tracks it).
/// Assumes lighting is enabled (`state.enabled` is not consulted).
pub fn explain(state: &LightingState, eye: Vec4, normal: Vec3, color: Vec4) -> Explanation {
    let two_side = state.model.two_side;
    let all_zero = shininess_is_zero(state);
    let v = vertex_point(eye);
    let front_m = material_for_vertex(state, color, true);
    let back_m = material_for_vertex(state, color, false);
    let mut lights = [LightTerms::default(); MAX_LIGHTS];
    let mut count = 0;
    for (i, light) in state.enabled_lights() {
        let mut t = light_geometry(light, i, v, state.model.local_viewer, !all_zero);
        t.front = face_terms(light, &t, &front_m, normal, all_zero);
        if two_side {
            // §2.14.1: the back colour uses the back material and −n.
            t.back = face_terms(light, &t, &back_m, -normal, all_zero);
        }
        lights[count] = t;
        count += 1;
    }
    let front = face_sums(state, front_m, &lights[..count], true);
    let back = two_side.then(|| face_sums(state, back_m, &lights[..count], false));
    let colors = match &back {
        Some(b) => VertexColors {
            front_primary: front.primary,
            front_secondary: front.secondary,
            back_primary: b.primary,
            back_secondary: b.secondary,
        },
        None => VertexColors::both(front.primary, front.secondary),
    };
    Explanation {
        eye,
        vertex: v,
        normal,
        local_viewer: state.model.local_viewer,
        two_side,
        separate_specular: state.model.color_control == ColorControl::SeparateSpecularColor,
        all_shininess_zero: all_zero,
        lights,
        light_count: count,
        front,
        back,
        colors,
    }
}

struct V3(Vec3);
impl fmt::Display for V3 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({:>8.4} {:>8.4} {:>8.4})", self.0.x, self.0.y, self.0.z)
    }
}

impl Explanation {
    fn fmt_face(
        &self,
        f: &mut fmt::Formatter<'_>,
        name: &str,
        fe: &FaceExplanation,
        front: bool,
    ) -> fmt::Result {
        writeln!(
            f,
            "{name} face (normal {}):",
            V3(if front { self.normal } else { -self.normal })
        )?;
        writeln!(f, "  {:<24}{}", "emission ecm", V3(fe.emission))?;
        writeln!(
            f,
            "  {:<24}{}",
            "scene ambient acm*acs",
            V3(fe.scene_ambient)
        )?;
        writeln!(
            f,
            "  light   n.VP     f    n.h   spec^s  {:<31}{:<31}specular",
            "ambient", "diffuse"
        )?;
        for t in self.lights() {
            let ft = if front { &t.front } else { &t.back };
            writeln!(
                f,
                "  {:<5} {:>6.3} {:>5} {:>6.3} {:>8.4}  {} {} {}",
                t.light,
                ft.n_dot_vp,
                ft.f,
                ft.n_dot_h,
                ft.specular_factor,
                V3(ft.ambient),
                V3(ft.diffuse),
                V3(ft.specular)
            )?;
        }
        writeln!(
            f,
            "  {:<24}{}  alpha {:.4}",
            "primary sum",
            V3(fe.primary_sum),
            fe.alpha
        )?;
        writeln!(f, "  {:<24}{}", "secondary sum", V3(fe.secondary_sum))?;
        writeln!(
            f,
            "  {:<24}{}  alpha {:.4}",
            "primary (clamped)",
            V3(fe.primary.truncate()),
            fe.primary.w
        )?;
        writeln!(
            f,
            "  {:<24}{}",
            "secondary (clamped)",
            V3(fe.secondary.truncate())
        )
    }
}

impl fmt::Display for Explanation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "vertex eye {:?} -> point {}, normal {}",
            self.eye.to_array(),
            V3(self.vertex),
            V3(self.normal)
        )?;
        writeln!(
            f,
            "model: local_viewer={} two_side={} separate_specular={} all_shininess_zero={}",
            self.local_viewer, self.two_side, self.separate_specular, self.all_shininess_zero
        )?;
        writeln!(
            f,
            "light  kind        VP                              dist     att      spot     h"
        )?;
        for t in self.lights() {
            let kind = if t.positional {
                "positional"
            } else {
                "directional"
            };
            let dist = t.distance.map_or("-".to_string(), |d| format!("{d:.4}"));
            let half = t.half.map_or("(unused)".to_string(), |h| V3(h).to_string());
            writeln!(
                f,
                "{:<6} {:<11} {} {:>8} {:>8.5} {:>8.5} {}",
                t.light,
                kind,
                V3(t.vp),
                dist,
                t.attenuation,
                t.spot,
                half
            )?;
        }
        self.fmt_face(f, "front", &self.front, true)?;
        if let Some(b) = &self.back {
            self.fmt_face(f, "back", b, false)?;
        }
        Ok(())
    }
}
