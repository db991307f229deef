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

    /// The first `bands` rows of tiles, those with the most binned operations first (ties in
    /// row order).
    pub(crate) fn bands_by_work(&self, bands: usize) -> Vec<usize> {
        let work = |ty: usize| -> usize {
            self.lists.get(ty * self.tiles_x..(ty + 1) * self.tiles_x).map_or(0, |row| row.iter().map(Vec::len).sum())
        };
        let mut order: Vec<usize> = (0..bands).collect();
        order.sort_by_key(|&ty| std::cmp::Reverse(work(ty)));
        order
    }

    /// Add operation `op` to every tile that `bbox` (rasterizer coordinates, clipped) touches.
    #[inline]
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Bands are ordered by the operations binned in their tiles, most first; equal ones keep
    /// their row order; rows past the grid count as empty.
    #[test]
    fn bands_with_most_operations_come_first() {
        let mut bins = Bins::default();
        bins.reset(3 * TILE_SIZE, 4 * TILE_SIZE);
        let tile = |tx: i32, ty: i32| Rect { x0: tx * TILE_SIZE, y0: ty * TILE_SIZE, x1: tx * TILE_SIZE + 1, y1: ty * TILE_SIZE + 1 };
        // Band 0: 2 operations; band 1: 0; band 2: 3 (one spans two tiles: counted in each);
        // band 3: 2.
        bins.add(0, tile(0, 0));
        bins.add(1, tile(2, 0));
        bins.add(2, Rect { x0: 10, y0: 2 * TILE_SIZE, x1: TILE_SIZE + 10, y1: 2 * TILE_SIZE + 3 });
        bins.add(3, tile(2, 2));
        bins.add(4, tile(1, 3));
        bins.add(5, tile(1, 3));
        assert_eq!(bins.bands_by_work(4), vec![2, 0, 3, 1]);
        assert_eq!(bins.bands_by_work(5), vec![2, 0, 3, 1, 4]);
    }
}
