//! Vertex and normal transformation (§2.11.1, §2.11.3).

use glam::{Mat4, Vec3, Vec4};
use glimmer_state::dp3;
use glimmer_state::mesa_matrix::TrackedMatrix;

/// Object → eye (modelview) and object → clip coordinates for a batch.
///
/// Clip coordinates are computed with the product P·M, once per batch, applied to the
/// object position: Mesa's fixed-function vertex program does the same (it transforms
/// the position by the MVP matrix, not P·(M·v)), so the roundings agree.
/// Only `min(object.len(), eye.len(), clip.len())` vertices are written.
pub fn transform_positions(
    modelview: &Mat4,
    projection: &Mat4,
    object: &[Vec4],
    eye: &mut [Vec4],
    clip: &mut [Vec4],
) {
    let mvp = *projection * *modelview;
    let mv = *modelview;
    for ((o, e), c) in object.iter().zip(eye.iter_mut()).zip(clip.iter_mut()) {
        *e = mv * *o;
        *c = mvp * *o;
    }
}

/// How eye-space normals are made from object normals (§2.11.3): n' = n·M⁻¹ (the inverse
/// transpose of the modelview's upper 3×3), then RESCALE_NORMAL's factor and/or NORMALIZE.
///
/// Computed as Mesa llvmpipe's vertex program does: each component a DP3 of a row of (M⁻¹)ᵀ
/// with n ([`dp3()`]'s order), then the product with the rescale factor, or the normalisation
/// n'·(1/√(n'·n')) (measured with OSMesa float buffers: `crates/lighting/tests/osmesa/t9.c`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalTransform {
    /// The rows of (M⁻¹)ᵀ's upper 3×3; None for normals used as given (object space).
    rows: Option<[Vec3; 3]>,
    /// RESCALE_NORMAL's factor, 1 without it.
    scale: f32,
    normalize: bool,
}

impl NormalTransform {
    /// For a modelview known only by its values (as after glLoadMatrix): its inverse is the one
    /// Mesa's matrix analysis makes of such a matrix (the identity when singular), and so is
    /// its finding whether the matrix preserves lengths (then no rescale, see `from_inverse`).
    pub fn new(modelview: &Mat4, normalize: bool, rescale: bool) -> Self {
        let mut m = TrackedMatrix::IDENTITY;
        m.load(*modelview);
        Self::from_inverse(&m.analysed_inverse(), normalize, rescale && !m.is_length_preserving())
    }

    /// As [`NormalTransform::new`], from the modelview's inverse `inv` (Mesa takes the one its
    /// matrix analysis made, whose routine depends on how the matrix was built). Mesa's
    /// rescale factor is exactly 1 under a modelview its analysis finds length-preserving:
    /// the caller, which knows that, passes `rescale` false there.
    pub fn from_inverse(inv: &Mat4, normalize: bool, rescale: bool) -> Self {
        let inv = *inv;
        // The rows of (M⁻¹)ᵀ are the columns of M⁻¹.
        let rows = [inv.x_axis.truncate(), inv.y_axis.truncate(), inv.z_axis.truncate()];
        // §2.11.3: f = 1/sqrt(m31² + m32² + m33²) with m_ij of M⁻¹, i.e. its third row.
        // Mesa (update_modelview_scale, on the CPU) uses inv[2], inv[6], inv[10] and treats a
        // sum below 1e-12 as 1. NORMALIZE makes the rescale pointless, so it wins.
        let mut scale = 1.0;
        if rescale && !normalize {
            let row3 = Vec3::new(inv.x_axis.z, inv.y_axis.z, inv.z_axis.z);
            let sum = row3.length_squared();
            scale = if sum < 1e-12 { 1.0 } else { 1.0 / sum.sqrt() };
        }
        NormalTransform { rows: Some(rows), scale, normalize }
    }

    /// Normals used as given, normalised with NORMALIZE: the object-space lighting Mesa does
    /// under a length-preserving modelview (see `glimmer_lighting::LightingFrame`), where
    /// RESCALE_NORMAL's factor is 1.
    pub fn untransformed(normalize: bool) -> Self {
        NormalTransform { rows: None, scale: 1.0, normalize }
    }

    #[inline]
    pub fn apply(&self, n: Vec3) -> Vec3 {
        let t = match &self.rows {
            Some(rows) => Vec3::new(dp3(rows[0], n), dp3(rows[1], n), dp3(rows[2], n)),
            None => n,
        };
        if self.normalize {
            let len2 = dp3(t, t);
            // A zero normal stays zero instead of becoming NaN (Mesa's tnl skips it too).
            if len2 > 1e-40 {
                t * (1.0 / len2.sqrt())
            } else {
                t
            }
        } else if self.scale != 1.0 {
            t * self.scale
        } else {
            t
        }
    }

    /// Transforms `min(input.len(), out.len())` normals.
    pub fn apply_all(&self, input: &[Vec3], out: &mut [Vec3]) {
        for (n, o) in input.iter().zip(out.iter_mut()) {
            *o = self.apply(*n);
        }
    }
}
