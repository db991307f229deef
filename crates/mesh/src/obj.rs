//! Wavefront OBJ + MTL loading through `tobj`.

use std::cell::RefCell;
use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};

use crate::error::MeshError;
use crate::mesh::{Mesh, MeshPrimitive};

/// The meshes of one OBJ file, one per `o`/`g` group (split further by `usemtl`, as
/// tobj does), each with its material if the MTL file provided one.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjModel {
    /// The meshes, in file order.
    pub meshes: Vec<(Mesh, Option<ObjMaterial>)>,
    /// Problems that did not stop the load, e.g. an MTL file that is missing or broken
    /// (the meshes then carry no material).
    pub warnings: Vec<String>,
}

/// An MTL material mapped to `glMaterial` parameters.
///
/// Ka → ambient, Kd → diffuse, Ks → specular, Ke → emission (rgb, alpha 1), d (dissolve)
/// → the alpha of diffuse (the lit alpha, GL 1.5 §2.14.1), Ns → shininess via
/// [`ns_to_gl_shininess`]. A value the MTL leaves out takes the GL default (Table 2.10:
/// ambient 0.2, diffuse 0.8, specular and emission 0, shininess 0; alpha 1).
#[derive(Clone, Debug, PartialEq)]
pub struct ObjMaterial {
    /// The `newmtl` name.
    pub name: String,
    /// GL_AMBIENT.
    pub ambient: [f32; 4],
    /// GL_DIFFUSE, alpha = d.
    pub diffuse: [f32; 4],
    /// GL_SPECULAR.
    pub specular: [f32; 4],
    /// GL_EMISSION.
    pub emission: [f32; 4],
    /// GL_SHININESS in [0, 128].
    pub shininess: f32,
}

/// MTL `Ns` runs 0..1000, GL_SHININESS 0..128: Ns·128/1000, clamped to [0, 128]
/// (so Ns 1000 is the sharpest GL highlight; NaN becomes 0).
pub fn ns_to_gl_shininess(ns: f32) -> f32 {
    let s = ns * 128.0 / 1000.0;
    if s.is_nan() { 0.0 } else { s.clamp(0.0, 128.0) }
}

fn rgb1(c: Option<[f32; 3]>, default: f32) -> [f32; 4] {
    match c {
        Some([r, g, b]) => [r, g, b, 1.0],
        None => [default, default, default, 1.0],
    }
}

fn map_material(m: &tobj::Material) -> ObjMaterial {
    let mut diffuse = rgb1(m.diffuse, 0.8);
    if let Some(d) = m.dissolve {
        diffuse[3] = d;
    }
    ObjMaterial {
        name: m.name.clone(),
        ambient: rgb1(m.ambient, 0.2),
        diffuse,
        specular: rgb1(m.specular, 0.0),
        emission: rgb1(m.emissive, 0.0),
        shininess: m.shininess.map_or(0.0, ns_to_gl_shininess),
    }
}

/// An in-memory `BufRead` that remembers how far tobj has read, so that when tobj
/// stops with an error we know which line it was parsing (tobj reports no lines).
struct TrackedReader<'a> {
    data: &'a [u8],
    pos: &'a RefCell<usize>,
}

impl Read for TrackedReader<'_> {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        let avail = self.fill_buf()?;
        let n = avail.len().min(out.len());
        out[..n].copy_from_slice(&avail[..n]);
        self.consume(n);
        Ok(n)
    }
}

impl BufRead for TrackedReader<'_> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        let pos = *self.pos.borrow();
        Ok(&self.data[pos.min(self.data.len())..])
    }
    fn consume(&mut self, amt: usize) {
        let mut pos = self.pos.borrow_mut();
        *pos = (*pos + amt).min(self.data.len());
    }
}

/// The 1-based number of the line that ends at (or contains the last byte before) `pos`.
fn line_of(data: &[u8], pos: usize) -> usize {
    let end = pos.saturating_sub(1).min(data.len());
    data[..end].iter().filter(|&&b| b == b'\n').count() + 1
}

fn read_file(path: &Path) -> Result<Vec<u8>, MeshError> {
    std::fs::read(path).map_err(|source| MeshError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Finds the first face line that refers to a `v`/`vt`/`vn` that does not exist, for
/// tobj's out-of-bounds errors (tobj detects those only when it closes an object).
fn find_out_of_bounds_face(data: &[u8]) -> Option<usize> {
    let text = String::from_utf8_lossy(data);
    let mut counts = [0i64; 3]; // v, vt, vn
    for (n, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => counts[0] += 1,
            Some("vt") => counts[1] += 1,
            Some("vn") => counts[2] += 1,
            Some("f") => {
                for corner in words {
                    for (k, field) in corner.split('/').enumerate().take(3) {
                        if field.is_empty() {
                            continue;
                        }
                        let Ok(i) = field.parse::<i64>() else {
                            continue;
                        };
                        // 1-based forward or negative relative references.
                        let ok = if i > 0 {
                            i <= counts[k]
                        } else {
                            i < 0 && -i <= counts[k]
                        };
                        if !ok {
                            return Some(n + 1);
                        }
                    }
                }
            }
            _ => {}
        }
    }
    None
}

/// Triangulated faces, separate position and normal indices (we pair them ourselves).
// Field by field: tobj's optional features (merging, reordering) add fields to
// LoadOptions, and another crate of the workspace may turn them on.
#[allow(clippy::field_reassign_with_default)]
fn load_options() -> tobj::LoadOptions {
    let mut options = tobj::LoadOptions::default();
    options.triangulate = true;
    options.single_index = false;
    options.ignore_points = true;
    options.ignore_lines = true;
    options
}

fn describe(e: &tobj::LoadError) -> String {
    e.to_string()
}

/// Loads an OBJ file: every face is triangulated (tobj's fan), normals are taken from
/// the file, or — when the file has none for a mesh — computed smooth: each vertex gets
/// the normalised sum of the (area-weighted, i.e. unnormalised) face normals of the
/// triangles around its position. A vertex whose faces all have zero area gets
/// (0, 0, 1). Front faces are counter-clockwise (the OBJ convention).
///
/// `mtllib` files are read relative to the OBJ's directory; a missing or broken MTL
/// does not fail the load but leaves the meshes without material and adds a warning.
/// Never panics on malformed input: errors name the file and, where it can be found,
/// the line.
pub fn load_obj(path: &Path) -> Result<ObjModel, MeshError> {
    let data = read_file(path)?;
    let pos = RefCell::new(0usize);
    let mut reader = TrackedReader {
        data: &data,
        pos: &pos,
    };
    let warnings = RefCell::new(Vec::new());
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let options = load_options();

    let load_mtl = |name: &Path| -> tobj::MTLLoadResult {
        let mtl_path: PathBuf = dir.join(name);
        let mtl_data = match std::fs::read(&mtl_path) {
            Ok(d) => d,
            Err(e) => {
                warnings
                    .borrow_mut()
                    .push(format!("{}: {e}", mtl_path.display()));
                return Err(tobj::LoadError::OpenFileFailed);
            }
        };
        let mtl_pos = RefCell::new(0usize);
        let mut mtl_reader = TrackedReader {
            data: &mtl_data,
            pos: &mtl_pos,
        };
        let result = tobj::load_mtl_buf(&mut mtl_reader);
        if let Err(e) = &result {
            let line = line_of(&mtl_data, *mtl_pos.borrow());
            warnings
                .borrow_mut()
                .push(format!("{}:{line}: {}", mtl_path.display(), describe(e)));
        }
        result
    };

    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        tobj::load_obj_buf(&mut reader, &options, load_mtl)
    }));
    let (models, materials) = match result {
        Ok(Ok(loaded)) => loaded,
        Ok(Err(e)) => return Err(parse_error(path, &data, *pos.borrow(), &e)),
        // Defence in depth: tobj is not documented as panic-free on garbage.
        Err(_) => {
            return Err(MeshError::Parse {
                path: path.to_path_buf(),
                line: Some(line_of(&data, *pos.borrow())),
                message: "malformed OBJ data".to_string(),
            });
        }
    };
    let materials: Vec<ObjMaterial> = materials
        .map(|m| m.iter().map(map_material).collect())
        .unwrap_or_default();

    let mut meshes = Vec::with_capacity(models.len());
    for model in &models {
        let mesh = build_mesh(&model.mesh).ok_or_else(|| MeshError::Parse {
            path: path.to_path_buf(),
            line: None,
            message: format!("object {:?}: inconsistent face indices", model.name),
        })?;
        let material = model
            .mesh
            .material_id
            .and_then(|i| materials.get(i).cloned());
        meshes.push((mesh, material));
    }
    Ok(ObjModel {
        meshes,
        warnings: warnings.into_inner(),
    })
}

fn parse_error(path: &Path, data: &[u8], pos: usize, e: &tobj::LoadError) -> MeshError {
    use tobj::LoadError as E;
    let line = match e {
        // Raised when an object is closed, after its faces were read: search for them.
        E::FaceVertexOutOfBounds
        | E::FaceTexCoordOutOfBounds
        | E::FaceNormalOutOfBounds
        | E::FaceColorOutOfBounds => find_out_of_bounds_face(data),
        E::InvalidLoadOptionConfig | E::GenericFailure => None,
        // Everything else stops tobj on the line it just read.
        _ => Some(line_of(data, pos)),
    };
    let message = match e {
        E::ReadError => "read error (the file is not valid UTF-8 text?)".to_string(),
        _ => describe(e),
    };
    MeshError::Parse {
        path: path.to_path_buf(),
        line,
        message,
    }
}

/// Builds one mesh with a vertex per distinct (position, normal) index pair; computes
/// smooth normals when the file gave none. None if the indices are inconsistent.
fn build_mesh(m: &tobj::Mesh) -> Option<Mesh> {
    let vertex_count = m.positions.len() / 3;
    let position = |i: u32| -> Option<[f32; 3]> {
        let i = i as usize;
        (i < vertex_count).then(|| {
            [
                m.positions[3 * i],
                m.positions[3 * i + 1],
                m.positions[3 * i + 2],
            ]
        })
    };
    let tri_count = m.indices.len() / 3;
    let has_normals = !m.normal_indices.is_empty() && m.normal_indices.len() == m.indices.len();

    if has_normals {
        let normal_count = m.normals.len() / 3;
        let mut map = std::collections::HashMap::new();
        let mut mesh = Mesh::empty(MeshPrimitive::Triangles);
        for (&pi, &ni) in m.indices[..tri_count * 3].iter().zip(&m.normal_indices) {
            let next = mesh.positions.len() as u32;
            let index = *map.entry((pi, ni)).or_insert(next);
            if index == next {
                mesh.positions.push(position(pi)?);
                let n = ni as usize;
                if n >= normal_count {
                    return None;
                }
                mesh.normals
                    .push([m.normals[3 * n], m.normals[3 * n + 1], m.normals[3 * n + 2]]);
            }
            mesh.indices.push(index);
        }
        return Some(mesh);
    }

    // Smooth normals per position: sum of face cross products (length = 2·area).
    let mut positions = Vec::with_capacity(vertex_count);
    for i in 0..vertex_count as u32 {
        positions.push(position(i)?);
    }
    let mut sums = vec![[0.0f64; 3]; vertex_count];
    let indices: Vec<u32> = m.indices[..tri_count * 3].to_vec();
    for t in indices.chunks_exact(3) {
        if t.iter().any(|&i| i as usize >= vertex_count) {
            return None;
        }
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| positions[i as usize].map(f64::from));
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        for &i in t {
            let s = &mut sums[i as usize];
            for k in 0..3 {
                s[k] += n[k];
            }
        }
    }
    let normals = sums
        .iter()
        .map(|s| {
            let len = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
            if len > 0.0 && len.is_finite() {
                [
                    (s[0] / len) as f32,
                    (s[1] / len) as f32,
                    (s[2] / len) as f32,
                ]
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect();
    Some(Mesh {
        positions,
        normals,
        indices,
        primitive: MeshPrimitive::Triangles,
        front_face_clockwise: false,
    })
}
