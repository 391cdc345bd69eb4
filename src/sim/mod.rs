//! `planmae simulate`: closed-loop driving in SUMO. The planner drives one vehicle (the ego)
//! through libsumo while SUMO's car-following and lane-changing models drive the others, so
//! the traffic reacts to the ego. Features are built from the live state exactly as `pack`
//! builds them from an FCD (`scenario::sumo::LiveSimulation`, `features::extract`), the top
//! plan is tracked by a kinematic bicycle (`control`), and each episode is scored as nuPlan
//! scores closed-loop runs (`metrics`).

pub mod control;
pub mod episode;
pub mod libsumo;
pub mod metrics;
pub mod planner;
pub mod report;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Result};

use crate::config::Config;
use crate::scenario::sumo::LiveSimulation;
use episode::{EpisodeResult, EpisodeSpec};
use planner::SimPlanner;

pub struct SimOptions {
    pub sims: Vec<PathBuf>,
    pub episodes: usize,
    pub seed: u64,
    pub progress: bool,
}

/// Everything a `simulate` run produced.
pub struct SimOutcome {
    pub planner: String,
    pub source: String,
    pub episodes: Vec<EpisodeResult>,
    pub wall_s: f64,
    /// The simulations the episodes ran in (`EpisodeResult::sim` indexes them).
    pub sims: Vec<LiveSimulation>,
}

/// Opens the simulations, chooses the episodes and drives each.
pub fn simulate(planner: &SimPlanner, cfg: &Config, opts: &SimOptions) -> Result<SimOutcome> {
    if !libsumo::AVAILABLE {
        bail!("{}", libsumo::INSTALL_HINT);
    }
    let t0 = Instant::now();
    let mut sims: Vec<LiveSimulation> = opts
        .sims
        .iter()
        .map(|d| LiveSimulation::open(d, cfg.data.dt))
        .collect::<Result<_>>()?;
    let seeds: Vec<u64> = opts.sims.iter().map(|d| episode::sumo_seed(d)).collect();
    let specs: Vec<EpisodeSpec> = episode::choose(&sims, cfg, opts.episodes, opts.seed);
    if specs.is_empty() {
        bail!(
            "no episode: no passenger car stays {} frames (T_h + 1 + T_f) in the FCD of {}",
            cfg.window(),
            opts.sims
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let pb = crate::progress::bar(specs.len() as u64, "simulate", "episodes", opts.progress);
    let mut episodes = Vec::with_capacity(specs.len());
    for spec in &specs {
        let r = episode::run(&mut sims[spec.sim], spec, planner, cfg, seeds[spec.sim]).map_err(
            |e| {
                e.context(format!(
                    "episode of vehicle {} in {}",
                    spec.ego,
                    opts.sims[spec.sim].display()
                ))
            },
        )?;
        pb.set_message(format!("score {:.0}", r.metrics.score));
        pb.inc(1);
        episodes.push(r);
    }
    pb.finish_and_clear();
    Ok(SimOutcome {
        planner: planner.name(),
        source: planner.source(),
        episodes,
        wall_s: t0.elapsed().as_secs_f64(),
        sims,
    })
}
