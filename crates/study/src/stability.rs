//! A study's stability map (`[stability]` in the study file): each trial classed as diverged,
//! growing, chattering or stable by criteria whose thresholds are ours, a map over two factors
//! (one panel per combination of the others), what one factor's levels cost the study's
//! measure against its first, and how many classes change when a threshold is halved or
//! doubled. Writes `stability.csv`, `stability.md` and `stability.{svg,png}`.
//!
//! ```toml
//! [stability]
//! x = "environment.stiffness"        # the map's columns
//! y = "controller.joint.frequency_hz" # its rows
//! compare = "tank"                   # optional: its levels against one of them…
//! baseline = "off"                   # …this one (default its first, in the file's order of
//!                                    # values, or by name for named levels)
//! acted = "tank_valve_steps"         # optional: a column > 0 where the compared level acted
//! growth = 2.0                       # thresholds (these are the defaults)
//! floor_j = 1e-3
//! losses = 2
//! ```

use crate::figures::{register_font, COLORS};
use crate::{Experiment, Point, Study};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::path::Path;

/// The criteria and the map's layout.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilitySpec {
    /// The map's column factor.
    pub x: String,
    /// Its row factor.
    pub y: String,
    /// A factor whose levels are compared with [`baseline`](Self::baseline).
    pub compare: Option<String>,
    /// The level of `compare` the others are compared with (default its first).
    pub baseline: Option<String>,
    /// A column whose positive value says the compared level acted in a trial.
    pub acted: Option<String>,
    /// Growing: the kinetic energy's peak over the second half above `growth` × the first's…
    pub growth: f64,
    /// …and above this [J].
    pub floor_j: f64,
    /// Chattering: the contact lost more often than this over the measured time.
    pub losses: f64,
}

/// The class of a trial.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Class {
    /// It kept within every criterion.
    Stable,
    /// Its contact chattered.
    Chatter,
    /// Its kinetic energy grew.
    Growing,
    /// It failed (a non-finite state, the energy bound, an unresolvable step).
    Diverged,
}

impl Class {
    fn name(self) -> &'static str {
        match self {
            Self::Stable => "stable",
            Self::Chatter => "chatter",
            Self::Growing => "growing",
            Self::Diverged => "diverged",
        }
    }
    fn color(self) -> RGBColor {
        match self {
            Self::Stable => RGBColor(200, 230, 201),
            Self::Chatter => RGBColor(255, 224, 130),
            Self::Growing => RGBColor(255, 171, 145),
            Self::Diverged => RGBColor(183, 28, 28),
        }
    }
}

impl StabilitySpec {
    /// Reads `[stability]`, its factors checked against `factors`.
    pub fn from_toml(
        v: toml::Value,
        factors: &[String],
        levels: &[Vec<crate::Level>],
    ) -> Result<Self, String> {
        let toml::Value::Table(mut t) = v else {
            return Err(format!("stability = {v}: expected a table"));
        };
        let mut factor = |key: &str, needed: bool| -> Result<Option<String>, String> {
            match t.remove(key) {
                None if needed => Err(format!("stability.{key}: missing (a factor)")),
                None => Ok(None),
                Some(toml::Value::String(f)) if factors.contains(&f) => Ok(Some(f)),
                Some(v) => Err(format!(
                    "stability.{key} = {v}: not a factor (factors: {})",
                    factors.join(", ")
                )),
            }
        };
        let x = factor("x", true)?.expect("needed");
        let y = factor("y", true)?.expect("needed");
        let compare = factor("compare", false)?;
        if x == y || compare.as_ref().is_some_and(|c| *c == x || *c == y) {
            return Err("stability: x, y and compare must be different factors".into());
        }
        let baseline = match (t.remove("baseline"), &compare) {
            (None, _) => None,
            (Some(toml::Value::String(b)), Some(c)) => {
                let k = factors.iter().position(|f| f == c).expect("a factor");
                if !levels[k].iter().any(|l| l.label == b) {
                    return Err(format!(
                        "stability.baseline = \"{b}\": not a level of {c} (levels: {})",
                        levels[k]
                            .iter()
                            .map(|l| l.label.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ));
                }
                Some(b)
            }
            (Some(v), _) => {
                return Err(format!(
                    "stability.baseline = {v}: a level of stability.compare (which must be given)"
                ))
            }
        };
        let acted = match t.remove("acted") {
            None => None,
            Some(toml::Value::String(s)) => Some(s),
            Some(v) => return Err(format!("stability.acted = {v}: expected a column name")),
        };
        let mut number = |key: &str, default: f64, lo: f64, hi: f64| -> Result<f64, String> {
            let x = match t.remove(key) {
                None => return Ok(default),
                Some(toml::Value::Float(x)) => x,
                Some(toml::Value::Integer(i)) => i as f64,
                Some(v) => return Err(format!("stability.{key} = {v}: expected a number")),
            };
            if x.is_finite() && x >= lo && x <= hi {
                Ok(x)
            } else {
                Err(format!("stability.{key} = {x}: must be in [{lo}, {hi}]"))
            }
        };
        let spec = Self {
            x,
            y,
            compare,
            baseline,
            acted,
            growth: number("growth", 2.0, 1.0, 1e6)?,
            floor_j: number("floor_j", 1e-3, 0.0, 1e6)?,
            losses: number("losses", 2.0, 0.0, 1e9)?,
        };
        if let Some(k) = t.keys().next() {
            return Err(format!(
                "stability.{k}: unknown key (x, y, compare, baseline, acted, growth, floor_j, losses)"
            ));
        }
        Ok(spec)
    }

    /// The class of a trial with measures `v` (by column), or diverged.
    pub fn class(&self, failed: bool, v: &BTreeMap<String, f64>) -> Class {
        if failed {
            return Class::Diverged;
        }
        let get = |k: &str| v.get(k).copied();
        if let (Some(a), Some(b)) = (get("kinetic_peak_first_j"), get("kinetic_peak_second_j")) {
            if b > self.growth * a && b > self.floor_j {
                return Class::Growing;
            }
        }
        if get("contact_losses").is_some_and(|n| n > self.losses) {
            return Class::Chatter;
        }
        Class::Stable
    }
}

struct Trial<'a> {
    levels: &'a [String],
    class: Class,
    values: BTreeMap<String, f64>,
}

/// Writes the map, the table and the report of `study`'s stability into `out`.
pub fn write<E: Experiment>(
    out: &Path,
    spec: &StabilitySpec,
    study: &Study,
    experiment: &E,
    points: &[Point<E::Config>],
    outcomes: &[E::Outcome],
) -> Result<(), String> {
    let trials: Vec<Trial> = points
        .iter()
        .zip(outcomes)
        .map(|(p, o)| {
            let values: BTreeMap<String, f64> = experiment.values(o).into_iter().collect();
            Trial {
                levels: &p.levels,
                class: spec.class(experiment.failed(o), &values),
                values,
            }
        })
        .collect();
    let index = |f: &str| study.factors.iter().position(|x| x == f).expect("checked");
    let (ix, iy) = (index(&spec.x), index(&spec.y));
    let mut header = vec!["trial".to_string()];
    header.extend(study.factors.iter().cloned());
    header.push("class".into());
    let rows: Vec<Vec<String>> = points
        .iter()
        .zip(&trials)
        .map(|(p, t)| {
            let mut row = vec![p.index.to_string()];
            row.extend(t.levels.iter().cloned());
            row.push(t.class.name().into());
            row
        })
        .collect();
    crate::table::write_csv(&out.join("stability.csv"), &header, &rows)?;
    let panels = panels(study, ix, iy, &trials);
    draw_map(out, study, spec, ix, iy, &panels)?;
    let report = report(spec, study, experiment, ix, iy, &trials, &panels);
    let path = out.join("stability.md");
    std::fs::write(&path, report).map_err(|e| format!("{}: {e}", path.display()))
}

/// (panel label, the worst class per (y level, x level)) per combination of the other factors.
type Panels = Vec<(String, Vec<Vec<Option<Class>>>)>;

fn panels(study: &Study, ix: usize, iy: usize, trials: &[Trial]) -> Panels {
    let label = |t: &Trial| {
        study
            .factors
            .iter()
            .zip(t.levels)
            .enumerate()
            .filter(|(i, _)| *i != ix && *i != iy)
            .map(|(_, (f, l))| format!("{} {l}", short(f)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let pos = |i: usize, l: &str| study.levels[i].iter().position(|x| x.label == l);
    let mut out: Panels = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    for t in trials {
        let name = label(t);
        let k = *index.entry(name.clone()).or_insert_with(|| {
            let grid = vec![vec![None; study.levels[ix].len()]; study.levels[iy].len()];
            out.push((name, grid));
            out.len() - 1
        });
        if let (Some(x), Some(y)) = (pos(ix, &t.levels[ix]), pos(iy, &t.levels[iy])) {
            let cell = &mut out[k].1[y][x];
            *cell = Some(cell.map_or(t.class, |c: Class| c.max(t.class)));
        }
    }
    out
}

/// A factor's path without its sections ("controller.joint.frequency_hz" → "frequency_hz").
fn short(f: &str) -> &str {
    f.rsplit('.').next().unwrap_or(f)
}

/// What the map draws, and how large.
struct Map<'a> {
    title: String,
    study: &'a Study,
    ix: usize,
    iy: usize,
    panels: &'a Panels,
    /// Panel width and height, cell width and height [px].
    sizes: (i32, i32, i32, i32),
    cols: usize,
}

fn draw_map(
    out: &Path,
    study: &Study,
    spec: &StabilitySpec,
    ix: usize,
    iy: usize,
    panels: &Panels,
) -> Result<(), String> {
    register_font();
    let cols = panels.len().clamp(1, 6);
    let rows = panels.len().div_ceil(cols);
    let (nx, ny) = (study.levels[ix].len(), study.levels[iy].len());
    let (cell_w, cell_h) = (64, 34);
    let (pw, ph) = (
        (110 + cell_w * nx as i32).max(300),
        76 + cell_h * ny as i32 + 40,
    );
    let size = ((pw * cols as i32) as u32, (90 + ph * rows as i32) as u32);
    let m = Map {
        title: format!(
            "Stability: {} (columns) × {} (rows); classes by our thresholds, see stability.md",
            short(&spec.x),
            short(&spec.y)
        ),
        study,
        ix,
        iy,
        panels,
        sizes: (pw, ph, cell_w, cell_h),
        cols,
    };
    let (svg, png) = (out.join("stability.svg"), out.join("stability.png"));
    map(SVGBackend::new(&svg, size).into_drawing_area(), &m)
        .map_err(|x| format!("{}: {x}", svg.display()))?;
    map(BitMapBackend::new(&png, size).into_drawing_area(), &m)
        .map_err(|x| format!("{}: {x}", png.display()))
}

fn map<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    m: &Map,
) -> Result<(), String> {
    let Map {
        title,
        study,
        ix,
        iy,
        panels,
        sizes: (pw, ph, cw, ch),
        cols,
    } = m;
    let (ix, iy, pw, ph, cw, ch, cols) = (*ix, *iy, *pw, *ph, *cw, *ch, *cols);
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    let text = |size: u32, h: HPos| {
        ("sans-serif", size)
            .into_font()
            .color(&COLORS[0])
            .pos(Pos::new(h, VPos::Center))
    };
    root.fill(&WHITE).map_err(e)?;
    let (w, _) = root.dim_in_pixel();
    root.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, 24),
        text(20, HPos::Center),
    ))
    .map_err(e)?;
    // The legend.
    let classes = [
        Class::Stable,
        Class::Chatter,
        Class::Growing,
        Class::Diverged,
    ];
    for (k, c) in classes.iter().enumerate() {
        let x0 = 20 + 150 * k as i32;
        root.draw(&Rectangle::new(
            [(x0, 52), (x0 + 24, 70)],
            c.color().filled(),
        ))
        .map_err(e)?;
        root.draw(&Text::new(c.name(), (x0 + 30, 61), text(15, HPos::Left)))
            .map_err(e)?;
    }
    for (k, (label, grid)) in panels.iter().enumerate() {
        let (x0, y0) = ((k % cols) as i32 * pw, 90 + (k / cols) as i32 * ph);
        root.draw(&Text::new(
            label.clone(),
            (x0 + 10, y0 + 14),
            text(14, HPos::Left),
        ))
        .map_err(e)?;
        let (gx, gy) = (x0 + 100, y0 + 40);
        for (j, row) in grid.iter().enumerate() {
            let y = gy + ch * (grid.len() - 1 - j) as i32;
            root.draw(&Text::new(
                study.levels[iy][j].label.clone(),
                (gx - 6, y + ch / 2),
                text(13, HPos::Right),
            ))
            .map_err(e)?;
            for (i, cell) in row.iter().enumerate() {
                let x = gx + cw * i as i32;
                let fill = cell.map_or(RGBColor(238, 238, 238), Class::color);
                root.draw(&Rectangle::new(
                    [(x, y), (x + cw - 2, y + ch - 2)],
                    fill.filled(),
                ))
                .map_err(e)?;
            }
        }
        let yb = gy + ch * grid.len() as i32 + 10;
        for (i, l) in study.levels[ix].iter().enumerate() {
            root.draw(&Text::new(
                l.label.clone(),
                (gx + cw * i as i32 + cw / 2, yb),
                text(12, HPos::Center),
            ))
            .map_err(e)?;
        }
    }
    root.present().map_err(e)?;
    Ok(())
}

fn report<E: Experiment>(
    spec: &StabilitySpec,
    study: &Study,
    experiment: &E,
    ix: usize,
    iy: usize,
    trials: &[Trial],
    panels: &Panels,
) -> String {
    let mut s = String::new();
    let n = trials.len();
    let count = |c: Class| trials.iter().filter(|t| t.class == c).count();
    let _ = writeln!(s, "# Stability\n");
    let _ = writeln!(
        s,
        "{n} trials: {} stable, {} chatter, {} growing, {} diverged.\n",
        count(Class::Stable),
        count(Class::Chatter),
        count(Class::Growing),
        count(Class::Diverged)
    );
    let _ = writeln!(s, "## The criteria (ours)\n");
    let _ = writeln!(
        s,
        "- **diverged**: the trial failed (a non-finite state, the plant's energy bound, a step the integrator could not resolve).\n\
         - **growing**: the arm's largest kinetic energy over the second half of the measured time is more than {} × that over the first half and more than {} J.\n\
         - **chatter**: the contact (where the environment can be left) was lost more than {} times over the measured time (checked after every integration step; the contact share is reported, not judged: an arm its joint springs hold off the plane is not unstable).\n\
         - **stable**: none of these.\n",
        spec.growth, spec.floor_j, spec.losses
    );
    let _ = writeln!(
        s,
        "What the thresholds decide (trials whose class changes):\n"
    );
    let _ = writeln!(
        s,
        "| threshold | value | halved | doubled |\n|---|---|---|---|"
    );
    let changes = |f: &dyn Fn(&mut StabilitySpec, f64), v: f64| {
        let at = |x: f64| {
            let mut other = spec.clone();
            f(&mut other, x);
            trials
                .iter()
                .filter(|t| t.class != Class::Diverged && other.class(false, &t.values) != t.class)
                .count()
        };
        (at(v / 2.0), at(v * 2.0))
    };
    type Setter = dyn Fn(&mut StabilitySpec, f64);
    let rows: [(&str, f64, &Setter); 3] = [
        ("growth", spec.growth, &|s, x| s.growth = x.max(1.0)),
        ("floor_j", spec.floor_j, &|s, x| s.floor_j = x),
        ("losses", spec.losses, &|s, x| s.losses = x),
    ];
    for (name, v, f) in rows {
        let (h, d) = changes(f, v);
        let _ = writeln!(s, "| {name} | {v} | {h} | {d} |");
    }
    let _ = writeln!(
        s,
        "\n## The map\n\nColumns: {}; rows: {}; one line per combination of the other factors (the worst class of its replicates).\n",
        spec.x, spec.y
    );
    let _ = write!(s, "| panel | {} ↓ / {} → |", short(&spec.y), short(&spec.x));
    for l in &study.levels[ix] {
        let _ = write!(s, " {} |", l.label);
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "|---|---|{}", "---|".repeat(study.levels[ix].len()));
    for (label, grid) in panels {
        for (j, row) in grid.iter().enumerate() {
            let _ = write!(s, "| {label} | {} |", study.levels[iy][j].label);
            for c in row {
                let _ = write!(s, " {} |", c.map_or("—", Class::name));
            }
            let _ = writeln!(s);
        }
    }
    let _ = writeln!(s, "\n## Every trial that is not stable\n");
    let unstable: Vec<&Trial> = trials.iter().filter(|t| t.class != Class::Stable).collect();
    if unstable.is_empty() {
        let _ = writeln!(s, "None.");
    } else {
        let _ = writeln!(
            s,
            "| {} | class | kinetic peak 1st → 2nd half [J] | contact losses | contact share |",
            study
                .factors
                .iter()
                .map(|f| short(f))
                .collect::<Vec<_>>()
                .join(" | ")
        );
        let _ = writeln!(s, "|{}", "---|".repeat(study.factors.len() + 4));
        for t in unstable {
            let v = |k: &str| {
                t.values
                    .get(k)
                    .map_or("—".to_string(), |x| format!("{x:.4}"))
            };
            let _ = writeln!(
                s,
                "| {} | {} | {} → {} | {} | {} |",
                t.levels.join(" | "),
                t.class.name(),
                v("kinetic_peak_first_j"),
                v("kinetic_peak_second_j"),
                v("contact_losses"),
                v("contact_share")
            );
        }
    }
    if let Some(c) = &spec.compare {
        compare(&mut s, spec, study, experiment, c, trials);
    }
    s
}

/// Each level of factor `c` against its first, over the pairs of trials that differ only in it.
fn compare<E: Experiment>(
    s: &mut String,
    spec: &StabilitySpec,
    study: &Study,
    experiment: &E,
    c: &str,
    trials: &[Trial],
) {
    let ic = study.factors.iter().position(|x| x == c).expect("checked");
    let measure = study
        .measure
        .clone()
        .unwrap_or_else(|| experiment.default_measures()[0].clone());
    let first = spec
        .baseline
        .clone()
        .unwrap_or_else(|| study.levels[ic][0].label.clone());
    let _ = writeln!(
        s,
        "\n## What {c} costs\n\nEach level against `{first}`, over the pairs of trials that differ only in {c}: the change of {measure} (relative to the baseline's), over all pairs and over those where the level acted{}.\n",
        spec.acted
            .as_ref()
            .map_or(String::new(), |a| format!(" ({a} > 0)"))
    );
    let _ = writeln!(
        s,
        "| level | pairs | class changed | median change | largest change | acted in | median change where it acted | largest where it acted |\n|---|---|---|---|---|---|---|---|"
    );
    let key = |t: &Trial| {
        let mut l = t.levels.to_vec();
        l[ic].clear();
        l
    };
    // Each trial's baseline by its other levels (the first such trial): one pass, not one
    // search per trial.
    let mut baselines: HashMap<Vec<String>, &Trial> = HashMap::new();
    for b in trials.iter().filter(|b| b.levels[ic] == first) {
        baselines.entry(key(b)).or_insert(b);
    }
    for level in study.levels[ic].iter().filter(|l| l.label != first) {
        let (mut all, mut acted, mut changed, mut pairs) = (Vec::new(), Vec::new(), 0, 0);
        for t in trials.iter().filter(|t| t.levels[ic] == level.label) {
            let Some(base) = baselines.get(&key(t)) else {
                continue;
            };
            pairs += 1;
            changed += usize::from(base.class != t.class);
            let (Some(a), Some(b)) = (base.values.get(&measure), t.values.get(&measure)) else {
                continue;
            };
            let rel = (b - a) / a.abs().max(1e-12);
            all.push(rel);
            let did = spec
                .acted
                .as_ref()
                .and_then(|k| t.values.get(k))
                .is_some_and(|x| *x > 0.0);
            if did {
                acted.push(rel);
            }
        }
        let pct = |v: &mut Vec<f64>, f: fn(&[f64]) -> f64| {
            if v.is_empty() {
                "—".to_string()
            } else {
                v.sort_by(f64::total_cmp);
                format!("{:+.2} %", 100.0 * f(v))
            }
        };
        let median = |v: &[f64]| v[v.len() / 2];
        let largest = |v: &[f64]| {
            if v[0].abs() > v[v.len() - 1].abs() {
                v[0]
            } else {
                v[v.len() - 1]
            }
        };
        let _ = writeln!(
            s,
            "| {} | {pairs} | {changed} | {} | {} | {} | {} | {} |",
            level.label,
            pct(&mut all, median),
            pct(&mut all, largest),
            acted.len(),
            pct(&mut acted, median),
            pct(&mut acted, largest),
        );
    }
}
