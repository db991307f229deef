//! Where geometry sends its window-space primitives.

use glimmer_raster::{FragmentState, RasterVertex};

/// The receiver of window-space primitives (the raster `Scene` implements it; tests record).
///
/// Vertices arrive in the order Mesa llvmpipe hands them to its rasterizer: for triangles
/// that order fixes the provoking vertex (always the last one here, GL's convention) and
/// the rounding of interpolation.
pub trait PrimitiveSink {
    fn triangle(&mut self, state: &FragmentState, v: [RasterVertex; 3]);
    fn line(&mut self, state: &FragmentState, v: [RasterVertex; 2], width: f32);
    fn point(&mut self, state: &FragmentState, v: RasterVertex, size: f32);
}

/// The raster scene records what geometry emits.
impl PrimitiveSink for glimmer_raster::Scene {
    #[inline]
    fn triangle(&mut self, state: &FragmentState, v: [RasterVertex; 3]) {
        glimmer_raster::Scene::triangle(self, state, v);
    }
    #[inline]
    fn line(&mut self, state: &FragmentState, v: [RasterVertex; 2], width: f32) {
        glimmer_raster::Scene::line(self, state, v, width);
    }
    #[inline]
    fn point(&mut self, state: &FragmentState, v: RasterVertex, size: f32) {
        glimmer_raster::Scene::point(self, state, v, size);
    }
}
