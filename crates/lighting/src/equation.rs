//! The scalar reference: one vertex, straight from the state.

use crate::explain::explain;
use glimmer_state::{LightingState, Vec3, Vec4, VertexColors};

/// Light one vertex (§2.14.1) and clamp (§2.14.6). `eye` is the eye-space position (w kept),
/// `normal` the eye-space normal (transformed/normalised by the caller), `color` the current
/// colour (used only where COLOR_MATERIAL tracks it).
///
/// Front colours use the front material and n. Back colours are the front ones when
/// LIGHT_MODEL_TWO_SIDE is off, else they use the back material and −n. With SINGLE_COLOR
/// the secondary colours are (0,0,0,1) (Mesa llvmpipe adds nothing from a lit secondary
/// colour either, even with COLOR_SUM enabled). Alpha is the diffuse material alpha.
/// Assumes lighting is enabled.
pub fn light_vertex(state: &LightingState, eye: Vec4, normal: Vec3, color: Vec4) -> VertexColors {
    explain(state, eye, normal, color).colors
}
