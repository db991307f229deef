//! glEnable / glDisable / glIsEnabled and the ENABLE_BIT snapshot.

use glimmer_state::{GlError, GlResult, MAX_LIGHTS};

use crate::capability::Capability;
use crate::material_flush::MesaFlush;
use crate::server_state::ServerState;
use crate::Context;

/// Every enable flag, gathered from the groups that own them (ENABLE_BIT of glPushAttrib).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Enables {
    lighting: bool,
    lights: [bool; MAX_LIGHTS],
    color_material: bool,
    normalize: bool,
    rescale_normal: bool,
    cull_face: bool,
    depth_test: bool,
    blend: bool,
    dither: bool,
    scissor_test: bool,
    clip_planes: u8,
    misc: crate::server_state::MiscEnables,
}

impl Enables {
    pub fn of(s: &ServerState) -> Self {
        let l = &s.lighting.lighting;
        Enables {
            lighting: l.enabled,
            lights: std::array::from_fn(|i| l.lights[i].enabled),
            color_material: l.color_material.enabled,
            normalize: s.transform.normalize,
            rescale_normal: s.transform.rescale_normal,
            cull_face: s.polygon.cull_enabled,
            depth_test: s.depth.test_enabled,
            blend: s.color_buffer.blend_enabled,
            dither: s.color_buffer.dither,
            scissor_test: s.scissor.enabled,
            clip_planes: s.transform.clip_planes.enabled,
            misc: s.misc_enables,
        }
    }

    pub fn apply_to(&self, s: &mut ServerState) {
        let l = &mut s.lighting.lighting;
        l.enabled = self.lighting;
        for (light, &on) in l.lights.iter_mut().zip(&self.lights) {
            light.enabled = on;
        }
        l.color_material.enabled = self.color_material;
        s.transform.normalize = self.normalize;
        s.transform.rescale_normal = self.rescale_normal;
        s.polygon.cull_enabled = self.cull_face;
        s.depth.test_enabled = self.depth_test;
        s.color_buffer.blend_enabled = self.blend;
        s.color_buffer.dither = self.dither;
        s.scissor.enabled = self.scissor_test;
        s.transform.clip_planes.enabled = self.clip_planes;
        s.misc_enables = self.misc;
    }
}

impl Context {
    pub(crate) fn set_capability(&mut self, cap: u32, on: bool) -> GlResult {
        let cap = Capability::from_gl(cap).ok_or(GlError::InvalidEnum)?;
        let s = &mut self.state;
        match cap {
            Capability::Lighting => s.lighting.lighting.enabled = on,
            Capability::Light(i) => s.lighting.lighting.lights[i as usize].enabled = on,
            Capability::Normalize => s.transform.normalize = on,
            Capability::RescaleNormal => s.transform.rescale_normal = on,
            Capability::ColorMaterial => {
                if s.lighting.lighting.color_material.enabled == on {
                    return Ok(()); // Mesa: no change, no flush
                }
                // Mesa llvmpipe (not §2.14.3's reading): a full flush only if vertices are stored,
                // then a copy that keeps the pending values, then the latch of the current colour —
                // which a still-pending glMaterial of a tracked parameter overrides (material_flush).
                self.mesa_flush(MesaFlush::Vertices);
                self.mesa_flush(MesaFlush::Current);
                self.state.lighting.lighting.color_material.enabled = on;
                if on {
                    self.latch_color_material();
                }
            }
            Capability::CullFace => s.polygon.cull_enabled = on,
            Capability::DepthTest => s.depth.test_enabled = on,
            Capability::Blend => s.color_buffer.blend_enabled = on,
            Capability::ColorSum => s.misc_enables.color_sum = on,
            Capability::Dither => s.color_buffer.dither = on,
            Capability::AutoNormal => s.misc_enables.auto_normal = on,
            Capability::Texture2D => s.misc_enables.texture_2d = on,
            Capability::ScissorTest => s.scissor.enabled = on,
            Capability::ClipPlane(i) => {
                // Mesa brings a plane it enables to clip space at once, analysing the projection.
                if on && !s.transform.clip_planes.is_enabled(i as usize) {
                    self.projection.analyse();
                }
                self.state.transform.clip_planes.set_enabled(i as usize, on);
            }
            Capability::Inert(i) => {
                let bit = 1u32 << i;
                if on {
                    s.misc_enables.inert |= bit;
                } else {
                    s.misc_enables.inert &= !bit;
                }
                let gl_cap = cap.to_gl();
                if on && crate::capability::has_visible_effect(gl_cap) && self.warned_inert & bit == 0 {
                    self.warned_inert |= bit;
                    eprintln!(
                        "glimmer: capability 0x{gl_cap:04X} is accepted but not implemented; \
                         the image will not show its effect"
                    );
                }
            }
        }
        Ok(())
    }

    /// glIsEnabled for a typed capability.
    pub fn is_enabled(&self, cap: Capability) -> bool {
        let s = &self.state;
        match cap {
            Capability::Lighting => s.lighting.lighting.enabled,
            Capability::Light(i) => s.lighting.lighting.lights.get(i as usize).is_some_and(|l| l.enabled),
            Capability::Normalize => s.transform.normalize,
            Capability::RescaleNormal => s.transform.rescale_normal,
            Capability::ColorMaterial => s.lighting.lighting.color_material.enabled,
            Capability::CullFace => s.polygon.cull_enabled,
            Capability::DepthTest => s.depth.test_enabled,
            Capability::Blend => s.color_buffer.blend_enabled,
            Capability::ColorSum => s.misc_enables.color_sum,
            Capability::Dither => s.color_buffer.dither,
            Capability::AutoNormal => s.misc_enables.auto_normal,
            Capability::Texture2D => s.misc_enables.texture_2d,
            Capability::ScissorTest => s.scissor.enabled,
            Capability::ClipPlane(i) => s.transform.clip_planes.is_enabled(i as usize),
            Capability::Inert(i) => s.misc_enables.inert & (1 << i) != 0,
        }
    }
}
