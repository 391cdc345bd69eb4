//! Bad input never costs the good input: every class of bad input below is skipped with a
//! message naming the file, the record and the field, while the good scenes beside it pack;
//! memory and time stay bounded whatever the coordinates; no inf/NaN reaches a shard.
//! All inputs are small and made here.

mod common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use common::{junction_scene, tiny_config};
use planmae::scenario::womd::{proto, tfrecord};
use planmae::scenario::{EgoPolicy, Format, ImportOptions, Scenario};
use planmae::shards::pack::{PackOptions, PackSummary};
use planmae::shards::{Manifest, Skipped};
use prost::Message;

fn pack_inputs(
    inputs: Vec<(Format, PathBuf)>,
    out: &Path,
    strict: bool,
) -> anyhow::Result<(Manifest, PackSummary)> {
    planmae::shards::pack::run(
        &tiny_config(),
        &PackOptions {
            inputs,
            out: out.to_path_buf(),
            ego: EgoPolicy::Sdc,
            strict,
            limit: 0,
            progress: false,
        },
    )
}

fn pack_dir(dir: &Path, out: &Path) -> (Manifest, PackSummary) {
    pack_inputs(vec![(Format::Json, dir.to_path_buf())], out, false)
        .unwrap_or_else(|e| panic!("{e:#}"))
}

fn write_json(dir: &Path, name: &str, scn: &Scenario) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_string(scn).unwrap()).unwrap();
    p
}

/// A directory with one good scene (two windows) and the given bad ones.
fn with_good(bad: &[(&str, String)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    write_json(
        dir.path(),
        "good.json",
        &junction_scene("good", 31, [0.0, 0.0]),
    );
    for (name, text) in bad {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    dir
}

fn skip_of<'a>(m: &'a Manifest, file: &str) -> &'a Skipped {
    m.skipped
        .iter()
        .find(|s| s.file.ends_with(file))
        .unwrap_or_else(|| panic!("{file} not skipped: {:#?}", m.skipped))
}

/// A junction scene of its own id, changed by `f`, as JSON.
fn scene_text(f: impl FnOnce(&mut Scenario)) -> String {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let mut s = junction_scene(&format!("scene{k}"), 31, [0.0, 0.0]);
    f(&mut s);
    serde_json::to_string(&s).unwrap()
}

/// Every values a scene can carry beyond f32 range or physical plausibility: each one is an
/// error of its scene naming the field, and the good scene still packs.
#[test]
fn implausible_values_are_errors_of_their_scene() {
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "far-vertex.json",
            scene_text(|s| s.lanes[0].centerline[3] = [1e7, 0.0]),
            "lane 0 (id in): field `centerline` point 3: x = 1e7 m is 1.000e7 m from the scene's centre (-25)",
        ),
        (
            "huge-x.json",
            scene_text(|s| s.tracks[0].x[4] = 1e39),
            "track 0 (id lead) frame 4: field `x`/`y`: x = 1e39 m is beyond the bound |x| <= 1e8 m",
        ),
        (
            "huge-v.json",
            scene_text(|s| s.tracks[2].vx[7] = 3e38),
            "track 2 (id oncoming) frame 7: field `vx`/`vy` gives a speed of 3.0000e38 m/s",
        ),
        (
            "alternating-v.json",
            scene_text(|s| {
                for f in 0..31 {
                    s.tracks[0].vx[f] = if f % 2 == 0 { 1e308 } else { -1e308 };
                }
            }),
            "track 0 (id lead) frame 0: field `vx`/`vy` gives a speed of 1.0000e308 m/s",
        ),
        (
            "huge-size.json",
            scene_text(|s| s.tracks[3].length = 1e39),
            "track 3 (id late): field `length` = 1e39 m is beyond the bound of 50 m",
        ),
        (
            "huge-speed-limit.json",
            scene_text(|s| s.lanes[1].speed_limit = Some(1e39)),
            "lane 1 (id straight): field `speed_limit` = 1e39 m/s is outside 0..=100 m/s",
        ),
        (
            "duplicate-track.json",
            scene_text(|s| s.tracks[2].id = "lead".into()),
            "track 2 (id lead): field `id` repeats the id of track 0",
        ),
        (
            "duplicate-lane.json",
            scene_text(|s| s.lanes[4].id = "in".into()),
            "lane 4 (id in): field `id` repeats the id of lane 0",
        ),
        (
            "three-coordinates.json",
            scene_text(|_| ()).replacen("[-290.0,0.0]", "[-290.0,0.0,1.0]", 1),
            "point 1 has 3 coordinates [-290.0, 0.0, 1.0], expected [x, y]",
        ),
    ];
    let bad: Vec<(&str, String)> = cases.iter().map(|(n, t, _)| (*n, t.clone())).collect();
    let dir = with_good(&bad);
    let out = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let (m, _) = pack_dir(dir.path(), out.path());
    assert!(t.elapsed() < Duration::from_secs(20), "{:?}", t.elapsed());
    assert_eq!(m.num_samples, 2, "the good scene packs: {:#?}", m.skipped);
    assert_eq!(m.skipped.len(), cases.len(), "{:#?}", m.skipped);
    for (name, _, want) in &cases {
        let s = skip_of(&m, name);
        assert!(s.reason.contains(want), "{name}: {}", s.reason);
    }
    // Every value in the shards is finite.
    for info in m.splits.values() {
        for sh in &info.shards {
            let shapes = planmae::data::batch::sample_shapes(&m.data);
            let d = planmae::shards::read_shard(&out.path().join(&sh.file), &shapes).unwrap();
            for t in &d.tensors {
                let t = t.to_kind(tch::Kind::Double);
                assert!(bool::try_from(t.isfinite().all()).unwrap());
            }
        }
    }
}

/// Memory and time of the lane grid and the map features do not grow with coordinates: a lane
/// vertex 1e5 m away (within the bounds) packs at once, and one at 1e7 m is an error, in every
/// format that builds a grid.
#[test]
fn far_vertices_cost_no_memory_or_time() {
    let far = |d: f64| scene_text(|s| s.lanes[0].centerline[0] = [-d, 0.0]);
    let dir = with_good(&[
        ("far-1e5.json", far(1e5)),
        (
            "far-9e5-diagonal.json",
            scene_text(|s| s.lanes[3].centerline[29] = [9e5, 9e5]),
        ),
        // A 9e5 m segment right past the ego: the map features resample only what is near.
        (
            "far-9e5-near.json",
            scene_text(|s| s.lanes[1].centerline[4] = [9e5, 0.0]),
        ),
        ("far-1e7.json", far(1e7)),
    ]);
    let out = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let (m, _) = pack_dir(dir.path(), out.path());
    let took = t.elapsed();
    assert!(took < Duration::from_secs(10), "took {took:?}");
    assert_eq!(m.skipped.len(), 1, "{:#?}", m.skipped);
    assert!(skip_of(&m, "far-1e7.json")
        .reason
        .contains("beyond the bound of 1e6 m"));
    assert_eq!(m.num_samples, 8);

    // The grid itself: a segment 1e7 m long is one entry, not millions of cells.
    let lanes = vec![common::lane("a", vec![[0.0, 0.0], [1e7, 1e7]], &[])];
    let t = Instant::now();
    let g = planmae::scenario::lanegraph::LaneGraph::new(&lanes);
    assert_eq!(g.lanes_near([5.0, 5.0], 3.5), vec![0]);
    assert!(t.elapsed() < Duration::from_secs(1));

    // GPUDrive builds a second grid for the boundary search before validating.
    let gd = serde_json::json!({
        "scenario_id": "gd", "objects": [gd_object()],
        "roads": [
            {"id": 1, "type": "lane", "map_element_id": 2, "geometry": [{"x": -10.0, "y": 0.0}, {"x": 50.0, "y": 0.0}]},
            {"id": 2, "type": "road_edge", "geometry": [{"x": -10.0, "y": -2.0}, {"x": 3e7, "y": -3e7}]}
        ],
        "metadata": {"sdc_track_index": 0}
    });
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("gd.json"), gd.to_string()).unwrap();
    let t = Instant::now();
    let got = planmae::scenario::gpudrive::load(&dir.path().join("gd.json"), &iopts()).unwrap();
    assert!(got[0].scenario.is_ok(), "{:?}", got[0].scenario);
    assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
}

fn iopts() -> ImportOptions {
    ImportOptions {
        ego: EgoPolicy::Sdc,
        window: 21,
        stride: 10,
        dt: 0.1,
    }
}

fn gd_object() -> serde_json::Value {
    let n = 21;
    serde_json::json!({
        "id": 5, "type": "vehicle", "length": 4.5, "width": 2.0, "height": 1.5,
        "position": (0..n).map(|k| serde_json::json!({"x": k as f64, "y": 0.0})).collect::<Vec<_>>(),
        "heading": vec![0.0; n],
        "velocity": vec![serde_json::json!({"x": 10.0, "y": 0.0}); n],
        "valid": vec![true; n],
    })
}

/// GPUDrive's bare tokens are named as what they are: `Infinity` is not reported as NaN, and a
/// NaN size is not reported as missing.
#[test]
fn nonfinite_tokens_are_named_right() {
    let dir = tempfile::tempdir().unwrap();
    let base = serde_json::json!({"scenario_id": "t", "objects": [gd_object()], "roads": []});
    let text = base
        .to_string()
        .replacen("\"length\":4.5", "\"length\":NaN", 1);
    std::fs::write(dir.path().join("nan.json"), &text).unwrap();
    let text = base
        .to_string()
        .replacen("{\"x\":3.0,", "{\"x\":Infinity,", 1);
    assert!(text.contains("Infinity"));
    std::fs::write(dir.path().join("inf.json"), &text).unwrap();
    let err = |name: &str| {
        let l = planmae::scenario::gpudrive::load(&dir.path().join(name), &iopts()).unwrap();
        format!("{:#}", l.into_iter().next().unwrap().scenario.unwrap_err())
    };
    assert_eq!(
        err("nan.json"),
        "objects[0].length: NaN is not a finite size in metres"
    );
    assert_eq!(
        err("inf.json"),
        "objects[0].position[3].x: inf in a valid frame"
    );
}

/// `a -> .` and `b -> .` inside an input directory: the walk never follows a link to a
/// directory it is inside, and finishes at once.
#[test]
fn self_links_do_not_hang_the_walk() {
    let dir = with_good(&[]);
    std::os::unix::fs::symlink(".", dir.path().join("a")).unwrap();
    std::os::unix::fs::symlink(".", dir.path().join("b")).unwrap();
    std::os::unix::fs::symlink("..", dir.path().join("up")).unwrap();
    let out = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let (m, s) = pack_dir(dir.path(), out.path());
    let took = t.elapsed();
    println!("pack of a directory with a -> . and b -> .: {took:?}");
    assert!(took < Duration::from_secs(1), "took {took:?}");
    assert_eq!((m.num_samples, s.files), (2, 1));
    // The same for SUMO, whose walk looks one level into directories.
    let t = Instant::now();
    let found = planmae::scenario::inputs::discover(&[(Format::Sumo, dir.path().into())], None);
    assert!(found.units.is_empty());
    assert!(t.elapsed() < Duration::from_secs(1));
}

/// Inputs that cannot be read are listed, never fatal: a missing path, a dangling link, a FIFO,
/// the same file twice; `--strict` fails naming the first of them.
#[test]
fn unreadable_inputs_are_listed_and_the_rest_packs() {
    let dir = with_good(&[]);
    let p = dir.path();
    std::os::unix::fs::symlink("nowhere.json", p.join("dangling.json")).unwrap();
    let fifo = p.join("pipe.json");
    let ok = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    write_json(p, "z-dup-id.json", &junction_scene("good", 31, [0.0, 0.0]));
    let out = tempfile::tempdir().unwrap();
    let inputs = vec![
        (Format::Json, p.to_path_buf()),
        (Format::Json, p.join("missing.json")),
        (Format::Json, p.join("good.json")),
        (Format::Sumo, p.join("no-such-sim")),
    ];
    let t = Instant::now();
    let (m, _) = pack_inputs(inputs.clone(), out.path(), false).unwrap();
    assert!(
        t.elapsed() < Duration::from_secs(10),
        "a FIFO is never opened"
    );
    assert_eq!(m.num_samples, 2, "{:#?}", m.skipped);
    assert!(skip_of(&m, "missing.json").reason.contains("No such file"));
    assert!(skip_of(&m, "no-such-sim").reason.contains("No such file"));
    assert!(skip_of(&m, "dangling.json")
        .reason
        .contains("dangling symbolic link to nowhere.json"));
    if ok {
        assert!(skip_of(&m, "pipe.json").reason.contains("FIFO"));
    } else {
        println!("skipped: mkfifo not available, FIFO case not run");
    }
    let twice = skip_of(&m, "good.json");
    assert!(twice.reason.contains("given twice"), "{}", twice.reason);
    let dup = skip_of(&m, "z-dup-id.json");
    assert!(
        dup.reason
            .contains("scene id \"good\" repeats the scene of"),
        "{}",
        dup.reason
    );

    let err = pack_inputs(inputs, out.path(), true).unwrap_err();
    let err = format!("{err:#}");
    assert!(err.contains("--strict"), "{err}");

    // --out naming an existing file says so.
    let file = p.join("good.json");
    let err = pack_inputs(vec![(Format::Json, p.to_path_buf())], &file, false).unwrap_err();
    assert!(
        format!("{err:#}").contains("exists and is not a directory"),
        "{err:#}"
    );
}

/// Packing into the input directory does not read the pack's own `config.json` and
/// `manifest.json` back as scenes.
#[test]
fn packing_into_the_input_directory_ignores_its_own_outputs() {
    let dir = with_good(&[]);
    let (m1, _) = pack_dir(dir.path(), dir.path());
    let (m2, _) = pack_dir(dir.path(), dir.path());
    assert!(
        m1.skipped.is_empty() && m2.skipped.is_empty(),
        "{:#?}",
        m2.skipped
    );
    assert_eq!(m2.num_samples, 2);
}

/// A scene of many frames streams: its samples go to the shards as they are made. Here 5,000
/// frames (499 windows); the 10^6-frame measurement is in the README.
#[test]
fn a_long_scene_packs() {
    let dir = tempfile::tempdir().unwrap();
    write_json(
        dir.path(),
        "long.json",
        &junction_scene("long", 5000, [0.0, 0.0]),
    );
    let out = tempfile::tempdir().unwrap();
    let (m, _) = pack_dir(dir.path(), out.path());
    assert_eq!(m.num_samples, 498);
}

// ---- WOMD ----------------------------------------------------------------------------------

fn womd_state(x: f64) -> proto::ObjectState {
    proto::ObjectState {
        center_x: Some(x),
        center_y: Some(0.0),
        center_z: Some(0.0),
        length: Some(4.5),
        width: Some(2.0),
        height: Some(1.5),
        heading: Some(0.0),
        velocity_x: Some(10.0),
        velocity_y: Some(0.0),
        valid: Some(true),
    }
}

fn womd_scene(id: &str) -> proto::Scenario {
    let n = 21;
    let track = |tid: i32, y: f64| proto::Track {
        id: Some(tid),
        object_type: Some(1),
        states: (0..n)
            .map(|f| {
                let mut s = womd_state(f as f64);
                s.center_y = Some(y);
                s
            })
            .collect(),
    };
    let lane = proto::LaneCenter {
        polyline: (0..5)
            .map(|k| proto::MapPoint {
                x: Some(-20.0 + 20.0 * k as f64),
                y: Some(0.0),
                z: Some(0.0),
            })
            .collect(),
        ..Default::default()
    };
    proto::Scenario {
        scenario_id: Some(id.into()),
        timestamps_seconds: (0..n).map(|f| f as f64 * 0.1).collect(),
        current_time_index: Some(10),
        tracks: vec![track(1, 0.0), track(2, 3.5)],
        map_features: vec![proto::MapFeature {
            id: Some(9),
            feature_data: Some(proto::FeatureData::Lane(lane)),
        }],
        sdc_track_index: Some(0),
        dynamic_map_states: vec![],
    }
}

fn tfrecord_of(msgs: &[proto::Scenario]) -> Vec<u8> {
    let mut out = Vec::new();
    for m in msgs {
        tfrecord::write_record(&mut out, &m.encode_to_vec());
    }
    out
}

/// Silently wrong WOMD data is an error naming the field: an SDC index beyond the tracks (as
/// an int64 varint past 2^32, which used to wrap to track 0 or 1), a map point or valid state
/// without x/y; a zero-byte file is listed; a length near 2^64 is reported as such.
#[test]
fn womd_silent_errors_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let mut wrap = womd_scene("wrap");
    wrap.sdc_track_index = Some((1i64 << 32) + 1);
    let mut nox = womd_scene("nox");
    if let Some(proto::FeatureData::Lane(l)) = &mut nox.map_features[0].feature_data {
        l.polyline[2].x = None;
    }
    let mut nostate = womd_scene("nostate");
    nostate.tracks[1].states[4].center_y = None;
    let mut far = womd_scene("far");
    if let Some(proto::FeatureData::Lane(l)) = &mut far.map_features[0].feature_data {
        l.polyline[4].x = Some(1e7);
    }
    let file = dir.path().join("a.tfrecord");
    std::fs::write(
        &file,
        tfrecord_of(&[womd_scene("good"), wrap, nox, nostate, far]),
    )
    .unwrap();
    std::fs::write(dir.path().join("empty.tfrecord"), b"").unwrap();
    // A record whose length field says 2^64 - 1 bytes, with a valid length CRC.
    let len = u64::MAX.to_le_bytes();
    let mut huge = len.to_vec();
    huge.extend_from_slice(&tfrecord::masked_crc(&len).to_le_bytes());
    huge.extend_from_slice(b"abc");
    std::fs::write(dir.path().join("huge-length.tfrecord"), huge).unwrap();

    let out = tempfile::tempdir().unwrap();
    let (m, _) = pack_inputs(vec![(Format::Womd, dir.path().into())], out.path(), false).unwrap();
    assert_eq!(m.num_samples, 1, "{:#?}", m.skipped);
    let reasons: Vec<String> = m
        .skipped
        .iter()
        .map(|s| format!("{} | {} | {}", s.file, s.record, s.reason))
        .collect();
    let has = |want: &str| {
        assert!(
            reasons.iter().any(|r| r.contains(want)),
            "{want:?} not in {reasons:#?}"
        )
    };
    has("record 1 (scenario wrap): field `sdc_track_index`: index 4294967297 but only 2 tracks");
    has("record 2 (scenario nox): field `map_features[0].lane.polyline[2]`: no x or y (lane 9)");
    has("record 3 (scenario nostate): field `tracks[1].states[4].center_y`: missing in a valid state");
    has("record 4 (scenario far): lane 0 (id 9): field `centerline` point 4: x = 1e7 m");
    has("empty.tfrecord |  | ");
    has("no records (an empty TFRecord file)");
    has("record 0: truncated (expected 18446744073709551631 bytes, file ends after 15)");
    assert_eq!(m.skipped.len(), 6, "{reasons:#?}");
}

// ---- SUMO ----------------------------------------------------------------------------------

const NET: &str = r#"<net version="1.20">
    <location netOffset="0.00,0.00" convBoundary="0,0,300,0"/>
    <edge id="E1" from="A" to="B" priority="1">
        <lane id="E1_0" index="0" speed="13.89" length="300.00" shape="0.00,0.00 300.00,0.00"/>
    </edge>
</net>
"#;

fn routes(vtype: &str) -> String {
    format!(
        r#"<routes>
    {vtype}
    <vehicle id="v0" type="car" depart="0.00"><route edges="E1"/></vehicle>
</routes>
"#
    )
}

const CAR: &str = r#"<vType id="car" vClass="passenger" length="4.00" width="2.00"/>"#;

fn fcd(frames: usize, speed: &str) -> String {
    let mut s = String::from("<fcd-export>\n");
    for k in 0..frames {
        s += &format!(
            "  <timestep time=\"{:.2}\">\n    <vehicle id=\"v0\" x=\"{:.2}\" y=\"0.00\" angle=\"90.00\" type=\"car\" speed=\"{}\" lane=\"E1_0\"/>\n  </timestep>\n",
            k as f64 * 0.1,
            10.0 + k as f64,
            if k == 7 { speed } else { "10.00" }
        );
    }
    s + "</fcd-export>\n"
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    e.write_all(bytes).unwrap();
    e.finish().unwrap()
}

fn sim(root: &Path, name: &str, files: &[(&str, Vec<u8>)]) {
    let d = root.join(name);
    std::fs::create_dir_all(&d).unwrap();
    for (f, b) in files {
        std::fs::write(d.join(f), b).unwrap();
    }
}

/// Incomplete or bad simulations are listed, each once, naming the file: no network, an FCD
/// without vehicles, no eligible ego, `speed="nan"`, a bad vType, one huge XML comment, a
/// gzip stream with a bad trailer; the good simulation packs.
#[test]
fn sumo_bad_simulations_are_listed() {
    let root = tempfile::tempdir().unwrap();
    let r = root.path();
    let ok = |speed: &str| {
        vec![
            ("s.net.xml", NET.as_bytes().to_vec()),
            ("s.rou.xml", routes(CAR).into_bytes()),
            ("fcd.xml", fcd(31, speed).into_bytes()),
        ]
    };
    sim(r, "good", &ok("10.00"));
    let mut files = ok("10.00");
    files.remove(0);
    sim(r, "no-net", &files);
    let mut files = ok("10.00");
    files[2].1 =
        b"<fcd-export><timestep time=\"0.00\"/><timestep time=\"0.10\"/></fcd-export>".to_vec();
    sim(r, "no-vehicles", &files);
    let mut files = ok("10.00");
    files[2].1 = fcd(15, "10.00").into_bytes();
    sim(r, "no-ego", &files);
    sim(r, "nan-speed", &ok("nan"));
    let mut files = ok("10.00");
    files[1].1 = routes(r#"<vType id="car" vClass="passenger" length="1e308"/>"#).into_bytes();
    sim(r, "bad-vtype", &files);
    let mut files = ok("10.00");
    let mut big = b"<!-- ".to_vec();
    big.resize(20 << 20, b'x');
    big.extend_from_slice(b" -->\n");
    big.extend_from_slice(fcd(31, "10.00").as_bytes());
    files[2] = ("fcd.xml.gz", gzip(&big));
    assert!(files[2].1.len() < 1 << 20);
    sim(r, "huge-comment", &files);
    let mut files = ok("10.00");
    let mut gz = gzip(fcd(31, "10.00").as_bytes());
    let n = gz.len();
    gz[n - 6] ^= 0xff; // the CRC-32 of the trailer
    files[2] = ("fcd.xml.gz", gz);
    sim(r, "bad-trailer", &files);

    let out = tempfile::tempdir().unwrap();
    let (m, _) = pack_inputs(vec![(Format::Sumo, r.into())], out.path(), false).unwrap();
    assert_eq!(m.num_samples, 2, "{:#?}", m.skipped);
    let reasons: Vec<String> = m
        .skipped
        .iter()
        .map(|s| format!("{} | {} | {}", s.file, s.record, s.reason))
        .collect();
    let one = |dir: &str, want: &str| {
        let hits: Vec<&String> = reasons
            .iter()
            .filter(|r| r.contains(&format!("/{dir} |")))
            .collect();
        assert_eq!(hits.len(), 1, "{dir}: {reasons:#?}");
        assert!(hits[0].contains(want), "{dir}: {}", hits[0]);
    };
    one("no-net", "no network file (*.net.xml[.gz])");
    one("no-vehicles", "fcd.xml: 2 timesteps but no <vehicle>");
    one("no-ego", "no window to pack: 15 timesteps and 1 vehicles");
    one("nan-speed", "fcd.xml line 24");
    one(
        "nan-speed",
        "field `speed` = \"nan\" is not a finite number",
    );
    one("bad-vtype", "s.rou.xml line 2");
    one(
        "bad-vtype",
        "vType car: attribute `length` = 1e308 m is outside 0..=50 m",
    );
    one("huge-comment", "longer than 16 MiB");
    one("bad-trailer", "fcd.xml.gz: cannot read past byte");
    assert!(
        !reasons.iter().any(|r| r.contains("line 1 (byte 0)")),
        "{reasons:#?}"
    );
    assert_eq!(m.skipped.len(), 7, "{reasons:#?}");
}

// ---- the guards after the features -----------------------------------------------------------

/// The shard writer refuses a non-finite value where the mask is 1 (a bug guard: the bounds
/// above keep them out), naming the tensor, the sample and the scene; padding is not checked.
#[test]
fn shard_writer_refuses_nonfinite_values() {
    let cfg = tiny_config();
    let scn = junction_scene("guard", 31, [0.0, 0.0]);
    let g = planmae::scenario::lanegraph::LaneGraph::new(&scn.lanes);
    let good = planmae::features::extract::extract(&scn, &g, scn.ego, 0, &cfg.data).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let mut w = planmae::shards::ShardWriter::new(dir.path(), "train", 8, &cfg.data);
    w.push(good.clone()).unwrap();
    let mut bad = good.clone();
    let k = bad.agents_mask.iter().position(|&m| m == 1).unwrap();
    bad.agents[k * 13 + 4] = f32::NAN;
    let err = format!("{:#}", w.push(bad).unwrap_err());
    assert!(err.contains("tensor `agents`"), "{err}");
    assert!(
        err.contains("sample 1 of split train (scene guard, ego ego"),
        "{err}"
    );
    let mut bad = good.clone();
    bad.ego_state[3] = f32::INFINITY;
    assert!(format!("{:#}", w.push(bad).unwrap_err()).contains("tensor `ego_state` holds inf"));
    let mut padded = good.clone();
    let k = padded.map_mask.iter().position(|&m| m == 0).unwrap();
    padded.map[k * 8] = f32::NAN;
    w.push(padded).unwrap();
}

/// `planmae inspect` warns about non-finite values and values beyond the documented bounds,
/// here written into a shard behind the writer's back.
#[test]
fn inspect_warns_about_nonfinite_and_out_of_bound_columns() {
    let dir = with_good(&[]);
    let out = tempfile::tempdir().unwrap();
    let (m, _) = pack_dir(dir.path(), out.path());
    let v = planmae::shards::stats::inspect_data(out.path(), 10).unwrap();
    assert_eq!(
        v["warnings"].as_array().unwrap().len(),
        0,
        "{}",
        v["warnings"]
    );

    let cfg = tiny_config();
    let scn = junction_scene("good", 31, [0.0, 0.0]);
    let g = planmae::scenario::lanegraph::LaneGraph::new(&scn.lanes);
    let mut s = planmae::features::extract::extract(&scn, &g, scn.ego, 0, &cfg.data).unwrap();
    let k = s.agents_mask.iter().position(|&m| m == 1).unwrap();
    s.agents[k * 13 + 4] = 500.0; // vx
    s.ego_state[7] = f32::NAN; // steer
    let shapes = planmae::data::batch::sample_shapes(&cfg.data);
    let (split, info) = m.splits.iter().find(|(_, i)| i.num_samples > 0).unwrap();
    let n = info.shards[0].num_samples;
    let bytes = planmae::shards::encode_shard(&vec![s; n], &shapes).unwrap();
    std::fs::write(out.path().join(&info.shards[0].file), bytes).unwrap();
    let v = planmae::shards::stats::inspect_data(out.path(), 10).unwrap();
    let w: Vec<String> = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect();
    assert!(
        w.iter()
            .any(|x| x.starts_with("agents.vx:") && x.contains("beyond the bound |v| <= 100.001")),
        "{split}: {w:#?}"
    );
    assert!(
        w.iter()
            .any(|x| x.starts_with("ego_state.steer:") && x.contains("non-finite")),
        "{w:#?}"
    );
}
