//! Mesh files on the page: found, read (STL binary and ASCII, COLLADA, OBJ), simplified to the
//! budget, written as valid binary glTF, drawn once per page and once per directory.

use replay::mesh::{load, MeshLibrary, PackagePath, MAX_MESH_BYTES, TRIANGLE_BUDGET};
use serde_json::Value;
use std::path::{Path, PathBuf};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn fixtures() -> PathBuf {
    Path::new(ROOT).join("fixtures/meshes")
}

fn erd() -> PathBuf {
    fixtures().join("example-robot-data/robots")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("redundancy-mesh-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The glTF JSON of a GLB, after checking its header and chunk lengths.
fn gltf(glb: &[u8]) -> Value {
    let word = |i: usize| u32::from_le_bytes(glb[i..i + 4].try_into().unwrap()) as usize;
    assert_eq!(&glb[0..4], b"glTF");
    assert_eq!(word(4), 2);
    assert_eq!(word(8), glb.len());
    let json_len = word(12);
    assert_eq!(&glb[16..20], b"JSON");
    assert_eq!(json_len % 4, 0);
    let bin_at = 20 + json_len;
    assert_eq!(&glb[bin_at + 4..bin_at + 8], b"BIN\0");
    let bin_len = word(bin_at);
    assert_eq!(bin_at + 8 + bin_len, glb.len());
    let v: Value = serde_json::from_slice(&glb[20..bin_at]).unwrap();
    assert_eq!(
        v["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
        bin_len
    );
    // Every accessor fits its view, every view the buffer; indices name existing vertices.
    let bin = &glb[bin_at + 8..];
    for p in v["meshes"][0]["primitives"].as_array().unwrap() {
        let acc = |i: &Value| &v["accessors"][i.as_u64().unwrap() as usize];
        let (pos, idx) = (acc(&p["attributes"]["POSITION"]), acc(&p["indices"]));
        let nv = pos["count"].as_u64().unwrap() as usize;
        let view = &v["bufferViews"][idx["bufferView"].as_u64().unwrap() as usize];
        let (off, len) = (
            view["byteOffset"].as_u64().unwrap() as usize,
            view["byteLength"].as_u64().unwrap() as usize,
        );
        assert!(off + len <= bin.len());
        let short = idx["componentType"] == 5123;
        let width = if short { 2 } else { 4 };
        assert_eq!(len, width * idx["count"].as_u64().unwrap() as usize);
        for k in (off..off + len).step_by(width) {
            let i = if short {
                u16::from_le_bytes(bin[k..k + 2].try_into().unwrap()) as usize
            } else {
                u32::from_le_bytes(bin[k..k + 4].try_into().unwrap()) as usize
            };
            assert!(i < nv, "index {i} of {nv} vertices");
        }
    }
    v
}

fn extent(v: &Value) -> Vec<f64> {
    let acc = &v["accessors"][0];
    (0..3)
        .map(|i| acc["max"][i].as_f64().unwrap() - acc["min"][i].as_f64().unwrap())
        .collect()
}

#[test]
fn package_uris_are_found_as_ros_finds_them() {
    let urdf_dir = Path::new(ROOT).join("fixtures/rbd");
    let uri = "package://example-robot-data/robots/panda_description/meshes/collision/link0.stl";
    let want = erd().join("panda_description/meshes/collision/link0.stl");
    // A directory that holds the package, and the package's own directory.
    for dir in [fixtures(), fixtures().join("example-robot-data")] {
        let p = PackagePath { dirs: vec![dir] };
        assert_eq!(p.resolve(uri, Some(&urdf_dir)).unwrap(), want);
    }
    // Above the URDF: a URDF inside the package needs no path at all.
    let inside = erd().join("panda_description/urdf");
    let none = PackagePath::default();
    assert_eq!(none.resolve(uri, Some(&inside)).unwrap(), want);
    // Not found: the package and where it looked.
    let e = none.resolve(uri, Some(&urdf_dir)).unwrap_err();
    assert!(
        e.contains("package \"example-robot-data\" not found"),
        "{e}"
    );
    let e = none.resolve("package://nameonly", None).unwrap_err();
    assert!(e.contains("needs a package name and a path"), "{e}");
    // Relative to the URDF, file://, absolute.
    let rel = none
        .resolve(
            "../meshes/example-robot-data/robots/solo_description/meshes/cube.obj",
            Some(&urdf_dir),
        )
        .unwrap();
    assert!(rel.is_file());
    let abs = want.display().to_string();
    assert!(none.resolve(&format!("file://{abs}"), None).is_ok());
    assert!(none.resolve(&abs, Some(&urdf_dir)).is_ok());
    let e = none.resolve("missing.stl", Some(&urdf_dir)).unwrap_err();
    assert!(e.contains("missing.stl: no file"), "{e}");
}

#[test]
fn ros_package_path_is_searched_after_the_given_directories() {
    // Read in this process only: no other test of this file sets it.
    let first = tmp("first");
    let p = PackagePath::with_environment(std::slice::from_ref(&first));
    assert_eq!(p.dirs[0], first);
    let from_env: Vec<PathBuf> = std::env::var_os("ROS_PACKAGE_PATH")
        .map(|v| {
            std::env::split_paths(&v)
                .filter(|p| !p.as_os_str().is_empty())
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(&p.dirs[1..], &from_env[..]);
}

#[test]
fn binary_stl_keeps_every_triangle_under_the_budget_and_simplifies_above_it() {
    let file = erd().join("panda_description/meshes/collision/link0.stl");
    let m = load(&file, [1.0; 3], TRIANGLE_BUDGET).unwrap();
    // Binary STL: 84-byte header and count, 50 bytes a triangle.
    let n = (std::fs::metadata(&file).unwrap().len() as usize - 84) / 50;
    assert_eq!(m.source_triangles, n);
    assert_eq!(m.triangles, n, "under the budget nothing is lost");
    let v = gltf(&m.glb);
    let size = extent(&v);
    // The Panda's base: about 0.2 m across, 0.15 m high.
    assert!(size.iter().all(|x| *x > 0.1 && *x < 0.3), "{size:?}");
    for budget in [100, 40] {
        let small = load(&file, [1.0; 3], budget).unwrap();
        assert!(
            small.triangles <= budget && small.triangles > budget / 4,
            "{}",
            small.triangles
        );
        // The silhouette stays: the extent moves by less than a tenth.
        let e = extent(&gltf(&small.glb));
        for i in 0..3 {
            assert!((e[i] - size[i]).abs() < 0.1 * size[i], "{e:?} vs {size:?}");
        }
    }
    // A header that begins with "solid" does not make a binary STL ASCII.
    let finger = erd().join("panda_description/meshes/collision/finger.stl");
    let head = std::fs::read(&finger).unwrap();
    let f = load(&finger, [1.0; 3], TRIANGLE_BUDGET).unwrap();
    assert_eq!(f.source_triangles, (head.len() - 84) / 50);
}

#[test]
fn ascii_stl_is_read_and_scaled() {
    let d = tmp("ascii");
    let file = d.join("tetra.stl");
    let facet = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        format!(
            "facet normal 0 0 0\n outer loop\n  vertex {} {} {}\n  vertex {} {} {}\n  vertex {} {} {}\n endloop\nendfacet\n",
            a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]
        )
    };
    let (o, x, y, z) = ([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    let text = format!(
        "solid tetra\n{}{}{}{}endsolid tetra\n",
        facet(o, y, x),
        facet(o, x, z),
        facet(o, z, y),
        facet(x, y, z)
    );
    std::fs::write(&file, text).unwrap();
    let m = load(&file, [0.5, 2.0, 0.001], TRIANGLE_BUDGET).unwrap();
    assert_eq!((m.source_triangles, m.triangles), (4, 4));
    let v = gltf(&m.glb);
    assert_eq!(v["accessors"][0]["count"], 4, "welded: 4 vertices, not 12");
    let e = extent(&v);
    assert!((e[0] - 0.5).abs() < 1e-6 && (e[1] - 2.0).abs() < 1e-6 && (e[2] - 0.001).abs() < 1e-9);
}

#[test]
fn collada_keeps_its_materials_colours_and_obj_reads() {
    let dae = load(
        &erd().join("panda_description/meshes/visual/finger.dae"),
        [1.0; 3],
        TRIANGLE_BUDGET,
    )
    .unwrap();
    let v = gltf(&dae.glb);
    let colours: Vec<&Value> = v["materials"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["name"] == "file")
        .map(|m| &m["pbrMetallicRoughness"]["baseColorFactor"])
        .collect();
    assert!(colours.len() >= 2, "the finger's two materials: {v}");
    assert!(dae.triangles > 100 && dae.triangles <= TRIANGLE_BUDGET);
    let obj = load(
        &erd().join("solo_description/meshes/cube.obj"),
        [0.1; 3],
        TRIANGLE_BUDGET,
    )
    .unwrap();
    assert_eq!(obj.triangles, 12, "a cube");
    let e = extent(&gltf(&obj.glb));
    assert!(e.iter().all(|x| (x - 0.1).abs() < 1e-6), "{e:?}");
}

#[test]
fn bad_files_are_refused_by_name() {
    let d = tmp("bad");
    let garbage = d.join("garbage.stl");
    std::fs::write(&garbage, b"not a mesh at all").unwrap();
    let e = load(&garbage, [1.0; 3], 10).unwrap_err();
    assert!(e.starts_with(&garbage.display().to_string()), "{e}");
    let unknown = d.join("mesh.xyz");
    std::fs::write(&unknown, b"1 2 3").unwrap();
    assert!(load(&unknown, [1.0; 3], 10)
        .unwrap_err()
        .contains("mesh.xyz"));
    // Bounded before it is read: a sparse file one byte over the limit.
    let big = d.join("big.stl");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(MAX_MESH_BYTES + 1)
        .unwrap();
    let e = load(&big, [1.0; 3], 10).unwrap_err();
    assert!(e.contains("more than the"), "{e}");
    let e = load(&d.join("absent.stl"), [1.0; 3], 10).unwrap_err();
    assert!(e.contains("absent.stl"), "{e}");
}

/// The panda of `fixtures/rbd/panda_fingers.urdf` on a page, its meshes from the fixtures.
fn panda_trace<'a>(
    model: &'a rbd::Model,
    samples: &'a [sim::Sample],
    meshes: Option<&'a MeshLibrary>,
) -> replay::Trace<'a> {
    replay::Trace {
        name: "panda".into(),
        caption: String::new(),
        samples,
        model,
        frame: model.tip_frame(),
        circle: None,
        expected_normal_force: None,
        meshes,
    }
}

fn page_data(html: &str) -> Value {
    let start = html.find("id=\"replay-data\">").unwrap() + "id=\"replay-data\">".len();
    let end = start + html[start..].find("</script>").unwrap();
    serde_json::from_str(&html[start..end].replace("<\\/", "</")).unwrap()
}

/// A short generic trial of the URDF `file`: its (reduced) model and samples.
fn trial(file: &Path) -> (rbd::Model, Vec<sim::Sample>) {
    let cfg = sim::TrialConfig::new(file.to_str().unwrap(), 0.2);
    let model = cfg.robot.load().unwrap();
    (model, sim::run_trial(&cfg, &mut |_| {}).unwrap().samples)
}

#[test]
fn a_page_draws_visual_meshes_else_collision_meshes_each_stored_once() {
    let (model, s) = trial(&Path::new(ROOT).join("fixtures/rbd/panda_fingers.urdf"));
    let lib = MeshLibrary::new(PackagePath {
        dirs: vec![fixtures()],
    });
    let d = page_data(&replay::page("p", &[panda_trace(&model, &s, Some(&lib))]));
    let shapes = d["traces"][0]["shapes"].as_array().unwrap();
    let meshes = d["meshes"].as_object().unwrap();
    // Eight links by their collision STLs (their DAEs are not in the fixtures), the two
    // fingers by their visual DAE: one mesh for both.
    assert_eq!(shapes.len(), 11, "{shapes:?}");
    assert!(shapes.iter().all(|k| k["kind"] == "mesh"));
    assert_eq!(meshes.len(), 10, "link0–7, hand, one finger");
    for k in shapes {
        assert!(meshes.contains_key(k["mesh"].as_str().unwrap()));
    }
    assert_eq!(
        lib.failures().len(),
        9,
        "the nine visual DAEs not committed"
    );
    assert!(
        lib.failures()[0].contains("no file robots/panda_description/meshes/visual/"),
        "{:?}",
        lib.failures()
    );
    // Without the library, or with the files missing: as before, the fingers by their
    // collision boxes, the rest as capsules, no meshes.
    let plain = page_data(&replay::page("p", &[panda_trace(&model, &s, None)]));
    let boxes = plain["traces"][0]["shapes"].as_array().unwrap();
    assert_eq!(boxes.len(), 8);
    assert!(boxes.iter().all(|k| k["kind"] == "box"));
    assert_eq!(plain["meshes"].as_object().unwrap().len(), 0);
    // A directory: two pages, four traces, each mesh written once, the data once per trace.
    let dir = tmp("shared");
    let mut a = replay::encode(&panda_trace(&model, &s, Some(&lib)));
    let mut b = a.clone();
    replay::share(&dir, "one", &mut a).unwrap();
    replay::share(&dir, "two", &mut b).unwrap();
    let page = replay::html("t", &[a.clone(), b], replay::Script::File("replay.js"));
    let count = |sub: &str| std::fs::read_dir(dir.join(sub)).unwrap().count();
    assert_eq!((count("data"), count("meshes")), (2, 10));
    let pd = page_data(&page);
    assert_eq!(
        pd["traces"],
        serde_json::json!([{"ref": "one"}, {"ref": "two"}])
    );
    assert_eq!(pd["meshes"], serde_json::json!({}));
    for src in ["data/one.js", "data/two.js"] {
        assert!(page.contains(&format!("<script src=\"{src}\">")), "{src}");
    }
    assert_eq!(
        page.matches("<script src=\"meshes/").count(),
        10,
        "each mesh once"
    );
    // Inline, the same trace carries its meshes in the page.
    let inline = page_data(&replay::html("t", &[a], replay::Script::Inline));
    assert_eq!(inline["meshes"].as_object().unwrap().len(), 10);
}

#[test]
fn urdf_material_colours_reach_the_page() {
    let urdf = r#"<robot name="c">
      <material name="blue"><color rgba="0 0 1 1"/></material>
      <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry>
        <material name="blue"/></visual></link>
      <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
        <visual><geometry><cylinder radius="0.02" length="0.3"/></geometry>
        <material name="own"><color rgba="1 0.5 0 0.8"/></material></visual></link>
      <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="10" velocity="1"/></joint></robot>"#;
    let file = tmp("colour").join("c.urdf");
    std::fs::write(&file, urdf).unwrap();
    let (model, s) = trial(&file);
    let colours: Vec<_> = model.geometry.iter().map(|g| g.color).collect();
    assert_eq!(
        colours,
        vec![Some([0.0, 0.0, 1.0, 1.0]), Some([1.0, 0.5, 0.0, 0.8])]
    );
    let d = page_data(&replay::page("c", &[panda_trace(&model, &s, None)]));
    let shapes = d["traces"][0]["shapes"].as_array().unwrap();
    assert_eq!(shapes[0]["color"], serde_json::json!([0.0, 0.0, 1.0, 1.0]));
    assert_eq!(shapes[1]["color"], serde_json::json!([1.0, 0.5, 0.0, 0.8]));
}
