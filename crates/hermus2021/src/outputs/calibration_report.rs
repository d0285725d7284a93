//! The report's section on the calibration to the paper's F statistics.

use crate::analysis::calibration::{Calibration, PostHoc, Reported, ALPHA};
use crate::analysis::findings::Finding;
use crate::outputs::report::failed_trials;
use std::fmt::Write as _;

/// Writes the section: the criterion, the fitted knobs with their uncertainty, each F's
/// residual and the knob that moves it most, and every verdict at the fit beside `default`'s.
pub fn section(w: &mut String, c: &Calibration, default: &[Finding]) {
    let _ = writeln!(w, "## Calibration to the paper's F statistics\n\nFitted to {} F statistics: the paper prints twelve (§III-E) and calls four more effects not significant; each F is an effect over the within-cell variance of one trial's four revolutions. The hardware-like plant's free knobs below are fitted to them by least squares on ln(F_sim / F_paper), with a one-sided penalty ln(F_sim / F_crit) where an effect the paper calls not significant exceeds its {:.0} % critical value (the criterion, the knobs and their bounds are **ours**). Levenberg–Marquardt in ln of each knob, forward differences; each evaluation a sweep of the 60 cells with one trial each, the same seeds at every point. Uncertainty: ±1 standard error of ln(knob) from s²(JᵀJ)⁻¹, s² the misfit per spare residual. {} sweeps; stopped on {}; criterion ½Σr² {:.3} at the defaults, {:.3} at the fit.\n", c.targets.len(), 100.0 * ALPHA, c.sweeps, c.stop, c.cost.0, c.cost.1);
    let _ = writeln!(
        w,
        "| knob | default | fitted | ±1 s.e. | note |\n|---|---|---|---|---|"
    );
    for (j, k) in c.knobs.iter().enumerate() {
        let x = c.fitted[j];
        let range = c.se_log[j].map_or("not determined by the Fs".into(), |s| {
            format!(
                "{:.3} – {:.3} (×÷ {:.2})",
                x * (-s).exp(),
                x * s.exp(),
                s.exp()
            )
        });
        let note = if c.at_bound[j] {
            format!("at its bound [{}, {}]", k.lo, k.hi)
        } else {
            String::new()
        };
        let _ = writeln!(
            w,
            "| {} | {} | {:.4} | {range} | {note} |",
            k.name, k.default, x
        );
    }
    let _ = writeln!(w, "\n| F | paper | default plant | fitted plant | residual ln(F/F_paper) | reached (within ×2, ours; n.s.: below F_crit) | moved most by (∂r/∂ln knob) |\n|---|---|---|---|---|---|---|");
    let mut unreached = Vec::new();
    for (i, p) in c.targets.iter().enumerate() {
        let paper = match p.reported {
            Reported::Value(v) => format!("{v}"),
            Reported::NotSignificant => format!("n.s. (< {:.2})", p.critical()),
        };
        let f = |x: Option<f64>| x.map_or("—".into(), |x| format!("{x:.2}"));
        let r = c.f_fitted[i].map(|x| p.residual(x));
        let reached = c.f_fitted[i].map(|x| p.reached(x));
        let most = c.sensitivity.get(i).and_then(|row| {
            row.iter()
                .enumerate()
                .filter(|(_, d)| d.abs() > 1e-3)
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .map(|(j, d)| format!("{} ({d:+.2})", c.knobs[j].name))
        });
        if let (Some(false), Some(x)) = (reached, c.f_fitted[i]) {
            let how = match p.reported {
                Reported::Value(v) => format!("{:.1}× the paper's", x / v),
                Reported::NotSignificant => format!(
                    "F = {x:.2}, significant (F_crit {:.2}) where the paper found no effect",
                    p.critical()
                ),
            };
            unreached.push((p.label(), how, most.clone()));
        }
        let _ = writeln!(
            w,
            "| {} | {paper} | {} | {} | {} | {} | {} |",
            p.label(),
            f(c.f_default[i]),
            f(c.f_fitted[i]),
            r.map_or("—".into(), |r| format!("{r:+.2}")),
            match reached {
                Some(true) => "yes",
                Some(false) => "**no**",
                None => "undetermined",
            },
            most.unwrap_or_default()
        );
    }
    if unreached.is_empty() {
        let _ = writeln!(w, "\nEvery F reaches the paper's at the fit.\n");
    } else {
        let _ = writeln!(w, "\n**{} F(s) the fitted plant does not reach** (beyond a factor of two, or significant where the paper found no effect), each with the knob that moves it most (∂ ln F / ∂ ln knob): an F no knob moves differs from the paper's in the size of its effect, something the knobs do not set; one that a knob moves but the fit leaves far off is traded against the others:\n", unreached.len());
        for (l, how, m) in unreached {
            let _ = writeln!(
                w,
                "- {l}: {how}{}",
                m.map_or(String::new(), |m| format!("; most sensitive to {m}"))
            );
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(w, "### Verdicts at the fitted plant\n\nThe reproduction's hardware sweep (its seed, protocol and replicates) rerun at the fitted knobs.\n\n| finding | default plant | fitted plant |\n|---|---|---|");
    for f in &c.findings {
        let d = default
            .iter()
            .find(|d| d.number == f.number)
            .map_or("—", |d| d.verdict.text());
        let mark = if d != f.verdict.text() {
            " (changed)"
        } else {
            ""
        };
        let _ = writeln!(w, "| {} | {d} | {}{mark} |", f.number, f.verdict.text());
    }
    if !c.post_hoc.is_empty() {
        let count = |f: fn(&PostHoc) -> Option<bool>| {
            c.post_hoc.iter().filter(|p| f(p) == Some(p.paper)).count()
        };
        let _ = writeln!(w, "\n### The paper's post-hoc tests\n\nSignificant at P < {ALPHA} (the weighting tests: significantly better than I), as the paper reports them (its design: one trial's four revolutions per cell). Agreeing with the paper: {} of {} at the default plant, {} at the fitted one.\n\n| test | paper | default plant | fitted plant |\n|---|---|---|---|", count(|p| p.default), c.post_hoc.len(), count(|p| p.fitted));
        let yes = |b: Option<bool>, paper: bool| match b {
            Some(x) if x == paper => if x { "significant" } else { "no" }.to_string(),
            Some(x) => format!("**{}**", if x { "significant" } else { "no" }),
            None => "—".into(),
        };
        for p in &c.post_hoc {
            let _ = writeln!(
                w,
                "| {} | {} | {} | {} |",
                p.test,
                if p.paper { "significant" } else { "no" },
                yes(p.default, p.paper),
                yes(p.fitted, p.paper)
            );
        }
    }
    let _ = writeln!(w);
    failed_trials(
        w,
        "the calibration",
        " (a point with a failed trial counts as infinitely bad)",
        &c.failures,
    );
}
