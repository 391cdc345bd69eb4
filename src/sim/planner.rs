//! What drives the ego in `planmae simulate`: SUMO itself (the expert), a fine-tuned model or a
//! kinematic baseline on the live features (the same `eval` planners, on a batch of one), or
//! IDM along the route.

use super::control::{EgoState, Plan};
use super::libsumo::Signal;
use crate::config::{DataConfig, SimulateConfig};
use crate::data::Batch;
use crate::eval::baselines::Baseline;
use crate::eval::run::{pick_mode, Planner};
use crate::features::extract::Sample;
use crate::features::route::Route;
use crate::geometry::{arc_lengths, interpolate, project, wrap_angle, Pose};
use crate::scenario::Scenario;
use anyhow::{bail, Result};

pub enum SimPlanner {
    /// SUMO's own car-following and lane-changing models keep the vehicle.
    Sumo,
    /// A model or a kinematic baseline, planning from the live features.
    Features(Box<Planner>),
    /// The Intelligent Driver Model along the route centreline, behind the nearest vehicle
    /// or red signal on it.
    Idm,
    /// A plan function (tests, experiments).
    Scripted(Box<dyn Fn(&Inputs) -> Plan + Send + Sync>),
}

/// Reference planner names for `--planner`.
pub const NAMES: [&str; 5] = [
    "sumo",
    "idm",
    "constant-velocity",
    "constant-acceleration",
    "route-following",
];

impl SimPlanner {
    pub fn parse(name: &str) -> Result<SimPlanner> {
        match name {
            "sumo" => Ok(SimPlanner::Sumo),
            "idm" => Ok(SimPlanner::Idm),
            other => match Baseline::parse(other) {
                Ok(b) => Ok(SimPlanner::Features(Box::new(Planner::Baseline(b)))),
                Err(_) => bail!(
                    "unknown planner `{name}`; expected one of: {}",
                    NAMES.join(", ")
                ),
            },
        }
    }

    pub fn name(&self) -> String {
        match self {
            SimPlanner::Sumo => "sumo".into(),
            SimPlanner::Idm => "idm".into(),
            SimPlanner::Scripted(_) => "scripted".into(),
            SimPlanner::Features(p) => p.name(),
        }
    }

    pub fn source(&self) -> String {
        match self {
            SimPlanner::Sumo => "planner:sumo".into(),
            SimPlanner::Idm => "planner:idm".into(),
            SimPlanner::Scripted(_) => "planner:scripted".into(),
            SimPlanner::Features(p) => p.source(),
        }
    }
}

/// What a planner sees at a replanning step.
pub struct Inputs<'a> {
    pub scenario: &'a Scenario,
    /// The live features, exactly as `pack` extracts them.
    pub sample: &'a Sample,
    /// The route the features were built from (global frame).
    pub route: &'a Route,
    pub ego: &'a EgoState,
    pub signals: &'a [Signal],
    pub data: &'a DataConfig,
    pub sim: &'a SimulateConfig,
}

/// The top plan of a model or baseline on the live sample, in the global frame.
pub fn plan_features(p: &Planner, x: &Inputs) -> Result<Plan> {
    let b = Batch::from_sample(x.sample, x.data).to_device(p.device());
    let out = tch::no_grad(|| p.forward(&b, x.data))?;
    let last = out.last();
    let top = pick_mode(&last.ego_traj, &p.top_index(last)).to_device(tch::Device::Cpu);
    // [1, T, C] -> T rows of (x, y) in the ego frame.
    let xy: Vec<f32> = Vec::<f32>::try_from(top.narrow(-1, 0, 2).contiguous().view([-1]))?;
    let o = x.sample.meta.origin;
    let frame = Pose::new(o[0], o[1], o[2]);
    let mut points = vec![[x.ego.x, x.ego.y]];
    points.extend(
        xy.chunks(2)
            .map(|q| frame.to_global([q[0] as f64, q[1] as f64])),
    );
    Ok(Plan {
        points,
        dt: x.data.dt,
    })
}

/// The nearest obstacle ahead on the route: (arc length from the ego, its speed along it).
fn leader(x: &Inputs, line: &[[f64; 2]], cum: &[f64], ego_s: f64) -> Option<(f64, f64)> {
    let sc = x.scenario;
    let cur = sc.tracks[sc.ego]
        .valid
        .iter()
        .rposition(|v| *v)
        .unwrap_or(0);
    let mut best: Option<(f64, f64)> = None;
    let mut consider = |gap: f64, v: f64| {
        if gap > -0.5 && best.is_none_or(|b| gap < b.0) {
            best = Some((gap.max(0.0), v));
        }
    };
    for (i, t) in sc.tracks.iter().enumerate() {
        if i == sc.ego || !t.valid.get(cur).copied().unwrap_or(false) {
            continue;
        }
        let p = [t.x[cur], t.y[cur]];
        if crate::geometry::dist(p, [x.ego.x, x.ego.y]) > 120.0 {
            continue;
        }
        let (s, d, seg_h) = project(line, cum, p);
        // On the ego's lane: within half a lane (1.6 m) plus half the other's width.
        if d > 1.6 + 0.5 * t.width.min(2.5) || s <= ego_s {
            continue;
        }
        let v = t.vx[cur].hypot(t.vy[cur]);
        let along = v * wrap_angle(t.heading[cur] - seg_h).cos();
        let gap = s - ego_s - 0.5 * (t.length + x.ego.length);
        consider(gap, along.max(0.0));
    }
    // A red or yellow signal on the route: a stopped obstacle at the end of the incoming lane.
    let lanes: Vec<&str> = x
        .route
        .lanes
        .iter()
        .map(|&l| sc.lanes[l].id.as_str())
        .collect();
    for w in lanes.windows(2) {
        for sig in x
            .signals
            .iter()
            .filter(|s| s.is_stop() && s.from_lane == w[0])
        {
            if sig.via_lane != w[1] {
                continue;
            }
            let Some(lane) = sc.lanes.iter().find(|l| l.id == w[0]) else {
                continue;
            };
            let end = *lane.centerline.last().unwrap();
            let (s, d, _) = project(line, cum, end);
            let gap = s - ego_s - 0.5 * x.ego.length;
            // Yellow: go on when a stop would need more than the comfortable deceleration.
            let v = x.ego.speed;
            if sig.state == 'y' && v * v > 2.0 * x.sim.idm_decel * gap.max(0.1) {
                continue;
            }
            if d < 3.0 && gap > -0.5 {
                consider(gap, 0.0);
            }
        }
    }
    best
}

/// The route's lanes as (start, end, speed limit), in metres along the route line.
fn speed_limits(x: &Inputs, line: &[[f64; 2]], cum: &[f64]) -> Vec<(f64, f64, f64)> {
    let total = *cum.last().unwrap_or(&0.0);
    let mut out = Vec::new();
    for &l in &x.route.lanes {
        let lane = &x.scenario.lanes[l];
        let (Some(a), Some(b), Some(lim)) = (
            lane.centerline.first(),
            lane.centerline.last(),
            lane.speed_limit,
        ) else {
            continue;
        };
        let (s0, d0, _) = project(line, cum, *a);
        let (s1, _, _) = project(line, cum, *b);
        if d0 < 3.0 && s1 > s0 - 1e-6 {
            out.push((s0, s1.min(total), lim));
        } else if s1 > 0.0 {
            // The lane the ego is on (its start behind the route's).
            out.push((0.0, s1, lim));
        }
    }
    out
}

/// IDM along the route for the data's future horizon, the leader at constant speed.
pub fn plan_idm(x: &Inputs) -> Result<Plan> {
    let mut line: Vec<[f64; 2]> = x.route.points.iter().map(|p| p.0).collect();
    if line.len() < 2 {
        // No route here (past its end, or off every lane): straight ahead, to a stop at 50 m.
        let (s, c) = x.ego.heading.sin_cos();
        line = vec![[x.ego.x, x.ego.y], [x.ego.x + 50.0 * c, x.ego.y + 50.0 * s]];
    }
    let cum = arc_lengths(&line);
    let (mut s, _, _) = project(&line, &cum, [x.ego.x, x.ego.y]);
    let limits = speed_limits(x, &line, &cum);
    let lead = leader(x, &line, &cum, s);
    let c = x.sim;
    let dt = x.data.dt;
    let (mut v, total) = (x.ego.speed, *cum.last().unwrap());
    let mut points = vec![[x.ego.x, x.ego.y]];
    let (mut gap, lead_v) = lead.map_or((f64::INFINITY, 0.0), |l| l);
    for _ in 0..x.data.future {
        // The desired speed: each route lane's limit, braked for comfortably in advance
        // (junction lanes carry SUMO's curve speeds).
        let v0 = limits
            .iter()
            .map(|&(ls, le, lim)| {
                if s >= le {
                    f64::INFINITY
                } else {
                    (lim * lim + 2.0 * c.idm_decel * (ls - s).max(0.0)).sqrt()
                }
            })
            .fold(f64::INFINITY, f64::min)
            .clamp(1.0, 40.0);
        let free = 1.0 - (v / v0).powi(4);
        let star = c.idm_min_gap
            + (v * c.idm_headway + v * (v - lead_v) / (2.0 * (c.idm_accel * c.idm_decel).sqrt()))
                .max(0.0);
        let inter = if gap.is_finite() {
            (star / gap.max(0.1)).powi(2)
        } else {
            0.0
        };
        let a = (c.idm_accel * (free - inter)).clamp(-c.max_decel, c.idm_accel);
        let nv = (v + a * dt).max(0.0);
        let ds = 0.5 * (v + nv) * dt;
        s = (s + ds).min(total);
        gap += (lead_v - 0.5 * (v + nv)) * dt;
        v = nv;
        points.push(interpolate(&line, &cum, s).0);
    }
    Ok(Plan { points, dt })
}
