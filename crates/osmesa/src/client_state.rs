//! Client-side state the C API owns (§2.8 vertex arrays, §3.6.1 / §4.3.2 pixel storage) and
//! the glPushClientAttrib stack.

use std::ffi::c_void;

use glimmer::gl;

use crate::types::*;

/// One vertex array: glXxxPointer's arguments and the enable flag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrayPointer {
    pub enabled: bool,
    pub size: i32,
    pub ty: GLenum,
    /// As specified (0 = tightly packed); see [`ArrayPointer::byte_stride`].
    pub stride: i32,
    pub ptr: *const c_void,
}

impl ArrayPointer {
    const fn new(size: i32, ty: GLenum) -> Self {
        ArrayPointer { enabled: false, size, ty, stride: 0, ptr: std::ptr::null() }
    }

    /// The distance between elements in bytes.
    pub fn byte_stride(&self) -> usize {
        if self.stride > 0 { self.stride as usize } else { self.size.max(0) as usize * type_size(self.ty) }
    }

    /// Enabled with a pointer to read.
    pub fn active(&self) -> bool {
        self.enabled && !self.ptr.is_null()
    }
}

/// Bytes of one component of `ty` (0 for a type that is not a component type).
pub fn type_size(ty: GLenum) -> usize {
    match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT => 2,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT => 4,
        gl::DOUBLE => 8,
        _ => 0,
    }
}

/// GL 1.4 secondary colour array names (not in glimmer's `gl` module).
pub const SECONDARY_COLOR_ARRAY_SIZE: GLenum = 0x845A;
pub const SECONDARY_COLOR_ARRAY_TYPE: GLenum = 0x845B;
pub const SECONDARY_COLOR_ARRAY_STRIDE: GLenum = 0x845C;
pub const SECONDARY_COLOR_ARRAY_POINTER: GLenum = 0x845D;

/// The six arrays of GL 1.3 (one texture unit) and GL 1.4's secondary colour. Texture
/// coordinates are accepted and reported but not drawn: glimmer has no texturing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClientArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub secondary_color: ArrayPointer,
    pub index: ArrayPointer,
    /// One texture-coordinate array per unit; the calls use the client-active one.
    pub tex_coords: [ArrayPointer; MAX_TEXTURE_COORD_UNITS],
    /// glClientActiveTexture's unit (saved by CLIENT_VERTEX_ARRAY_BIT, as in Mesa).
    pub client_active_texture: usize,
    pub edge_flag: ArrayPointer,
}

impl Default for ClientArrays {
    /// Table 6.6-6.8 initial values.
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4, gl::FLOAT),
            normal: ArrayPointer::new(3, gl::FLOAT),
            color: ArrayPointer::new(4, gl::FLOAT),
            secondary_color: ArrayPointer::new(3, gl::FLOAT),
            index: ArrayPointer::new(1, gl::FLOAT),
            tex_coords: [ArrayPointer::new(4, gl::FLOAT); MAX_TEXTURE_COORD_UNITS],
            client_active_texture: 0,
            edge_flag: ArrayPointer::new(1, gl::UNSIGNED_BYTE),
        }
    }
}

/// Texture-coordinate units (Mesa llvmpipe: GL_MAX_TEXTURE_COORDS 8); glClientActiveTexture
/// beyond them is INVALID_ENUM.
pub const MAX_TEXTURE_COORD_UNITS: usize = 8;

impl ClientArrays {
    /// The texture-coordinate array of the client-active unit.
    pub fn tex_coord(&self) -> &ArrayPointer {
        &self.tex_coords[self.client_active_texture]
    }

    pub fn tex_coord_mut(&mut self) -> &mut ArrayPointer {
        &mut self.tex_coords[self.client_active_texture]
    }

    /// The array a glEnableClientState capability names.
    pub fn by_cap(&mut self, cap: GLenum) -> Option<&mut ArrayPointer> {
        Some(match cap {
            gl::VERTEX_ARRAY => &mut self.vertex,
            gl::NORMAL_ARRAY => &mut self.normal,
            gl::COLOR_ARRAY => &mut self.color,
            gl::SECONDARY_COLOR_ARRAY => &mut self.secondary_color,
            gl::INDEX_ARRAY => &mut self.index,
            gl::TEXTURE_COORD_ARRAY => self.tex_coord_mut(),
            gl::EDGE_FLAG_ARRAY => &mut self.edge_flag,
            _ => return None,
        })
    }
}

/// PACK_* or UNPACK_* pixel storage modes (Table 3.1 / 4.5 defaults).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelModes {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub alignment: i32,
    pub image_height: i32,
    pub skip_images: i32,
}

impl Default for PixelModes {
    fn default() -> Self {
        PixelModes {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelStore {
    pub pack: PixelModes,
    pub unpack: PixelModes,
}

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (Mesa: 16).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

#[derive(Clone, Debug, Default)]
pub struct ClientState {
    pub arrays: ClientArrays,
    pub pixels: PixelStore,
    /// glPushClientAttrib: the mask and a copy of both groups.
    pub stack: Vec<(GLbitfield, ClientArrays, PixelStore)>,
}

impl ClientState {
    /// glPixelStore: Err(INVALID_ENUM / INVALID_VALUE) as §3.6.1 says.
    pub fn pixel_store(&mut self, pname: GLenum, value: i32) -> glimmer::GlResult {
        use glimmer::GlError::{InvalidEnum, InvalidValue};
        let (modes, field) = match pname {
            gl::PACK_SWAP_BYTES..=gl::PACK_ALIGNMENT => (&mut self.pixels.pack, pname - gl::PACK_SWAP_BYTES),
            gl::UNPACK_SWAP_BYTES..=gl::UNPACK_ALIGNMENT => (&mut self.pixels.unpack, pname - gl::UNPACK_SWAP_BYTES),
            gl::PACK_SKIP_IMAGES | gl::PACK_IMAGE_HEIGHT => (&mut self.pixels.pack, pname),
            gl::UNPACK_SKIP_IMAGES | gl::UNPACK_IMAGE_HEIGHT => (&mut self.pixels.unpack, pname),
            _ => return Err(InvalidEnum),
        };
        let non_negative = |v: i32| if v < 0 { Err(InvalidValue) } else { Ok(v) };
        match field {
            0 => modes.swap_bytes = value != 0,
            1 => modes.lsb_first = value != 0,
            2 => modes.row_length = non_negative(value)?,
            3 => modes.skip_rows = non_negative(value)?,
            4 => modes.skip_pixels = non_negative(value)?,
            5 => {
                if !matches!(value, 1 | 2 | 4 | 8) {
                    return Err(InvalidValue);
                }
                modes.alignment = value;
            }
            gl::PACK_SKIP_IMAGES | gl::UNPACK_SKIP_IMAGES => modes.skip_images = non_negative(value)?,
            gl::PACK_IMAGE_HEIGHT | gl::UNPACK_IMAGE_HEIGHT => modes.image_height = non_negative(value)?,
            _ => return Err(InvalidEnum),
        }
        Ok(())
    }

    pub fn push(&mut self, mask: GLbitfield) -> glimmer::GlResult {
        if self.stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return Err(glimmer::GlError::StackOverflow);
        }
        self.stack.push((mask, self.arrays, self.pixels));
        Ok(())
    }

    pub fn pop(&mut self) -> glimmer::GlResult {
        let (mask, arrays, pixels) = self.stack.pop().ok_or(glimmer::GlError::StackUnderflow)?;
        if mask & gl::CLIENT_PIXEL_STORE_BIT != 0 {
            self.pixels = pixels;
        }
        if mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.arrays = arrays;
        }
        Ok(())
    }

    /// glGet of client state: Some((kind, values)) for the pnames this state answers.
    pub fn get(&self, pname: GLenum) -> Option<glimmer::StateValue> {
        use glimmer::StateValue::{Booleans, Enums, Integers};
        let a = &self.arrays;
        let (p, u) = (&self.pixels.pack, &self.pixels.unpack);
        let int = |v: i32| Integers(vec![v as i64]);
        Some(match pname {
            gl::VERTEX_ARRAY => Booleans(vec![a.vertex.enabled]),
            gl::NORMAL_ARRAY => Booleans(vec![a.normal.enabled]),
            gl::COLOR_ARRAY => Booleans(vec![a.color.enabled]),
            gl::SECONDARY_COLOR_ARRAY => Booleans(vec![a.secondary_color.enabled]),
            SECONDARY_COLOR_ARRAY_SIZE => int(a.secondary_color.size),
            SECONDARY_COLOR_ARRAY_TYPE => Enums(vec![a.secondary_color.ty]),
            SECONDARY_COLOR_ARRAY_STRIDE => int(a.secondary_color.stride),
            gl::INDEX_ARRAY => Booleans(vec![a.index.enabled]),
            gl::TEXTURE_COORD_ARRAY => Booleans(vec![a.tex_coord().enabled]),
            gl::EDGE_FLAG_ARRAY => Booleans(vec![a.edge_flag.enabled]),
            gl::VERTEX_ARRAY_SIZE => int(a.vertex.size),
            gl::VERTEX_ARRAY_TYPE => Enums(vec![a.vertex.ty]),
            gl::VERTEX_ARRAY_STRIDE => int(a.vertex.stride),
            gl::NORMAL_ARRAY_TYPE => Enums(vec![a.normal.ty]),
            gl::NORMAL_ARRAY_STRIDE => int(a.normal.stride),
            gl::COLOR_ARRAY_SIZE => int(a.color.size),
            gl::COLOR_ARRAY_TYPE => Enums(vec![a.color.ty]),
            gl::COLOR_ARRAY_STRIDE => int(a.color.stride),
            gl::INDEX_ARRAY_TYPE => Enums(vec![a.index.ty]),
            gl::INDEX_ARRAY_STRIDE => int(a.index.stride),
            gl::TEXTURE_COORD_ARRAY_SIZE => int(a.tex_coord().size),
            gl::TEXTURE_COORD_ARRAY_TYPE => Enums(vec![a.tex_coord().ty]),
            gl::TEXTURE_COORD_ARRAY_STRIDE => int(a.tex_coord().stride),
            gl::CLIENT_ACTIVE_TEXTURE => Enums(vec![gl::TEXTURE0 + a.client_active_texture as u32]),
            gl::EDGE_FLAG_ARRAY_STRIDE => int(a.edge_flag.stride),
            gl::PACK_SWAP_BYTES => Booleans(vec![p.swap_bytes]),
            gl::PACK_LSB_FIRST => Booleans(vec![p.lsb_first]),
            gl::PACK_ROW_LENGTH => int(p.row_length),
            gl::PACK_SKIP_ROWS => int(p.skip_rows),
            gl::PACK_SKIP_PIXELS => int(p.skip_pixels),
            gl::PACK_ALIGNMENT => int(p.alignment),
            gl::PACK_IMAGE_HEIGHT => int(p.image_height),
            gl::PACK_SKIP_IMAGES => int(p.skip_images),
            gl::UNPACK_SWAP_BYTES => Booleans(vec![u.swap_bytes]),
            gl::UNPACK_LSB_FIRST => Booleans(vec![u.lsb_first]),
            gl::UNPACK_ROW_LENGTH => int(u.row_length),
            gl::UNPACK_SKIP_ROWS => int(u.skip_rows),
            gl::UNPACK_SKIP_PIXELS => int(u.skip_pixels),
            gl::UNPACK_ALIGNMENT => int(u.alignment),
            gl::UNPACK_IMAGE_HEIGHT => int(u.image_height),
            gl::UNPACK_SKIP_IMAGES => int(u.skip_images),
            gl::CLIENT_ATTRIB_STACK_DEPTH => int(self.stack.len() as i32),
            gl::MAX_CLIENT_ATTRIB_STACK_DEPTH => int(MAX_CLIENT_ATTRIB_STACK_DEPTH as i32),
            _ => return None,
        })
    }
}
