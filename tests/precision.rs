//! bf16 mixed precision (`train.precision`, `planmae::autocast`): a region really runs the
//! matmuls in bf16 and is confined to its thread and scope, and one training step in bf16 gives
//! the fp32 step's loss and update to within bf16's rounding.

use std::path::PathBuf;

use planmae::autocast::Autocast;
use planmae::config::{Config, Precision};
use planmae::data::batch::Batch;
use planmae::finetune::FinetuneTask;
use planmae::train::engine::{optimizer_step, StepTimes};
use planmae::train::AdamW;
use tch::nn::{self, Module};
use tch::{Device, Kind, Tensor};

static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    tch::set_num_threads(1);
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

fn tiny(precision: Precision) -> Config {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs/test-tiny.json");
    let mut cfg = Config::load(&path, &[]).unwrap();
    cfg.train.precision = precision;
    cfg
}

#[test]
fn a_region_runs_linear_layers_in_bf16_and_ends_with_its_scope() {
    let _g = serial();
    let vs = nn::VarStore::new(Device::Cpu);
    let lin = nn::linear(vs.root() / "l", 8, 4, Default::default());
    let x = Tensor::randn([3, 8], (Kind::Float, Device::Cpu));
    assert!(!Autocast::is_enabled(Device::Cpu).unwrap());
    {
        let _r = Autocast::new(Precision::Bf16, Device::Cpu).unwrap();
        assert!(Autocast::is_enabled(Device::Cpu).unwrap());
        let y = lin.forward(&x);
        assert_eq!(y.kind(), Kind::BFloat16);
        // Mixing with an fp32 tensor promotes: residual streams stay fp32.
        assert_eq!((&y + &x.narrow(1, 0, 4)).kind(), Kind::Float);
        // The state is libtorch's thread-local one: another thread does not see it.
        let other = std::thread::spawn(|| Autocast::is_enabled(Device::Cpu).unwrap());
        assert!(!other.join().unwrap());
        // fp32 inside a bf16 region opens nothing and leaves it on.
        drop(Autocast::new(Precision::Fp32, Device::Cpu).unwrap());
        assert!(Autocast::is_enabled(Device::Cpu).unwrap());
    }
    assert!(!Autocast::is_enabled(Device::Cpu).unwrap());
    assert_eq!(lin.forward(&x).kind(), Kind::Float);
    let fp32 = Autocast::run(Precision::Fp32, Device::Cpu, || lin.forward(&x)).unwrap();
    assert_eq!(fp32.kind(), Kind::Float);
}

/// Which bf16 unit a /proc/cpuinfo names: AMX first (it is ~3x AVX512-BF16's bf16 matmul
/// speed), flags matched as whole words, only the first `flags` line read.
#[test]
fn the_bf16_unit_is_read_from_the_cpu_flags() {
    use planmae::autocast::bf16_unit_in;
    let info = |flags: &str| format!("processor\t: 0\nmodel name\t: X\nflags\t\t: {flags}\n");
    assert_eq!(
        bf16_unit_in(&info("fpu sse avx512f avx512_bf16")),
        Some("AVX512-BF16")
    );
    assert_eq!(
        bf16_unit_in(&info("avx512_bf16 amx_tile amx_bf16")),
        Some("AMX-BF16")
    );
    assert_eq!(bf16_unit_in(&info("fpu sse avx2 avx512_bf16x")), None);
    assert_eq!(bf16_unit_in(&info("fpu sse avx2")), None);
    assert_eq!(bf16_unit_in("processor\t: 0\n"), None);
}

#[test]
fn auto_is_bf16_only_for_wide_models_on_a_cpu_with_bf16_units_and_never_reaches_a_region() {
    use planmae::autocast::{cpu_has_bf16, BF16_MIN_DIM};
    let cpu = Device::Cpu;
    let wide = if cpu_has_bf16() {
        Precision::Bf16
    } else {
        Precision::Fp32
    };
    assert_eq!(Precision::Auto.resolve(cpu, BF16_MIN_DIM), wide);
    assert_eq!(Precision::Auto.resolve(cpu, 1024), wide);
    assert_eq!(
        Precision::Auto.resolve(cpu, BF16_MIN_DIM - 1),
        Precision::Fp32
    );
    assert_eq!(Precision::Auto.resolve(cpu, 64), Precision::Fp32);
    assert_eq!(
        Precision::Auto.resolve(Device::Cuda(0), 64),
        Precision::Bf16
    );
    // Explicit choices stand whatever the width.
    assert_eq!(Precision::Bf16.resolve(cpu, 64), Precision::Bf16);
    assert_eq!(Precision::Fp32.resolve(cpu, 1024), Precision::Fp32);
    // The training loop gets the concrete choice; the config keeps `auto`.
    let mut cfg = tiny(Precision::Auto);
    cfg.model.dim = 64;
    assert_eq!(cfg.train_on(cpu).precision, Precision::Fp32);
    assert_eq!(cfg.train.precision, Precision::Auto);
    assert!(Autocast::new(Precision::Auto, cpu).is_err());
}

/// One optimizer step of the fine-tune task from the same weights on the same batch; returns
/// the step's loss, every weight's update (sorted by name) and the dtype of every gradient.
fn one_step(precision: Precision) -> (f64, Vec<Tensor>, Vec<Kind>) {
    let cfg = tiny(precision);
    tch::manual_seed(7);
    let vs = nn::VarStore::new(Device::Cpu);
    let task = FinetuneTask::new(&vs.root(), &cfg);
    let mut opt = AdamW::new(&vs, cfg.train.weight_decay);
    let batch = Batch::random(&cfg.data, 8, 3, Device::Cpu);
    let sorted = || {
        let mut w = vs.variables().into_iter().collect::<Vec<_>>();
        w.sort_by(|a, b| a.0.cmp(&b.0));
        w.into_iter()
            .map(|(_, t)| t.detach().copy())
            .collect::<Vec<_>>()
    };
    let before = sorted();
    let mut times = StepTimes::default();
    let (names, vals) = optimizer_step(&task, &batch, &mut opt, &cfg.train, 0, 1e-3, &mut times)
        .unwrap()
        .unwrap();
    assert_eq!(names[0], "loss");
    let grads = vs
        .trainable_variables()
        .iter()
        .map(|v| v.grad().kind())
        .collect();
    let updates = sorted().iter().zip(&before).map(|(a, b)| a - b).collect();
    (vals.double_value(&[0]), updates, grads)
}

/// Stated tolerance: bf16 keeps 8 significant bits (relative rounding 2^-9 = 0.2 %), and the
/// loss of the tiny model goes through some twenty matmuls; 2 % is a generous bound that a
/// forward left in fp32 (difference 0) or a broken cast (differences of order one) fails.
#[test]
fn one_bf16_training_step_matches_fp32_within_tolerance() {
    let _g = serial();
    let (l32, u32_, g32) = one_step(Precision::Fp32);
    let (l16, u16_, g16) = one_step(Precision::Bf16);
    let rel = (l16 - l32).abs() / l32.abs();
    eprintln!("fp32 loss {l32:.6}, bf16 loss {l16:.6}, relative difference {rel:.2e}");
    assert!(l32.is_finite() && l16.is_finite());
    assert!(rel < 0.02, "bf16 loss {l16} vs fp32 {l32}");
    assert!(
        rel > 0.0,
        "the bf16 step computed exactly the fp32 loss: autocast is not active"
    );
    // Master weights and their gradients stay fp32.
    assert!(g16.iter().chain(&g32).all(|k| *k == Kind::Float));
    assert!(u16_.iter().all(|t| t.kind() == Kind::Float));
    // The same update: Adam's first step moves a weight by about lr times its gradient's sign,
    // so the bf16 step must move (nearly) every weight the fp32 step moves the same way.
    let (mut same, mut moved) = (0i64, 0i64);
    for (a, b) in u32_.iter().zip(&u16_) {
        assert!(b.isfinite().all().int64_value(&[]) != 0);
        let m = a.abs().gt(1e-4);
        moved += m.sum(Kind::Int64).int64_value(&[]);
        same += a
            .sign()
            .eq_tensor(&b.sign())
            .logical_and(&m)
            .sum(Kind::Int64)
            .int64_value(&[]);
    }
    let agree = same as f64 / moved as f64;
    eprintln!("{moved} weights moved; the bf16 step moved {agree:.4} of them the same way");
    assert!(moved > 1000);
    assert!(agree > 0.95, "only {agree} of the updates agree in sign");
}
