//! The paper's tables (Table 1: prediction, planning and collision rate against baselines;
//! Table 2: planning metrics of ablation variants) and the files an evaluation writes:
//! `report.json`, `report.md` and a self-contained `index.html`.

use super::xml_escape;
use crate::util::write_atomic;
use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

/// serde_json writes a NaN metric (a mean over no samples) as `null`; reading it back as NaN
/// keeps such a report loadable, and the tables print it as "NaN".
fn nan_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Errors of the single best-ADE mode (`min*`) and of the driven mode (`top*`: the minimum-risk
/// one, or the most probable where the report's `selection` is `score`), metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanningMetrics {
    #[serde(rename = "minADE", deserialize_with = "nan_if_null")]
    pub min_ade: f64,
    #[serde(rename = "minFDE", deserialize_with = "nan_if_null")]
    pub min_fde: f64,
    #[serde(rename = "topADE", deserialize_with = "nan_if_null")]
    pub top_ade: f64,
    #[serde(rename = "topFDE", deserialize_with = "nan_if_null")]
    pub top_fde: f64,
    /// The most probable mode's, where the planner drives another one (`selection` = risk).
    #[serde(
        rename = "topADE_by_score",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub top_ade_by_score: Option<f64>,
    #[serde(
        rename = "topFDE_by_score",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub top_fde_by_score: Option<f64>,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PredictionMetrics {
    #[serde(rename = "minADE", deserialize_with = "nan_if_null")]
    pub min_ade: f64,
    #[serde(rename = "minFDE", deserialize_with = "nan_if_null")]
    pub min_fde: f64,
}

/// The metrics cut at one horizon; `collision_rate` is in percent.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HorizonMetrics {
    pub planning: PlanningMetrics,
    pub prediction: Option<PredictionMetrics>,
    pub collision_rate: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub logged_collision_rate: Option<f64>,
}

/// Comfort of the top plan and of the logged future over the whole horizon: mean absolute jerk
/// (m/s^3) and the largest absolute lateral acceleration (m/s^2), averaged over scenes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Comfort {
    #[serde(deserialize_with = "nan_if_null")]
    pub plan_mean_abs_jerk: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub plan_max_lat_acc: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub logged_mean_abs_jerk: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub logged_max_lat_acc: f64,
}

/// Planning errors of the scenes of one part of [`EgoMotion`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MotionPart {
    pub scenes: usize,
    #[serde(rename = "minADE", deserialize_with = "nan_if_null")]
    pub min_ade: f64,
    #[serde(rename = "topADE", deserialize_with = "nan_if_null")]
    pub top_ade: f64,
}

/// Planning at the full horizon split by the ego's current speed (standing: below
/// `standing_below_mps`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EgoMotion {
    pub standing_below_mps: f64,
    pub standing: MotionPart,
    pub moving: MotionPart,
}

/// Planning at the full horizon of one scene group (`SampleMeta::group`) of the split.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GroupPart {
    pub group: String,
    pub scenes: usize,
    /// The group's minADE, minFDE, topADE, topFDE, keyed as the report's `planning`.
    #[serde(flatten)]
    pub planning: PlanningMetrics,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Latency {
    pub median: f64,
    pub p90: f64,
}

/// `report.json` of one evaluation. `prediction` is `None` for a model without a prediction head
/// (Vanilla IL); rates are percent; `logged_collision_rate` is the logged ego future's own rate,
/// a sanity check of the data and of the collision test.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EvalReport {
    pub name: String,
    pub checkpoint: String,
    pub data: String,
    pub split: String,
    pub num_scenes: usize,
    pub planning: PlanningMetrics,
    pub prediction: Option<PredictionMetrics>,
    #[serde(deserialize_with = "nan_if_null")]
    pub collision_rate: f64,
    /// The collision rate with the ego heading from the smoothed path rather than from each
    /// step's direction (absent in reports older than the key).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision_rate_smoothed_heading: Option<f64>,
    pub logged_collision_rate: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comfort: Option<Comfort>,
    /// Absent in reports older than the key.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ego_motion: Option<EgoMotion>,
    /// Planning per scene group, in order of first appearance (absent in older reports).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub by_group: Vec<GroupPart>,
    /// Keyed "1s", "2s", ...; ordered by the number of seconds when shown.
    #[serde(default)]
    pub horizons: BTreeMap<String, HorizonMetrics>,
    pub scenes_per_s: Option<f64>,
    pub latency_ms: Option<Latency>,
    /// How the driven plan was chosen: "score" (the paper) or "risk"; absent in older reports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub selection: Option<String>,
}

impl EvalReport {
    pub fn load(path: &Path) -> Result<Self> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let de = &mut serde_json::Deserializer::from_str(&text);
        serde_path_to_error::deserialize(de)
            .with_context(|| format!("parsing eval report {}", path.display()))
    }

    /// Horizons in order of their length in seconds (so "10s" follows "9s").
    pub fn horizons_sorted(&self) -> Vec<(&str, &HorizonMetrics)> {
        let mut v: Vec<(&str, &HorizonMetrics)> =
            self.horizons.iter().map(|(k, m)| (k.as_str(), m)).collect();
        v.sort_by(|a, b| {
            horizon_seconds(a.0)
                .total_cmp(&horizon_seconds(b.0))
                .then(a.0.cmp(b.0))
        });
        v
    }
}

fn horizon_seconds(key: &str) -> f64 {
    key.trim()
        .trim_end_matches('s')
        .trim()
        .parse()
        .unwrap_or(f64::INFINITY)
}

/// The label of the top-level metrics' horizon: the longest horizon of the reports if they agree,
/// the paper's "5s" when none lists horizons.
fn full_horizon(reports: &[EvalReport]) -> String {
    let longest: Vec<Option<&str>> = reports
        .iter()
        .map(|r| r.horizons_sorted().last().map(|(k, _)| *k))
        .collect();
    match longest.iter().flatten().next() {
        None => "5s".into(),
        Some(first) if longest.iter().all(|k| k.is_none_or(|k| k == *first)) => first.to_string(),
        Some(_) => "full horizon".into(),
    }
}

const DECIMALS: usize = 3;

fn fmt(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else {
        format!("{v:.DECIMALS$}")
    }
}

/// Marks the lowest value of a column as it is printed, so values that print alike tie and are
/// all marked. A lone row has nothing to be best against and is not marked.
fn best_of(col: &[Option<f64>]) -> Vec<bool> {
    let printed: Vec<Option<(f64, String)>> = col
        .iter()
        .map(|v| v.filter(|v| v.is_finite()).map(|v| (v, fmt(v))))
        .collect();
    if col.len() < 2 {
        return vec![false; col.len()];
    }
    let min = printed
        .iter()
        .flatten()
        .map(|(_, s)| s.parse::<f64>().unwrap_or(f64::INFINITY))
        .fold(f64::INFINITY, f64::min);
    printed
        .iter()
        .map(|p| {
            p.as_ref()
                .is_some_and(|(_, s)| s.parse::<f64>().ok() == Some(min))
        })
        .collect()
}

#[derive(Clone, Copy, PartialEq)]
enum Markup {
    Markdown,
    Html,
}

impl Markup {
    fn cell(self, v: Option<f64>, best: bool) -> String {
        match (v, best, self) {
            (None, _, _) => "-".into(),
            (Some(v), true, Markup::Markdown) => format!("**{}**", fmt(v)),
            (Some(v), true, Markup::Html) => format!("<b>{}</b>", fmt(v)),
            (Some(v), false, _) => fmt(v),
        }
    }
    fn text(self, s: &str) -> String {
        match self {
            Markup::Markdown => md_escape(s),
            Markup::Html => xml_escape(s),
        }
    }
}

fn md_escape(s: &str) -> String {
    s.replace('\\', "\\\\")
        .replace('|', "\\|")
        .replace('*', "\\*")
        .replace('<', "\\<")
        .replace(['\n', '\r'], " ")
}

/// Rows of names and value columns, with each column's best marked.
fn cells(names: &[String], cols: &[Vec<Option<f64>>], m: Markup) -> Vec<Vec<String>> {
    let best: Vec<Vec<bool>> = cols.iter().map(|c| best_of(c)).collect();
    names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let mut row = vec![m.text(n)];
            row.extend(cols.iter().zip(&best).map(|(c, b)| m.cell(c[i], b[i])));
            row
        })
        .collect()
}

/// Text in the first `left` columns, numbers (right-aligned) after them.
fn markdown_aligned(header: &[String], rows: &[Vec<String>], left: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "| {} |", header.join(" | "));
    let _ = writeln!(
        s,
        "|{}",
        header
            .iter()
            .enumerate()
            .map(|(i, _)| if i < left { "---|" } else { "---:|" })
            .collect::<String>()
    );
    for r in rows {
        let _ = writeln!(s, "| {} |", r.join(" | "));
    }
    s
}

fn markdown(header: &[String], rows: &[Vec<String>]) -> String {
    markdown_aligned(header, rows, 1)
}

fn table1_columns(reports: &[EvalReport]) -> Vec<Vec<Option<f64>>> {
    let col = |f: &dyn Fn(&EvalReport) -> Option<f64>| reports.iter().map(f).collect::<Vec<_>>();
    vec![
        col(&|r| r.prediction.map(|p| p.min_ade)),
        col(&|r| r.prediction.map(|p| p.min_fde)),
        col(&|r| Some(r.planning.min_ade)),
        col(&|r| Some(r.planning.min_fde)),
        col(&|r| Some(r.planning.top_ade)),
        col(&|r| Some(r.planning.top_fde)),
        col(&|r| Some(r.collision_rate)),
    ]
}

fn table2_columns(reports: &[EvalReport]) -> Vec<Vec<Option<f64>>> {
    table1_columns(reports)[2..6].to_vec()
}

fn names(reports: &[EvalReport]) -> Vec<String> {
    reports.iter().map(|r| r.name.clone()).collect()
}

/// Table 1's layout with a one-row header (markdown has no column groups): prediction and planning
/// at the full horizon, then collision rate in percent; the lowest value per column in bold.
pub fn table1_markdown(reports: &[EvalReport]) -> String {
    let h = full_horizon(reports);
    let header: Vec<String> = [
        "Method".to_string(),
        format!("Pred. minADE@{h}"),
        format!("Pred. minFDE@{h}"),
        format!("Plan minADE@{h}"),
        format!("Plan minFDE@{h}"),
        format!("Plan topADE@{h}"),
        format!("Plan topFDE@{h}"),
        "Collision rate (%)".to_string(),
    ]
    .into();
    markdown(
        &header,
        &cells(&names(reports), &table1_columns(reports), Markup::Markdown),
    )
}

pub fn table2_markdown(reports: &[EvalReport]) -> String {
    let header: Vec<String> = ["Variant", "minADE", "minFDE", "topADE", "topFDE"]
        .map(String::from)
        .into();
    markdown(
        &header,
        &cells(&names(reports), &table2_columns(reports), Markup::Markdown),
    )
}

fn html_rows(rows: &[Vec<String>]) -> String {
    let mut s = String::from("<tbody>\n");
    for r in rows {
        s.push_str("<tr>");
        for (i, c) in r.iter().enumerate() {
            let _ = write!(
                s,
                "{}{c}{}",
                if i == 0 { "<th scope=\"row\">" } else { "<td>" },
                if i == 0 { "</th>" } else { "</td>" }
            );
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</tbody>\n");
    s
}

/// Table 1 with the paper's grouped two-row header.
pub fn table1_html(reports: &[EvalReport]) -> String {
    let h = xml_escape(&full_horizon(reports));
    let mut s = String::from("<table class=\"table1\">\n<thead>\n");
    let _ = writeln!(
        s,
        "<tr><th rowspan=\"2\">Method</th><th colspan=\"2\">Prediction @{h}</th><th colspan=\"4\">Planning @{h}</th><th rowspan=\"2\">Collision<br/>rate (%)</th></tr>"
    );
    s.push_str("<tr><th>minADE</th><th>minFDE</th><th>minADE</th><th>minFDE</th><th>topADE</th><th>topFDE</th></tr>\n</thead>\n");
    s.push_str(&html_rows(&cells(
        &names(reports),
        &table1_columns(reports),
        Markup::Html,
    )));
    s.push_str("</table>\n");
    s
}

pub fn table2_html(reports: &[EvalReport]) -> String {
    let mut s = String::from("<table class=\"table2\">\n<thead>\n");
    s.push_str("<tr><th>Variant</th><th>minADE</th><th>minFDE</th><th>topADE</th><th>topFDE</th></tr>\n</thead>\n");
    s.push_str(&html_rows(&cells(
        &names(reports),
        &table2_columns(reports),
        Markup::Html,
    )));
    s.push_str("</table>\n");
    s
}

const HORIZON_HEADER: [&str; 8] = [
    "Horizon",
    "Plan minADE",
    "Plan minFDE",
    "Plan topADE",
    "Plan topFDE",
    "Pred. minADE",
    "Pred. minFDE",
    "Collision rate (%)",
];

fn horizon_rows(r: &EvalReport, m: Markup) -> Vec<Vec<String>> {
    r.horizons_sorted()
        .into_iter()
        .map(|(k, h)| {
            let vals = [
                Some(h.planning.min_ade),
                Some(h.planning.min_fde),
                Some(h.planning.top_ade),
                Some(h.planning.top_fde),
                h.prediction.map(|p| p.min_ade),
                h.prediction.map(|p| p.min_fde),
                h.collision_rate,
            ];
            let mut row = vec![m.text(k)];
            row.extend(vals.iter().map(|v| m.cell(*v, false)));
            row
        })
        .collect()
}

/// Metrics cut at each horizon (1 s .. 5 s), to see where errors grow.
pub fn horizon_table_markdown(r: &EvalReport) -> String {
    markdown(
        &HORIZON_HEADER.map(String::from),
        &horizon_rows(r, Markup::Markdown),
    )
}

pub fn horizon_table_html(r: &EvalReport) -> String {
    let mut s = String::from("<table class=\"horizons\">\n<thead>\n<tr>");
    for h in HORIZON_HEADER {
        let _ = write!(s, "<th>{h}</th>");
    }
    s.push_str("</tr>\n</thead>\n");
    s.push_str(&html_rows(&horizon_rows(r, Markup::Html)));
    s.push_str("</table>\n");
    s
}

const METRIC_NOTE: &str = "minADE and minFDE are the ADE and FDE of the single mode with the lowest ADE to the \
logged future, as the paper defines them (so minFDE is not the lowest FDE over modes, unlike PlanTF's separate \
minima); topADE and topFDE are those of the mode the planner drives: the mode of least expected ADE to the others under the model's probabilities (selection risk, the default), or the most probable mode (selection score, the paper's topADE; the name then ends in +score). Collision rate is the percentage of scenes whose \
best-ADE plan overlaps an agent's logged future box.";

fn summary_lines(r: &EvalReport) -> Vec<(String, String)> {
    let mut v = vec![
        ("checkpoint".to_string(), r.checkpoint.clone()),
        ("data".to_string(), r.data.clone()),
        ("split".to_string(), r.split.clone()),
        ("scenes".to_string(), r.num_scenes.to_string()),
    ];
    if r.selection.as_deref() == Some("risk") {
        let by = |x: Option<f64>| x.map(fmt).unwrap_or_else(|| "-".into());
        v.push((
            "driven plan".into(),
            format!(
                "the minimum-risk mode (--select risk, the default); the most probable mode's topADE {}, topFDE {}",
                by(r.planning.top_ade_by_score),
                by(r.planning.top_fde_by_score)
            ),
        ));
    }
    if let Some(l) = r.logged_collision_rate {
        v.push((
            "logged-future collision rate".into(),
            format!("{} % (data sanity: should be near 0)", fmt(l)),
        ));
    }
    if let Some(c) = r.collision_rate_smoothed_heading {
        v.push((
            "collision rate, smoothed heading".into(),
            format!("{} %", fmt(c)),
        ));
    }
    if let Some(c) = r.comfort {
        v.push((
            "top plan comfort".into(),
            format!(
                "mean |jerk| {} m/s^3, max |lateral acc| {} m/s^2 (logged future: {}, {})",
                fmt(c.plan_mean_abs_jerk),
                fmt(c.plan_max_lat_acc),
                fmt(c.logged_mean_abs_jerk),
                fmt(c.logged_max_lat_acc)
            ),
        ));
    }
    if let Some(m) = r.ego_motion {
        v.push((
            format!("ego standing (< {} m/s) / moving", m.standing_below_mps),
            format!(
                "{} / {} scenes: planning minADE {} / {}, topADE {} / {}",
                m.standing.scenes,
                m.moving.scenes,
                fmt(m.standing.min_ade),
                fmt(m.moving.min_ade),
                fmt(m.standing.top_ade),
                fmt(m.moving.top_ade)
            ),
        ));
    }
    if r.by_group.len() > 1 {
        for g in &r.by_group {
            v.push((
                format!("scene group {}", g.group),
                format!(
                    "{} scenes: planning minADE {}, minFDE {}, topADE {}, topFDE {}",
                    g.scenes,
                    fmt(g.planning.min_ade),
                    fmt(g.planning.min_fde),
                    fmt(g.planning.top_ade),
                    fmt(g.planning.top_fde)
                ),
            ));
        }
    }
    if let Some(t) = r.scenes_per_s {
        v.push(("throughput".into(), format!("{t:.1} scenes/s")));
    }
    if let Some(l) = r.latency_ms {
        v.push((
            "latency".into(),
            format!("median {:.2} ms, p90 {:.2} ms", l.median, l.p90),
        ));
    }
    v
}

const CSS: &str = "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;margin:2em;color:#222;max-width:1200px}\
table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #ccc;padding:4px 10px;text-align:right}\
th[scope=row],thead th{text-align:center}tbody th{text-align:left;font-weight:normal}thead{background:#f2f2f2}\
figure{display:inline-block;margin:1em 1em 1em 0;vertical-align:top}figcaption{font-size:90%;color:#444;max-width:800px}\
dl{display:grid;grid-template-columns:max-content auto;gap:2px 12px}dt{font-weight:bold}dd{margin:0;font-family:monospace}\
.note{font-size:90%;color:#444;max-width:900px}";

fn html_page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        xml_escape(title)
    )
}

fn file_stem(caption: &str) -> String {
    let s: String = caption
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    let s: Vec<&str> = s.split('-').filter(|p| !p.is_empty()).collect();
    let s = s.join("-");
    s.chars().take(48).collect()
}

/// Writes `report.json`, `report.md`, `index.html` (tables and the pictures inline) and each
/// picture as `figures/NN-caption.svg`, every file atomically so a reader never sees half a report.
pub fn write_report(dir: &Path, report: &EvalReport, pictures: &[(String, String)]) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let json = serde_json::to_string_pretty(report)?;
    write_atomic(&dir.join("report.json"), format!("{json}\n").as_bytes())?;
    let one = std::slice::from_ref(report);

    let mut md = format!("# Evaluation: {}\n\n", md_escape(&report.name));
    for (k, v) in summary_lines(report) {
        let _ = writeln!(md, "- {k}: {}", md_escape(&v));
    }
    let _ = write!(
        md,
        "\n## Prediction and planning\n\n{}\n",
        table1_markdown(one)
    );
    if !report.horizons.is_empty() {
        let _ = write!(md, "## By horizon\n\n{}\n", horizon_table_markdown(report));
    }
    let _ = writeln!(md, "## Metrics\n\n{METRIC_NOTE}");
    if !pictures.is_empty() {
        md.push_str("\n## Pictures\n\n");
    }

    let mut html = format!("<h1>Evaluation: {}</h1>\n<dl>\n", xml_escape(&report.name));
    for (k, v) in summary_lines(report) {
        let _ = writeln!(
            html,
            "<dt>{}</dt><dd>{}</dd>",
            xml_escape(&k),
            xml_escape(&v)
        );
    }
    let _ = write!(
        html,
        "</dl>\n<h2>Prediction and planning</h2>\n{}",
        table1_html(one)
    );
    if !report.horizons.is_empty() {
        let _ = write!(html, "<h2>By horizon</h2>\n{}", horizon_table_html(report));
    }
    let _ = writeln!(html, "<p class=\"note\">{}</p>", xml_escape(METRIC_NOTE));
    if !pictures.is_empty() {
        html.push_str("<h2>Pictures</h2>\n");
    }
    let mut written = Vec::with_capacity(pictures.len());
    for (i, (caption, svg)) in pictures.iter().enumerate() {
        let stem = file_stem(caption);
        let name = if stem.is_empty() {
            format!("{i:02}.svg")
        } else {
            format!("{i:02}-{stem}.svg")
        };
        write_atomic(&dir.join("figures").join(&name), svg.as_bytes())?;
        written.push(name.clone());
        let _ = writeln!(
            md,
            "![{}](figures/{name})",
            md_escape(caption).replace(['[', ']'], "")
        );
        let _ = writeln!(
            html,
            "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>",
            svg.trim(),
            xml_escape(caption)
        );
    }
    remove_stale_figures(&dir.join("figures"), &written)?;
    write_atomic(&dir.join("report.md"), md.as_bytes())?;
    write_atomic(
        &dir.join("index.html"),
        html_page(&format!("Evaluation: {}", report.name), &html).as_bytes(),
    )?;
    Ok(())
}

/// A report rewritten into the same directory must not keep an earlier run's pictures beside
/// its own: removes the `NN-*.svg` / `NN.svg` files it did not just write (nothing else).
fn remove_stale_figures(figures: &Path, keep: &[String]) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(figures) else {
        return Ok(());
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let ours = name.ends_with(".svg")
            && name.len() >= 6
            && name.as_bytes()[..2].iter().all(u8::is_ascii_digit)
            && matches!(name.as_bytes()[2], b'-' | b'.');
        if ours && !keep.contains(&name) {
            std::fs::remove_file(e.path())
                .with_context(|| format!("removing the stale picture {}", e.path().display()))?;
        }
    }
    Ok(())
}

/// Reports evaluated on different data, splits or scene counts are not comparable row by row;
/// the comparison says so instead of silently bolding across them.
fn comparability_warning(reports: &[EvalReport]) -> Option<String> {
    let first = reports.first()?;
    let differs = reports.iter().any(|r| {
        r.data != first.data || r.split != first.split || r.num_scenes != first.num_scenes
    });
    differs.then(|| "Warning: these reports were not all evaluated on the same data, split and number of scenes.".to_string())
}

/// Writes `comparison.md` and `comparison.html`: the reports in Table 1 and Table 2 layouts, plus
/// which checkpoint and data each row came from.
pub fn write_comparison(dir: &Path, reports: &[EvalReport], title: &str) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let warning = comparability_warning(reports);

    let mut md = format!("# {}\n\n", md_escape(title));
    if let Some(w) = &warning {
        let _ = writeln!(md, "> {w}\n");
    }
    let _ = write!(
        md,
        "## Table 1: prediction and planning\n\n{}\n",
        table1_markdown(reports)
    );
    let _ = write!(md, "## Table 2: planning\n\n{}\n", table2_markdown(reports));
    md.push_str("## Runs\n\n");
    let run_header: Vec<String> = ["Name", "Checkpoint", "Data", "Split", "Scenes"]
        .map(String::from)
        .into();
    let run_rows: Vec<Vec<String>> = reports
        .iter()
        .map(|r| {
            vec![
                md_escape(&r.name),
                md_escape(&r.checkpoint),
                md_escape(&r.data),
                md_escape(&r.split),
                r.num_scenes.to_string(),
            ]
        })
        .collect();
    md.push_str(&markdown_aligned(&run_header, &run_rows, 4));
    let _ = writeln!(md, "\n{METRIC_NOTE}");

    let mut html = format!("<h1>{}</h1>\n", xml_escape(title));
    if let Some(w) = &warning {
        let _ = writeln!(html, "<p class=\"note\"><b>{}</b></p>", xml_escape(w));
    }
    let _ = write!(
        html,
        "<h2>Table 1: prediction and planning</h2>\n{}",
        table1_html(reports)
    );
    let _ = write!(html, "<h2>Table 2: planning</h2>\n{}", table2_html(reports));
    html.push_str("<h2>Runs</h2>\n<table class=\"runs\">\n<thead><tr><th>Name</th><th>Checkpoint</th><th>Data</th><th>Split</th><th>Scenes</th></tr></thead>\n");
    let run_rows: Vec<Vec<String>> = reports
        .iter()
        .map(|r| {
            vec![
                xml_escape(&r.name),
                xml_escape(&r.checkpoint),
                xml_escape(&r.data),
                xml_escape(&r.split),
                r.num_scenes.to_string(),
            ]
        })
        .collect();
    html.push_str(&html_rows(&run_rows));
    html.push_str("</table>\n");
    let _ = writeln!(html, "<p class=\"note\">{}</p>", xml_escape(METRIC_NOTE));

    write_atomic(&dir.join("comparison.md"), md.as_bytes())?;
    write_atomic(
        &dir.join("comparison.html"),
        html_page(title, &html).as_bytes(),
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn best_marks_printed_ties_and_skips_missing() {
        assert_eq!(
            best_of(&[Some(0.5), None, Some(0.3), Some(0.3004)]),
            vec![false, false, true, true]
        );
        assert_eq!(best_of(&[Some(0.1)]), vec![false]);
        assert_eq!(best_of(&[None, None]), vec![false, false]);
        assert_eq!(best_of(&[Some(f64::NAN), Some(2.0)]), vec![false, true]);
    }

    #[test]
    fn horizons_sort_by_seconds() {
        let mut r = EvalReport::default();
        for k in ["10s", "2s", "1s", "9s"] {
            r.horizons.insert(k.into(), HorizonMetrics::default());
        }
        let keys: Vec<&str> = r.horizons_sorted().into_iter().map(|(k, _)| k).collect();
        assert_eq!(keys, ["1s", "2s", "9s", "10s"]);
        assert_eq!(full_horizon(&[r]), "10s");
        assert_eq!(full_horizon(&[EvalReport::default()]), "5s");
    }
}
