//! A primitive after setup, in the compact form the tiles read: its fixed-point outline,
//! bounding box, attribute planes and colour source.

use crate::command::SetupVertex;
use crate::fixed::{Plane, Rect};
use crate::interp::{Interp, SecondaryPlanes};
use crate::{FragmentState, ScissorBox};

/// Where a primitive's fragment colours come from, decided at setup.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum PrimColor {
    /// Flat shading and points: one packed RGBA8 colour (colour sum already applied).
    Constant(u32),
    /// Perspective-correct primary colour planes, and the colour-sum term.
    Smooth(SumTerm),
}

impl PrimColor {
    /// The colour source of a triangle or line drawn with `st`: the packed `flat_color` when
    /// flat-shaded, else the smooth planes with the colour-sum term — none without colour sum,
    /// the stored secondary planes with `secondary_stored`, else the zero-secondary shortcut,
    /// whose bias is NaN when `zero_planes_nan()` says planes of zeros would be NaN.
    #[inline(always)]
    pub(crate) fn for_state(
        st: &FragmentState,
        flat_color: u32,
        secondary_stored: bool,
        zero_planes_nan: impl FnOnce() -> bool,
    ) -> PrimColor {
        if st.fog.is_some() {
            // Fog needs the fog coordinate's plane (the fourth of the secondary ones) and the
            // colour in float: smooth, also for flat shading (whose vertices geometry gave
            // the provoking colours).
            PrimColor::Smooth(SumTerm::Planes)
        } else if st.flat {
            PrimColor::Constant(flat_color)
        } else if !st.color_sum {
            PrimColor::Smooth(SumTerm::None)
        } else if secondary_stored {
            PrimColor::Smooth(SumTerm::Planes)
        } else {
            PrimColor::Smooth(SumTerm::Zero { bias: if zero_planes_nan() { f32::NAN } else { 0.0 } })
        }
    }
}

/// What colour sum (§3.9) adds to the interpolated primary colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum SumTerm {
    /// Colour sum disabled.
    None,
    /// Colour sum with a secondary colour of exactly zero at every vertex: its planes would
    /// be ±0 everywhere when `bias` is 0, or NaN everywhere when `bias` is NaN (setup divided
    /// by a non-finite area). The shader adds `bias·(1/w)`, which gives the same unorm8
    /// colours as adding the planes' `plane·(1/w)`: both are ±0 for finite 1/w and NaN
    /// otherwise or when the planes are NaN.
    Zero { bias: f32 },
    /// The secondary colour's planes are the next operation (an [`Op::Secondary`]).
    Planes,
}

/// The outline a primitive covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    /// `xy`: the 3 vertices, positively wound.
    Triangle,
    /// A line's parallelogram, `xy` = [(xa, ya), (xb, yb), (half, 0)]: vertices
    /// (xa, ya − half), (xb, yb − half), (xb, yb + half), (xa, ya + half).
    LineXMajor,
    /// As [`Shape::LineXMajor`] with x and y exchanged in the offsets: vertices
    /// (xa − half, ya), (xb − half, yb), (xb + half, yb), (xa + half, ya).
    LineYMajor,
    /// Exactly the pixels of `bbox` (points); `xy` unused.
    Box,
    /// The pixels of `bbox` (one row) set in a 64-bit mask (the images of glBitmap): `xy[0]`
    /// the mask's low and high halves, `xy[1][0]` the column of its bit 0.
    RowMask,
}

impl Shape {
    /// The four vertices (x, y) of a line's parallelogram.
    #[inline(always)]
    pub(crate) fn line_outline(shape: Shape, xy: &[[i32; 2]; 3]) -> ([i32; 4], [i32; 4]) {
        let ([xa, ya], [xb, yb], [half, _]) = (xy[0], xy[1], xy[2]);
        if shape == Shape::LineYMajor {
            ([xa - half, xb - half, xb + half, xa + half], [ya, yb, yb, ya])
        } else {
            ([xa, xb, xb, xa], [ya - half, yb - half, yb + half, ya + half])
        }
    }
}

/// Whether a triangle is drawn together with its neighbour in the scene (see
/// [`crate::Scene`]'s pairing of small triangles): the first of a pair carries both boxes'
/// union and is binned for both, the second is not binned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PairRole {
    Alone,
    /// The next operation is the second triangle of the pair.
    First,
    Second,
}

/// Widest union of two boxes (pixels) whose triangles are paired.
#[cfg(target_arch = "x86_64")]
const PAIR_WIDTH: i32 = crate::small_block::BLOCK_WIDTH;
#[cfg(not(target_arch = "x86_64"))]
const PAIR_WIDTH: i32 = 0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ColorKind {
    Constant,
    SmoothZeroSum,
    SmoothPlanesSum,
    SmoothNoSum,
}

/// A triangle, line or point, ready to rasterize, in 128 bytes (so that LLVM moves it with
/// vector moves instead of memcpy calls, and a tile streams less memory per primitive).
///
/// In C layout with `shape` first, aligned to a cache line (128 bytes of fields): [`Op`]
/// then keeps its variant in the values `shape` and `color_kind` do not use (a niche)
/// instead of a tag before the primitive, and is aligned like it. With a tag, a primitive
/// sat 4 bytes into its record and setup's result was moved there with 16-byte loads
/// straddling the smaller stores that had just written it (a failed store forwarding,
/// ~8 per triangle). With the alignment on the enum instead, rustc (1.95) gives up the niche
/// once a variant as large as [`DeferredTriangle`] is added (a 192-byte record;
/// `records_fit_128_bytes` checks). What binning reads (shape, state, box) comes first: it is
/// one cache line of the record's two.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(crate) struct Prim {
    pub shape: Shape,
    color_kind: ColorKind,
    pub pair: PairRole,
    /// Index into the scene's deduplicated fragment states.
    pub state: u32,
    /// Covered pixels lie inside this box (clipped at the left and top; the tiles clip it to
    /// the framebuffer and the scissor box).
    pub bbox: Rect,
    /// [`PrimColor`] as `color_kind` and the packed colour or the bias bits.
    color_bits: u32,
    /// Outline in fixed point (1/256 pixel), per `shape`.
    pub xy: [[i32; 2]; 3],
    pub interp: Interp,
    /// Polygon offset (§3.5.5) added to the interpolated depth of each fragment (0 for
    /// lines, points and triangles drawn without GL_POLYGON_OFFSET_FILL).
    pub z_offset: f32,
}

impl Prim {
    pub(crate) fn new(shape: Shape, xy: [[i32; 2]; 3], bbox: Rect, interp: Interp, state: u32, color: PrimColor) -> Prim {
        let (color_kind, color_bits) = match color {
            PrimColor::Constant(c) => (ColorKind::Constant, c),
            PrimColor::Smooth(SumTerm::None) => (ColorKind::SmoothNoSum, 0),
            PrimColor::Smooth(SumTerm::Zero { bias }) => (ColorKind::SmoothZeroSum, bias.to_bits()),
            PrimColor::Smooth(SumTerm::Planes) => (ColorKind::SmoothPlanesSum, 0),
        };
        Prim { shape, color_kind, pair: PairRole::Alone, state, bbox, color_bits, xy, interp, z_offset: 0.0 }
    }

    /// Whether triangle `next` (set up right after this one) may be drawn with it as a pair:
    /// both triangles drawn alone, with one fragment state and the same colour source but
    /// for a constant colour's value (no secondary-colour planes follow either), their boxes
    /// together at most [`crate::small_block::BLOCK_WIDTH`] pixels wide.
    #[inline(always)]
    pub(crate) fn pairs_with(&self, next: &Prim) -> bool {
        let same_color = match (self.color_kind, next.color_kind) {
            (ColorKind::Constant, ColorKind::Constant) | (ColorKind::SmoothNoSum, ColorKind::SmoothNoSum) => true,
            (ColorKind::SmoothZeroSum, ColorKind::SmoothZeroSum) => self.color_bits == next.color_bits,
            _ => false,
        };
        let both = self.bbox.union(next.bbox);
        (self.shape == Shape::Triangle)
            & (next.shape == Shape::Triangle)
            & (self.pair == PairRole::Alone)
            & (self.state == next.state)
            & (self.z_offset.to_bits() == next.z_offset.to_bits())
            & same_color
            & (both.x1 - both.x0 < PAIR_WIDTH)
    }

    /// Make this triangle the first of a pair with the next one, whose box is `next` (see
    /// [`Prim::pairs_with`]; the next one's role is then [`PairRole::Second`]): its box
    /// becomes both boxes' union.
    #[inline(always)]
    pub(crate) fn pair_first(&mut self, next: Rect) {
        self.bbox = self.bbox.union(next);
        self.pair = PairRole::First;
    }

    #[inline(always)]
    pub(crate) fn color(&self) -> PrimColor {
        match self.color_kind {
            ColorKind::Constant => PrimColor::Constant(self.color_bits),
            ColorKind::SmoothNoSum => PrimColor::Smooth(SumTerm::None),
            ColorKind::SmoothZeroSum => PrimColor::Smooth(SumTerm::Zero { bias: f32::from_bits(self.color_bits) }),
            ColorKind::SmoothPlanesSum => PrimColor::Smooth(SumTerm::Planes),
        }
    }

    /// The edge half-planes of a triangle (N = 3) or a line (N = 4), with llvmpipe's
    /// fill-convention bias: edge `i` runs from outline vertex `i` to vertex `i + 1`.
    #[inline(always)]
    pub(crate) fn edges<const N: usize>(&self) -> [Plane; N] {
        let (mut x, mut y) = ([0i32; 4], [0i32; 4]);
        if N == 3 {
            for i in 0..3 {
                (x[i], y[i]) = (self.xy[i][0], self.xy[i][1]);
            }
        } else {
            (x, y) = Shape::line_outline(self.shape, &self.xy);
        }
        // A plain loop, not `array::from_fn`: that closure is not inlined into the AVX2 clone.
        let mut planes = [Plane::default(); N];
        for i in 0..N {
            let j = (i + 1) % N;
            planes[i] = Plane::edge(x[i], y[i], x[j], y[j]);
        }
        planes
    }
}

/// glClear of the framebuffer, or of its scissor box (§4.2.3); the colour already unorm8,
/// the depth as given (its conversion depends on the depth buffer, known when the scene is
/// rendered).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ClearOp {
    pub color: Option<[u8; 4]>,
    pub color_mask: [bool; 4],
    pub depth: Option<f64>,
    pub scissor: Option<ScissorBox>,
    /// The pixels cleared (rasterizer coordinates): set when the scene is binned, once the
    /// framebuffer size is known.
    pub rect: Rect,
}

/// A triangle stored as it arrived, to be set up when its scene is binned (see
/// [`crate::Scene::defer_setup`]): what [`crate::setup_tri::setup_triangle`] reads of a
/// triangle without secondary-colour planes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DeferredTriangle {
    pub state: u32,
    /// The packed colour of a flat-shaded triangle.
    pub color: u32,
    pub v: [SetupVertex; 3],
}

/// One stored operation: 128 bytes, aligned to a cache line (as [`Prim`] is; see there).
#[derive(Clone, Copy, Debug)]
pub(crate) enum Op {
    Clear(ClearOp),
    Prim(Prim),
    /// The secondary-colour planes of the preceding primitive ([`SumTerm::Planes`]); not binned.
    Secondary(SecondaryPlanes),
    /// A triangle not set up yet; binning replaces it with its [`Op::Prim`] (or
    /// [`Op::Nothing`]), so the tiles never see one.
    Deferred(DeferredTriangle),
    /// A command that draws nothing.
    Nothing,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle(x0: i32, x1: i32, state: u32, color: PrimColor) -> Prim {
        let bbox = Rect { x0, y0: 5, x1, y1: 9 };
        Prim::new(Shape::Triangle, [[0; 2]; 3], bbox, Interp::constant([0.0; 6]), state, color)
    }

    /// Two triangles pair when drawn alone with one state and one colour source (constant
    /// colours of any value; a colour-sum bias only if equal), their boxes' union at most
    /// 16 pixels wide; the first then carries the union.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn pairing_rules() {
        let smooth = PrimColor::Smooth(SumTerm::None);
        let a = triangle(10, 17, 2, smooth);
        assert!(a.pairs_with(&triangle(14, 25, 2, smooth)), "union 16 wide");
        assert!(!a.pairs_with(&triangle(14, 26, 2, smooth)), "union 17 wide");
        assert!(!a.pairs_with(&triangle(10, 17, 3, smooth)), "another state");
        assert!(!a.pairs_with(&triangle(10, 17, 2, PrimColor::Constant(7))), "another colour source");
        assert!(triangle(10, 17, 2, PrimColor::Constant(5)).pairs_with(&triangle(10, 17, 2, PrimColor::Constant(7))));
        let bias = |b: f32| PrimColor::Smooth(SumTerm::Zero { bias: b });
        assert!(triangle(10, 17, 2, bias(0.0)).pairs_with(&triangle(10, 17, 2, bias(0.0))));
        assert!(!triangle(10, 17, 2, bias(0.0)).pairs_with(&triangle(10, 17, 2, bias(f32::NAN))));
        assert!(!a.pairs_with(&triangle(10, 17, 2, PrimColor::Smooth(SumTerm::Planes))), "secondary planes follow");
        let mut line = triangle(10, 17, 2, smooth);
        line.shape = Shape::LineXMajor;
        assert!(!a.pairs_with(&line) && !line.pairs_with(&a), "lines");

        let (mut first, mut second) = (a, triangle(12, 20, 2, smooth));
        second.bbox.y1 = 30;
        first.pair_first(second.bbox);
        assert_eq!((first.pair, first.bbox), (PairRole::First, Rect { x0: 10, y0: 5, x1: 20, y1: 30 }));
        second.pair = PairRole::Second;
        assert!(!first.pairs_with(&a) && !second.pairs_with(&a), "each triangle is in one pair at most");
    }
}
