//! What a trial shows of its closed loop's stability: whether the arm's kinetic energy grows
//! from the first half of the measured time to the second, and how often a contact that was
//! made is lost (chatter). The criteria that read them are a study's (`study::stability`).

use crate::Simulator;
use serde::{Deserialize, Serialize};

/// The stability measures of a trial (each motion's kept time split in halves).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stability {
    /// The largest kinetic energy ½ q̇ᵀ M q̇ of the arm over the first half [J].
    pub kinetic_peak_first_j: f64,
    /// The same over the second half [J].
    pub kinetic_peak_second_j: f64,
    /// How often the contact was lost, checked after every integration step, for an
    /// environment that can be left (a plane); None for one that cannot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_losses: Option<usize>,
    /// The share of the measured time in contact (same environments).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_share: Option<f64>,
}

/// The running [`Stability`] of a trial (allocates nothing): the simulator's contact tally
/// ([`crate::ContactTally`], every accepted step) differenced over the measured periods.
pub struct StabilityTally {
    settle: f64,
    middle: f64,
    period: f64,
    stability: Stability,
    last: Option<(u64, f64)>,
    kept: f64,
    touching: f64,
}

impl StabilityTally {
    /// For motions of `duration` [s] measured after `settle` [s], control period `period`.
    pub fn new(settle: f64, duration: f64, period: f64) -> Self {
        Self {
            settle,
            middle: 0.5 * (settle + duration),
            period,
            stability: Stability::default(),
            last: None,
            kept: 0.0,
            touching: 0.0,
        }
    }

    /// Adds a control step at time `t` into its motion (the period that ended here): the
    /// arm's kinetic energy now.
    pub fn add(&mut self, t: f64, kinetic: f64, sim: &Simulator) {
        let now = sim.contact.map(|c| (c.losses, c.time_s));
        let before = std::mem::replace(&mut self.last, now);
        if t < self.settle {
            return;
        }
        let s = &mut self.stability;
        let peak = if t < self.middle {
            &mut s.kinetic_peak_first_j
        } else {
            &mut s.kinetic_peak_second_j
        };
        *peak = peak.max(kinetic);
        // The simulator's counts only grow (a motion's restart sets the plant back, not them).
        if let (Some((losses, time)), Some((l0, t0))) = (now, before) {
            *s.contact_losses.get_or_insert(0) += (losses - l0) as usize;
            self.kept += self.period;
            self.touching += (time - t0).min(self.period);
        }
    }

    /// The measures so far.
    pub fn finish(&self) -> Stability {
        Stability {
            contact_share: (self.kept > 0.0).then(|| self.touching / self.kept),
            ..self.stability.clone()
        }
    }
}
