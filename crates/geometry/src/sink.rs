//! Where geometry sends its window-space primitives.

use glimmer_raster::{FragmentState, RasterVertex, Scene, SceneDraw};

/// The receiver of window-space primitives (the raster `Scene` implements it; tests record).
///
/// Each draw's primitives share one fragment state: geometry starts a draw with
/// [`PrimitiveSink::begin_draw`] and hands its primitives to the [`DrawSink`] it returns.
/// Vertices arrive in the order Mesa llvmpipe hands them to its rasterizer: for triangles
/// that order fixes the provoking vertex (always the last one here, GL's convention) and
/// the rounding of interpolation.
pub trait PrimitiveSink {
    /// The receiver of one draw's primitives.
    type Draw<'s>: DrawSink
    where
        Self: 's;
    /// Start a draw whose primitives are all drawn with `state`.
    fn begin_draw(&mut self, state: &FragmentState) -> Self::Draw<'_>;
}

/// The primitives of one draw (see [`PrimitiveSink`]).
pub trait DrawSink {
    fn triangle(&mut self, v: [RasterVertex; 3]);
    fn line(&mut self, v: [RasterVertex; 2], width: f32);
    fn point(&mut self, v: RasterVertex, size: f32);
}

/// The raster scene records what geometry emits, the draw's state looked up once.
impl PrimitiveSink for Scene {
    type Draw<'s> = SceneDraw<'s>;
    #[inline]
    fn begin_draw(&mut self, state: &FragmentState) -> SceneDraw<'_> {
        self.draw_with(state)
    }
}

impl DrawSink for SceneDraw<'_> {
    #[inline]
    fn triangle(&mut self, v: [RasterVertex; 3]) {
        SceneDraw::triangle(self, v);
    }
    #[inline]
    fn line(&mut self, v: [RasterVertex; 2], width: f32) {
        SceneDraw::line(self, v, width);
    }
    #[inline]
    fn point(&mut self, v: RasterVertex, size: f32) {
        SceneDraw::point(self, v, size);
    }
}
