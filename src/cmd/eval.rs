//! `planmae eval`: the arguments, and the choice between evaluating a checkpoint, comparing
//! reports and plotting a curve (all three are `eval::run` and `eval::report`).

use std::path::PathBuf;

use anyhow::Result;

use super::{parse_device, set_threads, Global, UsageError};
use planmae::eval::metrics::Selection;
use planmae::eval::{report, run as eval_run};

/// Evaluate a fine-tuned model: minADE, minFDE, topADE, topFDE (planning), minADE, minFDE
/// (prediction) and the collision rate at 1..5 s, with a report.
///
/// minADE/minFDE are the ADE/FDE of the single best (smallest-ADE) mode, as the paper
/// defines them; topADE/topFDE those of the mode the model drives: by default the one of least
/// expected distance to the others (--select risk), with --select score the most probable,
/// the paper's topADE (which a risk report keeps beside its own). The collision rate is the
/// percentage of scenes whose best plan (an oriented ego box, heading from the path) overlaps
/// a logged agent box at any future step; the same figure for the logged ego future is given
/// as a check of the data. --report writes report.json, report.md (the paper's Table 1
/// layout), index.html with pictures of the best, worst, worst-top-plan and some random
/// scenes, and samples.csv (every sample's planning errors, ego speed, scene group and scene
/// id); report.json also splits planning by standing and moving egos (`ego_motion`) and by
/// scene group (`by_group`: a simulation, a source file; printed when there are several).
/// --compare puts several reports side by side (Tables 1 and 2, best values in bold) and, when
/// baseline reports are among them, says which learned rows beat the best of them.
/// --baseline evaluates a kinematic baseline instead of a model, with the same metrics and
/// report: constant-velocity, constant-acceleration (stops instead of reversing) or
/// route-following (the ego at its speed along the route, agents along their lanes).
/// A learned number means little without them beside it.
///
/// Examples:
///   planmae eval --checkpoint runs/ft --data packed/sample --report reports/ft
///   planmae eval --checkpoint runs/ft --data packed/sample --select score --report reports/ft-score
///   planmae eval --baseline route-following --data packed/sample --report reports/route
///   planmae eval --compare reports/ft/report.json reports/scratch/report.json --report reports/cmp
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
    /// A fine-tune run directory or checkpoint directory.
    #[arg(long, required_unless_present_any = ["compare", "baseline"], conflicts_with = "baseline")]
    checkpoint: Option<PathBuf>,
    /// Evaluate a kinematic baseline instead of a model: constant-velocity,
    /// constant-acceleration or route-following.
    #[arg(long, value_name = "NAME")]
    baseline: Option<String>,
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
    /// Scenes drawn in the report: best, worst (minADE), worst top plan and random, this many each.
    #[arg(long, default_value_t = 3)]
    pictures: usize,
    /// cpu or cuda.
    #[arg(long, default_value = "cpu")]
    device: String,
    /// Forward arithmetic of the model: auto, fp32 or bf16 (default: the checkpoint's
    /// train.precision; auto is bf16 on a CPU with AMX/AVX512-BF16).
    #[arg(long, value_parser = ["auto", "fp32", "bf16"])]
    precision: Option<String>,
    /// Which of the model's modes is its plan: risk (the least expected distance to the
    /// others under the model's probabilities; the report keeps the most probable mode's
    /// topADE beside it) or score (the most probable, as in the paper; the report is named
    /// NAME+score).
    #[arg(long, value_enum, default_value_t = Selection::Risk)]
    select: Selection,
}

pub fn run(a: Args, g: Global) -> Result<()> {
    set_threads(g.threads, 0);
    if let Some(label) = a.curve {
        return report::curve(&label, &a.compare, a.report.as_deref());
    }
    if !a.compare.is_empty() {
        let paths: Vec<PathBuf> = a.compare.iter().map(PathBuf::from).collect();
        return report::compare(&paths, a.report.as_deref());
    }
    let device = parse_device(&a.device)?;
    let data = a.data.unwrap();
    let planner = match (a.baseline, a.checkpoint) {
        (Some(name), _) => eval_run::Planner::Baseline(
            planmae::eval::baselines::Baseline::parse(&name).map_err(UsageError::wrap)?,
        ),
        (None, Some(ck)) => {
            let mut lm = eval_run::load_model(&ck, device)?;
            if let Some(p) = &a.precision {
                lm.precision = super::parse_precision(p)?;
            }
            eprintln!("{}", lm.precision.describe(device, lm.cfg.model.dim));
            lm.selection = a.select;
            lm.for_planning();
            eval_run::Planner::Model(Box::new(lm))
        }
        (None, None) => unreachable!("clap requires --checkpoint or --baseline"),
    };
    let opts = eval_run::EvalOptions {
        split: a.split,
        batch_size: a.batch_size,
        latency_samples: 30,
    };
    let outcome = eval_run::evaluate(&planner, &data, &opts)?;
    report::print_summary(&outcome.report);
    if let Some(dir) = a.report {
        report::write(&dir, &planner, &data, &opts, &outcome, a.pictures)?;
        println!("report: {}", dir.join("index.html").display());
    }
    Ok(())
}
