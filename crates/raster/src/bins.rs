//! Binning of set-up operations into tiles of 64 rows by 1024 columns.
//!
//! A tile is a band's rows (the unit the threads take, see [`crate::BandPipeline`]), cut
//! across only in framebuffers wider than 1024 pixels. llvmpipe bins into 64×64 tiles; the
//! image does not depend on the tiles (each pixel still sees its primitives in submission
//! order), but the work does: a primitive is prepared for drawing once per tile it touches
//! (its box clipped, its edges at the box, a kernel call). Against 64×64 tiles: 1.4–9.6 %
//! fewer instructions on the bench scenes, 0.87–0.97× the time (BENCHMARKS.md, history 19).
//! A tile's colour and depth rows (512 KB at 1024 columns) fit the L2 cache, not the L1
//! that a 64×64 tile's 32 KB fit; small primitives, which revisit a tile's pixels at random,
//! measured no slower for it.

use crate::fixed::Rect;

/// Rows per tile: the height of a band.
pub(crate) const TILE_HEIGHT: i32 = 64;
/// Columns per tile, as a power of two (for the shifts of [`Bins::add`]).
pub(crate) const TILE_WIDTH_LOG2: u32 = 10;

/// Per-tile lists of operation indices, in submission order. Kept across renders for reuse.
#[derive(Debug)]
pub(crate) struct Bins {
    /// Columns per tile: 2^`width_log2` ([`TILE_WIDTH_LOG2`]; tests bin into others).
    pub width_log2: u32,
    pub tiles_x: usize,
    pub tiles_y: usize,
    pub lists: Vec<Vec<u32>>,
}

impl Default for Bins {
    fn default() -> Self {
        Bins { width_log2: TILE_WIDTH_LOG2, tiles_x: 0, tiles_y: 0, lists: Vec::new() }
    }
}

impl Bins {
    /// Empty all lists and size the grid for a `width`×`height` framebuffer.
    pub(crate) fn reset(&mut self, width: i32, height: i32) {
        self.tiles_x = ((width + self.tile_width() - 1) >> self.width_log2) as usize;
        self.tiles_y = ((height + TILE_HEIGHT - 1) / TILE_HEIGHT) as usize;
        let n = self.tiles_x * self.tiles_y;
        self.lists.resize_with(n.max(self.lists.len()), Vec::new);
        for l in &mut self.lists {
            l.clear();
        }
    }

    /// Columns per tile.
    pub(crate) fn tile_width(&self) -> i32 {
        1 << self.width_log2
    }

    /// Add operation `op` to every tile that `bbox` (rasterizer coordinates, clipped) touches.
    /// (Always inlined into the binning loop: LLVM's own choice varies from build to build,
    /// and a call costs ~20 instructions per primitive.)
    #[inline(always)]
    pub(crate) fn add(&mut self, op: u32, bbox: Rect) {
        // Coordinates are ≥ 0: shifts, not divisions.
        let (xs, ys) = (self.width_log2, TILE_HEIGHT.trailing_zeros());
        let (tx0, tx1) = ((bbox.x0 >> xs) as usize, (bbox.x1 >> xs) as usize);
        let (ty0, ty1) = ((bbox.y0 >> ys) as usize, (bbox.y1 >> ys) as usize);
        if tx0 == tx1 && ty0 == ty1 {
            // Most small primitives: one tile.
            self.lists[ty0 * self.tiles_x + tx0].push(op);
            return;
        }
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                self.lists[ty * self.tiles_x + tx].push(op);
            }
        }
    }
}
