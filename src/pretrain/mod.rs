//! Plan-MAE pretraining: the masking rules (masks.rs), the four tasks plus the adapted
//! baselines as one training-engine task (tasks.rs), pictures of what they reconstruct
//! (pictures.rs), and the pretraining run (`run`).

pub mod masks;
pub mod pictures;
pub mod tasks;

use std::path::Path;

use anyhow::Result;

use crate::config::Config;
use crate::data::SplitSource;
use crate::train::TrainSummary;

pub use tasks::{enabled_tasks, is_head, PretrainTask};

/// `planmae pretrain`: the Plan-MAE (or preset) objective on the `train` split of `data`,
/// validated on `val` when it has samples.
pub fn run(
    cfg: &Config,
    data: &Path,
    out: &Path,
    resume: bool,
    device: tch::Device,
    progress: bool,
) -> Result<TrainSummary> {
    let src = SplitSource::open(data, "train")?;
    src.manifest.check_data(&cfg.data, "the config")?;
    let val = SplitSource::open(data, "val").ok();
    let bpe = crate::train::full_batches(&src, &cfg.train, " (lower train.batch_size)")?;
    tch::manual_seed(cfg.train.seed as i64);
    let vs = tch::nn::VarStore::new(device);
    let task = PretrainTask::new(
        &vs.root(),
        cfg,
        crate::train::schedule::total_steps(&cfg.train, bpe),
    );
    let opts = crate::train::TrainOptions {
        resume,
        progress,
        label: format!("pretrain {}", cfg.name),
        config: Some(cfg.clone()),
        ..Default::default()
    };
    let train_cfg = cfg.train_on(vs.device());
    crate::train::train(out, &vs, &task, &src, val.as_ref(), &train_cfg, &opts)
}
