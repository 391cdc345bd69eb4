//! Learning-rate schedule: linear warm-up, then cosine decay. A pure function of the step, so a
//! resumed run needs no schedule state in its checkpoint.

use crate::config::TrainConfig;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    pub lr: f64,
    pub min_lr: f64,
    pub warmup_steps: usize,
    /// Step at which the cosine reaches `min_lr`.
    pub total_steps: usize,
}

impl Schedule {
    /// `total_steps` is `max_steps` when set, else `epochs * batches_per_epoch`.
    pub fn new(cfg: &TrainConfig, batches_per_epoch: usize) -> Schedule {
        Schedule {
            lr: cfg.lr,
            min_lr: cfg.min_lr,
            warmup_steps: cfg.warmup_steps,
            total_steps: total_steps(cfg, batches_per_epoch),
        }
    }

    /// The rate for optimizer step `step` (0-based: the first update uses `at(0)`, which is 0 when
    /// there is a warm-up, as in the usual linear-warm-up schedules).
    pub fn at(&self, step: usize) -> f64 {
        if step < self.warmup_steps {
            return self.lr * step as f64 / self.warmup_steps as f64;
        }
        let span = self.total_steps.saturating_sub(self.warmup_steps);
        if span == 0 {
            return self.min_lr;
        }
        let progress = ((step - self.warmup_steps) as f64 / span as f64).min(1.0);
        self.min_lr
            + (self.lr - self.min_lr) * 0.5 * (1.0 + (std::f64::consts::PI * progress).cos())
    }
}

/// Optimizer steps of a whole run: `max_steps` overrides `epochs` when positive.
pub fn total_steps(cfg: &TrainConfig, batches_per_epoch: usize) -> usize {
    if cfg.max_steps > 0 {
        cfg.max_steps
    } else {
        cfg.epochs * batches_per_epoch
    }
}
