//! A mesh sent in immediate mode as one glBegin(GL_TRIANGLES) … glEnd repeats every vertex;
//! the context keeps each distinct vertex once before lighting (`vertex_cache.rs`). That must
//! not change a pixel: the same triangles sent one glBegin/glEnd each (too short to be
//! deduplicated) draw the same image, whatever the shading, polygon mode or clipping.
//! Vertices that share a position but not a colour or an edge flag must stay apart.

use glimmer::{Context, gl};

const SIZE: usize = 48;
const N: usize = 6;

/// Vertex (i, j) of the grid as triangle `t` uses it: position, normal, colour, edge flag.
/// The grid reaches past the left and near planes (clipped triangles), and in its middle row
/// the colour and the edge flag depend on the triangle (equal positions, different vertices).
fn vertex(i: usize, j: usize, t: usize) -> ([f32; 3], [f32; 3], [f32; 4], bool) {
    let (x, y) = (-1.3 + 2.2 * i as f32 / N as f32, -0.9 + 1.8 * j as f32 / N as f32);
    let z = -2.0 + 0.9 * (x * 2.0).sin() * y + if i == 0 { 1.5 } else { 0.0 };
    let normal = [0.4 * x, -0.3 * y, 1.0];
    let mut color = [0.3 + 0.1 * i as f32, 0.8 - 0.1 * j as f32, 0.5, 1.0];
    let mut edge = true;
    if j == N / 2 {
        color[2] = 0.1 * (t % 7) as f32;
        edge = !t.is_multiple_of(3);
    }
    ([x, y, z], normal, color, edge)
}

/// The grid's triangles, as (i, j) corners, in draw order.
fn triangles() -> Vec<[(usize, usize); 3]> {
    let mut out = Vec::new();
    for j in 0..N {
        for i in 0..N {
            out.push([(i, j), (i + 1, j), (i + 1, j + 1)]);
            out.push([(i, j), (i + 1, j + 1), (i, j + 1)]);
        }
    }
    out
}

fn send(c: &mut Context, corner: (usize, usize), t: usize) {
    let (p, n, col, edge) = vertex(corner.0, corner.1, t);
    c.gl_color4f(col[0], col[1], col[2], col[3]);
    c.gl_normal3f(n[0], n[1], n[2]);
    c.gl_edge_flag(edge);
    c.gl_vertex4f(p[0], p[1], p[2], 1.0);
}

fn image(one_begin: bool, shade: u32, polygon_mode: u32) -> Vec<u8> {
    let mut c = Context::new(SIZE as u32, SIZE as u32).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_frustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.gl_enable(gl::LIGHTING);
    c.gl_enable(gl::LIGHT0);
    c.gl_enable(gl::NORMALIZE);
    c.gl_enable(gl::COLOR_MATERIAL);
    c.gl_enable(gl::DEPTH_TEST);
    c.gl_lightfv(gl::LIGHT0, gl::POSITION, &[0.5, 0.8, 1.0, 0.0]);
    c.gl_lightfv(gl::LIGHT0, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::SHININESS, &[20.0]);
    c.gl_shade_model(shade);
    c.gl_polygon_mode(gl::FRONT_AND_BACK, polygon_mode);
    c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    let tris = triangles();
    if one_begin {
        c.gl_begin(gl::TRIANGLES);
    }
    for (t, tri) in tris.iter().enumerate() {
        if !one_begin {
            c.gl_begin(gl::TRIANGLES);
        }
        for &corner in tri {
            send(&mut c, corner, t);
        }
        if !one_begin {
            c.gl_end();
        }
    }
    if one_begin {
        c.gl_end();
    }
    assert_eq!(c.get_error_code(), 0);
    c.framebuffer().read_rgba8(0, 0, SIZE as u32, SIZE as u32)
}

#[test]
fn a_mesh_in_one_begin_end_draws_what_its_triangles_draw_one_by_one() {
    for shade in [gl::SMOOTH, gl::FLAT] {
        for mode in [gl::FILL, gl::LINE] {
            let whole = image(true, shade, mode);
            let one_by_one = image(false, shade, mode);
            let drawn = whole.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count();
            assert!(drawn > 200, "shade {shade:#x} mode {mode:#x}: only {drawn} pixels drawn");
            let differing = whole.chunks(4).zip(one_by_one.chunks(4)).filter(|(a, b)| a != b).count();
            assert_eq!(differing, 0, "shade {shade:#x} mode {mode:#x}: {differing} pixels differ");
        }
    }
}
