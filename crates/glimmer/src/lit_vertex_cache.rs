//! Reuse of vertices already transformed and lit under the same state.
//!
//! Strips and fans re-send shared vertices: gluSphere's quad strip for one stack repeats the
//! ring of vertices the previous strip ended with, with the same position and normal bits. A
//! vertex's eye and clip coordinates, eye normal and lit colours are a pure function of its
//! object position, normal and current colour and of the transform and lighting state, and
//! every lighting lane does the same operations whatever the batch around it, so a repeated
//! vertex can take the stored results: the image is bit-identical (tested below against the
//! same draws with the cache off).
//!
//! The cache is direct-mapped (one slot per hash of the vertex's input bits) and forgets
//! everything when any of the state the results depend on changes. It pays only where
//! lighting costs more than a lookup, so the pipeline uses it from four lights on
//! ([`LitVertexCache::worthwhile`]).

use glimmer_lighting::LightingSetup;
use glimmer_state::{LightingState, Mat4, Vec3, Vec4, VertexColors};

/// Number of slots (a power of two). A strip re-sends vertices of the previous strip, about 100
/// vertices back for gluSphere(…, 48, 24); with 1024 slots (128 kB) about 9 % of them have
/// been evicted by a colliding vertex in between.
const SLOTS: usize = 1024;

/// Everything besides the vertex's own attributes that its results depend on.
#[derive(Clone, Copy, PartialEq)]
pub(crate) struct CacheState {
    pub modelview: Mat4,
    pub projection: Mat4,
    pub normalize: bool,
    pub rescale: bool,
    pub lighting: LightingState,
}

/// The input bits of one vertex: object position, normal, current colour.
#[derive(Clone, Copy, PartialEq, Eq, Default)]
struct VertexKey([u32; 11]);

impl VertexKey {
    #[inline]
    fn of(object: Vec4, normal: Vec3, color: Vec4) -> VertexKey {
        let (o, n, c) = (object.to_array(), normal.to_array(), color.to_array());
        VertexKey([
            o[0].to_bits(),
            o[1].to_bits(),
            o[2].to_bits(),
            o[3].to_bits(),
            n[0].to_bits(),
            n[1].to_bits(),
            n[2].to_bits(),
            c[0].to_bits(),
            c[1].to_bits(),
            c[2].to_bits(),
            c[3].to_bits(),
        ])
    }

    /// The slot of this key: the words multiplied by distinct odd constants and summed (the
    /// products are independent, so this is a few cycles, not a chain of 11), then mixed.
    #[inline]
    fn slot(&self) -> usize {
        const K: [u32; 11] = [
            0x9e37_79b1, 0x85eb_ca77, 0xc2b2_ae3d, 0x27d4_eb2f, 0x1656_67b1, 0xd3a2_646d, 0xfd70_46c5, 0xb55a_4f09,
            0x8ebc_6af1, 0x7f4a_7c15, 0x2c1b_3c6d,
        ];
        let mut h = 0u32;
        for i in 0..11 {
            h = h.wrapping_add(self.0[i].wrapping_mul(K[i]));
        }
        h ^= h >> 15;
        (h.wrapping_mul(0x2c1b_3c6d) >> (32 - SLOTS.trailing_zeros())) as usize
    }
}

/// One vertex's results that later stages read (eye coordinates and normals are used only
/// for lighting, so they are not kept).
#[derive(Clone, Copy, Default)]
pub(crate) struct LitVertex {
    pub clip: Vec4,
    pub lit: VertexColors,
}

/// Two cache lines.
#[derive(Clone, Copy, Default)]
#[repr(C, align(64))]
struct Slot {
    /// The slot is valid while this equals the cache's epoch.
    epoch: u32,
    key: VertexKey,
    value: LitVertex,
}

pub(crate) struct LitVertexCache {
    state: Option<CacheState>,
    /// Bumped whenever the state changes; slots of older epochs are empty.
    epoch: u32,
    slots: Box<[Slot]>,
    /// Whether the cache is on (tests compare with it off).
    pub enabled: bool,
    /// Lookups that found the vertex (for tests).
    pub hits: u64,
}

impl Default for LitVertexCache {
    fn default() -> Self {
        LitVertexCache { state: None, epoch: 1, slots: vec![Slot::default(); SLOTS].into_boxed_slice(), enabled: true, hits: 0 }
    }
}

impl LitVertexCache {
    /// Whether looking vertices up is cheaper than lighting them again. A lookup (and the
    /// gather of the misses) costs about as much as lighting a vertex with two or three lights
    /// (measured: with 2 lights the mid_immediate bench spent more time in lookups than it saved,
    /// with 8 the spheres_8lights bench spent 22 % less on its vertices).
    pub fn worthwhile(&self, setup: &LightingSetup) -> bool {
        self.enabled && setup.light_count() >= 4
    }

    /// Make the slots valid for `state`, forgetting them all if it differs from the last one.
    pub fn use_state(&mut self, state: &CacheState) {
        if self.state.as_ref() == Some(state) {
            return;
        }
        self.state = Some(*state);
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            // Wrapped: old slots could look valid again.
            self.slots.fill(Slot::default());
            self.epoch = 1;
        }
    }

    /// The stored results for this vertex under the current state, or the index of the slot
    /// to [`LitVertexCache::put`] them in once computed.
    #[inline]
    pub fn get(&mut self, object: Vec4, normal: Vec3, color: Vec4) -> Result<&LitVertex, u32> {
        let key = VertexKey::of(object, normal, color);
        let index = key.slot();
        let slot = &self.slots[index];
        if slot.epoch == self.epoch && slot.key == key {
            self.hits += 1;
            Ok(&self.slots[index].value)
        } else {
            Err(index as u32)
        }
    }

    /// Store the results of the vertex with these inputs in `slot` (from [`LitVertexCache::get`]).
    #[inline]
    pub fn put(&mut self, slot: u32, object: Vec4, normal: Vec3, color: Vec4, value: LitVertex) {
        let s = &mut self.slots[slot as usize];
        s.epoch = self.epoch;
        s.key = VertexKey::of(object, normal, color);
        s.value = value;
    }
}

#[cfg(test)]
mod tests {
    use crate::{Context, gl};

    /// A sphere as gluSphere draws it: one quad strip per stack, each strip re-sending the ring
    /// of vertices the previous one ended with (same bits).
    fn sphere(c: &mut Context, slices: usize, stacks: usize) {
        let ring = |i: usize, j: usize| {
            let (phi, theta) = (std::f32::consts::PI * i as f32 / stacks as f32, std::f32::consts::TAU * j as f32 / slices as f32);
            [phi.sin() * theta.cos(), phi.sin() * theta.sin(), phi.cos()]
        };
        for i in 0..stacks {
            c.gl_begin(gl::QUAD_STRIP);
            for j in 0..=slices {
                for k in [i, i + 1] {
                    let [x, y, z] = ring(k, j);
                    c.gl_normal3f(x, y, z);
                    c.gl_vertex4f(0.8 * x, 0.8 * y, 0.8 * z, 1.0);
                }
            }
            c.gl_end();
        }
    }

    /// Spheres under eight lights of every kind, with the state changing between and inside
    /// them in every way the cached results depend on.
    fn scene(cache: bool) -> (Vec<u8>, u64) {
        let mut c = Context::new(120, 90).unwrap();
        c.lit_cache.enabled = cache;
        c.gl_matrix_mode(gl::PROJECTION);
        c.gl_frustum(-0.6, 0.6, -0.45, 0.45, 1.0, 20.0);
        c.gl_matrix_mode(gl::MODELVIEW);
        c.gl_enable(gl::LIGHTING);
        c.gl_enable(gl::DEPTH_TEST);
        c.gl_enable(gl::NORMALIZE);
        c.gl_light_modeliv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[1]);
        for l in 0..8u32 {
            let f = l as f32;
            let light = gl::LIGHT0 + l;
            c.gl_enable(light);
            let w = if l < 2 { 0.0 } else { 1.0 };
            c.gl_lightfv(light, gl::POSITION, &[f - 3.0, 2.0 - f * 0.5, 2.0 + f * 0.3, w]);
            c.gl_lightfv(light, gl::DIFFUSE, &[0.1 + f * 0.1, 0.3, 0.8 - f * 0.1, 1.0]);
            c.gl_lightfv(light, gl::SPECULAR, &[0.5, 0.4, 0.3, 1.0]);
            if l >= 4 {
                c.gl_lightfv(light, gl::SPOT_DIRECTION, &[3.0 - f * 0.5, -1.0, -3.0]);
                c.gl_lightfv(light, gl::SPOT_CUTOFF, &[30.0 + 5.0 * f]);
                c.gl_lightfv(light, gl::SPOT_EXPONENT, &[f * 2.0]);
            }
            c.gl_lightfv(light, gl::LINEAR_ATTENUATION, &[0.05 * f]);
        }
        c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        for k in 0..6 {
            let f = k as f32;
            c.gl_materialfv(gl::FRONT, gl::DIFFUSE, &[0.3 + 0.1 * f, 0.5, 0.7 - 0.1 * f, 1.0]);
            c.gl_materialfv(gl::FRONT, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
            c.gl_materialfv(gl::FRONT, gl::SHININESS, &[5.0 + 20.0 * f]);
            c.gl_push_matrix();
            c.gl_translatef(-2.5 + f, 0.3 * f - 0.8, -6.0);
            c.gl_rotatef(30.0 * f, 0.3, 1.0, 0.2);
            match k {
                // The same sphere again with only a light moved: nothing may be reused.
                1 => {
                    sphere(&mut c, 12, 8);
                    c.gl_lightfv(gl::LIGHT3, gl::POSITION, &[0.0, 3.0, 1.0, 1.0]);
                }
                // Colour material: the current colour is part of each vertex's key.
                2 => {
                    c.gl_enable(gl::COLOR_MATERIAL);
                    c.gl_color4f(0.9, 0.2, 0.1, 1.0);
                }
                3 => c.gl_color4f(0.1, 0.9, 0.2, 1.0),
                4 => {
                    c.gl_disable(gl::COLOR_MATERIAL);
                    c.gl_disable(gl::NORMALIZE);
                    c.gl_scalef(1.0, 1.2, 0.9);
                }
                _ => {}
            }
            sphere(&mut c, 12, 8);
            // Drawn twice: the second time every vertex is found (same state).
            sphere(&mut c, 12, 8);
            c.gl_pop_matrix();
        }
        let image = c.framebuffer().read_rgba8(0, 0, 120, 90);
        (image, c.lit_cache.hits)
    }

    #[test]
    fn reused_vertices_give_the_image_computed_afresh() {
        let (with_cache, hits) = scene(true);
        let (without, no_hits) = scene(false);
        assert_eq!(no_hits, 0);
        // Per sphere, 8 strips × 26 vertices = 208 sent; each strip after the first re-sends
        // 13 (the shared ring), and the second draw of a sphere finds all 208: 6 × (7 × 13 +
        // 208) = 1794 reusable (more with the repeated pole vertices), less the few a colliding
        // vertex evicted from the direct-mapped slots: at least 90 % of them.
        assert!(hits as f64 >= 0.9 * (6 * (7 * 13 + 208)) as f64, "hits {hits}");
        assert!(without.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 2000, "spheres are drawn");
        assert!(with_cache == without, "the cache changed the image");
    }

    /// With one light the lookups would cost more than they save: not used.
    #[test]
    fn one_light_does_not_use_the_cache() {
        let mut c = Context::new(40, 40).unwrap();
        c.gl_enable(gl::LIGHTING);
        c.gl_enable(gl::LIGHT0);
        c.gl_translatef(0.0, 0.0, -0.5);
        sphere(&mut c, 12, 8);
        sphere(&mut c, 12, 8);
        c.finish();
        assert_eq!(c.lit_cache.hits, 0);
    }
}
