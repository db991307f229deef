//! Every GL call that a display list can hold (§5.4), as a value.
//!
//! The context executes all such calls through [`Command`], whether they come from the
//! application or from glCallList, so a compiled list behaves exactly like the calls it holds.

use std::sync::Arc;

use glimmer_state::{GlError, Mat4, Vec3, Vec4};

/// The parameters of a glLight/glMaterial/glLightModel call, padded with zeros to four
/// values (as Mesa pads the scalar calls).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<T> {
    pub values: [T; 4],
}

impl<T: Copy + Default> Params<T> {
    /// The first (at most four) values of `v`, then zeros.
    pub fn from_slice(v: &[T]) -> Self {
        let mut values = [T::default(); 4];
        let len = v.len().min(4);
        values[..len].copy_from_slice(&v[..len]);
        Params { values }
    }
}

/// Vertex data already fetched from client arrays (glDrawArrays / glDrawElements in a list,
/// or at execution time). Missing attributes take the current value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ArrayData {
    pub positions: Vec<Vec4>,
    pub normals: Option<Vec<Vec3>>,
    pub colors: Option<Vec<Vec4>>,
    pub edge_flags: Option<Vec<bool>>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Begin(u32),
    End,
    Vertex(Vec4),
    Normal(Vec3),
    Color(Vec4),
    /// glSecondaryColor (GL 1.4): alpha 1, except from glArrayElement of a 4-component array.
    SecondaryColor(Vec4),
    /// glTexCoord (unit 0) / glMultiTexCoord: `unit` < MAX_TEXTURE_COORD_UNITS.
    TexCoord { unit: u8, coords: Vec4 },
    ActiveTexture(u32),
    Index(f32),
    EdgeFlag(bool),
    Materialfv { face: u32, pname: u32, params: Params<f32> },
    Materialiv { face: u32, pname: u32, params: Params<i32> },
    Lightfv { light: u32, pname: u32, params: Params<f32> },
    Lightiv { light: u32, pname: u32, params: Params<i32> },
    LightModelfv { pname: u32, params: Params<f32> },
    LightModeliv { pname: u32, params: Params<i32> },
    ColorMaterial { face: u32, mode: u32 },
    ShadeModel(u32),
    FrontFace(u32),
    CullFace(u32),
    PolygonMode { face: u32, mode: u32 },
    Enable(u32),
    Disable(u32),
    MatrixMode(u32),
    LoadIdentity,
    LoadMatrix(Mat4),
    MultMatrix(Mat4),
    Translate(Vec3),
    Rotate { angle: f32, axis: Vec3 },
    Scale(Vec3),
    Frustum([f64; 6]),
    Ortho([f64; 6]),
    PushMatrix,
    PopMatrix,
    Viewport { x: i32, y: i32, width: i32, height: i32 },
    Scissor { x: i32, y: i32, width: i32, height: i32 },
    /// glClipPlane: `plane` as given (validated when executed), the equation already converted
    /// to float (as Mesa stores it, in the call and in display lists).
    ClipPlane { plane: u32, equation: Vec4 },
    DepthRange { near: f64, far: f64 },
    Clear(u32),
    ClearColor(Vec4),
    ClearDepth(f64),
    ClearIndex(f32),
    DepthFunc(u32),
    DepthMask(bool),
    /// glBlendFunc (both pairs the same) and glBlendFuncSeparate: [src, dst] factors.
    BlendFunc { rgb: [u32; 2], alpha: [u32; 2] },
    /// glBlendEquation (both the same) and glBlendEquationSeparate.
    BlendEquation { rgb: u32, alpha: u32 },
    BlendColor(Vec4),
    AlphaFunc { func: u32, reference: f32 },
    Fogfv { pname: u32, params: Params<f32> },
    Fogiv { pname: u32, params: Params<i32> },
    ColorMask([bool; 4]),
    DrawBuffer(u32),
    ReadBuffer(u32),
    Hint { target: u32, mode: u32 },
    PointSize(f32),
    LineWidth(f32),
    /// glLineStipple: the factor as given (clamped when executed), the pattern.
    LineStipple { factor: i32, pattern: u16 },
    PolygonOffset { factor: f32, units: f32 },
    PushAttrib(u32),
    PopAttrib,
    CallList(u32),
    ListBase(u32),
    /// glDrawArrays / glDrawElements with the array contents captured; `indices` None = in order
    /// (a Vec behind the Arc: moved in without a copy, and its buffer reused by the next draw).
    /// `secondary_colors`: the secondary colour array's values, if it is enabled (GL 1.4).
    DrawArrays { mode: u32, data: Arc<ArrayData>, secondary_colors: Option<Arc<[Vec4]>>, indices: Option<Arc<Vec<u32>>> },
    Rect { x1: f32, y1: f32, x2: f32, y2: f32 },
    /// glRasterPos: object coordinates.
    RasterPos(Vec4),
    /// glWindowPos: window coordinates (x, y, z, w).
    WindowPos(Vec4),
    /// glBitmap, its image unpacked when the call was made (in a list: when compiled).
    Bitmap(Arc<crate::raster_pos::Bitmap>),
    /// glPolygonStipple, in the rasterizer's form.
    PolygonStipple(Arc<[u32; 32]>),
    /// An error found while compiling a call into a display list, raised each time the list
    /// is called (Mesa llvmpipe stores draw-call errors this way instead of raising them).
    Error(GlError),
}

impl Command {
    /// §2.6.3: the only commands allowed between Begin and End.
    pub fn allowed_inside_begin_end(&self) -> bool {
        matches!(
            self,
            Command::Vertex(_)
                | Command::Normal(_)
                | Command::Color(_)
                | Command::SecondaryColor(_)
                | Command::TexCoord { .. }
                | Command::Index(_)
                | Command::EdgeFlag(_)
                | Command::Materialfv { .. }
                | Command::Materialiv { .. }
                | Command::CallList(_)
                | Command::Error(_)
                | Command::End
        )
    }
}
