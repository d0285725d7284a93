//! # experiment — the reproduction of Hermus et al. 2021
//!
//! Every condition of Table III for each plant (in parallel, repeated on the hardware-like
//! plant), the analyses of the paper's §II-E in the paper's design and between trials,
//! Appendices A and B, the findings as rules derived from the paper's own sentences, the
//! error budget and the sensitivity to what the paper does not give, the figures and a report.

#![warn(missing_docs)]

pub mod appendix_a;
pub mod appendix_b;
pub mod budget;
pub mod crank;
pub mod findings;
pub mod nullspace_dimension;
pub mod output;
pub mod paper_figures;
pub mod replays;
pub mod report;
pub mod reproduce;
pub mod sensitivity;
pub mod statistics;
pub mod study;
pub mod sweep;
pub mod table;
pub mod table2;
pub mod verdict;
