//! `simulate --report DIR`: report.json (every episode and the aggregate), report.md (the
//! closed-loop table) and index.html with top-down SVG pictures of a few episodes.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use serde_json::{json, Value};

use super::episode::EpisodeResult;
use super::SimOutcome;
use crate::config::Config;
use crate::scenario::sumo::Net;

/// Mean and (population) standard deviation.
fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len().max(1) as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n;
    (m, var.sqrt())
}

/// The aggregate over episodes: means with std, and rates in percent.
pub fn aggregate(eps: &[EpisodeResult]) -> Value {
    let f = |g: &dyn Fn(&EpisodeResult) -> f64| {
        let (m, s) = mean_std(&eps.iter().map(g).collect::<Vec<_>>());
        json!({"mean": m, "std": s})
    };
    let rate = |g: &dyn Fn(&EpisodeResult) -> bool| {
        100.0 * eps.iter().filter(|e| g(e)).count() as f64 / eps.len().max(1) as f64
    };
    json!({
        "episodes": eps.len(),
        "score": f(&|e| e.metrics.score),
        "collision_rate": rate(&|e| e.metrics.collision.is_some()),
        "at_fault_collision_rate": rate(&|e| e.metrics.at_fault_collision),
        "off_road_rate": rate(&|e| e.metrics.off_road),
        "ttc_below_1s_rate": rate(&|e| e.metrics.ttc_below_1s),
        "red_light_rate": rate(&|e| e.metrics.ran_red_light),
        "comfortable_rate": rate(&|e| e.metrics.comfortable),
        "progress_ratio": f(&|e| e.metrics.progress_ratio),
        "progress_m": f(&|e| e.metrics.progress_m),
        "speed_limit_score": f(&|e| e.metrics.speed_limit_score),
        "mean_speed": f(&|e| e.metrics.mean_speed),
        "duration_s": f(&|e| e.metrics.duration_s),
    })
}

/// The report.json object.
pub fn to_json(o: &SimOutcome, cfg: &Config) -> Value {
    let sims: Vec<&str> = o.sims.iter().map(|s| s.name()).collect();
    let sim_s: f64 = o.episodes.iter().map(|e| e.metrics.duration_s).sum();
    let plan_s: f64 = o.episodes.iter().map(|e| e.plan_s).sum();
    let plans: usize = o.episodes.iter().map(|e| e.plans).sum();
    json!({
        "planner": o.planner,
        "source": o.source,
        "simulations": sims,
        "simulate": cfg.simulate,
        "aggregate": aggregate(&o.episodes),
        "driven_seconds": sim_s,
        "wall_seconds": o.wall_s,
        "driven_seconds_per_wall_second": sim_s / o.wall_s.max(1e-9),
        "plan_ms_mean": if plans > 0 { 1e3 * plan_s / plans as f64 } else { 0.0 },
        "episodes": o.episodes,
    })
}

fn pm(v: &Value) -> String {
    format!(
        "{:.3} ± {:.3}",
        v["mean"].as_f64().unwrap_or(f64::NAN),
        v["std"].as_f64().unwrap_or(f64::NAN)
    )
}

/// The closed-loop table's header and one row (also used by `scripts/reproduce.sh`).
pub const TABLE_HEADER: &str = "| planner | episodes | score | collisions (%) | at fault (%) | off-road (%) | red light (%) | progress ratio | TTC < 1 s (%) | comfortable (%) | speed-limit score |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|";

pub fn table_row(name: &str, a: &Value) -> String {
    let g = |k: &str| a[k].as_f64().unwrap_or(f64::NAN);
    let s = &a["score"];
    format!(
        "| {name} | {} | {:.1} ± {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {} | {:.1} | {:.1} | {} |",
        a["episodes"],
        s["mean"].as_f64().unwrap_or(f64::NAN),
        s["std"].as_f64().unwrap_or(f64::NAN),
        g("collision_rate"),
        g("at_fault_collision_rate"),
        g("off_road_rate"),
        g("red_light_rate"),
        pm(&a["progress_ratio"]),
        g("ttc_below_1s_rate"),
        g("comfortable_rate"),
        pm(&a["speed_limit_score"]),
    )
}

fn markdown(report: &Value, eps: &[EpisodeResult]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Closed loop: {}\n",
        report["planner"].as_str().unwrap_or("")
    );
    let _ = writeln!(
        s,
        "Source: `{}`; simulations: {}.\n",
        report["source"].as_str().unwrap_or(""),
        report["simulations"]
    );
    let _ = writeln!(s, "{TABLE_HEADER}");
    let _ = writeln!(
        s,
        "{}\n",
        table_row(
            report["planner"].as_str().unwrap_or(""),
            &report["aggregate"]
        )
    );
    let _ = writeln!(
        s,
        "Driven {:.0} s in {:.1} s of wall time ({:.2} driven seconds per wall second, SUMO's run-up to each takeover included); {:.1} ms a plan.\n",
        report["driven_seconds"].as_f64().unwrap_or(0.0),
        report["wall_seconds"].as_f64().unwrap_or(0.0),
        report["driven_seconds_per_wall_second"].as_f64().unwrap_or(0.0),
        report["plan_ms_mean"].as_f64().unwrap_or(0.0),
    );
    let _ = writeln!(s, "| simulation | ego | takeover (s) | ended | score | collision | off-road (m) | red light | progress (m) / SUMO (m) | TTC < 1 s | comfortable | overspeed (m/s) |");
    let _ = writeln!(s, "|---|---|---:|---|---:|---|---:|---|---:|---|---|---:|");
    for e in eps {
        let m = &e.metrics;
        let col = m.collision.as_ref().map_or("-".to_string(), |c| {
            format!(
                "{} ({}{:.1} s)",
                c.kind,
                if c.at_fault { "at fault, " } else { "" },
                c.time_s
            )
        });
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {} | {:.1} | {} | {:.2} | {} | {:.1} / {:.1} | {} | {} | {:.2} |",
            e.simulation,
            e.ego,
            e.takeover_time,
            e.ended,
            m.score,
            col,
            m.max_off_road_m,
            m.ran_red_light,
            m.progress_m,
            m.reference_progress_m,
            m.ttc_below_1s,
            m.comfortable,
            m.mean_overspeed
        );
    }
    s
}

/// A top-down picture of one episode: lanes, SUMO's own path (dashed green), the ego's path
/// (blue) and boxes every second (the ego blue, the others grey, darker later), the collision
/// in red.
pub fn svg(e: &EpisodeResult, net: &Net) -> String {
    // SUMO's path over the same time as the episode.
    let reference = &e.trace.reference[..e.trace.reference.len().min(e.trace.ego.len())];
    let pts: Vec<[f64; 2]> = e
        .trace
        .ego
        .iter()
        .map(|s| [s.x, s.y])
        .chain(reference.iter().copied())
        .collect();
    let pad = 25.0;
    let (mut x0, mut y0, mut x1, mut y1) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    );
    for p in &pts {
        (x0, y0, x1, y1) = (x0.min(p[0]), y0.min(p[1]), x1.max(p[0]), y1.max(p[1]));
    }
    (x0, y0, x1, y1) = (x0 - pad, y0 - pad, x1 + pad, y1 + pad);
    let scale = 600.0 / (x1 - x0).max(y1 - y0).max(1.0);
    let (w, h) = ((x1 - x0) * scale, (y1 - y0) * scale);
    let tx = |p: [f64; 2]| ((p[0] - x0) * scale, (y1 - p[1]) * scale);
    let poly = |line: &[[f64; 2]]| {
        line.iter()
            .map(|&p| {
                let (a, b) = tx(p);
                format!("{a:.1},{b:.1}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let boxp = |c: [f64; 2], hd: f64, l: f64, wd: f64| {
        poly(&crate::geometry::box_corners(c[0], c[1], hd, l, wd))
    };
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\"><rect width=\"100%\" height=\"100%\" fill=\"#fafafa\"/>"
    );
    for l in &net.lanes {
        let b = l.bbox;
        if b[2] < x0 || b[0] > x1 || b[3] < y0 || b[1] > y1 {
            continue;
        }
        let _ = write!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"#ddd\" stroke-width=\"{:.1}\"/>",
            poly(&l.shape),
            l.width * scale
        );
    }
    let n_others = e.trace.others.len().max(1);
    for (k, snap) in e.trace.others.iter().enumerate() {
        let op = 0.15 + 0.6 * (k + 1) as f64 / n_others as f64;
        for a in snap {
            if a.c[0] < x0 || a.c[0] > x1 || a.c[1] < y0 || a.c[1] > y1 {
                continue;
            }
            let _ = write!(
                s,
                "<polygon points=\"{}\" fill=\"#888\" fill-opacity=\"{op:.2}\"/>",
                boxp(a.c, a.heading, a.length, a.width)
            );
        }
    }
    let _ = write!(s, "<polyline points=\"{}\" fill=\"none\" stroke=\"#2a2\" stroke-width=\"2\" stroke-dasharray=\"5,4\"/>", poly(reference));
    let ego: Vec<[f64; 2]> = e.trace.ego.iter().map(|s| [s.x, s.y]).collect();
    let _ = write!(
        s,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#14c\" stroke-width=\"2\"/>",
        poly(&ego)
    );
    for st in e.trace.ego.iter().step_by(10) {
        let _ = write!(
            s,
            "<polygon points=\"{}\" fill=\"none\" stroke=\"#14c\" stroke-width=\"1.5\"/>",
            boxp([st.x, st.y], st.heading, st.length, st.width)
        );
    }
    if e.metrics.collision.is_some() {
        if let Some(st) = e.trace.ego.last() {
            let _ = write!(
                s,
                "<polygon points=\"{}\" fill=\"#e22\" fill-opacity=\"0.8\"/>",
                boxp([st.x, st.y], st.heading, st.length, st.width)
            );
        }
    }
    s.push_str("</svg>");
    s
}

fn html(report: &Value, o: &SimOutcome, md: &str, pictures: usize) -> String {
    let eps = &o.episodes;
    let mut s = String::from("<!doctype html><meta charset=\"utf-8\"><title>planmae simulate</title><style>body{font-family:sans-serif;max-width:1300px;margin:auto}figure{display:inline-block;margin:8px;vertical-align:top}pre{background:#f4f4f4;padding:8px;overflow-x:auto}</style>");
    let _ = write!(
        s,
        "<h1>Closed loop: {}</h1>",
        report["planner"].as_str().unwrap_or("")
    );
    let _ = write!(s, "<p>Blue: the ego's path and its box every second; dashed green: what SUMO's own driver did from the same start; grey: the other vehicles every second (darker = later); red: the ego at a collision.</p>");
    // The worst episodes first (collisions), then the first ones.
    let mut order: Vec<usize> = (0..eps.len()).collect();
    order.sort_by(|&a, &b| {
        eps[a]
            .metrics
            .score
            .total_cmp(&eps[b].metrics.score)
            .then(a.cmp(&b))
    });
    let mut shown: Vec<usize> = order.iter().take(pictures.div_ceil(2)).copied().collect();
    for i in 0..eps.len() {
        if shown.len() >= pictures {
            break;
        }
        if !shown.contains(&i) {
            shown.push(i);
        }
    }
    for &i in &shown {
        let e = &eps[i];
        let net = o.sims[e.sim].net();
        let _ = write!(
            s,
            "<figure>{}<figcaption>{} / {} at {:.1} s: {}, score {:.1}{}</figcaption></figure>",
            svg(e, net),
            e.simulation,
            e.ego,
            e.takeover_time,
            e.ended,
            e.metrics.score,
            e.metrics
                .collision
                .as_ref()
                .map_or(String::new(), |c| format!(
                    ", {}{}",
                    c.kind,
                    if c.at_fault { " (at fault)" } else { "" }
                ))
        );
    }
    let _ = write!(
        s,
        "<pre>{}</pre>",
        md.replace('&', "&amp;").replace('<', "&lt;")
    );
    s
}

/// Writes report.json, report.md and index.html into `dir`.
pub fn write(dir: &Path, o: &SimOutcome, cfg: &Config, pictures: usize) -> Result<Value> {
    std::fs::create_dir_all(dir)?;
    let report = to_json(o, cfg);
    crate::util::write_json(&dir.join("report.json"), &report)?;
    let md = markdown(&report, &o.episodes);
    crate::util::write_atomic(&dir.join("report.md"), md.as_bytes())?;
    let page = html(&report, o, &md, pictures);
    crate::util::write_atomic(&dir.join("index.html"), page.as_bytes())?;
    Ok(report)
}

/// The closed-loop table of several report.json files, one row each (named by the report's
/// planner), best score in bold; written to DIR/closed-loop.md when a directory is given.
pub fn compare(paths: &[std::path::PathBuf], dir: Option<&Path>) -> Result<String> {
    let mut rows: Vec<(String, Value)> = Vec::new();
    for p in paths {
        let text =
            std::fs::read_to_string(p).map_err(|e| anyhow::anyhow!("{}: {e}", p.display()))?;
        let v: Value = serde_json::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{}: not a simulate report.json: {e}", p.display()))?;
        if v["aggregate"]["score"].is_null() {
            anyhow::bail!(
                "{}: no `aggregate.score`: not a simulate report",
                p.display()
            );
        }
        rows.push((
            v["planner"].as_str().unwrap_or("?").to_string(),
            v["aggregate"].clone(),
        ));
    }
    let best = rows
        .iter()
        .map(|r| r.1["score"]["mean"].as_f64().unwrap_or(f64::NAN))
        .fold(f64::NEG_INFINITY, f64::max);
    let mut s = format!("{TABLE_HEADER}\n");
    for (name, a) in &rows {
        let is_best = a["score"]["mean"].as_f64() == Some(best);
        let label = if is_best {
            format!("**{name}**")
        } else {
            name.clone()
        };
        s.push_str(&table_row(&label, a));
        s.push('\n');
    }
    if let Some(d) = dir {
        std::fs::create_dir_all(d)?;
        crate::util::write_atomic(&d.join("closed-loop.md"), s.as_bytes())?;
    }
    Ok(s)
}
