//! The idiomatic Rust level of the API: typed enums and values, the same semantics as the
//! GL calls (and the same display-list recording). Calls that can fail on their values return
//! the error as well as recording it for glGetError.

use glimmer_state::{
    gl, BlendEquation, BlendFactor, ColorControl, ColorMaterialMode, DepthFunc, FogMode, Face, FrontFace, GlResult, Mat4, MatrixMode,
    PolygonMode, PrimitiveMode, ShadeModel, Vec3, Vec4,
};

use crate::capability::Capability;
use crate::command::{ArrayData, Command, Params};
use crate::Context;

/// One glLight parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    Ambient(Vec4),
    Diffuse(Vec4),
    Specular(Vec4),
    /// Transformed by the current modelview (w = 0: directional).
    Position(Vec4),
    /// Transformed by the upper 3×3 of the current modelview.
    SpotDirection(Vec3),
    SpotExponent(f32),
    SpotCutoff(f32),
    ConstantAttenuation(f32),
    LinearAttenuation(f32),
    QuadraticAttenuation(f32),
}

impl Light {
    /// The glLightfv pname and values of this parameter.
    pub fn to_gl_params(self) -> (u32, Vec<f32>) {
        let (pname, params) = self.to_gl();
        let n = glimmer_state::light_param_count(pname).unwrap_or(4);
        (pname, params.values[..n].to_vec())
    }

    fn to_gl(self) -> (u32, Params<f32>) {
        let v4 = |v: Vec4| Params::from_slice(&v.to_array());
        let one = |x: f32| Params::from_slice(&[x]);
        match self {
            Light::Ambient(c) => (gl::AMBIENT, v4(c)),
            Light::Diffuse(c) => (gl::DIFFUSE, v4(c)),
            Light::Specular(c) => (gl::SPECULAR, v4(c)),
            Light::Position(p) => (gl::POSITION, v4(p)),
            Light::SpotDirection(d) => (gl::SPOT_DIRECTION, Params::from_slice(&d.to_array())),
            Light::SpotExponent(x) => (gl::SPOT_EXPONENT, one(x)),
            Light::SpotCutoff(x) => (gl::SPOT_CUTOFF, one(x)),
            Light::ConstantAttenuation(x) => (gl::CONSTANT_ATTENUATION, one(x)),
            Light::LinearAttenuation(x) => (gl::LINEAR_ATTENUATION, one(x)),
            Light::QuadraticAttenuation(x) => (gl::QUADRATIC_ATTENUATION, one(x)),
        }
    }
}

/// One glMaterial parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Material {
    Ambient(Vec4),
    Diffuse(Vec4),
    AmbientAndDiffuse(Vec4),
    Specular(Vec4),
    Emission(Vec4),
    Shininess(f32),
    ColorIndexes([f32; 3]),
}

impl Material {
    /// The glMaterialfv pname and values of this parameter.
    pub fn to_gl_params(self) -> (u32, Vec<f32>) {
        let (pname, params) = self.to_gl();
        let n = glimmer_state::material_param_count(pname).unwrap_or(4);
        (pname, params.values[..n].to_vec())
    }

    fn to_gl(self) -> (u32, Params<f32>) {
        let v4 = |v: Vec4| Params::from_slice(&v.to_array());
        match self {
            Material::Ambient(c) => (gl::AMBIENT, v4(c)),
            Material::Diffuse(c) => (gl::DIFFUSE, v4(c)),
            Material::AmbientAndDiffuse(c) => (gl::AMBIENT_AND_DIFFUSE, v4(c)),
            Material::Specular(c) => (gl::SPECULAR, v4(c)),
            Material::Emission(c) => (gl::EMISSION, v4(c)),
            Material::Shininess(s) => (gl::SHININESS, Params::from_slice(&[s])),
            Material::ColorIndexes(i) => (gl::COLOR_INDEXES, Params::from_slice(&i)),
        }
    }
}

/// One glLightModel parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightModel {
    Ambient(Vec4),
    LocalViewer(bool),
    TwoSide(bool),
    ColorControl(ColorControl),
}

/// One glFog parameter with its value (§3.10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fog {
    Mode(FogMode),
    /// GL_EXP / GL_EXP2 density (≥ 0).
    Density(f32),
    /// GL_LINEAR's start and end distances.
    Start(f32),
    End(f32),
    Color(Vec4),
}

/// Which buffers glClear clears.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClearMask {
    pub color: bool,
    pub depth: bool,
}

impl ClearMask {
    pub const COLOR: ClearMask = ClearMask { color: true, depth: false };
    pub const DEPTH: ClearMask = ClearMask { color: false, depth: true };
    pub const COLOR_AND_DEPTH: ClearMask = ClearMask { color: true, depth: true };
}

/// Vertex arrays for [`Context::draw_arrays`]: positions and, optionally, one normal and one
/// colour per position (otherwise the current normal and colour are used).
#[derive(Clone, Copy, Debug, Default)]
pub struct VertexArrays<'a> {
    pub positions: &'a [Vec3],
    pub normals: Option<&'a [Vec3]>,
    pub colors: Option<&'a [Vec4]>,
}

impl Context {
    pub fn begin(&mut self, mode: PrimitiveMode) {
        self.gl_begin(mode.to_gl());
    }
    pub fn end(&mut self) {
        self.gl_end();
    }
    #[inline]
    pub fn vertex(&mut self, x: f32, y: f32, z: f32) {
        self.gl_vertex4f(x, y, z, 1.0);
    }
    #[inline]
    pub fn vertex_v(&mut self, v: Vec3) {
        self.gl_vertex4f(v.x, v.y, v.z, 1.0);
    }
    #[inline]
    pub fn normal(&mut self, x: f32, y: f32, z: f32) {
        self.gl_normal3f(x, y, z);
    }
    #[inline]
    pub fn color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.gl_color4f(r, g, b, a);
    }

    /// glLight on light `index` (0..8).
    pub fn light(&mut self, index: usize, param: Light) -> GlResult {
        let (pname, params) = param.to_gl();
        let light = gl::LIGHT0.saturating_add(index.min(u32::MAX as usize) as u32);
        self.submit(Command::Lightfv { light, pname, params })
    }

    pub fn material(&mut self, face: Face, param: Material) -> GlResult {
        let (pname, params) = param.to_gl();
        self.submit(Command::Materialfv { face: face.to_gl(), pname, params })
    }

    pub fn light_model(&mut self, param: LightModel) -> GlResult {
        let (pname, params) = match param {
            LightModel::Ambient(c) => (gl::LIGHT_MODEL_AMBIENT, Params::from_slice(&c.to_array())),
            LightModel::LocalViewer(b) => (gl::LIGHT_MODEL_LOCAL_VIEWER, Params::from_slice(&[b as u8 as f32])),
            LightModel::TwoSide(b) => (gl::LIGHT_MODEL_TWO_SIDE, Params::from_slice(&[b as u8 as f32])),
            LightModel::ColorControl(c) => (gl::LIGHT_MODEL_COLOR_CONTROL, Params::from_slice(&[c.to_gl() as f32])),
        };
        self.submit(Command::LightModelfv { pname, params })
    }

    /// glFog. Fog is enabled with `enable(Capability::FOG)`.
    pub fn fog(&mut self, param: Fog) -> GlResult {
        let (pname, params) = match param {
            Fog::Mode(m) => (gl::FOG_MODE, Params::from_slice(&[m.to_gl() as f32])),
            Fog::Density(d) => (gl::FOG_DENSITY, Params::from_slice(&[d])),
            Fog::Start(d) => (gl::FOG_START, Params::from_slice(&[d])),
            Fog::End(d) => (gl::FOG_END, Params::from_slice(&[d])),
            Fog::Color(c) => (gl::FOG_COLOR, Params::from_slice(&c.to_array())),
        };
        self.submit(Command::Fogfv { pname, params })
    }

    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) {
        let _ = self.submit(Command::ColorMaterial { face: face.to_gl(), mode: mode.to_gl() });
    }
    pub fn enable(&mut self, cap: Capability) {
        self.gl_enable(cap.to_gl());
    }
    pub fn disable(&mut self, cap: Capability) {
        self.gl_disable(cap.to_gl());
    }
    pub fn shade_model(&mut self, mode: ShadeModel) {
        self.gl_shade_model(mode.to_gl());
    }
    pub fn front_face(&mut self, mode: FrontFace) {
        self.gl_front_face(mode.to_gl());
    }
    pub fn cull_face(&mut self, face: Face) {
        self.gl_cull_face(face.to_gl());
    }
    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) {
        self.gl_polygon_mode(face.to_gl(), mode.to_gl());
    }
    pub fn matrix_mode(&mut self, mode: MatrixMode) {
        self.gl_matrix_mode(mode.to_gl());
    }
    pub fn load_identity(&mut self) {
        self.gl_load_identity();
    }
    pub fn load_matrix(&mut self, m: Mat4) {
        let _ = self.submit(Command::LoadMatrix(m));
    }
    pub fn mult_matrix(&mut self, m: Mat4) {
        let _ = self.submit(Command::MultMatrix(m));
    }
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.gl_translatef(x, y, z);
    }
    /// Rotate by `angle` degrees about (x, y, z).
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.gl_rotatef(angle, x, y, z);
    }
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        self.gl_scalef(x, y, z);
    }
    pub fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) -> GlResult {
        self.submit(Command::Frustum([left, right, bottom, top, near, far]))
    }
    pub fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) -> GlResult {
        self.submit(Command::Ortho([left, right, bottom, top, near, far]))
    }
    /// gluPerspective: multiply the current matrix by a perspective projection.
    pub fn perspective(&mut self, fovy_degrees: f64, aspect: f64, near: f64, far: f64) {
        let m = glimmer_state::matrix_builders::perspective(fovy_degrees, aspect, near, far);
        self.mult_matrix(m);
    }
    /// gluLookAt: multiply the current matrix by a viewing transform.
    pub fn look_at(&mut self, eye: Vec3, center: Vec3, up: Vec3) {
        let m = glimmer_state::matrix_builders::look_at(eye, center, up);
        self.mult_matrix(m);
    }
    pub fn push_matrix(&mut self) -> GlResult {
        self.submit(Command::PushMatrix)
    }
    pub fn pop_matrix(&mut self) -> GlResult {
        self.submit(Command::PopMatrix)
    }
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.gl_viewport(x, y, width, height);
    }
    /// glScissor (§4.1.2); enable the test with `enable(Capability::ScissorTest)`.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.submit(Command::Scissor { x, y, width, height })
    }
    pub fn depth_range(&mut self, near: f64, far: f64) {
        self.gl_depth_range(near, far);
    }
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.gl_clear_color(r, g, b, a);
    }
    pub fn clear_depth(&mut self, depth: f64) {
        self.gl_clear_depth(depth);
    }
    pub fn clear(&mut self, mask: ClearMask) {
        let bits = if mask.color { gl::COLOR_BUFFER_BIT } else { 0 } | if mask.depth { gl::DEPTH_BUFFER_BIT } else { 0 };
        self.gl_clear(bits);
    }
    pub fn depth_func(&mut self, func: DepthFunc) {
        self.gl_depth_func(func.to_gl());
    }
    pub fn depth_mask(&mut self, write: bool) {
        self.gl_depth_mask(write);
    }
    pub fn blend_func(&mut self, src: BlendFactor, dst: BlendFactor) {
        self.gl_blend_func(src.to_gl(), dst.to_gl());
    }
    /// glBlendFuncSeparate: `[src, dst]` factors for RGB and for alpha.
    pub fn blend_func_separate(&mut self, rgb: [BlendFactor; 2], alpha: [BlendFactor; 2]) {
        self.gl_blend_func_separate(rgb[0].to_gl(), rgb[1].to_gl(), alpha[0].to_gl(), alpha[1].to_gl());
    }
    /// glBlendEquation: the same equation for RGB and alpha.
    pub fn blend_equation(&mut self, equation: BlendEquation) {
        self.gl_blend_equation(equation.to_gl());
    }
    /// glBlendEquationSeparate.
    pub fn blend_equation_separate(&mut self, rgb: BlendEquation, alpha: BlendEquation) {
        self.gl_blend_equation_separate(rgb.to_gl(), alpha.to_gl());
    }
    /// glAlphaFunc: fragments pass the alpha test (enabled with `enable(Capability::ALPHA_TEST)`)
    /// where `alpha func reference` holds, compared in 8 bits.
    pub fn alpha_func(&mut self, func: DepthFunc, reference: f32) {
        self.gl_alpha_func(func.to_gl(), reference);
    }
    /// glBlendColor: the constant colour of the CONSTANT_* factors.
    pub fn blend_color(&mut self, color: Vec4) {
        self.gl_blend_color(color.x, color.y, color.z, color.w);
    }

    /// glDrawArrays over Rust slices.
    pub fn draw_arrays(&mut self, mode: PrimitiveMode, arrays: &VertexArrays<'_>) {
        self.gl_draw_array_data(mode.to_gl(), array_data(arrays), None);
    }

    /// glDrawElements over Rust slices.
    pub fn draw_elements(&mut self, mode: PrimitiveMode, arrays: &VertexArrays<'_>, indices: &[u32]) {
        self.gl_draw_array_data(mode.to_gl(), array_data(arrays), Some(indices.to_vec()));
    }

    /// The lighting state (lights in eye coordinates, materials, light model), e.g. for
    /// [`glimmer_lighting::explain`].
    pub fn lighting_state(&self) -> &glimmer_state::LightingState {
        &self.state.lighting.lighting
    }

    /// The top of the modelview and projection stacks.
    pub fn modelview_matrix(&self) -> Mat4 {
        *self.modelview.top()
    }
    pub fn projection_matrix(&self) -> Mat4 {
        *self.projection.top()
    }
    /// The inverse of the top of the modelview stack that eye normals are made with (§2.11.3):
    /// Mesa's, whose routine depends on how the matrix was built (a rotation's is its
    /// transpose, a general matrix's is Gauss–Jordan elimination), so not always the bits of
    /// a general inverse of [`Context::modelview_matrix`].
    pub fn modelview_inverse(&mut self) -> Mat4 {
        self.modelview.analysed_inverse()
    }
    pub fn current_matrix_mode(&self) -> MatrixMode {
        self.state.transform.matrix_mode
    }
}

fn array_data(arrays: &VertexArrays<'_>) -> ArrayData {
    ArrayData {
        positions: arrays.positions.iter().map(|p| p.extend(1.0)).collect(),
        normals: arrays.normals.map(<[Vec3]>::to_vec),
        colors: arrays.colors.map(<[Vec4]>::to_vec),
        edge_flags: None,
    }
}
