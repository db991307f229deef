//! glBlendEquation, glBlendColor, glBlendFuncSeparate and glBlendEquationSeparate through the
//! Rust API, with the 8-bit arithmetic worked by hand. Every (source, destination) pair of
//! the five equations and the constant factors is pinned against Mesa by
//! conformance/programs/blend_equation.c (tile hashes).

use glimmer::{gl, BlendEquation, BlendFactor, Context, StateValue, Vec4};

/// Clear to `dst`, then draw a full-viewport rectangle of colour `src` with the current
/// blend state and blending on; the pixel at (1, 1).
fn blend_over(c: &mut Context, dst: [f32; 4], src: [f32; 4]) -> [u8; 4] {
    c.gl_disable(gl::BLEND);
    c.gl_clear_color(dst[0], dst[1], dst[2], dst[3]);
    c.gl_clear(gl::COLOR_BUFFER_BIT);
    c.gl_enable(gl::BLEND);
    c.gl_color4f(src[0], src[1], src[2], src[3]);
    c.gl_rectf(-1.0, -1.0, 1.0, 1.0);
    let px = c.framebuffer().read_rgba8(1, 1, 1, 1);
    [px[0], px[1], px[2], px[3]]
}

// 8-bit values: 0.8 → 204, 0.4 → 102, 0.2 → 51, 0.6 → 153, 1 → 255, 0 → 0, 0.5 → 128.
const DST: [f32; 4] = [0.4, 0.6, 0.2, 1.0]; // (102, 153, 51, 255)
const SRC: [f32; 4] = [0.8, 0.2, 0.6, 0.5]; // (204, 51, 153, 128)

#[test]
fn the_five_equations_with_one_one() {
    let mut c = Context::new(4, 4).unwrap();
    c.blend_func(BlendFactor::One, BlendFactor::One);
    // FUNC_ADD saturates: 204 + 102 = 306 → 255, 51 + 153 = 204, 153 + 51 = 204, 128 + 255 → 255.
    c.blend_equation(BlendEquation::Add);
    assert_eq!(blend_over(&mut c, DST, SRC), [255, 204, 204, 255]);
    // FUNC_SUBTRACT, s − d clamped at 0: 204 − 102 = 102, 51 − 153 → 0, 153 − 51 = 102, 128 − 255 → 0.
    c.blend_equation(BlendEquation::Subtract);
    assert_eq!(blend_over(&mut c, DST, SRC), [102, 0, 102, 0]);
    // FUNC_REVERSE_SUBTRACT, d − s: 0, 102, 0, 127.
    c.blend_equation(BlendEquation::ReverseSubtract);
    assert_eq!(blend_over(&mut c, DST, SRC), [0, 102, 0, 127]);
    // MIN and MAX ignore the factors (even ZERO, ZERO).
    c.blend_func(BlendFactor::Zero, BlendFactor::Zero);
    c.blend_equation(BlendEquation::Min);
    assert_eq!(blend_over(&mut c, DST, SRC), [102, 51, 51, 128]);
    c.blend_equation(BlendEquation::Max);
    assert_eq!(blend_over(&mut c, DST, SRC), [204, 153, 153, 255]);
    assert_eq!(c.gl_get_error(), 0);
}

/// a·b/255 rounded as llvmpipe does: t = a·b, (t + (t >> 8) + 128) >> 8.
fn mul_norm(a: u32, b: u32) -> u32 {
    let t = a * b;
    (t + (t >> 8) + 128) >> 8
}

#[test]
fn constant_colour_factors() {
    let mut c = Context::new(4, 4).unwrap();
    // Blend colour (0.2, 0.5, 0.9, 0.35) in 8 bits: 51, 128 (127.5 rounds up), 230 (229.5),
    // 89 (89.25).
    c.blend_color(Vec4::new(0.2, 0.5, 0.9, 0.35));
    c.blend_func(BlendFactor::ConstantColor, BlendFactor::OneMinusConstantColor);
    let expected: Vec<u8> = [(204, 102, 51), (51, 153, 128), (153, 51, 230), (128, 255, 89)]
        .iter()
        .map(|&(s, d, k)| (mul_norm(s, k) + mul_norm(d, 255 - k)).min(255) as u8)
        .collect();
    // red: 204·51/255 = 40.8 → 41, 102·204/255 = 81.6 → 82: 123.
    assert_eq!(expected[0], 123);
    assert_eq!(blend_over(&mut c, DST, SRC).to_vec(), expected);
    // CONSTANT_ALPHA: every channel weighted by 89; ONE_MINUS_CONSTANT_ALPHA by 166.
    c.blend_func(BlendFactor::ConstantAlpha, BlendFactor::OneMinusConstantAlpha);
    let expected: Vec<u8> =
        [(204, 102), (51, 153), (153, 51), (128, 255)].iter().map(|&(s, d)| (mul_norm(s, 89) + mul_norm(d, 166)) as u8).collect();
    assert_eq!(blend_over(&mut c, DST, SRC).to_vec(), expected);
}

#[test]
fn separate_functions_and_equations() {
    let mut c = Context::new(4, 4).unwrap();
    // RGB: SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ADD; alpha: ONE, ONE, REVERSE_SUBTRACT (255 − 128).
    c.blend_func_separate([BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha], [BlendFactor::One, BlendFactor::One]);
    c.blend_equation_separate(BlendEquation::Add, BlendEquation::ReverseSubtract);
    let rgb = |s: u32, d: u32| (mul_norm(s, 128) + mul_norm(d, 127)) as u8;
    // red: 204·128/255 = 102.4 → 102, 102·127/255 = 50.8 → 51: 153.
    assert_eq!(rgb(204, 102), 153);
    assert_eq!(blend_over(&mut c, DST, SRC), [rgb(204, 102), rgb(51, 153), rgb(153, 51), 127]);
}

fn enums(c: &mut Context, pname: u32) -> Vec<u32> {
    match c.get_state(pname) {
        Ok(StateValue::Enums(v)) => v,
        other => panic!("{pname:#x}: {other:?}"),
    }
}

#[test]
fn blend_state_is_queried_pushed_and_checked() {
    let mut c = Context::new(4, 4).unwrap();
    assert_eq!(enums(&mut c, gl::BLEND_EQUATION), [gl::FUNC_ADD]);
    c.gl_blend_func_separate(gl::SRC_COLOR, gl::DST_COLOR, gl::CONSTANT_ALPHA, gl::ONE_MINUS_CONSTANT_ALPHA);
    c.gl_blend_equation_separate(gl::FUNC_SUBTRACT, gl::MIN);
    c.gl_push_attrib(gl::COLOR_BUFFER_BIT);
    c.gl_blend_func(gl::ONE, gl::ZERO);
    c.gl_blend_equation(gl::MAX);
    assert_eq!(enums(&mut c, gl::BLEND_SRC_ALPHA), [gl::ONE], "glBlendFunc sets both pairs");
    assert_eq!(enums(&mut c, gl::BLEND_EQUATION_ALPHA), [gl::MAX]);
    c.gl_pop_attrib();
    assert_eq!(enums(&mut c, gl::BLEND_SRC), [gl::SRC_COLOR]);
    assert_eq!(enums(&mut c, gl::BLEND_DST_RGB), [gl::DST_COLOR]);
    assert_eq!(enums(&mut c, gl::BLEND_SRC_ALPHA), [gl::CONSTANT_ALPHA]);
    assert_eq!(enums(&mut c, gl::BLEND_DST_ALPHA), [gl::ONE_MINUS_CONSTANT_ALPHA]);
    assert_eq!(enums(&mut c, gl::BLEND_EQUATION_RGB), [gl::FUNC_SUBTRACT]);
    assert_eq!(enums(&mut c, gl::BLEND_EQUATION_ALPHA), [gl::MIN]);
    // A bad enum anywhere: INVALID_ENUM, and nothing changes.
    c.gl_blend_func_separate(gl::ONE, gl::ONE, gl::ONE, gl::MIN);
    assert_eq!(c.gl_get_error(), gl::INVALID_ENUM);
    assert_eq!(enums(&mut c, gl::BLEND_SRC), [gl::SRC_COLOR]);
    c.gl_blend_equation(gl::ONE);
    assert_eq!(c.gl_get_error(), gl::INVALID_ENUM);
    assert_eq!(enums(&mut c, gl::BLEND_EQUATION), [gl::FUNC_SUBTRACT]);
    // The colour is clamped when specified (GL 1.4 §4.1.8), as Mesa returns it.
    c.gl_blend_color(1.5, -0.5, 0.25, 2.0);
    match c.get_state(gl::BLEND_COLOR) {
        Ok(StateValue::Normalized(v)) => assert_eq!(v, [1.0, 0.0, 0.25, 1.0]),
        other => panic!("{other:?}"),
    }
    assert_eq!(c.gl_get_error(), 0);
}
