//! glVertex/glNormal skip the Command round trip outside list compilation, and glCallList runs
//! them by reference: the image must be the same as through every other route, and a vertex
//! outside Begin/End must still do nothing.

use glimmer::{gl, Context, StateValue};

/// A lit, specular fan of triangles (normals vary per vertex), with 3 lights.
fn setup(c: &mut Context) {
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_load_identity();
    c.gl_frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.gl_load_identity();
    c.gl_enable(gl::LIGHTING);
    c.gl_enable(gl::DEPTH_TEST);
    for (i, pos) in [[1.0, 1.0, 1.0, 0.0], [-2.0, 1.0, -1.0, 1.0], [0.0, -2.0, 0.0, 1.0]].iter().enumerate() {
        c.gl_enable(gl::LIGHT0 + i as u32);
        c.gl_lightfv(gl::LIGHT0 + i as u32, gl::POSITION, pos);
        c.gl_lightfv(gl::LIGHT0 + i as u32, gl::SPECULAR, &[0.6, 0.5, 0.4, 1.0]);
    }
    c.gl_materialfv(gl::FRONT, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    c.gl_materialfv(gl::FRONT, gl::SHININESS, &[30.0]);
}

fn fan(c: &mut Context) {
    c.gl_begin(gl::TRIANGLES);
    for k in 0..24 {
        let a0 = k as f32 * std::f32::consts::TAU / 24.0;
        let a1 = (k + 1) as f32 * std::f32::consts::TAU / 24.0;
        for (x, y) in [(0.0, 0.0), (a0.cos(), a0.sin()), (a1.cos(), a1.sin())] {
            let z = 1.0 - (x * x + y * y) * 0.5;
            c.gl_normal3f(x * 0.7, y * 0.7, z);
            c.gl_vertex4f(x * 1.5, y * 1.5, -3.0, 1.0);
        }
    }
    c.gl_end();
}

fn image(draw: impl FnOnce(&mut Context)) -> Vec<u8> {
    let mut c = Context::new(64, 64).unwrap();
    setup(&mut c);
    c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    draw(&mut c);
    c.finish();
    c.framebuffer().read_rgba8(0, 0, 64, 64)
}

#[test]
fn immediate_list_and_compile_and_execute_draw_the_same() {
    let immediate = image(fan);
    // Something is drawn: the lit fan covers the centre pixel.
    assert_ne!(&immediate[(32 * 64 + 32) * 4..][..3], &[0, 0, 0]);
    let listed = image(|c| {
        c.gl_new_list(1, gl::COMPILE);
        fan(c);
        c.gl_end_list();
        c.gl_call_list(1);
    });
    assert_eq!(immediate, listed);
    let compile_and_execute = image(|c| {
        c.gl_new_list(1, gl::COMPILE_AND_EXECUTE);
        fan(c);
        c.gl_end_list();
    });
    assert_eq!(immediate, compile_and_execute);
    // Compiling only: nothing drawn until the call.
    let compiled_only = image(|c| {
        c.gl_new_list(1, gl::COMPILE);
        fan(c);
        c.gl_end_list();
    });
    assert!(compiled_only.chunks(4).all(|p| p[..3] == [0, 0, 0]));
}

#[test]
fn vertex_outside_begin_end_does_nothing_and_normal_sticks() {
    let mut c = Context::new(8, 8).unwrap();
    c.gl_vertex4f(1.0, 2.0, 3.0, 1.0);
    c.gl_normal3f(0.0, 1.0, 0.0);
    assert_eq!(c.get_error_code(), 0);
    match c.get_state(gl::CURRENT_NORMAL) {
        Ok(StateValue::Normalized(n)) => assert_eq!(n[..3], [0.0, 1.0, 0.0]),
        other => panic!("CURRENT_NORMAL: {other:?}"),
    }
}
