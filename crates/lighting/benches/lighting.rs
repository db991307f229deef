//! Lit vertices per second for typical lighting setups.
//! Run: cargo bench -p glimmer-lighting

use divan::{Bencher, black_box};
use glimmer_lighting::{LightingSetup, light_vertices};
use glimmer_state::{LightingState, Vec3, Vec4, VertexColors};

const N: usize = 4096;

fn main() {
    divan::main();
}

/// A sphere-ish cloud of vertices in front of the eye with unit normals.
fn vertices() -> (Vec<Vec4>, Vec<Vec3>, Vec<Vec4>) {
    let mut eye = Vec::with_capacity(N);
    let mut normals = Vec::with_capacity(N);
    let mut colors = Vec::with_capacity(N);
    for i in 0..N {
        let t = i as f32 * 0.618_034;
        let z = 1.0 - 2.0 * (i as f32 + 0.5) / N as f32;
        let r = (1.0 - z * z).sqrt();
        let n = Vec3::new(
            r * (t * std::f32::consts::TAU).cos(),
            r * (t * std::f32::consts::TAU).sin(),
            z,
        );
        normals.push(n);
        eye.push((n * 2.0 + Vec3::new(0.0, 0.0, -6.0)).extend(1.0));
        colors.push(Vec4::new(0.5 + 0.5 * n.x, 0.5 + 0.5 * n.y, 0.5, 1.0));
    }
    (eye, normals, colors)
}

fn one_directional() -> LightingState {
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.lights[0].enabled = true;
    s.front.specular = Vec4::new(1.0, 1.0, 1.0, 1.0);
    s.front.shininess = 32.0;
    s
}

fn eight_mixed() -> LightingState {
    let mut s = one_directional();
    for i in 0..8 {
        let l = &mut s.lights[i];
        l.enabled = true;
        l.diffuse = Vec4::new(0.3, 0.2, 0.1 * i as f32, 1.0);
        l.specular = Vec4::new(0.2, 0.2, 0.2, 1.0);
        l.ambient = Vec4::new(0.05, 0.05, 0.05, 1.0);
        match i % 4 {
            0 => l.position = Vec4::new(1.0, 1.0, 1.0, 0.0),
            1 => {
                l.position = Vec4::new(2.0, 1.0, 0.0, 1.0);
                l.linear_attenuation = 0.1;
                l.quadratic_attenuation = 0.05;
            }
            2 => {
                l.position = Vec4::new(-1.0, 3.0, -2.0, 1.0);
                l.spot_direction = Vec3::new(0.3, -1.0, -1.0);
                l.spot_cutoff = 45.0;
                l.spot_exponent = 8.0;
            }
            _ => {
                l.position = Vec4::new(0.0, -2.0, -3.0, 1.0);
                l.constant_attenuation = 0.5;
            }
        }
    }
    s
}

fn bench_state(bencher: Bencher, state: LightingState) {
    let (eye, normals, colors) = vertices();
    let setup = LightingSetup::new(&state);
    let mut out = vec![VertexColors::default(); N];
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench_local(|| {
            light_vertices(
                black_box(&setup),
                black_box(&eye),
                black_box(&normals),
                black_box(&colors),
                &mut out,
            );
            black_box(&out);
        });
}

#[divan::bench]
fn directional_1(bencher: Bencher) {
    bench_state(bencher, one_directional());
}

#[divan::bench]
fn mixed_8(bencher: Bencher) {
    bench_state(bencher, eight_mixed());
}

#[divan::bench]
fn mixed_8_two_sided(bencher: Bencher) {
    let mut s = eight_mixed();
    s.model.two_side = true;
    s.back.diffuse = Vec4::new(0.2, 0.6, 0.2, 1.0);
    bench_state(bencher, s);
}

#[divan::bench]
fn directional_1_color_material(bencher: Bencher) {
    let mut s = one_directional();
    s.color_material.enabled = true;
    bench_state(bencher, s);
}

#[divan::bench]
fn directional_1_default_material(bencher: Bencher) {
    // Default material: black specular, shininess 0 (the common case), no pow at all.
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.lights[0].enabled = true;
    bench_state(bencher, s);
}

#[divan::bench]
fn directional_1_flat_quads(bencher: Bencher) {
    // Each normal repeated for the 4 vertices of a flat quad: lit once per quad.
    let (eye, normals, colors) = vertices();
    let normals: Vec<Vec3> = normals
        .iter()
        .enumerate()
        .map(|(i, _)| normals[i / 4 * 4])
        .collect();
    let setup = LightingSetup::new(&one_directional());
    let mut out = vec![VertexColors::default(); N];
    bencher
        .counter(divan::counter::ItemsCount::new(N))
        .bench_local(|| {
            light_vertices(
                black_box(&setup),
                black_box(&eye),
                black_box(&normals),
                black_box(&colors),
                &mut out,
            );
            black_box(&out);
        });
}

#[divan::bench]
fn mixed_8_local_viewer(bencher: Bencher) {
    // Like bench/scenes/spheres_8lights: 8 lights, local viewer.
    let mut s = eight_mixed();
    s.model.local_viewer = true;
    bench_state(bencher, s);
}

/// bench/scenes/spheres_8lights.c's vertex work: 36 spheres (gluSphere(0.75, 48, 24) as 24 quad
/// strips, 2352 vertices each, 84,672 in all) lit by its 8 lights (2 directional, 2 positional
/// with attenuation, 3 spots with exponents 0/20/5, 1 positional; local viewer), one
/// `LightingSetup` and one `light_vertices` call per sphere (each has its own material).
#[divan::bench]
fn spheres_8lights(bencher: Bencher) {
    spheres(bencher, usize::MAX);
}

/// [`spheres_8lights`] in calls of 49 vertices: what the immediate-mode path lights per
/// strip, gluSphere's second row of each quad strip (its first row is the strip before's,
/// reused from the lit-vertex cache).
#[divan::bench]
fn spheres_8lights_calls_of_49(bencher: Bencher) {
    spheres(bencher, 49);
}

fn spheres(bencher: Bencher, call: usize) {
    const SLICES: usize = 48;
    const STACKS: usize = 24;
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    let rgb = |r: f32, g: f32, b: f32| Vec4::new(r, g, b, 1.0);
    let l = &mut s.lights;
    l[0].position = Vec4::new(0.3, 0.5, 1.0, 0.0);
    (l[0].diffuse, l[0].specular) = (rgb(0.5, 0.5, 0.5), rgb(0.4, 0.4, 0.4));
    l[0].ambient = rgb(0.05, 0.05, 0.05);
    l[1].position = Vec4::new(-1.0, 0.2, 0.4, 0.0);
    (l[1].diffuse, l[1].specular) = (rgb(0.1, 0.15, 0.4), rgb(0.2, 0.2, 0.5));
    l[1].ambient = rgb(0.02, 0.02, 0.05);
    l[2].position = Vec4::new(4.0, 3.0, -8.0, 1.0);
    (l[2].diffuse, l[2].specular) = (rgb(0.6, 0.3, 0.1), rgb(0.6, 0.5, 0.3));
    (l[2].constant_attenuation, l[2].linear_attenuation) = (0.5, 0.1);
    l[3].position = Vec4::new(-4.0, -3.0, -10.0, 1.0);
    (l[3].diffuse, l[3].specular) = (rgb(0.2, 0.6, 0.2), rgb(0.3, 0.6, 0.3));
    l[3].quadratic_attenuation = 0.02;
    l[4].position = Vec4::new(0.0, 6.0, -6.0, 1.0);
    (l[4].diffuse, l[4].specular) = (rgb(0.7, 0.7, 0.6), rgb(0.7, 0.7, 0.7));
    (l[4].spot_direction, l[4].spot_cutoff) = (Vec3::new(0.0, -1.0, -0.6), 30.0);
    l[5].position = Vec4::new(-5.0, 0.0, -4.0, 1.0);
    (l[5].diffuse, l[5].specular) = (rgb(0.8, 0.2, 0.6), rgb(0.5, 0.5, 0.5));
    l[5].spot_direction = Vec3::new(1.0, 0.0, -0.8);
    (l[5].spot_cutoff, l[5].spot_exponent) = (45.0, 20.0);
    l[5].quadratic_attenuation = 0.01;
    l[6].position = Vec4::new(5.0, -4.0, -5.0, 1.0);
    (l[6].diffuse, l[6].specular) = (rgb(0.3, 0.5, 0.9), rgb(0.3, 0.4, 0.6));
    l[6].spot_direction = Vec3::new(-0.7, 0.6, -0.9);
    (l[6].spot_cutoff, l[6].spot_exponent) = (60.0, 5.0);
    l[6].linear_attenuation = 0.05;
    l[7].position = Vec4::new(0.0, 0.0, 3.0, 1.0);
    (l[7].diffuse, l[7].specular) = (rgb(0.15, 0.15, 0.15), rgb(0.3, 0.3, 0.3));
    l[7].linear_attenuation = 0.08;
    for light in l.iter_mut() {
        light.enabled = true;
    }
    s.model.ambient = rgb(0.1, 0.1, 0.1);
    s.model.local_viewer = true;

    // Unit-sphere points in quad-strip order (stack i and i+1 for each slice).
    let mut unit = Vec::with_capacity(STACKS * (SLICES + 1) * 2);
    for i in 0..STACKS {
        for j in 0..=SLICES {
            for stack in [i, i + 1] {
                let phi = stack as f32 * std::f32::consts::PI / STACKS as f32;
                let theta = j as f32 * std::f32::consts::TAU / SLICES as f32;
                unit.push(Vec3::new(theta.cos() * phi.sin(), theta.sin() * phi.sin(), phi.cos()));
            }
        }
    }
    let spheres: Vec<(LightingState, Vec<Vec4>, Vec<Vec3>)> = (0..36)
        .map(|k| {
            let (i, j) = ((k % 6) as f32, (k / 6) as f32);
            let t = k as f32 / 35.0;
            let mut s = s;
            s.front.ambient = rgb(0.2 + 0.3 * t, 0.2, 0.5 - 0.3 * t);
            s.front.diffuse = rgb(0.4 + 0.5 * t, 0.6 - 0.3 * t, 0.3 + 0.4 * (i / 5.0));
            s.front.specular = rgb(0.3 + 0.1 * j, 0.3 + 0.1 * j, 0.3 + 0.1 * j);
            s.front.emission = rgb(0.02 * (k % 3) as f32, 0.0, 0.01 * (k % 4) as f32);
            s.front.shininess = 4.0 + 3.5 * k as f32;
            // Rotated by 17k° about a tilted axis and moved into place, like the scene.
            let rotation = glam::Quat::from_axis_angle(
                Vec3::new(0.3, 1.0, 0.2).normalize(),
                (17.0 * k as f32).to_radians(),
            );
            let center = Vec3::new(-5.0 + 2.0 * i, -3.75 + 1.5 * j, -14.0);
            let normals: Vec<Vec3> = unit.iter().map(|&u| rotation * u).collect();
            let eye = normals.iter().map(|&n| (center + 0.75 * n).extend(1.0)).collect();
            (s, eye, normals)
        })
        .collect();
    let mut out = vec![VertexColors::default(); unit.len()];
    bencher
        .counter(divan::counter::ItemsCount::new(36 * unit.len()))
        .bench_local(|| {
            for (state, eye, normals) in &spheres {
                let setup = LightingSetup::new(black_box(state));
                for ((eye, normals), out) in eye.chunks(call).zip(normals.chunks(call)).zip(out.chunks_mut(call)) {
                    light_vertices(&setup, black_box(eye), black_box(normals), &[], out);
                }
                black_box(&out);
            }
        });
}

#[divan::bench]
fn mixed_8_black_specular_lights(bencher: Bencher) {
    // Like mixed_8, but lights 1–7 keep GL's default black specular (a common setup: fill lights
    // add diffuse only), so only light 0 has a specular term.
    let mut s = eight_mixed();
    for l in &mut s.lights[1..] {
        l.specular = Vec4::new(0.0, 0.0, 0.0, 1.0);
    }
    bench_state(bencher, s);
}
