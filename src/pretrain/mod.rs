//! Plan-MAE pretraining: the masking rules (masks.rs) and the four tasks plus the adapted
//! baselines as one training-engine task (tasks.rs).

pub mod masks;
pub mod tasks;

pub use tasks::{enabled_tasks, PretrainTask};
