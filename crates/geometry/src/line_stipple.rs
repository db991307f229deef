//! The line stipple (§3.4.2) as Mesa 22.3 applies it: llvmpipe leaves it to its draw module's
//! stipple stage (draw_pipe_stipple.c), which runs after clipping and splits each line into
//! its "on" segments, each drawn as a line of its own.
//!
//! For a line from window position a to b the stage counts `⌈max(|Δx|, |Δy|)⌉` pixels (the
//! length in float, NaN and infinity counting 0); pixel i is on when bit
//! `⌊(s + i)/factor⌋ mod 16` of the pattern is set, s being the counter, which goes on from
//! line to line and starts at 0 with each primitive (each line of GL_LINES, each strip or
//! loop; clipped lines start where the clipper cut them). A run of on pixels from i to j
//! becomes the line between a + (i/len)·(b − a) and a + (j/len)·(b − a) (the first run of a
//! line that starts on begins at a itself, the last run ends at b), every attribute (window position with its 1/w, colours, fog coordinate)
//! interpolated in screen space as `a + t·(b − a)`; llvmpipe's line setup then draws each
//! segment with the usual rules.

use std::cell::Cell;

use glimmer_raster::RasterVertex;
use glam::Vec4;

use crate::sink::DrawSink;

/// glLineStipple's repeat factor (1 to 256) and 16-bit pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStipple {
    pub factor: i32,
    pub pattern: u16,
}

impl LineStipple {
    /// Whether pixel `counter` of the stipple sequence is drawn.
    fn on(&self, counter: i32) -> bool {
        self.pattern >> ((counter / self.factor) & 0xf) & 1 != 0
    }

    /// Draw line `v` (width `width`) into `sink` as its on segments, continuing the
    /// stipple sequence at `counter` (which it advances by the line's pixel count).
    pub(crate) fn line<D: DrawSink>(&self, v: [RasterVertex; 2], width: f32, counter: &Cell<i32>, sink: &mut D) {
        let (a, b) = (v[0].position, v[1].position);
        let dx = if a.x > b.x { a.x - b.x } else { b.x - a.x };
        let dy = if a.y > b.y { a.y - b.y } else { b.y - a.y };
        let length = if dx > dy { dx } else { dy };
        let pixels = if length.is_finite() { length.ceil() as i32 } else { 0 };
        // Mesa keeps an end as it is at t = 0 and t = 1 (a + 1·(b − a) may round away from b).
        let at = |t: f32| if t > 0.0 && t < 1.0 { interpolate(&v, t) } else if t >= 1.0 { v[1] } else { v[0] };
        let s = counter.get();
        let (mut start, mut state) = (0.0f32, false);
        for i in 0..pixels {
            let on = self.on(s.wrapping_add(i));
            if on != state {
                if !state {
                    start = i as f32;
                } else if start != i as f32 {
                    sink.line([at(start / length), at(i as f32 / length)], width);
                }
                state = on;
            }
        }
        if state && start < length {
            sink.line([at(start / length), at(1.0)], width);
        }
        counter.set(s.wrapping_add(pixels));
    }
}

/// The vertex at `t` along line `v`: each attribute `a + t·(b − a)`, in single precision.
fn interpolate(v: &[RasterVertex; 2], t: f32) -> RasterVertex {
    let lerp = |a: Vec4, b: Vec4| {
        let (a, b) = (a.to_array(), b.to_array());
        Vec4::from_array(std::array::from_fn(|i| a[i] + t * (b[i] - a[i])))
    };
    RasterVertex {
        position: lerp(v[0].position, v[1].position),
        primary: lerp(v[0].primary, v[1].primary),
        secondary: lerp(v[0].secondary, v[1].secondary),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Records the lines it is given.
    struct Lines(Vec<[RasterVertex; 2]>);

    impl DrawSink for Lines {
        fn triangle(&mut self, _: [RasterVertex; 3]) {}
        fn line(&mut self, v: [RasterVertex; 2], _: f32) {
            self.0.push(v);
        }
        fn point(&mut self, _: RasterVertex, _: f32) {}
    }

    fn vertex(x: f32, y: f32, red: f32) -> RasterVertex {
        RasterVertex { position: Vec4::new(x, y, 0.5, 1.0), primary: Vec4::new(red, 0.0, 0.0, 1.0), secondary: Vec4::ZERO }
    }

    /// Pattern 0x00FF, factor 2: pixels 0–15 on, 16–31 off. A line 20 pixels long (from
    /// x = 0.5 to 20.5) gives one segment, t from 0 to 16/20: to x = 0.5 + 0.8·20 = 16.5,
    /// red 0.8 of the way from 0 to 1; the counter ends at 20.
    #[test]
    fn one_run_then_off() {
        let stipple = LineStipple { factor: 2, pattern: 0x00ff };
        let counter = Cell::new(0);
        let mut out = Lines(Vec::new());
        stipple.line([vertex(0.5, 3.5, 0.0), vertex(20.5, 3.5, 1.0)], 1.0, &counter, &mut out);
        assert_eq!(out.0.len(), 1);
        let [a, b] = out.0[0];
        assert_eq!(a.position.x, 0.5);
        let t = 16.0f32 / 20.0;
        assert_eq!(b.position.x, 0.5 + t * (20.5 - 0.5));
        assert_eq!(b.primary.x, t);
        assert_eq!(counter.get(), 20);
    }

    /// The counter goes on from line to line: a second line starting at count 20 (bit 10 of
    /// 0x00FF, off) is off for its first 12 pixels, then on from pixel 12 (count 32: bit 0).
    #[test]
    fn counter_continues() {
        let stipple = LineStipple { factor: 2, pattern: 0x00ff };
        let counter = Cell::new(20);
        let mut out = Lines(Vec::new());
        stipple.line([vertex(0.0, 0.0, 0.0), vertex(0.0, 16.0, 0.0)], 1.0, &counter, &mut out);
        assert_eq!(out.0.len(), 1);
        assert_eq!(out.0[0][0].position.y, 12.0 / 16.0 * 16.0);
        assert_eq!(out.0[0][1].position.y, 16.0);
        assert_eq!(counter.get(), 36);
    }

    /// Pattern 0xAAAA (every other pixel), factor 1, over 5.5 pixels (6 counted): on at
    /// pixels 1, 3, 5; the last run ends at the line's end.
    #[test]
    fn alternate_pixels_and_the_last_run() {
        let stipple = LineStipple { factor: 1, pattern: 0xaaaa };
        let counter = Cell::new(0);
        let mut out = Lines(Vec::new());
        stipple.line([vertex(0.0, 0.0, 0.0), vertex(5.5, 0.0, 0.0)], 1.0, &counter, &mut out);
        let xs: Vec<(f32, f32)> = out.0.iter().map(|l| (l[0].position.x, l[1].position.x)).collect();
        let at = |i: f32| 0.0 + i / 5.5 * (5.5 - 0.0);
        assert_eq!(xs, vec![(at(1.0), at(2.0)), (at(3.0), at(4.0)), (at(5.0), 5.5)]);
    }
}
