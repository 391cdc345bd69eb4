//! Turning an evaluation into files: report.json, report.md and index.html with pictures of
//! the best, the worst and some random scenes (by planning minADE at 5 s); and `--compare`.

use std::path::Path;

use anyhow::{Context, Result};
use tch::Tensor;

use super::pictures::scene_picture;
use super::run::{EvalOptions, EvalOutcome, LoadedModel};
use crate::data::{Loader, LoaderOptions, SplitSource};
use crate::report::svg::{render_scene, View};
use crate::report::tables::{write_comparison, write_report, EvalReport};
use crate::util::Rng;

pub fn print_summary(r: &serde_json::Value) {
    let f = |v: &serde_json::Value| v.as_f64().map_or("-".to_string(), |x| format!("{x:.3}"));
    println!(
        "{} on {} scenes ({}):",
        r["name"].as_str().unwrap_or("?"),
        r["num_scenes"],
        r["split"].as_str().unwrap_or("?")
    );
    println!(
        "  planning @5s   minADE {}  minFDE {}  topADE {}  topFDE {}",
        f(&r["planning"]["minADE"]),
        f(&r["planning"]["minFDE"]),
        f(&r["planning"]["topADE"]),
        f(&r["planning"]["topFDE"])
    );
    println!(
        "  prediction @5s minADE {}  minFDE {}",
        f(&r["prediction"]["minADE"]),
        f(&r["prediction"]["minFDE"])
    );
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

/// Indices (in split order) of the `k` best, `k` worst and `k` random other samples.
pub fn pick_samples(min_ade: &Tensor, k: usize) -> Vec<(usize, &'static str)> {
    let n = min_ade.size()[0] as usize;
    let order = Vec::<i64>::try_from(min_ade.nan_to_num(1e9, 1e9, 1e9).argsort(0, false))
        .unwrap_or_default();
    let mut picks: Vec<(usize, &'static str)> = Vec::new();
    let take = |i: usize, what: &'static str, picks: &mut Vec<(usize, &'static str)>| {
        if !picks.iter().any(|(j, _)| *j == i) {
            picks.push((i, what));
        }
    };
    for &i in order.iter().take(k) {
        take(i as usize, "best", &mut picks);
    }
    for &i in order.iter().rev().take(k) {
        take(i as usize, "worst", &mut picks);
    }
    let mut rng = Rng::new(7);
    for _ in 0..(4 * k) {
        if picks.len() >= (3 * k).min(n) {
            break;
        }
        take(rng.below(n.max(1)), "random", &mut picks);
    }
    picks
}

pub fn write(
    dir: &Path,
    lm: &LoadedModel,
    data: &Path,
    opts: &EvalOptions,
    outcome: &EvalOutcome,
    pictures: usize,
) -> Result<()> {
    let report: EvalReport =
        serde_json::from_value(outcome.report.clone()).context("eval report schema")?;
    let picks = pick_samples(&outcome.per_sample_min_ade, pictures);
    let src = SplitSource::open(data, &opts.split)?;
    let bs = opts.batch_size.max(1);
    let lopts = LoaderOptions {
        batch_size: bs,
        shuffle: false,
        drop_last: false,
        ..Default::default()
    };
    let dev = lm.vs.device();
    let mut svgs = Vec::new();
    tch::no_grad(|| -> Result<()> {
        for (bi, b) in Loader::new(&src, lopts).enumerate() {
            let b = b?;
            let lo = bi * bs;
            let n = b.size() as usize;
            for (i, what) in picks.iter().filter(|(i, _)| *i >= lo && *i < lo + n) {
                let row = Tensor::from_slice(&[(*i - lo) as i64]);
                let one = b.map_tensors(|t| t.index_select(0, &row)).to_device(dev);
                let out = lm.model.forward(&one, false);
                let ade = outcome.per_sample_min_ade.double_value(&[*i as i64]);
                let title = format!("{what}: sample {i} of {}", opts.split);
                let notes = vec![format!(
                    "planning minADE {ade:.2} m (best of {} modes)",
                    out.last().ego_traj.size()[1]
                )];
                let pic = scene_picture(&one, &out, title.clone(), notes);
                svgs.push((
                    *i,
                    format!("{title} (minADE {ade:.2} m)"),
                    render_scene(&pic, &View::default()),
                ));
            }
        }
        Ok(())
    })?;
    // Best first, then worst, then random, as picked.
    svgs.sort_by_key(|(i, _, _)| picks.iter().position(|(j, _)| j == i));
    let pics: Vec<(String, String)> = svgs.into_iter().map(|(_, c, s)| (c, s)).collect();
    write_report(dir, &report, &pics)?;
    // The resolved config beside the report, as beside every output.
    lm.cfg.save(&dir.join("config.json"))
}

/// `planmae eval --compare`: the reports side by side in the paper's Table 1 and Table 2
/// layouts, printed and, with an output directory, written as comparison.md/.html.
pub fn compare(reports: &[std::path::PathBuf], out: Option<&Path>) -> Result<()> {
    let rs: Vec<EvalReport> = reports
        .iter()
        .map(|p| EvalReport::load(p))
        .collect::<Result<_>>()?;
    println!("{}", crate::report::tables::table1_markdown(&rs));
    println!("{}", crate::report::tables::table2_markdown(&rs));
    if let Some(dir) = out {
        write_comparison(dir, &rs, "planmae comparison")?;
        println!("comparison: {}", dir.join("comparison.html").display());
    }
    Ok(())
}
