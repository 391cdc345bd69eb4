//! Turning an evaluation into files: report.json now; the Markdown/HTML report with pictures
//! joins when the report layer lands.

use std::path::Path;

use anyhow::Result;

use super::run::{EvalOptions, EvalOutcome, LoadedModel};

pub fn print_summary(r: &serde_json::Value) {
    let f = |v: &serde_json::Value| v.as_f64().map_or("-".to_string(), |x| format!("{x:.3}"));
    println!("{} on {} scenes ({}):", r["name"].as_str().unwrap_or("?"), r["num_scenes"], r["split"].as_str().unwrap_or("?"));
    println!(
        "  planning @5s   minADE {}  minFDE {}  topADE {}  topFDE {}",
        f(&r["planning"]["minADE"]),
        f(&r["planning"]["minFDE"]),
        f(&r["planning"]["topADE"]),
        f(&r["planning"]["topFDE"])
    );
    println!("  prediction @5s minADE {}  minFDE {}", f(&r["prediction"]["minADE"]), f(&r["prediction"]["minFDE"]));
    println!(
        "  collision rate {} % (logged future: {} %)",
        f(&r["collision_rate"]),
        f(&r["logged_collision_rate"])
    );
    println!(
        "  {:.1} scenes/s; batch-1 planning latency median {} ms, p90 {} ms",
        r["scenes_per_s"].as_f64().unwrap_or(0.0),
        f(&r["latency_ms"]["median"]),
        f(&r["latency_ms"]["p90"])
    );
}

pub fn write(dir: &Path, _lm: &LoadedModel, _data: &Path, _opts: &EvalOptions, outcome: &EvalOutcome, _pictures: usize) -> Result<()> {
    crate::util::write_json(&dir.join("report.json"), &outcome.report)
}

pub fn compare(_reports: &[std::path::PathBuf], _out: Option<&Path>) -> Result<()> {
    anyhow::bail!("--compare is not built yet")
}
