//! The OpenGL 1.x lighting equation (GL 2.1 §2.14) as pure functions of
//! [`LightingState`](glimmer_state::LightingState) and an eye-space vertex.
//!
//! * [`light_vertex`] is the scalar reference: it evaluates the equation term by term
//!   (through [`explain`]) straight from the state.
//! * [`LightingSetup`] + [`light_vertices`] is the batch path: everything that does not
//!   depend on the vertex is computed once per draw, and vertices are lit in a loop that
//!   does no allocation and no dynamic dispatch.
//! * [`light_vertex_index`] is colour-index lighting (§2.14.5).
//!
//! All functions assume GL_LIGHTING is enabled: the unlit path (current colour passed
//! through) is the Context's job.
//!
//! Where the spec leaves a choice, we do what Mesa llvmpipe (Mesa 22.3.6, whose
//! fixed-function vertex program comes from `ffvertex_prog.c`) does; each such place says
//! "Mesa llvmpipe" in a comment and has a test in `tests/mesa_choices.rs` or
//! `tests/edge_cases.rs` (values measured with the OSMesa probes in `tests/osmesa/`):
//!
//! * spot cone test is strict, x > cos(cutoff), with cos(cutoff) clamped at 0 (so 90° with the
//!   vertex beside the light, or 0° with the vertex on the axis, gives spot = 0);
//! * 0^0: when every active shininess is 0 the specular factor is (n·VP > 0); otherwise it is
//!   pow(max(n·ĥ, 0), srm) with pow(0, y) = 0 ([`specular_factor`]);
//! * no small-attenuation cut-off; attenuation skipped for directional lights;
//! * lit secondary colour with SINGLE_COLOR contributes nothing (RGB 0);
//! * the output clamp makes a NaN lit colour 1 (an overflowing specular term, 0 × ∞);
//! * the arithmetic where the spec has none: what Mesa computes in its vertex program is
//!   computed in the same f32 operations (its DP3 sums x + (y + z), `glimmer_state::dp3`;
//!   VP̂ = VP·(1/‖VP‖); attenuation as a DP3 with (d·(1/d), d, d²); ambient, diffuse and
//!   specular added to one running sum light after light), what it computes on the CPU in
//!   C's order, and x^y as gallivm's pow (its polynomials, fused where the CPU has FMA),
//!   so that lit colours are bit-equal to llvmpipe's.
//!
//! Where Mesa 22.3.6 departs from the spec we follow the spec: the vertex w is divided out
//! (Mesa ignores it), back-face COLOR_MATERIAL light products are computed in full (Mesa
//! computes only their red channel), and with every shininess 0 the specular factor of a spot or
//! attenuated light is 1 where n·VP > 0 (Mesa takes (n·VP)^(n·VP) there).

mod attenuation;
mod batch;
mod clamp;
mod color_index;
mod color_material;
mod equation;
mod explain;
mod frame;
mod lanes;
mod lanes_avx2;
mod pow;
mod raster_pos;
mod setup;
mod specular;
mod spot;
#[cfg(test)]
mod test_util;

pub use attenuation::distance_attenuation;
pub use batch::light_vertices;
pub use color_index::light_vertex_index;
pub use color_material::material_for_vertex;
pub use equation::light_vertex;
pub use explain::{Explanation, FaceExplanation, FaceLightTerms, LightTerms, explain};
pub use frame::LightingFrame;
pub use pow::{pow as llvmpipe_pow, pow_fuses};
pub use raster_pos::light_raster_pos;
pub use setup::LightingSetup;
pub use specular::{shininess_is_zero, specular_factor};
pub use spot::{cos_cutoff, spot_factor};

pub use glimmer_state::VertexColors;
