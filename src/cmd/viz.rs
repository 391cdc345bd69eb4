//! `planmae viz`: the arguments; the pictures are `pretrain::pictures`'.

use std::path::PathBuf;

use anyhow::Result;

use super::{set_threads, Global};

/// Draw what pretraining reconstructs (the paper's Figure 2) and the run's loss curves.
///
/// For the first --scenes samples of --split: each task's input with its mask (solid), the
/// masked truth (dashed) and the reconstruction (coloured), as OUT/recon-NN.svg, plus
/// OUT/loss-curves.svg from the run's metrics.jsonl and an OUT/index.html.
///
/// Example:
///   planmae viz --pretrain runs/pt --data packed/sample --out viz/pt
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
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
}

pub fn run(a: Args, g: Global) -> Result<()> {
    set_threads(g.threads, 0);
    let files =
        planmae::pretrain::pictures::write(&a.pretrain, &a.data, &a.split, &a.out, a.scenes)?;
    println!(
        "wrote {} pictures: {}",
        files.len(),
        a.out.join("index.html").display()
    );
    Ok(())
}
