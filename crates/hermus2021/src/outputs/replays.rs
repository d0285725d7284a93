//! The crank trial on a replay page: its first motion, the constraint's circle when it is
//! rendered, f_n against f_expected.

use crate::experiment::crank::Revolutions;
use crate::experiment::crank::{
    ControllerKind, Measure, Nullspace, Sample, Trial, TrialSummary, Weighting,
};
use crate::experiment::sweep::{Run, CONTROLLERS, NULLSPACES};
use sim::PlantKind;
use study::pages::{Pages, Row};

/// The first motion's samples (the page shows one motion).
pub fn first_motion(samples: &[Sample]) -> &[Sample] {
    &samples[..samples.partition_point(|s| s.motion == 0)]
}

/// A heading line: the condition and its RMSE (or why it failed).
pub fn caption(cfg: &Trial, summary: Option<&TrialSummary>, error: Option<&str>) -> String {
    let label = cfg.condition.label();
    match (summary, error) {
        (_, Some(e)) => format!("{label}: failed: {e}"),
        (Some(s), None) => {
            let (v, unit) = match s.crank().measure {
                Measure::PositionM => (1e3 * s.crank().rmse_mean, "mm"),
                Measure::ForceN => (s.crank().rmse_mean, "N"),
            };
            let expected = s
                .crank()
                .f_expected_n
                .map_or(String::new(), |f| format!(", f_expected {f:.2} N"));
            format!("{label}: RMSE {v:.3} {unit} (mean over the kept revolutions){expected}")
        }
        (None, None) => label,
    }
}

/// The page's trace of a crank trial titled `name`: `frames` of it on `model` (the tool frame).
pub fn trace<'a>(
    name: String,
    cfg: &Trial,
    summary: Option<&TrialSummary>,
    error: Option<&str>,
    frames: &'a [Sample],
    model: &'a rbd::Model,
) -> Result<replay::Trace<'a>, String> {
    // The crank's centre: the mean target over the motion's whole revolutions.
    let k = frames.len().max(1) as f64;
    let mut centre = [0.0; 3];
    for x in frames {
        for (c, t) in centre.iter_mut().zip(x.target) {
            *c += t / k;
        }
    }
    Ok(replay::Trace {
        name,
        caption: caption(cfg, summary, error),
        samples: frames,
        model,
        frame: model.frame_id("tool").map_err(|e| e.to_string())?,
        circle: cfg
            .condition
            .constrained
            .then_some((centre, constraint_radius(&cfg.config))),
        expected_normal_force: summary.and_then(|s| s.crank().f_expected_n),
        meshes: None,
    })
}

/// The radius of the handle's constraint [m].
fn constraint_radius(cfg: &sim::TrialConfig) -> f64 {
    match &cfg.environment {
        sim::EnvironmentConfig::Handle {
            params: Some(p), ..
        } => p.constraint_radius,
        _ => sim::HandleParams::ideal().constraint_radius,
    }
}

/// The comparison page of a cell: W = 0, I and M of (plant, nullspace, controller,
/// constraint), first replicate.
pub fn compare_file(
    plant: PlantKind,
    n: Nullspace,
    c: ControllerKind,
    constrained: bool,
) -> String {
    format!(
        "compare-{}-{}.html",
        plant.name(),
        cell_file(n, c, constrained)
    )
}

/// A cell in a file name: `1d-standard-constrained`.
fn cell_file(n: Nullspace, c: ControllerKind, constrained: bool) -> String {
    format!(
        "{}-{}-{}",
        n.name().to_lowercase(),
        c.name(),
        constraint(constrained)
    )
}

/// The page of W = I on the ideal and the hardware-like plant in one cell.
pub fn practice_file(n: Nullspace, c: ControllerKind, constrained: bool) -> String {
    format!("practice-{}.html", cell_file(n, c, constrained))
}

/// The weightings a comparison page shows: superposition, the paper's projection, the
/// dynamically consistent one.
pub const COMPARED: [Weighting; 3] = [Weighting::Zero, Weighting::Identity, Weighting::Mass];

/// Writes the comparison pages of every cell of `plants` from the runs' kept page data
/// ([`Run::replay`]), the ideal-against-hardware pages when both plants ran, and the index
/// of them and of every trial's page (`index[i]`: run i's trial number).
pub fn comparisons(
    pages: &Pages,
    runs: &[Run],
    index: &[usize],
    plants: &[PlantKind],
) -> Result<(), String> {
    let find = |plant, w, n, c, k| {
        runs.iter().find(|r| {
            let x = &r.condition;
            x.plant == plant
                && x.replicate == 0
                && x.weighting == w
                && x.nullspace == n
                && x.controller == c
                && x.constrained == k
        })
    };
    let cell_name = |n: Nullspace, c: ControllerKind, k: bool| {
        format!(
            "{} nullspace, {} controller, {}",
            n.name(),
            c.name(),
            if k { "constrained" } else { "unconstrained" }
        )
    };
    let mut compared: Vec<Row> = Vec::new();
    let mut practice: Vec<Row> = Vec::new();
    for constrained in [false, true] {
        for c in CONTROLLERS {
            for n in NULLSPACES {
                for &plant in plants {
                    let traces: Vec<replay::Encoded> = COMPARED
                        .iter()
                        .filter_map(|&w| find(plant, w, n, c, constrained)?.replay.clone())
                        .collect();
                    let file = compare_file(plant, n, c, constrained);
                    let title = format!(
                        "{} plant, {}: W = 0, I, M",
                        plant.name(),
                        cell_name(n, c, constrained)
                    );
                    let ok = !traces.is_empty();
                    if ok {
                        pages.write_encoded(&file, &title, &traces)?;
                    }
                    compared.push((
                        vec![
                            plant.name().into(),
                            n.name().into(),
                            c.name().into(),
                            constraint(constrained),
                        ],
                        ok.then_some(file),
                    ));
                }
                if plants.len() == 2 {
                    let traces: Vec<replay::Encoded> = plants
                        .iter()
                        .filter_map(|&p| {
                            find(p, Weighting::Identity, n, c, constrained)?
                                .replay
                                .clone()
                        })
                        .collect();
                    let file = practice_file(n, c, constrained);
                    let ok = traces.len() == 2;
                    if ok {
                        let title = format!(
                            "W = I, {}: ideal against hardware-like plant",
                            cell_name(n, c, constrained)
                        );
                        pages.write_encoded(&file, &title, &traces)?;
                    }
                    practice.push((
                        vec![n.name().into(), c.name().into(), constraint(constrained)],
                        ok.then_some(file),
                    ));
                }
            }
        }
    }
    let mut sections = vec![(
        "Comparisons: W = 0, I and M side by side (first replicate)".to_string(),
        ["plant", "nullspace", "controller", "constraint"]
            .map(String::from)
            .to_vec(),
        compared,
    )];
    if !practice.is_empty() {
        sections.push((
            "In theory and in practice: W = I on the ideal and the hardware-like plant".into(),
            ["nullspace", "controller", "constraint"]
                .map(String::from)
                .to_vec(),
            practice,
        ));
    }
    for &plant in plants {
        let rows = runs
            .iter()
            .zip(index)
            .filter(|(r, _)| r.condition.plant == plant)
            .map(|(r, &i)| {
                let x = &r.condition;
                let (rmse, peak) = r
                    .summary
                    .as_ref()
                    .map_or((String::new(), String::new()), |s| {
                        let k = if matches!(s.crank().measure, Measure::PositionM) {
                            1e3
                        } else {
                            1.0
                        };
                        (
                            format!("{:.3}", k * s.crank().rmse_mean),
                            format!("{:.3}", k * s.crank().peak_error),
                        )
                    });
                let file = Pages::file(i);
                let exists = pages.dir.join(&file).exists();
                (
                    vec![
                        i.to_string(),
                        x.replicate.to_string(),
                        x.weighting.to_string(),
                        x.nullspace.name().into(),
                        x.controller.name().into(),
                        constraint(x.constrained),
                        rmse,
                        peak,
                        r.error.clone().unwrap_or_default(),
                    ],
                    exists.then_some(file),
                )
            })
            .collect();
        sections.push((
            format!("Every trial on the {} plant", plant.name()),
            [
                "trial",
                "replicate",
                "W",
                "nullspace",
                "controller",
                "constraint",
                "RMSE [mm or N]",
                "peak error [mm or N]",
                "error",
            ]
            .map(String::from)
            .to_vec(),
            rows,
        ));
    }
    study::pages::index(
        &pages.dir,
        "Reproduction of Hermus et al. 2021: replays",
        "Each page shows the first motion of its trials: the arm in 3D, the handle's path and the constraint, f_n against f_expected, the torque's task and joint parts, the projector's damping flag. RMSE in mm unconstrained, N constrained (the mean over the kept revolutions).",
        &sections,
    )
}

fn constraint(k: bool) -> String {
    if k { "constrained" } else { "unconstrained" }.into()
}

/// The cells (nullspace, controller, constrained) a finding discusses, whose comparison pages
/// the report links; finding 7's are the ideal-against-hardware pages, finding 8 (the planar
/// arm of Appendix B) has none.
pub fn discussed(finding: usize) -> Vec<(Nullspace, ControllerKind, bool)> {
    use ControllerKind::{Fast, Low, Standard};
    use Nullspace::{FourD, OneD};
    let both = |cells: &[(Nullspace, ControllerKind)]| {
        [false, true]
            .iter()
            .flat_map(|&k| cells.iter().map(move |&(n, c)| (n, c, k)))
            .collect::<Vec<_>>()
    };
    match finding {
        1 | 7 => both(&[(OneD, Standard)]),
        2 => both(&[
            (OneD, Standard),
            (FourD, Standard),
            (OneD, Fast),
            (FourD, Fast),
        ]),
        3 => vec![(OneD, Standard, true)],
        4 | 6 => both(&[(OneD, Fast), (FourD, Fast)]),
        5 => both(&[(OneD, Low), (FourD, Low)]),
        _ => Vec::new(),
    }
}
