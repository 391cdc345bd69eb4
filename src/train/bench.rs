//! Benchmarks (`planmae bench`): training throughput, achieved FLOP rate against this
//! machine's measured matmul peak for the run's precision (`train.precision`; fp32 and bf16
//! peaks are both measured and reported), batch-1 planning latency, and where the forward time
//! goes. Without data the batches are random ones of the configured shapes (`Batch::random`),
//! so the numbers describe the model and the machine; with `--data` they are the packed train
//! split's, in training order. Either way a timed step is the training loop's own
//! (`engine::optimizer_step` on the chosen task's loss: fine-tuning with its perturbation, or
//! the pretraining objective), so `bench` and a real run cannot drift apart.

use std::time::Instant;

use anyhow::{Context, Result};
use serde_json::json;
use tch::nn;
use tch::{Device, Kind, Tensor};

use crate::autocast::Autocast;
use crate::config::{Config, Precision};
use crate::data::batch::Batch;
use crate::data::{Loader, LoaderOptions, SplitSource};
use crate::model::{flops, PlanModel};
use crate::train::engine::{optimizer_step, StepTimes, Task};

/// Which training step `bench` times.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BenchTask {
    #[default]
    Finetune,
    Pretrain,
}

#[derive(Debug, Clone)]
pub struct BenchOptions {
    pub batch_size: usize,
    /// Timed training steps (after `warmup`).
    pub steps: usize,
    pub warmup: usize,
    /// libtorch intra-op threads (0 = leave libtorch's default).
    pub threads: usize,
    pub device: Device,
    /// Batch-1 eval forwards timed for the latency percentiles and the stage breakdown.
    pub latency_runs: usize,
    /// Side of the square matmuls that measure the machine's fp32 and bf16 peaks.
    pub peak_matmul_size: i64,
    /// Time steps on the train split of this packed directory instead of random batches.
    pub data: Option<std::path::PathBuf>,
    pub task: BenchTask,
    /// Profile `PROFILE_STEPS` more training steps with libtorch's profiler and write the
    /// Chrome trace and the op table into this directory.
    pub profile: Option<std::path::PathBuf>,
    /// Key the profile's op table by op and input shapes.
    pub profile_shapes: bool,
}

/// Training steps recorded by `--profile` (after the timed ones).
const PROFILE_STEPS: usize = 2;
/// Batch-1 planning forwards recorded by `--profile` (into `DIR/latency`).
const PROFILE_LATENCY_RUNS: usize = 10;

impl Default for BenchOptions {
    fn default() -> Self {
        Self {
            batch_size: 32,
            steps: 10,
            warmup: 2,
            threads: 0,
            device: Device::Cpu,
            latency_runs: 30,
            peak_matmul_size: 2048,
            data: None,
            task: BenchTask::Finetune,
            profile: None,
            profile_shapes: false,
        }
    }
}

fn sync(device: Device) {
    if let Device::Cuda(i) = device {
        tch::Cuda::synchronize(i as i64);
    }
}

/// Seconds of each of `runs` calls of `f`, after `warmup` untimed calls.
fn time_runs(device: Device, warmup: usize, runs: usize, f: impl FnMut()) -> Vec<f64> {
    time_runs_cpu(device, warmup, runs, f).0
}

/// Wall and CPU seconds (this process's user + system time, all threads) of each timed call.
/// On a machine shared with other work the CPU time is the steadier of the two: with one
/// thread and the passive wait policy it counts the work, not the waiting for a core.
fn time_runs_cpu(
    device: Device,
    warmup: usize,
    runs: usize,
    mut f: impl FnMut(),
) -> (Vec<f64>, Vec<f64>) {
    for _ in 0..warmup {
        f();
    }
    sync(device);
    (0..runs)
        .map(|_| {
            let (t, c) = (Instant::now(), cpu_seconds());
            f();
            sync(device);
            (t.elapsed().as_secs_f64(), cpu_seconds() - c)
        })
        .unzip()
}

fn cpu_seconds() -> f64 {
    // SAFETY: getrusage fills the zeroed struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) } != 0 {
        return f64::NAN;
    }
    let s = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    s(u.ru_utime) + s(u.ru_stime)
}

/// The q-quantile (0..=1) by nearest rank.
fn quantile(xs: &[f64], q: f64) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(|a, b| a.total_cmp(b));
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn median(xs: &[f64]) -> f64 {
    quantile(xs, 0.5)
}

/// Best-of-reps GFLOP/s of an n x n x n matmul in `kind` (Float or BFloat16): what this
/// machine's libtorch can reach in that precision.
pub fn matmul_peak_gflops(device: Device, n: i64, reps: usize, kind: Kind) -> f64 {
    let a = Tensor::randn([n, n], (kind, device));
    let b = Tensor::randn([n, n], (kind, device));
    let times = time_runs(device, 1, reps, || {
        let _ = a.matmul(&b);
    });
    let best = times.iter().cloned().fold(f64::INFINITY, f64::min);
    2.0 * (n as f64).powi(3) / best / 1e9
}

/// The bf16 peak's matmul side: `n`, except on a CPU without bf16 units, where libtorch falls
/// back to a scalar kernel (~1 GFLOP/s: a 2048^3 product would take 20 s) and 512 says as much.
fn bf16_peak_size(device: Device, n: i64) -> i64 {
    match device {
        Device::Cpu if !crate::autocast::cpu_has_bf16() => n.min(512),
        _ => n,
    }
}

fn load_average() -> Option<f64> {
    std::fs::read_to_string("/proc/loadavg")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Median eval time of each stage at batch `b` in `precision`: encoders, fusion, decoder (ms).
/// Each timed call is its own autocast region, as an eval forward is.
fn stage_breakdown(
    model: &PlanModel,
    batch: &Batch,
    (device, precision): (Device, Precision),
    runs: usize,
) -> serde_json::Value {
    let region = || Autocast::new(precision, device).ok();
    let ms = |mut f: Box<dyn FnMut() + '_>| {
        let xs = time_runs(device, 2, runs, || {
            let _region = region();
            f()
        });
        median(&xs) * 1e3
    };
    tch::no_grad(|| {
        let agents = ms(Box::new(|| {
            let _ = model.encode_agents(&batch.agents, &batch.agents_mask);
        }));
        let ego = ms(Box::new(|| {
            let _ = model.encode_ego_state(&batch.ego_state, false);
        }));
        let map = ms(Box::new(|| {
            let _ = model.encode_map(&batch.map, &batch.map_mask);
        }));
        let route = ms(Box::new(|| {
            let _ = model.encode_route(&batch.route, &batch.route_mask);
        }));
        let (parts, scene) = {
            let _region = region();
            let parts = model.encode(batch, false);
            let scene = model.fuse(&parts, false);
            (parts, scene)
        };
        let fusion = ms(Box::new(|| {
            let _ = model.fuse(&parts, false);
        }));
        let origins = model.anchors(batch);
        let decoder = ms(Box::new(|| {
            let _ = model.decode(&scene, &origins, false);
        }));
        let total = ms(Box::new(|| {
            let _ = model.forward(batch, false);
        }));
        json!({
            "batch_size": batch.size(),
            "agent_encoder_ms": agents,
            "ego_encoder_ms": ego,
            "map_encoder_ms": map,
            "route_encoder_ms": route,
            "fusion_ms": fusion,
            "decoder_ms": decoder,
            "forward_ms": total,
        })
    })
}

/// Samples per second the loader delivers over one pass of a packed split (shuffled, with
/// prefetch), timed without a consumer doing work.
pub fn loader_samples_per_s(
    dir: &std::path::Path,
    split: &str,
    batch_size: usize,
) -> Result<serde_json::Value> {
    let src = crate::data::SplitSource::open(dir, split)?;
    let opts = crate::data::LoaderOptions {
        batch_size,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let mut n = 0i64;
    for b in crate::data::Loader::new(&src, opts) {
        n += b?.size();
    }
    let s = t.elapsed().as_secs_f64();
    Ok(json!({"split": split, "samples": n, "seconds": s, "samples_per_s": n as f64 / s}))
}

pub fn run(cfg: &Config, opts: &BenchOptions) -> Result<serde_json::Value> {
    if opts.threads > 0 {
        tch::set_num_threads(opts.threads as i32);
    }
    let device = opts.device;
    let train_cfg = cfg.train_on(device);
    let precision = train_cfg.precision;
    // Fails here, not inside the timed closures, on a device autocast does not support.
    drop(Autocast::new(precision, device)?);
    let load_before = load_average();
    let n = opts.peak_matmul_size;
    let n16 = bf16_peak_size(device, n);
    let peaks_before = (
        matmul_peak_gflops(device, n, 5, Kind::Float),
        matmul_peak_gflops(device, n16, 5, Kind::BFloat16),
    );

    tch::manual_seed(cfg.train.seed as i64);
    let vs = nn::VarStore::new(device);
    let runs = opts.warmup + opts.steps.max(1);
    let task: Box<dyn BenchableTask> = match opts.task {
        BenchTask::Finetune => Box::new(crate::finetune::FinetuneTask::new(&vs.root(), cfg)),
        BenchTask::Pretrain => Box::new(crate::pretrain::PretrainTask::new(&vs.root(), cfg, runs)),
    };
    let model = task.model();
    // The optimizer and clipping training itself uses (train::AdamW), so the step is real.
    let mut opt = crate::train::AdamW::new(&vs, cfg.train.weight_decay);
    let b = opts.batch_size as i64;
    let batches = bench_batches(cfg, opts, runs)?;
    let batch = batches[0].map_tensors(|t| t.shallow_clone());
    let mut times = StepTimes::default();
    // Training step `i` on the i-th batch (cycled), as the training loop takes it.
    let mut step = |i: usize| -> Result<()> {
        let bt = &batches[i % batches.len()];
        let r = optimizer_step(
            task.as_task(),
            bt,
            &mut opt,
            &train_cfg,
            i,
            cfg.train.lr,
            &mut times,
        )?;
        r.map(|_| ())
            .map_err(|(part, v)| anyhow::anyhow!("step {i}: {part} = {v}"))
    };
    let mut i = 0usize;
    let mut failed = None;
    let (step_times, step_cpu) = time_runs_cpu(device, opts.warmup, opts.steps.max(1), || {
        if let Err(e) = step(i) {
            failed = Some(e);
        }
        i += 1;
    });
    if let Some(e) = failed {
        return Err(e.context("bench training step"));
    }
    let step_s = median(&step_times);
    let profile = match &opts.profile {
        Some(dir) => Some(profile_region(
            dir,
            opts.profile_shapes,
            device,
            PROFILE_STEPS,
            "training steps",
            || {
                step(i)?;
                i += 1;
                Ok(())
            },
        )?),
        None => None,
    };
    // Measured again once the thread pool is warm; the peak is the better of the two (a cold
    // or disturbed first measurement read as low as 55% of the warm one here).
    let peak_fp32 = peaks_before
        .0
        .max(matmul_peak_gflops(device, n, 5, Kind::Float));
    let peak_bf16 = peaks_before
        .1
        .max(matmul_peak_gflops(device, n16, 5, Kind::BFloat16));
    let peak = match precision {
        Precision::Bf16 => peak_bf16,
        _ => peak_fp32,
    };
    let fwd = flops::forward_flops(cfg).total();
    let train_gflops = 3.0 * fwd * b as f64 / step_s / 1e9;

    // With data, the latency of planning its first scene (padding as real scenes have it).
    let one = match &opts.data {
        Some(_) => batch.map_tensors(|t| t.narrow(0, 0, 1)),
        None => Batch::random(&cfg.data, 1, 2, device),
    };
    // From here on the model only plans, as `eval` and `simulate` do: in bf16 its linear
    // weights are stored in bf16 once (the same outputs to the bit).
    if precision == Precision::Bf16 {
        crate::model::store_linear_weights_bf16(&vs);
    }
    let plan = || {
        let _region = Autocast::new(precision, device).ok();
        let _ = model.forward(&one, false);
    };
    let (latency, latency_cpu) =
        tch::no_grad(|| time_runs_cpu(device, 3, opts.latency_runs.max(1), plan));
    let latency_ms = (median(&latency) * 1e3, quantile(&latency, 0.9) * 1e3);
    // At batch 1 the ops are small: this table says which of them a plan's latency is made of.
    let latency_profile = match &opts.profile {
        Some(dir) => Some(tch::no_grad(|| {
            let (shapes, runs) = (opts.profile_shapes, PROFILE_LATENCY_RUNS);
            profile_region(
                &dir.join("latency"),
                shapes,
                device,
                runs,
                "batch-1 plans",
                || {
                    plan();
                    Ok(())
                },
            )
        })?),
        None => None,
    };
    let on = (device, precision);
    let breakdown_1 = stage_breakdown(model, &one, on, opts.latency_runs.max(1));
    let breakdown_b = stage_breakdown(model, &batch, on, opts.steps.max(3));

    let report = json!({
        "config": cfg.name,
        "task": format!("{:?}", opts.task).to_lowercase(),
        "batches": if opts.data.is_some() { "train split" } else { "random" },
        "device": format!("{device:?}"),
        "threads": tch::get_num_threads(),
        "wait_policy": std::env::var("PLANMAE_WAIT_POLICY")
            .or_else(|_| std::env::var("OMP_WAIT_POLICY"))
            .unwrap_or_else(|_| "default".into()),
        "load_average_1m": {"before": load_before, "after": load_average()},
        "model": flops::model_summary(cfg),
        "precision": precision.name(),
        "matmul_peak_gflops": peak,
        "matmul_peak_gflops_fp32": peak_fp32,
        "matmul_peak_gflops_bf16": peak_bf16,
        "matmul_peak_size": opts.peak_matmul_size,
        "matmul_peak_size_bf16": n16,
        "cpu_has_bf16": crate::autocast::cpu_has_bf16(),
        "cpu_bf16_unit": crate::autocast::cpu_bf16_unit(),
        "train": {
            "batch_size": b,
            "steps": step_times.len(),
            "step_ms_median": step_s * 1e3,
            "step_cpu_ms_median": median(&step_cpu) * 1e3,
            "samples_per_s": b as f64 / step_s,
            "achieved_gflops": train_gflops,
            "fraction_of_peak": train_gflops / peak,
            "fraction_of_fp32_peak": train_gflops / peak_fp32,
        },
        "latency_batch1_ms": {
            "median": latency_ms.0,
            "p90": latency_ms.1,
            "cpu_median": median(&latency_cpu) * 1e3,
            "runs": latency.len(),
            "x_fp32_peak_ms_tflops": latency_ms.0 * peak_fp32 / 1e3,
        },
        "forward_breakdown_batch1": breakdown_1,
        "forward_breakdown_train_batch": breakdown_b,
    });
    print!("{}", table(&report));
    let mut report = report;
    if let Some((summary, text)) = profile {
        print!("{text}");
        report["profile"] = summary;
    }
    if let Some((summary, text)) = latency_profile {
        print!("{text}");
        report["profile_latency"] = summary;
    }
    Ok(report)
}

/// `runs` calls of `step` under libtorch's profiler: writes `trace.json` (Chrome trace) and
/// `ops.json` (every op's calls, self and total ms) into `dir`; returns a summary for the
/// report (the top 40 ops) and the top of the table for the terminal.
fn profile_region(
    dir: &std::path::Path,
    shapes: bool,
    device: Device,
    runs: usize,
    what: &str,
    mut step: impl FnMut() -> Result<()>,
) -> Result<(serde_json::Value, String)> {
    use super::profile::{table as op_table, Profiler};
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let trace = dir.join("trace.json");
    let prof = Profiler::start(shapes)?;
    let t = Instant::now();
    for _ in 0..runs {
        step().with_context(|| format!("profiled {what}"))?;
    }
    sync(device);
    let wall_ms = t.elapsed().as_secs_f64() * 1e3;
    let ops = prof.stop(Some(&trace))?;
    let recorded: f64 = ops.iter().map(|o| o.self_ms).sum();
    let all = json!({"runs": runs, "what": what, "wall_ms": wall_ms, "recorded_self_ms": recorded, "ops": ops});
    crate::util::write_json(&dir.join("ops.json"), &all)?;
    let mut text = format!(
        "  profile         {runs} {what}, {wall_ms:.0} ms wall, {recorded:.0} ms in recorded ops (the rest is Rust and allocation); {} and {}\n",
        trace.display(),
        dir.join("ops.json").display()
    );
    text += &op_table(&ops, wall_ms, 25);
    let mut summary = all;
    if let Some(v) = summary["ops"].as_array_mut() {
        v.truncate(40);
    }
    Ok((summary, text))
}

/// A training task `bench` can time, with the model it trains.
trait BenchableTask {
    fn as_task(&self) -> &dyn Task;
    fn model(&self) -> &PlanModel;
}

impl BenchableTask for crate::finetune::FinetuneTask {
    fn as_task(&self) -> &dyn Task {
        self
    }
    fn model(&self) -> &PlanModel {
        &self.model
    }
}

impl BenchableTask for crate::pretrain::PretrainTask {
    fn as_task(&self) -> &dyn Task {
        self
    }
    fn model(&self) -> &PlanModel {
        &self.model
    }
}

/// `runs` batches: the train split's first ones in training order (epoch 0, cycled when the
/// split is smaller), loaded before timing, or random ones.
fn bench_batches(cfg: &Config, opts: &BenchOptions, runs: usize) -> Result<Vec<Batch>> {
    let b = opts.batch_size as i64;
    let Some(dir) = &opts.data else {
        return Ok(vec![Batch::random(&cfg.data, b, 1, opts.device)]);
    };
    let src = SplitSource::open(dir, "train")?;
    src.manifest.check_data(&cfg.data, "the config")?;
    let lopts = LoaderOptions {
        batch_size: opts.batch_size,
        shuffle: true,
        seed: cfg.train.seed,
        drop_last: true,
        ..Default::default()
    };
    let mut out = Vec::with_capacity(runs);
    for bt in Loader::new(&src, lopts).take(runs) {
        out.push(bt?.to_device(opts.device));
    }
    if out.is_empty() {
        anyhow::bail!(
            "{}: the train split has fewer than one batch of {}",
            dir.display(),
            opts.batch_size
        );
    }
    Ok(out)
}

/// The human-readable summary printed by `run`.
pub fn table(r: &serde_json::Value) -> String {
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let m = &r["model"];
    let t = &r["train"];
    let mut s = String::new();
    s += &format!(
        "bench {} on {} in {} ({} threads, wait policy {}, {} step on {} batches, load {} -> {})\n",
        r["config"].as_str().unwrap_or("?"),
        r["device"].as_str().unwrap_or("?"),
        r["precision"].as_str().unwrap_or("?"),
        r["threads"],
        r["wait_policy"].as_str().unwrap_or("?"),
        r["task"].as_str().unwrap_or("?"),
        r["batches"].as_str().unwrap_or("?"),
        r["load_average_1m"]["before"],
        r["load_average_1m"]["after"]
    );
    s += &format!(
        "  model           {:>10} params  {:>8.3} GFLOP fwd/sample  decoder {}\n",
        m["parameters"],
        f(&m["forward_gflops_per_sample"]),
        m["decoder"]
    );
    s += &format!(
        "  matmul peak     {:>10.1} GFLOP/s fp32 ({}^3)  {:.1} GFLOP/s bf16 ({}^3{})\n",
        f(&r["matmul_peak_gflops_fp32"]),
        r["matmul_peak_size"],
        f(&r["matmul_peak_gflops_bf16"]),
        r["matmul_peak_size_bf16"],
        match r["cpu_bf16_unit"].as_str() {
            Some(unit) => format!(", {unit}"),
            None => ", no bf16 units on this CPU".into(),
        }
    );
    s += &format!(
        "  train step      {:>10.1} samples/s  {:>8.1} ms/step ({:.1} CPU ms) (B={})  {:.1} GFLOP/s = {:.1} % of the {} peak ({:.1} % of fp32's)\n",
        f(&t["samples_per_s"]),
        f(&t["step_ms_median"]),
        f(&t["step_cpu_ms_median"]),
        t["batch_size"],
        f(&t["achieved_gflops"]),
        100.0 * f(&t["fraction_of_peak"]),
        r["precision"].as_str().unwrap_or("?"),
        100.0 * f(&t["fraction_of_fp32_peak"])
    );
    let l = &r["latency_batch1_ms"];
    s += &format!(
        "  plan latency    {:>10.2} ms median  {:>8.2} ms p90  {:.2} CPU ms (batch 1, eval)\n",
        f(&l["median"]),
        f(&l["p90"]),
        f(&l["cpu_median"])
    );
    s += "  forward stage   batch 1 ms   train batch ms   analytic GFLOP/sample\n";
    let g = &m["forward_gflops_by_module"];
    for (stage, key) in [
        ("agent_encoder", "agent_encoder_ms"),
        ("ego_encoder", "ego_encoder_ms"),
        ("map_encoder", "map_encoder_ms"),
        ("route_encoder", "route_encoder_ms"),
        ("fusion", "fusion_ms"),
        ("decoder", "decoder_ms"),
    ] {
        s += &format!(
            "    {:<14}{:>10.2}   {:>14.2}   {:>10.3}\n",
            stage,
            f(&r["forward_breakdown_batch1"][key]),
            f(&r["forward_breakdown_train_batch"][key]),
            f(&g[stage])
        );
    }
    s += &format!(
        "    {:<14}{:>10.2}   {:>14.2}   {:>10.3}\n",
        "forward",
        f(&r["forward_breakdown_batch1"]["forward_ms"]),
        f(&r["forward_breakdown_train_batch"]["forward_ms"]),
        f(&m["forward_gflops_per_sample"])
    );
    s
}
