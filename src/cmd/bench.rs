//! `planmae bench`: the arguments; the measurements are `train::bench`'s.

use std::path::PathBuf;

use anyhow::Result;

use super::{parse_device, set_threads, ConfigArgs, Global};
use planmae::train::bench;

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
    /// Packed data to time the loader on (optional).
    #[arg(long)]
    data: Option<PathBuf>,
    /// cpu or cuda.
    #[arg(long, default_value = "cpu")]
    device: String,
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
        ..Default::default()
    };
    let mut report = bench::run(&config, &opts)?;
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
