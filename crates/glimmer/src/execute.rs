//! Executing one [`Command`]: the semantics of each GL call.

use glimmer_state::{
    gl, set_material_fv_except_tracked, set_material_iv_except_tracked, BlendEquation, BlendFactor, DepthFunc, Face, FrontFace, GlError, GlResult,
    MatrixMode, PolygonMode, PrimitiveMode, ShadeModel, Vec3, Vec4, MAX_LIGHTS,
};

use crate::color_buffers::check_color_buffer_name;
use crate::command::{ArrayData, Command};
use crate::vertex_run::ListItem;
use crate::display_lists::MAX_LIST_NESTING;
use crate::material_flush::{DrawColors, MesaFlush, TrackableParam};
use crate::Context;

/// GL_MAX_VIEWPORT_DIMS.
pub const MAX_VIEWPORT_DIM: i32 = 16384;

impl Context {
    pub(crate) fn execute(&mut self, cmd: Command) -> GlResult {
        if self.begin_mode.is_some() && !cmd.allowed_inside_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        // Mesa llvmpipe flushes its pending attributes before a call that changes state (it
        // returns early, without flushing, when the call changes nothing): see material_flush.
        let flush = match &cmd {
            Command::Begin(_)
            | Command::End
            | Command::Vertex(_)
            | Command::Normal(_)
            | Command::Color(_)
            | Command::SecondaryColor(_)
            | Command::TexCoord { .. }
            | Command::Index(_)
            | Command::EdgeFlag(_)
            | Command::Materialfv { .. }
            | Command::Materialiv { .. }
            | Command::ColorMaterial { .. }
            | Command::PushAttrib(_)
            | Command::PopAttrib
            | Command::CallList(_)
            | Command::DrawArrays { .. }
            | Command::Rect { .. }
            | Command::RasterPos(_)
            | Command::WindowPos(_)
            | Command::Error(_) => None,
            // set_capability does its own flushes for COLOR_MATERIAL.
            Command::Enable(gl::COLOR_MATERIAL) | Command::Disable(gl::COLOR_MATERIAL) => None,
            Command::LoadIdentity
            | Command::LoadMatrix(_)
            | Command::MultMatrix(_)
            | Command::Translate(_)
            | Command::Rotate { .. }
            | Command::Scale(_)
            | Command::Frustum(_)
            | Command::Ortho(_)
            | Command::PushMatrix
            | Command::PopMatrix
            | Command::Clear(_)
            | Command::Bitmap(_)
            | Command::ListBase(_) => Some(None),
            _ => Some(Some(self.state)),
        };
        self.execute_command(cmd)?;
        match flush {
            Some(Some(before)) if before == self.state => {}
            Some(_) => self.mesa_flush(MesaFlush::Vertices),
            None => {}
        }
        Ok(())
    }

    /// glVertex: add a vertex with the current attributes. Outside Begin/End a vertex has no
    /// effect (Mesa ignores it too). Never an error, so the immediate-mode and display-list
    /// fast paths call this directly instead of going through [`Command`].
    #[inline]
    pub(crate) fn emit_vertex(&mut self, v: Vec4) {
        if self.begin_mode.is_some() {
            self.material_flush.vertex_given();
            let c = &self.state.current;
            self.batch.push(v, c.normal.into(), c.color, c.edge_flag);
        }
    }

    /// glColor: never an error, allowed anywhere (fast path as for [`Context::emit_vertex`]).
    ///
    /// With COLOR_MATERIAL, the materials become what Mesa's next copy of the pending colour
    /// gives (§2.14.3). Between Begin and End, a colour that follows a settled one with no
    /// other command in between (the usual glColor per vertex) only replaces the tracked
    /// parameters: [`MaterialFlush::settle_new_color`].
    #[inline]
    pub(crate) fn set_current_color(&mut self, c: Vec4) {
        let inside = self.begin_mode.is_some();
        if inside && !self.material_flush.draw_has_colors() {
            // Mesa draws the vertices before the primitive's first glColor on their own,
            // without a colour attribute: light them now, as such.
            self.light_like_mesa(false, |ctx| ctx.light_pending());
        }
        self.material_flush.attrib_given(true);
        self.state.current.color = c;
        let lighting = &mut self.state.lighting.lighting;
        if lighting.color_material.enabled {
            if !(self.colors_settled && self.material_flush.settle_new_color(lighting, c)) {
                self.settle_materials();
            }
            // Outside Begin/End, glGet's flushes change what a settle gives.
            self.colors_settled = inside;
        }
    }

    /// glNormal: never an error, allowed anywhere (fast path as for [`Context::emit_vertex`]).
    #[inline]
    pub(crate) fn set_current_normal(&mut self, n: Vec3) {
        self.material_flush.attrib_given(false);
        self.state.current.normal = n.into();
    }

    fn execute_command(&mut self, cmd: Command) -> GlResult {
        // Any command may change what a full settle of the materials gives (glMaterial,
        // glColorMaterial, glPopAttrib, ...): the next colour settles them in full.
        self.colors_settled = false;
        match cmd {
            Command::Begin(mode) => {
                let mode = PrimitiveMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
                if self.begin_mode.is_some() {
                    return Err(GlError::InvalidOperation);
                }
                self.mesa_begin();
                self.batch.clear();
                self.begin_mode = Some(mode);
            }
            Command::End => {
                let indices = self.end_indices.take();
                let mode = self.begin_mode.take().ok_or(GlError::InvalidOperation)?;
                if self.batch.len() > 0 {
                    self.material_flush.primitive_ended();
                }
                let colors = self.material_flush.draw_colors();
                self.draw_like_mesa(colors, |ctx| ctx.draw_batch(mode, indices.as_deref()));
            }
            Command::Vertex(v) => self.emit_vertex(v),
            Command::Normal(n) => self.set_current_normal(n),
            Command::Color(c) => self.set_current_color(c),
            Command::SecondaryColor(c) => {
                // The batch keeps no secondary colour per vertex: unlit vertices take the current
                // one when they are lit, so light the earlier vertices of the primitive now (with
                // lighting on, §2.14.1 computes the secondary colour and ignores this one).
                if self.begin_mode.is_some() && !self.state.lighting.lighting.enabled {
                    let has_colors = self.material_flush.draw_has_colors();
                    self.light_like_mesa(has_colors, |ctx| ctx.light_pending());
                }
                // Mesa: a plain vertex attribute (not the colour COLOR_MATERIAL tracks).
                self.material_flush.secondary_color_given();
                self.state.current.secondary_color = c;
            }
            Command::TexCoord { unit, coords } => {
                self.material_flush.attrib_given(false);
                if let Some(slot) = self.state.current.tex_coords.get_mut(unit as usize) {
                    *slot = coords;
                }
            }
            Command::ActiveTexture(texture) => {
                self.state.texture.active_unit = crate::texture_units::active_texture_unit(texture)?;
            }
            Command::Index(i) => {
                self.material_flush.attrib_given(false);
                self.state.current.index = i;
            }
            Command::EdgeFlag(f) => {
                self.material_flush.attrib_given(false);
                self.state.current.edge_flag = f;
            }
            // Parameters are passed padded with zeros to four values: a scalar call such as
            // glLightf(GL_POSITION, x) then acts as (x,0,0,0), which is what Mesa llvmpipe does
            // (the spec would raise INVALID_ENUM; we match the reference implementation).
            Command::Materialfv { face, pname, params } => {
                self.before_material_change();
                let l = &mut self.state.lighting.lighting;
                let cm = l.color_material;
                // Mesa: while COLOR_MATERIAL is on, glMaterial leaves the tracked parameters alone.
                set_material_fv_except_tracked(&mut l.front, &mut l.back, face, pname, &params.values, &cm)?;
                self.material_given(face, pname);
            }
            Command::Materialiv { face, pname, params } => {
                self.before_material_change();
                let l = &mut self.state.lighting.lighting;
                let cm = l.color_material;
                set_material_iv_except_tracked(&mut l.front, &mut l.back, face, pname, &params.values, &cm)?;
                self.material_given(face, pname);
            }
            Command::Lightfv { light, pname, params } => {
                let index = light_index(light)?;
                let mv = *self.modelview.top();
                self.state.lighting.lighting.lights[index].set_fv(pname, &params.values, &mv)?;
            }
            Command::Lightiv { light, pname, params } => {
                let index = light_index(light)?;
                let mv = *self.modelview.top();
                self.state.lighting.lighting.lights[index].set_iv(pname, &params.values, &mv)?;
            }
            Command::LightModelfv { pname, params } => {
                self.state.lighting.lighting.model.set_fv(pname, &params.values)?;
            }
            Command::LightModeliv { pname, params } => {
                self.state.lighting.lighting.model.set_iv(pname, &params.values)?;
            }
            Command::ColorMaterial { face, mode } => {
                let mut cm = self.state.lighting.lighting.color_material;
                cm.set(face, mode)?;
                if cm == self.state.lighting.lighting.color_material {
                    return Ok(()); // Mesa: no change, no flush
                }
                self.mesa_flush(MesaFlush::Vertices);
                self.state.lighting.lighting.color_material = cm;
                // §2.14.3 (and Mesa): while enabled, the newly selected parameters take the current
                // colour at once — unless a glMaterial of theirs is still pending in Mesa.
                if cm.enabled {
                    self.mesa_flush(MesaFlush::Current);
                    self.latch_color_material();
                }
            }
            Command::ShadeModel(mode) => {
                self.state.lighting.shade_model = ShadeModel::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            }
            Command::FrontFace(mode) => {
                self.state.polygon.front_face = FrontFace::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            }
            Command::CullFace(mode) => {
                self.state.polygon.cull_face = Face::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            }
            Command::PolygonMode { face, mode } => {
                let face = Face::from_gl(face).ok_or(GlError::InvalidEnum)?;
                let mode = PolygonMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
                if face.includes_front() {
                    self.state.polygon.mode[0] = mode;
                }
                if face.includes_back() {
                    self.state.polygon.mode[1] = mode;
                }
            }
            Command::Enable(cap) => self.set_capability(cap, true)?,
            Command::Disable(cap) => self.set_capability(cap, false)?,
            Command::MatrixMode(mode) => {
                self.state.transform.matrix_mode = MatrixMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            }
            Command::LoadIdentity => self.current_stack().load_identity(),
            Command::LoadMatrix(m) => self.current_stack().load(m),
            Command::MultMatrix(m) => self.current_stack().multiply(m),
            // The stack applies these with Mesa's own arithmetic, so matrices match it to the bit.
            Command::Translate(v) => self.current_stack().translate(v.x, v.y, v.z),
            Command::Rotate { angle, axis } => self.current_stack().rotate(angle, axis.x, axis.y, axis.z),
            Command::Scale(v) => self.current_stack().scale(v.x, v.y, v.z),
            Command::Frustum([l, r, b, t, n, f]) => self.current_stack().frustum(l, r, b, t, n, f)?,
            Command::Ortho([l, r, b, t, n, f]) => self.current_stack().ortho(l, r, b, t, n, f)?,
            Command::PushMatrix => self.current_stack().push()?,
            Command::PopMatrix => self.current_stack().pop()?,
            Command::Viewport { x, y, width, height } => {
                if width < 0 || height < 0 {
                    return Err(GlError::InvalidValue);
                }
                // §2.11.1: the size is silently clamped to MAX_VIEWPORT_DIMS.
                let v = &mut self.state.viewport;
                (v.x, v.y) = (x, y);
                v.width = width.min(MAX_VIEWPORT_DIM);
                v.height = height.min(MAX_VIEWPORT_DIM);
            }
            Command::Scissor { x, y, width, height } => {
                // §4.1.2: negative sizes are INVALID_VALUE; any position and size otherwise
                // (not clamped: Mesa llvmpipe returns glScissor(-5, -7, 1000, 3000) as given).
                if width < 0 || height < 0 {
                    return Err(GlError::InvalidValue);
                }
                let s = &mut self.state.scissor;
                (s.x, s.y, s.width, s.height) = (x, y, width, height);
            }
            Command::ClipPlane { plane, equation } => self.execute_clip_plane(plane, equation)?,
            Command::DepthRange { near, far } => {
                let v = &mut self.state.viewport;
                v.near = near.clamp(0.0, 1.0);
                v.far = far.clamp(0.0, 1.0);
            }
            Command::Clear(mask) => self.execute_clear(mask)?,
            Command::ClearColor(c) => self.state.color_buffer.clear_color = c.clamp(Vec4::ZERO, Vec4::ONE),
            Command::ClearDepth(d) => self.state.depth.clear_depth = d.clamp(0.0, 1.0),
            Command::ClearIndex(i) => self.state.color_buffer.clear_index = i,
            Command::DepthFunc(f) => self.state.depth.func = DepthFunc::from_gl(f).ok_or(GlError::InvalidEnum)?,
            Command::DepthMask(on) => self.state.depth.write_mask = on,
            Command::BlendFunc { rgb, alpha } => {
                // Every factor is checked before any is set. GL 1.x makes SRC_ALPHA_SATURATE
                // source-only; Mesa llvmpipe accepts it for the destination too, and so do we.
                let factor = |f: u32| BlendFactor::from_gl(f).ok_or(GlError::InvalidEnum);
                let (src, dst, src_alpha, dst_alpha) = (factor(rgb[0])?, factor(rgb[1])?, factor(alpha[0])?, factor(alpha[1])?);
                let c = &mut self.state.color_buffer;
                (c.blend_src, c.blend_dst, c.blend_src_alpha, c.blend_dst_alpha) = (src, dst, src_alpha, dst_alpha);
            }
            Command::BlendEquation { rgb, alpha } => {
                let equation = |e: u32| BlendEquation::from_gl(e).ok_or(GlError::InvalidEnum);
                self.state.color_buffer.blend_equation = [equation(rgb)?, equation(alpha)?];
            }
            Command::AlphaFunc { func, reference } => {
                let func = DepthFunc::from_gl(func).ok_or(GlError::InvalidEnum)?;
                let c = &mut self.state.color_buffer;
                // §4.1.4: the reference value is clamped to [0, 1].
                (c.alpha_func, c.alpha_ref) = (func, reference.clamp(0.0, 1.0));
            }
            Command::Fogfv { pname, params } => self.state.fog.set_fv(pname, &params.values)?,
            Command::Fogiv { pname, params } => self.state.fog.set_iv(pname, &params.values)?,
            // GL 1.4 §4.1.8: each component clamped to [0, 1] when specified.
            Command::BlendColor(c) => self.state.color_buffer.blend_color = c.clamp(Vec4::ZERO, Vec4::ONE),
            Command::ColorMask(mask) => self.state.color_buffer.set_write_mask(mask),
            Command::DrawBuffer(mode) => {
                check_color_buffer_name(mode)?;
                self.state.color_buffer.set_draw_buffer(mode);
            }
            Command::ReadBuffer(mode) => {
                check_color_buffer_name(mode)?;
                self.state.pixel_mode.read_buffer = mode;
            }
            Command::Hint { target, mode } => self.hint(target, mode)?,
            Command::PointSize(size) => {
                if size.is_nan() || size <= 0.0 {
                    return Err(GlError::InvalidValue);
                }
                self.state.sizes.point_size = size;
            }
            // §3.4.2: the factor clamped to [1, 256]; never an error.
            Command::LineStipple { factor, pattern } => {
                self.state.sizes.line_stipple_factor = factor.clamp(1, 256);
                self.state.sizes.line_stipple_pattern = pattern;
            }
            Command::LineWidth(width) => {
                if width.is_nan() || width <= 0.0 {
                    return Err(GlError::InvalidValue);
                }
                self.state.sizes.line_width = width;
            }
            // §3.5.5: any values, no error.
            Command::PolygonOffset { factor, units } => {
                self.state.polygon.offset_factor = factor;
                self.state.polygon.offset_units = units;
            }
            Command::PushAttrib(mask) => {
                self.mesa_flush(MesaFlush::Current);
                // Mesa saves its own materials, without the pending glMaterial values.
                let mut saved = self.state;
                [saved.lighting.lighting.front, saved.lighting.lighting.back] = self.material_flush.mesa_materials();
                self.attrib_stack.push(mask, &saved)?;
            }
            Command::PopAttrib => {
                self.mesa_flush(MesaFlush::Vertices);
                self.attrib_stack.pop(&mut self.state)?;
                // Mesa: glMaterial values still pending are copied over the restored ones later.
                let color = self.state.current.color;
                self.material_flush.restored(&mut self.state.lighting.lighting, color);
            }
            Command::CallList(name) => {
                // Mesa copies its pending attributes before running a list.
                self.mesa_flush(MesaFlush::Current);
                self.call_list(name);
            }
            Command::ListBase(base) => self.lists.base = base,
            Command::DrawArrays { mode, data, secondary_colors, indices } => {
                let mode = PrimitiveMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
                // Mesa's FLUSH_FOR_DRAW: a full flush if vertices are stored, else a copy.
                let kind = if self.material_flush_stored() { MesaFlush::Vertices } else { MesaFlush::Current };
                self.mesa_flush(kind);
                let colors = DrawColors { primary: data.colors.is_some(), secondary: secondary_colors.is_some() };
                self.draw_like_mesa(colors, |ctx| {
                    ctx.draw_array_data(mode, &data, secondary_colors.as_deref(), indices.as_deref().map(Vec::as_slice))
                });
                // Unless a display list holds them too, keep the buffers for the next draw.
                if let Ok(data) = std::sync::Arc::try_unwrap(data) {
                    self.array_buffers.data = Some(data);
                }
                if let Some(Ok(indices)) = indices.map(std::sync::Arc::try_unwrap) {
                    self.array_buffers.indices = Some(indices);
                }
            }
            Command::Error(e) => return Err(e),
            Command::RasterPos(p) => self.execute_raster_pos(p),
            Command::WindowPos(p) => self.execute_window_pos(p),
            Command::Bitmap(b) => self.execute_bitmap(&b)?,
            Command::PolygonStipple(p) => self.state.polygon_stipple = *p,
            Command::Rect { x1, y1, x2, y2 } => {
                // §2.10: Rect is a polygon of the four corners counter-clockwise from (x1,y1).
                // Mesa draws it as Begin(QUADS) (vbo's Rectf), which splits it along the other
                // diagonal than a POLYGON's fan and shades it flat with the fourth corner's
                // colour: glimmer does the same (the depth values of a glRect differed from
                // Mesa's by one unit at ~half of its pixels with the polygon).
                self.mesa_begin();
                self.material_flush.vertex_given();
                self.material_flush.primitive_ended();
                self.begin_mode = Some(PrimitiveMode::Quads);
                self.batch.clear();
                let c = &self.state.current;
                let (n, col, e) = (c.normal.into(), c.color, c.edge_flag);
                for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
                    self.batch.push(Vec4::new(x, y, 0.0, 1.0), n, col, e);
                }
                self.begin_mode = None;
                let colors = self.material_flush.draw_colors();
                self.draw_like_mesa(colors, |ctx| ctx.draw_batch(PrimitiveMode::Quads, None));
            }
        }
        Ok(())
    }

    /// glMaterial between vertices applies to the vertices after it only: light the earlier ones now.
    fn before_material_change(&mut self) {
        if self.begin_mode.is_some() {
            let has_colors = self.material_flush.draw_has_colors();
            self.light_like_mesa(has_colors, |ctx| ctx.light_pending());
        }
    }

    /// Record a successful glMaterial in Mesa's pending values.
    fn material_given(&mut self, face: u32, pname: u32) {
        if let Some(face) = Face::from_gl(face) {
            let l = &self.state.lighting.lighting;
            self.material_flush.material_given(face, TrackableParam::of_pname(pname), l);
        }
    }

    fn execute_clear(&mut self, mask: u32) -> GlResult {
        let known = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(GlError::InvalidValue);
        }
        // Mesa draws the cached bitmaps before it clears.
        self.flush_bitmap_cache();
        let color = (mask & gl::COLOR_BUFFER_BIT != 0).then(|| self.state.color_buffer.clear_color.to_array());
        // §4.2.3: clearing honours the depth write mask and the colour mask.
        let depth = (mask & gl::DEPTH_BUFFER_BIT != 0 && self.state.depth.write_mask && self.format.depth_bits > 0)
            .then_some(self.state.depth.clear_depth);
        if color.is_some() || depth.is_some() {
            // §4.2.3: the scissor test applies to clears.
            let scissor = self.scissor_box();
            self.scene.clear(color, depth, self.state.color_buffer.color_mask, scissor);
        }
        Ok(())
    }

    /// The rasterizer's scissor box: glScissor's while GL_SCISSOR_TEST is enabled, else None.
    pub(crate) fn scissor_box(&self) -> Option<glimmer_raster::ScissorBox> {
        let s = &self.state.scissor;
        s.enabled.then_some(glimmer_raster::ScissorBox { x: s.x, y: s.y, width: s.width, height: s.height })
    }

    fn hint(&mut self, target: u32, mode: u32) -> GlResult {
        if !matches!(mode, gl::FASTEST | gl::NICEST | gl::DONT_CARE) {
            return Err(GlError::InvalidEnum);
        }
        let h = &mut self.state.hints;
        let slot = match target {
            gl::PERSPECTIVE_CORRECTION_HINT => &mut h.perspective_correction,
            gl::POINT_SMOOTH_HINT => &mut h.point_smooth,
            gl::LINE_SMOOTH_HINT => &mut h.line_smooth,
            gl::POLYGON_SMOOTH_HINT => &mut h.polygon_smooth,
            gl::FOG_HINT => &mut h.fog,
            _ => return Err(GlError::InvalidEnum),
        };
        *slot = mode;
        Ok(())
    }

    fn call_list(&mut self, name: u32) {
        // §5.4: beyond MAX_LIST_NESTING, further calls are ignored.
        if self.lists.nesting >= MAX_LIST_NESTING {
            return;
        }
        let Some(items) = self.lists.get(name) else { return };
        self.lists.nesting += 1;
        for item in items.iter() {
            match item {
                ListItem::Vertices(run) => self.replay_vertex_run(run),
                // Executed by reference (what execute does for them).
                ListItem::Call(Command::Vertex(v)) => self.emit_vertex(*v),
                ListItem::Call(Command::Normal(n)) => self.set_current_normal(*n),
                // Errors inside a list are recorded; the rest of the list still runs.
                ListItem::Call(cmd) => {
                    let _ = self.execute_recording_error(cmd.clone());
                }
            }
        }
        self.lists.nesting -= 1;
    }

    /// Draw vertex-array data; attributes without an array take the current value (§2.8).
    pub(crate) fn draw_array_data(
        &mut self,
        mode: PrimitiveMode,
        data: &ArrayData,
        secondary_colors: Option<&[Vec4]>,
        indices: Option<&[u32]>,
    ) {
        let n = data.positions.len();
        // An index beyond the data is undefined in GL; glimmer draws nothing rather than read out of bounds.
        if indices.is_some_and(|idx| idx.iter().any(|&i| i as usize >= n)) {
            return;
        }
        let c = self.state.current;
        let b = &mut self.batch;
        b.clear();
        b.object.extend_from_slice(&data.positions);
        fill_attribute(&mut b.normals, data.normals.as_deref(), n, c.normal.into());
        fill_attribute(&mut b.colors, data.colors.as_deref(), n, c.color);
        fill_attribute(&mut b.edge_flags, data.edge_flags.as_deref(), n, c.edge_flag);
        if let Some(secondary) = secondary_colors
            && !self.state.lighting.lighting.enabled
        {
            // Unlit vertices take the current secondary colour when lit: light them now, then give
            // each its array value (clamped as §2.14.6 clamps it; alpha 1, unused by the sum).
            self.light_pending();
            for (lit, s) in self.batch.lit.iter_mut().zip(secondary) {
                let s = s.clamp(Vec4::ZERO, Vec4::ONE).truncate().extend(1.0);
                (lit.front_secondary, lit.back_secondary) = (s, s);
            }
        }
        self.draw_batch(mode, indices);
    }
}

/// `n` values of one attribute: the array's (as far as it goes), then the current value.
fn fill_attribute<T: Copy>(out: &mut Vec<T>, array: Option<&[T]>, n: usize, current: T) {
    if let Some(v) = array {
        out.extend_from_slice(&v[..n.min(v.len())]);
    }
    out.resize(n, current);
}

fn light_index(light: u32) -> GlResult<usize> {
    let index = light.wrapping_sub(gl::LIGHT0) as usize;
    if index < MAX_LIGHTS { Ok(index) } else { Err(GlError::InvalidEnum) }
}
