//! glPushAttrib / glPopAttrib (§6.1.14).

use glimmer_state::{gl, GlError, GlResult};

use crate::server_state::ServerState;

/// GL_MAX_ATTRIB_STACK_DEPTH (Mesa: 16).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

#[derive(Default)]
pub struct AttribStack {
    entries: Vec<(u32, ServerState)>,
}

impl AttribStack {
    pub fn depth(&self) -> usize {
        self.entries.len()
    }

    pub fn push(&mut self, mask: u32, state: &ServerState) -> GlResult {
        if self.entries.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        self.entries.push((mask, *state));
        Ok(())
    }

    /// Restore into `state` the groups that the matching push saved.
    pub fn pop(&mut self, state: &mut ServerState) -> GlResult {
        let (mask, saved) = self.entries.pop().ok_or(GlError::StackUnderflow)?;
        restore(mask, &saved, state);
        Ok(())
    }
}

fn restore(mask: u32, saved: &ServerState, state: &mut ServerState) {
    if mask & gl::CURRENT_BIT != 0 {
        state.current = saved.current;
        // Table 6.6: the raster position belongs to the current group.
        state.raster_pos = saved.raster_pos;
    }
    if mask & gl::POINT_BIT != 0 {
        state.sizes.point_size = saved.sizes.point_size;
    }
    if mask & gl::LINE_BIT != 0 {
        state.sizes.line_width = saved.sizes.line_width;
        state.sizes.line_stipple_factor = saved.sizes.line_stipple_factor;
        state.sizes.line_stipple_pattern = saved.sizes.line_stipple_pattern;
        // Table 6.11: the line group holds GL_LINE_STIPPLE's enable too.
        let bit = crate::capability::LINE_STIPPLE_BIT;
        state.misc_enables.inert = (state.misc_enables.inert & !bit) | (saved.misc_enables.inert & bit);
    }
    if mask & gl::POLYGON_BIT != 0 {
        state.polygon = saved.polygon;
        // Table 6.12: the polygon group holds the offset and stipple enables too.
        let bits = crate::capability::POLYGON_OFFSET_BITS | crate::capability::POLYGON_STIPPLE_BIT;
        state.misc_enables.inert = (state.misc_enables.inert & !bits) | (saved.misc_enables.inert & bits);
    }
    if mask & gl::POLYGON_STIPPLE_BIT != 0 {
        state.polygon_stipple = saved.polygon_stipple;
    }
    if mask & gl::FOG_BIT != 0 {
        state.fog = saved.fog;
        // Table 6.9: the fog group holds GL_FOG's enable too.
        let bit = crate::capability::FOG_BIT;
        state.misc_enables.inert = (state.misc_enables.inert & !bit) | (saved.misc_enables.inert & bit);
    }
    if mask & gl::LIGHTING_BIT != 0 {
        state.lighting = saved.lighting;
    }
    if mask & gl::DEPTH_BUFFER_BIT != 0 {
        state.depth = saved.depth;
    }
    if mask & gl::VIEWPORT_BIT != 0 {
        state.viewport = saved.viewport;
    }
    if mask & gl::TRANSFORM_BIT != 0 {
        state.transform = saved.transform;
    }
    if mask & gl::COLOR_BUFFER_BIT != 0 {
        state.color_buffer = saved.color_buffer;
        // Table 6.21: the colour-buffer group holds GL_ALPHA_TEST's enable too.
        let bit = crate::capability::ALPHA_TEST_BIT;
        state.misc_enables.inert = (state.misc_enables.inert & !bit) | (saved.misc_enables.inert & bit);
    }
    if mask & gl::SCISSOR_BIT != 0 {
        state.scissor = saved.scissor;
    }
    if mask & gl::PIXEL_MODE_BIT != 0 {
        state.pixel_mode = saved.pixel_mode;
    }
    if mask & gl::TEXTURE_BIT != 0 {
        state.texture = saved.texture;
    }
    if mask & gl::HINT_BIT != 0 {
        state.hints = saved.hints;
    }
    if mask & gl::ENABLE_BIT != 0 {
        crate::enables::Enables::of(saved).apply_to(state);
    }
}
