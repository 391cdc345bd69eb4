//! One closed-loop episode: SUMO runs from time 0 to the episode's takeover frame (the ego's
//! T_h-th frame), then the planner drives the ego for `simulate.horizon_s` seconds or until a
//! collision, replanning every `simulate.replan_every` frames from the live features, while
//! every other vehicle stays under SUMO's models and reacts to it.

use std::collections::VecDeque;
use std::time::Instant;

use anyhow::{anyhow, bail, Context, Result};
use serde::Serialize;

use super::control::{Controller, EgoState, Plan};
use super::libsumo::{Signal, Sumo};
use super::metrics::{Actor, EpisodeMetrics, Tracker};
use super::planner::{plan_features, plan_idm, Inputs, SimPlanner};
use crate::config::Config;
use crate::features::extract::{extract, steer_angle, Sample};
use crate::features::route::{build_route, Route, RouteParams};
use crate::geometry::wrap_angle;
use crate::scenario::lanegraph::LaneGraph;
use crate::scenario::sumo::{sumo_heading, LiveSimulation, LiveVehicle};
use crate::scenario::Scenario;
use crate::util::Rng;

/// Which vehicle, when, in which simulation.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeSpec {
    /// Index into the simulations given.
    pub sim: usize,
    pub ego: String,
    /// FCD frame at which the planner takes over (the ego's first frame + T_h).
    pub takeover_frame: usize,
    /// Simulation time (s) of that frame.
    pub takeover_time: f64,
    /// SUMO's own driver from the takeover on: box centres, one a frame.
    #[serde(skip)]
    pub reference: Vec<[f64; 2]>,
}

/// Metres SUMO's own driver must cover in an episode's horizon for it to be chosen.
pub const MIN_EPISODE_DRIVE: f64 = 20.0;

/// Episodes for `n` vehicles, spread round-robin over the simulations, each a passenger car
/// that the FCD has for at least T_h + 1 + T_f consecutive frames and that SUMO's driver moves
/// at least [`MIN_EPISODE_DRIVE`] metres in the horizon; shuffled with `seed`.
pub fn choose(sims: &[LiveSimulation], cfg: &Config, n: usize, seed: u64) -> Vec<EpisodeSpec> {
    let (th, tf, dt) = (cfg.data.history, cfg.data.future, cfg.data.dt);
    let horizon = (cfg.simulate.horizon_s / dt).round() as usize;
    let mut per_sim: Vec<Vec<EpisodeSpec>> = sims
        .iter()
        .enumerate()
        .map(|(si, s)| {
            let mut c: Vec<EpisodeSpec> = s
                .recorded()
                .into_iter()
                .filter(|v| v.passenger && v.frames > th + tf)
                .filter(|v| {
                    // SUMO's driver must drive in the episode: one waiting at a red light
                    // for all of it tests nothing.
                    let end = (th + horizon).min(v.frames - 1);
                    crate::geometry::polyline_length(&v.centres[th..=end]) >= MIN_EPISODE_DRIVE
                })
                .map(|v| EpisodeSpec {
                    sim: si,
                    ego: v.id.to_string(),
                    takeover_frame: v.first_frame + th,
                    takeover_time: s.fcd_start_time() + (v.first_frame + th) as f64 * dt,
                    reference: v.centres[th..].to_vec(),
                })
                .collect();
            Rng::new(seed.wrapping_add(si as u64)).shuffle(&mut c);
            c
        })
        .collect();
    let mut out = Vec::new();
    while out.len() < n && per_sim.iter().any(|v| !v.is_empty()) {
        for v in per_sim.iter_mut() {
            if out.len() < n && !v.is_empty() {
                out.push(v.remove(0));
            }
        }
    }
    out
}

/// What one episode produced.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeResult {
    /// Index into the simulations given.
    #[serde(skip)]
    pub sim: usize,
    pub simulation: String,
    pub ego: String,
    pub takeover_time: f64,
    /// "horizon", "collision" or "left the network" (arrived, or removed by SUMO).
    pub ended: String,
    pub metrics: EpisodeMetrics,
    /// Seconds of wall time: the whole episode (with SUMO's run-up) and planning alone.
    pub wall_s: f64,
    pub plan_s: f64,
    pub plans: usize,
    #[serde(skip)]
    pub trace: Trace,
}

/// What the pictures draw: the ego's and the reference's centres every frame, and every
/// vehicle's box every second.
#[derive(Debug, Clone, Default)]
pub struct Trace {
    pub ego: Vec<EgoState>,
    pub reference: Vec<[f64; 2]>,
    pub others: Vec<Vec<Actor>>,
}

/// SUMO's options for a simulation directory, as `scripts/sumo-generate.sh` ran it.
fn sumo_args(live: &LiveSimulation, seed: u64) -> Vec<String> {
    let routes: Vec<String> = live
        .route_files
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    [
        "-n",
        &live.net_file.display().to_string(),
        "-r",
        &routes.join(","),
        "--step-length",
        "0.1",
        "--begin",
        "0",
        "--seed",
        &seed.to_string(),
        "--time-to-teleport",
        "60",
        "--collision.action",
        "warn",
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--duration-log.statistics",
        "false",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// The seed `sumo-generate.sh` ran the simulation with (its meta.json), else 1.
pub fn sumo_seed(dir: &std::path::Path) -> u64 {
    std::fs::read_to_string(dir.join("meta.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|v| v["seed"].as_u64())
        .unwrap_or(1)
}

fn live(v: super::libsumo::Vehicle) -> LiveVehicle {
    LiveVehicle {
        heading: sumo_heading(v.angle),
        id: v.id,
        lane: v.lane,
        vclass: v.vclass,
        x: v.x,
        y: v.y,
        speed: v.speed,
        length: v.length,
        width: v.width,
    }
}

fn ego_from(v: &LiveVehicle, prev: Option<&LiveVehicle>, dt: f64) -> EgoState {
    let a = Actor::from_live(v);
    let (accel, yaw_rate) = prev.map_or((0.0, 0.0), |p| {
        (
            (v.speed - p.speed) / dt,
            wrap_angle(v.heading - p.heading) / dt,
        )
    });
    EgoState {
        x: a.c[0],
        y: a.c[1],
        heading: v.heading,
        speed: v.speed,
        accel,
        steer: steer_angle(v.speed, yaw_rate, v.length),
        length: v.length,
        width: v.width,
    }
}

/// SUMO run from time 0 to an episode's takeover, with the last T_h + 1 frames.
pub struct RunUp {
    pub sumo: Sumo,
    /// Oldest first; the last is the takeover frame.
    pub hist: VecDeque<Vec<LiveVehicle>>,
    /// Every traffic light's state at the same frames.
    pub lights: VecDeque<Vec<(String, String)>>,
    /// The ego at the takeover frame.
    pub ego: EgoState,
}

/// Starts SUMO and runs it to the takeover frame of `spec`.
pub fn run_up(
    live_sim: &LiveSimulation,
    spec: &EpisodeSpec,
    cfg: &Config,
    sumo_seed: u64,
) -> Result<RunUp> {
    let (th, dt) = (cfg.data.history, cfg.data.dt);
    let mut sumo = Sumo::start(&sumo_args(live_sim, sumo_seed))?;
    let mut hist: VecDeque<Vec<LiveVehicle>> = VecDeque::with_capacity(th + 2);
    let mut lights: VecDeque<Vec<(String, String)>> = VecDeque::with_capacity(th + 2);
    let record_from = spec.takeover_time - (th as f64 + 0.5) * dt;
    let mut time = 0.0;
    while time < spec.takeover_time - 0.5 * dt {
        // After the step that libsumo reports as ending at t, the state is the one the FCD
        // records at t - dt (SUMO writes its outputs before advancing the clock).
        time = sumo.step()? - dt;
        if time >= record_from {
            hist.push_back(sumo.vehicles()?.into_iter().map(live).collect());
            lights.push_back(sumo.light_states()?);
            if hist.len() > th + 1 {
                hist.pop_front();
                lights.pop_front();
            }
        }
    }
    let cur = hist
        .back()
        .ok_or_else(|| anyhow!("no SUMO state recorded"))?;
    let find = |s: &[LiveVehicle]| s.iter().position(|v| v.id == spec.ego);
    let Some(k) = find(cur) else {
        bail!(
            "vehicle {} is not in the simulation at {:.1} s (SUMO does not reproduce the FCD: other options or version?)",
            spec.ego,
            spec.takeover_time
        );
    };
    let prev = hist
        .len()
        .checked_sub(2)
        .and_then(|i| find(&hist[i]).map(|j| &hist[i][j]));
    let ego = ego_from(&cur[k], prev, dt);
    Ok(RunUp {
        sumo,
        hist,
        lights,
        ego,
    })
}

/// The live scene at the last frame of `hist`: the scenario, its features exactly as `pack`
/// extracts them, and the route they were built from.
pub fn live_features(
    live_sim: &mut LiveSimulation,
    r: &RunUp,
    ego: &str,
    cfg: &Config,
) -> Result<(Scenario, Sample, Route)> {
    let history: Vec<Vec<LiveVehicle>> = r.hist.iter().cloned().collect();
    let lights: Vec<Vec<(String, String)>> = r.lights.iter().cloned().collect();
    let scn = live_sim.scenario(&history, &lights, ego, cfg.data.future, cfg.data.dt)?;
    let graph = LaneGraph::new(&scn.lanes);
    let sample = extract(&scn, &graph, scn.ego, 0, &cfg.data)?;
    let params = RouteParams {
        spacing: cfg.data.route_spacing,
        max_points: cfg.data.route_points,
        match_radius: 3.5,
        max_heading_deg: 45.0,
    };
    let th = cfg.data.history;
    let route = build_route(&scn, &graph, scn.ego, th, th, &params);
    Ok((scn, sample, route))
}

/// A new plan from the live state.
fn replan(
    live_sim: &mut LiveSimulation,
    r: &mut RunUp,
    spec: &EpisodeSpec,
    planner: &SimPlanner,
    cfg: &Config,
) -> Result<Plan> {
    let (scn, sample, route) = live_features(live_sim, r, &spec.ego, cfg)
        .with_context(|| format!("live features at {:.1} s", r.sumo.time))?;
    let signals: Vec<Signal> = match planner {
        SimPlanner::Idm => r.sumo.signals()?,
        _ => Vec::new(),
    };
    let inputs = Inputs {
        scenario: &scn,
        sample: &sample,
        route: &route,
        ego: &r.ego,
        signals: &signals,
        data: &cfg.data,
        sim: &cfg.simulate,
    };
    Ok(match planner {
        SimPlanner::Idm => plan_idm(&inputs)?,
        SimPlanner::Features(p) => plan_features(p, &inputs)?,
        SimPlanner::Scripted(f) => f(&inputs),
        SimPlanner::Sumo => bail!("the sumo planner does not plan"),
    })
}

/// Runs one episode. `sumo_seed`: the simulation's own seed (its FCD is SUMO's driver).
pub fn run(
    live_sim: &mut LiveSimulation,
    spec: &EpisodeSpec,
    planner: &SimPlanner,
    cfg: &Config,
    sumo_seed: u64,
) -> Result<EpisodeResult> {
    let t0 = Instant::now();
    let (th, dt, sc) = (cfg.data.history, cfg.data.dt, &cfg.simulate);
    let mut r = run_up(live_sim, spec, cfg, sumo_seed)?;
    let mut tracker = Tracker::new(dt, spec.reference.clone(), &r.ego);
    let mut trace = Trace {
        reference: spec.reference.clone(),
        ego: vec![r.ego],
        others: Vec::new(),
    };
    let controlled = !matches!(planner, SimPlanner::Sumo);
    if controlled {
        r.sumo.take_control(&spec.ego)?;
    }
    let find = |s: &[LiveVehicle]| s.iter().position(|v| v.id == spec.ego);
    let steps = (sc.horizon_s / dt).round() as usize;
    let every = sc.replan_every.max(1);
    let mut ctl = Controller::default();
    let mut plan = Plan {
        points: Vec::new(),
        dt,
    };
    let (mut t_plan, mut plan_s, mut plans) = (0.0, 0.0, 0usize);
    let mut ended = "horizon";
    for step in 0..steps {
        if controlled {
            if step % every == 0 {
                let tp = Instant::now();
                plan = replan(live_sim, &mut r, spec, planner, cfg)?;
                plan_s += tp.elapsed().as_secs_f64();
                plans += 1;
                ctl.reset();
                t_plan = 0.0;
            }
            r.ego = ctl.step(&r.ego, &plan, t_plan, dt, sc);
            t_plan += dt;
            let f = r.ego.front();
            let angle = 90.0 - r.ego.heading.to_degrees();
            r.sumo.move_to(&spec.ego, f[0], f[1], angle, r.ego.speed)?;
        }
        r.sumo.step()?;
        let mut snap: Vec<LiveVehicle> = r.sumo.vehicles()?.into_iter().map(live).collect();
        let Some(k) = find(&snap) else {
            ended = "left the network";
            break;
        };
        if controlled {
            // SUMO reports what it was told; keep our exact state (its lane stays SUMO's).
            let f = r.ego.front();
            let v = &mut snap[k];
            (v.x, v.y, v.heading, v.speed) = (f[0], f[1], r.ego.heading, r.ego.speed);
        } else {
            let last = r.hist.back().unwrap();
            r.ego = ego_from(&snap[k], find(last).map(|j| &last[j]), dt);
        }
        let others: Vec<&LiveVehicle> = snap.iter().filter(|v| v.id != spec.ego).collect();
        let signals = r.sumo.signals()?;
        let hit = tracker.update(live_sim.net(), &r.ego, &others, &signals);
        trace.ego.push(r.ego);
        if step % 10 == 9 || hit {
            trace
                .others
                .push(others.iter().map(|v| Actor::from_live(v)).collect());
        }
        r.hist.push_back(snap);
        r.lights.push_back(r.sumo.light_states()?);
        if r.hist.len() > th + 1 {
            r.hist.pop_front();
            r.lights.pop_front();
        }
        if hit {
            ended = "collision";
            break;
        }
    }
    drop(r);
    Ok(EpisodeResult {
        sim: spec.sim,
        simulation: live_sim.name().to_string(),
        ego: spec.ego.clone(),
        takeover_time: spec.takeover_time,
        ended: ended.to_string(),
        metrics: tracker.finish(),
        wall_s: t0.elapsed().as_secs_f64(),
        plan_s,
        plans,
        trace,
    })
}
