//! Coverage and shading of one primitive inside one tile: exact spans from the edge
//! functions, then the fragment pipeline per covered pixel.

use crate::fixed::{Rect, floor_div};
use crate::fragment::{color_to_unorm8, depth_to_unorm, mul_norm8};
use glimmer_state::{BlendFactor, DepthFunc};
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
        let start = t.index(xa, y);
        let n = (xb - xa + 1) as usize;
        let mut done = 0;
        while done < n {
            let len = (n - done).min(MAX_SPAN);
            let x0 = (xa + done as i32) as f32;
            shade_span(t, start + done, len, x0, y as f32, ip, state, depth_on, write_depth, color_sum, full_mask);
            done += len;
        }
    }
}

/// Pixels shaded per batch (longer spans are split): small enough that the scratch arrays
/// cost little for tiny triangles, long enough to vectorize.
const MAX_SPAN: usize = 16;

/// Shade the `n` pixels from `start` (rasterizer x = `x0`, row `fy`), structure-of-arrays so
/// each stage is a simple loop the compiler vectorizes.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn shade_span(
    t: &mut BandTarget,
    start: usize,
    n: usize,
    x0: f32,
    fy: f32,
    ip: &crate::interp::Interp,
    state: &FragmentState,
    depth_on: bool,
    write_depth: bool,
    color_sum: bool,
    full_mask: bool,
) {
    let mut xs = [0.0f32; MAX_SPAN];
    for (i, x) in xs[..n].iter_mut().enumerate() {
        *x = x0 + i as f32;
    }
    let xs = &xs[..n];
    // Depth test: a per-pixel pass flag.
    let mut live = [true; MAX_SPAN];
    if depth_on {
        let mut z = [0u32; MAX_SPAN];
        // One loop per depth format, so the conversion is not re-dispatched per pixel.
        match t.depth_bits {
            16 => z[..n].iter_mut().zip(xs).for_each(|(zi, &x)| *zi = depth_to_unorm(ip.at(Z, x, fy), 16)),
            24 => z[..n].iter_mut().zip(xs).for_each(|(zi, &x)| *zi = depth_to_unorm(ip.at(Z, x, fy), 24)),
            bits => z[..n].iter_mut().zip(xs).for_each(|(zi, &x)| *zi = depth_to_unorm(ip.at(Z, x, fy), bits)),
        }
        let stored = &mut t.depth[start..start + n];
        let (z, live_n) = (&z[..n], &mut live[..n]);
        // One loop per function, so the comparison is not re-dispatched per pixel.
        match state.depth_func {
            DepthFunc::Never => live_n.fill(false),
            DepthFunc::Less => depth_pass(z, stored, live_n, |a, b| a < b),
            DepthFunc::Equal => depth_pass(z, stored, live_n, |a, b| a == b),
            DepthFunc::Lequal => depth_pass(z, stored, live_n, |a, b| a <= b),
            DepthFunc::Greater => depth_pass(z, stored, live_n, |a, b| a > b),
            DepthFunc::Notequal => depth_pass(z, stored, live_n, |a, b| a != b),
            DepthFunc::Gequal => depth_pass(z, stored, live_n, |a, b| a >= b),
            DepthFunc::Always => live_n.fill(true),
        }
        if write_depth {
            for i in 0..n {
                if live[i] {
                    stored[i] = z[i];
                }
            }
        }
        if !live[..n].contains(&true) {
            return;
        }
    }
    // Colours, already converted to unorm8, channel-major.
    let mut c8 = [[0u8; MAX_SPAN]; 4];
    match ip.color {
        ColorInterp::Constant => {
            let mut c = [0.0f32; 4];
            c.copy_from_slice(&ip.a0[COLOR..COLOR + 4]);
            if color_sum {
                for ch in 0..3 {
                    c[ch] += ip.a0[COLOR + 4 + ch];
                }
            }
            for ch in 0..4 {
                c8[ch][..n].fill(color_to_unorm8(c[ch]));
            }
        }
        ColorInterp::Perspective => {
            let mut oow = [0.0f32; MAX_SPAN];
            for (o, &x) in oow[..n].iter_mut().zip(xs) {
                *o = 1.0 / ip.at(W, x, fy);
            }
            for ch in 0..4 {
                let mut v = [0.0f32; MAX_SPAN];
                for i in 0..n {
                    v[i] = ip.at(COLOR + ch, xs[i], fy) * oow[i];
                }
                if color_sum && ch < 3 {
                    for i in 0..n {
                        v[i] += ip.at(COLOR + 4 + ch, xs[i], fy) * oow[i];
                    }
                }
                for i in 0..n {
                    c8[ch][i] = color_to_unorm8(v[i]);
                }
            }
        }
    }
    let dst_row = &mut t.color[start..start + n];
    if let Some((sf, df)) = state.blend {
        blend_span(&mut c8, dst_row, sf, df);
    }
    let mask = state.color_mask;
    for i in 0..n {
        if !live[i] {
            continue;
        }
        let out = [c8[0][i], c8[1][i], c8[2][i], c8[3][i]];
        let px = &mut dst_row[i];
        if full_mask {
            *px = out;
        } else {
            for ch in 0..4 {
                if mask[ch] {
                    px[ch] = out[ch];
                }
            }
        }
    }
}

#[inline(always)]
fn depth_pass(z: &[u32], stored: &[u32], live: &mut [bool], pass: impl Fn(u32, u32) -> bool) {
    for ((l, &zi), &si) in live.iter_mut().zip(z).zip(stored) {
        *l = pass(zi, si);
    }
}

/// Blend the span's source colours (channel-major, replaced by the result) with `dst`:
/// the 8-bit arithmetic of [`crate::fragment::blend`], one channel at a time.
#[inline(always)]
fn blend_span(src: &mut [[u8; MAX_SPAN]; 4], dst: &[[u8; 4]], sf: BlendFactor, df: BlendFactor) {
    let n = dst.len();
    let mut d = [[0u8; MAX_SPAN]; 4];
    for (i, px) in dst.iter().enumerate() {
        for ch in 0..4 {
            d[ch][i] = px[ch];
        }
    }
    let (sa, da) = (src[3], d[3]);
    for ch in 0..4 {
        let mut fs = [0u8; MAX_SPAN];
        let mut fd = [0u8; MAX_SPAN];
        blend_factor_span(&mut fs[..n], sf, &src[ch][..n], &d[ch][..n], &sa[..n], &da[..n], ch == 3);
        blend_factor_span(&mut fd[..n], df, &src[ch][..n], &d[ch][..n], &sa[..n], &da[..n], ch == 3);
        for i in 0..n {
            let v = mul_norm8(src[ch][i], fs[i]) as u32 + mul_norm8(d[ch][i], fd[i]) as u32;
            src[ch][i] = v.min(255) as u8;
        }
    }
}

/// The 8-bit blend factor of one channel for every pixel of a span.
#[inline(always)]
fn blend_factor_span(out: &mut [u8], f: BlendFactor, s: &[u8], d: &[u8], sa: &[u8], da: &[u8], alpha: bool) {
    match f {
        BlendFactor::Zero => out.fill(0),
        BlendFactor::One => out.fill(255),
        BlendFactor::SrcColor => out.copy_from_slice(s),
        BlendFactor::OneMinusSrcColor => out.iter_mut().zip(s).for_each(|(o, &x)| *o = 255 - x),
        BlendFactor::DstColor => out.copy_from_slice(d),
        BlendFactor::OneMinusDstColor => out.iter_mut().zip(d).for_each(|(o, &x)| *o = 255 - x),
        BlendFactor::SrcAlpha => out.copy_from_slice(sa),
        BlendFactor::OneMinusSrcAlpha => out.iter_mut().zip(sa).for_each(|(o, &x)| *o = 255 - x),
        BlendFactor::DstAlpha => out.copy_from_slice(da),
        BlendFactor::OneMinusDstAlpha => out.iter_mut().zip(da).for_each(|(o, &x)| *o = 255 - x),
        // §4.1.8: min(As, 1 − Ad) for RGB, 1 for alpha.
        BlendFactor::SrcAlphaSaturate if alpha => out.fill(255),
        BlendFactor::SrcAlphaSaturate => {
            for i in 0..out.len() {
                out[i] = sa[i].min(255 - da[i]);
            }
        }
    }
}

fn intersect(a: Rect, b: Rect) -> Option<Rect> {
    let r = Rect { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) };
    (r.x0 <= r.x1 && r.y0 <= r.y1).then_some(r)
}
