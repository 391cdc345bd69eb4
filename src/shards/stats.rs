//! What a packed directory holds (`planmae inspect DIR`): counts per split, skipped scenes, and
//! per-column statistics of every feature over its valid entries (computed in tensors).

use std::path::Path;

use anyhow::Result;
use serde_json::json;
use tch::{Kind, Tensor};

use super::{read_shard, Manifest};
use crate::data::batch::sample_shapes;

/// Masked per-column statistics of `x` [.., C] where `mask` [..] (same leading dims) is 1, with
/// the count of non-finite values and of values beyond `features::column_bound` (`names`).
fn column_stats(x: &Tensor, mask: Option<&Tensor>, names: &[&str]) -> Vec<serde_json::Value> {
    let c = *x.size().last().unwrap();
    let flat = x.reshape([-1, c]);
    let rows = match mask {
        Some(m) => {
            let keep = m.reshape([-1]).to_kind(Kind::Bool);
            flat.index_select(0, &keep.nonzero().squeeze_dim(1))
        }
        None => flat,
    };
    let n = rows.size()[0];
    (0..c)
        .map(|k| {
            if n == 0 {
                return json!({"count": 0});
            }
            let col = rows.select(1, k).to_kind(Kind::Double);
            let bound = crate::features::column_bound(names.get(k as usize).copied().unwrap_or(""));
            let finite = col.isfinite();
            let nonfinite = n - finite.sum(Kind::Int64).int64_value(&[]);
            let beyond = (col.abs().gt(bound).logical_and(&finite))
                .sum(Kind::Int64)
                .int64_value(&[]);
            json!({
                "count": n,
                "mean": col.mean(Kind::Double).double_value(&[]),
                "std": col.std(true).double_value(&[]),
                "min": col.min().double_value(&[]),
                "max": col.max().double_value(&[]),
                "nonfinite": nonfinite,
                "beyond_bound": beyond,
                "bound": bound,
            })
        })
        .collect()
}

pub fn inspect_data(dir: &Path, max_shards: usize) -> Result<serde_json::Value> {
    let m = Manifest::load(dir)?;
    let shapes = sample_shapes(&m.data);
    let mut files: Vec<_> = m.splits.values().flat_map(|s| s.shards.iter()).collect();
    files.truncate(max_shards.max(1));
    let mut parts: Vec<Vec<Tensor>> = Vec::new();
    for f in &files {
        parts.push(read_shard(&dir.join(&f.file), &shapes)?.tensors);
    }
    let cat = |k: usize| Tensor::cat(&parts.iter().map(|p| &p[k]).collect::<Vec<_>>(), 0);
    let mut features = serde_json::Map::new();
    let mut warnings: Vec<String> = Vec::new();
    for (k, (name, _)) in shapes.iter().enumerate() {
        if name.ends_with("_mask") {
            continue;
        }
        let x = cat(k);
        let mask_idx = shapes
            .iter()
            .position(|(n, _)| *n == format!("{name}_mask"))
            .unwrap();
        let mask = cat(mask_idx);
        let valid_fraction = mask
            .to_kind(Kind::Double)
            .mean(Kind::Double)
            .double_value(&[]);
        let names = crate::features::column_names(name);
        let stats = if x.dim() == mask.dim() + 1 {
            column_stats(&x, Some(&mask), names)
        } else {
            column_stats(&x, None, names)
        };
        for (i, c) in stats.iter().enumerate() {
            let (bad, beyond) = (c["nonfinite"].as_i64(), c["beyond_bound"].as_i64());
            let col = names.get(i).copied().unwrap_or("?");
            if bad.is_some_and(|b| b > 0) {
                warnings.push(format!(
                    "{name}.{col}: {} non-finite values at valid positions",
                    bad.unwrap()
                ));
            }
            if beyond.is_some_and(|b| b > 0) {
                warnings.push(format!(
                    "{name}.{col}: {} values beyond the bound |v| <= {}",
                    beyond.unwrap(),
                    c["bound"]
                ));
            }
        }
        features.insert(
            name.to_string(),
            json!({"valid_fraction": valid_fraction, "columns": stats}),
        );
    }
    let sampled: usize = files.iter().map(|f| f.num_samples).sum();
    Ok(json!({
        "dir": dir,
        "num_samples": m.num_samples,
        "splits": m.splits.iter().map(|(k, v)| (k.clone(), json!({"samples": v.num_samples, "groups": v.num_groups, "shards": v.shards.len()}))).collect::<serde_json::Map<_, _>>(),
        "skipped": m.skipped.len(),
        "bytes_per_sample": m.splits.values().flat_map(|s| s.shards.iter()).map(|s| s.bytes).sum::<u64>() as f64 / m.num_samples.max(1) as f64,
        "shapes": m.shapes,
        "provenance": m.provenance,
        "stats_over_samples": sampled,
        "features": features,
        "warnings": warnings,
    }))
}
