//! Vertex batch → transform → lighting → geometry → raster scene.

use std::ops::Range;

use glimmer_geometry::{DrawScratch, NormalTransform, PrimitiveState, Viewport};
use glimmer_lighting::{LightingFrame, LightingSetup};
use glimmer_raster::FragmentState;
use glimmer_state::{LightingState, Mat4, PrimitiveMode, Vec4, VertexColors};

use crate::recent_vertices::RecentVertices;
use crate::vertex_batch::VertexBatch;
use crate::vertex_cache::VertexCache;
use crate::Context;

/// How many independent primitives of one draw call go to the scene at a time, at most.
const PRIMITIVES_PER_PART: usize = 8192;

/// ... and at least (a part that fills a scene to its chunk limit may leave it short of it,
/// when primitives are clipped away or add secondary-colour records).
const MIN_PRIMITIVES_PER_PART: usize = 64;

/// Stored scene commands after which the scene is handed to the raster thread (the first
/// chunk after the framebuffer was taken back is smaller, see `raster_thread.rs`). Chunks
/// bound memory (with 3 chunks in flight, peak RSS on mid_lists: 4 Ki 17.7 MB, 2 Ki 14.6 MB,
/// 1 Ki 12.5 MB); each costs a pass over every tile's bin list and a hand-over (1 Ki:
/// mid_immediate and teapots ~4 % slower than 2 Ki, mid_lists ~8 % faster, with 64×64 tiles;
/// with tiles of a band's width, spheres_8lights 1.02×).
pub(crate) const CHUNK_COMMANDS: usize = 2048;

/// Commands a scene has room for when made: a chunk, and what the part that reaches the
/// chunk limit may add past it (up to [`MIN_PRIMITIVES_PER_PART`] primitives, each with its
/// secondary-colour record or split by clipping), so that its records are not moved to a
/// block twice the size (which left mid_readback's scenes 0.5 MB each, 1.1 MB more peak RSS).
pub(crate) const SCENE_CAPACITY: usize = CHUNK_COMMANDS + 4 * MIN_PRIMITIVES_PER_PART;

/// Per-draw invariants, rebuilt only when the state they come from changes.
#[derive(Default)]
pub struct PipelineCache {
    lighting: Option<(LightingState, LightingFrame, LightingSetup)>,
    normals: Option<(Mat4, Mat4, bool, bool, LightingFrame, NormalTransform)>,
    /// Bumped whenever `lighting` or `normals` is rebuilt: what `recent`'s results were lit with.
    generation: u64,
    /// Geometry's reusable buffers, and identity indices for replaying display lists.
    draw: DrawScratch,
    identity: Vec<u32>,
    /// Immediate-mode GL_TRIANGLES: each distinct vertex kept once.
    vertices: VertexCache,
    /// The last draws' lit vertices, for the strips that repeat them.
    pub(crate) recent: RecentVertices,
}

/// The per-draw invariants of lit vertices, and the kept vertices lit with them.
struct LitVertexState<'c> {
    setup: &'c LightingSetup,
    normals: &'c NormalTransform,
    generation: u64,
    recent: &'c mut RecentVertices,
}

impl PipelineCache {
    /// The lighting setup for `state` and the normal transform for `modelview`, rebuilt where
    /// they changed.
    /// `frame`: where Mesa lights (eye space, or object space for directional lights under a
    /// rigid modelview), which decides both the setup's lights and the normals' transform.
    #[allow(clippy::too_many_arguments)]
    fn lit_vertex_state(
        &mut self,
        state: &LightingState,
        frame: LightingFrame,
        modelview: &Mat4,
        inverse: &Mat4,
        normalize: bool,
        rescale: bool,
    ) -> LitVertexState<'_> {
        if !matches!(&self.lighting, Some((s, f, _)) if s == state && *f == frame) {
            self.lighting = Some((*state, frame, LightingSetup::in_frame(state, frame)));
            self.generation += 1;
        }
        let stale = !matches!(&self.normals, Some((m, i, n, r, f, _)) if m == modelview && i == inverse && *n == normalize && *r == rescale && *f == frame);
        if stale {
            let transform = match frame {
                LightingFrame::Eye => NormalTransform::from_inverse(inverse, normalize, rescale),
                LightingFrame::Object { .. } => NormalTransform::untransformed(normalize),
            };
            self.normals = Some((*modelview, *inverse, normalize, rescale, frame, transform));
            self.generation += 1;
        }
        LitVertexState {
            setup: &self.lighting.as_ref().expect("just built").2,
            normals: &self.normals.as_ref().expect("just built").5,
            generation: self.generation,
            recent: &mut self.recent,
        }
    }
}

/// Transform and light vertices `range` of `b` (its result arrays long enough).
fn transform_and_light(modelview: &Mat4, projection: &Mat4, normals: &NormalTransform, setup: &LightingSetup, b: &mut VertexBatch, range: Range<usize>) {
    glimmer_geometry::transform_positions(modelview, projection, &b.object[range.clone()], &mut b.eye[range.clone()], &mut b.clip[range.clone()]);
    normals.apply_all(&b.normals[range.clone()], &mut b.eye_normals[range.clone()]);
    glimmer_lighting::light_vertices(setup, &b.eye[range.clone()], &b.eye_normals[range.clone()], &b.colors[range.clone()], &mut b.lit[range]);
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
        batch.clip.resize(end, Vec4::ZERO);
        batch.lit.resize(end, VertexColors::default());
        let modelview = *self.modelview.top();
        let lighting = &self.state.lighting.lighting;
        // Mesa's normals go through the inverse its matrix analysis made at the draw.
        let inverse = if lighting.enabled { self.modelview.analysed_inverse() } else { Mat4::IDENTITY };
        let projection = self.projection.top();
        if lighting.enabled {
            let length_preserving = self.modelview.tracked().is_length_preserving();
            // Mesa's rescale factor is 1 under a length-preserving modelview
            // (update_modelview_scale), where §2.11.3's is 1 ± an ulp: no rescale there.
            let (normalize, rescale) = (self.state.transform.normalize, self.state.transform.rescale_normal && !length_preserving);
            let frame = LightingFrame::for_state(lighting, &modelview, &inverse, length_preserving);
            let v = self.cache.lit_vertex_state(lighting, frame, &modelview, &inverse, normalize, rescale);
            if v.recent.wants(end - start) {
                // Vertices a recent draw lit with this state take its results; the others are
                // lit in the store.
                let key = (v.generation, *projection);
                let fresh = v.recent.look_up(key, &batch.object[start..end], &batch.normals[start..end], &batch.colors[start..end]);
                transform_and_light(&modelview, projection, v.normals, v.setup, v.recent.store(), fresh);
                v.recent.copy_out(&mut batch.clip[start..end], &mut batch.lit[start..end]);
            } else {
                batch.eye.resize(end, Vec4::ZERO);
                batch.eye_normals.resize(end, glimmer_state::Vec3::Z);
                transform_and_light(&modelview, projection, v.normals, v.setup, batch, start..end);
            }
        } else {
            batch.eye.resize(end, Vec4::ZERO);
            glimmer_geometry::transform_positions(
                &modelview,
                projection,
                &batch.object[start..end],
                &mut batch.eye[start..end],
                &mut batch.clip[start..end],
            );
            // §2.14.6: without lighting the current colours are used, clamped.
            let secondary = self.state.current.secondary_color.clamp(Vec4::ZERO, Vec4::ONE);
            for (out, color) in batch.lit[start..end].iter_mut().zip(&batch.colors[start..end]) {
                *out = VertexColors::both(color.clamp(Vec4::ZERO, Vec4::ONE), secondary);
            }
        }
        if self.fog_enabled() {
            self.set_fog_coordinates(start..end);
        }
    }

    /// GL_FOG is enabled.
    pub(crate) fn fog_enabled(&self) -> bool {
        self.state.misc_enables.inert & crate::capability::FOG_BIT != 0
    }

    /// The fog coordinates of vertices `range` (§3.10), carried to the rasterizer in the
    /// secondary colours' w (which the colour sum does not read): as Mesa's vertex program
    /// makes them (ffvertex_prog's default GL_EYE_PLANE_ABSOLUTE_NV distance), |z_e|, the eye
    /// z a DP4 of the object position with the modelview's third row, summed from the last
    /// product down as llvmpipe sums its dot products. With GL_FOG_COORD_SRC = GL_FOG_COORD,
    /// the current fog coordinate: always 0 here, as glFogCoord is not implemented.
    fn set_fog_coordinates(&mut self, range: Range<usize>) {
        let m = self.modelview.top();
        let row = Vec4::new(m.x_axis.z, m.y_axis.z, m.z_axis.z, m.w_axis.z);
        let from_depth = self.state.fog.coord_src == glimmer_state::gl::FRAGMENT_DEPTH;
        let batch = &mut self.batch;
        for (out, p) in batch.lit[range.clone()].iter_mut().zip(&batch.object[range]) {
            let c = if from_depth { (p.x * row.x + (p.y * row.y + (p.z * row.z + p.w * row.w))).abs() } else { 0.0 };
            out.front_secondary.w = c;
            out.back_secondary.w = c;
        }
    }

    /// Draw the whole batch as `mode` (with `indices` into it, or in order), then empty it.
    pub(crate) fn draw_batch(&mut self, mode: PrimitiveMode, indices: Option<&[u32]>) {
        // Independent triangles sent in order, none lit yet: light each distinct vertex once.
        // (Not quads: Mesa splits indexed quads along the other diagonal.)
        let dedup = indices.is_none() && mode == PrimitiveMode::Triangles && self.lists.nesting == 0 && self.batch.lit.is_empty();
        let cached = if dedup { self.cache.vertices.deduplicate(&mut self.batch) } else { None };
        let indices = indices.or(cached.as_deref());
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
        // A draw of independent primitives goes to the scene in parts that fill it up to its
        // chunk limit, so that full chunks are rasterized (in order, same image) while the
        // rest is still being set up, and no scene grows past its chunk by most of a draw.
        // Modes whose primitives share vertices, and quads (whose split depends on Mesa's draw
        // segments), are drawn whole.
        let per_primitive = match mode {
            PrimitiveMode::Points => 1,
            PrimitiveMode::Lines => 2,
            PrimitiveMode::Triangles => 3,
            _ => 0,
        };
        let n = batch.len();
        match indices {
            _ if per_primitive == 0 => {
                self.prepare_window_positions(&batch.clip);
                self.draw_part(mode, &batch, 0..n, indices);
            }
            Some(idx) => {
                // Every part indexes the whole batch: window positions computed once.
                self.prepare_window_positions(&batch.clip);
                let mut start = 0;
                while start < idx.len() {
                    let end = (start + per_primitive * self.part_primitives()).min(idx.len());
                    self.draw_part(mode, &batch, 0..n, Some(&idx[start..end]));
                    start = end;
                }
            }
            None => {
                let mut start = 0;
                while start < n {
                    let range = start..(start + per_primitive * self.part_primitives()).min(n);
                    self.prepare_window_positions(&batch.clip[range.clone()]);
                    self.draw_part(mode, &batch, range.clone(), None);
                    start = range.end;
                }
            }
        }
        self.cache.identity = identity;
        if let Some(cached) = cached {
            self.cache.vertices.restore_indices(cached);
        }
        let mut batch = batch;
        batch.clear();
        self.batch = batch;
    }

    /// Window positions and clip codes (view volume and user planes) of `clip`, for the
    /// [`Context::draw_part`] calls that follow.
    fn prepare_window_positions(&mut self, clip: &[Vec4]) {
        let (viewport, user_planes) = (self.viewport_state(), self.user_clip_planes());
        self.cache.draw.prepare_with_user_planes(clip, &viewport, &user_planes);
    }

    /// Independent primitives of a draw to send to the scene next: as many as its chunk
    /// limit leaves room for (at least [`MIN_PRIMITIVES_PER_PART`], at most
    /// [`PRIMITIVES_PER_PART`]). With culling, always [`PRIMITIVES_PER_PART`]: whether a part
    /// goes through Mesa's draw pipeline, which decides the face of slivers, depends on all of
    /// its vertices (see geometry's `draw_prepared`), so parts stay independent of the chunks.
    pub(crate) fn part_primitives(&self) -> usize {
        if self.state.polygon.cull_enabled {
            return PRIMITIVES_PER_PART;
        }
        let room = self.raster_thread.chunk_limit().saturating_sub(self.scene.len());
        room.clamp(MIN_PRIMITIVES_PER_PART, PRIMITIVES_PER_PART)
    }

    /// Hand vertices `range` of `batch` (with `indices` relative to the range's start; their
    /// window positions prepared by [`Context::prepare_window_positions`]) to geometry, then
    /// start rasterizing if the scene holds a full chunk.
    fn draw_part(&mut self, mode: PrimitiveMode, batch: &VertexBatch, range: Range<usize>, indices: Option<&[u32]>) {
        self.flush_bitmap_cache();
        let fragment = self.fragment_state();
        let primitive = self.primitive_state();
        let viewport = self.viewport_state();
        let (clip, lit, flags) = (&batch.clip[range.clone()], &batch.lit[range.clone()], &batch.edge_flags[range]);
        glimmer_geometry::draw_prepared(
            &self.cache.draw,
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
        self.render_full_chunk();
    }

    /// Render in chunks (same image: tiles still run their commands in order): bounded scene
    /// memory, and each full chunk is rasterized on the raster thread while this thread goes
    /// on with the next one. Called after each addition to the scene.
    pub(crate) fn render_full_chunk(&mut self) {
        if self.scene.len() >= self.raster_thread.chunk_limit() {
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
            blend: color.blend_enabled.then(|| {
                let [equation_rgb, equation_alpha] = color.blend_equation;
                let functions = glimmer_raster::Blend {
                    src_rgb: color.blend_src,
                    dst_rgb: color.blend_dst,
                    src_alpha: color.blend_src_alpha,
                    dst_alpha: color.blend_dst_alpha,
                    equation_rgb,
                    equation_alpha,
                    color: [0; 4],
                };
                functions.with_color(color.blend_color.to_array())
            }),
            color_mask: color.color_mask,
            // §3.9: while lighting is enabled the colour sum is always applied.
            color_sum: s.lighting.lighting.enabled || s.misc_enables.color_sum,
            flat: s.lighting.shade_model == glimmer_state::ShadeModel::Flat || self.draws_constant_color(),
            // §4.1.2: fragments outside the scissor box are discarded.
            scissor: self.scissor_box(),
            // §3.5.5, for the filled triangles of the draw.
            // §4.1.4, with the reference in 8 bits as llvmpipe tests RGBA8 targets.
            alpha_test: (s.misc_enables.inert & crate::capability::ALPHA_TEST_BIT != 0)
                .then(|| (color.alpha_func, glimmer_raster::color_to_unorm8(color.alpha_ref))),
            // §3.10, with the fog coordinate light_pending gives the vertices.
            fog: self.fog_enabled().then(|| {
                let f = &s.fog;
                glimmer_raster::Fog::new(f.mode, f.density, f.start, f.end, [f.color.x, f.color.y, f.color.z])
            }),
            // §3.5.2, for the filled triangles of the draw.
            polygon_stipple: self.polygon_stipple_enabled().then_some(s.polygon_stipple),
            polygon_offset: (s.misc_enables.inert & crate::capability::POLYGON_OFFSET_FILL_BIT != 0).then(|| {
                [s.polygon.offset_factor, glimmer_raster::polygon_offset_units(s.polygon.offset_units, self.format.depth_bits)]
            }),
        }
    }

    /// The draw's fragments all take one colour, the current one: lighting is off and the
    /// vertices carry no colour of their own (glColor before glBegin, arrays without a colour
    /// array), nor a secondary colour while the colour sum is on. The spec's interpolation of
    /// equal colours gives that colour up to rounding; Mesa gives it exactly, as its state
    /// tracker reads a colour that is not a vertex attribute as a uniform (ffvertex_prog's
    /// STATE_CURRENT_ATTRIB), which its link step then substitutes for the fragment shader's
    /// input. Under a perspective projection, interpolation differs from it by one unit where
    /// colour·255 is a rounding tie (0.5, 0.9). So such a draw is rasterized as if flat-shaded,
    /// the provoking vertex's colour being the current one, clamped. Geometry still takes the
    /// draw as smooth (its quads split as Mesa splits smooth ones). Measured: conformance
    /// `uniform_color.c`. (A uniform primary colour with per-vertex secondary colours is
    /// interpolated: Mesa sums a constant and an interpolated colour there.)
    fn draws_constant_color(&self) -> bool {
        let (s, colors) = (&self.state, self.draw_colors);
        let secondary_varies = s.misc_enables.color_sum && colors.secondary;
        !(s.lighting.lighting.enabled || colors.primary || secondary_varies)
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
            two_sided: s.lighting.lighting.enabled && s.lighting.lighting.model.two_side,
            polygon_stipple: self.polygon_stipple_enabled(),
            line_stipple: (s.misc_enables.inert & crate::capability::LINE_STIPPLE_BIT != 0).then_some(glimmer_geometry::LineStipple {
                factor: s.sizes.line_stipple_factor,
                pattern: s.sizes.line_stipple_pattern,
            }),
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

#[cfg(test)]
mod tests {
    use glimmer_state::{dp3, gl, Vec3};

    /// The normals of a draw go through the inverse Mesa's matrix analysis makes: for a
    /// modelview built by glRotate and glTranslate that is the transposed rotation, so the
    /// normal matrix (the inverse's transpose) is the rotation itself, bit for bit (a generic
    /// 4×4 inverse is off in the last bits here: checked below).
    #[test]
    fn normals_use_the_analysed_inverse() {
        let mut ctx = crate::Context::new(4, 4).unwrap();
        ctx.gl_translatef(0.5, -0.25, -3.0);
        ctx.gl_rotatef(33.0, 0.3, 1.0, 0.2);
        ctx.gl_enable(gl::LIGHTING);
        // A local viewer, so that Mesa lights in eye space (see the next test).
        ctx.gl_light_modeliv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[1]);
        ctx.gl_begin(gl::TRIANGLES);
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
            ctx.gl_vertex4f(x, y, 0.0, 1.0);
        }
        ctx.gl_end();
        let modelview = *ctx.modelview.top();
        let (_, _, _, _, _, normals) = ctx.cache.normals.as_ref().expect("a lit draw builds the normal transform");
        let rotation = glam::Mat3::from_mat4(modelview);
        let generic = glimmer_geometry::NormalTransform::from_inverse(&modelview.inverse(), false, false);
        let mut generic_differs = false;
        // Each component the vertex program's DP3 of a row of the rotation with n.
        let rotated = |n: Vec3| Vec3::new(dp3(rotation.row(0), n), dp3(rotation.row(1), n), dp3(rotation.row(2), n));
        for n in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(0.3, -0.7, 0.2)] {
            assert_eq!(normals.apply(n).to_array().map(f32::to_bits), rotated(n).to_array().map(f32::to_bits), "normal {n}");
            generic_differs |= generic.apply(n) != rotated(n);
        }
        assert!(generic_differs, "the case shows the difference");
    }

    /// Under a length-preserving modelview (glRotate about any axis) RESCALE_NORMAL changes
    /// nothing, as in Mesa, whose factor is then exactly 1 (update_modelview_scale; measured:
    /// `crates/lighting/tests/osmesa/t14.c`, 1,000 of 1,000 random rotations lit the same with
    /// and without it, in eye space). The specification's factor 1/‖third row of M⁻¹‖ is
    /// 1 ± an ulp there: the test checks that some of these rotations show it.
    #[test]
    fn rescale_normal_is_one_under_rotations() {
        let mut rnd = {
            let mut seed = 777u32;
            move || {
                seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (seed >> 8) as f32 / (1u32 << 24) as f32
            }
        };
        let mut spec_factor_not_one = 0;
        for _ in 0..200 {
            let (axis, angle) = (Vec3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5), 360.0 * rnd());
            let normal = Vec3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
            let eye_normal = |rescale: bool| {
                let mut ctx = crate::Context::new(8, 8).unwrap();
                ctx.gl_enable(gl::LIGHTING);
                ctx.gl_enable(gl::LIGHT0);
                // A positional light: Mesa lights in eye space, where the rescale applies.
                ctx.gl_lightfv(gl::LIGHT0, gl::POSITION, &[30.0, 50.0, 80.0, 1.0]);
                if rescale {
                    ctx.gl_enable(gl::RESCALE_NORMAL);
                }
                ctx.gl_rotatef(angle, axis.x, axis.y, axis.z);
                ctx.gl_normal3f(normal.x, normal.y, normal.z);
                ctx.gl_begin(gl::TRIANGLES);
                for (x, y) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
                    ctx.gl_vertex4f(x, y, 0.0, 1.0);
                }
                ctx.gl_end();
                let inverse = ctx.modelview.analysed_inverse();
                let spec = glimmer_geometry::NormalTransform::from_inverse(&inverse, false, true);
                let (_, _, _, _, _, normals) = ctx.cache.normals.as_ref().expect("a lit draw builds the normal transform");
                (normals.apply(normal).to_array().map(f32::to_bits), spec.apply(normal).to_array().map(f32::to_bits))
            };
            let ((with, spec), (without, _)) = (eye_normal(true), eye_normal(false));
            assert_eq!(with, without, "glRotatef({angle}, {axis}): RESCALE_NORMAL changed the eye normal");
            spec_factor_not_one += (spec != without) as u32;
        }
        assert!(spec_factor_not_one > 0, "no rotation shows the difference");
    }

    /// The pipeline lights where Mesa does (`LightingFrame`): in object space, with the
    /// normals untransformed, for directional lights and an infinite viewer under rotations
    /// and translations; in eye space as soon as the modelview scales, a light is positional
    /// or a spotlight, or the viewer local.
    #[test]
    fn lighting_frame_follows_mesa() {
        use glimmer_lighting::LightingFrame;
        let frame = |setup: &dyn Fn(&mut crate::Context)| {
            let mut ctx = crate::Context::new(4, 4).unwrap();
            ctx.gl_enable(gl::LIGHTING);
            ctx.gl_enable(gl::LIGHT0);
            ctx.gl_translatef(0.5, -0.25, -3.0);
            ctx.gl_rotatef(33.0, 0.3, 1.0, 0.2);
            setup(&mut ctx);
            ctx.gl_begin(gl::TRIANGLES);
            for (x, y) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
                ctx.gl_vertex4f(x, y, 0.0, 1.0);
            }
            ctx.gl_end();
            let (_, frame, _) = ctx.cache.lighting.as_ref().expect("a lit draw builds the setup");
            let (_, _, _, _, _, normals) = ctx.cache.normals.as_ref().expect("and the normal transform");
            (*frame, normals.apply(Vec3::new(0.3, -0.7, 0.2)))
        };
        let (f, n) = frame(&|_| {});
        assert!(matches!(f, LightingFrame::Object { .. }), "rotation and translation");
        assert_eq!(n, Vec3::new(0.3, -0.7, 0.2), "object space: the normal as given");
        assert_eq!(frame(&|c| c.gl_scalef(2.0, 1.0, 1.0)).0, LightingFrame::Eye, "a scale");
        assert_eq!(frame(&|c| c.gl_light_modeliv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[1])).0, LightingFrame::Eye);
        let positional = |c: &mut crate::Context| {
            c.gl_enable(gl::LIGHT1);
            c.gl_lightfv(gl::LIGHT1, gl::POSITION, &[0.0, 0.0, 1.0, 1.0]);
        };
        assert_eq!(frame(&positional).0, LightingFrame::Eye, "a positional light");
        let spot = |c: &mut crate::Context| c.gl_lightfv(gl::LIGHT0, gl::SPOT_CUTOFF, &[45.0]);
        assert_eq!(frame(&spot).0, LightingFrame::Eye, "a spotlight");
        // A loaded matrix is classified by its values: a rotation loaded by glLoadMatrix too.
        let loaded = |c: &mut crate::Context| {
            let m = *c.modelview.top();
            c.gl_load_matrixf(&m.to_cols_array());
        };
        assert!(matches!(frame(&loaded).0, LightingFrame::Object { .. }));
    }
}
