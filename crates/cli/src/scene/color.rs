//! An RGBA colour that scene files may write with 3 components (alpha 1) or 4.

use serde::de::{self, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgba(pub [f32; 4]);

impl Rgba {
    pub const BLACK: Rgba = Rgba([0.0, 0.0, 0.0, 1.0]);
    pub const WHITE: Rgba = Rgba([1.0, 1.0, 1.0, 1.0]);
}

impl From<[f32; 4]> for Rgba {
    fn from(c: [f32; 4]) -> Self {
        Rgba(c)
    }
}

impl Serialize for Rgba {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(s)
    }
}

impl<'de> Deserialize<'de> for Rgba {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct RgbaVisitor;
        impl<'de> Visitor<'de> for RgbaVisitor {
            type Value = Rgba;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a colour: an array of 3 (r, g, b; alpha 1) or 4 (r, g, b, a) numbers")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Rgba, A::Error> {
                let mut c = [0.0, 0.0, 0.0, 1.0];
                let mut n = 0;
                while let Some(v) = seq.next_element::<f32>()? {
                    if n == 4 {
                        return Err(de::Error::invalid_length(5, &self));
                    }
                    c[n] = v;
                    n += 1;
                }
                if n < 3 {
                    return Err(de::Error::invalid_length(n, &self));
                }
                Ok(Rgba(c))
            }
        }
        d.deserialize_seq(RgbaVisitor)
    }
}
