//! Repeated vertices of an immediate-mode GL_TRIANGLES batch, kept once.
//!
//! A mesh sent as GL_TRIANGLES (what model viewers and the classic OBJ loaders do) repeats
//! each vertex for every triangle around it, about six times. Before the batch is transformed
//! and lit, [`deduplicate`] keeps each distinct vertex once (equal bits in everything the batch
//! holds per vertex: position, normal, colour, edge flag) and gives the triangles indices into
//! them, so each vertex is transformed and lit once, as a GPU's post-transform cache would.
//! Equal inputs give equal outputs, and indexed GL_TRIANGLES are the same triangles as in-order
//! ones, so the image does not change (tested in the context's tests).
//!
//! The lookup is a direct-mapped table (no chains, no resizing): a collision only keeps a
//! vertex twice. A batch whose first vertices repeat nothing is left as it is, at the cost of
//! hashing those few.

use glimmer_state::{Vec3, Vec4};

use crate::vertex_batch::VertexBatch;

/// Batches shorter than this are drawn as they are.
pub(crate) const MIN_VERTICES: usize = 12;

/// Vertices looked at before deciding whether the batch repeats any.
const PROBE_VERTICES: usize = 96;

/// Largest table (slots); smaller batches get a table of about twice their length.
const MAX_SLOTS: usize = 4096;

const EMPTY: u32 = u32::MAX;

/// The table's storage, kept between batches.
#[derive(Default)]
pub(crate) struct VertexCache {
    slots: Vec<u32>,
    indices: Vec<u32>,
}

/// A 64-bit hash of a vertex's position x, y, z and normal, with `extra` mixed in: the words
/// rotated apart and xored, then one multiply, whose high bits every input bit reaches (tables
/// take those, [`slot_of`]). Vertices that differ only in what it leaves out (w, the colour)
/// share a slot, and the callers' bit comparisons keep them apart. (Shared with
/// `recent_vertices`; it is the hottest loop of immediate mode.)
#[inline(always)]
pub(crate) fn position_normal_hash(p: Vec4, n: Vec3, extra: u64) -> u64 {
    let pair = |lo: f32, hi: f32| lo.to_bits() as u64 | (hi.to_bits() as u64) << 32;
    let h = pair(p.x, p.y) ^ pair(p.z, n.x).rotate_left(21) ^ pair(n.y, n.z).rotate_left(43) ^ extra;
    h.wrapping_mul(0x9e37_79b9_7f4a_7c15)
}

/// The slot of a table of `slots` (a power of two) for `hash`: its high bits.
#[inline(always)]
pub(crate) fn slot_of(hash: u64, slots: usize) -> usize {
    debug_assert!(slots.is_power_of_two() && slots > 1);
    (hash >> (64 - slots.trailing_zeros())) as usize
}

/// Whether `a` and `b` have the same bits (so −0 ≠ +0, and a NaN equals its own bits).
#[inline(always)]
pub(crate) fn same_bits4(a: Vec4, b: Vec4) -> bool {
    a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits)
}

/// [`same_bits4`] for three components.
#[inline(always)]
pub(crate) fn same_bits3(a: Vec3, b: Vec3) -> bool {
    a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits)
}

/// The hash of vertex `i` of `b`: position, normal and edge flag.
#[inline(always)]
fn key_hash(b: &VertexBatch, i: usize) -> u64 {
    position_normal_hash(b.object[i], b.normals[i], b.edge_flags[i] as u64)
}

/// Whether vertices `i` and `j` of `b` have the same bits in everything the batch holds.
#[inline(always)]
fn same(b: &VertexBatch, i: usize, j: usize) -> bool {
    same_bits4(b.object[i], b.object[j])
        && same_bits3(b.normals[i], b.normals[j])
        && same_bits4(b.colors[i], b.colors[j])
        && b.edge_flags[i] == b.edge_flags[j]
}

impl VertexCache {
    /// Keep each distinct vertex of `batch` (none lit yet) once, moved to the front in order of
    /// first use, and return the indices of the original vertices into them (give the vector
    /// back with [`VertexCache::restore_indices`] for reuse); or None, leaving the batch as it
    /// is, if it is short or its first vertices repeat none.
    pub(crate) fn deduplicate(&mut self, batch: &mut VertexBatch) -> Option<Vec<u32>> {
        let n = batch.len();
        debug_assert!(batch.lit.is_empty(), "vertices are kept once before any is lit");
        if n < MIN_VERTICES || n > u32::MAX as usize {
            return None;
        }
        let slots = (2 * n).next_power_of_two().min(MAX_SLOTS);
        self.slots.clear();
        self.slots.resize(slots, EMPTY);
        self.indices.clear();
        self.indices.reserve(n);
        // Probe: does any of the first vertices repeat an earlier one?
        let probe = n.min(PROBE_VERTICES);
        let mut repeats = false;
        for i in 0..probe {
            let slot = slot_of(key_hash(batch, i), slots);
            let j = self.slots[slot];
            if j != EMPTY && same(batch, i, j as usize) {
                repeats = true;
                break;
            }
            self.slots[slot] = i as u32;
        }
        if !repeats {
            return None;
        }
        self.slots.fill(EMPTY);
        // Compact in place: vertex i moves to `kept` (≤ i) unless an equal one was kept already.
        let mut kept = 0usize;
        for i in 0..n {
            let slot = slot_of(key_hash(batch, i), slots);
            let j = self.slots[slot];
            if j != EMPTY && same(batch, i, j as usize) {
                self.indices.push(j);
                continue;
            }
            batch.object[kept] = batch.object[i];
            batch.normals[kept] = batch.normals[i];
            batch.colors[kept] = batch.colors[i];
            batch.edge_flags[kept] = batch.edge_flags[i];
            self.slots[slot] = kept as u32;
            self.indices.push(kept as u32);
            kept += 1;
        }
        batch.object.truncate(kept);
        batch.normals.truncate(kept);
        batch.colors.truncate(kept);
        batch.edge_flags.truncate(kept);
        Some(std::mem::take(&mut self.indices))
    }

    pub(crate) fn restore_indices(&mut self, indices: Vec<u32>) {
        self.indices = indices;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn batch_of(vertices: &[(f32, f32, bool)]) -> VertexBatch {
        let mut b = VertexBatch::default();
        for &(x, nz, edge) in vertices {
            b.push(Vec4::new(x, 0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, nz), Vec4::ONE, edge);
        }
        b
    }

    /// Every original vertex is the kept vertex its index names; vertices differing in any
    /// attribute (here the normal, the edge flag, the sign of zero) stay distinct.
    #[test]
    fn repeated_vertices_are_kept_once_in_order_of_first_use() {
        let mut list = vec![(0.0, 1.0, true), (1.0, 1.0, true), (2.0, 1.0, true)];
        list.extend([(1.0, 1.0, true), (2.0, 1.0, true), (3.0, 1.0, true)]);
        list.extend([(1.0, -1.0, true), (1.0, 1.0, false), (-0.0, 1.0, true)]);
        list.extend([(0.0, 1.0, true), (3.0, 1.0, true), (2.0, 1.0, true)]);
        let original = batch_of(&list);
        let mut b = batch_of(&list);
        let mut cache = VertexCache::default();
        let indices = cache.deduplicate(&mut b).expect("repeats").to_vec();
        assert_eq!(indices, vec![0, 1, 2, 1, 2, 3, 4, 5, 6, 0, 3, 2]);
        assert_eq!(b.len(), 7);
        for (i, &k) in indices.iter().enumerate() {
            let k = k as usize;
            assert_eq!(b.object[k].to_array().map(f32::to_bits), original.object[i].to_array().map(f32::to_bits));
            assert_eq!(b.normals[k], original.normals[i]);
            assert_eq!(b.colors[k], original.colors[i]);
            assert_eq!(b.edge_flags[k], original.edge_flags[i]);
        }
    }

    /// Short batches, and batches whose first vertices repeat none, are left alone.
    #[test]
    fn batches_without_repeats_are_left_alone() {
        let mut cache = VertexCache::default();
        let short: Vec<_> = (0..MIN_VERTICES - 4).map(|i| (0.0, i as f32, true)).chain([(0.0, 0.0, true); 3]).collect();
        let mut b = batch_of(&short);
        assert!(cache.deduplicate(&mut b).is_none());
        assert_eq!(b.len(), short.len());
        // A repeat only after the probe: not looked for.
        let mut long: Vec<_> = (0..PROBE_VERTICES + 30).map(|i| (i as f32, 1.0, true)).collect();
        long.push((0.0, 1.0, true));
        let mut b = batch_of(&long);
        assert!(cache.deduplicate(&mut b).is_none());
        assert_eq!(b.len(), long.len());
        assert_eq!(b.object[0].x, 0.0);
        assert_eq!(b.object[PROBE_VERTICES].x, PROBE_VERTICES as f32);
    }
}
