//! Commands as the scene hands them to setup: only what setup reads, so that a triangle's
//! command is ~110 bytes (kept in registers and on the stack, moved without memcpy calls).

use crate::interp::needs_secondary_planes;
use crate::setup_tri::constant_color;
use crate::{FragmentState, RasterVertex, ScissorBox};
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
    /// `color`: the point's packed colour.
    Point { state: u32, v: SetupVertex, size: f32, color: u32 },
    /// The secondary colour's RGB at the vertices of the primitive just before (a line
    /// uses the first two), for its secondary-colour planes.
    Secondary { s: [[f32; 3]; 3] },
}

/// Whether triangle `v` drawn with `st` needs its secondary-colour planes (a
/// [`Command::Secondary`] after it): with colour sum, smooth shading and a secondary colour
/// that is not zero at some vertex.
#[inline(always)]
pub(crate) fn triangle_needs_secondary(st: &FragmentState, v: &[RasterVertex; 3]) -> bool {
    st.color_sum && !st.flat && needs_secondary_planes(v)
}

/// The packed colour of triangle `v` drawn flat-shaded with `st` (else 0): its provoking
/// vertex's, the last one (GL's default convention, as llvmpipe's flatshade_first = false).
#[inline(always)]
pub(crate) fn triangle_flat_color(st: &FragmentState, v: &[RasterVertex; 3]) -> u32 {
    if st.flat { constant_color(&v[2], st.color_sum) } else { 0 }
}

/// The secondary colour's RGB of `v`.
#[inline(always)]
fn secondary_rgb(v: &RasterVertex) -> [f32; 3] {
    [v.secondary.x, v.secondary.y, v.secondary.z]
}

impl Command {
    /// A triangle drawn with `st` (index `state`), and the secondary-colour command to store
    /// after it, if it needs one.
    #[inline(always)]
    pub(crate) fn triangle(st: &FragmentState, state: u32, v: &[RasterVertex; 3]) -> (Command, Option<Command>) {
        let secondary = triangle_needs_secondary(st, v);
        let color = triangle_flat_color(st, v);
        let cmd = Command::Triangle { state, v: [(&v[0]).into(), (&v[1]).into(), (&v[2]).into()], color, secondary };
        (cmd, secondary.then(|| Command::Secondary { s: [secondary_rgb(&v[0]), secondary_rgb(&v[1]), secondary_rgb(&v[2])] }))
    }

    /// A line drawn with `st` (index `state`), and its secondary-colour command if needed.
    #[inline(always)]
    pub(crate) fn line(st: &FragmentState, state: u32, v: &[RasterVertex; 2], width: f32) -> (Command, Option<Command>) {
        let secondary = st.color_sum && !st.flat && needs_secondary_planes(v);
        // Provoking vertex of a line: the second (GL's last-vertex convention).
        let color = if st.flat { constant_color(&v[1], st.color_sum) } else { 0 };
        let cmd = Command::Line { state, v: [(&v[0]).into(), (&v[1]).into()], width, color, secondary };
        (cmd, secondary.then(|| Command::Secondary { s: [secondary_rgb(&v[0]), secondary_rgb(&v[1]), [0.0; 3]] }))
    }

    /// A point drawn with `st` (index `state`): constant colour (llvmpipe's constant_coef).
    #[inline(always)]
    pub(crate) fn point(st: &FragmentState, state: u32, v: &RasterVertex, size: f32) -> Command {
        Command::Point { state, v: v.into(), size, color: constant_color(v, st.color_sum) }
    }
}
