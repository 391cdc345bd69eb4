//! GPUDrive importer, geometric lane connectivity and the navigation route builder: hand-made
//! junctions, the real WOMD files in `../shared/data/womd-gpudrive` (skipped when absent), and
//! bad input written to a temp dir.

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::{Path, PathBuf};
use std::time::Instant;

use planmae::features::route::{build_route, RouteParams, RouteSource};
use planmae::geometry::dist;
use planmae::scenario::lanegraph::{
    connect_lanes, LaneGraph, DEFAULT_MAX_GAP, DEFAULT_MAX_HEADING_DEG,
};
use planmae::scenario::{
    gpudrive, AgentType, EgoPolicy, ImportOptions, Lane, Scenario, SignalState, Track, FORMAT_TAG,
};

fn opts(ego: EgoPolicy) -> ImportOptions {
    ImportOptions {
        ego,
        window: 91,
        stride: 91,
        dt: 0.1,
    }
}

fn lane(id: &str, pts: Vec<[f64; 2]>) -> Lane {
    Lane {
        id: id.into(),
        centerline: pts,
        kind: Default::default(),
        left_boundary: Default::default(),
        right_boundary: Default::default(),
        successors: vec![],
        predecessors: vec![],
        speed_limit: None,
    }
}

fn seg(a: [f64; 2], b: [f64; 2], step: f64) -> Vec<[f64; 2]> {
    let n = (dist(a, b) / step).ceil().max(1.0) as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        })
        .collect()
}

/// Quarter circle of radius r centred at c, from angle a0 to a1 (rad), 30 points.
fn arc(c: [f64; 2], r: f64, a0: f64, a1: f64) -> Vec<[f64; 2]> {
    (0..30)
        .map(|i| {
            let a = a0 + (a1 - a0) * i as f64 / 29.0;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// An incoming lane heading east ending at the origin; straight, left and right turns leaving
/// it; exits after the straight and the left; a second exit after `l_out` plus a branch 40
/// degrees to the right; and `w`, a westbound lane starting 0.36 m from the junction point.
fn junction() -> Vec<Lane> {
    let k = 40f64.to_radians();
    vec![
        lane("in", seg([-50.0, 0.0], [0.0, 0.0], 1.0)),
        lane("s", seg([0.0, 0.0], [30.0, 0.0], 1.0)),
        lane("l", arc([0.0, 15.0], 15.0, -FRAC_PI_2, 0.0)),
        lane("r", arc([0.0, -15.0], 15.0, FRAC_PI_2, 0.0)),
        lane("s_out", seg([30.0, 0.0], [200.0, 0.0], 1.0)),
        lane("l_out", seg([15.0, 15.0], [15.0, 100.0], 1.0)),
        lane("l_out2", seg([15.0, 100.0], [15.0, 300.0], 1.0)),
        lane(
            "l_branch",
            seg(
                [15.0, 100.0],
                [15.0 + 20.0 * k.sin(), 100.0 + 20.0 * k.cos()],
                1.0,
            ),
        ),
        lane("w", seg([0.3, 0.2], [-50.0, 0.2], 1.0)),
    ]
}

fn succ(lanes: &[Lane], id: &str) -> Vec<String> {
    let mut v = lanes
        .iter()
        .find(|l| l.id == id)
        .unwrap()
        .successors
        .clone();
    v.sort();
    v
}

#[test]
fn connect_lanes_on_a_junction() {
    let mut lanes = junction();
    let links = connect_lanes(&mut lanes, DEFAULT_MAX_GAP, DEFAULT_MAX_HEADING_DEG);
    assert_eq!(succ(&lanes, "in"), vec!["l", "r", "s"]);
    assert_eq!(succ(&lanes, "s"), vec!["s_out"]);
    assert_eq!(succ(&lanes, "l"), vec!["l_out"]);
    assert_eq!(succ(&lanes, "l_out"), vec!["l_branch", "l_out2"]);
    assert!(succ(&lanes, "r").is_empty());
    // `w` starts right at the junction and ends right at `in`'s start, both pointing the other way.
    assert!(succ(&lanes, "w").is_empty());
    assert!(lanes
        .iter()
        .all(|l| !l.successors.contains(&"w".to_string())));
    assert_eq!(links, 7);
    let l = lanes.iter().find(|l| l.id == "l").unwrap();
    assert_eq!(l.predecessors, vec!["in".to_string()]);
    // A tighter heading limit drops the 40-degree branch; a shorter gap limit drops nothing here.
    let mut strict = junction();
    assert_eq!(connect_lanes(&mut strict, 0.1, 30.0), 6);
    assert!(!succ(&strict, "l_out").contains(&"l_branch".to_string()));
}

/// Ego path: east along y=0 from x=-45 to x=2 (starting its turn 2 m late), a 15 m radius left
/// turn centred at (2, 15), then north along x=17; 1 m per frame, 91 frames. The late turn
/// puts the first frames after the junction nearer the straight lane than the left turn.
fn left_turn_scene(lanes: Vec<Lane>) -> Scenario {
    let turn = 15.0 * FRAC_PI_2;
    let pose = |s: f64| -> (f64, f64, f64) {
        if s <= 47.0 {
            (-45.0 + s, 0.0, 0.0)
        } else if s <= 47.0 + turn {
            let a = (s - 47.0) / 15.0;
            (2.0 + 15.0 * a.sin(), 15.0 - 15.0 * a.cos(), a)
        } else {
            (17.0, 15.0 + (s - 47.0 - turn), FRAC_PI_2)
        }
    };
    let n = 91;
    let mut t = Track {
        id: "ego".into(),
        kind: AgentType::Vehicle,
        length: 4.5,
        width: 1.9,
        height: 1.5,
        valid: vec![true; n],
        x: vec![0.0; n],
        y: vec![0.0; n],
        heading: vec![0.0; n],
        vx: vec![0.0; n],
        vy: vec![0.0; n],
    };
    for f in 0..n {
        let (x, y, h) = pose(f as f64);
        t.x[f] = x;
        t.y[f] = y;
        t.heading[f] = h;
        t.vx[f] = 10.0 * h.cos();
        t.vy[f] = 10.0 * h.sin();
    }
    Scenario {
        format: FORMAT_TAG.into(),
        id: "left-turn".into(),
        dt: 0.1,
        tracks: vec![t],
        ego: 0,
        group: None,
        lanes,
        route: None,
        signals: vec![],
    }
}

fn connected_junction() -> Vec<Lane> {
    let mut lanes = junction();
    connect_lanes(&mut lanes, DEFAULT_MAX_GAP, DEFAULT_MAX_HEADING_DEG);
    lanes
}

fn ids(scn: &Scenario, lanes: &[usize]) -> Vec<String> {
    lanes.iter().map(|&i| scn.lanes[i].id.clone()).collect()
}

fn assert_spacing(points: &[([f64; 2], f64)], spacing: f64) {
    assert_spacing_min(points, spacing, 0.9);
}

fn assert_spacing_min(points: &[([f64; 2], f64)], spacing: f64, min_frac: f64) {
    for w in points.windows(2) {
        let d = dist(w[0].0, w[1].0);
        // Chords across bends are a little shorter than the arc spacing, never longer.
        assert!(d <= spacing + 1e-6 && d > min_frac * spacing, "spacing {d}");
    }
}

#[test]
fn route_follows_the_left_turn_and_extends_past_the_future() {
    let scn = left_turn_scene(connected_junction());
    scn.validate().unwrap();
    let g = LaneGraph::new(&scn.lanes);
    let p = RouteParams {
        spacing: 2.0,
        max_points: 200,
        match_radius: 3.5,
        max_heading_deg: 45.0,
    };
    let r = build_route(&scn, &g, 0, 40, 90, &p);
    assert_eq!(r.source, RouteSource::Matched);
    assert_eq!(ids(&scn, &r.lanes), vec!["in", "l", "l_out", "l_out2"]);
    // Starts at the ego's projection at frame 40, (-5, 0).
    assert!(dist(r.points[0].0, [-5.0, 0.0]) < 1e-6, "{:?}", r.points[0]);
    assert_spacing(&r.points, 2.0);
    // The future ends at (17, ~58); the route goes on to the end of `l_out2` (no successors):
    // 5 + 23.6 + 85 + 200 m.
    let end = r.points.last().unwrap().0;
    assert!(dist(end, [15.0, 300.0]) < 2.0, "{end:?}");
    assert!(
        (r.length() - (5.0 + 15.0 * FRAC_PI_2 + 285.0)).abs() < 2.5,
        "{}",
        r.length()
    );
    // Nothing on the straight branch beyond the junction.
    assert!(r
        .points
        .iter()
        .all(|(q, _)| !(q[0] > 10.0 && q[1].abs() < 1.5)));
    // Headings: east at the start, north at the end.
    assert!(r.points[0].1.abs() < 1e-6 && (r.points.last().unwrap().1 - FRAC_PI_2).abs() < 1e-6);

    // Nearest-lane matching would pick the straight lane for the first frames past the
    // junction: check the scene really is that ambiguous.
    let q = [scn.tracks[0].x[47], scn.tracks[0].y[47]];
    let d = |id: &str| {
        let i = g.index[id];
        planmae::geometry::project(&g.lines[i], &g.cum[i], q).1
    };
    assert!(d("s") < d("l"), "frame 47: s {} l {}", d("s"), d("l"));

    // An ego that starts off the lanes (8 m south) drives its own path onto them.
    let mut off = scn.clone();
    for f in 40..44 {
        off.tracks[0].y[f] = -8.0;
    }
    let r_off = build_route(&off, &g, 0, 40, 90, &p);
    assert_eq!(r_off.source, RouteSource::Matched);
    assert_eq!(ids(&off, &r_off.lanes), vec!["in", "l", "l_out", "l_out2"]);
    assert!(
        dist(r_off.points[0].0, [-5.0, -8.0]) < 1e-6,
        "{:?}",
        r_off.points[0]
    );
    // The sharp corner where the logged path meets the lane shortens one chord.
    assert_spacing_min(&r_off.points, 2.0, 0.5);

    // max_points caps the route.
    let short = build_route(
        &scn,
        &g,
        0,
        40,
        90,
        &RouteParams {
            max_points: 20,
            ..p
        },
    );
    assert_eq!(short.points.len(), 20);
    assert_spacing(&short.points, 2.0);
    assert_eq!(
        ids(&scn, &short.lanes),
        vec!["in", "l", "l_out"],
        "extension stops once the reach is covered"
    );
}

#[test]
fn route_given_lane_ids_are_followed() {
    let mut scn = left_turn_scene(connected_junction());
    scn.route = Some(vec![
        "in".into(),
        "s".into(),
        "s_out".into(),
        "no-such-lane".into(),
    ]);
    let g = LaneGraph::new(&scn.lanes);
    let r = build_route(&scn, &g, 0, 40, 90, &RouteParams::default());
    assert_eq!(r.source, RouteSource::Given);
    assert_eq!(ids(&scn, &r.lanes), vec!["in", "s", "s_out"]);
    assert!(dist(r.points[0].0, [-5.0, 0.0]) < 1e-6);
    assert!(dist(r.points.last().unwrap().0, [200.0, 0.0]) < 3.0);
    assert_spacing(&r.points, 3.0);
    // The route starts at the lane nearest the ego: from frame 60 (on the turn, past `in`),
    // the lane nearest in the list is `s`.
    let r60 = build_route(&scn, &g, 0, 50, 90, &RouteParams::default());
    assert_eq!(ids(&scn, &r60.lanes), vec!["s", "s_out"]);
}

#[test]
fn route_falls_back_to_the_trajectory() {
    let mut scn = left_turn_scene(connected_junction());
    for y in scn.tracks[0].y.iter_mut() {
        *y += 1000.0;
    }
    let g = LaneGraph::new(&scn.lanes);
    let p = RouteParams {
        spacing: 1.0,
        max_points: 1000,
        match_radius: 3.5,
        max_heading_deg: 45.0,
    };
    let r = build_route(&scn, &g, 0, 40, 90, &p);
    assert_eq!(r.source, RouteSource::Trajectory);
    assert!(r.lanes.is_empty());
    assert!(dist(r.points[0].0, [-5.0, 1000.0]) < 1e-9);
    assert_spacing(&r.points, 1.0);
    // 50 m of logged future, extended straight north to 100 m in all.
    assert!((r.length() - 100.0).abs() < 1.5, "{}", r.length());
    let end = r.points.last().unwrap().0;
    assert!(
        (end[0] - 17.0).abs() < 1e-6 && end[1] > 1000.0 + 15.0 + 60.0,
        "{end:?}"
    );

    // A standing ego with no map still gets 100 m straight ahead along its heading.
    let mut standing = scn.clone();
    let t = &mut standing.tracks[0];
    for f in 0..t.x.len() {
        (t.x[f], t.y[f], t.heading[f]) = (3.0, 4.0, PI);
    }
    let r = build_route(&standing, &LaneGraph::new(&[]), 0, 40, 90, &p);
    assert_eq!(r.source, RouteSource::Trajectory);
    assert_eq!(r.points.len(), 101);
    assert!(dist(r.points[100].0, [-97.0, 4.0]) < 1e-6);
}

fn data_dir() -> Option<PathBuf> {
    let d = Path::new("../shared/data/womd-gpudrive");
    if d.is_dir() {
        Some(d.to_path_buf())
    } else {
        println!("skipped: ../shared/data/womd-gpudrive not present");
        None
    }
}

fn json_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    v
}

#[test]
fn real_gpudrive_files_import() {
    let Some(root) = data_dir() else { return };
    let p = RouteParams::default();
    let (mut total_links, mut total_lanes, mut with_succ) = (0usize, 0usize, 0usize);
    let mut signalled = 0usize;
    for (sub, expected) in [("labeled", 8), ("unlabeled", 13)] {
        let files = json_files(&root.join(sub));
        assert_eq!(files.len(), expected, "{sub}");
        for f in files {
            let t0 = Instant::now();
            let loaded = gpudrive::load(&f, &opts(EgoPolicy::Sdc)).unwrap();
            let import_ms = t0.elapsed().as_secs_f64() * 1e3;
            assert_eq!(loaded.len(), 1);
            assert_eq!(loaded[0].record, "");
            let scn = loaded[0]
                .scenario
                .as_ref()
                .unwrap_or_else(|e| panic!("{}: {e:#}", f.display()));
            let ego = &scn.tracks[scn.ego];
            // Every file's SDC (indexed or last) is the Waymo car, valid in all 91 frames.
            assert_eq!(ego.valid.len(), 91, "{}", f.display());
            assert!(ego.valid.iter().all(|&v| v), "{}", f.display());
            assert!(
                (ego.length - 5.286).abs() < 1e-3 && (ego.width - 2.332).abs() < 1e-3,
                "{}",
                f.display()
            );
            if sub == "unlabeled" {
                assert_eq!(scn.ego, scn.tracks.len() - 1);
            }
            assert!(!scn.lanes.is_empty());
            // Headings (radians or degrees in the file) agree with the direction of motion.
            let (mut moving, mut agree) = (0, 0);
            for t in &scn.tracks {
                for k in (0..t.valid.len()).filter(|&k| t.valid[k] && t.vx[k].hypot(t.vy[k]) > 3.0)
                {
                    moving += 1;
                    let dh = planmae::geometry::wrap_angle(t.heading[k] - t.vy[k].atan2(t.vx[k]));
                    agree += usize::from(dh.abs() < 0.3);
                    assert!(t.heading[k].abs() <= PI + 1e-9);
                }
            }
            assert!(
                agree as f64 >= 0.9 * moving as f64,
                "{}: {agree} of {moving}",
                f.display()
            );
            let links: usize = scn.lanes.iter().map(|l| l.successors.len()).sum();
            let n_succ = scn
                .lanes
                .iter()
                .filter(|l| !l.successors.is_empty())
                .count();
            let bounded = scn
                .lanes
                .iter()
                .filter(|l| {
                    l.left_boundary != Default::default() || l.right_boundary != Default::default()
                })
                .count();
            total_links += links;
            total_lanes += scn.lanes.len();
            signalled += usize::from(
                scn.signals
                    .iter()
                    .any(|g| g.states.iter().any(|&x| x != SignalState::Unknown)),
            );
            with_succ += n_succ;
            let t1 = Instant::now();
            let g = LaneGraph::new(&scn.lanes);
            let r = build_route(scn, &g, scn.ego, 40, 90, &p);
            let route_ms = t1.elapsed().as_secs_f64() * 1e3;
            assert!(!r.points.is_empty());
            // The route starts near the ego at the current frame.
            let start = [ego.x[40], ego.y[40]];
            assert!(
                dist(r.points[0].0, start) < 3.5 + 1e-6,
                "{}: route starts {} m away",
                f.display(),
                dist(r.points[0].0, start)
            );
            println!(
                "{sub}/{}: {} tracks, {} lanes, {links} links, {:.2} with a successor, {bounded} with a boundary, route {:?} {:.0} m over {} lanes; import {import_ms:.1} ms, route {route_ms:.2} ms",
                f.file_name().unwrap().to_string_lossy(),
                scn.tracks.len(),
                scn.lanes.len(),
                n_succ as f64 / scn.lanes.len() as f64,
                r.source,
                r.length(),
                r.lanes.len(),
            );
        }
    }
    println!(
        "total: {total_lanes} lanes, {total_links} links, {:.3} with a successor",
        with_succ as f64 / total_lanes as f64
    );
    // WOMD maps cut lanes at junctions, and most lanes continue inside the map.
    assert!(with_succ as f64 / total_lanes as f64 > 0.5);
    // 6 unlabeled files have `tl_states`, each with a known colour at some frame.
    assert_eq!(signalled, 6);
}

#[test]
fn real_file_ego_policy_last_and_ids() {
    let Some(root) = data_dir() else { return };
    let f = root.join("labeled/1c365f15b70ebdbf.json");
    let scn = gpudrive::load(&f, &opts(EgoPolicy::Sdc))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(scn.ego, 24);
    assert_eq!(scn.id, "1c365f15b70ebdbf");
    assert_eq!(scn.tracks[0].id, "1408");
    assert_eq!(scn.dt, 0.1);
    // Invalid frames hold -10000 in the file and 0 here.
    let t = scn
        .tracks
        .iter()
        .find(|t| t.valid.iter().any(|v| !v))
        .unwrap();
    let f_inv = t.valid.iter().position(|v| !v).unwrap();
    assert_eq!(
        (t.x[f_inv], t.y[f_inv], t.heading[f_inv], t.vx[f_inv]),
        (0.0, 0.0, 0.0, 0.0)
    );
    let last = gpudrive::load(&f, &opts(EgoPolicy::Last))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(last.ego, last.tracks.len() - 1);
    // Old files: no object ids, no heights, no scenario_id.
    let f = root.join("unlabeled/nocturne_example_scenario.json");
    let scn = gpudrive::load(&f, &opts(EgoPolicy::Sdc))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(scn.id, "tfrecord-00358-of-01000_65");
    assert_eq!(scn.tracks[3].id, "3");
    let ped = scn
        .tracks
        .iter()
        .find(|t| t.kind == AgentType::Pedestrian)
        .unwrap();
    assert_eq!(ped.height, 1.8);
    assert_eq!(scn.tracks[scn.ego].height, 1.5);
}

/// A small scene in the GPUDrive layout: two objects, 3 frames, one lane, one road edge.
fn tiny(frames_obj1: usize) -> serde_json::Value {
    let obj = |n: usize, x0: f64| {
        serde_json::json!({
            "id": 7 + x0 as i64, "type": "vehicle", "length": 4.0, "width": 2.0,
            "position": (0..n).map(|f| serde_json::json!({"x": x0 + f as f64, "y": 0.0, "z": 0.0})).collect::<Vec<_>>(),
            "heading": vec![0.0; n],
            "velocity": vec![serde_json::json!({"x": 10.0, "y": 0.0}); n],
            "valid": vec![true; n],
        })
    };
    serde_json::json!({
        "name": "tiny.json", "scenario_id": "tiny",
        "objects": [obj(3, 0.0), obj(frames_obj1, 10.0)],
        "roads": [
            {"id": 1, "type": "lane", "map_element_id": 2, "geometry": [{"x": -10.0, "y": 0.0}, {"x": 50.0, "y": 0.0}]},
            {"id": 2, "type": "road_edge", "map_element_id": 15, "geometry": [{"x": -10.0, "y": -2.0}, {"x": 50.0, "y": -2.0}]},
            {"id": 3, "type": "road_line", "map_element_id": 12, "geometry": [{"x": 50.0, "y": 1.8}, {"x": -10.0, "y": 1.8}]},
            {"id": 4, "type": "lane", "geometry": [{"x": 0.0, "y": 5.0}, {"x": 0.0, "y": 5.0}]}
        ],
        "metadata": {"sdc_track_index": 1}
    })
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn load_err(path: &Path) -> String {
    let r = gpudrive::load(path, &opts(EgoPolicy::Sdc))
        .unwrap()
        .remove(0)
        .scenario;
    format!("{:#}", r.expect_err("expected an error"))
}

#[test]
fn tiny_signals_are_placed_by_time_index() {
    let dir = tempfile::tempdir().unwrap();
    let mut v = tiny(3);
    // Lane 1 seen at frames 0 and 2 only; lane 4 (dropped: one point) has a light too.
    v["tl_states"] = serde_json::json!({
        "1": {"state": ["stop", "arrow_go"], "time_index": [0, 2]},
        "4": {"state": ["go", "go", "go"]},
    });
    let scn = gpudrive::load(
        &write(dir.path(), "s.json", &v.to_string()),
        &opts(EgoPolicy::Sdc),
    )
    .unwrap()
    .remove(0)
    .scenario
    .unwrap();
    assert_eq!(scn.signals.len(), 1);
    assert_eq!(scn.signals[0].lane, "1");
    use SignalState::*;
    assert_eq!(scn.signals[0].states, vec![Stop, Unknown, Go]);
    v["tl_states"] = serde_json::json!({"1": {"state": ["stop", "purple", "go"]}});
    let e = load_err(&write(dir.path(), "bad.json", &v.to_string()));
    assert!(
        e.contains("tl_states.1.state[1]: unknown state \"purple\""),
        "{e}"
    );
}

#[test]
fn tiny_scene_and_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let good = write(dir.path(), "good.json", &tiny(3).to_string());
    let scn = gpudrive::load(&good, &opts(EgoPolicy::Sdc))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(scn.ego, 1);
    assert_eq!(scn.tracks[1].x, vec![10.0, 11.0, 12.0]);
    assert_eq!(scn.tracks[1].height, 1.5);
    assert_eq!(scn.lanes.len(), 1, "the one-point lane is dropped");
    assert_eq!(scn.lanes[0].id, "1");
    assert_eq!(
        scn.lanes[0].kind,
        planmae::scenario::LaneType::SurfaceStreet
    );
    assert_eq!(
        scn.lanes[0].left_boundary,
        planmae::scenario::BoundaryType::DoubleYellow
    );
    assert_eq!(
        scn.lanes[0].right_boundary,
        planmae::scenario::BoundaryType::RoadEdge
    );

    let e = load_err(&write(
        dir.path(),
        "trunc.json",
        &tiny(3).to_string()[..200],
    ));
    assert!(e.starts_with("malformed JSON at line 1 column 200"), "{e}");
    assert!(e.contains("objects[0]"), "{e}");
    let e = load_err(&write(dir.path(), "garbage.json", "{\"objects\": [}\n"));
    assert!(e.starts_with("malformed JSON at line 1 column"), "{e}");

    let e = load_err(&write(dir.path(), "short.json", &tiny(2).to_string()));
    assert_eq!(e, "objects[0].valid: 3 frames, expected 2 (as the ego)");

    let mut v = tiny(3);
    v["objects"][0]["position"].as_array_mut().unwrap().pop();
    let e = load_err(&write(dir.path(), "position.json", &v.to_string()));
    assert_eq!(e, "objects[0].position: 2 frames, expected 3 (as the ego)");

    let mut v = tiny(3);
    v["objects"][0]["heading"] = serde_json::json!([0.0, 0.0]);
    let e = load_err(&write(dir.path(), "heading.json", &v.to_string()));
    assert_eq!(e, "objects[0].heading: 2 frames, expected 3 (as the ego)");

    let mut v = tiny(3);
    v["metadata"]["sdc_track_index"] = serde_json::json!(80);
    let e = load_err(&write(dir.path(), "ego.json", &v.to_string()));
    assert_eq!(e, "metadata.sdc_track_index: 80 but 2 objects");
    let p = write(dir.path(), "ego.json", &v.to_string());
    let last = gpudrive::load(&p, &opts(EgoPolicy::Last))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(last.ego, 1, "EgoPolicy::Last ignores the index");

    let mut v = tiny(3);
    v["metadata"]
        .as_object_mut()
        .unwrap()
        .remove("sdc_track_index");
    let p = write(dir.path(), "noidx.json", &v.to_string());
    let scn = gpudrive::load(&p, &opts(EgoPolicy::Sdc))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(scn.ego, 1, "no index: the last object");

    let mut v = tiny(3);
    v["objects"] = serde_json::json!([]);
    let e = load_err(&write(dir.path(), "noobj.json", &v.to_string()));
    assert!(e.starts_with("field `objects`: empty"), "{e}");

    // Python writes NaN as a bare token.
    let text = tiny(3).to_string().replacen("\"x\":11.0", "\"x\":NaN", 1);
    assert!(text.contains("NaN"));
    let e = load_err(&write(dir.path(), "nan.json", &text));
    assert_eq!(e, "objects[1].position[1].x: NaN in a valid frame");
    // ... and in an invalid frame it is ignored.
    let mut v: serde_json::Value = serde_json::from_str(&text.replace("NaN", "null")).unwrap();
    v["objects"][1]["valid"][1] = serde_json::json!(false);
    let p = write(
        dir.path(),
        "nan-invalid.json",
        &v.to_string().replace("null", "NaN"),
    );
    let scn = gpudrive::load(&p, &opts(EgoPolicy::Sdc))
        .unwrap()
        .remove(0)
        .scenario
        .unwrap();
    assert_eq!(scn.tracks[1].x, vec![10.0, 0.0, 12.0]);

    let mut v = tiny(3);
    v["objects"][0].as_object_mut().unwrap().remove("valid");
    let e = load_err(&write(dir.path(), "novalid.json", &v.to_string()));
    assert_eq!(e, "objects[0].valid: missing");

    let mut v = tiny(3);
    v["objects"][1]["valid"] = serde_json::json!([true, "yes", true]);
    let e = load_err(&write(dir.path(), "badtype.json", &v.to_string()));
    assert!(
        e.starts_with("malformed JSON at line 1 column")
            && e.contains("objects[1]: invalid type: string \"yes\""),
        "{e}"
    );

    let mut v = tiny(3);
    v["objects"][1]["length"] = serde_json::json!(-1.0);
    let e = load_err(&write(dir.path(), "len.json", &v.to_string()));
    assert_eq!(e, "objects[1].length: -1 is not a finite size in metres");

    let mut v = tiny(3);
    v["roads"][0]["geometry"][1]["y"] = serde_json::Value::Null;
    let e = load_err(&write(dir.path(), "road.json", &v.to_string()));
    assert_eq!(e, "roads[0].geometry[1]: point (50, NaN) is not finite");

    let bad_dt = ImportOptions {
        dt: 0.05,
        ..opts(EgoPolicy::Sdc)
    };
    let r = gpudrive::load(&good, &bad_dt).unwrap().remove(0).scenario;
    assert!(format!("{:#}", r.unwrap_err()).contains("dt"));

    assert!(gpudrive::load(&dir.path().join("absent.json"), &opts(EgoPolicy::Sdc)).is_err());
}
