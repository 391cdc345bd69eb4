//! Checkpoints: the var store as one safetensors file (names = var-store paths, readable with
//! Python's `safetensors.torch.load_file`) plus a JSON sidecar with the config, step and planmae
//! version. Both are written through a temp file and a rename, weights first, so a crash never
//! leaves a sidecar pointing at half-written weights.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use safetensors::tensor::{Dtype, SafeTensors, TensorView};
use serde::{Deserialize, Serialize};
use tch::{nn, Kind, Tensor};

use crate::config::Config;

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CheckpointMeta {
    pub planmae_version: String,
    pub step: u64,
    pub config: Config,
}

/// `run/ckpt.safetensors` -> `run/ckpt.json`.
pub fn sidecar_path(weights: &Path) -> PathBuf {
    weights.with_extension("json")
}

fn dtype_of(kind: Kind) -> Result<Dtype> {
    Ok(match kind {
        Kind::Float => Dtype::F32,
        Kind::Double => Dtype::F64,
        Kind::Half => Dtype::F16,
        Kind::BFloat16 => Dtype::BF16,
        Kind::Int64 => Dtype::I64,
        Kind::Int => Dtype::I32,
        Kind::Bool => Dtype::BOOL,
        k => bail!("cannot store tensors of kind {k:?}"),
    })
}

fn kind_of(dtype: Dtype) -> Result<Kind> {
    Ok(match dtype {
        Dtype::F32 => Kind::Float,
        Dtype::F64 => Kind::Double,
        Dtype::F16 => Kind::Half,
        Dtype::BF16 => Kind::BFloat16,
        Dtype::I64 => Kind::Int64,
        Dtype::I32 => Kind::Int,
        Dtype::BOOL => Kind::Bool,
        d => bail!("unsupported safetensors dtype {d:?}"),
    })
}

pub fn save(vs: &nn::VarStore, path: &Path, config: &Config, step: u64) -> Result<()> {
    let vars: BTreeMap<String, Tensor> = vs.variables().into_iter().collect();
    let mut blobs = Vec::with_capacity(vars.len());
    for (name, t) in &vars {
        let t = t.detach().to_device(tch::Device::Cpu).contiguous();
        let mut bytes = vec![0u8; t.numel() * t.kind().elt_size_in_bytes()];
        t.f_copy_data_u8(&mut bytes, t.numel())
            .with_context(|| format!("reading {name}"))?;
        let shape: Vec<usize> = t.size().iter().map(|&s| s as usize).collect();
        blobs.push((name.clone(), dtype_of(t.kind())?, shape, bytes));
    }
    let views = blobs
        .iter()
        .map(|(name, dtype, shape, bytes)| {
            Ok((name.clone(), TensorView::new(*dtype, shape.clone(), bytes)?))
        })
        .collect::<Result<Vec<_>>>()?;
    let meta = HashMap::from([
        ("format".to_string(), "pt".to_string()),
        (
            "planmae_version".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        ),
        ("step".to_string(), step.to_string()),
    ]);
    let bytes = safetensors::tensor::serialize(views, &Some(meta))?;
    crate::util::write_atomic(path, &bytes)?;
    let sidecar = CheckpointMeta {
        planmae_version: env!("CARGO_PKG_VERSION").to_string(),
        step,
        config: config.clone(),
    };
    crate::util::write_json(&sidecar_path(path), &sidecar)
}

pub fn read_meta(path: &Path) -> Result<CheckpointMeta> {
    let side = sidecar_path(path);
    let text =
        std::fs::read_to_string(&side).with_context(|| format!("reading {}", side.display()))?;
    serde_json::from_str(&text)
        .with_context(|| format!("{}: malformed checkpoint sidecar", side.display()))
}

/// What a non-strict load did: var-store names filled, left at their values, and file tensors
/// that the var store has no place for.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct LoadReport {
    pub loaded: Vec<String>,
    pub missing: Vec<String>,
    pub unexpected: Vec<String>,
}

/// Fills every variable of `vs` that the file has (e.g. pretrained encoders into a fine-tune
/// model). A name present in both with different shapes is an error naming it; nothing is
/// written unless every matched shape agrees.
pub fn load_matching(vs: &nn::VarStore, path: &Path) -> Result<LoadReport> {
    load_impl(vs, path, false)
}

fn load_impl(vs: &nn::VarStore, path: &Path, strict: bool) -> Result<LoadReport> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let st = SafeTensors::deserialize(&bytes)
        .with_context(|| format!("{}: not a safetensors file", path.display()))?;
    let vars: BTreeMap<String, Tensor> = vs.variables().into_iter().collect();
    let mut report = LoadReport::default();
    let mut pending = Vec::new();
    for (name, var) in &vars {
        let Ok(view) = st.tensor(name) else {
            report.missing.push(name.clone());
            continue;
        };
        let shape: Vec<i64> = view.shape().iter().map(|&s| s as i64).collect();
        if shape != var.size() {
            bail!(
                "{}: tensor `{name}` has shape {shape:?} in the file but {:?} in the model",
                path.display(),
                var.size()
            );
        }
        let src = Tensor::f_from_data_size(view.data(), &shape, kind_of(view.dtype())?)?;
        pending.push((name.clone(), var, src));
    }
    report.unexpected = st
        .names()
        .into_iter()
        .filter(|n| !vars.contains_key(*n))
        .cloned()
        .collect();
    report.unexpected.sort();
    if strict && !(report.missing.is_empty() && report.unexpected.is_empty()) {
        bail!(
            "{}: checkpoint does not match the model: missing {:?}, unexpected {:?}",
            path.display(),
            report.missing,
            report.unexpected
        );
    }
    tch::no_grad(|| -> Result<()> {
        for (name, var, src) in pending {
            let mut var = var.shallow_clone();
            var.f_copy_(&src.to_kind(var.kind()).to_device(var.device()))
                .with_context(|| format!("loading `{name}`"))?;
            report.loaded.push(name);
        }
        Ok(())
    })?;
    Ok(report)
}

/// Strict load: the file must hold exactly the var store's tensors. Returns the sidecar.
pub fn load(vs: &nn::VarStore, path: &Path) -> Result<CheckpointMeta> {
    let meta = read_meta(path)?;
    load_impl(vs, path, true)?;
    Ok(meta)
}
