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
pub mod finetune;
pub mod geometry;
pub mod inspect;
pub mod model;
pub mod pack;
pub mod pretrain;
pub mod progress;
pub mod report;
pub mod scenario;
pub mod shards;
pub mod train;
pub mod util;
pub mod viz;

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

/// `--device cpu|cuda`.
pub fn parse_device(name: &str) -> anyhow::Result<tch::Device> {
    match name {
        "cpu" => Ok(tch::Device::Cpu),
        "cuda" if tch::Cuda::is_available() => Ok(tch::Device::Cuda(0)),
        "cuda" => Err(UsageError::wrap(anyhow::anyhow!(
            "--device cuda: no CUDA device (this libtorch is CPU-only or no GPU is visible)"
        ))),
        other => Err(UsageError::wrap(anyhow::anyhow!(
            "--device {other}: expected cpu or cuda"
        ))),
    }
}

/// `planmae pretrain`: the Plan-MAE (or preset) objective on the `train` split of `data`,
/// validated on `val` when it has samples.
pub fn run_pretrain(
    cfg: &config::Config,
    data: &std::path::Path,
    out: &std::path::Path,
    resume: bool,
    device: tch::Device,
    progress: bool,
) -> anyhow::Result<train::TrainSummary> {
    let src = data::SplitSource::open(data, "train")?;
    src.manifest.check_data(&cfg.data, "the config")?;
    let val = data::SplitSource::open(data, "val").ok();
    let bpe = src.num_batches(&data::LoaderOptions {
        batch_size: cfg.train.batch_size,
        drop_last: true,
        ..Default::default()
    });
    if bpe == 0 {
        anyhow::bail!(
            "the train split has {} samples, fewer than one batch of {} (lower train.batch_size)",
            src.num_samples(),
            cfg.train.batch_size
        );
    }
    tch::manual_seed(cfg.train.seed as i64);
    let vs = tch::nn::VarStore::new(device);
    let task = pretrain::PretrainTask::new(
        &vs.root(),
        cfg,
        train::schedule::total_steps(&cfg.train, bpe),
    );
    let opts = train::TrainOptions {
        resume,
        progress,
        label: format!("pretrain {}", cfg.name),
        config: Some(cfg.clone()),
        ..Default::default()
    };
    train::train(out, &vs, &task, &src, val.as_ref(), &cfg.train, &opts)
}
