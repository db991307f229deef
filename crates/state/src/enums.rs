//! Typed versions of the GLenum parameters of the fixed-function pipeline.
//!
//! Each enum converts from its GLenum with `from_gl` (None for a value GL rejects with
//! INVALID_ENUM) and back with `to_gl`.

use crate::gl;

macro_rules! gl_enum {
    ($(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $variant:ident = $value:path),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vmeta])* $variant),+ }

        impl $name {
            /// The typed value of a GLenum, or None where GL raises INVALID_ENUM.
            pub fn from_gl(value: u32) -> Option<Self> {
                $(if value == $value { return Some(Self::$variant); })+
                None
            }

            /// The GLenum value.
            pub fn to_gl(self) -> u32 {
                match self { $(Self::$variant => $value),+ }
            }
        }
    };
}

gl_enum!(
    /// Which polygon faces a material, colour-material or cull call applies to.
    Face { Front = gl::FRONT, Back = gl::BACK, FrontAndBack = gl::FRONT_AND_BACK }
);

impl Face {
    pub fn includes_front(self) -> bool {
        matches!(self, Face::Front | Face::FrontAndBack)
    }
    pub fn includes_back(self) -> bool {
        matches!(self, Face::Back | Face::FrontAndBack)
    }
}

gl_enum!(
    /// The material parameter(s) that track the current colour (§2.14.3).
    ColorMaterialMode {
        Emission = gl::EMISSION,
        Ambient = gl::AMBIENT,
        Diffuse = gl::DIFFUSE,
        Specular = gl::SPECULAR,
        AmbientAndDiffuse = gl::AMBIENT_AND_DIFFUSE,
    }
);

gl_enum!(
    /// glShadeModel (§2.14.7).
    ShadeModel { Smooth = gl::SMOOTH, Flat = gl::FLAT }
);

gl_enum!(
    /// glFrontFace: which window-space winding is front-facing (§2.14.1, eq. 2.6).
    FrontFace { Ccw = gl::CCW, Cw = gl::CW }
);

gl_enum!(
    /// LIGHT_MODEL_COLOR_CONTROL (§2.14.1).
    ColorControl { SingleColor = gl::SINGLE_COLOR, SeparateSpecularColor = gl::SEPARATE_SPECULAR_COLOR }
);

gl_enum!(
    /// glPolygonMode (§3.5.4).
    PolygonMode { Point = gl::POINT, Line = gl::LINE, Fill = gl::FILL }
);

gl_enum!(
    /// glDepthFunc (§4.1.5).
    DepthFunc {
        Never = gl::NEVER,
        Less = gl::LESS,
        Equal = gl::EQUAL,
        Lequal = gl::LEQUAL,
        Greater = gl::GREATER,
        Notequal = gl::NOTEQUAL,
        Gequal = gl::GEQUAL,
        Always = gl::ALWAYS,
    }
);

impl DepthFunc {
    /// Does a fragment with depth `incoming` pass against the stored `stored`?
    #[inline]
    pub fn passes<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            DepthFunc::Never => false,
            DepthFunc::Less => incoming < stored,
            DepthFunc::Equal => incoming == stored,
            DepthFunc::Lequal => incoming <= stored,
            DepthFunc::Greater => incoming > stored,
            DepthFunc::Notequal => incoming != stored,
            DepthFunc::Gequal => incoming >= stored,
            DepthFunc::Always => true,
        }
    }
}

gl_enum!(
    /// glBlendFunc factors (§4.1.8). DST_COLOR/ONE_MINUS_DST_COLOR are destination-only and
    /// SRC_COLOR/ONE_MINUS_SRC_COLOR source-only in GL 1.x; GL 1.4 allows both everywhere,
    /// and so do we (as Mesa does).
    BlendFactor {
        Zero = gl::ZERO,
        One = gl::ONE,
        SrcColor = gl::SRC_COLOR,
        OneMinusSrcColor = gl::ONE_MINUS_SRC_COLOR,
        DstColor = gl::DST_COLOR,
        OneMinusDstColor = gl::ONE_MINUS_DST_COLOR,
        SrcAlpha = gl::SRC_ALPHA,
        OneMinusSrcAlpha = gl::ONE_MINUS_SRC_ALPHA,
        DstAlpha = gl::DST_ALPHA,
        OneMinusDstAlpha = gl::ONE_MINUS_DST_ALPHA,
        SrcAlphaSaturate = gl::SRC_ALPHA_SATURATE,
        /// The constant blend colour (glBlendColor; GL 1.2 imaging subset, core in GL 1.4).
        ConstantColor = gl::CONSTANT_COLOR,
        OneMinusConstantColor = gl::ONE_MINUS_CONSTANT_COLOR,
        ConstantAlpha = gl::CONSTANT_ALPHA,
        OneMinusConstantAlpha = gl::ONE_MINUS_CONSTANT_ALPHA,
    }
);

impl BlendFactor {
    /// Whether the factor reads the constant blend colour.
    pub fn uses_constant(self) -> bool {
        matches!(
            self,
            BlendFactor::ConstantColor
                | BlendFactor::OneMinusConstantColor
                | BlendFactor::ConstantAlpha
                | BlendFactor::OneMinusConstantAlpha
        )
    }
}

gl_enum!(
    /// GL_FOG_MODE (§3.10): how the fog factor falls with the fog coordinate.
    FogMode { Linear = gl::LINEAR, Exp = gl::EXP, Exp2 = gl::EXP2 }
);

gl_enum!(
    /// glBlendEquation modes (GL 1.2 imaging subset, core in GL 1.4; §4.1.8 of GL 2.0): how
    /// the weighted source and destination combine. MIN and MAX take no factors.
    BlendEquation {
        Add = gl::FUNC_ADD,
        Subtract = gl::FUNC_SUBTRACT,
        ReverseSubtract = gl::FUNC_REVERSE_SUBTRACT,
        Min = gl::MIN,
        Max = gl::MAX,
    }
);

gl_enum!(
    /// glBegin modes and the primitive types of glDrawArrays / glDrawElements (§2.6.1).
    PrimitiveMode {
        Points = gl::POINTS,
        Lines = gl::LINES,
        LineLoop = gl::LINE_LOOP,
        LineStrip = gl::LINE_STRIP,
        Triangles = gl::TRIANGLES,
        TriangleStrip = gl::TRIANGLE_STRIP,
        TriangleFan = gl::TRIANGLE_FAN,
        Quads = gl::QUADS,
        QuadStrip = gl::QUAD_STRIP,
        Polygon = gl::POLYGON,
    }
);

impl PrimitiveMode {
    /// True for the modes whose primitives are polygons (have a facing).
    pub fn is_polygon(self) -> bool {
        !matches!(self, PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::LineLoop | PrimitiveMode::LineStrip)
    }
}

gl_enum!(
    /// glMatrixMode (§2.11.2). TEXTURE is accepted and kept (programs set it), though glimmer does not texture.
    MatrixMode { Modelview = gl::MODELVIEW, Projection = gl::PROJECTION, Texture = gl::TEXTURE }
);
