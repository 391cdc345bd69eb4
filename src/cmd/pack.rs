//! `planmae pack`: the arguments, and the summary printed after `shards::pack::run`.

use std::path::PathBuf;

use anyhow::Result;

use super::{set_threads, ConfigArgs, Global, UsageError};
use planmae::scenario::{EgoPolicy, Format};
use planmae::shards::pack;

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
///   planmae pack --format scenarionet --input ~/scenarionet/nuplan_db --out packed/nuplan
///   planmae pack --format av2 --input ~/av2/motion-forecasting/val --ego focal --out packed/av2
///   planmae pack --input sumo:sims/ --input gpudrive:waymo-json/ --out packed/mixed
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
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
    /// Which vehicles become the ego: the logged SDC (AV2: the AV), the last track, every
    /// vehicle valid through the window (more samples per scene), or AV2's focal track.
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
}

pub fn run(a: Args, g: Global) -> Result<()> {
    let mut config = a.cfg.load()?;
    if let Some(s) = a.stride {
        if s == 0 {
            return Err(UsageError::new("--stride must be positive").into());
        }
        config.pack.stride = s;
    }
    set_threads(g.threads, 0);
    let inputs = pack::parse_inputs(&a.input, a.format).map_err(UsageError::wrap)?;
    let opts = pack::PackOptions {
        inputs,
        out: a.out.clone(),
        ego: a.ego,
        strict: a.strict,
        limit: a.limit,
        progress: g.progress(),
    };
    let (m, s) = pack::run(&config, &opts)?;
    println!(
        "packed {} samples from {} scenes in {} files ({} skipped) in {:.1} s: {:.1} scenes/s, {:.1} MB/s in, {:.0} bytes/sample",
        s.samples,
        s.scenes,
        s.files,
        s.skipped,
        s.seconds,
        s.scenes as f64 / s.seconds,
        s.input_bytes as f64 / 1e6 / s.seconds,
        s.output_bytes as f64 / s.samples.max(1) as f64
    );
    for (k, v) in &m.splits {
        println!(
            "  {k:<5} {:>7} samples  {:>5} scene groups  {:>4} shards",
            v.num_samples,
            v.num_groups,
            v.shards.len()
        );
    }
    for sk in m.skipped.iter().take(5) {
        println!("  skipped {} {}: {}", sk.file, sk.record, sk.reason);
    }
    if m.skipped.len() > 5 {
        println!(
            "  ... {} more in {}",
            m.skipped.len() - 5,
            a.out.join("manifest.json").display()
        );
    }
    Ok(())
}
