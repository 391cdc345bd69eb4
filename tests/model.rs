//! Model and loss behaviour on `configs/test-tiny.json` with random batches.

use std::path::PathBuf;

use planmae::config::{Config, DecoderKind};
use planmae::data::batch::Batch;
use planmae::model::flops;
use planmae::model::loss::{finetune_loss, wta_terms};
use planmae::model::{ModelOutput, PlanModel};
use tch::nn::{self, OptimizerConfig};
use tch::{Device, Kind, Tensor};

/// libtorch's RNG is process-global and tests run on parallel threads: every test holds this
/// lock so that seeded sequences are not interleaved.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    tch::set_num_threads(1);
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

fn config(name: &str) -> Config {
    tch::set_num_threads(1);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("configs")
        .join(format!("{name}.json"));
    Config::load(&path, &[]).unwrap()
}

fn tiny_with(overrides: &[&str]) -> Config {
    tch::set_num_threads(1);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs/test-tiny.json");
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Config::load(&path, &o).unwrap()
}

fn build(cfg: &Config, seed: i64) -> (nn::VarStore, PlanModel) {
    tch::manual_seed(seed);
    let vs = nn::VarStore::new(Device::Cpu);
    let model = PlanModel::new(&vs.root(), cfg);
    (vs, model)
}

fn is_true(t: &Tensor) -> bool {
    t.int64_value(&[]) != 0
}

fn max_diff(a: &Tensor, b: &Tensor) -> f64 {
    (a - b).abs().max().double_value(&[])
}

fn assert_shapes(out: &ModelOutput, cfg: &Config, b: i64) {
    let (n, f) = (cfg.data.agents as i64, cfg.data.future as i64);
    let (levels, m, am) = if cfg.model.single_trajectory {
        (1, 1, 0)
    } else {
        (
            cfg.model.decoder_levels,
            cfg.model.modes as i64,
            cfg.model.modes as i64,
        )
    };
    assert_eq!(out.levels.len(), levels);
    for l in &out.levels {
        assert_eq!(l.ego_traj.size(), [b, m, f, 2]);
        assert_eq!(l.ego_scores.size(), [b, m]);
        assert_eq!(l.agents_traj.size(), [b, n, am, f, 2]);
        assert_eq!(l.agents_scores.size(), [b, n, am]);
        assert!(is_true(&l.ego_traj.isfinite().all()));
    }
}

#[test]
fn output_shapes_for_every_decoder_variant() {
    let _serial = serial();
    for overrides in [
        &["model.decoder=autoregressive"][..],
        &["model.decoder=one_shot"],
        &["model.single_trajectory=true"],
        &["model.single_trajectory=true", "model.decoder=one_shot"],
        &["model.trajectory=absolute"],
        &["model.trajectory=route_anchored", "model.decoder=one_shot"],
    ] {
        let cfg = tiny_with(overrides);
        let (_vs, model) = build(&cfg, 0);
        let batch = Batch::random(&cfg.data, 3, 1, Device::Cpu);
        assert_shapes(&model.forward(&batch, true), &cfg, 3);
        assert_shapes(&model.forward(&batch, false), &cfg, 3);
    }
}

#[test]
fn output_shapes_for_preset_configs() {
    let _serial = serial();
    for name in ["cpu-small", "paper"] {
        let cfg = config(name);
        let (_vs, model) = build(&cfg, 0);
        let batch = Batch::random(&cfg.data, 1, 1, Device::Cpu);
        let out = tch::no_grad(|| model.forward(&batch, false));
        assert_shapes(&out, &cfg, 1);
    }
}

/// Random values where the mask is false; real entries untouched.
fn scramble(x: &Tensor, mask: &Tensor) -> Tensor {
    let noise = Tensor::randn(x.size(), (Kind::Float, Device::Cpu)) * 50.0;
    x.where_self(&mask.unsqueeze(-1), &noise)
}

#[test]
fn padded_entries_do_not_change_real_outputs() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (_vs, model) = build(&cfg, 0);
    let raw = Batch::random(&cfg.data, 4, 3, Device::Cpu);
    // Random batches pad frames and points; also pad whole agents and lanes.
    let keep_agent = Tensor::from_slice(&[true, false, true, false]).view([1, 4, 1]);
    let keep_lane = Tensor::from_slice(&[true, true, false, true, false, true]).view([1, 6, 1]);
    let batch = Batch {
        agents_mask: raw.agents_mask.logical_and(&keep_agent),
        map_mask: raw.map_mask.logical_and(&keep_lane),
        ..raw.map_tensors(|t| t.shallow_clone())
    };
    tch::manual_seed(99);
    let noisy = Batch {
        agents: scramble(&batch.agents, &batch.agents_mask),
        map: scramble(&batch.map, &batch.map_mask),
        route: scramble(&batch.route, &batch.route_mask),
        ..batch.map_tensors(|t| t.shallow_clone())
    };
    assert!(
        max_diff(&noisy.agents, &batch.agents) > 1.0,
        "the scramble must change padding"
    );
    let (a, b) = tch::no_grad(|| (model.forward(&batch, false), model.forward(&noisy, false)));
    let valid = batch.agents_mask.any_dim(-1, false);
    let n_valid = i64::try_from(valid.sum(Kind::Int64)).unwrap();
    assert!(
        n_valid > 0 && n_valid < 16,
        "the batch must mix real and padded agents"
    );
    for (la, lb) in a.levels.iter().zip(&b.levels) {
        assert!(max_diff(&la.ego_traj, &lb.ego_traj) < 1e-4);
        assert!(max_diff(&la.ego_scores, &lb.ego_scores) < 1e-4);
        let sel = |t: &Tensor| t.index(&[Some(valid.shallow_clone())]);
        assert!(max_diff(&sel(&la.agents_traj), &sel(&lb.agents_traj)) < 1e-4);
        assert!(max_diff(&sel(&la.agents_scores), &sel(&lb.agents_scores)) < 1e-4);
        // The decoder runs on the real actors only: a padded agent plans its anchor with
        // uniform (zero) scores.
        let pad = |t: &Tensor| t.index(&[Some(valid.logical_not())]);
        let anchors = model.anchors(&batch).narrow(1, 1, 4).unsqueeze(2);
        let anchors = anchors.expand_as(&la.agents_traj);
        assert_eq!(max_diff(&pad(&la.agents_traj), &pad(&anchors)), 0.0);
        assert_eq!(pad(&la.agents_scores).abs().max().double_value(&[]), 0.0);
    }
}

#[test]
fn permuting_agents_permutes_their_outputs() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (_vs, model) = build(&cfg, 0);
    let batch = Batch::random(&cfg.data, 2, 5, Device::Cpu);
    let perm = Tensor::from_slice(&[2i64, 0, 3, 1]);
    let permuted = Batch {
        agents: batch.agents.index_select(1, &perm),
        agents_mask: batch.agents_mask.index_select(1, &perm),
        agents_future: batch.agents_future.index_select(1, &perm),
        agents_future_mask: batch.agents_future_mask.index_select(1, &perm),
        ..batch.map_tensors(|t| t.shallow_clone())
    };
    let (a, b) = tch::no_grad(|| {
        (
            model.forward(&batch, false),
            model.forward(&permuted, false),
        )
    });
    // Attention sums run in another order: allow float rounding relative to the magnitudes.
    for (la, lb) in a.levels.iter().zip(&b.levels) {
        let tol = 1e-5 * la.agents_traj.abs().max().double_value(&[]).max(1.0);
        assert!(max_diff(&la.ego_traj, &lb.ego_traj) < tol);
        assert!(max_diff(&la.agents_traj.index_select(1, &perm), &lb.agents_traj) < tol);
        assert!(max_diff(&la.agents_scores.index_select(1, &perm), &lb.agents_scores) < 1e-4);
    }
}

#[test]
fn state_dropout_only_in_training() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (_vs, model) = build(&cfg, 0);
    let batch = Batch::random(&cfg.data, 2000, 7, Device::Cpu);
    let (_, keep_eval) = model.ego_encoder.tokens(&batch.ego_state, false);
    assert!(is_true(&keep_eval.all()));
    let (_, keep) = model.ego_encoder.tokens(&batch.ego_state, true);
    let kept = keep.to_kind(Kind::Float).mean_dim(0, false, Kind::Float);
    let kept: Vec<f64> = Vec::try_from(kept).unwrap();
    for (i, k) in kept.iter().enumerate() {
        if [3, 4, 5].contains(&i) {
            assert!((k - 0.25).abs() < 0.04, "token {i} kept {k}, want 1 - 0.75");
        } else {
            assert_eq!(*k, 1.0, "token {i} must never be dropped");
        }
    }
    let small = Batch::random(&cfg.data, 8, 7, Device::Cpu);
    let e1 = tch::no_grad(|| model.encode_ego_state(&small.ego_state, false));
    let e2 = tch::no_grad(|| model.encode_ego_state(&small.ego_state, false));
    assert_eq!(max_diff(&e1, &e2), 0.0);
    let t1 = tch::no_grad(|| model.encode_ego_state(&small.ego_state, true));
    let t2 = tch::no_grad(|| model.encode_ego_state(&small.ego_state, true));
    assert!(
        max_diff(&t1, &t2) > 1e-3,
        "training draws a fresh dropout pattern"
    );
    // At eval, velocity reaches the output; fully dropped in training, it cannot.
    let faster = small.ego_state.shallow_clone()
        + Tensor::from_slice(&[0f32, 0., 0., 5., 0., 0., 0., 0., 0., 0., 0.]);
    let e3 = tch::no_grad(|| model.encode_ego_state(&faster, false));
    assert!(max_diff(&e1, &e3) > 1e-3);
}

#[test]
fn same_seed_same_output() {
    let _serial = serial();
    let cfg = tiny_with(&["model.dropout=0.1"]);
    let (_v1, m1) = build(&cfg, 11);
    let (_v2, m2) = build(&cfg, 11);
    let (_v3, m3) = build(&cfg, 12);
    let batch = Batch::random(&cfg.data, 2, 1, Device::Cpu);
    let run = |m: &PlanModel, train: bool| {
        tch::manual_seed(5);
        tch::no_grad(|| m.forward(&batch, train))
            .last()
            .ego_traj
            .shallow_clone()
    };
    assert_eq!(max_diff(&run(&m1, true), &run(&m2, true)), 0.0);
    assert_eq!(max_diff(&run(&m1, false), &run(&m2, false)), 0.0);
    assert!(max_diff(&run(&m1, false), &run(&m3, false)) > 1e-4);
}

#[test]
fn every_parameter_gets_a_gradient() {
    let _serial = serial();
    for decoder in ["autoregressive", "one_shot"] {
        let cfg = tiny_with(&[
            "model.state_dropout=0.0",
            &format!("model.decoder={decoder}"),
        ]);
        let (vs, model) = build(&cfg, 0);
        let batch = Batch::random(&cfg.data, 4, 2, Device::Cpu);
        let loss = finetune_loss(&model.forward(&batch, true), &batch, 1.0);
        loss.total.backward();
        let mut bad: Vec<String> = vs
            .variables()
            .into_iter()
            .filter(|(_, v)| {
                let g = v.grad();
                !g.defined() || g.abs().sum(Kind::Float).double_value(&[]) == 0.0
            })
            .map(|(n, _)| n)
            .collect();
        bad.sort();
        assert!(bad.is_empty(), "{decoder}: no gradient for {bad:?}");
        assert_eq!(vs.trainable_variables().len(), vs.variables().len());
    }
}

/// Constant-velocity futures from each actor's current position: learnable labels, unlike the
/// white noise of `Batch::random`.
fn smooth_futures(b: Batch) -> Batch {
    let (bs, n, f) = (b.size(), b.agents.size()[1], b.ego_future.size()[1]);
    let opts = (Kind::Float, Device::Cpu);
    let t = (Tensor::arange(f, opts) + 1.0).view([1, f, 1]);
    let ego_v = Tensor::randn([bs, 1, 3], opts);
    let agent_v = Tensor::randn([bs, n, 1, 3], opts);
    let start = b.agents.narrow(-1, 0, 3).select(2, -1).unsqueeze(2);
    Batch {
        ego_future: &ego_v * &t,
        agents_future: start + agent_v * t.unsqueeze(0),
        ..b
    }
}

#[test]
fn tiny_model_overfits_eight_samples() {
    let _serial = serial();
    let cfg = tiny_with(&["model.state_dropout=0.0"]);
    let (vs, model) = build(&cfg, 0);
    let batch = smooth_futures(Batch::random(&cfg.data, 8, 4, Device::Cpu));
    let mut opt = nn::AdamW::default().build(&vs, 3e-3).unwrap();
    let mut first = 0.0;
    let mut last = 0.0;
    for step in 0..250 {
        let loss = finetune_loss(&model.forward(&batch, true), &batch, 1.0).total;
        opt.backward_step(&loss);
        last = loss.double_value(&[]);
        if step == 0 {
            first = last;
        }
    }
    assert!(last < 0.1 * first, "loss {first} -> {last}");
}

#[test]
fn empty_scene_gives_finite_outputs_and_gradients() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (vs, model) = build(&cfg, 0);
    let b = Batch::random(&cfg.data, 3, 1, Device::Cpu);
    let batch = Batch {
        agents: b.agents.zeros_like(),
        agents_mask: b.agents_mask.zeros_like(),
        map: b.map.zeros_like(),
        map_mask: b.map_mask.zeros_like(),
        route: b.route.zeros_like(),
        route_mask: b.route_mask.zeros_like(),
        agents_future_mask: b.agents_future_mask.zeros_like(),
        ..b.map_tensors(|t| t.shallow_clone())
    };
    for train in [false, true] {
        let out = model.forward(&batch, train);
        for l in &out.levels {
            for t in [&l.ego_traj, &l.ego_scores, &l.agents_traj, &l.agents_scores] {
                assert!(is_true(&t.isfinite().all()));
            }
        }
        let loss = finetune_loss(&out, &batch, 1.0);
        assert!(loss.total.double_value(&[]).is_finite());
        assert_eq!(
            loss.pred_reg.double_value(&[]),
            0.0,
            "no agent has a future"
        );
        vs.zero_grad_all();
        loss.total.backward();
        for v in vs.trainable_variables() {
            let g = v.grad();
            assert!(!g.defined() || is_true(&g.isfinite().all()));
        }
    }
}

trait ZeroGrad {
    fn zero_grad_all(&self);
}
impl ZeroGrad for nn::VarStore {
    fn zero_grad_all(&self) {
        for mut v in self.trainable_variables() {
            v.zero_grad();
        }
    }
}

#[test]
fn loss_picks_the_mode_with_smallest_ade_over_valid_frames() {
    let _serial = serial();
    tch::set_num_threads(1);
    // Two modes, two frames, truth at the origin; frame 1 is unlabelled.
    // Mode 0: 5 m off at frame 0, 0 m at frame 1. Mode 1: 1 m off at frame 0, 100 m at frame 1.
    let traj = Tensor::from_slice(&[3f32, 4., 0., 0., 0., 1., 100., 0.]).view([1, 2, 2, 2]);
    let truth = Tensor::zeros([1, 2, 3], (Kind::Float, Device::Cpu));
    let mask = Tensor::from_slice(&[true, false]).view([1, 2]);
    let scores = Tensor::from_slice(&[0f32, 1.0]).view([1, 2]);
    let t = wta_terms(&traj, &scores, &truth, &mask, 0.0, 0.0);
    assert!((t.reg.double_value(&[0]) - 1.0).abs() < 1e-3);
    let want_cls = -(1f64.exp() / (1.0 + 1f64.exp())).ln();
    assert!((t.cls.double_value(&[0]) - want_cls).abs() < 1e-5);
    // Expected ADE under softmax(0, 1): mode 0 is 5 m off, mode 1 1 m.
    let p1 = 1f64.exp() / (1.0 + 1f64.exp());
    let want_risk = (1.0 - p1) * 5.0 + p1 * 1.0;
    assert!((t.risk().double_value(&[0]) - want_risk).abs() < 1e-4);
    // The most probable mode's regression trains that mode even where another one is best:
    // with scores (1, 0) mode 0 is 5 m off, and only its labelled point learns.
    let traj_g = traj.set_requires_grad(true);
    let scores_g = Tensor::from_slice(&[1f32, 0.0])
        .view([1, 2])
        .set_requires_grad(true);
    let t_g = wta_terms(&traj_g, &scores_g, &truth, &mask, 0.0, 0.0);
    assert!(
        (t_g.reg.double_value(&[0]) - 1.0).abs() < 1e-3,
        "WTA still takes mode 1"
    );
    let top = t_g.top_reg();
    assert!((top.double_value(&[0]) - 5.0).abs() < 1e-3);
    top.sum(Kind::Float).backward();
    assert!(
        !scores_g.grad().defined(),
        "the choice of mode is not differentiable"
    );
    // d ADE / d (mode 0, frame 0) = (3, 4) / 5; mode 1 and the unlabelled frame get nothing.
    let g = traj_g.grad().view([2, 2, 2]);
    let gv = |m: i64, f: i64, c: i64| g.double_value(&[m, f, c]);
    assert!((gv(0, 0, 0) - 0.6).abs() < 1e-4 && (gv(0, 0, 1) - 0.8).abs() < 1e-4);
    assert_eq!(
        g.narrow(0, 1, 1).abs().sum(Kind::Float).double_value(&[]),
        0.0
    );
    assert_eq!(gv(0, 1, 0), 0.0);
    // Its soft form, sum_k p_k ADE_k, has the risk's value under scores (0, 1) but moves each
    // mode's path by its probability and leaves the scores alone.
    assert!((t.prob_reg().double_value(&[0]) - want_risk).abs() < 1e-4);
    let traj_p = traj.detach().set_requires_grad(true);
    let scores_p = scores.detach().set_requires_grad(true);
    let t_p = wta_terms(&traj_p, &scores_p, &truth, &mask, 0.0, 0.0);
    t_p.prob_reg().sum(Kind::Float).backward();
    assert!(!scores_p.grad().defined());
    let g = traj_p.grad().view([2, 2, 2]);
    let gv = |m: i64, f: i64, c: i64| g.double_value(&[m, f, c]);
    assert!((gv(0, 0, 1) - (1.0 - p1) * 0.8).abs() < 1e-4 && (gv(1, 0, 1) - p1).abs() < 1e-4);
    assert!(is_true(&t.valid.all()));
    let none = Tensor::from_slice(&[false, false]).view([1, 2]);
    let t = wta_terms(&traj, &scores, &truth, &none, 0.0, 0.0);
    assert!(!is_true(&t.valid.any()));
}

#[test]
fn analytic_parameter_count_matches_the_var_store() {
    let _serial = serial();
    for (name, overrides) in [
        ("test-tiny", &[][..]),
        ("test-tiny", &["model.decoder=one_shot"]),
        ("test-tiny", &["model.single_trajectory=true"]),
        ("test-tiny", &["model.trajectory=absolute"]),
        ("test-tiny", &["model.score_head=trajectory"]),
        ("cpu-small", &["model.score_head=query"]),
        ("cpu-small", &["model.score_head=scene"]),
        (
            "test-tiny",
            &["model.trajectory=absolute", "model.decoder=one_shot"],
        ),
        ("cpu-small", &[]),
        ("paper", &[]),
        ("paper", &["model.decoder=one_shot"]),
    ] {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("configs")
            .join(format!("{name}.json"));
        let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
        let cfg = Config::load(&path, &o).unwrap();
        let (vs, _m) = build(&cfg, 0);
        let actual: i64 = vs.variables().values().map(|t| t.numel() as i64).sum();
        assert_eq!(
            flops::parameter_count(&cfg) as i64,
            actual,
            "{name} {overrides:?}"
        );
    }
}

#[test]
fn paper_forward_flops_near_the_hand_count() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    assert_eq!(cfg.model.decoder, DecoderKind::Autoregressive);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs/paper.json");
    let paper = Config::load(&path, &["model.decoder=one_shot".into()]).unwrap();
    let f = flops::forward_flops(&paper);
    let g = f.total() / 1e9;
    // reference-notes: ~4.8 GFLOP with one-shot decoding (map ~0.8, agents ~0.17, fusion ~0.6).
    assert!((3.5..8.0).contains(&g), "paper one-shot forward {g} GFLOP");
    assert!((f.map_encoder / 1e9 - 0.8).abs() < 0.1);
    assert!((f.agent_encoder / 1e9 - 0.17).abs() < 0.03);
    let ar = flops::forward_flops(&Config::load(&path, &[]).unwrap());
    assert!(
        ar.decoder < f.decoder,
        "chunked AR decoding must not cost more than one-shot"
    );
}

#[test]
fn bench_reports_positive_rates() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let opts = planmae::train::bench::BenchOptions {
        batch_size: 2,
        steps: 2,
        warmup: 1,
        threads: 1,
        latency_runs: 3,
        peak_matmul_size: 128,
        ..Default::default()
    };
    let r = planmae::train::bench::run(&cfg, &opts).unwrap();
    for key in ["samples_per_s", "achieved_gflops", "fraction_of_peak"] {
        assert!(r["train"][key].as_f64().unwrap() > 0.0, "{key}");
    }
    let l = &r["latency_batch1_ms"];
    assert!(l["p90"].as_f64().unwrap() >= l["median"].as_f64().unwrap());
    assert_eq!(
        r["model"]["parameters"].as_u64().unwrap(),
        flops::parameter_count(&cfg)
    );
    assert!(
        r["forward_breakdown_batch1"]["decoder_ms"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

/// `bench --profile`: libtorch's profiler records the training steps' ops, forward and
/// backward, and the trace and op table land in the directory; the batch-1 planning forwards
/// get their own table (forward ops only) in `latency/`.
#[test]
fn bench_profile_records_the_training_ops() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let dir = tempfile::tempdir().unwrap();
    let opts = planmae::train::bench::BenchOptions {
        batch_size: 2,
        steps: 1,
        warmup: 0,
        threads: 1,
        latency_runs: 1,
        peak_matmul_size: 64,
        profile: Some(dir.path().join("prof")),
        ..Default::default()
    };
    let r = planmae::train::bench::run(&cfg, &opts).unwrap();
    let p = &r["profile"];
    assert_eq!(p["runs"].as_u64(), Some(2));
    let ops = p["ops"].as_array().unwrap();
    let find = |name: &str| ops.iter().find(|o| o["name"] == name);
    let addmm = find("aten::addmm").expect("linear layers run addmm");
    assert!(addmm["calls"].as_i64().unwrap() >= 2);
    assert!(ops
        .iter()
        .any(|o| o["name"].as_str().unwrap().ends_with("Backward0")));
    let selfs: Vec<f64> = ops.iter().map(|o| o["self_ms"].as_f64().unwrap()).collect();
    assert!(
        selfs.windows(2).all(|w| w[0] >= w[1]),
        "sorted by self time"
    );
    for o in ops {
        assert!(o["total_ms"].as_f64().unwrap() + 1e-9 >= o["self_ms"].as_f64().unwrap());
    }
    assert!(p["recorded_self_ms"].as_f64().unwrap() <= p["wall_ms"].as_f64().unwrap() * 1.05);
    let trace: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("prof/trace.json")).unwrap())
            .unwrap();
    assert!(!trace["traceEvents"].as_array().unwrap().is_empty());
    let all: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("prof/ops.json")).unwrap())
            .unwrap();
    assert!(all["ops"].as_array().unwrap().len() >= ops.len());
    // The optimiser's op is small for this model: on a loaded machine it can fall out of the
    // 40 ops of the summary, never out of ops.json.
    assert!(all["ops"]
        .as_array()
        .unwrap()
        .iter()
        .any(|o| o["name"] == "aten::_fused_adamw_"));
    let lat = &r["profile_latency"];
    assert_eq!(lat["runs"].as_u64(), Some(10));
    let lat_ops = lat["ops"].as_array().unwrap();
    assert!(lat_ops.iter().any(|o| o["name"] == "aten::addmm"));
    assert!(
        !lat_ops
            .iter()
            .any(|o| o["name"].as_str().unwrap().ends_with("Backward0")
                || o["name"] == "aten::_fused_adamw_"),
        "planning runs the forward only"
    );
    assert!(dir.path().join("prof/latency/trace.json").is_file());
    assert!(dir.path().join("prof/latency/ops.json").is_file());
}

#[test]
fn loss_sums_levels_and_weights_prediction() {
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (_vs, model) = build(&cfg, 0);
    let batch = Batch::random(&cfg.data, 3, 2, Device::Cpu);
    let out = tch::no_grad(|| model.forward(&batch, false));
    let level = |i: usize| planmae::model::LevelOutput {
        ego_traj: out.levels[i].ego_traj.shallow_clone(),
        ego_scores: out.levels[i].ego_scores.shallow_clone(),
        agents_traj: out.levels[i].agents_traj.shallow_clone(),
        agents_scores: out.levels[i].agents_scores.shallow_clone(),
    };
    // The loss of the model's levels `ids`, in that order.
    let loss_of = |ids: &[usize], prediction_weight: f64| {
        let levels = ids.iter().map(|&i| level(i)).collect();
        finetune_loss(&ModelOutput { levels }, &batch, prediction_weight)
    };
    let one = loss_of(&[0], 1.0);
    let twice = loss_of(&[0, 0], 0.5);
    let v = |t: &Tensor| t.double_value(&[]);
    assert!((v(&twice.plan_reg) - 2.0 * v(&one.plan_reg)).abs() < 1e-4);
    assert!((v(&twice.pred_cls) - 2.0 * v(&one.pred_cls)).abs() < 1e-4);
    let want = 2.0 * (v(&one.plan_reg) + v(&one.plan_cls)) + (v(&one.pred_reg) + v(&one.pred_cls));
    assert!((v(&twice.total) - want).abs() < 1e-3);
    assert!(v(&one.pred_reg) > 0.0 && v(&one.plan_cls) > 0.0);
    // plan_cls_last is the last level's score loss alone: the scores that pick the plan.
    let (last, both) = (loss_of(&[1], 1.0), loss_of(&[0, 1], 1.0));
    assert!(
        v(&one.plan_cls) != v(&last.plan_cls),
        "the two levels score differently"
    );
    assert_eq!(v(&both.plan_cls_last), v(&last.plan_cls));
    assert!((v(&both.plan_cls) - v(&one.plan_cls) - v(&last.plan_cls)).abs() < 1e-5);

    let single = tiny_with(&["model.single_trajectory=true"]);
    let (_vs, model) = build(&single, 0);
    let l = finetune_loss(&tch::no_grad(|| model.forward(&batch, false)), &batch, 1.0);
    assert_eq!(v(&l.plan_cls) + v(&l.pred_reg) + v(&l.pred_cls), 0.0);
    assert_eq!(v(&l.plan_cls_last), 0.0);
    assert!(v(&l.plan_reg) > 0.0);
    assert_eq!(v(&l.total), v(&l.plan_reg));
}

#[test]
fn model_summary_reports_parameters_and_flops() {
    let _serial = serial();
    let cfg = config("paper");
    let s = flops::model_summary(&cfg);
    assert_eq!(
        s["parameters"].as_u64().unwrap(),
        flops::parameter_count(&cfg)
    );
    let fwd = s["forward_gflops_per_sample"].as_f64().unwrap();
    assert!((s["train_step_gflops_per_sample"].as_f64().unwrap() - 3.0 * fwd).abs() < 1e-9);
    let by_module: f64 = s["forward_gflops_by_module"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_f64().unwrap())
        .sum();
    assert!((by_module - fwd).abs() < 1e-6);
}

/// An untrained anchored model plans (and predicts) its kinematic anchor to within centimetres,
/// starts each trajectory at the actor's own velocity, and its trajectories are C1: so "keep
/// driving" is where training starts, not a standstill.
#[test]
fn fresh_anchored_model_starts_at_the_kinematic_anchor() {
    let _serial = serial();
    for overrides in [
        &["model.trajectory=anchored"][..],
        &["model.trajectory=route_anchored"],
        &["model.trajectory=anchored", "model.decoder=one_shot"],
    ] {
        let mut cfg = tiny_with(overrides);
        cfg.data.future = 30;
        let (_vs, model) = build(&cfg, 3);
        let batch = Batch::random(&cfg.data, 4, 5, Device::Cpu);
        // Plausible speeds (random features are N(0, 1)): 10 m/s forward.
        let _ = batch.ego_state.select(1, 3).fill_(10.0);
        let out = tch::no_grad(|| model.forward(&batch, false));
        let anchors = model.anchors(&batch); // [B, 1 + N, T, 2]
        let last = out.last();
        let ego_anchor = anchors.select(1, 0).unsqueeze(1);
        let dev = max_diff(&last.ego_traj, &ego_anchor.expand_as(&last.ego_traj));
        assert!(dev < 0.5, "{overrides:?}: plan {dev} m from the anchor");
        let n = last.agents_traj.size()[1];
        let agent_anchor = anchors.narrow(1, 1, n).unsqueeze(2);
        let dev = max_diff(
            &last.agents_traj,
            &agent_anchor.expand_as(&last.agents_traj),
        );
        assert!(
            dev < 0.5,
            "{overrides:?}: prediction {dev} m from the anchor"
        );
        if overrides.contains(&"model.trajectory=route_anchored") {
            continue; // random routes: the anchor goes wherever they go
        }
        // The anchor itself moves: 3 s at 10 m/s is 30 m along x, less the random v_lat's.
        let reach = anchors.select(1, 0).select(1, 29).select(-1, 0);
        assert!(
            (reach - 30.0).abs().max().double_value(&[]) < 1e-3,
            "{overrides:?}: the ego anchor drives"
        );
        // The first step leaves at the current velocity (1 m per 0.1 s frame), within 5 cm.
        let first = last.ego_traj.select(2, 0).select(-1, 0);
        assert!(
            (first - 1.0).abs().max().double_value(&[]) < 0.05,
            "{overrides:?}: first step"
        );
    }
}

/// The jerk term on hand-made paths; then every weighted ego term (jerk, the driven mode's
/// regression hard and soft, the score weight) enters the total with its weight.
#[test]
fn jerk_term_measures_hand_made_paths_and_enters_the_loss() {
    use planmae::model::loss::{finetune_loss_with, mean_abs_jerk, LossOptions};
    let dt = 0.1;
    // x = c t^3 has jerk 6c everywhere; finite differences of a cubic are exact.
    let t = Tensor::arange_start(1, 51, (Kind::Float, Device::Cpu)) * dt;
    let cubic = Tensor::stack(&[t.pow_tensor_scalar(3) * 0.5, t.zeros_like()], -1);
    let straight = Tensor::stack(&[&t * 10.0, &t * 2.0], -1);
    let paths = Tensor::stack(&[cubic, straight], 0); // [2, 50, 2]
    let j = mean_abs_jerk(&paths, dt, 5);
    let j: Vec<f32> = Vec::try_from(j).unwrap();
    assert!((j[0] - 3.0).abs() < 1e-2, "cubic: {}", j[0]);
    assert!(j[1] < 1e-2, "constant velocity: {}", j[1]);

    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (_vs, model) = build(&cfg, 0);
    let batch = Batch::random(&cfg.data, 3, 2, Device::Cpu);
    let out = tch::no_grad(|| model.forward(&batch, false));
    let v = |t: &Tensor| t.double_value(&[]);
    let off = finetune_loss_with(&out, &batch, &LossOptions::plain(1.0));
    let on = finetune_loss_with(
        &out,
        &batch,
        &LossOptions {
            jerk_weight: 0.5,
            ..LossOptions::plain(1.0)
        },
    );
    assert_eq!(v(&off.plan_jerk), 0.0);
    assert!(v(&on.plan_jerk) > 0.0);
    assert!((v(&on.total) - v(&off.total) - 0.5 * v(&on.plan_jerk)).abs() < 1e-4);
    // The ego's score weight scales its cross-entropy in the total and nothing else.
    let scored = finetune_loss_with(
        &out,
        &batch,
        &LossOptions {
            plan_score_weight: 3.0,
            ..LossOptions::plain(1.0)
        },
    );
    assert!(v(&off.plan_cls) > 0.0);
    assert_eq!(v(&scored.plan_cls), v(&off.plan_cls));
    assert!((v(&scored.total) - v(&off.total) - 2.0 * v(&off.plan_cls)).abs() < 1e-4);
    // The driven mode's regression, hard and soft: each enters the total with its weight and,
    // summed over levels, is at least the best mode's ADE at every level.
    type Part = fn(&planmae::model::loss::FinetuneLoss) -> &Tensor;
    let top = LossOptions {
        top_reg_weight: 0.3,
        ..LossOptions::plain(1.0)
    };
    let soft = LossOptions {
        prob_reg_weight: 0.3,
        ..LossOptions::plain(1.0)
    };
    let cases: [(LossOptions, Part); 2] =
        [(top, |l| &l.plan_top_reg), (soft, |l| &l.plan_prob_reg)];
    for (opts, part) in cases {
        let l = finetune_loss_with(&out, &batch, &opts);
        assert_eq!(v(part(&off)), 0.0);
        assert!(v(part(&l)) >= v(&l.plan_reg) - 1e-4);
        assert!((v(&l.total) - v(&off.total) - 0.3 * v(part(&l))).abs() < 1e-4);
    }
}

/// The counter-based dropout: about p of the entries zeroed, the rest scaled by 1 / (1 - p),
/// the same mask after the same `manual_seed` and another after another, identity at eval, and
/// the gradient is the mask.
#[test]
fn dropout_masks_are_seeded_scaled_and_in_proportion() {
    use planmae::model::dropout::dropout;
    let _g = serial();
    let x = Tensor::ones([64, 1000], (Kind::Float, Device::Cpu)).set_requires_grad(true);
    tch::manual_seed(5);
    let a = dropout(&x, 0.1, true);
    tch::manual_seed(5);
    let b = dropout(&x, 0.1, true);
    tch::manual_seed(6);
    let c = dropout(&x, 0.1, true);
    assert_eq!(max_diff(&a, &b), 0.0);
    assert!(max_diff(&a, &c) > 0.0);
    let zeros = a
        .eq(0.0)
        .to_kind(Kind::Float)
        .mean(Kind::Float)
        .double_value(&[]);
    assert!((zeros - 0.1).abs() < 0.005, "zeroed fraction {zeros}");
    let kept = a.masked_select(&a.ne(0.0));
    assert!((kept - 1.0 / 0.9).abs().max().double_value(&[]) < 1e-6);
    // Columns are not correlated with rows (the hash of the index, not a repeating pattern).
    let per_col = a
        .eq(0.0)
        .to_kind(Kind::Float)
        .mean_dim(0, false, Kind::Float);
    assert!(per_col.std(true).double_value(&[]) < 0.06);
    a.sum(Kind::Float).backward();
    assert_eq!(max_diff(&x.grad(), &a.detach()), 0.0);
    assert_eq!(max_diff(&dropout(&x, 0.1, false), &x), 0.0);
    let bf = dropout(&x.detach().to_kind(Kind::BFloat16), 0.5, true);
    assert_eq!(bf.kind(), Kind::BFloat16);
}

/// The polyline encoder's compacted forward (valid points only, pooled per element) equals the
/// dense masked max over every point, values and weight gradients (also where points tie, as a
/// standing car's frames do), with an element without a valid point giving zeros.
#[test]
fn polyline_encoder_pools_the_valid_points_as_a_dense_masked_max() {
    use planmae::model::PolylineEncoder;
    let _g = serial();
    tch::manual_seed(1);
    let vs = nn::VarStore::new(Device::Cpu);
    let enc = PolylineEncoder::with_scale(&(vs.root() / "e"), 6, 5, &[2.0; 6]);
    let inp = Tensor::randn([2, 3, 4, 6], (Kind::Float, Device::Cpu));
    let mask = Tensor::rand([2, 3, 4], (Kind::Float, Device::Cpu)).gt(0.4);
    let _ = mask.get(0).get(1).fill_(0); // an element without a valid point
    let _ = mask.get(1).get(2).fill_(1); // one with every point valid
                                         // A standing car: every frame the same, so every point ties for the max.
    inp.get(1)
        .get(0)
        .copy_(&inp.get(1).get(0).get(0).unsqueeze(0).expand([4, 6], false));
    let _ = mask.get(1).get(0).fill_(1);
    let grads = |out: &Tensor| {
        for mut v in vs.trainable_variables() {
            v.zero_grad();
        }
        // Signed: libtorch's segment_reduce backward got ties wrong for negative ones only.
        (out * Tensor::randn(out.size(), (Kind::Float, Device::Cpu)))
            .sum(Kind::Float)
            .backward();
        let mut g: Vec<_> = vs.variables().into_iter().collect();
        g.sort_by(|a, b| a.0.cmp(&b.0));
        g.into_iter()
            .map(|(_, v)| v.grad().copy())
            .collect::<Vec<_>>()
    };
    tch::manual_seed(9);
    let reference = {
        let x = enc.points(&inp);
        let m = mask.unsqueeze(-1);
        let (max, _) = x
            .masked_fill(&m.logical_not(), f64::NEG_INFINITY)
            .max_dim(2, false);
        max.where_self(&m.any_dim(2, false), &max.zeros_like())
    };
    let g_ref = grads(&reference);
    tch::manual_seed(9);
    let got = enc.forward(&inp, &mask);
    let g_got = grads(&got);
    assert_eq!(got.size(), vec![2, 3, 5]);
    assert!(max_diff(&got, &reference) < 1e-6);
    assert_eq!(
        got.get(0).get(1).abs().sum(Kind::Float).double_value(&[]),
        0.0
    );
    assert_eq!(g_got.len(), 4);
    for (a, b) in g_got.iter().zip(&g_ref) {
        assert!(b.abs().sum(Kind::Float).double_value(&[]) > 0.0);
        assert!(max_diff(a, b) < 1e-5);
    }
    // Padding's values do not matter.
    let noisy = &inp
        + Tensor::randn([2, 3, 4, 6], (Kind::Float, Device::Cpu))
            * mask.logical_not().unsqueeze(-1);
    assert!(max_diff(&enc.forward(&noisy, &mask), &got) < 1e-6);
    // A batch without any valid point (no row to select) encodes to zeros, with autograd too.
    let none = enc.forward(&inp, &mask.zeros_like());
    assert_eq!(none.size(), vec![2, 3, 5]);
    assert_eq!(none.abs().sum(Kind::Float).double_value(&[]), 0.0);
    let _ = grads(&none);
}

/// The plain ops' pool: each segment's max over its rows of `y` [V, D] by autograd's
/// `max_dim`, zeros for an empty segment.
fn segment_max(y: &Tensor, sizes: &[i64]) -> Tensor {
    let d = y.size()[1];
    let rows: Vec<Tensor> = y
        .split_with_sizes(sizes, 0)
        .iter()
        .map(|r| match r.size()[0] {
            0 => Tensor::zeros([d], (y.kind(), Device::Cpu)),
            _ => r.max_dim(0, false).0,
        })
        .collect();
    Tensor::stack(&rows, 0)
}

/// The gradients of sum(out * upstream) for `inputs`, then for `vs`'s variables by name.
fn grads_by_name(
    vs: &nn::VarStore,
    inputs: &[&Tensor],
    out: &Tensor,
    upstream: &Tensor,
) -> Vec<Tensor> {
    let mut named: Vec<_> = vs.variables().into_iter().collect();
    named.sort_by(|a, b| a.0.cmp(&b.0));
    let mut ts: Vec<Tensor> = inputs.iter().map(|t| t.shallow_clone()).collect();
    ts.extend(named.into_iter().map(|(_, t)| t));
    for t in &mut ts {
        t.zero_grad();
    }
    (out.to_kind(Kind::Float) * upstream)
        .sum(Kind::Float)
        .backward();
    ts.iter().map(|t| t.grad().copy()).collect()
}

/// The fused MLP + max pool (`model::pool`) against autograd through the plain ops: values
/// and every gradient (the input's too) in fp32, the same within bf16's rounding in bf16, the
/// same bits on a second run, and a NaN point reaching its element's output (so the NaN guard
/// sees it).
#[test]
fn pooled_mlp_matches_autograd_through_mlp_and_max() {
    use planmae::model::layers::Mlp;
    use planmae::model::pool::pooled_mlp;
    let _g = serial();
    tch::manual_seed(3);
    let vs = nn::VarStore::new(Device::Cpu);
    let mlp = Mlp::new(&(vs.root() / "m"), 5, 24, 16);
    let counts = Tensor::from_slice(&[3i64, 0, 7, 1, 12]); // an empty segment too
    let x = Tensor::randn([23, 5], (Kind::Float, Device::Cpu)).set_requires_grad(true);
    let upstream = Tensor::randn([5, 16], (Kind::Float, Device::Cpu));
    // Every gradient (x first, then the parameters by name) of sum(out * upstream).
    let grads = |out: &Tensor| grads_by_name(&vs, &[&x], out, &upstream);
    let reference = segment_max(&mlp.forward(&x), &[3, 0, 7, 1, 12]);
    let g_ref = grads(&reference);
    let got = pooled_mlp(&x, &mlp, &counts, Kind::Float);
    assert_eq!(got.size(), vec![5, 16]);
    assert!(max_diff(&got, &reference) < 1e-6);
    assert_eq!(got.get(1).abs().sum(Kind::Float).double_value(&[]), 0.0);
    let g_got = grads(&got);
    assert_eq!(g_got.len(), 5);
    for (a, b) in g_got.iter().zip(&g_ref) {
        assert!(b.abs().sum(Kind::Float).double_value(&[]) > 0.0);
        assert!(max_diff(a, b) < 1e-5, "gradient off by {}", max_diff(a, b));
    }
    let again = grads(&pooled_mlp(&x, &mlp, &counts, Kind::Float));
    for (a, b) in again.iter().zip(&g_got) {
        assert_eq!(max_diff(a, b), 0.0, "a second run gives other gradients");
    }
    // bf16: the same math rounded; gradients within bf16's ~3 significant digits.
    let half = pooled_mlp(&x, &mlp, &counts, Kind::BFloat16);
    assert_eq!(half.kind(), Kind::BFloat16);
    assert!(max_diff(&half.to_kind(Kind::Float), &reference) < 0.05);
    for (a, b) in grads(&half).iter().zip(&g_ref) {
        let scale = b.abs().max().double_value(&[]);
        assert!(
            max_diff(a, b) < 0.03 * scale,
            "bf16 gradient off by {}",
            max_diff(a, b)
        );
    }
    // A NaN point poisons its segment's output, not the others.
    let _ = tch::no_grad(|| x.get(5).get(0).fill_(f64::NAN));
    let nan = pooled_mlp(&x, &mlp, &counts, Kind::Float);
    assert!(nan.get(2).isnan().any().int64_value(&[]) == 1);
    assert!(nan.get(0).isnan().any().int64_value(&[]) == 0);
    assert!(nan.get(4).isnan().any().int64_value(&[]) == 0);
}

/// The fused pool where its loops run on two threads (a batch's worth of segments, more than
/// a thread's grain), without an output bias, and inside a bf16 autocast region as the encoder
/// calls it: the reference's values and gradients, the same bits on a rerun, and the 1-thread
/// result within float rounding.
#[test]
fn pooled_mlp_on_two_threads_matches_one_and_the_reference() {
    use planmae::autocast::Autocast;
    use planmae::config::Precision;
    use planmae::model::layers::Mlp;
    use planmae::model::pool::pooled_mlp;
    let _g = serial();
    tch::manual_seed(4);
    let vs = nn::VarStore::new(Device::Cpu);
    let mlp = Mlp::with_out_bias(&(vs.root() / "m"), 8, 32, 16, false);
    let sizes: Vec<i64> = (0..200).map(|i| (i * 7919 % 13) as i64).collect(); // zeros too
    let v: i64 = sizes.iter().sum();
    let counts = Tensor::from_slice(&sizes);
    let x = Tensor::randn([v, 8], (Kind::Float, Device::Cpu));
    let upstream = Tensor::randn([200, 16], (Kind::Float, Device::Cpu));
    let grads = |out: &Tensor| grads_by_name(&vs, &[], out, &upstream);
    let plain = || segment_max(&mlp.forward(&x), &sizes);
    let reference = plain();
    let g_ref = grads(&reference);
    // In bf16 the arg-max rows can differ from fp32's (near ties round together), so the bf16
    // reference is the plain ops under the same autocast.
    let reference_half = {
        let _region = Autocast::new(Precision::Bf16, Device::Cpu).unwrap();
        plain()
    };
    let g_ref_half = grads(&reference_half);
    assert_eq!(g_ref.len(), 3, "fc1 weight and bias, fc2 weight");
    let one = grads(&pooled_mlp(&x, &mlp, &counts, Kind::Float));
    tch::set_num_threads(2);
    let out = pooled_mlp(&x, &mlp, &counts, Kind::Float);
    let two = grads(&out);
    let again = grads(&pooled_mlp(&x, &mlp, &counts, Kind::Float));
    let half = {
        let _region = Autocast::new(Precision::Bf16, Device::Cpu).unwrap();
        pooled_mlp(&x, &mlp, &counts, Kind::BFloat16)
    };
    let g_half = grads(&half);
    tch::set_num_threads(1);
    assert!(max_diff(&out, &reference) < 1e-5);
    for i in 0..3 {
        assert!(
            max_diff(&two[i], &g_ref[i]) < 1e-4,
            "gradient {i}: {}",
            max_diff(&two[i], &g_ref[i])
        );
        assert!(max_diff(&two[i], &one[i]) < 1e-4);
        assert_eq!(
            max_diff(&two[i], &again[i]),
            0.0,
            "gradient {i} differs on a rerun"
        );
        let scale = g_ref_half[i].abs().max().double_value(&[]);
        let off = max_diff(&g_half[i], &g_ref_half[i]);
        assert!(
            off < 0.02 * scale,
            "bf16 gradient {i} off by {off} of {scale}"
        );
    }
    assert_eq!(half.kind(), Kind::BFloat16);
    assert_eq!(
        max_diff(
            &half.to_kind(Kind::Float),
            &reference_half.to_kind(Kind::Float)
        ),
        0.0
    );
    assert!(max_diff(&half.to_kind(Kind::Float), &reference) < 0.1);
}

/// Training attention with dropout (or narrow heads) runs our own math (scores, mask, softmax,
/// dropout, values); with nothing dropped it must be the fused kernel's eval output.
#[test]
fn attention_with_dropout_is_sdpa_when_nothing_is_dropped() {
    use planmae::model::layers::Attention;
    let _g = serial();
    tch::manual_seed(2);
    let vs = nn::VarStore::new(Device::Cpu);
    let attn = Attention::new(&(vs.root() / "a"), 16, 4, 1e-12);
    let q = Tensor::randn([3, 5, 16], (Kind::Float, Device::Cpu));
    let kv = Tensor::randn([3, 7, 16], (Kind::Float, Device::Cpu));
    let mask = Tensor::rand([3, 5, 7], (Kind::Float, Device::Cpu)).gt(0.3);
    let _ = mask.get(1).get(2).fill_(0); // a query without keys
    let train = attn.forward(&q, &kv, &mask, true);
    let eval = attn.forward(&q, &kv, &mask, false);
    assert!(
        max_diff(&train, &eval) < 1e-5,
        "{}",
        max_diff(&train, &eval)
    );
    // Without dropout, narrow heads train on the generic path too (`GENERIC_MAX_HEAD_DIM`).
    let plain = Attention::new(&(vs.root() / "c"), 16, 4, 0.0);
    let (train, eval) = (
        plain.forward(&q, &kv, &mask, true),
        plain.forward(&q, &kv, &mask, false),
    );
    assert!(
        max_diff(&train, &eval) < 1e-5,
        "{}",
        max_diff(&train, &eval)
    );
    // ... and its gradients are the kernel's: the same weighted sum of outputs backward
    // through each path gives every projection and the query the same gradient.
    let weights = Tensor::randn([3, 5, 16], (Kind::Float, Device::Cpu));
    let grads = |train: bool| {
        let q = q.detach().set_requires_grad(true);
        let vars = vs.variables();
        for t in vars.values() {
            let mut t = t.shallow_clone();
            t.zero_grad();
        }
        (plain.forward(&q, &kv, &mask, train) * &weights)
            .sum(Kind::Float)
            .backward();
        let mut named: Vec<(String, Tensor)> = vars
            .into_iter()
            .filter(|(n, _)| n.starts_with("c."))
            .map(|(n, t)| (n, t.grad().copy()))
            .collect();
        named.sort_by(|a, b| a.0.cmp(&b.0));
        named.push(("query".into(), q.grad().copy()));
        named
    };
    let (generic, kernel) = (grads(true), grads(false));
    assert_eq!(
        generic.len(),
        8,
        "q, k, v, o weights, the q, v, o biases and the query"
    );
    for ((name, g), (_, k)) in generic.iter().zip(&kernel) {
        assert!(
            k.abs().sum(Kind::Float).double_value(&[]) > 0.0,
            "{name} has a gradient"
        );
        assert!(max_diff(g, k) < 1e-4, "{name}: {}", max_diff(g, k));
    }
    let dropped = Attention::new(&(vs.root() / "b"), 16, 4, 0.5).forward(&q, &kv, &mask, true);
    assert!(dropped.isfinite().all().int64_value(&[]) != 0);
}

/// bf16 training attention pads its keys to a multiple of `BF16_SOFTMAX_KEYS` (libtorch's bf16
/// softmax is slow on other lengths): with 7 keys (25 padded, masked out) and a query without
/// keys, its output is the fused kernel's in bf16 and the fp32 math's within bf16 rounding, and
/// the key-value input's gradient is fp32's within bf16 rounding (so no padded key leaks in).
#[test]
fn bf16_attention_pads_its_keys_without_changing_the_result() {
    use planmae::autocast::Autocast;
    use planmae::config::Precision;
    use planmae::model::layers::{Attention, BF16_SOFTMAX_KEYS};
    let _g = serial();
    tch::manual_seed(5);
    let vs = nn::VarStore::new(Device::Cpu);
    let attn = Attention::new(&(vs.root() / "a"), 32, 2, 0.0);
    let q = Tensor::randn([3, 5, 32], (Kind::Float, Device::Cpu));
    let kv = Tensor::randn([3, 7, 32], (Kind::Float, Device::Cpu)).set_requires_grad(true);
    assert_ne!(7 % BF16_SOFTMAX_KEYS, 0, "the test needs padded keys");
    let mask = Tensor::rand([3, 5, 7], (Kind::Float, Device::Cpu)).gt(0.3);
    let _ = mask.get(1).get(2).fill_(0); // a query without keys
    let weights = Tensor::randn([3, 5, 32], (Kind::Float, Device::Cpu));
    let run = |bf16: bool, train: bool| {
        kv.shallow_clone().zero_grad();
        let out = {
            let _region = bf16.then(|| Autocast::new(Precision::Bf16, Device::Cpu).unwrap());
            attn.forward(&q, &kv, &mask, train).to_kind(Kind::Float)
        };
        (&out * &weights).sum(Kind::Float).backward();
        (out, kv.grad().copy())
    };
    let (padded, g_padded) = run(true, true);
    let (kernel, _) = run(true, false);
    let (fp32, g_fp32) = run(false, true);
    let scale = fp32.abs().max().double_value(&[]);
    assert_eq!(padded.size(), vec![3, 5, 32]);
    assert!(
        max_diff(&padded, &kernel) < 0.02 * scale,
        "{}",
        max_diff(&padded, &kernel)
    );
    assert!(
        max_diff(&padded, &fp32) < 0.02 * scale,
        "{}",
        max_diff(&padded, &fp32)
    );
    let g_scale = g_fp32.abs().max().double_value(&[]);
    assert!(g_scale > 0.0);
    assert!(
        max_diff(&g_padded, &g_fp32) < 0.03 * g_scale,
        "{}",
        max_diff(&g_padded, &g_fp32)
    );
}

/// Sum of |gradient| of variable `name` (0 where it has none).
fn grad_abs_sum(vars: &std::collections::HashMap<String, Tensor>, name: &str) -> f64 {
    let g = vars[name].grad();
    if g.defined() {
        g.abs().sum(Kind::Float).double_value(&[])
    } else {
        0.0
    }
}

/// A one-level tiny model with `model.score_head = head` after one backward of its plan score
/// loss (plus the agents' with `with_pred`) on a random batch: the model, the batch, the
/// forward's output and the variables with their gradients.
fn score_loss_backward(
    head: &str,
    with_pred: bool,
) -> (
    PlanModel,
    Batch,
    ModelOutput,
    std::collections::HashMap<String, Tensor>,
) {
    use planmae::model::loss::{finetune_loss_with, LossOptions};
    let cfg = tiny_with(&[
        &format!("model.score_head={head}"),
        "model.decoder_levels=1",
    ]);
    let (vs, model) = build(&cfg, 0);
    let batch = Batch::random(&cfg.data, 3, 2, Device::Cpu);
    let out = model.forward(&batch, false);
    let l = finetune_loss_with(&out, &batch, &LossOptions::plain(1.0));
    if with_pred {
        (&l.plan_cls + &l.pred_cls).backward();
    } else {
        l.plan_cls.backward();
    }
    (model, batch, out, vs.variables())
}

/// `model.score_head = "trajectory"`: the scores depend on the decoded trajectories, and the
/// score loss trains the score heads and the layers before the heads but not the trajectory
/// head of its own level (its outputs are detached for the scores).
#[test]
fn trajectory_score_heads_rank_their_plans_without_moving_them() {
    let _serial = serial();
    tch::set_num_threads(1);
    // One level: a later level's scores reach the earlier level's trajectories through its
    // trajectory encoder, as in GameFormer.
    let (model, batch, out, vars) = score_loss_backward("trajectory", true);
    let grad_norm = |name: &str| grad_abs_sum(&vars, name);
    let out_w = "decoder.levels.0.plan.traj.out.weight";
    assert!(
        vars.contains_key(out_w),
        "{:?}",
        vars.keys().collect::<Vec<_>>()
    );
    assert_eq!(
        grad_norm(out_w),
        0.0,
        "the score loss moved the plan head's outputs"
    );
    for name in [
        "decoder.levels.0.plan.score_traj.out.weight",
        "decoder.levels.0.pred.score_traj.chunk.fc1.weight",
        "decoder.levels.0.plan.score.fc1.weight",
    ] {
        assert!(grad_norm(name) > 0.0, "{name} has no gradient");
    }
    // The scores see the trajectories: the same queries with other trajectory-head outputs
    // score differently.
    let before = out.last().ego_scores.detach();
    tch::no_grad(|| {
        let _ = vars[out_w].shallow_clone().g_add_scalar_(0.5);
    });
    let after = model.forward(&batch, false).last().ego_scores.detach();
    assert!(
        (&after - &before).abs().max().double_value(&[]) > 1e-4,
        "scores ignored the trajectories"
    );
}

/// `model.score_head = "scene"`: the ego's scores go through a cross block over the scene (the
/// score loss trains its key projection, still not the trajectory head), and the agents' scores
/// do not (changing that block changes the ego's scores only).
#[test]
fn scene_score_heads_attend_to_the_scene_for_the_ego_only() {
    let _serial = serial();
    tch::set_num_threads(1);
    let (model, batch, out, vars) = score_loss_backward("scene", false);
    let grad_norm = |name: &str| grad_abs_sum(&vars, name);
    let key = "decoder.levels.0.plan.score_scene.attn.k.weight";
    assert!(
        vars.contains_key(key),
        "{:?}",
        vars.keys().collect::<Vec<_>>()
    );
    assert!(
        grad_norm(key) > 0.0,
        "the scene block's keys got no gradient"
    );
    assert!(grad_norm("decoder.levels.0.plan.score_traj.out.weight") > 0.0);
    assert_eq!(grad_norm("decoder.levels.0.plan.traj.out.weight"), 0.0);
    assert!(!vars.keys().any(|k| k.contains("pred.score_scene")));

    let (ego, agents) = (
        out.last().ego_scores.detach(),
        out.last().agents_scores.detach(),
    );
    tch::no_grad(|| {
        // (Not an added constant: the block's keys are layer-normed, so it would cancel.)
        let _ = vars["decoder.levels.0.plan.score_scene.attn.v.weight"]
            .shallow_clone()
            .g_mul_scalar_(2.0);
    });
    let after = model.forward(&batch, false);
    assert!(
        (&after.last().ego_scores - &ego)
            .abs()
            .max()
            .double_value(&[])
            > 1e-4,
        "the ego's scores ignored the scene block"
    );
    assert_eq!(
        (&after.last().agents_scores - &agents)
            .abs()
            .max()
            .double_value(&[]),
        0.0,
        "the agents' scores went through the ego's scene block"
    );
}

/// A model that only plans keeps its linear weights in bf16 (`eval`, `simulate` and `bench`'s
/// latency in bf16): its bf16-autocast outputs are those of the fp32-weight model to the bit,
/// because autocast casts the same weights the same way; norms, embeddings and the narrow
/// modules that plan in fp32 (the chunk recurrences, the trajectory encoders) stay fp32.
#[test]
fn bf16_stored_linear_weights_plan_exactly_as_autocast_does() {
    use planmae::autocast::Autocast;
    use planmae::config::Precision;
    let _serial = serial();
    let cfg = tiny_with(&[]);
    let (vs, model) = build(&cfg, 3);
    let batch = Batch::random(&cfg.data, 2, 5, Device::Cpu);
    let plan = || {
        tch::no_grad(|| {
            let _region = Autocast::new(Precision::Bf16, Device::Cpu).unwrap();
            let out = model.forward(&batch, false);
            let last = out.last();
            Tensor::cat(
                &[
                    last.ego_traj.flatten(0, -1),
                    last.ego_scores.flatten(0, -1),
                    last.agents_traj.flatten(0, -1),
                    last.agents_scores.flatten(0, -1),
                ],
                0,
            )
        })
    };
    let before = plan();
    let n = planmae::model::store_linear_weights_bf16(&vs);
    let vars = vs.variables();
    let linear_w = vars
        .iter()
        .filter(|(k, w)| k.ends_with(".weight") && w.dim() == 2)
        .count();
    assert!(linear_w > 10 && n > linear_w, "weights and biases: {n}");
    // The chunk recurrences (4 linear layers a head, 2 heads a level) and level 1's
    // trajectory encoder (3), weights and biases, and nothing else.
    let narrow = vars
        .keys()
        .filter(|k| planmae::model::decoder::plans_in_fp32(k))
        .count();
    assert_eq!(narrow, 2 * 2 * 4 * 2 + 3 * 2, "narrow modules' tensors");
    for (name, t) in &vars {
        let linear = ((name.ends_with(".weight") && t.dim() == 2)
            || name
                .strip_suffix(".bias")
                .is_some_and(|l| vars[&format!("{l}.weight")].dim() == 2))
            && !planmae::model::decoder::plans_in_fp32(name);
        let want = if linear { Kind::BFloat16 } else { Kind::Float };
        assert_eq!(t.kind(), want, "{name}");
    }
    let after = plan();
    assert_eq!(before.kind(), Kind::Float);
    assert!(
        before.equal(&after),
        "to the bit: {}",
        max_diff(&before, &after)
    );
}
