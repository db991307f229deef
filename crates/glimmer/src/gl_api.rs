//! The GL-enum level of the API: one method per GL entry point, taking GLenums as `u32`,
//! with GL's validation and sticky errors. The C ABI is a thin layer over these; a GL 1.x
//! program also translates to them line by line (`glLightfv` → `gl_lightfv`).

use std::sync::Arc;

use glimmer_state::{gl, GlError, Mat4, Vec3, Vec4};

use crate::command::{ArrayData, Command, Params};
use crate::Context;

impl Context {
    pub fn gl_begin(&mut self, mode: u32) {
        let _ = self.submit(Command::Begin(mode));
    }
    pub fn gl_end(&mut self) {
        let _ = self.submit(Command::End);
    }
    #[inline]
    pub fn gl_vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let v = Vec4::new(x, y, z, w);
        // Not compiling a list: straight to the vertex (glVertex never fails), no Command.
        if self.lists.is_compiling() {
            let _ = self.submit(Command::Vertex(v));
        } else {
            self.emit_vertex(v);
        }
    }
    #[inline]
    pub fn gl_normal3f(&mut self, x: f32, y: f32, z: f32) {
        let n = Vec3::new(x, y, z);
        if self.lists.is_compiling() {
            let _ = self.submit(Command::Normal(n));
        } else {
            self.set_current_normal(n);
        }
    }
    #[inline]
    pub fn gl_color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        let c = Vec4::new(r, g, b, a);
        if self.lists.is_compiling() {
            let _ = self.submit(Command::Color(c));
        } else {
            self.set_current_color(c);
        }
    }
    /// glSecondaryColor3f (GL 1.4; alpha 1).
    pub fn gl_secondary_color3f(&mut self, r: f32, g: f32, b: f32) {
        self.gl_secondary_color4f(r, g, b, 1.0);
    }
    /// The secondary colour with an alpha: no GL call sets one, but Mesa's glArrayElement of a
    /// 4-component secondary colour array stores the array's alpha (GL_CURRENT_SECONDARY_COLOR).
    pub fn gl_secondary_color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        let _ = self.submit(Command::SecondaryColor(Vec4::new(r, g, b, a)));
    }
    /// glTexCoord4f: unit 0 whatever the active texture (§2.7).
    pub fn gl_tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        let _ = self.submit(Command::TexCoord { unit: 0, coords: Vec4::new(s, t, r, q) });
    }
    /// glMultiTexCoord4f: the unit of `target` as Mesa takes it (see `texture_units`).
    pub fn gl_multi_tex_coord4f(&mut self, target: u32, s: f32, t: f32, r: f32, q: f32) {
        let unit = crate::texture_units::multi_tex_coord_unit(target) as u8;
        let _ = self.submit(Command::TexCoord { unit, coords: Vec4::new(s, t, r, q) });
    }
    /// glActiveTexture: INVALID_ENUM beyond Mesa's 192 units; compiled into display lists.
    pub fn gl_active_texture(&mut self, texture: u32) {
        let _ = self.submit(Command::ActiveTexture(texture));
    }
    pub fn gl_indexf(&mut self, index: f32) {
        let _ = self.submit(Command::Index(index));
    }
    pub fn gl_edge_flag(&mut self, flag: bool) {
        let _ = self.submit(Command::EdgeFlag(flag));
    }
    pub fn gl_materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        let _ = self.submit(Command::Materialfv { face, pname, params: Params::from_slice(params) });
    }
    pub fn gl_materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        let _ = self.submit(Command::Materialiv { face, pname, params: Params::from_slice(params) });
    }
    pub fn gl_lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        let _ = self.submit(Command::Lightfv { light, pname, params: Params::from_slice(params) });
    }
    pub fn gl_lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let _ = self.submit(Command::Lightiv { light, pname, params: Params::from_slice(params) });
    }
    pub fn gl_light_modelfv(&mut self, pname: u32, params: &[f32]) {
        let _ = self.submit(Command::LightModelfv { pname, params: Params::from_slice(params) });
    }
    pub fn gl_light_modeliv(&mut self, pname: u32, params: &[i32]) {
        let _ = self.submit(Command::LightModeliv { pname, params: Params::from_slice(params) });
    }
    pub fn gl_color_material(&mut self, face: u32, mode: u32) {
        let _ = self.submit(Command::ColorMaterial { face, mode });
    }
    pub fn gl_shade_model(&mut self, mode: u32) {
        let _ = self.submit(Command::ShadeModel(mode));
    }
    pub fn gl_front_face(&mut self, mode: u32) {
        let _ = self.submit(Command::FrontFace(mode));
    }
    pub fn gl_cull_face(&mut self, mode: u32) {
        let _ = self.submit(Command::CullFace(mode));
    }
    pub fn gl_polygon_mode(&mut self, face: u32, mode: u32) {
        let _ = self.submit(Command::PolygonMode { face, mode });
    }
    pub fn gl_enable(&mut self, cap: u32) {
        let _ = self.submit(Command::Enable(cap));
    }
    pub fn gl_disable(&mut self, cap: u32) {
        let _ = self.submit(Command::Disable(cap));
    }
    pub fn gl_is_enabled(&mut self, cap: u32) -> bool {
        self.is_enabled_gl(cap)
    }
    pub fn gl_matrix_mode(&mut self, mode: u32) {
        let _ = self.submit(Command::MatrixMode(mode));
    }
    pub fn gl_load_identity(&mut self) {
        let _ = self.submit(Command::LoadIdentity);
    }
    /// glLoadMatrixf: `m` in column-major order, as GL stores it.
    pub fn gl_load_matrixf(&mut self, m: &[f32; 16]) {
        let _ = self.submit(Command::LoadMatrix(Mat4::from_cols_array(m)));
    }
    pub fn gl_mult_matrixf(&mut self, m: &[f32; 16]) {
        let _ = self.submit(Command::MultMatrix(Mat4::from_cols_array(m)));
    }
    /// glLoadTransposeMatrixf: `m` in row-major order.
    pub fn gl_load_transpose_matrixf(&mut self, m: &[f32; 16]) {
        let _ = self.submit(Command::LoadMatrix(Mat4::from_cols_array(m).transpose()));
    }
    pub fn gl_mult_transpose_matrixf(&mut self, m: &[f32; 16]) {
        let _ = self.submit(Command::MultMatrix(Mat4::from_cols_array(m).transpose()));
    }
    pub fn gl_translatef(&mut self, x: f32, y: f32, z: f32) {
        let _ = self.submit(Command::Translate(Vec3::new(x, y, z)));
    }
    pub fn gl_rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        let _ = self.submit(Command::Rotate { angle, axis: Vec3::new(x, y, z) });
    }
    pub fn gl_scalef(&mut self, x: f32, y: f32, z: f32) {
        let _ = self.submit(Command::Scale(Vec3::new(x, y, z)));
    }
    pub fn gl_frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        let _ = self.submit(Command::Frustum([left, right, bottom, top, near, far]));
    }
    pub fn gl_ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        let _ = self.submit(Command::Ortho([left, right, bottom, top, near, far]));
    }
    pub fn gl_push_matrix(&mut self) {
        let _ = self.submit(Command::PushMatrix);
    }
    pub fn gl_pop_matrix(&mut self) {
        let _ = self.submit(Command::PopMatrix);
    }
    pub fn gl_viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        let _ = self.submit(Command::Viewport { x, y, width, height });
    }
    /// glScissor (§4.1.2): INVALID_VALUE for a negative width or height.
    pub fn gl_scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        let _ = self.submit(Command::Scissor { x, y, width, height });
    }
    pub fn gl_depth_range(&mut self, near: f64, far: f64) {
        let _ = self.submit(Command::DepthRange { near, far });
    }
    pub fn gl_clear(&mut self, mask: u32) {
        let _ = self.submit(Command::Clear(mask));
    }
    pub fn gl_clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        let _ = self.submit(Command::ClearColor(Vec4::new(r, g, b, a)));
    }
    pub fn gl_clear_depth(&mut self, depth: f64) {
        let _ = self.submit(Command::ClearDepth(depth));
    }
    pub fn gl_clear_index(&mut self, index: f32) {
        let _ = self.submit(Command::ClearIndex(index));
    }
    pub fn gl_depth_func(&mut self, func: u32) {
        let _ = self.submit(Command::DepthFunc(func));
    }
    pub fn gl_depth_mask(&mut self, flag: bool) {
        let _ = self.submit(Command::DepthMask(flag));
    }
    pub fn gl_blend_func(&mut self, src: u32, dst: u32) {
        let _ = self.submit(Command::BlendFunc { rgb: [src, dst], alpha: [src, dst] });
    }
    /// glBlendFuncSeparate (GL 1.4).
    pub fn gl_blend_func_separate(&mut self, src_rgb: u32, dst_rgb: u32, src_alpha: u32, dst_alpha: u32) {
        let _ = self.submit(Command::BlendFunc { rgb: [src_rgb, dst_rgb], alpha: [src_alpha, dst_alpha] });
    }
    /// glBlendEquation (GL 1.2 imaging subset, core in GL 1.4).
    pub fn gl_blend_equation(&mut self, mode: u32) {
        let _ = self.submit(Command::BlendEquation { rgb: mode, alpha: mode });
    }
    /// glBlendEquationSeparate (GL 2.0).
    pub fn gl_blend_equation_separate(&mut self, rgb: u32, alpha: u32) {
        let _ = self.submit(Command::BlendEquation { rgb, alpha });
    }
    /// glAlphaFunc (§4.1.4).
    pub fn gl_alpha_func(&mut self, func: u32, reference: f32) {
        let _ = self.submit(Command::AlphaFunc { func, reference });
    }
    /// glFogf (glFogf(GL_FOG_COLOR, r) sets (r, 0, 0, 0), as in Mesa).
    pub fn gl_fogf(&mut self, pname: u32, param: f32) {
        self.gl_fogfv(pname, &[param]);
    }
    pub fn gl_fogfv(&mut self, pname: u32, params: &[f32]) {
        let _ = self.submit(Command::Fogfv { pname, params: Params::from_slice(params) });
    }
    pub fn gl_fogi(&mut self, pname: u32, param: i32) {
        self.gl_fogiv(pname, &[param]);
    }
    pub fn gl_fogiv(&mut self, pname: u32, params: &[i32]) {
        let _ = self.submit(Command::Fogiv { pname, params: Params::from_slice(params) });
    }
    /// glBlendColor (GL 1.2 imaging subset, core in GL 1.4).
    pub fn gl_blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        let _ = self.submit(Command::BlendColor(Vec4::new(r, g, b, a)));
    }
    pub fn gl_color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        let _ = self.submit(Command::ColorMask([r, g, b, a]));
    }
    /// glDrawBuffer (see `color_buffers` for the names an OSMesa context accepts).
    pub fn gl_draw_buffer(&mut self, mode: u32) {
        let _ = self.submit(Command::DrawBuffer(mode));
    }
    /// glReadBuffer.
    pub fn gl_read_buffer(&mut self, mode: u32) {
        let _ = self.submit(Command::ReadBuffer(mode));
    }
    /// GL_READ_BUFFER: the C ABI's glReadPixels refuses colour reads while it is GL_NONE.
    pub fn gl_read_buffer_name(&self) -> u32 {
        self.state.pixel_mode.read_buffer
    }
    pub fn gl_hint(&mut self, target: u32, mode: u32) {
        let _ = self.submit(Command::Hint { target, mode });
    }
    /// glLineStipple (§3.4.2): lines drawn while GL_LINE_STIPPLE is enabled keep the pixels
    /// whose bit of `pattern` is set, each bit repeated `factor` times (clamped to 1–256).
    pub fn gl_line_stipple(&mut self, factor: i32, pattern: u16) {
        let _ = self.submit(Command::LineStipple { factor, pattern });
    }
    pub fn gl_point_size(&mut self, size: f32) {
        let _ = self.submit(Command::PointSize(size));
    }
    /// glPolygonOffset (§3.5.5): filled polygons' depths moved by `factor` times their
    /// largest depth slope plus `units` times the depth buffer's resolution, while
    /// GL_POLYGON_OFFSET_FILL is enabled (GL_POLYGON_OFFSET_LINE and _POINT are accepted
    /// but not implemented).
    pub fn gl_polygon_offset(&mut self, factor: f32, units: f32) {
        let _ = self.submit(Command::PolygonOffset { factor, units });
    }
    pub fn gl_line_width(&mut self, width: f32) {
        let _ = self.submit(Command::LineWidth(width));
    }
    pub fn gl_push_attrib(&mut self, mask: u32) {
        let _ = self.submit(Command::PushAttrib(mask));
    }
    pub fn gl_pop_attrib(&mut self) {
        let _ = self.submit(Command::PopAttrib);
    }
    pub fn gl_rectf(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        let _ = self.submit(Command::Rect { x1, y1, x2, y2 });
    }
    /// glRasterPos4f (§2.13): the raster position of object coordinates (x, y, z, w).
    pub fn gl_raster_pos4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let _ = self.submit(Command::RasterPos(Vec4::new(x, y, z, w)));
    }
    /// glWindowPos3f (GL 1.4), and glWindowPos4fMESA with `w`: the raster position in window
    /// coordinates.
    pub fn gl_window_pos4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let _ = self.submit(Command::WindowPos(Vec4::new(x, y, z, w)));
    }
    /// glPolygonStipple (§3.5.2) of an unpacked pattern: 32 rows from the bottom up, 4 bytes
    /// each, the leftmost pixel in the high bit (the C ABI unpacks the application's image
    /// with its GL_UNPACK_* modes first).
    pub fn gl_polygon_stipple(&mut self, rows: &[u8; 128]) {
        let pattern = crate::polygon_stipple::pattern_from_bytes(rows);
        let _ = self.submit(Command::PolygonStipple(Arc::new(pattern)));
    }
    /// glBitmap (§3.7) of an unpacked image: `rows` holds `height` rows from the bottom up,
    /// each ⌈width/8⌉ bytes, the leftmost pixel in the high bit (the C ABI unpacks the
    /// application's image with its GL_UNPACK_* modes first). INVALID_VALUE for a negative
    /// size or too few bytes.
    #[allow(clippy::too_many_arguments)]
    pub fn gl_bitmap(&mut self, width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, rows: &[u8]) {
        let needed = crate::raster_pos::Bitmap::stride(width) * height.max(0) as usize;
        if rows.len() < needed {
            let _ = self.submit(Command::Error(GlError::InvalidValue));
            return;
        }
        let rows: Arc<[u8]> = rows[..needed].into();
        let _ = self.submit(Command::Bitmap(Arc::new(crate::raster_pos::Bitmap { width, height, xorig, yorig, xmove, ymove, rows })));
    }

    /// glDrawArrays / glDrawElements with the array contents already fetched (the C ABI reads
    /// the client pointers; Rust callers pass slices). `indices` None draws vertices in order.
    pub fn gl_draw_array_data(&mut self, mode: u32, data: ArrayData, indices: Option<Vec<u32>>) {
        self.gl_draw_array_data_with_secondary(mode, data, None, indices);
    }

    /// [`Context::gl_draw_array_data`] with the secondary colour array's values too (one per
    /// position; used only while lighting is off, with COLOR_SUM).
    pub fn gl_draw_array_data_with_secondary(
        &mut self,
        mode: u32,
        data: ArrayData,
        secondary_colors: Option<Vec<Vec4>>,
        indices: Option<Vec<u32>>,
    ) {
        let _ = self.submit(Command::DrawArrays {
            mode,
            data: Arc::new(data),
            secondary_colors: secondary_colors.map(Into::into),
            indices: indices.map(Arc::new),
        });
    }

    /// Empty array buffers for the next [`Context::gl_draw_array_data`] call: those of the last
    /// draw that no display list kept (so a program drawing large arrays every frame does not
    /// allocate, and fault in, new memory each time), or new ones.
    pub fn reusable_array_data(&mut self) -> ArrayData {
        let mut data = self.array_buffers.data.take().unwrap_or_default();
        data.positions.clear();
        data.normals.iter_mut().for_each(Vec::clear);
        data.colors.iter_mut().for_each(Vec::clear);
        data.edge_flags.iter_mut().for_each(Vec::clear);
        data
    }

    /// As [`Context::reusable_array_data`], for the indices.
    pub fn reusable_indices(&mut self) -> Vec<u32> {
        let mut indices = self.array_buffers.indices.take().unwrap_or_default();
        indices.clear();
        indices
    }

    // Display lists (§5.4). glGenLists, glIsList, glDeleteLists, glNewList and glEndList are not compiled.
    pub fn gl_gen_lists(&mut self, range: i32) -> u32 {
        if self.outside_begin_end().is_err() {
            return 0;
        }
        match self.lists.generate(range) {
            Ok(first) => first,
            Err(e) => {
                self.record_error(e);
                0
            }
        }
    }
    pub fn gl_is_list(&mut self, name: u32) -> bool {
        self.outside_begin_end().is_ok() && self.lists.is_list(name)
    }
    pub fn gl_delete_lists(&mut self, first: u32, range: i32) {
        if self.outside_begin_end().is_ok()
            && let Err(e) = self.lists.delete(first, range)
        {
            self.record_error(e);
        }
    }
    pub fn gl_new_list(&mut self, name: u32, mode: u32) {
        if self.outside_begin_end().is_err() {
            return;
        }
        let result = match mode {
            gl::COMPILE => self.lists.begin(name, false),
            gl::COMPILE_AND_EXECUTE => self.lists.begin(name, true),
            _ => Err(GlError::InvalidEnum),
        };
        match result {
            // Mesa copies its pending attributes here (glNewList) and flushes them at glEndList.
            Ok(()) => self.mesa_flush(crate::material_flush::MesaFlush::Current),
            Err(e) => self.record_error(e),
        }
    }
    pub fn gl_end_list(&mut self) {
        if self.outside_begin_end().is_err() {
            return;
        }
        match self.lists.end() {
            Ok(()) => self.mesa_flush(crate::material_flush::MesaFlush::Vertices),
            Err(e) => self.record_error(e),
        }
    }
    pub fn gl_call_list(&mut self, name: u32) {
        let _ = self.submit(Command::CallList(name));
    }
    /// glCallLists with the names already decoded from the caller's type; the list base is added here.
    pub fn gl_call_lists(&mut self, offsets: &[u32]) {
        for &offset in offsets {
            let name = self.lists.base.wrapping_add(offset);
            let _ = self.submit(Command::CallList(name));
        }
    }
    pub fn gl_list_base(&mut self, base: u32) {
        let _ = self.submit(Command::ListBase(base));
    }

    /// glFinish and glFlush.
    pub fn gl_finish(&mut self) {
        self.finish();
    }

    /// glGetError.
    pub fn gl_get_error(&mut self) -> u32 {
        self.get_error_code()
    }

    /// glGetLightfv: writes the values into `out`, returns how many.
    pub fn gl_get_lightfv(&mut self, light: u32, pname: u32, out: &mut [f32]) -> usize {
        let result = self.outside_begin_end().and_then(|_| {
            let index = light.wrapping_sub(gl::LIGHT0) as usize;
            let l = self.state.lighting.lighting.lights.get(index).ok_or(GlError::InvalidEnum)?;
            l.get_fv(pname, out)
        });
        self.count_or_error(result)
    }
    pub fn gl_get_lightiv(&mut self, light: u32, pname: u32, out: &mut [i32]) -> usize {
        let result = self.outside_begin_end().and_then(|_| {
            let index = light.wrapping_sub(gl::LIGHT0) as usize;
            let l = self.state.lighting.lighting.lights.get(index).ok_or(GlError::InvalidEnum)?;
            l.get_iv(pname, out)
        });
        self.count_or_error(result)
    }
    /// glGetMaterialfv: face FRONT or BACK.
    pub fn gl_get_materialfv(&mut self, face: u32, pname: u32, out: &mut [f32]) -> usize {
        // Mesa flushes pending glMaterial values first.
        self.mesa_flush(crate::material_flush::MesaFlush::Full);
        let result = self.outside_begin_end().and_then(|_| self.material_for_get(face)?.get_fv(pname, out));
        self.count_or_error(result)
    }
    pub fn gl_get_materialiv(&mut self, face: u32, pname: u32, out: &mut [i32]) -> usize {
        // Mesa flushes pending glMaterial values first.
        self.mesa_flush(crate::material_flush::MesaFlush::Full);
        let result = self.outside_begin_end().and_then(|_| self.material_for_get(face)?.get_iv(pname, out));
        self.count_or_error(result)
    }

    fn material_for_get(&self, face: u32) -> Result<&glimmer_state::Material, GlError> {
        let l = &self.state.lighting.lighting;
        match face {
            gl::FRONT => Ok(&l.front),
            gl::BACK => Ok(&l.back),
            _ => Err(GlError::InvalidEnum),
        }
    }

    fn count_or_error(&mut self, result: Result<usize, GlError>) -> usize {
        match result {
            Ok(n) => n,
            Err(e) => {
                self.record_error(e);
                0
            }
        }
    }

    /// For the C ABI (glimmer-osmesa): record an error found outside the Context (client-state
    /// calls, pointer checks), with the same first-error-wins rule.
    pub fn gl_record_error(&mut self, e: GlError) {
        self.record_error(e);
    }

    /// For the C ABI: true while a display list is being compiled (glNewList … glEndList).
    pub fn gl_is_compiling_list(&self) -> bool {
        self.lists.is_compiling()
    }

    /// For the C ABI: store `e` in the display list being compiled, to be raised whenever the
    /// list is called (and at once in COMPILE_AND_EXECUTE), as Mesa does for draw-call errors.
    pub fn gl_compile_error(&mut self, e: GlError) {
        let _ = self.submit(Command::Error(e));
    }

    /// For the C ABI: true between glBegin and glEnd (client-side calls check it themselves).
    pub fn gl_inside_begin_end(&self) -> bool {
        self.begin_mode.is_some()
    }

    /// glReadPixels as RGBA8, rows bottom-up; the part outside the framebuffer reads as 0.
    pub fn gl_read_pixels_rgba8(&mut self, x: i32, y: i32, width: u32, height: u32) -> Vec<u8> {
        if self.outside_begin_end().is_err() {
            return Vec::new();
        }
        self.framebuffer().read_rgba8(x, y, width, height)
    }
}
