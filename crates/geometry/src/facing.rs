//! Which face of a polygon is toward the viewer (§2.14.1 eq. 2.6, §3.5.1).

use glam::Vec4;
use glimmer_state::{Face, FrontFace};

/// Twice the signed area of a triangle, positive for counter-clockwise in GL window
/// coordinates (y up), from window positions in rasterizer orientation (y down, as
/// [`crate::Viewport::to_window`] makes them).
///
/// Mesa's draw module computes det = e.x·f.y − e.y·f.x from the edges e = v0 − v2,
/// f = v1 − v2 of its y-down window positions (draw_pipe_cull.c), where det < 0 means
/// counter-clockwise. We compute the same det on the same coordinates and negate it
/// (exact), so that the sign agrees with Mesa's to the last bit.
#[inline]
pub fn signed_area2(v0: Vec4, v1: Vec4, v2: Vec4) -> f32 {
    let (ex, ey) = (v0.x - v2.x, v0.y - v2.y);
    let (fx, fy) = (v1.x - v2.x, v1.y - v2.y);
    let det_y_down = ex * fy - ey * fx;
    -det_y_down
}

/// The face of a triangle with doubled area `area2`, or None for a zero-area (or NaN)
/// triangle, whose treatment is split (see [`ZeroArea`]).
#[inline]
pub fn facing(area2: f32, front_face: FrontFace) -> Option<Face> {
    if area2 != 0.0 && !area2.is_nan() {
        let ccw = area2 > 0.0;
        Some(if ccw == (front_face == FrontFace::Ccw) {
            Face::Front
        } else {
            Face::Back
        })
    } else {
        None
    }
}

/// Is a polygon of `face` removed by glCullFace(`cull`) (None = CULL_FACE disabled)?
#[inline]
pub fn is_culled(face: Face, cull: Option<Face>) -> bool {
    match cull {
        None => false,
        Some(c) => match face {
            Face::Front => c.includes_front(),
            _ => c.includes_back(),
        },
    }
}

/// How Mesa llvmpipe (22.3, measured with OSMesa) treats a zero-area triangle. It covers no
/// pixel when filled, but in LINE and POINT mode its edges and vertices are drawn, and three
/// different answers to "which face is it" are used:
/// - culling treats it as back-facing, as §2.14.1 does (a = 0 is not > 0);
/// - the polygon mode is that of a clockwise triangle (the draw module's unfilled stage tests
///   det ≥ 0 in its y-down window): the back mode under FrontFace(CCW), the front mode under
///   FrontFace(CW), after the state tracker's culled-face simplification;
/// - two-sided colour selection takes the front colours.
pub struct ZeroArea;

impl ZeroArea {
    /// The face whose polygon mode a zero-area triangle uses.
    pub fn mode_face(front_face: FrontFace) -> Face {
        match front_face {
            FrontFace::Ccw => Face::Back,
            FrontFace::Cw => Face::Front,
        }
    }
    /// The face culling sees.
    pub const CULL_FACE: Face = Face::Back;
    /// The face whose colours it takes.
    pub const COLOR_FACE: Face = Face::Front;
}
