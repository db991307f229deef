//! glPolygonStipple (§3.5.2): the 32×32 pattern that masks the fragments of filled polygons
//! while GL_POLYGON_STIPPLE is enabled, anchored at the window's lower left corner.

use crate::Context;

/// The pattern from glPolygonStipple's image in the GL layout the C ABI unpacks it to:
/// 32 rows from the bottom up, 4 bytes each, the leftmost pixel in the high bit of its byte.
/// Row `y` of the result has bit `x` set where column x is drawn (the rasterizer's form).
pub fn pattern_from_bytes(bytes: &[u8; 128]) -> [u32; 32] {
    std::array::from_fn(|row| {
        let b = &bytes[4 * row..4 * row + 4];
        // Column x is bit 7 − x % 8 of byte x / 8: reversing each byte's bits puts it at bit
        // x % 8, and little-endian order then gives bit x.
        u32::from_le_bytes([b[0].reverse_bits(), b[1].reverse_bits(), b[2].reverse_bits(), b[3].reverse_bits()])
    })
}

/// [`pattern_from_bytes`] undone (glGetPolygonStipple).
pub fn pattern_to_bytes(pattern: &[u32; 32]) -> [u8; 128] {
    let mut out = [0u8; 128];
    for (row, bits) in pattern.iter().enumerate() {
        for (k, byte) in bits.to_le_bytes().iter().enumerate() {
            out[4 * row + k] = byte.reverse_bits();
        }
    }
    out
}

impl Context {
    /// GL_POLYGON_STIPPLE's bit among the stored enables.
    pub(crate) fn polygon_stipple_enabled(&self) -> bool {
        self.state.misc_enables.inert & crate::capability::POLYGON_STIPPLE_BIT != 0
    }

    /// glGetPolygonStipple: the pattern in the layout [`Context::gl_polygon_stipple`] takes
    /// (32 rows from the bottom up, 4 bytes each, the leftmost pixel in the high bit); None
    /// (GL_INVALID_OPERATION recorded) between Begin and End.
    pub fn polygon_stipple(&mut self) -> Option<[u8; 128]> {
        self.outside_begin_end().ok()?;
        Some(pattern_to_bytes(&self.state.polygon_stipple))
    }
}

/// The initial pattern (§3.5.2): all ones.
pub const SOLID: [u32; 32] = [u32::MAX; 32];

#[cfg(test)]
mod tests {
    use super::*;

    /// Byte 0x80 (the leftmost pixel) of row 0 is column 0: bit 0; byte 1's 0x01 (its
    /// rightmost pixel, column 15) is bit 15; row 31's last byte's 0x01 is column 31.
    #[test]
    fn columns_from_the_high_bit() {
        let mut bytes = [0u8; 128];
        bytes[0] = 0x80;
        bytes[1] = 0x01;
        bytes[4 * 31 + 3] = 0x01;
        let p = pattern_from_bytes(&bytes);
        assert_eq!(p[0], 1 | 1 << 15);
        assert_eq!(p[31], 1 << 31);
        assert!(p[1..31].iter().all(|&r| r == 0));
        assert_eq!(pattern_to_bytes(&p), bytes);
    }
}
