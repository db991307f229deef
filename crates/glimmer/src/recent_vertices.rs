//! Vertices lit by the last draws, reused by the draws after them that repeat them.
//!
//! A mesh sent as strips of one glBegin/glEnd each (gluSphere's and gluCylinder's quad
//! strips, a grid drawn row by row) repeats every inner row: strip k's second row is strip
//! k + 1's first. Lit one draw at a time, each such vertex is transformed and lit twice.
//! [`RecentVertices`] keeps the inputs and results of the vertices of the last draws, as long
//! as the state they were lit with stays the same (the caller's key), and a vertex that
//! repeats one of them (equal bits in position, normal and colour) takes its results instead
//! of being lit again. A vertex's results are a function of its inputs and that state only,
//! and each vertex is lit alone (no lane of the lighting kernel sees another's), so the image
//! does not change (tested below, on a whole context, with and without the kept vertices).
//!
//! The lookup is a direct-mapped table with [`crate::vertex_cache`]'s hash: a collision only
//! lights a vertex again. Draws that repeat little pay for the lookups and copies: after
//! [`POOR_DRAWS`] such draws in a row the cache stays off for [`OFF_DRAWS`] draws, then looks
//! again. (Not after one or two: gluSphere sends its two polar fans first, then the strips
//! between them; the fans repeat nothing of each other.)

use std::ops::Range;

use glimmer_state::{Mat4, Vec3, Vec4, VertexColors};

use crate::vertex_batch::VertexBatch;
use crate::vertex_cache::{position_normal_hash, same_bits3, same_bits4, slot_of};

/// Most vertices kept (and the largest draw looked up): a few strips' worth.
const CAPACITY: usize = 1024;

/// Table slots (a power of two, twice the capacity).
const SLOTS: usize = 2 * CAPACITY;
const _: () = assert!(CAPACITY.is_power_of_two());

/// Draws shorter than this are lit as they are.
const MIN_VERTICES: usize = 8;

/// Draws in a row repeating less than 1 vertex in 8 after which the cache pauses.
const POOR_DRAWS: u32 = 4;

/// Draws lit as they are in a pause.
const OFF_DRAWS: u32 = 60;

const EMPTY: u32 = u32::MAX;

/// What the kept results were computed with: the pipeline's generation of lighting setup and
/// normal transform (which also stands for the modelview matrix), and the projection matrix.
pub(crate) type StateKey = (u64, Mat4);

#[derive(Default)]
pub(crate) struct RecentVertices {
    key: Option<StateKey>,
    slots: Vec<u32>,
    /// The kept vertices, entries `..kept` of arrays [`CAPACITY`] long: inputs (object,
    /// normals, colours) and results (eye, clip, eye normals, lit colours); edge flags unused.
    store: VertexBatch,
    kept: usize,
    /// Per vertex of the draw being lit: its entry in the store.
    entries: Vec<u32>,
    /// Draws still to light as they are.
    off_for: u32,
    /// Draws looked up in a row that repeated less than 1 vertex in 8.
    poor: u32,
    /// Vertices that took kept results, over the context's life (for tests and profiling).
    pub(crate) reused: u64,
}

impl RecentVertices {
    /// Whether to look up the `n` vertices of the next draw (false: light them as they are).
    pub(crate) fn wants(&mut self, n: usize) -> bool {
        if !(MIN_VERTICES..=CAPACITY).contains(&n) {
            return false;
        }
        if self.off_for > 0 {
            self.off_for -= 1;
            return false;
        }
        true
    }

    /// Give each vertex of a draw (`object`, `normals`, `colors`, lit with the state `key`)
    /// its entry in the store: a kept vertex with the same inputs, or a new one. Returns the
    /// new entries, to transform and light in [`RecentVertices::store`] before
    /// [`RecentVertices::copy_out`]. A draw [`RecentVertices::wants`] (at most [`CAPACITY`]
    /// vertices, with as many normals and colours).
    pub(crate) fn look_up(&mut self, key: StateKey, object: &[Vec4], normals: &[Vec3], colors: &[Vec4]) -> Range<usize> {
        let n = object.len();
        debug_assert!(n <= CAPACITY && normals.len() == n && colors.len() == n);
        if self.key != Some(key) || self.kept + n > CAPACITY {
            self.kept = 0;
            self.key = Some(key);
        }
        if self.slots.len() != SLOTS {
            // First use: every array at its full length, written by index from then on.
            self.slots = vec![EMPTY; SLOTS];
            let s = &mut self.store;
            s.object = vec![Vec4::ZERO; CAPACITY];
            s.normals = vec![Vec3::Z; CAPACITY];
            s.colors = vec![Vec4::ZERO; CAPACITY];
            s.eye = vec![Vec4::ZERO; CAPACITY];
            s.clip = vec![Vec4::ZERO; CAPACITY];
            s.eye_normals = vec![Vec3::Z; CAPACITY];
            s.lit = vec![VertexColors::default(); CAPACITY];
        }
        self.entries.resize(n, 0);
        let fresh = self.kept;
        let mut kept = fresh;
        let s = &mut self.store;
        let (kept_object, kept_normals, kept_colors) = (&mut s.object[..CAPACITY], &mut s.normals[..CAPACITY], &mut s.colors[..CAPACITY]);
        let slots = &mut self.slots[..SLOTS];
        let inputs = object.iter().zip(normals).zip(colors);
        for (entry, ((&p, &nm), &c)) in self.entries[..n].iter_mut().zip(inputs) {
            let slot = slot_of(position_normal_hash(p, nm, 0), SLOTS);
            let j = slots[slot] as usize;
            // A stale slot (an entry dropped since, or reused by another vertex) fails the test.
            if j < kept && same_bits4(kept_object[j], p) && same_bits3(kept_normals[j], nm) && same_bits4(kept_colors[j], c) {
                *entry = j as u32;
                continue;
            }
            (kept_object[kept], kept_normals[kept], kept_colors[kept]) = (p, nm, c);
            slots[slot] = kept as u32;
            *entry = kept as u32;
            kept += 1;
        }
        self.kept = kept;
        let hits = n - (kept - fresh);
        self.reused += hits as u64;
        self.judge(hits, n);
        fresh..kept
    }

    /// After a look-up of `n` vertices with `hits`: pause after [`POOR_DRAWS`] draws in a row
    /// that repeated less than 1 vertex in 8.
    fn judge(&mut self, hits: usize, n: usize) {
        if hits * 8 >= n {
            self.poor = 0;
            return;
        }
        self.poor += 1;
        if self.poor == POOR_DRAWS {
            self.off_for = OFF_DRAWS;
            self.poor = 0;
        }
    }

    /// The store, to light [`RecentVertices::look_up`]'s new entries in.
    pub(crate) fn store(&mut self) -> &mut VertexBatch {
        &mut self.store
    }

    /// The clip coordinates and lit colours of the draw's vertices, from their entries.
    pub(crate) fn copy_out(&self, clip: &mut [Vec4], lit: &mut [VertexColors]) {
        let (kept_clip, kept_lit) = (&self.store.clip[..CAPACITY], &self.store.lit[..CAPACITY]);
        for ((&e, c), l) in self.entries.iter().zip(clip).zip(lit) {
            // Entries are below CAPACITY: the mask only spares the bounds check.
            let e = e as usize & (CAPACITY - 1);
            *c = kept_clip[e];
            *l = kept_lit[e];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(generation: u64) -> StateKey {
        (generation, Mat4::IDENTITY)
    }

    /// `n` vertices on a row `row` (a strip's row), normals up.
    fn row(row: f32, n: usize) -> (Vec<Vec4>, Vec<Vec3>, Vec<Vec4>) {
        let object = (0..n).map(|i| Vec4::new(i as f32, row, 0.0, 1.0)).collect();
        (object, vec![Vec3::Z; n], vec![Vec4::ONE; n])
    }

    fn strip(a: f32, b: f32, n: usize) -> (Vec<Vec4>, Vec<Vec3>, Vec<Vec4>) {
        let (oa, na, ca) = row(a, n);
        let (ob, _, _) = row(b, n);
        let object = oa.iter().zip(&ob).flat_map(|(p, q)| [*p, *q]).collect();
        (object, [na.clone(), na].concat(), [ca.clone(), ca].concat())
    }

    /// Lights nothing: marks each new entry's results with its inputs, as a stand-in.
    fn fake_light(r: &mut RecentVertices, fresh: Range<usize>) {
        let s = r.store();
        for j in fresh {
            s.clip[j] = s.object[j] * 2.0;
            s.lit[j] = VertexColors::both(s.colors[j], Vec4::new(s.normals[j].z, 0.0, 0.0, 1.0));
        }
    }

    fn draw(r: &mut RecentVertices, k: StateKey, (o, n, c): &(Vec<Vec4>, Vec<Vec3>, Vec<Vec4>)) -> (usize, Vec<Vec4>, Vec<VertexColors>) {
        let fresh = r.look_up(k, o, n, c);
        let new = fresh.len();
        fake_light(r, fresh);
        let mut clip = vec![Vec4::ZERO; o.len()];
        let mut lit = vec![VertexColors::default(); o.len()];
        r.copy_out(&mut clip, &mut lit);
        (new, clip, lit)
    }

    /// The second strip shares its first row with the first strip's second: 10 of its 20
    /// vertices are new; every vertex gets the results of its own inputs.
    #[test]
    fn a_strip_takes_the_row_it_shares_with_the_strip_before() {
        let mut r = RecentVertices::default();
        let first = strip(0.0, 1.0, 10);
        let second = strip(1.0, 2.0, 10);
        assert_eq!(draw(&mut r, key(1), &first).0, 20);
        let (new, clip, lit) = draw(&mut r, key(1), &second);
        assert_eq!(new, 10);
        for (i, p) in second.0.iter().enumerate() {
            assert_eq!(clip[i], *p * 2.0, "vertex {i}");
            assert_eq!(lit[i], VertexColors::both(Vec4::ONE, Vec4::new(1.0, 0.0, 0.0, 1.0)));
        }
    }

    /// Another state key, a different normal, colour or sign of zero: not the same vertex.
    #[test]
    fn any_other_bit_or_state_is_another_vertex() {
        let base = strip(0.0, 1.0, 8);
        let after_base = |k: StateKey, other: &(Vec<Vec4>, Vec<Vec3>, Vec<Vec4>)| {
            let mut r = RecentVertices::default();
            draw(&mut r, key(1), &base);
            draw(&mut r, k, other)
        };
        assert_eq!(after_base(key(1), &base).0, 0, "the same draw again is all kept");
        assert_eq!(after_base(key(2), &base).0, 16, "new state: nothing kept");
        assert_eq!(after_base((1, Mat4::from_scale(Vec3::splat(2.0))), &base).0, 16, "new projection");
        let mut flipped = base.clone();
        flipped.1.iter_mut().for_each(|n| n.z = -1.0);
        let (new, _, lit) = after_base(key(1), &flipped);
        assert_eq!(new, 16);
        assert_eq!(lit[0].front_secondary.x, -1.0);
        let mut colored = base.clone();
        colored.2[3] = Vec4::new(0.5, 0.5, 0.5, 1.0);
        assert_eq!(after_base(key(1), &colored).0, 1);
        let mut signed = base.clone();
        signed.0[0].z = -0.0;
        assert_eq!(after_base(key(1), &signed).0, 1);
    }

    /// POOR_DRAWS draws in a row that repeat nothing switch the look-ups off for OFF_DRAWS
    /// draws; a draw that repeats enough in between starts the count again.
    #[test]
    fn draws_that_repeat_nothing_pause_the_lookups() {
        let mut r = RecentVertices::default();
        let far = |k: u32| strip(10.0 * k as f32, 10.0 * k as f32 + 5.0, 10);
        for k in 0..POOR_DRAWS - 1 {
            assert!(r.wants(20));
            draw(&mut r, key(1), &far(k));
        }
        assert!(r.wants(20));
        draw(&mut r, key(1), &far(POOR_DRAWS - 2));
        for k in 0..POOR_DRAWS {
            assert!(r.wants(20), "draw {k} after a repeating one");
            draw(&mut r, key(1), &far(10 + k));
        }
        for _ in 0..OFF_DRAWS {
            assert!(!r.wants(20));
        }
        assert!(r.wants(20));
        assert!(!r.wants(MIN_VERTICES - 1) && !r.wants(CAPACITY + 1));
    }

    /// More vertices than the capacity: the store starts again (and stays bounded).
    #[test]
    fn the_store_stays_within_its_capacity() {
        let mut r = RecentVertices::default();
        for k in 0..(2 * CAPACITY / 100) {
            let s = strip(k as f32, k as f32 + 1.0, 50);
            let (_, clip, _) = draw(&mut r, key(1), &s);
            assert_eq!(clip[1], s.0[1] * 2.0);
            assert!(r.kept <= CAPACITY);
        }
    }

    /// A sphere of quad strips as gluSphere sends it (poles included: their rows repeat one
    /// position), drawn with and without the kept vertices, under every kind of light (and
    /// under one directional light), with state changes between strips that must drop them:
    /// the images are the same, and the vertices were reused.
    #[test]
    fn reused_vertices_draw_what_lit_ones_draw() {
        use crate::Context;
        use glimmer_state::gl;
        const SIZE: u32 = 64;
        fn image(reuse: bool, variant: usize) -> (Vec<u8>, u64) {
            let mut c = Context::new(SIZE, SIZE).unwrap();
            if !reuse {
                c.cache.recent.off_for = u32::MAX;
            }
            c.gl_matrix_mode(gl::PROJECTION);
            c.gl_frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
            c.gl_matrix_mode(gl::MODELVIEW);
            c.gl_enable(gl::LIGHTING);
            c.gl_enable(gl::DEPTH_TEST);
            c.gl_enable(gl::NORMALIZE);
            c.gl_light_modeliv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[1]);
            c.gl_light_modeliv(gl::LIGHT_MODEL_TWO_SIDE, &[(variant == 1) as i32]);
            let lights: [[f32; 4]; 4] = [[0.3, 0.5, 1.0, 0.0], [2.0, 1.0, 1.0, 1.0], [-1.0, 2.0, 0.0, 1.0], [0.0, 0.0, 2.0, 1.0]];
            for (k, p) in lights.iter().enumerate() {
                let l = gl::LIGHT0 + k as u32;
                c.gl_enable(l);
                c.gl_lightfv(l, gl::POSITION, p);
                c.gl_lightfv(l, gl::DIFFUSE, &[0.5, 0.4 + 0.1 * k as f32, 0.3, 1.0]);
                c.gl_lightfv(l, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
            }
            c.gl_lightfv(gl::LIGHT1, gl::LINEAR_ATTENUATION, &[0.2]);
            c.gl_lightfv(gl::LIGHT2, gl::SPOT_DIRECTION, &[0.4, -0.8, -1.0]);
            c.gl_lightfv(gl::LIGHT2, gl::SPOT_CUTOFF, &[50.0]);
            c.gl_lightfv(gl::LIGHT2, gl::SPOT_EXPONENT, &[8.0]);
            c.gl_lightfv(gl::LIGHT3, gl::QUADRATIC_ATTENUATION, &[0.1]);
            c.gl_materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.7, 0.7, 0.7, 1.0]);
            c.gl_materialfv(gl::FRONT_AND_BACK, gl::SHININESS, &[30.0]);
            if variant == 2 {
                c.gl_shade_model(gl::FLAT);
                c.gl_enable(gl::COLOR_MATERIAL);
            }
            if variant == 6 {
                // One directional light, no local viewer: colours from normals alone (the
                // lighting's distinct-normals path).
                c.gl_light_modeliv(gl::LIGHT_MODEL_LOCAL_VIEWER, &[0]);
                for l in 1..4 {
                    c.gl_disable(gl::LIGHT0 + l);
                }
            }
            c.gl_clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            c.gl_translatef(0.0, 0.0, -2.5);
            let (slices, stacks) = (16, 10);
            for j in 0..stacks {
                // Between strips: a new material (variant 3), a turn (4), a new projection (5).
                match variant {
                    3 if j % 3 == 2 => c.gl_materialfv(gl::FRONT, gl::SHININESS, &[5.0 * j as f32]),
                    4 if j % 4 == 3 => c.gl_rotatef(7.0, 0.0, 1.0, 0.0),
                    5 if j == 3 => {
                        c.gl_matrix_mode(gl::PROJECTION);
                        c.gl_load_identity();
                        c.gl_frustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0);
                        c.gl_matrix_mode(gl::MODELVIEW);
                    }
                    _ => {}
                }
                c.gl_begin(gl::QUAD_STRIP);
                for i in 0..=slices {
                    for row in [j, j + 1] {
                        let (t, p) = (std::f32::consts::PI * row as f32 / stacks as f32, std::f32::consts::TAU * i as f32 / slices as f32);
                        let (x, y, z) = (t.sin() * p.cos(), t.sin() * p.sin(), t.cos());
                        if variant == 2 {
                            c.gl_color4f(0.2 + 0.08 * row as f32, 0.5, 0.9 - 0.08 * row as f32, 1.0);
                        }
                        c.gl_normal3f(x, y, z);
                        c.gl_vertex4f(x, y, z, 1.0);
                    }
                }
                c.gl_end();
            }
            assert_eq!(c.get_error_code(), 0);
            (c.framebuffer().read_rgba8(0, 0, SIZE, SIZE), c.cache.recent.reused)
        }
        for variant in 0..7 {
            let (reused, hits) = image(true, variant);
            let (lit, none) = image(false, variant);
            assert_eq!(none, 0);
            // 10 strips of 34 vertices; each strip after the first repeats its first row (17).
            // With COLOR_MATERIAL, each new colour latches a material: a new lighting state,
            // and nothing is kept past it (but the poles' repeated positions).
            let least = if variant == 2 { 1 } else { 17 * 5 };
            assert!(hits >= least, "variant {variant}: only {hits} vertices reused");
            let drawn = lit.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count();
            assert!(drawn > 1000, "variant {variant}: only {drawn} pixels drawn");
            let differing = reused.chunks(4).zip(lit.chunks(4)).filter(|(a, b)| a != b).count();
            assert_eq!(differing, 0, "variant {variant}: {differing} pixels differ");
        }
    }
}
