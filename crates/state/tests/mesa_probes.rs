//! glimmer-state against Mesa llvmpipe (22.3.6 via OSMesa): each test compiles and runs a C probe
//! from tests/mesa/, replays the same calls through glimmer-state, and requires the same output
//! — every error code and every returned value, floats compared by bit pattern.
//!
//! Where the probe makes a scalar call (glLightf, glMateriali, …) we replay it with the
//! `*_like_mesa` variants; the spec-conforming `set_f` variants are tested in params_errors.rs.

mod probe_support;

use glimmer_state::gl;
use glimmer_state::matrix_builders::*;
use glimmer_state::*;
use probe_support::*;

const LIGHT_PNAMES: [u32; 10] = [
    gl::AMBIENT,
    gl::DIFFUSE,
    gl::SPECULAR,
    gl::POSITION,
    gl::SPOT_DIRECTION,
    gl::SPOT_EXPONENT,
    gl::SPOT_CUTOFF,
    gl::CONSTANT_ATTENUATION,
    gl::LINEAR_ATTENUATION,
    gl::QUADRATIC_ATTENUATION,
];

fn bits(v: f32) -> String {
    format!("{:08x}", v.to_bits())
}

/// The lights of one context and the modelview their POSITION / SPOT_DIRECTION calls use.
struct LightCalls {
    lights: [Light; MAX_LIGHTS],
    modelview: Mat4,
    log: Log,
}

impl LightCalls {
    fn fv(&mut self, light: u32, pname: u32, params: &[f32]) -> GlResult {
        let mv = self.modelview;
        light_index(light).and_then(|i| self.lights[i].set_fv(pname, params, &mv))
    }
    fn iv(&mut self, light: u32, pname: u32, params: &[i32]) -> GlResult {
        let mv = self.modelview;
        light_index(light).and_then(|i| self.lights[i].set_iv(pname, params, &mv))
    }
    fn get_fv(&self, light: u32, pname: u32, out: &mut [f32]) -> GlResult<usize> {
        light_index(light).and_then(|i| self.lights[i].get_fv(pname, out))
    }
    fn get_iv(&self, light: u32, pname: u32, out: &mut [i32]) -> GlResult<usize> {
        light_index(light).and_then(|i| self.lights[i].get_iv(pname, out))
    }

    fn get_all(&mut self, what: &str, light: u32) {
        for pname in LIGHT_PNAMES {
            let mut f = [SENTINEL_F; 4];
            let r = self.get_fv(light, pname, &mut f);
            self.log.floats(&format!("{what} light{} pname=0x{pname:04x} fv", light - gl::LIGHT0), &r, &f);
            let mut i = [SENTINEL_I; 4];
            let r = self.get_iv(light, pname, &mut i);
            self.log.ints(&format!("{what} light{} pname=0x{pname:04x} iv", light - gl::LIGHT0), &r, &i);
        }
    }

    fn get_one(&mut self, what: &str, light: u32, pname: u32) {
        let mut f = [SENTINEL_F; 4];
        let r = self.get_fv(light, pname, &mut f);
        self.log.floats(&format!("{what} get fv"), &r, &f);
        let mut i = [SENTINEL_I; 4];
        let r = self.get_iv(light, pname, &mut i);
        self.log.ints(&format!("{what} get iv"), &r, &i);
    }

    fn scalar_fv(&mut self, light: u32, pname: u32, value: f32) {
        let r = self.fv(light, pname, &[value, 0.0, 0.0, 0.0]);
        let label = format!("Lightfv light{} pname=0x{pname:04x} {}", light - gl::LIGHT0, bits(value));
        self.log.step(&label, r);
        self.get_one(&label, light, pname);
    }

    fn vector_fv(&mut self, light: u32, pname: u32, v: [f32; 4]) {
        let r = self.fv(light, pname, &v);
        let label = format!(
            "Lightfv light{} pname=0x{pname:04x} {} {} {} {}",
            light - gl::LIGHT0,
            bits(v[0]),
            bits(v[1]),
            bits(v[2]),
            bits(v[3])
        );
        self.log.step(&label, r);
        self.get_one(&label, light, pname);
    }

    fn vector_iv(&mut self, light: u32, pname: u32, v: [i32; 4]) {
        let r = self.iv(light, pname, &v);
        let label =
            format!("Lightiv light{} pname=0x{pname:04x} {} {} {} {}", light - gl::LIGHT0, v[0], v[1], v[2], v[3]);
        self.log.step(&label, r);
        self.get_one(&label, light, pname);
    }

    fn scalar_f(&mut self, light: u32, pname: u32, value: f32) {
        let mv = self.modelview;
        let r = light_index(light).and_then(|i| self.lights[i].set_f_like_mesa(pname, value, &mv));
        let label = format!("Lightf light{} pname=0x{pname:04x} {}", light - gl::LIGHT0, bits(value));
        self.log.step(&label, r);
        self.get_one(&label, light, pname);
    }

    fn scalar_i(&mut self, light: u32, pname: u32, value: i32) {
        let mv = self.modelview;
        let r = light_index(light).and_then(|i| self.lights[i].set_i_like_mesa(pname, value, &mv));
        let label = format!("Lighti light{} pname=0x{pname:04x} {value}", light - gl::LIGHT0);
        self.log.step(&label, r);
        self.get_one(&label, light, pname);
    }

    fn load_modelview(&mut self, m: [f32; 16], name: &str) {
        self.modelview = Mat4::from_cols_array(&m);
        self.log.step(&format!("LoadMatrixf {name}"), Ok(()));
    }
}

#[test]
fn light_params_match_mesa() {
    let mesa = run_mesa_probe("light_params");
    let mut c = LightCalls { lights: Light::initial_set(), modelview: Mat4::IDENTITY, log: Log::default() };
    let (nan, inf) = (f32::NAN, f32::INFINITY);
    let l = |i: u32| gl::LIGHT0 + i;

    for i in 0..8 {
        c.get_all("default", l(i));
    }

    let v = [0.5, 0.5, 0.5, 1.0];
    let r = c.fv(l(8), gl::AMBIENT, &v);
    c.log.step("Lightfv light8 AMBIENT", r);
    let r = c.fv(gl::LIGHT0.wrapping_sub(1), gl::AMBIENT, &v);
    c.log.step("Lightfv light-1 AMBIENT", r);
    let r = c.fv(l(0), gl::SHININESS, &v);
    c.log.step("Lightfv light0 SHININESS", r);
    let r = c.fv(l(0), gl::AMBIENT_AND_DIFFUSE, &v);
    c.log.step("Lightfv light0 AMBIENT_AND_DIFFUSE", r);
    c.get_one("light8 AMBIENT", l(8), gl::AMBIENT);
    c.get_one("light0 SHININESS", l(0), gl::SHININESS);
    c.get_one("light0 EMISSION", l(0), gl::EMISSION);

    for e in [-1.0, -0.0, 0.0, 64.0, 128.0, 128.00001, 129.0, nan, inf, -inf, 10.5] {
        c.scalar_fv(l(1), gl::SPOT_EXPONENT, e);
    }
    for co in [-1.0, -0.0, 0.0, 45.5, 90.0, 90.00001, 91.0, 179.99998, 180.0, 180.00002, nan, inf, 30.0] {
        c.scalar_fv(l(1), gl::SPOT_CUTOFF, co);
    }
    for a in [-1.0, -1e-30, -0.0, 0.0, 2.5, inf, nan, -inf, 0.75] {
        c.scalar_fv(l(1), gl::CONSTANT_ATTENUATION, a);
        c.scalar_fv(l(1), gl::LINEAR_ATTENUATION, a);
        c.scalar_fv(l(1), gl::QUADRATIC_ATTENUATION, a);
    }

    c.vector_fv(l(2), gl::AMBIENT, [0.5, 0.25, -0.5, 1.0]);
    c.vector_fv(l(2), gl::DIFFUSE, [2.0, -2.0, 1.5, 1.0]);
    c.vector_fv(l(2), gl::SPECULAR, [0.2, 0.1, 0.7, 0.3]);
    c.vector_fv(l(2), gl::AMBIENT, [1.0, -1.0, 0.999999, nan]);
    c.vector_fv(l(2), gl::DIFFUSE, [0.49999997, 1e-10, -1e-10, 0.0]);
    c.vector_fv(l(2), gl::SPECULAR, [0.0, 0.0, 0.0, 1.0]);
    c.vector_fv(l(2), gl::SPECULAR, [-0.0, -0.0, 0.0, 1.0]);
    c.vector_fv(l(2), gl::SPECULAR, [-0.0, 0.5, -0.0, 1.0]);

    c.vector_iv(l(3), gl::AMBIENT, [i32::MAX, i32::MIN, 0, 1]);
    c.vector_iv(l(3), gl::DIFFUSE, [-1, 1073741823, 123456789, -987654321]);
    c.vector_iv(l(3), gl::SPECULAR, [1073741824, -1073741824, 2147483520, 16777217]);
    c.vector_iv(l(3), gl::POSITION, [1, -2, 3, 16777217]);
    c.vector_iv(l(3), gl::SPOT_DIRECTION, [5, -7, 0, 0]);
    c.vector_iv(l(3), gl::SPOT_EXPONENT, [129, 0, 0, 0]);
    c.vector_iv(l(3), gl::SPOT_EXPONENT, [17, 0, 0, 0]);
    c.vector_iv(l(3), gl::SPOT_CUTOFF, [180, 0, 0, 0]);
    c.vector_iv(l(3), gl::SPOT_CUTOFF, [91, 0, 0, 0]);
    c.vector_iv(l(3), gl::LINEAR_ATTENUATION, [3, 0, 0, 0]);
    c.vector_iv(l(3), gl::LINEAR_ATTENUATION, [-3, 0, 0, 0]);

    c.vector_fv(l(4), gl::POSITION, [1.7, -1.7, 2.5, -2.5]);
    c.vector_fv(l(4), gl::POSITION, [3e9, -3e9, nan, 0.49999997]);
    c.vector_fv(l(4), gl::SPOT_DIRECTION, [0.5, -0.5, 1.5, 0.0]);
    c.scalar_fv(l(4), gl::SPOT_EXPONENT, 127.6);
    c.scalar_fv(l(4), gl::SPOT_CUTOFF, 89.5);
    c.scalar_fv(l(4), gl::QUADRATIC_ATTENUATION, 1e10);

    c.scalar_f(l(5), gl::POSITION, 3.0);
    c.scalar_f(l(5), gl::AMBIENT, 0.5);
    c.scalar_f(l(5), gl::SPOT_DIRECTION, 2.0);
    c.scalar_i(l(5), gl::DIFFUSE, i32::MAX);
    c.scalar_i(l(5), gl::POSITION, 7);
    c.scalar_f(l(5), gl::SPOT_CUTOFF, 12.0);
    c.scalar_f(l(5), gl::SPOT_CUTOFF, 100.0);
    c.scalar_i(l(5), gl::SPOT_EXPONENT, 100);
    c.scalar_f(l(5), gl::SHININESS, 1.0);

    c.load_modelview([1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 10., 20., 30., 1.], "translate(10,20,30)");
    c.vector_fv(l(6), gl::POSITION, [1.0, 2.0, 3.0, 1.0]);
    c.vector_fv(l(6), gl::POSITION, [1.0, 2.0, 3.0, 0.0]);
    c.vector_fv(l(6), gl::POSITION, [1.0, 2.0, 3.0, 2.0]);
    c.vector_fv(l(6), gl::SPOT_DIRECTION, [0.0, 1.0, -1.0, 0.0]);
    c.load_modelview([0., 1., 0., 0., -1., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.], "rotate90z");
    c.vector_fv(l(6), gl::POSITION, [1.0, 2.0, 3.0, 1.0]);
    c.vector_fv(l(6), gl::SPOT_DIRECTION, [1.0, 2.0, 3.0, 0.0]);
    c.load_modelview(
        [0.3, -1.1, 0.7, 0.01, 2.2, 0.4, -0.9, 0.02, -0.6, 1.3, 0.25, -0.03, 4.1, -3.7, 2.9, 1.1],
        "general",
    );
    c.vector_fv(l(7), gl::POSITION, [0.123, -4.56, 7.89, 1.0]);
    c.vector_fv(l(7), gl::POSITION, [-2.5, 0.333, 1.0, 0.0]);
    c.vector_fv(l(7), gl::SPOT_DIRECTION, [0.1, 0.2, -0.97, 0.0]);
    c.vector_iv(l(7), gl::POSITION, [3, -4, 5, 1]);
    c.scalar_f(l(7), gl::POSITION, 1.5);
    c.scalar_f(l(7), gl::SPOT_DIRECTION, 1.5);
    c.modelview = Mat4::IDENTITY;

    c.get_all("final", l(6));
    assert_same("light_params", &mesa, &c.log.lines);
}

const MODEL_PNAMES: [u32; 4] =
    [gl::LIGHT_MODEL_AMBIENT, gl::LIGHT_MODEL_LOCAL_VIEWER, gl::LIGHT_MODEL_TWO_SIDE, gl::LIGHT_MODEL_COLOR_CONTROL];

struct ModelCalls {
    model: LightModel,
    log: Log,
}

impl ModelCalls {
    fn get_all(&mut self, what: &str) {
        for pname in MODEL_PNAMES {
            let mut f = [SENTINEL_F; 4];
            let r = self.model.get_fv(pname, &mut f);
            self.log.floats(&format!("{what} pname=0x{pname:04x} GetFloatv"), &r, &f);
            let mut i = [SENTINEL_I; 4];
            let r = self.model.get_iv(pname, &mut i);
            self.log.ints(&format!("{what} pname=0x{pname:04x} GetIntegerv"), &r, &i);
        }
    }
    fn fv(&mut self, pname: u32, v: [f32; 4]) {
        let r = self.model.set_fv(pname, &v);
        let label = format!(
            "LightModelfv pname=0x{pname:04x} {} {} {} {}",
            bits(v[0]),
            bits(v[1]),
            bits(v[2]),
            bits(v[3])
        );
        self.log.step(&label, r);
        self.get_all(&label);
    }
    fn iv(&mut self, pname: u32, v: [i32; 4]) {
        let r = self.model.set_iv(pname, &v);
        let label = format!("LightModeliv pname=0x{pname:04x} {} {} {} {}", v[0], v[1], v[2], v[3]);
        self.log.step(&label, r);
        self.get_all(&label);
    }
    fn f1(&mut self, pname: u32, v: f32) {
        let r = self.model.set_f_like_mesa(pname, v);
        let label = format!("LightModelf pname=0x{pname:04x} {}", bits(v));
        self.log.step(&label, r);
        self.get_all(&label);
    }
    fn i1(&mut self, pname: u32, v: i32) {
        let r = self.model.set_i_like_mesa(pname, v);
        let label = format!("LightModeli pname=0x{pname:04x} {v}");
        self.log.step(&label, r);
        self.get_all(&label);
    }
}

#[test]
fn light_model_params_match_mesa() {
    let mesa = run_mesa_probe("light_model_params");
    let mut c = ModelCalls { model: LightModel::default(), log: Log::default() };
    let separate = gl::SEPARATE_SPECULAR_COLOR as f32;
    c.get_all("default");
    c.fv(gl::LIGHT_MODEL_AMBIENT, [0.1, 0.5, -0.25, 2.0]);
    c.fv(gl::LIGHT_MODEL_LOCAL_VIEWER, [0.5, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_LOCAL_VIEWER, [-0.0, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_LOCAL_VIEWER, [f32::NAN, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_TWO_SIDE, [-3.0, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_TWO_SIDE, [0.0, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_COLOR_CONTROL, [separate, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_COLOR_CONTROL, [separate + 0.5, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_COLOR_CONTROL, [0.0, 0.0, 0.0, 0.0]);
    c.fv(gl::LIGHT_MODEL_COLOR_CONTROL, [gl::SINGLE_COLOR as f32, 0.0, 0.0, 0.0]);
    c.fv(gl::POSITION, [1.0; 4]);
    c.fv(gl::LIGHTING, [1.0; 4]);

    c.iv(gl::LIGHT_MODEL_AMBIENT, [i32::MAX, i32::MIN, 1073741824, -1]);
    c.iv(gl::LIGHT_MODEL_TWO_SIDE, [7, 0, 0, 0]);
    c.iv(gl::LIGHT_MODEL_LOCAL_VIEWER, [-1, 0, 0, 0]);
    c.iv(gl::LIGHT_MODEL_COLOR_CONTROL, [gl::SEPARATE_SPECULAR_COLOR as i32, 0, 0, 0]);
    c.iv(gl::LIGHT_MODEL_COLOR_CONTROL, [gl::AMBIENT as i32, 0, 0, 0]);
    c.iv(gl::LIGHT_MODEL_COLOR_CONTROL, [gl::SINGLE_COLOR as i32, 0, 0, 0]);
    c.iv(gl::POSITION, [1; 4]);

    c.f1(gl::LIGHT_MODEL_AMBIENT, 0.5);
    c.i1(gl::LIGHT_MODEL_AMBIENT, i32::MAX);
    c.f1(gl::LIGHT_MODEL_TWO_SIDE, 1.0);
    c.i1(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
    c.i1(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
    c.f1(gl::LIGHT_MODEL_COLOR_CONTROL, 3.0);
    c.f1(gl::SPOT_CUTOFF, 3.0);
    c.fv(gl::LIGHT_MODEL_AMBIENT, [0.75, 1e-10, 1.5, f32::NAN]);
    c.fv(gl::LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0]);
    c.fv(gl::LIGHT_MODEL_AMBIENT, [-0.0, -0.0, -0.0, 1.0]);
    c.fv(gl::LIGHT_MODEL_AMBIENT, [-0.0, 0.25, -0.0, 1.0]);
    assert_same("light_model_params", &mesa, &c.log.lines);
}

const MATERIAL_PNAMES: [u32; 8] = [
    gl::AMBIENT,
    gl::DIFFUSE,
    gl::SPECULAR,
    gl::EMISSION,
    gl::SHININESS,
    gl::COLOR_INDEXES,
    gl::AMBIENT_AND_DIFFUSE,
    gl::POSITION,
];
const FACES: [u32; 4] = [gl::FRONT, gl::BACK, gl::FRONT_AND_BACK, gl::LEFT];

struct MaterialCalls {
    front: Material,
    back: Material,
    tracking: ColorMaterial,
    current_color: Vec4,
    log: Log,
}

impl MaterialCalls {
    fn get_pname(&mut self, what: &str, face: u32, pname: u32) {
        let mut f = [SENTINEL_F; 4];
        let r = get_material_fv(&self.front, &self.back, face, pname, &mut f);
        self.log.floats(&format!("{what} face=0x{face:04x} pname=0x{pname:04x} fv"), &r, &f);
        let mut i = [SENTINEL_I; 4];
        let r = get_material_iv(&self.front, &self.back, face, pname, &mut i);
        self.log.ints(&format!("{what} face=0x{face:04x} pname=0x{pname:04x} iv"), &r, &i);
    }
    fn get_all(&mut self, what: &str) {
        for face in FACES {
            for pname in MATERIAL_PNAMES {
                self.get_pname(what, face, pname);
            }
        }
    }
    fn get_state(&mut self, what: &str) {
        for pname in [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION, gl::SHININESS, gl::COLOR_INDEXES] {
            self.get_pname(what, gl::FRONT, pname);
            self.get_pname(what, gl::BACK, pname);
        }
    }
    fn mfv(&mut self, face: u32, pname: u32, v: [f32; 4]) {
        let r = set_material_fv_except_tracked(&mut self.front, &mut self.back, face, pname, &v, &self.tracking);
        let label = format!(
            "Materialfv face=0x{face:04x} pname=0x{pname:04x} {} {} {} {}",
            bits(v[0]),
            bits(v[1]),
            bits(v[2]),
            bits(v[3])
        );
        self.log.step(&label, r);
        self.get_state(&label);
    }
    fn miv(&mut self, face: u32, pname: u32, v: [i32; 4]) {
        let r = set_material_iv(&mut self.front, &mut self.back, face, pname, &v);
        let label = format!("Materialiv face=0x{face:04x} pname=0x{pname:04x} {} {} {} {}", v[0], v[1], v[2], v[3]);
        self.log.step(&label, r);
        self.get_state(&label);
    }
    fn color_material(&mut self, face: u32, mode: u32) {
        let r = self.tracking.set(face, mode);
        if r.is_ok() && self.tracking.enabled {
            self.tracking.apply_both(self.current_color, &mut self.front, &mut self.back);
        }
        self.log.step(&format!("ColorMaterial face=0x{face:04x} mode=0x{mode:04x}"), r);
        let state = [self.tracking.face.to_gl() as i32, self.tracking.mode.to_gl() as i32];
        self.log.ints(&format!("ColorMaterial face=0x{face:04x} mode=0x{mode:04x} state"), &Ok(()), &state);
    }
    fn color(&mut self, c: Vec4) {
        self.current_color = c;
        if self.tracking.enabled {
            self.tracking.apply_both(c, &mut self.front, &mut self.back);
        }
    }
}

#[test]
fn material_params_match_mesa() {
    let mesa = run_mesa_probe("material_params");
    let mut c = MaterialCalls {
        front: Material::default(),
        back: Material::default(),
        tracking: ColorMaterial::default(),
        current_color: Vec4::ONE,
        log: Log::default(),
    };
    let (front, back, both) = (gl::FRONT, gl::BACK, gl::FRONT_AND_BACK);
    c.get_all("default");
    let state = [c.tracking.face.to_gl() as i32, c.tracking.mode.to_gl() as i32];
    c.log.ints("default ColorMaterial state", &Ok(()), &state);

    c.mfv(front, gl::AMBIENT, [0.1, 0.2, 0.3, 0.4]);
    c.mfv(back, gl::DIFFUSE, [0.5, -0.6, 1.7, 0.8]);
    c.mfv(both, gl::SPECULAR, [0.9, 0.25, 0.125, 1.0]);
    c.mfv(both, gl::AMBIENT_AND_DIFFUSE, [0.3, 0.35, 0.4, 0.45]);
    c.mfv(back, gl::EMISSION, [0.05, 0.0, 2.0, 1.0]);
    c.mfv(front, gl::SHININESS, [10.5, 0.0, 0.0, 0.0]);
    c.mfv(back, gl::SHININESS, [128.0, 0.0, 0.0, 0.0]);
    c.mfv(front, gl::SHININESS, [128.00002, 0.0, 0.0, 0.0]);
    c.mfv(front, gl::SHININESS, [-1.0, 0.0, 0.0, 0.0]);
    c.mfv(front, gl::SHININESS, [-0.0, 0.0, 0.0, 0.0]);
    c.mfv(back, gl::SHININESS, [f32::NAN, 0.0, 0.0, 0.0]);
    c.mfv(both, gl::SHININESS, [f32::INFINITY, 0.0, 0.0, 0.0]);
    c.mfv(front, gl::SHININESS, [2.5, 0.0, 0.0, 0.0]);
    c.mfv(back, gl::SHININESS, [3.5, 0.0, 0.0, 0.0]);
    c.mfv(front, gl::COLOR_INDEXES, [1.5, 2.5, -3.5, 0.0]);
    c.mfv(back, gl::COLOR_INDEXES, [3e9, 0.49999997, -0.5, 0.0]);
    c.mfv(gl::LEFT, gl::AMBIENT, [1.0; 4]);
    c.mfv(gl::LEFT, gl::SHININESS, [500.0, 0.0, 0.0, 0.0]);
    c.mfv(front, gl::POSITION, [1.0; 4]);
    c.mfv(front, gl::SPOT_EXPONENT, [1.0, 0.0, 0.0, 0.0]);
    c.mfv(both, gl::FRONT, [1.0, 0.0, 0.0, 0.0]);

    c.miv(front, gl::AMBIENT, [i32::MAX, i32::MIN, 0, 1073741824]);
    c.miv(back, gl::AMBIENT_AND_DIFFUSE, [-1, 1, 123456789, i32::MAX]);
    c.miv(front, gl::SHININESS, [7, 0, 0, 0]);
    c.miv(front, gl::SHININESS, [129, 0, 0, 0]);
    c.miv(both, gl::COLOR_INDEXES, [3, -4, 16777217, 0]);
    c.miv(front, gl::POSITION, [1; 4]);

    let r = set_material_f_like_mesa(&mut c.front, &mut c.back, front, gl::SHININESS, 42.0);
    c.log.step("Materialf FRONT SHININESS 42", r);
    c.get_state("Materialf FRONT SHININESS 42");
    let r = set_material_f_like_mesa(&mut c.front, &mut c.back, front, gl::SHININESS, 200.0);
    c.log.step("Materialf FRONT SHININESS 200", r);
    let r = set_material_i_like_mesa(&mut c.front, &mut c.back, back, gl::SHININESS, 9);
    c.log.step("Materiali BACK SHININESS 9", r);
    c.get_state("Materiali BACK SHININESS 9");
    let r = set_material_f_like_mesa(&mut c.front, &mut c.back, front, gl::EMISSION, 0.5);
    c.log.step("Materialf FRONT EMISSION 0.5", r);
    let mut v = [SENTINEL_F; 4];
    let r = get_material_fv(&c.front, &c.back, front, gl::EMISSION, &mut v);
    c.log.floats("Materialf FRONT EMISSION 0.5 first", &r, &v[..1]);
    let r = set_material_i_like_mesa(&mut c.front, &mut c.back, front, gl::EMISSION, 3);
    c.log.step("Materiali FRONT EMISSION 3", r);
    let r = get_material_fv(&c.front, &c.back, front, gl::EMISSION, &mut v);
    c.log.floats("Materiali FRONT EMISSION 3 first", &r, &v[..1]);
    c.mfv(front, gl::EMISSION, [0.0, 0.0, 0.0, 1.0]);

    c.color_material(front, gl::SHININESS);
    c.color_material(front, gl::COLOR_INDEXES);
    c.color_material(gl::LEFT, gl::AMBIENT);
    c.color_material(front, gl::POSITION);
    c.color_material(back, gl::EMISSION);
    c.color_material(both, gl::SPECULAR);
    c.color_material(front, gl::DIFFUSE);
    c.color_material(both, gl::AMBIENT_AND_DIFFUSE);

    c.color(Vec4::new(0.1, 0.2, 0.3, 0.4));
    c.tracking.enabled = true;
    c.tracking.apply_both(c.current_color, &mut c.front, &mut c.back);
    c.log.step("Enable COLOR_MATERIAL", Ok(()));
    c.get_state("Enable COLOR_MATERIAL");
    c.mfv(front, gl::AMBIENT, [0.6; 4]);
    c.mfv(front, gl::SPECULAR, [0.7; 4]);
    c.mfv(both, gl::AMBIENT_AND_DIFFUSE, [0.8; 4]);
    c.color_material(back, gl::EMISSION);
    c.get_state("ColorMaterial while enabled");
    c.mfv(both, gl::EMISSION, [0.9; 4]);
    c.color(Vec4::new(0.5, 0.25, 0.125, 1.0));
    c.log.step("Color4f while enabled", Ok(()));
    c.get_state("Color4f while enabled");
    c.tracking.enabled = false;
    c.log.step("Disable COLOR_MATERIAL", Ok(()));
    c.color(Vec4::ONE);
    c.get_state("after Disable");
    c.mfv(back, gl::EMISSION, [0.0, 0.1, 0.2, 1.0]);
    assert_same("material_params", &mesa, &c.log.lines);
}

const BASE: [f32; 16] = [0.3, -1.1, 0.7, 0.01, 2.2, 0.4, -0.9, 0.02, -0.6, 1.3, 0.25, -0.03, 4.1, -3.7, 2.9, 1.1];

/// A builder that cannot fail, as a step of [`on_both`].
fn ok(f: impl Fn(&mut Mat4)) -> impl Fn(&mut Mat4) -> GlResult {
    move |m| {
        f(m);
        Ok(())
    }
}

/// Apply `op` to the identity and to BASE, logging as the probe's ON_BOTH does.
fn on_both(log: &mut Log, label: &str, op: impl Fn(&mut Mat4) -> GlResult) {
    for (start, name) in [(Mat4::IDENTITY, "identity"), (Mat4::from_cols_array(&BASE), "base")] {
        let mut m = start;
        let r = op(&mut m);
        log.step(&format!("{label} on {name}"), r);
        log.floats(&format!("{label} on {name}"), &Ok(()), &m.to_cols_array());
    }
}

#[test]
fn matrix_builders_match_mesa_and_glu() {
    let mesa = run_mesa_probe("matrix_builders");
    let mut log = Log::default();
    let lg = &mut log;
    on_both(lg, "Translatef 1.5 -2.25 3.1", ok(|m| post_translate(m, 1.5, -2.25, 3.1)));
    on_both(lg, "Translated 0.1 0.2 0.3", ok(|m| post_translate(m, 0.1f64 as f32, 0.2f64 as f32, 0.3f64 as f32)));
    on_both(lg, "Scalef 2 3 -4", ok(|m| post_scale(m, 2.0, 3.0, -4.0)));
    on_both(lg, "Scalef 0.7 0.7 0.7", ok(|m| post_scale(m, 0.7, 0.7, 0.7)));

    on_both(lg, "Rotatef 30 0 0 1", ok(|m| post_rotate(m, 30.0, 0.0, 0.0, 1.0)));
    on_both(lg, "Rotatef 30 0 0 -2", ok(|m| post_rotate(m, 30.0, 0.0, 0.0, -2.0)));
    on_both(lg, "Rotatef -60 0 1 0", ok(|m| post_rotate(m, -60.0, 0.0, 1.0, 0.0)));
    on_both(lg, "Rotatef 90 1 0 0", ok(|m| post_rotate(m, 90.0, 1.0, 0.0, 0.0)));
    on_both(lg, "Rotatef 45 1 1 1", ok(|m| post_rotate(m, 45.0, 1.0, 1.0, 1.0)));
    on_both(lg, "Rotatef 33.3 0.2 -0.7 1.9", ok(|m| post_rotate(m, 33.3, 0.2, -0.7, 1.9)));
    on_both(lg, "Rotatef 720 0 0 1", ok(|m| post_rotate(m, 720.0, 0.0, 0.0, 1.0)));
    on_both(lg, "Rotatef 0.001 3 4 5", ok(|m| post_rotate(m, 0.001, 3.0, 4.0, 5.0)));
    on_both(lg, "Rotatef 10 0 0 0", ok(|m| post_rotate(m, 10.0, 0.0, 0.0, 0.0)));
    on_both(lg, "Rotatef 10 0.00005 0 0.00005", ok(|m| post_rotate(m, 10.0, 0.00005, 0.0, 0.00005)));
    on_both(lg, "Rotatef 10 0.0001 0 0.0001", ok(|m| post_rotate(m, 10.0, 0.0001, 0.0, 0.0001)));
    on_both(lg, "Rotatef 0 1 2 3", ok(|m| post_rotate(m, 0.0, 1.0, 2.0, 3.0)));
    on_both(
        lg,
        "Rotated 123.456 -1 0.5 0.25",
        ok(|m| post_rotate(m, 123.456f64 as f32, -1.0, 0.5, 0.25)),
    );

    on_both(lg, "Frustum -1 1 -1 1 1 10", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, 1.0, 10.0));
    on_both(lg, "Frustum -0.3 0.7 -0.2 0.5 0.5 100", |m| post_frustum(m, -0.3, 0.7, -0.2, 0.5, 0.5, 100.0));
    on_both(lg, "Frustum 1 -1 1 -1 2 1", |m| post_frustum(m, 1.0, -1.0, 1.0, -1.0, 2.0, 1.0));
    on_both(lg, "Frustum near 0", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, 0.0, 10.0));
    on_both(lg, "Frustum near -1", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, -1.0, 10.0));
    on_both(lg, "Frustum far 0", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, 1.0, 0.0));
    on_both(lg, "Frustum left=right", |m| post_frustum(m, 1.0, 1.0, -1.0, 1.0, 1.0, 10.0));
    on_both(lg, "Frustum bottom=top", |m| post_frustum(m, -1.0, 1.0, 2.0, 2.0, 1.0, 10.0));
    on_both(lg, "Frustum near=far", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, 3.0, 3.0));
    on_both(lg, "Frustum near 1e-50", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, 1e-50, 10.0));
    on_both(lg, "Frustum left=right as floats", |m| post_frustum(m, 1.0, 1.0 + 1e-12, -1.0, 1.0, 1.0, 10.0));
    on_both(lg, "Frustum near=far as floats", |m| post_frustum(m, -1.0, 1.0, -1.0, 1.0, 3.0, 3.0 + 1e-12));

    on_both(lg, "Ortho -1 1 -1 1 -1 1", |m| post_ortho(m, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0));
    on_both(lg, "Ortho 0 640 0 480 -1 1", |m| post_ortho(m, 0.0, 640.0, 0.0, 480.0, -1.0, 1.0));
    on_both(lg, "Ortho -2.5 3.5 -1 7 0.1 50", |m| post_ortho(m, -2.5, 3.5, -1.0, 7.0, 0.1, 50.0));
    on_both(lg, "Ortho near -5 far -10", |m| post_ortho(m, -1.0, 1.0, -1.0, 1.0, -5.0, -10.0));
    on_both(lg, "Ortho left=right", |m| post_ortho(m, 2.0, 2.0, -1.0, 1.0, -1.0, 1.0));
    on_both(lg, "Ortho bottom=top", |m| post_ortho(m, -1.0, 1.0, 0.0, 0.0, -1.0, 1.0));
    on_both(lg, "Ortho near=far", |m| post_ortho(m, -1.0, 1.0, -1.0, 1.0, 1.0, 1.0));
    on_both(lg, "Ortho bottom=top as floats", |m| post_ortho(m, -1.0, 1.0, 0.5, 0.5 + 1e-12, -1.0, 1.0));

    on_both(lg, "gluPerspective 45 4/3 0.1 100", ok(|m| post_perspective(m, 45.0, 4.0 / 3.0, 0.1, 100.0)));
    on_both(lg, "gluPerspective 60 1 1 10", ok(|m| post_perspective(m, 60.0, 1.0, 1.0, 10.0)));
    on_both(lg, "gluPerspective 33.3 1.6 0.01 1000", ok(|m| post_perspective(m, 33.3, 1.6, 0.01, 1000.0)));
    on_both(lg, "gluPerspective near=far", ok(|m| post_perspective(m, 30.0, 1.6, 2.0, 2.0)));
    on_both(lg, "gluPerspective fovy 0", ok(|m| post_perspective(m, 0.0, 1.0, 1.0, 10.0)));
    on_both(lg, "gluPerspective aspect 0", ok(|m| post_perspective(m, 45.0, 0.0, 1.0, 10.0)));

    let d = DVec3::new;
    let look = |e: DVec3, c: DVec3, u: DVec3| move |m: &mut Mat4| -> GlResult {
        post_look_at(m, e, c, u);
        Ok(())
    };
    on_both(lg, "gluLookAt 0 0 5 0 0 0 0 1 0", look(d(0., 0., 5.), d(0., 0., 0.), d(0., 1., 0.)));
    on_both(lg, "gluLookAt 1 2 3 -1 0.5 2 0 0 1", look(d(1., 2., 3.), d(-1., 0.5, 2.), d(0., 0., 1.)));
    on_both(lg, "gluLookAt 3 3 3 0 0 0 0 1 0", look(d(3., 3., 3.), d(0., 0., 0.), d(0., 1., 0.)));
    on_both(
        lg,
        "gluLookAt 0.1 -7.3 2.2 4 5 -6 0.3 0.9 -0.1",
        look(d(0.1, -7.3, 2.2), d(4., 5., -6.), d(0.3, 0.9, -0.1)),
    );
    on_both(lg, "gluLookAt eye=center", look(d(1., 1., 1.), d(1., 1., 1.), d(0., 1., 0.)));
    on_both(lg, "gluLookAt up parallel", look(d(0., 0., 5.), d(0., 0., 0.), d(0., 0., 1.)));

    let mut m = Mat4::IDENTITY;
    post_frustum(&mut m, -0.5, 0.5, -0.375, 0.375, 1.0, 50.0).unwrap();
    post_translate(&mut m, 0.0, 0.0, -6.0);
    post_rotate(&mut m, 20.0, 1.0, 0.0, 0.0);
    post_rotate(&mut m, 35.0, 0.0, 1.0, 0.0);
    post_scale(&mut m, 1.5, 1.5, 1.5);
    log.step("sequence", Ok(()));
    log.floats("sequence", &Ok(()), &m.to_cols_array());

    assert_same("matrix_builders", &mesa, &log.lines);
}

#[test]
fn matrix_stack_limits_match_mesa() {
    let mesa = run_mesa_probe("matrix_stack");
    let mut log = Log::default();
    let mut stacks = [MatrixMode::Modelview, MatrixMode::Projection, MatrixMode::Texture].map(MatrixStack::for_mode);
    let depths = |s: &[MatrixStack; 3]| s.each_ref().map(|s| s.depth() as i32);
    log.ints("max depths", &Ok(()), &stacks.each_ref().map(|s| s.max_depth() as i32));
    log.ints("initial depths", &Ok(()), &depths(&stacks));
    for (k, (name, pushes)) in [("modelview", 33), ("projection", 33), ("texture", 11)].into_iter().enumerate() {
        for n in 1..=pushes {
            let r = stacks[k].push();
            log.step(&format!("{name} push {n}"), r);
        }
        log.ints(name, &Ok(()), &depths(&stacks));
        for n in 1..=pushes {
            let r = stacks[k].pop();
            log.step(&format!("{name} pop {n}"), r);
        }
        log.ints(name, &Ok(()), &depths(&stacks));
    }
    let mv = &mut stacks[0];
    mv.load(Mat4::IDENTITY);
    mv.translate(1.0, 2.0, 3.0);
    mv.push().unwrap();
    mv.rotate(30.0, 0.0, 1.0, 0.0);
    mv.pop().unwrap();
    log.floats("after push rotate pop", &Ok(()), &mv.top().to_cols_array());
    assert_same("matrix_stack", &mesa, &log.lines);
}
