//! The GL calls a scene makes, executed on a [`Context`] and, optionally, written down as a
//! plain-text trace that `tests/c/replay_osmesa.c` replays on Mesa, call for call. The method
//! names are the Context's, so the renderer reads as GL code.
//!
//! Trace lines: a call name and its numbers (GLenums as decimal), e.g. `lightfv 16384 4611 0 3 3 0`.
//! Vertex arrays are written once (`arrays ID N` + N lines `x y z nx ny nz`) and drawn by id
//! (`draw ID MODE COUNT indices…`).

use std::collections::HashMap;
use std::fmt::Write as _;

use glimmer::{
    gl, Capability, ClearMask, ColorMaterialMode, Context, Face, FramebufferError, FrontFace, GlResult, Light,
    LightModel, Mat4, Material, MatrixMode, PrimitiveMode, ShadeModel, Vec3,
};

/// A Context plus an optional trace of every call made through it.
pub struct Gl {
    pub ctx: Context,
    trace: Option<String>,
    arrays: HashMap<usize, usize>,
}

fn nums(values: &[f32]) -> String {
    // {:e} with 9 significant digits round-trips every f32.
    values.iter().map(|v| format!("{v:.8e}")).collect::<Vec<_>>().join(" ")
}


impl Gl {
    pub fn new(width: u32, height: u32, trace: bool) -> Result<Gl, FramebufferError> {
        let trace = trace.then(|| format!("size {width} {height}\n"));
        Ok(Gl { ctx: Context::new(width, height)?, trace, arrays: HashMap::new() })
    }

    /// The trace so far (None when not tracing).
    pub fn take_trace(&mut self) -> Option<String> {
        self.trace.take()
    }

    fn log(&mut self, line: impl FnOnce() -> String) {
        if let Some(t) = &mut self.trace {
            t.push_str(&line());
            t.push('\n');
        }
    }

    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        self.log(|| format!("viewport {x} {y} {w} {h}"));
        self.ctx.viewport(x, y, w, h);
    }
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.log(|| format!("clear_color {}", nums(&[r, g, b, a])));
        self.ctx.clear_color(r, g, b, a);
    }
    pub fn clear(&mut self, mask: ClearMask) {
        let bits = if mask.color { gl::COLOR_BUFFER_BIT } else { 0 } | if mask.depth { gl::DEPTH_BUFFER_BIT } else { 0 };
        self.log(|| format!("clear {bits}"));
        self.ctx.clear(mask);
    }
    pub fn enable(&mut self, cap: Capability) {
        self.log(|| format!("enable {}", cap.to_gl()));
        self.ctx.enable(cap);
    }
    pub fn disable(&mut self, cap: Capability) {
        self.log(|| format!("disable {}", cap.to_gl()));
        self.ctx.disable(cap);
    }
    pub fn matrix_mode(&mut self, mode: MatrixMode) {
        self.log(|| format!("matrix_mode {}", mode.to_gl()));
        self.ctx.matrix_mode(mode);
    }
    pub fn load_identity(&mut self) {
        self.log(|| "load_identity".into());
        self.ctx.load_identity();
    }
    pub fn perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        self.log(|| format!("perspective {fovy:.17e} {aspect:.17e} {near:.17e} {far:.17e}"));
        self.ctx.perspective(fovy, aspect, near, far);
    }
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.log(|| format!("ortho {l:.17e} {r:.17e} {b:.17e} {t:.17e} {n:.17e} {f:.17e}"));
        self.ctx.ortho(l, r, b, t, n, f)
    }
    pub fn look_at(&mut self, eye: Vec3, center: Vec3, up: Vec3) {
        self.log(|| format!("look_at {}", nums(&[eye.to_array(), center.to_array(), up.to_array()].concat())));
        self.ctx.look_at(eye, center, up);
    }
    pub fn mult_matrix(&mut self, m: Mat4) {
        self.log(|| format!("mult_matrix {}", nums(&m.to_cols_array())));
        self.ctx.mult_matrix(m);
    }
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.log(|| format!("translate {}", nums(&[x, y, z])));
        self.ctx.translate(x, y, z);
    }
    pub fn rotate(&mut self, a: f32, x: f32, y: f32, z: f32) {
        self.log(|| format!("rotate {}", nums(&[a, x, y, z])));
        self.ctx.rotate(a, x, y, z);
    }
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        self.log(|| format!("scale {}", nums(&[x, y, z])));
        self.ctx.scale(x, y, z);
    }
    pub fn push_matrix(&mut self) -> GlResult {
        self.log(|| "push_matrix".into());
        self.ctx.push_matrix()
    }
    pub fn pop_matrix(&mut self) -> GlResult {
        self.log(|| "pop_matrix".into());
        self.ctx.pop_matrix()
    }
    pub fn light(&mut self, index: usize, p: Light) -> GlResult {
        self.log(|| {
            let (pname, v) = p.to_gl_params();
            format!("lightfv {} {pname} {} {}", gl::LIGHT0 as usize + index, v.len(), nums(&v))
        });
        self.ctx.light(index, p)
    }
    pub fn light_model(&mut self, p: LightModel) -> GlResult {
        self.log(|| {
            let (pname, v) = match p {
                LightModel::Ambient(c) => (gl::LIGHT_MODEL_AMBIENT, c.to_array().to_vec()),
                LightModel::LocalViewer(b) => (gl::LIGHT_MODEL_LOCAL_VIEWER, vec![b as u8 as f32]),
                LightModel::TwoSide(b) => (gl::LIGHT_MODEL_TWO_SIDE, vec![b as u8 as f32]),
                LightModel::ColorControl(c) => (gl::LIGHT_MODEL_COLOR_CONTROL, vec![c.to_gl() as f32]),
            };
            format!("light_modelfv {pname} {} {}", v.len(), nums(&v))
        });
        self.ctx.light_model(p)
    }
    pub fn material(&mut self, face: Face, p: Material) -> GlResult {
        self.log(|| {
            let (pname, v) = p.to_gl_params();
            format!("materialfv {} {pname} {} {}", face.to_gl(), v.len(), nums(&v))
        });
        self.ctx.material(face, p)
    }
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) {
        self.log(|| format!("color_material {} {}", face.to_gl(), mode.to_gl()));
        self.ctx.color_material(face, mode);
    }
    pub fn front_face(&mut self, mode: FrontFace) {
        self.log(|| format!("front_face {}", mode.to_gl()));
        self.ctx.front_face(mode);
    }
    pub fn cull_face(&mut self, face: Face) {
        self.log(|| format!("cull_face {}", face.to_gl()));
        self.ctx.cull_face(face);
    }
    pub fn shade_model(&mut self, mode: ShadeModel) {
        self.log(|| format!("shade_model {}", mode.to_gl()));
        self.ctx.shade_model(mode);
    }
    pub fn color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.log(|| format!("color {}", nums(&[r, g, b, a])));
        self.ctx.color(r, g, b, a);
    }

    /// glDrawElements with `positions`/`normals` as the vertex and normal arrays.
    pub fn draw_elements(&mut self, mode: PrimitiveMode, positions: &[Vec3], normals: &[Vec3], indices: &[u32]) {
        if let Some(t) = &mut self.trace {
            let key = positions.as_ptr() as usize;
            let next = self.arrays.len();
            let id = *self.arrays.entry(key).or_insert(next);
            if id == next {
                let _ = writeln!(t, "arrays {id} {}", positions.len());
                for (p, n) in positions.iter().zip(normals) {
                    let _ = writeln!(t, "{}", nums(&[p.to_array(), n.to_array()].concat()));
                }
            }
            let list: Vec<String> = indices.iter().map(u32::to_string).collect();
            let _ = writeln!(t, "draw {id} {} {} {}", mode.to_gl(), indices.len(), list.join(" "));
        }
        let arrays = glimmer::VertexArrays { positions, normals: Some(normals), colors: None };
        self.ctx.draw_elements(mode, &arrays, indices);
    }

    pub fn modelview_matrix(&self) -> Mat4 {
        self.ctx.modelview_matrix()
    }
    pub fn projection_matrix(&self) -> Mat4 {
        self.ctx.projection_matrix()
    }
    pub fn modelview_inverse(&mut self) -> Mat4 {
        self.ctx.modelview_inverse()
    }
    pub fn lighting_state(&self) -> &glimmer::state::LightingState {
        self.ctx.lighting_state()
    }
}

