//! `planmae inspect`: what a packed directory holds (statistics from `shards::stats`), or the
//! size and cost of a model config (`model::flops`), as a table or JSON.

use std::path::PathBuf;

use anyhow::Result;

use super::{set_threads, Global, UsageError};
use planmae::config::Config;
use planmae::features::column_names;

/// Show what a packed directory holds (counts, splits, feature statistics), or with
/// --model the size and cost of a model config.
///
/// Examples:
///   planmae inspect packed/sample
///   planmae inspect --model configs/paper.json --json
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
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
}

pub fn run(a: Args, g: Global) -> Result<()> {
    set_threads(g.threads, 0);
    match (a.dir, a.model) {
        (Some(d), None) => {
            let v = planmae::shards::stats::inspect_data(&d, a.max_shards)?;
            if a.json {
                println!("{}", serde_json::to_string_pretty(&v)?);
            } else {
                print_data_report(&v);
            }
            Ok(())
        }
        (None, Some(c)) => {
            let cfg = Config::load(&c, &a.overrides).map_err(UsageError::wrap)?;
            let v = planmae::model::flops::model_summary(&cfg);
            if a.json {
                println!("{}", serde_json::to_string_pretty(&v)?);
            } else {
                println!(
                    "{}: {} parameters, {:.3} GFLOP per sample forward (counted analytically from the config)",
                    cfg.name,
                    v["parameters"],
                    v["forward_gflops_per_sample"].as_f64().unwrap_or(0.0)
                );
                println!("{}", serde_json::to_string_pretty(&v)?);
            }
            Ok(())
        }
        _ => Err(UsageError::new("give either a packed DIR or --model CONFIG").into()),
    }
}

fn print_data_report(v: &serde_json::Value) {
    for w in v["warnings"].as_array().into_iter().flatten() {
        println!("warning: {}", w.as_str().unwrap_or(""));
    }
    println!("packed data: {}", v["dir"].as_str().unwrap_or(""));
    println!(
        "  samples: {}   skipped scenes/windows: {}   bytes/sample: {:.0}",
        v["num_samples"],
        v["skipped"],
        v["bytes_per_sample"].as_f64().unwrap_or(0.0)
    );
    if let Some(s) = v["splits"].as_object() {
        for (k, x) in s {
            println!(
                "  {k:<5}: {:>7} samples  {:>5} scene groups  {:>4} shards",
                x["samples"], x["groups"], x["shards"]
            );
        }
    }
    println!(
        "feature statistics over {} samples (valid entries only):",
        v["stats_over_samples"]
    );
    if let Some(f) = v["features"].as_object() {
        for (name, x) in f {
            println!(
                "  {name}  (valid {:.1}%)",
                100.0 * x["valid_fraction"].as_f64().unwrap_or(0.0)
            );
            let names = column_names(name);
            for (i, c) in x["columns"].as_array().into_iter().flatten().enumerate() {
                if c["count"].as_i64() == Some(0) {
                    continue;
                }
                println!(
                    "    {:<12} mean {:>10.3}  std {:>10.3}  min {:>10.3}  max {:>10.3}",
                    names.get(i).copied().unwrap_or("?"),
                    c["mean"].as_f64().unwrap_or(f64::NAN),
                    c["std"].as_f64().unwrap_or(f64::NAN),
                    c["min"].as_f64().unwrap_or(f64::NAN),
                    c["max"].as_f64().unwrap_or(f64::NAN)
                );
            }
        }
    }
}
