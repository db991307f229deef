//! Commands as the scene hands them to setup: only what setup reads, so that a triangle's
//! command is ~110 bytes (kept in registers and on the stack, moved without memcpy calls).

use crate::interp::needs_secondary_planes;
use crate::fragment::pack_color;
use crate::setup_tri::constant_color;
use crate::{Fog, FragmentState, RasterVertex, ScissorBox};
use glam::Vec4;

/// A vertex as setup reads it: position and primary colour (the secondary colour, when
/// setup needs it, travels in a [`Command::Secondary`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct SetupVertex {
    pub position: Vec4,
    pub primary: Vec4,
}

impl From<&RasterVertex> for SetupVertex {
    #[inline(always)]
    fn from(v: &RasterVertex) -> Self {
        SetupVertex { position: v.position, primary: v.primary }
    }
}

#[derive(Clone, Copy, Debug)]
pub(crate) enum Command {
    Clear { color: Option<[f32; 4]>, depth: Option<f64>, color_mask: [bool; 4], scissor: Option<ScissorBox> },
    /// `color`: the packed colour of a flat-shaded triangle. `secondary`: a
    /// [`Command::Secondary`] follows.
    Triangle { state: u32, v: [SetupVertex; 3], color: u32, secondary: bool },
    Line { state: u32, v: [SetupVertex; 2], width: f32, color: u32, secondary: bool },
    /// The secondary colour's RGB and the fog coordinate at the vertices of the primitive
    /// just before (a line uses the first two), for its secondary-colour planes.
    Secondary { s: [[f32; 4]; 3] },
}

/// Whether primitive `v` (a line's or a triangle's vertices) drawn with `st` needs its
/// secondary-colour planes (a [`Command::Secondary`] after it): with colour sum, smooth
/// shading and a secondary colour that is not zero at some vertex; and always with fog,
/// whose coordinate is their fourth channel.
#[inline(always)]
pub(crate) fn needs_secondary<const N: usize>(st: &FragmentState, v: &[RasterVertex; N]) -> bool {
    st.fog.is_some() || (st.color_sum && !st.flat && needs_secondary_planes(v))
}

/// The packed colour of primitive `v` (a line's or a triangle's vertices) drawn flat-shaded
/// with `st` (else 0): its provoking vertex's, the last one (GL's default convention, as
/// llvmpipe's flatshade_first = false).
#[inline(always)]
pub(crate) fn flat_color<const N: usize>(st: &FragmentState, v: &[RasterVertex; N]) -> u32 {
    if st.flat { constant_color(&v[N - 1], st.color_sum) } else { 0 }
}

/// The packed colour of point `v`. Flat-shaded, llvmpipe gives the colours constant
/// coefficients (lp_setup_point.c constant_coef): the vertex's colour as it is. Smooth-shaded,
/// colours are perspective inputs, and a point's coefficient is the colour premultiplied by
/// the vertex's 1/w (point_persp_coeff: a0 = c·oow, no slopes), which the fragment shader
/// multiplies by 1/(its interpolated oow), as for triangles: `(c·oow)·(1/oow)` in f32, not
/// always `c` (colour 0.1 at w = 4.6 becomes 0.099999994, unorm8 25, not 26). With colour sum
/// the secondary colour's term is formed the same way and added after
/// (`(p·oow)·w + (s·oow)·w`, as the span shader sums its planes).
///
/// With `fog`, the fog coordinate (the secondary colour's w) is a perspective input too,
/// `(c·oow)·w`, and the colour is fogged with its factor (§3.10) before it is packed.
#[inline(always)]
pub(crate) fn point_color(v: &RasterVertex, color_sum: bool, flat: bool, fog: Option<&Fog>) -> u32 {
    if flat && fog.is_none() {
        return constant_color(v, color_sum);
    }
    let oow = v.position.w;
    let w = 1.0 / oow;
    let perspective = |x: f32| (x * oow) * w;
    let mut c = if flat { v.primary.to_array() } else { v.primary.to_array().map(perspective) };
    if color_sum {
        let s = v.secondary.to_array();
        for ch in 0..3 {
            c[ch] += if flat { s[ch] } else { perspective(s[ch]) };
        }
    }
    if let Some(fog) = fog {
        let f = fog.factor(perspective(v.secondary.w));
        for ch in 0..3 {
            c[ch] = fog.blend(f, ch, c[ch]);
        }
    }
    pack_color(c)
}

/// The secondary colour's RGB of `v` as the colour sum adds it (zero without colour sum:
/// then only the fog coordinate is planed), and its fog coordinate.
#[inline(always)]
fn secondary_rgb(st: &FragmentState, v: &RasterVertex) -> [f32; 4] {
    let s = if st.color_sum { v.secondary } else { Vec4::ZERO };
    [s.x, s.y, s.z, v.secondary.w]
}

impl Command {
    /// A triangle drawn with `st` (index `state`), and the secondary-colour command to store
    /// after it, if it needs one.
    #[inline(always)]
    pub(crate) fn triangle(st: &FragmentState, state: u32, v: &[RasterVertex; 3]) -> (Command, Option<Command>) {
        let secondary = needs_secondary(st, v);
        let color = flat_color(st, v);
        let cmd = Command::Triangle { state, v: [(&v[0]).into(), (&v[1]).into(), (&v[2]).into()], color, secondary };
        (cmd, secondary.then(|| Command::Secondary { s: [secondary_rgb(st, &v[0]), secondary_rgb(st, &v[1]), secondary_rgb(st, &v[2])] }))
    }

    /// A line drawn with `st` (index `state`), and its secondary-colour command if needed.
    #[inline(always)]
    pub(crate) fn line(st: &FragmentState, state: u32, v: &[RasterVertex; 2], width: f32) -> (Command, Option<Command>) {
        let secondary = needs_secondary(st, v);
        let color = flat_color(st, v);
        let cmd = Command::Line { state, v: [(&v[0]).into(), (&v[1]).into()], width, color, secondary };
        (cmd, secondary.then(|| Command::Secondary { s: [secondary_rgb(st, &v[0]), secondary_rgb(st, &v[1]), [0.0; 4]] }))
    }
}

#[cfg(test)]
mod tests {
    use super::point_color;
    use crate::RasterVertex;
    use glam::Vec4;

    fn point(w_clip: f32, primary: Vec4, secondary: Vec4) -> RasterVertex {
        RasterVertex { position: Vec4::new(10.5, 10.5, 0.5, 1.0 / w_clip), primary, secondary }
    }

    /// Blue 0.1 at w_clip = 3.4: (0.1·(1/3.4))·3.4 = 0.099999994 in f32, which llvmpipe writes
    /// as 25 (0.1 itself is 25.50000038 → 26). Flat shading and w = 1 keep the colour as it is.
    #[test]
    fn smooth_point_colour_goes_through_the_perspective_divide() {
        let c = Vec4::new(1.0, 0.0, 0.1, 1.0);
        let v = point(3.4, c, Vec4::ZERO);
        assert_eq!((0.1f32 * (1.0 / 3.4f32)) * 3.4f32, 0.099999994);
        assert_eq!(point_color(&v, false, false, None).to_le_bytes(), [255, 0, 25, 255]);
        assert_eq!(point_color(&v, false, true, None).to_le_bytes(), [255, 0, 26, 255]);
        assert_eq!(point_color(&point(1.0, c, Vec4::ZERO), false, false, None).to_le_bytes(), [255, 0, 26, 255]);
    }

    /// With colour sum each colour's term goes through the divide, then they add: blue
    /// 0.05 + 0.05 at w_clip = 3.4 is 0.099999994 (25; the plain sum 0.1 would be 26), and
    /// 0.09 + 0.01 is 0.1 (26; dividing the sum 0.099999994 instead would give 25).
    #[test]
    fn smooth_point_colour_sum_adds_two_perspective_terms() {
        let blue = |p: f32, s: f32| {
            let v = point(3.4, Vec4::new(0.0, 0.0, p, 1.0), Vec4::new(0.0, 0.0, s, 0.0));
            point_color(&v, true, false, None).to_le_bytes()[2]
        };
        assert_eq!(blue(0.05, 0.05), 25);
        assert_eq!(blue(0.09, 0.01), 26);
    }
}
