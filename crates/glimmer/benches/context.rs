//! Whole frames through the Rust API (`glimmer::Context`), without the C layer: the same two scenes
//! as bench/scenes/spheres_8lights.c (vertex-bound: 36 spheres of 2,304 triangles under 8 lights,
//! local viewer, 800×600) and bench/scenes/fill_large.c (fill-bound: 3 big spheres and a floor quad,
//! 2 lights, 1920×1080). A frame is clear + draw + finish; the reported throughput (items/s) is
//! frames per second. The spheres are lat-long meshes drawn with `draw_elements`, so the geometry
//! matches the C scenes' gluSphere in size and triangle count, not vertex for vertex.

use divan::counter::ItemsCount;
use divan::{Bencher, black_box};
use glimmer::{
    Capability, ClearMask, Context, Face, Light, LightModel, Material, PrimitiveMode, Vec3, Vec4,
    VertexArrays,
};

fn main() {
    divan::main();
}

/// A UV sphere: (positions, normals, triangle indices), `slices × stacks × 2` triangles.
struct Sphere {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    indices: Vec<u32>,
}

fn sphere(radius: f32, slices: u32, stacks: u32) -> Sphere {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for j in 0..=stacks {
        let phi = std::f32::consts::PI * j as f32 / stacks as f32;
        for i in 0..=slices {
            let theta = std::f32::consts::TAU * i as f32 / slices as f32;
            let n = Vec3::new(phi.sin() * theta.cos(), phi.sin() * theta.sin(), phi.cos());
            normals.push(n);
            positions.push(n * radius);
        }
    }
    let mut indices = Vec::new();
    for j in 0..stacks {
        for i in 0..slices {
            let a = j * (slices + 1) + i;
            let (b, c) = (a + 1, a + slices + 1);
            indices.extend_from_slice(&[a, c, b, b, c, c + 1]);
        }
    }
    Sphere {
        positions,
        normals,
        indices,
    }
}

fn draw(ctx: &mut Context, s: &Sphere) {
    let arrays = VertexArrays {
        positions: &s.positions,
        normals: Some(&s.normals),
        colors: None,
    };
    ctx.draw_elements(PrimitiveMode::Triangles, &arrays, &s.indices);
}

fn rgba(r: f32, g: f32, b: f32) -> Vec4 {
    Vec4::new(r, g, b, 1.0)
}

fn light(ctx: &mut Context, i: usize, params: &[Light]) {
    for &p in params {
        ctx.light(i, p).expect("valid light parameter");
    }
    ctx.enable(Capability::Light(i as u8));
}

fn spheres_8lights_setup() -> Context {
    let mut ctx = Context::new(800, 600).expect("framebuffer");
    ctx.viewport(0, 0, 800, 600);
    ctx.matrix_mode(glimmer::MatrixMode::Projection);
    ctx.load_identity();
    ctx.perspective(40.0, 800.0 / 600.0, 1.0, 50.0);
    ctx.matrix_mode(glimmer::MatrixMode::Modelview);
    ctx.load_identity();
    use Light::*;
    let p = |x, y, z, w| Position(Vec4::new(x, y, z, w));
    light(
        &mut ctx,
        0,
        &[
            p(0.3, 0.5, 1.0, 0.0),
            Diffuse(rgba(0.5, 0.5, 0.5)),
            Specular(rgba(0.4, 0.4, 0.4)),
            Ambient(rgba(0.05, 0.05, 0.05)),
        ],
    );
    light(
        &mut ctx,
        1,
        &[
            p(-1.0, 0.2, 0.4, 0.0),
            Diffuse(rgba(0.1, 0.15, 0.4)),
            Specular(rgba(0.2, 0.2, 0.5)),
            Ambient(rgba(0.02, 0.02, 0.05)),
        ],
    );
    light(
        &mut ctx,
        2,
        &[
            p(4.0, 3.0, -8.0, 1.0),
            Diffuse(rgba(0.6, 0.3, 0.1)),
            Specular(rgba(0.6, 0.5, 0.3)),
            ConstantAttenuation(0.5),
            LinearAttenuation(0.1),
        ],
    );
    light(
        &mut ctx,
        3,
        &[
            p(-4.0, -3.0, -10.0, 1.0),
            Diffuse(rgba(0.2, 0.6, 0.2)),
            Specular(rgba(0.3, 0.6, 0.3)),
            QuadraticAttenuation(0.02),
        ],
    );
    light(
        &mut ctx,
        4,
        &[
            p(0.0, 6.0, -6.0, 1.0),
            Diffuse(rgba(0.7, 0.7, 0.6)),
            Specular(rgba(0.7, 0.7, 0.7)),
            SpotDirection(Vec3::new(0.0, -1.0, -0.6)),
            SpotCutoff(30.0),
        ],
    );
    light(
        &mut ctx,
        5,
        &[
            p(-5.0, 0.0, -4.0, 1.0),
            Diffuse(rgba(0.8, 0.2, 0.6)),
            Specular(rgba(0.5, 0.5, 0.5)),
            SpotDirection(Vec3::new(1.0, 0.0, -0.8)),
            SpotCutoff(45.0),
            SpotExponent(20.0),
            QuadraticAttenuation(0.01),
        ],
    );
    light(
        &mut ctx,
        6,
        &[
            p(5.0, -4.0, -5.0, 1.0),
            Diffuse(rgba(0.3, 0.5, 0.9)),
            Specular(rgba(0.3, 0.4, 0.6)),
            SpotDirection(Vec3::new(-0.7, 0.6, -0.9)),
            SpotCutoff(60.0),
            SpotExponent(5.0),
            LinearAttenuation(0.05),
        ],
    );
    light(
        &mut ctx,
        7,
        &[
            p(0.0, 0.0, 3.0, 1.0),
            Diffuse(rgba(0.15, 0.15, 0.15)),
            Specular(rgba(0.3, 0.3, 0.3)),
            LinearAttenuation(0.08),
        ],
    );
    ctx.light_model(LightModel::Ambient(rgba(0.1, 0.1, 0.1)))
        .expect("light model");
    ctx.light_model(LightModel::LocalViewer(true))
        .expect("light model");
    ctx.light_model(LightModel::TwoSide(false))
        .expect("light model");
    ctx.enable(Capability::Lighting);
    ctx.enable(Capability::Normalize);
    ctx.enable(Capability::DepthTest);
    ctx.clear_color(0.05, 0.05, 0.1, 1.0);
    ctx
}

fn spheres_8lights_frame(ctx: &mut Context, s: &Sphere) {
    ctx.clear(ClearMask::COLOR_AND_DEPTH);
    for k in 0..36 {
        let (i, j, t) = ((k % 6) as f32, (k / 6) as f32, k as f32 / 35.0);
        let m = |ctx: &mut Context, p| ctx.material(Face::Front, p).expect("material");
        m(
            ctx,
            Material::Ambient(rgba(0.2 + 0.3 * t, 0.2, 0.5 - 0.3 * t)),
        );
        m(
            ctx,
            Material::Diffuse(rgba(0.4 + 0.5 * t, 0.6 - 0.3 * t, 0.3 + 0.4 * (i / 5.0))),
        );
        m(
            ctx,
            Material::Specular(rgba(0.3 + 0.1 * j, 0.3 + 0.1 * j, 0.3 + 0.1 * j)),
        );
        m(
            ctx,
            Material::Emission(rgba(0.02 * (k % 3) as f32, 0.0, 0.01 * (k % 4) as f32)),
        );
        m(ctx, Material::Shininess(4.0 + 3.5 * k as f32));
        ctx.push_matrix().expect("push");
        ctx.translate(-5.0 + 2.0 * i, -3.75 + 1.5 * j, -14.0);
        ctx.rotate(17.0 * k as f32, 0.3, 1.0, 0.2);
        draw(ctx, s);
        ctx.pop_matrix().expect("pop");
    }
    ctx.finish();
}

fn fill_setup() -> Context {
    let mut ctx = Context::new(1920, 1080).expect("framebuffer");
    ctx.viewport(0, 0, 1920, 1080);
    ctx.matrix_mode(glimmer::MatrixMode::Projection);
    ctx.load_identity();
    ctx.perspective(50.0, 1920.0 / 1080.0, 1.0, 100.0);
    ctx.matrix_mode(glimmer::MatrixMode::Modelview);
    ctx.load_identity();
    light(
        &mut ctx,
        0,
        &[
            Light::Position(Vec4::new(0.4, 1.0, 0.6, 0.0)),
            Light::Diffuse(rgba(0.7, 0.7, 0.7)),
        ],
    );
    light(
        &mut ctx,
        1,
        &[
            Light::Position(Vec4::new(-3.0, 4.0, -4.0, 1.0)),
            Light::Diffuse(rgba(0.6, 0.4, 0.2)),
            Light::Specular(rgba(0.8, 0.7, 0.5)),
            Light::LinearAttenuation(0.1),
        ],
    );
    ctx.enable(Capability::Lighting);
    ctx.enable(Capability::DepthTest);
    ctx.enable(Capability::Normalize);
    ctx.clear_color(0.1, 0.1, 0.15, 1.0);
    ctx
}

fn fill_frame(ctx: &mut Context, s: &Sphere) {
    ctx.clear(ClearMask::COLOR_AND_DEPTH);
    let m = |ctx: &mut Context, p| ctx.material(Face::Front, p).expect("material");
    m(ctx, Material::Ambient(rgba(0.2, 0.2, 0.2)));
    m(ctx, Material::Diffuse(rgba(0.5, 0.6, 0.5)));
    m(ctx, Material::Specular(rgba(0.2, 0.2, 0.2)));
    m(ctx, Material::Shininess(10.0));
    ctx.begin(PrimitiveMode::Quads);
    ctx.normal(0.0, 1.0, 0.0);
    ctx.vertex(-40.0, -2.5, -1.0);
    ctx.vertex(40.0, -2.5, -1.0);
    ctx.vertex(40.0, -2.5, -60.0);
    ctx.vertex(-40.0, -2.5, -60.0);
    ctx.end();
    const PLACE: [[f32; 4]; 3] = [
        [-3.6, 0.0, -8.0, 2.4],
        [0.6, 0.4, -7.0, 2.6],
        [4.2, -0.2, -8.5, 2.3],
    ];
    const COLOR: [[f32; 3]; 3] = [[0.8, 0.2, 0.2], [0.2, 0.7, 0.3], [0.2, 0.3, 0.9]];
    for (p, c) in PLACE.iter().zip(COLOR) {
        m(ctx, Material::Diffuse(rgba(c[0], c[1], c[2])));
        m(ctx, Material::Specular(rgba(0.6, 0.6, 0.6)));
        m(ctx, Material::Shininess(40.0));
        ctx.push_matrix().expect("push");
        ctx.translate(p[0], p[1], p[2]);
        ctx.scale(p[3], p[3], p[3]);
        draw(ctx, s);
        ctx.pop_matrix().expect("pop");
    }
    ctx.finish();
}

/// Vertex-bound: 36 × 2,304 triangles, 8 lights, 800×600. Items/s = frames/s.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn spheres_8lights(bencher: Bencher) {
    let s = sphere(0.75, 48, 24);
    let mut ctx = spheres_8lights_setup();
    spheres_8lights_frame(&mut ctx, &s); // warm-up
    bencher.counter(ItemsCount::new(1usize)).bench_local(|| {
        spheres_8lights_frame(&mut ctx, &s);
        black_box(ctx.width());
    });
}

/// Fill-bound: 3 spheres of 64 × 32 and a floor quad at 1920×1080. Items/s = frames/s.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn fill_large(bencher: Bencher) {
    let s = sphere(1.0, 64, 32);
    let mut ctx = fill_setup();
    fill_frame(&mut ctx, &s); // warm-up
    bencher.counter(ItemsCount::new(1usize)).bench_local(|| {
        fill_frame(&mut ctx, &s);
        black_box(ctx.width());
    });
}
