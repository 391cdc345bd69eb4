//! Open-loop metrics of the paper's "Metrics" paragraph, as tensor functions plus an accumulator.
//!
//! Planning: the *best* mode is the one with the smallest ADE against the logged future (over
//! valid frames up to the horizon); minADE and minFDE are the ADE and FDE of that one mode (the
//! paper's definition; PlanTF instead takes each minimum separately). topADE and topFDE are those
//! of the driven mode. Prediction: the same best-mode ADE/FDE per agent, averaged over
//! agents with a valid future. FDE is the error at the last valid frame up to the horizon.
//!
//! Which mode is "top", the one the planner drives, is its [`Selection`]: by default the mode of
//! least expected error under the model's own probabilities (not in the paper), or the paper's
//! highest score.

use tch::{Kind, Tensor};

/// Per-sample errors of a set of modes against a target.
#[derive(Debug)]
pub struct ModeErrors {
    /// [..] ADE and FDE of the best (smallest-ADE) mode.
    pub min_ade: Tensor,
    pub min_fde: Tensor,
    /// [..] ADE and FDE of the mode the planner drives (`top`).
    pub top_ade: Tensor,
    pub top_fde: Tensor,
    /// [..] index of the best mode.
    pub best: Tensor,
    /// [.., m] ADE and FDE of every mode, for the errors of another pick ([`ModeErrors::at`]).
    pub ade: Tensor,
    pub fde: Tensor,
    /// [..] true where the target has at least one valid frame up to the horizon.
    pub valid: Tensor,
}

/// How a planner picks the one plan it drives out of its m modes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Selection {
    /// The highest-scoring mode (the paper's topADE).
    Score,
    /// The minimum Bayes risk mode: the smallest expected ADE to the other modes, weighted by
    /// the model's probabilities. When the scores are nearly flat (the worst top plans of the
    /// demo score 0.19-0.24 each) this is the plan closest to all plausible ones instead of a
    /// coin flip between outliers; with one confident mode it is that mode. The default: it
    /// drove 8-9 % closer to the logs than the highest score after 1600 steps on the `cpu`
    /// reproduction's data (README "Choosing the plan").
    #[default]
    Risk,
}

impl Selection {
    pub fn name(self) -> &'static str {
        match self {
            Selection::Score => "score",
            Selection::Risk => "risk",
        }
    }
}

/// The index of the mode a planner drives. traj: [.., m, T, 2], scores: [.., m] logits -> [..]
pub fn select_mode(traj: &Tensor, scores: &Tensor, sel: Selection) -> Tensor {
    match sel {
        Selection::Score => scores.argmax(-1, false),
        Selection::Risk => {
            let xy = traj.narrow(-1, 0, 2);
            // p: [.., m]; pair: [.., m, m], the ADE between every two modes over the horizon.
            let p = scores.softmax(-1, Kind::Float);
            let pair = (xy.unsqueeze(-3) - xy.unsqueeze(-4))
                .square()
                .sum_dim_intlist(-1, false, Kind::Float)
                .sqrt()
                .mean_dim(-1, false, Kind::Float);
            (pair * p.unsqueeze(-2))
                .sum_dim_intlist(-1, false, Kind::Float)
                .argmin(-1, false)
        }
    }
}

/// Errors of `traj` [.., m, T, 2] against `gt` [.., T, >=2] with `mask` [.., T], over the first
/// `horizon` frames; `top` [..] is the index of the mode the planner drives ([`select_mode`]).
pub fn mode_errors(
    traj: &Tensor,
    top: &Tensor,
    gt: &Tensor,
    mask: &Tensor,
    horizon: i64,
) -> ModeErrors {
    let traj = traj.narrow(-2, 0, horizon);
    let gt = gt.narrow(-2, 0, horizon).narrow(-1, 0, 2);
    let mask = mask.narrow(-1, 0, horizon).to_kind(Kind::Float);
    // [.., m, T] distances
    let d = (traj - gt.unsqueeze(-3))
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .sqrt();
    let m = mask.unsqueeze(-2);
    let n_valid = mask.sum_dim_intlist(-1, false, Kind::Float); // [..]
    let ade =
        (&d * &m).sum_dim_intlist(-1, false, Kind::Float) / n_valid.clamp_min(1.0).unsqueeze(-1);
    // Last valid frame: the largest index whose mask is set.
    let idx = Tensor::arange(horizon, (Kind::Float, mask.device()));
    let last = (&mask * (&idx + 1.0)).argmax(-1, true); // [.., 1]
    let fde = d
        .gather(
            -1,
            &last.unsqueeze(-2).expand_as(&d.narrow(-1, 0, 1)),
            false,
        )
        .squeeze_dim(-1); // [.., m]
    let best = ade.argmin(-1, true);
    let top = top.unsqueeze(-1);
    ModeErrors {
        min_ade: ade.gather(-1, &best, false).squeeze_dim(-1),
        min_fde: fde.gather(-1, &best, false).squeeze_dim(-1),
        top_ade: ade.gather(-1, &top, false).squeeze_dim(-1),
        top_fde: fde.gather(-1, &top, false).squeeze_dim(-1),
        best: best.squeeze_dim(-1),
        valid: n_valid.gt(0.0),
        ade,
        fde,
    }
}

impl ModeErrors {
    /// (ADE, FDE) [..] of the modes `idx` [..].
    pub fn at(&self, idx: &Tensor) -> (Tensor, Tensor) {
        let i = idx.unsqueeze(-1);
        (
            self.ade.gather(-1, &i, false).squeeze_dim(-1),
            self.fde.gather(-1, &i, false).squeeze_dim(-1),
        )
    }
}

/// Comfort of paths: per path, the mean absolute jerk and the largest absolute lateral
/// acceleration, from finite differences over `lag` frames (0.5 s at 10 Hz in `eval`: logged
/// positions are rounded to centimetres, and third differences over single frames would
/// measure that rounding, ~20 m/s^3, instead of the driving; a point-to-point zig-zag still
/// shows). The current position, the origin, comes first. A difference counts only where every
/// position it needs is valid; lateral acceleration only above [`LAT_ACC_MIN_SPEED`].
#[derive(Debug)]
pub struct Smoothness {
    /// [B] mean |jerk| (m/s^3).
    pub jerk: Tensor,
    /// [B] max |a_lat| (m/s^2).
    pub max_lat_acc: Tensor,
    /// [B] true where the path has at least one jerk frame.
    pub valid: Tensor,
}

/// Speed (m/s) above which lateral acceleration is measured.
pub const LAT_ACC_MIN_SPEED: f64 = 1.0;

pub use crate::model::loss::comfort_lag;

// path: [B, T, >=2] in the ego frame (origin = current position), mask: [B, T]
pub fn smoothness(path: &Tensor, mask: &Tensor, dt: f64, lag: i64) -> Smoothness {
    let xy = path.narrow(-1, 0, 2);
    let (h, v, a, j) = crate::model::loss::lagged_derivatives(&xy, dt, lag);
    let m = Tensor::cat(
        &[&mask.narrow(1, 0, 1).ones_like(), &mask.to_kind(Kind::Bool)],
        1,
    ); // [B, T+1]
    let both = |x: &Tensor| {
        let n = x.size()[1];
        x.narrow(1, h, n - h).logical_and(&x.narrow(1, 0, n - h))
    };
    let ma = both(&both(&m));
    let mj = both(&ma).to_kind(Kind::Float);
    let jn = j.square().sum_dim_intlist(-1, false, Kind::Float).sqrt();
    let nj = mj.sum_dim_intlist(-1, false, Kind::Float);
    let jerk = (&jn * &mj).sum_dim_intlist(-1, false, Kind::Float) / nj.clamp_min(1.0);
    // Lateral acceleration at the frames of `a`: the mean velocity across it, cross a.
    let n = v.size()[1];
    let vm = (v.narrow(1, h, n - h) + v.narrow(1, 0, n - h)) * 0.5;
    let speed = vm.square().sum_dim_intlist(-1, false, Kind::Float).sqrt();
    let cross = vm.select(-1, 0) * a.select(-1, 1) - vm.select(-1, 1) * a.select(-1, 0);
    let lat = (cross / speed.clamp_min(1e-6)).abs();
    let ok = ma.logical_and(&speed.gt(LAT_ACC_MIN_SPEED));
    let max_lat_acc = lat.where_self(&ok, &lat.zeros_like()).amax(-1, false);
    Smoothness {
        jerk,
        max_lat_acc,
        valid: nj.gt(0.0),
    }
}

/// Sums of a metric over the samples seen, reduced on the tensors' device each batch.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct Mean {
    pub sum: f64,
    pub count: f64,
}

impl Mean {
    /// Adds the entries of `x` where `valid` is true.
    pub fn add(&mut self, x: &Tensor, valid: &Tensor) {
        let v = valid.to_kind(Kind::Double);
        self.sum += (x.to_kind(Kind::Double) * &v)
            .sum(Kind::Double)
            .double_value(&[]);
        self.count += v.sum(Kind::Double).double_value(&[]);
    }
    pub fn value(&self) -> f64 {
        if self.count > 0.0 {
            self.sum / self.count
        } else {
            f64::NAN
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(v: &[f32], shape: &[i64]) -> Tensor {
        Tensor::from_slice(v).reshape(shape)
    }

    #[test]
    fn smoothness_of_hand_made_paths() {
        // x = t^3 / 6 at dt = 1 (origin at t = 0): jerk is exactly 1 everywhere; a straight
        // line has no lateral acceleration.
        let xs: Vec<f32> = (1..=6)
            .flat_map(|k| [(k * k * k) as f32 / 6.0, 0.0])
            .collect();
        let path = t(&xs, &[1, 6, 2]);
        let mask = Tensor::ones([1, 6], (Kind::Bool, tch::Device::Cpu));
        for lag in [1, 2] {
            let s = smoothness(&path, &mask, 1.0, lag);
            assert!((s.jerk.double_value(&[0]) - 1.0).abs() < 1e-4, "lag {lag}");
        }
        let s = smoothness(&path, &mask, 1.0, 1);
        assert!(s.max_lat_acc.double_value(&[0]).abs() < 1e-6);
        // A circle of radius 10 at 5 m/s (dt = 0.1): a_lat = v^2 / r = 2.5 m/s^2.
        let (r, v, dt) = (10.0f64, 5.0f64, 0.1f64);
        let pts: Vec<f32> = (1..=20)
            .flat_map(|k| {
                let a = v * dt * k as f64 / r;
                [(r * a.sin()) as f32, (r - r * a.cos()) as f32]
            })
            .collect();
        let every = Tensor::ones([1, 20], (Kind::Bool, tch::Device::Cpu));
        let s = smoothness(&t(&pts, &[1, 20, 2]), &every, dt, 1);
        assert!(
            (s.max_lat_acc.double_value(&[0]) - 2.5).abs() < 0.05,
            "{s:?}"
        );
        let s = smoothness(&t(&pts, &[1, 20, 2]), &every, dt, comfort_lag(dt));
        assert!(
            (s.max_lat_acc.double_value(&[0]) - 2.5).abs() < 0.1,
            "{s:?}"
        );
        // A zig-zag of +-0.5 m: large jerk. A masked frame drops the jerk frames that need it.
        let zz: Vec<f32> = (1..=6)
            .flat_map(|k| [k as f32, if k % 2 == 0 { 0.5 } else { -0.5 }])
            .collect();
        let s = smoothness(&t(&zz, &[1, 6, 2]), &mask, 1.0, 1);
        assert!(s.jerk.double_value(&[0]) > 2.0);
        let none = t(&[1., 0., 0., 0., 0., 0.], &[1, 6]).to_kind(Kind::Bool);
        let s = smoothness(&path, &none, 1.0, 1);
        assert_eq!(s.valid.int64_value(&[0]), 0);
    }

    #[test]
    fn best_mode_versus_top_mode() {
        // Ground truth: x = 1, 2, 3, 4 along y = 0. Mode 0 is 1 m off laterally everywhere
        // (ADE 1, FDE 1); mode 1 is exact but 3.6 m off at the end (ADE 0.9, FDE 3.6).
        let gt = t(
            &[1., 0., 0., 2., 0., 0., 3., 0., 0., 4., 0., 0.],
            &[1, 4, 3],
        );
        let mask = Tensor::ones([1, 4], (Kind::Bool, tch::Device::Cpu));
        let m0 = [1., 1., 2., 1., 3., 1., 4., 1.];
        let m1 = [1., 0., 2., 0., 3., 0., 4., 3.6];
        let traj = t(&[m0, m1].concat(), &[1, 2, 4, 2]);
        let scores = t(&[5.0, 0.0], &[1, 2]); // the model prefers mode 0
        let top = select_mode(&traj, &scores, Selection::Score);
        assert_eq!(top.int64_value(&[0]), 0);
        let e = mode_errors(&traj, &top, &gt, &mask, 4);
        assert_eq!(e.best.int64_value(&[0]), 1);
        assert!((e.min_ade.double_value(&[0]) - 0.9).abs() < 1e-6);
        assert!(
            (e.min_fde.double_value(&[0]) - 3.6).abs() < 1e-6,
            "FDE of the best-ADE mode, not the min FDE"
        );
        assert!((e.top_ade.double_value(&[0]) - 1.0).abs() < 1e-6);
        assert!((e.top_fde.double_value(&[0]) - 1.0).abs() < 1e-6);
        // Any other pick's errors come from the same per-mode table.
        let (ade1, fde1) = e.at(&Tensor::from_slice(&[1i64]));
        assert!((ade1.double_value(&[0]) - 0.9).abs() < 1e-6);
        assert!((fde1.double_value(&[0]) - 3.6).abs() < 1e-6);
        // A shorter horizon changes the best mode: over 3 frames mode 1 is perfect.
        let e3 = mode_errors(&traj, &top, &gt, &mask, 3);
        assert!(e3.min_ade.double_value(&[0]).abs() < 1e-6);
    }

    #[test]
    fn masked_frames_are_ignored() {
        // The last frame is invalid: its large error must not count, and FDE is at frame 2.
        let gt = t(
            &[1., 0., 0., 2., 0., 0., 3., 0., 0., 99., 99., 0.],
            &[1, 4, 3],
        );
        let mask = t(&[1., 1., 1., 0.], &[1, 4]).to_kind(Kind::Bool);
        let traj = t(&[1., 0.5, 2., 0.5, 3., 0.5, 0., 0.], &[1, 1, 4, 2]);
        let e = mode_errors(&traj, &Tensor::from_slice(&[0i64]), &gt, &mask, 4);
        assert!((e.min_ade.double_value(&[0]) - 0.5).abs() < 1e-6);
        assert!((e.min_fde.double_value(&[0]) - 0.5).abs() < 1e-6);
        // No valid frame at all: not valid, and excluded from a Mean.
        let none = Tensor::zeros([1, 4], (Kind::Bool, tch::Device::Cpu));
        let e = mode_errors(&traj, &Tensor::from_slice(&[0i64]), &gt, &none, 4);
        assert_eq!(e.valid.int64_value(&[0]), 0);
        let mut mean = Mean::default();
        mean.add(&e.min_ade, &e.valid);
        assert!(mean.value().is_nan());
    }

    #[test]
    fn agents_have_their_own_best_mode() {
        // [B=1, N=2, m=2, T=2]: agent 0 best is mode 0, agent 1 best is mode 1.
        let gt = t(
            &[0., 0., 0., 1., 0., 0., 5., 5., 0., 6., 5., 0.],
            &[1, 2, 2, 3],
        );
        let mask = Tensor::ones([1, 2, 2], (Kind::Bool, tch::Device::Cpu));
        let traj = t(
            &[
                0., 0., 1., 0., 9., 9., 9., 9., 0., 0., 0., 0., 5., 5., 6., 5.,
            ],
            &[1, 2, 2, 2, 2],
        );
        let e = mode_errors(
            &traj,
            &Tensor::zeros([1, 2], (Kind::Int64, tch::Device::Cpu)),
            &gt,
            &mask,
            2,
        );
        assert_eq!(
            Vec::<i64>::try_from(e.best.flatten(0, -1)).unwrap(),
            vec![0, 1]
        );
        assert!(e.min_ade.abs().max().double_value(&[]) < 1e-6);
    }

    #[test]
    fn risk_selection_takes_the_mode_nearest_the_probable_ones() {
        // Three straight paths along x at lateral offsets 0, 1 and 5 m (T = 2). Pairwise ADEs:
        // d(0,1) = 1, d(0,2) = 5, d(1,2) = 4.
        let path = |y: f32| [1., y, 2., y];
        let traj = t(&[path(0.), path(1.), path(5.)].concat(), &[1, 3, 2, 2]);
        // Scores 0.30 / 0.30 / 0.40: argmax takes the outlier at 5 m; the expected distances are
        // 0.3 + 2.0 = 2.3, 0.3 + 1.6 = 1.9 and 1.5 + 1.2 = 2.7, so risk takes the middle path.
        let scores = t(&[0.3f32.ln(), 0.3f32.ln(), 0.4f32.ln()], &[1, 3]);
        assert_eq!(
            select_mode(&traj, &scores, Selection::Score).int64_value(&[0]),
            2
        );
        assert_eq!(
            select_mode(&traj, &scores, Selection::Risk).int64_value(&[0]),
            1
        );
        // A confident model: risk agrees with the score.
        let sure = t(&[0.0, 0.0, 8.0], &[1, 3]);
        assert_eq!(
            select_mode(&traj, &sure, Selection::Risk).int64_value(&[0]),
            2
        );
        // Batched leading dims ([B, N, m] as for agents) keep their shape.
        let many = traj.unsqueeze(0).expand([2, 1, 3, 2, 2], false);
        let idx = select_mode(
            &many,
            &scores.unsqueeze(0).expand([2, 1, 3], false),
            Selection::Risk,
        );
        assert_eq!(idx.size(), vec![2, 1]);
    }
}
