//! Features, pack -> shards -> loader round trips, and bad input, on hand-made scenes.

mod common;

use std::path::Path;

use common::*;
use planmae::data::loader::{load_all, Loader, LoaderOptions, SplitSource};
use planmae::features::extract::extract;
use planmae::scenario::lanegraph::LaneGraph;
use planmae::scenario::{EgoPolicy, Format};
use planmae::shards::Manifest;

fn close(a: f32, b: f64) -> bool {
    (a as f64 - b).abs() < 1e-4
}

#[test]
fn features_of_the_junction_scene() {
    let cfg = tiny_config();
    let scn = junction_scene("j", 21, [1000.0, -500.0]);
    let graph = LaneGraph::new(&scn.lanes);
    let s = extract(&scn, &graph, scn.ego, 0, &cfg.data).unwrap();
    let d = &cfg.data;
    let (n, h, f) = (d.agents, d.history + 1, d.future);
    assert_eq!(s.agents.len(), n * h * 13);
    assert_eq!(s.map.len(), d.lanes * d.lane_points * 8);
    // Ego at the origin, heading 0, driving at 10 m/s along +x, not turning.
    let e = &s.ego_state;
    for (k, want) in [0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 4.5, 1.9, 1.5]
        .iter()
        .enumerate()
    {
        assert!(close(e[k], *want), "ego_state[{k}] = {} want {want}", e[k]);
    }
    // Nearest first: pedestrian (16.5 m), lead (20 m), late (30.2 m), oncoming (70 m).
    let agent = |slot: usize, k: usize, c: usize| s.agents[(slot * h + k) * 13 + c];
    let cur = h - 1;
    assert!(close(agent(1, cur, 0), 20.0) && close(agent(1, cur, 1), 0.0));
    assert!(close(agent(1, cur, 2), 1.0) && close(agent(1, cur, 4), 10.0));
    // History frame 0: the lead was 10 m behind its current pose; dx is in its own frame.
    assert!(close(agent(1, 0, 0), 10.0) && close(agent(1, 0, 11), -10.0));
    assert!(close(agent(0, cur, 8), 0.5), "slot 0 is the pedestrian");
    assert!(
        close(agent(3, cur, 0), 70.0) && close(agent(3, cur, 2), -1.0),
        "oncoming faces -x"
    );
    // `late` appears 5 frames before the current one: 6 valid history frames, zeros elsewhere.
    let late_mask: u32 = s.agents_mask[2 * h..3 * h].iter().map(|&m| m as u32).sum();
    assert_eq!(late_mask, 6);
    assert!(
        s.agents[2 * h * 13..(2 * h + 4) * 13]
            .iter()
            .all(|&v| v == 0.0),
        "padded frames are zero"
    );
    // Futures: the ego moves 1 m per frame.
    assert!(close(s.ego_future[0], 1.0) && close(s.ego_future[(f - 1) * 3], f as f64));
    assert!(s.ego_future_mask.iter().all(|&m| m == 1));
    assert!(
        close(s.agents_future[(h - h) * 3 + f * 3], 21.0),
        "lead's first future x"
    );
    // Ego history: same columns, in the current ego frame; 10 frames ago it was 10 m behind.
    assert!(close(s.ego_history[0], -10.0) && close(s.ego_history[(h - 1) * 11], 0.0));
    // Map: every slot filled (plenty of lane within 60 m); points 1 m apart along a lane piece.
    assert!(s.map_mask.iter().all(|&m| m <= 1));
    let first_piece_pts: usize = s.map_mask[..d.lane_points]
        .iter()
        .map(|&m| m as usize)
        .sum();
    assert!(first_piece_pts >= 2);
    let p0 = [s.map[0], s.map[1]];
    let p1 = [s.map[8], s.map[9]];
    let gap = ((p0[0] - p1[0]).powi(2) + (p0[1] - p1[1]).powi(2)).sqrt();
    assert!((gap - 1.0).abs() < 1e-3, "lane spacing {gap}");
    for slot in 0..d.lanes {
        for k in 0..d.lane_points {
            if s.map_mask[slot * d.lane_points + k] == 0 {
                let o = (slot * d.lane_points + k) * 8;
                assert!(s.map[o..o + 8].iter().all(|&v| v == 0.0));
            }
        }
    }
    // Route: starts near the ego and goes forward.
    assert!(s.route_mask[0] == 1 && s.route[0].abs() < 2.5 && s.route[1].abs() < 1.0);
    assert!(s.route_mask.iter().filter(|&&m| m == 1).count() >= 5);
}

#[test]
fn features_do_not_depend_on_the_global_frame() {
    let cfg = tiny_config();
    let a = junction_scene("a", 21, [0.0, 0.0]);
    let b = junction_scene("b", 21, [5000.0, 123.0]);
    let sa = extract(&a, &LaneGraph::new(&a.lanes), a.ego, 0, &cfg.data).unwrap();
    let sb = extract(&b, &LaneGraph::new(&b.lanes), b.ego, 0, &cfg.data).unwrap();
    for (x, y) in sa
        .agents
        .iter()
        .zip(&sb.agents)
        .chain(sa.map.iter().zip(&sb.map))
        .chain(sa.route.iter().zip(&sb.route))
    {
        assert!((x - y).abs() < 1e-3, "{x} vs {y}");
    }
}

fn write_scene(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}

/// Six good scenes of 31 frames (two windows each at stride 10 with T_h = T_f = 10) and one
/// of each kind of bad input.
fn scene_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for i in 0..6 {
        let scn = junction_scene(&format!("scene{i}"), 31, [100.0 * i as f64, 0.0]);
        write_scene(
            dir.path(),
            &format!("scene{i}.json"),
            &serde_json::to_string(&scn).unwrap(),
        );
    }
    let good = serde_json::to_string(&junction_scene("x", 31, [0.0, 0.0])).unwrap();
    write_scene(dir.path(), "bad-malformed.json", &good[..good.len() / 2]);
    let mut s = junction_scene("noego", 31, [0.0, 0.0]);
    s.ego = 99;
    write_scene(
        dir.path(),
        "bad-noego.json",
        &serde_json::to_string(&s).unwrap(),
    );
    let mut s = junction_scene("short", 15, [0.0, 0.0]);
    s.id = "short".into();
    write_scene(
        dir.path(),
        "bad-short.json",
        &serde_json::to_string(&s).unwrap(),
    );
    let mut s = junction_scene("dt", 31, [0.0, 0.0]);
    s.dt = 0.2;
    write_scene(
        dir.path(),
        "bad-dt.json",
        &serde_json::to_string(&s).unwrap(),
    );
    let text = serde_json::to_string(&junction_scene("inf", 31, [0.0, 0.0]))
        .unwrap()
        .replacen("\"x\":[", "\"x\":[1e999,", 1);
    write_scene(dir.path(), "bad-inf.json", &text);
    dir
}

fn pack(
    input: &Path,
    out: &Path,
    strict: bool,
) -> anyhow::Result<(Manifest, planmae::shards::pack::PackSummary)> {
    let cfg = tiny_config();
    planmae::shards::pack::run(
        &cfg,
        &planmae::shards::pack::PackOptions {
            inputs: vec![(Format::Json, input.to_path_buf())],
            out: out.to_path_buf(),
            ego: EgoPolicy::Sdc,
            strict,
            limit: 0,
            progress: false,
        },
    )
}

#[test]
fn pack_skips_bad_scenes_and_round_trips() {
    tch::set_num_threads(1);
    let input = scene_dir();
    let out = tempfile::tempdir().unwrap();
    let (m, summary) = pack(input.path(), out.path(), false).unwrap();
    assert_eq!(m.num_samples, 12, "6 scenes x 2 windows");
    assert_eq!(summary.samples, 12);
    let reasons: Vec<String> = m
        .skipped
        .iter()
        .map(|s| format!("{} | {} | {}", s.file, s.record, s.reason))
        .collect();
    assert_eq!(m.skipped.len(), 5, "{reasons:#?}");
    let find = |file: &str| {
        reasons
            .iter()
            .find(|r| r.contains(file))
            .unwrap_or_else(|| panic!("{file} not skipped: {reasons:#?}"))
    };
    assert!(find("bad-malformed.json").contains("malformed"));
    assert!(find("bad-noego.json").contains("ego"));
    assert!(find("bad-short.json").contains("too few frames"));
    assert!(find("bad-dt.json").contains("dt"));
    assert!(find("bad-inf.json").contains("line"));
    // Splits are by scene: both windows of a scene are in the same split.
    let total: usize = m.splits.values().map(|s| s.num_samples).sum();
    assert_eq!(total, 12);
    for s in m.splits.values() {
        assert_eq!(s.num_samples, 2 * s.num_groups);
    }
    // Manifest and resolved config are on disk; the shapes are the config's.
    let again = Manifest::load(out.path()).unwrap();
    assert_eq!(again, m);
    assert_eq!(m.shapes["agents"], vec![4, 11, 13]);
    assert!(out.path().join("config.json").exists());

    // Every packed sample reads back exactly as extracted.
    let cfg = tiny_config();
    let mut seen = 0;
    for (name, info) in &m.splits {
        if info.num_samples == 0 {
            continue;
        }
        let src = SplitSource::open(out.path(), name).unwrap();
        let batch = load_all(&src).unwrap();
        assert_eq!(batch.size() as usize, info.num_samples);
        let shard = planmae::shards::read_shard(
            &out.path().join(&info.shards[0].file),
            &planmae::data::batch::sample_shapes(&cfg.data),
        )
        .unwrap();
        let meta = &shard.meta[0];
        let scn: planmae::scenario::Scenario = serde_json::from_str(
            &std::fs::read_to_string(input.path().join(format!("{}.json", meta.scenario))).unwrap(),
        )
        .unwrap();
        let s = extract(
            &scn,
            &LaneGraph::new(&scn.lanes),
            scn.ego,
            meta.start,
            &cfg.data,
        )
        .unwrap();
        let agents = Vec::<f32>::try_from(shard.tensors[2].get(0).flatten(0, -1)).unwrap();
        assert_eq!(agents, s.agents);
        let map = Vec::<f32>::try_from(shard.tensors[4].get(0).flatten(0, -1)).unwrap();
        assert_eq!(map, s.map);
        let mm = Vec::<u8>::try_from(shard.tensors[5].get(0).flatten(0, -1)).unwrap();
        assert_eq!(mm, s.map_mask);
        seen += info.num_samples;
    }
    assert_eq!(seen, 12);
}

#[test]
fn pack_strict_fails_on_the_first_bad_scene_and_empty_input_fails() {
    let input = scene_dir();
    let out = tempfile::tempdir().unwrap();
    let err = pack(input.path(), out.path(), true).unwrap_err();
    assert!(format!("{err:#}").contains("bad-"), "{err:#}");
    assert!(
        !out.path().join("manifest.json").exists(),
        "a failed pack leaves no manifest"
    );
    let only_bad = tempfile::tempdir().unwrap();
    write_scene(only_bad.path(), "x.json", "{ nope");
    let err = pack(only_bad.path(), out.path(), false).unwrap_err();
    assert!(
        format!("{err:#}").contains("nothing could be packed"),
        "{err:#}"
    );
}

#[test]
fn pack_is_deterministic() {
    let input = scene_dir();
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let (ma, _) = pack(input.path(), a.path(), false).unwrap();
    pack(input.path(), b.path(), false).unwrap();
    for info in ma.splits.values() {
        for s in &info.shards {
            let (x, y) = (
                std::fs::read(a.path().join(&s.file)).unwrap(),
                std::fs::read(b.path().join(&s.file)).unwrap(),
            );
            assert!(
                x == y,
                "{} differs between two packs of the same input",
                s.file
            );
        }
    }
}

#[test]
fn loader_order_depends_only_on_seed_and_epoch() {
    tch::set_num_threads(1);
    let input = tempfile::tempdir().unwrap();
    for i in 0..20 {
        let mut scn = junction_scene(&format!("s{i}"), 21, [10.0 * i as f64, 0.0]);
        // Features are translation invariant: tag each scene by its lead car's length.
        scn.tracks[0].length = 1.0 + i as f64;
        write_scene(
            input.path(),
            &format!("s{i}.json"),
            &serde_json::to_string(&scn).unwrap(),
        );
    }
    let out = tempfile::tempdir().unwrap();
    let cfg = {
        let mut c = tiny_config();
        c.pack.split.train = 1.0;
        c.pack.split.val = 0.0;
        c.pack.split.test = 0.0;
        c.pack.shard_size = 3;
        c
    };
    pack_json(&cfg, input.path(), out.path());
    let src = SplitSource::open(out.path(), "train").unwrap();
    assert_eq!(src.num_samples(), 20);
    // Each sample is identified by its lead car's length (agent slot 1, column 8, current frame).
    let order = |epoch: u64, skip: usize, budget: u64| -> Vec<Vec<f32>> {
        let opts = LoaderOptions {
            batch_size: 4,
            seed: 7,
            epoch,
            skip_batches: skip,
            memory_budget: budget,
            ..Default::default()
        };
        Loader::new(&src, opts)
            .map(|b| {
                Vec::<f32>::try_from(b.unwrap().agents.select(1, 1).select(1, -1).select(1, 8))
                    .unwrap()
            })
            .collect()
    };
    let a = order(0, 0, 4 << 30);
    assert_eq!(a.len(), 5);
    assert_eq!(a, order(0, 0, 4 << 30), "same seed and epoch, same batches");
    assert_ne!(a, order(1, 0, 4 << 30), "another epoch reshuffles");
    assert_eq!(
        &a[2..],
        &order(0, 2, 4 << 30)[..],
        "skipping resumes mid-epoch"
    );
    // Block shuffling (tiny memory budget) still covers every sample exactly once per epoch.
    let mut blocked: Vec<f32> = order(0, 0, 1).into_iter().flatten().collect();
    let mut full: Vec<f32> = a.into_iter().flatten().collect();
    blocked.sort_by(f32::total_cmp);
    full.sort_by(f32::total_cmp);
    assert_eq!(blocked, full);
}

#[test]
fn one_pack_mixes_formats() {
    let json_dir = tempfile::tempdir().unwrap();
    for i in 0..3 {
        let scn = junction_scene(&format!("mix{i}"), 21, [0.0, 0.0]);
        write_scene(
            json_dir.path(),
            &format!("mix{i}.json"),
            &serde_json::to_string(&scn).unwrap(),
        );
    }
    let sumo = root().join("data-sample/sumo/grid-s3");
    let raw = vec![
        format!("json:{}", json_dir.path().display()),
        format!("sumo:{}", sumo.display()),
    ];
    let inputs = planmae::shards::pack::parse_inputs(&raw, None).unwrap();
    assert_eq!(inputs[0].0, Format::Json);
    assert_eq!(inputs[1].0, Format::Sumo);
    let e = planmae::shards::pack::parse_inputs(&["plain/path".to_string()], None).unwrap_err();
    assert!(format!("{e:#}").contains("FORMAT:PATH"), "{e:#}");
    let out = tempfile::tempdir().unwrap();
    let (m, _) = planmae::shards::pack::run(
        &tiny_config(),
        &planmae::shards::pack::PackOptions {
            inputs,
            out: out.path().to_path_buf(),
            ego: EgoPolicy::Sdc,
            strict: false,
            limit: 0,
            progress: false,
        },
    )
    .unwrap();
    let groups: usize = m.splits.values().map(|s| s.num_groups).sum();
    assert_eq!(groups, 4, "three JSON scenes and one simulation");
    assert!(m.num_samples > 3);
}
