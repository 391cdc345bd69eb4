//! Fine-tuning the integrated prediction and planning model (paper, "Finetune for Prediction and
//! Planning"): the supervised loss of `model::loss` on every decoder level, PlanTF's state
//! dropout (inside the ego encoder) and state perturbation (here), optionally starting from
//! pretrained encoders.

use std::path::Path;

use anyhow::{bail, Context, Result};
use tch::{nn, Kind, Tensor};

use crate::config::Config;
use crate::data::transform::recenter;
use crate::data::{Batch, LoaderOptions, SplitSource};
use crate::eval::collision::{corners, overlap};
use crate::model::{finetune_loss, PlanModel};
use crate::train::{self, Losses, Task, TrainSummary, WeightReport};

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

/// Agents considered for the overlap test of a perturbed ego (PlanTF checks the 10 nearest).
const PERTURB_CHECK_AGENTS: i64 = 10;

/// PlanTF state perturbation: with probability `prob` per sample, uniform noise within
/// +-bounds on the ego's x, y, yaw (the scene is re-centred on the perturbed pose, so the logged
/// future teaches recovery), v_lon (clamped at 0), a_lon and steer. Bound 7 (yaw rate) has no
/// column in our ego state and is unused. A perturbation whose ego box would overlap one of the
/// 10 nearest agents is rejected: that sample stays as logged.
pub fn perturb(b: &Batch, prob: f64, bounds: &[f64; 7]) -> Batch {
    let bs = b.size();
    let dev = b.ego_state.device();
    let u = |k: usize| (Tensor::rand([bs], (Kind::Float, dev)) * 2.0 - 1.0) * bounds[k];
    let pose = Tensor::stack(&[u(0), u(1), u(2)], -1);
    // Ego box at the perturbed pose vs agents' boxes at the current frame, in the current frame.
    let ego = &b.ego_state;
    let ego_box = corners(
        &pose.narrow(-1, 0, 2),
        &pose.select(-1, 2),
        &ego.select(-1, 8),
        &ego.select(-1, 9),
    ); // [B, 4, 2]
    let cur = b.agents.select(2, b.agents.size()[2] - 1); // [B, N, D_n]
    let valid = b
        .agents_mask
        .select(2, b.agents_mask.size()[2] - 1)
        .to_kind(Kind::Bool);
    let heading = cur.select(-1, 3).atan2(&cur.select(-1, 2));
    let boxes = corners(
        &cur.narrow(-1, 0, 2),
        &heading,
        &cur.select(-1, 8),
        &cur.select(-1, 9),
    ); // [B, N, 4, 2]
    let dist = cur
        .narrow(-1, 0, 2)
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .masked_fill(&valid.logical_not(), f64::INFINITY);
    let k = PERTURB_CHECK_AGENTS.min(dist.size()[1]);
    let nearest = dist.topk(k, -1, false, true).1; // [B, k]
    let near_valid = valid.gather(1, &nearest, false);
    let near_boxes = boxes.gather(
        1,
        &nearest.view([bs, k, 1, 1]).expand([bs, k, 4, 2], false),
        false,
    );
    let hits = overlap(&ego_box.unsqueeze(1), &near_boxes)
        .logical_and(&near_valid)
        .any_dim(1, false);
    let apply = Tensor::rand([bs], (Kind::Float, dev))
        .lt(prob)
        .logical_and(&hits.logical_not());
    let pose = pose * apply.to_kind(Kind::Float).unsqueeze(-1);
    let mut out = recenter(b, &pose);
    let state = b.ego_state.copy();
    let f = apply.to_kind(Kind::Float);
    let v = (state.select(-1, 3) + u(3) * &f).clamp_min(0.0);
    state.select(-1, 3).copy_(&v);
    state
        .select(-1, 5)
        .copy_(&(state.select(-1, 5) + u(4) * &f));
    state
        .select(-1, 7)
        .copy_(&(state.select(-1, 7) + u(5) * &f));
    out.ego_state = state;
    out
}

pub struct FinetuneTask {
    pub model: PlanModel,
    cfg: Config,
}

impl FinetuneTask {
    pub fn new(p: &nn::Path, cfg: &Config) -> Self {
        Self {
            model: PlanModel::new(p, cfg),
            cfg: cfg.clone(),
        }
    }
}

impl Task for FinetuneTask {
    fn losses(&self, batch: &Batch, train: bool, _step: usize) -> Result<Losses> {
        let f = &self.cfg.finetune;
        let perturbed;
        let b = if train && f.perturb_prob > 0.0 {
            perturbed = perturb(batch, f.perturb_prob, &f.perturb_bounds);
            &perturbed
        } else {
            batch
        };
        let out = self.model.forward(b, train);
        let l = finetune_loss(&out, b, f.prediction_weight);
        let mut losses = Losses::new(l.total);
        losses.parts = vec![
            ("plan_reg".into(), l.plan_reg),
            ("plan_cls".into(), l.plan_cls),
            ("pred_reg".into(), l.pred_reg),
            ("pred_cls".into(), l.pred_cls),
        ];
        Ok(losses)
    }
}

/// The checkpoint directory a run (or checkpoint) path names: `RUN/checkpoints/<latest>` for a
/// run directory, the path itself for a checkpoint directory.
pub fn resolve_checkpoint(path: &Path) -> Result<std::path::PathBuf> {
    if path.join(train::checkpoint::MODEL_FILE).exists() {
        return Ok(path.to_path_buf());
    }
    match train::checkpoint::latest(path)? {
        Some(p) => Ok(p),
        None => bail!(
            "{}: neither a checkpoint nor a run directory with checkpoints",
            path.display()
        ),
    }
}

/// Copies the pretrained encoders of `init` into `vs`; a shape mismatch is an error naming the
/// tensor. Returns which tensors were loaded and which start fresh.
pub fn load_pretrained(vs: &nn::VarStore, init: &Path) -> Result<WeightReport> {
    let ckpt = resolve_checkpoint(init)?;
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
    let bpe = src.num_batches(&LoaderOptions {
        batch_size: cfg.train.batch_size,
        drop_last: true,
        ..Default::default()
    });
    if bpe == 0 {
        bail!(
            "the train split has {} samples, fewer than one batch of {}",
            src.num_samples(),
            cfg.train.batch_size
        );
    }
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
    let summary = train::train(out, &vs, &task, &src, val.as_ref(), &cfg.train, &opts)?;
    Ok((summary, report))
}
