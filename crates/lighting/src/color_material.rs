//! The material one vertex is lit with under COLOR_MATERIAL (§2.14.3).

use glimmer_state::{ColorMaterial, ColorMaterialMode, Face, LightingState, Material, Vec4};

/// The material of one face for a vertex whose current colour is `color`: the state material
/// with the parameters tracked by COLOR_MATERIAL (per `state.color_material` face and mode)
/// replaced by `color`. Without COLOR_MATERIAL it is the state material.
/// (Making the replacement permanent in the state is the Context's job.)
pub fn material_for_vertex(state: &LightingState, color: Vec4, front: bool) -> Material {
    let mut material = *state.material(front);
    state.color_material.apply(color, &mut material, front);
    material
}

/// Which parameter of this face tracks the vertex colour, if any.
pub(crate) fn tracked_mode(state: &LightingState, front: bool) -> Option<ColorMaterialMode> {
    let cm = &state.color_material;
    let face_tracked = if front {
        cm.face.includes_front()
    } else {
        cm.face.includes_back()
    };
    (cm.enabled && face_tracked).then_some(cm.mode)
}

/// Put `color` into the parameter(s) `mode` names.
#[inline(always)]
pub(crate) fn replace_tracked(mode: ColorMaterialMode, color: Vec4, material: &mut Material) {
    ColorMaterial {
        enabled: true,
        face: Face::FrontAndBack,
        mode,
    }
    .apply(color, material, true);
}
