//! The training engine on a toy task (a linear map from the ego state to its future) over data
//! packed from hand-made scenes: overfitting, exact resume, NaN handling, checkpoints (also of the
//! real model), AdamW and the schedule.

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::sync::Mutex;

use anyhow::Result;
use common::*;
use planmae::config::{Config, TrainConfig};
use planmae::data::{Batch, SplitSource};
use planmae::model::PlanModel;
use planmae::scenario::AgentType;
use planmae::train::checkpoint::{self, CheckpointState};
use planmae::train::optim::default_no_decay;
use planmae::train::{
    train, AdamW, Interrupted, Losses, NonFinite, Schedule, Task, TrainOptions, INTERRUPTED,
};
use serde_json::Value;
use tch::{nn, nn::Module, Device, Kind, Tensor};

/// Engine runs share the process-wide interrupt flag; one at a time keeps them independent.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

struct Toy {
    lin: nn::Linear,
    /// Make the total loss NaN at this (0-based) step.
    nan_at: Option<usize>,
    /// Raise the Ctrl-C flag during this step.
    interrupt_at: Option<usize>,
}

impl Toy {
    fn new(vs: &nn::VarStore) -> Toy {
        tch::manual_seed(7);
        let lin = nn::linear(vs.root() / "lin", 11, 30, Default::default());
        Toy {
            lin,
            nan_at: None,
            interrupt_at: None,
        }
    }
}

impl Task for Toy {
    fn losses(&self, b: &Batch, train: bool, step: usize) -> Result<Losses> {
        if self.interrupt_at == Some(step) {
            INTERRUPTED.store(true, Ordering::SeqCst);
        }
        // Dropout makes the loss depend on libtorch's RNG, which resume must reproduce.
        let x = (&b.ego_state / 10.0).dropout(0.2, train);
        let y = b.ego_future.flatten(1, -1) / 10.0;
        let err = self.lin.forward(&x) - y;
        let mse = err.square().mean(Kind::Float);
        let l1 = err.abs().mean(Kind::Float).detach();
        let total = if self.nan_at == Some(step) {
            &mse * f64::NAN
        } else {
            mse.shallow_clone()
        };
        Ok(Losses::new(total).with("mse", mse).with("l1", l1))
    }
}

/// 13 scenes x 2 windows packed with the tiny config, once per test binary.
fn packed() -> &'static Path {
    static DIR: std::sync::OnceLock<tempfile::TempDir> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        tch::set_num_threads(1);
        let cfg = tiny_config();
        let input = tempfile::tempdir().unwrap();
        // Scene ids picked so the hashed split gives 10 training and 3 validation scenes.
        let (mut n_train, mut n_val) = (0, 0);
        for i in 0.. {
            let id = format!("scene{i}");
            let keep = match planmae::shards::pack::split_of(&id, &cfg) {
                "train" if n_train < 10 => {
                    n_train += 1;
                    true
                }
                "val" if n_val < 3 => {
                    n_val += 1;
                    true
                }
                _ => false,
            };
            if keep {
                let (ox, v) = (100.0 * i as f64, 4.0 + i as f64 % 7.0);
                let mut scn = junction_scene(&id, 31, [ox, 0.0]);
                // Each scene its own ego speed, so samples (and batch order) differ.
                scn.tracks[scn.ego] = track("ego", AgentType::Vehicle, 31, |k| {
                    Some((ox - 10.0 + v * (k as f64 - 15.0) * 0.1, 0.0, 0.0, v))
                });
                let text = serde_json::to_string(&scn).unwrap();
                std::fs::write(input.path().join(format!("{id}.json")), text).unwrap();
            }
            if n_train == 10 && n_val == 3 {
                break;
            }
        }
        let out = tempfile::tempdir().unwrap();
        pack_json(&cfg, input.path(), out.path());
        out
    })
    .path()
}

fn sources() -> (SplitSource, SplitSource) {
    let tr = SplitSource::open(packed(), "train").unwrap();
    let val = SplitSource::open(packed(), "val").unwrap();
    assert!(
        tr.num_samples() >= 8 && val.num_samples() > 0,
        "train {} val {}",
        tr.num_samples(),
        val.num_samples()
    );
    (tr, val)
}

fn train_cfg() -> TrainConfig {
    TrainConfig {
        seed: 3,
        batch_size: 4,
        epochs: 3,
        max_steps: 0,
        lr: 0.05,
        min_lr: 1e-4,
        warmup_steps: 2,
        weight_decay: 0.01,
        grad_clip: 1.0,
        threads: 1,
        checkpoint_every: 2,
        log_every: 1,
        val_every: 0,
        dist_timeout_s: 300.0,
        dist_backend: Default::default(),
        precision: planmae::config::Precision::Fp32,
    }
}

fn rows(run: &Path) -> Vec<Value> {
    std::fs::read_to_string(run.join("metrics.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// Rows without their timing, which legitimately differs between runs.
fn untimed(run: &Path) -> Vec<Value> {
    rows(run)
        .into_iter()
        .map(|mut r| {
            let o = r.as_object_mut().unwrap();
            o.remove("samples_per_s");
            o.retain(|k, _| !k.starts_with("ms_"));
            r
        })
        .collect()
}

fn weights(path: &Path) -> Vec<(String, Tensor)> {
    let mut w = Tensor::read_safetensors(path).unwrap();
    w.sort_by(|a, b| a.0.cmp(&b.0));
    w
}

fn all_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(all_files(&p));
        }
        out.push(p);
    }
    out
}

fn run(
    dir: &Path,
    toy: &Toy,
    vs: &nn::VarStore,
    cfg: &TrainConfig,
    resume: bool,
) -> anyhow::Result<planmae::train::TrainSummary> {
    let (tr, val) = sources();
    let opts = TrainOptions {
        resume,
        handle_ctrlc: false,
        config: Some(tiny_config()),
        ..Default::default()
    };
    train(dir, vs, toy, &tr, Some(&val), cfg, &opts)
}

/// `train.val_every` validates every that many steps (and at the end), not each epoch; every
/// train row says where its steps' time went, and the parts add up to the wall time.
#[test]
fn validation_every_n_steps_and_step_timings() {
    let _g = serial();
    let dir = tempfile::tempdir().unwrap();
    let vs = nn::VarStore::new(Device::Cpu);
    let toy = Toy::new(&vs);
    let cfg = TrainConfig {
        epochs: 0,
        max_steps: 7,
        val_every: 3,
        checkpoint_every: 0,
        ..train_cfg()
    };
    run(dir.path(), &toy, &vs, &cfg, false).unwrap();
    let r = rows(dir.path());
    let val_steps: Vec<u64> = r
        .iter()
        .filter(|x| x["kind"] == "val")
        .map(|x| x["step"].as_u64().unwrap())
        .collect();
    assert_eq!(val_steps, vec![3, 6, 7]);
    for t in r.iter().filter(|x| x["kind"] == "train") {
        let ms = |k: &str| t[k].as_f64().unwrap_or_else(|| panic!("{k} in {t}"));
        let parts = [
            "ms_data",
            "ms_forward",
            "ms_backward",
            "ms_optim",
            "ms_other",
        ];
        assert!(parts.iter().all(|k| ms(k) >= 0.0), "{t}");
        assert!(ms("ms_forward") > 0.0 && ms("ms_backward") > 0.0, "{t}");
        // One step a row (log_every 1): the parts are that step's wall time.
        let total: f64 = parts.iter().map(|k| ms(k)).sum();
        let wall = 1e3 * cfg.batch_size as f64 / ms("samples_per_s");
        assert!(
            (total - wall).abs() <= 0.05 * wall + 0.5,
            "{total} ms vs {wall} ms: {t}"
        );
    }
}

#[test]
fn the_loss_falls_on_a_tiny_overfit() {
    let _g = serial();
    let dir = tempfile::tempdir().unwrap();
    let vs = nn::VarStore::new(Device::Cpu);
    let toy = Toy::new(&vs);
    let cfg = TrainConfig {
        epochs: 15,
        checkpoint_every: 0,
        grad_clip: 5.0,
        ..train_cfg()
    };
    let s = run(dir.path(), &toy, &vs, &cfg, false).unwrap();
    let r = rows(dir.path());
    let train: Vec<&Value> = r.iter().filter(|x| x["kind"] == "train").collect();
    let val: Vec<&Value> = r.iter().filter(|x| x["kind"] == "val").collect();
    assert_eq!(train.len(), s.total_steps);
    assert_eq!(s.total_steps, 15 * s.batches_per_epoch);
    assert_eq!(val.len(), 15, "one validation per epoch");
    for (k, key) in [
        "step",
        "epoch",
        "lr",
        "loss",
        "mse",
        "l1",
        "grad_norm",
        "samples_per_s",
    ]
    .iter()
    .enumerate()
    {
        assert!(
            train[3][key].is_number(),
            "train row lacks {key} ({k}): {}",
            train[3]
        );
    }
    assert!(val[0]["loss"].is_number() && val[0]["mse"].is_number() && val[0].get("lr").is_none());
    let first = train[0]["loss"].as_f64().unwrap();
    let last = train.last().unwrap()["loss"].as_f64().unwrap();
    assert!(last < 0.2 * first, "loss {first} -> {last}");
    let (v0, v1) = (
        val[0]["loss"].as_f64().unwrap(),
        val.last().unwrap()["loss"].as_f64().unwrap(),
    );
    assert!(v1 < 0.5 * v0, "val loss {v0} -> {v1}");
    // Warm-up starts at 0 and the cosine ends at min_lr.
    assert_eq!(train[0]["lr"].as_f64().unwrap(), 0.0);
    assert!((train.last().unwrap()["lr"].as_f64().unwrap() - 1e-4) < 1e-3);
    // The resolved config is written beside the run and into the checkpoint.
    let written = planmae::config::Config::load(&dir.path().join("config.json"), &[]).unwrap();
    assert_eq!(written, tiny_config());
    // Only the end-of-run checkpoint (checkpoint_every = 0), and it holds the final weights.
    let ck = checkpoint::list(dir.path()).unwrap();
    assert_eq!(ck.iter().map(|c| c.0).collect::<Vec<_>>(), vec![s.steps]);
    let st = checkpoint::read_state(&ck[0].1).unwrap();
    assert_eq!(st.config.as_ref(), Some(&written));
    assert_eq!(
        (st.epoch, st.batch_in_epoch, st.train.clone()),
        (15, 0, cfg.clone())
    );
    let saved = weights(&ck[0].1.join(checkpoint::MODEL_FILE));
    let w = vs.variables()["lin.weight"].shallow_clone();
    assert!(saved.iter().any(|(n, t)| n == "lin.weight" && t.equal(&w)));
}

#[test]
fn interrupt_and_resume_reproduce_the_uninterrupted_run() {
    let _g = serial();
    let cfg = TrainConfig {
        max_steps: 13,
        checkpoint_every: 5,
        ..train_cfg()
    };
    let a = tempfile::tempdir().unwrap();
    let vs_a = nn::VarStore::new(Device::Cpu);
    let sa = run(a.path(), &Toy::new(&vs_a), &vs_a, &cfg, false).unwrap();
    assert_eq!(sa.steps, 13);
    assert!(
        sa.batches_per_epoch < 7,
        "the interruption should fall in a later epoch, mid-epoch"
    );

    let b = tempfile::tempdir().unwrap();
    let vs_b = nn::VarStore::new(Device::Cpu);
    let mut toy = Toy::new(&vs_b);
    toy.interrupt_at = Some(6); // during the 7th step
    let err = run(b.path(), &toy, &vs_b, &cfg, false).unwrap_err();
    let int = err
        .downcast_ref::<Interrupted>()
        .unwrap_or_else(|| panic!("{err:#}"));
    assert_eq!(int.step, 7);
    let st = checkpoint::read_state(&int.checkpoint).unwrap();
    assert_eq!(
        (st.step, st.epoch * sa.batches_per_epoch + st.batch_in_epoch),
        (7, 7)
    );
    assert!(st.batch_in_epoch > 0, "resume must start mid-epoch: {st:?}");

    // A fresh process: new var store with a different init, everything comes from the checkpoint.
    tch::manual_seed(999);
    let vs_c = nn::VarStore::new(Device::Cpu);
    let toy_c = Toy {
        lin: nn::linear(vs_c.root() / "lin", 11, 30, Default::default()),
        nan_at: None,
        interrupt_at: None,
    };
    let sc = run(b.path(), &toy_c, &vs_c, &cfg, true).unwrap();
    assert_eq!((sc.steps, sc.resumed_from), (13, Some(7)));

    assert_eq!(
        untimed(a.path()),
        untimed(b.path()),
        "metrics differ after resume"
    );
    let wa = weights(
        &checkpoint::latest(a.path())
            .unwrap()
            .unwrap()
            .join(checkpoint::MODEL_FILE),
    );
    let wb = weights(
        &checkpoint::latest(b.path())
            .unwrap()
            .unwrap()
            .join(checkpoint::MODEL_FILE),
    );
    assert_eq!(wa.len(), wb.len());
    for ((na, ta), (nb, tb)) in wa.iter().zip(&wb) {
        assert_eq!(na, nb);
        assert!(ta.equal(tb), "{na} differs after resume");
    }
    let oa = weights(
        &checkpoint::latest(a.path())
            .unwrap()
            .unwrap()
            .join(checkpoint::OPTIM_FILE),
    );
    let ob = weights(
        &checkpoint::latest(b.path())
            .unwrap()
            .unwrap()
            .join(checkpoint::OPTIM_FILE),
    );
    assert!(
        oa.iter()
            .zip(&ob)
            .all(|((na, ta), (nb, tb))| na == nb && ta.equal(tb)),
        "optimizer state differs"
    );

    // The newest two checkpoints survive, `latest` names the last, and no temp file is left.
    let steps: Vec<usize> = checkpoint::list(b.path())
        .unwrap()
        .iter()
        .map(|c| c.0)
        .collect();
    assert_eq!(steps, vec![10, 13]);
    let ptr = std::fs::read_to_string(b.path().join("checkpoints/latest")).unwrap();
    assert_eq!(ptr.trim(), "step-00000013");
    for f in all_files(b.path()) {
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        assert!(!name.contains("tmp"), "temp file left: {}", f.display());
    }
    for (_, d) in checkpoint::list(b.path()).unwrap() {
        for f in [
            checkpoint::MODEL_FILE,
            checkpoint::OPTIM_FILE,
            checkpoint::STATE_FILE,
        ] {
            assert!(d.join(f).is_file(), "{} lacks {f}", d.display());
        }
    }

    // A changed train config cannot resume, and a fresh run will not overwrite a run.
    let changed = TrainConfig {
        lr: 0.01,
        ..cfg.clone()
    };
    let e = run(b.path(), &toy_c, &vs_c, &changed, true).unwrap_err();
    assert!(format!("{e:#}").contains("train config differs"), "{e:#}");
    // A checkpoint from before the loop got a resolved precision says `auto`: it resumes in
    // what `auto` means here (fp32 for this model), not as a changed config.
    let state = checkpoint::latest(b.path())
        .unwrap()
        .unwrap()
        .join(checkpoint::STATE_FILE);
    let text = std::fs::read_to_string(&state).unwrap();
    assert!(text.contains("\"precision\": \"fp32\""), "{text}");
    std::fs::write(
        &state,
        text.replace("\"precision\": \"fp32\"", "\"precision\": \"auto\""),
    )
    .unwrap();
    let r = run(b.path(), &toy_c, &vs_c, &cfg, true);
    assert!(r.is_ok(), "{:#}", r.unwrap_err());
    let e = run(b.path(), &toy_c, &vs_c, &cfg, false).unwrap_err();
    assert!(format!("{e:#}").contains("already holds a run"), "{e:#}");
}

#[test]
fn a_nan_loss_stops_the_run_and_keeps_the_last_good_checkpoint() {
    let _g = serial();
    let dir = tempfile::tempdir().unwrap();
    let vs = nn::VarStore::new(Device::Cpu);
    let mut toy = Toy::new(&vs);
    toy.nan_at = Some(5);
    let cfg = TrainConfig {
        max_steps: 10,
        checkpoint_every: 2,
        ..train_cfg()
    };
    let err = run(dir.path(), &toy, &vs, &cfg, false).unwrap_err();
    let nf = err
        .downcast_ref::<NonFinite>()
        .unwrap_or_else(|| panic!("{err:#}"));
    assert_eq!((nf.step, nf.part.as_str()), (6, "loss"));
    assert!(nf.value.is_nan());
    let msg = format!("{err:#}");
    assert!(
        msg.contains("step 6") && msg.contains("`loss`") && msg.contains("step-00000004"),
        "{msg}"
    );
    let latest = checkpoint::latest(dir.path()).unwrap().unwrap();
    assert!(latest.ends_with("step-00000004"), "{}", latest.display());
    let steps: Vec<usize> = checkpoint::list(dir.path())
        .unwrap()
        .iter()
        .map(|c| c.0)
        .collect();
    assert_eq!(steps, vec![2, 4]);
    let st: CheckpointState = checkpoint::read_state(&latest).unwrap();
    assert_eq!(st.step, 4);
    // The checkpoint's weights are finite and the NaN step was never logged.
    for (n, t) in weights(&latest.join(checkpoint::MODEL_FILE)) {
        assert!(t.isfinite().all().int64_value(&[]) == 1, "{n} not finite");
    }
    let last = rows(dir.path())
        .into_iter()
        .rfind(|r| r["kind"] == "train")
        .unwrap();
    assert_eq!(last["step"], 5);
    // The run continues from the good checkpoint once the cause is gone.
    toy.nan_at = None;
    let s = run(dir.path(), &toy, &vs, &cfg, true).unwrap();
    assert_eq!((s.steps, s.resumed_from), (10, Some(4)));
    let train_steps: Vec<u64> = rows(dir.path())
        .iter()
        .filter(|r| r["kind"] == "train")
        .map(|r| r["step"].as_u64().unwrap())
        .collect();
    assert_eq!(
        train_steps,
        (1..=10).collect::<Vec<_>>(),
        "rows after the checkpoint are redone, not duplicated"
    );
}

#[test]
fn schedule_warms_up_linearly_and_decays_by_cosine() {
    let cfg = TrainConfig {
        lr: 1e-3,
        min_lr: 1e-5,
        warmup_steps: 10,
        max_steps: 110,
        ..train_cfg()
    };
    let s = Schedule::new(&cfg, 7);
    assert_eq!(s.total_steps, 110);
    assert_eq!(s.at(0), 0.0);
    assert!((s.at(5) - 5e-4).abs() < 1e-15);
    assert!((s.at(10) - 1e-3).abs() < 1e-15);
    assert!(
        (s.at(60) - (1e-3 + 1e-5) / 2.0).abs() < 1e-12,
        "cosine midpoint {}",
        s.at(60)
    );
    assert!((s.at(110) - 1e-5).abs() < 1e-15);
    assert!((s.at(500) - 1e-5).abs() < 1e-15, "flat after the end");
    assert!(s.at(30) > s.at(31), "decreasing");
    // Without max_steps the run is epochs x batches per epoch.
    let s = Schedule::new(
        &TrainConfig {
            max_steps: 0,
            epochs: 4,
            ..cfg
        },
        7,
    );
    assert_eq!(s.total_steps, 28);
}

/// Two AdamW steps on w = [1, -2] (decayed) and b = [0.5] (a bias, not decayed), checked against
/// the update written out in f64.
#[test]
fn adamw_matches_a_hand_computed_update() {
    tch::set_num_threads(1);
    let vs = nn::VarStore::new(Device::Cpu);
    let w = vs
        .root()
        .var_copy("w", &Tensor::from_slice(&[1.0f32, -2.0]));
    let b = vs.root().var_copy("bias", &Tensor::from_slice(&[0.5f32]));
    let mut opt = AdamW::new(&vs, 0.1);
    assert_eq!(
        opt.param_names(),
        vec![("bias".to_string(), false), ("w".to_string(), true)]
    );
    let (lr, b1, b2, eps, wd) = (0.01, 0.9, 0.999, 1e-8, 0.1);
    let grads = [[0.5, -1.0, 2.0], [1.0, 0.0, -0.5]]; // per step: dw0, dw1, db
    let c = |g: &[f64; 3]| {
        (
            Tensor::from_slice(&[g[0] as f32, g[1] as f32]),
            Tensor::from_slice(&[g[2] as f32]),
        )
    };
    let mut p = [1.0f64, -2.0, 0.5];
    let (mut m, mut v) = ([0.0f64; 3], [0.0f64; 3]);
    for (t, g) in grads.iter().enumerate() {
        opt.zero_grad();
        let (cw, cb) = c(g);
        ((&w * cw).sum(Kind::Float) + (&b * cb).sum(Kind::Float)).backward();
        opt.step(lr).unwrap();
        let t = t as i32 + 1;
        for k in 0..3 {
            if k < 2 {
                p[k] *= 1.0 - lr * wd;
            }
            m[k] = b1 * m[k] + (1.0 - b1) * g[k];
            v[k] = b2 * v[k] + (1.0 - b2) * g[k] * g[k];
            let mh = m[k] / (1.0 - b1.powi(t));
            let vh = v[k] / (1.0 - b2.powi(t));
            p[k] -= lr * mh / (vh.sqrt() + eps);
        }
        if t == 1 {
            // The first step moves each coordinate by lr * sign(g) (+ decay for w).
            assert!((p[0] - (0.999 - 0.01)).abs() < 1e-9 && (p[2] - 0.49).abs() < 1e-9);
        }
        let got: Vec<f32> = Vec::try_from(&Tensor::cat(&[&w, &b], 0)).unwrap();
        for k in 0..3 {
            assert!(
                (got[k] as f64 - p[k]).abs() < 1e-6,
                "step {t} coord {k}: {} vs {}",
                got[k],
                p[k]
            );
        }
    }
    assert_eq!(opt.steps(), 2);
}

#[test]
fn grad_clipping_returns_the_pre_clip_norm_and_scales_to_the_limit() {
    let vs = nn::VarStore::new(Device::Cpu);
    let w = vs.root().var_copy("w", &Tensor::from_slice(&[0.0f32, 0.0]));
    let mut opt = AdamW::new(&vs, 0.0);
    (&w * Tensor::from_slice(&[3.0f32, 4.0]))
        .sum(Kind::Float)
        .backward();
    let n = opt.clip_grad_norm(1.0).unwrap().double_value(&[]);
    assert!((n - 5.0).abs() < 1e-6);
    let g: Vec<f32> = Vec::try_from(&w.grad()).unwrap();
    assert!(
        (g[0] - 0.6).abs() < 1e-5 && (g[1] - 0.8).abs() < 1e-5,
        "{g:?}"
    );
}

/// The fused multi-tensor update is the op-by-op one: many tensors of mixed sizes, decayed and
/// not, one of which stops getting gradients (its state keeps moving it), over several steps.
#[test]
fn fused_adamw_matches_the_op_by_op_update() {
    tch::set_num_threads(1);
    let make = || {
        tch::manual_seed(3);
        let vs = nn::VarStore::new(Device::Cpu);
        let ts: Vec<Tensor> = (0..40)
            .map(|i| {
                let name = if i % 3 == 0 { "bias" } else { "w" };
                (vs.root() / format!("p{i}")).randn(name, &[1 + i * 7], 0.0, 1.0)
            })
            .collect();
        (vs, ts)
    };
    let (vs1, t1) = make();
    let (vs2, t2) = make();
    // Tests share libtorch's RNG across threads: copy, do not rely on the seed alone.
    tch::no_grad(|| {
        for (a, b) in t2.iter().zip(&t1) {
            a.shallow_clone().copy_(b);
        }
    });
    let (mut o1, mut o2) = (AdamW::new(&vs1, 0.05), AdamW::new(&vs2, 0.05));
    for k in 0..4 {
        for (opt, ts) in [(&mut o1, &t1), (&mut o2, &t2)] {
            opt.zero_grad();
            let loss = ts
                .iter()
                .enumerate()
                .filter(|(i, _)| k < 2 || *i != 5)
                .map(|(i, t)| (t * t * (i as f64 + k as f64)).sum(Kind::Float))
                .fold(Tensor::zeros([], (Kind::Float, Device::Cpu)), |a, b| a + b);
            loss.backward();
        }
        o1.step(0.01).unwrap();
        o2.step_reference(0.01);
        for (a, b) in t1.iter().zip(&t2) {
            let d = (a - b).abs().max().double_value(&[]);
            assert!(d < 1e-6, "step {k}: fused and op-by-op differ by {d}");
        }
    }
    assert_eq!(o1.steps(), 4);
}

/// Save -> load into a fresh optimizer -> continue equals continuing, bit for bit, including a
/// parameter that stops receiving gradients (its state must keep decaying it).
#[test]
fn adamw_state_round_trips_through_safetensors() {
    tch::set_num_threads(1);
    let make = || {
        let vs = nn::VarStore::new(Device::Cpu);
        let a = vs
            .root()
            .var_copy("a", &Tensor::from_slice(&[1.0f32, -2.0, 3.0]));
        let z = vs.root().var_copy("z", &Tensor::from_slice(&[0.25f32]));
        let never = vs.root().var_copy("never", &Tensor::from_slice(&[7.0f32]));
        (vs, a, z, never)
    };
    let step = |opt: &mut AdamW, a: &Tensor, z: &Tensor, k: usize| {
        opt.zero_grad();
        let la = (a * a * (k as f64 + 1.0)).sum(Kind::Float);
        let l = if k < 2 {
            la + (z * z).sum(Kind::Float)
        } else {
            la
        };
        l.backward();
        opt.step(0.05).unwrap();
    };
    let (vs1, a1, z1, n1) = make();
    let mut o1 = AdamW::new(&vs1, 0.1);
    for k in 0..3 {
        step(&mut o1, &a1, &z1, k);
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("optim.safetensors");
    o1.save(&path).unwrap();
    vs1.save(dir.path().join("model.safetensors")).unwrap();
    let (vs2, a2, z2, n2) = make();
    planmae::train::load_weights(&vs2, &dir.path().join("model.safetensors"), true).unwrap();
    let mut o2 = AdamW::new(&vs2, 0.1);
    o2.load(&path).unwrap();
    assert_eq!(o2.steps(), 3);
    for k in 3..6 {
        step(&mut o1, &a1, &z1, k);
        step(&mut o2, &a2, &z2, k);
    }
    assert!(a1.equal(&a2) && z1.equal(&z2));
    assert_eq!(z1.double_value(&[0]) as f32, z2.double_value(&[0]) as f32);
    assert!(
        z1.double_value(&[0]) != 0.25,
        "z keeps moving on its state after its gradient stops"
    );
    assert_eq!(
        n1.double_value(&[0]),
        7.0,
        "a parameter without gradients is never touched"
    );
    assert_eq!(n2.double_value(&[0]), 7.0);
    // State saved for another model is refused.
    let vs3 = nn::VarStore::new(Device::Cpu);
    let _ = vs3.root().var_copy("other", &Tensor::from_slice(&[1.0f32]));
    let e = AdamW::new(&vs3, 0.1).load(&path).unwrap_err();
    assert!(
        format!("{e:#}").contains("belongs to no parameter"),
        "{e:#}"
    );
}

#[test]
fn weight_decay_skips_biases_norms_embeddings_and_tokens() {
    for n in [
        "lin.bias",
        "enc.blocks.0.ln1.weight",
        "enc.ln_f.weight",
        "enc.norm.weight",
        "agent_embed.weight",
        "pre_ln.weight",
        "mask_token",
        "enc.layer_norm.bias",
        "pos_embedding",
    ] {
        assert!(default_no_decay(n), "{n} should not decay");
    }
    for n in [
        "lin.weight",
        "enc.blocks.0.attn.in_proj.weight",
        "lane_enc.mlp.0.weight",
        "kernel",
        "planner.head.weight",
    ] {
        assert!(!default_no_decay(n), "{n} should decay");
    }
}

fn build(cfg: &Config, seed: i64) -> (nn::VarStore, PlanModel) {
    tch::manual_seed(seed);
    let vs = nn::VarStore::new(Device::Cpu);
    let model = PlanModel::new(&vs.root(), cfg);
    (vs, model)
}

fn max_diff(a: &Tensor, b: &Tensor) -> f64 {
    (a - b).abs().max().double_value(&[])
}

#[test]
fn checkpoint_round_trip_and_mismatch() {
    let _serial = serial();
    tch::set_num_threads(1);
    let cfg = tiny_config();
    let tiny_with = |o: &[&str]| {
        let o: Vec<String> = o.iter().map(|s| s.to_string()).collect();
        Config::load(&root().join("configs/test-tiny.json"), &o).unwrap()
    };
    let dir = tempfile::tempdir().unwrap();
    let (vs, model) = build(&cfg, 1);
    let state = CheckpointState {
        step: 17,
        epoch: 0,
        batch_in_epoch: 0,
        batches_per_epoch: 1,
        total_steps: 17,
        seed: cfg.train.seed,
        rng_seed: 0,
        train: cfg.train.clone(),
        config: Some(cfg.clone()),
        world_size: 1,
    };
    let opt = AdamW::new(&vs, cfg.train.weight_decay);
    let path = checkpoint::save(dir.path(), &vs, &opt, &state, 1).unwrap();
    let (vs2, model2) = build(&cfg, 2);
    let batch = Batch::random(&cfg.data, 2, 1, Device::Cpu);
    let before = tch::no_grad(|| model2.forward(&batch, false))
        .last()
        .ego_traj
        .shallow_clone();
    let want = tch::no_grad(|| model.forward(&batch, false))
        .last()
        .ego_traj
        .shallow_clone();
    assert!(max_diff(&before, &want) > 1e-4);
    checkpoint::load_weights(&vs2, &path, true).unwrap();
    let meta = checkpoint::read_state(&path).unwrap();
    assert_eq!(meta.step, 17);
    assert_eq!(meta.config, Some(cfg));
    let after = tch::no_grad(|| model2.forward(&batch, false))
        .last()
        .ego_traj
        .shallow_clone();
    assert_eq!(max_diff(&after, &want), 0.0);

    let wider = tiny_with(&["model.dim=48"]);
    let (vs3, _m3) = build(&wider, 0);
    let err = format!(
        "{:#}",
        checkpoint::load_weights(&vs3, &path, true).unwrap_err()
    );
    assert!(err.contains("` has shape"), "{err}");

    // Encoders load by name into a model with another decoder; the decoder stays as it was.
    let other = tiny_with(&["model.decoder=one_shot"]);
    let (vs4, _m4) = build(&other, 3);
    assert!(
        checkpoint::load_weights(&vs4, &path, true).is_err(),
        "strict load refuses a different decoder"
    );
    let report = checkpoint::load_weights(&vs4, &path, false).unwrap();
    assert!(report.loaded.iter().any(|n| n.starts_with("map_encoder.")));
    assert!(report.missing.iter().all(|n| n.starts_with("decoder.")) && !report.missing.is_empty());
    assert!(report.unexpected.iter().all(|n| n.starts_with("decoder.")));
    let v = vs4.variables();
    let w = vs.variables();
    assert_eq!(
        max_diff(&v["fusion.type_embed"], &w["fusion.type_embed"]),
        0.0
    );
}
