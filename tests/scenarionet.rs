//! The `--format scenarionet` importer: our pickle reader on the hand-made pickles of
//! tests/fixtures/scenarionet (written by its make.py) and on the real ScenarioNet WOMD scenes
//! in ../shared/data (skipped when absent).

use std::path::{Path, PathBuf};

use planmae::config::Config;
use planmae::scenario::scenarionet::{self, pickle};
use planmae::scenario::{
    self, AgentType, BoundaryType, EgoPolicy, Format, ImportOptions, SignalState,
};
use planmae::shards::pack::{run, PackOptions};

const MAKE: &str = "tests/fixtures/scenarionet/make.py";
const REAL: &str = "../shared/data/scenarionet-womd";
const REAL_WOMD: &str = "../shared/data/womd-scenario";

fn opts() -> ImportOptions {
    ImportOptions {
        ego: EgoPolicy::Sdc,
        window: 21,
        stride: 10,
        dt: 0.1,
    }
}

/// The good pickles of make.py, written once per test process under the test target's tmp
/// directory (not committed); python3 needs numpy (`scripts/test.sh` installs it).
fn fixtures() -> &'static Path {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("scenarionet-fixtures-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = std::process::Command::new("python3")
            .arg(MAKE)
            .arg("--out")
            .arg(&dir)
            .output()
            .expect("python3 runs");
        assert!(
            out.status.success(),
            "{MAKE} --out failed (python3 with numpy needed; scripts/test.sh installs it): {}",
            String::from_utf8_lossy(&out.stderr)
        );
        dir
    })
}

fn fix(p: &str) -> PathBuf {
    fixtures().join(p)
}

fn load_one(p: &Path) -> (anyhow::Result<scenario::Scenario>, Option<String>) {
    let mut l = scenarionet::load(p, &opts()).unwrap();
    assert_eq!(l.len(), 1);
    let l = l.pop().unwrap();
    (l.scenario, l.note)
}

fn pack(
    cfg: &Config,
    input: &Path,
    out: &Path,
    ego: EgoPolicy,
) -> planmae::shards::pack::PackSummary {
    run(
        cfg,
        &PackOptions {
            inputs: vec![(Format::Scenarionet, input.to_path_buf())],
            out: out.to_path_buf(),
            ego,
            strict: false,
            limit: 0,
            progress: false,
        },
    )
    .unwrap()
    .1
}

#[test]
fn a_database_with_a_nested_database_is_found_through_its_mapping() {
    let files = scenario::discover(&[fix("db")], Format::Scenarionet).unwrap();
    assert_eq!(
        files,
        vec![fix("db/sd_fixture_a.pkl"), fix("db/sub/sd_fixture_b.pkl")]
    );
    // The sub-database on its own, and a plain directory: its pickles and databases below.
    let sub = scenario::discover(&[fix("db/sub")], Format::Scenarionet).unwrap();
    assert_eq!(sub, vec![fix("db/sub/sd_fixture_b.pkl")]);
    let plain = scenario::discover(&[fixtures().to_path_buf()], Format::Scenarionet).unwrap();
    assert_eq!(
        plain,
        vec![
            fix("db/sd_fixture_a.pkl"),
            fix("db/sub/sd_fixture_b.pkl"),
            fix("nuscenes_2hz.pkl")
        ]
    );
}

#[test]
fn a_scene_pickle_becomes_the_scenario_it_describes() {
    // fixture-a is protocol 4 (_reconstruct), fixture-b protocol 5 (_frombuffer), rotated 90 deg.
    for (file, angle) in [
        ("db/sd_fixture_a.pkl", 0.0f64),
        ("db/sub/sd_fixture_b.pkl", std::f64::consts::FRAC_PI_2),
    ] {
        let (scn, note) = load_one(&fix(file));
        let scn = scn.unwrap();
        assert_eq!(note, None, "10 Hz scenes are taken frame by frame");
        assert_eq!(scn.num_frames(), 91);
        let ids: Vec<_> = scn.tracks.iter().map(|t| t.id.as_str()).collect();
        assert_eq!(ids, ["sdc", "car1", "ped1", "cone"]);
        assert_eq!(scn.ego, 0);
        let kinds: Vec<_> = scn.tracks.iter().map(|t| t.kind).collect();
        assert_eq!(
            kinds,
            [
                AgentType::Vehicle,
                AgentType::Vehicle,
                AgentType::Pedestrian,
                AgentType::Other
            ]
        );
        let ego = &scn.tracks[0];
        assert!((ego.length - 4.8).abs() < 1e-6 && (ego.width - 2.0).abs() < 1e-6);
        let (c, s) = (angle.cos(), angle.sin());
        for k in [0, 10, 90] {
            let along = 10.0 + k as f64;
            assert!((ego.x[k] - along * c).abs() < 1e-3, "{file} frame {k}");
            assert!((ego.y[k] - along * s).abs() < 1e-3);
            assert!((ego.heading[k] - angle).abs() < 1e-6);
            assert!((ego.vx[k] - 10.0 * c).abs() < 1e-4 && (ego.vy[k] - 10.0 * s).abs() < 1e-4);
        }
        let ped = &scn.tracks[2];
        assert!(ped.valid[59] && !ped.valid[60] && ped.x[60] == 0.0);
        // Lanes: 103 has one point and is dropped; 100 -> 101 links; boundaries by feature.
        let lanes: Vec<_> = scn.lanes.iter().map(|l| l.id.as_str()).collect();
        assert_eq!(lanes, ["100", "101", "102"]);
        let l100 = &scn.lanes[0];
        assert_eq!(l100.successors, ["101"]);
        assert_eq!(scn.lanes[1].predecessors, ["100"]);
        assert_eq!(l100.left_boundary, BoundaryType::BrokenWhite);
        assert_eq!(l100.right_boundary, BoundaryType::RoadEdge);
        assert_eq!(scn.lanes[2].left_boundary, BoundaryType::Unknown);
        assert!((l100.speed_limit.unwrap() - 25.0 * 0.44704).abs() < 1e-9);
        assert_eq!(l100.centerline.len(), 21);
        // Light 900 controls lane 101 (per-frame lane ids, WOMD numbers); 901's lane is gone.
        assert_eq!(scn.signals.len(), 1, "{:?}", scn.signals);
        assert_eq!(scn.signals[0].lane, "101");
        let want = |f: usize| match f {
            0..30 => SignalState::Stop,
            30..60 => SignalState::Caution,
            _ => SignalState::Go,
        };
        for (f, s) in scn.signals[0].states.iter().enumerate() {
            assert_eq!(*s, want(f), "{file} frame {f}");
        }
    }
}

#[test]
fn a_2hz_scene_is_resampled_to_10hz_and_the_manifest_says_so() {
    let (scn, note) = load_one(&fix("nuscenes_2hz.pkl"));
    let scn = scn.unwrap();
    assert_eq!(
        note.as_deref(),
        Some("resampled 2 Hz -> 10 Hz (19 -> 91 frames, linear interpolation)")
    );
    assert_eq!(scn.num_frames(), 91);
    assert_eq!(scn.dt, 0.1);
    let ego = &scn.tracks[scn.ego];
    assert_eq!(ego.id, "ego");
    for k in 0..91 {
        assert!(ego.valid[k]);
        assert!(
            (ego.x[k] - (10.0 + k as f64)).abs() < 1e-4,
            "frame {k}: {}",
            ego.x[k]
        );
        assert!(ego.y[k].abs() < 1e-6 && (ego.vx[k] - 10.0).abs() < 1e-5);
    }
    // Sizes stored as [T, 1] float64; no current index: the largest over valid frames.
    assert!((ego.length - 4.8).abs() < 1e-12);
    // The pedestrian is valid for 12 of the 19 source frames (0 .. 5.5 s): 56 frames at 10 Hz.
    let ped = scn.tracks.iter().find(|t| t.id == "ped1").unwrap();
    assert_eq!(ped.valid.iter().filter(|&&v| v).count(), 56);
    // String lane links and no boundary lists (nuScenes/nuPlan conversions): boundaries are
    // the nearest road line (y = 1.75, broken white) and edge (y = -1.75) on each side.
    assert_eq!(scn.lanes[0].successors, ["101"]);
    assert_eq!(scn.lanes[0].left_boundary, BoundaryType::BrokenWhite);
    assert_eq!(scn.lanes[0].right_boundary, BoundaryType::RoadEdge);
    assert_eq!(scn.lanes[2].right_boundary, BoundaryType::BrokenWhite);
    // The light (named states, None = not seen) follows the resampling: each 10 Hz frame
    // takes the nearest 2 Hz one; red until source frame 9 (4.5 s), green to 8.5 s, then unseen.
    assert_eq!(scn.signals.len(), 1);
    let states = &scn.signals[0].states;
    assert_eq!(states.len(), 91);
    for (k, s) in states.iter().enumerate() {
        let want = match k {
            0..=47 => SignalState::Stop,
            48..=87 => SignalState::Go,
            _ => SignalState::Unknown,
        };
        assert_eq!(*s, want, "frame {k}");
    }

    let cfg = Config::load(Path::new("configs/test-tiny.json"), &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = pack(&cfg, &fix("nuscenes_2hz.pkl"), out.path(), EgoPolicy::Sdc);
    assert!(summary.samples > 0);
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("manifest.json")).unwrap())
            .unwrap();
    let notes = &manifest["provenance"]["summary"]["notes"];
    assert_eq!(
        notes["resampled 2 Hz -> 10 Hz (19 -> 91 frames, linear interpolation)"], 1,
        "{notes}"
    );
}

/// The bad pickles, written at run time rather than committed: the truncated scene and the
/// foreign global here, the three numpy-derived ones by `make.py --bad` when python3 with
/// numpy is there (returns whether it was).
fn write_bad_pickles(dir: &Path) -> bool {
    let good = std::fs::read(fix("db/sd_fixture_a.pkl")).unwrap();
    std::fs::write(dir.join("truncated.pkl"), &good[..good.len() / 2]).unwrap();
    // {"id": "x", "tracks": posix.system("echo this must never run")}, protocol 4.
    let mut evil =
        b"\x80\x04\x95\x49\0\0\0\0\0\0\0}\x94(\x8c\x02id\x94\x8c\x01x\x94\x8c\x06tracks\x94"
            .to_vec();
    evil.extend_from_slice(
        b"\x8c\x05posix\x94\x8c\x06system\x94\x93\x94\x8c\x18echo this must never run",
    );
    evil.extend_from_slice(b"\x94\x85\x94R\x94u.");
    std::fs::write(dir.join("foreign_global.pkl"), evil).unwrap();
    let made = std::process::Command::new("python3")
        .arg(MAKE)
        .arg("--bad")
        .arg(dir)
        .output()
        .is_ok_and(|o| o.status.success());
    if !made {
        eprintln!("skipped: the numpy-derived bad pickles (python3 with numpy not available)");
    }
    made
}

#[test]
fn bad_pickles_are_skipped_naming_file_and_key() {
    let bad = tempfile::tempdir().unwrap();
    let derived = write_bad_pickles(bad.path());
    let cases = [
        ("foreign_global.pkl", "global `posix.system` is not allowed"),
        (
            "bad_dtype.pkl",
            "key `tracks.sdc.state.position`: numpy dtype complex64, expected numbers",
        ),
        (
            "missing_key.pkl",
            "key `tracks.sdc.state.velocity`: missing",
        ),
        ("truncated.pkl", "truncated"),
        ("absurd_ts.pkl", "not a plausible scene"),
    ];
    let cases: Vec<_> = cases
        .into_iter()
        .filter(|(f, _)| derived || ["truncated.pkl", "foreign_global.pkl"].contains(f))
        .collect();
    for &(file, want) in &cases {
        let (scn, _) = load_one(&bad.path().join(file));
        let err = format!("{:#}", scn.unwrap_err());
        assert!(err.contains(want), "{file}: {err}");
    }
    // Through pack: a skip for each, with the file names; the good scene still packs.
    let dir = tempfile::tempdir().unwrap();
    for f in std::fs::read_dir(bad.path()).unwrap() {
        let f = f.unwrap().path();
        std::fs::copy(&f, dir.path().join(f.file_name().unwrap())).unwrap();
    }
    std::fs::copy(fix("db/sd_fixture_a.pkl"), dir.path().join("good.pkl")).unwrap();
    let cfg = Config::load(Path::new("configs/test-tiny.json"), &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let (manifest, summary) = run(
        &cfg,
        &PackOptions {
            inputs: vec![(Format::Scenarionet, dir.path().to_path_buf())],
            out: out.path().to_path_buf(),
            ego: EgoPolicy::Sdc,
            strict: false,
            limit: 0,
            progress: false,
        },
    )
    .unwrap();
    assert_eq!(summary.skipped, cases.len(), "{:?}", manifest.skipped);
    assert!(summary.samples > 0);
    for &(file, want) in &cases {
        assert!(
            manifest
                .skipped
                .iter()
                .any(|s| s.file.ends_with(file) && s.reason.contains(want)),
            "{file}: {:?}",
            manifest.skipped
        );
    }
}

#[test]
fn foreign_globals_are_refused_by_name_before_anything_happens() {
    // Protocol 2, text GLOBAL: os.system('ls').
    let evil = b"\x80\x02cos\nsystem\nq\x00X\x02\x00\x00\x00lsq\x01\x85q\x02Rq\x03.";
    let err = pickle::parse(evil).unwrap_err().to_string();
    assert!(err.contains("global `os.system` is not allowed"), "{err}");
    // Protocol 4, STACK_GLOBAL: builtins.eval.
    let evil = b"\x80\x04\x8c\x08builtins\x8c\x04eval\x93\x8c\x011\x85R.";
    let err = pickle::parse(evil).unwrap_err().to_string();
    assert!(
        err.contains("global `builtins.eval` is not allowed"),
        "{err}"
    );
}

#[test]
fn memo_references_see_later_changes_like_python() {
    // d = {}; memo it; fill it; a list holding it twice via the memo: [d, d] with d = {'a': 1}
    let p = b"\x80\x04]\x94(}\x94\x8c\x01a\x94K\x01sh\x01e.";
    let v = pickle::parse(p).unwrap();
    let want = pickle::Py::Dict(vec![(pickle::Py::Str("a".into()), pickle::Py::Int(1))]);
    assert_eq!(v, pickle::Py::List(vec![want.clone(), want]));
    // LONG1 negative, BINFLOAT, a list appended to itself is refused, not recursed forever.
    let p = b"\x80\x04(\x8a\x02\x00\xffG?\xf8\x00\x00\x00\x00\x00\x00t.";
    assert_eq!(
        pickle::parse(p).unwrap(),
        pickle::Py::Tuple(vec![pickle::Py::Int(-256), pickle::Py::Float(1.5)])
    );
    // A defaultdict(int) becomes a dict; `builtins.int` alone is refused.
    let dd = b"\x80\x04\x8c\x0bcollections\x8c\x0bdefaultdict\x93\x8c\x08builtins\x8c\x03int\x93\x85R\x8c\x01aK\x02s.";
    assert_eq!(
        pickle::parse(dd).unwrap(),
        pickle::Py::Dict(vec![(pickle::Py::Str("a".into()), pickle::Py::Int(2))])
    );
    let bare = b"\x80\x04\x8c\x08builtins\x8c\x03int\x93.";
    assert!(pickle::parse(bare).is_err());
    let cyclic = b"\x80\x04]\x94h\x00a.";
    let err = pickle::parse(cyclic).unwrap_err().to_string();
    assert!(err.contains("nested more than"), "{err}");
}

/// xorshift64*, enough for picking bytes to flip.
fn next(s: &mut u64) -> u64 {
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    s.wrapping_mul(0x2545_f491_4f6c_dd1d)
}

fn fuzz(bytes: &[u8], rounds: usize) -> (usize, usize) {
    let o = opts();
    let (mut ok, mut err) = (0, 0);
    let mut tally = |r: anyhow::Result<_>| match r {
        Ok(_) => ok += 1,
        Err(_) => err += 1,
    };
    // Every truncation among the first 300 bytes, then evenly spaced ones.
    let n = bytes.len();
    let mut cuts: Vec<usize> = (0..n.min(300)).collect();
    cuts.extend((0..rounds).map(|i| i * n / rounds));
    for c in cuts {
        tally(scenarionet::parse(&bytes[..c], &o).map(|_| ()));
    }
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut buf = bytes.to_vec();
    for _ in 0..rounds {
        let flips = 1 + (next(&mut seed) % 3) as usize;
        let at: Vec<usize> = (0..flips).map(|_| next(&mut seed) as usize % n).collect();
        let old: Vec<u8> = at.iter().map(|&i| buf[i]).collect();
        for &i in &at {
            buf[i] ^= 1 << (next(&mut seed) % 8);
        }
        tally(scenarionet::parse(&buf, &o).map(|_| ()));
        for (&i, &b) in at.iter().zip(&old).rev() {
            buf[i] = b;
        }
    }
    (ok, err)
}

#[test]
fn truncated_and_bit_flipped_pickles_never_panic() {
    let bytes = std::fs::read(fix("db/sd_fixture_a.pkl")).unwrap();
    let (ok, err) = fuzz(&bytes, 1500);
    println!("fixture: {ok} parsed, {err} clean errors");
    assert!(err > 300, "every truncation is an error");
    let real = Path::new(REAL).join("sd_waymo_v1.2_eb4b91b10ca94ff2.pkl");
    if !real.exists() {
        println!("skipped: {} absent", real.display());
        return;
    }
    let bytes = std::fs::read(&real).unwrap();
    let (ok, err) = fuzz(&bytes, 300);
    println!("real scene: {ok} parsed, {err} clean errors");
}

fn real_files() -> Option<Vec<PathBuf>> {
    if !Path::new(REAL).is_dir() {
        println!("skipped: {REAL} absent (real ScenarioNet scenes, not in a fresh clone)");
        return None;
    }
    Some(scenario::discover(&[PathBuf::from(REAL)], Format::Scenarionet).unwrap())
}

#[test]
fn the_real_scenarionet_womd_scenes_import() {
    let Some(files) = real_files() else { return };
    assert_eq!(files.len(), 7);
    let bytes: u64 = files.iter().map(|f| f.metadata().unwrap().len()).sum();
    let t0 = std::time::Instant::now();
    for f in &files {
        load_one(f).0.unwrap();
    }
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "import only: 7 scenes, {:.1} MB in {secs:.3} s: {:.1} scenes/s, {:.1} MB/s",
        bytes as f64 / 1e6,
        7.0 / secs,
        bytes as f64 / 1e6 / secs
    );
    for f in &files {
        let (scn, note) = load_one(f);
        let scn = scn.unwrap_or_else(|e| panic!("{}: {e:#}", f.display()));
        assert_eq!(note, None, "{}: WOMD is 10 Hz", f.display());
        let n = scn.num_frames();
        assert!(n == 91 || n > 190, "{}: {n} frames", f.display());
        assert!(scn.lanes.len() > 50 && scn.tracks.len() > 40);
        assert!(scn.lanes.iter().any(|l| !l.successors.is_empty()));
        assert!(scn
            .lanes
            .iter()
            .any(|l| l.left_boundary != BoundaryType::Unknown));
        let ego = &scn.tracks[scn.ego];
        assert!(ego.valid.iter().filter(|&&v| v).count() > n / 2);
        // Every one of the 7 has traffic lights on lanes of its map, with known colours.
        assert!(!scn.signals.is_empty(), "{}: no signals", f.display());
        assert!(scn.signals.iter().all(|s| s.states.len() == n));
        let known = scn
            .signals
            .iter()
            .flat_map(|s| &s.states)
            .filter(|&&s| s != SignalState::Unknown)
            .count();
        assert!(known > 0, "{}: only unknown signal states", f.display());
    }
}

#[test]
fn the_real_scenes_pack_with_the_paper_config() {
    let Some(_) = real_files() else { return };
    let cfg = Config::load(Path::new("configs/paper.json"), &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let t0 = std::time::Instant::now();
    let s = pack(&cfg, Path::new(REAL), out.path(), EgoPolicy::Sdc);
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "packed {} scenes -> {} samples, {} skipped, routes {:?}, {:.2} s, {:.1} scenes/s, {:.1} MB/s in",
        s.scenes,
        s.samples,
        s.skipped,
        s.route_sources,
        secs,
        s.scenes as f64 / secs,
        s.input_bytes as f64 / 1e6 / secs
    );
    assert_eq!(s.scenes, 7);
    assert_eq!(s.skipped, 0);
    assert!(s.samples >= 7);
    assert_eq!(s.route_sources.get("matched"), Some(&s.samples));
}

#[test]
fn the_same_scene_from_scenarionet_and_the_womd_protobuf_agrees() {
    let Some(files) = real_files() else { return };
    let womd_files =
        scenario::discover(&[PathBuf::from(REAL_WOMD)], Format::Womd).unwrap_or_default();
    let mut protos = std::collections::HashMap::new();
    for f in &womd_files {
        for l in scenario::womd::load(f, &opts()).unwrap() {
            if let Ok(s) = l.scenario {
                protos.insert(s.id.clone(), s);
            }
        }
    }
    let mut compared = 0;
    for f in &files {
        let (scn, _) = load_one(f);
        let scn = scn.unwrap();
        let Some(p) = protos.get(&scn.id) else {
            continue;
        };
        let (a, b) = (&scn.tracks[scn.ego], &p.tracks[p.ego]);
        assert_eq!(a.id, b.id);
        let mut worst: f64 = 0.0;
        for k in 11..a.valid.len().min(b.valid.len()) {
            if a.valid[k] && b.valid[k] {
                worst = worst.max((a.x[k] - b.x[k]).hypot(a.y[k] - b.y[k]));
            }
        }
        println!(
            "scene {}: ego future differs by at most {worst:.4} m",
            scn.id
        );
        assert!(worst < 0.05);
        compared += 1;
    }
    if compared == 0 {
        let mut ids: Vec<_> = protos.keys().cloned().collect();
        ids.sort();
        println!(
            "skipped: no scene id is in both {REAL} and {REAL_WOMD} (protobuf scenes: {ids:?})"
        );
    }
}
