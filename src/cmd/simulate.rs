//! `planmae simulate`: the arguments; the work is `sim::simulate` and `sim::report`.

use std::path::PathBuf;

use anyhow::Result;

use super::{parse_device, set_threads, ConfigArgs, Global, UsageError};
use planmae::eval::metrics::Selection;
use planmae::eval::run::{load_model, Planner};
use planmae::sim::{self, planner::SimPlanner, SimOptions};

/// Drive a planner closed-loop in SUMO: the planner controls one vehicle while SUMO's own
/// models drive the others and react to it.
///
/// Each episode picks a passenger car that the simulation's FCD has for T_h + 1 + T_f frames,
/// runs SUMO (through libsumo, in process) to the car's T_h-th frame and hands it to the
/// planner for simulate.horizon_s seconds (default 15) or until a collision. Every
/// simulate.replan_every frames (default 1: every 0.1 s, as nuPlan) the features are built
/// from the live state exactly as `pack` builds them, and the top plan is tracked by a
/// kinematic bicycle with pure
/// pursuit steering and a speed PID (limits: simulate.max_accel / max_decel / max_steer /
/// max_steer_rate). Metrics per episode and aggregated (collisions and fault, off-road,
/// progress against SUMO's own driver, TTC < 1 s, comfort, speed limit, a CLS-like score in
/// 0..100) go to --report DIR as report.json, report.md and index.html with pictures.
///
/// Planners: --checkpoint RUN (a fine-tuned model), or --planner NAME: sumo (SUMO keeps the
/// car: the expert, the score's upper reference), idm (IDM along the route behind the
/// nearest vehicle or red light on it), constant-velocity, constant-acceleration,
/// route-following (the eval baselines on the live features).
///
/// Needs SUMO built in: scripts/sumo-install.sh (or scripts/setup.sh), then rebuild.
///
/// Examples:
///   planmae simulate --planner idm --sim data-sample/sumo/grid-s4 --episodes 20 --report out/sim-idm
///   planmae simulate --checkpoint runs/ft --sim data-sample/sumo/grid-s4 --report out/sim-ft
///   planmae simulate --planner sumo --sim sims/ --episodes 50 --seed 2 --report out/sim-sumo
///   planmae simulate --compare out/sim-sumo/report.json out/sim-ft/report.json
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
    /// A fine-tune run directory or checkpoint directory.
    #[arg(long, required_unless_present_any = ["planner", "compare"], conflicts_with = "planner")]
    checkpoint: Option<PathBuf>,
    /// A reference planner instead of a checkpoint: sumo, idm, constant-velocity,
    /// constant-acceleration or route-following.
    #[arg(long, value_name = "NAME")]
    planner: Option<String>,
    /// A SUMO simulation directory (as scripts/sumo-generate.sh makes it), or a directory of
    /// them; repeatable. Episodes are spread over them in turn.
    #[arg(long, required_unless_present = "compare")]
    sim: Vec<PathBuf>,
    /// Episodes to drive.
    #[arg(long, default_value_t = 10)]
    episodes: usize,
    /// Seed of the choice of episodes.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output directory of the report.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Print the closed-loop table of these report.json files instead of simulating (one row
    /// each; with --report, also written to DIR/closed-loop.md).
    #[arg(long, num_args = 1.., conflicts_with_all = ["checkpoint", "planner"])]
    compare: Vec<PathBuf>,
    /// Episodes drawn in the report (the worst half, then the first ones).
    #[arg(long, default_value_t = 6)]
    pictures: usize,
    /// cpu or cuda (the model's device).
    #[arg(long, default_value = "cpu")]
    device: String,
    /// Which of the model's modes is its plan: risk (the least expected distance to the
    /// others under the model's probabilities) or score (the most probable, as in the paper;
    /// the report is named NAME+score).
    #[arg(long, value_enum, default_value_t = Selection::Risk)]
    select: Selection,
    #[command(flatten)]
    config: ConfigArgs,
}

pub fn run(a: Args, g: Global) -> Result<()> {
    if !a.compare.is_empty() {
        print!("{}", sim::report::compare(&a.compare, a.report.as_deref())?);
        return Ok(());
    }
    let mut cfg = a.config.load()?;
    set_threads(g.threads, 1);
    let planner = match (&a.planner, &a.checkpoint) {
        (Some(name), _) => SimPlanner::parse(name).map_err(UsageError::wrap)?,
        (None, Some(ck)) => {
            let mut lm = load_model(ck, parse_device(&a.device)?)?;
            lm.selection = a.select;
            lm.for_planning();
            // The model's own feature geometry; the simulation settings stay --config's.
            cfg.data = lm.cfg.data.clone();
            SimPlanner::Features(Box::new(Planner::Model(Box::new(lm))))
        }
        (None, None) => unreachable!("clap requires --checkpoint or --planner"),
    };
    // The simulation directories, found as `pack --format sumo` finds them.
    let sims = planmae::scenario::discover(&a.sim, planmae::scenario::Format::Sumo)
        .map_err(UsageError::wrap)?;
    if sims.is_empty() {
        return Err(UsageError::wrap(anyhow::anyhow!(
            "--sim: no SUMO simulation directory (with a *.net.xml) in {}",
            a.sim
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let opts = SimOptions {
        sims,
        episodes: a.episodes,
        seed: a.seed,
        progress: g.progress(),
    };
    let out = sim::simulate(&planner, &cfg, &opts)?;
    let rep = sim::report::to_json(&out, &cfg);
    println!("{}", sim::report::TABLE_HEADER);
    println!(
        "{}",
        sim::report::table_row(&out.planner, &rep["aggregate"])
    );
    println!(
        "driven {:.0} s in {:.1} s wall ({:.2} driven s per wall s), {:.1} ms a plan",
        rep["driven_seconds"].as_f64().unwrap_or(0.0),
        out.wall_s,
        rep["driven_seconds_per_wall_second"]
            .as_f64()
            .unwrap_or(0.0),
        rep["plan_ms_mean"].as_f64().unwrap_or(0.0)
    );
    if let Some(dir) = a.report {
        sim::report::write(&dir, &out, &cfg, a.pictures)?;
        println!("report: {}", dir.join("index.html").display());
    }
    Ok(())
}
