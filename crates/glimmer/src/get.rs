//! glGet{Boolean,Integer,Float,Double}v and glIsEnabled by GLenum (§6.1.2).

use glimmer_state::matrix_stack::{MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH};
use glimmer_state::{gl, GlError, GlResult, Mat4, Vec4, MAX_LIGHTS};

use crate::attrib_stack::MAX_ATTRIB_STACK_DEPTH;
use crate::capability::Capability;
use crate::display_lists::MAX_LIST_NESTING;
use crate::execute::MAX_VIEWPORT_DIM;
use crate::texture_units::MAX_TEXTURE_COORD_UNITS;

/// GL_MAX_TEXTURE_COORDS (GL 2.0; Mesa answers it in every context).
const MAX_TEXTURE_COORDS: u32 = 0x8871;
use crate::Context;

/// A state value with the kind that decides how glGet converts it (§6.1.2).
#[derive(Clone, Debug, PartialEq)]
pub enum StateValue {
    Booleans(Vec<bool>),
    Integers(Vec<i64>),
    /// GLenum values (converted like integers).
    Enums(Vec<u32>),
    /// Floating-point values that glGetIntegerv rounds to the nearest integer.
    Floats(Vec<f64>),
    /// Colours, normals and `[0, 1]` values that glGetIntegerv maps linearly to the integer range.
    Normalized(Vec<f64>),
}

impl StateValue {
    pub fn len(&self) -> usize {
        match self {
            StateValue::Booleans(v) => v.len(),
            StateValue::Integers(v) => v.len(),
            StateValue::Enums(v) => v.len(),
            StateValue::Floats(v) | StateValue::Normalized(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn as_doubles(&self) -> Vec<f64> {
        match self {
            StateValue::Booleans(v) => v.iter().map(|&b| b as u8 as f64).collect(),
            StateValue::Integers(v) => v.iter().map(|&i| i as f64).collect(),
            StateValue::Enums(v) => v.iter().map(|&e| e as f64).collect(),
            StateValue::Floats(v) | StateValue::Normalized(v) => v.clone(),
        }
    }

    pub fn as_floats(&self) -> Vec<f32> {
        self.as_doubles().into_iter().map(|d| d as f32).collect()
    }

    pub fn as_booleans(&self) -> Vec<bool> {
        match self {
            StateValue::Booleans(v) => v.clone(),
            _ => self.as_doubles().into_iter().map(|d| d != 0.0).collect(),
        }
    }

    /// §6.1.2 integer conversion: normalized values map [-1,1] to the full integer range,
    /// other floats round to the nearest integer (Mesa: IROUND / FLOAT_TO_INT).
    pub fn as_integers(&self) -> Vec<i32> {
        match self {
            StateValue::Booleans(v) => v.iter().map(|&b| b as i32).collect(),
            StateValue::Integers(v) => v.iter().map(|&i| i.clamp(i32::MIN as i64, i32::MAX as i64) as i32).collect(),
            StateValue::Enums(v) => v.iter().map(|&e| e as i32).collect(),
            StateValue::Floats(v) => v.iter().map(|&f| round_to_i32(f)).collect(),
            StateValue::Normalized(v) => v.iter().map(|&f| normalized_to_i32(f)).collect(),
        }
    }
}

fn round_to_i32(f: f64) -> i32 {
    if f.is_nan() {
        return 0;
    }
    (f + if f >= 0.0 { 0.5 } else { -0.5 }).trunc().clamp(i32::MIN as f64, i32::MAX as f64) as i32
}

/// Table 2.9 inverted: c ∈ [-1,1] ↦ ((2^32−1)·c − 1)/2, as Mesa's FLOAT_TO_INT does in double.
fn normalized_to_i32(f: f64) -> i32 {
    let v = (4294967295.0 * f - 1.0) / 2.0;
    v.clamp(i32::MIN as f64, i32::MAX as f64) as i32
}

fn v4(v: Vec4) -> Vec<f64> {
    v.to_array().iter().map(|&x| x as f64).collect()
}

/// Matrices: Mesa llvmpipe's glGetIntegerv maps their elements like colours (identity → INT_MAX).
fn matrix(m: &Mat4) -> StateValue {
    StateValue::Normalized(m.to_cols_array().iter().map(|&x| x as f64).collect())
}

impl Context {
    /// The value glGet returns for `pname`, or INVALID_ENUM.
    pub fn get_state(&self, pname: u32) -> GlResult<StateValue> {
        use StateValue::*;
        if let Some(cap) = Capability::from_gl(pname) {
            return Ok(Booleans(vec![self.is_enabled(cap)]));
        }
        let s = &self.state;
        let l = &s.lighting.lighting;
        let fb = &self.format;
        Ok(match pname {
            gl::CURRENT_COLOR => Normalized(v4(s.current.color)),
            gl::CURRENT_SECONDARY_COLOR => Normalized(v4(s.current.secondary_color)),
            gl::CURRENT_NORMAL => Normalized(s.current.normal.to_array().iter().map(|&x| x as f64).collect()),
            gl::CURRENT_INDEX => Floats(vec![s.current.index as f64]),
            // Mesa: INVALID_OPERATION while the active texture has no coordinate set.
            gl::CURRENT_TEXTURE_COORDS => match s.current.tex_coords.get(s.texture.active_unit as usize) {
                Some(&tc) => Floats(v4(tc)),
                None => return Err(GlError::InvalidOperation),
            },
            gl::ACTIVE_TEXTURE => Enums(vec![gl::TEXTURE0 + s.texture.active_unit]),
            gl::MAX_TEXTURE_UNITS | MAX_TEXTURE_COORDS => Integers(vec![MAX_TEXTURE_COORD_UNITS as i64]),
            gl::EDGE_FLAG => Booleans(vec![s.current.edge_flag]),
            gl::LIGHT_MODEL_AMBIENT => Normalized(v4(l.model.ambient)),
            gl::LIGHT_MODEL_LOCAL_VIEWER => Booleans(vec![l.model.local_viewer]),
            gl::LIGHT_MODEL_TWO_SIDE => Booleans(vec![l.model.two_side]),
            gl::LIGHT_MODEL_COLOR_CONTROL => Enums(vec![l.model.color_control.to_gl()]),
            gl::COLOR_MATERIAL_FACE => Enums(vec![l.color_material.face.to_gl()]),
            gl::COLOR_MATERIAL_PARAMETER => Enums(vec![l.color_material.mode.to_gl()]),
            gl::SHADE_MODEL => Enums(vec![s.lighting.shade_model.to_gl()]),
            gl::MAX_LIGHTS => Integers(vec![MAX_LIGHTS as i64]),
            gl::CULL_FACE_MODE => Enums(vec![s.polygon.cull_face.to_gl()]),
            gl::FRONT_FACE => Enums(vec![s.polygon.front_face.to_gl()]),
            gl::POLYGON_MODE => Enums(vec![s.polygon.mode[0].to_gl(), s.polygon.mode[1].to_gl()]),
            gl::MATRIX_MODE => Enums(vec![s.transform.matrix_mode.to_gl()]),
            gl::MODELVIEW_MATRIX => matrix(self.modelview.top()),
            gl::PROJECTION_MATRIX => matrix(self.projection.top()),
            gl::TEXTURE_MATRIX => matrix(self.texture.top()),
            gl::TRANSPOSE_MODELVIEW_MATRIX => matrix(&self.modelview.top().transpose()),
            gl::TRANSPOSE_PROJECTION_MATRIX => matrix(&self.projection.top().transpose()),
            gl::TRANSPOSE_TEXTURE_MATRIX => matrix(&self.texture.top().transpose()),
            gl::MODELVIEW_STACK_DEPTH => Integers(vec![self.modelview.depth() as i64]),
            gl::PROJECTION_STACK_DEPTH => Integers(vec![self.projection.depth() as i64]),
            gl::TEXTURE_STACK_DEPTH => Integers(vec![self.texture.depth() as i64]),
            gl::MAX_MODELVIEW_STACK_DEPTH => Integers(vec![MAX_MODELVIEW_STACK_DEPTH as i64]),
            gl::MAX_PROJECTION_STACK_DEPTH => Integers(vec![MAX_PROJECTION_STACK_DEPTH as i64]),
            gl::MAX_TEXTURE_STACK_DEPTH => Integers(vec![MAX_TEXTURE_STACK_DEPTH as i64]),
            gl::ATTRIB_STACK_DEPTH => Integers(vec![self.attrib_stack.depth() as i64]),
            gl::MAX_ATTRIB_STACK_DEPTH => Integers(vec![MAX_ATTRIB_STACK_DEPTH as i64]),
            gl::VIEWPORT => {
                let v = &s.viewport;
                Integers(vec![v.x as i64, v.y as i64, v.width as i64, v.height as i64])
            }
            gl::MAX_VIEWPORT_DIMS => Integers(vec![MAX_VIEWPORT_DIM as i64; 2]),
            gl::DEPTH_RANGE => Normalized(vec![s.viewport.near, s.viewport.far]),
            gl::DEPTH_FUNC => Enums(vec![s.depth.func.to_gl()]),
            gl::DEPTH_WRITEMASK => Booleans(vec![s.depth.write_mask]),
            gl::DEPTH_CLEAR_VALUE => Normalized(vec![s.depth.clear_depth]),
            gl::DEPTH_BITS => Integers(vec![fb.depth_bits as i64]),
            gl::RED_BITS | gl::GREEN_BITS | gl::BLUE_BITS | gl::ALPHA_BITS => Integers(vec![8]),
            gl::STENCIL_BITS | gl::INDEX_BITS | gl::ACCUM_RED_BITS | gl::ACCUM_GREEN_BITS | gl::ACCUM_BLUE_BITS
            | gl::ACCUM_ALPHA_BITS | gl::AUX_BUFFERS => Integers(vec![0]),
            gl::RGBA_MODE => Booleans(vec![true]),
            gl::INDEX_MODE | gl::DOUBLEBUFFER | gl::STEREO => Booleans(vec![false]),
            gl::SUBPIXEL_BITS => Integers(vec![8]),
            gl::BLEND_SRC | gl::BLEND_SRC_RGB => Enums(vec![s.color_buffer.blend_src.to_gl()]),
            gl::BLEND_DST | gl::BLEND_DST_RGB => Enums(vec![s.color_buffer.blend_dst.to_gl()]),
            gl::BLEND_SRC_ALPHA => Enums(vec![s.color_buffer.blend_src_alpha.to_gl()]),
            gl::BLEND_DST_ALPHA => Enums(vec![s.color_buffer.blend_dst_alpha.to_gl()]),
            // BLEND_EQUATION is BLEND_EQUATION_RGB (GL 2.0 renamed it).
            gl::BLEND_EQUATION => Enums(vec![s.color_buffer.blend_equation[0].to_gl()]),
            gl::BLEND_EQUATION_ALPHA => Enums(vec![s.color_buffer.blend_equation[1].to_gl()]),
            gl::BLEND_COLOR => Normalized(v4(s.color_buffer.blend_color)),
            gl::ALPHA_TEST_FUNC => Enums(vec![s.color_buffer.alpha_func.to_gl()]),
            gl::ALPHA_TEST_REF => Normalized(vec![s.color_buffer.alpha_ref as f64]),
            gl::FOG_MODE => Enums(vec![s.fog.mode.to_gl()]),
            gl::FOG_DENSITY => Floats(vec![s.fog.density as f64]),
            gl::FOG_START => Floats(vec![s.fog.start as f64]),
            gl::FOG_END => Floats(vec![s.fog.end as f64]),
            gl::FOG_INDEX => Floats(vec![s.fog.index as f64]),
            gl::FOG_COLOR => Normalized(v4(s.fog.color)),
            gl::FOG_COORD_SRC => Enums(vec![s.fog.coord_src]),
            gl::COLOR_WRITEMASK => Booleans(s.color_buffer.write_mask.to_vec()),
            gl::DRAW_BUFFER => Enums(vec![s.color_buffer.draw_buffer]),
            gl::READ_BUFFER => Enums(vec![s.pixel_mode.read_buffer]),
            gl::COLOR_CLEAR_VALUE => Normalized(v4(s.color_buffer.clear_color)),
            gl::INDEX_CLEAR_VALUE => Floats(vec![s.color_buffer.clear_index as f64]),
            gl::POINT_SIZE => Floats(vec![s.sizes.point_size as f64]),
            gl::LINE_WIDTH => Floats(vec![s.sizes.line_width as f64]),
            gl::LINE_STIPPLE_PATTERN => Integers(vec![s.sizes.line_stipple_pattern as i64]),
            gl::LINE_STIPPLE_REPEAT => Integers(vec![s.sizes.line_stipple_factor as i64]),
            gl::POLYGON_OFFSET_FACTOR => Floats(vec![s.polygon.offset_factor as f64]),
            gl::POLYGON_OFFSET_UNITS => Floats(vec![s.polygon.offset_units as f64]),
            gl::PERSPECTIVE_CORRECTION_HINT => Enums(vec![s.hints.perspective_correction]),
            gl::POINT_SMOOTH_HINT => Enums(vec![s.hints.point_smooth]),
            gl::LINE_SMOOTH_HINT => Enums(vec![s.hints.line_smooth]),
            gl::POLYGON_SMOOTH_HINT => Enums(vec![s.hints.polygon_smooth]),
            gl::FOG_HINT => Enums(vec![s.hints.fog]),
            gl::LIST_BASE => Integers(vec![self.lists.base as i64]),
            gl::LIST_INDEX => Integers(vec![self.lists.compiling_name() as i64]),
            gl::LIST_MODE => Enums(vec![if self.lists.is_compiling() { self.lists.compiling_mode() } else { 0 }]),
            gl::MAX_LIST_NESTING => Integers(vec![MAX_LIST_NESTING as i64]),
            gl::SCISSOR_BOX => {
                let b = &s.scissor;
                Integers(vec![b.x as i64, b.y as i64, b.width as i64, b.height as i64])
            }
            gl::MAX_CLIP_PLANES => Integers(vec![8]),
            // glDrawRangeElements' recommended maxima: Mesa llvmpipe reports 3000 for both.
            gl::MAX_ELEMENTS_VERTICES | gl::MAX_ELEMENTS_INDICES => Integers(vec![3000]),
            _ => return self.raster_pos_query(pname).ok_or(GlError::InvalidEnum),
        })
    }

    /// glIsEnabled by GLenum: INVALID_ENUM for an unknown capability.
    pub fn is_enabled_gl(&mut self, cap: u32) -> bool {
        if self.outside_begin_end().is_err() {
            return false;
        }
        match Capability::from_gl(cap) {
            Some(c) => self.is_enabled(c),
            None => {
                self.record_error(GlError::InvalidEnum);
                false
            }
        }
    }

    /// glGet*v: the value of `pname`, recording INVALID_ENUM / INVALID_OPERATION like GL.
    pub fn get(&mut self, pname: u32) -> Option<StateValue> {
        self.outside_begin_end().ok()?;
        // Mesa copies its pending attributes before answering a current-attribute query.
        if matches!(pname, gl::CURRENT_COLOR | gl::CURRENT_NORMAL | gl::CURRENT_INDEX | gl::EDGE_FLAG | gl::CURRENT_SECONDARY_COLOR | gl::CURRENT_TEXTURE_COORDS) {
            self.mesa_flush(crate::material_flush::MesaFlush::Current);
        }
        match self.get_state(pname) {
            Ok(v) => Some(v),
            Err(e) => {
                self.record_error(e);
                None
            }
        }
    }
}
