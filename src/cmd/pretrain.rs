//! `planmae pretrain`: the arguments; the run is `pretrain::run`.

use std::path::PathBuf;

use anyhow::Result;

use super::{print_run_summary, training_setup, ConfigArgs, Global};

/// Pretrain the encoders with the Plan-MAE tasks (MTR, MRR, MNR, ETR).
///
/// Masked trajectory, road and navigation reconstruction train the agent, map and route
/// encoders; ego tail reconstruction (ETR) aligns them through the fusion encoder. The run
/// directory gets config.json, metrics.jsonl (one JSON object per logged step and per
/// validation), and checkpoints/ (atomic; --resume continues exactly). Ctrl-C saves a
/// checkpoint and exits with 130; a NaN/inf loss stops the run and keeps the last good one.
///
/// Examples:
///   planmae pretrain --data packed/sample --out runs/pt
///   planmae pretrain --preset wo-mrr --data packed/sample --out runs/pt-wo-mrr
///   planmae pretrain --set pretrain.mrr.ratio=0.3 --set train.max_steps=500 ...
///   planmae pretrain --data packed/sample --out runs/pt --resume
///
/// Data-parallel: started by torchrun or srun (or scripts/launch-local.sh N ...), every rank
/// trains on its slice of a global batch of ranks x train.batch_size and rank 0 writes the run
/// (see README, "Data-parallel training"); train.dist_timeout_s bounds waiting for a lost rank.
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
    #[command(flatten)]
    cfg: ConfigArgs,
    /// A packed directory (planmae pack); trains on `train`, validates on `val`.
    #[arg(long)]
    data: PathBuf,
    /// Run directory.
    #[arg(long)]
    out: PathBuf,
    /// Continue the run in --out from its latest checkpoint.
    #[arg(long)]
    resume: bool,
    /// cpu or cuda.
    #[arg(long, default_value = "cpu")]
    device: String,
}

pub fn run(a: Args, g: Global) -> Result<()> {
    let (config, device) = training_setup(&a.cfg, g.threads, &a.device)?;
    let s = planmae::pretrain::run(&config, &a.data, &a.out, a.resume, device, g.progress())?;
    print_run_summary("pretrained", &s, &a.out);
    Ok(())
}
