//! Reading URDF text safely before it is parsed: bounded size and nesting, and without the
//! elements that do not change kinematics or dynamics (visual, collision, material, gazebo,
//! transmission), so that a published URDF whose rendering or simulator extensions our parser
//! does not know still loads, as it does in Pinocchio.

use crate::error::ModelError;
use quick_xml::events::Event;
use quick_xml::{Reader, Writer};
use std::io::Read;
use std::path::Path;

/// The largest URDF file read [bytes]: 64 MiB (published robots are well under 5 MiB).
pub const MAX_URDF_BYTES: u64 = 64 << 20;
/// The deepest element nesting accepted (a URDF needs 4 or 5 levels).
pub const MAX_URDF_DEPTH: usize = 64;
/// The most moving joints a model has (the dense n × n matrices of dynamics and control
/// stay small; published arms and hands have up to about 30). A robot link carries fewer.
pub const MAX_DOF: usize = 64;
/// The most links and joints a URDF has, fixed ones included.
pub const MAX_URDF_ELEMENTS: usize = 4096;
/// Elements dropped before parsing, with everything inside them.
pub const IGNORED_ELEMENTS: [&str; 5] =
    ["visual", "collision", "material", "gazebo", "transmission"];

/// The text of a URDF file, refused beyond [`MAX_URDF_BYTES`] before it is all read.
pub fn read_bounded(path: &Path) -> Result<String, ModelError> {
    read_text(path, MAX_URDF_BYTES, "a URDF file").map_err(|message| ModelError::Io {
        path: path.display().to_string(),
        message,
    })
}

/// The UTF-8 text of the file at `path`, refused once it passes `limit` bytes, before more is
/// read (so a huge file, or `/dev/zero`, costs at most `limit` bytes); `what` names the kind of
/// file in the message. Every file the toolkit reads goes through here.
pub fn read_text(path: &Path, limit: u64, what: &str) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    // A regular file's size is known: one allocation of it. Anything else (a pipe, a device)
    // grows by doubling, never past limit + 1: the peak stays under 2 × (limit + 1).
    let cap = (limit + 1) as usize;
    let known = file
        .metadata()
        .ok()
        .filter(|m| m.is_file())
        .map(|m| m.len());
    let mut bytes = Vec::with_capacity(known.map_or(0, |n| (n as usize + 1).min(cap)));
    let mut input = file.take(limit + 1);
    let mut chunk = [0u8; 1 << 16];
    loop {
        let n = match input.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e.to_string()),
        };
        if bytes.len() + n > bytes.capacity() {
            let want = (2 * bytes.capacity()).max(bytes.len() + n).min(cap);
            bytes.reserve_exact(want - bytes.len());
        }
        bytes.extend_from_slice(&chunk[..n]);
    }
    if bytes.len() as u64 > limit {
        return Err(format!(
            "larger than the limit of {} for {what}",
            size(limit)
        ));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))
}

fn size(bytes: u64) -> String {
    if bytes >= 1 << 20 {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{} KiB", bytes >> 10)
    }
}

/// The text without the [`IGNORED_ELEMENTS`], after checking the XML is well formed and no
/// deeper than [`MAX_URDF_DEPTH`].
pub fn strip(text: &str, source: &str) -> Result<String, ModelError> {
    strip_elements(text, source, &IGNORED_ELEMENTS)
}

/// The text without the elements named in `ignored` (and everything inside them), after the
/// same checks as [`strip`] and counting the robot's links and joints against
/// [`MAX_URDF_ELEMENTS`] and its moving joints against [`MAX_DOF`], before anything is parsed.
pub fn strip_elements(text: &str, source: &str, ignored: &[&str]) -> Result<String, ModelError> {
    let malformed = |pos: u64, message: String| ModelError::Malformed {
        file: source.to_string(),
        message: format!("line {}: {message}", line_at(text, pos as usize)),
    };
    let mut reader = Reader::from_str(text);
    // Grown as it is written: a text refused early costs little.
    let mut writer = Writer::new(Vec::new());
    let (mut depth, mut skipping) = (0usize, None::<usize>);
    let (mut elements, mut moving) = (0usize, 0usize);
    loop {
        let pos = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| malformed(pos, e.to_string()))?;
        let ignored = |name: &[u8]| ignored.iter().any(|t| t.as_bytes() == name);
        // A link or joint is a child of <robot>: depth 2 once its start tag is counted in.
        let child = match &event {
            Event::Start(e) if depth == 1 => Some(e),
            Event::Empty(e) if depth == 1 => Some(e),
            _ => None,
        };
        if let Some(e) = child.filter(|e| matches!(e.name().as_ref(), b"link" | b"joint")) {
            elements += 1;
            let fixed = e.name().as_ref() == b"link"
                || e.try_get_attribute("type")
                    .ok()
                    .flatten()
                    .is_some_and(|a| a.value.as_ref() == b"fixed");
            moving += usize::from(!fixed);
            if elements > MAX_URDF_ELEMENTS {
                return Err(malformed(
                    pos,
                    format!("more than {MAX_URDF_ELEMENTS} links and joints, the limit"),
                ));
            }
            if moving > MAX_DOF {
                return Err(malformed(
                    pos,
                    format!("more than {MAX_DOF} moving joints, the most a model has"),
                ));
            }
        }
        match &event {
            Event::Eof => break,
            Event::Start(e) => {
                depth += 1;
                if depth > MAX_URDF_DEPTH {
                    return Err(malformed(
                        pos,
                        format!("elements nested deeper than the limit of {MAX_URDF_DEPTH}"),
                    ));
                }
                if skipping.is_none() && ignored(e.name().as_ref()) {
                    skipping = Some(depth);
                }
            }
            Event::End(_) => {
                let closes = skipping == Some(depth);
                depth = depth.saturating_sub(1);
                if closes {
                    skipping = None;
                    continue;
                }
            }
            Event::Empty(e) if skipping.is_none() && ignored(e.name().as_ref()) => continue,
            _ => {}
        }
        if skipping.is_none() {
            writer
                .write_event(event)
                .map_err(|e| malformed(pos, e.to_string()))?;
        }
    }
    if depth != 0 {
        return Err(malformed(
            text.len() as u64,
            "the document ends inside an element".into(),
        ));
    }
    String::from_utf8(writer.into_inner()).map_err(|e| malformed(0, e.to_string()))
}

fn line_at(text: &str, byte: usize) -> usize {
    text.as_bytes()[..byte.min(text.len())]
        .iter()
        .filter(|b| **b == b'\n')
        .count()
        + 1
}
