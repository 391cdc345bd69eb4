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
    let report = match (init, resume) {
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
        _ => None,
    };
    if cfg.finetune.freeze_encoders {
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
