//! planmae: Plan-MAE pretraining, fine-tuning and evaluation for integrated prediction and
//! planning (Ren et al., "Self-supervised Pretraining for Integrated Prediction and Planning of
//! Automated Vehicles"). Data flows scenario -> features -> shards -> batches -> model ->
//! losses/metrics -> report; each stage is one module.

pub mod bench;
pub mod cli;
pub mod config;
pub mod data;
pub mod eval;
pub mod features;
pub mod geometry;
pub mod inspect;
pub mod model;
pub mod pack;
pub mod pretrain;
pub mod progress;
pub mod scenario;
pub mod shards;
pub mod train;
pub mod util;

/// An error in how planmae was called (bad flag, bad config): exit code 2 rather than 1.
#[derive(Debug)]
pub struct UsageError(pub String);

impl UsageError {
    pub fn new(msg: impl Into<String>) -> Self {
        UsageError(msg.into())
    }
    pub fn wrap(e: anyhow::Error) -> anyhow::Error {
        anyhow::Error::new(UsageError(format!("{e:#}")))
    }
}

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

/// `planmae inspect --model`: parameters and analytic forward cost of a config's model.
pub fn model_summary(cfg: &config::Config) -> anyhow::Result<serde_json::Value> {
    let _ = cfg;
    anyhow::bail!("the model is not built yet (issue 3)")
}
