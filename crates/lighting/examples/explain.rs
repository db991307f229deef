//! Print the explanation of one lit vertex: `cargo run -p glimmer-lighting --example explain`.

use glimmer_lighting::explain;
use glimmer_state::{ColorControl, LightingState, Vec3, Vec4};

fn main() {
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.lights[0].enabled = true;
    s.lights[1].enabled = true;
    s.lights[1].position = Vec4::new(1.0, 2.0, 0.0, 1.0);
    s.lights[1].diffuse = Vec4::new(0.2, 0.4, 0.9, 1.0);
    s.lights[1].specular = Vec4::ONE;
    s.lights[1].spot_direction = Vec3::new(-1.0, -2.0, -3.0);
    s.lights[1].spot_cutoff = 40.0;
    s.lights[1].spot_exponent = 4.0;
    s.lights[1].linear_attenuation = 0.2;
    s.front.specular = Vec4::new(0.8, 0.8, 0.8, 1.0);
    s.front.shininess = 30.0;
    s.model.two_side = true;
    s.model.color_control = ColorControl::SeparateSpecularColor;
    println!(
        "{}",
        explain(
            &s,
            Vec4::new(0.2, 0.3, -3.0, 1.0),
            Vec3::new(0.0, 0.6, 0.8),
            Vec4::ONE
        )
    );
}
