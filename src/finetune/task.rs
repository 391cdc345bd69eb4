//! The fine-tuning task for the training engine: the supervised loss of `model::loss` on every
//! decoder level, on batches perturbed as `finetune.perturb_*` says.

use anyhow::Result;
use tch::nn;

use super::perturbation::perturb;
use crate::config::Config;
use crate::data::Batch;
use crate::model::{finetune_loss_with, LossOptions, PlanModel};
use crate::train::{Losses, Task};

/// The model and the loss `planmae finetune` trains.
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
        let opts = LossOptions {
            prediction_weight: f.prediction_weight,
            smoothing: f.score_smoothing,
            temperature: f.score_temperature,
            jerk_weight: f.jerk_weight,
            risk_weight: f.score_risk_weight,
            top_reg_weight: f.top_reg_weight,
            prob_reg_weight: f.prob_reg_weight,
            plan_score_weight: f.plan_score_weight,
            dt: self.cfg.data.dt,
        };
        let l = finetune_loss_with(&out, b, &opts);
        let mut losses = Losses::new(l.total);
        losses.parts = vec![
            ("plan_reg".into(), l.plan_reg),
            ("plan_cls".into(), l.plan_cls),
            ("plan_cls_last".into(), l.plan_cls_last),
            ("pred_reg".into(), l.pred_reg),
            ("pred_cls".into(), l.pred_cls),
        ];
        // The optional terms, logged when they are on.
        let optional = [
            (f.jerk_weight, "plan_jerk", l.plan_jerk),
            (f.score_risk_weight, "plan_risk", l.plan_risk),
            (f.top_reg_weight, "plan_top_reg", l.plan_top_reg),
            (f.prob_reg_weight, "plan_prob_reg", l.plan_prob_reg),
        ];
        for (w, name, t) in optional {
            if w > 0.0 {
                losses.parts.push((name.into(), t));
            }
        }
        Ok(losses)
    }
}
