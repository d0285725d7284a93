//! # replay — a trial as one self-contained HTML page
//!
//! [`page`] writes the arm in 3D (the URDF's boxes, cylinders, spheres, capsules and mesh files
//! in their materials' colours, each posed by its body, [`mesh`]; capsules between joint origins
//! for a body with none), the target and actual tool paths, the environment's force as an
//! arrow, each joint's task and joint-impedance torque as bars, and synchronized plots (task
//! error, force, τ/τ̄ with the limits and the saturation, the projector's damping flag) under
//! one time slider with play, pause and speed, for one or more trials side by side ([`html`]
//! puts already [`encode`]d trials on a page, everything inline, or for the pages of one
//! directory the script, each trial's data and each mesh in shared files, [`Script`],
//! [`share`]). The page's script (three.js with its GLTFLoader and uPlot, MIT, bundled from npm
//! by `web/build.sh`, see `assets/LICENSES.md`) needs no network and opens from disk. To keep a
//! page small the 3D frames are taken at [`FRAME_RATE`] and the plots at [`PLOT_RATE`] (the
//! nearest recorded sample), positions to 0.1 mm, torques to 1e-3 of the limit, each series as
//! integer steps from the sample before.

#![warn(missing_docs)]

pub mod mesh;

use serde_json::{json, Value};

/// 3D frames per second of trial time.
pub const FRAME_RATE: f64 = 25.0;
/// Plot samples per second of trial time.
pub const PLOT_RATE: f64 = 50.0;

const SCRIPT: &str = include_str!("../assets/replay.js");
const STYLE: &str = include_str!("../assets/uPlot.min.css");

use sim::Sample;

/// One trial on the page.
pub struct Trace<'a> {
    /// Its heading, e.g. "W = I".
    pub name: String,
    /// A line under the heading (the measures).
    pub caption: String,
    /// What it recorded.
    pub samples: &'a [Sample],
    /// The arm.
    pub model: &'a rbd::Model,
    /// The task frame.
    pub frame: usize,
    /// A circular constraint to draw: centre [m], radius [m].
    pub circle: Option<([f64; 3], f64)>,
    /// The normal force the constraint should see, where there is one [N].
    pub expected_normal_force: Option<f64>,
    /// Where the model's mesh files are read (None: drawn by their primitives and capsules).
    pub meshes: Option<&'a mesh::MeshLibrary>,
}

/// The normal force the environment's sensors read, where it has one [N].
fn normal_force(s: &Sample) -> Option<f64> {
    s.reading.and_then(|r| r.normal_force)
}

fn round(x: f64, step: f64) -> Value {
    if x.is_finite() {
        json!((x / step).round() * step)
    } else {
        Value::Null
    }
}

/// A series as the page reads it: each value an integer number of `step` (x ≈ k·step), written
/// as the change from the value `stride` places before it (the same channel one sample
/// earlier): `{"step", "stride", "d"}`, several times shorter than the decimals. A series with a
/// non-finite value (or one too large for exact integers) stays a plain array, null where not
/// finite.
fn pack(values: &[f64], stride: usize, step: f64) -> Value {
    let step = if step.is_finite() && step > 0.0 {
        step
    } else {
        1e-3
    };
    let k: Vec<f64> = values.iter().map(|x| (x / step).round()).collect();
    if k.iter().any(|x| !x.is_finite() || x.abs() > 2f64.powi(52)) {
        return Value::Array(values.iter().map(|&x| round(x, step)).collect());
    }
    let d: Vec<i64> = (0..k.len())
        .map(|i| (k[i] - if i >= stride { k[i - stride] } else { 0.0 }) as i64)
        .collect();
    json!({"step": step, "stride": stride.max(1), "d": d})
}

/// The indices of the samples nearest to every 1/rate of trial time.
fn decimate(samples: &[Sample], rate: f64) -> Vec<usize> {
    let mut out = Vec::new();
    let mut next = f64::NEG_INFINITY;
    for (i, s) in samples.iter().enumerate() {
        if s.t + 1e-9 >= next {
            out.push(i);
            next = s.t + 1.0 / rate;
        }
    }
    out
}

/// The shapes a page draws for model `m`: per link its visual shapes if every one can be drawn
/// (a primitive, or a mesh `meshes` reads), else its collision shapes if every one can, else
/// whatever primitives it has; each with the point it moves with (0 the base, i + 1 body i),
/// its placement there, its size or mesh and its colour. Returns them and the meshes used.
fn shapes(
    m: &rbd::Model,
    meshes: Option<&mesh::MeshLibrary>,
) -> (Vec<Value>, Vec<std::sync::Arc<mesh::Mesh>>) {
    let dir = std::path::Path::new(&m.source).parent();
    let read = |g: &rbd::Geometry| match (&g.shape, meshes) {
        (rbd::Shape::Mesh { filename, scale }, Some(lib)) => lib.get(filename, dir, *scale).ok(),
        _ => None,
    };
    let mut links: Vec<&str> = m.geometry.iter().map(|g| g.link.as_str()).collect();
    links.dedup();
    let (mut out, mut used) = (Vec::new(), Vec::<std::sync::Arc<mesh::Mesh>>::new());
    for link in links {
        let of = |source| -> Vec<(&rbd::Geometry, Option<std::sync::Arc<mesh::Mesh>>)> {
            m.geometry
                .iter()
                .filter(|g| g.link == link && g.source == source)
                .map(|g| (g, read(g)))
                .collect()
        };
        let (visual, collision) = (
            of(rbd::geometry::Source::Visual),
            of(rbd::geometry::Source::Collision),
        );
        let whole = |set: &[(&rbd::Geometry, Option<std::sync::Arc<mesh::Mesh>>)]| {
            !set.is_empty() && set.iter().all(|(g, r)| g.is_primitive() || r.is_some())
        };
        let chosen = if whole(&visual) {
            visual
        } else if whole(&collision) {
            collision
        } else if visual.iter().any(|(g, _)| g.is_primitive()) {
            visual
        } else {
            collision
        };
        for (g, read) in chosen {
            let mut v = match (&g.shape, read) {
                (rbd::Shape::Box { size }, _) => json!({"kind": "box", "size": size}),
                (rbd::Shape::Cylinder { radius, length }, _) => {
                    json!({"kind": "cylinder", "radius": radius, "length": length})
                }
                (rbd::Shape::Capsule { radius, length }, _) => {
                    json!({"kind": "capsule", "radius": radius, "length": length})
                }
                (rbd::Shape::Sphere { radius }, _) => json!({"kind": "sphere", "radius": radius}),
                (rbd::Shape::Mesh { .. }, Some(mesh)) => {
                    let v = json!({"kind": "mesh", "mesh": mesh.id});
                    if !used.iter().any(|u| u.id == mesh.id) {
                        used.push(mesh);
                    }
                    v
                }
                (rbd::Shape::Mesh { .. }, None) => continue,
            };
            let q = nalgebra::UnitQuaternion::from_matrix(&g.placement.rotation);
            v["point"] = json!(g.body.map_or(0, |b| b + 1));
            v["p"] = json!(g.placement.translation.as_slice());
            v["q"] = json!([q.i, q.j, q.k, q.w]);
            v["color"] = json!(g.color);
            out.push(v);
        }
    }
    (out, used)
}

/// One trace's data as the page reads it (JSON) and the meshes it draws, to put on a page with
/// [`html`]; [`share`] moves both into files of a directory for its pages to share.
#[derive(Clone, Debug)]
pub struct Encoded {
    json: String,
    meshes: Vec<std::sync::Arc<mesh::Mesh>>,
    /// The name of its data file (`data/<name>.js`), once [`share`]d.
    file: Option<String>,
}

/// The page's data of one trial: decimated, rounded, as JSON.
pub fn encode(tr: &Trace) -> Encoded {
    let (json, meshes) = trace(tr);
    Encoded {
        json: json.to_string(),
        meshes,
        file: None,
    }
}

/// Writes `e`'s data as `dir/data/<name>.js` and each of its meshes once as
/// `dir/meshes/<id>.js`, scripts that a page of the directory made with [`Script::File`] loads
/// by `<script src>` (which pages opened from disk may): the pages that show a trial share
/// one copy of it.
pub fn share(dir: &std::path::Path, name: &str, e: &mut Encoded) -> std::io::Result<()> {
    let root = "(window.REPLAY_FILES = window.REPLAY_FILES || {traces: {}, meshes: {}})";
    std::fs::create_dir_all(dir.join("data"))?;
    std::fs::create_dir_all(dir.join("meshes"))?;
    let json = e.json.replace("</", "<\\/");
    std::fs::write(
        dir.join("data").join(format!("{name}.js")),
        format!("{root}.traces[{}] = {json};\n", Value::from(name)),
    )?;
    for m in &e.meshes {
        let path = dir.join("meshes").join(format!("{}.js", m.id));
        if !path.exists() {
            let b64 = base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &m.glb);
            std::fs::write(path, format!("{root}.meshes[\"{}\"] = \"{b64}\";\n", m.id))?;
        }
    }
    e.file = Some(name.to_string());
    Ok(())
}

fn trace(tr: &Trace) -> (Value, Vec<std::sync::Arc<mesh::Mesh>>) {
    let m = tr.model;
    let n = m.nv();
    let mut data = rbd::Data::new(m);
    let frames = decimate(tr.samples, FRAME_RATE);
    let (shapes, meshes) = shapes(m, tr.meshes);
    // A point with a shape is drawn by its shapes; the others by capsules from their parents.
    let mut shaped = vec![false; n + 2];
    for s in &shapes {
        shaped[s["point"].as_u64().unwrap_or(0) as usize] = true;
    }
    // Points: the base, every body's origin, the task frame; a capsule from each body's parent.
    let points = n + 2;
    let tool_body = m.frames[tr.frame].body.map_or(0, |b| b + 1);
    let segments: Vec<[usize; 2]> = (0..n)
        .map(|i| [m.joints[i].parent.map_or(0, |p| p + 1), i + 1])
        .chain(std::iter::once([tool_body, n + 1]))
        .filter(|&[_, j]| !shaped[if j == n + 1 { tool_body } else { j }])
        .collect();
    let mut rotations = Vec::new();
    let (mut positions, mut tool, mut target, mut force, mut t) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut reach: f64 = 0.1;
    for &k in &frames {
        let s = &tr.samples[k];
        let q = nalgebra::DVector::from_column_slice(&s.q);
        rbd::forward_kinematics(m, &mut data, &q);
        positions.extend([0.0, 0.0, 0.0]);
        for i in 0..n {
            let p = data.body_poses[i].translation;
            if !shapes.is_empty() {
                let q = nalgebra::UnitQuaternion::from_matrix(&data.body_poses[i].rotation);
                rotations.extend([q.i, q.j, q.k, q.w]);
            }
            reach = reach.max(p.norm());
            positions.extend(p.iter());
        }
        let p = rbd::frame_pose(m, &data, tr.frame).translation;
        positions.extend(p.iter());
        tool.extend(s.position);
        target.extend(s.target);
        force.extend(s.force);
        t.push(s.t);
    }
    let center = {
        let k = tr.samples.len().max(1) as f64;
        let mut c = [0.0; 3];
        for s in tr.samples {
            for (a, x) in c.iter_mut().zip(s.position) {
                *a += x / k;
            }
        }
        c
    };
    let limits: Vec<f64> = m.effort_limits().iter().copied().collect();
    let ks = decimate(tr.samples, PLOT_RATE);
    let col = |f: &dyn Fn(&Sample) -> f64, step: f64| -> Value {
        let v: Vec<f64> = ks.iter().map(|&k| f(&tr.samples[k])).collect();
        pack(&v, 1, step)
    };
    let per_joint = |f: &dyn Fn(&Sample, usize) -> f64| -> Value {
        Value::Array(
            (0..n)
                .map(|j| {
                    let v: Vec<f64> = ks.iter().map(|&k| f(&tr.samples[k], j)).collect();
                    pack(&v, 1, 1e-3 * limits[j].max(1e-3))
                })
                .collect(),
        )
    };
    let normal = tr
        .samples
        .first()
        .is_some_and(|s| normal_force(s).is_some());
    let tanked = tr
        .samples
        .first()
        .is_some_and(|s| s.tank_energy_j.is_some());
    let err = |s: &Sample| {
        1e3 * (0..3)
            .map(|i| (s.target[i] - s.position[i]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let v = json!({
        "name": tr.name,
        "caption": tr.caption,
        "joints": m.joints.iter().map(|j| j.name.clone()).collect::<Vec<_>>(),
        "limits": limits,
        "points": points,
        "segments": segments,
        "shapes": shapes,
        "shaped": shaped,
        "rotations": pack(&rotations, 4 * n, 1e-4),
        "link_radius": (0.035 * reach).clamp(0.01, 0.05),
        "reach": reach,
        "view_center": center,
        "t": pack(&t, 1, 1e-4),
        "positions": pack(&positions, 3 * points, 1e-4),
        "tool": pack(&tool, 3, 1e-4),
        "target": pack(&target, 3, 1e-4),
        "force": pack(&force, 3, 1e-3),
        "constraint": tr.circle.map(|(c, r)| json!({"center": c, "radius": r})),
        "force_title": if normal { "Normal force on the constraint" } else { "Environment force on the arm" },
        "force_label": if normal { "f_n [N]" } else { "|F| [N]" },
        "plots": {
            "t": col(&|s| s.t, 1e-4),
            "task_error_mm": col(&err, 1e-3),
            "force_n": col(&|s| normal_force(s).unwrap_or_else(|| (s.force[0].powi(2) + s.force[1].powi(2) + s.force[2].powi(2)).sqrt()), 1e-3),
            "expected_n": match tr.expected_normal_force {
                Some(f) => col(&|_| f, 1e-3),
                None => Value::Null,
            },
            "saturated": col(&|s| s.saturated as u8 as f64, 1.0),
            "damped": col(&|s| s.damped as u8 as f64, 1.0),
            "tau": per_joint(&|s, j| s.tau[j]),
            "tau_task": per_joint(&|s, j| s.tau_task[j]),
            "tau_null": per_joint(&|s, j| s.tau_null[j]),
            "tank_j": if tanked { col(&|s| s.tank_energy_j.unwrap_or(0.0), 1e-5) } else { Value::Null },
            "tank_valve": if tanked { col(&|s| s.tank_valve, 1e-3) } else { Value::Null },
        },
    });
    (v, meshes)
}

/// Where a page finds its script.
#[derive(Clone, Copy, Debug)]
pub enum Script<'a> {
    /// In the page: one self-contained file.
    Inline,
    /// A file next to it (a URL relative to the page, written by [`write_script`]): pages that
    /// share one directory share one copy of the libraries.
    File(&'a str),
}

/// Writes the page's script as `dir/replay.js`, for pages made with [`Script::File`].
pub fn write_script(dir: &std::path::Path) -> std::io::Result<()> {
    std::fs::write(dir.join("replay.js"), SCRIPT)
}

/// The page for `traces` (side by side, one slider), titled `title`, its script inline. A
/// trace without samples gives a page that says so.
pub fn page(title: &str, traces: &[Trace]) -> String {
    let encoded: Vec<Encoded> = traces.iter().map(encode).collect();
    html(title, &encoded, Script::Inline)
}

/// The page of encoded traces, its script where `script` says. With [`Script::File`] a trace
/// that was [`share`]d is loaded from its data file, with its meshes; everything else is
/// inline.
pub fn html(title: &str, traces: &[Encoded], script: Script) -> String {
    let files = matches!(script, Script::File(_));
    let mut sources = Vec::new();
    let mut inline_meshes = serde_json::Map::new();
    let list: Vec<String> = traces
        .iter()
        .map(|t| match (&t.file, files) {
            (Some(name), true) => {
                sources.push(format!("data/{name}.js"));
                for m in &t.meshes {
                    sources.push(format!("meshes/{}.js", m.id));
                }
                json!({ "ref": name }).to_string()
            }
            _ => {
                for m in &t.meshes {
                    let b64 =
                        base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &m.glb);
                    inline_meshes.insert(m.id.clone(), Value::from(b64));
                }
                t.json.clone()
            }
        })
        .collect();
    let mut seen = std::collections::HashSet::new();
    sources.retain(|s| seen.insert(s.clone()));
    let data = format!(
        "{{\"version\":1,\"title\":{},\"traces\":[{}],\"meshes\":{}}}",
        Value::from(title),
        list.join(","),
        Value::Object(inline_meshes)
    );
    // JSON inside <script>: no "</" may close it early.
    let data = data.replace("</", "<\\/");
    let esc = |s: &str| s.replace('&', "&amp;").replace('<', "&lt;");
    let script = match script {
        Script::Inline => format!("<script>{SCRIPT}</script>"),
        Script::File(url) => {
            let url = esc(url).replace('"', "&quot;");
            format!(
                "<script src=\"{url}\" onerror=\"var m=document.getElementById('message');m.textContent='The replay\\'s script ({url}) is missing: it lives next to this page; keep the directory together.';m.style.display='block';document.body.dataset.state='error'\"></script>"
            )
        }
    };
    let script = sources.iter().fold(script, |acc, src| {
        format!(
            "{acc}\n<script src=\"{}\"></script>",
            esc(src).replace('"', "&quot;")
        )
    });
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{}</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<style>{STYLE}
body {{ font: 14px system-ui, sans-serif; margin: 12px; color: #222; }}
#controls {{ position: sticky; top: 0; background: #fff; padding: 6px 0; z-index: 2; display: flex; gap: 10px; align-items: center; }}
#slider {{ flex: 1; }}
#trials {{ display: flex; gap: 16px; flex-wrap: wrap; }}
.trial {{ flex: 1; min-width: 420px; }}
.scene {{ width: 100%; height: 380px; }}
.scene canvas {{ width: 100%; height: 100%; display: block; }}
.bar {{ display: flex; align-items: center; gap: 6px; font-size: 12px; }}
.bar span {{ width: 130px; overflow: hidden; text-overflow: ellipsis; white-space: nowrap; }}
.track {{ position: relative; flex: 1; height: 12px; background: #eee; }}
.track div {{ position: absolute; height: 6px; }}
.task {{ top: 0; background: #1e88e5; }} .null {{ top: 6px; background: #fb8c00; }}
#message {{ display: none; padding: 16px; background: #fdecea; color: #b71c1c; font-size: 16px; border: 1px solid #f5c6cb; }}
</style></head><body data-state="loading">
<h1 id="title">{}</h1>
<div id="message"></div>
<div id="controls"><button id="play">Play</button>
<label>speed <select id="speed"><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>4</option></select></label>
<input id="slider" type="range" min="0" max="1" step="0.04" value="0"><span id="clock"></span></div>
<div id="trials"></div>
{script}
<script type="application/json" id="replay-data">{data}</script>
</body></html>
"#,
        esc(title),
        esc(title)
    )
}

/// The general trial of `sim` on a page: its heading line and its constraint.
pub mod trial {
    /// A heading line for a trial's replay: what ran and its measures.
    pub fn caption(s: &sim::TrialSummary) -> String {
        let (h, m, c) = (&s.head, &s.measures, &s.counts);
        let mm = |x: Option<f64>| x.map_or("—".into(), |x| format!("{:.2} mm", 1e3 * x));
        format!(
            "{}, frame {}, {} environment, {} plant, nullspace {}: task RMSE {}, conflict ∫|P| {:.3} J, damped {} / saturated {} of {} steps",
            h.model, h.frame, h.environment, h.plant, h.nullspace_dimension, mm(m.task_rmse_m),
            m.conflict_energy_j, c.damped_steps, c.saturated_steps, c.control_steps
        )
    }

    /// The constrained handle's circle (centre, radius [m]) as the trial's expectation holds
    /// it, if it has one.
    pub fn circle(cfg: &sim::TrialConfig) -> Result<Option<([f64; 3], f64)>, String> {
        Ok(
            match sim::setup(cfg)
                .map_err(|e| e.to_string())?
                .measures
                .expected
            {
                sim::ExpectedForce::Circle { center, radius, .. } => Some((center.into(), radius)),
                _ => None,
            },
        )
    }
}
