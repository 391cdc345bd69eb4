//! Data-parallel training over Gloo on localhost (the binary, 2 ranks of 1 libtorch thread
//! each): 2 x batch 16 follows 1 x batch 32 step for step in pretraining and fine-tuning; a
//! killed rank makes the other exit naming it, and the job resumes to the uninterrupted
//! result, on 2 ranks or on 1.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::*;

const STEPS: usize = 20;

/// 80 one-window junction scenes (each ego at its own speed) packed with test-tiny: about 64
/// train and 16 val samples by the hashed split.
fn packed(out: &Path) {
    let input = tempfile::tempdir().unwrap();
    write_speed_scenes(input.path(), 80, 21, |i| 3.0 + 0.15 * i as f64, |_| None);
    pack_json(&tiny_config(), input.path(), out);
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// `planmae pretrain` on `data` into `out` with the test's recipe and `batch` per rank.
fn pretrain(data: &Path, out: &Path, batch: usize, extra: &[&str]) -> Command {
    stage("pretrain", data, out, batch, extra)
}

/// `planmae STAGE` (pretrain or finetune) as [`pretrain`] says.
fn stage(name: &str, data: &Path, out: &Path, batch: usize, extra: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_planmae"));
    c.current_dir(root())
        .env("OMP_NUM_THREADS", "1")
        .env_remove("WORLD_SIZE")
        .env_remove("SLURM_NTASKS")
        .args(["--quiet", "--threads", "1", name, "--config"])
        .arg(root().join("configs/test-tiny.json"))
        .arg("--data")
        .arg(data)
        .arg("--out")
        .arg(out);
    for s in [
        format!("train.batch_size={batch}"),
        format!("train.max_steps={STEPS}"),
        "train.log_every=1".into(),
        "train.checkpoint_every=5".into(),
        "train.val_every=10".into(),
        "train.warmup_steps=3".into(),
        "train.lr=0.003".into(),
        "train.threads=1".into(),
        "train.dist_timeout_s=20".into(),
    ] {
        c.arg("--set").arg(s);
    }
    c.args(extra);
    c
}

/// Starts rank `rank` of 2 (torchrun's variables) of `cmd`.
fn rank(mut cmd: Command, rank: usize, port: u16) -> Child {
    cmd.env("WORLD_SIZE", "2")
        .env("RANK", rank.to_string())
        .env("LOCAL_RANK", rank.to_string())
        .env("MASTER_ADDR", "127.0.0.1")
        .env("MASTER_PORT", port.to_string())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn ok(o: Output, what: &str) -> Output {
    assert!(
        o.status.success(),
        "{what}: {:?}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// Runs 2 ranks of `make()` to the end; both must succeed.
fn two_ranks(make: impl Fn() -> Command, what: &str) {
    let port = free_port();
    let kids: Vec<Child> = (0..2).map(|r| rank(make(), r, port)).collect();
    for (r, k) in kids.into_iter().enumerate() {
        ok(k.wait_with_output().unwrap(), &format!("{what} rank {r}"));
    }
}

/// Train rows of metrics.jsonl: step -> (loss, grad_norm).
fn train_rows(run: &Path) -> BTreeMap<u64, (f64, f64)> {
    std::fs::read_to_string(run.join("metrics.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
        .filter(|v| v["kind"] == "train")
        .map(|v| {
            let step = v["step"].as_u64().unwrap();
            (
                step,
                (
                    v["loss"].as_f64().unwrap(),
                    v["grad_norm"].as_f64().unwrap(),
                ),
            )
        })
        .collect()
}

fn final_weights(run: &Path) -> Vec<(String, tch::Tensor)> {
    let latest = std::fs::read_to_string(run.join("checkpoints/latest")).unwrap();
    let f: PathBuf = run
        .join("checkpoints")
        .join(latest.trim())
        .join("model.safetensors");
    let mut v = tch::Tensor::read_safetensors(&f).unwrap();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-12)
}

/// Losses and grad norms within 1e-5 relative at every step, weights within 1e-5 of the
/// largest magnitude of their tensor.
fn assert_same_run(a: &Path, b: &Path, what: &str) {
    assert_close_runs(a, b, what, STEPS);
    assert_same_weights(a, b, what);
}

/// [`assert_same_run`] for runs of `steps` steps.
fn assert_close_runs(a: &Path, b: &Path, what: &str, steps: usize) {
    let tol = 1e-5;
    let (ra, rb) = (train_rows(a), train_rows(b));
    assert_eq!(ra.len(), steps, "{what}: {} train rows", ra.len());
    assert_eq!(
        ra.keys().collect::<Vec<_>>(),
        rb.keys().collect::<Vec<_>>(),
        "{what}"
    );
    for (s, (la, ga)) in &ra {
        let (lb, gb) = rb[s];
        assert!(close(*la, lb, tol), "{what}: step {s} loss {la} vs {lb}");
        assert!(
            close(*ga, gb, tol),
            "{what}: step {s} grad norm {ga} vs {gb}"
        );
    }
}

/// Final weights within 1e-5 of the largest magnitude of their tensor.
fn assert_same_weights(a: &Path, b: &Path, what: &str) {
    let (wa, wb) = (final_weights(a), final_weights(b));
    assert_eq!(wa.len(), wb.len(), "{what}");
    for ((na, ta), (nb, tb)) in wa.iter().zip(&wb) {
        assert_eq!(na, nb);
        let scale = ta.abs().max().double_value(&[]).max(1e-3);
        let diff = (ta - tb).abs().max().double_value(&[]);
        assert!(
            diff <= 1e-5 * scale,
            "{what}: {na} differs by {diff} (scale {scale})"
        );
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), dest).unwrap();
        }
    }
}

#[test]
fn two_ranks_equal_one_process_and_survive_a_lost_rank() {
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let runs = tempfile::tempdir().unwrap();
    let (single, dual) = (runs.path().join("single"), runs.path().join("dual"));
    ok(
        pretrain(data.path(), &single, 32, &[]).output().unwrap(),
        "1 x 32",
    );
    two_ranks(|| pretrain(data.path(), &dual, 16, &[]), "2 x 16");
    assert_same_run(&single, &dual, "2 ranks x 16 vs 1 x 32");
    // Rank 0 alone wrote the metrics (one row per step, one validation row per 10 steps).
    let text = std::fs::read_to_string(dual.join("metrics.jsonl")).unwrap();
    let vals = text
        .lines()
        .filter(|l| l.contains("\"kind\":\"val\""))
        .count();
    assert_eq!((text.lines().count(), vals), (STEPS + 2, 2), "{text}");
    assert!(text.contains("ms_allreduce"));

    // Rank 1 dies (SIGKILL) after step 12; rank 0 exits in time, naming it.
    let killed = runs.path().join("killed");
    let port = free_port();
    let kill = || {
        let mut c = pretrain(data.path(), &killed, 16, &[]);
        c.env("PLANMAE_TEST_KILL", "1:12");
        c
    };
    let t = Instant::now();
    let kids: Vec<Child> = (0..2).map(|r| rank(kill(), r, port)).collect();
    let outs: Vec<Output> = kids
        .into_iter()
        .map(|k| k.wait_with_output().unwrap())
        .collect();
    let took = t.elapsed();
    let err0 = String::from_utf8_lossy(&outs[0].stderr);
    assert!(
        !outs[0].status.success() && !outs[1].status.success(),
        "{err0}"
    );
    assert!(err0.contains("lost rank 1"), "{err0}");
    assert!(took < Duration::from_secs(20 + 10), "took {took:?}");
    let latest = std::fs::read_to_string(killed.join("checkpoints/latest")).unwrap();
    assert_eq!(latest.trim(), "step-00000010");
    let on_one = runs.path().join("resumed-on-one");
    copy_dir(&killed, &on_one);

    // Restarting the job resumes it to the uninterrupted result, on 2 ranks or on 1 (batch 32).
    two_ranks(
        || pretrain(data.path(), &killed, 16, &["--resume"]),
        "resume",
    );
    assert_same_run(&dual, &killed, "resumed 2-rank run");
    let o = pretrain(data.path(), &on_one, 32, &["--resume"])
        .output()
        .unwrap();
    ok(o, "resume on 1 process");
    assert_same_run(&single, &on_one, "2-rank checkpoint resumed on 1 process");
}

/// Fine-tuning too (PlanTF state dropout 0.75 and state perturbation 0.5 on, as test-tiny has
/// them): losses and grad norms of 2 x 16 follow 1 x 32 for 6 steps (to 1e-7 and 2e-6 there).
/// Longer, the winner-takes-all loss turns float rounding into a different best mode for some
/// sample (from step 7 on since the decoder computes the real actors' rows only, after step 10
/// before: loss 9e-6 and grad norm 4e-5 apart, then growing), between two one-process runs
/// with 1 and 2 threads as well; and AdamW's
/// update of a parameter with a near-zero gradient (a score-head bias) differs by ~3e-4 of its
/// tensor's scale after 10 steps, so weights are compared in pretraining only.
#[test]
fn two_ranks_finetune_like_one_process() {
    let data = tempfile::tempdir().unwrap();
    packed(data.path());
    let runs = tempfile::tempdir().unwrap();
    let (single, dual) = (runs.path().join("single"), runs.path().join("dual"));
    let cfg = tiny_config();
    assert!(cfg.model.state_dropout > 0.0 && cfg.finetune.perturb_prob > 0.0);
    let six = ["--set", "train.max_steps=6"];
    let one = stage("finetune", data.path(), &single, 32, &six).output();
    ok(one.unwrap(), "1 x 32");
    two_ranks(|| stage("finetune", data.path(), &dual, 16, &six), "2 x 16");
    assert_close_runs(&single, &dual, "fine-tune, 2 ranks x 16 vs 1 x 32", 6);
}

/// NCCL is for CUDA tensors: asked for on a CPU run, a rank fails at once (before the
/// rendezvous, so without waiting for the other rank) and says why.
#[test]
fn nccl_backend_on_cpu_is_a_clear_error() {
    // Never read: the rank fails while setting up, before any data is loaded.
    let data = tempfile::tempdir().unwrap();
    let runs = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let cmd = pretrain(
        data.path(),
        &runs.path().join("nccl"),
        16,
        &["--set", "train.dist_backend=nccl"],
    );
    let out = rank(cmd, 0, free_port()).wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("train.dist_backend = nccl needs --device cuda"),
        "{err}"
    );
    assert!(t.elapsed() < Duration::from_secs(15), "{:?}", t.elapsed());
}
