//! The lit colours of the current raster position (§2.13: "the raster colour is computed by
//! lighting the raster position as a vertex"), with the arithmetic Mesa 22.3 uses for it.
//!
//! Mesa does not run glRasterPos through llvmpipe's vertex program: with fixed-function
//! vertex processing its state tracker calls the core's C routine (`_mesa_RasterPos` and its
//! `shade_rastpos`), single-precision C with libm's `powf` and no fused multiply-adds. So the
//! raster colour is lit by this function, not by [`crate::light_vertex`], whose llvmpipe
//! arithmetic (gallivm's pow, its dot products) can differ from it in the last bits. Its
//! particulars, kept because they are Mesa's:
//! - only the front material, and no two-sided lighting;
//! - a light is skipped when its attenuation (times its spot factor) is below 10⁻³, and its
//!   specular term when (n·h)^s is at most 10⁻¹⁰;
//! - n·L < 0 adds the light's ambient term only; the normal is used as given (never
//!   normalised, GL_NORMALIZE or not);
//! - for positional lights and the local viewer the vertex is the raster position's
//!   *object* coordinates (`vertex`), which Mesa subtracts from the light's eye position;
//! - it lights in the frame its vertex lighting would use ([`LightingFrame`]): in object
//!   space (lights and the viewer's direction moved there, the normal as given) when Mesa's
//!   `_NeedEyeCoords` is false.

use glam::{Vec3, Vec4};
use glimmer_state::{ColorControl, LightingState, Material};

use crate::LightingFrame;
use crate::spot::cos_cutoff;

/// x·x + y·y + z·z of `a`·`b`, summed left to right.
fn dot3(a: Vec3, b: Vec3) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// `v` scaled by 1/√(v·v), or `v` unchanged when v·v = 0.
fn normalize(v: Vec3) -> Vec3 {
    let len2 = dot3(v, v);
    if len2 == 0.0 {
        return v;
    }
    let inv = 1.0 / len2.sqrt();
    Vec3::new(v.x * inv, v.y * inv, v.z * inv)
}

/// `acc + s·v`, per component.
fn add_scaled(acc: Vec3, s: f32, v: Vec3) -> Vec3 {
    Vec3::new(acc.x + s * v.x, acc.y + s * v.y, acc.z + s * v.z)
}

/// The primary and secondary colours of the raster position lit with `state` in `frame`
/// (`material`: the front material in effect), the vertex at object coordinates `vertex`,
/// with normal `normal` (in the frame's coordinates: the eye normal in [`LightingFrame::Eye`],
/// the object normal in [`LightingFrame::Object`]); both clamped to \[0, 1\], the secondary
/// colour's alpha 1.
pub fn light_raster_pos(state: &LightingState, frame: &LightingFrame, material: &Material, vertex: Vec3, normal: Vec3) -> (Vec4, Vec4) {
    let m = material;
    let scene = state.model.ambient;
    // ecm + acm·acs, as Mesa's _BaseColor.
    let mut primary = Vec3::new(
        m.emission.x + scene.x * m.ambient.x,
        m.emission.y + scene.y * m.ambient.y,
        m.emission.z + scene.z * m.ambient.z,
    );
    let mut secondary = Vec3::ZERO;
    let separate = state.model.color_control == ColorControl::SeparateSpecularColor;
    let viewer = frame.viewer_direction();
    for light in state.lights.iter().filter(|l| l.enabled).map(|l| frame.light(l)) {
        let light = &light;
        let product = |a: Vec4, b: Vec4| Vec3::new(a.x * b.x, a.y * b.y, a.z * b.z);
        let (ambient, diffuse, specular) = (product(light.ambient, m.ambient), product(light.diffuse, m.diffuse), product(light.specular, m.specular));
        let spot_on = light.spot_cutoff != 180.0;
        let spot_dir = normalize(light.spot_direction);
        let cos = cos_cutoff(light.spot_cutoff);
        let positional = light.position.w != 0.0;
        let mut vp;
        let attenuation;
        if !positional {
            vp = normalize(light.position.truncate());
            attenuation = if !spot_on {
                1.0
            } else {
                let x = -dot3(vp, spot_dir);
                if x > cos { x.powf(light.spot_exponent) } else { 0.0 }
            };
        } else {
            vp = light.position.truncate() - vertex;
            let d = dot3(vp, vp).sqrt();
            if d > 1.0e-6 {
                let inv = 1.0 / d;
                vp = Vec3::new(vp.x * inv, vp.y * inv, vp.z * inv);
            }
            let mut att = 1.0 / (light.constant_attenuation + d * (light.linear_attenuation + d * light.quadratic_attenuation));
            if spot_on {
                let x = -dot3(vp, spot_dir);
                if x < cos {
                    continue;
                }
                att *= x.powf(light.spot_exponent);
            }
            attenuation = att;
        }
        if attenuation < 1.0e-3 {
            continue;
        }
        let n_dot_vp = dot3(normal, vp);
        if n_dot_vp < 0.0 {
            primary = add_scaled(primary, attenuation, ambient);
            continue;
        }
        let mut lit = add_scaled(ambient, n_dot_vp, diffuse);
        let mut lit_specular = Vec3::ZERO;
        let h = if state.model.local_viewer {
            normalize(vp - normalize(vertex))
        } else if positional {
            normalize(vp + viewer)
        } else {
            normalize(normalize(light.position.truncate()) + viewer)
        };
        let n_dot_h = dot3(normal, h);
        if n_dot_h > 0.0 {
            let coef = n_dot_h.powf(m.shininess);
            if coef > 1.0e-10 {
                if separate {
                    lit_specular = add_scaled(lit_specular, coef, specular);
                } else {
                    lit = add_scaled(lit, coef, specular);
                }
            }
        }
        primary = add_scaled(primary, attenuation, lit);
        secondary = add_scaled(secondary, attenuation, lit_specular);
    }
    let clamp = |v: f32| v.clamp(0.0, 1.0);
    (
        Vec4::new(clamp(primary.x), clamp(primary.y), clamp(primary.z), clamp(m.diffuse.w)),
        Vec4::new(clamp(secondary.x), clamp(secondary.y), clamp(secondary.z), 1.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// LIGHT0 directional from (0, 0, 1), default material (ambient 0.2, diffuse 0.8,
    /// specular 0, emission 0), scene ambient 0.2, normal (0, 0, 1): n·L = 1, so
    /// 0.2·0.2 + 0·0.2 (LIGHT0's ambient is black) + 1·(1·0.8) = 0.04 + 0.8 = 0.84 per RGB
    /// channel; alpha the diffuse alpha 1.
    #[test]
    fn default_light_on_facing_normal() {
        let mut state = LightingState { enabled: true, ..Default::default() };
        state.lights[0].enabled = true;
        let (p, s) = light_raster_pos(&state, &LightingFrame::Eye, &state.front, Vec3::ZERO, Vec3::Z);
        assert_eq!(p, Vec4::new(0.2 * 0.2 + 0.8, 0.2 * 0.2 + 0.8, 0.2 * 0.2 + 0.8, 1.0));
        assert_eq!(s, Vec4::new(0.0, 0.0, 0.0, 1.0));
    }

    /// A normal facing away (n·L = −1 < 0): only the base colour and the light's ambient
    /// term: LIGHT1 with ambient 0.5 on material ambient 0.2 gives 0.04 + 0.5·0.2 = 0.14.
    #[test]
    fn back_facing_normal_gets_ambient_only() {
        let mut state = LightingState::default();
        state.lights[1].enabled = true;
        state.lights[1].ambient = Vec4::new(0.5, 0.5, 0.5, 1.0);
        state.lights[1].diffuse = Vec4::ONE;
        let (p, _) = light_raster_pos(&state, &LightingFrame::Eye, &state.front, Vec3::ZERO, -Vec3::Z);
        let expected = 0.2f32 * 0.2 + 1.0 * (0.5 * 0.2);
        assert_eq!(p.x, expected);
        assert!((p.x - 0.14).abs() < 1e-7);
    }

    /// Specular with SEPARATE_SPECULAR_COLOR: shininess 2, half vector of L = (0, 0, 1) and
    /// the eye (0, 0, 1) is (0, 0, 1), normal (0, 0.6, 0.8): n·L = n·h = 0.8; (n·h)² = 0.64;
    /// the specular (material 1 × light 1) goes to the secondary colour: 0.64; the primary is
    /// 0.04 + 0.8·0.8 = 0.68.
    #[test]
    fn separate_specular_goes_to_secondary() {
        let mut state = LightingState::default();
        state.lights[0].enabled = true;
        state.model.color_control = ColorControl::SeparateSpecularColor;
        state.front.specular = Vec4::ONE;
        state.front.shininess = 2.0;
        let (p, s) = light_raster_pos(&state, &LightingFrame::Eye, &state.front, Vec3::ZERO, Vec3::new(0.0, 0.6, 0.8));
        assert!((p.x - 0.68).abs() < 1e-6, "{p}");
        assert!((s.x - 0.64).abs() < 1e-6, "{s}");
        assert_eq!(s.w, 1.0);
    }

    /// A positional spotlight whose cone misses the vertex contributes nothing: the light at
    /// (0, 0, 5) pointing along +z (away from the vertex at the origin), cutoff 30°.
    #[test]
    fn spot_cone_excludes_vertex() {
        let mut state = LightingState::default();
        state.lights[0].enabled = true;
        state.lights[0].position = Vec4::new(0.0, 0.0, 5.0, 1.0);
        state.lights[0].spot_direction = Vec3::Z;
        state.lights[0].spot_cutoff = 30.0;
        let (p, _) = light_raster_pos(&state, &LightingFrame::Eye, &state.front, Vec3::ZERO, Vec3::Z);
        assert_eq!(p.x, 0.2 * 0.2);
    }
}
