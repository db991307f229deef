//! The batch path: light many vertices with one [`LightingSetup`].

use crate::color_material::replace_tracked;
use crate::explain::vertex_point;
use crate::face::shade_face;
use crate::setup::{FaceSetup, LightGeometry, LightingSetup, Products, base_color};
use glimmer_state::{MAX_LIGHTS, Vec3, Vec4, VertexColors};

/// Light a batch of vertices (§2.14.1) and clamp (§2.14.6).
///
/// `eye` are eye-space positions (w kept), `normals` eye-space normals (already transformed
/// and normalised by the caller), `colors` the current colours (used only where COLOR_MATERIAL
/// tracks them). Writes front primary/secondary and back primary/secondary colours to `out`
/// (back = front when TWO_SIDE is off). Assumes lighting is enabled.
///
/// Lights `n` vertices and returns `n`: the length of `out` and `normals`, further limited by
/// `eye` only if [`LightingSetup::needs_positions`] and by `colors` only if
/// [`LightingSetup::needs_colors`] (so unused inputs may be empty slices).
pub fn light_vertices(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) -> usize {
    let mut n = out.len().min(normals.len());
    if setup.needs_position {
        n = n.min(eye.len());
    }
    let track = setup.needs_colors();
    if track {
        n = n.min(colors.len());
    }
    let (eye, normals, colors, out) = (
        &eye[..n.min(eye.len())],
        &normals[..n],
        &colors[..n.min(colors.len())],
        &mut out[..n],
    );
    // Specialise the loop on the per-draw flags so the hot loop has no per-vertex mode tests.
    match (setup.needs_position, track, setup.two_side) {
        (false, false, false) => run::<false, false, false>(setup, eye, normals, colors, out),
        (false, false, true) => run::<false, false, true>(setup, eye, normals, colors, out),
        (false, true, false) => run::<false, true, false>(setup, eye, normals, colors, out),
        (false, true, true) => run::<false, true, true>(setup, eye, normals, colors, out),
        (true, false, false) => run::<true, false, false>(setup, eye, normals, colors, out),
        (true, false, true) => run::<true, false, true>(setup, eye, normals, colors, out),
        (true, true, false) => run::<true, true, false>(setup, eye, normals, colors, out),
        (true, true, true) => run::<true, true, true>(setup, eye, normals, colors, out),
    }
    n
}

/// The constants of one face for one vertex: the setup's, or rebuilt from the tracked colour.
#[inline(always)]
fn face_constants<'a>(
    setup: &'a LightingSetup,
    face: &'a FaceSetup,
    color: Vec4,
    scratch: &'a mut [Products; MAX_LIGHTS],
) -> (Vec3, f32, &'a [Products]) {
    let count = setup.light_count;
    match face.tracked {
        None => (face.base, face.alpha, &face.products[..count]),
        Some(mode) => {
            let mut m = face.material;
            // COLOR_MATERIAL (§2.14.3): the tracked parameters are this vertex's colour.
            replace_tracked(mode, color, &mut m);
            for (p, l) in scratch.iter_mut().zip(&setup.lights[..count]) {
                *p = Products::of(l, &m);
            }
            (
                base_color(&m, setup.scene_ambient),
                m.diffuse.w,
                &scratch[..count],
            )
        }
    }
}

#[inline(always)]
fn finish(setup: &LightingSetup, color: Vec3, specular: Vec3, alpha: f32) -> (Vec4, Vec4) {
    let (primary, secondary) = if setup.separate_specular {
        (color, specular)
    } else {
        (color + specular, Vec3::ZERO)
    };
    (
        primary.extend(alpha).clamp(Vec4::ZERO, Vec4::ONE),
        secondary.extend(1.0).clamp(Vec4::ZERO, Vec4::ONE),
    )
}

fn run<const POSITION: bool, const TRACK: bool, const TWO_SIDE: bool>(
    setup: &LightingSetup,
    eye: &[Vec4],
    normals: &[Vec3],
    colors: &[Vec4],
    out: &mut [VertexColors],
) {
    let count = setup.light_count;
    let mut geometry: [LightGeometry; MAX_LIGHTS] = setup.constant_geometry;
    let mut scratch = [Products::default(); MAX_LIGHTS];
    let [front, back] = &setup.faces;
    // Without positions or tracked colours a vertex's colours depend on its normal alone, so a
    // run of equal normals (flat faces, a constant current normal) is lit once (as Mesa does).
    for i in 0..out.len().min(normals.len()) {
        let n = normals[i];
        if !POSITION && !TRACK && i > 0 && normals[i - 1] == n {
            out[i] = out[i - 1];
            continue;
        }
        if POSITION {
            setup.vertex_geometry(vertex_point(eye[i]), &mut geometry[..count]);
        }
        let color = if TRACK { colors[i] } else { Vec4::ZERO };
        let geo = &geometry[..count];

        let (base, alpha, products) = if TRACK {
            face_constants(setup, front, color, &mut scratch)
        } else {
            (front.base, front.alpha, &front.products[..count])
        };
        let (c, s) = shade_face(
            base,
            products,
            geo,
            n,
            front.shininess,
            setup.all_shininess_zero,
        );
        let (fp, fs) = finish(setup, c, s, alpha);

        if TWO_SIDE {
            // §2.14.1: the back colour uses the back material and −n.
            let (base, alpha, products) = if TRACK {
                face_constants(setup, back, color, &mut scratch)
            } else {
                (back.base, back.alpha, &back.products[..count])
            };
            let (c, s) = shade_face(
                base,
                products,
                geo,
                -n,
                back.shininess,
                setup.all_shininess_zero,
            );
            let (bp, bs) = finish(setup, c, s, alpha);
            out[i] = VertexColors {
                front_primary: fp,
                front_secondary: fs,
                back_primary: bp,
                back_secondary: bs,
            };
        } else {
            out[i] = VertexColors::both(fp, fs);
        }
    }
}
