//! The experiment: the crank trial and its conditions, Table II's controllers, the sweep of
//! every condition, the crank trial as a study, and the nullspace-dimension question.

pub mod crank;
pub mod nullspace_dimension;
pub mod study;
pub mod sweep;
pub mod table2;
