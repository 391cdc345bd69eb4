//! `planmae finetune`: the arguments; the run is `finetune::run`.

use std::path::PathBuf;

use anyhow::Result;

use super::{print_run_summary, training_setup, ConfigArgs, Global};

/// Fine-tune the integrated prediction and planning model (optionally from pretrained
/// encoders).
///
/// Trains the whole model on the `train` split with the paper's loss (best-of-m L2 regression
/// plus score cross-entropy, ego and agents, every decoder level), PlanTF state dropout and
/// state perturbation as the config says. With --init, the agent, ego, map, route and fusion
/// encoders are copied from a pretraining run (the list of loaded and fresh tensors is
/// printed; a shape mismatch is an error); without it the model trains from scratch. The run
/// directory is laid out as for `pretrain`, and --resume continues exactly (with the same
/// --set finetune.scores_only and freeze_encoders as the run began with).
///
/// With --set finetune.scores_only=true, a short second stage: --init (required) is a
/// fine-tuned run whose every tensor is taken (a pretraining run is refused), and only the
/// score heads train, the trajectory weights fixed (README "A score stage"). The stage reads
/// none of the run's settings: give it the run's --config and --set (state dropout and
/// perturbation included) so that it trains on the plans the run makes.
///
/// Examples:
///   planmae finetune --data packed/sample --out runs/ft --init runs/pt
///   planmae finetune --data packed/sample --out runs/ft-scratch
///   planmae finetune --preset gameformer --data packed/sample --out runs/gameformer
///   planmae finetune --init runs/ft --set finetune.scores_only=true --set train.max_steps=800 \
///     [the run's --config and --set] --data packed/sample --out runs/ft-scores
///
/// Data-parallel: started by torchrun or srun (or scripts/launch-local.sh N ...), every rank
/// trains on its slice of a global batch of ranks x train.batch_size and rank 0 writes the run
/// (see README, "Data-parallel training"); train.dist_timeout_s bounds waiting for a lost rank.
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
    #[command(flatten)]
    cfg: ConfigArgs,
    /// A packed directory; trains on `train`, validates on `val`.
    #[arg(long)]
    data: PathBuf,
    /// Run directory.
    #[arg(long)]
    out: PathBuf,
    /// A pretraining run (or one of its checkpoints) to take the encoders from; with
    /// `--set finetune.scores_only=true`, a fine-tuned run to take every tensor from.
    #[arg(long)]
    init: Option<PathBuf>,
    /// Continue the run in --out from its latest checkpoint (which holds every weight, so
    /// an --init given with it is not read).
    #[arg(long)]
    resume: bool,
    /// cpu or cuda.
    #[arg(long, default_value = "cpu")]
    device: String,
}

pub fn run(a: Args, g: Global) -> Result<()> {
    let (config, device) = training_setup(&a.cfg, g.threads, &a.device)?;
    let (s, _) = planmae::finetune::run(
        &config,
        &a.data,
        &a.out,
        a.init.as_deref(),
        a.resume,
        device,
        g.progress(),
    )?;
    print_run_summary("fine-tuned", &s, &a.out);
    Ok(())
}
