//! The vertices of one glBegin/glEnd (or one glDrawArrays), kept as arrays (SoA) so every
//! stage processes them as a batch.

use glimmer_state::{Vec3, Vec4, VertexColors};

#[derive(Default)]
pub struct VertexBatch {
    /// Object coordinates, normals, current colours and edge flags as specified.
    pub object: Vec<Vec4>,
    pub normals: Vec<Vec3>,
    pub colors: Vec<Vec4>,
    pub edge_flags: Vec<bool>,
    /// Filled by the pipeline for vertices `0..lit.len()`: clip coordinates and lit colours.
    /// Vertices are lit in order, possibly in several steps when a glMaterial call comes
    /// between them (§2.14.2: Material is allowed inside Begin/End). Eye coordinates and eye
    /// normals are the lighting's inputs, filled only for the vertices lit here (not for those
    /// that took a recent draw's results, `recent_vertices`).
    pub eye: Vec<Vec4>,
    pub clip: Vec<Vec4>,
    pub eye_normals: Vec<Vec3>,
    pub lit: Vec<VertexColors>,
}

impl VertexBatch {
    pub fn clear(&mut self) {
        self.object.clear();
        self.normals.clear();
        self.colors.clear();
        self.edge_flags.clear();
        self.eye.clear();
        self.clip.clear();
        self.eye_normals.clear();
        self.lit.clear();
    }

    pub fn len(&self) -> usize {
        self.object.len()
    }

    /// Append a vertex (glVertex's hot path: one test for the four arrays, no spills around
    /// four possible reallocations).
    #[inline]
    pub fn push(&mut self, position: Vec4, normal: Vec3, color: Vec4, edge_flag: bool) {
        let n = self.object.len();
        let room = n < self.object.capacity() && n < self.normals.capacity() && n < self.colors.capacity() && n < self.edge_flags.capacity();
        let same = self.normals.len() == n && self.colors.len() == n && self.edge_flags.len() == n;
        if !(room && same) {
            return self.push_growing(position, normal, color, edge_flag);
        }
        // SAFETY: each array holds exactly n elements and has room for one more (just tested):
        // the writes are in bounds, and each length then covers initialised elements only.
        unsafe {
            self.object.as_mut_ptr().add(n).write(position);
            self.object.set_len(n + 1);
            self.normals.as_mut_ptr().add(n).write(normal);
            self.normals.set_len(n + 1);
            self.colors.as_mut_ptr().add(n).write(color);
            self.colors.set_len(n + 1);
            self.edge_flags.as_mut_ptr().add(n).write(edge_flag);
            self.edge_flags.set_len(n + 1);
        }
    }

    #[cold]
    #[inline(never)]
    fn push_growing(&mut self, position: Vec4, normal: Vec3, color: Vec4, edge_flag: bool) {
        self.object.push(position);
        self.normals.push(normal);
        self.colors.push(color);
        self.edge_flags.push(edge_flag);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(i: usize) -> (Vec4, Vec3, Vec4, bool) {
        let f = i as f32;
        (Vec4::new(f, -f, 0.5 * f, 1.0), Vec3::new(0.0, f, 1.0), Vec4::new(0.1 * f, 0.2, 0.3, 1.0), !i.is_multiple_of(3))
    }

    /// Pushed vertices land in order in all four arrays, whether the arrays grow (a new
    /// batch), have room (a cleared one), or have different lengths or capacities (filled
    /// apart, as the vertex-array path does).
    #[test]
    fn pushed_vertices_land_in_every_array() {
        let check = |b: &VertexBatch, from: usize, n: usize| {
            for k in 0..n {
                let (p, nm, c, e) = vertex(from + k);
                assert_eq!((b.object[k], b.normals[k], b.colors[k], b.edge_flags[k]), (p, nm, c, e), "vertex {k}");
            }
        };
        let mut b = VertexBatch::default();
        for i in 0..1000 {
            let (p, n, c, e) = vertex(i);
            b.push(p, n, c, e);
        }
        assert_eq!((b.len(), b.normals.len(), b.colors.len(), b.edge_flags.len()), (1000, 1000, 1000, 1000));
        check(&b, 0, 1000);
        b.clear();
        for i in 7..607 {
            let (p, n, c, e) = vertex(i);
            b.push(p, n, c, e);
        }
        assert_eq!(b.edge_flags.len(), 600);
        check(&b, 7, 600);
        // Capacities apart: one array reallocated small.
        b.clear();
        b.colors = Vec::with_capacity(2);
        for i in 0..40 {
            let (p, n, c, e) = vertex(i);
            b.push(p, n, c, e);
        }
        check(&b, 0, 40);
    }
}
