//! Reports and pictures of runs: SVG scenes, reconstructions and charts, the paper's tables and
//! the files an evaluation leaves behind. Everything here takes plain Rust data, so it can be
//! tested and reused without a model; callers convert tensors into these types.

pub mod curves;
pub mod svg;
pub mod tables;

pub use curves::{loss_curves_svg, loss_series, LossSeries};
pub use svg::{
    line_chart, line_chart_series, render_recon, render_scene, BoxShape, ReconPicture,
    ScenePicture, Series, View,
};
pub use tables::{
    horizon_table_html, horizon_table_markdown, table1_html, table1_markdown, table2_html,
    table2_markdown, write_comparison, write_report, EvalReport, GroupPart, HorizonMetrics,
    Latency, PlanningMetrics, PredictionMetrics,
};

/// Escapes text for XML and HTML content and attribute values. Control characters that XML 1.0
/// forbids become U+FFFD, so a stray byte in a scenario name cannot make a whole page unreadable.
pub fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}
