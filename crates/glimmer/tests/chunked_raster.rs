//! A frame larger than a scene chunk is rasterized chunk by chunk on the raster thread while
//! drawing goes on: the image must equal the one rendered with a glFinish every few hundred
//! triangles (synchronous, other chunk boundaries), since blending and depth are order-dependent.

use glimmer::{gl, Context, StateValue};

const TRIANGLES: usize = 40_000;

fn draw(c: &mut Context, finish_every: Option<usize>) -> Vec<u8> {
    c.gl_enable(gl::BLEND);
    c.gl_blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    c.gl_enable(gl::DEPTH_TEST);
    c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    let mut seed = 12345u32;
    let mut rnd = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
    };
    for t in 0..TRIANGLES {
        c.gl_begin(gl::TRIANGLES);
        c.gl_color4f(rnd() * 0.5 + 0.5, rnd() * 0.5 + 0.5, rnd() * 0.5 + 0.5, 0.5);
        let (x, y, z) = (rnd(), rnd(), rnd());
        c.gl_vertex4f(x, y, z, 1.0);
        c.gl_vertex4f(x + 0.2, y + rnd() * 0.1, z, 1.0);
        c.gl_vertex4f(x + rnd() * 0.1, y + 0.2, -z, 1.0);
        c.gl_end();
        if finish_every.is_some_and(|n| t % n == n - 1) {
            c.finish();
        }
        if t == TRIANGLES / 2 {
            // Queries of the framebuffer's format work while a chunk is in flight (the context
            // then holds only a 1×1 stand-in for the pixels).
            assert!(matches!(c.get_state(gl::DEPTH_BITS), Ok(StateValue::Integers(v)) if v == [24]));
            assert_eq!((c.width(), c.height()), (96, 96));
        }
        if t == TRIANGLES / 4 {
            // A depth clear in mid-frame (it needs the depth bits while a chunk is in flight).
            c.gl_clear(gl::DEPTH_BUFFER_BIT);
        }
    }
    c.finish();
    c.framebuffer().read_rgba8(0, 0, 96, 96)
}

#[test]
fn background_chunks_give_the_synchronous_image() {
    let background = draw(&mut Context::new(96, 96).unwrap(), None);
    let synchronous = draw(&mut Context::new(96, 96).unwrap(), Some(700));
    assert!(background.chunks(4).any(|p| p[..3] != [0, 0, 0]), "something is drawn");
    assert_eq!(background, synchronous);
}

/// The same blended, depth-tested triangles as one huge draw call (which the context hands to the
/// scene in parts that fill each chunk, rasterizing full chunks meanwhile) and as one draw call
/// per triangle: identical images, for indexed and in-order draws.
#[test]
fn one_huge_draw_in_parts_gives_the_image_of_separate_draws() {
    use glimmer::{ArrayData, Vec4};
    let mut seed = 777u32;
    let mut rnd = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
    };
    let n = 3 * 30_000;
    let positions: Vec<Vec4> = (0..n).map(|_| Vec4::new(rnd(), rnd(), rnd(), 1.0)).collect();
    let colors: Vec<Vec4> = (0..n).map(|_| Vec4::new(rnd() * 0.5 + 0.5, rnd() * 0.5 + 0.5, 0.5, 0.4)).collect();
    let setup = |c: &mut Context| {
        c.gl_enable(gl::BLEND);
        c.gl_blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        c.gl_enable(gl::DEPTH_TEST);
        c.gl_depth_func(gl::LEQUAL);
        c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    };
    let data = |range: std::ops::Range<usize>| ArrayData {
        positions: positions[range.clone()].to_vec(),
        normals: None,
        colors: Some(colors[range].to_vec()),
        edge_flags: None,
    };
    // Indexed, reversed order, in one call.
    let mut whole = Context::new(80, 80).unwrap();
    setup(&mut whole);
    let reversed: Vec<u32> = (0..n as u32).rev().collect();
    whole.gl_draw_array_data(gl::TRIANGLES, data(0..n), Some(reversed));
    // In order, in one call.
    let mut in_order = Context::new(80, 80).unwrap();
    setup(&mut in_order);
    in_order.gl_draw_array_data(gl::TRIANGLES, data(0..n), None);
    // One call per triangle, in the reversed order.
    let mut separate = Context::new(80, 80).unwrap();
    setup(&mut separate);
    for t in (0..n / 3).rev() {
        separate.gl_draw_array_data(gl::TRIANGLES, data(3 * t..3 * t + 3), Some(vec![2, 1, 0]));
    }
    let mut separate_in_order = Context::new(80, 80).unwrap();
    setup(&mut separate_in_order);
    for t in 0..n / 3 {
        separate_in_order.gl_draw_array_data(gl::TRIANGLES, data(3 * t..3 * t + 3), None);
    }
    let image = |c: &mut Context| c.framebuffer().read_rgba8(0, 0, 80, 80);
    let w = image(&mut whole);
    assert!(w.chunks(4).any(|p| p[..3] != [0, 0, 0]), "something is drawn");
    assert_eq!(w, image(&mut separate));
    assert_eq!(image(&mut in_order), image(&mut separate_in_order));
}

/// A context (with its raster thread) can move to another thread, as an OSMesa context made
/// current on another thread does, and keeps drawing there; dropping it stops the thread.
#[test]
fn a_context_moves_between_threads() {
    fn assert_send<T: Send>() {}
    assert_send::<Context>();
    let mut c = Context::new(96, 96).unwrap();
    let first = std::thread::spawn(move || {
        let _ = draw(&mut c, None);
        c
    })
    .join()
    .unwrap();
    let mut c = first;
    let again = draw(&mut c, None);
    let fresh = draw(&mut Context::new(96, 96).unwrap(), Some(700));
    assert_eq!(again, fresh);
    drop(c);
}

/// `finish_copying_rows` (the drop-in's glFinish) hands out every row of the finished image
/// exactly once: from the bands as they finish when chunks went to the raster thread, all at
/// once when the frame was drawn without it (a small frame, or a second finish with nothing
/// new drawn).
#[test]
fn finish_copying_rows_hands_out_the_finished_image_once() {
    use std::sync::Mutex;
    const W: usize = 96;
    let copy_of = |c: &mut Context| {
        let copied = Mutex::new((vec![[0u8; 4]; W * W], [0u32; W]));
        c.finish_copying_rows(&|first_row, rows| {
            assert_eq!(rows.len() % W, 0, "whole rows");
            let mut c = copied.lock().unwrap();
            c.0[first_row * W..first_row * W + rows.len()].copy_from_slice(rows);
            for n in &mut c.1[first_row..first_row + rows.len() / W] {
                *n += 1;
            }
        });
        let (image, times) = copied.into_inner().unwrap();
        assert!(times.iter().all(|&n| n == 1), "every row once: {times:?}");
        image
    };
    // Chunks on the raster thread (40 000 triangles), then a finish with nothing new.
    let mut c = Context::new(W as u32, W as u32).unwrap();
    let expected = draw(&mut c, None);
    c.gl_begin(gl::TRIANGLES);
    c.gl_color4f(1.0, 0.0, 0.0, 1.0);
    for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)] {
        c.gl_vertex4f(x, y, -1.0, 1.0);
    }
    c.gl_end();
    let copied = copy_of(&mut c);
    assert!(copied == c.framebuffer().color(), "the copy is the finished image");
    // `draw` read the image back before the last triangle.
    assert!(copied.as_flattened() != expected.as_slice(), "with the last triangle");
    assert!(copy_of(&mut c) == copied, "a second finish hands out the same image");
    // A frame too small to be handed to the raster thread: drawn and copied at the finish.
    let mut small = Context::new(W as u32, W as u32).unwrap();
    small.gl_clear_color(0.2, 0.4, 0.6, 1.0);
    small.gl_clear(gl::COLOR_BUFFER_BIT);
    let copied = copy_of(&mut small);
    // 0.2, 0.4, 0.6, 1 → round(c·255) = 51, 102, 153, 255.
    assert!(copied.iter().all(|p| *p == [51, 102, 153, 255]));
    // Inside glBegin/glEnd: GL_INVALID_OPERATION, nothing handed out.
    c.gl_begin(gl::TRIANGLES);
    c.finish_copying_rows(&|_, _| panic!("no copy inside glBegin/glEnd"));
    c.gl_end();
    assert_eq!(c.gl_get_error(), gl::INVALID_OPERATION);
}
