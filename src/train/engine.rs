//! The training loop shared by pretraining and fine-tuning: epochs of seeded batches, AdamW with
//! warm-up + cosine, gradient clipping, `metrics.jsonl`, checkpoints and exact resume.
//!
//! Exact resume rests on three things being functions of the step alone: the batch order
//! (the loader's order depends on (seed, epoch), and `skip_batches` lands mid-epoch), the
//! learning rate (the schedule), and libtorch's RNG (reseeded before every step from the seed
//! and the step). Everything else (weights, moments) is in the checkpoint.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde_json::{json, Map, Value};
use tch::{nn::VarStore, Device, Kind, Tensor};

use super::checkpoint::{self, CheckpointState};
use super::dist::{self, Group};
use super::optim::AdamW;
use super::schedule::Schedule;
use crate::autocast::Autocast;
use crate::config::{Config, TrainConfig};
use crate::data::{Batch, Loader, LoaderOptions, SplitSource};

/// Set by the Ctrl-C handler; the loop checks it after every step.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

pub const METRICS_FILE: &str = "metrics.jsonl";

/// Keys of a metrics row that a loss part may not use.
const RESERVED: [&str; 8] = [
    "kind",
    "step",
    "epoch",
    "lr",
    "loss",
    "grad_norm",
    "samples_per_s",
    "samples",
];

/// Installs the Ctrl-C handler once per process: the first Ctrl-C asks the loop to checkpoint
/// and stop, a second one exits at once (130) for a loop stuck in a long step.
pub fn install_interrupt_handler() -> Result<()> {
    static ONCE: std::sync::OnceLock<std::result::Result<(), String>> = std::sync::OnceLock::new();
    ONCE.get_or_init(|| {
        ctrlc::set_handler(|| {
            if INTERRUPTED.swap(true, Ordering::SeqCst) {
                eprintln!("\nsecond interrupt: exiting without a checkpoint");
                std::process::exit(130);
            }
            eprintln!(
                "\ninterrupt: saving a checkpoint after this step (Ctrl-C again to quit now)"
            );
        })
        .map_err(|e| e.to_string())
    })
    .clone()
    .map_err(|e| anyhow::anyhow!("installing the Ctrl-C handler: {e}"))
}

/// The run stopped on Ctrl-C (or `stop_at_step`) after saving a checkpoint; `planmae` exits 130.
#[derive(Debug, Clone)]
pub struct Interrupted {
    pub step: usize,
    pub checkpoint: PathBuf,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "interrupted after step {}; checkpoint {} (continue with --resume)",
            self.step,
            self.checkpoint.display()
        )
    }
}

impl std::error::Error for Interrupted {}

/// A loss part or the gradient norm was NaN or infinite; nothing was saved for that step.
#[derive(Debug, Clone)]
pub struct NonFinite {
    pub step: usize,
    pub part: String,
    pub value: f64,
    pub last_checkpoint: Option<PathBuf>,
}

impl std::fmt::Display for NonFinite {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "step {}: `{}` is {}; stopped without saving",
            self.step, self.part, self.value
        )?;
        match &self.last_checkpoint {
            Some(p) => write!(f, " (last good checkpoint: {})", p.display()),
            None => write!(f, " (no checkpoint yet)"),
        }
    }
}

impl std::error::Error for NonFinite {}

/// A task's losses for one batch: `total` is what is minimised; `parts` are 0-d tensors logged
/// by name (they may include pieces of `total` or diagnostics that are not part of it).
pub struct Losses {
    pub total: Tensor,
    pub parts: Vec<(String, Tensor)>,
}

impl Losses {
    pub fn new(total: Tensor) -> Losses {
        Losses {
            total,
            parts: Vec::new(),
        }
    }
    pub fn with(mut self, name: &str, value: Tensor) -> Losses {
        self.parts.push((name.to_string(), value));
        self
    }
}

/// What the engine trains: pretraining and fine-tuning are each one `Task` over a model whose
/// variables live in the `VarStore` given to [`train`]. `train` switches dropout and
/// augmentation; `step` is the optimizer step about to be taken (for ratio schedules).
pub trait Task {
    fn losses(&self, batch: &Batch, train: bool, step: usize) -> Result<Losses>;
}

#[derive(Debug, Clone)]
pub struct TrainOptions {
    /// Continue from `checkpoints/latest` (the train config must be unchanged).
    pub resume: bool,
    pub progress: bool,
    /// Progress-bar label.
    pub label: String,
    /// The resolved config, written to `<run>/config.json` and into every checkpoint.
    pub config: Option<Config>,
    /// Behave as if Ctrl-C arrived right after this step (tests, time-boxed runs).
    pub stop_at_step: Option<usize>,
    /// How many of the newest checkpoints survive pruning.
    pub keep_checkpoints: usize,
    /// Install the Ctrl-C handler (the binary: yes; library users may have their own).
    pub handle_ctrlc: bool,
}

impl Default for TrainOptions {
    fn default() -> Self {
        TrainOptions {
            resume: false,
            progress: false,
            label: "training".into(),
            config: None,
            stop_at_step: None,
            keep_checkpoints: 2,
            handle_ctrlc: true,
        }
    }
}

#[derive(Debug, Clone)]
pub struct TrainSummary {
    /// Optimizer steps completed, in total (including those before a resume).
    pub steps: usize,
    pub total_steps: usize,
    pub batches_per_epoch: usize,
    /// Step the run resumed from, if it did.
    pub resumed_from: Option<usize>,
    /// The last step's losses ("loss" first, then the parts).
    pub last_train: Vec<(String, f64)>,
    /// The last validation's averages, when there is a validation split.
    pub last_val: Option<Vec<(String, f64)>>,
    pub checkpoint: Option<PathBuf>,
    pub wall_s: f64,
}

/// Seed libtorch gets before step `step`: SplitMix of (seed, step), so dropout, masking and
/// augmentation in a resumed run draw exactly what the uninterrupted run drew.
pub fn step_seed(seed: u64, step: usize) -> i64 {
    let mut r = crate::util::Rng::new(seed ^ (step as u64).wrapping_mul(0xD1B5_4A32_D192_ED03));
    (r.next_u64() >> 1) as i64
}

fn loader_options(cfg: &TrainConfig, epoch: usize, skip: usize) -> LoaderOptions {
    LoaderOptions {
        batch_size: cfg.batch_size,
        shuffle: true,
        seed: cfg.seed,
        epoch: epoch as u64,
        drop_last: true,
        skip_batches: skip,
        part: dist::part(),
        ..Default::default()
    }
}

/// Stacks the total, the parts and optionally the grad norm into one f64 vector on the device,
/// so checking and logging cost a single synchronisation.
fn scalars(losses: &Losses, extra: Option<&Tensor>) -> Result<(Vec<String>, Tensor)> {
    let mut names = vec!["loss".to_string()];
    let mut ts = vec![&losses.total];
    for (n, t) in &losses.parts {
        if RESERVED.contains(&n.as_str()) || names.contains(n) {
            bail!("loss part name `{n}` is reserved or repeated");
        }
        names.push(n.clone());
        ts.push(t);
    }
    let mut flat = Vec::with_capacity(ts.len() + 1);
    for (n, t) in names.iter().zip(&ts) {
        if t.numel() != 1 {
            bail!(
                "loss `{n}` has shape {:?}; losses must be scalars",
                t.size()
            );
        }
        flat.push(t.detach().to_kind(Kind::Double).reshape([1]));
    }
    if let Some(g) = extra {
        names.push("grad_norm".into());
        flat.push(
            g.detach()
                .to_kind(Kind::Double)
                .to_device(flat[0].device())
                .reshape([1]),
        );
    }
    Ok((names, Tensor::cat(&flat, 0)))
}

fn to_vec(t: &Tensor) -> Result<Vec<f64>> {
    Ok(Vec::<f64>::try_from(&t.to_device(Device::Cpu))?)
}

/// Averages a task's losses over a whole split (per-sample weighting), with gradients off, the
/// task in eval mode, in `cfg.precision`, and a fixed RNG seed so epochs are comparable.
pub fn evaluate<T: Task + ?Sized>(
    task: &T,
    src: &SplitSource,
    cfg: &TrainConfig,
    step: usize,
    device: Device,
) -> Result<(Vec<(String, f64)>, usize)> {
    let (batch_size, seed) = (cfg.batch_size, cfg.seed);
    let opts = LoaderOptions {
        batch_size,
        shuffle: false,
        drop_last: false,
        seed,
        ..Default::default()
    };
    tch::manual_seed(step_seed(seed ^ 0x5EED_7A11, 0));
    let group = dist::group();
    let (rank, world) = dist::part();
    tch::no_grad(|| {
        let mut names: Option<Vec<String>> = None;
        let mut sum: Option<Tensor> = None;
        let mut n = 0usize;
        let mut add = |b: Batch, weight: usize| -> Result<()> {
            let losses = Autocast::run(cfg.precision, device, || task.losses(&b, false, step))?
                .context("validation")?;
            let (nm, v) = scalars(&losses, None)?;
            match &names {
                None => names = Some(nm),
                Some(prev) if *prev != nm => {
                    bail!("validation loss parts changed between batches: {prev:?} vs {nm:?}")
                }
                _ => {}
            }
            let v = v * weight as f64;
            sum = Some(match sum.take() {
                None => v,
                Some(s) => s + v,
            });
            Ok(())
        };
        // Data-parallel: rank r takes batches r, r + world, ..., each with its own seed; a
        // rank left without one weighs the first batch by 0 (it still learns the loss names).
        let mut first = None;
        for (k, b) in Loader::new(src, opts).enumerate() {
            if k % world != rank {
                if k == 0 {
                    first = Some(b);
                }
                continue;
            }
            if group.is_some() {
                tch::manual_seed(step_seed(seed ^ 0x5EED_7A11, k));
            }
            let b = b.context("validation batch")?.to_device(device);
            let bs = b.size() as usize;
            add(b, bs)?;
            n += bs;
        }
        if let (Some(b), 0) = (first, n) {
            add(b.context("validation batch")?.to_device(device), 0)?;
        }
        if let Some(g) = group {
            return reduce_validation(g, names, sum, n);
        }
        let (Some(names), Some(sum)) = (names, sum) else {
            bail!("the validation split is empty")
        };
        let vals = to_vec(&(sum / n as f64))?;
        Ok((names.into_iter().zip(vals).collect(), n))
    })
}

/// The per-sample average of every rank's validation sums (`n` samples here).
fn reduce_validation(
    g: &Group,
    names: Option<Vec<String>>,
    sum: Option<Tensor>,
    n: usize,
) -> Result<(Vec<(String, f64)>, usize)> {
    let (Some(names), Some(sum)) = (names, sum) else {
        // Every rank takes part in the same collectives before failing alike.
        let missing = Tensor::from_slice(&[1.0f64]);
        g.all_reduce_sum(&missing)?;
        bail!("the validation split is empty")
    };
    let missing = Tensor::from_slice(&[0.0f64]);
    g.all_reduce_sum(&missing)?;
    if to_vec(&missing)?[0] > 0.0 {
        bail!("the validation split is empty");
    }
    let local = sum.to_device(Device::Cpu).to_kind(Kind::Double);
    let all = Tensor::cat(&[local, Tensor::from_slice(&[n as f64])], 0);
    g.all_reduce_sum(&all)?;
    let v = to_vec(&all)?;
    let total = v[v.len() - 1];
    let vals = v[..v.len() - 1].iter().map(|x| x / total);
    Ok((names.into_iter().zip(vals).collect(), total as usize))
}

/// Keeps the rows of `metrics.jsonl` up to `step`: rows an interrupted run logged after its
/// last checkpoint are redone by the resumed run.
fn truncate_metrics(path: &Path, step: usize) -> Result<()> {
    if !path.exists() {
        return Ok(());
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut keep = String::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let v: Value = match serde_json::from_str(line) {
            Ok(v) => v,
            Err(_) => continue, // a torn last line from a crash
        };
        if v.get("step")
            .and_then(Value::as_u64)
            .is_some_and(|s| s as usize <= step)
        {
            keep.push_str(line);
            keep.push('\n');
        }
    }
    crate::util::write_atomic(path, keep.as_bytes())
}

/// The metrics file, or nothing on a data-parallel rank other than 0 (rank 0 writes alone).
struct Metrics(Option<std::fs::File>);

impl Metrics {
    /// Appends to the metrics file (created empty or truncated by [`start_position`]).
    fn open(path: &Path) -> Result<Metrics> {
        Ok(Metrics(Some(
            std::fs::OpenOptions::new()
                .append(true)
                .create(true)
                .open(path)
                .with_context(|| format!("opening {}", path.display()))?,
        )))
    }

    fn write(&mut self, row: &Value) -> Result<()> {
        let Some(f) = &mut self.0 else {
            return Ok(());
        };
        let mut s = serde_json::to_string(row)?;
        s.push('\n');
        f.write_all(s.as_bytes())?;
        f.flush()?;
        Ok(())
    }
}

fn row(kind: &str, step: usize, epoch: usize, named: &[(String, f64)]) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("kind".into(), json!(kind));
    m.insert("step".into(), json!(step));
    m.insert("epoch".into(), json!(epoch));
    for (k, v) in named {
        m.insert(k.clone(), json!(v));
    }
    m
}

fn describe(named: &[(String, f64)]) -> String {
    named
        .iter()
        .map(|(k, v)| format!("{k} {v:.4}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Where a run starts (or continues) in the loop.
struct Start {
    step: usize,
    epoch: usize,
    bi: usize,
    resumed_from: Option<usize>,
    last_ckpt: Option<PathBuf>,
}

/// With `--resume`, the latest checkpoint of `run_dir` (weights and optimizer state loaded, the
/// metrics cut back to its step), which must have the same train config and batches per epoch;
/// otherwise step 0 in a directory that holds no run yet, with an empty metrics file.
fn start_position(
    run_dir: &Path,
    vs: &VarStore,
    opt: &mut AdamW,
    cfg: &TrainConfig,
    opts: &TrainOptions,
    bpe: usize,
    metrics_path: &Path,
) -> Result<Start> {
    if opts.resume {
        let ck = checkpoint::latest(run_dir)?.with_context(|| {
            format!(
                "--resume: no checkpoint in {}",
                checkpoint::dir(run_dir).display()
            )
        })?;
        let st = checkpoint::read_state(&ck)?;
        check_resumable(&st, cfg)?;
        if st.batches_per_epoch != bpe {
            bail!(
                "--resume: the training split gives {bpe} batches per epoch, the checkpoint {}",
                st.batches_per_epoch
            );
        }
        checkpoint::load_weights(vs, &ck, true)?;
        opt.load(&ck.join(checkpoint::OPTIM_FILE))?;
        if dist::part().0 == 0 {
            truncate_metrics(metrics_path, st.step)?;
        }
        Ok(Start {
            step: st.step,
            epoch: st.epoch,
            bi: st.batch_in_epoch,
            resumed_from: Some(st.step),
            last_ckpt: Some(ck),
        })
    } else {
        if let Some(ck) = checkpoint::latest(run_dir)? {
            bail!(
                "{} already holds a run (checkpoint {}); resume it or pick another directory",
                run_dir.display(),
                ck.display()
            );
        }
        if dist::part().0 == 0 {
            std::fs::write(metrics_path, b"")
                .with_context(|| format!("creating {}", metrics_path.display()))?;
        }
        Ok(Start {
            step: 0,
            epoch: 0,
            bi: 0,
            resumed_from: None,
            last_ckpt: None,
        })
    }
}

/// Whether a checkpoint's run continues with `cfg`: the same train config (`dist_timeout_s`
/// and `dist_backend` aside), or, for a checkpoint of another number of ranks, the same one up to the per-rank
/// batch (the global batch `batch_size x ranks` unchanged) and the threads.
fn check_resumable(st: &CheckpointState, cfg: &TrainConfig) -> Result<()> {
    let world = dist::part().1;
    let norm = |c: &TrainConfig, w: usize| TrainConfig {
        dist_timeout_s: 0.0,
        dist_backend: Default::default(),
        batch_size: c.batch_size * w,
        threads: if st.world_size == world { c.threads } else { 0 },
        // Checkpoints written before the loop got a resolved precision say `auto`: they resume
        // in what `auto` means for their model here.
        precision: match c.precision {
            crate::config::Precision::Auto => cfg.precision,
            p => p,
        },
        ..c.clone()
    };
    if norm(&st.train, st.world_size) != norm(cfg, world) {
        let ranks = if st.world_size == world {
            String::new()
        } else {
            format!(
                "; it ran on {} ranks, this run has {world}: keep train.batch_size x ranks = {}",
                st.world_size,
                st.train.batch_size * st.world_size
            )
        };
        bail!(
            "--resume: the train config differs from the checkpoint's ({}){ranks}; an exact resume needs the same one",
            serde_json::to_string(&st.train)?
        );
    }
    Ok(())
}

/// The losses and gradient norm of one step, by name.
type StepScalars = (Vec<String>, Tensor);

/// Where the wall time of the steps since the last log row went, in seconds: waiting for the
/// batch, the task's forward and loss, backward, the optimiser (clipping, the finiteness check
/// and the update), and everything else (logging, validation, checkpoints). Logged as
/// milliseconds a step in every `train` row of metrics.jsonl, so a slow run says why.
#[derive(Debug, Default, Clone, Copy)]
pub struct StepTimes {
    pub data: f64,
    pub forward: f64,
    pub backward: f64,
    pub optim: f64,
    pub other: f64,
    /// Data-parallel: the gradient all-reduce, part of `optim`.
    pub allreduce: f64,
}

impl StepTimes {
    fn total(&self) -> f64 {
        self.data + self.forward + self.backward + self.optim + self.other
    }
}

/// One optimizer step on `batch` at learning rate `lr`, libtorch's RNG seeded for `step`.
/// Returns the step's scalars, or, without stepping, the first part that is NaN or infinite.
pub fn optimizer_step<T: Task + ?Sized>(
    task: &T,
    batch: &Batch,
    opt: &mut AdamW,
    cfg: &TrainConfig,
    step: usize,
    lr: f64,
    times: &mut StepTimes,
) -> Result<std::result::Result<StepScalars, (String, f64)>> {
    let r = step_on(task, batch, opt, cfg, (step, lr), times, None)?;
    Ok(r.map(|(s, _)| s))
}

/// [`optimizer_step`]; with a process group, the gradients and the step's scalars are
/// averaged over the ranks after backward and before clipping, and whether any rank was
/// interrupted comes back with them (the ranks stop together).
fn step_on<T: Task + ?Sized>(
    task: &T,
    batch: &Batch,
    opt: &mut AdamW,
    cfg: &TrainConfig,
    (step, lr): (usize, f64),
    times: &mut StepTimes,
    group: Option<&Group>,
) -> Result<std::result::Result<(StepScalars, bool), (String, f64)>> {
    let t = Instant::now();
    tch::manual_seed(step_seed(cfg.seed, step));
    opt.zero_grad();
    // Mixed precision covers the forward and the loss only; backward replays its dtypes.
    let losses = {
        let _autocast = Autocast::new(cfg.precision, batch.ego_state.device())?;
        dist::in_step(|| task.losses(batch, true, step))
            .with_context(|| format!("step {}", step + 1))?
    };
    let t_fwd = Instant::now();
    times.forward += (t_fwd - t).as_secs_f64();
    losses.total.backward();
    let t_bwd = Instant::now();
    times.backward += (t_bwd - t_fwd).as_secs_f64();
    let allreduce = std::cell::Cell::new(0.0);
    let _optim = OnDrop(|| {
        times.optim += t_bwd.elapsed().as_secs_f64();
        times.allreduce += allreduce.get();
    });
    let (names, vals, interrupted) = match group {
        None => {
            let gnorm = opt.clip_grad_norm(cfg.grad_clip)?;
            let (names, vals) = scalars(&losses, Some(&gnorm))?;
            (names, vals, false)
        }
        Some(g) => {
            let (mut names, vals) = scalars(&losses, None)?;
            let flag = INTERRUPTED.load(Ordering::SeqCst) as u8 as f64;
            let flag = Tensor::from_slice(&[flag]).to_device(vals.device());
            let extra = Tensor::cat(&[vals, flag], 0);
            let t_ar = Instant::now();
            let avg = g
                .average_gradients(&opt.params(), &extra)
                .with_context(|| format!("step {}", step + 1))?;
            allreduce.set(t_ar.elapsed().as_secs_f64());
            let k = names.len() as i64;
            let interrupted = to_vec(&avg.narrow(0, k, 1))?[0] > 0.0;
            let gnorm = opt.clip_grad_norm(cfg.grad_clip)?;
            names.push("grad_norm".into());
            let g = gnorm
                .detach()
                .to_kind(Kind::Double)
                .to_device(avg.device())
                .reshape([1]);
            (
                names,
                Tensor::cat(&[avg.narrow(0, 0, k), g], 0),
                interrupted,
            )
        }
    };
    drop(losses);
    let finite = vals.isfinite().all().int64_value(&[]) != 0;
    if !finite {
        let v = to_vec(&vals)?;
        let bad = names
            .iter()
            .zip(&v)
            .find(|(_, x)| !x.is_finite())
            .map(|(n, x)| (n.clone(), *x))
            .unwrap();
        return Ok(Err(bad));
    }
    opt.step(lr)?;
    Ok(Ok(((names, vals), interrupted)))
}

/// Threads, the Ctrl-C handler, the run directory; the batches per epoch and the schedule,
/// refusing a split without one batch and a run without steps.
fn prepare(
    run_dir: &Path,
    train_src: &SplitSource,
    cfg: &TrainConfig,
    opts: &TrainOptions,
) -> Result<(usize, Schedule)> {
    if cfg.threads > 0 {
        tch::set_num_threads(cfg.threads as i32);
    }
    eprintln!("libtorch threads: {}", tch::get_num_threads());
    if opts.handle_ctrlc {
        if let Err(e) = install_interrupt_handler() {
            eprintln!("warning: {e:#}; Ctrl-C will not checkpoint");
        }
    }
    INTERRUPTED.store(false, Ordering::SeqCst);
    std::fs::create_dir_all(run_dir).with_context(|| format!("creating {}", run_dir.display()))?;
    let bpe = train_src.num_batches(&loader_options(cfg, 0, 0));
    if bpe == 0 {
        bail!(
            "the training split has {} samples, fewer than one batch of {}",
            train_src.num_samples(),
            cfg.batch_size * dist::part().1
        );
    }
    let schedule = Schedule::new(cfg, bpe);
    if schedule.total_steps == 0 {
        bail!("nothing to train: train.epochs and train.max_steps are both 0");
    }
    Ok((bpe, schedule))
}

/// Runs a closure when dropped: times a scope however it is left.
struct OnDrop<F: FnMut()>(F);

impl<F: FnMut()> Drop for OnDrop<F> {
    fn drop(&mut self) {
        (self.0)()
    }
}

/// A `train` row of metrics.jsonl: losses, learning rate, samples per second of wall time over
/// the steps since the last row (validation and checkpoints included), and where that time
/// went in milliseconds a step (`ms_data`, `ms_forward`, `ms_backward`, `ms_optim`, `ms_other`).
fn train_row(
    (step, epoch): (usize, usize),
    named: &[(String, f64)],
    lr: f64,
    sps: f64,
    (times, steps): (&StepTimes, usize),
) -> Value {
    let mut r = row("train", step, epoch, named);
    r.insert("lr".into(), json!(lr));
    r.insert("samples_per_s".into(), json!(sps));
    let per = |x: f64| json!(1e3 * x / steps.max(1) as f64);
    r.insert("ms_data".into(), per(times.data));
    r.insert("ms_forward".into(), per(times.forward));
    r.insert("ms_backward".into(), per(times.backward));
    r.insert("ms_optim".into(), per(times.optim));
    r.insert("ms_other".into(), per(times.other));
    Value::Object(r)
}

/// A `val` row of metrics.jsonl.
fn val_row(step: usize, epoch: usize, named: &[(String, f64)], src: Option<&SplitSource>) -> Value {
    let mut r = row("val", step, epoch, named);
    r.insert(
        "samples".into(),
        json!(src.map(|s| s.num_samples()).unwrap_or(0)),
    );
    Value::Object(r)
}

/// After [`start_position`]: removes what a crashed save left, writes the run's config and opens
/// the metrics for appending.
fn open_run(run_dir: &Path, opts: &TrainOptions, metrics_path: &Path) -> Result<Metrics> {
    checkpoint::clean_temp(run_dir)?;
    if let Some(c) = &opts.config {
        c.save(&run_dir.join("config.json"))?;
    }
    Metrics::open(metrics_path)
}

/// What a checkpoint at loop position (`step`, `epoch`, batch `bi`) records.
fn state_at(
    cfg: &TrainConfig,
    config: &Option<Config>,
    (bpe, total): (usize, usize),
    (step, epoch, bi): (usize, usize, usize),
) -> CheckpointState {
    CheckpointState {
        step,
        epoch,
        batch_in_epoch: bi,
        batches_per_epoch: bpe,
        total_steps: total,
        seed: cfg.seed,
        rng_seed: step_seed(cfg.seed, step),
        train: cfg.clone(),
        config: config.clone(),
        world_size: dist::part().1,
    }
}

/// The steps since the last `train` row: when and at which step it opened, and where its time
/// went so far.
struct Window {
    start: Instant,
    step: usize,
    times: StepTimes,
}

impl Window {
    fn new(step: usize) -> Self {
        Self {
            start: Instant::now(),
            step,
            times: StepTimes::default(),
        }
    }

    /// Closes the window at `step` and opens the next: samples per second of wall time, the
    /// time split (the rest of the wall time as `other`) and the number of steps.
    fn close(&mut self, step: usize, batch_size: usize) -> (f64, StepTimes, usize) {
        let elapsed = self.start.elapsed().as_secs_f64().max(1e-9);
        let steps = step - self.step;
        let mut t = self.times;
        t.other += (elapsed - t.total()).max(0.0);
        *self = Window::new(step);
        ((steps * batch_size) as f64 / elapsed, t, steps)
    }
}

/// Whether validation is due after `step` (`train.val_every`, or each epoch end when 0).
fn val_due(cfg: &TrainConfig, step: usize, epoch_end: bool) -> bool {
    match cfg.val_every {
        0 => epoch_end,
        n => step.is_multiple_of(n),
    }
}

/// The full batches of `train.batch_size` an epoch of `src` gives; none is an error, whose
/// message ends with `hint`.
pub fn full_batches(src: &SplitSource, cfg: &TrainConfig, hint: &str) -> Result<usize> {
    let bpe = src.num_batches(&LoaderOptions {
        batch_size: cfg.batch_size,
        drop_last: true,
        part: dist::part(),
        ..Default::default()
    });
    if bpe == 0 {
        bail!(
            "the train split has {} samples, fewer than one batch of {}{hint}",
            src.num_samples(),
            cfg.batch_size * dist::part().1
        );
    }
    Ok(bpe)
}

/// Trains `task` on `train_src` into `run_dir` (see the module docs). Validation, when
/// `val_src` is given, runs at every epoch end (every `train.val_every` steps when that is set)
/// and once more at the end of a run that stops between. Errors: [`Interrupted`] after a Ctrl-C checkpoint, [`NonFinite`] on a NaN/inf.
pub fn train<T: Task + ?Sized>(
    run_dir: &Path,
    vs: &VarStore,
    task: &T,
    train_src: &SplitSource,
    val_src: Option<&SplitSource>,
    cfg: &TrainConfig,
    opts: &TrainOptions,
) -> Result<TrainSummary> {
    let t0 = Instant::now();
    let device = vs.device();
    let group = dist::group();
    let (rank0, world) = (dist::part().0 == 0, dist::part().1);
    let (bpe, schedule) = prepare(run_dir, train_src, cfg, opts)?;
    let total = schedule.total_steps;
    let mut opt = AdamW::new(vs, cfg.weight_decay);
    let metrics_path = run_dir.join(METRICS_FILE);
    let Start {
        mut step,
        mut epoch,
        mut bi,
        resumed_from,
        mut last_ckpt,
    } = start_position(run_dir, vs, &mut opt, cfg, opts, bpe, &metrics_path)?;
    let mut metrics = match rank0 {
        true => open_run(run_dir, opts, &metrics_path)?,
        false => Metrics(None),
    };
    if let Some(g) = group {
        join_weights(g, vs)?;
    }
    let bar = crate::progress::bar(total as u64, &opts.label, "steps", opts.progress && rank0);
    bar.set_position(step as u64);
    bar.reset_eta();
    let mut window = Window::new(step);
    let mut last_train = Vec::new();
    let mut last_val = None;
    let mut val_msg = String::new();
    'epochs: while step < total {
        let loader = Loader::new(train_src, loader_options(cfg, epoch, bi));
        let mut t_wait = Instant::now();
        for batch in loader {
            let batch = batch
                .with_context(|| format!("loading batch {bi} of epoch {epoch}"))?
                .to_device(device);
            window.times.data += t_wait.elapsed().as_secs_f64();
            let lr = schedule.at(step);
            let stepped = step_on(
                task,
                &batch,
                &mut opt,
                cfg,
                (step, lr),
                &mut window.times,
                group,
            )?;
            let ((names, vals), any_interrupt) = stepped.map_err(|(part, value)| {
                bar.abandon();
                let last_checkpoint = last_ckpt.clone();
                anyhow::Error::from(NonFinite {
                    step: step + 1,
                    part,
                    value,
                    last_checkpoint,
                })
            })?;
            step += 1;
            bi += 1;
            bar.set_position(step as u64);
            if (cfg.log_every > 0 && step % cfg.log_every == 0) || step == total {
                let named: Vec<(String, f64)> = names.iter().cloned().zip(to_vec(&vals)?).collect();
                let (sps, times, steps) = window.close(step, cfg.batch_size * world);
                let mut r = train_row((step, epoch), &named, lr, sps, (&times, steps));
                if let (Some(_), Value::Object(m)) = (group, &mut r) {
                    m.insert(
                        "ms_allreduce".into(),
                        json!(1e3 * times.allreduce / steps.max(1) as f64),
                    );
                }
                metrics.write(&r)?;
                bar.set_message(format!(
                    "{} lr {lr:.2e} {sps:.0} samples/s{val_msg}",
                    describe(&named)
                ));
                last_train = named;
            }
            let epoch_end = bi == bpe;
            let done = step >= total;
            if val_due(cfg, step, epoch_end) || (done && val_src.is_some()) {
                if let Some((v, _)) = val_src
                    .map(|v| evaluate(task, v, cfg, step, device))
                    .transpose()?
                {
                    metrics.write(&val_row(step, epoch, &v, val_src))?;
                    val_msg = format!(" | val {}", describe(&v));
                    last_val = Some(v);
                }
            }
            if epoch_end {
                epoch += 1;
                bi = 0;
            }
            // Ranks stop together: on the flag they all-reduced (the local one may be newer).
            let interrupted = match group {
                None => INTERRUPTED.load(Ordering::SeqCst),
                Some(_) => any_interrupt,
            } || opts.stop_at_step == Some(step);
            if done || interrupted || (cfg.checkpoint_every > 0 && step % cfg.checkpoint_every == 0)
            {
                let state = state_at(cfg, &opts.config, (bpe, total), (step, epoch, bi));
                last_ckpt = Some(save_checkpoint(run_dir, vs, &opt, &state, opts, rank0)?);
            }
            dist::fault_hook(step);
            t_wait = Instant::now();
            if interrupted {
                bar.abandon();
                return Err(Interrupted {
                    step,
                    checkpoint: last_ckpt.unwrap(),
                }
                .into());
            }
            if done {
                break 'epochs;
            }
            if epoch_end {
                continue 'epochs;
            }
        }
        bail!("epoch {epoch} ended after {bi} of {bpe} batches");
    }
    bar.finish();
    if let Some(g) = group {
        // Rank 0's last checkpoint is complete when any rank reports the run finished.
        g.barrier()?;
    }
    Ok(TrainSummary {
        steps: step,
        total_steps: total,
        batches_per_epoch: bpe,
        resumed_from,
        last_train,
        last_val,
        checkpoint: last_ckpt,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}

/// Data-parallel start: every rank has read its start (so rank 0 may write again), and every
/// weight becomes rank 0's (a fresh run's initialisations agree anyway: same seed).
fn join_weights(g: &Group, vs: &VarStore) -> Result<()> {
    g.barrier()?;
    let mut vars: Vec<(String, Tensor)> = vs.variables().into_iter().collect();
    vars.sort_by(|a, b| a.0.cmp(&b.0));
    let vars: Vec<Tensor> = vars.into_iter().map(|(_, t)| t).collect();
    g.broadcast_vars(&vars)
}

/// Rank 0 writes the checkpoint; the other ranks only name it.
fn save_checkpoint(
    run_dir: &Path,
    vs: &VarStore,
    opt: &AdamW,
    state: &CheckpointState,
    opts: &TrainOptions,
    rank0: bool,
) -> Result<PathBuf> {
    if rank0 {
        checkpoint::save(run_dir, vs, opt, state, opts.keep_checkpoints)
    } else {
        Ok(checkpoint::path_for(run_dir, state.step))
    }
}
