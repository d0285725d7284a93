//! # experiment — the reproduction of Hermus et al. 2021
//!
//! Every condition of Table III for each plant (in parallel), the analyses of the paper's
//! §II-E and Appendices A and B, the figures, and a report whose verdicts are computed from the
//! data by stated rules.

pub mod analysis;
pub mod appendix_b;
pub mod figures;
pub mod reproduce;
pub mod stats;
pub mod sweep;
