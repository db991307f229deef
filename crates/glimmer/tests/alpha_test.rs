//! GL_ALPHA_TEST (§4.1.4) through the Rust API, the 8-bit comparison worked by hand. Every
//! function and reference on every 8-bit alpha, with depth, blending, points, lines, lighting
//! and lists, is pinned against Mesa by conformance/programs/alpha_test.c (tile hashes).

use glimmer::{gl, Capability, ClearMask, Context, DepthFunc};

/// A full-viewport quad of alpha `alpha` over a cleared black frame with the test
/// (`func`, `reference`): whether its colour was written.
fn passes(func: DepthFunc, reference: f32, alpha: f32) -> bool {
    let mut c = Context::new(4, 4).unwrap();
    c.clear(ClearMask::COLOR);
    c.enable(Capability::ALPHA_TEST);
    c.alpha_func(func, reference);
    c.gl_color4f(1.0, 1.0, 1.0, alpha);
    c.gl_rectf(-1.0, -1.0, 1.0, 1.0);
    c.framebuffer().read_rgba8(1, 1, 1, 1)[0] == 255
}

#[test]
fn alpha_and_reference_compare_in_8_bits() {
    // 0.5 → 128 (127.5 rounds up), 0.501 → 128 (127.76): equal in 8 bits, though greater in float.
    assert!(!passes(DepthFunc::Greater, 0.5, 0.501));
    assert!(passes(DepthFunc::Equal, 0.5, 0.501));
    // llvmpipe's conversion is x·(255/256) + 2^15 in f32, whose low 8 mantissa bits are the
    // value: 0.3·(255/256) = 0.298828…, 76.5/256, a tie that rounds to even, 76; 0.299 gives
    // 76.245 → 76 as well. Equal in 8 bits, though 0.299 < 0.3.
    assert!(passes(DepthFunc::Equal, 0.3, 0.299));
    assert!(!passes(DepthFunc::Less, 0.3, 0.299));
    // 0.296 → 75.48 → 75: less.
    assert!(passes(DepthFunc::Less, 0.3, 0.296));
    // The reference is clamped to [0, 1]: 1.5 acts as 1, which alpha 1 equals.
    assert!(passes(DepthFunc::Gequal, 1.5, 1.0));
    assert!(!passes(DepthFunc::Never, 0.0, 1.0));
    assert!(passes(DepthFunc::Always, 1.0, 0.0));
}

/// The test comes before the depth test: a fragment it discards writes no depth, so a quad
/// drawn behind it afterwards shows there.
#[test]
fn discarded_fragments_write_no_depth() {
    let mut c = Context::new(4, 4).unwrap();
    c.gl_enable(gl::DEPTH_TEST);
    c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    c.enable(Capability::ALPHA_TEST);
    c.alpha_func(DepthFunc::Greater, 0.5);
    // In front (window z 0.25), alpha 0.25: fails the alpha test.
    c.gl_color4f(1.0, 0.0, 0.0, 0.25);
    c.gl_begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        c.gl_vertex4f(x, y, -0.5, 1.0);
    }
    c.gl_end();
    c.gl_disable(gl::ALPHA_TEST);
    // Behind (window z 0.75): passes the depth test against the cleared 1.0.
    c.gl_color4f(0.0, 0.0, 1.0, 1.0);
    c.gl_begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        c.gl_vertex4f(x, y, 0.5, 1.0);
    }
    c.gl_end();
    assert_eq!(c.framebuffer().read_rgba8(2, 2, 1, 1), [0, 0, 255, 255]);
    assert_eq!(c.gl_get_error(), 0);
}

#[test]
fn alpha_state_is_checked_and_pushed() {
    let mut c = Context::new(4, 4).unwrap();
    assert_eq!(c.get_state(gl::ALPHA_TEST_FUNC), Ok(glimmer::StateValue::Enums(vec![gl::ALWAYS])));
    c.gl_alpha_func(gl::ZERO, 0.5);
    assert_eq!(c.gl_get_error(), gl::INVALID_ENUM);
    c.gl_alpha_func(gl::GREATER, 0.75);
    c.gl_enable(gl::ALPHA_TEST);
    c.gl_push_attrib(gl::COLOR_BUFFER_BIT);
    c.gl_alpha_func(gl::NEVER, 0.1);
    c.gl_disable(gl::ALPHA_TEST);
    c.gl_pop_attrib();
    // Table 6.21: the colour-buffer group holds the function, the reference and the enable.
    assert_eq!(c.get_state(gl::ALPHA_TEST_FUNC), Ok(glimmer::StateValue::Enums(vec![gl::GREATER])));
    assert_eq!(c.get_state(gl::ALPHA_TEST_REF), Ok(glimmer::StateValue::Normalized(vec![0.75])));
    assert!(c.gl_is_enabled(gl::ALPHA_TEST));
}
