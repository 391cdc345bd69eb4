//! The command layer: one module a subcommand, each owning its clap arguments (their doc
//! comments are the `--help` text) and a `run` that calls the library's stages and prints what
//! they did. Nothing below `src/` outside this folder knows about the command line.

use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, Parser, Subcommand};

use planmae::config::Config;

pub mod bench;
pub mod eval;
pub mod finetune;
pub mod inspect;
pub mod pack;
pub mod pretrain;
pub mod simulate;
pub mod viz;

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
    #[command(flatten)]
    pub global: Global,
}

// Flags every command takes (no doc comment: on a flattened struct it would become an about).
#[derive(Debug, Args, Clone, Copy)]
pub struct Global {
    /// libtorch threads (default: the config's `train.threads`, else all cores).
    #[arg(long, global = true)]
    pub threads: Option<usize>,
    /// No progress bars (they are also hidden when stderr is not a terminal).
    #[arg(long, short, global = true)]
    pub quiet: bool,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    Pack(pack::Args),
    Inspect(inspect::Args),
    Bench(bench::Args),
    Pretrain(pretrain::Args),
    Finetune(finetune::Args),
    Viz(viz::Args),
    Eval(eval::Args),
    Simulate(simulate::Args),
}

impl Command {
    pub fn run(self, g: Global) -> Result<()> {
        match self {
            Command::Pack(a) => pack::run(a, g),
            Command::Inspect(a) => inspect::run(a, g),
            Command::Bench(a) => bench::run(a, g),
            Command::Pretrain(a) => pretrain::run(a, g),
            Command::Finetune(a) => finetune::run(a, g),
            Command::Viz(a) => viz::run(a, g),
            Command::Eval(a) => eval::run(a, g),
            Command::Simulate(a) => simulate::run(a, g),
        }
    }
}

impl Global {
    /// Progress bars: unless --quiet, and only on a terminal.
    pub fn progress(&self) -> bool {
        use std::io::IsTerminal;
        !self.quiet && std::io::stderr().is_terminal()
    }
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

impl ConfigArgs {
    pub fn load(&self) -> Result<Config> {
        Config::load_with_presets(&self.config, &self.presets, &self.overrides)
            .map_err(UsageError::wrap)
    }
}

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
pub fn parse_device(name: &str) -> Result<tch::Device> {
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

/// `--precision auto|fp32|bf16`.
pub fn parse_precision(name: &str) -> Result<planmae::config::Precision> {
    serde_json::from_value(serde_json::Value::String(name.into())).map_err(|_| {
        UsageError::wrap(anyhow::anyhow!(
            "--precision {name}: expected auto, fp32 or bf16"
        ))
    })
}

/// libtorch and rayon threads: `cli_threads` when given, else `cfg_threads` when positive, else
/// the libraries' defaults.
pub fn set_threads(cli_threads: Option<usize>, cfg_threads: usize) {
    let n = cli_threads.unwrap_or(cfg_threads);
    if n > 0 {
        tch::set_num_threads(n as i32);
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .ok();
    }
}

/// Config, threads and device of a training command.
pub fn training_setup(
    cfg: &ConfigArgs,
    threads: Option<usize>,
    device: &str,
) -> Result<(Config, tch::Device)> {
    let mut config = cfg.load()?;
    // --threads resolves into the config, which the engine sets libtorch's threads from again
    // (reproduce.sh's 1-thread workers otherwise trained with the config's 2 each).
    if let Some(n) = threads {
        config.train.threads = n;
    }
    set_threads(None, config.train.threads);
    let mut device = parse_device(device)?;
    // A data-parallel rank (torchrun or Slurm variables) trains on its local GPU.
    let group = planmae::train::dist::init_from_env(
        config.train.dist_timeout_s,
        config.train.dist_backend,
        device.is_cuda(),
    )?;
    if let (Some(g), tch::Device::Cuda(_)) = (group, device) {
        // More local ranks than GPUs share them (a check on a one-GPU machine).
        let n = (tch::Cuda::device_count() as usize).max(1);
        if g.local_rank >= n {
            eprintln!(
                "rank {}: LOCAL_RANK {} shares GPU {}",
                g.rank,
                g.local_rank,
                g.local_rank % n
            );
        }
        device = tch::Device::Cuda(g.local_rank % n);
    }
    eprintln!(
        "{}",
        config.train.precision.describe(device, config.model.dim)
    );
    Ok((config, device))
}

/// What a training run printed at its end: steps, time, last losses, validation, where it is.
pub fn print_run_summary(what: &str, s: &planmae::train::TrainSummary, out: &std::path::Path) {
    // Data-parallel: rank 0 speaks for the job.
    if planmae::train::dist::part().0 != 0 {
        return;
    }
    let fmt = |v: &[(String, f64)]| {
        v.iter()
            .map(|(k, v)| format!("{k} {v:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "{what} {} steps in {:.1} s; last losses: {}",
        s.steps,
        s.wall_s,
        fmt(&s.last_train)
    );
    if let Some(v) = &s.last_val {
        println!("validation: {}", fmt(v));
    }
    println!("run: {} (metrics.jsonl, checkpoints/)", out.display());
}
