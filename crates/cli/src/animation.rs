//! Motion over time: the matrix a [`Motion`] contributes at time t (seconds).
//!
//! The matrix is K·O·R: keyframes K, orbit O, spin R, each the identity when absent. For
//! an object it sits between its `translate` and its `rotate`/`scale` (so a spin turns the
//! object in place, and an orbit circles the object's translated origin); for a light it is
//! multiplied onto the attachment's modelview before glLight(GL_POSITION), which is how
//! the Red Book's movelight.c moves a light.

use glimmer::{Mat4, Vec3};

use crate::scene::{Keyframe, Motion, Orbit, Spin};

pub fn motion_matrix(m: &Motion, t: f32) -> Mat4 {
    let mut out = Mat4::IDENTITY;
    if !m.keyframes.is_empty() {
        out *= keyframe_matrix(&m.keyframes, t);
    }
    if let Some(o) = &m.orbit {
        out *= orbit_matrix(o, t);
    }
    if let Some(s) = &m.rotate {
        out *= spin_matrix(s, t);
    }
    out
}

/// glRotate(angle, axis) as a matrix; a zero axis gives the identity.
pub fn rotation(angle_degrees: f32, axis: [f32; 3]) -> Mat4 {
    let axis = Vec3::from(axis);
    if axis.length_squared() == 0.0 {
        return Mat4::IDENTITY;
    }
    Mat4::from_axis_angle(axis.normalize(), angle_degrees.to_radians())
}

fn spin_matrix(s: &Spin, t: f32) -> Mat4 {
    rotation((s.degrees_per_second as f64 * t as f64 % 360.0) as f32, s.axis)
}

/// A unit vector perpendicular to `axis` (the orbit's starting direction): x projected onto
/// the orbit plane, or z when the axis is close to x.
pub fn orbit_start(axis: Vec3) -> Vec3 {
    let n = axis.normalize_or_zero();
    let seed = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Z };
    (seed - n * n.dot(seed)).normalize_or_zero()
}

fn orbit_matrix(o: &Orbit, t: f32) -> Mat4 {
    let turns = (t as f64 / o.period as f64).fract();
    let angle = (o.phase as f64 + 360.0 * turns) as f32;
    let start = orbit_start(Vec3::from(o.axis)) * o.radius;
    Mat4::from_translation(Vec3::from(o.center)) * rotation(angle, o.axis) * Mat4::from_translation(start)
}

fn lerp_opt<const N: usize>(a: Option<[f32; N]>, b: Option<[f32; N]>, identity: [f32; N], s: f32) -> [f32; N] {
    let a = a.unwrap_or(identity);
    let b = b.unwrap_or(identity);
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * s)
}

/// The pose at t: T·R·S, each component interpolated linearly between the keyframes around t.
fn keyframe_matrix(keys: &[Keyframe], t: f32) -> Mat4 {
    let (a, b, s) = match keys.iter().position(|k| k.t > t) {
        Some(0) => (&keys[0], &keys[0], 0.0),
        Some(i) => {
            let (a, b) = (&keys[i - 1], &keys[i]);
            (a, b, (t - a.t) / (b.t - a.t))
        }
        None => {
            let last = &keys[keys.len() - 1];
            (last, last, 0.0)
        }
    };
    let translate = lerp_opt(a.translate, b.translate, [0.0; 3], s);
    let rotate = lerp_opt(a.rotate, b.rotate, [0.0, 0.0, 0.0, 1.0], s);
    let scale = lerp_opt(a.scale, b.scale, [1.0; 3], s);
    Mat4::from_translation(Vec3::from(translate))
        * rotation(rotate[0], [rotate[1], rotate[2], rotate[3]])
        * Mat4::from_scale(Vec3::from(scale))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-5
    }

    #[test]
    fn orbit_about_y_starts_on_x_and_turns_counter_clockwise() {
        let o = Orbit { center: [1.0, 2.0, 3.0], radius: 2.0, axis: [0.0, 1.0, 0.0], period: 4.0, phase: 0.0 };
        let m = Motion { orbit: Some(o), ..Default::default() };
        // t = 0: center + 2·x = (3, 2, 3).
        assert!(close(motion_matrix(&m, 0.0).transform_point3(Vec3::ZERO), Vec3::new(3.0, 2.0, 3.0)));
        // a quarter period: +90° about +y takes +x to −z: (1, 2, 3 − 2).
        assert!(close(motion_matrix(&m, 1.0).transform_point3(Vec3::ZERO), Vec3::new(1.0, 2.0, 1.0)));
        // a full period is back at the start.
        assert!(close(motion_matrix(&m, 4.0).transform_point3(Vec3::ZERO), Vec3::new(3.0, 2.0, 3.0)));
    }

    #[test]
    fn spin_rotates_by_rate_times_time() {
        let m = Motion { rotate: Some(Spin { axis: [0.0, 0.0, 1.0], degrees_per_second: 45.0 }), ..Default::default() };
        // 2 s at 45°/s = 90° about z: x → y.
        assert!(close(motion_matrix(&m, 2.0).transform_vector3(Vec3::X), Vec3::Y));
    }

    #[test]
    fn keyframes_interpolate_and_hold_at_the_ends() {
        let k = |t: f32, x: f32| Keyframe { t, translate: Some([x, 0.0, 0.0]), rotate: None, scale: None };
        let m = Motion { keyframes: vec![k(1.0, 0.0), k(3.0, 10.0)], ..Default::default() };
        let at = |t| motion_matrix(&m, t).transform_point3(Vec3::ZERO).x;
        assert_eq!(at(0.0), 0.0); // before the first: held
        assert!((at(2.0) - 5.0).abs() < 1e-6); // halfway: (10 − 0)·0.5
        assert!((at(2.5) - 7.5).abs() < 1e-6);
        assert_eq!(at(9.0), 10.0); // after the last: held
    }
}
