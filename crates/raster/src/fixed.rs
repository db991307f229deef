//! llvmpipe's fixed-point vertex positions and edge functions.
//!
//! Mesa llvmpipe (lp_setup_tri.c, lp_rast.h): vertex x, y are snapped to 1/256 pixel
//! (FIXED_ORDER 8) after subtracting the 0.5 pixel-centre offset, rounding to nearest
//! (ties to even, like `_mm_cvtps_epi32`). So pixel (x, y) has its centre at fixed (256x, 256y).
//!
//! Each edge is a half-plane `E(x, y) = c + dcdy·y − dcdx·x`, evaluated in 64-bit
//! integers at pixel coordinates; a pixel is covered when `E > 0` for all planes.
//! Ties (`E == 0` before the bias) are broken by adding 1 to `c` of left edges
//! (`dcdx < 0`) and, with `bottom_edge_rule`, of horizontal edges with `dcdy < 0`.
//!
//! Mesa's state tracker sets `bottom_edge_rule` for window-system framebuffers
//! (st_atom_rasterizer.c: `fb_orientation == Y_0_TOP`), which OSMesa's is. In GL window
//! coordinates (y up) this means: pixel centres exactly on a left or a bottom edge are
//! inside, those on a right or a top edge are outside (checked against OSMesa in
//! tests/mesa_compare.rs).

pub(crate) const FIXED_ORDER: u32 = 8;
pub(crate) const FIXED_ONE: i32 = 1 << FIXED_ORDER;

/// Whether horizontal edges below the primitive (in GL window coordinates) own their pixels.
/// Mesa sets this for OSMesa's window-system framebuffer.
pub(crate) const BOTTOM_EDGE_RULE: bool = true;

/// Window coordinates beyond this (in pixels) are rejected: primitives come clipped to the
/// view volume, and this keeps every edge function far inside i64.
pub(crate) const MAX_COORD: f32 = (1 << 20) as f32;

/// llvmpipe's `subpixel_snap`: round(256·a) to nearest, ties to even. (Adding 1.5·2^52 in
/// f64 rounds to an integer in the default ties-to-even mode, without the libm call
/// `round_ties_even` becomes on baseline x86-64, and leaves that integer in two's complement
/// in the low bits of the sum's mantissa: its low 32 bits are the result, with no float to
/// integer conversion. `a` is finite and below 2^29 in magnitude here.)
#[inline]
pub(crate) fn snap(a: f32) -> i32 {
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let scaled = (a * FIXED_ONE as f32) as f64;
    (scaled + ROUND).to_bits() as i32
}

/// llvmpipe's `subpixel_snap` of line and point setup (lp_setup_line.c, lp_setup_point.c):
/// `util_iround(256·a)`, which on x86-64 is `(int)(f + 0.5f)` for f ≥ 0 and `(int)(f − 0.5f)`
/// otherwise, f = 256·a in float. Unlike [`snap`] (triangle setup's vector conversion, ties to
/// even), a tie rounds away from zero: 256·a = 65408.5 gives 65409, not 65408. (The float
/// addition itself rounds, so at |f| ≥ 2^23 an odd f becomes f ± 1, as in Mesa.)
#[inline]
pub(crate) fn snap_iround(a: f32) -> i32 {
    iround(a * FIXED_ONE as f32)
}

/// Mesa's `util_iround` on x86-64: add or subtract ½ in float, then truncate toward zero.
#[inline]
pub(crate) fn iround(f: f32) -> i32 {
    if f >= 0.0 { (f + 0.5) as i32 } else { (f - 0.5) as i32 }
}

/// An edge half-plane in pixel units: covered where `c + dcdy·y − dcdx·x > 0`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Plane {
    pub c: i64,
    pub dcdx: i64,
    pub dcdy: i64,
}

impl Plane {
    /// The edge from fixed-point vertex (x0, y0) to (x1, y1), with llvmpipe's fill-convention
    /// bias; the interior is on the side where the triangle's (positive) area lies.
    pub(crate) fn edge(x0: i32, y0: i32, x1: i32, y1: i32) -> Plane {
        let dcdx = (y0 - y1) as i64;
        let dcdy = (x0 - x1) as i64;
        let mut c = dcdx * x0 as i64 - dcdy * y0 as i64;
        if dcdx < 0 || (dcdx == 0 && if BOTTOM_EDGE_RULE { dcdy < 0 } else { dcdy > 0 }) {
            c += 1;
        }
        Plane { c, dcdx: dcdx << FIXED_ORDER, dcdy: dcdy << FIXED_ORDER }
    }

    /// The edge value at the start of pixel row `y` (x = 0).
    #[inline]
    pub(crate) fn at_row(&self, y: i32) -> i64 {
        self.c + self.dcdy * y as i64
    }
}

/// Floor division for i64 with a positive divisor `b`, exactly, given `inv_b = 1.0 / b as f64`
/// (precomputed when several quotients share a divisor).
///
/// A 64-bit integer division costs tens of cycles; an f64 multiply a few. The f64 quotient's
/// relative error is at most 4·2^−53, so while it stays below 2^40 in magnitude it is within
/// one of the true quotient, and the remainder check corrects it; beyond that, integers.
#[inline(always)]
pub(crate) fn floor_div_by(a: i64, b: i64, inv_b: f64) -> i64 {
    const FAST_LIMIT: f64 = (1u64 << 40) as f64;
    let qf = a as f64 * inv_b;
    if qf.abs() >= FAST_LIMIT {
        return floor_div_exact(a, b);
    }
    // floor(qf) without `f64::floor`, a libm call on baseline x86-64: truncate, then step
    // down for negative fractions.
    let mut q = qf as i64;
    if q as f64 > qf {
        q -= 1;
    }
    let r = a - q * b;
    if r < 0 {
        q - 1
    } else if r >= b {
        q + 1
    } else {
        q
    }
}

/// Floor division in integer arithmetic (the reference for [`floor_div_by`]).
#[inline]
fn floor_div_exact(a: i64, b: i64) -> i64 {
    let q = a / b;
    if (a % b != 0) && (a < 0) { q - 1 } else { q }
}

/// An inclusive pixel rectangle in rasterizer coordinates (y down).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    /// The intersection with the framebuffer [0, w) × [0, h), or None when empty.
    pub(crate) fn clip_to(self, w: i32, h: i32) -> Option<Rect> {
        let r = Rect { x0: self.x0.max(0), y0: self.y0.max(0), x1: self.x1.min(w - 1), y1: self.y1.min(h - 1) };
        (r.x0 <= r.x1 && r.y0 <= r.y1).then_some(r)
    }

    /// The smallest rectangle holding both.
    #[inline(always)]
    pub(crate) fn union(self, b: Rect) -> Rect {
        Rect { x0: self.x0.min(b.x0), y0: self.y0.min(b.y0), x1: self.x1.max(b.x1), y1: self.y1.max(b.y1) }
    }
}

/// [`floor_div_by`] with its own reciprocal.
#[cfg(test)]
pub(crate) fn floor_div(a: i64, b: i64) -> i64 {
    floor_div_by(a, b, 1.0 / b as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snap_rounds_ties_to_even() {
        // 256·a: 1.5 → 2, 2.5 → 2, −1.5 → −2, 0.25 → 0, 0.75 → 1.
        assert_eq!(snap(1.5 / 256.0), 2);
        assert_eq!(snap(2.5 / 256.0), 2);
        assert_eq!(snap(-1.5 / 256.0), -2);
        assert_eq!(snap(0.25 / 256.0), 0);
        assert_eq!(snap(0.75 / 256.0), 1);
        assert_eq!(snap(1000.5), 256_128);
        for i in -5000..5000 {
            let a = i as f32 * 0.37 + 0.001;
            assert_eq!(snap(a), (a * 256.0).round_ties_even() as i32);
        }
        // Across the whole coordinate range, both signs, ties included.
        for i in -200_000..200_000 {
            for a in [i as f32 * 5.2428, i as f32 / 512.0, -(i as f32) * 5.2428 - 0.5 / 256.0] {
                assert_eq!(snap(a), (a * 256.0).round_ties_even() as i32, "{a}");
            }
        }
        assert_eq!(snap(MAX_COORD), 1 << 28);
        assert_eq!(snap(-MAX_COORD), -(1 << 28));
    }

    #[test]
    fn line_and_point_snap_rounds_ties_away_from_zero() {
        // 256·a exactly halfway: triangles round to even, lines and points away from zero.
        let y = 255.0 + 128.5 / 256.0;
        assert_eq!(snap(y), 65_408);
        assert_eq!(snap_iround(y), 65_409);
        assert_eq!(snap_iround(2.5 / 256.0), 3);
        assert_eq!(snap_iround(1.5 / 256.0), 2);
        assert_eq!(snap_iround(-2.5 / 256.0), -3);
        assert_eq!(snap_iround(-0.5 / 256.0), -1);
        assert_eq!(snap_iround(0.25 / 256.0), 0);
        assert_eq!(snap_iround(0.75 / 256.0), 1);
        // The float addition of ½ rounds first: just below ½ it reaches 1.
        assert_eq!(iround(0.499_999_97), 1);
        assert_eq!(iround(2.5), 3);
        assert_eq!(iround(-2.5), -3);
        // Away from ties both roundings agree.
        for i in -5000..5000 {
            let a = i as f32 * 0.37 + 0.001;
            if (a * 256.0).fract().abs() != 0.5 {
                assert_eq!(snap_iround(a), snap(a), "{a}");
            }
        }
    }

    #[test]
    fn floor_division() {
        assert_eq!(floor_div(7, 2), 3);
        assert_eq!(floor_div(-7, 2), -4);
        assert_eq!(floor_div(-8, 2), -4);
        assert_eq!(floor_div(0, 5), 0);
        assert_eq!(floor_div(i64::MIN / 2, 3), floor_div_exact(i64::MIN / 2, 3));
        assert_eq!(floor_div(i64::MAX / 2, 1), i64::MAX / 2);
    }

    proptest::proptest! {
        /// The f64 fast path agrees with integer floor division over the whole range the
        /// edge functions use (|a| < 2^60, 0 < b < 2^40), including the near-exact quotients
        /// where the f64 rounding lands on the wrong side of an integer.
        #[test]
        fn floor_div_matches_integer_division(a in -(1i64 << 60)..(1i64 << 60), b in 1i64..(1i64 << 40), k in -(1i64 << 20)..(1i64 << 20), d in -2i64..=2) {
            proptest::prop_assert_eq!(floor_div(a, b), floor_div_exact(a, b));
            let near = k.saturating_mul(b).saturating_add(d);
            proptest::prop_assert_eq!(floor_div(near, b), floor_div_exact(near, b));
        }
    }
}
