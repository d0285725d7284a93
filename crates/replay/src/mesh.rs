//! A URDF's mesh files on the page: found (`package://`, `file://`, absolute or relative to the
//! URDF, [`PackagePath`]), read (STL binary and ASCII, COLLADA, OBJ, with their materials'
//! colours: `mesh-loader`), welded and simplified to [`TRIANGLE_BUDGET`] triangles
//! (meshoptimizer), and written as binary glTF, which the page hands to three.js's `GLTFLoader`.
//! A file is read once per [`MeshLibrary`].

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// The most triangles one mesh file keeps on the page (ours: a published arm's visual meshes
/// hold 10⁴–10⁵ each; 5000 keep the silhouette and a page of ten links near 1 MB).
pub const TRIANGLE_BUDGET: usize = 5000;

/// The largest mesh file read [bytes].
pub const MAX_MESH_BYTES: u64 = 64 << 20;

/// The most triangles a mesh file may hold before simplification.
pub const MAX_MESH_TRIANGLES: usize = 4_000_000;

/// Where `package://NAME/…` is looked for: each directory D of the list as D/NAME/… or, if D is
/// itself called NAME, D/…; then the URDF's own ancestors, the same way. The list is the
/// user's directories (`--package-path`), then `ROS_PACKAGE_PATH`'s.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PackagePath {
    /// The directories, in order.
    pub dirs: Vec<PathBuf>,
}

impl PackagePath {
    /// `dirs`, then the entries of `ROS_PACKAGE_PATH` (`:`-separated).
    pub fn with_environment(dirs: &[PathBuf]) -> Self {
        let mut all = dirs.to_vec();
        if let Some(v) = std::env::var_os("ROS_PACKAGE_PATH") {
            all.extend(std::env::split_paths(&v).filter(|p| !p.as_os_str().is_empty()));
        }
        Self { dirs: all }
    }

    /// The file that `uri` names, for a URDF in `urdf_dir`; an error says where it looked.
    pub fn resolve(&self, uri: &str, urdf_dir: Option<&Path>) -> Result<PathBuf, String> {
        let exists = |p: PathBuf| p.is_file().then_some(p);
        if let Some(rest) = uri.strip_prefix("package://") {
            let (name, rel) = rest.split_once('/').ok_or_else(|| {
                format!("{uri}: a package:// URI needs a package name and a path")
            })?;
            let ancestors = urdf_dir.into_iter().flat_map(Path::ancestors);
            let dirs: Vec<&Path> = self.dirs.iter().map(PathBuf::as_path).collect();
            let mut package = None;
            for d in dirs.into_iter().chain(ancestors) {
                let roots = [
                    Some(d.join(name)),
                    d.file_name()
                        .is_some_and(|f| f == name)
                        .then(|| d.to_path_buf()),
                ];
                for root in roots.into_iter().flatten().filter(|r| r.is_dir()) {
                    if let Some(p) = exists(root.join(rel)) {
                        return Ok(p);
                    }
                    package.get_or_insert(root);
                }
            }
            return Err(match package {
                Some(root) => format!("{uri}: no file {rel} in package \"{name}\" at {}", root.display()),
                None => format!(
                    "{uri}: package \"{name}\" not found in --package-path, ROS_PACKAGE_PATH ({} directories) or above the URDF",
                    self.dirs.len()
                ),
            });
        }
        let path = match uri.strip_prefix("file://") {
            Some(abs) => PathBuf::from(abs),
            None => match urdf_dir {
                Some(d) if Path::new(uri).is_relative() => d.join(uri),
                _ => PathBuf::from(uri),
            },
        };
        exists(path.clone()).ok_or_else(|| format!("{uri}: no file {}", path.display()))
    }
}

/// One mesh file as the page draws it.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// Its name on the page: a hash of its content.
    pub id: String,
    /// Binary glTF: one primitive per material, positions in metres (the URDF's scale
    /// applied), no normals (the loader shades flat).
    pub glb: Vec<u8>,
    /// Triangles kept.
    pub triangles: usize,
    /// Triangles in the file.
    pub source_triangles: usize,
}

/// One material's triangles: colour (None: the file gives none), positions, indices.
struct Part {
    color: Option<[f32; 4]>,
    positions: Vec<[f32; 3]>,
    indices: Vec<u32>,
}

/// Reads `path`, applies `scale`, and keeps at most `budget` triangles.
pub fn load(path: &Path, scale: [f64; 3], budget: usize) -> Result<Mesh, String> {
    let shown = path.display();
    let size = std::fs::metadata(path)
        .map_err(|e| format!("{shown}: {e}"))?
        .len();
    if size > MAX_MESH_BYTES {
        return Err(format!(
            "{shown}: {size} bytes, more than the {MAX_MESH_BYTES} a mesh file may hold"
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| format!("{shown}: {e}"))?;
    let bounded = |p: &Path| -> std::io::Result<Vec<u8>> {
        if std::fs::metadata(p)?.len() > MAX_MESH_BYTES {
            return Err(std::io::Error::other("larger than a mesh file may be"));
        }
        std::fs::read(p)
    };
    let scene = mesh_loader::Loader::default()
        .load_from_slice_with_reader(&bytes, path, bounded)
        .map_err(|e| format!("{shown}: {e}"))?;
    let mut parts: Vec<Part> = Vec::new();
    let mut source_triangles = 0usize;
    for (k, m) in scene.meshes.iter().enumerate() {
        let color = scene
            .materials
            .get(k)
            .and_then(|mat| mat.color.diffuse)
            .filter(|c| c.iter().all(|x| x.is_finite()));
        source_triangles += m.faces.len();
        if source_triangles > MAX_MESH_TRIANGLES {
            return Err(format!("{shown}: more than {MAX_MESH_TRIANGLES} triangles"));
        }
        if let Some(f) = m
            .faces
            .iter()
            .flatten()
            .find(|&&i| i as usize >= m.vertices.len())
        {
            return Err(format!(
                "{shown}: mesh {k} names vertex {f} of {}",
                m.vertices.len()
            ));
        }
        if m.vertices.iter().flatten().any(|x| !x.is_finite()) {
            return Err(format!("{shown}: mesh {k} has a non-finite vertex"));
        }
        let s = scale.map(|x| x as f32);
        let positions = m
            .vertices
            .iter()
            .map(|v| [v[0] * s[0], v[1] * s[1], v[2] * s[2]]);
        let part = match parts.iter_mut().find(|p| p.color == color) {
            Some(p) => p,
            None => {
                parts.push(Part {
                    color,
                    positions: Vec::new(),
                    indices: Vec::new(),
                });
                parts.last_mut().expect("just pushed")
            }
        };
        let base = part.positions.len() as u32;
        part.positions.extend(positions);
        part.indices
            .extend(m.faces.iter().flatten().map(|&i| base + i));
    }
    if source_triangles == 0 {
        return Err(format!("{shown}: no triangles"));
    }
    let mut triangles = 0;
    for p in &mut parts {
        let share = (budget as f64 * (p.indices.len() / 3) as f64 / source_triangles as f64)
            .floor()
            .max(1.0) as usize;
        simplify(p, share);
        triangles += p.indices.len() / 3;
    }
    parts.retain(|p| !p.indices.is_empty());
    let glb = glb(&parts);
    Ok(Mesh {
        id: format!("{:016x}", fnv1a(&glb)),
        glb,
        triangles,
        source_triangles,
    })
}

/// Welds equal vertices, then simplifies to at most `target` triangles: meshoptimizer's
/// topology-preserving simplifier at 1 % of the extent, its sloppy one where that stops
/// short.
fn simplify(p: &mut Part, target: usize) {
    let (count, remap) = meshopt::generate_vertex_remap(&p.positions, Some(&p.indices));
    let positions = meshopt::remap_vertex_buffer(&p.positions, count, &remap);
    let mut indices = meshopt::remap_index_buffer(Some(&p.indices), count, &remap);
    if indices.len() / 3 > target {
        let opts = meshopt::SimplifyOptions::None;
        indices = meshopt::simplify_decoder(&indices, &positions, 3 * target, 0.01, opts, None);
        if indices.len() / 3 > target {
            indices = meshopt::simplify_sloppy_decoder(&indices, &positions, 3 * target, 1.0, None);
        }
    }
    // Keep only the vertices still used.
    let (count, remap) = meshopt::generate_vertex_remap(&positions, Some(&indices));
    p.positions = meshopt::remap_vertex_buffer(&positions, count, &remap);
    p.indices = meshopt::remap_index_buffer(Some(&indices), count, &remap);
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x100000001b3)
    })
}

/// Binary glTF 2.0 of `parts`: one mesh, a primitive per part (positions, u16 or u32
/// indices), a material per part (its colour, or one named "default" for the page to colour).
fn glb(parts: &[Part]) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors, mut materials, mut primitives) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for p in parts {
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        let start = bin.len();
        for v in &p.positions {
            for i in 0..3 {
                lo[i] = lo[i].min(v[i]);
                hi[i] = hi[i].max(v[i]);
                bin.extend_from_slice(&v[i].to_le_bytes());
            }
        }
        views.push(serde_json::json!({"buffer": 0, "byteOffset": start, "byteLength": bin.len() - start, "target": 34962}));
        accessors.push(serde_json::json!({"bufferView": views.len() - 1, "componentType": 5126, "count": p.positions.len(), "type": "VEC3", "min": lo, "max": hi}));
        let start = bin.len();
        let short = p.positions.len() <= u16::MAX as usize;
        for &i in &p.indices {
            if short {
                bin.extend_from_slice(&(i as u16).to_le_bytes());
            } else {
                bin.extend_from_slice(&i.to_le_bytes());
            }
        }
        views.push(serde_json::json!({"buffer": 0, "byteOffset": start, "byteLength": bin.len() - start, "target": 34963}));
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        accessors.push(serde_json::json!({"bufferView": views.len() - 1, "componentType": if short { 5123 } else { 5125 }, "count": p.indices.len(), "type": "SCALAR"}));
        materials.push(match p.color {
            Some(c) => serde_json::json!({"name": "file", "pbrMetallicRoughness": {"baseColorFactor": c, "metallicFactor": 0.1, "roughnessFactor": 0.5}}),
            None => serde_json::json!({"name": "default"}),
        });
        primitives.push(serde_json::json!({"attributes": {"POSITION": accessors.len() - 2}, "indices": accessors.len() - 1, "material": materials.len() - 1}));
    }
    let json = serde_json::json!({
        "asset": {"version": "2.0", "generator": "redundancy replay"},
        "buffers": [{"byteLength": bin.len()}],
        "bufferViews": views, "accessors": accessors, "materials": materials,
        "meshes": [{"primitives": primitives}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0,
    });
    let mut json = json.to_string().into_bytes();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    for word in [
        0x4654_6C67u32,
        2,
        total as u32,
        json.len() as u32,
        0x4E4F_534A,
    ] {
        out.extend_from_slice(&word.to_le_bytes());
    }
    out.extend_from_slice(&json);
    for word in [bin.len() as u32, 0x004E_4942] {
        out.extend_from_slice(&word.to_le_bytes());
    }
    out.extend_from_slice(&bin);
    out
}

/// A file at a scale (the scale's bits).
type MeshKey = (PathBuf, [u64; 3]);

/// The mesh files of the models a run draws, each read once; what could not be read is kept
/// as a warning (its links are drawn by their collision shapes or as capsules).
#[derive(Debug, Default)]
pub struct MeshLibrary {
    /// Where `package://` URIs are looked for.
    pub path: PackagePath,
    /// The triangle budget of each file.
    pub budget: usize,
    cache: Mutex<HashMap<MeshKey, Result<Arc<Mesh>, String>>>,
}

impl MeshLibrary {
    /// A library that looks in `path`, keeping [`TRIANGLE_BUDGET`] triangles per file.
    pub fn new(path: PackagePath) -> Self {
        Self {
            path,
            budget: TRIANGLE_BUDGET,
            cache: Mutex::default(),
        }
    }

    /// Why each file that could not be read was not, sorted.
    pub fn failures(&self) -> Vec<String> {
        let cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        let mut v: Vec<String> = cache.values().filter_map(|r| r.clone().err()).collect();
        v.sort();
        v
    }

    /// The mesh `uri` of a URDF in `urdf_dir` at `scale`, read once.
    pub fn get(
        &self,
        uri: &str,
        urdf_dir: Option<&Path>,
        scale: [f64; 3],
    ) -> Result<Arc<Mesh>, String> {
        let path = self.path.resolve(uri, urdf_dir);
        let key = (
            path.clone().unwrap_or_else(|_| PathBuf::from(uri)),
            scale.map(f64::to_bits),
        );
        let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        cache
            .entry(key)
            .or_insert_with(|| path.and_then(|p| load(&p, scale, self.budget).map(Arc::new)))
            .clone()
    }
}
