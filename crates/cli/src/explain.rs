//! `glimmer explain`: one pixel's colour, derived again on the CPU from the state that was
//! current when each part was drawn (captured by `render`), term by term.
//!
//! Pixel coordinates are image coordinates: x to the right and y down from the top-left
//! corner of the PNG, so GL's window row is height − 1 − y. The sample is the pixel centre.

use std::fmt::Write as _;

use glimmer::{Face, FrontFace, Vec4};

use crate::render::{DrawRecord, Frame, Prepared};

/// The triangle that wins the depth test at a pixel.
#[derive(Clone, Debug)]
pub struct Hit {
    pub draw: usize,
    pub triangle: usize,
    pub vertices: [u32; 3],
    /// Perspective-correct barycentric weights at the pixel centre (they weight the vertex colours).
    pub weights: [f64; 3],
    /// Window-space (screen-linear) barycentrics.
    pub screen_weights: [f64; 3],
    /// Window depth in [0, 1].
    pub depth: f64,
    pub front_facing: bool,
}

/// What explain found.
pub struct PixelExplanation {
    pub text: String,
    /// The colour derived on the CPU (RGBA8), None if no triangle covers the pixel.
    pub computed: Option<[u8; 4]>,
    /// What render wrote there.
    pub rendered: [u8; 4],
}

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Solve Σ aᵢ·(xᵢ − x·wᵢ) = 0, Σ aᵢ·(yᵢ − y·wᵢ) = 0, Σ aᵢ = 1 for the clip-space weights
/// of the point that projects to NDC (x, y): the perspective-correct barycentrics.
fn clip_weights(clip: &[Vec4; 3], x: f64, y: f64) -> Option<[f64; 3]> {
    let row = |f: &dyn Fn(&Vec4) -> f64| [f(&clip[0]), f(&clip[1]), f(&clip[2])];
    let m = [row(&|c| c.x as f64 - x * c.w as f64), row(&|c| c.y as f64 - y * c.w as f64), [1.0; 3]];
    let d = det3(m);
    if d == 0.0 || !d.is_finite() {
        return None;
    }
    // Cramer's rule with right-hand side (0, 0, 1).
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let mut mk = m;
        for (r, rhs) in [0.0, 0.0, 1.0].into_iter().enumerate() {
            mk[r][k] = rhs;
        }
        *o = det3(mk) / d;
    }
    Some(out)
}

/// Signed area sign in window space, valid through clipping: det of the (x, y, w) rows.
fn counter_clockwise(clip: &[Vec4; 3]) -> bool {
    let r = |c: &Vec4| [c.x as f64, c.y as f64, c.w as f64];
    det3([r(&clip[0]), r(&clip[1]), r(&clip[2])]) > 0.0
}

fn is_culled(rec: &DrawRecord, front: bool) -> bool {
    match rec.cull {
        None => false,
        Some(Face::Front) => front,
        Some(Face::Back) => !front,
        Some(Face::FrontAndBack) => true,
    }
}

/// The front-most triangle covering image pixel (x, y) (depth test LESS: the first drawn wins ties).
pub fn find_hit(p: &Prepared, frame: &Frame, x: u32, y: u32) -> Option<Hit> {
    let (w, h) = (frame.width as f64, frame.height as f64);
    let xw = x as f64 + 0.5;
    let yw = (frame.height - 1 - y) as f64 + 0.5;
    let (xn, yn) = (2.0 * xw / w - 1.0, 2.0 * yw / h - 1.0);
    let mut best: Option<Hit> = None;
    for (di, rec) in frame.draws.iter().enumerate() {
        let part = &p.objects[rec.object][rec.part];
        let mvp = rec.projection * rec.modelview;
        for (ti, tri) in part.triangles().into_iter().enumerate() {
            let clip = tri.map(|i| mvp * part.positions[i as usize].extend(1.0));
            let Some(a) = clip_weights(&clip, xn, yn) else { continue };
            if a.iter().any(|&ai| ai < 0.0) {
                continue;
            }
            let wsum: f64 = (0..3).map(|i| a[i] * clip[i].w as f64).sum();
            if wsum <= 0.0 {
                continue;
            }
            let z_ndc = (0..3).map(|i| a[i] * clip[i].z as f64).sum::<f64>() / wsum;
            if !(-1.0..=1.0).contains(&z_ndc) {
                continue; // clipped by the near or far plane
            }
            let ccw = counter_clockwise(&clip);
            let front = ccw == (rec.front_face == FrontFace::Ccw);
            if is_culled(rec, front) {
                continue;
            }
            let depth = (z_ndc + 1.0) / 2.0;
            if best.as_ref().is_some_and(|b| b.depth <= depth) {
                continue;
            }
            let sw: [f64; 3] = std::array::from_fn(|i| a[i] * clip[i].w as f64 / wsum);
            best = Some(Hit {
                draw: di,
                triangle: ti,
                vertices: tri,
                weights: a,
                screen_weights: sw,
                depth,
                front_facing: front,
            });
        }
    }
    best
}


/// Float colour to RGBA8 as the rasterizer converts it (Mesa llvmpipe: round to nearest, ties to even).
fn to_u8(c: f64) -> u8 {
    glimmer::raster::color_to_unorm8(c as f32)
}

fn fmt_v(v: &[f32]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.5}")).collect();
    format!("({})", parts.join(", "))
}

/// Explain image pixel (x, y) of `frame` (rendered from `p`).
pub fn explain_pixel(p: &Prepared, frame: &Frame, x: u32, y: u32) -> PixelExplanation {
    let rendered = frame.pixel(x, y);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "pixel ({x}, {y}) in image coordinates (top-left origin) = GL window ({x}, {}), sample at its centre",
        frame.height - 1 - y
    );
    let Some(hit) = find_hit(p, frame, x, y) else {
        let _ = writeln!(t, "no triangle covers this pixel: it keeps the clear colour {:?}", p.scene.image.clear_color.0);
        let computed = p.scene.image.clear_color.0.map(|c| to_u8(c as f64));
        let _ = writeln!(t, "clear colour as RGBA8 {computed:?}; render wrote {rendered:?}");
        return PixelExplanation { text: t, computed: Some(computed), rendered };
    };
    let rec = &frame.draws[hit.draw];
    let part = &p.objects[rec.object][rec.part];
    let o = &p.scene.objects[rec.object];
    let _ = writeln!(
        t,
        "triangle {} of {} part {} (vertices {:?}), window depth {:.6}",
        hit.triangle,
        crate::scene::object_label(rec.object, o),
        rec.part,
        hit.vertices,
        hit.depth
    );
    let facing = if hit.front_facing { "front" } else { "back" };
    let two_side = rec.lighting.model.two_side && rec.lit;
    let _ = writeln!(
        t,
        "facing: {facing} (glFrontFace {:?}); colours used: {}",
        rec.front_face,
        if two_side && !hit.front_facing {
            "back (two-sided lighting)"
        } else if two_side {
            "front (two-sided lighting)"
        } else {
            "front (one-sided lighting: back faces use the front colours)"
        }
    );

    let mut primaries = [Vec4::ZERO; 3];
    let mut secondaries = [Vec4::ZERO; 3];
    for (k, &vi) in hit.vertices.iter().enumerate() {
        let obj = part.positions[vi as usize];
        let eye = rec.modelview * obj.extend(1.0);
        let _ = writeln!(t, "\n--- vertex {k} (index {vi}) ---");
        let _ = writeln!(t, "object {}  eye {}", fmt_v(&obj.to_array()), fmt_v(&eye.to_array()));
        let (primary, secondary) = if rec.lit {
            // §2.11.3: the inverse transpose of the modelview's upper 3×3, normalised with
            // GL_NORMALIZE; the renderer's own transform, so the same bits.
            let n = rec.normals.apply(part.normals[vi as usize]);
            let ex = glimmer::lighting::explain(&rec.lighting, eye, n, rec.color);
            let _ = write!(t, "{ex}");
            let c = ex.colors;
            if two_side && !hit.front_facing {
                (c.back_primary, c.back_secondary)
            } else {
                (c.front_primary, c.front_secondary)
            }
        } else {
            let _ = writeln!(t, "lighting disabled: the current colour {}", fmt_v(&rec.color.to_array()));
            (rec.color.clamp(Vec4::ZERO, Vec4::ONE), Vec4::new(0.0, 0.0, 0.0, 1.0))
        };
        let _ = writeln!(
            t,
            "vertex colours: primary {}, secondary {}",
            fmt_v(&primary.to_array()),
            fmt_v(&secondary.to_array())
        );
        primaries[k] = primary;
        secondaries[k] = secondary;
    }
    let _ = writeln!(t, "\n--- interpolation ---");
    let _ = writeln!(
        t,
        "weights (perspective-correct) {:.6} {:.6} {:.6}; window-space barycentrics {:.6} {:.6} {:.6}",
        hit.weights[0], hit.weights[1], hit.weights[2], hit.screen_weights[0], hit.screen_weights[1], hit.screen_weights[2]
    );
    let interpolate = |colors: &[Vec4; 3]| -> [f64; 4] {
        if rec.flat {
            colors[2].to_array().map(f64::from)
        } else {
            std::array::from_fn(|c| (0..3).map(|k| hit.weights[k] * colors[k][c] as f64).sum())
        }
    };
    if rec.flat {
        let _ = writeln!(t, "flat shading: the provoking (last) vertex's colours");
    }
    let primary = interpolate(&primaries);
    let secondary = interpolate(&secondaries);
    // §3.9 colour sum, per fragment: primary + secondary RGB (clamped), primary alpha.
    let color: [f64; 4] = std::array::from_fn(|c| if c == 3 { primary[3] } else { (primary[c] + secondary[c]).min(1.0) });
    let _ = writeln!(
        t,
        "interpolated primary {} + secondary {} (colour sum, §3.9)",
        fmt_v(&primary.map(|c| c as f32)),
        fmt_v(&secondary.map(|c| c as f32))
    );
    let computed = color.map(to_u8);
    let _ = writeln!(
        t,
        "final colour {} = RGBA8 {computed:?}",
        fmt_v(&color.map(|c| c as f32))
    );
    let max_diff = (0..4).map(|i| (computed[i] as i32 - rendered[i] as i32).abs()).max().unwrap_or(0);
    let verdict = if max_diff <= 1 { "agree within 1/255" } else { "DISAGREE" };
    let _ = writeln!(t, "render wrote RGBA8 {rendered:?}: {verdict} (largest difference {max_diff}/255)");
    PixelExplanation { text: t, computed: Some(computed), rendered }
}
