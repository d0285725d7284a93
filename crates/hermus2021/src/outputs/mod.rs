//! The outputs: the CSV files, the cells of Table III, the paper's figures, the replay pages
//! and the report.

pub mod calibration_report;
pub mod output;
pub mod paper_figures;
pub mod replays;
pub mod report;
pub mod table;
