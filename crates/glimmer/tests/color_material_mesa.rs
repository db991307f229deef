//! glMaterial × COLOR_MATERIAL as Mesa 22.3.6 llvmpipe does it (crates/glimmer/src/material_flush.rs).
//!
//! Every expected value here was measured on Mesa through OSMesa (a small interpreter of call
//! sequences, one fresh context per sequence; conformance/programs/quirk_colormat_latch.c pins
//! the main cases in the suite). The scene makes a pixel read the front diffuse directly: LIGHT0
//! at its defaults (diffuse 1, direction (0,0,1)), LIGHT_MODEL_AMBIENT 0, material specular and
//! emission 0, a quad over the whole viewport with normal (0,0,1), so colour = 1 · (n·l = 1) ·
//! diffuse, e.g. diffuse 0.5 → round(0.5 · 255) = 128 (Mesa read 128).
//! The §2.14.3 reading would give the current colour (white, 255) wherever Mesa shows the glMaterial.

use glimmer::{gl, Context};

const HALF: [f32; 4] = [0.5, 0.5, 0.5, 1.0];
const WHITE: [f32; 4] = [1.0; 4];

fn ctx() -> Context {
    let mut c = Context::new(8, 8).expect("8x8 context");
    c.gl_enable(gl::LIGHTING);
    c.gl_enable(gl::LIGHT0);
    c.gl_light_modelfv(gl::LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
    c
}

/// A quad over the viewport, optionally with a glColor after glBegin.
fn quad(c: &mut Context, color: Option<[f32; 4]>) {
    c.gl_normal3f(0.0, 0.0, 1.0);
    c.gl_begin(gl::QUADS);
    if let Some([r, g, b, a]) = color {
        c.gl_color4f(r, g, b, a);
    }
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        c.gl_vertex4f(x, y, 0.0, 1.0);
    }
    c.gl_end();
}

/// The red channel at the centre (glFinish first, as the measurements did).
fn pixel(c: &mut Context) -> u8 {
    c.gl_finish();
    c.gl_read_pixels_rgba8(4, 4, 1, 1)[0]
}

fn front(c: &mut Context, pname: u32) -> [f32; 4] {
    let mut v = [0.0; 4];
    c.gl_get_materialfv(gl::FRONT, pname, &mut v);
    v
}

/// Red Book colormat.c at init: glMaterial(DIFFUSE), glColorMaterial, glEnable, no glColor.
fn colormat_init(c: &mut Context) {
    c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &HALF);
    c.gl_color_material(gl::FRONT, gl::DIFFUSE);
    c.gl_enable(gl::COLOR_MATERIAL);
}

fn rgb(v: [f32; 4]) -> [f32; 3] {
    [v[0], v[1], v[2]]
}

#[test]
fn pending_glmaterial_wins_over_the_enable_latch() {
    let mut c = ctx();
    colormat_init(&mut c);
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 128, "Mesa: 0.502 (diffuse 0.5), not white");
    assert_eq!(front(&mut c, gl::DIFFUSE), HALF);
    // A query right after the enable flushes too: it already answers 0.5.
    let mut c = ctx();
    colormat_init(&mut c);
    assert_eq!(front(&mut c, gl::DIFFUSE), HALF);
}

#[test]
fn quirk_case_c_colour_before_enable_does_not_latch() {
    // quirk_colormat_latch.c case C: glMaterial(F&B, 0.8 grey), glColor(0.1,0.2,0.3), glEnable.
    let mut c = ctx();
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    c.gl_color4f(0.1, 0.2, 0.3, 1.0);
    c.gl_color_material(gl::FRONT_AND_BACK, gl::DIFFUSE);
    c.gl_enable(gl::COLOR_MATERIAL);
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 204, "Mesa: 0.8 · 255 = 204 (the spec: 0.1 · 255 = 26)");
    assert_eq!(front(&mut c, gl::DIFFUSE), [0.8, 0.8, 0.8, 1.0]);
}

#[test]
fn a_flushed_glmaterial_lets_the_latch_work() {
    // glGetMaterial (case B), glGet(CURRENT_COLOR) and glPushAttrib copy the pending values
    // before the enable: then the enable latches white.
    for flush in 0..3 {
        let mut c = ctx();
        c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &HALF);
        c.gl_color_material(gl::FRONT, gl::DIFFUSE);
        match flush {
            0 => drop(front(&mut c, gl::DIFFUSE)),
            1 => drop(c.get(gl::CURRENT_COLOR)),
            _ => c.gl_push_attrib(gl::LIGHTING_BIT),
        }
        c.gl_enable(gl::COLOR_MATERIAL);
        quad(&mut c, None);
        assert_eq!(pixel(&mut c), 255, "flush {flush}");
        assert_eq!(front(&mut c, gl::DIFFUSE), WHITE, "flush {flush}");
    }
    // glIsEnabled and glGetIntegerv(COLOR_MATERIAL_PARAMETER) do not flush: still 0.5.
    let mut c = ctx();
    c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &HALF);
    c.gl_color_material(gl::FRONT, gl::DIFFUSE);
    c.gl_is_enabled(gl::COLOR_MATERIAL);
    drop(c.get(gl::COLOR_MATERIAL_PARAMETER));
    c.gl_enable(gl::COLOR_MATERIAL);
    assert_eq!(front(&mut c, gl::DIFFUSE), HALF);
}

#[test]
fn stored_vertices_make_the_enable_flush_first() {
    // A draw just before: Mesa's enable does a full flush, the latch works (white).
    let mut c = ctx();
    quad(&mut c, None);
    colormat_init(&mut c);
    assert_eq!(front(&mut c, gl::DIFFUSE), WHITE);
    // A glLightfv that changes nothing (Mesa returns early) keeps the vertices stored: white.
    let mut c = ctx();
    quad(&mut c, None);
    c.gl_lightfv(gl::LIGHT0, gl::DIFFUSE, &WHITE);
    colormat_init(&mut c);
    assert_eq!(front(&mut c, gl::DIFFUSE), WHITE);
    // A real state change, glClear or glFinish in between flushes them: the glMaterial wins again.
    for step in 0..3 {
        let mut c = ctx();
        quad(&mut c, None);
        match step {
            0 => c.gl_enable(gl::NORMALIZE),
            1 => c.gl_clear(gl::COLOR_BUFFER_BIT),
            _ => c.gl_finish(),
        }
        colormat_init(&mut c);
        assert_eq!(front(&mut c, gl::DIFFUSE), HALF, "step {step}");
    }
}

#[test]
fn only_a_new_colour_relatches() {
    // glColor(0.3,0.6,0.9) after the enable: tracked again, 0.3/0.6/0.9.
    let mut c = ctx();
    colormat_init(&mut c);
    c.gl_color4f(0.3, 0.6, 0.9, 1.0);
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 76, "0.3 · 255 = 76.5; Mesa read 76 (0.298)");
    assert_eq!(rgb(front(&mut c, gl::DIFFUSE)), [0.3, 0.6, 0.9]);
    // The same colour as the current one (white) changes nothing; nor does 0.2 then white again.
    for colors in [&[WHITE][..], &[[0.2, 0.2, 0.2, 1.0], WHITE]] {
        let mut c = ctx();
        colormat_init(&mut c);
        for &[r, g, b, a] in colors {
            c.gl_color4f(r, g, b, a);
        }
        quad(&mut c, None);
        assert_eq!(pixel(&mut c), 128);
        assert_eq!(front(&mut c, gl::DIFFUSE), HALF);
    }
}

#[test]
fn vertices_with_a_colour_are_lit_with_it_even_when_the_material_stays() {
    let mut c = ctx();
    colormat_init(&mut c);
    quad(&mut c, Some(WHITE));
    assert_eq!(pixel(&mut c), 255, "the vertex colour drives the lighting");
    assert_eq!(front(&mut c, gl::DIFFUSE), HALF, "but white is not a new colour: 0.5 stays");
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 128, "a draw without colour uses the material again");
    // Without a flush in between, the second draw still carries the colour (Mesa: 255).
    let mut c = ctx();
    colormat_init(&mut c);
    quad(&mut c, Some(WHITE));
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 255);
}

#[test]
fn glcolormaterial_and_disable_after_the_latch() {
    // glColorMaterial(FRONT, AMBIENT) while enabled: diffuse keeps 0.5, ambient takes white.
    let mut c = ctx();
    colormat_init(&mut c);
    c.gl_color_material(gl::FRONT, gl::AMBIENT);
    assert_eq!(front(&mut c, gl::DIFFUSE), HALF);
    assert_eq!(front(&mut c, gl::AMBIENT), WHITE);
    // glDisable: 0.5 stays; glDisable then glEnable: nothing is pending any more, white.
    let mut c = ctx();
    colormat_init(&mut c);
    c.gl_disable(gl::COLOR_MATERIAL);
    assert_eq!(front(&mut c, gl::DIFFUSE), HALF);
    let mut c = ctx();
    colormat_init(&mut c);
    c.gl_disable(gl::COLOR_MATERIAL);
    c.gl_enable(gl::COLOR_MATERIAL);
    assert_eq!(front(&mut c, gl::DIFFUSE), WHITE);
}

#[test]
fn glmaterial_of_a_tracked_parameter_is_ignored() {
    let mut c = ctx();
    c.gl_color_material(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE);
    c.gl_enable(gl::COLOR_MATERIAL);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &HALF);
    assert_eq!(front(&mut c, gl::DIFFUSE), WHITE);
}

#[test]
fn pop_attrib_and_pending_glmaterial() {
    // Nothing stored: a glMaterial between glPushAttrib(LIGHTING) and glPopAttrib survives the pop.
    let mut c = ctx();
    c.gl_push_attrib(gl::LIGHTING_BIT);
    c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &HALF);
    c.gl_pop_attrib();
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 128, "Mesa: 0.502");
    // Once the push copied an earlier glMaterial (0.3), the pop restores it (0.3 · 255 = 77 → 0.298).
    let mut c = ctx();
    c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &[0.3, 0.3, 0.3, 1.0]);
    c.gl_push_attrib(gl::LIGHTING_BIT);
    c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &HALF);
    c.gl_pop_attrib();
    assert_eq!(front(&mut c, gl::DIFFUSE), [0.3, 0.3, 0.3, 1.0]);
    // After the latch, push/pop saves Mesa's latched white and restores it over the pending 0.5.
    let mut c = ctx();
    colormat_init(&mut c);
    c.gl_push_attrib(gl::LIGHTING_BIT);
    c.gl_pop_attrib();
    assert_eq!(front(&mut c, gl::DIFFUSE), WHITE);
}

#[test]
fn display_lists_flush_at_new_end_and_call() {
    // conformance display_lists.c tile 7: glNewList/glEndList flush what is pending, so the list's
    // glPushAttrib finds nothing to copy and its glMaterial(red) outlives the glPopAttrib (Mesa: red).
    let red = [1.0, 0.0, 0.0, 1.0];
    let mut c = ctx();
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    c.gl_new_list(1, gl::COMPILE);
    c.gl_push_attrib(gl::LIGHTING_BIT);
    c.gl_materialfv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &red);
    c.gl_pop_attrib();
    c.gl_end_list();
    c.gl_call_list(1);
    quad(&mut c, None);
    assert_eq!(pixel(&mut c), 255, "Mesa: red 1.0");
    assert_eq!(front(&mut c, gl::DIFFUSE), red);
    // glCallList copies the pending glMaterial first: the list's glColorMaterial + glEnable latch white.
    let mut c = ctx();
    c.gl_new_list(1, gl::COMPILE);
    c.gl_color_material(gl::FRONT, gl::DIFFUSE);
    c.gl_enable(gl::COLOR_MATERIAL);
    quad(&mut c, None);
    c.gl_end_list();
    c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &HALF);
    c.gl_call_list(1);
    assert_eq!(front(&mut c, gl::DIFFUSE), WHITE);
}
