//! Distance attenuation (§2.14.1, eq. 2.4).

/// att = 1 / (k0 + k1·d + k2·d²) for a positional light at squared distance `d2` (VP·VP)
/// from the vertex. Directional lights are not attenuated (att = 1; the caller does not call
/// this).
///
/// Evaluated as Mesa llvmpipe's vertex program does (measured with OSMesa float buffers,
/// `tests/osmesa/t9.c`): the DP3 of (k0, k1, k2) with (d·(1/d), d, d²), d = √d2, its terms
/// summed from the last one down; d·(1/d) is not always exactly 1.
///
/// Mesa llvmpipe has no small-attenuation cut-off (the 1e-3 skip is only in the old tnl
/// path), so neither do we: a faint light still adds its faint ambient term.
/// With k0 = k1 = k2 = 0 (allowed by the API) the result is +∞, as in Mesa.
#[inline]
pub fn distance_attenuation(k: [f32; 3], d2: f32) -> f32 {
    let d = d2.sqrt();
    attenuation_of(k, d2, d, 1.0 / d)
}

/// [`distance_attenuation`] from d² = `d2`, d = `d` and 1/d = `rcp` (which the lighting's
/// VP̂ = VP·(1/d) has made already).
#[inline(always)]
pub(crate) fn attenuation_of(k: [f32; 3], d2: f32, d: f32, rcp: f32) -> f32 {
    1.0 / ((k[0] * (rcp * d)) + ((k[1] * d) + (k[2] * d2)))
}

/// k = (1, 0, 0): attenuation is identically 1 and can be skipped (Mesa keys on the same test).
#[inline]
pub(crate) fn is_unattenuated(k: [f32; 3]) -> bool {
    k == [1.0, 0.0, 0.0]
}
