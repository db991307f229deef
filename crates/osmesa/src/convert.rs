//! Integer → float conversion of colours and normals, as Mesa llvmpipe does it.
//!
//! Immediate-mode calls (glColor3b, glNormal3s, … and glArrayElement, which Mesa turns into
//! those calls) use the GL 1.x rule of Table 2.9, `(2c + 1) / (2ⁿ − 1)`, computed like Mesa's
//! `BYTE_TO_FLOAT` etc. Vertex arrays drawn with glDrawArrays / glDrawElements are converted by
//! llvmpipe's vertex fetch as SNORM: `max(c / (2ⁿ⁻¹ − 1), −1)` — so byte 0 is 1/255 from
//! glColor3b but 0 from a colour array (verified against Mesa 22.3.6: a colour-array byte 1
//! gives pixel value 2, glColor3b(1, …) gives 3). Unsigned values are `c / (2ⁿ − 1)` in both.

#[inline]
pub fn byte_to_float(c: i8) -> f32 {
    (2.0 * c as f32 + 1.0) * (1.0 / 255.0)
}
#[inline]
pub fn short_to_float(c: i16) -> f32 {
    (2.0 * c as f32 + 1.0) * (1.0 / 65535.0)
}
#[inline]
pub fn int_to_float(c: i32) -> f32 {
    glimmer::state::int_conversion::int_to_float_color(c)
}
#[inline]
pub fn ubyte_to_float(c: u8) -> f32 {
    c as f32 / 255.0
}
#[inline]
pub fn ushort_to_float(c: u16) -> f32 {
    c as f32 * (1.0 / 65535.0)
}
#[inline]
pub fn uint_to_float(c: u32) -> f32 {
    (c as f64 * (1.0 / 4294967295.0)) as f32
}

/// Vertex-array SNORM conversions (llvmpipe vertex fetch).
/// UNSIGNED_INT arrays: llvmpipe keeps the top 23 bits (a float's mantissa) and normalizes
/// those, so 2147483647 gives 0.49999994 (pixel 127), not 0.5 (128) — verified against Mesa.
#[inline]
pub fn unorm32_fetch(c: u32) -> f32 {
    (c >> 9) as f32 / 8388607.0
}
#[inline]
pub fn snorm8(c: i8) -> f32 {
    (c as f32 / 127.0).max(-1.0)
}
#[inline]
pub fn snorm16(c: i16) -> f32 {
    (c as f32 / 32767.0).max(-1.0)
}
#[inline]
pub fn snorm32(c: i32) -> f32 {
    ((c as f64 / 2147483647.0) as f32).max(-1.0)
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // the expected values are Mesa's printed floats
mod tests {
    use super::*;

    // Values read back with glGetFloatv(GL_CURRENT_COLOR) from Mesa 22.3.6 llvmpipe.
    #[test]
    fn immediate_rules_match_mesa() {
        assert_eq!(byte_to_float(1), 0.011764707); // 3/255
        assert_eq!(byte_to_float(0), 0.003921569); // 1/255
        assert_eq!(byte_to_float(-128), -1.0);
        assert_eq!(byte_to_float(127), 1.0);
        assert_eq!(byte_to_float(64), 0.505882382); // 129/255
        assert_eq!(short_to_float(1), 4.57770657e-05); // 3/65535
        assert_eq!(short_to_float(-32768), -1.0);
        assert_eq!(int_to_float(1), 6.98491931e-10);
        assert_eq!(int_to_float(i32::MIN), -1.0);
        assert_eq!(int_to_float(i32::MAX), 1.0);
        assert_eq!(ubyte_to_float(128), 0.501960814); // 128/255
        assert_eq!(ushort_to_float(32768), 0.500007629);
        assert_eq!(uint_to_float(2147483648), 0.5);
        assert_eq!(uint_to_float(1), 2.32830644e-10);
    }

    #[test]
    fn array_rules_match_mesa_pixels() {
        // Mesa: colour array bytes (1, 0, 100, -1) drew pixel (2, 0, 201, 0).
        let px = |f: f32| (f.clamp(0.0, 1.0) * 255.0).round() as u8;
        assert_eq!([px(snorm8(1)), px(snorm8(0)), px(snorm8(100)), px(snorm8(-1))], [2, 0, 201, 0]);
        // shorts (1, 0, 16384, -1) → (0, 0, 128, 0); ints (2²⁵, 0, 2³⁰, −1) → (4, 0, 128, 0).
        assert_eq!([px(snorm16(1)), px(snorm16(16384))], [0, 128]);
        assert_eq!([px(snorm32(1 << 25)), px(snorm32(1 << 30))], [4, 128]);
        assert_eq!(snorm8(-128), -1.0);
        // UNSIGNED_INT 2147483647: Mesa drew 127 (our f32 of c/(2³²−1) would give 0.5 → 128).
        assert_eq!(px(unorm32_fetch(2147483647)), 127);
        assert_eq!(unorm32_fetch(u32::MAX), 1.0);
        assert_eq!(snorm16(-32768), -1.0);
    }
}
