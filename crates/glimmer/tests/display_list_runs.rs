//! Display lists keep glBegin/glNormal/glVertex/glEnd runs as vertex arrays (`vertex_run.rs`):
//! calling such a list must do exactly what the calls it holds do when issued one by one —
//! same image, same errors, same current normal afterwards — including the awkward cases
//! (vertices before the first glNormal of a run, a list called between glBegin and glEnd, an
//! invalid primitive mode in the list).

use glimmer::{Context, StateValue, gl};

/// The calls under test, issued on `c`.
fn calls(c: &mut Context, k: f32) {
    // A quad strip whose first two vertices come before any glNormal: they take the current
    // normal at call time.
    c.gl_begin(gl::QUAD_STRIP);
    for i in 0..=8 {
        let x = -0.9 + 0.2 * i as f32;
        if i > 0 {
            c.gl_normal3f(0.3 * (x + k), 0.2, 1.0);
        }
        c.gl_vertex4f(x, -0.8, -0.1 * k, 1.0);
        c.gl_vertex4f(x, -0.2, 0.1 * k, 1.0);
    }
    c.gl_normal3f(-0.4, 0.7, 0.6);
    c.gl_end();
    // A polygon without any normal: every vertex takes the current one.
    c.gl_begin(gl::POLYGON);
    for i in 0..6 {
        let a = i as f32 * std::f32::consts::TAU / 6.0;
        c.gl_vertex4f(0.4 + 0.3 * a.cos(), 0.5 + 0.3 * a.sin(), 0.0, 1.0);
    }
    c.gl_end();
    // Triangles with a normal per vertex.
    c.gl_begin(gl::TRIANGLES);
    for t in 0..4 {
        let y = 0.1 + 0.15 * t as f32;
        c.gl_normal3f(0.0, 0.0, 1.0);
        c.gl_vertex4f(-0.9, y, 0.0, 1.0);
        c.gl_normal3f(0.5, 0.0, 1.0);
        c.gl_vertex4f(-0.5, y, 0.0, 1.0);
        c.gl_normal3f(0.0, 0.5 * k, 1.0);
        c.gl_vertex4f(-0.7, y + 0.12, 0.0, 1.0);
    }
    c.gl_end();
    // A mesh as GL_TRIANGLES: every grid vertex repeats, with the same normal each time (the
    // list keeps it once and draws through indices).
    c.gl_begin(gl::TRIANGLES);
    let grid = |c: &mut Context, i: usize, j: usize| {
        let (x, y) = (0.1 + 0.2 * i as f32, -0.9 + 0.15 * j as f32);
        c.gl_normal3f(0.4 * (x - 0.4) * k, 0.3 * y, 1.0);
        c.gl_vertex4f(x, y, 0.05 * (i + j) as f32 * k, 1.0);
    };
    for j in 0..3 {
        for i in 0..3 {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                grid(c, i + di, j + dj);
            }
        }
    }
    c.gl_end();
    // Repeated vertices that take the current normal (no glNormal in the run).
    c.gl_begin(gl::TRIANGLES);
    for (x, y) in [(0.6, 0.6), (0.9, 0.6), (0.9, 0.9), (0.6, 0.6), (0.9, 0.9), (0.6, 0.9)] {
        c.gl_vertex4f(x, y - 0.05 * k, 0.0, 1.0);
    }
    c.gl_end();
}

fn lit_context() -> Context {
    let mut c = Context::new(64, 64).unwrap();
    c.gl_enable(gl::LIGHTING);
    c.gl_enable(gl::LIGHT0);
    c.gl_enable(gl::NORMALIZE);
    c.gl_enable(gl::COLOR_MATERIAL);
    c.gl_lightfv(gl::LIGHT0, gl::POSITION, &[0.5, 0.8, 1.0, 0.0]);
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    c
}

fn current_normal(c: &Context) -> Vec<f64> {
    match c.get_state(gl::CURRENT_NORMAL) {
        Ok(StateValue::Normalized(v)) => v,
        other => panic!("CURRENT_NORMAL: {other:?}"),
    }
}

/// Draw with `draw` twice under two current normals and colours, returning image, errors
/// and the current normal after each.
fn frame(draw: &mut dyn FnMut(&mut Context, f32)) -> (Vec<u8>, Vec<u32>, Vec<Vec<f64>>) {
    let mut c = lit_context();
    let mut errors = Vec::new();
    let mut normals = Vec::new();
    for (k, color) in [(1.0f32, [0.9, 0.3, 0.2, 1.0]), (-1.0, [0.2, 0.8, 0.4, 1.0])] {
        c.gl_normal3f(0.2 * k, -0.3, 1.0);
        c.gl_color4f(color[0], color[1], color[2], color[3]);
        c.gl_push_matrix();
        c.gl_translatef(0.05 * k, 0.0, 0.0);
        draw(&mut c, k);
        c.gl_pop_matrix();
        errors.push(c.get_error_code());
        normals.push(current_normal(&c));
    }
    let image = c.framebuffer().read_rgba8(0, 0, 64, 64);
    (image, errors, normals)
}

#[test]
fn a_called_list_draws_what_its_calls_draw() {
    let immediate = frame(&mut |c, k| calls(c, k));
    // One list per k (the calls depend on it), compiled once, called in the frame.
    let listed = frame(&mut |c, k| {
        let name = if k > 0.0 { 1 } else { 2 };
        if !c.gl_is_list(name) {
            c.gl_new_list(name, gl::COMPILE);
            calls(c, k);
            c.gl_end_list();
        }
        c.gl_call_list(name);
    });
    assert!(immediate.0.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 300, "something is drawn");
    assert_eq!(immediate.1, vec![0, 0]);
    assert_eq!(listed.1, immediate.1);
    assert_eq!(listed.2, immediate.2, "current normal after the calls");
    assert!(listed.0 == immediate.0, "the list draws something else");
}

/// A list holding a run called between glBegin and glEnd: its glBegin fails (INVALID_OPERATION),
/// its vertices join the outer primitive and its glEnd ends it, as the calls would.
#[test]
fn a_run_called_inside_begin_end_behaves_like_its_calls() {
    let inner = |c: &mut Context| {
        c.gl_begin(gl::TRIANGLES);
        c.gl_normal3f(0.0, 0.0, 1.0);
        c.gl_vertex4f(0.0, 0.0, 0.0, 1.0);
        c.gl_vertex4f(0.8, 0.0, 0.0, 1.0);
        c.gl_vertex4f(0.8, 0.8, 0.0, 1.0);
        c.gl_vertex4f(-0.8, -0.8, 0.0, 1.0);
        // Repeated vertices (the run keeps them once): they join the outer primitive in order.
        c.gl_vertex4f(0.8, 0.0, 0.0, 1.0);
        c.gl_vertex4f(0.0, 0.0, 0.0, 1.0);
        c.gl_normal3f(0.3, 0.0, 1.0);
        c.gl_vertex4f(-0.8, -0.8, 0.0, 1.0);
        c.gl_end();
    };
    let run = |use_list: bool| {
        let mut c = lit_context();
        if use_list {
            c.gl_new_list(5, gl::COMPILE);
            inner(&mut c);
            c.gl_end_list();
        }
        c.gl_begin(gl::TRIANGLES);
        c.gl_vertex4f(-0.8, 0.0, 0.0, 1.0);
        c.gl_vertex4f(-0.8, 0.8, 0.0, 1.0);
        if use_list {
            c.gl_call_list(5);
        } else {
            inner(&mut c);
        }
        let after_end = c.get_error_code();
        // The list's (or the calls') glEnd ended the outer primitive: this one is an error.
        c.gl_end();
        let extra_end = c.get_error_code();
        (c.framebuffer().read_rgba8(0, 0, 64, 64), after_end, extra_end)
    };
    let immediate = run(false);
    assert_eq!((immediate.1, immediate.2), (gl::INVALID_OPERATION, gl::INVALID_OPERATION));
    assert!(immediate.0.chunks(4).any(|p| p[..3] != [0, 0, 0]), "the outer triangles are drawn");
    assert!(run(true) == immediate);
}

/// An invalid primitive mode in a compiled run: INVALID_ENUM, nothing drawn, the normals still
/// set; the glEnd is then an error too.
#[test]
fn a_run_with_an_invalid_mode_behaves_like_its_calls() {
    let body = |c: &mut Context| {
        c.gl_begin(0x7777);
        for i in 0..5 {
            c.gl_normal3f(0.0, 0.1 * i as f32, 1.0);
            c.gl_vertex4f(0.1 * i as f32, 0.0, 0.0, 1.0);
        }
        c.gl_end();
    };
    let run = |use_list: bool| {
        let mut c = lit_context();
        if use_list {
            c.gl_new_list(9, gl::COMPILE);
            body(&mut c);
            c.gl_end_list();
            c.gl_call_list(9);
        } else {
            body(&mut c);
        }
        // Only the first error is kept: INVALID_ENUM from the glBegin.
        (c.get_error_code(), current_normal(&c), c.framebuffer().read_rgba8(0, 0, 64, 64))
    };
    let immediate = run(false);
    assert_eq!(immediate.0, gl::INVALID_ENUM);
    assert_eq!(run(true), immediate);
}

/// §2.6.1: three vertices of GL_QUADS or GL_QUAD_STRIP make no quad, in a list as in immediate
/// mode. (Mesa 22.3.6 draws them as a triangle when they are a display list's only
/// primitive: conformance/programs/quirk_dlist_short_quads.c, a documented difference.)
#[test]
fn an_incomplete_quad_in_a_list_draws_nothing() {
    for mode in [gl::QUADS, gl::QUAD_STRIP] {
        let mut c = Context::new(16, 16).unwrap();
        c.gl_clear(gl::COLOR_BUFFER_BIT);
        c.gl_new_list(1, gl::COMPILE);
        c.gl_begin(mode);
        for (x, y) in [(-0.8, -0.8), (0.8, -0.6), (0.0, 0.8)] {
            c.gl_vertex4f(x, y, 0.0, 1.0);
        }
        c.gl_end();
        c.gl_end_list();
        c.gl_call_list(1);
        assert_eq!(c.get_error_code(), 0);
        let image = c.framebuffer().read_rgba8(0, 0, 16, 16);
        assert!(image.chunks(4).all(|p| p[..3] == [0, 0, 0]), "mode {mode:#x} drew something");
        // Four vertices make the quad.
        c.gl_new_list(2, gl::COMPILE);
        c.gl_begin(mode);
        for (x, y) in [(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)] {
            c.gl_vertex4f(x, y, 0.0, 1.0);
        }
        c.gl_end();
        c.gl_end_list();
        c.gl_call_list(2);
        let image = c.framebuffer().read_rgba8(0, 0, 16, 16);
        assert!(image.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 100, "mode {mode:#x}: the quad");
    }
}
