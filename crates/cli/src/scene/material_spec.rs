//! A material in a scene file: a preset name, or explicit glMaterial values.

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

use super::Rgba;

/// `material = "ruby"` or `material = { diffuse = [1, 0, 0], shininess = 20 }`.
#[derive(Clone, Debug, PartialEq)]
pub enum MaterialSpec {
    Preset(String),
    Values(MaterialValues),
}

/// glMaterial values. Parameters left out come from `preset` if given, else from the GL
/// defaults (ambient 0.2, diffuse 0.8, specular and emission black, shininess 0).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialValues {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ambient: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diffuse: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub specular: Option<Rgba>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emission: Option<Rgba>,
    /// GL_SHININESS, 0..=128.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shininess: Option<f32>,
}

impl MaterialSpec {
    /// The preset it names or builds on, if any.
    pub fn preset_name(&self) -> Option<&str> {
        match self {
            MaterialSpec::Preset(name) => Some(name),
            MaterialSpec::Values(v) => v.preset.as_deref(),
        }
    }
}

impl Serialize for MaterialSpec {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            MaterialSpec::Preset(name) => s.serialize_str(name),
            MaterialSpec::Values(v) => v.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for MaterialSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct SpecVisitor;
        impl<'de> Visitor<'de> for SpecVisitor {
            type Value = MaterialSpec;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a material preset name (see `glimmer materials`) or a table of material values")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<MaterialSpec, E> {
                Ok(MaterialSpec::Preset(v.to_string()))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<MaterialSpec, A::Error> {
                MaterialValues::deserialize(de::value::MapAccessDeserializer::new(map)).map(MaterialSpec::Values)
            }
        }
        d.deserialize_any(SpecVisitor)
    }
}
