//! Per-draw invariants of the lighting equation, computed once from the state (as Mesa does).

use crate::attenuation::is_unattenuated;
use crate::color_material::tracked_mode;
use crate::frame::LightingFrame;
use crate::specular::shininess_is_zero;
use crate::spot::{cos_cutoff, spot_factor};
use glimmer_state::{
    ColorControl, ColorMaterialMode, Light, LightingState, MAX_LIGHTS, Material, Vec3, Vec4, dp3,
};

/// Light colour × material colour, per term (Mesa's "light products").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Products {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Products {
    #[inline(always)]
    pub fn of(light: &PreparedLight, m: &Material) -> Self {
        Products {
            ambient: light.ambient * m.ambient.truncate(),
            diffuse: light.diffuse * m.diffuse.truncate(),
            specular: light.specular * m.specular.truncate(),
        }
    }
}

/// One enabled light, with everything that does not depend on the vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct PreparedLight {
    pub positional: bool,
    /// Positional: the light's position P/w. Directional: the unit direction to the light.
    pub position: Vec3,
    /// False when k = (1,0,0), where att ≡ 1.
    pub attenuated: bool,
    pub attenuation: [f32; 3],
    /// crli ≠ 180.
    pub spot: bool,
    /// ŝdli, normalised.
    pub spot_direction: Vec3,
    pub cos_cutoff: f32,
    pub spot_exponent: f32,
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

/// The unit spot direction as Mesa makes it on the CPU (compute_light_positions): normalised
/// twice, in C's order (the second pass moves some components by an ulp; measured with OSMesa
/// float buffers, `tests/osmesa/t11.c`: 3,000 of 3,000 spot cosines, one pass 1,999).
pub(crate) fn mesa_spot_direction(d: Vec3) -> Vec3 {
    d.normalize_or_zero().normalize_or_zero()
}

impl PreparedLight {
    fn new(l: &Light) -> Self {
        let positional = l.is_positional();
        let attenuation = [
            l.constant_attenuation,
            l.linear_attenuation,
            l.quadratic_attenuation,
        ];
        PreparedLight {
            positional,
            position: if positional {
                l.position.truncate() / l.position.w
            } else {
                l.position.truncate().normalize_or_zero()
            },
            attenuated: !is_unattenuated(attenuation),
            attenuation,
            spot: l.is_spot(),
            spot_direction: mesa_spot_direction(l.spot_direction),
            cos_cutoff: cos_cutoff(l.spot_cutoff),
            spot_exponent: l.spot_exponent,
            ambient: l.ambient.truncate(),
            diffuse: l.diffuse.truncate(),
            specular: l.specular.truncate(),
        }
    }
}

/// The per-vertex geometry of one light: VP̂, ĥ and att·spot.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct LightGeometry {
    pub vp: Vec3,
    /// Zero when no light needs it (all shininess 0).
    pub half: Vec3,
    pub scale: f32,
}

/// One face's material-derived constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FaceSetup {
    pub material: Material,
    /// The parameter that tracks the vertex colour (COLOR_MATERIAL), if any.
    pub tracked: Option<ColorMaterialMode>,
    /// ecm + acm*acs.
    pub base: Vec3,
    /// dcm alpha.
    pub alpha: f32,
    pub shininess: f32,
    /// Per enabled light (compact, same order as `LightingSetup::lights`).
    pub products: [Products; MAX_LIGHTS],
    /// Per enabled light: is the specular product scm*scli zero (all three channels)?
    pub specular_zero: [bool; MAX_LIGHTS],
}

impl FaceSetup {
    fn new(state: &LightingState, lights: &[PreparedLight], front: bool) -> Self {
        let material = *state.material(front);
        let mut products = [Products::default(); MAX_LIGHTS];
        let mut specular_zero = [false; MAX_LIGHTS];
        for ((p, z), l) in products.iter_mut().zip(&mut specular_zero).zip(lights) {
            *p = Products::of(l, &material);
            *z = p.specular == Vec3::ZERO;
        }
        FaceSetup {
            material,
            tracked: tracked_mode(state, front),
            base: base_color(&material, state.model.ambient),
            alpha: material.diffuse.w,
            shininess: material.shininess,
            products,
            specular_zero,
        }
    }
}

/// ecm + acm*acs (the part of the primary colour no light contributes to).
#[inline(always)]
pub(crate) fn base_color(m: &Material, scene_ambient: Vec4) -> Vec3 {
    m.emission.truncate() + m.ambient.truncate() * scene_ambient.truncate()
}

/// Per-draw invariants precomputed from a [`LightingState`] (like Mesa): light×material
/// products for both faces, the base colour ecm + acm*acs, normalised directions and
/// constant half vectors for directional lights with a non-local viewer, constant spot
/// factors for directional spots, cos(cutoff), whether any light needs the vertex position,
/// and which material parameters track the vertex colour (COLOR_MATERIAL), whose products
/// are then built per vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingSetup {
    pub(crate) lights: [PreparedLight; MAX_LIGHTS],
    pub(crate) light_count: usize,
    /// [front, back]
    pub(crate) faces: [FaceSetup; 2],
    pub(crate) scene_ambient: Vec4,
    pub(crate) two_side: bool,
    pub(crate) separate_specular: bool,
    pub(crate) local_viewer: bool,
    pub(crate) all_shininess_zero: bool,
    /// Whether the powers fuse their multiply-adds, as llvmpipe's do on this CPU.
    pub(crate) pow_fused: bool,
    /// Some light needs ĥ (i.e. not all shininess 0).
    pub(crate) need_half: bool,
    /// Some light needs the vertex position (positional light, or local viewer with a specular term).
    pub(crate) needs_position: bool,
    /// Geometry of the directional lights (valid for every vertex; for a local viewer ĥ is redone per vertex).
    pub(crate) constant_geometry: [LightGeometry; MAX_LIGHTS],
}

impl LightingSetup {
    /// Precompute everything about `state` that does not depend on the vertex.
    /// `state.enabled` is not consulted: lighting is assumed on.
    pub fn new(state: &LightingState) -> Self {
        Self::in_frame(state, LightingFrame::Eye)
    }

    /// As [`LightingSetup::new`], with the lights in `frame` (the normals given to
    /// [`crate::light_vertices`] then live there too).
    pub fn in_frame(state: &LightingState, frame: LightingFrame) -> Self {
        let mut lights = [PreparedLight::default(); MAX_LIGHTS];
        let mut light_count = 0;
        for (_, l) in state.enabled_lights() {
            lights[light_count] = PreparedLight::new(&frame.light(l));
            light_count += 1;
        }
        let viewer = frame.viewer_direction();
        let all_shininess_zero = shininess_is_zero(state);
        let need_half = !all_shininess_zero;
        let local_viewer = state.model.local_viewer;
        let mut constant_geometry = [LightGeometry::default(); MAX_LIGHTS];
        for (g, l) in constant_geometry.iter_mut().zip(&lights[..light_count]) {
            if l.positional {
                continue;
            }
            // A directional light: VP̂ is its direction, att = 1, and the spot factor is constant.
            g.vp = l.position;
            g.scale = if l.spot {
                spot_factor(
                    // (A product of Mesa's vertex program, of directions made on the CPU.)
                    dp3(-l.position, l.spot_direction),
                    l.cos_cutoff,
                    l.spot_exponent,
                )
            } else {
                1.0
            };
            if need_half && !local_viewer {
                g.half = (l.position + viewer).normalize_or_zero();
            }
        }
        let any_positional = lights[..light_count].iter().any(|l| l.positional);
        let active = &lights[..light_count];
        LightingSetup {
            lights,
            light_count,
            faces: [
                FaceSetup::new(state, active, true),
                FaceSetup::new(state, active, false),
            ],
            scene_ambient: state.model.ambient,
            two_side: state.model.two_side,
            separate_specular: state.model.color_control == ColorControl::SeparateSpecularColor,
            local_viewer,
            all_shininess_zero,
            pow_fused: crate::pow::pow_fuses(),
            need_half,
            needs_position: any_positional || (local_viewer && need_half && light_count > 0),
            constant_geometry,
        }
    }

    /// Does [`light_vertices`](crate::light_vertices) read the eye positions? (If not, `eye` may be empty.)
    pub fn needs_positions(&self) -> bool {
        self.needs_position
    }

    /// Does [`light_vertices`](crate::light_vertices) read the vertex colours (COLOR_MATERIAL)? (If not, `colors` may be empty.)
    pub fn needs_colors(&self) -> bool {
        self.faces[0].tracked.is_some() || (self.two_side && self.faces[1].tracked.is_some())
    }

    /// Number of enabled lights.
    pub fn light_count(&self) -> usize {
        self.light_count
    }

    /// Is LIGHT_MODEL_TWO_SIDE on (back colours computed separately)?
    pub fn two_sided(&self) -> bool {
        self.two_side
    }
}
