//! Checkpoints, the one place weights are saved and loaded: `<run>/checkpoints/` holds one
//! directory per saved step with the model weights (safetensors, readable with Python's
//! `safetensors`), the optimizer state and a JSON sidecar with the loop position and the config,
//! plus a `latest` pointer file.
//!
//! A checkpoint is assembled in a temp directory and renamed into place, and `latest` is
//! rewritten atomically afterwards, so a crash at any moment leaves the previous checkpoint
//! complete and pointed to.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use tch::{nn::VarStore, Tensor};

use super::optim::AdamW;
use crate::config::{Config, TrainConfig};

pub const DIR: &str = "checkpoints";
pub const LATEST: &str = "latest";
pub const MODEL_FILE: &str = "model.safetensors";
pub const OPTIM_FILE: &str = "optim.safetensors";
pub const STATE_FILE: &str = "state.json";

/// Where the loop stands after the checkpoint's step: enough to continue it exactly.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CheckpointState {
    /// Optimizer steps completed.
    pub step: usize,
    /// Epoch (0-based) and batches of it already consumed where training continues.
    pub epoch: usize,
    pub batch_in_epoch: usize,
    pub batches_per_epoch: usize,
    pub total_steps: usize,
    /// `train.seed`; the next step reseeds libtorch with `rng_seed`.
    pub seed: u64,
    pub rng_seed: i64,
    pub train: TrainConfig,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub config: Option<Config>,
    /// Ranks of the data-parallel run that wrote it (`train.batch_size` is per rank).
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub world_size: usize,
}

fn one() -> usize {
    1
}

fn is_one(n: &usize) -> bool {
    *n == 1
}

pub fn dir(run_dir: &Path) -> PathBuf {
    run_dir.join(DIR)
}

/// The directory a checkpoint of `step` has (or will have) in `run_dir`.
pub fn path_for(run_dir: &Path, step: usize) -> PathBuf {
    dir(run_dir).join(step_name(step))
}

fn step_name(step: usize) -> String {
    format!("step-{step:08}")
}

fn parse_step(name: &str) -> Option<usize> {
    name.strip_prefix("step-")?.parse().ok()
}

/// Complete checkpoint directories, oldest first.
pub fn list(run_dir: &Path) -> Result<Vec<(usize, PathBuf)>> {
    let d = dir(run_dir);
    let mut out = Vec::new();
    if !d.exists() {
        return Ok(out);
    }
    for e in std::fs::read_dir(&d)
        .with_context(|| format!("reading {}", d.display()))?
        .flatten()
    {
        let name = e.file_name().to_string_lossy().to_string();
        if let Some(s) = parse_step(&name) {
            if e.path().join(STATE_FILE).exists() {
                out.push((s, e.path()));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// The checkpoint `latest` names, or the newest complete one if the pointer is missing.
pub fn latest(run_dir: &Path) -> Result<Option<PathBuf>> {
    let ptr = dir(run_dir).join(LATEST);
    if ptr.exists() {
        let name =
            std::fs::read_to_string(&ptr).with_context(|| format!("reading {}", ptr.display()))?;
        let p = dir(run_dir).join(name.trim());
        if !p.join(STATE_FILE).exists() {
            bail!(
                "{} names {}, which is not a complete checkpoint",
                ptr.display(),
                p.display()
            );
        }
        return Ok(Some(p));
    }
    Ok(list(run_dir)?.pop().map(|x| x.1))
}

/// The checkpoint directory a run (or checkpoint) path names: `RUN/checkpoints/<latest>` for a
/// run directory, the path itself for a checkpoint directory.
pub fn resolve(path: &Path) -> Result<PathBuf> {
    if path.join(MODEL_FILE).exists() {
        return Ok(path.to_path_buf());
    }
    match latest(path)? {
        Some(p) => Ok(p),
        None => bail!(
            "{}: neither a checkpoint nor a run directory with checkpoints",
            path.display()
        ),
    }
}

pub fn read_state(ckpt: &Path) -> Result<CheckpointState> {
    let p = ckpt.join(STATE_FILE);
    let text = std::fs::read_to_string(&p).with_context(|| format!("reading {}", p.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing {}", p.display()))
}

/// Removes temp directories a crashed save left behind.
pub fn clean_temp(run_dir: &Path) -> Result<()> {
    let d = dir(run_dir);
    if d.exists() {
        for e in std::fs::read_dir(&d)?.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.starts_with('.') && name.ends_with(".tmp") {
                let _ = std::fs::remove_dir_all(e.path());
            }
        }
    }
    Ok(())
}

/// Saves weights, optimizer state and `state`, points `latest` at it and keeps the newest
/// `keep` checkpoints. Returns the checkpoint directory.
pub fn save(
    run_dir: &Path,
    vs: &VarStore,
    opt: &AdamW,
    state: &CheckpointState,
    keep: usize,
) -> Result<PathBuf> {
    let d = dir(run_dir);
    std::fs::create_dir_all(&d).with_context(|| format!("creating {}", d.display()))?;
    let name = step_name(state.step);
    let tmp = d.join(format!(".{name}.{}.tmp", std::process::id()));
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp)?;
    }
    std::fs::create_dir_all(&tmp)?;
    vs.save(tmp.join(MODEL_FILE))
        .with_context(|| format!("writing {}", tmp.join(MODEL_FILE).display()))?;
    opt.save(&tmp.join(OPTIM_FILE))?;
    crate::util::write_json(&tmp.join(STATE_FILE), state)?;
    let fin = d.join(&name);
    if fin.exists() {
        std::fs::remove_dir_all(&fin).with_context(|| format!("replacing {}", fin.display()))?;
    }
    std::fs::rename(&tmp, &fin)
        .with_context(|| format!("renaming {} -> {}", tmp.display(), fin.display()))?;
    crate::util::write_atomic(&d.join(LATEST), format!("{name}\n").as_bytes())?;
    let all = list(run_dir)?;
    let cut = all.len().saturating_sub(keep.max(1));
    for (_, p) in &all[..cut] {
        if *p != fin {
            std::fs::remove_dir_all(p)
                .with_context(|| format!("removing old checkpoint {}", p.display()))?;
        }
    }
    Ok(fin)
}

/// What [`load_weights`] matched.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WeightReport {
    pub loaded: Vec<String>,
    /// Variables of the model the file does not have.
    pub missing: Vec<String>,
    /// Tensors of the file the model does not have.
    pub unexpected: Vec<String>,
}

/// Copies weights from a safetensors file (or a checkpoint directory's model file) into `vs`.
/// `strict` requires the names to match exactly; otherwise only variables the file has are set
/// (fine-tuning from a pretrained encoder). A shape mismatch is always an error.
pub fn load_weights(vs: &VarStore, path: &Path, strict: bool) -> Result<WeightReport> {
    load_weights_where(vs, path, strict, |_| true)
}

/// [`load_weights`] restricted to the model's variables for which `keep(name)` holds; the others
/// are reported as missing (they keep their initial values). Fine-tuning uses it to take only the
/// pretrained encoders.
pub fn load_weights_where(
    vs: &VarStore,
    path: &Path,
    strict: bool,
    keep: impl Fn(&str) -> bool,
) -> Result<WeightReport> {
    let file = if path.is_dir() {
        path.join(MODEL_FILE)
    } else {
        path.to_path_buf()
    };
    let mut src: HashMap<String, Tensor> = Tensor::read_safetensors(&file)
        .with_context(|| format!("reading weights {}", file.display()))?
        .into_iter()
        .collect();
    let mut vars: Vec<(String, Tensor)> = vs.variables().into_iter().collect();
    vars.sort_by(|a, b| a.0.cmp(&b.0));
    let mut rep = WeightReport::default();
    for (name, mut var) in vars {
        if !keep(&name) {
            src.remove(&name);
            rep.missing.push(name);
            continue;
        }
        match src.remove(&name) {
            Some(t) => {
                if t.size() != var.size() {
                    bail!(
                        "{}: `{name}` has shape {:?}, the model {:?}",
                        file.display(),
                        t.size(),
                        var.size()
                    );
                }
                tch::no_grad(|| var.f_copy_(&t)).with_context(|| format!("copying `{name}`"))?;
                rep.loaded.push(name);
            }
            None => rep.missing.push(name),
        }
    }
    rep.unexpected = src.into_keys().collect();
    rep.unexpected.sort();
    if strict && (!rep.missing.is_empty() || !rep.unexpected.is_empty()) {
        bail!(
            "{}: weights do not match the model (missing {:?}, unexpected {:?})",
            file.display(),
            rep.missing,
            rep.unexpected
        );
    }
    Ok(rep)
}
