//! glReadPixels-style readback and conversion to image (top-down) layout.

use crate::Framebuffer;

impl Framebuffer {
    /// RGBA8 bytes of the `w`×`h` rectangle whose lower-left corner is (x, y), rows bottom-up
    /// as glReadPixels returns them. Pixels outside the framebuffer read as 0.
    pub fn read_rgba8(&self, x: i32, y: i32, w: u32, h: u32) -> Vec<u8> {
        let mut out = vec![0u8; w as usize * h as usize * 4];
        let (fw, fh) = (self.width() as i64, self.height() as i64);
        // The part of the request that lies inside the buffer, in request-relative columns.
        let x0 = (x as i64).max(0);
        let x1 = (x as i64 + w as i64).min(fw);
        if x1 <= x0 {
            return out;
        }
        let color = self.color();
        for row in 0..h as i64 {
            let sy = y as i64 + row;
            if sy < 0 || sy >= fh {
                continue;
            }
            let src = &color[(sy * fw + x0) as usize..(sy * fw + x1) as usize];
            let dst_start = ((row * w as i64 + (x0 - x as i64)) * 4) as usize;
            let dst = &mut out[dst_start..dst_start + src.len() * 4];
            for (d, s) in dst.chunks_exact_mut(4).zip(src) {
                d.copy_from_slice(s);
            }
        }
        out
    }

    /// The whole colour buffer as RGBA8 bytes, top row first (image layout).
    pub fn to_rgba8_top_down(&self) -> Vec<u8> {
        let w = self.width() as usize;
        let mut out = Vec::with_capacity(self.color().len() * 4);
        for row in self.color().chunks_exact(w).rev() {
            for px in row {
                out.extend_from_slice(px);
            }
        }
        out
    }
}
