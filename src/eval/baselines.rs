//! Kinematic baselines as planners: each turns a batch into the same [`ModelOutput`] a model
//! gives (one mode, one level, zero scores), so `eval` measures and draws them exactly like a
//! model. A learned number means nothing without these beside it.
//!
//! - `constant-velocity`: every actor keeps its current velocity vector.
//! - `constant-acceleration`: ... and its current acceleration, stopping rather than reversing.
//! - `route-following`: the ego keeps its current speed along the packed navigation route; an
//!   agent keeps its speed along the lane piece it is on (nearest centreline within
//!   [`LANE_MATCH_RADIUS`] whose direction agrees within [`LANE_MATCH_DEG`]), straight on past
//!   the piece's end, and falls back to constant velocity where no lane matches.

use anyhow::{bail, Result};
use tch::{Kind, Tensor};

use crate::data::batch::Batch;
use crate::model::kinematic::{
    constant_acceleration, constant_velocity, ego_along_route, follow_path, future_times,
    ActorStates, PATH_BLEND,
};
use crate::model::{LevelOutput, ModelOutput};

/// An agent matches a lane piece whose centreline passes within this many metres ...
pub const LANE_MATCH_RADIUS: f64 = 2.5;
/// ... in a direction within this many degrees of the agent's motion.
pub const LANE_MATCH_DEG: f64 = 45.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Baseline {
    ConstantVelocity,
    ConstantAcceleration,
    RouteFollowing,
}

impl Baseline {
    pub const ALL: [Baseline; 3] = [
        Baseline::ConstantVelocity,
        Baseline::ConstantAcceleration,
        Baseline::RouteFollowing,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Baseline::ConstantVelocity => "constant-velocity",
            Baseline::ConstantAcceleration => "constant-acceleration",
            Baseline::RouteFollowing => "route-following",
        }
    }

    pub fn parse(name: &str) -> Result<Self> {
        match Self::ALL.iter().find(|b| b.name() == name) {
            Some(b) => Ok(*b),
            None => bail!(
                "unknown baseline `{name}`; expected one of: {}",
                Self::ALL.map(|b| b.name()).join(", ")
            ),
        }
    }

    /// Trajectories of the ego and all agents over `future` frames of `dt` seconds.
    pub fn predict(self, b: &Batch, future: i64, dt: f64) -> ModelOutput {
        let s = ActorStates::from_batch(b);
        let traj = match self {
            Baseline::ConstantVelocity => constant_velocity(&s, future, dt),
            Baseline::ConstantAcceleration => constant_acceleration(&s, future, dt),
            Baseline::RouteFollowing => {
                let cv = constant_velocity(&s, future, dt);
                let ego = ego_along_route(b, &s, future, dt);
                let n = s.position.size()[1] - 1;
                let agents = agents_along_lanes(b, &s.narrow(1, n), &cv.narrow(1, 1, n), dt);
                Tensor::cat(&[ego.unsqueeze(1), agents], 1)
            }
        };
        let (bs, a) = (traj.size()[0], traj.size()[1]);
        let scores = Tensor::zeros([bs, a, 1], (Kind::Float, traj.device()));
        let traj = traj.unsqueeze(2); // [B, A, 1, T, 2]
        ModelOutput {
            levels: vec![LevelOutput {
                ego_traj: traj.select(1, 0),
                ego_scores: scores.select(1, 0),
                agents_traj: traj.narrow(1, 1, a - 1),
                agents_scores: scores.narrow(1, 1, a - 1),
            }],
        }
    }
}

/// Agents at their current speed along the lane piece each is on; `fallback` [B, N, T, 2]
/// (constant velocity) where none matches. -> [B, N, T, 2]
fn agents_along_lanes(b: &Batch, s: &ActorStates, fallback: &Tensor, dt: f64) -> Tensor {
    let (bs, n, t) = (fallback.size()[0], fallback.size()[1], fallback.size()[2]);
    let (m, p) = (b.map.size()[1], b.map.size()[2]);
    let pts = b.map.narrow(-1, 0, 2); // [B, M, P, 2]
    let a = pts.narrow(2, 0, p - 1).unsqueeze(1); // [B, 1, M, S, 2]
    let seg = (pts.narrow(2, 1, p - 1) - pts.narrow(2, 0, p - 1)).unsqueeze(1);
    let seg_valid = b
        .map_mask
        .narrow(2, 0, p - 1)
        .logical_and(&b.map_mask.narrow(2, 1, p - 1))
        .unsqueeze(1); // [B, 1, M, S]
    let q = s.position.reshape([bs, n, 1, 1, 2]);
    let speed = s
        .velocity
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .sqrt(); // [B, N]
    let dir = (&s.velocity / speed.clamp_min(1e-6).unsqueeze(-1)).reshape([bs, n, 1, 1, 2]);
    let len = seg.square().sum_dim_intlist(-1, false, Kind::Float).sqrt();
    let rel = &q - &a;
    let u = ((&rel * &seg).sum_dim_intlist(-1, false, Kind::Float) / len.square().clamp_min(1e-9))
        .clamp(0.0, 1.0);
    let d2 = (rel - &seg * u.unsqueeze(-1))
        .square()
        .sum_dim_intlist(-1, false, Kind::Float); // [B, N, M, S]
    let agree = ((&seg * &dir).sum_dim_intlist(-1, false, Kind::Float) / len.clamp_min(1e-6))
        .ge(LANE_MATCH_DEG.to_radians().cos());
    let ok = seg_valid
        .logical_and(&agree)
        .logical_and(&d2.le(LANE_MATCH_RADIUS * LANE_MATCH_RADIUS));
    let cost = d2
        .masked_fill(&ok.logical_not(), f64::INFINITY)
        .reshape([bs, n, -1]);
    let best = cost.argmin(-1, false); // [B, N]
    let matched = ok
        .reshape([bs, n, -1])
        .any_dim(-1, false)
        .logical_and(&speed.gt(crate::model::kinematic::STANDING_SPEED));
    let piece = best.divide_scalar_mode(p - 1, "floor"); // [B, N]
    let gather_piece = |x: &Tensor, c: i64| {
        let idx = piece.reshape([bs, n, 1, 1]).expand([bs, n, p, c], false);
        x.unsqueeze(1)
            .expand([bs, n, m, p, c], false)
            .gather(2, &idx.unsqueeze(2), false)
            .squeeze_dim(2)
    };
    let lane_pts = gather_piece(&pts, 2); // [B, N, P, 2]
    let lane_mask = gather_piece(&b.map_mask.unsqueeze(-1), 1).squeeze_dim(-1);
    let times = future_times(t, dt, speed.device());
    let dist = speed.unsqueeze(-1) * times.reshape([1, 1, t]);
    let along = follow_path(
        &lane_pts.reshape([bs * n, p, 2]),
        &lane_mask.reshape([bs * n, p]),
        &s.position.reshape([bs * n, 2]),
        &dist.reshape([bs * n, t]),
        PATH_BLEND,
    )
    .reshape([bs, n, t, 2]);
    along.where_self(&matched.reshape([bs, n, 1, 1]), fallback)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    /// One ego at 10 m/s on a route that runs 30 m along x and then turns up y; one agent at
    /// (10, 4) driving +x at 5 m/s, braking at 1 m/s^2, 0.5 m beside a lane along y = 3.5.
    fn scene() -> Batch {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut cfg = Config::load(&root.join("configs/test-tiny.json"), &[]).unwrap();
        cfg.data.future = 50;
        let mut b = Batch::random(&cfg.data, 1, 0, tch::Device::Cpu);
        let set = |t: &Tensor, idx: &[i64], v: f64| {
            let _ = t.get(idx[0]).get(idx[1]).get(idx[2]).fill_(v);
        };
        b.ego_state = b.ego_state.zeros_like();
        let _ = b.ego_state.get(0).get(3).fill_(10.0);
        b.agents = b.agents.zeros_like();
        b.agents_mask = b.agents_mask.zeros_like();
        let h = b.agents.size()[2];
        let _ = b.agents_mask.get(0).get(0).fill_(1);
        for (col, v) in [(0, 10.0), (1, 4.0), (2, 1.0), (4, 5.0), (6, -1.0)] {
            let _ = b.agents.get(0).get(0).get(h - 1).get(col).fill_(v);
        }
        b.route = b.route.zeros_like();
        b.route_mask = b.route_mask.zeros_like();
        let pts: Vec<(f64, f64)> = (0..=15)
            .map(|i| (2.0 * i as f64, 0.0))
            .chain((1..=13).map(|i| (30.0, 2.0 * i as f64)))
            .collect();
        for (i, (x, y)) in pts.iter().enumerate() {
            set(&b.route, &[0, i as i64, 0], *x);
            set(&b.route, &[0, i as i64, 1], *y);
            let _ = b.route_mask.get(0).get(i as i64).fill_(1);
        }
        b.map = b.map.zeros_like();
        b.map_mask = b.map_mask.zeros_like();
        let p = b.map.size()[2];
        for k in 0..p {
            let pt = b.map.get(0).get(0).get(k);
            let _ = pt.get(0).fill_(k as f64);
            let _ = pt.get(1).fill_(3.5);
            let _ = pt.get(2).fill_(1.0);
            let _ = b.map_mask.get(0).get(0).get(k).fill_(1);
        }
        b
    }

    fn at(t: &Tensor, frame: i64) -> (f64, f64) {
        (t.double_value(&[frame, 0]), t.double_value(&[frame, 1]))
    }

    fn near(got: (f64, f64), want: (f64, f64)) {
        assert!(
            (got.0 - want.0).abs() < 1e-3 && (got.1 - want.1).abs() < 1e-3,
            "{got:?} vs {want:?}"
        );
    }

    #[test]
    fn baselines_match_hand_computed_trajectories() {
        let b = scene();
        let out = |k: Baseline| {
            let o = k.predict(&b, 50, 0.1);
            let l = o.last();
            assert_eq!(l.ego_traj.size(), [1, 1, 50, 2]);
            assert_eq!(l.agents_traj.size()[..3], [1, b.agents.size()[1], 1]);
            (l.ego_traj.get(0).get(0), l.agents_traj.get(0).get(0).get(0))
        };
        let (ego, agent) = out(Baseline::ConstantVelocity);
        near(at(&ego, 9), (10.0, 0.0));
        near(at(&ego, 49), (50.0, 0.0));
        near(at(&agent, 49), (35.0, 4.0));
        // Braking 5 m/s at 1 m/s^2: 4.5 m after 1 s, stopped at 12.5 m from 5 s on.
        let (ego, agent) = out(Baseline::ConstantAcceleration);
        near(at(&ego, 49), (50.0, 0.0));
        near(at(&agent, 9), (14.5, 4.0));
        near(at(&agent, 49), (22.5, 4.0));
        // The ego turns with its route; the agent follows its lane, its 0.5 m offset fading
        // over `PATH_BLEND` metres (5 m after 1 s), straight on past the lane's end.
        let (ego, agent) = out(Baseline::RouteFollowing);
        near(at(&ego, 9), (10.0, 0.0));
        near(at(&ego, 39), (30.0, 10.0));
        near(at(&ego, 49), (30.0, 20.0));
        near(at(&agent, 9), (15.0, 3.5 + 0.5 * (1.0 - 5.0 / PATH_BLEND)));
        near(
            at(&agent, 49),
            (35.0, 3.5 + 0.5 * (1.0 - 25.0 / PATH_BLEND)),
        );
        // Without a route the ego keeps its velocity.
        let mut nb = b.map_tensors(|t| t.shallow_clone());
        nb.route_mask = nb.route_mask.zeros_like();
        let o = Baseline::RouteFollowing.predict(&nb, 50, 0.1);
        near(at(&o.last().ego_traj.get(0).get(0), 49), (50.0, 0.0));
    }

    #[test]
    fn names_round_trip_and_unknown_names_list_the_choices() {
        for b in Baseline::ALL {
            assert_eq!(Baseline::parse(b.name()).unwrap(), b);
        }
        let e = Baseline::parse("kalman").unwrap_err().to_string();
        assert!(
            e.contains("constant-velocity") && e.contains("route-following"),
            "{e}"
        );
    }
}
