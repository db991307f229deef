//! glScissor and GL_SCISSOR_TEST (§4.1.2) at the Context level: the box, its errors, its
//! attribute groups, display lists, and that clears (§4.2.3) and drawing touch exactly it.

use glimmer::{gl, Context, GlError};

const W: u32 = 150;
const H: u32 = 100;

/// Every pixel is `inside` within the GL-window box [x0, x1) × [y0, y1), `outside` elsewhere.
fn assert_box(c: &mut Context, (x0, y0, x1, y1): (u32, u32, u32, u32), inside: [u8; 4], outside: [u8; 4]) {
    let fb = c.framebuffer();
    for y in 0..H {
        for x in 0..W {
            let want = if (x0..x1).contains(&x) && (y0..y1).contains(&y) { inside } else { outside };
            assert_eq!(fb.pixel(x, y), want, "pixel ({x}, {y})");
        }
    }
}

fn scissor_box(c: &mut Context) -> Vec<i32> {
    c.get(gl::SCISSOR_BOX).unwrap().as_integers()
}

#[test]
fn initial_box_is_the_window_and_survives_resize() {
    let mut c = Context::new(W, H).unwrap();
    assert_eq!(scissor_box(&mut c), vec![0, 0, 150, 100]);
    assert!(!c.gl_is_enabled(gl::SCISSOR_TEST));
    // Mesa llvmpipe: OSMesaMakeCurrent on a 150×120 buffer after a 100×60 one keeps 0 0 100 60.
    c.resize(40, 30).unwrap();
    assert_eq!(scissor_box(&mut c), vec![0, 0, 150, 100]);
}

#[test]
fn negative_size_is_invalid_value_and_changes_nothing() {
    let mut c = Context::new(W, H).unwrap();
    c.gl_scissor(1, 2, -1, 3);
    assert_eq!(c.get_error(), Some(GlError::InvalidValue));
    c.gl_scissor(1, 2, 3, -1);
    assert_eq!(c.get_error(), Some(GlError::InvalidValue));
    assert_eq!(scissor_box(&mut c), vec![0, 0, 150, 100]);
    // Negative positions and sizes beyond the window are stored as given (Mesa likewise).
    c.gl_scissor(-5, -7, 1000, 3000);
    assert_eq!(c.get_error(), None);
    assert_eq!(scissor_box(&mut c), vec![-5, -7, 1000, 3000]);
    // §2.6.3: not between Begin and End.
    c.gl_begin(gl::TRIANGLES);
    c.gl_scissor(0, 0, 1, 1);
    c.gl_end();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    assert_eq!(scissor_box(&mut c), vec![-5, -7, 1000, 3000]);
}

#[test]
fn push_pop_scissor_bit_and_enable_bit() {
    let mut c = Context::new(W, H).unwrap();
    c.gl_scissor(1, 2, 3, 4);
    c.gl_push_attrib(gl::SCISSOR_BIT);
    c.gl_scissor(5, 6, 7, 8);
    c.gl_enable(gl::SCISSOR_TEST);
    c.gl_pop_attrib();
    // SCISSOR_BIT holds both the box and the enable.
    assert_eq!(scissor_box(&mut c), vec![1, 2, 3, 4]);
    assert!(!c.gl_is_enabled(gl::SCISSOR_TEST));

    // ENABLE_BIT holds the enable only; MULTISAMPLE (inert, initially on) is restored too.
    c.gl_push_attrib(gl::ENABLE_BIT);
    c.gl_enable(gl::SCISSOR_TEST);
    c.gl_disable(gl::MULTISAMPLE);
    c.gl_scissor(9, 9, 9, 9);
    c.gl_pop_attrib();
    assert!(!c.gl_is_enabled(gl::SCISSOR_TEST));
    assert!(c.gl_is_enabled(gl::MULTISAMPLE));
    assert_eq!(scissor_box(&mut c), vec![9, 9, 9, 9]);

    // Other groups leave it alone.
    c.gl_push_attrib(gl::VIEWPORT_BIT | gl::COLOR_BUFFER_BIT);
    c.gl_scissor(1, 1, 1, 1);
    c.gl_pop_attrib();
    assert_eq!(scissor_box(&mut c), vec![1, 1, 1, 1]);
    assert_eq!(c.get_error(), None);
}

#[test]
fn scissored_clear_and_draw_touch_exactly_the_box() {
    let mut c = Context::new(W, H).unwrap();
    c.gl_clear_color(0.0, 0.0, 0.0, 1.0);
    c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    // Box x 37..37+70 = 107, y 20..20+50 = 70, across the 64-pixel tile edges.
    c.gl_scissor(37, 20, 70, 50);
    c.gl_enable(gl::SCISSOR_TEST);
    c.gl_clear_color(0.2, 0.6, 1.0, 1.0); // → 51, 153, 255
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    assert_box(&mut c, (37, 20, 107, 70), [51, 153, 255, 255], [0, 0, 0, 255]);

    // A rectangle over the whole window (identity matrices: NDC −1..1) fills only the box.
    c.gl_clear_color(0.0, 0.0, 0.0, 1.0);
    c.gl_disable(gl::SCISSOR_TEST);
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    c.gl_enable(gl::SCISSOR_TEST);
    c.gl_scissor(-10, 80, 30, 500); // keeps x 0..20, y 80..100
    c.gl_color4f(1.0, 1.0, 1.0, 1.0);
    c.gl_rectf(-1.0, -1.0, 1.0, 1.0);
    assert_box(&mut c, (0, 80, 20, 100), [255; 4], [0, 0, 0, 255]);

    // Disabled again: the whole window.
    c.gl_disable(gl::SCISSOR_TEST);
    c.gl_rectf(-1.0, -1.0, 1.0, 1.0);
    assert_box(&mut c, (0, 0, W, H), [255; 4], [0; 4]);
}

#[test]
fn scissor_in_a_display_list() {
    let mut c = Context::new(W, H).unwrap();
    c.gl_clear_color(0.0, 0.0, 0.0, 1.0);
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    let list = c.gl_gen_lists(1);
    c.gl_new_list(list, gl::COMPILE);
    c.gl_scissor(100, 0, 50, 10);
    c.gl_enable(gl::SCISSOR_TEST);
    c.gl_end_list();
    // Compiled only: nothing changed yet.
    assert_eq!(scissor_box(&mut c), vec![0, 0, 150, 100]);
    assert!(!c.gl_is_enabled(gl::SCISSOR_TEST));
    c.gl_call_list(list);
    assert_eq!(scissor_box(&mut c), vec![100, 0, 50, 10]);
    c.gl_clear_color(1.0, 1.0, 1.0, 1.0);
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    assert_box(&mut c, (100, 0, 150, 10), [255; 4], [0, 0, 0, 255]);
    assert_eq!(c.get_error(), None);
}
