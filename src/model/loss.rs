//! The fine-tune loss (paper, "Finetune for Prediction and Planning"): winner-take-all
//! regression plus score classification, equal weights, for the ego and every agent that has a
//! labelled future, summed over all decoder levels (as GameFormer trains every level).
//!
//! - Best mode: smallest ADE over the valid future frames.
//! - Regression: the best mode's per-frame Euclidean distance to the truth, averaged over valid
//!   frames (the paper's L2 distance between trajectories).
//! - Classification: standard cross-entropy of the scores against the best mode. The paper's
//!   formula adds `1 - log p_j` for the other modes, which is neither a loss nor bounded below
//!   (it is a typo for a binary cross-entropy at best); we use categorical cross-entropy, which
//!   is what its text says.
//! - The ego term is averaged over samples with a valid future, the agent term over all valid
//!   agents in the batch and scaled by `finetune.prediction_weight`.
//! - Single-trajectory models (Vanilla IL) have regression only.
//! - `finetune.score_risk_weight` > 0 adds the ego's expected ADE under its own scores,
//!   sum_k p_k ADE_k with the ADEs detached: cross-entropy makes p_k the chance that mode k is
//!   the best, whose argmax is not the plan with the smallest expected error (a mode that is
//!   best 40 % of the time and far off otherwise beats one that is always close); this term
//!   moves the scores' argmax toward the latter, which is what topADE measures. Not in the
//!   paper (see the README's recipe section).
//! - `finetune.top_reg_weight` > 0 adds the ADE of the ego's most probable mode (which mode
//!   that is comes from the detached scores): winner-take-all trains a mode only on the
//!   scenes where it is the best, so the mode the planner is about to drive is never told how
//!   far off it is on the scenes another mode wins. This term tells it on every scene; the
//!   other modes stay winner-take-all and keep their spread. Not in the paper (README).
//! - `finetune.prob_reg_weight` > 0 adds sum_k p_k ADE_k with the scores detached: every ego
//!   mode regresses toward the log in proportion to its probability (the soft form of the
//!   above). The modes draw together, so which one is best becomes a coin flip and the score
//!   loss rises toward chance. Not in the paper (README).
//! - `finetune.jerk_weight` > 0 adds the mean |jerk| (m/s^3, finite differences at the eval's
//!   0.5 s lag) of every ego mode, so whichever plan the scores pick is drivable; not in the
//!   paper (see the README's recipe section).

use tch::{Kind, Tensor};

use super::decoder::ModelOutput;
use crate::data::batch::Batch;

/// Keeps the distance differentiable where a prediction hits the truth exactly (m^2).
const DIST_EPS: f64 = 1e-6;

/// Each part summed over levels; `pred_*` unweighted, `total` applies the prediction weight.
#[derive(Debug)]
pub struct FinetuneLoss {
    pub plan_reg: Tensor,
    pub plan_cls: Tensor,
    /// The last level's part of `plan_cls`: the scores that pick the plan the model drives
    /// (level 0's only weight the futures that level 1 sees). Zero for one mode.
    pub plan_cls_last: Tensor,
    pub pred_reg: Tensor,
    pub pred_cls: Tensor,
    /// Mean |jerk| of the ego modes, summed over levels (unweighted; zero when off).
    pub plan_jerk: Tensor,
    /// The ego's expected ADE under its scores (metres), summed over levels (unweighted).
    pub plan_risk: Tensor,
    /// The ADE of the ego's most probable mode, summed over levels (unweighted; zero when off;
    /// [`WtaTerms::top_reg`]).
    pub plan_top_reg: Tensor,
    /// The ego modes' ADEs weighted by their detached probabilities, summed over levels
    /// (unweighted; zero when off; [`WtaTerms::prob_reg`]).
    pub plan_prob_reg: Tensor,
    pub total: Tensor,
}

/// The knobs of the fine-tune loss (`config::FinetuneConfig` holds them).
#[derive(Debug, Clone, Copy)]
pub struct LossOptions {
    pub prediction_weight: f64,
    /// Label smoothing of the score target ([`wta_terms`]).
    pub smoothing: f64,
    /// Soft score targets' temperature (m, 0 = off; [`wta_terms`]).
    pub temperature: f64,
    pub jerk_weight: f64,
    /// Weight of the ego's expected ADE under its scores ([`WtaTerms::risk`]).
    pub risk_weight: f64,
    /// Weight of the regression of the ego's most probable mode ([`WtaTerms::top_reg`]).
    pub top_reg_weight: f64,
    /// Weight of the ego's probability-weighted regression ([`WtaTerms::prob_reg`]).
    pub prob_reg_weight: f64,
    /// Weight of the ego's score cross-entropy (1 = the paper).
    pub plan_score_weight: f64,
    /// Seconds between future frames.
    pub dt: f64,
}

impl LossOptions {
    pub fn plain(prediction_weight: f64) -> Self {
        Self {
            prediction_weight,
            smoothing: 0.0,
            temperature: 0.0,
            jerk_weight: 0.0,
            risk_weight: 0.0,
            top_reg_weight: 0.0,
            prob_reg_weight: 0.0,
            plan_score_weight: 1.0,
            dt: 0.1,
        }
    }
}

/// Frames of the comfort finite differences for a frame time `dt`: 0.5 s (the eval's comfort
/// metrics and the jerk term share it).
pub fn comfort_lag(dt: f64) -> i64 {
    ((0.5 / dt).round() as i64).max(1)
}

/// Velocity, acceleration and jerk of paths that start at the origin, by differences over
/// `lag` frames (capped at a third of the path): (the lag used, v, a, j), each a further `h`
/// frames shorter. paths: [.., T, 2] -> [.., T+1-h, 2], [.., T+1-2h, 2], [.., T+1-3h, 2]
pub fn lagged_derivatives(paths: &Tensor, dt: f64, lag: i64) -> (i64, Tensor, Tensor, Tensor) {
    let t = paths.size()[paths.dim() - 2];
    let p = Tensor::cat(&[&paths.narrow(-2, 0, 1).zeros_like(), paths], -2); // [.., T+1, 2]
    let h = lag.min(t / 3).max(1);
    let diff = |x: &Tensor| {
        let n = x.size()[x.dim() - 2];
        (x.narrow(-2, h, n - h) - x.narrow(-2, 0, n - h)) / (h as f64 * dt)
    };
    let v = diff(&p);
    let a = diff(&v);
    let j = diff(&a);
    (h, v, a, j)
}

/// Mean |jerk| along each path ([`lagged_derivatives`]). paths: [.., T, 2] -> [..]
pub fn mean_abs_jerk(paths: &Tensor, dt: f64, lag: i64) -> Tensor {
    let (_, _, _, j) = lagged_derivatives(paths, dt, lag);
    (j.square().sum_dim_intlist(-1, false, Kind::Float) + DIST_EPS)
        .sqrt()
        .mean_dim(-1, false, Kind::Float)
}

/// Winner-take-all terms per actor, each [..].
#[derive(Debug)]
pub struct WtaTerms {
    /// The best mode's ADE (metres).
    pub reg: Tensor,
    /// Cross-entropy of the scores against the best mode.
    pub cls: Tensor,
    /// The actor has at least one labelled future frame.
    pub valid: Tensor,
    /// [.., m] every mode's ADE and the scores' log-softmax, for [`WtaTerms::risk`].
    ade: Tensor,
    logp: Tensor,
}

impl WtaTerms {
    /// Expected ADE under the scores' softmax, the ADEs detached: only the scores learn from
    /// it. Computed on demand: most losses do not use it.
    pub fn risk(&self) -> Tensor {
        expected(&self.logp.exp(), &self.ade.detach())
    }

    /// The ADE of the mode with the highest score; the choice is not differentiable, so only
    /// that mode's path learns from it.
    pub fn top_reg(&self) -> Tensor {
        let top = self.logp.argmax(-1, true);
        self.ade.gather(-1, &top, false).squeeze_dim(-1)
    }

    /// Every mode's ADE weighted by the scores' softmax, the scores detached: only the paths
    /// learn from it, each as much as the model believes in it.
    pub fn prob_reg(&self) -> Tensor {
        expected(&self.logp.detach().exp(), &self.ade)
    }
}

/// An optional per-actor term of the ego's [`WtaTerms`], [..].
type EgoTerm = fn(&WtaTerms) -> Tensor;

/// sum_k p_k x_k over the modes. p, x: [.., m] -> [..]
fn expected(p: &Tensor, x: &Tensor) -> Tensor {
    (p * x).sum_dim_intlist(-1, false, Kind::Float)
}

/// [`WtaTerms`] of `traj` against `truth`. `smoothing` is the label smoothing of the
/// classification target; `temperature` > 0 (metres) replaces the one-hot target by the
/// softmax of -ADE / temperature over the modes (detached).
// traj: [.., m, F, 2], scores: [.., m], truth: [.., F, >=2], mask: [.., F]
pub fn wta_terms(
    traj: &Tensor,
    scores: &Tensor,
    truth: &Tensor,
    mask: &Tensor,
    smoothing: f64,
    temperature: f64,
) -> WtaTerms {
    let gt = truth.narrow(-1, 0, 2).unsqueeze(-3);
    let dist = ((traj - gt).square().sum_dim_intlist(-1, false, Kind::Float) + DIST_EPS).sqrt();
    let valid_frame = mask.unsqueeze(-2).expand_as(&dist);
    let count = mask
        .to_kind(Kind::Float)
        .sum_dim_intlist(-1, false, Kind::Float);
    let ade = dist
        .where_self(&valid_frame, &dist.zeros_like())
        .sum_dim_intlist(-1, false, Kind::Float)
        / count.clamp_min(1.0).unsqueeze(-1);
    let best = ade.argmin(-1, true);
    let reg = ade.gather(-1, &best, false).squeeze_dim(-1);
    let logp = scores.log_softmax(-1, Kind::Float);
    let nll = if temperature > 0.0 {
        let q = (-ade.detach() / temperature).softmax(-1, Kind::Float);
        -(q * &logp).sum_dim_intlist(-1, false, Kind::Float)
    } else {
        -logp.gather(-1, &best, false).squeeze_dim(-1)
    };
    let cls = if smoothing > 0.0 {
        nll * (1.0 - smoothing) - logp.mean_dim(-1, false, Kind::Float) * smoothing
    } else {
        nll
    };
    WtaTerms {
        reg,
        cls,
        valid: count.gt(0.0),
        ade,
        logp,
    }
}

/// The denominator of [`masked_mean`] over `valid` (the global batch's in a distributed step:
/// one all-reduce, so it is computed once a loss, not once a term).
fn denominator(valid: &Tensor) -> Tensor {
    crate::train::dist::mean_denominator(&valid.to_kind(Kind::Float).sum(Kind::Float))
}

fn masked_mean(x: &Tensor, valid: &Tensor, n: &Tensor) -> Tensor {
    x.where_self(valid, &x.zeros_like()).sum(Kind::Float) / n
}

pub fn finetune_loss(out: &ModelOutput, batch: &Batch, prediction_weight: f64) -> FinetuneLoss {
    finetune_loss_with(out, batch, &LossOptions::plain(prediction_weight))
}

/// [`finetune_loss`] with every knob of [`LossOptions`].
pub fn finetune_loss_with(out: &ModelOutput, batch: &Batch, o: &LossOptions) -> FinetuneLoss {
    let (smoothing, temperature) = (o.smoothing, o.temperature);
    let (mut plan_reg, mut plan_cls, mut pred_reg, mut pred_cls) = (vec![], vec![], vec![], vec![]);
    let mut plan_jerk = vec![];
    // The optional ego terms of the scored levels: risk, top_reg, prob_reg (each off at 0).
    let optional: [(f64, EgoTerm); 3] = [
        (o.risk_weight, WtaTerms::risk),
        (o.top_reg_weight, WtaTerms::top_reg),
        (o.prob_reg_weight, WtaTerms::prob_reg),
    ];
    let mut optional_terms: [Vec<Tensor>; 3] = Default::default();
    // Which actors have a future depends on the batch alone: the same at every level.
    let (mut plan_n, mut pred_n): (Option<Tensor>, Option<Tensor>) = (None, None);
    for level in &out.levels {
        if o.jerk_weight > 0.0 {
            let lag = comfort_lag(o.dt);
            plan_jerk.push(mean_abs_jerk(&level.ego_traj, o.dt, lag).mean(Kind::Float));
        }
        let ego = wta_terms(
            &level.ego_traj,
            &level.ego_scores,
            &batch.ego_future,
            &batch.ego_future_mask,
            smoothing,
            temperature,
        );
        let n = plan_n.get_or_insert_with(|| denominator(&ego.valid));
        plan_reg.push(masked_mean(&ego.reg, &ego.valid, n));
        if level.ego_traj.size()[1] > 1 {
            plan_cls.push(masked_mean(&ego.cls, &ego.valid, n));
            for ((w, term), acc) in optional.iter().zip(optional_terms.iter_mut()) {
                if *w > 0.0 {
                    acc.push(masked_mean(&term(&ego), &ego.valid, n));
                }
            }
        }
        if level.agents_traj.size()[2] > 0 {
            let agents = wta_terms(
                &level.agents_traj,
                &level.agents_scores,
                &batch.agents_future,
                &batch.agents_future_mask,
                smoothing,
                temperature,
            );
            let n = pred_n.get_or_insert_with(|| denominator(&agents.valid));
            pred_reg.push(masked_mean(&agents.reg, &agents.valid, n));
            pred_cls.push(masked_mean(&agents.cls, &agents.valid, n));
        }
    }
    let device = batch.ego_state.device();
    let plan_cls_last = plan_cls.last().map_or_else(
        || Tensor::zeros([], (Kind::Float, device)),
        Tensor::shallow_clone,
    );
    let sum = |terms: Vec<Tensor>| {
        terms
            .into_iter()
            .fold(Tensor::zeros([], (Kind::Float, device)), |acc, t| acc + t)
    };
    let (plan_reg, plan_cls, pred_reg, pred_cls, plan_jerk) = (
        sum(plan_reg),
        sum(plan_cls),
        sum(pred_reg),
        sum(pred_cls),
        sum(plan_jerk),
    );
    let [plan_risk, plan_top_reg, plan_prob_reg] = optional_terms.map(sum);
    let mut total = &plan_reg
        + &plan_cls * o.plan_score_weight
        + (&pred_reg + &pred_cls) * o.prediction_weight
        + &plan_jerk * o.jerk_weight;
    for ((w, _), t) in optional
        .iter()
        .zip([&plan_risk, &plan_top_reg, &plan_prob_reg])
    {
        total += t * *w;
    }
    FinetuneLoss {
        plan_reg,
        plan_cls,
        plan_cls_last,
        pred_reg,
        pred_cls,
        plan_jerk,
        plan_risk,
        plan_top_reg,
        plan_prob_reg,
        total,
    }
}
