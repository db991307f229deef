//! GL call semantics at the Context level: sticky errors (§2.5), Begin/End rules (§2.6.3),
//! display lists (§5.4), the attribute stack (§6.1.14) and glGet conversions (§6.1.2).

use glimmer::{gl, Capability, Context, GlError};

fn ctx() -> Context {
    Context::new(16, 16).expect("16x16 context")
}

#[test]
fn first_error_sticks_until_read() {
    let mut c = ctx();
    c.gl_enable(0xFFFF); // INVALID_ENUM
    c.gl_point_size(-1.0); // INVALID_VALUE, not recorded: the first error is kept
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
    assert_eq!(c.get_error(), None);
}

#[test]
fn light_inside_begin_end_is_invalid_operation_but_material_is_allowed() {
    let mut c = ctx();
    c.gl_begin(gl::TRIANGLES);
    c.gl_materialfv(gl::FRONT, gl::SHININESS, &[10.0]);
    c.gl_lightfv(gl::LIGHT0, gl::DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
    c.gl_end();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    let mut shininess = [0.0f32; 1];
    c.gl_get_materialfv(gl::FRONT, gl::SHININESS, &mut shininess);
    assert_eq!(shininess[0], 10.0, "glMaterial between Begin and End takes effect");
    let mut diffuse = [0.0f32; 4];
    c.gl_get_lightfv(gl::LIGHT0, gl::DIFFUSE, &mut diffuse);
    assert_eq!(diffuse, [1.0, 1.0, 1.0, 1.0], "the failed glLight changed nothing");
}

#[test]
fn begin_end_misuse() {
    let mut c = ctx();
    c.gl_end();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "End without Begin");
    c.gl_begin(0x1234);
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum), "bad primitive mode");
    c.gl_begin(gl::POINTS);
    c.gl_begin(gl::POINTS);
    c.gl_end();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "nested Begin");
    c.gl_begin(gl::POINTS);
    assert_eq!(c.get_error(), None, "glGetError between Begin and End returns 0 …");
    c.gl_end();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "… and records INVALID_OPERATION");
}

#[test]
fn matrix_stack_errors() {
    let mut c = ctx();
    c.gl_pop_matrix();
    assert_eq!(c.get_error(), Some(GlError::StackUnderflow));
    for _ in 0..31 {
        c.gl_push_matrix();
    }
    assert_eq!(c.get_error(), None, "31 pushes fit on a 32-deep modelview stack");
    c.gl_push_matrix();
    assert_eq!(c.get_error(), Some(GlError::StackOverflow));
    assert_eq!(c.get(gl::MODELVIEW_STACK_DEPTH).unwrap().as_integers(), vec![32]);
}

#[test]
fn compile_only_list_does_not_execute_until_called() {
    let mut c = ctx();
    let list = c.gl_gen_lists(1);
    assert_eq!(list, 1);
    c.gl_new_list(list, gl::COMPILE);
    c.gl_enable(gl::LIGHTING);
    c.gl_materialfv(gl::FRONT, gl::SHININESS, &[64.0]);
    c.gl_end_list();
    assert!(!c.is_enabled(Capability::Lighting), "COMPILE records without executing");
    c.gl_call_list(list);
    assert!(c.is_enabled(Capability::Lighting));
    let mut s = [0.0f32];
    c.gl_get_materialfv(gl::FRONT, gl::SHININESS, &mut s);
    assert_eq!(s[0], 64.0);
    assert_eq!(c.get_error(), None);
}

#[test]
fn compile_and_execute_and_nested_lists() {
    let mut c = ctx();
    let base = c.gl_gen_lists(2);
    c.gl_new_list(base, gl::COMPILE_AND_EXECUTE);
    c.gl_enable(gl::LIGHT3);
    c.gl_end_list();
    assert!(c.is_enabled(Capability::Light(3)), "COMPILE_AND_EXECUTE executes at once");
    c.gl_disable(gl::LIGHT3);
    c.gl_new_list(base + 1, gl::COMPILE);
    c.gl_call_list(base); // nested: resolved when base + 1 runs
    c.gl_end_list();
    assert!(!c.is_enabled(Capability::Light(3)));
    c.gl_call_list(base + 1);
    assert!(c.is_enabled(Capability::Light(3)));
    assert!(c.gl_is_list(base) && c.gl_is_list(base + 1));
    c.gl_delete_lists(base, 2);
    assert!(!c.gl_is_list(base));
}

#[test]
fn list_errors() {
    let mut c = ctx();
    c.gl_new_list(0, gl::COMPILE);
    assert_eq!(c.get_error(), Some(GlError::InvalidValue), "list name 0");
    c.gl_new_list(1, 0x1234);
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum), "bad list mode");
    c.gl_end_list();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "EndList without NewList");
    c.gl_new_list(1, gl::COMPILE);
    c.gl_new_list(2, gl::COMPILE);
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "NewList inside NewList");
    c.gl_end_list();
}

#[test]
fn errors_of_listed_commands_are_raised_when_the_list_runs() {
    let mut c = ctx();
    c.gl_new_list(5, gl::COMPILE);
    // §2.14.2: a spot cutoff of 100 is outside [0,90] ∪ {180}.
    c.gl_lightfv(gl::LIGHT0, gl::SPOT_CUTOFF, &[100.0]);
    c.gl_end_list();
    assert_eq!(c.get_error(), None, "compiling records without validating");
    c.gl_call_list(5);
    assert_eq!(c.get_error(), Some(GlError::InvalidValue));
}

#[test]
fn push_pop_attrib_restores_only_the_saved_groups() {
    let mut c = ctx();
    c.gl_push_attrib(gl::LIGHTING_BIT);
    c.gl_enable(gl::LIGHTING);
    c.gl_shade_model(gl::FLAT);
    c.gl_light_modelfv(gl::LIGHT_MODEL_TWO_SIDE, &[1.0]);
    c.gl_enable(gl::DEPTH_TEST); // not in LIGHTING_BIT
    c.gl_pop_attrib();
    assert!(!c.is_enabled(Capability::Lighting));
    assert_eq!(c.get(gl::SHADE_MODEL).unwrap().as_integers(), vec![gl::SMOOTH as i32]);
    assert_eq!(c.get(gl::LIGHT_MODEL_TWO_SIDE).unwrap().as_booleans(), vec![false]);
    assert!(c.is_enabled(Capability::DepthTest), "DEPTH_TEST is not part of LIGHTING_BIT");

    c.gl_push_attrib(gl::ENABLE_BIT);
    c.gl_disable(gl::DEPTH_TEST);
    c.gl_enable(gl::CULL_FACE);
    c.gl_pop_attrib();
    assert!(c.is_enabled(Capability::DepthTest) && !c.is_enabled(Capability::CullFace));

    c.gl_pop_attrib();
    assert_eq!(c.get_error(), Some(GlError::StackUnderflow));
    for _ in 0..16 {
        c.gl_push_attrib(gl::CURRENT_BIT);
    }
    assert_eq!(c.get_error(), None);
    c.gl_push_attrib(gl::CURRENT_BIT);
    assert_eq!(c.get_error(), Some(GlError::StackOverflow), "MAX_ATTRIB_STACK_DEPTH is 16");
}

#[test]
fn get_conversions() {
    let mut c = ctx();
    // Current colour (1,1,1,1) as integers: §6.1.2 maps 1.0 to the largest integer.
    assert_eq!(c.get(gl::CURRENT_COLOR).unwrap().as_integers(), vec![i32::MAX; 4]);
    // The viewport is the framebuffer size initially.
    assert_eq!(c.get(gl::VIEWPORT).unwrap().as_integers(), vec![0, 0, 16, 16]);
    // Mesa llvmpipe maps matrix elements like colours for glGetIntegerv: 1 → INT_MAX, 0.5 → (2^32−1)·0.5−1)/2.
    c.gl_translatef(0.5, -2.6, 0.0);
    let m = c.get(gl::MODELVIEW_MATRIX).unwrap();
    assert_eq!(m.as_floats()[12..15], [0.5, -2.6, 0.0]);
    assert_eq!(m.as_integers()[0], i32::MAX);
    assert_eq!(m.as_integers()[12..15], [1073741823, i32::MIN, 0]);
    // Valid capabilities without an implementation are stored (MULTISAMPLE starts enabled), not errors.
    assert!(c.gl_is_enabled(gl::MULTISAMPLE) && !c.gl_is_enabled(gl::ALPHA_TEST));
    c.gl_enable(gl::ALPHA_TEST);
    assert!(c.gl_is_enabled(gl::ALPHA_TEST));
    assert_eq!(c.get_error(), None);
    assert_eq!(c.get(gl::DEPTH_BITS).unwrap().as_integers(), vec![24]);
    assert!(c.get(0x9999).is_none());
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
}

#[test]
fn color_material_latches_on_enable_and_tracks_color() {
    let mut c = ctx();
    c.gl_color4f(0.1, 0.2, 0.3, 0.4);
    c.gl_color_material(gl::FRONT, gl::DIFFUSE);
    c.gl_enable(gl::COLOR_MATERIAL);
    let mut d = [0.0f32; 4];
    c.gl_get_materialfv(gl::FRONT, gl::DIFFUSE, &mut d);
    assert_eq!(d, [0.1, 0.2, 0.3, 0.4], "§2.14.3: enabling copies the current colour at once");
    c.gl_get_materialfv(gl::BACK, gl::DIFFUSE, &mut d);
    assert_eq!(d, [0.8, 0.8, 0.8, 1.0], "the back face is not tracked");
    c.gl_color4f(1.0, 0.0, 0.0, 1.0);
    c.gl_get_materialfv(gl::FRONT, gl::DIFFUSE, &mut d);
    assert_eq!(d, [1.0, 0.0, 0.0, 1.0]);
    c.gl_disable(gl::COLOR_MATERIAL);
    c.gl_color4f(0.0, 1.0, 0.0, 1.0);
    c.gl_get_materialfv(gl::FRONT, gl::DIFFUSE, &mut d);
    assert_eq!(d, [1.0, 0.0, 0.0, 1.0], "the replacement stays after disabling");
}

#[test]
fn unknown_capability_is_invalid_enum() {
    let mut c = ctx();
    c.gl_enable(gl::LIGHT0 + 8); // GL_MAX_LIGHTS is 8
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
    c.gl_enable(gl::VERTEX_ARRAY); // client state is not a server capability (the C ABI maps it)
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
    assert!(!c.gl_is_enabled(0x1234));
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
}

#[test]
fn absurd_sizes_are_refused_before_allocating() {
    assert!(Context::new(100_000, 100_000).is_err());
    assert!(Context::new(0, 10).is_err());
}

#[test]
fn pop_enable_bit_restores_light_enables() {
    // §6.1.14: ENABLE_BIT covers LIGHT0..7. Mesa 22.3.6 keeps LIGHT5 on here (a Mesa bug, documented
    // in conformance/expected-differences.txt as quirk_pop_enable_lights); glimmer follows the spec.
    let mut c = ctx();
    c.gl_enable(gl::LIGHT2);
    c.gl_push_attrib(gl::ENABLE_BIT);
    c.gl_enable(gl::LIGHT5);
    c.gl_disable(gl::LIGHT2);
    c.gl_pop_attrib();
    assert!(!c.is_enabled(Capability::Light(5)));
    assert!(c.is_enabled(Capability::Light(2)));
}
