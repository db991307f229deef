//! glPolygonOffset (§3.5.5) through the Rust API: its state (defaults, queries, the polygon
//! attribute group, display lists) and what it is for, a decal over a coplanar quad. The
//! offset's arithmetic is pinned bit for bit against Mesa by conformance/programs/polygon_offset.c
//! and crates/raster's setup tests.

use glimmer::{gl, Context, StateValue};

fn floats(c: &mut Context, pname: u32) -> f64 {
    match c.get_state(pname) {
        Ok(StateValue::Floats(v)) => v[0],
        other => panic!("{pname:#x}: {other:?}"),
    }
}

#[test]
fn polygon_offset_state_is_kept_pushed_and_compiled() {
    let mut c = Context::new(8, 8).unwrap();
    assert_eq!((floats(&mut c, gl::POLYGON_OFFSET_FACTOR), floats(&mut c, gl::POLYGON_OFFSET_UNITS)), (0.0, 0.0));
    assert!(!c.gl_is_enabled(gl::POLYGON_OFFSET_FILL));
    c.gl_polygon_offset(1.5, -2.0);
    c.gl_enable(gl::POLYGON_OFFSET_FILL);
    c.gl_push_attrib(gl::POLYGON_BIT);
    c.gl_polygon_offset(-3.0, 4.0);
    c.gl_disable(gl::POLYGON_OFFSET_FILL);
    assert_eq!(floats(&mut c, gl::POLYGON_OFFSET_FACTOR), -3.0);
    c.gl_pop_attrib();
    // Table 6.12: the polygon group holds the factor, the units and the offset enables.
    assert_eq!((floats(&mut c, gl::POLYGON_OFFSET_FACTOR), floats(&mut c, gl::POLYGON_OFFSET_UNITS)), (1.5, -2.0));
    assert!(c.gl_is_enabled(gl::POLYGON_OFFSET_FILL));
    // Compiled, not executed, then executed by the call.
    c.gl_new_list(1, gl::COMPILE);
    c.gl_polygon_offset(0.25, 8.0);
    c.gl_end_list();
    assert_eq!(floats(&mut c, gl::POLYGON_OFFSET_FACTOR), 1.5);
    c.gl_call_list(1);
    assert_eq!((floats(&mut c, gl::POLYGON_OFFSET_FACTOR), floats(&mut c, gl::POLYGON_OFFSET_UNITS)), (0.25, 8.0));
    assert_eq!(c.gl_get_error(), 0);
}

/// A green quad drawn over a coplanar red one with GL_LESS: every depth equal, so none of its
/// fragments passes; with glPolygonOffset(0, −1) each of its depths is one unit nearer
/// (units × 2/(2^24 − 1) ≈ 1.19e-7 in window depth, ~2 units of the 24-bit buffer) and all of
/// them pass.
#[test]
fn an_offset_decal_wins_over_its_coplanar_base() {
    let draw = |offset: bool| {
        let mut c = Context::new(16, 16).unwrap();
        c.gl_enable(gl::DEPTH_TEST);
        c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.gl_color4f(1.0, 0.0, 0.0, 1.0);
        c.gl_rectf(-0.5, -0.5, 0.5, 0.5);
        if offset {
            c.gl_enable(gl::POLYGON_OFFSET_FILL);
            c.gl_polygon_offset(0.0, -1.0);
        }
        c.gl_color4f(0.0, 1.0, 0.0, 1.0);
        c.gl_rectf(-0.5, -0.5, 0.5, 0.5);
        c.framebuffer().read_rgba8(0, 0, 16, 16)
    };
    let count = |img: &[u8], px: [u8; 4]| img.chunks_exact(4).filter(|p| *p == px).count();
    // The quad covers pixels 4..12 in x and y: 64 pixels.
    let (plain, offset) = (draw(false), draw(true));
    assert_eq!((count(&plain, [255, 0, 0, 255]), count(&plain, [0, 255, 0, 255])), (64, 0));
    assert_eq!((count(&offset, [255, 0, 0, 255]), count(&offset, [0, 255, 0, 255])), (0, 64));
}
