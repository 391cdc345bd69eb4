//! Packed samples on disk: safetensors shards of `shard_size` samples, stacked along a leading
//! batch axis under the names of `data::batch::TENSOR_NAMES`, plus `manifest.json`.
//!
//! Why safetensors: a plain, checked header (names, dtypes, shapes) that Python reads with
//! `safetensors.numpy.load_file`, zero parsing cost, and no pickle. Shards are written through a
//! temp file and a rename, so a crash never leaves a half shard; the manifest is written last,
//! so a directory without one is an unfinished pack.
//!
//! `pack.rs` fills them from scenes through `pipeline.rs` (ordered, bounded); `stats.rs`
//! summarises what a packed directory holds.

pub mod pack;
pub mod pipeline;
pub mod stats;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};

use crate::config::DataConfig;
use crate::data::batch::{sample_shapes, TENSOR_NAMES};
use crate::features::extract::{Sample, SampleMeta};

pub const MANIFEST_FORMAT: &str = "planmae-shards/1";

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct ShardInfo {
    pub file: String,
    pub num_samples: usize,
    pub bytes: u64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct SplitInfo {
    pub num_samples: usize,
    /// Distinct scene groups (scenes, or simulations) in this split.
    pub num_groups: usize,
    pub shards: Vec<ShardInfo>,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Skipped {
    pub file: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub record: String,
    pub reason: String,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Manifest {
    pub format: String,
    pub created_by: String,
    pub num_samples: usize,
    /// Per-sample shape of each tensor.
    pub shapes: BTreeMap<String, Vec<i64>>,
    /// "f32" for features and labels, "u8" for masks.
    pub dtypes: BTreeMap<String, String>,
    pub splits: BTreeMap<String, SplitInfo>,
    pub skipped: Vec<Skipped>,
    /// The feature geometry the shards were made with; training checks it against its config.
    pub data: DataConfig,
    /// How the pack was made: inputs, format, ego policy, stride, timings, route sources.
    pub provenance: serde_json::Value,
}

impl Manifest {
    pub fn load(dir: &Path) -> Result<Manifest> {
        let path = dir.join("manifest.json");
        let text = std::fs::read_to_string(&path).with_context(|| {
            format!(
                "reading {} (is {} a packed directory? run `planmae pack` first)",
                path.display(),
                dir.display()
            )
        })?;
        let m: Manifest =
            serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
        if m.format != MANIFEST_FORMAT {
            bail!(
                "{}: format {:?}, this planmae reads {MANIFEST_FORMAT:?}",
                path.display(),
                m.format
            );
        }
        Ok(m)
    }

    /// Errors unless the shards were packed with the same feature geometry as `d`.
    pub fn check_data(&self, d: &DataConfig, what: &str) -> Result<()> {
        if &self.data != d {
            bail!(
                "the data was packed with feature settings that differ from {what}:\n  packed: {}\n  {what}: {}\nrepack with the same `data` section or use a matching config",
                serde_json::to_string(&self.data)?,
                serde_json::to_string(d)?
            );
        }
        Ok(())
    }

    pub fn split(&self, name: &str) -> Result<&SplitInfo> {
        self.splits
            .get(name)
            .filter(|s| s.num_samples > 0)
            .with_context(|| {
                let have: Vec<String> = self
                    .splits
                    .iter()
                    .map(|(k, v)| format!("{k} ({} samples)", v.num_samples))
                    .collect();
                format!(
                    "split `{name}` has no samples; the pack has: {}",
                    have.join(", ")
                )
            })
    }
}

pub fn dtype_of(name: &str) -> &'static str {
    if name.ends_with("_mask") {
        "u8"
    } else {
        "f32"
    }
}

/// Accumulates samples of one split and writes a shard each time `shard_size` are buffered.
pub struct ShardWriter {
    dir: PathBuf,
    split: String,
    shard_size: usize,
    shapes: Vec<(&'static str, Vec<i64>)>,
    buf: Vec<Sample>,
    pub info: SplitInfo,
    groups: std::collections::BTreeSet<String>,
}

impl ShardWriter {
    pub fn new(dir: &Path, split: &str, shard_size: usize, d: &DataConfig) -> Self {
        Self {
            dir: dir.to_path_buf(),
            split: split.to_string(),
            shard_size,
            shapes: sample_shapes(d),
            buf: Vec::new(),
            info: SplitInfo::default(),
            groups: Default::default(),
        }
    }

    /// Buffers a sample; refuses one with a non-finite value at a masked-in position (a bug
    /// guard: scenes are bounds-checked before features are made, see `scenario::bounds`).
    pub fn push(&mut self, s: Sample) -> Result<()> {
        check_finite(&s).map_err(|e| {
            anyhow::anyhow!(
                "internal: {e} in sample {} of split {} (scene {}, ego {}, window at frame {}); refusing to write it",
                self.info.num_samples + self.buf.len(),
                self.split,
                s.meta.scenario,
                s.meta.ego,
                s.meta.start
            )
        })?;
        self.groups.insert(s.meta.group.clone());
        self.buf.push(s);
        if self.buf.len() >= self.shard_size {
            self.flush()?;
        }
        Ok(())
    }

    pub fn finish(mut self) -> Result<SplitInfo> {
        self.flush()?;
        self.info.num_groups = self.groups.len();
        Ok(self.info)
    }

    fn flush(&mut self) -> Result<()> {
        if self.buf.is_empty() {
            return Ok(());
        }
        let file = format!("{}-{:05}.safetensors", self.split, self.info.shards.len());
        let path = self.dir.join(&file);
        let bytes = encode_shard(&self.buf, &self.shapes)?;
        crate::util::write_atomic(&path, &bytes)?;
        self.info.shards.push(ShardInfo {
            file,
            num_samples: self.buf.len(),
            bytes: bytes.len() as u64,
        });
        self.info.num_samples += self.buf.len();
        self.buf.clear();
        Ok(())
    }
}

/// Errors naming the tensor and position of the first non-finite value where the mask is 1
/// (every value of a tensor without a mask).
pub fn check_finite(s: &Sample) -> Result<()> {
    for name in TENSOR_NAMES.iter().filter(|n| !n.ends_with("_mask")) {
        let (values, _) = sample_field(s, name);
        let (_, mask) = sample_field(s, &format!("{name}_mask"));
        let per = if mask.is_empty() {
            1
        } else {
            (values.len() / mask.len()).max(1)
        };
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            let row = i / per;
            if mask.get(row).is_none_or(|&m| m != 0) {
                bail!(
                    "tensor `{name}` holds {} at flat index {i} (entry {row}, column {}), a masked-in position",
                    values[i],
                    i % per
                );
            }
            // Padding is zero by construction; look on past masked-out rows.
            for (j, v) in values.iter().enumerate().skip(i + 1) {
                if !v.is_finite() && mask.get(j / per).is_none_or(|&m| m != 0) {
                    bail!(
                        "tensor `{name}` holds {v} at flat index {j} (entry {}, column {}), a masked-in position",
                        j / per,
                        j % per
                    );
                }
            }
        }
    }
    Ok(())
}

fn sample_field<'a>(s: &'a Sample, name: &str) -> (&'a [f32], &'a [u8]) {
    const NO_F: &[f32] = &[];
    const NO_U: &[u8] = &[];
    const ONE: &[u8] = &[1];
    match name {
        "ego_state" => (&s.ego_state, NO_U),
        "ego_state_mask" => (NO_F, ONE),
        "agents" => (&s.agents, NO_U),
        "agents_mask" => (NO_F, &s.agents_mask),
        "map" => (&s.map, NO_U),
        "map_mask" => (NO_F, &s.map_mask),
        "route" => (&s.route, NO_U),
        "route_mask" => (NO_F, &s.route_mask),
        "ego_future" => (&s.ego_future, NO_U),
        "ego_future_mask" => (NO_F, &s.ego_future_mask),
        "agents_future" => (&s.agents_future, NO_U),
        "agents_future_mask" => (NO_F, &s.agents_future_mask),
        "ego_history" => (&s.ego_history, NO_U),
        "ego_history_mask" => (NO_F, &s.ego_history_mask),
        _ => unreachable!("unknown tensor {name}"),
    }
}

/// Serialises samples into one safetensors buffer; sample metadata goes in the header as JSON.
pub fn encode_shard(samples: &[Sample], shapes: &[(&'static str, Vec<i64>)]) -> Result<Vec<u8>> {
    use safetensors::tensor::{Dtype, TensorView};
    let mut buffers: Vec<(String, Dtype, Vec<usize>, Vec<u8>)> = Vec::new();
    for (name, shape) in shapes {
        let per: usize = shape.iter().product::<i64>() as usize;
        let mut full = vec![samples.len()];
        full.extend(shape.iter().map(|&x| x as usize));
        let mut bytes = Vec::with_capacity(samples.len() * per * 4);
        let is_mask = dtype_of(name) == "u8";
        for s in samples {
            let (f, u) = sample_field(s, name);
            let len = if is_mask { u.len() } else { f.len() };
            if len != per {
                bail!(
                    "internal: sample {} tensor {name} has {len} values, expected {per}",
                    s.meta.scenario
                );
            }
            if is_mask {
                bytes.extend_from_slice(u);
            } else {
                for v in f {
                    bytes.extend_from_slice(&v.to_le_bytes());
                }
            }
        }
        buffers.push((
            name.to_string(),
            if is_mask { Dtype::U8 } else { Dtype::F32 },
            full,
            bytes,
        ));
    }
    let views: Vec<(String, TensorView)> = buffers
        .iter()
        .map(|(n, d, s, b)| Ok((n.clone(), TensorView::new(*d, s.clone(), b)?)))
        .collect::<Result<_, safetensors::SafeTensorError>>()?;
    let metas: Vec<&SampleMeta> = samples.iter().map(|s| &s.meta).collect();
    let mut header = std::collections::HashMap::new();
    // One key only: the header map is a HashMap, and with two keys their order (so the bytes of
    // the shard) would vary from run to run.
    header.insert("samples".to_string(), serde_json::to_string(&metas)?);
    Ok(safetensors::serialize(views, &Some(header))?)
}

/// One shard read back: tensors in `TENSOR_NAMES` order (f32 / u8, leading batch axis) and the
/// metadata of its samples.
pub struct ShardData {
    pub tensors: Vec<tch::Tensor>,
    pub meta: Vec<SampleMeta>,
}

/// The sample metadata of a shard from its safetensors header alone (the 8-byte length and the
/// JSON header), without reading its tensors: reports name scenes and groups this way.
pub fn read_shard_meta(path: &Path) -> Result<Vec<SampleMeta>> {
    use std::io::Read;
    let ctx = || format!("shard {}", path.display());
    let mut f =
        std::fs::File::open(path).with_context(|| format!("reading shard {}", path.display()))?;
    let mut len = [0u8; 8];
    f.read_exact(&mut len).with_context(ctx)?;
    let n = u64::from_le_bytes(len);
    // safetensors caps its header at 100 MB; so do we, before allocating.
    if n > 100_000_000 {
        bail!(
            "shard {}: header of {n} bytes, not a safetensors file",
            path.display()
        );
    }
    let mut header = vec![0u8; n as usize];
    f.read_exact(&mut header).with_context(ctx)?;
    let header: serde_json::Value = serde_json::from_slice(&header)
        .with_context(|| format!("shard {}: header is not JSON", path.display()))?;
    parse_sample_meta(header["__metadata__"]["samples"].as_str(), path)
}

/// A shard header's `samples` entry (absent in shards packed before it existed: none).
fn parse_sample_meta(samples: Option<&str>, path: &Path) -> Result<Vec<SampleMeta>> {
    samples
        .map(serde_json::from_str)
        .transpose()
        .with_context(|| format!("shard {}: bad sample metadata", path.display()))
        .map(Option::unwrap_or_default)
}

/// Reads a shard and checks every tensor's dtype and per-sample shape against `shapes`.
pub fn read_shard(path: &Path, shapes: &[(&'static str, Vec<i64>)]) -> Result<ShardData> {
    use safetensors::SafeTensors;
    let bytes = std::fs::read(path).with_context(|| format!("reading shard {}", path.display()))?;
    let st = SafeTensors::deserialize(&bytes)
        .with_context(|| format!("shard {}: not a valid safetensors file", path.display()))?;
    let (_, header) = SafeTensors::read_metadata(&bytes)?;
    let samples = header.metadata().as_ref().and_then(|m| m.get("samples"));
    let meta = parse_sample_meta(samples.map(String::as_str), path)?;
    let mut tensors = Vec::with_capacity(TENSOR_NAMES.len());
    let mut count = None;
    for (name, shape) in shapes {
        let view = st
            .tensor(name)
            .with_context(|| format!("shard {}: tensor `{name}` is missing", path.display()))?;
        let got = view.shape();
        if got.len() != shape.len() + 1 || got[1..].iter().zip(shape).any(|(a, b)| *a as i64 != *b)
        {
            bail!(
                "shard {}: tensor `{name}` has shape {:?}, expected [n, {:?}]",
                path.display(),
                got,
                shape
            );
        }
        if *count.get_or_insert(got[0]) != got[0] {
            bail!(
                "shard {}: tensor `{name}` has {} samples, others {}",
                path.display(),
                got[0],
                count.unwrap()
            );
        }
        let kind = match view.dtype() {
            safetensors::Dtype::F32 => tch::Kind::Float,
            safetensors::Dtype::U8 => tch::Kind::Uint8,
            d => bail!("shard {}: tensor `{name}` has dtype {d:?}", path.display()),
        };
        let dims: Vec<i64> = got.iter().map(|&x| x as i64).collect();
        tensors.push(tch::Tensor::f_from_data_size(view.data(), &dims, kind)?);
    }
    Ok(ShardData { tensors, meta })
}
