//! Per-vertex light geometry for the batch path: VP̂, ‖VP‖, att·spot and ĥ.

use crate::attenuation::distance_attenuation;
use crate::setup::{LightGeometry, LightingSetup};
use crate::spot::spot_factor;
use glimmer_state::Vec3;

impl LightingSetup {
    /// Fill `out[..light_count]` for the vertex at point `v` (V/w).
    #[inline(always)]
    pub(crate) fn vertex_geometry(&self, v: Vec3, out: &mut [LightGeometry]) {
        let eye_dir = if self.local_viewer && self.need_half {
            (-v).normalize_or_zero()
        } else {
            Vec3::Z
        };
        let lights = &self.lights[..self.light_count];
        let constant = &self.constant_geometry[..self.light_count];
        for ((g, l), c) in out.iter_mut().zip(lights).zip(constant) {
            if !l.positional {
                *g = *c;
                if self.local_viewer && self.need_half {
                    g.half = (g.vp + eye_dir).normalize_or_zero();
                }
                continue;
            }
            let to_light = l.position - v;
            let d = to_light.length();
            let vp = if d > 0.0 { to_light / d } else { Vec3::ZERO };
            let att = if l.attenuated {
                distance_attenuation(l.attenuation, d)
            } else {
                1.0
            };
            let spot = if l.spot {
                spot_factor((-vp).dot(l.spot_direction), l.cos_cutoff, l.spot_exponent)
            } else {
                1.0
            };
            g.vp = vp;
            g.scale = att * spot;
            g.half = if self.need_half {
                (vp + eye_dir).normalize_or_zero()
            } else {
                Vec3::ZERO
            };
        }
    }
}
