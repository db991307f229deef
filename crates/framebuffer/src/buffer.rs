//! The colour (RGBA8) and depth (unsigned normalized integer) buffers.

use crate::FramebufferError;

/// Largest width or height accepted, GL_MAX_VIEWPORT_DIMS as Mesa llvmpipe reports it.
pub const MAX_DIMENSION: u32 = 16384;

/// An RGBA8 colour buffer with an optional depth buffer, rows bottom-up (row 0 = window y 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Framebuffer {
    width: u32,
    height: u32,
    depth_bits: u32,
    color: Vec<[u8; 4]>,
    /// One value per pixel in [0, depth_max()]; empty when depth_bits is 0.
    depth: Vec<u32>,
}

impl Framebuffer {
    /// A framebuffer cleared to (0,0,0,0) colour and maximum depth (1.0).
    /// Sizes are checked before anything is allocated.
    pub fn new(width: u32, height: u32, depth_bits: u32) -> Result<Self, FramebufferError> {
        if width == 0 || height == 0 {
            return Err(FramebufferError::ZeroSize);
        }
        if width > MAX_DIMENSION || height > MAX_DIMENSION {
            return Err(FramebufferError::TooLarge { width, height });
        }
        if !matches!(depth_bits, 0 | 16 | 24 | 32) {
            return Err(FramebufferError::BadDepthBits(depth_bits));
        }
        let n = width as usize * height as usize;
        let depth_max = depth_max_for(depth_bits);
        Ok(Framebuffer {
            width,
            height,
            depth_bits,
            color: vec![[0; 4]; n],
            depth: if depth_bits == 0 { Vec::new() } else { vec![depth_max; n] },
        })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// 0 (no depth buffer), 16, 24 or 32.
    pub fn depth_bits(&self) -> u32 {
        self.depth_bits
    }

    /// The stored value of depth 1.0: 2^depth_bits − 1 (0 without a depth buffer).
    pub fn depth_max(&self) -> u32 {
        depth_max_for(self.depth_bits)
    }

    /// All pixels, row-major, bottom row first.
    pub fn color(&self) -> &[[u8; 4]] {
        &self.color
    }

    pub fn color_mut(&mut self) -> &mut [[u8; 4]] {
        &mut self.color
    }

    /// Depth values, same layout as `color`; empty without a depth buffer.
    pub fn depth(&self) -> &[u32] {
        &self.depth
    }

    pub fn depth_mut(&mut self) -> &mut [u32] {
        &mut self.depth
    }

    /// Colour and depth at once, for renderers that write both.
    pub fn color_and_depth_mut(&mut self) -> (&mut [[u8; 4]], &mut [u32]) {
        (&mut self.color, &mut self.depth)
    }

    /// The pixel at window coordinates (x, y), y up. Outside the buffer: (0,0,0,0).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        if x >= self.width || y >= self.height {
            return [0; 4];
        }
        self.color[y as usize * self.width as usize + x as usize]
    }
}

fn depth_max_for(bits: u32) -> u32 {
    match bits {
        0 => 0,
        32 => u32::MAX,
        b => (1u32 << b) - 1,
    }
}
