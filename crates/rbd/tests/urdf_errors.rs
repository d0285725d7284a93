//! Bad URDF files get a clear error naming the file, the element and the value, never a panic.

use rbd::{load_urdf_file, load_urdf_str, ModelError};

fn arm(joint_type: &str, extra_link: &str, mass: &str, inertia: &str, origin: &str) -> String {
    format!(
        r#"<robot name="t">
  <link name="base"/>
  <link name="a">
    <inertial><mass value="{mass}"/><inertia {inertia}/></inertial>
  </link>
  {extra_link}
  <joint name="j1" type="{joint_type}">
    <parent link="base"/>
    <child link="a"/>
    <origin xyz="{origin}"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>"#
    )
}

const INERTIA: &str = r#"ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1""#;

fn err(text: &str) -> String {
    load_urdf_str(text, "bad.urdf").unwrap_err().to_string()
}

#[test]
fn a_valid_arm_loads() {
    let m = load_urdf_str(&arm("revolute", "", "1", INERTIA, "0 0 0.1"), "ok.urdf").unwrap();
    assert_eq!(m.nv(), 1);
    assert_eq!(m.joints[0].limits.effort, 10.0);
}

#[test]
fn an_empty_file_says_so() {
    for text in ["", "  \n\t "] {
        let e = err(text);
        assert!(
            e.contains("bad.urdf") && e.contains("the file is empty"),
            "{e}"
        );
    }
}

#[test]
fn malformed_xml() {
    let e = err("<robot name=\"t\"><link name=\"a\"></robot>");
    assert!(e.contains("bad.urdf") && e.contains("malformed"), "{e}");
}

#[test]
fn unknown_parent_or_child() {
    let text = arm("revolute", "", "1", INERTIA, "0 0 0")
        .replace("<child link=\"a\"/>", "<child link=\"nope\"/>");
    let e = err(&text);
    assert!(
        e.contains("joint \"j1\"") && e.contains("child link \"nope\"") && e.contains("bad.urdf:7"),
        "{e}"
    );
    let text = arm("revolute", "", "1", INERTIA, "0 0 0")
        .replace("<parent link=\"base\"/>", "<parent link=\"ghost\"/>");
    assert!(err(&text).contains("parent link \"ghost\""));
}

#[test]
fn loops_and_roots() {
    // b is a second root
    let e = err(&arm(
        "revolute",
        "<link name=\"b\"/>",
        "1",
        INERTIA,
        "0 0 0",
    ));
    assert!(
        e.contains("more than one root") && e.contains("\"b\""),
        "{e}"
    );
    // a closes a loop back to base: base has a parent, no root remains
    let text = arm("revolute", "", "1", INERTIA, "0 0 0").replace(
        "</robot>",
        r#"<joint name="back" type="fixed"><parent link="a"/><child link="base"/></joint></robot>"#,
    );
    assert!(err(&text).contains("no root link"), "{}", err(&text));
    // a link with two parent joints
    let text = arm("revolute", "<link name=\"b\"/>", "1", INERTIA, "0 0 0").replace(
        "</robot>",
        r#"<joint name="j2" type="fixed"><parent link="base"/><child link="b"/></joint>
           <joint name="j3" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#,
    );
    let e = err(&text);
    assert!(
        e.contains("\"j2\"") && e.contains("\"j3\"") && e.contains("loop"),
        "{e}"
    );
}

#[test]
fn unsupported_joint_types_are_named() {
    for ty in ["floating", "planar"] {
        let e = err(&arm(ty, "", "1", INERTIA, "0 0 0"));
        assert!(
            e.contains(&format!("\"{ty}\" is not supported")) && e.contains("joint \"j1\""),
            "{e}"
        );
    }
}

#[test]
fn bad_numbers() {
    let e = err(&arm("revolute", "", "-2", INERTIA, "0 0 0"));
    assert!(e.contains("link \"a\"") && e.contains("mass = -2"), "{e}");
    let e = err(&arm("revolute", "", "NaN", INERTIA, "0 0 0"));
    assert!(
        e.contains("mass = NaN") && e.contains("not a finite"),
        "{e}"
    );
    let e = err(&arm("revolute", "", "1", INERTIA, "0 inf 0"));
    assert!(
        e.contains("joint \"j1\"") && e.contains("origin xyz = inf"),
        "{e}"
    );
    let e = err(&arm(
        "revolute",
        "",
        "1",
        r#"ixx="1" ixy="0" ixz="0" iyy="-1" iyz="0" izz="1""#,
        "0 0 0",
    ));
    assert!(
        e.contains("link \"a\"") && e.contains("not positive semi-definite"),
        "{e}"
    );
    let e = err(&arm(
        "revolute",
        "",
        "1",
        r#"ixx="1" ixy="5" ixz="0" iyy="1" iyz="0" izz="1""#,
        "0 0 0",
    ));
    assert!(e.contains("not positive semi-definite"), "{e}");
    let e = err(&arm("revolute", "", "1", INERTIA, "0 0 0")
        .replace("axis xyz=\"0 0 1\"", "axis xyz=\"0 0 0\""));
    assert!(e.contains("zero length"), "{e}");
    let e = err(&arm("revolute", "", "1", INERTIA, "0 0 0")
        .replace("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\""));
    assert!(e.contains("lower = 1 is above upper = -1"), "{e}");
}

#[test]
fn missing_file_and_unknown_frame() {
    let e = load_urdf_file("/no/such/robot.urdf").unwrap_err();
    assert!(matches!(e, ModelError::Io { .. }) && e.to_string().contains("/no/such/robot.urdf"));
    let m = rbd::builtin::iiwa7(0.06);
    let e = m.frame_id("hand").unwrap_err().to_string();
    assert!(
        e.contains("unknown frame \"hand\"") && e.contains("tool"),
        "{e}"
    );
}

#[test]
fn fixed_links_merge_into_their_parent() {
    let m = rbd::builtin::iiwa7(0.06);
    assert_eq!(m.nv(), 7);
    // flange and tool are massless frames on body 6; the 23.9 kg datasheet mass minus the base.
    assert!(
        (m.mass() - (23.9 - 4.855658)).abs() < 0.01,
        "mass {}",
        m.mass()
    );
    let f = &m.frames[m.frame_id("tool").unwrap()];
    assert_eq!(f.body, Some(6));
    assert!((f.placement.translation.z - 0.095).abs() < 1e-15);
}

#[test]
fn reading_is_bounded_in_size_and_depth() {
    // An endless file is refused after the size limit, not read into memory without end.
    let e = load_urdf_file("/dev/zero").unwrap_err().to_string();
    assert!(
        e.contains("/dev/zero") && e.contains("larger than the limit of 64 MiB"),
        "{e}"
    );
    // 100 000 nested elements: refused at the depth limit, no stack overflow.
    let deep = format!(
        "<robot name=\"t\">{}{}</robot>",
        "<a>".repeat(100_000),
        "</a>".repeat(100_000)
    );
    let e = err(&deep);
    assert!(
        e.contains("nested deeper than the limit of 64") && e.contains("line 1"),
        "{e}"
    );
    let e = err("<robot name=\"t\">\n<link name=\"a\">\n</robot>");
    assert!(e.contains("line 3"), "where the XML breaks: {e}");
}

#[test]
fn elements_that_change_nothing_never_stop_a_load() {
    let extra = r#"<link name="b"><visual><geometry><mesh filename="package://x/y.dae"/></geometry>
      <material name="m"><texture/></material></visual><collision><geometry><sphere/></geometry></collision></link>
      <joint name="f" type="fixed"><parent link="a"/><child link="b"/></joint>
      <gazebo><plugin name="p" filename="libp.so"><weird/></plugin></gazebo>
      <transmission name="t"><type>x</type></transmission>"#;
    let m = load_urdf_str(&arm("revolute", extra, "1", INERTIA, "0 0 0.1"), "ok.urdf").unwrap();
    assert_eq!(m.nv(), 1);
    assert!(m.frame_id("b").is_ok());
}

#[test]
fn a_slightly_negative_inertia_loads_with_a_warning_a_clearly_negative_one_does_not() {
    let tiny = r#"ixx="1e-4" ixy="1.0000001e-4" ixz="0" iyy="1e-4" iyz="0" izz="1e-4""#;
    let m = load_urdf_str(&arm("revolute", "", "1", tiny, "0 0 0.1"), "cad.urdf").unwrap();
    assert_eq!(m.warnings.len(), 1);
    assert!(
        m.warnings[0].contains("link \"a\"") && m.warnings[0].contains("negative"),
        "{:?}",
        m.warnings
    );
    let bad = r#"ixx="1" ixy="3" ixz="0" iyy="1" iyz="0" izz="1""#;
    let e = err(&arm("revolute", "", "1", bad, "0 0 0.1"));
    assert!(e.contains("not positive semi-definite"), "{e}");
}

/// A chain of `n` joints of `joint_type`.
fn chain(n: usize, joint_type: &str) -> String {
    let mut t = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        t.push_str(&format!(
            "<link name=\"l{i}\"><inertial><mass value=\"1\"/><inertia {INERTIA}/></inertial></link>\n\
             <joint name=\"j{i}\" type=\"{joint_type}\"><parent link=\"l{}\"/><child link=\"l{i}\"/>\
             <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n",
            i - 1
        ));
    }
    t + "</robot>"
}

#[test]
fn joint_counts_are_bounded_at_load_before_parsing() {
    // The library's limit loads; one more moving joint is refused, naming the limit and line.
    let ok = load_urdf_str(&chain(rbd::MAX_DOF, "revolute"), "chain.urdf").unwrap();
    assert_eq!(ok.nv(), rbd::MAX_DOF);
    let e = err(&chain(rbd::MAX_DOF + 1, "revolute"));
    assert!(
        e.contains("bad.urdf")
            && e.contains("more than 64 moving joints")
            && e.contains("line 132"),
        "{e}"
    );
    // Fixed joints do not count as moving ones, but links and joints together are bounded.
    let e = err(&chain(200, "fixed"));
    assert!(
        !e.contains("more than"),
        "200 fixed joints are not too many: {e}"
    );
    for (n, kind, want) in [
        (100_000, "revolute", "more than 64 moving joints"),
        (100_000, "fixed", "more than 4096 links and joints"),
    ] {
        let text = chain(n, kind);
        let t = std::time::Instant::now();
        let e = err(&text);
        let ms = t.elapsed().as_secs_f64() * 1e3;
        assert!(e.contains(want), "{e}");
        // Refused within the first few hundred elements of the text, not after parsing it.
        assert!(ms < 500.0, "{n} {kind} joints refused after {ms:.0} ms");
    }
}

#[test]
fn one_resolver_names_built_ins_and_files_and_refuses_the_rest() {
    use rbd::builtin::resolve;
    let m = resolve("iiwa7", Some(0.1)).unwrap();
    let tool = m.frame_id("tool").unwrap();
    let flange = m.frame_id("flange").unwrap();
    let mut d = rbd::Data::new(&m);
    rbd::forward_kinematics(&m, &mut d, &nalgebra::DVector::from_vec(m.home.clone()));
    let gap =
        rbd::frame_pose(&m, &d, tool).translation - rbd::frame_pose(&m, &d, flange).translation;
    assert!(
        (gap.norm() - 0.1).abs() < 1e-12,
        "the tool frame 0.1 m beyond the flange: {gap}"
    );
    let urdf = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/panda/panda.urdf"
    );
    assert_eq!(resolve(urdf, None).unwrap().nv(), 7);
    for (spec, tool, want) in [
        (
            "iiwa8",
            None,
            "\"iiwa8\" is neither a built-in model (iiwa7, iiwa7-explicit, planar3r)",
        ),
        ("/tmp", None, "\"/tmp\" is neither a built-in model"),
        (urdf, Some(0.1), "only built-in models take a tool length"),
        (
            "iiwa7",
            Some(f64::NAN),
            "tool length NaN m: must be a finite length in [0, 0.5] m",
        ),
        ("iiwa7", Some(0.6), "tool length 0.6 m"),
    ] {
        let e = resolve(spec, tool).unwrap_err().to_string();
        assert!(e.contains(want), "{spec}: {e}");
    }
}
