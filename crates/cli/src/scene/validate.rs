//! Checks a parsed scene against GL's value ranges and the format's own rules, before any
//! rendering (or allocation) happens. Every problem is reported, each on its own line.

use std::collections::HashSet;
use std::ops::Range;

use toml::Spanned;

use super::load::{SceneError, SceneSource};
use super::{Camera, LightSpec, MaterialSpec, Motion, ObjectSpec, Scene, ShapeKind, Transform};
use crate::shapes::MAX_TESSELLATION;

/// Largest accepted image side (GL_MAX_VIEWPORT_DIMS as Mesa llvmpipe reports it).
pub const MAX_SIDE: u32 = 16384;
/// Largest accepted pixel count (64 Mpx: 512 MiB of colour and depth).
pub const MAX_PIXELS: u64 = 64 * 1024 * 1024;
/// Largest frame count for an animation.
pub const MAX_FRAMES: u32 = 100_000;
/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// An image size is acceptable: each side in 1..=MAX_SIDE and at most MAX_PIXELS pixels.
pub fn check_size(width: u32, height: u32) -> Result<(), String> {
    if width == 0 || height == 0 {
        return Err(format!("image size {width}x{height}: width and height must both be at least 1"));
    }
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(format!("image size {width}x{height} is too large: each side must be at most {MAX_SIDE}"));
    }
    if width as u64 * height as u64 > MAX_PIXELS {
        return Err(format!("image size {width}x{height} is too large: at most {MAX_PIXELS} pixels (64 Mpx)"));
    }
    Ok(())
}

struct Checker<'a> {
    source: Option<&'a SceneSource>,
    problems: Vec<String>,
}

impl Checker<'_> {
    fn prefix(&self) -> String {
        self.source.map_or(String::from("scene"), |s| s.path.display().to_string())
    }

    fn fail(&mut self, what: &str, message: impl AsRef<str>) {
        self.problems.push(format!("{}: {what}: {}", self.prefix(), message.as_ref()));
    }

    fn fail_at(&mut self, span: Range<usize>, what: &str, message: impl AsRef<str>) {
        let loc = match self.source {
            Some(s) => s.location(span),
            None => self.prefix(),
        };
        self.problems.push(format!("{loc}: {what}: {}", message.as_ref()));
    }

    fn finite(&mut self, what: &str, values: &[f32]) -> bool {
        if values.iter().all(|v| v.is_finite()) {
            true
        } else {
            self.fail(what, "values must be finite numbers (no nan or inf)");
            false
        }
    }

    fn range(&mut self, what: &str, v: Option<f32>, lo: f32, hi: f32) {
        if let Some(v) = v
            && !(lo..=hi).contains(&v) {
                self.fail(what, format!("{v} is out of range: must be in [{lo}, {hi}]"));
            }
    }
}

/// Check everything that can be checked without loading OBJ files.
pub fn validate(scene: &Scene, source: Option<&SceneSource>) -> Result<(), SceneError> {
    let mut c = Checker { source, problems: Vec::new() };
    if let Err(e) = check_size(scene.image.width, scene.image.height) {
        c.fail("image", e);
    }
    c.finite("image.clear_color", &scene.image.clear_color.0);
    check_camera(&mut c, &scene.camera);
    if let Some(a) = scene.light_model.ambient {
        c.finite("light_model.ambient", &a.0);
    }
    if let Some(fps) = scene.animation.fps
        && !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
            c.fail("animation.fps", format!("{fps} must be in (0, 1000]"));
        }
    if let Some(frames) = scene.animation.frames
        && (frames == 0 || frames > MAX_FRAMES) {
            c.fail("animation.frames", format!("{frames} must be in 1..={MAX_FRAMES}"));
        }

    let mut names = HashSet::new();
    for (i, o) in scene.objects.iter().enumerate() {
        let what = object_label(i, o);
        if let Some(name) = &o.name {
            if name == "camera" || name == "world" {
                c.fail(&what, "\"camera\" and \"world\" are reserved for light attachments; choose another name");
            } else if !names.insert(name.as_str()) {
                c.fail(&what, "two objects have this name; names must be unique");
            }
        }
        check_object(&mut c, &what, o);
    }

    if scene.lights.len() > MAX_LIGHTS {
        c.fail("lights", format!("{} lights given; GL has 8 (GL_MAX_LIGHTS)", scene.lights.len()));
    }
    let mut used = HashSet::new();
    for (i, l) in scene.lights.iter().enumerate() {
        let what = format!("lights[{i}]");
        let index = l.index.unwrap_or(i as u32);
        if index >= 8 {
            c.fail(&what, format!("index {index}: GL has lights 0..7"));
        } else if !used.insert(index) {
            c.fail(&what, format!("light {index} is given twice (set `index` to choose another)"));
        }
        check_light(&mut c, &what, l, &names);
    }

    if c.problems.is_empty() { Ok(()) } else { Err(SceneError(c.problems.join("\n"))) }
}

pub(crate) fn object_label(i: usize, o: &ObjectSpec) -> String {
    match &o.name {
        Some(n) => format!("objects[{i}] ({n:?})"),
        None => format!("objects[{i}] ({})", o.shape.name()),
    }
}

fn check_camera(c: &mut Checker, cam: &Camera) {
    if cam.perspective.is_some() && cam.ortho.is_some() {
        c.fail("camera", "give either `perspective` or `ortho`, not both");
    }
    if let Some(p) = &cam.perspective
        && c.finite("camera.perspective", &[p.fovy, p.near, p.far, p.aspect.unwrap_or(1.0)]) {
            if !(p.fovy > 0.0 && p.fovy < 180.0) {
                c.fail("camera.perspective.fovy", format!("{} must be in (0, 180) degrees", p.fovy));
            }
            if !(p.near > 0.0 && p.far > p.near) {
                c.fail("camera.perspective", format!("need 0 < near < far (near {}, far {})", p.near, p.far));
            }
            if p.aspect.is_some_and(|a| a <= 0.0) {
                c.fail("camera.perspective.aspect", "must be positive");
            }
        }
    if let Some(o) = &cam.ortho
        && c.finite("camera.ortho", &[o.left, o.right, o.bottom, o.top.unwrap_or(1.0), o.near, o.far])
            && (o.left == o.right || o.near == o.far || o.top == Some(o.bottom)) {
                c.fail("camera.ortho", "left = right, bottom = top or near = far (GL_INVALID_VALUE)");
            }
    let eye = cam.eye;
    if eye.is_none() && (cam.center.is_some() || cam.up.is_some()) {
        c.fail("camera", "`center` and `up` need `eye` (the look-at is used only when `eye` is given)");
    }
    if let Some(eye) = eye {
        let center = cam.center.unwrap_or([0.0; 3]);
        let up = cam.up.unwrap_or([0.0, 1.0, 0.0]);
        if c.finite("camera", &[eye, center, up].concat()) {
            let f = glimmer::Vec3::from(center) - glimmer::Vec3::from(eye);
            if f.length() == 0.0 {
                c.fail("camera", "eye and center are the same point");
            } else if f.cross(glimmer::Vec3::from(up)).length() == 0.0 {
                c.fail("camera.up", "is parallel to the viewing direction");
            }
        }
    }
}

fn check_light(c: &mut Checker, what: &str, l: &LightSpec, names: &HashSet<&str>) {
    for (field, v) in [("ambient", l.ambient), ("diffuse", l.diffuse), ("specular", l.specular)] {
        if let Some(v) = v {
            c.finite(&format!("{what}.{field}"), &v.0);
        }
    }
    if let Some(p) = l.position {
        c.finite(&format!("{what}.position"), &p);
    }
    if let Some(d) = l.spot_direction {
        c.finite(&format!("{what}.spot_direction"), &d);
    }
    c.range(&format!("{what}.spot_exponent"), l.spot_exponent, 0.0, 128.0);
    if let Some(cut) = l.spot_cutoff
        && !((0.0..=90.0).contains(&cut) || cut == 180.0) {
            c.fail(&format!("{what}.spot_cutoff"), format!("{cut} must be in [0, 90] or exactly 180"));
        }
    for (field, v) in [
        ("constant_attenuation", l.constant_attenuation),
        ("linear_attenuation", l.linear_attenuation),
        ("quadratic_attenuation", l.quadratic_attenuation),
    ] {
        c.range(&format!("{what}.{field}"), v, 0.0, f32::MAX);
    }
    if let Some(a) = &l.attached {
        let name = a.get_ref().as_str();
        if name != "camera" && name != "world" && !names.contains(name) {
            let mut known: Vec<&str> = names.iter().copied().collect();
            known.sort_unstable();
            let list = if known.is_empty() { String::from("(no object has a name)") } else { known.join(", ") };
            c.fail_at(
                a.span(),
                &format!("{what}.attached"),
                format!("{name:?} is neither \"camera\", \"world\" nor an object name; named objects: {list}"),
            );
        }
    }
    if let Some(m) = &l.animate {
        check_motion(c, &format!("{what}.animate"), m);
    }
}

/// The shape parameters each shape takes.
fn allowed_params(shape: ShapeKind) -> &'static [&'static str] {
    match shape {
        ShapeKind::Teapot | ShapeKind::Cube => &["size"],
        ShapeKind::Sphere => &["radius", "slices", "stacks"],
        ShapeKind::Torus => &["inner_radius", "outer_radius", "sides", "rings"],
        ShapeKind::Cone => &["base", "height", "slices", "stacks"],
        ShapeKind::Cylinder => &["radius", "height", "slices", "stacks"],
        ShapeKind::Plane => &["size", "subdivisions"],
        ShapeKind::Icosahedron => &[],
        ShapeKind::Obj => &["path"],
    }
}

fn check_object(c: &mut Checker, what: &str, o: &ObjectSpec) {
    let floats = [
        ("size", o.size),
        ("radius", o.radius),
        ("inner_radius", o.inner_radius),
        ("outer_radius", o.outer_radius),
        ("base", o.base),
        ("height", o.height),
    ];
    let counts = [
        ("slices", o.slices),
        ("stacks", o.stacks),
        ("sides", o.sides),
        ("rings", o.rings),
        ("subdivisions", o.subdivisions),
    ];
    let allowed = allowed_params(o.shape);
    let given = floats
        .iter()
        .filter(|(_, v)| v.is_some())
        .map(|(n, _)| *n)
        .chain(counts.iter().filter(|(_, v)| v.is_some()).map(|(n, _)| *n))
        .chain(o.path.as_ref().map(|_| "path"));
    for name in given {
        if !allowed.contains(&name) {
            let takes = if allowed.is_empty() { String::from("no parameters (use transform.scale)") } else { allowed.join(", ") };
            c.fail(what, format!("a {} does not take `{name}`; it takes {takes}", o.shape.name()));
        }
    }
    for (name, v) in floats {
        if let Some(v) = v
            && !(v.is_finite() && v > 0.0) {
                c.fail(&format!("{what}.{name}"), format!("{v} must be a positive number"));
            }
    }
    for (name, v) in counts {
        if let Some(v) = v
            && (v == 0 || v > MAX_TESSELLATION) {
                c.fail(&format!("{what}.{name}"), format!("{v} must be in 1..={MAX_TESSELLATION}"));
            }
    }
    if o.shape == ShapeKind::Obj && o.path.is_none() {
        c.fail(what, "an obj shape needs `path` (the OBJ file, relative to the scene file)");
    }
    check_transform(c, &format!("{what}.transform"), &o.transform);
    for (field, m) in [("material", &o.material), ("back_material", &o.back_material)] {
        if let Some(m) = m {
            check_material(c, &format!("{what}.{field}"), m);
        }
    }
    if let Some(col) = o.color {
        c.finite(&format!("{what}.color"), &col.0);
    }
    if let Some(m) = &o.animate {
        check_motion(c, &format!("{what}.animate"), m);
    }
}

fn check_transform(c: &mut Checker, what: &str, t: &Transform) {
    let mut all = Vec::new();
    all.extend(t.translate.unwrap_or_default());
    all.extend(t.rotate.unwrap_or_default());
    all.extend(t.scale.unwrap_or([1.0; 3]));
    c.finite(what, &all);
}

/// Names of all built-in materials, for error messages.
pub fn known_material_names() -> String {
    glimmer_mesh::all_materials().map(|m| m.name).collect::<Vec<_>>().join(", ")
}

fn check_material(c: &mut Checker, what: &str, m: &Spanned<MaterialSpec>) {
    if let Some(name) = m.get_ref().preset_name()
        && glimmer_mesh::find_material(name).is_none() {
            c.fail_at(
                m.span(),
                what,
                format!("unknown material {name:?}; known materials: {}", known_material_names()),
            );
        }
    if let MaterialSpec::Values(v) = m.get_ref() {
        for (field, col) in [("ambient", v.ambient), ("diffuse", v.diffuse), ("specular", v.specular), ("emission", v.emission)] {
            if let Some(col) = col {
                c.finite(&format!("{what}.{field}"), &col.0);
            }
        }
        c.range(&format!("{what}.shininess"), v.shininess, 0.0, 128.0);
    }
}

fn check_motion(c: &mut Checker, what: &str, m: &Motion) {
    if let Some(o) = &m.orbit
        && c.finite(&format!("{what}.orbit"), &[o.center.as_slice(), &o.axis, &[o.radius, o.period, o.phase]].concat()) {
            if o.period <= 0.0 {
                c.fail(&format!("{what}.orbit.period"), "must be positive (seconds per revolution)");
            }
            if glimmer::Vec3::from(o.axis).length() == 0.0 {
                c.fail(&format!("{what}.orbit.axis"), "must not be zero");
            }
        }
    if let Some(s) = &m.rotate
        && c.finite(&format!("{what}.rotate"), &[s.axis.as_slice(), &[s.degrees_per_second]].concat())
            && glimmer::Vec3::from(s.axis).length() == 0.0
        {
            c.fail(&format!("{what}.rotate.axis"), "must not be zero");
        }
    let mut last = f32::NEG_INFINITY;
    for (i, k) in m.keyframes.iter().enumerate() {
        let kw = format!("{what}.keyframes[{i}]");
        let mut all = vec![k.t];
        all.extend(k.translate.unwrap_or_default());
        all.extend(k.rotate.unwrap_or_default());
        all.extend(k.scale.unwrap_or([1.0; 3]));
        if c.finite(&kw, &all) {
            if k.t <= last {
                c.fail(&kw, "keyframe times must increase");
            }
            last = k.t;
        }
    }
}
