//! # experiment — the reproduction of Hermus et al. 2021
//!
//! Every condition of Table III for each plant (in parallel, repeated on the hardware-like
//! plant), the analyses of the paper's §II-E in the paper's design and between trials,
//! Appendices A and B, the findings as rules derived from the paper's own sentences, the
//! error budget and the sensitivity to what the paper does not give, the figures and a report.

//! Grouped by stage: [`experiment`] (what runs), [`analysis`] (what it means), [`outputs`]
//! (what is written), and [`reproduce`], which takes them in that order.

#![warn(missing_docs)]

pub mod analysis;
pub mod experiment;
pub mod outputs;
pub mod reproduce;
