//! Colour-index lighting (§2.14.5).

use crate::explain::explain;
use glimmer_state::{LightingState, Vec3, Vec4};

/// The luminance weights of §2.14.5: 0.30 R + 0.59 G + 0.11 B.
fn luminance(c: Vec4) -> f32 {
    0.30 * c.x + 0.59 * c.y + 0.11 * c.z
}

/// Colour-index lighting of one vertex (§2.14.5): returns (front index, back index).
///
/// With d = Σ att·spot·d_l·(n⊙VP̂) and s = Σ att·spot·s_l·f·(n⊙ĥ)^srm (d_l, s_l the
/// luminances of dcli, scli), s' = min(s, 1) and
/// c = am + d·(1 − s')·(dm − am) + s'·(sm − am), the index is min(c, sm), using the face's
/// (am, dm, sm) COLOR_INDEXES. The back index uses −n and the back material when two-sided,
/// else it equals the front one. The geometry (VP̂, ĥ, att, spot, 0^0 rules) is that of the
/// RGBA path. Mesa no longer implements colour-index mode, so this follows the spec alone.
pub fn light_vertex_index(state: &LightingState, eye: Vec4, normal: Vec3) -> (f32, f32) {
    let e = explain(state, eye, normal, Vec4::ONE);
    let index = |front: bool| {
        let m = state.material(front);
        let [am, dm, sm] = m.color_indexes;
        let (mut d, mut s) = (0.0f32, 0.0f32);
        for t in e.lights() {
            let light = &state.lights[t.light];
            let ft = if front { &t.front } else { &t.back };
            let scale = t.attenuation * t.spot;
            d += scale * luminance(light.diffuse) * ft.n_dot_vp.max(0.0);
            s += scale * luminance(light.specular) * ft.specular_factor;
        }
        let s1 = s.min(1.0);
        let c = am + d * (1.0 - s1) * (dm - am) + s1 * (sm - am);
        c.min(sm)
    };
    let front = index(true);
    let back = if state.model.two_side {
        index(false)
    } else {
        front
    };
    (front, back)
}
