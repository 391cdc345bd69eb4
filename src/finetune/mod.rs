//! Fine-tuning the integrated prediction and planning model (paper, "Finetune for Prediction and
//! Planning"): the task (task.rs: the supervised loss of `model::loss` on every decoder level),
//! PlanTF's state dropout (inside the ego encoder) and state perturbation (perturbation.rs), and the
//! fine-tuning run (`run`), optionally starting from pretrained encoders.

pub mod perturbation;
pub mod task;

use std::path::Path;

use anyhow::{bail, Context, Result};
use tch::nn;

use crate::config::Config;
use crate::data::SplitSource;
use crate::train::{self, TrainSummary, WeightReport};

pub use perturbation::perturb;
pub use task::FinetuneTask;

/// Var-store prefixes a fine-tune takes from a pretraining run: the encoders, not the decoder
/// (pretraining never trains it) and not the pretraining heads.
pub const ENCODER_PREFIXES: [&str; 5] = [
    "agent_encoder.",
    "ego_encoder.",
    "map_encoder.",
    "route_encoder.",
    "fusion.",
];

/// Whether a var-store name belongs to one of the encoders a fine-tune takes over.
pub fn is_encoder(name: &str) -> bool {
    ENCODER_PREFIXES.iter().any(|p| name.starts_with(p))
}

/// Whether a var-store name belongs to a score head (ego or agents, any level): the tensors a
/// `finetune.scores_only` stage trains.
pub fn is_score_head(name: &str) -> bool {
    name.starts_with("decoder.")
        && name
            .split('.')
            .any(|s| matches!(s, "score" | "score_traj" | "score_scene"))
}

/// `--resume` of a run started with another `finetune.scores_only` or `freeze_encoders`
/// would train other tensors than the run did (the engine checks only the train config): an
/// error naming the setting, read from the config of the checkpoint the resume loads.
fn check_resume_flags(out: &Path, cfg: &Config) -> Result<()> {
    // No checkpoint, or one without a config: the engine's own resume says what is wrong.
    let Some(ckpt) = train::checkpoint::latest(out)? else {
        return Ok(());
    };
    let Some(saved) = train::checkpoint::read_state(&ckpt)?.config else {
        return Ok(());
    };
    let (was, now) = (&saved.finetune, &cfg.finetune);
    for (key, a, b) in [
        ("scores_only", was.scores_only, now.scores_only),
        ("freeze_encoders", was.freeze_encoders, now.freeze_encoders),
    ] {
        if a != b {
            bail!(
                "--resume: {} was started with finetune.{key} = {a}; resume it with the same (--set finetune.{key}={a})",
                out.display()
            );
        }
    }
    Ok(())
}

/// Copies every tensor of the fine-tuned run `init` into `vs` (all must match), for a
/// `finetune.scores_only` stage.
pub fn load_finetuned(vs: &nn::VarStore, init: &Path) -> Result<WeightReport> {
    let ckpt = train::checkpoint::resolve(init)?;
    let rep = train::load_weights_where(vs, &ckpt, false, |_| true)
        .with_context(|| format!("loading the fine-tuned model from {}", ckpt.display()))?;
    // A pretraining run holds the whole model too (its decoder untrained) plus its task
    // heads: only a run of exactly this model's tensors is a fine-tuned one.
    let odd = rep.missing.first().or(rep.unexpected.first());
    if let Some(name) = odd {
        bail!(
            "finetune.scores_only: {} is not a fine-tuned run of this model ({} model tensors missing, {} others present, e.g. `{name}`); --init must be a `planmae finetune` run",
            ckpt.display(),
            rep.missing.len(),
            rep.unexpected.len(),
        );
    }
    Ok(rep)
}

/// Fixes every tensor but the score heads; returns how many stay trainable. Applied on resume
/// too, like [`freeze_encoders`].
pub fn train_only_score_heads(vs: &nn::VarStore) -> Result<usize> {
    let mut n = 0;
    for (name, t) in vs.variables() {
        let keep = is_score_head(&name);
        let _ = t.set_requires_grad(keep);
        n += keep as usize;
    }
    if n == 0 {
        bail!("finetune.scores_only: this model has no score heads (model.single_trajectory?)");
    }
    Ok(n)
}

/// Copies the pretrained encoders of `init` into `vs`; a shape mismatch is an error naming the
/// tensor. Returns which tensors were loaded and which start fresh.
pub fn load_pretrained(vs: &nn::VarStore, init: &Path) -> Result<WeightReport> {
    let ckpt = train::checkpoint::resolve(init)?;
    let rep = train::load_weights_where(vs, &ckpt, false, is_encoder)
        .with_context(|| format!("loading pretrained encoders from {}", ckpt.display()))?;
    if rep.loaded.is_empty() {
        bail!(
            "{}: no encoder tensor matched the model (is it a planmae pretraining run?)",
            ckpt.display()
        );
    }
    Ok(rep)
}

/// Stops gradients into the encoders (the optimiser skips tensors without `requires_grad`).
/// Applied on resume too, so a resumed probe stays a probe. Returns how many were frozen.
pub fn freeze_encoders(vs: &nn::VarStore) -> usize {
    let mut n = 0;
    for (name, t) in vs.variables() {
        if is_encoder(&name) {
            let _ = t.set_requires_grad(false);
            n += 1;
        }
    }
    n
}

/// "decoder.* x104"-style summary of var-store names by their top module.
pub fn summarize_names(names: &[String]) -> String {
    let mut groups: std::collections::BTreeMap<&str, usize> = Default::default();
    for n in names {
        *groups.entry(n.split('.').next().unwrap_or(n)).or_default() += 1;
    }
    groups
        .iter()
        .map(|(k, v)| format!("{k}.* x{v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `planmae finetune`.
pub fn run(
    cfg: &Config,
    data: &Path,
    out: &Path,
    init: Option<&Path>,
    resume: bool,
    device: tch::Device,
    progress: bool,
) -> Result<(TrainSummary, Option<WeightReport>)> {
    let src = SplitSource::open(data, "train")?;
    src.manifest.check_data(&cfg.data, "the config")?;
    let src = if cfg.finetune.train_fraction < 1.0 {
        let sub = src.subset(cfg.finetune.train_fraction);
        eprintln!(
            "fine-tuning on {} of {} train samples ({} of {} shards, finetune.train_fraction = {})",
            sub.num_samples(),
            src.num_samples(),
            sub.files.len(),
            src.files.len(),
            cfg.finetune.train_fraction
        );
        sub
    } else {
        src
    };
    let val = SplitSource::open(data, "val").ok();
    train::full_batches(&src, &cfg.train, "")?;
    tch::manual_seed(cfg.train.seed as i64);
    let vs = nn::VarStore::new(device);
    let task = FinetuneTask::new(&vs.root(), cfg);
    let scores_only = cfg.finetune.scores_only;
    if scores_only && init.is_none() && !resume {
        bail!("finetune.scores_only trains the score heads of a fine-tuned model: give the run with --init");
    }
    if scores_only && cfg.finetune.plan_score_weight == 0.0 && cfg.finetune.prediction_weight == 0.0
    {
        bail!("finetune.scores_only with plan_score_weight = 0 and prediction_weight = 0 gives the score heads no score loss to learn from");
    }
    if resume {
        check_resume_flags(out, cfg)?;
    }
    let report = match (init, resume) {
        (Some(p), false) if scores_only => {
            let r = load_finetuned(&vs, p)?;
            eprintln!(
                "loaded all {} tensors of the fine-tuned model {}",
                r.loaded.len(),
                p.display()
            );
            Some(r)
        }
        (Some(p), false) => {
            let r = load_pretrained(&vs, p)?;
            eprintln!(
                "loaded {} pretrained encoder tensors from {}; {} start fresh ({})",
                r.loaded.len(),
                p.display(),
                r.missing.len(),
                summarize_names(&r.missing)
            );
            Some(r)
        }
        (Some(p), true) => {
            eprintln!(
                "--init {}: not read on --resume (the checkpoint in {} holds every weight)",
                p.display(),
                out.display()
            );
            None
        }
        (None, _) => None,
    };
    if scores_only {
        let n = train_only_score_heads(&vs)?;
        let also = if cfg.finetune.freeze_encoders {
            " (finetune.freeze_encoders adds nothing to that)"
        } else {
            ""
        };
        eprintln!("finetune.scores_only: {n} score-head tensors train, the rest stay fixed{also}");
    } else if cfg.finetune.freeze_encoders {
        let frozen = freeze_encoders(&vs);
        eprintln!("finetune.freeze_encoders: {frozen} encoder tensors fixed, the decoder trains");
    }
    let opts = train::TrainOptions {
        resume,
        progress,
        label: format!("finetune {}", cfg.name),
        config: Some(cfg.clone()),
        ..Default::default()
    };
    let summary = train::train(
        out,
        &vs,
        &task,
        &src,
        val.as_ref(),
        &cfg.train_on(vs.device()),
        &opts,
    )?;
    Ok((summary, report))
}
