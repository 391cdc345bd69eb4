//! The `--format womd` importer on synthetic TFRecord files built here and on the real WOMD file
//! in ../shared/data (skipped when absent).

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use planmae::scenario::womd::{self, proto, tfrecord};
use planmae::scenario::{
    AgentType, BoundaryType, EgoPolicy, ImportOptions, Lane, LaneSignal, LaneType, Loaded,
    Scenario, SignalState, Track, FORMAT_TAG,
};
use prost::Message;

const REAL: &str = "../shared/data/womd-scenario/motion_data_one_scenario.tfrecord";

fn opts() -> ImportOptions {
    ImportOptions {
        ego: EgoPolicy::Sdc,
        window: 11,
        stride: 1,
        dt: 0.1,
    }
}

const N: usize = 11;

fn state(x: f64, y: f64, len: f32, valid: bool) -> proto::ObjectState {
    proto::ObjectState {
        center_x: Some(x),
        center_y: Some(y),
        center_z: Some(1.0),
        length: Some(len),
        width: Some(len / 2.0),
        height: Some(1.5),
        heading: Some(0.25),
        velocity_x: Some(10.0),
        velocity_y: Some(-1.0),
        valid: Some(valid),
    }
}

fn point(x: f64, y: f64) -> proto::MapPoint {
    proto::MapPoint {
        x: Some(x),
        y: Some(y),
        z: Some(0.0),
    }
}

fn segment(a: i32, b: i32, feature: i64, kind: i32) -> proto::BoundarySegment {
    proto::BoundarySegment {
        lane_start_index: Some(a),
        lane_end_index: Some(b),
        boundary_feature_id: Some(feature),
        boundary_type: Some(kind),
    }
}

fn feature(id: i64, data: proto::FeatureData) -> proto::MapFeature {
    proto::MapFeature {
        id: Some(id),
        feature_data: Some(data),
    }
}

fn lane(
    points: &[(f64, f64)],
    kind: i32,
    mph: f64,
    entry: &[i64],
    exit: &[i64],
) -> proto::LaneCenter {
    proto::LaneCenter {
        speed_limit_mph: Some(mph),
        r#type: Some(kind),
        interpolating: Some(false),
        polyline: points.iter().map(|&(x, y)| point(x, y)).collect(),
        entry_lanes: entry.to_vec(),
        exit_lanes: exit.to_vec(),
        left_boundaries: vec![],
        right_boundaries: vec![],
    }
}

/// Three tracks over 11 frames at 10 Hz and a small map with every boundary case.
fn synthetic(id: &str) -> proto::Scenario {
    let ego = proto::Track {
        id: Some(7),
        object_type: Some(1),
        // Size 4.5 at the current frame (5), 4.0 elsewhere: the current frame must win.
        states: (0..N)
            .map(|f| {
                state(
                    f as f64,
                    2.0 * f as f64,
                    if f == 5 { 4.5 } else { 4.0 },
                    true,
                )
            })
            .collect(),
    };
    let ped = proto::Track {
        id: Some(8),
        object_type: Some(2),
        // Invalid at the current frame, so the size is the max over valid frames (0.9 at f=8);
        // invalid frames carry junk (including NaN) that must come out as 0.
        states: (0..N)
            .map(|f| match f {
                5 => state(f64::NAN, 99.0, 7.0, false),
                9 => state(99.0, 99.0, 9.0, false),
                8 => state(1.0, 1.0, 0.9, true),
                _ => state(1.0, 1.0, 0.5, true),
            })
            .collect(),
    };
    let unset = proto::Track {
        id: Some(9),
        object_type: Some(0),
        states: (0..N).map(|_| state(3.0, 3.0, 1.0, true)).collect(),
    };
    let mut l1 = lane(
        &[
            (0.0, 0.0),
            (10.0, 0.0),
            (20.0, 0.0),
            (30.0, 0.0),
            (40.0, 0.0),
        ],
        2,
        25.0,
        &[],
        &[2, 3, 999, 2],
    );
    // Middle vertex is 2: the second left segment covers it.
    l1.left_boundaries = vec![segment(0, 1, 102, 1), segment(1, 4, 100, 7)];
    // A road edge is recorded with TYPE_UNKNOWN; the feature kind decides.
    l1.right_boundaries = vec![segment(0, 4, 101, 0)];
    let mut l2 = lane(&[(40.0, 0.0), (40.0, 0.0), (50.0, 5.0)], 1, 0.0, &[1], &[]);
    // No segment covers the middle: the first is used, and its unknown type falls back to the
    // road line's own type.
    l2.left_boundaries = vec![segment(1, 1, 102, 0), segment(2, 2, 100, 7)];
    let l3 = lane(&[(5.0, 5.0), (5.0, 5.0)], 2, 25.0, &[1], &[]);
    proto::Scenario {
        scenario_id: Some(id.to_string()),
        timestamps_seconds: (0..N).map(|f| 3.0 + f as f64 * 0.1).collect(),
        current_time_index: Some(5),
        tracks: vec![ego, ped, unset],
        map_features: vec![
            feature(
                100,
                proto::FeatureData::RoadLine(proto::RoadLine { r#type: Some(7) }),
            ),
            feature(1, proto::FeatureData::Lane(l1)),
            feature(
                101,
                proto::FeatureData::RoadEdge(proto::RoadEdge { r#type: Some(1) }),
            ),
            feature(2, proto::FeatureData::Lane(l2)),
            feature(
                102,
                proto::FeatureData::RoadLine(proto::RoadLine { r#type: Some(1) }),
            ),
            feature(3, proto::FeatureData::Lane(l3)),
        ],
        sdc_track_index: Some(0),
        // Lane 1 green but red at frame 2; a light on lane 999 (not in the map) is dropped.
        dynamic_map_states: (0..N)
            .map(|f| proto::DynamicMapState {
                lane_states: vec![
                    proto::TrafficSignalLaneState {
                        lane: Some(1),
                        state: Some(if f == 2 { 4 } else { 6 }),
                    },
                    proto::TrafficSignalLaneState {
                        lane: Some(999),
                        state: Some(5),
                    },
                ],
            })
            .collect(),
    }
}

fn expected(id: &str) -> Scenario {
    let ego = Track {
        id: "7".into(),
        kind: AgentType::Vehicle,
        length: 4.5,
        width: 2.25,
        height: 1.5,
        valid: vec![true; N],
        x: (0..N).map(|f| f as f64).collect(),
        y: (0..N).map(|f| 2.0 * f as f64).collect(),
        heading: vec![0.25; N],
        vx: vec![10.0; N],
        vy: vec![-1.0; N],
    };
    let valid: Vec<bool> = (0..N).map(|f| f != 5 && f != 9).collect();
    let on = |v: f64| {
        valid
            .iter()
            .map(|&ok| if ok { v } else { 0.0 })
            .collect::<Vec<_>>()
    };
    let ped = Track {
        id: "8".into(),
        kind: AgentType::Pedestrian,
        length: 0.9f32 as f64,
        width: 0.45f32 as f64,
        height: 1.5,
        x: on(1.0),
        y: on(1.0),
        heading: on(0.25),
        vx: on(10.0),
        vy: on(-1.0),
        valid: valid.clone(),
    };
    let unset = Track {
        id: "9".into(),
        kind: AgentType::Other,
        length: 1.0,
        width: 0.5,
        height: 1.5,
        valid: vec![true; N],
        x: vec![3.0; N],
        y: vec![3.0; N],
        heading: vec![0.25; N],
        vx: vec![10.0; N],
        vy: vec![-1.0; N],
    };
    Scenario {
        format: FORMAT_TAG.into(),
        id: id.into(),
        dt: 0.1,
        tracks: vec![ego, ped, unset],
        ego: 0,
        group: None,
        lanes: vec![
            Lane {
                id: "1".into(),
                centerline: vec![
                    [0.0, 0.0],
                    [10.0, 0.0],
                    [20.0, 0.0],
                    [30.0, 0.0],
                    [40.0, 0.0],
                ],
                kind: LaneType::SurfaceStreet,
                left_boundary: BoundaryType::DoubleYellow,
                right_boundary: BoundaryType::RoadEdge,
                // 3 is degenerate (dropped) and 999 is outside the map: both links go.
                successors: vec!["2".into()],
                predecessors: vec![],
                speed_limit: Some(25.0 * 0.44704),
            },
            Lane {
                id: "2".into(),
                centerline: vec![[40.0, 0.0], [50.0, 5.0]],
                kind: LaneType::Freeway,
                left_boundary: BoundaryType::BrokenWhite,
                right_boundary: BoundaryType::Unknown,
                successors: vec![],
                predecessors: vec!["1".into()],
                speed_limit: None,
            },
        ],
        route: None,
        signals: vec![LaneSignal {
            lane: "1".into(),
            states: (0..N)
                .map(|f| {
                    if f == 2 {
                        SignalState::Stop
                    } else {
                        SignalState::Go
                    }
                })
                .collect(),
        }],
    }
}

/// Payload bytes of a scenario, plus an unknown length-delimited field 11 (objects of
/// interest) the decoder has to skip.
fn payload(msg: &proto::Scenario) -> Vec<u8> {
    let mut bytes = msg.encode_to_vec();
    bytes.extend_from_slice(&[(11 << 3) | 2, 2, 0x08, 0x01]);
    bytes
}

fn write(dir: &Path, name: &str, payloads: &[Vec<u8>]) -> PathBuf {
    let mut bytes = Vec::new();
    for p in payloads {
        tfrecord::write_record(&mut bytes, p);
    }
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn load_one(msg: &proto::Scenario) -> Loaded {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "x.tfrecord", &[payload(msg)]);
    let mut got = womd::load(&path, &opts()).unwrap();
    assert_eq!(got.len(), 1);
    got.pop().unwrap()
}

fn err_of(l: &Loaded) -> String {
    format!(
        "{:#}",
        l.scenario
            .as_ref()
            .expect_err("expected this record to fail")
    )
}

#[test]
fn round_trip_gives_the_expected_scenario() {
    let got = load_one(&synthetic("synth-1"));
    assert_eq!(got.record, "record 0 (scenario synth-1)");
    let scn = got.scenario.unwrap();
    assert!((scn.dt - 0.1).abs() < 1e-12, "dt {}", scn.dt);
    let mut want = expected("synth-1");
    want.dt = scn.dt;
    assert_eq!(scn, want);
}

#[test]
fn truncated_file_keeps_the_records_before_the_cut() {
    let dir = tempfile::tempdir().unwrap();
    let a = payload(&synthetic("a"));
    let b = payload(&synthetic("b"));
    let full = write(dir.path(), "full.tfrecord", &[a.clone(), b.clone()]);
    let mut bytes = std::fs::read(&full).unwrap();
    let cut = 12 + a.len() + 4 + 12 + 100;
    bytes.truncate(cut);
    let path = dir.path().join("cut.tfrecord");
    std::fs::write(&path, &bytes).unwrap();

    let got = womd::load(&path, &opts()).unwrap();
    assert_eq!(got.len(), 2);
    assert_eq!(got[0].scenario.as_ref().unwrap().id, "a");
    assert_eq!(got[1].record, "record 1");
    assert_eq!(
        err_of(&got[1]),
        format!(
            "record 1: truncated (expected {} bytes, file ends after 112)",
            12 + b.len() + 4
        )
    );
}

#[test]
fn crc_mismatch_spoils_only_its_record() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "x.tfrecord",
        &[payload(&synthetic("bad")), payload(&synthetic("good"))],
    );
    let mut bytes = std::fs::read(&path).unwrap();
    bytes[12 + 40] ^= 0x10;
    std::fs::write(&path, &bytes).unwrap();

    let got = womd::load(&path, &opts()).unwrap();
    assert_eq!(got.len(), 2);
    assert_eq!(got[0].record, "record 0");
    let e = err_of(&got[0]);
    assert!(
        e.starts_with("record 0: CRC mismatch in the payload (stored 0x"),
        "{e}"
    );
    assert_eq!(got[1].record, "record 1 (scenario good)");
    let mut want = expected("good");
    let scn = got[1].scenario.as_ref().unwrap();
    want.dt = scn.dt;
    assert_eq!(*scn, want);
}

#[test]
fn missing_ego_is_reported() {
    let mut msg = synthetic("noego");
    msg.sdc_track_index = Some(3);
    let e = err_of(&load_one(&msg));
    assert_eq!(
        e,
        "record 0 (scenario noego): field `sdc_track_index`: index 3 but only 3 tracks (missing ego)"
    );
    msg.sdc_track_index = None;
    assert!(err_of(&load_one(&msg)).contains("field `sdc_track_index`: not set (missing ego)"));
}

#[test]
fn nan_position_in_a_valid_state_is_reported() {
    let mut msg = synthetic("nan");
    msg.tracks[1].states[2].center_y = Some(f64::NAN);
    let e = err_of(&load_one(&msg));
    assert_eq!(
        e,
        "record 0 (scenario nan): track 1 (id 8): field `y` is NaN at frame 2"
    );
}

#[test]
fn wrong_frame_interval_is_reported() {
    let mut msg = synthetic("slow");
    msg.timestamps_seconds = (0..N).map(|f| f as f64 * 0.2).collect();
    let e = err_of(&load_one(&msg));
    assert!(
        e.starts_with("record 0 (scenario slow): field `timestamps_seconds`: "),
        "{e}"
    );
    assert!(e.contains("0.2 s between frames"), "{e}");

    let mut msg = synthetic("gap");
    msg.timestamps_seconds[6] += 0.05;
    let e = err_of(&load_one(&msg));
    assert!(e.contains("field `timestamps_seconds`: step 5->6"), "{e}");
}

#[test]
fn state_count_must_match_the_timestamps() {
    let mut msg = synthetic("short");
    msg.tracks[2].states.pop();
    let e = err_of(&load_one(&msg));
    assert_eq!(
        e,
        "record 0 (scenario short): field `tracks[2].states`: 10 states, `timestamps_seconds` has 11"
    );
}

#[test]
fn garbage_payload_is_a_record_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "x.tfrecord",
        &[vec![0xff, 0xff, 0xff], payload(&synthetic("ok"))],
    );
    let got = womd::load(&path, &opts()).unwrap();
    assert!(
        err_of(&got[0]).starts_with("record 0: not a WOMD Scenario protobuf"),
        "{}",
        err_of(&got[0])
    );
    assert!(got[1].scenario.is_ok());
}

#[test]
fn real_womd_file_imports() {
    let path = Path::new(REAL);
    if !path.exists() {
        println!("skipped: {REAL} not present");
        return;
    }
    // Median of a few imports (the first warms the page cache).
    let mut times = Vec::new();
    let mut got = Vec::new();
    for _ in 0..7 {
        let t0 = std::time::Instant::now();
        got = womd::load(path, &opts()).unwrap();
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let ms = times[times.len() / 2];
    assert_eq!(got.len(), 1);
    let scn = got[0].scenario.as_ref().unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(got[0].record, format!("record 0 (scenario {})", scn.id));
    assert_eq!(scn.num_frames(), 91);
    assert!((scn.dt - 0.1).abs() < 1e-3, "dt {}", scn.dt);
    assert!(scn.ego < scn.tracks.len());
    let ego = &scn.tracks[scn.ego];
    assert_eq!(ego.kind, AgentType::Vehicle);
    assert!(
        ego.valid[10],
        "the SDC must be valid at current_time_index 10"
    );
    assert!(
        ego.length > 3.0 && ego.width > 1.5,
        "ego size {} x {}",
        ego.length,
        ego.width
    );
    assert!(!scn.lanes.is_empty());

    let ids: HashSet<&str> = scn.lanes.iter().map(|l| l.id.as_str()).collect();
    let with_succ = scn
        .lanes
        .iter()
        .filter(|l| !l.successors.is_empty())
        .count();
    for l in &scn.lanes {
        for s in l.successors.iter().chain(&l.predecessors) {
            assert!(
                ids.contains(s.as_str()),
                "lane {} links to missing lane {s}",
                l.id
            );
        }
    }
    let by_id: std::collections::HashMap<&str, &Lane> =
        scn.lanes.iter().map(|l| (l.id.as_str(), l)).collect();
    let links: usize = scn.lanes.iter().map(|l| l.successors.len()).sum();
    let symmetric = scn
        .lanes
        .iter()
        .flat_map(|l| l.successors.iter().map(move |s| (l, s)))
        .filter(|(l, s)| by_id[s.as_str()].predecessors.contains(&l.id))
        .count();
    let known_limit = scn.lanes.iter().filter(|l| l.speed_limit.is_some()).count();
    let typed = |f: fn(&Lane) -> BoundaryType| {
        scn.lanes
            .iter()
            .filter(|l| f(l) != BoundaryType::Unknown)
            .count()
    };

    // Links the source has that point outside the cropped map, counted on the raw protobuf.
    let raw = tfrecord::Records::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()))
        .next()
        .unwrap()
        .unwrap();
    let msg = proto::Scenario::decode(raw.as_slice()).unwrap();
    let raw_lanes: Vec<(i64, &proto::LaneCenter)> = msg
        .map_features
        .iter()
        .filter_map(|f| match &f.feature_data {
            Some(proto::FeatureData::Lane(l)) => Some((f.id.unwrap(), l)),
            _ => None,
        })
        .collect();
    let raw_ids: HashSet<i64> = raw_lanes.iter().map(|(id, _)| *id).collect();
    let raw_links: usize = raw_lanes.iter().map(|(_, l)| l.exit_lanes.len()).sum();
    let dangling = raw_lanes
        .iter()
        .flat_map(|(_, l)| &l.exit_lanes)
        .filter(|x| !raw_ids.contains(x))
        .count();

    println!(
        "womd real file: import {ms:.2} ms (median of 7); tracks {}, lanes {} (raw {}), lanes with successors {with_succ}, \
         successor links {links} (raw {raw_links}, {dangling} dangling in the source), symmetric {symmetric}, \
         with speed limit {known_limit}, typed left/right boundary {}/{}",
        scn.tracks.len(),
        scn.lanes.len(),
        raw_lanes.len(),
        typed(|l| l.left_boundary),
        typed(|l| l.right_boundary),
    );
    assert!(
        with_succ * 2 > scn.lanes.len(),
        "only {with_succ} of {} lanes have successors",
        scn.lanes.len()
    );
    // Every source link whose target survived must still be there (and nothing else).
    let kept: usize = raw_lanes
        .iter()
        .filter(|(id, _)| ids.contains(id.to_string().as_str()))
        .map(|(_, l)| {
            let mut t: Vec<_> = l
                .exit_lanes
                .iter()
                .filter(|x| ids.contains(x.to_string().as_str()))
                .collect();
            t.sort();
            t.dedup();
            t.len()
        })
        .sum();
    assert_eq!(links, kept);
    for l in &scn.lanes {
        if let Some(v) = l.speed_limit {
            assert!(
                (2.0..45.0).contains(&v),
                "lane {}: speed limit {v} m/s",
                l.id
            );
        }
    }
    assert!(
        symmetric * 10 >= links * 9,
        "only {symmetric} of {links} successor links are mirrored"
    );
}

#[test]
fn womd_tf_example_records_are_recognised_and_refused() {
    // Example { features { feature { key: "state/x" value { float_list { value: 1.0 } } } } }
    let feature = [0x12, 0x06, 0x0a, 0x04, 0x00, 0x00, 0x80, 0x3f];
    let mut entry = vec![0x0a, 0x07];
    entry.extend_from_slice(b"state/x");
    entry.push(0x12);
    entry.push(feature.len() as u8);
    entry.extend_from_slice(&feature);
    let mut features = vec![0x0a, entry.len() as u8];
    features.extend_from_slice(&entry);
    let mut example = vec![0x0a, features.len() as u8];
    example.extend_from_slice(&features);
    assert_eq!(
        womd::tf_example_feature(&example).as_deref(),
        Some("state/x")
    );

    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "training_tfexample.tfrecord-00000-of-01000",
        &[example],
    );
    let err = format!("{:#}", womd::load(&path, &opts()).unwrap_err());
    assert!(
        err.contains("tf.Example") && err.contains("state/x"),
        "{err}"
    );
    assert!(err.contains("`Scenario` protobufs"), "{err}");
    if let Ok(bytes) = std::fs::read(REAL) {
        let rec = tfrecord::Records::new(&bytes[..]).next().unwrap().unwrap();
        assert_eq!(
            womd::tf_example_feature(&rec),
            None,
            "a real Scenario is not a tf.Example"
        );
    }
}
