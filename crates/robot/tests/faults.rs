//! Fault files: the shipped example parses, every kind has its name, bad files are refused
//! naming the fault and the field.

use robot::faults::{Direction, FaultKind, Faults, Injector};

#[test]
fn the_example_fault_file_declares_every_kind() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/faults/every-fault.toml"
    );
    let f = Faults::from_file(std::path::Path::new(path)).unwrap();
    for kind in FaultKind::ALL {
        assert!(f.fault.iter().any(|x| x.kind == kind), "{kind:?} missing");
    }
    assert!(f.fault.iter().any(|x| x.direction == Direction::Command));
}

#[test]
fn bad_fault_files_are_named() {
    for (text, words) in [
        ("[[fault]]\nkind = \"melt\"", "unknown variant `melt`"),
        (
            "[[fault]]\nkind = \"drop\"\nrate = 1.5",
            "fault[0] (drop): rate = 1.5 must be in [0, 1]",
        ),
        (
            "[[fault]]\nkind = \"delay\"",
            "fault[0] (delay): delay_ms = None",
        ),
        (
            "[[fault]]\nkind = \"drop\"\ndelay_ms = 3.0",
            "delay_ms applies to delay only",
        ),
        (
            "[[fault]]\nkind = \"stop\"\nduration_s = -1.0",
            "duration_s = -1 must be > 0",
        ),
        (
            "[[fault]]\nkind = \"nan_state\"\ndirection = \"command\"",
            "applies to drop, corrupt and duplicate",
        ),
        (
            "[[fault]]\nkind = \"drop\"\nrat = 0.1",
            "unknown field `rat`",
        ),
    ] {
        let e = Faults::from_toml(text).unwrap_err();
        assert!(e.contains(words), "{text}: {e}");
    }
}

#[test]
fn injection_is_seeded_and_windowed() {
    let text = "seed = 9\n[[fault]]\nkind = \"drop\"\nrate = 0.3\nstart_s = 1.0\nduration_s = 1.0";
    let draw = || {
        let mut i = Injector::new(Faults::from_toml(text).unwrap());
        (0..3000)
            .map(|k| {
                i.hits(FaultKind::Drop, Direction::State, k as f64 * 0.001)
                    .is_some()
            })
            .collect::<Vec<_>>()
    };
    let a = draw();
    assert_eq!(a, draw(), "the same seed, the same faults");
    assert!(a[..1000].iter().all(|x| !x) && a[2000..].iter().all(|x| !x));
    let n = a[1000..2000].iter().filter(|x| **x).count();
    assert!((240..360).contains(&n), "{n} of 1000 at rate 0.3");
}
