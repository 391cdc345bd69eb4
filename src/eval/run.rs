//! `planmae eval`: a fine-tuned checkpoint on a split of packed data -> the paper's metrics at
//! 1..5 s, timing, and the samples worth a picture (best, worst, random).

use std::path::Path;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde_json::json;
use tch::{nn, Kind, Tensor};

use super::baselines::Baseline;
use super::collision::{collides_with_heading, path_headings, smoothed_headings};
use super::metrics::{
    comfort_lag, mode_errors, select_mode, smoothness, Mean, ModeErrors, Selection,
};
use crate::autocast::Autocast;
use crate::config::{Config, DataConfig, Precision};
use crate::data::{Batch, Loader, LoaderOptions, SplitSource};
use crate::features::extract::SampleMeta;
use crate::model::{LevelOutput, ModelOutput, PlanModel};
use crate::report::{GroupPart, PlanningMetrics};
use crate::train::checkpoint::read_state;

/// A loaded model with its config, ready for inference.
pub struct LoadedModel {
    pub cfg: Config,
    pub model: PlanModel,
    pub vs: nn::VarStore,
    pub checkpoint: std::path::PathBuf,
    /// Forward arithmetic: the checkpoint's `train.precision` unless the caller overrides it.
    pub precision: Precision,
    /// Which of its modes the model drives (default: the minimum-risk one; the paper: the
    /// highest score).
    pub selection: Selection,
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
    // A pretraining run holds every model tensor too, its decoder untrained: it would plan
    // the kinematic anchors and report them as the model's.
    if let Some(head) = rep.unexpected.iter().find(|n| crate::pretrain::is_head(n)) {
        bail!(
            "{}: a `planmae pretrain` run (it holds the pretraining head `{head}`), whose decoder is untrained; fine-tune it first (`planmae finetune --init {}`) and evaluate that run",
            ckpt.display(),
            path.display()
        );
    }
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
        selection: Selection::default(),
        cfg,
        model,
        vs,
        checkpoint: ckpt,
    })
}

impl LoadedModel {
    /// Readies a model that will only plan from here on: in bf16, its linear weights are
    /// stored in bf16 once instead of cast in every forward (the same outputs to the bit; see
    /// [`crate::model::store_linear_weights_bf16`]). Call after the precision is final.
    pub fn for_planning(&mut self) {
        if self.precision.resolve(self.vs.device(), self.cfg.model.dim) == Precision::Bf16 {
            crate::model::store_linear_weights_bf16(&self.vs);
        }
    }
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
    /// The model's name; with `--select score` (the paper's pick, not the default) suffixed
    /// `+score`, so that tables keep the two apart.
    pub fn name(&self) -> String {
        match self {
            Planner::Model(lm) if lm.selection == Selection::Score => {
                format!("{}+score", lm.cfg.name)
            }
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

    /// [B] the ego mode this planner drives, out of a level's outputs.
    pub fn top_index(&self, level: &LevelOutput) -> Tensor {
        select_mode(&level.ego_traj, &level.ego_scores, self.selection())
    }

    /// Baselines have a single mode: their selection is trivially the score's.
    pub fn selection(&self) -> Selection {
        match self {
            Planner::Model(lm) => lm.selection,
            Planner::Baseline(_) => Selection::Score,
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
    /// top: [B] the driven mode.
    fn update(&mut self, out: &ModelOutput, b: &Batch, dt: f64, top: &Tensor) {
        let top = pick_mode(&out.last().ego_traj, top);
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

/// Speed (m/s) below which the ego counts as standing in the report's `ego_motion` split.
pub const STANDING_SPEED: f64 = 0.5;

/// Planning at the full horizon split by whether the ego stands at the current frame: real logs
/// hold many parked cars, which a planner trained where standing means "waiting" sets moving.
#[derive(Debug, Default, Clone)]
pub struct MotionSplit {
    pub standing_min_ade: Mean,
    pub standing_top_ade: Mean,
    pub moving_min_ade: Mean,
    pub moving_top_ade: Mean,
}

/// Errors of the ego's plans (last level) against its logged future up to `horizon` frames;
/// top: [B] the driven mode.
fn plan_errors(out: &ModelOutput, b: &Batch, horizon: i64, top: &Tensor) -> ModeErrors {
    let last = out.last();
    mode_errors(
        &last.ego_traj,
        top,
        &b.ego_future,
        &b.ego_future_mask,
        horizon,
    )
}

/// [B] the ego's current speed from `ego_state` columns 3, 4 (v_lon, v_lat; eval batches are
/// raw, without state dropout).
fn ego_speed(b: &Batch) -> Tensor {
    b.ego_state
        .narrow(-1, 3, 2)
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .sqrt()
}

impl MotionSplit {
    /// e: the plan errors at the full horizon, speed: [B] the egos' current speeds.
    fn update(&mut self, e: &ModeErrors, speed: &Tensor) {
        let standing = speed.lt(STANDING_SPEED).logical_and(&e.valid);
        let moving = standing.logical_not().logical_and(&e.valid);
        self.standing_min_ade.add(&e.min_ade, &standing);
        self.standing_top_ade.add(&e.top_ade, &standing);
        self.moving_min_ade.add(&e.min_ade, &moving);
        self.moving_top_ade.add(&e.top_ade, &moving);
    }

    fn to_json(&self) -> serde_json::Value {
        // Both means of a part count the same scenes.
        let part = |min: &Mean, top: &Mean| json!({"scenes": top.count as i64, "minADE": min.value(), "topADE": top.value()});
        json!({
            "standing_below_mps": STANDING_SPEED,
            "standing": part(&self.standing_min_ade, &self.standing_top_ade),
            "moving": part(&self.moving_min_ade, &self.moving_top_ade),
        })
    }
}

/// traj: [B, m, T, C], idx: [B] -> [B, T, C]
pub fn pick_mode(traj: &Tensor, idx: &Tensor) -> Tensor {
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
    /// The highest-scoring mode's, when the planner drives another ([`Selection::Risk`]).
    pub plan_score_ade: Mean,
    pub plan_score_fde: Mean,
    pub pred_min_ade: Mean,
    pub pred_min_fde: Mean,
    pub collision: Mean,
    /// The same with the ego heading from the smoothed path (`collision::smoothed_headings`).
    pub collision_smoothed: Mean,
    pub logged_collision: Mean,
}

impl HorizonMetrics {
    /// plan: [`plan_errors`] at `h` of the driven mode; by_score: [B] the most probable modes
    /// where the planner drives another pick.
    fn update(
        &mut self,
        out: &ModelOutput,
        b: &Batch,
        h: i64,
        plan: &ModeErrors,
        by_score: Option<&Tensor>,
    ) {
        let last = out.last();
        self.plan_min_ade.add(&plan.min_ade, &plan.valid);
        self.plan_min_fde.add(&plan.min_fde, &plan.valid);
        self.plan_top_ade.add(&plan.top_ade, &plan.valid);
        self.plan_top_fde.add(&plan.top_fde, &plan.valid);
        if let Some(idx) = by_score {
            let (ade, fde) = plan.at(idx);
            self.plan_score_ade.add(&ade, &plan.valid);
            self.plan_score_fde.add(&fde, &plan.valid);
        }
        if last.agents_traj.size()[2] > 0 {
            let pred = mode_errors(
                &last.agents_traj,
                &last.agents_scores.argmax(-1, false),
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
        let mut planning = json!({
            "minADE": self.plan_min_ade.value(),
            "minFDE": self.plan_min_fde.value(),
            "topADE": self.plan_top_ade.value(),
            "topFDE": self.plan_top_fde.value(),
        });
        if self.plan_score_ade.count > 0.0 {
            planning["topADE_by_score"] = json!(self.plan_score_ade.value());
            planning["topFDE_by_score"] = json!(self.plan_score_fde.value());
        }
        json!({
            "planning": planning,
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
    /// Planning errors at the full horizon per sample, in split order: pick the pictures and
    /// make `samples.csv`.
    pub per_sample: SampleErrors,
}

/// Per-sample planning errors at the full horizon; each [S] (S = samples in the split), CPU.
pub struct SampleErrors {
    pub min_ade: Tensor,
    pub min_fde: Tensor,
    pub top_ade: Tensor,
    pub top_fde: Tensor,
    /// The ego's current speed (m/s).
    pub ego_speed: Tensor,
    /// Where each sample came from (scene id, scene group: a simulation, a source file), from
    /// the shards' headers; empty where the split's shards carry none.
    pub meta: Vec<SampleMeta>,
}

impl SampleErrors {
    /// One batch's rows, on the CPU. e: the plan errors at the full horizon, speed: [B].
    fn of_batch(e: &ModeErrors, speed: &Tensor) -> Self {
        let cpu = |t: &Tensor| t.to_device(tch::Device::Cpu);
        SampleErrors {
            min_ade: cpu(&e.min_ade),
            min_fde: cpu(&e.min_fde),
            top_ade: cpu(&e.top_ade),
            top_fde: cpu(&e.top_fde),
            ego_speed: cpu(speed),
            meta: Vec::new(),
        }
    }

    /// The batches' rows in order, with the split's sample metadata.
    fn cat(parts: &[SampleErrors], meta: Vec<SampleMeta>) -> Self {
        let col = |f: fn(&SampleErrors) -> &Tensor| {
            Tensor::cat(&parts.iter().map(f).collect::<Vec<_>>(), 0)
        };
        SampleErrors {
            min_ade: col(|p| &p.min_ade),
            min_fde: col(|p| &p.min_fde),
            top_ade: col(|p| &p.top_ade),
            top_fde: col(|p| &p.top_fde),
            ego_speed: col(|p| &p.ego_speed),
            meta,
        }
    }

    /// Planning at the full horizon per scene group, in order of first appearance: a test
    /// split of several simulations or networks, each with its own difficulty. Samples without
    /// a logged future (NaN errors) are left out, as from the split's means.
    pub fn by_group(&self) -> Vec<GroupPart> {
        // [S, 4]: the four planning errors a sample, once, at the end of the evaluation.
        let errors = Tensor::stack(
            &[&self.min_ade, &self.min_fde, &self.top_ade, &self.top_fde],
            1,
        );
        let rows = Vec::<Vec<f64>>::try_from(errors.to_kind(Kind::Double)).unwrap_or_default();
        let mut parts: Vec<(GroupPart, [f64; 4])> = Vec::new();
        for (m, r) in self.meta.iter().zip(&rows) {
            if !r.iter().all(|x| x.is_finite()) {
                continue;
            }
            let k = match parts.iter().position(|(p, _)| p.group == m.group) {
                Some(k) => k,
                None => {
                    let part = GroupPart {
                        group: m.group.clone(),
                        ..Default::default()
                    };
                    parts.push((part, [0.0; 4]));
                    parts.len() - 1
                }
            };
            let (part, sums) = &mut parts[k];
            part.scenes += 1;
            sums.iter_mut().zip(r).for_each(|(s, x)| *s += x);
        }
        parts
            .into_iter()
            .map(|(mut part, s)| {
                let n = part.scenes as f64;
                part.planning = PlanningMetrics {
                    min_ade: s[0] / n,
                    min_fde: s[1] / n,
                    top_ade: s[2] / n,
                    top_fde: s[3] / n,
                    ..Default::default()
                };
                part
            })
            .collect()
    }

    /// `samples.csv`: one row a sample, for finding the scenes a planner fails on.
    pub fn to_csv(&self) -> String {
        let cols = Tensor::stack(
            &[
                &self.ego_speed,
                &self.min_ade,
                &self.min_fde,
                &self.top_ade,
                &self.top_fde,
            ],
            1,
        )
        .to_kind(Kind::Double);
        let rows = Vec::<Vec<f64>>::try_from(&cols).unwrap_or_default();
        let mut out = String::from(
            "sample,ego_speed,planning_minADE,planning_minFDE,planning_topADE,planning_topFDE,group,scenario\n",
        );
        for (i, r) in rows.iter().enumerate() {
            let v: Vec<String> = r.iter().map(|x| format!("{x:.4}")).collect();
            let m = self.meta.get(i);
            let text = |f: fn(&SampleMeta) -> &str| csv_field(m.map_or("", f));
            out.push_str(&format!(
                "{i},{},{},{}\n",
                v.join(","),
                text(|m| &m.group),
                text(|m| &m.scenario)
            ));
        }
        out
    }
}

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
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
    let mut motion = MotionSplit::default();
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
            let top = planner.top_index(out.last());
            let by_score = (planner.selection() != Selection::Score)
                .then(|| out.last().ego_scores.argmax(-1, false));
            let mut full = None;
            for (k, &h) in horizons.iter().enumerate() {
                let plan = plan_errors(&out, &b, h, &top);
                acc[k].update(&out, &b, h, &plan, by_score.as_ref());
                if h == tf {
                    full = Some(plan);
                }
            }
            comfort.update(&out, &b, dcfg.dt, &top);
            let e = full.unwrap_or_else(|| plan_errors(&out, &b, tf, &top));
            let speed = ego_speed(&b);
            motion.update(&e, &speed);
            per_sample.push(SampleErrors::of_batch(&e, &speed));
            n += b.size();
        }
        Ok(())
    })?;
    let wall = t0.elapsed().as_secs_f64();
    let latency = batch1_latency(planner, &dcfg, &src, opts.latency_samples)?;
    let per_sample = SampleErrors::cat(&per_sample, src.sample_meta()?);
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
        "ego_motion": motion.to_json(),
        "by_group": per_sample.by_group(),
        "logged_collision_rate": five["logged_collision_rate"],
        "horizons": hz,
        "precision": planner.precision().name(),
        "selection": planner.selection().name(),
        "scenes_per_s": n as f64 / wall,
        "latency_ms": latency,
    });
    Ok(EvalOutcome { report, per_sample })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    fn meta(group: &str, scenario: &str) -> SampleMeta {
        SampleMeta {
            group: group.into(),
            scenario: scenario.into(),
            ..Default::default()
        }
    }

    #[test]
    fn samples_csv_has_a_header_and_one_row_a_sample() {
        let t = |v: &[f32]| Tensor::from_slice(v);
        let e = SampleErrors {
            min_ade: t(&[0.5, 1.25]),
            min_fde: t(&[1.0, 2.0]),
            top_ade: t(&[0.75, 3.0]),
            top_fde: t(&[1.5, 6.0]),
            ego_speed: t(&[0.0, 12.5]),
            meta: vec![meta("a", "a/veh1/0"), meta("b,c", "b,c/veh2/10")],
        };
        let csv = e.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3, "{csv}");
        assert!(lines[0].starts_with("sample,ego_speed,planning_minADE"));
        assert!(lines[0].ends_with(",group,scenario"));
        assert_eq!(lines[1], "0,0.0000,0.5000,1.0000,0.7500,1.5000,a,a/veh1/0");
        assert_eq!(
            lines[2],
            "1,12.5000,1.2500,2.0000,3.0000,6.0000,\"b,c\",\"b,c/veh2/10\""
        );
    }

    /// Means per group by hand: group a has samples 0 and 2, b sample 1; sample 3 (b) has no
    /// logged future (NaN) and is left out, as from the split's means.
    #[test]
    fn by_group_averages_each_group_in_order_of_appearance() {
        let t = |v: &[f32]| Tensor::from_slice(v);
        let e = SampleErrors {
            min_ade: t(&[1.0, 4.0, 2.0, f32::NAN]),
            min_fde: t(&[2.0, 8.0, 4.0, f32::NAN]),
            top_ade: t(&[1.5, 5.0, 3.5, f32::NAN]),
            top_fde: t(&[3.0, 9.0, 5.0, f32::NAN]),
            ego_speed: t(&[0.0; 4]),
            meta: ["a", "b", "a", "b"].map(|g| meta(g, "")).to_vec(),
        };
        let g = serde_json::to_value(e.by_group()).unwrap();
        let rows = g.as_array().unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0]["group"], "a");
        assert_eq!(rows[0]["scenes"], 2);
        assert_eq!(rows[0]["minADE"], 1.5);
        assert_eq!(rows[0]["minFDE"], 3.0);
        assert_eq!(rows[0]["topADE"], 2.5);
        assert_eq!(rows[0]["topFDE"], 4.0);
        assert_eq!(
            (rows[1]["group"].as_str(), rows[1]["scenes"].as_i64()),
            (Some("b"), Some(1))
        );
        assert_eq!(rows[1]["topADE"], 5.0);
    }

    /// Two egos planned at constant velocity: one standing that stays (ADE 0), one at 10 m/s
    /// whose logged future runs 1 m to the side of that plan (ADE 1).
    #[test]
    fn motion_split_separates_standing_from_moving_egos() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut cfg = Config::load(&root.join("configs/test-tiny.json"), &[]).unwrap();
        cfg.data.future = 50;
        let mut b = Batch::random(&cfg.data, 2, 0, tch::Device::Cpu);
        b.ego_state = b.ego_state.zeros_like();
        let _ = b.ego_state.get(1).get(3).fill_(10.0);
        let _ = b.ego_state.get(0).get(4).fill_(0.3); // creeping sideways: still standing
        let t = Tensor::arange_start(1, 51, (Kind::Float, tch::Device::Cpu)) * 0.1;
        let zeros = t.zeros_like();
        let moving = Tensor::stack(&[&t * 10.0, zeros.ones_like(), zeros.shallow_clone()], -1);
        let standing = Tensor::stack(&[zeros.shallow_clone(), &t * 0.3, zeros], -1);
        b.ego_future = Tensor::stack(&[standing, moving], 0);
        b.ego_future_mask = b.ego_future_mask.ones_like();
        let out = Baseline::ConstantVelocity.predict(&b, 50, 0.1);
        let mut m = MotionSplit::default();
        m.update(
            &plan_errors(&out, &b, 50, &out.last().ego_scores.argmax(-1, false)),
            &ego_speed(&b),
        );
        let j = m.to_json();
        assert_eq!(j["standing"]["scenes"], 1);
        assert_eq!(j["moving"]["scenes"], 1);
        let v = |part: &str, k: &str| j[part][k].as_f64().unwrap();
        assert!(v("standing", "topADE").abs() < 1e-4, "{j}");
        assert!((v("moving", "topADE") - 1.0).abs() < 1e-4, "{j}");
        assert!((v("moving", "minADE") - 1.0).abs() < 1e-4, "{j}");
    }
}
