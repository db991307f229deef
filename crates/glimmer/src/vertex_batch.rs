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

    #[inline]
    pub fn push(&mut self, position: Vec4, normal: Vec3, color: Vec4, edge_flag: bool) {
        self.object.push(position);
        self.normals.push(normal);
        self.colors.push(color);
        self.edge_flags.push(edge_flag);
    }
}
