//! Unlit draws whose vertices carry no colour of their own take the current colour exactly,
//! as Mesa llvmpipe draws them (its state tracker reads such a colour as a uniform); a colour
//! given per vertex is interpolated, perspective-correct, even when every vertex has the same
//! one. Pinned against Mesa case by case by conformance/programs/uniform_color.c.
//!
//! The colour is (0.5, 0.9, 0.1): 0.5·255 = 127.5, 0.9f·255 = 229.49999 (229.5 once rounded
//! to f32) and 0.1f·255 = 25.500000 are rounding ties, so the constant is exactly
//! (128, 230, 26), while the interpolated c·(1/w) / (1/w), one ulp below or above c, rounds
//! to 127, 229 or 25 at some pixels of a quad tilted under a perspective projection.

use glimmer::{gl, ArrayData, Context, Vec4};

const COLOR: [f32; 3] = [0.5, 0.9, 0.1];
const EXACT: [u8; 4] = [128, 230, 26, 255];
const QUAD: [[f32; 3]; 4] = [[-1.0, -1.0, 0.8], [1.0, -1.0, -0.9], [1.0, 1.0, -1.2], [-1.0, 1.0, 0.6]];
const SIZE: u32 = 64;

/// A context looking at the tilted quad through a perspective projection.
fn perspective_context() -> Context {
    let mut c = Context::new(SIZE, SIZE).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_frustum(-0.2332, 0.2332, -0.2332, 0.2332, 0.5, 20.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.gl_translatef(0.0, 0.0, -3.2);
    c.gl_rotatef(35.0, 1.0, 0.3, 0.0);
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    c
}

fn color(c: &mut Context) {
    c.gl_color4f(COLOR[0], COLOR[1], COLOR[2], 1.0);
}

fn quad_vertices(c: &mut Context) {
    for [x, y, z] in QUAD {
        c.gl_vertex4f(x, y, z, 1.0);
    }
}

/// (pixels exactly EXACT, pixels drawn).
fn count(c: &mut Context) -> (usize, usize) {
    let img = c.framebuffer().read_rgba8(0, 0, SIZE, SIZE);
    let drawn = img.chunks_exact(4).filter(|p| p[..3] != [0, 0, 0]).count();
    let exact = img.chunks_exact(4).filter(|p| *p == EXACT).count();
    (exact, drawn)
}

fn assert_constant(c: &mut Context, what: &str) {
    let (exact, drawn) = count(c);
    assert!(drawn > 1000, "{what}: the quad covers most of the view ({drawn} pixels)");
    assert_eq!(exact, drawn, "{what}: every pixel is the current colour");
}

fn assert_interpolated(c: &mut Context, what: &str) {
    let (exact, drawn) = count(c);
    assert!(drawn > 1000, "{what}: the quad covers most of the view ({drawn} pixels)");
    assert!(exact < drawn, "{what}: interpolation misses the ties at some pixels ({exact} of {drawn} exact)");
}

fn quad_arrays(with_colors: bool) -> ArrayData {
    ArrayData {
        positions: QUAD.iter().map(|&[x, y, z]| Vec4::new(x, y, z, 1.0)).collect(),
        normals: None,
        colors: with_colors.then(|| vec![Vec4::new(COLOR[0], COLOR[1], COLOR[2], 1.0); 4]),
        edge_flags: None,
    }
}

#[test]
fn a_colour_before_begin_is_drawn_exactly_and_one_per_vertex_is_interpolated() {
    let mut c = perspective_context();
    color(&mut c);
    c.gl_begin(gl::QUADS);
    quad_vertices(&mut c);
    c.gl_end();
    assert_constant(&mut c, "glColor before glBegin");

    let mut c = perspective_context();
    c.gl_begin(gl::QUADS);
    color(&mut c);
    quad_vertices(&mut c);
    c.gl_end();
    assert_interpolated(&mut c, "glColor inside glBegin");

    // A colour outside [0, 1] is clamped (§2.14.8) first: (1, 0.9, 0.1) → (255, 230, 26).
    let mut c = perspective_context();
    c.gl_color4f(1.5, 0.9, 0.1, 1.0);
    c.gl_begin(gl::QUADS);
    quad_vertices(&mut c);
    c.gl_end();
    let img = c.framebuffer().read_rgba8(0, 0, SIZE, SIZE);
    let drawn: Vec<_> = img.chunks_exact(4).filter(|p| p[..3] != [0, 0, 0]).collect();
    assert!(drawn.len() > 1000 && drawn.iter().all(|p| *p == [255, 230, 26, 255]));
}

#[test]
fn arrays_without_a_colour_array_take_the_current_colour_exactly() {
    let mut c = perspective_context();
    color(&mut c);
    c.gl_draw_array_data(gl::QUADS, quad_arrays(false), None);
    assert_constant(&mut c, "glDrawArrays without colours");

    let mut c = perspective_context();
    color(&mut c);
    c.gl_draw_array_data(gl::QUADS, quad_arrays(false), Some(vec![0, 1, 2, 3]));
    assert_constant(&mut c, "glDrawElements without colours");

    let mut c = perspective_context();
    c.gl_draw_array_data(gl::QUADS, quad_arrays(true), None);
    assert_interpolated(&mut c, "a colour array");
}

/// Mesa's immediate-mode vertex format keeps a colour from the first glColor between Begin
/// and End until the stored vertices are flushed (by a state change): a primitive after one
/// with colours, without a flush in between, has per-vertex colours too.
#[test]
fn the_vertex_format_keeps_a_colour_until_a_flush() {
    let small_colored_triangle = |c: &mut Context| {
        c.gl_begin(gl::TRIANGLES);
        color(c);
        c.gl_vertex4f(-1.0, -1.0, 5.0, 1.0);
        c.gl_vertex4f(-0.9, -1.0, 5.0, 1.0);
        c.gl_vertex4f(-1.0, -0.9, 5.0, 1.0);
        c.gl_end();
    };
    let mut c = perspective_context();
    small_colored_triangle(&mut c);
    color(&mut c);
    c.gl_begin(gl::QUADS);
    quad_vertices(&mut c);
    c.gl_end();
    assert_interpolated(&mut c, "after a primitive with colours");

    let mut c = perspective_context();
    small_colored_triangle(&mut c);
    c.gl_depth_func(gl::LEQUAL); // flushes the stored vertices
    color(&mut c);
    c.gl_begin(gl::QUADS);
    quad_vertices(&mut c);
    c.gl_end();
    assert_constant(&mut c, "after a flush");
}

/// The constant applies to unlit colours only: an emission-only lit quad has the same colour
/// at every vertex and is interpolated, as Mesa interpolates every lit colour.
#[test]
fn lit_colours_are_interpolated() {
    let mut c = perspective_context();
    c.gl_enable(gl::LIGHTING);
    let black = [0.0, 0.0, 0.0, 1.0];
    c.gl_light_modelfv(gl::LIGHT_MODEL_AMBIENT, &black);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::AMBIENT, &black);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, &black);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::EMISSION, &[COLOR[0], COLOR[1], COLOR[2], 1.0]);
    c.gl_begin(gl::QUADS);
    quad_vertices(&mut c);
    c.gl_end();
    assert_interpolated(&mut c, "lit");
}

/// With GL_COLOR_SUM and lighting off, the sum of the current primary (0.5, 0.4, 0.1) and
/// secondary (0, 0.5, 0) colours: 0.4f + 0.5f rounds to 0.9f, the same constant.
#[test]
fn the_colour_sum_of_current_colours_is_a_constant() {
    let mut c = perspective_context();
    c.gl_enable(gl::COLOR_SUM);
    c.gl_color4f(0.5, 0.4, 0.1, 1.0);
    c.gl_secondary_color3f(0.0, 0.5, 0.0);
    c.gl_begin(gl::QUADS);
    quad_vertices(&mut c);
    c.gl_end();
    assert_constant(&mut c, "colour sum");
}
