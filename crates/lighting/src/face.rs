//! The sum over lights for one face (§2.14.1).

use crate::setup::{LightGeometry, Products};
use crate::specular::specular_factor;
use glimmer_state::Vec3;

/// `base` + Σ att·spot·(acm*acli + (n⊙VP̂)·dcm*dcli) and, separately,
/// Σ att·spot·f·(n⊙ĥ)^srm·scm*scli. `n` is already −n for a back face.
#[inline(always)]
pub(crate) fn shade_face(
    base: Vec3,
    products: &[Products],
    geometry: &[LightGeometry],
    n: Vec3,
    shininess: f32,
    all_shininess_zero: bool,
) -> (Vec3, Vec3) {
    let mut color = base;
    let mut specular = Vec3::ZERO;
    for (p, g) in products.iter().zip(geometry) {
        let n_dot_vp = n.dot(g.vp);
        let sf = specular_factor(n_dot_vp, n.dot(g.half), shininess, all_shininess_zero);
        color += p.ambient * g.scale + p.diffuse * (g.scale * n_dot_vp.max(0.0));
        specular += p.specular * (g.scale * sf);
    }
    (color, specular)
}
