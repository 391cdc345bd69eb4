//! The `--format av2` importer on the synthetic Argoverse 2 scenarios of tests/fixtures/av2
//! (written by its make.py with pyarrow, AV2's column schema and map layout).

use std::path::{Path, PathBuf};

use planmae::config::Config;
use planmae::scenario::{
    self, av2, AgentType, BoundaryType, EgoPolicy, Format, ImportOptions, LaneType,
};
use planmae::shards::pack::{run, PackOptions};

const FIX: &str = "tests/fixtures/av2";
const ID1: &str = "0a1b2c3d-0000-4000-8000-000000000001";

fn opts(ego: EgoPolicy) -> ImportOptions {
    ImportOptions {
        ego,
        window: 21,
        stride: 10,
        dt: 0.1,
    }
}

fn load(dir: &Path, ego: EgoPolicy) -> anyhow::Result<scenario::Scenario> {
    let mut l = av2::load(dir, &opts(ego)).unwrap();
    assert_eq!(l.len(), 1);
    l.pop().unwrap().scenario
}

#[test]
fn scenario_directories_are_found_one_level_down() {
    let found = scenario::discover(&[PathBuf::from(FIX).join("val")], Format::Av2).unwrap();
    let names: Vec<_> = found
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().to_string())
        .collect();
    assert_eq!(names, [ID1, "0a1b2c3d-0000-4000-8000-000000000002"]);
    // A scenario directory itself is one input.
    let one = Path::new(FIX).join("val").join(ID1);
    assert_eq!(
        scenario::discover(std::slice::from_ref(&one), Format::Av2).unwrap(),
        [one]
    );
}

#[test]
fn a_scenario_becomes_tracks_and_lanes() {
    let dir = Path::new(FIX).join("val").join(ID1);
    let scn = load(&dir, EgoPolicy::Sdc).unwrap();
    assert_eq!(scn.id, ID1);
    assert_eq!(scn.num_frames(), 110);
    let ids: Vec<_> = scn.tracks.iter().map(|t| t.id.as_str()).collect();
    assert_eq!(ids, ["AV", "42", "77", "88"]);
    assert_eq!(scn.tracks[scn.ego].id, "AV");
    let kinds: Vec<_> = scn.tracks.iter().map(|t| t.kind).collect();
    assert_eq!(
        kinds,
        [
            AgentType::Vehicle,
            AgentType::Vehicle,
            AgentType::Pedestrian,
            AgentType::Vehicle
        ]
    );
    let av = &scn.tracks[0];
    assert!((av.x[100] - 105.0).abs() < 1e-9 && (av.vx[100] - 10.0).abs() < 1e-9);
    let (l, w, _) = av2::default_size("vehicle");
    assert_eq!((av.length, av.width), (l, w));
    let ped = &scn.tracks[2];
    assert!(!ped.valid[29] && ped.valid[30]);
    let bus = &scn.tracks[3];
    assert!(bus.valid[39] && !bus.valid[40] && bus.length == 12.0);
    // Lanes: centerline midway between the boundaries, links, marks.
    let lanes: Vec<_> = scn.lanes.iter().map(|l| l.id.as_str()).collect();
    assert_eq!(lanes, ["10", "11", "12", "13"]);
    let l10 = &scn.lanes[0];
    assert!(l10.centerline.iter().all(|p| p[1].abs() < 1e-9));
    assert!(
        (l10.centerline[0][0]).abs() < 1e-9
            && (l10.centerline.last().unwrap()[0] - 100.0).abs() < 1e-9
    );
    assert_eq!(l10.successors, ["11"]);
    assert_eq!(scn.lanes[1].predecessors, ["10"]);
    assert_eq!(l10.left_boundary, BoundaryType::BrokenWhite);
    assert_eq!(l10.right_boundary, BoundaryType::SolidWhite);
    assert_eq!(scn.lanes[2].left_boundary, BoundaryType::SolidYellow);
    assert_eq!(scn.lanes[3].kind, LaneType::BikeLane);
    assert_eq!(scn.lanes[3].right_boundary, BoundaryType::Unknown);
    // --ego focal takes the focal track.
    let scn = load(&dir, EgoPolicy::Focal).unwrap();
    assert_eq!(scn.tracks[scn.ego].id, "42");
}

fn pack(
    inputs: &[PathBuf],
    ego: EgoPolicy,
) -> (
    planmae::shards::Manifest,
    planmae::shards::pack::PackSummary,
) {
    let cfg = Config::load(Path::new("configs/test-tiny.json"), &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    run(
        &cfg,
        &PackOptions {
            inputs: inputs.iter().map(|p| (Format::Av2, p.clone())).collect(),
            out: out.path().to_path_buf(),
            ego,
            strict: false,
            limit: 0,
            progress: false,
        },
    )
    .unwrap()
}

#[test]
fn the_fixture_scenes_pack_with_every_ego_policy() {
    let val = [Path::new(FIX).join("val")];
    let (_, sdc) = pack(&val, EgoPolicy::Sdc);
    let (_, focal) = pack(&val, EgoPolicy::Focal);
    let (_, all) = pack(&val, EgoPolicy::All);
    assert_eq!((sdc.scenes, sdc.skipped), (2, 0));
    // 110 frames, windows of 21 every 10 frames: 9 windows a scene.
    assert_eq!(sdc.samples, 18);
    assert_eq!(focal.samples, 18);
    // AV and the focal car are valid throughout; the bus only for 40 frames (never a full
    // window after frame 19), the pedestrian is not a vehicle.
    assert!(
        all.samples > sdc.samples,
        "{} vs {}",
        all.samples,
        sdc.samples
    );
    assert_eq!(
        sdc.route_sources.get("matched"),
        Some(&18),
        "{:?}",
        sdc.route_sources
    );
}

#[test]
fn bad_scenarios_are_clean_skips() {
    let inputs = [Path::new(FIX).join("val"), Path::new(FIX).join("bad")];
    let (manifest, s) = pack(&inputs, EgoPolicy::Sdc);
    assert_eq!((s.scenes, s.skipped), (2, 3), "{:?}", manifest.skipped);
    for (dir, want) in [
        ("not_parquet", "not a readable parquet file"),
        ("missing_column", "column `heading`: missing"),
        ("no_map", "log_map_archive_no_map.json: cannot be read"),
    ] {
        assert!(
            manifest
                .skipped
                .iter()
                .any(|k| k.file.ends_with(dir) && k.reason.contains(want)),
            "{dir}: {:?}",
            manifest.skipped
        );
    }
}

#[test]
fn focal_ego_is_refused_for_formats_without_a_focal_track() {
    // Refused before the file is opened, so the path need not exist.
    let l = scenario::load(
        Path::new("scene.pkl"),
        Format::Scenarionet,
        &opts(EgoPolicy::Focal),
    );
    let err = format!("{:#}", l.unwrap_err());
    assert!(err.contains("--ego focal"), "{err}");
}

#[test]
fn truncated_and_bit_flipped_parquet_files_are_clean_errors() {
    let src = Path::new(FIX).join("val").join(ID1);
    let name = format!("scenario_{ID1}.parquet");
    let bytes = std::fs::read(src.join(&name)).unwrap();
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(
        src.join(format!("log_map_archive_{ID1}.json")),
        dir.path().join(format!("log_map_archive_{ID1}.json")),
    )
    .unwrap();
    let target = dir.path().join(&name);
    let n = bytes.len();
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let (mut ok, mut err) = (0, 0);
    let mut cases: Vec<Vec<u8>> = (0..60).map(|i| bytes[..i * n / 60].to_vec()).collect();
    for _ in 0..300 {
        let mut b = bytes.clone();
        for _ in 0..1 + next() % 3 {
            let i = next() as usize % n;
            b[i] ^= 1 << (next() % 8);
        }
        cases.push(b);
    }
    for b in cases {
        std::fs::write(&target, &b).unwrap();
        match load(dir.path(), EgoPolicy::Sdc) {
            Ok(_) => ok += 1,
            Err(_) => err += 1,
        }
    }
    println!("parquet fuzz: {ok} read, {err} clean errors");
    assert!(err >= 60);
}
