//! Pretraining: presets enable exactly their tasks, the summed loss falls on a tiny set, a
//! resumed run repeats the uninterrupted one, bad configs are clear errors.

mod common;

use std::path::Path;

use common::*;
use planmae::config::Config;
use planmae::pretrain::enabled_tasks;

fn preset(name: &str) -> Config {
    let base = root().join("configs/test-tiny.json");
    Config::load_with_presets(
        &base,
        &[root()
            .join(format!("configs/presets/{name}.json"))
            .display()
            .to_string()],
        &[],
    )
    .unwrap()
}

#[test]
fn finetune_presets_set_their_recipe() {
    let v = preset("vanilla-il");
    assert!(v.model.single_trajectory && v.finetune.perturb_prob == 0.0);
    let g = preset("gameformer");
    assert!(
        g.model.state_dropout == 0.0
            && g.finetune.perturb_prob == 0.0
            && !g.model.single_trajectory
    );
    let p = preset("plantf");
    assert!(p.model.state_dropout == 0.75 && p.finetune.perturb_prob == 0.5);
    // Every pretraining preset fine-tunes with the Plan-MAE recipe (dropout + perturbation).
    for name in ["plan-mae", "wo-mrr", "traj-mae", "forecast-mae", "sept"] {
        let c = preset(name);
        assert!(
            c.model.state_dropout > 0.0 && c.finetune.perturb_prob > 0.0,
            "{name}"
        );
    }
}

#[test]
fn each_preset_enables_exactly_its_tasks() {
    let cases: &[(&str, &[&str])] = &[
        ("plan-mae", &["mtr", "mrr", "mnr", "etr"]),
        ("wo-mrr", &["mtr", "mnr", "etr"]),
        ("wo-mtr", &["mrr", "mnr", "etr"]),
        ("wo-mnr", &["mtr", "mrr", "etr"]),
        ("wo-etr", &["mtr", "mrr", "mnr"]),
        ("etr-to-mnr", &["mtr", "mrr", "mnr", "align_mnr"]),
        ("traj-mae", &["mtr", "mrr"]),
        ("forecast-mae", &["mtr", "future", "mrr"]),
        ("sept", &["mtr", "mrr", "sub"]),
    ];
    for (name, want) in cases {
        let cfg = preset(name);
        assert_eq!(&enabled_tasks(&cfg), want, "preset {name}");
        let baseline = ["traj-mae", "forecast-mae", "sept"].contains(name);
        assert_eq!(
            cfg.pretrain.ego_as_agent, baseline,
            "{name}: baselines treat the ego as an agent"
        );
    }
}

/// Packs 16 junction scenes (each ego at its own speed) for test-tiny into `out`, all `train`.
fn packed(out: &Path) {
    let input = tempfile::tempdir().unwrap();
    write_speed_scenes(input.path(), 16, 21, |i| 4.0 + i as f64, |_| None);
    let mut cfg = tiny_config();
    cfg.pack.split.train = 1.0;
    cfg.pack.split.val = 0.0;
    cfg.pack.split.test = 0.0;
    pack_json(&cfg, input.path(), out);
}

fn losses(run: &Path) -> Vec<f64> {
    train_metric(run, "loss")
}

#[test]
fn the_summed_loss_falls_and_resume_repeats_the_run() {
    tch::set_num_threads(1);
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let sets = [
        "train.max_steps=120",
        "train.lr=0.003",
        "train.warmup_steps=5",
        "train.checkpoint_every=20",
        "train.batch_size=8",
    ];
    let cfg = Config::load(
        &root().join("configs/test-tiny.json"),
        &sets.map(String::from),
    )
    .unwrap();
    let runs = tempfile::tempdir().unwrap();
    let full = runs.path().join("full");
    planmae::pretrain::run(&cfg, data.path(), &full, false, tch::Device::Cpu, false).unwrap();
    let l = losses(&full);
    assert_eq!(l.len(), 120);
    let first: f64 = l[..5].iter().sum::<f64>() / 5.0;
    let last: f64 = l[115..].iter().sum::<f64>() / 5.0;
    assert!(
        last < 0.5 * first,
        "summed pretraining loss should fall: {first:.3} -> {last:.3}"
    );

    // Interrupted after step 60 (a checkpoint is saved there), then resumed.
    let part = runs.path().join("part");
    let src = planmae::data::SplitSource::open(data.path(), "train").unwrap();
    tch::manual_seed(cfg.train.seed as i64);
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let task = planmae::pretrain::PretrainTask::new(&vs.root(), &cfg, 120);
    let opts = planmae::train::TrainOptions {
        stop_at_step: Some(60),
        config: Some(cfg.clone()),
        handle_ctrlc: false,
        ..Default::default()
    };
    let e = planmae::train::train(&part, &vs, &task, &src, None, &cfg.train, &opts).unwrap_err();
    assert!(
        e.chain().any(|c| c.is::<planmae::train::Interrupted>()),
        "{e:#}"
    );
    planmae::pretrain::run(&cfg, data.path(), &part, true, tch::Device::Cpu, false).unwrap();
    assert_eq!(losses(&part), l, "the resumed run logs the same losses");
}

#[test]
fn data_packed_with_other_features_is_refused() {
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let cfg = Config::load(
        &root().join("configs/test-tiny.json"),
        &["data.lanes=7".into()],
    )
    .unwrap();
    let runs = tempfile::tempdir().unwrap();
    let e = planmae::pretrain::run(
        &cfg,
        data.path(),
        &runs.path().join("r"),
        false,
        tch::Device::Cpu,
        false,
    )
    .unwrap_err();
    assert!(
        format!("{e:#}").contains("packed with feature settings"),
        "{e:#}"
    );
}
