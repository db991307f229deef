//! glLineStipple (§3.4.2) through the Rust API, the pixels worked by hand. Every direction,
//! factor, strip, loop, clipped, wide, perspective and unfilled-polygon case is pinned
//! against Mesa by conformance/programs/line_stipple.c (tile hashes).

use glimmer::{gl, ClearMask, Context};

/// A 32×8 context with a pixel ortho: scales of powers of two, so that window positions are
/// the coordinates given, exactly (with 40 columns, x = 0.5 becomes 0.49999952, and a line's
/// pixel count its rounding).
fn pixel_context() -> Context {
    let mut c = Context::new(32, 8).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_ortho(0.0, 32.0, 0.0, 8.0, -1.0, 1.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.clear(ClearMask::COLOR);
    c.gl_color4f(1.0, 1.0, 1.0, 1.0);
    c
}

/// The lit columns of GL row `y`.
fn lit_columns(c: &mut Context, y: i32) -> Vec<i32> {
    let row = c.framebuffer().read_rgba8(0, y, 32, 1);
    (0..32).filter(|&x| row[4 * x as usize] != 0).collect()
}

fn line(c: &mut Context, mode: u32, points: &[(f32, f32)]) {
    c.gl_begin(mode);
    for &(x, y) in points {
        c.gl_vertex4f(x, y, 0.0, 1.0);
    }
    c.gl_end();
}

#[test]
fn pattern_bits_from_the_low_one() {
    let mut c = pixel_context();
    c.gl_enable(gl::LINE_STIPPLE);
    // 0x00F3 = bits 0, 1, 4–7: pixels 0, 1, 4, 5, 6, 7 of every 16. A 31-pixel line from x =
    // 0.5 to 31.5 along row 2: 31 pixels counted, drawn as the runs 0–2 (t 0 to 2/31), 4–8,
    // 16–18 and 20–24, each run a line from the centre of its first pixel to the centre past
    // its last, which the line rules leave out.
    c.gl_line_stipple(1, 0x00f3);
    line(&mut c, gl::LINES, &[(0.5, 2.5), (31.5, 2.5)]);
    assert_eq!(lit_columns(&mut c, 2), vec![0, 1, 4, 5, 6, 7, 16, 17, 20, 21, 22, 23]);
}

#[test]
fn factor_repeats_each_bit() {
    let mut c = pixel_context();
    c.gl_enable(gl::LINE_STIPPLE);
    // Factor 3, pattern 0b101: bit ⌊i/3⌋: pixels 0–2 on, 3–5 off, 6–8 on, then off to 47.
    c.gl_line_stipple(3, 0b101);
    line(&mut c, gl::LINES, &[(0.5, 2.5), (20.5, 2.5)]);
    assert_eq!(lit_columns(&mut c, 2), vec![0, 1, 2, 6, 7, 8]);
}

#[test]
fn strips_continue_and_independent_lines_restart() {
    // Pattern 0x000F (pixels 0–3 of 16): two 10-pixel lines.
    let mut c = pixel_context();
    c.gl_enable(gl::LINE_STIPPLE);
    c.gl_line_stipple(1, 0x000f);
    // GL_LINES: each starts at pixel 0 of the pattern: columns 0–3 and 20–23.
    line(&mut c, gl::LINES, &[(0.5, 1.5), (10.5, 1.5), (20.5, 1.5), (30.5, 1.5)]);
    assert_eq!(lit_columns(&mut c, 1), vec![0, 1, 2, 3, 20, 21, 22, 23]);
    // A strip: the second segment goes on at count 10 (off until 16), so it draws nothing
    // of its first 6 pixels and is on again at its 7th (count 16): column 16.
    line(&mut c, gl::LINE_STRIP, &[(0.5, 5.5), (10.5, 5.5), (20.5, 5.5)]);
    assert_eq!(lit_columns(&mut c, 5), vec![0, 1, 2, 3, 16, 17, 18, 19]);
}

#[test]
fn disabled_and_state() {
    let mut c = pixel_context();
    c.gl_line_stipple(0, 0x0001); // factor clamped to 1
    assert_eq!(c.get(gl::LINE_STIPPLE_REPEAT).unwrap().as_integers(), vec![1]);
    assert_eq!(c.get(gl::LINE_STIPPLE_PATTERN).unwrap().as_integers(), vec![1]);
    // Not enabled: the whole line.
    line(&mut c, gl::LINES, &[(0.5, 2.5), (10.5, 2.5)]);
    assert_eq!(lit_columns(&mut c, 2), (0..10).collect::<Vec<_>>());
}
