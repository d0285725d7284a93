//! The analysis: the paper's statistics, Appendices A and B, the findings and their verdicts,
//! the error budget and the sensitivity to what the paper does not give.

pub mod appendix_a;
pub mod appendix_b;
pub mod budget;
pub mod calibration;
pub mod findings;
pub mod inertial_error;
pub mod sensitivity;
pub mod statistics;
pub mod verdict;
