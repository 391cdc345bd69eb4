//! Evaluation: metrics as tensor functions and accumulators, collision geometry, reports.

pub mod baselines;
pub mod collision;
pub mod metrics;
pub mod pictures;
pub mod report;
pub mod run;
