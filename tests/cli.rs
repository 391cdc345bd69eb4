//! The real binary end to end in a temp dir: pack, inspect, exit codes, help.

mod common;

use std::process::Command;

use common::*;

fn planmae() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_planmae"));
    c.current_dir(root()).env("OMP_NUM_THREADS", "1");
    c
}

#[test]
fn pack_then_inspect_with_the_binary() {
    let input = tempfile::tempdir().unwrap();
    for i in 0..4 {
        let scn = junction_scene(&format!("cli{i}"), 21, [0.0, 50.0 * i as f64]);
        std::fs::write(
            input.path().join(format!("cli{i}.json")),
            serde_json::to_string(&scn).unwrap(),
        )
        .unwrap();
    }
    std::fs::write(input.path().join("broken.json"), "{").unwrap();
    let out = tempfile::tempdir().unwrap();
    let o = planmae()
        .args([
            "pack",
            "--format",
            "json",
            "--config",
            "configs/test-tiny.json",
            "--threads",
            "1",
            "--input",
        ])
        .arg(input.path())
        .arg("--out")
        .arg(out.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(stdout.contains("packed 4 samples"), "{stdout}");
    assert!(
        stdout.contains("broken.json"),
        "the skipped scene is reported: {stdout}"
    );
    let o = planmae()
        .args(["inspect", "--json"])
        .arg(out.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["num_samples"], 4);
    assert_eq!(v["skipped"], 1);
    // Ego speed column: every scene drives at 10 m/s.
    let speed = &v["features"]["ego_state"]["columns"][3];
    assert!(
        (speed["mean"].as_f64().unwrap() - 10.0).abs() < 1e-3,
        "{speed}"
    );
    let o = planmae().arg("inspect").arg(out.path()).output().unwrap();
    assert!(String::from_utf8_lossy(&o.stdout).contains("v_lon"));
    // --threads wins over the config's train.threads, in the engine too (it set them again
    // from the config, so two 1-thread workers trained with 2 threads each).
    let run = out.path().join("run");
    let o = planmae()
        .args([
            "--threads",
            "1",
            "finetune",
            "--config",
            "configs/test-tiny.json",
        ])
        .args(["--set", "train.threads=2", "--set", "train.max_steps=1"])
        .args(["--set", "train.batch_size=2"])
        .arg("--data")
        .arg(out.path())
        .arg("--out")
        .arg(&run)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("libtorch threads: 1"), "{stderr}");
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("config.json")).unwrap()).unwrap();
    assert_eq!(
        saved["train"]["threads"], 1,
        "the run records the threads it used"
    );
    // On --resume the checkpoint holds every weight: an --init beside it is said to be unread.
    let o = planmae()
        .args(["--threads", "1", "finetune", "--resume", "--config"])
        .arg("configs/test-tiny.json")
        .args(["--set", "train.max_steps=1", "--set", "train.batch_size=2"])
        .arg("--data")
        .arg(out.path())
        .arg("--out")
        .arg(&run)
        .arg("--init")
        .arg(out.path().join("no-such-run"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("not read on --resume"), "{stderr}");
    // --strict turns the bad scene into a failure (exit 1).
    let o = planmae()
        .args([
            "pack",
            "--format",
            "json",
            "--config",
            "configs/test-tiny.json",
            "--strict",
            "--input",
        ])
        .arg(input.path())
        .arg("--out")
        .arg(out.path().join("strict"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("broken.json"));
}

#[test]
fn bad_usage_and_bad_config_exit_with_2() {
    let o = planmae()
        .args(["pack", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "missing required flags");
    let dir = tempfile::tempdir().unwrap();
    let o = planmae()
        .args([
            "pack",
            "--format",
            "json",
            "--config",
            "configs/test-tiny.json",
            "--set",
            "train.nope=1",
            "--input",
        ])
        .arg(dir.path())
        .arg("--out")
        .arg(dir.path().join("o"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown key `train.nope`"));
}

#[test]
fn help_teaches() {
    let o = planmae().args(["pack", "--help"]).output().unwrap();
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success());
    for word in ["--format", "--ego", "manifest.json", "Examples", "skipped"] {
        assert!(s.contains(word), "pack --help lacks {word}");
    }
}
