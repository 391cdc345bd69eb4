//! `planmae eval`: a fine-tuned checkpoint on a split of packed data -> the paper's metrics at
//! 1..5 s, timing, and the samples worth a picture (best, worst, random).

use std::path::Path;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde_json::json;
use tch::{nn, Kind, Tensor};

use super::baselines::Baseline;
use super::collision::{collides_with_heading, path_headings, smoothed_headings};
use super::metrics::{comfort_lag, mode_errors, smoothness, Mean};
use crate::autocast::Autocast;
use crate::config::{Config, DataConfig, Precision};
use crate::data::{Batch, Loader, LoaderOptions, SplitSource};
use crate::model::{ModelOutput, PlanModel};
use crate::train::checkpoint::read_state;

/// A loaded model with its config, ready for inference.
pub struct LoadedModel {
    pub cfg: Config,
    pub model: PlanModel,
    pub vs: nn::VarStore,
    pub checkpoint: std::path::PathBuf,
    /// Forward arithmetic: the checkpoint's `train.precision` unless the caller overrides it.
    pub precision: Precision,
}

/// Loads the model of a fine-tune run (or checkpoint directory) strictly.
pub fn load_model(path: &Path, device: tch::Device) -> Result<LoadedModel> {
    let ckpt = crate::train::checkpoint::resolve(path)?;
    let state = read_state(&ckpt)?;
    let cfg = state
        .config
        .clone()
        .with_context(|| format!("{}: the checkpoint carries no config", ckpt.display()))?;
    let vs = nn::VarStore::new(device);
    let model = PlanModel::new(&vs.root(), &cfg);
    let rep = crate::train::load_weights_where(&vs, &ckpt, false, |_| true)?;
    if !rep.missing.is_empty() {
        bail!(
            "{}: not a fine-tuned planmae model ({} model tensors missing, e.g. {}); evaluate a `planmae finetune` run",
            ckpt.display(),
            rep.missing.len(),
            rep.missing[0]
        );
    }
    Ok(LoadedModel {
        precision: cfg.train.precision,
        cfg,
        model,
        vs,
        checkpoint: ckpt,
    })
}

/// What `eval` runs: a fine-tuned model, or a kinematic baseline that needs nothing but the data.
pub enum Planner {
    Model(Box<LoadedModel>),
    Baseline(Baseline),
}

impl From<LoadedModel> for Planner {
    fn from(lm: LoadedModel) -> Self {
        Planner::Model(Box::new(lm))
    }
}

impl Planner {
    pub fn name(&self) -> String {
        match self {
            Planner::Model(lm) => lm.cfg.name.clone(),
            Planner::Baseline(b) => b.name().to_string(),
        }
    }

    /// The checkpoint directory, or `baseline:NAME`.
    pub fn source(&self) -> String {
        match self {
            Planner::Model(lm) => lm.checkpoint.display().to_string(),
            Planner::Baseline(b) => format!("baseline:{}", b.name()),
        }
    }

    pub fn device(&self) -> tch::Device {
        match self {
            Planner::Model(lm) => lm.vs.device(),
            Planner::Baseline(_) => tch::Device::Cpu,
        }
    }

    /// Errors unless a model's features match the pack's; baselines take any.
    pub fn check_data(&self, src: &SplitSource) -> Result<()> {
        match self {
            Planner::Model(lm) => src
                .manifest
                .check_data(&lm.cfg.data, "the checkpoint's config")
                .with_context(|| format!("checkpoint {}", lm.checkpoint.display())),
            Planner::Baseline(_) => Ok(()),
        }
    }

    /// Eval forward (no dropout, no perturbation) on a batch packed with `data`, a model in
    /// its precision.
    pub fn forward(&self, b: &Batch, data: &DataConfig) -> Result<ModelOutput> {
        match self {
            Planner::Model(lm) => Autocast::run(self.precision(), lm.vs.device(), || {
                lm.model.forward(b, false)
            }),
            Planner::Baseline(k) => Ok(k.predict(b, data.future as i64, data.dt)),
        }
    }

    /// What a model's forward runs in, resolved for its device (`fp32` for baselines).
    pub fn precision(&self) -> Precision {
        match self {
            Planner::Model(lm) => lm.precision.resolve(lm.vs.device(), lm.cfg.model.dim),
            Planner::Baseline(_) => Precision::Fp32,
        }
    }

    /// The resolved config (a model's), or what a baseline was run with.
    pub fn save_config(&self, path: &Path, data: &DataConfig) -> Result<()> {
        match self {
            Planner::Model(lm) => lm.cfg.save(path),
            Planner::Baseline(b) => {
                crate::util::write_json(path, &json!({"baseline": b.name(), "data": data}))
            }
        }
    }
}

/// Comfort of the top plan against the logged future, over the whole horizon.
#[derive(Debug, Default, Clone)]
pub struct Comfort {
    pub plan_jerk: Mean,
    pub plan_lat_acc: Mean,
    pub logged_jerk: Mean,
    pub logged_lat_acc: Mean,
}

impl Comfort {
    fn update(&mut self, out: &ModelOutput, b: &Batch, dt: f64) {
        let last = out.last();
        let top = top_mode(&last.ego_traj, &last.ego_scores);
        let (bs, t) = (top.size()[0], top.size()[1]);
        let every = Tensor::ones([bs, t], (Kind::Bool, top.device()));
        let plan = smoothness(&top, &every, dt, comfort_lag(dt));
        self.plan_jerk.add(&plan.jerk, &plan.valid);
        self.plan_lat_acc.add(&plan.max_lat_acc, &plan.valid);
        let logged = smoothness(&b.ego_future, &b.ego_future_mask, dt, comfort_lag(dt));
        self.logged_jerk.add(&logged.jerk, &logged.valid);
        self.logged_lat_acc.add(&logged.max_lat_acc, &logged.valid);
    }

    fn to_json(&self) -> serde_json::Value {
        json!({
            "plan_mean_abs_jerk": self.plan_jerk.value(),
            "plan_max_lat_acc": self.plan_lat_acc.value(),
            "logged_mean_abs_jerk": self.logged_jerk.value(),
            "logged_max_lat_acc": self.logged_lat_acc.value(),
        })
    }
}

/// The highest-scoring mode. traj: [B, m, T, 2], scores: [B, m] -> [B, T, 2]
pub fn top_mode(traj: &Tensor, scores: &Tensor) -> Tensor {
    pick_mode(traj, &scores.argmax(-1, false))
}

/// traj: [B, m, T, 2], idx: [B] -> [B, T, 2]
fn pick_mode(traj: &Tensor, idx: &Tensor) -> Tensor {
    let (bs, _, t, c) = traj.size4().unwrap();
    let idx = idx.view([bs, 1, 1, 1]).expand([bs, 1, t, c], false);
    traj.gather(1, &idx, false).squeeze_dim(1)
}

/// Accumulated metrics of one horizon.
#[derive(Debug, Default, Clone)]
pub struct HorizonMetrics {
    pub plan_min_ade: Mean,
    pub plan_min_fde: Mean,
    pub plan_top_ade: Mean,
    pub plan_top_fde: Mean,
    pub pred_min_ade: Mean,
    pub pred_min_fde: Mean,
    pub collision: Mean,
    /// The same with the ego heading from the smoothed path (`collision::smoothed_headings`).
    pub collision_smoothed: Mean,
    pub logged_collision: Mean,
}

impl HorizonMetrics {
    fn update(&mut self, out: &ModelOutput, b: &Batch, h: i64) {
        let last = out.last();
        let plan = mode_errors(
            &last.ego_traj,
            &last.ego_scores,
            &b.ego_future,
            &b.ego_future_mask,
            h,
        );
        self.plan_min_ade.add(&plan.min_ade, &plan.valid);
        self.plan_min_fde.add(&plan.min_fde, &plan.valid);
        self.plan_top_ade.add(&plan.top_ade, &plan.valid);
        self.plan_top_fde.add(&plan.top_fde, &plan.valid);
        if last.agents_traj.size()[2] > 0 {
            let pred = mode_errors(
                &last.agents_traj,
                &last.agents_scores,
                &b.agents_future,
                &b.agents_future_mask,
                h,
            );
            self.pred_min_ade.add(&pred.min_ade, &pred.valid);
            self.pred_min_fde.add(&pred.min_fde, &pred.valid);
        }
        // The best plan (smallest ADE), as the paper's collision rate defines it.
        let best = pick_mode(&last.ego_traj, &plan.best).narrow(1, 0, h);
        let cur = b.agents.select(2, b.agents.size()[2] - 1);
        let (al, aw) = (cur.select(-1, 8), cur.select(-1, 9));
        let (el, ew) = (b.ego_state.select(-1, 8), b.ego_state.select(-1, 9));
        let hits = |path: &Tensor, heading: &Tensor| {
            collides_with_heading(
                path,
                heading,
                &b.agents_future,
                &b.agents_future_mask,
                &al,
                &aw,
                &el,
                &ew,
            )
            .to_kind(Kind::Float)
        };
        // GameFormer's heading from step directions (comparable with earlier tables), and one
        // from the smoothed path.
        let hit = hits(&best, &path_headings(&best));
        let all = hit.ones_like();
        self.collision.add(&hit, &all);
        self.collision_smoothed
            .add(&hits(&best, &smoothed_headings(&best)), &all);
        // The same check on the logged ego future: a check of the data, 0 % on clean logs.
        let logged = b.ego_future.narrow(1, 0, h).narrow(-1, 0, 2);
        self.logged_collision
            .add(&hits(&logged, &path_headings(&logged)), &all);
    }

    fn to_json(&self) -> serde_json::Value {
        let pred = if self.pred_min_ade.count > 0.0 {
            json!({"minADE": self.pred_min_ade.value(), "minFDE": self.pred_min_fde.value()})
        } else {
            serde_json::Value::Null
        };
        json!({
            "planning": {
                "minADE": self.plan_min_ade.value(),
                "minFDE": self.plan_min_fde.value(),
                "topADE": self.plan_top_ade.value(),
                "topFDE": self.plan_top_fde.value(),
            },
            "prediction": pred,
            "collision_rate": 100.0 * self.collision.value(),
            "collision_rate_smoothed_heading": 100.0 * self.collision_smoothed.value(),
            "logged_collision_rate": 100.0 * self.logged_collision.value(),
        })
    }
}

/// Everything `eval` measured, before it is written as a report.
pub struct EvalOutcome {
    /// The report.json object (schema in the README, "planmae eval").
    pub report: serde_json::Value,
    /// Planning minADE at 5 s per sample, in split order: picks the pictures.
    pub per_sample_min_ade: Tensor,
}

pub struct EvalOptions {
    pub split: String,
    pub batch_size: usize,
    /// Samples timed one at a time for the batch-1 latency.
    pub latency_samples: usize,
}

/// Runs the planner over the split in order, deterministically (no dropout, no perturbation).
pub fn evaluate(planner: &Planner, data: &Path, opts: &EvalOptions) -> Result<EvalOutcome> {
    let src = SplitSource::open(data, &opts.split)?;
    planner
        .check_data(&src)
        .with_context(|| format!("evaluating on {}", data.display()))?;
    let dcfg = src.manifest.data.clone();
    let dev = planner.device();
    let steps_per_s = (1.0 / dcfg.dt).round() as i64;
    let tf = dcfg.future as i64;
    let horizons: Vec<i64> = (1..=5)
        .map(|s| s * steps_per_s)
        .filter(|&h| h <= tf)
        .collect();
    let mut acc = vec![HorizonMetrics::default(); horizons.len()];
    let mut comfort = Comfort::default();
    let mut per_sample = Vec::new();
    let lopts = LoaderOptions {
        batch_size: opts.batch_size,
        shuffle: false,
        drop_last: false,
        ..Default::default()
    };
    let t0 = Instant::now();
    let mut n = 0i64;
    tch::no_grad(|| -> Result<()> {
        for b in Loader::new(&src, lopts) {
            let b = b?.to_device(dev);
            let out = planner.forward(&b, &dcfg)?;
            for (k, &h) in horizons.iter().enumerate() {
                acc[k].update(&out, &b, h);
            }
            comfort.update(&out, &b, dcfg.dt);
            let last = out.last();
            let e = mode_errors(
                &last.ego_traj,
                &last.ego_scores,
                &b.ego_future,
                &b.ego_future_mask,
                tf,
            );
            per_sample.push(e.min_ade.to_device(tch::Device::Cpu));
            n += b.size();
        }
        Ok(())
    })?;
    let wall = t0.elapsed().as_secs_f64();
    let latency = batch1_latency(planner, &dcfg, &src, opts.latency_samples)?;
    let mut hz = serde_json::Map::new();
    for (k, &h) in horizons.iter().enumerate() {
        hz.insert(format!("{}s", h / steps_per_s), acc[k].to_json());
    }
    let five = acc
        .last()
        .map(|a| a.to_json())
        .unwrap_or(serde_json::Value::Null);
    let report = json!({
        "name": planner.name(),
        "checkpoint": planner.source(),
        "data": data,
        "split": opts.split,
        "num_scenes": n,
        "planning": five["planning"],
        "prediction": five["prediction"],
        "collision_rate": five["collision_rate"],
        "collision_rate_smoothed_heading": five["collision_rate_smoothed_heading"],
        "comfort": comfort.to_json(),
        "logged_collision_rate": five["logged_collision_rate"],
        "horizons": hz,
        "precision": planner.precision().name(),
        "scenes_per_s": n as f64 / wall,
        "latency_ms": latency,
    });
    Ok(EvalOutcome {
        report,
        per_sample_min_ade: Tensor::cat(&per_sample, 0),
    })
}

/// Median and p90 of planning one scene at a time (eval forward, no grad).
fn batch1_latency(
    planner: &Planner,
    dcfg: &DataConfig,
    src: &SplitSource,
    samples: usize,
) -> Result<serde_json::Value> {
    let lopts = LoaderOptions {
        batch_size: 1,
        shuffle: false,
        drop_last: false,
        prefetch: 2,
        ..Default::default()
    };
    let dev = planner.device();
    let mut times = Vec::new();
    tch::no_grad(|| -> Result<()> {
        for (i, b) in Loader::new(src, lopts).enumerate() {
            if i > samples {
                break;
            }
            let b = b?.to_device(dev);
            let t = Instant::now();
            let out = planner.forward(&b, dcfg)?;
            // Reading one value waits for the device, so CUDA timings are real too.
            let _ = out.last().ego_traj.sum(Kind::Float).double_value(&[]);
            if i > 0 {
                times.push(t.elapsed().as_secs_f64() * 1e3);
            }
        }
        Ok(())
    })?;
    times.sort_by(f64::total_cmp);
    let q = |p: f64| {
        times
            .get(((times.len() as f64 - 1.0) * p).round() as usize)
            .copied()
            .unwrap_or(f64::NAN)
    };
    Ok(json!({"median": q(0.5), "p90": q(0.9), "runs": times.len()}))
}
