//! A small deterministic generator for the unit tests' random scenes.

/// Xorshift32 from `seed` (non-zero): values in [0, 1) with 24 bits.
pub(crate) fn xorshift(mut seed: u32) -> impl FnMut() -> f32 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        (seed >> 8) as f32 / (1u32 << 24) as f32
    }
}
