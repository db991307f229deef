//! Vertex batch → transform → lighting → geometry → raster scene.

use std::ops::Range;

use glimmer_geometry::{DrawScratch, NormalTransform, PrimitiveState, Viewport};
use glimmer_lighting::LightingSetup;
use glimmer_raster::FragmentState;
use glimmer_state::{LightingState, Mat4, MatrixStack, PrimitiveMode, Vec3, Vec4, VertexColors};

use crate::lit_vertex_cache::{CacheState, LitVertex};
use crate::server_state::ServerState;
use crate::vertex_batch::VertexBatch;
use crate::Context;

/// How many independent primitives of one draw call go to the scene at a time.
const PRIMITIVES_PER_PART: usize = 8192;

/// Stored scene commands after which the scene is handed to the raster thread. Smaller chunks
/// shorten the start of a frame when only this thread works and the end when only the raster
/// works, and bound memory (16 Ki: 19.5 MB peak RSS on spheres_8lights, 4 Ki: 14.2 MB, speed
/// within noise); each chunk costs a pass over every tile's bin list.
const CHUNK_COMMANDS: usize = 4096;

/// Per-draw invariants, rebuilt only when the state they come from changes.
#[derive(Default)]
pub struct PipelineCache {
    lighting: Option<(LightingState, LightingSetup)>,
    normals: Option<(Mat4, bool, bool, NormalTransform)>,
    /// Geometry's reusable buffers, and identity indices for replaying display lists.
    draw: DrawScratch,
    identity: Vec<u32>,
    /// Lit-vertex cache misses: their batch indices and slots, and their inputs and results gathered.
    misses: Vec<(u32, u32)>,
    gathered: VertexBatch,
}

/// What transforming and lighting a vertex depends on besides its own attributes.
struct VertexInputs<'a> {
    modelview: &'a Mat4,
    projection: &'a Mat4,
    normalize: bool,
    rescale: bool,
    lighting: &'a LightingState,
    /// The current secondary colour (used without lighting).
    secondary: Vec4,
}

impl VertexInputs<'_> {
    fn of<'a>(modelview: &'a MatrixStack, projection: &'a MatrixStack, state: &'a ServerState) -> VertexInputs<'a> {
        VertexInputs {
            modelview: modelview.top(),
            projection: projection.top(),
            normalize: state.transform.normalize,
            rescale: state.transform.rescale_normal,
            lighting: &state.lighting.lighting,
            secondary: state.current.secondary_color,
        }
    }

    /// Eye and clip coordinates, eye normals (with lighting) and colours of the vertices.
    #[allow(clippy::too_many_arguments)]
    fn run(
        &self,
        cache: &mut PipelineCache,
        object: &[Vec4],
        normals: &[Vec3],
        colors: &[Vec4],
        eye: &mut [Vec4],
        clip: &mut [Vec4],
        eye_normals: &mut [Vec3],
        lit: &mut [VertexColors],
    ) {
        glimmer_geometry::transform_positions(self.modelview, self.projection, object, eye, clip);
        if self.lighting.enabled {
            let transform = cache.normal_transform(self.modelview, self.normalize, self.rescale);
            transform.apply_all(normals, eye_normals);
            let setup = cache.lighting_setup(self.lighting);
            glimmer_lighting::light_vertices(setup, eye, eye_normals, colors, lit);
        } else {
            // §2.14.6: without lighting the current colours are used, clamped.
            let secondary = self.secondary.clamp(Vec4::ZERO, Vec4::ONE);
            for (out, color) in lit.iter_mut().zip(colors) {
                *out = VertexColors::both(color.clamp(Vec4::ZERO, Vec4::ONE), secondary);
            }
        }
    }
}

impl PipelineCache {
    fn lighting_setup(&mut self, state: &LightingState) -> &LightingSetup {
        let stale = !matches!(&self.lighting, Some((s, _)) if s == state);
        if stale {
            self.lighting = Some((*state, LightingSetup::new(state)));
        }
        &self.lighting.as_ref().expect("just built").1
    }

    fn normal_transform(&mut self, modelview: &Mat4, normalize: bool, rescale: bool) -> &NormalTransform {
        let stale = !matches!(&self.normals, Some((m, n, r, _)) if m == modelview && *n == normalize && *r == rescale);
        if stale {
            self.normals = Some((*modelview, normalize, rescale, NormalTransform::new(modelview, normalize, rescale)));
        }
        &self.normals.as_ref().expect("just built").3
    }
}

impl Context {
    /// Transform and light the vertices of the batch that are not lit yet, with the current state.
    pub(crate) fn light_pending(&mut self) {
        let start = self.batch.lit.len();
        let end = self.batch.len();
        if start == end {
            return;
        }
        let batch = &mut self.batch;
        batch.eye.resize(end, Vec4::ZERO);
        batch.clip.resize(end, Vec4::ZERO);
        batch.lit.resize(end, VertexColors::default());
        batch.eye_normals.resize(end, Vec3::Z);
        let lighting = &self.state.lighting.lighting;
        if lighting.enabled && self.lit_cache.worthwhile(self.cache.lighting_setup(lighting)) {
            self.light_pending_cached(start..end);
        } else {
            let inputs = VertexInputs::of(&self.modelview, &self.projection, &self.state);
            let b = &mut self.batch;
            inputs.run(
                &mut self.cache,
                &b.object[start..end],
                &b.normals[start..end],
                &b.colors[start..end],
                &mut b.eye[start..end],
                &mut b.clip[start..end],
                &mut b.eye_normals[start..end],
                &mut b.lit[start..end],
            );
        }
    }

    /// As [`Context::light_pending`], taking the results of vertices seen before under the same
    /// state from the lit-vertex cache and computing only the others.
    fn light_pending_cached(&mut self, range: Range<usize>) {
        let inputs = VertexInputs::of(&self.modelview, &self.projection, &self.state);
        let cache_state = CacheState {
            modelview: *inputs.modelview,
            projection: *inputs.projection,
            normalize: inputs.normalize,
            rescale: inputs.rescale,
            lighting: *inputs.lighting,
        };
        let lc = &mut self.lit_cache;
        let b = &mut self.batch;
        lc.use_state(&cache_state);
        let misses = &mut self.cache.misses;
        misses.clear();
        for i in range.clone() {
            match lc.get(b.object[i], b.normals[i], b.colors[i]) {
                // (eye and eye_normals are left as they are: nothing after lighting reads them)
                Ok(v) => {
                    b.clip[i] = v.clip;
                    b.lit[i] = v.lit;
                }
                Err(slot) => misses.push((i as u32, slot)),
            }
        }
        if misses.is_empty() {
            return;
        }
        let misses = std::mem::take(&mut self.cache.misses);
        if misses.len() == range.len() {
            // Nothing to reuse: compute in place.
            let r = range.clone();
            inputs.run(
                &mut self.cache,
                &b.object[r.clone()],
                &b.normals[r.clone()],
                &b.colors[r.clone()],
                &mut b.eye[r.clone()],
                &mut b.clip[r.clone()],
                &mut b.eye_normals[r.clone()],
                &mut b.lit[r],
            );
        } else {
            // Gather the misses, compute them together (a batch for the SIMD lanes), scatter.
            let g = &mut self.cache.gathered;
            g.clear();
            for &(i, _) in &misses {
                let i = i as usize;
                g.push(b.object[i], b.normals[i], b.colors[i], false);
            }
            let n = misses.len();
            g.eye.resize(n, Vec4::ZERO);
            g.clip.resize(n, Vec4::ZERO);
            g.eye_normals.resize(n, Vec3::Z);
            g.lit.resize(n, VertexColors::default());
            let mut g = std::mem::take(&mut self.cache.gathered);
            inputs.run(&mut self.cache, &g.object, &g.normals, &g.colors, &mut g.eye, &mut g.clip, &mut g.eye_normals, &mut g.lit);
            for (k, &(i, _)) in misses.iter().enumerate() {
                let i = i as usize;
                b.eye[i] = g.eye[k];
                b.clip[i] = g.clip[k];
                b.eye_normals[i] = g.eye_normals[k];
                b.lit[i] = g.lit[k];
            }
            self.cache.gathered = g;
        }
        for &(i, slot) in &misses {
            let i = i as usize;
            lc.put(slot, b.object[i], b.normals[i], b.colors[i], LitVertex { clip: b.clip[i], lit: b.lit[i] });
        }
        self.cache.misses = misses;
    }

    /// Draw the whole batch as `mode` (with `indices` into it, or in order), then empty it.
    pub(crate) fn draw_batch(&mut self, mode: PrimitiveMode, indices: Option<&[u32]>) {
        self.light_pending();
        let batch = std::mem::take(&mut self.batch);
        let mut identity = std::mem::take(&mut self.cache.identity);
        // Mesa llvmpipe replays display lists as indexed draws, and its indexed path splits smooth
        // quads along the other diagonal than its in-order path: replay lists with identity indices.
        let indices = match indices {
            None if self.lists.nesting > 0 => {
                let n = batch.len();
                if identity.len() < n {
                    identity = (0..n as u32).collect();
                }
                Some(&identity[..n])
            }
            other => other,
        };
        // A very large draw of independent primitives goes to the scene in parts, so that full
        // chunks can be rasterized (in order, same image) while the rest is still being set up,
        // and the scene's memory stays bounded. Modes whose primitives share vertices, and quads
        // (whose split depends on Mesa's draw segments), are drawn whole.
        let part = match mode {
            PrimitiveMode::Points => 1,
            PrimitiveMode::Lines => 2,
            PrimitiveMode::Triangles => 3,
            _ => 0,
        } * PRIMITIVES_PER_PART;
        let n = batch.len();
        match indices {
            Some(idx) if part > 0 && idx.len() > part => {
                // Every part indexes the whole batch: window positions computed once.
                self.cache.draw.prepare(&batch.clip, &self.viewport_state());
                for chunk in idx.chunks(part) {
                    self.draw_part(mode, &batch, 0..n, Some(chunk), true);
                }
            }
            None if part > 0 && n > part => {
                for start in (0..n).step_by(part) {
                    self.draw_part(mode, &batch, start..(start + part).min(n), None, false);
                }
            }
            _ => self.draw_part(mode, &batch, 0..n, indices, false),
        }
        self.cache.identity = identity;
        let mut batch = batch;
        batch.clear();
        self.batch = batch;
    }

    /// Hand vertices `range` of `batch` (with `indices` relative to the range's start) to
    /// geometry, then start rasterizing if the scene holds a full chunk. `prepared`: the draw
    /// scratch already holds the window positions of exactly these vertices.
    fn draw_part(
        &mut self,
        mode: PrimitiveMode,
        batch: &VertexBatch,
        range: Range<usize>,
        indices: Option<&[u32]>,
        prepared: bool,
    ) {
        let fragment = self.fragment_state();
        let primitive = self.primitive_state();
        let viewport = self.viewport_state();
        let (clip, lit, flags) = (&batch.clip[range.clone()], &batch.lit[range.clone()], &batch.edge_flags[range]);
        let scratch = &mut self.cache.draw;
        if !prepared {
            scratch.prepare(clip, &viewport);
        }
        glimmer_geometry::draw_prepared(
            scratch,
            mode,
            clip,
            lit,
            Some(flags),
            indices,
            &primitive,
            &viewport,
            &fragment,
            &mut self.scene,
        );
        // Render in chunks (same image: tiles still run their commands in order): bounded
        // scene memory, and each full chunk is rasterized on the raster thread while this
        // thread goes on with the next one.
        if self.scene.len() >= CHUNK_COMMANDS {
            self.render_scene_in_background();
        }
    }

    /// The per-fragment state of §4.1 from the current GL state.
    pub(crate) fn fragment_state(&self) -> FragmentState {
        let s = &self.state;
        let color = &s.color_buffer;
        FragmentState {
            // §4.1.5: with no depth buffer the depth test always passes and nothing is written.
            depth_test: s.depth.test_enabled && self.format.depth_bits > 0,
            depth_func: s.depth.func,
            depth_write: s.depth.write_mask,
            blend: color.blend_enabled.then_some((color.blend_src, color.blend_dst)),
            color_mask: color.color_mask,
            // §3.9: while lighting is enabled the colour sum is always applied.
            color_sum: s.lighting.lighting.enabled || s.misc_enables.color_sum,
            flat: s.lighting.shade_model == glimmer_state::ShadeModel::Flat,
            // §4.1.2: fragments outside the scissor box are discarded.
            scissor: self.scissor_box(),
        }
    }

    pub(crate) fn primitive_state(&self) -> PrimitiveState {
        let s = &self.state;
        PrimitiveState {
            front_face: s.polygon.front_face,
            cull: s.polygon.cull_enabled.then_some(s.polygon.cull_face),
            polygon_mode: s.polygon.mode,
            flat: s.lighting.shade_model == glimmer_state::ShadeModel::Flat,
            point_size: s.sizes.point_size,
            line_width: s.sizes.line_width,
        }
    }

    pub(crate) fn viewport_state(&self) -> Viewport {
        let v = &self.state.viewport;
        Viewport {
            x: v.x,
            y: v.y,
            width: v.width,
            height: v.height,
            near: v.near,
            far: v.far,
            framebuffer_height: self.format.height as i32,
        }
    }
}
