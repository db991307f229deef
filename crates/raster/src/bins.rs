//! Binning of set-up operations into 64×64 tiles (llvmpipe's tile size).

use crate::fixed::Rect;

pub(crate) const TILE_SIZE: i32 = 64;

/// Per-tile lists of operation indices, in submission order. Kept across renders for reuse.
#[derive(Default, Debug)]
pub(crate) struct Bins {
    pub tiles_x: usize,
    pub tiles_y: usize,
    pub lists: Vec<Vec<u32>>,
}

impl Bins {
    /// Empty all lists and size the grid for a `width`×`height` framebuffer.
    pub(crate) fn reset(&mut self, width: i32, height: i32) {
        self.tiles_x = ((width + TILE_SIZE - 1) / TILE_SIZE) as usize;
        self.tiles_y = ((height + TILE_SIZE - 1) / TILE_SIZE) as usize;
        let n = self.tiles_x * self.tiles_y;
        self.lists.resize_with(n.max(self.lists.len()), Vec::new);
        for l in &mut self.lists {
            l.clear();
        }
    }

    /// Add operation `op` to every tile that `bbox` (rasterizer coordinates, clipped) touches.
    /// (Always inlined into the binning loop: LLVM's own choice varies from build to build,
    /// and a call costs ~20 instructions per primitive.)
    #[inline(always)]
    pub(crate) fn add(&mut self, op: u32, bbox: Rect) {
        // Coordinates are ≥ 0: shifts, not divisions.
        let shift = TILE_SIZE.trailing_zeros();
        let (tx0, tx1) = ((bbox.x0 >> shift) as usize, (bbox.x1 >> shift) as usize);
        let (ty0, ty1) = ((bbox.y0 >> shift) as usize, (bbox.y1 >> shift) as usize);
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
