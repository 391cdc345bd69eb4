//! Turning an evaluation into files: report.json, report.md and index.html with pictures of
//! the best, the worst and some random scenes (by planning minADE at 5 s); and `--compare`.

use std::path::Path;

use anyhow::{Context, Result};
use tch::Tensor;

use super::pictures::scene_picture;
use super::run::{EvalOptions, EvalOutcome, Planner, SampleErrors};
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
    if r["planning"]["topADE_by_score"].is_number() {
        println!(
            "  top = the minimum-risk mode; the most probable mode's topADE {}  topFDE {}",
            f(&r["planning"]["topADE_by_score"]),
            f(&r["planning"]["topFDE_by_score"])
        );
    }
    let m = &r["ego_motion"];
    if m.is_object() {
        println!(
            "  ego standing / moving: {} / {} scenes, topADE {} / {}",
            m["standing"]["scenes"],
            m["moving"]["scenes"],
            f(&m["standing"]["topADE"]),
            f(&m["moving"]["topADE"])
        );
    }
    if let Some(groups) = r["by_group"].as_array().filter(|g| g.len() > 1) {
        for g in groups {
            println!(
                "  group {}: {} scenes, planning minADE {}  topADE {}",
                g["group"].as_str().unwrap_or("?"),
                g["scenes"],
                f(&g["minADE"]),
                f(&g["topADE"])
            );
        }
    }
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

/// Indices (in split order) of the `k` best and `k` worst samples by planning minADE, the `k`
/// worst by topADE (the plan the model would drive; not already picked) and random others, up
/// to `4 k` in all.
pub fn pick_samples(errors: &SampleErrors, k: usize) -> Vec<(usize, &'static str)> {
    let n = errors.min_ade.size()[0] as usize;
    let sorted = |t: &Tensor| {
        Vec::<i64>::try_from(t.nan_to_num(1e9, 1e9, 1e9).argsort(0, false)).unwrap_or_default()
    };
    let order = sorted(&errors.min_ade);
    let top_order = sorted(&errors.top_ade);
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
    let worst_top: Vec<usize> = top_order
        .iter()
        .rev()
        .map(|&i| i as usize)
        .filter(|i| !picks.iter().any(|(j, _)| j == i))
        .take(k)
        .collect();
    for i in worst_top {
        take(i, "worst top plan", &mut picks);
    }
    let mut rng = Rng::new(7);
    for _ in 0..(4 * k) {
        if picks.len() >= (4 * k).min(n) {
            break;
        }
        take(rng.below(n.max(1)), "random", &mut picks);
    }
    picks
}

pub fn write(
    dir: &Path,
    planner: &Planner,
    data: &Path,
    opts: &EvalOptions,
    outcome: &EvalOutcome,
    pictures: usize,
) -> Result<()> {
    let report: EvalReport =
        serde_json::from_value(outcome.report.clone()).context("eval report schema")?;
    let picks = pick_samples(&outcome.per_sample, pictures);
    let src = SplitSource::open(data, &opts.split)?;
    let bs = opts.batch_size.max(1);
    let lopts = LoaderOptions {
        batch_size: bs,
        shuffle: false,
        drop_last: false,
        ..Default::default()
    };
    let dev = planner.device();
    let dcfg = src.manifest.data.clone();
    let mut svgs = Vec::new();
    tch::no_grad(|| -> Result<()> {
        for (bi, b) in Loader::new(&src, lopts).enumerate() {
            let b = b?;
            let lo = bi * bs;
            let n = b.size() as usize;
            for (i, what) in picks.iter().filter(|(i, _)| *i >= lo && *i < lo + n) {
                let row = Tensor::from_slice(&[(*i - lo) as i64]);
                let one = b.map_tensors(|t| t.index_select(0, &row)).to_device(dev);
                let out = planner.forward(&one, &dcfg)?;
                let ade = outcome.per_sample.min_ade.double_value(&[*i as i64]);
                let top = outcome.per_sample.top_ade.double_value(&[*i as i64]);
                let title = format!("{what}: sample {i} of {}", opts.split);
                let notes = vec![format!(
                    "planning minADE {ade:.2} m (best of {} modes), topADE {top:.2} m",
                    out.last().ego_traj.size()[1]
                )];
                let driven = planner.top_index(out.last()).int64_value(&[0]);
                let pic = scene_picture(&one, &out, driven, title.clone(), notes);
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
    crate::util::write_atomic(
        &dir.join("samples.csv"),
        outcome.per_sample.to_csv().as_bytes(),
    )?;
    // The resolved config beside the report, as beside every output.
    planner.save_config(&dir.join("config.json"), &dcfg)
}

/// Reports of the same `name` (one per seed) reduced to their mean, with the standard
/// deviation of the headline metrics; order of first appearance is kept.
pub struct Averaged {
    pub mean: EvalReport,
    pub seeds: usize,
    /// (metric, std) for planning minADE, minFDE, topADE, topFDE and the collision rate.
    pub std: Vec<(&'static str, f64)>,
}

/// Mean and sample standard deviation (0 for a single value).
fn mean_std(v: &[f64]) -> (f64, f64) {
    let k = v.len() as f64;
    let m = v.iter().sum::<f64>() / k;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (k - 1.0).max(1.0);
    (m, var.sqrt())
}

pub fn average(reports: &[EvalReport]) -> Vec<Averaged> {
    let mut names: Vec<&str> = Vec::new();
    for r in reports {
        if !names.contains(&r.name.as_str()) {
            names.push(&r.name);
        }
    }
    names
        .iter()
        .map(|n| {
            let group: Vec<&EvalReport> = reports.iter().filter(|r| r.name == *n).collect();
            let stats = |f: &dyn Fn(&EvalReport) -> f64| {
                mean_std(&group.iter().map(|r| f(r)).collect::<Vec<_>>())
            };
            let mut mean = group[0].clone();
            let (a, sa) = stats(&|r| r.planning.min_ade);
            let (b, sb) = stats(&|r| r.planning.min_fde);
            let (c, sc) = stats(&|r| r.planning.top_ade);
            let (d, sd) = stats(&|r| r.planning.top_fde);
            let (e, se) = stats(&|r| r.collision_rate);
            mean.planning.min_ade = a;
            mean.planning.min_fde = b;
            mean.planning.top_ade = c;
            mean.planning.top_fde = d;
            mean.collision_rate = e;
            if let Some(p) = mean.prediction.as_mut() {
                let preds: Vec<_> = group.iter().filter_map(|r| r.prediction).collect();
                p.min_ade = mean_std(&preds.iter().map(|x| x.min_ade).collect::<Vec<_>>()).0;
                p.min_fde = mean_std(&preds.iter().map(|x| x.min_fde).collect::<Vec<_>>()).0;
            }
            if group.len() > 1 {
                mean.checkpoint = format!("mean of {} runs", group.len());
                // One run's groups are not the mean's.
                mean.by_group.clear();
            }
            Averaged {
                mean,
                seeds: group.len(),
                std: vec![
                    ("minADE", sa),
                    ("minFDE", sb),
                    ("topADE", sc),
                    ("topFDE", sd),
                    ("collision", se),
                ],
            }
        })
        .collect()
}

/// Mean +- std over seeds of the planning metrics, one row per method.
pub fn spread_markdown(avg: &[Averaged]) -> String {
    let mut s = String::from("| Method | runs | minADE | minFDE | topADE | topFDE | Collision rate (%) |\n|---|---:|---:|---:|---:|---:|---:|\n");
    for a in avg {
        let p = &a.mean.planning;
        let vals = [
            p.min_ade,
            p.min_fde,
            p.top_ade,
            p.top_fde,
            a.mean.collision_rate,
        ];
        let cells: Vec<String> = vals
            .iter()
            .zip(&a.std)
            .map(|(v, (_, sd))| format!("{v:.3} ± {sd:.3}"))
            .collect();
        s += &format!(
            "| {} | {} | {} |\n",
            a.mean.name,
            a.seeds,
            cells.join(" | ")
        );
    }
    s
}

/// Whether each learned method beats the best kinematic baseline among the reports (those whose
/// checkpoint is `baseline:NAME`): planning topADE against the best baseline planning ADE and
/// prediction minADE against the best baseline prediction ADE. Empty without baselines.
pub fn baseline_verdict(reports: &[EvalReport]) -> String {
    let is_base = |r: &EvalReport| r.checkpoint.starts_with("baseline:");
    let best = |f: &dyn Fn(&EvalReport) -> Option<f64>| {
        reports
            .iter()
            .filter(|r| is_base(r))
            .filter_map(|r| f(r).filter(|v| v.is_finite()).map(|v| (v, r.name.clone())))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    };
    let plan = best(&|r| Some(r.planning.top_ade));
    let pred = best(&|r| r.prediction.map(|p| p.min_ade));
    let Some((plan_ade, plan_name)) = plan else {
        return String::new();
    };
    let mut s = format!(
        "| Method | planning topADE / best baseline ({plan_name} {plan_ade:.3}) | prediction minADE / best baseline ({}) | verdict |\n|---|---:|---:|---|\n",
        pred.as_ref()
            .map(|(v, n)| format!("{n} {v:.3}"))
            .unwrap_or_else(|| "-".into())
    );
    for r in reports.iter().filter(|r| !is_base(r)) {
        let p = r.planning.top_ade / plan_ade;
        let q = match (&pred, r.prediction) {
            (Some((v, _)), Some(m)) => Some(m.min_ade / v),
            _ => None,
        };
        let beats = p < 1.0 && q.is_none_or(|q| q < 1.0);
        let _ = std::fmt::Write::write_fmt(
            &mut s,
            format_args!(
                "| {} | {:.2}x | {} | {} |\n",
                r.name,
                p,
                q.map(|q| format!("{q:.2}x")).unwrap_or_else(|| "-".into()),
                if beats {
                    "beats the kinematic baselines"
                } else {
                    "does NOT beat the kinematic baselines"
                }
            ),
        );
    }
    s
}

/// `planmae eval --compare`: the reports side by side in the paper's Table 1 and Table 2
/// layouts (reports of the same name, e.g. seeds, averaged), printed and, with an output
/// directory, written as comparison.md/.html plus spread.md (mean +- std over runs).
pub fn compare(reports: &[std::path::PathBuf], out: Option<&Path>) -> Result<()> {
    let rs: Vec<EvalReport> = reports
        .iter()
        .map(|p| EvalReport::load(p))
        .collect::<Result<_>>()?;
    let avg = average(&rs);
    let means: Vec<EvalReport> = avg.iter().map(|a| a.mean.clone()).collect();
    println!("{}", crate::report::tables::table1_markdown(&means));
    println!("{}", crate::report::tables::table2_markdown(&means));
    let spread = spread_markdown(&avg);
    if avg.iter().any(|a| a.seeds > 1) {
        println!("{spread}");
    }
    let verdict = baseline_verdict(&means);
    if !verdict.is_empty() {
        println!("{verdict}");
    }
    if let Some(dir) = out {
        write_comparison(dir, &means, "planmae comparison")?;
        crate::util::write_atomic(&dir.join("spread.md"), spread.as_bytes())?;
        crate::util::write_atomic(&dir.join("verdict.md"), verdict.as_bytes())?;
        println!("comparison: {}", dir.join("comparison.html").display());
    }
    Ok(())
}

/// `planmae eval --curve LABEL --compare X:REPORT...`: planning minADE against a swept value
/// (the paper's Figure 4), averaged over reports with the same X, as curve.svg and curve.md.
pub fn curve(label: &str, entries: &[String], out: Option<&Path>) -> Result<()> {
    let mut points: Vec<(f64, f64, f64, usize)> = Vec::new();
    let mut by_x: std::collections::BTreeMap<String, Vec<EvalReport>> = Default::default();
    for e in entries {
        let (x, path) = e.split_once(':').with_context(|| {
            format!("--curve entry {e}: expected X:REPORT (e.g. 0.3:reports/mrr-0.3/report.json)")
        })?;
        x.parse::<f64>()
            .with_context(|| format!("--curve entry {e}: {x} is not a number"))?;
        by_x.entry(x.to_string())
            .or_default()
            .push(EvalReport::load(Path::new(path))?);
    }
    for (x, rs) in &by_x {
        let (m, sd) = mean_std(&rs.iter().map(|r| r.planning.min_ade).collect::<Vec<_>>());
        points.push((x.parse().unwrap(), m, sd, rs.len()));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut md = format!("| {label} | planning minADE | std | runs |\n|---:|---:|---:|---:|\n");
    for (x, m, sd, n) in &points {
        md += &format!("| {x} | {m:.3} | {sd:.3} | {n} |\n");
    }
    println!("{md}");
    if let Some(dir) = out {
        let series = vec![(
            "planning minADE (m)".to_string(),
            points.iter().map(|p| (p.0, p.1)).collect(),
        )];
        let svg = crate::report::svg::line_chart(
            &format!("Planning minADE vs {label}"),
            label,
            "minADE (m)",
            &series,
            false,
        );
        crate::util::write_atomic(&dir.join("curve.svg"), svg.as_bytes())?;
        crate::util::write_atomic(&dir.join("curve.md"), md.as_bytes())?;
        println!("curve: {}", dir.join("curve.svg").display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rep(name: &str, min_ade: f64) -> EvalReport {
        let mut r = EvalReport {
            name: name.into(),
            ..Default::default()
        };
        r.planning.min_ade = min_ade;
        r
    }

    #[test]
    fn pictures_show_the_best_the_worst_and_the_worst_top_plans() {
        let t = |v: &[f32]| Tensor::from_slice(v);
        let e = SampleErrors {
            min_ade: t(&[0.1, 5.0, 1.0, 2.0, 1.5, 0.9, 1.1, 1.2]),
            min_fde: t(&[0.0; 8]),
            // Sample 1 (worst minADE) is also the worst top plan; 3 is the next worst.
            top_ade: t(&[0.2, 9.0, 1.0, 7.0, 1.5, 0.9, 1.1, 1.2]),
            top_fde: t(&[0.0; 8]),
            ego_speed: t(&[0.0; 8]),
            meta: Vec::new(),
        };
        let picks = pick_samples(&e, 1);
        assert_eq!(
            picks[..3],
            [(0, "best"), (1, "worst"), (3, "worst top plan")]
        );
        assert_eq!(picks.len(), 4);
        assert!(picks[3].1 == "random" && ![0, 1, 3].contains(&picks[3].0));
        assert_eq!(pick_samples(&e, 5).len(), 8, "never more than the split");
    }

    #[test]
    fn seeds_of_one_method_are_averaged_with_their_spread() {
        let avg = average(&[rep("a", 1.0), rep("b", 5.0), rep("a", 3.0)]);
        assert_eq!(avg.len(), 2);
        assert_eq!((avg[0].mean.name.as_str(), avg[0].seeds), ("a", 2));
        assert!((avg[0].mean.planning.min_ade - 2.0).abs() < 1e-12);
        assert!(
            (avg[0].std[0].1 - 2f64.sqrt()).abs() < 1e-12,
            "sample std of 1 and 3"
        );
        assert_eq!(avg[1].seeds, 1);
        assert_eq!(avg[1].std[0].1, 0.0);
        let md = spread_markdown(&avg);
        assert!(md.contains("| a | 2 | 2.000 ± 1.414"), "{md}");
    }

    #[test]
    fn learned_rows_are_judged_against_the_best_baseline() {
        let mut cv = rep("constant-velocity", 3.0);
        cv.checkpoint = "baseline:constant-velocity".into();
        cv.planning.top_ade = 3.0;
        cv.prediction = Some(crate::report::tables::PredictionMetrics {
            min_ade: 3.0,
            min_fde: 9.0,
        });
        let mut rf = cv.clone();
        rf.name = "route-following".into();
        rf.checkpoint = "baseline:route-following".into();
        rf.planning.top_ade = 2.5;
        let mut good = rep("good", 1.0);
        good.planning.top_ade = 1.5;
        good.prediction = Some(crate::report::tables::PredictionMetrics {
            min_ade: 1.5,
            min_fde: 4.0,
        });
        let mut bad = good.clone();
        bad.name = "bad".into();
        bad.planning.top_ade = 2.6;
        let v = baseline_verdict(&[cv.clone(), rf, good, bad]);
        assert!(v.contains("route-following 2.500"), "{v}");
        assert!(v.contains("| good | 0.60x | 0.50x | beats"), "{v}");
        assert!(v.contains("| bad | 1.04x | 0.50x | does NOT beat"), "{v}");
        assert_eq!(baseline_verdict(&[rep("only-learned", 1.0)]), "");
    }

    #[test]
    fn curve_entries_must_be_x_colon_report() {
        let e = curve("ratio", &["reports/x.json".into()], None).unwrap_err();
        assert!(format!("{e:#}").contains("X:REPORT"), "{e:#}");
        let dir = tempfile::tempdir().unwrap();
        let (p1, p2) = (dir.path().join("1.json"), dir.path().join("2.json"));
        crate::util::write_json(&p1, &rep("m", 1.0)).unwrap();
        crate::util::write_json(&p2, &rep("m", 3.0)).unwrap();
        let entries = [
            format!("0.5:{}", p1.display()),
            format!("0.5:{}", p2.display()),
            format!("0.1:{}", p1.display()),
        ];
        curve("ratio", &entries, Some(dir.path())).unwrap();
        let md = std::fs::read_to_string(dir.path().join("curve.md")).unwrap();
        assert!(
            md.contains("| 0.1 | 1.000 | 0.000 | 1 |")
                && md.contains("| 0.5 | 2.000 | 1.414 | 2 |"),
            "{md}"
        );
        assert!(dir.path().join("curve.svg").exists());
    }
}
