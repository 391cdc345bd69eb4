//! Hand-made scenes for tests: a four-way junction with a straight and a left-turn lane, an ego
//! driving through it and a few agents, all in the canonical `Scenario` type.
#![allow(dead_code)]

use planmae::scenario::{AgentType, BoundaryType, Lane, LaneType, Scenario, Track, FORMAT_TAG};

pub fn lane(id: &str, pts: Vec<[f64; 2]>, succ: &[&str]) -> Lane {
    Lane {
        id: id.into(),
        centerline: pts,
        kind: LaneType::SurfaceStreet,
        left_boundary: BoundaryType::SolidYellow,
        right_boundary: BoundaryType::RoadEdge,
        successors: succ.iter().map(|s| s.to_string()).collect(),
        predecessors: vec![],
        speed_limit: Some(13.9),
    }
}

fn line(a: [f64; 2], b: [f64; 2], n: usize) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        })
        .collect()
}

/// Lanes: `in` (x -300..-10 along y=0), `straight` (-10..10), `left` (quarter circle to (0,10)
/// heading north... approximated by 10 points), `out_e` (10..300), `out_n` (x=0, y 10..300).
pub fn junction_lanes() -> Vec<Lane> {
    let left: Vec<[f64; 2]> = (0..=12)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2 * i as f64 / 12.0;
            // Circle of radius 10 centred at (-10, 10): from (-10, 0) to (0, 10).
            [-10.0 + 10.0 * a.sin(), 10.0 - 10.0 * a.cos()]
        })
        .collect();
    vec![
        lane(
            "in",
            line([-300.0, 0.0], [-10.0, 0.0], 29),
            &["straight", "left"],
        ),
        lane("straight", line([-10.0, 0.0], [10.0, 0.0], 4), &["out_e"]),
        lane("left", left, &["out_n"]),
        lane("out_e", line([10.0, 0.0], [300.0, 0.0], 29), &[]),
        lane("out_n", line([0.0, 10.0], [0.0, 300.0], 29), &[]),
    ]
}

pub fn track(
    id: &str,
    kind: AgentType,
    frames: usize,
    f: impl Fn(usize) -> Option<(f64, f64, f64, f64)>,
) -> Track {
    let mut t = Track {
        id: id.into(),
        kind,
        length: 4.5,
        width: 1.9,
        height: 1.5,
        valid: vec![false; frames],
        x: vec![0.0; frames],
        y: vec![0.0; frames],
        heading: vec![0.0; frames],
        vx: vec![0.0; frames],
        vy: vec![0.0; frames],
    };
    for k in 0..frames {
        if let Some((x, y, h, v)) = f(k) {
            t.valid[k] = true;
            t.x[k] = x;
            t.y[k] = y;
            t.heading[k] = h;
            t.vx[k] = v * h.cos();
            t.vy[k] = v * h.sin();
        }
    }
    t
}

/// A scene of `frames` frames at 10 Hz: the ego drives east at 10 m/s reaching x = -10 at
/// frame `frames/2`; agents: a lead car 20 m ahead, an oncoming car, a car visible only in the
/// second half of the history, and a pedestrian. `offset` shifts the whole scene globally.
pub fn junction_scene(id: &str, frames: usize, offset: [f64; 2]) -> Scenario {
    let dt = 0.1;
    let mid = (frames / 2) as f64;
    let (ox, oy) = (offset[0], offset[1]);
    let ego = track("ego", AgentType::Vehicle, frames, |k| {
        Some((ox - 10.0 + 10.0 * (k as f64 - mid) * dt, oy, 0.0, 10.0))
    });
    let lead = track("lead", AgentType::Vehicle, frames, |k| {
        Some((ox + 10.0 + 10.0 * (k as f64 - mid) * dt, oy, 0.0, 10.0))
    });
    let oncoming = track("oncoming", AgentType::Vehicle, frames, |k| {
        Some((
            ox + 60.0 - 8.0 * (k as f64 - mid) * dt,
            oy + 3.5,
            std::f64::consts::PI,
            8.0,
        ))
    });
    let late = track("late", AgentType::Vehicle, frames, |k| {
        (k as f64 >= mid - 5.0).then_some((ox - 40.0, oy - 3.5, 0.0, 0.0))
    });
    let mut ped = track("ped", AgentType::Pedestrian, frames, |k| {
        Some((
            ox + 5.0,
            oy - 8.0 + 1.2 * k as f64 * dt,
            std::f64::consts::FRAC_PI_2,
            1.2,
        ))
    });
    ped.length = 0.5;
    ped.width = 0.5;
    ped.height = 1.8;
    let mut lanes = junction_lanes();
    for l in &mut lanes {
        for p in &mut l.centerline {
            p[0] += ox;
            p[1] += oy;
        }
    }
    Scenario {
        format: FORMAT_TAG.into(),
        id: id.into(),
        dt,
        tracks: vec![lead, ego, oncoming, late, ped],
        ego: 1,
        group: None,
        lanes,
        route: None,
        signals: vec![],
    }
}

pub fn tiny_config() -> planmae::config::Config {
    planmae::config::Config::load(&root().join("configs/test-tiny.json"), &[]).unwrap()
}

pub fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Packs every `*.json` scene of `input` into `out` with `cfg` (strict: any bad scene fails).
pub fn pack_json(cfg: &planmae::config::Config, input: &std::path::Path, out: &std::path::Path) {
    planmae::shards::pack::run(
        cfg,
        &planmae::shards::pack::PackOptions {
            inputs: vec![(planmae::scenario::Format::Json, input.to_path_buf())],
            out: out.to_path_buf(),
            ego: planmae::scenario::EgoPolicy::Sdc,
            strict: true,
            limit: 0,
            progress: false,
        },
    )
    .unwrap();
}

/// Writes `n` junction scenes of `frames` frames into `dir`, scene i's ego driving at
/// `speed(i)` m/s (so samples differ), grouped by `group(i)`.
pub fn write_speed_scenes(
    dir: &std::path::Path,
    n: usize,
    frames: usize,
    speed: impl Fn(usize) -> f64,
    group: impl Fn(usize) -> Option<String>,
) {
    let mid = (frames / 2) as f64;
    for i in 0..n {
        let mut scn = junction_scene(&format!("s{i}"), frames, [0.0, 0.0]);
        let ego = scn.ego;
        let v = speed(i);
        for k in 0..frames {
            scn.tracks[ego].x[k] = -10.0 + v * (k as f64 - mid) * 0.1;
            scn.tracks[ego].vx[k] = v;
        }
        scn.group = group(i);
        std::fs::write(
            dir.join(format!("s{i}.json")),
            serde_json::to_string(&scn).unwrap(),
        )
        .unwrap();
    }
}

/// One value of every train row of a run's metrics.jsonl (`loss`, `plan_cls`, ...), in step
/// order.
pub fn train_metric(run: &std::path::Path, key: &str) -> Vec<f64> {
    std::fs::read_to_string(run.join("metrics.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
        .filter(|v| v["kind"] == "train")
        .map(|v| v[key].as_f64().unwrap())
        .collect()
}
