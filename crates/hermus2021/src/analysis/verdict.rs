//! The machinery of a verdict: checks of deciding quantities against thresholds, whose each
//! threshold is, their margins, and the verdict they add up to.

use serde::Serialize;

/// A verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// Every check passes.
    Holds,
    /// Some do.
    Partly,
    /// None does.
    DoesNotHold,
    /// A quantity it needs is missing (a failed trial).
    Undetermined,
}

impl Verdict {
    /// As text.
    pub fn text(&self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Partly => "partly",
            Verdict::DoesNotHold => "does not hold",
            Verdict::Undetermined => "undetermined",
        }
    }
}

/// Which way a check goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Op {
    /// value < threshold.
    Less,
    /// value > threshold.
    Greater,
}

/// Whose a threshold is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Source {
    /// A number the paper gives.
    Paper,
    /// A direction the paper states (a comparison with zero or with another cell).
    Direction,
    /// The project's reading of a word the paper gives no number for.
    Ours,
}

/// One check of a rule.
#[derive(Clone, Debug, Serialize)]
pub struct Check {
    /// What is compared, in words.
    pub what: String,
    /// The deciding quantity (SI: m, N, or a ratio); `None` when a cell is missing.
    pub value: Option<f64>,
    /// The comparison.
    pub op: Op,
    /// The threshold.
    pub threshold: f64,
    /// Whose threshold.
    pub source: Source,
    /// Display unit: "mm" (value in m), "N", "" (ratio), "%" (fraction).
    pub unit: &'static str,
    /// Scale of the margin when the threshold is zero.
    pub scale: f64,
}

impl Check {
    pub(crate) fn new(what: impl Into<String>, value: Option<f64>, op: Op, threshold: f64) -> Self {
        Self {
            what: what.into(),
            value,
            op,
            threshold,
            source: Source::Direction,
            unit: "",
            scale: 1.0,
        }
    }
    pub(crate) fn source(mut self, s: Source) -> Self {
        self.source = s;
        self
    }
    pub(crate) fn unit(mut self, u: &'static str, scale: f64) -> Self {
        self.unit = u;
        self.scale = scale;
        self
    }

    /// Whether it passes (`None` if the value is missing or not finite).
    pub fn passes(&self) -> Option<bool> {
        let v = self.value.filter(|v| v.is_finite())?;
        Some(match self.op {
            Op::Less => v < self.threshold,
            Op::Greater => v > self.threshold,
        })
    }

    /// Signed distance to the threshold, positive when passing, relative to |threshold| (or to
    /// `scale` when the threshold is zero).
    pub fn margin(&self) -> Option<f64> {
        let v = self.value.filter(|v| v.is_finite())?;
        let d = match self.op {
            Op::Less => self.threshold - v,
            Op::Greater => v - self.threshold,
        };
        let s = if self.threshold != 0.0 {
            self.threshold.abs()
        } else {
            self.scale
        };
        Some(d / s)
    }

    /// Within 10 % of its threshold.
    pub fn knife_edge(&self) -> bool {
        self.margin().is_some_and(|m| m.abs() < KNIFE_EDGE)
    }

    /// `value op threshold` in display units.
    pub fn display(&self) -> String {
        let f = |x: f64| match self.unit {
            "mm" => format!("{:.3} mm", x * 1e3),
            "N" => format!("{x:.3} N"),
            "%" => format!("{:.1} %", x * 100.0),
            _ => format!("{x:.3}"),
        };
        let op = match self.op {
            Op::Less => "<",
            Op::Greater => ">",
        };
        match self.value {
            Some(v) => format!("{} {op} {}", f(v), f(self.threshold)),
            None => format!("(missing) {op} {}", f(self.threshold)),
        }
    }
}

/// A margin below this share of the threshold marks a knife-edge verdict.
pub const KNIFE_EDGE: f64 = 0.1;

/// A finding's evaluation on one plant.
#[derive(Clone, Debug, Serialize)]
pub struct Finding {
    /// 1–8, docs/design.md §8.
    pub number: usize,
    /// The claim in short.
    pub claim: String,
    /// The paper's sentences it rests on.
    pub quotes: Vec<&'static str>,
    /// The rule derived from them.
    pub rule: String,
    /// The checks.
    pub checks: Vec<Check>,
    /// The verdict.
    pub verdict: Verdict,
    /// Some check is within 10 % of its threshold.
    pub knife_edge: bool,
}

impl Finding {
    pub(crate) fn new(
        number: usize,
        claim: &str,
        quotes: Vec<&'static str>,
        rule: &str,
        checks: Vec<Check>,
    ) -> Self {
        let verdict = verdict(&checks);
        Self {
            number,
            claim: claim.into(),
            quotes,
            rule: rule.into(),
            knife_edge: checks.iter().any(Check::knife_edge),
            checks,
            verdict,
        }
    }

    /// The smallest margin of its checks (the one that decides how safe the verdict is).
    pub fn deciding(&self) -> Option<&Check> {
        self.checks
            .iter()
            .filter(|c| c.margin().is_some())
            .min_by(|a, b| {
                let (x, y) = (a.margin().unwrap().abs(), b.margin().unwrap().abs());
                x.total_cmp(&y)
            })
    }
}

/// Holds if every check passes, does not hold if none does, partly otherwise; undetermined if
/// any is missing.
pub fn verdict(checks: &[Check]) -> Verdict {
    let r: Option<Vec<bool>> = checks.iter().map(Check::passes).collect();
    match r {
        None => Verdict::Undetermined,
        Some(v) if v.is_empty() => Verdict::Undetermined,
        Some(v) if v.iter().all(|p| *p) => Verdict::Holds,
        Some(v) if v.iter().all(|p| !*p) => Verdict::DoesNotHold,
        Some(_) => Verdict::Partly,
    }
}
