//! The scene file format: plain serde types that mirror the GL calls they stand for.
//!
//! Every GL parameter a scene leaves out keeps its GL default (Table 2.10), so
//! `Option` means "not set, GL default". Colours take 3 (alpha 1) or 4 components.
//! Nothing here touches the renderer: `load` parses and validates a file, the
//! `render` module turns a scene into GL calls.

mod color;
mod load;
mod material_spec;
mod validate;

pub use color::Rgba;
pub use load::{load_scene, parse_scene, SceneError, SceneSource};
pub use material_spec::{MaterialSpec, MaterialValues};
pub(crate) use validate::object_label;
pub use validate::{check_size, known_material_names, validate, MAX_FRAMES, MAX_LIGHTS, MAX_PIXELS, MAX_SIDE};

use serde::{Deserialize, Serialize};
use toml::Spanned;

fn yes() -> bool {
    true
}
fn is_true(b: &bool) -> bool {
    *b
}
fn is_default<T: Default + PartialEq>(v: &T) -> bool {
    *v == T::default()
}

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    #[serde(default)]
    pub image: Image,
    #[serde(default, skip_serializing_if = "is_default")]
    pub camera: Camera,
    /// glEnable(GL_NORMALIZE) for every object (on by default: scaled objects need it).
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub normalize: bool,
    #[serde(default, skip_serializing_if = "is_default")]
    pub light_model: LightModelSpec,
    #[serde(default, skip_serializing_if = "is_default")]
    pub animation: AnimationSettings,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lights: Vec<LightSpec>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub objects: Vec<ObjectSpec>,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            image: Image::default(),
            camera: Camera::default(),
            normalize: true,
            light_model: LightModelSpec::default(),
            animation: AnimationSettings::default(),
            lights: Vec::new(),
            objects: Vec::new(),
        }
    }
}

/// Output size and glClearColor. The default clear colour is opaque black
/// (GL's is (0,0,0,0), which would make the PNG background transparent).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Image {
    #[serde(default = "Image::default_side")]
    pub width: u32,
    #[serde(default = "Image::default_side")]
    pub height: u32,
    #[serde(default = "Image::default_clear")]
    pub clear_color: Rgba,
}

impl Image {
    fn default_side() -> u32 {
        400
    }
    fn default_clear() -> Rgba {
        Rgba([0.0, 0.0, 0.0, 1.0])
    }
}

impl Default for Image {
    fn default() -> Self {
        Image { width: Image::default_side(), height: Image::default_side(), clear_color: Image::default_clear() }
    }
}

/// The viewing transform (gluLookAt, when `eye` is given; otherwise the modelview starts
/// as the identity, eye at the origin looking down −z) and the projection
/// (gluPerspective or glOrtho; neither: the identity, GL's default).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eye: Option<[f32; 3]>,
    /// Default (0,0,0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<[f32; 3]>,
    /// Default (0,1,0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub up: Option<[f32; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub perspective: Option<Perspective>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ortho: Option<Ortho>,
}

/// gluPerspective(fovy, aspect, near, far); aspect defaults to width/height.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Perspective {
    pub fovy: f32,
    pub near: f32,
    pub far: f32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aspect: Option<f32>,
}

/// glOrtho(left, right, bottom, top, near, far). Leave `top` out to follow the image's
/// aspect: top = bottom + (right − left)·height/width (the Red Book's reshape rule).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ortho {
    pub left: f32,
    pub right: f32,
    pub bottom: f32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub top: Option<f32>,
    pub near: f32,
    pub far: f32,
}

/// glLightModel: all four parameters.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightModelSpec {
    /// GL_LIGHT_MODEL_AMBIENT, default (0.2, 0.2, 0.2, 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ambient: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub local_viewer: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub two_side: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color_control: Option<ColorControlName>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ColorControlName {
    SingleColor,
    SeparateSpecularColor,
}

/// Defaults for `glimmer animate`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnimationSettings {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frames: Option<u32>,
    /// Frames per second (default 25); frame i is rendered at time i/fps seconds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fps: Option<f32>,
}

/// One light source. Each glLight parameter is under its GL name; left out, it keeps its
/// GL default, which differs between LIGHT0 (white diffuse and specular) and the others.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightSpec {
    /// Which GL light (0..8); default: its place in the list.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub index: Option<u32>,
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub enabled: bool,
    /// Which modelview is current when the position and spot direction are set:
    /// "camera" (the identity: a headlight that moves with the eye), "world" (after the
    /// camera's look-at; the default) or an object's name (after that object's transform
    /// and animation too).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attached: Option<Spanned<String>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ambient: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diffuse: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub specular: Option<Rgba>,
    /// w = 0: directional (towards the light), w ≠ 0: positional.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f32; 4]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spot_direction: Option<[f32; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spot_exponent: Option<f32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spot_cutoff: Option<f32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constant_attenuation: Option<f32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub linear_attenuation: Option<f32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quadratic_attenuation: Option<f32>,
    /// Motion over time, multiplied onto the attachment's modelview before the position
    /// and spot direction are set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub animate: Option<Motion>,
}

impl LightSpec {
    /// A light with every parameter at its GL default, attached to the world.
    pub fn new() -> LightSpec {
        LightSpec {
            index: None,
            enabled: true,
            attached: None,
            ambient: None,
            diffuse: None,
            specular: None,
            position: None,
            spot_direction: None,
            spot_exponent: None,
            spot_cutoff: None,
            constant_attenuation: None,
            linear_attenuation: None,
            quadratic_attenuation: None,
            animate: None,
        }
    }

    pub fn attachment(&self) -> Attachment<'_> {
        match self.attached.as_ref().map(|s| s.get_ref().as_str()) {
            None | Some("world") => Attachment::World,
            Some("camera") => Attachment::Camera,
            Some(name) => Attachment::Object(name),
        }
    }
}

impl Default for LightSpec {
    fn default() -> Self {
        LightSpec::new()
    }
}

/// What a light's position is relative to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attachment<'a> {
    Camera,
    World,
    Object(&'a str),
}

/// The built-in shapes and OBJ files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    Teapot,
    Sphere,
    Torus,
    Cone,
    Cube,
    Cylinder,
    Plane,
    Icosahedron,
    Obj,
}

impl ShapeKind {
    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Teapot => "teapot",
            ShapeKind::Sphere => "sphere",
            ShapeKind::Torus => "torus",
            ShapeKind::Cone => "cone",
            ShapeKind::Cube => "cube",
            ShapeKind::Cylinder => "cylinder",
            ShapeKind::Plane => "plane",
            ShapeKind::Icosahedron => "icosahedron",
            ShapeKind::Obj => "obj",
        }
    }
}

/// One object: a shape, its transform, its materials and its GL state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub shape: ShapeKind,
    // Shape parameters (GLUT's names; which ones apply depends on the shape, see
    // `validate`; defaults in `shapes`).
    /// teapot, cube (edge), plane (side).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<f32>,
    /// sphere, cylinder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f32>,
    /// sphere, cone, cylinder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slices: Option<u32>,
    /// sphere, cone, cylinder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stacks: Option<u32>,
    /// torus: tube radius.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_radius: Option<f32>,
    /// torus: radius of the tube's centre line.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_radius: Option<f32>,
    /// torus.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sides: Option<u32>,
    /// torus.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rings: Option<u32>,
    /// cone: base radius.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<f32>,
    /// cone, cylinder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f32>,
    /// plane.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subdivisions: Option<u32>,
    /// obj: the file, relative to the scene file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<Spanned<String>>,
    #[serde(default, skip_serializing_if = "is_default")]
    pub transform: Transform,
    /// Material of the front face, and of the back face too unless `back_material` is
    /// given: a preset name ("ruby") or a table of values (optionally on top of a preset).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<Spanned<MaterialSpec>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub back_material: Option<Spanned<MaterialSpec>>,
    /// The current colour (glColor): what COLOR_MATERIAL copies, and the colour of an unlit object.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color_material: Option<ColorMaterialSpec>,
    /// GL_LIGHTING for this object (default true).
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub lit: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shade: Option<ShadeName>,
    /// LIGHT_MODEL_TWO_SIDE for this object (default: the scene's light model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub two_sided: Option<bool>,
    /// LIGHT_MODEL_LOCAL_VIEWER for this object (default: the scene's light model), to put
    /// both settings side by side in one image.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub local_viewer: Option<bool>,
    /// LIGHT_MODEL_COLOR_CONTROL for this object (default: the scene's light model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color_control: Option<ColorControlName>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cull: Option<CullName>,
    /// glFrontFace; default: the shape's own (clockwise for the teapot, as GLUT's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub front_face: Option<FrontFaceName>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub animate: Option<Motion>,
}

impl ObjectSpec {
    pub fn new(shape: ShapeKind) -> ObjectSpec {
        ObjectSpec {
            name: None,
            shape,
            size: None,
            radius: None,
            slices: None,
            stacks: None,
            inner_radius: None,
            outer_radius: None,
            sides: None,
            rings: None,
            base: None,
            height: None,
            subdivisions: None,
            path: None,
            transform: Transform::default(),
            material: None,
            back_material: None,
            color: None,
            color_material: None,
            lit: true,
            shade: None,
            two_sided: None,
            local_viewer: None,
            color_control: None,
            cull: None,
            front_face: None,
            animate: None,
        }
    }
}

/// glTranslate, then glRotate(angle, x, y, z), then glScale — in that GL call order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transform {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translate: Option<[f32; 3]>,
    /// [angle in degrees, x, y, z]
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<[f32; 4]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<[f32; 3]>,
}

/// glColorMaterial(face, mode) + glEnable(GL_COLOR_MATERIAL); the tracked colour is the object's `color`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColorMaterialSpec {
    #[serde(default = "FaceName::front_and_back")]
    pub face: FaceName,
    #[serde(default = "ColorMaterialModeName::ambient_and_diffuse")]
    pub mode: ColorMaterialModeName,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FaceName {
    Front,
    Back,
    FrontAndBack,
}

impl FaceName {
    fn front_and_back() -> FaceName {
        FaceName::FrontAndBack
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ColorMaterialModeName {
    Emission,
    Ambient,
    Diffuse,
    Specular,
    AmbientAndDiffuse,
}

impl ColorMaterialModeName {
    fn ambient_and_diffuse() -> ColorMaterialModeName {
        ColorMaterialModeName::AmbientAndDiffuse
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShadeName {
    Flat,
    Smooth,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CullName {
    None,
    Front,
    Back,
    FrontAndBack,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrontFaceName {
    Ccw,
    Cw,
}

/// Motion over time t (seconds). The matrix is keyframes · orbit · rotate, each part the
/// identity when absent (see `animation::motion_matrix`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motion {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orbit: Option<Orbit>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<Spin>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub keyframes: Vec<Keyframe>,
}

/// A circle of `radius` around `center` in the plane perpendicular to `axis`, once per
/// `period` seconds (counter-clockwise about `axis`), starting `phase` degrees along.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Orbit {
    #[serde(default)]
    pub center: [f32; 3],
    #[serde(default)]
    pub radius: f32,
    #[serde(default = "Orbit::default_axis")]
    pub axis: [f32; 3],
    pub period: f32,
    #[serde(default)]
    pub phase: f32,
}

impl Orbit {
    fn default_axis() -> [f32; 3] {
        [0.0, 1.0, 0.0]
    }
}

/// Spinning in place: glRotate(degrees_per_second·t, axis).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spin {
    #[serde(default = "Orbit::default_axis")]
    pub axis: [f32; 3],
    pub degrees_per_second: f32,
}

/// A pose at time `t`; between keyframes every component is interpolated linearly, before
/// the first and after the last the nearest keyframe holds. Left-out parts are the identity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Keyframe {
    pub t: f32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translate: Option<[f32; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<[f32; 4]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<[f32; 3]>,
}
