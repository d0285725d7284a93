//! Link shapes from URDF against Pinocchio's geometry models (`scripts/make_geometry_fixtures.py`):
//! each shape's link, body, placement in the body's frame and size; a link's visual shapes,
//! and its collision ones too where its visuals are meshes or absent.

use rbd::geometry::Source;
use rbd::{load_urdf_file, load_urdf_str, Shape};
use serde_json::Value;

fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn fixture() -> Value {
    let path = root().join("fixtures/rbd/geometry.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn same_shape(got: &Shape, want: &Value) -> bool {
    let close = |a: f64, b: &Value| (a - b.as_f64().unwrap()).abs() < 1e-12;
    match (got, want["kind"].as_str().unwrap()) {
        (Shape::Box { size }, "box") => size
            .iter()
            .zip(numbers(&want["size"]))
            .all(|(a, b)| (a - b).abs() < 1e-12),
        (Shape::Cylinder { radius, length }, "cylinder") => {
            close(*radius, &want["radius"]) && close(*length, &want["length"])
        }
        (Shape::Sphere { radius }, "sphere") => close(*radius, &want["radius"]),
        (Shape::Mesh { scale, .. }, "mesh") => scale
            .iter()
            .zip(numbers(&want["scale"]))
            .all(|(a, b)| (a - b).abs() < 1e-12),
        _ => false,
    }
}

/// Pinocchio's objects of `link` of one kind (visual or collision).
fn of<'a>(objects: &'a Value, link: &str) -> Vec<&'a Value> {
    objects
        .as_array()
        .map(|a| a.iter().filter(|o| o["link"] == link).collect())
        .unwrap_or_default()
}

#[test]
fn shapes_match_pinocchio() {
    let f = fixture();
    for (name, entry) in f["models"].as_object().unwrap() {
        let model = load_urdf_file(root().join(entry["urdf"].as_str().unwrap())).unwrap();
        assert!(!model.geometry.is_empty(), "{name}: no shapes read");
        let mut links: Vec<&str> = model.geometry.iter().map(|g| g.link.as_str()).collect();
        links.dedup();
        let mut compared = 0;
        for (link, source) in links
            .iter()
            .flat_map(|l| [(*l, Source::Visual), (*l, Source::Collision)])
        {
            let ours: Vec<_> = model
                .geometry
                .iter()
                .filter(|g| g.link == link && g.source == source)
                .collect();
            if ours.is_empty() {
                continue;
            }
            let kind = match source {
                Source::Visual => "visual",
                Source::Collision => "collision",
            };
            let want = of(&entry[kind], link);
            assert_eq!(ours.len(), want.len(), "{name}: {link}'s {kind} shapes");
            for (g, w) in ours.iter().zip(&want) {
                assert_eq!(
                    g.body.map(|b| b as i64),
                    w["body"].as_i64(),
                    "{name}: {link}: body"
                );
                let t = numbers(&w["translation"]);
                for k in 0..3 {
                    assert!(
                        (g.placement.translation[k] - t[k]).abs() < 1e-9,
                        "{name}: {link}: translation {:?} vs {t:?}",
                        g.placement.translation
                    );
                    let row = numbers(&w["rotation"][k]);
                    for (j, r) in row.iter().enumerate() {
                        assert!(
                            (g.placement.rotation[(k, j)] - r).abs() < 1e-9,
                            "{name}: {link}: rotation"
                        );
                    }
                }
                assert!(
                    same_shape(&g.shape, &w["shape"]),
                    "{name}: {link}: {:?} vs {}",
                    g.shape,
                    w["shape"]
                );
                compared += 1;
            }
        }
        // Every link with a primitive in Pinocchio's visual model has it drawn from there.
        for w in entry["visual"].as_array().unwrap() {
            let link = w["link"].as_str().unwrap();
            if w["shape"]["kind"] != "mesh" {
                assert!(
                    model
                        .geometry
                        .iter()
                        .any(|g| g.link == link && g.source == Source::Visual),
                    "{name}: {link}'s visual primitives not read"
                );
            }
        }
        assert!(compared >= 4, "{name}: {compared} shapes compared");
    }
}

#[test]
fn a_mesh_link_is_drawn_from_its_collision_box() {
    let m = load_urdf_file(root().join("crates/rbd/tests/models/shapes.urdf")).unwrap();
    // Its visual mesh, and its collision box to draw where the mesh file cannot be read.
    let fore: Vec<_> = m.geometry.iter().filter(|g| g.link == "fore").collect();
    assert_eq!(fore.len(), 2);
    assert_eq!(fore[0].source, Source::Visual);
    assert!(matches!(fore[0].shape, Shape::Mesh { .. }));
    assert_eq!(fore[1].source, Source::Collision);
    assert!(matches!(fore[1].shape, Shape::Box { .. }));
    // The fixed flange's cylinder moves with the wrist's body.
    let flange = m.geometry.iter().find(|g| g.link == "flange").unwrap();
    assert_eq!(flange.body, m.frames[m.frame_id("wrist").unwrap()].body);
}

const ARM: &str = r#"<robot name="a">
  <link name="base"/>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    GEOMETRY
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"#;

fn arm(geometry: &str) -> rbd::Model {
    load_urdf_str(&ARM.replace("GEOMETRY", geometry), "arm.urdf").unwrap()
}

#[test]
fn a_capsule_loads() {
    let m = arm(r#"<visual><geometry><capsule radius="0.02" length="0.3"/></geometry></visual>"#);
    assert_eq!(
        m.geometry[0].shape,
        Shape::Capsule {
            radius: 0.02,
            length: 0.3
        }
    );
}

#[test]
fn a_bad_size_is_named_and_left_out_while_the_model_loads() {
    let m = arm(
        r#"<visual><geometry><cylinder radius="-0.02" length="0.3"/></geometry></visual>
        <visual><geometry><sphere radius="0.05"/></geometry></visual>"#,
    );
    assert_eq!(m.geometry.len(), 1, "the sphere stays");
    let w = m.warnings.join("\n");
    assert!(
        w.contains("arm.urdf")
            && w.contains("link \"l1\"")
            && w.contains("cylinder radius = -0.02"),
        "{w}"
    );
    // Text where a number belongs: the shapes are not read, the dynamics are.
    let m = arm(r#"<visual><geometry><box size="0.1 wide 0.1"/></geometry></visual>"#);
    assert!(m.geometry.is_empty());
    assert_eq!(m.nv(), 1);
    assert!(
        m.warnings.iter().any(|w| w.contains("geometry not read")),
        "{:?}",
        m.warnings
    );
}

#[test]
fn built_in_models_have_no_shapes() {
    assert!(rbd::builtin::iiwa7(0.0).geometry.is_empty());
}
