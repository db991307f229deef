//! glDrawBuffer / glReadBuffer through the GL-enum API (`color_buffers`): what lands in the
//! framebuffer, and the values glGet reports.

use glimmer::{gl, Context, GlError, StateValue};

const W: u32 = 8;

/// The RGBA8 pixel at (x, y) (GL window coordinates).
fn pixel(ctx: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let p = ctx.gl_read_pixels_rgba8(x, y, 1, 1);
    [p[0], p[1], p[2], p[3]]
}

fn rect(ctx: &mut Context, r: f32, g: f32, b: f32, z: f32) {
    ctx.gl_color4f(r, g, b, 1.0);
    ctx.gl_begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        ctx.gl_vertex4f(x, y, z, 1.0);
    }
    ctx.gl_end();
}

fn enum_of(ctx: &mut Context, pname: u32) -> Option<StateValue> {
    ctx.get(pname)
}

#[test]
fn none_writes_no_colour_but_depth_and_the_next_clear_and_draw_land() {
    let mut ctx = Context::new(W, W).unwrap();
    ctx.gl_clear_color(0.0, 0.0, 1.0, 1.0);
    ctx.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    ctx.gl_enable(gl::DEPTH_TEST);
    ctx.gl_draw_buffer(gl::NONE);
    // Near quad (z = -0.5 → depth 0.25 with the identity projection): no colour, depth written.
    rect(&mut ctx, 1.0, 0.0, 0.0, -0.5);
    assert_eq!(pixel(&mut ctx, 3, 3), [0, 0, 255, 255]);
    ctx.gl_draw_buffer(gl::FRONT);
    // Behind it (z = 0): fails the depth test everywhere.
    rect(&mut ctx, 0.0, 1.0, 0.0, 0.0);
    assert_eq!(pixel(&mut ctx, 3, 3), [0, 0, 255, 255]);
    // Mesa 22.3.6 corrupts this clear + draw after a NONE draw (quirk_draw_buffer_none.c);
    // glimmer clears to cyan and draws the green quad.
    ctx.gl_disable(gl::DEPTH_TEST);
    ctx.gl_clear_color(0.0, 1.0, 1.0, 1.0);
    ctx.gl_clear(gl::COLOR_BUFFER_BIT);
    assert_eq!(pixel(&mut ctx, 0, 0), [0, 255, 255, 255]);
    rect(&mut ctx, 0.0, 1.0, 0.0, 0.0);
    assert_eq!(pixel(&mut ctx, 5, 5), [0, 255, 0, 255]);
    assert_eq!(ctx.get_error(), None);
}

#[test]
fn a_clear_with_none_changes_nothing_and_the_colour_mask_survives() {
    let mut ctx = Context::new(W, W).unwrap();
    ctx.gl_clear_color(0.0, 0.0, 1.0, 1.0);
    ctx.gl_clear(gl::COLOR_BUFFER_BIT);
    ctx.gl_color_mask(true, false, true, true);
    ctx.gl_draw_buffer(gl::NONE);
    assert_eq!(enum_of(&mut ctx, gl::COLOR_WRITEMASK), Some(StateValue::Booleans(vec![true, false, true, true])));
    ctx.gl_clear_color(1.0, 1.0, 1.0, 1.0);
    ctx.gl_clear(gl::COLOR_BUFFER_BIT);
    assert_eq!(pixel(&mut ctx, 1, 1), [0, 0, 255, 255]);
    // Back to a buffer: white through mask (1,0,1,1) over blue = magenta.
    ctx.gl_draw_buffer(gl::BACK);
    ctx.gl_clear(gl::COLOR_BUFFER_BIT);
    assert_eq!(pixel(&mut ctx, 1, 1), [255, 0, 255, 255]);
}

#[test]
fn names_errors_and_queries() {
    let mut ctx = Context::new(W, W).unwrap();
    assert_eq!(enum_of(&mut ctx, gl::DRAW_BUFFER), Some(StateValue::Enums(vec![gl::FRONT])));
    assert_eq!(enum_of(&mut ctx, gl::READ_BUFFER), Some(StateValue::Enums(vec![gl::FRONT])));
    ctx.gl_draw_buffer(gl::FRONT_RIGHT);
    assert_eq!(ctx.get_error(), Some(GlError::InvalidOperation));
    ctx.gl_read_buffer(gl::TEXTURE_2D);
    assert_eq!(ctx.get_error(), Some(GlError::InvalidEnum));
    ctx.gl_read_buffer(gl::LEFT);
    assert_eq!(ctx.get_error(), None);
    assert_eq!(ctx.gl_read_buffer_name(), gl::LEFT);
    // READ_BUFFER belongs to PIXEL_MODE_BIT, DRAW_BUFFER to COLOR_BUFFER_BIT.
    ctx.gl_push_attrib(gl::COLOR_BUFFER_BIT);
    ctx.gl_draw_buffer(gl::NONE);
    ctx.gl_read_buffer(gl::NONE);
    ctx.gl_pop_attrib();
    assert_eq!(enum_of(&mut ctx, gl::DRAW_BUFFER), Some(StateValue::Enums(vec![gl::FRONT])));
    assert_eq!(ctx.gl_read_buffer_name(), gl::NONE);
    ctx.gl_push_attrib(gl::PIXEL_MODE_BIT);
    ctx.gl_read_buffer(gl::BACK);
    ctx.gl_pop_attrib();
    assert_eq!(ctx.gl_read_buffer_name(), gl::NONE);
}
