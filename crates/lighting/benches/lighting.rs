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
