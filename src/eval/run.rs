//! `planmae eval`: a fine-tuned checkpoint on a split of packed data -> the paper's metrics at
//! 1..5 s, timing, and the samples worth a picture (best, worst, random).

use std::path::Path;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde_json::json;
use tch::{nn, Kind, Tensor};

use super::collision::collides;
use super::metrics::{mode_errors, Mean};
use crate::config::Config;
use crate::data::{Batch, Loader, LoaderOptions, SplitSource};
use crate::model::{ModelOutput, PlanModel};
use crate::train::checkpoint::read_state;

/// A loaded model with its config, ready for inference.
pub struct LoadedModel {
    pub cfg: Config,
    pub model: PlanModel,
    pub vs: nn::VarStore,
    pub checkpoint: std::path::PathBuf,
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
        cfg,
        model,
        vs,
        checkpoint: ckpt,
    })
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
        let (bs, t) = (last.ego_traj.size()[0], last.ego_traj.size()[2]);
        let idx = plan.best.view([bs, 1, 1, 1]).expand([bs, 1, t, 2], false);
        let best = last
            .ego_traj
            .gather(1, &idx, false)
            .squeeze_dim(1)
            .narrow(1, 0, h);
        let cur = b.agents.select(2, b.agents.size()[2] - 1);
        let (al, aw) = (cur.select(-1, 8), cur.select(-1, 9));
        let (el, ew) = (b.ego_state.select(-1, 8), b.ego_state.select(-1, 9));
        let hits = |path: &Tensor| {
            collides(
                path,
                &b.agents_future,
                &b.agents_future_mask,
                &al,
                &aw,
                &el,
                &ew,
            )
            .to_kind(Kind::Float)
        };
        let hit = hits(&best);
        let all = hit.ones_like();
        self.collision.add(&hit, &all);
        // The same check on the logged ego future: a check of the data, 0 % on clean logs.
        let logged = b.ego_future.narrow(1, 0, h).narrow(-1, 0, 2);
        self.logged_collision.add(&hits(&logged), &all);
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

/// Runs the model over the split in order, deterministically (no dropout, no perturbation).
pub fn evaluate(lm: &LoadedModel, data: &Path, opts: &EvalOptions) -> Result<EvalOutcome> {
    let src = SplitSource::open(data, &opts.split)?;
    src.manifest
        .check_data(&lm.cfg.data, "the checkpoint's config")
        .with_context(|| {
            format!(
                "checkpoint {} vs data {}",
                lm.checkpoint.display(),
                data.display()
            )
        })?;
    let dev = lm.vs.device();
    let steps_per_s = (1.0 / lm.cfg.data.dt).round() as i64;
    let tf = lm.cfg.data.future as i64;
    let horizons: Vec<i64> = (1..=5)
        .map(|s| s * steps_per_s)
        .filter(|&h| h <= tf)
        .collect();
    let mut acc = vec![HorizonMetrics::default(); horizons.len()];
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
            let out = lm.model.forward(&b, false);
            for (k, &h) in horizons.iter().enumerate() {
                acc[k].update(&out, &b, h);
            }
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
    let latency = batch1_latency(lm, &src, opts.latency_samples)?;
    let mut hz = serde_json::Map::new();
    for (k, &h) in horizons.iter().enumerate() {
        hz.insert(format!("{}s", h / steps_per_s), acc[k].to_json());
    }
    let five = acc
        .last()
        .map(|a| a.to_json())
        .unwrap_or(serde_json::Value::Null);
    let report = json!({
        "name": lm.cfg.name,
        "checkpoint": lm.checkpoint,
        "data": data,
        "split": opts.split,
        "num_scenes": n,
        "planning": five["planning"],
        "prediction": five["prediction"],
        "collision_rate": five["collision_rate"],
        "logged_collision_rate": five["logged_collision_rate"],
        "horizons": hz,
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
    lm: &LoadedModel,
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
    let dev = lm.vs.device();
    let mut times = Vec::new();
    tch::no_grad(|| -> Result<()> {
        for (i, b) in Loader::new(src, lopts).enumerate() {
            if i > samples {
                break;
            }
            let b = b?.to_device(dev);
            let t = Instant::now();
            let out = lm.model.forward(&b, false);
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
