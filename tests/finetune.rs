//! Fine-tuning and evaluation end to end on a tiny packed set: perturbation rules, loading
//! pretrained encoders, a fine-tune that lowers the planning error, deterministic eval, and the
//! mismatch errors.

mod common;

use std::path::Path;

use common::*;
use planmae::config::Config;
use planmae::eval::run::{evaluate, load_model, EvalOptions, Planner};
use planmae::finetune::{is_encoder, is_score_head, perturb};
use tch::Kind;

/// 16 junction scenes whose egos drive at different speeds: 12 pinned to `train`, 4 to `test`.
fn packed(out: &Path) {
    let input = tempfile::tempdir().unwrap();
    let group = |i: usize| {
        Some(if i < 12 {
            "train-group".to_string()
        } else {
            "test-group".to_string()
        })
    };
    write_speed_scenes(input.path(), 16, 21, |i| 3.0 + i as f64 * 0.5, group);
    let mut cfg = tiny_config();
    cfg.pack
        .split_groups
        .insert("train-group".into(), "train".into());
    cfg.pack
        .split_groups
        .insert("test-group".into(), "test".into());
    pack_json(&cfg, input.path(), out);
}

fn cfg(extra: &[&str]) -> Config {
    let mut sets: Vec<String> = [
        "train.batch_size=4",
        "train.lr=0.002",
        "train.warmup_steps=5",
        "train.checkpoint_every=1000",
        "finetune.perturb_prob=0",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    sets.extend(extra.iter().map(|s| s.to_string()));
    Config::load(&root().join("configs/test-tiny.json"), &sets).unwrap()
}

#[test]
fn perturbation_moves_the_scene_rigidly_and_is_rejected_on_overlap() {
    tch::set_num_threads(1);
    tch::manual_seed(1);
    let c = cfg(&[]);
    let b = planmae::data::Batch::random(&c.data, 6, 3, tch::Device::Cpu);
    // prob 0: nothing changes.
    let same = perturb(&b, 0.0, &c.finetune.perturb_bounds);
    // (x, y only: random test headings are not wrapped to (-pi, pi], re-centring wraps them.)
    assert_eq!(
        (same.ego_future - &b.ego_future)
            .narrow(-1, 0, 2)
            .abs()
            .max()
            .double_value(&[]),
        0.0
    );
    // prob 1, no agents near: the whole scene moves; distances between map points are kept.
    let far = planmae::data::Batch {
        agents_mask: b.agents_mask.zeros_like(),
        ..b.map_tensors(|t| t.shallow_clone())
    };
    let moved = perturb(&far, 1.0, &c.finetune.perturb_bounds);
    let d = (&moved.map - &far.map).abs().max().double_value(&[]);
    assert!(d > 1e-3, "scene re-centred on the perturbed pose");
    let gap = |m: &tch::Tensor| {
        (m.select(2, 0).narrow(-1, 0, 2) - m.select(2, 1).narrow(-1, 0, 2))
            .square()
            .sum_dim_intlist(-1, false, Kind::Float)
    };
    let both = far
        .map_mask
        .select(2, 0)
        .logical_and(&far.map_mask.select(2, 1))
        .to_kind(Kind::Float);
    assert!(
        ((gap(&moved.map) - gap(&far.map)) * both)
            .abs()
            .max()
            .double_value(&[])
            < 1e-2
    );
    assert!(
        moved.ego_state.select(-1, 3).min().double_value(&[]) >= 0.0,
        "speed clamped at 0"
    );
    // An agent sitting on the ego: every perturbation overlaps it and is rejected.
    let blocked_agents = far.agents.copy();
    let cur = blocked_agents.size()[2] - 1;
    let mut a0 = blocked_agents.select(1, 0).select(1, cur);
    let _ = a0.fill_(0.0);
    let _ = a0.select(-1, 2).fill_(1.0);
    let _ = a0.select(-1, 8).fill_(20.0);
    let _ = a0.select(-1, 9).fill_(20.0);
    let mask = far.agents_mask.copy();
    let _ = mask.select(1, 0).select(1, cur).fill_(1);
    let blocked = planmae::data::Batch {
        agents: blocked_agents,
        agents_mask: mask,
        ..far.map_tensors(|t| t.shallow_clone())
    };
    let kept = perturb(&blocked, 1.0, &c.finetune.perturb_bounds);
    assert_eq!((kept.map - &blocked.map).abs().max().double_value(&[]), 0.0);
}

#[test]
fn finetune_lowers_the_planning_error_and_eval_is_deterministic() {
    tch::set_num_threads(1);
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let runs = tempfile::tempdir().unwrap();
    let opts = EvalOptions {
        split: "test".into(),
        batch_size: 8,
        latency_samples: 2,
    };
    // Positions from the actor's current position: an untrained head is far off, so the fall
    // measures the training machinery (an anchored head starts at constant velocity, which is
    // exact on these constant-speed scenes).
    let absolute = "model.trajectory=absolute";
    let short = runs.path().join("short");
    finetune(
        &cfg(&["train.max_steps=1", absolute]),
        data.path(),
        &short,
        None,
    )
    .unwrap();
    let before = evaluate(
        &Planner::from(load_model(&short, tch::Device::Cpu).unwrap()),
        data.path(),
        &opts,
    )
    .unwrap()
    .report;
    let long = runs.path().join("long");
    finetune(
        &cfg(&["train.max_steps=150", absolute]),
        data.path(),
        &long,
        None,
    )
    .unwrap();
    let lm = Planner::from(load_model(&long, tch::Device::Cpu).unwrap());
    let after = evaluate(&lm, data.path(), &opts).unwrap().report;
    let (b, a) = (
        before["planning"]["minADE"].as_f64().unwrap(),
        after["planning"]["minADE"].as_f64().unwrap(),
    );
    assert!(a < 0.5 * b, "planning minADE {b:.3} -> {a:.3}");
    assert_eq!(after["num_scenes"], 4);
    // Standing and moving egos split the scenes; samples.csv's rows are those of the split.
    let m = &after["ego_motion"];
    assert_eq!(
        m["standing"]["scenes"].as_i64().unwrap() + m["moving"]["scenes"].as_i64().unwrap(),
        4
    );
    let again = evaluate(&lm, data.path(), &opts).unwrap().report;
    for k in ["planning", "prediction", "collision_rate", "horizons"] {
        assert_eq!(after[k], again[k], "eval is deterministic ({k})");
    }
    // The same model driving its most probable mode (the paper's pick; the default drives the
    // minimum-risk one): the best mode and its errors are unchanged, and the default's report
    // carries the most probable mode's errors beside its own.
    let mut by_score = load_model(&long, tch::Device::Cpu).unwrap();
    by_score.selection = planmae::eval::metrics::Selection::Score;
    let score = evaluate(&Planner::from(by_score), data.path(), &opts)
        .unwrap()
        .report;
    assert!(score["name"].as_str().unwrap().ends_with("+score"));
    assert!(!after["name"].as_str().unwrap().contains('+'));
    assert_eq!(score["selection"], "score");
    assert_eq!(after["selection"], "risk");
    assert_eq!(score["planning"]["minADE"], after["planning"]["minADE"]);
    assert_eq!(
        after["planning"]["topADE_by_score"],
        score["planning"]["topADE"]
    );
    assert_eq!(
        after["planning"]["topFDE_by_score"],
        score["planning"]["topFDE"]
    );
    assert!(score["planning"].get("topADE_by_score").is_none());
    let top = after["planning"]["topADE"].as_f64().unwrap();
    assert!(top >= after["planning"]["minADE"].as_f64().unwrap() - 1e-9);
    // A checkpoint whose features differ from the data is refused.
    let other = tempfile::tempdir().unwrap();
    let e = {
        let mut m = planmae::shards::Manifest::load(data.path()).unwrap();
        m.data.lanes = 3;
        for e in std::fs::read_dir(data.path()).unwrap().flatten() {
            std::fs::copy(e.path(), other.path().join(e.file_name())).unwrap();
        }
        planmae::util::write_json(&other.path().join("manifest.json"), &m).unwrap();
        evaluate(&lm, other.path(), &opts).err().unwrap()
    };
    assert!(
        format!("{e:#}").contains("packed with feature settings"),
        "{e:#}"
    );
}

/// `planmae finetune` on CPU, no resume, no progress bar.
fn finetune(
    c: &Config,
    data: &Path,
    out: &Path,
    init: Option<&Path>,
) -> anyhow::Result<(
    planmae::train::TrainSummary,
    Option<planmae::train::WeightReport>,
)> {
    planmae::finetune::run(c, data, out, init, false, tch::Device::Cpu, false)
}

/// A packed set and a 2-step pretraining run on it: (data dir, runs dir, pretraining run).
fn pretrained() -> (tempfile::TempDir, tempfile::TempDir, std::path::PathBuf) {
    tch::set_num_threads(1);
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let runs = tempfile::tempdir().unwrap();
    let pt = runs.path().join("pt");
    let c = cfg(&["train.max_steps=2"]);
    planmae::pretrain::run(&c, data.path(), &pt, false, tch::Device::Cpu, false).unwrap();
    (data, runs, pt)
}

#[test]
fn init_loads_only_the_pretrained_encoders() {
    let (data, runs, pt) = pretrained();
    let ft = runs.path().join("ft");
    let (_, rep) = finetune(&cfg(&["train.max_steps=1"]), data.path(), &ft, Some(&pt)).unwrap();
    let rep = rep.unwrap();
    assert!(!rep.loaded.is_empty());
    assert!(rep.loaded.iter().all(|n| is_encoder(n)));
    assert!(
        rep.missing.iter().all(|n| n.starts_with("decoder.")),
        "{:?}",
        rep.missing
    );
    // Another model width cannot take these encoders: a clear shape error.
    let e = finetune(
        &cfg(&["train.max_steps=1", "model.dim=16"]),
        data.path(),
        &runs.path().join("bad"),
        Some(&pt),
    )
    .err()
    .unwrap();
    assert!(format!("{e:#}").contains("shape"), "{e:#}");
    // `eval` and `simulate` plan with a fine-tuned run; a pretraining run, which holds every
    // model tensor too (its decoder untrained), is refused by name.
    assert!(planmae::eval::run::load_model(&ft, tch::Device::Cpu).is_ok());
    let e = planmae::eval::run::load_model(&pt, tch::Device::Cpu)
        .err()
        .unwrap();
    let msg = format!("{e:#}");
    assert!(msg.contains("a `planmae pretrain` run"), "{msg}");
    assert!(msg.contains("pretrain."), "{msg}");
}

/// The weights of a run's latest checkpoint, by name.
fn weights(run: &Path) -> std::collections::HashMap<String, tch::Tensor> {
    let ckpt = planmae::train::checkpoint::resolve(run).unwrap();
    tch::Tensor::read_safetensors(ckpt.join(planmae::train::checkpoint::MODEL_FILE))
        .unwrap()
        .into_iter()
        .collect()
}

#[test]
fn frozen_encoders_keep_the_pretrained_weights_while_the_decoder_trains() {
    let (data, runs, pt) = pretrained();
    let run = |name: &str, freeze: bool| {
        let ft = runs.path().join(name);
        let c = cfg(&[
            "train.max_steps=3",
            &format!("finetune.freeze_encoders={freeze}"),
        ]);
        finetune(&c, data.path(), &ft, Some(&pt)).unwrap();
        weights(&ft)
    };
    let before = weights(&pt);
    let changed =
        |w: &std::collections::HashMap<String, tch::Tensor>, n: &str| !w[n].equal(&before[n]);
    let frozen = run("frozen", true);
    let free = run("free", false);
    let enc: Vec<&String> = frozen.keys().filter(|n| is_encoder(n)).collect();
    assert!(!enc.is_empty());
    assert!(
        enc.iter().all(|n| !changed(&frozen, n)),
        "a frozen encoder tensor moved"
    );
    assert!(
        enc.iter().any(|n| changed(&free, n)),
        "without freezing the encoders train"
    );
    // The frozen run's decoder left its initialisation (rebuilt here with the run's seed).
    let c = cfg(&["train.max_steps=3"]);
    tch::manual_seed(c.train.seed as i64);
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let _task = planmae::finetune::FinetuneTask::new(&vs.root(), &c);
    let init = vs.variables();
    let dec: Vec<&String> = frozen
        .keys()
        .filter(|n| n.starts_with("decoder."))
        .collect();
    assert!(!dec.is_empty());
    assert!(
        dec.iter().any(|n| !frozen[*n].equal(&init[*n])),
        "the decoder did not train"
    );
}

#[test]
fn a_score_stage_trains_only_the_score_heads_of_a_fine_tuned_model() {
    let (data, runs, pt) = pretrained();
    let ft = runs.path().join("ft");
    // The scene score head: its path encoder and cross block are score heads too.
    let scene = "model.score_head=scene";
    finetune(
        &cfg(&["train.max_steps=3", scene]),
        data.path(),
        &ft,
        Some(&pt),
    )
    .unwrap();
    let stage = runs.path().join("stage");
    let c = cfg(&["train.max_steps=40", "finetune.scores_only=true", scene]);
    let (_, rep) = finetune(&c, data.path(), &stage, Some(&ft)).unwrap();
    assert!(
        rep.unwrap().missing.is_empty(),
        "every tensor comes from the run"
    );
    let (before, after) = (weights(&ft), weights(&stage));
    let heads: Vec<&String> = after.keys().filter(|n| is_score_head(n)).collect();
    for part in [
        ".score.",
        ".score_traj.",
        ".score_scene.",
        ".plan.",
        ".pred.",
    ] {
        assert!(
            heads.iter().any(|n| n.contains(part)),
            "no {part} in {heads:?}"
        );
    }
    assert!(
        !after
            .keys()
            .any(|n| !is_score_head(n) && n.contains("score")),
        "a score tensor left out"
    );
    for (n, t) in &after {
        if !is_score_head(n) {
            assert!(t.equal(&before[n]), "`{n}` moved in a score stage");
        }
    }
    assert!(
        heads.iter().any(|n| !after[*n].equal(&before[*n])),
        "the score heads did not train"
    );
    // On fixed plans the heads fit which mode is best: the score loss falls.
    let cls = train_metric(&stage, "plan_cls");
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let (first, last) = (mean(&cls[..5]), mean(&cls[cls.len() - 5..]));
    assert!(last < 0.5 * first, "plan_cls {first:.3} -> {last:.3}");
    // A pretraining run has no decoder to take, and the stage needs a run at all.
    let one = cfg(&["train.max_steps=1", "finetune.scores_only=true"]);
    let e = finetune(&one, data.path(), &runs.path().join("bad"), Some(&pt))
        .err()
        .unwrap();
    assert!(format!("{e:#}").contains("not a fine-tuned run"), "{e:#}");
    let e = finetune(&one, data.path(), &runs.path().join("bad2"), None)
        .err()
        .unwrap();
    assert!(format!("{e:#}").contains("--init"), "{e:#}");
    // Resuming the stage as a full fine-tune would train other tensors: refused by name.
    let full = cfg(&["train.max_steps=40", scene]);
    let e = planmae::finetune::run(
        &full,
        data.path(),
        &stage,
        None,
        true,
        tch::Device::Cpu,
        false,
    )
    .err()
    .unwrap();
    assert!(format!("{e:#}").contains("finetune.scores_only"), "{e:#}");
}

#[test]
fn train_fraction_takes_evenly_spaced_whole_shards() {
    tch::set_num_threads(1);
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let src = planmae::data::SplitSource::open(data.path(), "train").unwrap();
    let mut fake = src.clone();
    fake.files = (0..10)
        .map(|i| (std::path::PathBuf::from(format!("s{i}")), 5, 1))
        .collect();
    let names = |s: &planmae::data::SplitSource| -> Vec<String> {
        s.files.iter().map(|f| f.0.display().to_string()).collect()
    };
    assert_eq!(names(&fake.subset(0.3)), ["s0", "s3", "s6"]);
    assert_eq!(fake.subset(0.3).num_samples(), 15);
    assert_eq!(names(&fake.subset(0.01)), ["s0"], "at least one shard");
    assert_eq!(fake.subset(1.0).files.len(), 10);
    // Out of range is a config error naming the key.
    let e = Config::load(
        &root().join("configs/test-tiny.json"),
        &["finetune.train_fraction=0".to_string()],
    )
    .err()
    .unwrap();
    assert!(
        format!("{e:#}").contains("finetune.train_fraction"),
        "{e:#}"
    );
}

/// After a short fine-tune on data-sample (SUMO), the model's top plans are about as smooth as
/// the logged futures: mean |jerk| within 2x (that the measure flags a zig-zag is tested with
/// hand-made paths in `eval::metrics`).
#[test]
fn anchored_plans_are_smooth_after_a_short_finetune_on_data_sample() {
    tch::set_num_threads(1);
    let data = tempfile::tempdir().unwrap();
    let mut c = cfg(&[
        "train.max_steps=60",
        "train.batch_size=16",
        "train.lr=0.001",
        "model.trajectory=route_anchored",
    ]);
    c.data.future = 30;
    c.pack.split = planmae::config::SplitFractions {
        train: 1.0,
        val: 0.0,
        test: 0.0,
    };
    c.pack.split_groups.insert("grid-s4".into(), "test".into());
    planmae::shards::pack::run(
        &c,
        &planmae::shards::pack::PackOptions {
            // The two short simulations (grid-s1 and grid-s2 are 200 s: 4.7x the windows).
            inputs: ["grid-s3", "grid-s4"]
                .iter()
                .map(|g| {
                    (
                        planmae::scenario::Format::Sumo,
                        root().join("data-sample/sumo").join(g),
                    )
                })
                .collect(),
            out: data.path().to_path_buf(),
            ego: planmae::scenario::EgoPolicy::Sdc,
            strict: true,
            limit: 0,
            progress: false,
        },
    )
    .unwrap();
    let runs = tempfile::tempdir().unwrap();
    let opts = EvalOptions {
        split: "test".into(),
        batch_size: 64,
        latency_samples: 1,
    };
    let jerk = |traj: &str| {
        let mut c = c.clone();
        c.model.trajectory = serde_json::from_value(serde_json::json!(traj)).unwrap();
        let run = runs.path().join(traj);
        finetune(&c, data.path(), &run, None).unwrap();
        let lm = Planner::from(load_model(&run, tch::Device::Cpu).unwrap());
        let r = evaluate(&lm, data.path(), &opts).unwrap().report;
        let f = |k: &str| r["comfort"][k].as_f64().unwrap();
        (f("plan_mean_abs_jerk"), f("logged_mean_abs_jerk"))
    };
    let (plan, logged) = jerk("route_anchored");
    eprintln!("mean |jerk|: top plan {plan:.2}, logged {logged:.2} m/s^3");
    assert!(logged > 0.1 && logged < 5.0, "logged futures: {logged}");
    assert!(plan <= 2.0 * logged, "top plan {plan} vs logged {logged}");
}

/// A test split of two scene groups: `by_group` has one row each, in split order, whose counts
/// add up to the split and whose scene-weighted means are the split's; `samples.csv` names
/// every sample's group and scene.
#[test]
fn eval_reports_each_scene_group() {
    // Egos at 2-12.5 m/s; in net-b their logged speed (vx) is half the speed they drive, so
    // constant velocity is exact in net-a and not in net-b.
    let input = tempfile::tempdir().unwrap();
    let frames = 21;
    for i in 0..8 {
        let mut scn = junction_scene(&format!("s{i}"), frames, [0.0, 0.0]);
        let (ego, v) = (scn.ego, 2.0 + i as f64 * 1.5);
        let net_b = i >= 5;
        for k in 0..frames {
            scn.tracks[ego].x[k] = -10.0 + v * (k as f64 - 10.0) * 0.1;
            scn.tracks[ego].vx[k] = if net_b { 0.5 * v } else { v };
        }
        scn.group = Some(if net_b { "net-b" } else { "net-a" }.to_string());
        std::fs::write(
            input.path().join(format!("s{i}.json")),
            serde_json::to_string(&scn).unwrap(),
        )
        .unwrap();
    }
    let mut cfg = tiny_config();
    cfg.pack.split = planmae::config::SplitFractions {
        train: 0.0,
        val: 0.0,
        test: 1.0,
    };
    let data = tempfile::tempdir().unwrap();
    pack_json(&cfg, input.path(), data.path());
    let opts = EvalOptions {
        split: "test".into(),
        batch_size: 3,
        latency_samples: 1,
    };
    let planner =
        Planner::Baseline(planmae::eval::baselines::Baseline::parse("constant-velocity").unwrap());
    let out = evaluate(&planner, data.path(), &opts).unwrap();
    let r = &out.report;
    let rows = r["by_group"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|g| g["group"].as_str().unwrap()).collect();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(sorted, ["net-a", "net-b"]);
    let n: i64 = rows.iter().map(|g| g["scenes"].as_i64().unwrap()).sum();
    assert_eq!(n, r["num_scenes"].as_i64().unwrap());
    assert_eq!(
        rows[0]["group"].as_str(),
        out.per_sample.meta.first().map(|m| m.group.as_str())
    );
    for k in ["minADE", "topFDE"] {
        let weighted: f64 = rows
            .iter()
            .map(|g| g["scenes"].as_f64().unwrap() * g[k].as_f64().unwrap())
            .sum::<f64>()
            / n as f64;
        let all = r["planning"][k].as_f64().unwrap();
        assert!(
            (weighted - all).abs() < 1e-4 * all.max(1.0),
            "{k}: {weighted} vs {all}"
        );
    }
    let ade = |g: &str| {
        rows.iter().find(|r| r["group"] == g).unwrap()["topADE"]
            .as_f64()
            .unwrap()
    };
    assert!(
        ade("net-a") < 0.05,
        "constant velocity is exact in net-a: {}",
        ade("net-a")
    );
    assert!(
        ade("net-b") > 1.0,
        "and half the speed in net-b: {}",
        ade("net-b")
    );
    let csv = out.per_sample.to_csv();
    let body: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(body.len(), 8);
    assert!(
        body.iter()
            .all(|l| l.contains(",net-a,s") || l.contains(",net-b,s")),
        "{csv}"
    );
}
