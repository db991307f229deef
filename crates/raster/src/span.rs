//! Coverage and shading of one primitive inside one tile: exact spans from the edge
//! functions, then the fragment pipeline per covered pixel.

use crate::fixed::{Rect, floor_div};
use crate::fragment::{blend, color_to_unorm8, depth_to_unorm};
use crate::interp::{COLOR, ColorInterp, W, Z};
use crate::prim::{ClearOp, Prim};
use crate::FragmentState;

/// The pixels of one band of rows (a row of tiles), in rasterizer row order.
pub(crate) struct BandTarget<'a> {
    /// Colour rows of the band, GL order (bottom row first) as stored in the framebuffer.
    pub color: &'a mut [[u8; 4]],
    /// Depth rows, same layout; empty without a depth buffer.
    pub depth: &'a mut [u32],
    pub width: usize,
    /// Framebuffer height and depth bits.
    pub height: i32,
    pub depth_bits: u32,
    /// GL row of the band's first stored row.
    pub gl_row0: i32,
}

impl BandTarget<'_> {
    /// Index of rasterizer pixel (x, y) in the band's slices.
    #[inline]
    fn index(&self, x: i32, y: i32) -> usize {
        let gl_row = self.height - 1 - y;
        (gl_row - self.gl_row0) as usize * self.width + x as usize
    }
}

/// Apply a glClear to the tile `rect`.
pub(crate) fn clear_rect(t: &mut BandTarget, rect: Rect, op: &ClearOp) {
    for y in rect.y0..=rect.y1 {
        let start = t.index(rect.x0, y);
        let n = (rect.x1 - rect.x0 + 1) as usize;
        if let Some(c) = op.color {
            let m = op.color_mask;
            for px in &mut t.color[start..start + n] {
                for ch in 0..4 {
                    if m[ch] {
                        px[ch] = c[ch];
                    }
                }
            }
        }
        if let Some(d) = op.depth
            && !t.depth.is_empty()
        {
            t.depth[start..start + n].fill(d);
        }
    }
}

/// Rasterize `prim` within tile `rect` (rasterizer coordinates).
pub(crate) fn draw_prim(t: &mut BandTarget, rect: Rect, prim: &Prim, state: &FragmentState) {
    let Some(r) = intersect(rect, prim.bbox) else { return };
    let planes = &prim.planes[..prim.n_planes as usize];
    let ip = &prim.interp;
    let depth_on = state.depth_test && !t.depth.is_empty();
    let write_depth = depth_on && state.depth_write;
    let mask = state.color_mask;
    let full_mask = mask == [true; 4];
    let color_sum = state.color_sum;
    for y in r.y0..=r.y1 {
        // Span of x where every edge function is positive.
        let (mut xa, mut xb) = (r.x0 as i64, r.x1 as i64);
        for p in planes {
            let e = p.at_row(y);
            if p.dcdx == 0 {
                if e <= 0 {
                    xb = -1;
                    xa = 0;
                }
            } else if p.dcdx > 0 {
                // e − dcdx·x > 0  ⇔  x ≤ floor((e − 1) / dcdx)
                xb = xb.min(floor_div(e - 1, p.dcdx));
            } else {
                // e + k·x > 0 (k = −dcdx)  ⇔  x ≥ floor(−e / k) + 1
                xa = xa.max(floor_div(-e, -p.dcdx) + 1);
            }
        }
        if xa > xb {
            continue;
        }
        let (xa, xb) = (xa as i32, xb as i32);
        let fy = y as f32;
        let start = t.index(xa, y);
        let n = (xb - xa + 1) as usize;
        for i in 0..n {
            let x = xa + i as i32;
            let fx = x as f32;
            let idx = start + i;
            let at = |k: usize| ip.at(k, fx, fy);
            if depth_on {
                let z = depth_to_unorm(at(Z), t.depth_bits);
                if !state.depth_func.passes(z, t.depth[idx]) {
                    continue;
                }
                if write_depth {
                    t.depth[idx] = z;
                }
            }
            let mut c = [0.0f32; 4];
            match ip.color {
                ColorInterp::Constant => {
                    for ch in 0..4 {
                        c[ch] = ip.a0[COLOR + ch];
                    }
                    if color_sum {
                        for ch in 0..3 {
                            c[ch] += ip.a0[COLOR + 4 + ch];
                        }
                    }
                }
                ColorInterp::Perspective => {
                    let oow = 1.0 / at(W);
                    for ch in 0..4 {
                        c[ch] = at(COLOR + ch) * oow;
                    }
                    if color_sum {
                        for ch in 0..3 {
                            c[ch] += at(COLOR + 4 + ch) * oow;
                        }
                    }
                }
            }
            let src = c.map(color_to_unorm8);
            let dst = t.color[idx];
            let out = match state.blend {
                Some((sf, df)) => blend(src, dst, sf, df),
                None => src,
            };
            t.color[idx] = if full_mask {
                out
            } else {
                [0, 1, 2, 3].map(|ch| if mask[ch] { out[ch] } else { dst[ch] })
            };
        }
    }
}

fn intersect(a: Rect, b: Rect) -> Option<Rect> {
    let r = Rect { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) };
    (r.x0 <= r.x1 && r.y0 <= r.y1).then_some(r)
}
