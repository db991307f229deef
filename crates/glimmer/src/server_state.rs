//! All server-side state of a context, grouped as glPushAttrib groups it (Table 6.x).
//!
//! Each group is a plain value, so glPushAttrib is a copy and glPopAttrib an assignment.

use glam::Vec3A;
use glimmer_state::{
    BlendEquation, BlendFactor, DepthFunc, Face, FrontFace, LightingState, MatrixMode, PolygonMode, ShadeModel, UserClipPlanes, Vec4,
};

/// CURRENT_BIT: the current vertex attributes (§2.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub secondary_color: Vec4,
    /// In a 16-byte vector: glNormal3f stores it in one store that glVertex's load of it
    /// (an immediate-mode vertex takes the current normal) is forwarded from. As a plain Vec3,
    /// glNormal3f stored x, y and z one by one and the vertex's 8-byte load of x and y could
    /// not be forwarded from two stores (a stall per vertex: a third of glVertex's samples).
    pub normal: Vec3A,
    pub index: f32,
    pub edge_flag: bool,
    /// The current texture coordinates of each unit (see `texture_units`).
    pub tex_coords: [Vec4; crate::texture_units::MAX_TEXTURE_COORD_UNITS],
}

impl Default for CurrentAttribs {
    /// §2.7: colour (1,1,1,1), normal (0,0,1), index 1, edge flag TRUE, texture coordinates (0,0,0,1).
    fn default() -> Self {
        CurrentAttribs {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3A::Z,
            index: 1.0,
            edge_flag: true,
            tex_coords: [Vec4::W; crate::texture_units::MAX_TEXTURE_COORD_UNITS],
        }
    }
}

/// LIGHTING_BIT: everything lighting reads, plus the shade model (SMOOTH initially).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightingGroup {
    pub lighting: LightingState,
    pub shade_model: ShadeModel,
}

impl Default for LightingGroup {
    fn default() -> Self {
        LightingGroup { lighting: LightingState::default(), shade_model: ShadeModel::Smooth }
    }
}

/// POLYGON_BIT.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonGroup {
    pub cull_enabled: bool,
    pub cull_face: Face,
    pub front_face: FrontFace,
    /// Front and back polygon modes.
    pub mode: [PolygonMode; 2],
    /// glPolygonOffset's factor and units (§3.5.5); the three offset enables are among the
    /// inert capabilities' bits (`MiscEnables::inert`), GL_POLYGON_OFFSET_FILL read by the
    /// pipeline.
    pub offset_factor: f32,
    pub offset_units: f32,
}

impl Default for PolygonGroup {
    fn default() -> Self {
        PolygonGroup {
            cull_enabled: false,
            cull_face: Face::Back,
            front_face: FrontFace::Ccw,
            mode: [PolygonMode::Fill; 2],
            offset_factor: 0.0,
            offset_units: 0.0,
        }
    }
}

/// TRANSFORM_BIT (matrix mode, the normal enables, and the user clip planes with their
/// enables, §6.1.14 / Table 6.8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransformGroup {
    pub matrix_mode: MatrixMode,
    pub normalize: bool,
    pub rescale_normal: bool,
    /// glClipPlane's equations in eye coordinates and the GL_CLIP_PLANEi enables.
    pub clip_planes: UserClipPlanes,
}

impl Default for TransformGroup {
    fn default() -> Self {
        TransformGroup {
            matrix_mode: MatrixMode::Modelview,
            normalize: false,
            rescale_normal: false,
            clip_planes: UserClipPlanes::NONE,
        }
    }
}

/// VIEWPORT_BIT: glViewport and glDepthRange.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportGroup {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
}

/// DEPTH_BUFFER_BIT.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthGroup {
    pub test_enabled: bool,
    pub func: DepthFunc,
    pub write_mask: bool,
    pub clear_depth: f64,
}

impl Default for DepthGroup {
    fn default() -> Self {
        DepthGroup { test_enabled: false, func: DepthFunc::Less, write_mask: true, clear_depth: 1.0 }
    }
}

/// COLOR_BUFFER_BIT.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorBufferGroup {
    pub blend_enabled: bool,
    /// glBlendFunc's factors for RGB (GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB) ...
    pub blend_src: BlendFactor,
    pub blend_dst: BlendFactor,
    /// ... and for alpha (glBlendFuncSeparate sets them apart).
    pub blend_src_alpha: BlendFactor,
    pub blend_dst_alpha: BlendFactor,
    /// glBlendEquationSeparate's [RGB, alpha] equations (initially FUNC_ADD).
    pub blend_equation: [BlendEquation; 2],
    /// glBlendColor, clamped to \[0, 1\] (as Mesa returns it; initially 0).
    pub blend_color: Vec4,
    /// glAlphaFunc's function (initially ALWAYS) and reference value, clamped to \[0, 1\]
    /// (the enable is GL_ALPHA_TEST's inert-capability bit, saved with this group too).
    pub alpha_func: DepthFunc,
    pub alpha_ref: f32,
    /// The colour write mask drawing and clearing apply: glColorMask's [`Self::write_mask`], or
    /// all false while the draw buffer is GL_NONE (§4.2.1: no colour buffer is written). Set
    /// both through [`Self::set_write_mask`] / [`Self::set_draw_buffer`].
    pub color_mask: [bool; 4],
    /// glColorMask's value (GL_COLOR_WRITEMASK).
    pub write_mask: [bool; 4],
    /// glDrawBuffer's name (GL_DRAW_BUFFER), see `color_buffers`.
    pub draw_buffer: u32,
    pub clear_color: Vec4,
    pub clear_index: f32,
    pub dither: bool,
}

impl Default for ColorBufferGroup {
    fn default() -> Self {
        ColorBufferGroup {
            blend_enabled: false,
            blend_src: BlendFactor::One,
            blend_dst: BlendFactor::Zero,
            blend_src_alpha: BlendFactor::One,
            blend_dst_alpha: BlendFactor::Zero,
            blend_equation: [BlendEquation::Add; 2],
            blend_color: Vec4::ZERO,
            alpha_func: DepthFunc::Always,
            alpha_ref: 0.0,
            color_mask: [true; 4],
            write_mask: [true; 4],
            draw_buffer: glimmer_state::gl::FRONT,
            clear_color: Vec4::ZERO,
            clear_index: 0.0,
            dither: true,
        }
    }
}

impl ColorBufferGroup {
    pub fn set_write_mask(&mut self, mask: [bool; 4]) {
        self.write_mask = mask;
        self.update_color_mask();
    }

    pub fn set_draw_buffer(&mut self, mode: u32) {
        self.draw_buffer = mode;
        self.update_color_mask();
    }

    fn update_color_mask(&mut self) {
        self.color_mask = if self.draw_buffer == glimmer_state::gl::NONE { [false; 4] } else { self.write_mask };
    }
}

/// PIXEL_MODE_BIT: of its state glimmer has only glReadBuffer's name (GL_READ_BUFFER).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelModeGroup {
    pub read_buffer: u32,
}

impl Default for PixelModeGroup {
    fn default() -> Self {
        PixelModeGroup { read_buffer: glimmer_state::gl::FRONT }
    }
}

/// TEXTURE_BIT: of its state glimmer has only glActiveTexture's unit (GL_ACTIVE_TEXTURE is
/// TEXTURE0 + this; Mesa restores it with TEXTURE_BIT, not ENABLE_BIT).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TextureGroup {
    pub active_unit: u32,
}

/// SCISSOR_BIT: GL_SCISSOR_TEST and glScissor's box (§4.1.2), in GL window coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScissorGroup {
    pub enabled: bool,
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

impl ScissorGroup {
    /// Disabled, with the box covering a `width`×`height` window (§4.1.2; Mesa llvmpipe sets
    /// it at the context's first OSMesaMakeCurrent and keeps it when later made current on
    /// a buffer of another size, like the viewport).
    pub fn new(width: u32, height: u32) -> Self {
        ScissorGroup { enabled: false, x: 0, y: 0, width: width as i32, height: height as i32 }
    }
}

/// Enables that belong to no other group here (ENABLE_BIT saves them with the rest).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MiscEnables {
    pub color_sum: bool,
    pub auto_normal: bool,
    pub texture_2d: bool,
    /// One bit per entry of `capability::INERT`.
    pub inert: u32,
}

impl Default for MiscEnables {
    fn default() -> Self {
        MiscEnables {
            color_sum: false,
            auto_normal: false,
            texture_2d: false,
            inert: crate::capability::INITIALLY_ENABLED_INERT,
        }
    }
}

/// POINT_BIT / LINE_BIT sizes (only 1 is drawn exactly like Mesa; other sizes are rasterized as squares / wide lines).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterSizes {
    pub point_size: f32,
    pub line_width: f32,
    /// glLineStipple's repeat factor (clamped to 1–256) and pattern (LINE_BIT).
    pub line_stipple_factor: i32,
    pub line_stipple_pattern: u16,
}

impl Default for RasterSizes {
    /// §3.4.2: the stipple pattern all ones, factor 1.
    fn default() -> Self {
        RasterSizes { point_size: 1.0, line_width: 1.0, line_stipple_factor: 1, line_stipple_pattern: 0xffff }
    }
}

/// HINT_BIT: hints are stored and returned, and have no effect.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hints {
    pub perspective_correction: u32,
    pub point_smooth: u32,
    pub line_smooth: u32,
    pub polygon_smooth: u32,
    pub fog: u32,
}

impl Default for Hints {
    fn default() -> Self {
        let dont_care = glimmer_state::gl::DONT_CARE;
        Hints { perspective_correction: dont_care, point_smooth: dont_care, line_smooth: dont_care, polygon_smooth: dont_care, fog: dont_care }
    }
}

/// Every server-side value, as glPushAttrib sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServerState {
    pub current: CurrentAttribs,
    pub lighting: LightingGroup,
    pub polygon: PolygonGroup,
    pub transform: TransformGroup,
    pub viewport: ViewportGroup,
    pub depth: DepthGroup,
    pub color_buffer: ColorBufferGroup,
    pub scissor: ScissorGroup,
    pub pixel_mode: PixelModeGroup,
    pub texture: TextureGroup,
    pub misc_enables: MiscEnables,
    pub sizes: RasterSizes,
    pub hints: Hints,
    pub fog: crate::fog_state::FogGroup,
    /// The current raster position (§2.13), part of the current group (CURRENT_BIT).
    pub raster_pos: crate::raster_pos::RasterPos,
    /// glPolygonStipple's pattern (POLYGON_STIPPLE_BIT), in the rasterizer's form (see
    /// `polygon_stipple`).
    pub polygon_stipple: [u32; 32],
}

impl ServerState {
    pub fn new(width: u32, height: u32) -> Self {
        ServerState {
            current: CurrentAttribs::default(),
            lighting: LightingGroup::default(),
            polygon: PolygonGroup::default(),
            transform: TransformGroup::default(),
            viewport: ViewportGroup { x: 0, y: 0, width: width as i32, height: height as i32, near: 0.0, far: 1.0 },
            depth: DepthGroup::default(),
            color_buffer: ColorBufferGroup::default(),
            scissor: ScissorGroup::new(width, height),
            pixel_mode: PixelModeGroup::default(),
            texture: TextureGroup::default(),
            misc_enables: MiscEnables::default(),
            sizes: RasterSizes::default(),
            hints: Hints::default(),
            fog: crate::fog_state::FogGroup::default(),
            raster_pos: crate::raster_pos::RasterPos::default(),
            polygon_stipple: crate::polygon_stipple::SOLID,
        }
    }
}
