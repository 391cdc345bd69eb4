//! Command-line interface. The doc comments here are the `--help` text.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use crate::scenario::{EgoPolicy, Format};

/// Plan-MAE: self-supervised pretraining for integrated prediction and planning.
///
/// The workflow is: `pack` driving scenes into shards, `pretrain` the encoders with the four
/// Plan-MAE tasks, `finetune` the planner, and `eval --report` it. `inspect` shows what a packed
/// directory or a model config holds. Every command that trains or packs takes `--config FILE`
/// (presets in configs/) and repeatable `--set section.key=value` overrides.
///
/// Exit codes: 0 success, 1 failure (the message says why), 2 bad usage or config,
/// 130 interrupted by Ctrl-C (a checkpoint is saved first).
#[derive(Debug, Parser)]
#[command(name = "planmae", version, propagate_version = true, max_term_width = 100)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// libtorch threads (default: the config's `train.threads`, else all cores).
    #[arg(long, global = true)]
    pub threads: Option<usize>,
    /// No progress bars (they are also hidden when stderr is not a terminal).
    #[arg(long, short, global = true)]
    pub quiet: bool,
}

#[derive(Debug, Args, Clone)]
pub struct ConfigArgs {
    /// Config preset (JSON); see configs/ (paper.json holds every number of the paper).
    #[arg(long, short, default_value = "configs/cpu-small.json")]
    pub config: PathBuf,
    /// Override one config value, e.g. `--set train.max_steps=100 --set pretrain.mrr.ratio=0.3`.
    /// Values parse as JSON when they can (numbers, true/false, arrays), else as strings.
    /// Unknown keys are an error.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Method preset merged over the config before --set (repeatable): a name from
    /// configs/presets/ (plan-mae, wo-mrr, wo-mtr, wo-mnr, wo-etr, etr-to-mnr, traj-mae,
    /// forecast-mae, sept, ...) or a path to a JSON patch.
    #[arg(long = "preset", value_name = "NAME")]
    pub presets: Vec<String>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Turn driving scenes into packed tensor shards with the paper's features.
    ///
    /// Reads every scene under --input, cuts windows of T_h + 1 + T_f frames (the current frame
    /// is the window start + T_h; longer scenes give a window every `pack.stride` frames), builds
    /// the ego-centric features and labels, and writes OUT/{train,val,test}-NNNNN.safetensors plus
    /// OUT/manifest.json and the resolved OUT/config.json. Splits are by scene (by simulation for
    /// SUMO), never splitting one scene's windows. A bad scene is skipped and listed in the
    /// manifest's `skipped`; the pack fails only with --strict or when nothing could be packed.
    ///
    /// Examples:
    ///   planmae pack --format sumo --input data-sample/sumo --out packed/sample
    ///   planmae pack --format gpudrive --input ../waymo-json --ego all --out packed/womd
    ///   planmae pack --format womd --input training.tfrecord-00000-of-01000 --out packed/womd
    #[command(verbatim_doc_comment)]
    Pack {
        /// Input files or directories (directories are searched one level deep).
        #[arg(long, short, required = true, num_args = 1..)]
        input: Vec<PathBuf>,
        /// Input format.
        #[arg(long, short, value_enum)]
        format: Format,
        /// Output directory for shards and manifest.
        #[arg(long, short)]
        out: PathBuf,
        /// Which vehicles become the ego: the logged SDC, the last track, or every vehicle
        /// valid through the window (more samples per scene).
        #[arg(long, value_enum, default_value = "sdc")]
        ego: EgoPolicy,
        /// Frames between windows of long scenes (overrides pack.stride).
        #[arg(long)]
        stride: Option<usize>,
        /// Fail on the first bad scene instead of skipping it.
        #[arg(long)]
        strict: bool,
        /// Stop after this many scenes (0 = all).
        #[arg(long, default_value_t = 0)]
        limit: usize,
        #[command(flatten)]
        cfg: ConfigArgs,
    },
    /// Show what a packed directory holds (counts, splits, feature statistics), or with
    /// --model the size and cost of a model config.
    ///
    /// Examples:
    ///   planmae inspect packed/sample
    ///   planmae inspect --model configs/paper.json --json
    #[command(verbatim_doc_comment)]
    Inspect {
        /// A packed directory.
        dir: Option<PathBuf>,
        /// Summarise the model of this config instead: parameters and forward GFLOPs.
        #[arg(long, value_name = "CONFIG")]
        model: Option<PathBuf>,
        /// Overrides for --model.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Shards read for the statistics.
        #[arg(long, default_value_t = 8)]
        max_shards: usize,
    },
    /// Measure training throughput, matmul peak and planning latency on random batches.
    Bench {
        #[command(flatten)]
        cfg: ConfigArgs,
        /// Optimizer steps timed (after warm-up).
        #[arg(long, default_value_t = 10)]
        steps: usize,
        /// Write the results as JSON here too.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Packed data to time the loader on (optional).
        #[arg(long)]
        data: Option<PathBuf>,
        /// cpu or cuda.
        #[arg(long, default_value = "cpu")]
        device: String,
    },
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
    #[command(verbatim_doc_comment)]
    Pretrain {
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
    },
    /// Fine-tune the integrated prediction and planning model.
    Finetune {
        #[command(flatten)]
        cfg: ConfigArgs,
        #[arg(long)]
        data: PathBuf,
        #[arg(long)]
        out: PathBuf,
        #[arg(long)]
        init: Option<PathBuf>,
    },
    /// Evaluate a fine-tuned model and write a report.
    Eval {
        #[arg(long)]
        checkpoint: PathBuf,
        #[arg(long)]
        data: PathBuf,
        #[arg(long, default_value = "test")]
        split: String,
        #[arg(long)]
        report: Option<PathBuf>,
    },
}
