//! Loss curves from a run's `metrics.jsonl`: every numeric field of the train and val rows that is
//! a loss (not a bookkeeping field such as `lr` or `samples_per_s`) against `step`.

use super::svg::{line_chart_series, Series};
use anyhow::{bail, Context, Result};
use serde::de::{Deserialize, Deserializer, MapAccess, Visitor};
use serde_json::Value;
use std::path::Path;

/// Row fields that are not losses.
const NOT_LOSSES: [&str; 7] = [
    "kind",
    "step",
    "epoch",
    "lr",
    "grad_norm",
    "samples_per_s",
    "samples",
];

/// A JSON object's fields in file order (serde_json's own map sorts them), so curves keep the
/// order the training loop logged the losses in.
struct OrderedRow(Vec<(String, Value)>);

impl<'de> Deserialize<'de> for OrderedRow {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OrderedRow;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: MapAccess<'de>>(
                self,
                mut m: A,
            ) -> std::result::Result<OrderedRow, A::Error> {
                let mut v = Vec::new();
                while let Some(kv) = m.next_entry::<String, Value>()? {
                    v.push(kv);
                }
                Ok(OrderedRow(v))
            }
        }
        d.deserialize_map(V)
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct LossSeries {
    pub field: String,
    pub train: Vec<(f64, f64)>,
    pub val: Vec<(f64, f64)>,
}

/// Reads the loss fields in order of first appearance, `loss` first. A final line that does not
/// parse is skipped, since a run killed while writing leaves one; a bad line elsewhere is an error.
pub fn loss_series(metrics_jsonl: &Path) -> Result<Vec<LossSeries>> {
    let text = std::fs::read_to_string(metrics_jsonl)
        .with_context(|| format!("reading {}", metrics_jsonl.display()))?;
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .collect();
    let mut out: Vec<LossSeries> = Vec::new();
    for (k, &(n, line)) in lines.iter().enumerate() {
        let obj = match serde_json::from_str::<OrderedRow>(line) {
            Ok(v) => v.0,
            Err(_) if k + 1 == lines.len() => break,
            Err(e) => bail!(
                "{}:{}: not a JSON object: {e}",
                metrics_jsonl.display(),
                n + 1
            ),
        };
        let get = |name: &str| obj.iter().find(|(k, _)| k == name).map(|(_, v)| v);
        let val = match get("kind").and_then(Value::as_str) {
            Some("train") => false,
            Some("val") => true,
            _ => continue,
        };
        let Some(step) = get("step").and_then(Value::as_f64) else {
            continue;
        };
        for (key, v) in &obj {
            if NOT_LOSSES.contains(&key.as_str()) {
                continue;
            }
            let Some(y) = v.as_f64() else { continue };
            let i = match out.iter().position(|s| &s.field == key) {
                Some(i) => i,
                None => {
                    out.push(LossSeries {
                        field: key.clone(),
                        ..Default::default()
                    });
                    out.len() - 1
                }
            };
            if val {
                out[i].val.push((step, y));
            } else {
                out[i].train.push((step, y));
            }
        }
    }
    if let Some(i) = out.iter().position(|s| s.field == "loss") {
        let total = out.remove(i);
        out.insert(0, total);
    }
    Ok(out)
}

/// Train solid, val dashed in the same colour; a log axis when every value is positive, since the
/// parts of a multi-task loss differ by orders of magnitude.
pub fn loss_curves_svg(metrics_jsonl: &Path) -> Result<String> {
    let fields = loss_series(metrics_jsonl)?;
    let mut series = Vec::new();
    for (i, f) in fields.iter().enumerate() {
        if !f.train.is_empty() {
            series.push(Series {
                name: format!("{} (train)", f.field),
                points: f.train.clone(),
                dashed: false,
                color: Some(i),
            });
        }
        if !f.val.is_empty() {
            series.push(Series {
                name: format!("{} (val)", f.field),
                points: f.val.clone(),
                dashed: true,
                color: Some(i),
            });
        }
    }
    let all_positive = series
        .iter()
        .flat_map(|s| &s.points)
        .filter(|p| p.1.is_finite())
        .all(|p| p.1 > 0.0);
    let run = metrics_jsonl
        .parent()
        .and_then(|d| d.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| metrics_jsonl.display().to_string());
    Ok(line_chart_series(
        &format!("Losses: {run}"),
        "step",
        "loss",
        &series,
        all_positive && !series.is_empty(),
    ))
}
