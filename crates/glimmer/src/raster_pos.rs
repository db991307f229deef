//! The current raster position (§2.13) and the bitmaps drawn at it (§3.7): glRasterPos,
//! glWindowPos (GL 1.4) and glBitmap, with Mesa 22.3's arithmetic (its core's
//! `_mesa_RasterPos`, which its state tracker calls for fixed-function vertex processing,
//! and `_mesa_Bitmap`).

use std::sync::Arc;

use glam::{Vec3, Vec4};
use glimmer_lighting::LightingFrame;
use glimmer_state::mesa_transform::{transform_normal, transform_point};
use glimmer_state::{gl, GlError, GlResult};

use crate::material_flush::MesaFlush;
use crate::Context;

/// The current raster position and what it carries (Table 6.6, part of the current group).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window coordinates (x, y in GL orientation: up from the bottom row; z in the depth
    /// range) and the clip w (GL_CURRENT_RASTER_POSITION).
    pub window: Vec4,
    pub valid: bool,
    pub color: Vec4,
    pub secondary_color: Vec4,
    /// The eye distance √(x² + y² + z²) (GL_CURRENT_RASTER_DISTANCE; Mesa's bitmap fragments
    /// do not use it, see `bitmap_cache`).
    pub distance: f32,
    pub index: f32,
    pub tex_coords: Vec4,
}

impl Default for RasterPos {
    /// §2.13: (0, 0, 0, 1), valid, colour (1, 1, 1, 1), secondary colour (0, 0, 0, 1),
    /// distance 0, index 1, texture coordinates (0, 0, 0, 1).
    fn default() -> Self {
        RasterPos {
            window: Vec4::new(0.0, 0.0, 0.0, 1.0),
            valid: true,
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            distance: 0.0,
            index: 1.0,
            tex_coords: Vec4::W,
        }
    }
}

/// The image of a glBitmap call, unpacked: `height` rows from the bottom up, each
/// ⌈width/8⌉ bytes, the leftmost pixel in the most significant bit of its byte.
#[derive(Clone, Debug, PartialEq)]
pub struct Bitmap {
    pub width: i32,
    pub height: i32,
    pub xorig: f32,
    pub yorig: f32,
    pub xmove: f32,
    pub ymove: f32,
    pub rows: Arc<[u8]>,
}

impl Bitmap {
    /// Bytes per row.
    pub fn stride(width: i32) -> usize {
        (width.max(0) as usize).div_ceil(8)
    }

    /// Whether the pixel in column `i` of row `j` is set.
    pub(crate) fn bit(&self, i: usize, j: usize) -> bool {
        let byte = self.rows[j * Self::stride(self.width) + i / 8];
        byte & (0x80 >> (i % 8)) != 0
    }
}

impl Context {
    /// glRasterPos: object coordinates `obj` through the modelview and projection; invalid
    /// when outside the view volume or a user clip plane (§2.13), else window coordinates
    /// with the viewport and depth range, and the raster colour lit as a vertex while
    /// lighting is enabled ([`glimmer_lighting::light_raster_pos`]), else the current colours.
    pub(crate) fn execute_raster_pos(&mut self, obj: Vec4) {
        self.mesa_flush(MesaFlush::Full);
        let eye = transform_point(self.modelview.top(), obj);
        let clip = transform_point(self.projection.top(), eye);
        let inside_volume = !(clip.z < -clip.w || clip.z > clip.w || clip.x > clip.w || clip.x < -clip.w || clip.y > clip.w || clip.y < -clip.w);
        // Mesa dots the clip coordinates with the planes carried to clip space.
        let planes = self.user_clip_planes();
        let inside_planes = (0..glimmer_state::MAX_CLIP_PLANES).filter(|&i| planes.is_enabled(i)).all(|i| {
            let p = planes.planes[i];
            clip.x * p.x + clip.y * p.y + clip.z * p.z + clip.w * p.w >= 0.0
        });
        if !(inside_volume && inside_planes) {
            self.state.raster_pos.valid = false;
            return;
        }
        let d = if clip.w == 0.0 { 1.0 } else { 1.0 / clip.w };
        let ndc = Vec3::new(clip.x * d, clip.y * d, clip.z * d);
        let ([sx, sy, sz], [tx, ty, tz]) = self.viewport_state().gl_scale_translate();
        let current = self.state.current;
        let lighting = &self.state.lighting.lighting;
        let (color, secondary_color) = if lighting.enabled {
            let inverse = self.modelview.analysed_inverse();
            let length_preserving = self.modelview.tracked().is_length_preserving();
            let frame = LightingFrame::for_state(lighting, self.modelview.top(), &inverse, length_preserving);
            // The normal in the frame Mesa lights in (see `LightingFrame`).
            let normal = match frame {
                LightingFrame::Eye => transform_normal(&inverse, Vec3::from(current.normal)),
                LightingFrame::Object { .. } => Vec3::from(current.normal),
            };
            let front = self.material_flush.mesa_materials()[0];
            glimmer_lighting::light_raster_pos(lighting, &frame, &front, obj.truncate(), normal)
        } else {
            (current.color, current.secondary_color)
        };
        self.state.raster_pos = RasterPos {
            window: Vec4::new(ndc.x * sx + tx, ndc.y * sy + ty, ndc.z * sz + tz, clip.w),
            valid: true,
            color,
            secondary_color,
            distance: (eye.x * eye.x + eye.y * eye.y + eye.z * eye.z).sqrt(),
            index: current.index,
            tex_coords: transform_point(self.texture.top(), current.tex_coords[0]),
        };
    }

    /// glWindowPos (GL 1.4 §2.13): the window position itself (z mapped into the depth range,
    /// clamped to \[0, 1\] first), always valid, with the current colours clamped (never
    /// lit) and distance 0.
    pub(crate) fn execute_window_pos(&mut self, p: Vec4) {
        self.mesa_flush(MesaFlush::Full);
        let v = &self.state.viewport;
        let (n, f) = (v.near as f32, v.far as f32);
        let z = p.z.clamp(0.0, 1.0) * (f - n) + n;
        let current = self.state.current;
        let clamp = |c: Vec4| c.clamp(Vec4::ZERO, Vec4::ONE);
        self.state.raster_pos = RasterPos {
            window: Vec4::new(p.x, p.y, z, p.w),
            valid: true,
            color: clamp(current.color),
            secondary_color: clamp(current.secondary_color),
            distance: 0.0,
            index: current.index,
            tex_coords: current.tex_coords[0],
        };
    }

    /// glBitmap (§3.7): with a valid raster position, a fragment for each set bit, of the
    /// raster colour, depth and distance, at column ⌊x_r + 10⁻⁴ − x_o⌋ + i and row
    /// ⌊y_r + 10⁻⁴ − y_o⌋ + j (Mesa adds the 10⁻⁴ to the raster position before the floor),
    /// through the fragment operations (drawn when Mesa draws them: see `bitmap_cache`); then
    /// the raster position moves by (xmove, ymove). The fragments ignore culling, polygon
    /// modes and polygon offset, and take the raster colour without the colour sum, fogged as
    /// at distance 0 (Mesa's).
    pub(crate) fn execute_bitmap(&mut self, b: &Bitmap) -> GlResult {
        if b.width < 0 || b.height < 0 {
            return Err(GlError::InvalidValue);
        }
        let rp = self.state.raster_pos;
        if !rp.valid {
            return Ok(());
        }
        const EPSILON: f32 = 0.0001;
        let x = ((rp.window.x + EPSILON) - b.xorig).floor();
        let y = ((rp.window.y + EPSILON) - b.yorig).floor();
        // A corner that is not a number, or so far away that the image cannot reach the
        // framebuffer (Mesa's integer conversion sends these off it too), draws nothing.
        const FAR: f32 = (1 << 28) as f32;
        if b.width > 0 && b.height > 0 && x.abs() < FAR && y.abs() < FAR {
            self.bitmap_to_cache(b, x as i32, y as i32);
        }
        let rp = &mut self.state.raster_pos;
        rp.window.x += b.xmove;
        rp.window.y += b.ymove;
        Ok(())
    }

    /// The CURRENT_RASTER_* values of glGet.
    pub(crate) fn raster_pos_query(&self, pname: u32) -> Option<crate::get::StateValue> {
        use crate::get::StateValue::*;
        let rp = &self.state.raster_pos;
        let v4 = |v: Vec4| v.to_array().map(|c| c as f64).to_vec();
        Some(match pname {
            gl::CURRENT_RASTER_POSITION => Floats(v4(rp.window)),
            gl::CURRENT_RASTER_POSITION_VALID => Booleans(vec![rp.valid]),
            gl::CURRENT_RASTER_COLOR => Normalized(v4(rp.color)),
            gl::CURRENT_RASTER_SECONDARY_COLOR => Normalized(v4(rp.secondary_color)),
            gl::CURRENT_RASTER_DISTANCE => Floats(vec![rp.distance as f64]),
            gl::CURRENT_RASTER_INDEX => Floats(vec![rp.index as f64]),
            gl::CURRENT_RASTER_TEXTURE_COORDS => Floats(v4(rp.tex_coords)),
            _ => return None,
        })
    }
}
