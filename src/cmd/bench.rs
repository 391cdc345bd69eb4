//! `planmae bench`: the arguments; the measurements are `train::bench`'s.

use std::path::PathBuf;

use anyhow::Result;

use super::{parse_device, set_threads, ConfigArgs, Global};
use planmae::train::bench;

/// Measure training throughput, matmul peak and planning latency.
///
/// Times the training loop's own step (the task's loss with its augmentation, backward,
/// clipping, AdamW) at `train.batch_size` in `train.precision`, the achieved GFLOP/s
/// (analytic count) against this machine's matmul peak for that precision (fp32 and bf16
/// peaks are both measured in the same run), batch-1 planning latency and the forward time per
/// stage. --compare-precision runs the whole bench in fp32 and then in bf16 and prints the
/// ratios. With --data the steps run on the packed train split's batches (what
/// `planmae finetune`/`pretrain` on that data will reach, less their data waits, validation
/// and checkpoints, which their metrics.jsonl times) and the loader is timed too; without, on
/// random batches. Benchmarks own the machine: run nothing else meanwhile.
///
/// Examples:
///   planmae bench --config configs/cpu-small.json --data packed/sample --json bench.json
///   planmae bench --config configs/cpu-small.json --data packed/sample --task pretrain
///   planmae bench --config configs/paper.json --set train.batch_size=16 --steps 3
///   planmae bench --config configs/cpu-small.json --compare-precision
///   planmae bench --config configs/paper.json --set train.batch_size=16 --steps 3 --profile prof
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
    #[command(flatten)]
    cfg: ConfigArgs,
    /// Optimizer steps timed (after warm-up).
    #[arg(long, default_value_t = 10)]
    steps: usize,
    /// Write the results as JSON here too.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Packed data: time the steps on its train split's batches, and its loader.
    #[arg(long)]
    data: Option<PathBuf>,
    /// The training step to time: finetune (the fine-tune loss with state perturbation) or
    /// pretrain (the configured pretraining objective).
    #[arg(long, default_value = "finetune", value_parser = ["finetune", "pretrain"])]
    task: String,
    /// cpu or cuda.
    #[arg(long, default_value = "cpu")]
    device: String,
    /// Run the bench in fp32 and then in bf16 (whatever train.precision says) and print the
    /// bf16/fp32 ratios of throughput and latency.
    #[arg(long)]
    compare_precision: bool,
    /// Also record 2 more training steps with libtorch's op profiler: prints the ops by self
    /// time and writes DIR/trace.json (Chrome trace: Perfetto, chrome://tracing) and
    /// DIR/ops.json (every op's calls, self and total ms).
    #[arg(long, value_name = "DIR")]
    profile: Option<PathBuf>,
    /// With --profile: one table row per op and input shapes.
    #[arg(long, requires = "profile")]
    profile_shapes: bool,
}

pub fn run(a: Args, g: Global) -> Result<()> {
    let config = a.cfg.load()?;
    let threads = g.threads.unwrap_or(if config.train.threads > 0 {
        config.train.threads
    } else {
        2
    });
    set_threads(Some(threads), 0);
    let opts = bench::BenchOptions {
        batch_size: config.train.batch_size,
        steps: a.steps,
        threads,
        device: parse_device(&a.device)?,
        data: a.data.clone(),
        profile: a.profile.clone(),
        profile_shapes: a.profile_shapes,
        task: if a.task == "pretrain" {
            bench::BenchTask::Pretrain
        } else {
            bench::BenchTask::Finetune
        },
        ..Default::default()
    };
    let mut report = if a.compare_precision {
        compare_precision(&config, &opts)?
    } else {
        eprintln!(
            "{}",
            config
                .train
                .precision
                .describe(opts.device, config.model.dim)
        );
        bench::run(&config, &opts)?
    };
    if let Some(d) = a.data {
        let l = bench::loader_samples_per_s(&d, "train", config.train.batch_size)?;
        println!(
            "  loader          {:>10.1} samples/s  ({} samples of {}/train, prefetching)",
            l["samples_per_s"].as_f64().unwrap_or(0.0),
            l["samples"],
            d.display()
        );
        report["loader"] = l;
    }
    if let Some(p) = a.json {
        planmae::util::write_json(&p, &report)?;
        println!("wrote {}", p.display());
    }
    Ok(())
}

/// The bench in fp32 then bf16, back to back, and the ratios: {"fp32", "bf16", "bf16_over_fp32"}.
fn compare_precision(
    config: &planmae::config::Config,
    opts: &bench::BenchOptions,
) -> Result<serde_json::Value> {
    use planmae::config::Precision;
    let mut runs = Vec::new();
    for p in [Precision::Fp32, Precision::Bf16] {
        let mut c = config.clone();
        c.train.precision = p;
        runs.push(bench::run(&c, opts)?);
    }
    let f = |r: &serde_json::Value, a: &str, b: &str| r[a][b].as_f64().unwrap_or(f64::NAN);
    let speed = f(&runs[1], "train", "samples_per_s") / f(&runs[0], "train", "samples_per_s");
    let latency =
        f(&runs[1], "latency_batch1_ms", "median") / f(&runs[0], "latency_batch1_ms", "median");
    println!(
        "bf16 / fp32: training {speed:.2}x the samples/s, batch-1 latency {latency:.2}x the time"
    );
    let [fp32, bf16]: [serde_json::Value; 2] = runs.try_into().expect("two runs");
    Ok(serde_json::json!({
        "fp32": fp32,
        "bf16": bf16,
        "bf16_over_fp32": {"samples_per_s": speed, "latency_batch1": latency},
    }))
}
