//! The material tables against the published values (teapots.c table in
//! /work/shared/reference/clients-and-tests.md §1.4; Nate Robins' materials.h).

use glimmer_mesh::{
    NamedMaterial, TEAPOT_MATERIALS, all_materials, extra_materials, find_material,
};

/// (name, ambient r, diffuse g, specular b, shine) for each of the 24 teapots, in the
/// program's order; GL_SHININESS is shine·128.
#[allow(clippy::excessive_precision)]
const SPOT: [(&str, f32, f32, f32, f32); 24] = [
    ("emerald", 0.0215, 0.61424, 0.633, 0.6),
    ("jade", 0.135, 0.89, 0.316228, 0.1),
    ("obsidian", 0.05375, 0.17, 0.346435, 0.3),
    ("pearl", 0.25, 0.829, 0.296648, 0.088),
    ("ruby", 0.1745, 0.04136, 0.626959, 0.6),
    ("turquoise", 0.1, 0.74151, 0.306678, 0.1),
    ("brass", 0.329412, 0.568627, 0.807843, 0.21794872),
    ("bronze", 0.2125, 0.4284, 0.166721, 0.2),
    ("chrome", 0.25, 0.4, 0.774597, 0.6),
    ("copper", 0.19125, 0.27048, 0.086014, 0.1),
    ("gold", 0.24725, 0.60648, 0.366065, 0.4),
    ("silver", 0.19225, 0.50754, 0.508273, 0.4),
    ("black plastic", 0.0, 0.01, 0.5, 0.25),
    ("cyan plastic", 0.0, 0.50980392, 0.50196078, 0.25),
    ("green plastic", 0.0, 0.35, 0.45, 0.25),
    ("red plastic", 0.0, 0.0, 0.6, 0.25),
    ("white plastic", 0.0, 0.55, 0.7, 0.25),
    ("yellow plastic", 0.0, 0.5, 0.5, 0.25),
    ("black rubber", 0.02, 0.01, 0.4, 0.078125),
    ("cyan rubber", 0.0, 0.5, 0.7, 0.078125),
    ("green rubber", 0.0, 0.5, 0.04, 0.078125),
    ("red rubber", 0.05, 0.4, 0.04, 0.078125),
    ("white rubber", 0.05, 0.5, 0.7, 0.078125),
    ("yellow rubber", 0.05, 0.5, 0.04, 0.078125),
];

#[test]
fn all_24_teapot_materials_match_the_table() {
    for (m, &(name, ar, dg, sb, shine)) in TEAPOT_MATERIALS.iter().zip(&SPOT) {
        assert_eq!(m.name, name);
        assert_eq!(m.ambient[0], ar, "{name} ambient r");
        assert_eq!(m.diffuse[1], dg, "{name} diffuse g");
        assert_eq!(m.specular[2], sb, "{name} specular b");
        assert_eq!(m.shininess, shine * 128.0, "{name}");
        // teapots.c passes alpha 1 and never sets emission (default (0,0,0,1)).
        assert_eq!([m.ambient[3], m.diffuse[3], m.specular[3]], [1.0; 3]);
        assert_eq!(m.emission, [0.0, 0.0, 0.0, 1.0]);
    }
}

#[test]
#[allow(clippy::excessive_precision)]
fn full_rows_for_a_few_teapots() {
    let brass = &TEAPOT_MATERIALS[6];
    assert_eq!(brass.ambient, [0.329412, 0.223529, 0.027451, 1.0]);
    assert_eq!(brass.diffuse, [0.780392, 0.568627, 0.113725, 1.0]);
    assert_eq!(brass.specular, [0.992157, 0.941176, 0.807843, 1.0]);
    // 0.21794872·128 = 27.897436 (Nate Robins lists 27.8974).
    assert!((brass.shininess - 27.897436).abs() < 1e-4);
    let cyan = &TEAPOT_MATERIALS[13];
    assert_eq!(cyan.ambient, [0.0, 0.1, 0.06, 1.0]);
    assert_eq!(cyan.specular, [0.50196078, 0.50196078, 0.50196078, 1.0]);
    assert_eq!(cyan.shininess, 32.0);
    let yellow_rubber = &TEAPOT_MATERIALS[23];
    assert_eq!(yellow_rubber.specular, [0.7, 0.7, 0.04, 1.0]);
    assert_eq!(yellow_rubber.shininess, 10.0, "0.078125·128");
    assert_eq!(TEAPOT_MATERIALS[3].shininess, 0.088 * 128.0, "pearl 11.264");
}

#[test]
fn extra_materials_from_materials_h() {
    let names: Vec<&str> = extra_materials().iter().map(|m| m.name).collect();
    assert_eq!(
        names,
        [
            "polished bronze",
            "polished copper",
            "polished gold",
            "pewter",
            "polished silver"
        ]
    );
    let gold = find_material("Polished_Gold").unwrap();
    assert_eq!(gold.specular, [0.797357, 0.723991, 0.208006, 1.0]);
    assert_eq!(gold.shininess, 83.2);
    let pewter = find_material("pewter").unwrap();
    assert_eq!(pewter.diffuse, [0.427451, 0.470588, 0.541176, 1.0]);
    assert_eq!(pewter.shininess, 9.84615);
    assert_eq!(find_material("polished silver").unwrap().shininess, 89.6);
}

#[test]
fn lookup_is_forgiving_about_case_and_separators() {
    let want: &NamedMaterial = &TEAPOT_MATERIALS[12];
    for spelling in [
        "black plastic",
        "Black_Plastic",
        "BLACK-PLASTIC",
        "  black plastic ",
    ] {
        assert_eq!(find_material(spelling), Some(want), "{spelling}");
    }
    assert_eq!(find_material("unobtainium"), None);
    assert_eq!(find_material(""), None);
    assert_eq!(all_materials().count(), 29);
    // Names are unique, so lookups are unambiguous.
    let mut names: Vec<&str> = all_materials().map(|m| m.name).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 29);
}
