//! The specular factor f_i·(n⊙ĥ)^srm (§2.14.1, eqs. 2.2 and 2.3), with Mesa's 0^0 rules.

use glimmer_state::LightingState;

/// Mesa llvmpipe's `material_shininess_is_zero`: the front shininess is 0 and, if two-sided
/// lighting is on, the back shininess is 0 too. When it holds, Mesa's vertex program uses a
/// "degenerate LIT" whose specular factor is simply (n·VP > 0), even where n·ĥ ≤ 0.
pub fn shininess_is_zero(state: &LightingState) -> bool {
    state.front.shininess == 0.0 && !(state.model.two_side && state.back.shininess != 0.0)
}

/// f·(n⊙ĥ)^srm for one light and face.
///
/// * f = 0 unless n·VP > 0 (eq. 2.2): no highlight from a light behind the surface, and
///   none at n·VP exactly 0.
/// * The spec leaves 0^0 (srm = 0 with n⊙ĥ = 0) open; Mesa llvmpipe gives two answers and
///   we reproduce both (verified with OSMesa, see tests/mesa_choices.rs):
///   - if [`shininess_is_zero`] holds for the state (`all_shininess_zero`), the factor is 1
///     whenever n·VP > 0, whatever n·ĥ is;
///   - otherwise it is pow(max(n·ĥ, 0), srm) (llvmpipe's pow, [`crate::pow::pow`]) with
///     pow(0, y) = 0 for every y (gallivm's pow returns 0 for a zero base), so a face with
///     srm = 0 gets 0 where n·ĥ ≤ 0 and 1 elsewhere.
#[inline]
pub fn specular_factor(
    n_dot_vp: f32,
    n_dot_h: f32,
    shininess: f32,
    all_shininess_zero: bool,
) -> f32 {
    if n_dot_vp.is_nan() || n_dot_vp <= 0.0 {
        return 0.0;
    }
    if all_shininess_zero {
        return 1.0;
    }
    let x = n_dot_h.max(0.0);
    if x == 0.0 {
        0.0
    } else if shininess == 0.0 {
        1.0
    } else {
        crate::pow::pow(x, shininess)
    }
}
