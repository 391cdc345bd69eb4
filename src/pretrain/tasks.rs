//! The Plan-MAE pretraining objective (paper, "Pretrain for scene representation") and the
//! adapted baselines, as one [`Task`] for the training engine.
//!
//! Heads are two-layer MLPs (D -> 2D -> out, in units of 50 m; `ReconHead`). Every reconstruction loss is a smooth-L1 (beta 1)
//! on the (x, y) of the masked entries, in metres in the frame of the features, summed over x
//! and y and averaged over the masked valid entries of the batch (0 when a batch has none); the
//! total is the weighted sum of the enabled tasks.
//!
//! - MTR: agent encoder on the masked histories -> head -> every history frame's (x, y).
//! - MRR: map encoder on the masked lanes -> head -> every point's (x, y).
//! - MNR: route encoder on the first `input_points` route points -> head -> the next
//!   `target_points` points.
//! - ETR (alignment): the ego's history frame T_h/2 becomes "now": the whole scene is re-centred
//!   on the ego's pose there (`data::transform::recenter`), so the tail does not trivially end at
//!   the origin; the ego state at T_h/2 goes through the ego-state encoder, the *unmasked*
//!   agents, map and route through theirs, all through the fusion encoder, and a head on the
//!   fused ego token predicts the tail frames T_h/2+1 ..= T_h.
//! - ETR -> MNR (ablation): the fusion encoder instead sees the first `input_points` route points
//!   and a head on the fused route token predicts the next `target_points`.
//! - Baselines: `ego_as_agent` (Traj-MAE, Forecast-MAE, SEPT) appends the ego's history as one
//!   more agent for MTR; `complementary_future` (Forecast-MAE) splits eligible agents 50/50 into
//!   history-masked (MTR) and future-masked, whose logged future is predicted from their full
//!   history embedding (our encoder embeds histories only, so "future masked" means predicting
//!   it); `agent_subprediction` (SEPT) predicts each agent's history tail from its head through
//!   the fusion encoder, without the route.

use anyhow::Result;
use tch::{nn, Kind, Tensor};

use super::masks::{self, TaskMask};
use crate::config::{Alignment, Config, MaskTask, RouteTask};
use crate::data::transform::recenter;
use crate::data::Batch;
use crate::model::layers::Mlp;
use crate::model::PlanModel;
use crate::train::{Losses, Task};

pub struct PretrainTask {
    pub model: PlanModel,
    cfg: Config,
    total_steps: usize,
    mtr_head: ReconHead,
    mrr_head: ReconHead,
    mnr_head: ReconHead,
    etr_head: ReconHead,
    align_mnr_head: ReconHead,
    future_head: ReconHead,
    sub_head: ReconHead,
}

/// Metres per unit of a reconstruction head's output: the targets are ego-frame positions up to
/// ~100 m, which an MLP starting near unit outputs would need thousands of steps to reach.
/// The same 50 m the encoders divide positions by (`model::AGENT_SCALE`).
const RECON_SCALE: f64 = 50.0;

/// A two-layer MLP (D -> 2D -> out) whose output is in units of `RECON_SCALE` metres, its last
/// layer initialised 10x smaller so first reconstructions sit near the origin.
pub struct ReconHead {
    mlp: Mlp,
}

impl ReconHead {
    fn new(p: &nn::Path, d: i64, out: i64) -> Self {
        let mlp = Mlp::new(p, d, 2 * d, out);
        tch::no_grad(|| {
            let _ = mlp.fc2.ws.shallow_clone().g_mul_scalar_(0.1);
        });
        Self { mlp }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        self.mlp.forward(x) * RECON_SCALE
    }
}

/// Smooth-L1 on (x, y) of `pred` vs `truth` [.., 2+] at `mask` [..], averaged over the mask.
pub fn masked_smooth_l1(pred: &Tensor, truth: &Tensor, mask: &Tensor) -> Tensor {
    let m = mask.to_kind(Kind::Float);
    let d = pred.narrow(-1, 0, 2) - truth.narrow(-1, 0, 2);
    let a = d.abs();
    let per = (a.lt(1.0).to_kind(Kind::Float) * (&d * &d) * 0.5
        + a.ge(1.0).to_kind(Kind::Float) * (&a - 0.5))
        .sum_dim_intlist(-1, false, Kind::Float);
    (per * &m).sum(Kind::Float) / crate::train::dist::mean_denominator(&m.sum(Kind::Float))
}

/// The ego's history [B, H, D_e] as agent rows [B, 1, H, D_n] (features::mod layouts): ego-frame
/// kinematics from the body-frame columns, and dx, dy = the position itself (the ego's current
/// frame is the feature frame).
pub fn ego_as_agent_rows(h: &Tensor, mask: &Tensor) -> Tensor {
    let col = |i: i64| h.select(-1, i);
    let (hd, vl, vt, al, at) = (col(2), col(3), col(4), col(5), col(6));
    let (c, s) = (hd.cos(), hd.sin());
    let rows = Tensor::stack(
        &[
            col(0),
            col(1),
            c.shallow_clone(),
            s.shallow_clone(),
            &c * &vl - &s * &vt,
            &s * &vl + &c * &vt,
            &c * &al - &s * &at,
            &s * &al + &c * &at,
            col(8),
            col(9),
            col(10),
            col(0),
            col(1),
        ],
        -1,
    );
    (rows * mask.to_kind(Kind::Float).unsqueeze(-1)).unsqueeze(1)
}

/// The var-store path of the task heads: beside the model's own tensors, so a pretraining
/// checkpoint is the whole model (its decoder untrained) plus these.
const HEADS: &str = "pretrain";

/// Whether a var-store name belongs to a pretraining task head.
pub fn is_head(name: &str) -> bool {
    name.strip_prefix(HEADS)
        .is_some_and(|rest| rest.starts_with('.'))
}

impl PretrainTask {
    pub fn new(p: &nn::Path, cfg: &Config, total_steps: usize) -> Self {
        let d = cfg.model.dim as i64;
        let dd = &cfg.data;
        let h = dd.history as i64 + 1;
        let mnr = &cfg.pretrain.mnr;
        let head = |name: &str, out: i64| ReconHead::new(&(p / HEADS / name), d, out);
        Self {
            model: PlanModel::new(p, cfg),
            cfg: cfg.clone(),
            total_steps: total_steps.max(1),
            mtr_head: head("mtr", h * 2),
            mrr_head: head("mrr", dd.lane_points as i64 * 2),
            mnr_head: head("mnr", mnr.target_points as i64 * 2),
            etr_head: head("etr", dd.history as i64 / 2 * 2),
            align_mnr_head: head("align_mnr", mnr.target_points as i64 * 2),
            future_head: head("future", dd.future as i64 * 2),
            sub_head: head("sub", dd.history as i64 / 2 * 2),
        }
    }

    /// The mask ratio of a task at `step`: constant, or linear from `ratio` to `ratio_end`.
    pub fn ratio_at(t: &MaskTask, step: usize, total: usize) -> f64 {
        match t.ratio_end {
            Some(end) => t.ratio + (end - t.ratio) * (step as f64 / total.max(1) as f64).min(1.0),
            None => t.ratio,
        }
    }

    /// Agents as MTR sees them: with the ego appended as an agent for the baselines that do so.
    fn mtr_agents(&self, b: &Batch) -> (Tensor, Tensor) {
        if self.cfg.pretrain.ego_as_agent {
            let ego = ego_as_agent_rows(&b.ego_history, &b.ego_history_mask);
            (
                Tensor::cat(&[&b.agents, &ego], 1),
                Tensor::cat(&[&b.agents_mask, &b.ego_history_mask.unsqueeze(1)], 1),
            )
        } else {
            (b.agents.shallow_clone(), b.agents_mask.shallow_clone())
        }
    }

    pub fn compute(&self, b: &Batch, train: bool, step: usize) -> Losses {
        self.compute_with_recon(b, train, step).0
    }

    /// The losses plus what each task saw and produced, for `planmae viz`.
    pub fn compute_with_recon(&self, b: &Batch, train: bool, step: usize) -> (Losses, Recon) {
        let mut recon = Recon::default();
        let pc = &self.cfg.pretrain;
        let mut acc = Weighted {
            total: Tensor::zeros([], (Kind::Float, b.ego_state.device())),
            parts: Vec::new(),
        };
        if pc.mtr.enabled {
            self.mtr_losses(b, step, &mut acc, &mut recon);
        }
        if pc.mrr.enabled {
            self.mrr_loss(b, step, &mut acc, &mut recon);
        }
        if pc.mnr.enabled {
            self.mnr_loss(b, &mut acc, &mut recon);
        }
        self.alignment_loss(b, train, &mut acc, &mut recon);
        if pc.agent_subprediction {
            self.subprediction_loss(b, train, &mut acc);
        }
        let mut out = Losses::new(acc.total);
        out.parts = acc.parts;
        (out, recon)
    }

    /// MTR: masked agent histories reconstructed from the agent encoder's tokens; with
    /// `pretrain.complementary_future` (Forecast-MAE), half of the eligible agents instead keep
    /// their history and predict their future.
    fn mtr_losses(&self, b: &Batch, step: usize, acc: &mut Weighted, recon: &mut Recon) {
        let pc = &self.cfg.pretrain;
        let dev = b.ego_state.device();
        let (bs, n) = (b.agents.size()[0], b.agents.size()[1]);
        let (agents, amask) = self.mtr_agents(b);
        let ratio = Self::ratio_at(&pc.mtr, step, self.total_steps);
        let mut m: TaskMask = masks::mtr(&agents, &amask, ratio, pc.mtr.min_length, pc.mtr.span);
        let mut future_loss = None;
        if pc.complementary_future {
            // Half of the eligible agents keep their history and predict their future.
            let fut_group =
                crate::train::dist::batch_rand(m.eligible.size().as_slice(), (Kind::Float, dev))
                    .lt(0.5)
                    .logical_and(&m.eligible);
            let hist_group = fut_group.logical_not().unsqueeze(-1);
            m = TaskMask {
                visible: amask
                    .to_kind(Kind::Bool)
                    .logical_and(&m.target.logical_and(&hist_group).logical_not()),
                target: m.target.logical_and(&hist_group),
                eligible: m.eligible.shallow_clone(),
            };
            let fg = fut_group.narrow(1, 0, n);
            let emb = self.model.encode_agents(&b.agents, &b.agents_mask);
            let pred = self.future_head.forward(&emb).view([bs, n, -1, 2]);
            let fm = b
                .agents_future_mask
                .to_kind(Kind::Bool)
                .logical_and(&fg.unsqueeze(-1));
            future_loss = Some(masked_smooth_l1(&pred, &b.agents_future, &fm));
        }
        let masked = &agents * m.visible.to_kind(Kind::Float).unsqueeze(-1);
        let emb = self.model.encode_agents(&masked, &m.visible);
        let rec = self
            .mtr_head
            .forward(&emb)
            .view([bs, agents.size()[1], -1, 2]);
        let l = masked_smooth_l1(&rec, &agents, &m.target);
        acc.add("mtr", l, pc.mtr.weight);
        recon.mtr = Some((m, agents.shallow_clone(), rec));
        if let Some(f) = future_loss {
            acc.add("future", f, pc.mtr.weight);
        }
    }

    /// MRR: masked lane points reconstructed from the map encoder's tokens.
    fn mrr_loss(&self, b: &Batch, step: usize, acc: &mut Weighted, recon: &mut Recon) {
        let pc = &self.cfg.pretrain;
        let bs = b.agents.size()[0];
        let ratio = Self::ratio_at(&pc.mrr, step, self.total_steps);
        let m = masks::mrr(
            &b.map_mask,
            self.cfg.data.lane_spacing,
            ratio,
            pc.mrr.min_length,
            pc.mrr.span,
        );
        let masked = &b.map * m.visible.to_kind(Kind::Float).unsqueeze(-1);
        let emb = self.model.encode_map(&masked, &m.visible);
        let rec = self
            .mrr_head
            .forward(&emb)
            .view([bs, b.map.size()[1], -1, 2]);
        let l = masked_smooth_l1(&rec, &b.map, &m.target);
        acc.add("mrr", l, pc.mrr.weight);
        recon.mrr = Some((m, rec));
    }

    /// MNR: the route's next points predicted from its first ones by the route encoder.
    fn mnr_loss(&self, b: &Batch, acc: &mut Weighted, recon: &mut Recon) {
        let mnr = &self.cfg.pretrain.mnr;
        let bs = b.agents.size()[0];
        let m = masks::mnr(
            &b.route_mask,
            mnr.input_points as i64,
            mnr.target_points as i64,
        );
        let (seen, m) = route_masked(b, m);
        let emb = self.model.encode_route(&seen, &m.visible).squeeze_dim(1);
        let pred = self.mnr_head.forward(&emb).view([bs, -1, 2]);
        let l = route_loss(b, mnr, &pred, &m);
        acc.add("mnr", l, mnr.weight);
        recon.mnr = Some((m, pred));
    }

    /// The task that aligns the encoders through the fusion encoder: ETR (the ego tail from the
    /// scene re-centred at T_h/2), MNR through the fusion encoder, or none.
    fn alignment_loss(&self, b: &Batch, train: bool, acc: &mut Weighted, recon: &mut Recon) {
        let pc = &self.cfg.pretrain;
        let mnr = &pc.mnr;
        let bs = b.agents.size()[0];
        let th = self.cfg.data.history as i64;
        match pc.etr.alignment {
            Alignment::Etr => {
                let half = th / 2;
                let pose = b.ego_history.select(1, half).narrow(-1, 0, 3);
                let rc = recenter(b, &pose);
                let now = rc.ego_history.select(1, half);
                let now = Tensor::cat(
                    &[
                        now.narrow(-1, 0, 3).zeros_like(),
                        now.narrow(-1, 3, now.size()[1] - 3),
                    ],
                    -1,
                );
                let now_batch = Batch {
                    ego_state: now,
                    ..rc.map_tensors(|t| t.shallow_clone())
                };
                let parts_in = self.model.encode(&now_batch, train);
                let scene = self.model.fuse(&parts_in, train);
                let pred = self.etr_head.forward(&scene.ego()).view([bs, -1, 2]);
                let tail = rc.ego_history.narrow(1, half + 1, half);
                let anchor = b.ego_history_mask.select(1, half).unsqueeze(-1);
                let tm = b
                    .ego_history_mask
                    .narrow(1, half + 1, half)
                    .logical_and(&anchor);
                let l = masked_smooth_l1(&pred, &tail, &tm);
                acc.add("etr", l, pc.etr.weight);
                recon.etr = Some((pose, pred, tm));
            }
            Alignment::Mnr => {
                let m = masks::mnr(
                    &b.route_mask,
                    mnr.input_points as i64,
                    mnr.target_points as i64,
                );
                let (seen, m) = route_masked(b, m);
                let seen_batch = Batch {
                    route: seen,
                    route_mask: m.visible.shallow_clone(),
                    ..b.map_tensors(|t| t.shallow_clone())
                };
                let parts_in = self.model.encode(&seen_batch, train);
                let scene = self.model.fuse(&parts_in, train);
                let route_tok = scene.tokens.select(1, scene.tokens.size()[1] - 1);
                let pred = self.align_mnr_head.forward(&route_tok).view([bs, -1, 2]);
                let l = route_loss(b, mnr, &pred, &m);
                acc.add("align_mnr", l, pc.etr.weight);
            }
            Alignment::None => {}
        }
    }

    /// SEPT's agent subprediction: agents see their history head and predict its tail.
    fn subprediction_loss(&self, b: &Batch, train: bool, acc: &mut Weighted) {
        let pc = &self.cfg.pretrain;
        let dev = b.ego_state.device();
        let (bs, n) = (b.agents.size()[0], b.agents.size()[1]);
        let th = self.cfg.data.history as i64;
        // SEPT: agents see their history head (frames 0 ..= T_h/2) and predict the tail.
        let half = th / 2;
        let idx = Tensor::arange(th + 1, (Kind::Int64, dev));
        let head = b.agents_mask.to_kind(Kind::Bool).logical_and(&idx.le(half));
        let seen = &b.agents * head.to_kind(Kind::Float).unsqueeze(-1);
        let no_route = b.route_mask.zeros_like().to_kind(Kind::Bool);
        let head_batch = Batch {
            agents: seen,
            agents_mask: head.shallow_clone(),
            route_mask: no_route,
            ..b.map_tensors(|t| t.shallow_clone())
        };
        let parts_in = self.model.encode(&head_batch, train);
        let scene = self.model.fuse(&parts_in, train);
        let tokens = scene.tokens.narrow(1, 1, n);
        let pred = self.sub_head.forward(&tokens).view([bs, n, -1, 2]);
        let tail = b.agents.narrow(2, half + 1, half);
        let tm = b
            .agents_mask
            .narrow(2, half + 1, half)
            .to_kind(Kind::Bool)
            .logical_and(&head.any_dim(-1, true));
        let l = masked_smooth_l1(&pred, &tail, &tm);
        acc.add("sub", l, pc.etr.weight);
    }
}

/// The weighted sum of the task losses and each loss by name.
struct Weighted {
    total: Tensor,
    parts: Vec<(String, Tensor)>,
}

impl Weighted {
    fn add(&mut self, name: &str, loss: Tensor, weight: f64) {
        self.total += &loss * weight;
        self.parts.push((name.into(), loss));
    }
}

/// The route with only its visible points, and the mask.
fn route_masked(b: &Batch, m: TaskMask) -> (Tensor, TaskMask) {
    (&b.route * m.visible.to_kind(Kind::Float).unsqueeze(-1), m)
}

/// The MNR loss: predicted next points against the route's target points.
fn route_loss(b: &Batch, mnr: &RouteTask, pred: &Tensor, m: &TaskMask) -> Tensor {
    let (from, n) = (mnr.input_points as i64, mnr.target_points as i64);
    masked_smooth_l1(
        pred,
        &b.route.narrow(1, from, n),
        &m.target.narrow(1, from, n),
    )
}

/// What the tasks saw and put back, batch-first, in the feature frame except where noted.
#[derive(Default)]
pub struct Recon {
    /// MTR: mask, the agents it applied to [B, N', H, D_n], reconstruction [B, N', H, 2].
    pub mtr: Option<(TaskMask, Tensor, Tensor)>,
    /// MRR: mask, reconstruction [B, M, P, 2].
    pub mrr: Option<(TaskMask, Tensor)>,
    /// MNR: mask over route points, prediction [B, target_points, 2].
    pub mnr: Option<(TaskMask, Tensor)>,
    /// ETR: the pose of history frame T_h/2 [B, 3] (current frame), the predicted tail
    /// [B, T_h/2, 2] in that pose's frame, and the tail's valid mask [B, T_h/2].
    pub etr: Option<(Tensor, Tensor, Tensor)>,
}

impl Task for PretrainTask {
    fn losses(&self, batch: &Batch, train: bool, step: usize) -> Result<Losses> {
        Ok(self.compute(batch, train, step))
    }
}

/// The tasks a config enables, by their loss names (presets are tested against this).
pub fn enabled_tasks(cfg: &Config) -> Vec<&'static str> {
    let pc = &cfg.pretrain;
    let mut v = Vec::new();
    if pc.mtr.enabled {
        v.push("mtr");
        if pc.complementary_future {
            v.push("future");
        }
    }
    if pc.mrr.enabled {
        v.push("mrr");
    }
    if pc.mnr.enabled {
        v.push("mnr");
    }
    match pc.etr.alignment {
        Alignment::Etr => v.push("etr"),
        Alignment::Mnr => v.push("align_mnr"),
        Alignment::None => {}
    }
    if pc.agent_subprediction {
        v.push("sub");
    }
    v
}
