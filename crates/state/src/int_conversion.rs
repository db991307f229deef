//! Integer ↔ float conversions of the GL parameter calls, computed bit-for-bit as Mesa does.
//!
//! §2.14.2: integer *colour* parameters of glLightiv / glMaterialiv / glLightModeliv are
//! converted as signed integers (Table 2.9); other integer parameters (positions, directions,
//! exponents, indexes) are converted directly to float. The query calls convert back.

/// glLightiv / glMaterialiv / glLightModeliv colour component → float (Table 2.9).
///
/// The spec maps c to (2c+1)/(2³²−1). Mesa llvmpipe computes `(2·(float)c + 1)` in f32 and
/// multiplies by 1/(2³²−2) in f64 (its `INT_TO_FLOAT`); we do the same, so
/// `i32::MAX → 1.0`, `i32::MIN → −1.0`, `0 → 2⁻³²` (not 0).
#[inline]
pub fn int_to_float_color(c: i32) -> f32 {
    let numerator = 2.0f32 * c as f32 + 1.0f32;
    (numerator as f64 * (1.0f64 / 4_294_967_294.0)) as f32
}

/// glGet*iv of a colour component: Mesa's `FLOAT_TO_INT`, `(int)(2147483647.0 · (double)x)`.
///
/// Values outside \[−1, 1\] (and NaN) overflow the conversion; Mesa llvmpipe on x86-64 then
/// returns `i32::MIN` (the `cvttsd2si` result), and so do we.
#[inline]
pub fn float_to_int_color(x: f32) -> i32 {
    truncate_like_x86(2_147_483_647.0f64 * x as f64)
}

/// glGet*iv of a non-colour value (position, direction, exponent, cutoff, attenuation):
/// Mesa casts the float to `GLint`, i.e. truncates toward zero; out of range or NaN gives
/// `i32::MIN` on x86-64 (Mesa llvmpipe does exactly this for glGetLightiv).
#[inline]
pub fn float_to_int_truncated(x: f32) -> i32 {
    truncate_like_x86(x as f64)
}

/// glGetMaterialiv of SHININESS and COLOR_INDEXES: Mesa rounds with `lroundf` (halfway cases
/// away from zero) and stores the `long` into a `GLint`, keeping its low 32 bits. Beyond the
/// range of `long` (and for NaN) glibc's `lroundf` yields `LONG_MIN` on x86-64, whose low
/// 32 bits are 0.
#[inline]
pub fn float_to_int_rounded(x: f32) -> i32 {
    const TWO_POW_63: f32 = 9_223_372_036_854_775_808.0;
    let r = x.round();
    let long = if (-TWO_POW_63..TWO_POW_63).contains(&r) { r as i64 } else { i64::MIN };
    long as i32
}

/// C's `(int)v` for a double as x86-64 executes it: truncation toward zero when the result
/// fits, otherwise the "integer indefinite" value `i32::MIN`.
#[inline]
fn truncate_like_x86(v: f64) -> i32 {
    if v > -2_147_483_649.0 && v < 2_147_483_648.0 { v as i32 } else { i32::MIN }
}

/// Mesa's range test `x < lo || x > hi`: true outside \[lo, hi\], and false for NaN (which is why
/// this is not `!(lo..=hi).contains(&x)`: Mesa llvmpipe accepts NaN where the spec's ranges
/// would not).
#[inline]
#[allow(clippy::manual_range_contains)]
pub(crate) fn outside_like_mesa(x: f32, lo: f32, hi: f32) -> bool {
    x < lo || x > hi
}

/// glGet of a boolean as float or integer (§6.1.2): TRUE is 1, FALSE is 0.
#[inline]
pub fn bool_to_f32(b: bool) -> f32 {
    if b { 1.0 } else { 0.0 }
}

/// Read `N` values from a caller's slice; a slice shorter than the parameter needs is
/// INVALID_VALUE (the C API cannot express this case; Rust callers can).
#[inline]
pub(crate) fn take<const N: usize, T: Copy>(params: &[T]) -> crate::GlResult<[T; N]> {
    match params.get(..N) {
        Some(head) => Ok(std::array::from_fn(|k| head[k])),
        None => Err(crate::GlError::InvalidValue),
    }
}

/// Copy `values` to the front of `out`, returning how many were written (INVALID_VALUE, and
/// nothing written, if `out` is too short).
#[inline]
pub(crate) fn put<T: Copy>(values: &[T], out: &mut [T]) -> crate::GlResult<usize> {
    let dst = out.get_mut(..values.len()).ok_or(crate::GlError::InvalidValue)?;
    dst.copy_from_slice(values);
    Ok(values.len())
}
