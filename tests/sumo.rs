//! The SUMO importer on a hand-written simulation and on the shipped data-sample.

use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use planmae::scenario::{
    self, sumo, BoundaryType, EgoPolicy, Format, ImportOptions, LaneType, Scenario,
};

fn opts(window: usize, stride: usize) -> ImportOptions {
    ImportOptions {
        ego: EgoPolicy::Sdc,
        window,
        stride,
        dt: 0.1,
    }
}

/// E1 (A -> B, a sidewalk and two car lanes), junction B with internal lanes, E2 (B -> C, two
/// lanes), E3 (C -> D, one fast lane) and E1r (B -> A, one lane, so E1 has an opposite edge).
const NET: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
    <location netOffset="100.00,200.00" convBoundary="0,0,300,0"/>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="10.00" length="10.00" shape="95.00,-4.80 105.00,-4.80"/>
        <lane id=":B_0_1" index="1" speed="10.00" length="10.00" shape="95.00,-1.60 105.00,-1.60"/>
    </edge>
    <edge id="E1" from="A" to="B" priority="1">
        <lane id="E1_0" index="0" allow="pedestrian" speed="2.00" length="95.00" shape="0.00,-7.00 95.00,-7.00"/>
        <lane id="E1_1" index="1" disallow="pedestrian" speed="13.89" length="95.00" shape="0.00,-4.80 95.00,-4.80"/>
        <lane id="E1_2" index="2" speed="13.89" length="95.00" shape="0.00,-1.60 95.00,-1.60"/>
    </edge>
    <edge id="E1r" from="B" to="A" priority="1">
        <lane id="E1r_0" index="0" allow="bicycle" speed="5.00" length="95.00" shape="95.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="E2" from="B" to="C" priority="1">
        <lane id="E2_0" index="0" speed="13.89" length="95.00" shape="105.00,-4.80 200.00,-4.80"/>
        <lane id="E2_1" index="1" speed="13.89" length="95.00" shape="105.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="E3" from="C" to="D" priority="1">
        <lane id="E3_0" index="0" speed="30.00" length="100.00" shape="200.00,-4.80 300.00,-4.80"/>
    </edge>
    <junction id="B" type="priority" x="100.00" y="0.00" incLanes="E1_1 E1_2" intLanes=":B_0_0 :B_0_1" shape=""/>
    <connection from="E1" to="E2" fromLane="1" toLane="0" via=":B_0_0" dir="s" state="M"/>
    <connection from="E1" to="E2" fromLane="2" toLane="1" via=":B_0_1" dir="s" state="M"/>
    <connection from=":B_0" to="E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2" to="E3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
"#;

const ROUTES: &str = r#"<routes>
    <vType id="car" vClass="passenger" length="4.00" width="2.00"/>
    <vType id="bike" vClass="bicycle"/>
    <route id="r_bike" edges="E1r"/>
    <vehicle id="v0" type="car" depart="0.00">
        <route edges="E1 E2 E3"/>
    </vehicle>
    <vehicle id="v1" depart="0.00">
        <route edges="E1 E2"/>
    </vehicle>
    <vehicle id="b0" type="bike" depart="0.00" route="r_bike"/>
</routes>
"#;

/// 20 timesteps at `dt`: v0 drives east at 10 m/s over E1_1, :B_0_0, E2_0; v1 (SUMO's default
/// type) is there for frames 0..5 only, heading north-east; b0 rides west on E1r_0.
fn fcd(dt: f64, v0_lane_override: Option<&str>) -> String {
    let mut s = String::from("<fcd-export>\n");
    for k in 0..20 {
        let t = k as f64 * dt;
        s += &format!("  <timestep time=\"{t:.2}\">\n");
        let x = 80.0 + k as f64;
        let lane = match k {
            0..=9 => "E1_1",
            10..=14 => ":B_0_0",
            _ => "E2_0",
        };
        let lane = v0_lane_override.unwrap_or(lane);
        s += &format!(
            "    <vehicle id=\"v0\" x=\"{x:.2}\" y=\"-4.80\" angle=\"90.00\" type=\"car\" speed=\"10.00\" pos=\"1\" lane=\"{lane}\" slope=\"0.00\" acceleration=\"0.00\"/>\n"
        );
        if k < 5 {
            s += "    <vehicle id=\"v1\" x=\"50.00\" y=\"-1.60\" angle=\"45.00\" type=\"DEFAULT_VEHTYPE\" speed=\"2.00\" lane=\"E1_2\"/>\n";
        }
        s += &format!(
            "    <vehicle id=\"b0\" x=\"{:.2}\" y=\"1.60\" angle=\"270.00\" type=\"bike\" speed=\"4.00\" lane=\"E1r_0\"/>\n",
            60.0 - 0.4 * k as f64
        );
        s += "  </timestep>\n";
    }
    s + "</fcd-export>\n"
}

fn write_sim(dir: &Path, net: &str, routes: &str, fcd: &str) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("tiny.net.xml"), net).unwrap();
    std::fs::write(dir.join("tiny.rou.xml"), routes).unwrap();
    std::fs::write(dir.join("fcd.xml"), fcd).unwrap();
}

fn tiny() -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("tiny-sim");
    write_sim(&dir, NET, ROUTES, &fcd(0.1, None));
    (tmp, dir)
}

fn scenarios(dir: &Path, o: &ImportOptions) -> Vec<Scenario> {
    sumo::load(dir, o)
        .unwrap()
        .into_iter()
        .map(|l| l.scenario.unwrap_or_else(|e| panic!("{}: {e:#}", l.record)))
        .collect()
}

fn err_of(dir: &Path, o: &ImportOptions) -> String {
    format!("{:#}", sumo::load(dir, o).expect_err("import should fail"))
}

#[test]
fn heading_conversion() {
    for (deg, want) in [
        (0.0, PI / 2.0),
        (90.0, 0.0),
        (180.0, -PI / 2.0),
        (45.0, PI / 4.0),
        (270.0, PI),
    ] {
        let h = sumo::sumo_heading(deg);
        let d = planmae::geometry::wrap_angle(h - want);
        assert!(d.abs() < 1e-9, "angle {deg} -> {h}, want {want}");
    }
}

#[test]
fn tiny_tracks_centres_and_velocities() {
    let (_tmp, dir) = tiny();
    let all = scenarios(&dir, &opts(10, 5));
    let s0 = all
        .iter()
        .find(|s| s.id == "tiny-sim/v0/0")
        .expect("window of v0 at 0");
    assert_eq!(s0.group.as_deref(), Some("tiny-sim"));
    assert_eq!(s0.dt, 0.1);
    let ego = &s0.tracks[s0.ego];
    assert_eq!(ego.id, "v0");
    assert_eq!(
        (ego.length, ego.width, ego.height),
        (4.0, 2.0, 1.5),
        "vType sizes, SUMO default height"
    );
    assert!(ego.valid.iter().all(|&v| v));
    // Front bumper at x = 80 + k, heading east: the centre is 2 m behind it.
    for k in 0..10 {
        assert!(
            (ego.x[k] - (78.0 + k as f64)).abs() < 1e-9,
            "x[{k}] = {}",
            ego.x[k]
        );
        assert!((ego.y[k] + 4.8).abs() < 1e-9);
        assert!(ego.heading[k].abs() < 1e-6);
        assert!((ego.vx[k] - 10.0).abs() < 1e-5 && ego.vy[k].abs() < 1e-5);
    }
    let v1 = s0
        .tracks
        .iter()
        .find(|t| t.id == "v1")
        .expect("v1 is within 150 m");
    assert_eq!((v1.length, v1.width), (5.0, 1.8), "SUMO passenger defaults");
    assert_eq!(v1.valid.iter().filter(|&&v| v).count(), 5);
    let h = PI / 4.0;
    assert!((v1.heading[0] - h).abs() < 1e-6);
    assert!(
        (v1.x[0] - (50.0 - 2.5 * h.cos())).abs() < 1e-5,
        "centre behind the front, north-east"
    );
    assert!((v1.y[0] - (-1.6 - 2.5 * h.sin())).abs() < 1e-5);
    assert!((v1.vx[0] - 2.0 * h.cos()).abs() < 1e-5 && (v1.vy[0] - 2.0 * h.sin()).abs() < 1e-5);
    let b0 = s0.tracks.iter().find(|t| t.id == "b0").unwrap();
    assert_eq!(b0.kind, scenario::AgentType::Cyclist);
    assert!((b0.length - 1.6).abs() < 1e-9);
    assert!(
        (b0.x[0] - 60.8).abs() < 1e-5,
        "heading west: centre east of the front"
    );
}

#[test]
fn tiny_lanes_graph_and_boundaries() {
    let (_tmp, dir) = tiny();
    let s = &scenarios(&dir, &opts(10, 5))[0];
    let lanes: HashMap<&str, &scenario::Lane> =
        s.lanes.iter().map(|l| (l.id.as_str(), l)).collect();
    assert!(!lanes.contains_key("E1_0"), "the sidewalk is not a lane");
    for id in [
        "E1_1", "E1_2", ":B_0_0", ":B_0_1", "E2_0", "E2_1", "E3_0", "E1r_0",
    ] {
        assert!(lanes.contains_key(id), "{id} missing");
    }
    assert_eq!(lanes["E1_1"].successors, vec![":B_0_0"]);
    assert_eq!(lanes[":B_0_0"].predecessors, vec!["E1_1"]);
    assert_eq!(lanes[":B_0_0"].successors, vec!["E2_0"]);
    assert_eq!(
        lanes[":B_0_1"].successors,
        vec!["E2_1"],
        "via -> to when no internal connection"
    );
    assert_eq!(
        lanes["E2_0"].successors,
        vec!["E3_0"],
        "direct connection without via"
    );
    assert_eq!(lanes["E3_0"].predecessors, vec!["E2_0"]);
    assert_eq!(lanes["E1_1"].kind, LaneType::SurfaceStreet);
    assert_eq!(lanes["E3_0"].kind, LaneType::Freeway);
    assert_eq!(lanes["E1r_0"].kind, LaneType::BikeLane);
    assert_eq!(lanes["E1_1"].speed_limit, Some(13.89));
    // Rightmost kept lane meets the road edge; E1 has an opposite edge, E2 has none.
    assert_eq!(lanes["E1_1"].right_boundary, BoundaryType::RoadEdge);
    assert_eq!(lanes["E1_1"].left_boundary, BoundaryType::BrokenWhite);
    assert_eq!(lanes["E1_2"].right_boundary, BoundaryType::BrokenWhite);
    assert_eq!(lanes["E1_2"].left_boundary, BoundaryType::SolidYellow);
    assert_eq!(lanes["E2_1"].left_boundary, BoundaryType::RoadEdge);
    assert_eq!(lanes[":B_0_0"].left_boundary, BoundaryType::Unknown);
    assert_eq!(lanes[":B_0_0"].right_boundary, BoundaryType::Unknown);
}

#[test]
fn tiny_route_and_window_count() {
    let (_tmp, dir) = tiny();
    let all = scenarios(&dir, &opts(10, 5));
    // Only v0 is a passenger car present in whole windows (v1 leaves at frame 5, b0 is a bike).
    let ids: Vec<&str> = all.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(
        ids,
        vec!["tiny-sim/v0/0", "tiny-sim/v0/5", "tiny-sim/v0/10"]
    );
    assert_eq!(
        all[0].route.as_deref().unwrap(),
        ["E1_1", ":B_0_0", "E2_0", "E3_0"]
    );
    // From frame 10 the ego is already in the junction.
    assert_eq!(all[2].route.as_deref().unwrap(), [":B_0_0", "E2_0", "E3_0"]);
    assert_eq!(scenarios(&dir, &opts(10, 3)).len(), 4, "starts 0, 3, 6, 9");
    assert_eq!(scenarios(&dir, &opts(20, 1)).len(), 1);
    // A simulation without any whole window is an error (listed as skipped), not silence.
    assert!(err_of(&dir, &opts(21, 1)).starts_with("no window to pack: 20 timesteps"));
    // Records name the ego and frames.
    let loaded = sumo::load(&dir, &opts(10, 5)).unwrap();
    assert_eq!(loaded[1].record, "ego v0 frames 5..15");
}

/// `sumo-generate.sh --stops/--speed-factors` give vehicles a `speedFactor` and a `<stop>`
/// beside the route: the import reads the same scenarios.
#[test]
fn routes_with_stops_and_speed_factors_read_the_same() {
    let (_tmp, dir) = tiny();
    let plain = scenarios(&dir, &opts(10, 5));
    let edited = ROUTES.replace(
        r#"<vehicle id="v0" type="car" depart="0.00">
        <route edges="E1 E2 E3"/>"#,
        r#"<vehicle speedFactor="0.612" id="v0" type="car" depart="0.00">
        <route edges="E1 E2 E3"/>
        <stop lane="E2_0" endPos="40.0" duration="31.5" parking="false"/>"#,
    );
    assert_ne!(edited, ROUTES);
    std::fs::write(dir.join("tiny.rou.xml"), edited).unwrap();
    let with_stops = scenarios(&dir, &opts(10, 5));
    assert_eq!(with_stops.len(), plain.len());
    for (a, b) in plain.iter().zip(&with_stops) {
        assert_eq!(a.id, b.id);
        assert_eq!(a.route, b.route);
    }
}

#[test]
fn tiny_route_bridges_gaps_in_the_samples() {
    let tmp = tempfile::tempdir().unwrap();
    // The junction lane is passed between two samples.
    let d = tmp.path().join("skip");
    write_sim(
        &d,
        NET,
        ROUTES,
        &fcd(0.1, None).replace("lane=\":B_0_0\"", "lane=\"E1_1\""),
    );
    let s = &scenarios(&d, &opts(20, 1))[0];
    assert_eq!(
        s.route.as_deref().unwrap(),
        ["E1_1", ":B_0_0", "E2_0", "E3_0"]
    );
    // A lane change right at the junction exit: E2_1 has no link to E3, so the route changes
    // back and the repeated E2_0 is cut to its first visit.
    let d = tmp.path().join("change");
    write_sim(
        &d,
        NET,
        ROUTES,
        &fcd(0.1, None).replace("lane=\"E2_0\"", "lane=\"E2_1\""),
    );
    let s = &scenarios(&d, &opts(20, 1))[0];
    assert_eq!(
        s.route.as_deref().unwrap(),
        ["E1_1", ":B_0_0", "E2_0", "E3_0"]
    );
    // Without a route in the routes file, the route is what was driven.
    let d = tmp.path().join("noroute");
    write_sim(
        &d,
        NET,
        &ROUTES.replace("<route edges=\"E1 E2 E3\"/>", ""),
        &fcd(0.1, None),
    );
    let s = &scenarios(&d, &opts(20, 1))[0];
    assert_eq!(s.route.as_deref().unwrap(), ["E1_1", ":B_0_0", "E2_0"]);
}

#[test]
fn tiny_gzipped_fcd_reads_the_same() {
    use std::io::Write;
    let (_tmp, dir) = tiny();
    let plain = scenarios(&dir, &opts(10, 5));
    let text = std::fs::read(dir.join("fcd.xml")).unwrap();
    std::fs::remove_file(dir.join("fcd.xml")).unwrap();
    let mut gz = flate2::write::GzEncoder::new(
        std::fs::File::create(dir.join("fcd.xml.gz")).unwrap(),
        flate2::Compression::default(),
    );
    gz.write_all(&text).unwrap();
    gz.finish().unwrap();
    assert_eq!(scenarios(&dir, &opts(10, 5)), plain);
}

#[test]
fn tiny_errors_name_file_and_field() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("dt");
    write_sim(&d, NET, ROUTES, &fcd(0.5, None));
    let e = err_of(&d, &opts(10, 5));
    assert!(
        e.contains("fcd.xml") && e.contains("`dt`") && e.contains("0.5"),
        "{e}"
    );

    let d = tmp.path().join("badxml");
    let broken = NET.replace("<edge id=\"E2\" from=\"B\"", "<edge id=\"E2\" from=B");
    write_sim(&d, &broken, ROUTES, &fcd(0.1, None));
    let e = err_of(&d, &opts(10, 5));
    assert!(
        e.contains("tiny.net.xml line 16") && e.contains("<edge>") && e.contains("attribute"),
        "{e}"
    );
    let d = tmp.path().join("badxml2");
    let broken = NET.replacen(
        "    </edge>\n    <edge id=\"E3\"",
        "    </edg>\n    <edge id=\"E3\"",
        1,
    );
    assert_ne!(broken, NET);
    write_sim(&d, &broken, ROUTES, &fcd(0.1, None));
    let e = err_of(&d, &opts(10, 5));
    assert!(
        e.contains("tiny.net.xml line 19") && e.contains("malformed XML"),
        "{e}"
    );

    let d = tmp.path().join("badlane");
    write_sim(&d, NET, ROUTES, &fcd(0.1, Some("nowhere_0")));
    let e = err_of(&d, &opts(10, 5));
    assert!(
        e.contains("vehicle v0") && e.contains("`lane`") && e.contains("nowhere_0"),
        "{e}"
    );

    let d = tmp.path().join("nofcd");
    write_sim(&d, NET, ROUTES, "");
    std::fs::remove_file(d.join("fcd.xml")).unwrap();
    let e = err_of(&d, &opts(10, 5));
    assert!(e.contains("no FCD file"), "{e}");

    let d = tmp.path().join("badnum");
    write_sim(
        &d,
        NET,
        ROUTES,
        &fcd(0.1, None).replacen("x=\"80.00\"", "x=\"eighty\"", 1),
    );
    let e = err_of(&d, &opts(10, 5));
    assert!(
        e.contains("fcd.xml line 3") && e.contains("field `x`") && e.contains("v0"),
        "{e}"
    );

    let d = tmp.path().join("badroute");
    write_sim(
        &d,
        NET,
        &ROUTES.replace("route=\"r_bike\"", "route=\"r_none\""),
        &fcd(0.1, None),
    );
    let e = err_of(&d, &opts(10, 5));
    assert!(
        e.contains("tiny.rou.xml") && e.contains("b0") && e.contains("r_none"),
        "{e}"
    );
}

#[test]
fn discover_finds_simulation_dirs() {
    let (tmp, dir) = tiny();
    let found = scenario::discover(&[tmp.path().to_path_buf()], Format::Sumo).unwrap();
    assert_eq!(found, vec![dir.clone()]);
    assert!(sumo::is_simulation_dir(&dir));
    assert!(!sumo::is_simulation_dir(tmp.path()));
}

fn data_sample() -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("data-sample/sumo/grid-s3");
    if p.is_dir() {
        Some(p)
    } else {
        println!("skipped: data-sample/sumo/grid-s3 not present");
        None
    }
}

#[test]
fn data_sample_windows_are_consistent() {
    let Some(dir) = data_sample() else { return };
    let n = check_windows(&dir);
    assert!(n >= 100, "only {n} windows");
}

/// The demo's split as `scripts/demo.sh` loads it (`--preset data-sample/split.json`): whole
/// simulations a split, the test simulation in no other, and the drivers `data-sample/README.md`
/// describes (own desired speeds and parked cars in training only).
#[test]
fn data_sample_split_is_by_simulation() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let split = root.join("data-sample/split.json").display().to_string();
    let cfg = planmae::config::Config::load_with_presets(
        &root.join("configs/cpu-small.json"),
        &[split],
        &[],
    )
    .unwrap();
    assert_eq!(cfg.pack.split.train, 1.0, "ungrouped simulations train");
    let sims = scenario::discover(&[root.join("data-sample/sumo")], Format::Sumo).unwrap();
    let mut by_split: HashMap<String, Vec<String>> = HashMap::new();
    for d in &sims {
        let name = d.file_name().unwrap().to_string_lossy().into_owned();
        let s = cfg
            .pack
            .split_groups
            .get(&name)
            .cloned()
            .unwrap_or("train".into());
        let meta: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(d.join("meta.json")).unwrap()).unwrap();
        assert_eq!(
            meta["speed_factors"].is_null(),
            s != "train",
            "{name} ({s}): speed factors {}",
            meta["speed_factors"]
        );
        let parked = meta["parked_cars"].as_u64().unwrap_or(0);
        assert_eq!(
            parked > 0,
            s == "train",
            "{name} ({s}): {parked} parked cars"
        );
        by_split.entry(s).or_default().push(name);
    }
    for g in cfg.pack.split_groups.keys() {
        assert!(
            root.join("data-sample/sumo").join(g).is_dir(),
            "split.json names missing {g}"
        );
    }
    let mut got: Vec<(String, Vec<String>)> = by_split.into_iter().collect();
    got.iter_mut().for_each(|(_, v)| v.sort());
    got.sort();
    let want = [
        ("test", vec!["grid-s8"]),
        ("train", vec!["grid-s1", "grid-s2"]),
        ("val", vec!["grid-s3", "grid-s4"]),
    ]
    .map(|(s, v)| {
        (
            s.to_string(),
            v.into_iter().map(String::from).collect::<Vec<_>>(),
        )
    });
    assert_eq!(got, want);
}

/// The training simulations' parked cars (`sumo-generate.sh --parked`) as `pack` reads them:
/// as many as meta.json says, each standing in every frame of every window it is in, at the
/// kerb (2.5-4 m from the nearest lane centreline: SUMO parks them 3.2 m off their lane's; a
/// driving ego is within 0.5 m), and egos of some windows: cars that stand with no red light or
/// leader to explain it and stay.
#[test]
fn data_sample_parked_cars_stand_at_the_kerb() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("data-sample/sumo/grid-s1");
    if !dir.is_dir() {
        println!("skipped: {} not present", dir.display());
        return;
    }
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("meta.json")).unwrap()).unwrap();
    let parked = meta["parked_cars"].as_u64().unwrap() as usize;
    assert!(parked > 0);
    let loaded = sumo::load(&dir, &opts(91, 100)).unwrap();
    let mut seen = std::collections::HashSet::new();
    let mut as_ego = 0;
    for l in &loaded {
        let s = l.scenario.as_ref().unwrap();
        as_ego += s.tracks[s.ego].id.starts_with("parked") as usize;
        for t in s.tracks.iter().filter(|t| t.id.starts_with("parked")) {
            seen.insert(t.id.clone());
            let f0 = t.valid.iter().position(|&v| v).unwrap();
            for f in (0..t.valid.len()).filter(|&f| t.valid[f]) {
                assert_eq!(t.vx[f].hypot(t.vy[f]), 0.0, "{} moves", t.id);
                assert_eq!((t.x[f], t.y[f]), (t.x[f0], t.y[f0]), "{} moves", t.id);
            }
            let near = lane_distance(s, [t.x[f0], t.y[f0]]);
            assert!(
                (2.5..4.0).contains(&near),
                "{} is {near:.2} m from a lane",
                t.id
            );
        }
    }
    assert_eq!(seen.len(), parked, "parked cars: {seen:?}");
    assert!(as_ego > 0, "no window has a parked ego");
    // The check's yardstick: a driving ego is on a centreline.
    let s = loaded
        .iter()
        .map(|l| l.scenario.as_ref().unwrap())
        .find(|s| !s.tracks[s.ego].id.starts_with("parked"))
        .unwrap();
    let e = &s.tracks[s.ego];
    assert!(lane_distance(s, [e.x[40], e.y[40]]) < 0.5);
}

/// Metres from `p` to the nearest lane centreline of `s`.
fn lane_distance(s: &Scenario, p: [f64; 2]) -> f64 {
    use planmae::geometry::{arc_lengths, project};
    s.lanes
        .iter()
        .map(|lane| project(&lane.centerline, &arc_lengths(&lane.centerline), p).1)
        .fold(f64::INFINITY, f64::min)
}

/// The same invariants on other simulations: `PLANMAE_SUMO_DIRS=/tmp/sumo-monaco cargo test
/// --release --test sumo -- --ignored other_simulations_are_consistent`.
#[test]
#[ignore]
fn other_simulations_are_consistent() {
    let dirs = std::env::var("PLANMAE_SUMO_DIRS").expect("set PLANMAE_SUMO_DIRS");
    for d in dirs.split(':') {
        let n = check_windows(Path::new(d));
        println!("{d}: {n} windows consistent");
        assert!(n > 0);
    }
}

/// Checks every window of a simulation; returns how many there are.
fn check_windows(dir: &Path) -> usize {
    let group = dir.file_name().unwrap().to_string_lossy().into_owned();
    let o = opts(91, 10);
    let loaded = sumo::load(dir, &o).unwrap();
    let mut per_start: HashMap<String, usize> = HashMap::new();
    for l in &loaded {
        let s = l
            .scenario
            .as_ref()
            .unwrap_or_else(|e| panic!("{}: {e:#}", l.record));
        s.validate().unwrap();
        assert_eq!(s.group.as_deref(), Some(group.as_str()));
        assert_eq!(s.num_frames(), 91);
        let ego = &s.tracks[s.ego];
        assert!(
            ego.valid.iter().all(|&v| v),
            "{}: ego not valid in all frames",
            s.id
        );
        assert_eq!(ego.kind, scenario::AgentType::Vehicle);
        // The ego moves consistently with its velocity (centre, not front, at every frame).
        for f in 1..91 {
            let step =
                ((ego.x[f] - ego.x[f - 1]).powi(2) + (ego.y[f] - ego.y[f - 1]).powi(2)).sqrt();
            assert!(step < 0.1 * 40.0, "{}: jump of {step} m at frame {f}", s.id);
        }
        assert!(!s.lanes.is_empty());
        let lanes: HashMap<&str, &scenario::Lane> =
            s.lanes.iter().map(|l| (l.id.as_str(), l)).collect();
        let route = s.route.as_ref().expect("SUMO windows carry a route");
        assert!(!route.is_empty(), "{}: empty route", s.id);
        let edge_of = |id: &str| id.rsplit_once('_').map(|(e, _)| e.to_string()).unwrap();
        for w in route.windows(2) {
            let a = lanes
                .get(w[0].as_str())
                .unwrap_or_else(|| panic!("{}: route lane {} not in lanes", s.id, w[0]));
            assert!(
                lanes.contains_key(w[1].as_str()),
                "{}: route lane {} not in lanes",
                s.id,
                w[1]
            );
            let linked = a.successors.contains(&w[1]);
            let lane_change = edge_of(&w[0]) == edge_of(&w[1]);
            assert!(
                linked || lane_change,
                "{}: route step {} -> {} is neither a link nor a lane change",
                s.id,
                w[0],
                w[1]
            );
        }
        // The ego's first position lies on (near) the first route lane.
        let first = lanes[route[0].as_str()];
        let cum = planmae::geometry::arc_lengths(&first.centerline);
        let (_, d, _) = planmae::geometry::project(&first.centerline, &cum, [ego.x[0], ego.y[0]]);
        assert!(d < 3.0, "{}: ego {d} m from its first route lane", s.id);
        let start = s.id.rsplit('/').next().unwrap().to_string();
        *per_start.entry(start).or_default() += 1;
    }
    assert!(per_start.values().all(|&n| n <= sumo::EGOS_PER_WINDOW));
    // Deterministic: a second import gives the same windows.
    let again = sumo::load(dir, &o).unwrap();
    assert_eq!(again.len(), loaded.len());
    let k = loaded.len() / 2;
    assert_eq!(
        again[k].scenario.as_ref().unwrap(),
        loaded[k].scenario.as_ref().unwrap()
    );
    loaded.len()
}

/// Throughput figure for the report: `cargo test --release --test sumo -- --ignored --nocapture`.
/// `PLANMAE_SUMO_DIRS` (colon-separated) overrides the data-sample directories.
#[test]
#[ignore]
fn import_throughput() {
    let dirs: Vec<PathBuf> = match std::env::var("PLANMAE_SUMO_DIRS") {
        Ok(v) => v.split(':').map(PathBuf::from).collect(),
        Err(_) => {
            let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("data-sample/sumo");
            scenario::discover(&[root], Format::Sumo).unwrap()
        }
    };
    let o = opts(91, 10);
    let (mut total, mut tracks, mut lanes, mut route_m) = (0usize, 0usize, 0usize, 0.0f64);
    let t0 = std::time::Instant::now();
    for d in &dirs {
        let t = std::time::Instant::now();
        let mut n = 0;
        sumo::load_each(d, &o, |l| {
            let s = l.scenario?;
            tracks += s.tracks.len();
            lanes += s.lanes.len();
            let by_id: HashMap<&str, &scenario::Lane> =
                s.lanes.iter().map(|l| (l.id.as_str(), l)).collect();
            route_m += s
                .route
                .iter()
                .flatten()
                .map(|id| planmae::geometry::polyline_length(&by_id[id.as_str()].centerline))
                .sum::<f64>();
            n += 1;
            Ok(())
        })
        .unwrap();
        println!(
            "{}: {n} windows in {:.2} s",
            d.display(),
            t.elapsed().as_secs_f64()
        );
        total += n;
    }
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "total {total} windows in {secs:.2} s = {:.0} windows/s; mean {:.1} tracks, {:.1} lanes, route {:.0} m per window",
        total as f64 / secs,
        tracks as f64 / total.max(1) as f64,
        lanes as f64 / total.max(1) as f64,
        route_m / total.max(1) as f64
    );
    assert!(total > 0);
}

/// The tiny net with junction B signal-controlled: link 0 is E1_1 -> E2_0 via :B_0_0, link 1
/// E1_2 -> E2_1 via :B_0_1.
fn signalled_net() -> String {
    NET.replace(
        r#"via=":B_0_0" dir="s" state="M"/>"#,
        r#"via=":B_0_0" tl="B" linkIndex="0" dir="s" state="O"/>"#,
    )
    .replace(
        r#"via=":B_0_1" dir="s" state="M"/>"#,
        r#"via=":B_0_1" tl="B" linkIndex="1" dir="s" state="O"/>"#,
    )
}

#[test]
fn signals_follow_the_switch_times_per_link() {
    let (_tmp, dir) = tiny();
    std::fs::write(dir.join("tiny.net.xml"), signalled_net()).unwrap();
    // Red for link 0 until 0.5 s, then green; link 1 yellow then red.
    std::fs::write(
        dir.join("tls.xml"),
        r#"<tlsStates>
    <tlsState time="0.00" id="B" programID="0" phase="0" state="ry"/>
    <tlsState time="0.50" id="B" programID="0" phase="1" state="Gr"/>
</tlsStates>
"#,
    )
    .unwrap();
    let all = scenarios(&dir, &opts(10, 5));
    let s0 = &all[0];
    use planmae::scenario::SignalState::*;
    let of = |s: &Scenario, lane: &str| {
        s.signals
            .iter()
            .find(|g| g.lane == lane)
            .unwrap_or_else(|| panic!("no signal on {lane}: {:?}", s.signals))
            .states
            .clone()
    };
    let mut want = vec![Stop; 5];
    want.extend(vec![Go; 5]);
    assert_eq!(of(s0, ":B_0_0"), want, "frames 0..10 at 0.1 s");
    assert_eq!(of(s0, ":B_0_1")[..5], [Caution; 5]);
    assert_eq!(of(s0, ":B_0_1")[5..], [Stop; 5]);
    assert_eq!(s0.signals.len(), 2, "only the two via lanes carry a light");
    // The window starting at frame 5 sees green from its first frame.
    assert_eq!(of(&all[1], ":B_0_0"), vec![Go; 10]);
    // A JSON round trip keeps them.
    let text = serde_json::to_string(s0).unwrap();
    let back: Scenario = serde_json::from_str(&text).unwrap();
    assert_eq!(back.signals, s0.signals);

    // Without a tls file nothing is signalled; a bad state character names file and field.
    std::fs::remove_file(dir.join("tls.xml")).unwrap();
    assert!(scenarios(&dir, &opts(10, 5))[0].signals.is_empty());
    std::fs::write(
        dir.join("tls.xml"),
        r#"<tlsStates><tlsState time="0.00" id="B" state="Gx"/></tlsStates>"#,
    )
    .unwrap();
    let e = err_of(&dir, &opts(10, 5));
    assert!(
        e.contains("tls.xml line 1") && e.contains("field `state`"),
        "{e}"
    );
}

#[test]
fn signal_column_is_the_lights_colour_at_the_current_frame() {
    let (_tmp, dir) = tiny();
    std::fs::write(dir.join("tiny.net.xml"), signalled_net()).unwrap();
    std::fs::write(
        dir.join("tls.xml"),
        r#"<tlsStates><tlsState time="0.00" id="B" state="rG"/><tlsState time="0.45" id="B" state="yG"/></tlsStates>"#,
    )
    .unwrap();
    let cfg = planmae::config::Config::load(Path::new("configs/test-tiny.json"), &[]).unwrap();
    // The tiny FCD has 20 frames: shrink the config's window to 10.
    let mut d = cfg.data.clone();
    d.history = 4;
    d.future = 5;
    d.lanes = 16; // every piece of the tiny net, the junction's among them
    let s = &scenarios(&dir, &opts(10, 10))[0];
    let graph = planmae::scenario::lanegraph::LaneGraph::new(&s.lanes);
    let sample = planmae::features::extract::extract(s, &graph, s.ego, 0, &d).unwrap();
    let (m, p) = (d.lanes, d.lane_points);
    let mut seen = std::collections::BTreeSet::new();
    for k in 0..m * p {
        if sample.map_mask[k] == 1 {
            seen.insert(sample.map[k * 8 + 7] as i32);
        }
    }
    // Current frame 4 (0.4 s): :B_0_0 still red (3), :B_0_1 green (1), the rest none (0).
    assert_eq!(seen.into_iter().collect::<Vec<_>>(), vec![0, 1, 3]);
}
