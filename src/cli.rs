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
#[command(
    name = "planmae",
    version,
    propagate_version = true,
    max_term_width = 100
)]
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
    ///   planmae pack --input sumo:sims/ --input gpudrive:waymo-json/ --out packed/mixed
    #[command(verbatim_doc_comment)]
    Pack {
        /// Input files or directories (directories are searched one level deep). FORMAT:PATH
        /// gives an input its own format, so one pack can mix sources.
        #[arg(long, short, required = true, num_args = 1..)]
        input: Vec<String>,
        /// Format of the inputs without a FORMAT: prefix.
        #[arg(long, short, value_enum)]
        format: Option<Format>,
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
    ///
    /// Times the training step (forward, backward, AdamW, clipping) at `train.batch_size`, the
    /// achieved GFLOP/s (analytic count) against this machine's fp32 matmul peak measured in the
    /// same run, batch-1 planning latency, the forward time per stage and, with --data, the
    /// loader. Benchmarks own the machine: run nothing else meanwhile.
    ///
    /// Examples:
    ///   planmae bench --config configs/cpu-small.json --data packed/sample --json bench.json
    ///   planmae bench --config configs/paper.json --set train.batch_size=16 --steps 3
    #[command(verbatim_doc_comment)]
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
    /// Fine-tune the integrated prediction and planning model (optionally from pretrained
    /// encoders).
    ///
    /// Trains the whole model on the `train` split with the paper's loss (best-of-m L2 regression
    /// plus score cross-entropy, ego and agents, every decoder level), PlanTF state dropout and
    /// state perturbation as the config says. With --init, the agent, ego, map, route and fusion
    /// encoders are copied from a pretraining run (the list of loaded and fresh tensors is
    /// printed; a shape mismatch is an error); without it the model trains from scratch. The run
    /// directory is laid out as for `pretrain`, and --resume continues exactly.
    ///
    /// Examples:
    ///   planmae finetune --data packed/sample --out runs/ft --init runs/pt
    ///   planmae finetune --data packed/sample --out runs/ft-scratch
    ///   planmae finetune --preset gameformer --data packed/sample --out runs/gameformer
    #[command(verbatim_doc_comment)]
    Finetune {
        #[command(flatten)]
        cfg: ConfigArgs,
        /// A packed directory; trains on `train`, validates on `val`.
        #[arg(long)]
        data: PathBuf,
        /// Run directory.
        #[arg(long)]
        out: PathBuf,
        /// A pretraining run (or one of its checkpoints) to take the encoders from.
        #[arg(long)]
        init: Option<PathBuf>,
        /// Continue the run in --out from its latest checkpoint.
        #[arg(long)]
        resume: bool,
        /// cpu or cuda.
        #[arg(long, default_value = "cpu")]
        device: String,
    },
    /// Draw what pretraining reconstructs (the paper's Figure 2) and the run's loss curves.
    ///
    /// For the first --scenes samples of --split: each task's input with its mask (solid), the
    /// masked truth (dashed) and the reconstruction (coloured), as OUT/recon-NN.svg, plus
    /// OUT/loss-curves.svg from the run's metrics.jsonl and an OUT/index.html.
    ///
    /// Example:
    ///   planmae viz --pretrain runs/pt --data packed/sample --out viz/pt
    #[command(verbatim_doc_comment)]
    Viz {
        /// A pretraining run directory (or checkpoint).
        #[arg(long)]
        pretrain: PathBuf,
        /// The packed data the run was trained on (or any with the same features).
        #[arg(long)]
        data: PathBuf,
        /// Output directory for the SVGs and index.html.
        #[arg(long)]
        out: PathBuf,
        /// Split the scenes come from (falls back to train when it is empty).
        #[arg(long, default_value = "val")]
        split: String,
        /// Number of scenes drawn.
        #[arg(long, default_value_t = 3)]
        scenes: usize,
    },
    /// Evaluate a fine-tuned model: minADE, minFDE, topADE, topFDE (planning), minADE, minFDE
    /// (prediction) and the collision rate at 1..5 s, with a report.
    ///
    /// minADE/minFDE are the ADE/FDE of the single best (smallest-ADE) mode, as the paper
    /// defines them; topADE/topFDE those of the highest-scoring mode. The collision rate is the
    /// percentage of scenes whose best plan (an oriented ego box, heading from the path) overlaps
    /// a logged agent box at any future step; the same figure for the logged ego future is given
    /// as a check of the data. --report writes report.json, report.md (the paper's Table 1
    /// layout) and index.html with pictures of the best, worst and some random scenes.
    /// --compare puts several reports side by side (Tables 1 and 2, best values in bold).
    ///
    /// Examples:
    ///   planmae eval --checkpoint runs/ft --data packed/sample --report reports/ft
    ///   planmae eval --compare reports/ft/report.json reports/scratch/report.json --report reports/cmp
    #[command(verbatim_doc_comment)]
    Eval {
        /// A fine-tune run directory or checkpoint directory.
        #[arg(long, required_unless_present = "compare")]
        checkpoint: Option<PathBuf>,
        /// The packed data to evaluate on.
        #[arg(long, required_unless_present = "compare")]
        data: Option<PathBuf>,
        /// Split to evaluate: train, val or test.
        #[arg(long, default_value = "test")]
        split: String,
        /// Output directory of the report.
        #[arg(long)]
        report: Option<PathBuf>,
        /// Compare these report.json files instead of evaluating (reports of the same name,
        /// e.g. several seeds, are averaged and their spread shown). With --curve, each entry is
        /// X:REPORT.
        #[arg(long, num_args = 1..)]
        compare: Vec<String>,
        /// Plot planning minADE against the swept value X of `--compare X:REPORT...` (the
        /// paper's Figure 4), labelled with this text.
        #[arg(long, requires = "compare")]
        curve: Option<String>,
        /// Samples per forward pass (results do not depend on it).
        #[arg(long, default_value_t = 64)]
        batch_size: usize,
        /// Scenes drawn in the report: best, worst and random, this many each.
        #[arg(long, default_value_t = 3)]
        pictures: usize,
        /// cpu or cuda.
        #[arg(long, default_value = "cpu")]
        device: String,
    },
}
