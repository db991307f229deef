//! glRasterPos, glWindowPos and glBitmap (§2.13, §3.7) through the Rust API, the arithmetic
//! by hand. Fractional positions, every unpack mode, lit raster colours, depth, blending,
//! lists, fog and Mesa's bitmap cache are pinned against Mesa by
//! conformance/programs/bitmap.c (state lines and tile hashes).

use glimmer::{gl, ClearMask, Context};

/// A 16×16 context with a pixel ortho (x, y in window pixels) and a black frame.
fn pixel_context() -> Context {
    let mut c = Context::new(16, 16).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_ortho(0.0, 16.0, 0.0, 16.0, -1.0, 1.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.clear(ClearMask::COLOR);
    c
}

fn raster_position(c: &mut Context) -> Vec<f32> {
    c.get(gl::CURRENT_RASTER_POSITION).unwrap().as_floats()
}

/// The red channel of GL window pixel (x, y).
fn red(c: &mut Context, x: i32, y: i32) -> u8 {
    c.framebuffer().read_rgba8(x, y, 1, 1)[0]
}

#[test]
fn raster_position_through_the_matrices() {
    let mut c = Context::new(100, 50).unwrap();
    // The identity matrices, viewport 100×50: x_w = (x_ndc + 1)·50, y_w = (y_ndc + 1)·25,
    // z_w = (z_ndc + 1)/2. (0.5, -0.2, 0.6) → (75, 20, 0.8); w stays the clip w, 1.
    c.gl_raster_pos4f(0.5, -0.2, 0.6, 1.0);
    assert_eq!(raster_position(&mut c), vec![75.0, 20.0, 0.8, 1.0]);
    // w = 2: ndc = (0.25, 0.25, 0.25) → (62.5, 31.25, 0.625), the clip w 2 kept.
    c.gl_raster_pos4f(0.5, 0.5, 0.5, 2.0);
    assert_eq!(raster_position(&mut c), vec![62.5, 31.25, 0.625, 2.0]);
    assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().as_booleans(), vec![true]);
    // x = 1.5 > w: outside the view volume, invalid; the position is left as it was.
    c.gl_raster_pos4f(1.5, 0.0, 0.0, 1.0);
    assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().as_booleans(), vec![false]);
    assert_eq!(raster_position(&mut c), vec![62.5, 31.25, 0.625, 2.0]);
    // Distance from the eye: (0.6, 0.8, 0) is 1 away (√(0.36 + 0.64)).
    c.gl_raster_pos4f(0.6, 0.8, 0.0, 1.0);
    assert_eq!(c.get(gl::CURRENT_RASTER_DISTANCE).unwrap().as_floats(), vec![1.0]);
}

#[test]
fn window_pos_maps_z_into_the_depth_range_and_clamps_colours() {
    let mut c = Context::new(16, 16).unwrap();
    c.gl_depth_range(0.2, 0.6);
    c.gl_color4f(1.5, 0.25, -1.0, 1.0);
    // z 0.5 → 0.5·(0.6 − 0.2) + 0.2 = 0.4; x and y as given.
    c.gl_window_pos4f(3.5, 7.25, 0.5, 1.0);
    let z = 0.5f32 * (0.6f32 - 0.2f32) + 0.2f32;
    assert_eq!(raster_position(&mut c), vec![3.5, 7.25, z, 1.0]);
    // Never lit, the current colour clamped to [0, 1].
    assert_eq!(c.get(gl::CURRENT_RASTER_COLOR).unwrap().as_floats(), vec![1.0, 0.25, 0.0, 1.0]);
}

#[test]
fn bitmap_sets_its_bits_at_the_floor_of_the_position() {
    let mut c = pixel_context();
    c.gl_color4f(1.0, 0.0, 0.0, 1.0);
    // Raster position (4.75, 2.5), origin (0.5, 0.25): the lower left pixel is
    // (⌊4.75 + 0.0001 − 0.5⌋, ⌊2.5 + 0.0001 − 0.25⌋) = (4, 2). Rows bottom first, the
    // leftmost pixel the high bit: row 0 = 1010 0000, row 1 = 0110 0000.
    c.gl_raster_pos4f(4.75, 2.5, 0.0, 1.0);
    c.gl_bitmap(3, 2, 0.5, 0.25, 6.0, 1.0, &[0b1010_0000, 0b0110_0000]);
    let lit: Vec<(i32, i32)> = (0..16).flat_map(|y| (0..16).map(move |x| (x, y))).filter(|&(x, y)| red(&mut c, x, y) == 255).collect();
    assert_eq!(lit, vec![(4, 2), (6, 2), (5, 3), (6, 3)]);
    // The position moved by (6, 1).
    assert_eq!(raster_position(&mut c)[..2], [10.75, 3.5]);
    // 3.99995 + 0.0001 = 4.00005: the floor is 4, not 3 (Mesa's epsilon).
    c.clear(ClearMask::COLOR);
    c.gl_window_pos4f(3.99995, 0.0, 0.0, 1.0);
    c.gl_bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, &[0x80]);
    assert_eq!((red(&mut c, 3, 0), red(&mut c, 4, 0)), (0, 255));
}

#[test]
fn invalid_position_draws_nothing_and_does_not_move() {
    let mut c = pixel_context();
    c.gl_raster_pos4f(4.0, 4.0, 2.0, 1.0); // z_ndc = −2: in front of the near plane
    c.gl_bitmap(1, 1, 0.0, 0.0, 5.0, 5.0, &[0x80]);
    assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().as_booleans(), vec![false]);
    assert!(c.framebuffer().color().iter().all(|p| *p == [0, 0, 0, 0]));
    // Negative sizes are INVALID_VALUE.
    c.gl_raster_pos4f(4.0, 4.0, 0.0, 1.0);
    c.gl_bitmap(-1, 1, 0.0, 0.0, 0.0, 0.0, &[]);
    assert_eq!(c.get_error_code(), gl::INVALID_VALUE);
}

/// Window positions far outside the framebuffer, or not numbers, draw nothing (and do not
/// overflow the pixel arithmetic); the position still moves.
#[test]
fn far_and_nan_positions_draw_nothing() {
    let mut c = pixel_context();
    for x in [3.0e9, -3.0e9, f32::NAN, 2.0e38] {
        c.gl_window_pos4f(x, 2.0, 0.0, 1.0);
        c.gl_bitmap(8, 1, 0.0, 0.0, 1.0, 0.0, &[0xff]);
        // A cached bitmap after the far one: the cache's offsets stay small.
        c.gl_window_pos4f(1.0, 1.0, 0.0, 1.0);
        c.gl_bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, &[0x80]);
    }
    assert_eq!(c.get_error_code(), 0);
    let lit = c.framebuffer().color().iter().filter(|p| p[0] != 0).count();
    assert_eq!(lit, 1, "only the pixel at (1, 1)");
    assert_eq!(red(&mut c, 1, 1), 255);
}

#[test]
fn lit_raster_colour() {
    let mut c = pixel_context();
    c.gl_enable(gl::LIGHTING);
    c.gl_enable(gl::LIGHT0);
    // LIGHT0 from +z (the default direction), the default material: scene ambient 0.2 ×
    // material ambient 0.2 = 0.04, plus n·L = 0.6 (normal (0, 0.8, 0.6)) × diffuse 1 × 0.8 =
    // 0.48: 0.52 per RGB channel; alpha the material's diffuse alpha, 1.
    c.gl_normal3f(0.0, 0.8, 0.6);
    c.gl_raster_pos4f(2.0, 2.0, 0.0, 1.0);
    let color = c.get(gl::CURRENT_RASTER_COLOR).unwrap().as_floats();
    let expected = 0.2f32 * 0.2 + 0.6 * 0.8;
    assert_eq!(color, vec![expected, expected, expected, 1.0]);
    assert!((expected - 0.52).abs() < 1e-6);
    // The bitmap's pixel: 0.52·255 = 132.6 → 133.
    c.gl_bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, &[0x80]);
    assert_eq!(red(&mut c, 2, 2), 133);
}

/// Mesa draws bitmaps of up to 512×32 pixels later, with the scissor box of the moment the
/// first of them was cached (see the `bitmap_cache` module): one cached before the scissor
/// test is enabled is drawn whole.
#[test]
fn cached_bitmap_keeps_the_scissor_of_its_start() {
    let mut c = pixel_context();
    c.gl_color4f(1.0, 0.0, 0.0, 1.0);
    c.gl_raster_pos4f(1.0, 1.0, 0.0, 1.0);
    c.gl_bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, &[0x80]);
    c.gl_enable(gl::SCISSOR_TEST);
    c.gl_scissor(8, 0, 8, 16);
    // Another colour: the cache is drawn first, with its own (disabled) scissor test.
    c.gl_color4f(0.0, 1.0, 0.0, 1.0);
    c.gl_raster_pos4f(3.0, 1.0, 0.0, 1.0);
    c.gl_bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, &[0x80]);
    // The second was cached with the scissor box (8, 0, 8, 16), which excludes it.
    let px = |c: &mut Context, x| c.framebuffer().read_rgba8(x, 1, 1, 1);
    assert_eq!(px(&mut c, 1), vec![255, 0, 0, 255]);
    assert_eq!(px(&mut c, 3), vec![0, 0, 0, 0]);
}

#[test]
fn display_list_replays_position_and_bitmap() {
    let mut c = pixel_context();
    let list = c.gl_gen_lists(1);
    c.gl_new_list(list, gl::COMPILE);
    c.gl_raster_pos4f(5.0, 5.0, 0.0, 1.0);
    c.gl_bitmap(1, 1, 0.0, 0.0, 1.0, 0.0, &[0x80]);
    c.gl_end_list();
    // Compiled only: nothing drawn, the position not moved.
    assert_eq!(red(&mut c, 5, 5), 0);
    assert_eq!(raster_position(&mut c), vec![0.0, 0.0, 0.0, 1.0]);
    c.gl_call_list(list);
    assert_eq!(red(&mut c, 5, 5), 255);
    assert_eq!(raster_position(&mut c)[..2], [6.0, 5.0]);
}

#[test]
fn push_attrib_current_bit_saves_the_raster_position() {
    let mut c = pixel_context();
    c.gl_raster_pos4f(2.0, 3.0, 0.0, 1.0);
    c.gl_push_attrib(gl::CURRENT_BIT);
    c.gl_raster_pos4f(9.0, 9.0, 0.0, 1.0);
    c.gl_pop_attrib();
    assert_eq!(raster_position(&mut c), vec![2.0, 3.0, 0.5, 1.0]);
}

/// Bitmaps cached at the far end of Mesa's 512-pixel cache image (its last byte straddling
/// the image's last word), then drawn: every set pixel, nothing beyond.
#[test]
fn cached_bitmaps_up_to_the_cache_end() {
    let mut c = Context::new(520, 4).unwrap();
    c.gl_matrix_mode(gl::PROJECTION);
    c.gl_ortho(0.0, 520.0, 0.0, 4.0, -1.0, 1.0);
    c.gl_matrix_mode(gl::MODELVIEW);
    c.clear(ClearMask::COLOR);
    c.gl_color4f(1.0, 1.0, 1.0, 1.0);
    // The first at column 0 starts the cache image there; the second, 7 wide at column 505,
    // ends at its last column, 511; the third would pass it: it flushes the cache first.
    for (x, w, bits) in [(0.0, 3, 0b1110_0000u8), (505.0, 7, 0b1111_1110), (509.0, 6, 0b1000_0100)] {
        c.gl_window_pos4f(x, 1.0, 0.0, 1.0);
        c.gl_bitmap(w, 1, 0.0, 0.0, 0.0, 0.0, &[bits]);
    }
    let row = c.framebuffer().read_rgba8(0, 1, 520, 1);
    let lit: Vec<usize> = (0..520).filter(|&x| row[4 * x] != 0).collect();
    assert_eq!(lit, vec![0, 1, 2, 505, 506, 507, 508, 509, 510, 511, 514]);
}
