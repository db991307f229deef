//! Helpers shared by the batch kernels' unit tests.

use glimmer_state::VertexColors;

/// The 16 colour components of `c` (front primary, front secondary, back primary, back
/// secondary) as bits, for comparisons that tell −0 from +0 and NaNs apart.
pub(crate) fn bits(c: &VertexColors) -> [u32; 16] {
    let v = [c.front_primary, c.front_secondary, c.back_primary, c.back_secondary].map(|v| v.to_array());
    core::array::from_fn(|k| v[k / 4][k % 4].to_bits())
}

/// A xorshift generator of floats in [0, 1) from `seed` (not 0).
pub(crate) fn xorshift(mut seed: u32) -> impl FnMut() -> f32 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        (seed >> 8) as f32 / (1u32 << 24) as f32
    }
}
