//! Distance attenuation (§2.14.1, eq. 2.4).

/// att = 1 / (k0 + k1·d + k2·d²) for a positional light at distance `d` from the vertex.
/// Directional lights are not attenuated (att = 1; the caller does not call this).
///
/// Mesa llvmpipe has no small-attenuation cut-off (the 1e-3 skip is only in the old tnl
/// path), so neither do we: a faint light still adds its faint ambient term.
/// With k0 = k1 = k2 = 0 (allowed by the API) the result is +∞, as in Mesa.
#[inline]
pub fn distance_attenuation(k: [f32; 3], d: f32) -> f32 {
    1.0 / (k[0] + k[1] * d + k[2] * d * d)
}

/// k = (1, 0, 0): attenuation is identically 1 and can be skipped (Mesa keys on the same test).
#[inline]
pub(crate) fn is_unattenuated(k: [f32; 3]) -> bool {
    k == [1.0, 0.0, 0.0]
}
