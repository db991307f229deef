//! Resolving scene materials to glMaterial values, and the `glimmer materials` table.

use glimmer_mesh::{NamedMaterial, ObjMaterial};

use crate::scene::MaterialSpec;

/// The five glMaterial parameters of one face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialValues {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
}

impl MaterialValues {
    /// GL's initial material (Table 2.10).
    pub const GL_DEFAULT: MaterialValues = MaterialValues {
        ambient: [0.2, 0.2, 0.2, 1.0],
        diffuse: [0.8, 0.8, 0.8, 1.0],
        specular: [0.0, 0.0, 0.0, 1.0],
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess: 0.0,
    };

    pub fn from_named(m: &NamedMaterial) -> MaterialValues {
        MaterialValues {
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            emission: m.emission,
            shininess: m.shininess,
        }
    }

    pub fn from_obj(m: &ObjMaterial) -> MaterialValues {
        MaterialValues {
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            emission: m.emission,
            shininess: m.shininess,
        }
    }

    /// The values of a scene material (validated: an unknown preset falls back to the GL default).
    pub fn from_spec(spec: &MaterialSpec) -> MaterialValues {
        let base = spec
            .preset_name()
            .and_then(glimmer_mesh::find_material)
            .map_or(MaterialValues::GL_DEFAULT, MaterialValues::from_named);
        match spec {
            MaterialSpec::Preset(_) => base,
            MaterialSpec::Values(v) => MaterialValues {
                ambient: v.ambient.map_or(base.ambient, |c| c.0),
                diffuse: v.diffuse.map_or(base.diffuse, |c| c.0),
                specular: v.specular.map_or(base.specular, |c| c.0),
                emission: v.emission.map_or(base.emission, |c| c.0),
                shininess: v.shininess.unwrap_or(base.shininess),
            },
        }
    }
}

fn rgb(c: [f32; 4]) -> String {
    format!("{:.6} {:.6} {:.6}", c[0], c[1], c[2])
}

/// The table `glimmer materials` prints.
pub fn materials_table() -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "{:<17} {:<26} {:<26} {:<26} {:>9}\n",
        "name", "ambient (rgb)", "diffuse (rgb)", "specular (rgb)", "shininess"
    ));
    let section = |out: &mut String, title: &str, list: &mut dyn Iterator<Item = &NamedMaterial>| {
        out.push_str(&format!("# {title}\n"));
        for m in list {
            out.push_str(&format!(
                "{:<17} {:<26} {:<26} {:<26} {:>9.4}\n",
                m.name,
                rgb(m.ambient),
                rgb(m.diffuse),
                rgb(m.specular),
                m.shininess
            ));
        }
    };
    section(
        &mut out,
        "the Red Book's teapots.c (GL_SHININESS = shine·128); alpha 1, emission 0",
        &mut glimmer_mesh::TEAPOT_MATERIALS.iter(),
    );
    section(&mut out, "Nate Robins' materials.h extras", &mut glimmer_mesh::extra_materials().iter());
    out.push_str("Use a name in a scene: material = \"black plastic\" (case, '_' and '-' are ignored).\n");
    out
}
