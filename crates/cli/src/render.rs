//! A scene to GL calls on a [`glimmer::Context`], one frame at a time.
//!
//! Per frame: viewport and projection; the modelview starts as the identity, and lights
//! attached to the camera are set there; then the look-at, and the lights attached to the
//! world; then, for lights attached to an object, that object's transform between a
//! push and a pop. Finally every object between its own push and pop.

use std::path::Path;

use anyhow::{Context as _, Result};
use glimmer::{
    Capability, ClearMask, ColorControl, ColorMaterialMode, Face, FrontFace, Light, LightModel, Mat4,
    Material, MatrixMode, PrimitiveMode, ShadeModel, Vec3, Vec4,
};
use glimmer_mesh::MeshPrimitive;

use crate::animation::motion_matrix;
use crate::gl_trace::Gl;
use crate::material::MaterialValues;
use crate::scene::{
    Attachment, ColorControlName, ColorMaterialModeName, CullName, FaceName, FrontFaceName, LightSpec, ObjectSpec,
    Scene, ShadeName,
};
use crate::shapes::{build_parts, Part};

/// One part of an object, with its arrays in the form the Context takes.
pub struct DrawPart {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub indices: Vec<u32>,
    /// Some(n): consecutive triangle strips of n indices; None: triangles.
    pub strip_len: Option<usize>,
    pub front_face_clockwise: bool,
    pub material: Option<MaterialValues>,
}

impl DrawPart {
    pub fn from_part(p: &Part) -> DrawPart {
        let m = &p.mesh;
        DrawPart {
            positions: m.positions.iter().map(|&v| Vec3::from(v)).collect(),
            normals: m.normals.iter().map(|&v| Vec3::from(v)).collect(),
            indices: m.indices.clone(),
            strip_len: match m.primitive {
                MeshPrimitive::Triangles => None,
                MeshPrimitive::TriangleStrips { strip_len } => Some(strip_len),
            },
            front_face_clockwise: m.front_face_clockwise,
            material: p.material.as_ref().map(MaterialValues::from_obj),
        }
    }

    /// The triangles GL assembles, in drawing order (strip triangles with GL's vertex order).
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        match self.strip_len {
            None => self.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
            Some(n) if n >= 3 => {
                let mut out = Vec::new();
                for s in self.indices.chunks_exact(n) {
                    for i in 0..n - 2 {
                        out.push(if i % 2 == 0 { [s[i], s[i + 1], s[i + 2]] } else { [s[i + 1], s[i], s[i + 2]] });
                    }
                }
                out
            }
            Some(_) => Vec::new(),
        }
    }
}

/// A scene with its meshes built and OBJ files loaded, ready to render any number of frames.
pub struct Prepared {
    pub scene: Scene,
    /// Per object, its parts. Objects with the same shape parameters share one mesh.
    pub objects: Vec<std::rc::Rc<Vec<DrawPart>>>,
    pub warnings: Vec<String>,
}

fn same_shape(a: &ObjectSpec, b: &ObjectSpec) -> bool {
    a.shape == b.shape
        && a.size == b.size
        && a.radius == b.radius
        && a.slices == b.slices
        && a.stacks == b.stacks
        && a.inner_radius == b.inner_radius
        && a.outer_radius == b.outer_radius
        && a.sides == b.sides
        && a.rings == b.rings
        && a.base == b.base
        && a.height == b.height
        && a.subdivisions == b.subdivisions
        && a.path.as_ref().map(|p| p.get_ref()) == b.path.as_ref().map(|p| p.get_ref())
}

/// Build every object's meshes (a validated scene; `scene_dir` resolves OBJ paths).
pub fn prepare(scene: Scene, scene_dir: &Path) -> Result<Prepared> {
    let mut objects: Vec<std::rc::Rc<Vec<DrawPart>>> = Vec::with_capacity(scene.objects.len());
    let mut warnings = Vec::new();
    for (i, o) in scene.objects.iter().enumerate() {
        if let Some(j) = scene.objects[..i].iter().position(|p| same_shape(p, o)) {
            let shared = objects[j].clone();
            objects.push(shared);
            continue;
        }
        let label = crate::scene::object_label(i, o);
        let parts = build_parts(o, scene_dir, &mut warnings).with_context(|| label.clone())?;
        objects.push(std::rc::Rc::new(parts.iter().map(DrawPart::from_part).collect()));
    }
    Ok(Prepared { scene, objects, warnings })
}

/// What was current when one part was drawn: what `explain` needs to redo it on the CPU.
#[derive(Clone, Debug)]
pub struct DrawRecord {
    pub object: usize,
    pub part: usize,
    pub modelview: Mat4,
    /// How the renderer made eye normals for this draw (from the modelview's inverse as the
    /// context analysed it, see `Context::modelview_inverse`).
    pub normals: glimmer::geometry::NormalTransform,
    pub projection: Mat4,
    pub lighting: glimmer::state::LightingState,
    pub lit: bool,
    pub color: Vec4,
    pub flat: bool,
    pub cull: Option<Face>,
    pub front_face: FrontFace,
}

/// A rendered image, RGBA8, top row first.
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
    pub draws: Vec<DrawRecord>,
}

impl Frame {
    /// The pixel at image coordinates (x right, y down from the top-left corner).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2], self.rgba[i + 3]]
    }
}

fn v4(c: [f32; 4]) -> Vec4 {
    Vec4::from_array(c)
}

fn gl_err(e: glimmer::GlError, what: &str) -> anyhow::Error {
    anyhow::anyhow!("{what}: {e}")
}

/// The projection matrix calls for a `width`×`height` image.
fn set_projection(ctx: &mut Gl, scene: &Scene, width: u32, height: u32) -> Result<()> {
    ctx.matrix_mode(MatrixMode::Projection);
    ctx.load_identity();
    let aspect = width as f64 / height as f64;
    if let Some(p) = &scene.camera.perspective {
        ctx.perspective(p.fovy as f64, p.aspect.map_or(aspect, f64::from), p.near as f64, p.far as f64);
    } else if let Some(o) = &scene.camera.ortho {
        let (l, r, b) = (o.left as f64, o.right as f64, o.bottom as f64);
        let t = o.top.map_or(b + (r - l) / aspect, f64::from);
        ctx.ortho(l, r, b, t, o.near as f64, o.far as f64).map_err(|e| gl_err(e, "glOrtho"))?;
    }
    ctx.matrix_mode(MatrixMode::Modelview);
    ctx.load_identity();
    Ok(())
}

/// glTranslate, the motion at t, glRotate, glScale: the object's modelview from the current one.
fn apply_object_transform(ctx: &mut Gl, o: &ObjectSpec, t: f32) {
    if let Some([x, y, z]) = o.transform.translate {
        ctx.translate(x, y, z);
    }
    if let Some(m) = &o.animate {
        ctx.mult_matrix(motion_matrix(m, t));
    }
    if let Some([a, x, y, z]) = o.transform.rotate {
        ctx.rotate(a, x, y, z);
    }
    if let Some([x, y, z]) = o.transform.scale {
        ctx.scale(x, y, z);
    }
}

fn light_index(i: usize, l: &LightSpec) -> usize {
    l.index.map_or(i, |x| x as usize)
}

/// Every given glLight parameter of one light, with the current modelview (times its motion).
fn set_light(ctx: &mut Gl, index: usize, l: &LightSpec, t: f32) -> Result<()> {
    let what = format!("glLight(GL_LIGHT{index})");
    ctx.push_matrix().map_err(|e| gl_err(e, "glPushMatrix"))?;
    if let Some(m) = &l.animate {
        ctx.mult_matrix(motion_matrix(m, t));
    }
    let mut params = Vec::new();
    params.extend(l.ambient.map(|c| Light::Ambient(v4(c.0))));
    params.extend(l.diffuse.map(|c| Light::Diffuse(v4(c.0))));
    params.extend(l.specular.map(|c| Light::Specular(v4(c.0))));
    params.extend(l.position.map(|p| Light::Position(v4(p))));
    params.extend(l.spot_direction.map(|d| Light::SpotDirection(Vec3::from(d))));
    params.extend(l.spot_exponent.map(Light::SpotExponent));
    params.extend(l.spot_cutoff.map(Light::SpotCutoff));
    params.extend(l.constant_attenuation.map(Light::ConstantAttenuation));
    params.extend(l.linear_attenuation.map(Light::LinearAttenuation));
    params.extend(l.quadratic_attenuation.map(Light::QuadraticAttenuation));
    for p in params {
        ctx.light(index, p).map_err(|e| gl_err(e, &what))?;
    }
    ctx.pop_matrix().map_err(|e| gl_err(e, "glPopMatrix"))?;
    if l.enabled {
        ctx.enable(Capability::Light(index as u8));
    }
    Ok(())
}

fn face(f: FaceName) -> Face {
    match f {
        FaceName::Front => Face::Front,
        FaceName::Back => Face::Back,
        FaceName::FrontAndBack => Face::FrontAndBack,
    }
}

fn set_material(ctx: &mut Gl, f: Face, m: &MaterialValues) -> Result<()> {
    for p in [
        Material::Ambient(v4(m.ambient)),
        Material::Diffuse(v4(m.diffuse)),
        Material::Specular(v4(m.specular)),
        Material::Emission(v4(m.emission)),
        Material::Shininess(m.shininess),
    ] {
        ctx.material(f, p).map_err(|e| gl_err(e, "glMaterial"))?;
    }
    Ok(())
}

/// Render frame at time `t` (seconds) at the scene's image size or `size`.
pub fn render_frame(p: &Prepared, t: f32, size: Option<(u32, u32)>) -> Result<Frame> {
    render_frame_traced(p, t, size, false).map(|(frame, _)| frame)
}

/// [`render_frame`], also returning the GL call trace when `trace` is set (see `gl_trace`).
pub fn render_frame_traced(p: &Prepared, t: f32, size: Option<(u32, u32)>, trace: bool) -> Result<(Frame, Option<String>)> {
    let scene = &p.scene;
    let (width, height) = size.unwrap_or((scene.image.width, scene.image.height));
    crate::scene::check_size(width, height).map_err(anyhow::Error::msg)?;
    let mut gl = Gl::new(width, height, trace).context("cannot create the framebuffer")?;
    let ctx = &mut gl;
    ctx.viewport(0, 0, width as i32, height as i32);
    let [r, g, b, a] = scene.image.clear_color.0;
    ctx.clear_color(r, g, b, a);
    ctx.clear(ClearMask::COLOR_AND_DEPTH);
    ctx.enable(Capability::DepthTest);
    set_projection(ctx, scene, width, height)?;

    // Light model (two_side may be overridden per object).
    let lm = &scene.light_model;
    if let Some(c) = lm.ambient {
        ctx.light_model(LightModel::Ambient(v4(c.0))).map_err(|e| gl_err(e, "glLightModel"))?;
    }
    let scene_two_side = lm.two_side.unwrap_or(false);
    let scene_local_viewer = lm.local_viewer.unwrap_or(false);
    let scene_color_control = lm.color_control.unwrap_or(ColorControlName::SingleColor);

    // Lights, each with the modelview of what it is attached to.
    for (i, l) in scene.lights.iter().enumerate() {
        if l.attachment() == Attachment::Camera {
            set_light(ctx, light_index(i, l), l, t)?;
        }
    }
    if let Some(eye) = scene.camera.eye {
        let center = scene.camera.center.unwrap_or([0.0; 3]);
        let up = scene.camera.up.unwrap_or([0.0, 1.0, 0.0]);
        ctx.look_at(Vec3::from(eye), Vec3::from(center), Vec3::from(up));
    }
    for (i, l) in scene.lights.iter().enumerate() {
        match l.attachment() {
            Attachment::World => set_light(ctx, light_index(i, l), l, t)?,
            Attachment::Object(name) => {
                let Some(o) = scene.objects.iter().find(|o| o.name.as_deref() == Some(name)) else {
                    anyhow::bail!("light {} is attached to unknown object {name:?}", light_index(i, l));
                };
                ctx.push_matrix().map_err(|e| gl_err(e, "glPushMatrix"))?;
                apply_object_transform(ctx, o, t);
                set_light(ctx, light_index(i, l), l, t)?;
                ctx.pop_matrix().map_err(|e| gl_err(e, "glPopMatrix"))?;
            }
            Attachment::Camera => {}
        }
    }

    let mut draws = Vec::new();
    for (oi, (o, parts)) in scene.objects.iter().zip(&p.objects).enumerate() {
        ctx.push_matrix().map_err(|e| gl_err(e, "glPushMatrix"))?;
        apply_object_transform(ctx, o, t);
        if o.lit {
            ctx.enable(Capability::Lighting);
        } else {
            ctx.disable(Capability::Lighting);
        }
        if scene.normalize {
            ctx.enable(Capability::Normalize);
        } else {
            ctx.disable(Capability::Normalize);
        }
        let flat = o.shade == Some(ShadeName::Flat);
        ctx.shade_model(if flat { ShadeModel::Flat } else { ShadeModel::Smooth });
        let color_control = match o.color_control.unwrap_or(scene_color_control) {
            ColorControlName::SingleColor => ColorControl::SingleColor,
            ColorControlName::SeparateSpecularColor => ColorControl::SeparateSpecularColor,
        };
        for param in [
            LightModel::TwoSide(o.two_sided.unwrap_or(scene_two_side)),
            LightModel::LocalViewer(o.local_viewer.unwrap_or(scene_local_viewer)),
            LightModel::ColorControl(color_control),
        ] {
            ctx.light_model(param).map_err(|e| gl_err(e, "glLightModel"))?;
        }
        let cull = match o.cull.unwrap_or(CullName::None) {
            CullName::None => None,
            CullName::Front => Some(Face::Front),
            CullName::Back => Some(Face::Back),
            CullName::FrontAndBack => Some(Face::FrontAndBack),
        };
        match cull {
            Some(f) => {
                ctx.cull_face(f);
                ctx.enable(Capability::CullFace);
            }
            None => ctx.disable(Capability::CullFace),
        }
        let color = o.color.map_or(Vec4::ONE, |c| v4(c.0));
        let front_override = o.material.as_ref().map(|m| MaterialValues::from_spec(m.get_ref()));
        let back = o.back_material.as_ref().map(|m| MaterialValues::from_spec(m.get_ref()));

        for (pi, part) in parts.iter().enumerate() {
            let front_ff = match o.front_face {
                Some(FrontFaceName::Cw) => FrontFace::Cw,
                Some(FrontFaceName::Ccw) => FrontFace::Ccw,
                None if part.front_face_clockwise => FrontFace::Cw,
                None => FrontFace::Ccw,
            };
            ctx.front_face(front_ff);
            ctx.disable(Capability::ColorMaterial);
            let front = front_override.or(part.material).unwrap_or(MaterialValues::GL_DEFAULT);
            match back {
                Some(b) => {
                    set_material(ctx, Face::Front, &front)?;
                    set_material(ctx, Face::Back, &b)?;
                }
                None => set_material(ctx, Face::FrontAndBack, &front)?,
            }
            if let Some(cm) = &o.color_material {
                let mode = match cm.mode {
                    ColorMaterialModeName::Emission => ColorMaterialMode::Emission,
                    ColorMaterialModeName::Ambient => ColorMaterialMode::Ambient,
                    ColorMaterialModeName::Diffuse => ColorMaterialMode::Diffuse,
                    ColorMaterialModeName::Specular => ColorMaterialMode::Specular,
                    ColorMaterialModeName::AmbientAndDiffuse => ColorMaterialMode::AmbientAndDiffuse,
                };
                ctx.color_material(face(cm.face), mode);
                ctx.enable(Capability::ColorMaterial);
            }
            ctx.color(color.x, color.y, color.z, color.w);
            draws.push(DrawRecord {
                object: oi,
                part: pi,
                modelview: ctx.modelview_matrix(),
                normals: glimmer::geometry::NormalTransform::from_inverse(&ctx.modelview_inverse(), scene.normalize, false),
                projection: ctx.projection_matrix(),
                lighting: *ctx.lighting_state(),
                lit: o.lit,
                color,
                flat,
                cull,
                front_face: front_ff,
            });
            draw_part(ctx, part);
        }
        ctx.pop_matrix().map_err(|e| gl_err(e, "glPopMatrix"))?;
    }
    if let Some(e) = ctx.ctx.get_error() {
        anyhow::bail!("the scene raised {e}");
    }
    let rgba = ctx.ctx.framebuffer().to_rgba8_top_down();
    let trace = ctx.take_trace();
    Ok((Frame { width, height, rgba, draws }, trace))
}

fn draw_part(ctx: &mut Gl, part: &DrawPart) {
    match part.strip_len {
        None => ctx.draw_elements(PrimitiveMode::Triangles, &part.positions, &part.normals, &part.indices),
        Some(n) if n > 0 => {
            for strip in part.indices.chunks_exact(n) {
                ctx.draw_elements(PrimitiveMode::TriangleStrip, &part.positions, &part.normals, strip);
            }
        }
        Some(_) => {}
    }
}
