//! The GL 1.3 / 1.4 current attributes the drop-in sets through the GL-enum API: the secondary
//! colour (used by COLOR_SUM while lighting is off) and the texture coordinates of each unit
//! (state only); and the list-stored errors of draw calls.

use glimmer::{gl, Context, GlError, StateValue};

const W: u32 = 8;

fn pixel(ctx: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let p = ctx.gl_read_pixels_rgba8(x, y, 1, 1);
    [p[0], p[1], p[2], p[3]]
}

/// Two flat triangles over the window, split along the (-1,-1)–(1,1) diagonal: the lower-right
/// one has secondary colour `lower`, the upper-left one `upper` (each set before its vertices,
/// all in one glBegin/glEnd).
fn two_triangles(ctx: &mut Context, lower: [f32; 3], upper: [f32; 3]) {
    ctx.gl_begin(gl::TRIANGLES);
    ctx.gl_secondary_color3f(lower[0], lower[1], lower[2]);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0)] {
        ctx.gl_vertex4f(x, y, 0.0, 1.0);
    }
    ctx.gl_secondary_color3f(upper[0], upper[1], upper[2]);
    for (x, y) in [(-1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        ctx.gl_vertex4f(x, y, 0.0, 1.0);
    }
    ctx.gl_end();
}

#[test]
fn secondary_colour_is_added_per_vertex_while_unlit_with_colour_sum() {
    let mut ctx = Context::new(W, W).unwrap();
    ctx.gl_shade_model(gl::FLAT);
    ctx.gl_color4f(0.2, 0.2, 0.2, 1.0);
    ctx.gl_enable(gl::COLOR_SUM);
    two_triangles(&mut ctx, [0.4, 0.0, 0.0], [0.0, 0.4, 0.0]);
    // §3.9: primary + secondary: 0.2 + 0.4 = 0.6 → 153, 0.2 → 51; each triangle keeps the
    // secondary colour given before its own vertices.
    assert_eq!(pixel(&mut ctx, 6, 1), [153, 51, 51, 255]);
    assert_eq!(pixel(&mut ctx, 1, 6), [51, 153, 51, 255]);
    // Without COLOR_SUM the secondary colour is not added.
    ctx.gl_disable(gl::COLOR_SUM);
    two_triangles(&mut ctx, [0.4, 0.0, 0.0], [0.0, 0.4, 0.0]);
    assert_eq!(pixel(&mut ctx, 6, 1), [51, 51, 51, 255]);
    // Out-of-range values are clamped before the sum (§2.14.6): 0.2 + 1 → 1, 0.2 + 0 → 0.2.
    ctx.gl_enable(gl::COLOR_SUM);
    two_triangles(&mut ctx, [2.0, -1.0, 0.0], [0.0, 0.0, 0.0]);
    assert_eq!(pixel(&mut ctx, 6, 1), [255, 51, 51, 255]);
    // The current value, alpha 1: the last call.
    assert_eq!(ctx.get(gl::CURRENT_SECONDARY_COLOR), Some(StateValue::Normalized(vec![0.0, 0.0, 0.0, 1.0])));
    assert_eq!(ctx.get_error(), None);
}

#[test]
fn texture_coordinates_are_state_per_unit() {
    let mut ctx = Context::new(W, W).unwrap();
    let coords = |ctx: &mut Context| ctx.get(gl::CURRENT_TEXTURE_COORDS);
    // §2.7: initially (0, 0, 0, 1).
    assert_eq!(coords(&mut ctx), Some(StateValue::Floats(vec![0.0, 0.0, 0.0, 1.0])));
    ctx.gl_tex_coord4f(0.5, 0.25, 0.0, 1.0);
    // Mesa: the target's low three bits pick the unit (TEXTURE0 + 9 → unit 1).
    ctx.gl_multi_tex_coord4f(gl::TEXTURE0 + 9, 5.0, 6.0, 7.0, 1.0);
    assert_eq!(coords(&mut ctx), Some(StateValue::Floats(vec![0.5, 0.25, 0.0, 1.0])));
    ctx.gl_active_texture(gl::TEXTURE0 + 1);
    assert_eq!(coords(&mut ctx), Some(StateValue::Floats(vec![5.0, 6.0, 7.0, 1.0])));
    assert_eq!(ctx.get(gl::ACTIVE_TEXTURE), Some(StateValue::Enums(vec![gl::TEXTURE0 + 1])));
    // CURRENT_BIT saves the coordinates, TEXTURE_BIT the active unit.
    ctx.gl_push_attrib(gl::CURRENT_BIT | gl::TEXTURE_BIT);
    ctx.gl_multi_tex_coord4f(gl::TEXTURE0 + 1, 9.0, 9.0, 9.0, 9.0);
    ctx.gl_active_texture(gl::TEXTURE0 + 8);
    // Unit 8 has no coordinates (Mesa: INVALID_OPERATION).
    assert_eq!(coords(&mut ctx), None);
    assert_eq!(ctx.get_error(), Some(GlError::InvalidOperation));
    ctx.gl_pop_attrib();
    assert_eq!(coords(&mut ctx), Some(StateValue::Floats(vec![5.0, 6.0, 7.0, 1.0])));
    ctx.gl_active_texture(gl::TEXTURE0 + 192);
    assert_eq!(ctx.get_error(), Some(GlError::InvalidEnum));
    // Texture coordinates are allowed between Begin and End.
    ctx.gl_begin(gl::POINTS);
    ctx.gl_tex_coord4f(1.0, 2.0, 3.0, 4.0);
    ctx.gl_end();
    assert_eq!(ctx.get_error(), None);
}

#[test]
fn an_error_stored_in_a_list_is_raised_by_each_call() {
    let mut ctx = Context::new(W, W).unwrap();
    let list = ctx.gl_gen_lists(1);
    ctx.gl_new_list(list, gl::COMPILE);
    assert!(ctx.gl_is_compiling_list());
    ctx.gl_compile_error(GlError::InvalidValue);
    ctx.gl_end_list();
    assert_eq!(ctx.get_error(), None);
    for _ in 0..2 {
        ctx.gl_call_list(list);
        assert_eq!(ctx.get_error(), Some(GlError::InvalidValue));
    }
    // COMPILE_AND_EXECUTE raises it at once too.
    ctx.gl_new_list(list, gl::COMPILE_AND_EXECUTE);
    ctx.gl_compile_error(GlError::InvalidEnum);
    ctx.gl_end_list();
    assert_eq!(ctx.get_error(), Some(GlError::InvalidEnum));
}
