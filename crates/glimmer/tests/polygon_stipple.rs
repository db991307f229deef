//! glPolygonStipple (§3.5.2) through the Rust API: which pixels a pattern keeps, worked by
//! hand. Unpack and pack modes, lit and blended polygons, lists, the attribute groups and the
//! quad decomposition Mesa's stipple stage brings are pinned against Mesa by
//! conformance/programs/polygon_stipple.c.

use glimmer::{gl, ClearMask, Context};

/// A 40×40 context (a height that is not a multiple of 32) with a pixel ortho, black, and
/// the polygon stipple enabled with `pattern` (GL layout: rows bottom first, 4 bytes each,
/// the leftmost pixel in the high bit).
fn stippled(pattern: &[u8; 128]) -> Context {
    let mut c = Context::new(40, 40).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_ortho(0.0, 40.0, 0.0, 40.0, -1.0, 1.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.clear(ClearMask::COLOR);
    c.gl_polygon_stipple(pattern);
    c.gl_enable(gl::POLYGON_STIPPLE);
    c.gl_color4f(1.0, 1.0, 1.0, 1.0);
    c
}

/// The GL window pixels (x, y) whose red channel is set.
fn lit(c: &mut Context) -> Vec<(u32, u32)> {
    let fb = c.framebuffer();
    (0..40).flat_map(|y| (0..40).map(move |x| (x, y))).filter(|&(x, y)| fb.read_rgba8(x as i32, y as i32, 1, 1)[0] != 0).collect()
}

#[test]
fn pattern_is_anchored_at_the_lower_left_corner() {
    // Only row 0's first bit (byte 0's high bit: column 0): a rectangle over the whole window
    // keeps the pixels whose x and y are multiples of 32, counted from the bottom row.
    let mut p = [0u8; 128];
    p[0] = 0x80;
    let mut c = stippled(&p);
    c.gl_rectf(0.0, 0.0, 40.0, 40.0);
    assert_eq!(lit(&mut c), vec![(0, 0), (32, 0), (0, 32), (32, 32)]);
}

#[test]
fn columns_and_rows_of_the_pattern() {
    // Row 1 (GL y ≡ 1 mod 32), byte 2 = 0x01: column 23 (bit 7 − 7 of byte 2 = 16 + 7).
    let mut p = [0u8; 128];
    p[4 + 2] = 0x01;
    let mut c = stippled(&p);
    c.gl_rectf(0.0, 0.0, 40.0, 40.0);
    assert_eq!(lit(&mut c), vec![(23, 1), (23, 33)]);
}

#[test]
fn lines_and_points_are_not_stippled() {
    let mut c = stippled(&[0u8; 128]);
    // A filled rectangle draws nothing; the line along row 5 and the point draw all theirs.
    c.gl_rectf(0.0, 0.0, 40.0, 40.0);
    c.gl_begin(gl::LINES);
    c.gl_vertex4f(0.0, 5.5, 0.0, 1.0);
    c.gl_vertex4f(10.0, 5.5, 0.0, 1.0);
    c.gl_end();
    c.gl_begin(gl::POINTS);
    c.gl_vertex4f(20.5, 20.5, 0.0, 1.0);
    c.gl_end();
    let mut expected: Vec<(u32, u32)> = (0..10).map(|x| (x, 5)).collect();
    expected.push((20, 20));
    assert_eq!(lit(&mut c), expected);
    // Disabled: the rectangle fills the window.
    c.gl_disable(gl::POLYGON_STIPPLE);
    c.gl_rectf(0.0, 0.0, 40.0, 40.0);
    assert_eq!(lit(&mut c).len(), 40 * 40);
}

#[test]
fn pattern_reads_back_and_is_saved_by_its_group() {
    let mut p = [0u8; 128];
    p[0] = 0xA5;
    p[127] = 0x3C;
    let mut c = stippled(&p);
    assert_eq!(c.polygon_stipple(), Some(p));
    c.gl_push_attrib(gl::POLYGON_STIPPLE_BIT);
    c.gl_polygon_stipple(&[0xff; 128]);
    c.gl_pop_attrib();
    assert_eq!(c.polygon_stipple(), Some(p));
}
