//! The wire format: round trips, sizes, and a fuzz of malformed datagrams that never panics.

use proptest::prelude::*;
use robot::protocol::*;

fn state(seed: u64) -> State {
    let mut s = State {
        sequence: seed,
        joints: 7,
        token: 0x5eed ^ seed,
        time_s: seed as f64 * 0.005,
        session: Session::Commanding,
        quality: Quality::Good,
        round_trip_us: 42,
        missed: 3,
        ..State::default()
    };
    for j in 0..7 {
        s.q[j] = 0.1 * j as f64 + seed as f64;
        s.qd[j] = -0.2 * j as f64;
        s.tau_measured[j] = 3.0 * j as f64;
        s.tau_external[j] = -1.5;
    }
    s.wrench_external = [1.0, 2.0, 3.0, 0.1, 0.2, 0.3];
    s
}

#[test]
fn messages_round_trip_at_their_fixed_sizes() {
    let mut buf = [0u8; MAX_LEN];
    let s = state(9);
    assert_eq!(encode_state(&s, &mut buf), STATE_LEN);
    let mut back = State::default();
    decode_state(&buf[..STATE_LEN], &mut back).unwrap();
    assert_eq!(back, s);
    let c = Command {
        sequence: 77,
        joints: 7,
        token: 0xabc,
        mode: Mode::Torque,
        tau: [1.25; MAX_JOINTS],
        q_hold: [-0.5; MAX_JOINTS],
    };
    assert_eq!(encode_command(&c, &mut buf), COMMAND_LEN);
    let mut cb = Command::default();
    decode_command(&buf[..COMMAND_LEN], &mut cb).unwrap();
    assert_eq!(cb, c);
    let model = rbd::builtin::iiwa7(0.06);
    let hello = Hello::of(&model);
    assert_eq!(encode_hello(&hello, &mut buf), HELLO_LEN);
    let h = peek(&buf[..HELLO_LEN]).unwrap();
    assert_eq!(
        (h.kind, h.sequence, h.joints, h.token),
        (Kind::Hello, 0, 7, 0)
    );
    let mut back = Hello::of(&rbd::builtin::planar3r());
    decode_hello(&buf[..HELLO_LEN], &mut back).unwrap();
    assert_eq!(back, hello);
    assert_eq!(encode_bye(7, 0xfeed, &mut buf), BYE_LEN);
    assert_eq!(peek(&buf[..BYE_LEN]).unwrap().token, 0xfeed);
    // A refusal names the difference in the client's words.
    let mut other = rbd::builtin::iiwa7(0.06);
    other.joints[2].limits.lower = -2.0;
    let r = Hello::of(&other).differs(&hello).unwrap();
    assert_eq!(encode_refusal(&r, 7, &mut buf), REFUSAL_LEN);
    let back = decode_refusal(&buf[..REFUSAL_LEN]).unwrap();
    assert_eq!(back, r);
    let names: Vec<String> = other.joints.iter().map(|j| j.name.clone()).collect();
    let text = back.describe(&names);
    assert!(
        text.starts_with(&format!("joint 2 ({}): lower limit", names[2])),
        "{text}"
    );
    assert!(text.contains("-2 in this controller's model"), "{text}");
    assert!(Hello::of(&rbd::builtin::planar3r())
        .differs(&hello)
        .is_some());
    assert_eq!(hello.differs(&hello), None);
    // Little-endian on the wire, whatever the host.
    encode_state(&s, &mut buf);
    assert_eq!(&buf[..4], b"RDNT");
    assert_eq!(u16::from_le_bytes([buf[4], buf[5]]), VERSION);
    assert_eq!(u64::from_le_bytes(buf[8..16].try_into().unwrap()), 9);
    assert_eq!(u64::from_le_bytes(buf[24..32].try_into().unwrap()), s.token);
}

#[test]
fn each_malformation_is_named() {
    let mut buf = [0u8; MAX_LEN];
    let len = encode_state(&state(1), &mut buf);
    let mut out = State::default();
    assert_eq!(
        decode_state(&buf[..len - 1], &mut out),
        Err(DecodeError::Length(len - 1))
    );
    let mut long = buf[..len].to_vec();
    long.push(0);
    assert_eq!(
        decode_state(&long, &mut out),
        Err(DecodeError::Length(len + 1))
    );
    let mut bad = buf;
    bad[0] = b'X';
    assert_eq!(decode_state(&bad[..len], &mut out), Err(DecodeError::Magic));
    let mut bad = buf;
    bad[4] = 1;
    assert_eq!(
        decode_state(&bad[..len], &mut out),
        Err(DecodeError::Version(1))
    );
    let mut bad = buf;
    bad[100] ^= 1;
    assert_eq!(
        decode_state(&bad[..len], &mut out),
        Err(DecodeError::Checksum)
    );
    let clen = encode_command(&Command::default(), &mut buf);
    assert_eq!(
        decode_state(&buf[..clen], &mut out),
        Err(DecodeError::Kind(3))
    );
}

#[test]
fn a_sealed_message_opens_only_under_its_key_and_untouched() {
    let key = Key::new(&[3; 32]).unwrap();
    let mut buf = [0u8; MAX_LEN];
    let len = encode_state(&state(5), &mut buf);
    let sealed = seal(&mut buf, len, Some(&key));
    assert_eq!(sealed, STATE_LEN + MAC_LEN);
    let mut out = State::default();
    let inner = open(&buf[..sealed], Some(&key)).unwrap();
    decode_state(inner, &mut out).unwrap();
    assert_eq!(out, state(5));
    assert_eq!(open(&buf[..sealed], None), Err(DecodeError::Mac));
    let other = Key::new(&[4; 32]).unwrap();
    assert_eq!(open(&buf[..sealed], Some(&other)), Err(DecodeError::Mac));
    for at in 0..sealed {
        let mut bad = buf;
        bad[at] ^= 0x01;
        assert!(
            open(&bad[..sealed], Some(&key)).and_then(peek).is_err(),
            "byte {at} flipped"
        );
    }
    // An unkeyed message on a keyed link.
    let len = encode_state(&state(5), &mut buf);
    assert_eq!(open(&buf[..len], Some(&key)), Err(DecodeError::Mac));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..700)) {
        let mut s = State::default();
        let mut c = Command::default();
        let _ = peek(&bytes);
        let _ = decode_state(&bytes, &mut s);
        let _ = decode_command(&bytes, &mut c);
    }

    #[test]
    fn mutated_states_are_rejected_or_decoded_never_panic(
        seed in 0u64..1000, at in 0usize..STATE_LEN, xor in 1u8..=255, cut in 0usize..STATE_LEN,
    ) {
        let mut buf = [0u8; MAX_LEN];
        let len = encode_state(&state(seed), &mut buf);
        let mut out = State::default();
        let mut flipped = buf;
        flipped[at] ^= xor;
        // One flipped byte anywhere: the checksum (or the header check) refuses it.
        prop_assert!(decode_state(&flipped[..len], &mut out).is_err());
        prop_assert!(decode_state(&buf[..cut], &mut out).is_err());
    }
}
