//! `planmae simulate` on the shipped data-sample: libsumo in process, the IDM planner driving
//! one episode, a scripted ego that rear-ends its leader, and the live features against the
//! ones `pack` cuts from the FCD. Skipped (with a message) when planmae was built without SUMO.

use std::path::PathBuf;

use planmae::config::Config;
use planmae::geometry::{arc_lengths, interpolate, project, Pose};
use planmae::scenario::sumo::LiveSimulation;
use planmae::sim::control::Plan;
use planmae::sim::episode::{self, EpisodeSpec};
use planmae::sim::libsumo::AVAILABLE;
use planmae::sim::planner::SimPlanner;
use planmae::sim::{simulate, SimOptions};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn sim_dir() -> PathBuf {
    root().join("data-sample/sumo/grid-s4")
}

fn cfg() -> Config {
    tch::set_num_threads(1);
    Config::load(&root().join("configs/cpu-small.json"), &[]).unwrap()
}

fn skip() -> bool {
    if !AVAILABLE {
        eprintln!(
            "skipped: planmae was built without SUMO (scripts/sumo-install.sh, then rebuild)"
        );
    }
    !AVAILABLE
}

/// IDM drives one episode without a collision, makes progress, and the report has its keys.
#[test]
fn idm_drives_one_episode() {
    if skip() {
        return;
    }
    let cfg = cfg();
    let opts = SimOptions {
        sims: vec![sim_dir()],
        episodes: 1,
        seed: 1,
        progress: false,
    };
    let out = simulate(&SimPlanner::Idm, &cfg, &opts).unwrap();
    assert_eq!(out.episodes.len(), 1);
    let m = &out.episodes[0].metrics;
    assert!(m.collision.is_none(), "collision: {:?}", m.collision);
    assert!(m.progress_m > 5.0, "progress {} m", m.progress_m);
    assert!(!m.off_road, "off road by {} m", m.max_off_road_m);
    assert!(m.score > 0.0);
    let dir = tempfile::tempdir().unwrap();
    planmae::sim::report::write(dir.path(), &out, &cfg, 1).unwrap();
    let rep: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("report.json")).unwrap())
            .unwrap();
    for k in [
        "score",
        "collision_rate",
        "at_fault_collision_rate",
        "off_road_rate",
        "progress_ratio",
        "ttc_below_1s_rate",
        "comfortable_rate",
        "speed_limit_score",
    ] {
        assert!(!rep["aggregate"][k].is_null(), "aggregate.{k} missing");
    }
    for k in [
        "score",
        "progress_ratio",
        "reference_progress_m",
        "ttc_below_1s",
        "comfortable",
        "off_road",
        "at_fault_collision",
    ] {
        assert!(
            !rep["episodes"][0]["metrics"][k].is_null(),
            "metrics.{k} missing"
        );
    }
    assert_eq!(rep["planner"], "idm");
    let html = std::fs::read_to_string(dir.path().join("index.html")).unwrap();
    assert!(html.contains("<svg"), "no picture in index.html");
    assert!(dir.path().join("report.md").is_file());
}

/// The episode whose recorded driver stops right behind a stopped car: a car straight ahead
/// of it, within 12 m, at the frame where it stands.
fn queued_episode(sim: &LiveSimulation, cfg: &Config) -> EpisodeSpec {
    let rec = sim.recorded();
    let specs = episode::choose(std::slice::from_ref(sim), cfg, usize::MAX, 1);
    for spec in specs {
        let r = &spec.reference;
        // First frame within 8 s where the driver has stood for 0.5 s, after 2 s of driving.
        let Some(stop) = (20..r.len().min(80))
            .find(|&k| k >= 5 && planmae::geometry::dist(r[k], r[k - 5]) < 0.05)
        else {
            continue;
        };
        if planmae::geometry::dist(r[0], r[stop]) < 15.0 {
            continue;
        }
        let frame = spec.takeover_frame + stop;
        let h = (r[stop][1] - r[stop - 10][1]).atan2(r[stop][0] - r[stop - 10][0]);
        let pose = Pose::new(r[stop][0], r[stop][1], h);
        let blocked = rec.iter().any(|v| {
            v.id != spec.ego && frame >= v.first_frame && frame < v.first_frame + v.frames && {
                let q = pose.to_local(v.centres[frame - v.first_frame]);
                q[0] > 2.0 && q[0] < 12.0 && q[1].abs() < 1.0
            }
        });
        if blocked {
            return spec;
        }
    }
    panic!("no episode with a queue in the data-sample");
}

/// A scripted ego that keeps its speed along the route rear-ends the car it should have
/// queued behind: the collision is found and blamed on the ego.
#[test]
fn scripted_rear_end_is_detected_and_attributed() {
    if skip() {
        return;
    }
    let cfg = cfg();
    let dir = sim_dir();
    let mut sim = LiveSimulation::open(&dir, cfg.data.dt).unwrap();
    let spec = queued_episode(&sim, &cfg);
    let reckless = SimPlanner::Scripted(Box::new(|x| {
        let line: Vec<[f64; 2]> = x.route.points.iter().map(|p| p.0).collect();
        let cum = arc_lengths(&line);
        let (s0, _, _) = project(&line, &cum, [x.ego.x, x.ego.y]);
        let v = x.ego.speed.max(8.0);
        let points = (0..=x.data.future)
            .map(|k| interpolate(&line, &cum, s0 + v * k as f64 * x.data.dt).0)
            .collect();
        Plan {
            points,
            dt: x.data.dt,
        }
    }));
    let r = episode::run(&mut sim, &spec, &reckless, &cfg, episode::sumo_seed(&dir)).unwrap();
    let c = r
        .metrics
        .collision
        .clone()
        .unwrap_or_else(|| panic!("no collision for {}: {:?}", spec.ego, r.metrics));
    assert_eq!(r.ended, "collision");
    assert_eq!(c.kind, "ego rear-ended another", "{c:?}");
    assert!(c.at_fault && r.metrics.at_fault_collision);
    assert_eq!(
        r.metrics.score, 0.0,
        "an at-fault collision gates the score"
    );
}

/// Driven by SUMO itself, the ego follows its recorded FCD path (libsumo reproduces the
/// generating run), scores high, and its live features at the takeover equal what `pack`
/// extracts from the FCD for the same window (all but the route, which `pack` builds from the
/// future lanes too).
#[test]
fn sumo_replays_the_fcd_and_live_features_match_pack() {
    if skip() {
        return;
    }
    let cfg = cfg();
    let dir = sim_dir();
    let mut sim = LiveSimulation::open(&dir, cfg.data.dt).unwrap();
    let window = cfg.window();
    let opts = planmae::scenario::ImportOptions {
        ego: planmae::scenario::EgoPolicy::All,
        window,
        stride: cfg.pack.stride,
        dt: cfg.data.dt,
    };
    let specs = episode::choose(std::slice::from_ref(&sim), &cfg, usize::MAX, 3);
    // A packed window whose start is an episode's first frame.
    let mut packed = None;
    planmae::scenario::sumo::load_each(&dir, &opts, |l| {
        if packed.is_none() {
            let scn = l.scenario?;
            let start: usize = scn.id.rsplit('/').next().unwrap().parse().unwrap();
            let ego = scn.tracks[0].id.clone();
            if let Some(s) = specs
                .iter()
                .find(|s| s.ego == ego && s.takeover_frame == start + cfg.data.history)
            {
                packed = Some((scn, s.clone()));
            }
        }
        Ok(())
    })
    .unwrap();
    let (scn, spec) = packed.expect("an episode starting at a packed window");
    let graph = planmae::scenario::lanegraph::LaneGraph::new(&scn.lanes);
    let want = planmae::features::extract::extract(&scn, &graph, 0, 0, &cfg.data).unwrap();
    let seed = episode::sumo_seed(&dir);
    let r = episode::run_up(&sim, &spec, &cfg, seed).unwrap();
    let (_, got, _) = episode::live_features(&mut sim, &r, &spec.ego, &cfg).unwrap();
    drop(r);
    // The FCD stores 2 decimals; derived columns (accelerations) amplify that.
    let close = |name: &str, a: &[f32], b: &[f32], tol: f32| {
        assert_eq!(a.len(), b.len(), "{name}: length");
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0f32, f32::max);
        assert!(worst <= tol, "{name}: live and packed differ by {worst}");
    };
    close("ego_state", &got.ego_state[..5], &want.ego_state[..5], 0.05);
    close("map", &got.map, &want.map, 0.02);
    assert_eq!(got.map_mask, want.map_mask, "map_mask");
    // `pack` keeps the tracks that come within 150 m of the ego at any frame of the window,
    // the future included; live, the history only. The live agents are the packed ones up to
    // those, which (nearest first) come last and are farther than 150 m now.
    let h = cfg.data.history + 1;
    let slots = |m: &[u8]| {
        (0..cfg.data.agents)
            .filter(|&k| m[k * h + h - 1] == 1)
            .count()
    };
    let (n_live, n_pack) = (slots(&got.agents_mask), slots(&want.agents_mask));
    assert!(
        n_live >= 1 && n_live <= n_pack,
        "{n_live} live agents, {n_pack} packed"
    );
    for k in n_live..n_pack {
        let row = &want.agents[(k * h + h - 1) * 13..];
        assert!(
            row[0].hypot(row[1]) > 150.0,
            "packed agent {k} within 150 m but not live"
        );
    }
    assert_eq!(
        got.agents_mask[..n_live * h],
        want.agents_mask[..n_live * h],
        "agents_mask"
    );
    let pos = |a: &[f32]| -> Vec<f32> {
        a[..n_live * h * 13]
            .chunks(13)
            .flat_map(|r| [r[0], r[1]])
            .collect()
    };
    close("agents x, y", &pos(&got.agents), &pos(&want.agents), 0.05);

    let res = episode::run(&mut sim, &spec, &SimPlanner::Sumo, &cfg, seed).unwrap();
    let m = &res.metrics;
    assert!(m.collision.is_none(), "{:?}", m.collision);
    assert!(
        !m.off_road,
        "SUMO's driver off-road by {} m",
        m.max_off_road_m
    );
    assert!(
        m.progress_ratio > 0.99,
        "SUMO's driver does not replay its FCD: {} of {} m",
        m.progress_m,
        m.reference_progress_m
    );
}
