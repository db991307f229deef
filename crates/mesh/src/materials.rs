//! The classic material tables: the Red Book's `teapots.c` 24 and the extra ones of
//! Nate Robins' `materials.h`.

/// A named `glMaterial` set (front face), RGBA colours and GL_SHININESS in [0, 128].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NamedMaterial {
    /// Lower-case name with spaces, e.g. "black plastic".
    pub name: &'static str,
    /// GL_AMBIENT.
    pub ambient: [f32; 4],
    /// GL_DIFFUSE.
    pub diffuse: [f32; 4],
    /// GL_SPECULAR.
    pub specular: [f32; 4],
    /// GL_EMISSION (black for every table entry).
    pub emission: [f32; 4],
    /// GL_SHININESS.
    pub shininess: f32,
}

const BLACK: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

/// A teapots.c entry: rgb colours with alpha 1, and the program's `shine` argument, which
/// it passes as `glMaterialf(GL_FRONT, GL_SHININESS, shine * 128.0)`.
const fn teapots_entry(
    name: &'static str,
    a: [f32; 3],
    d: [f32; 3],
    s: [f32; 3],
    shine: f32,
) -> NamedMaterial {
    NamedMaterial {
        name,
        ambient: [a[0], a[1], a[2], 1.0],
        diffuse: [d[0], d[1], d[2], 1.0],
        specular: [s[0], s[1], s[2], 1.0],
        emission: BLACK,
        // shine is a GLfloat; the product is formed in double and converted back, which
        // for a power-of-two factor equals the single-precision product.
        shininess: shine * 128.0,
    }
}

/// The 24 materials of the Red Book's `teapots.c`, in its order (column by column, top
/// to bottom: gems, metals, plastics, rubbers).
// The decimals are the program's; like its C compiler we round them to f32.
#[allow(clippy::excessive_precision)]
pub const TEAPOT_MATERIALS: [NamedMaterial; 24] = [
    teapots_entry(
        "emerald",
        [0.0215, 0.1745, 0.0215],
        [0.07568, 0.61424, 0.07568],
        [0.633, 0.727811, 0.633],
        0.6,
    ),
    teapots_entry(
        "jade",
        [0.135, 0.2225, 0.1575],
        [0.54, 0.89, 0.63],
        [0.316228, 0.316228, 0.316228],
        0.1,
    ),
    teapots_entry(
        "obsidian",
        [0.05375, 0.05, 0.06625],
        [0.18275, 0.17, 0.22525],
        [0.332741, 0.328634, 0.346435],
        0.3,
    ),
    teapots_entry(
        "pearl",
        [0.25, 0.20725, 0.20725],
        [1.0, 0.829, 0.829],
        [0.296648, 0.296648, 0.296648],
        0.088,
    ),
    teapots_entry(
        "ruby",
        [0.1745, 0.01175, 0.01175],
        [0.61424, 0.04136, 0.04136],
        [0.727811, 0.626959, 0.626959],
        0.6,
    ),
    teapots_entry(
        "turquoise",
        [0.1, 0.18725, 0.1745],
        [0.396, 0.74151, 0.69102],
        [0.297254, 0.30829, 0.306678],
        0.1,
    ),
    teapots_entry(
        "brass",
        [0.329412, 0.223529, 0.027451],
        [0.780392, 0.568627, 0.113725],
        [0.992157, 0.941176, 0.807843],
        0.21794872,
    ),
    teapots_entry(
        "bronze",
        [0.2125, 0.1275, 0.054],
        [0.714, 0.4284, 0.18144],
        [0.393548, 0.271906, 0.166721],
        0.2,
    ),
    teapots_entry(
        "chrome",
        [0.25, 0.25, 0.25],
        [0.4, 0.4, 0.4],
        [0.774597, 0.774597, 0.774597],
        0.6,
    ),
    teapots_entry(
        "copper",
        [0.19125, 0.0735, 0.0225],
        [0.7038, 0.27048, 0.0828],
        [0.256777, 0.137622, 0.086014],
        0.1,
    ),
    teapots_entry(
        "gold",
        [0.24725, 0.1995, 0.0745],
        [0.75164, 0.60648, 0.22648],
        [0.628281, 0.555802, 0.366065],
        0.4,
    ),
    teapots_entry(
        "silver",
        [0.19225, 0.19225, 0.19225],
        [0.50754, 0.50754, 0.50754],
        [0.508273, 0.508273, 0.508273],
        0.4,
    ),
    teapots_entry(
        "black plastic",
        [0.0, 0.0, 0.0],
        [0.01, 0.01, 0.01],
        [0.50, 0.50, 0.50],
        0.25,
    ),
    teapots_entry(
        "cyan plastic",
        [0.0, 0.1, 0.06],
        [0.0, 0.50980392, 0.50980392],
        [0.50196078, 0.50196078, 0.50196078],
        0.25,
    ),
    teapots_entry(
        "green plastic",
        [0.0, 0.0, 0.0],
        [0.1, 0.35, 0.1],
        [0.45, 0.55, 0.45],
        0.25,
    ),
    teapots_entry(
        "red plastic",
        [0.0, 0.0, 0.0],
        [0.5, 0.0, 0.0],
        [0.7, 0.6, 0.6],
        0.25,
    ),
    teapots_entry(
        "white plastic",
        [0.0, 0.0, 0.0],
        [0.55, 0.55, 0.55],
        [0.70, 0.70, 0.70],
        0.25,
    ),
    teapots_entry(
        "yellow plastic",
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.60, 0.60, 0.50],
        0.25,
    ),
    teapots_entry(
        "black rubber",
        [0.02, 0.02, 0.02],
        [0.01, 0.01, 0.01],
        [0.4, 0.4, 0.4],
        0.078125,
    ),
    teapots_entry(
        "cyan rubber",
        [0.0, 0.05, 0.05],
        [0.4, 0.5, 0.5],
        [0.04, 0.7, 0.7],
        0.078125,
    ),
    teapots_entry(
        "green rubber",
        [0.0, 0.05, 0.0],
        [0.4, 0.5, 0.4],
        [0.04, 0.7, 0.04],
        0.078125,
    ),
    teapots_entry(
        "red rubber",
        [0.05, 0.0, 0.0],
        [0.5, 0.4, 0.4],
        [0.7, 0.04, 0.04],
        0.078125,
    ),
    teapots_entry(
        "white rubber",
        [0.05, 0.05, 0.05],
        [0.5, 0.5, 0.5],
        [0.7, 0.7, 0.7],
        0.078125,
    ),
    teapots_entry(
        "yellow rubber",
        [0.05, 0.05, 0.0],
        [0.5, 0.5, 0.4],
        [0.7, 0.7, 0.04],
        0.078125,
    ),
];

/// A materials.h entry: rgb colours with alpha 1 and absolute GL_SHININESS.
const fn robins_entry(
    name: &'static str,
    a: [f32; 3],
    d: [f32; 3],
    s: [f32; 3],
    shininess: f32,
) -> NamedMaterial {
    NamedMaterial {
        name,
        ambient: [a[0], a[1], a[2], 1.0],
        diffuse: [d[0], d[1], d[2], 1.0],
        specular: [s[0], s[1], s[2], 1.0],
        emission: BLACK,
        shininess,
    }
}

/// The entries of Nate Robins' `materials.h` that `teapots.c` lacks. (Its other entries
/// repeat the teapots.c numbers; its gems additionally carry alpha < 1, which the
/// teapots.c versions above do not.)
const EXTRA_MATERIALS: [NamedMaterial; 5] = [
    robins_entry(
        "polished bronze",
        [0.25, 0.148, 0.06475],
        [0.4, 0.2368, 0.1036],
        [0.774597, 0.458561, 0.200621],
        76.8,
    ),
    robins_entry(
        "polished copper",
        [0.2295, 0.08825, 0.0275],
        [0.5508, 0.2118, 0.066],
        [0.580594, 0.223257, 0.06957],
        51.2,
    ),
    robins_entry(
        "polished gold",
        [0.24725, 0.2245, 0.0645],
        [0.34615, 0.3143, 0.0903],
        [0.797357, 0.723991, 0.208006],
        83.2,
    ),
    robins_entry(
        "pewter",
        [0.105882, 0.058824, 0.113725],
        [0.427451, 0.470588, 0.541176],
        [0.333333, 0.333333, 0.521569],
        9.84615,
    ),
    robins_entry(
        "polished silver",
        [0.23125, 0.23125, 0.23125],
        [0.2775, 0.2775, 0.2775],
        [0.773911, 0.773911, 0.773911],
        89.6,
    ),
];

/// Nate Robins' extra materials (polished bronze/copper/gold/silver, pewter).
pub fn extra_materials() -> &'static [NamedMaterial] {
    &EXTRA_MATERIALS
}

/// Every material: the 24 teapots.c ones, then the extras.
pub fn all_materials() -> impl Iterator<Item = &'static NamedMaterial> {
    TEAPOT_MATERIALS.iter().chain(EXTRA_MATERIALS.iter())
}

/// Looks a material up by name, ignoring case and treating spaces, underscores and
/// hyphens alike: "Black_Plastic", "black-plastic" and "BLACK PLASTIC" all match.
pub fn find_material(name: &str) -> Option<&'static NamedMaterial> {
    let canonical = |c: char| match c {
        '_' | '-' => ' ',
        c => c.to_ascii_lowercase(),
    };
    let wanted: String = name.trim().chars().map(canonical).collect();
    all_materials().find(|m| m.name == wanted)
}
