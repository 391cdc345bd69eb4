//! Line charts: loss curves and the paper's Figure 4.

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use super::{nice_125, num, xml_escape};

/// One line of a chart. `color` indexes the palette (defaults to the series' position), so a
/// train and a val curve of the same loss can share a colour and differ by dashing.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub dashed: bool,
    pub color: Option<usize>,
}

const PALETTE: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// Solid lines, one colour per series.
pub fn line_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[(String, Vec<(f64, f64)>)],
    log_y: bool,
) -> String {
    let s: Vec<Series> = series
        .iter()
        .enumerate()
        .map(|(i, (n, p))| Series {
            name: n.clone(),
            points: p.clone(),
            dashed: false,
            color: Some(i),
        })
        .collect();
    line_chart_series(title, x_label, y_label, &s, log_y)
}

fn linear_ticks(lo: f64, hi: f64, target: usize) -> (f64, Vec<f64>) {
    let step = nice_125((hi - lo) / target as f64);
    let mut v = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while v <= hi + step * 1e-9 && out.len() < 50 {
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        v += step;
    }
    (step, out)
}

fn fmt_tick(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        let s = format!("{v:.1e}");
        return s.replace(".0e", "e");
    }
    let d = (-step.abs().log10().floor()).clamp(0.0, 6.0) as usize;
    format!("{v:.d$}")
}

/// A chart with axes, grid, ticks and legend. With `log_y` non-positive values are dropped (they
/// have no place on a log axis); non-finite points are always dropped.
pub fn line_chart_series(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_y: bool,
) -> String {
    let (w, h) = (860.0f32, 520.0f32);
    let (ml, mr, mt, mb) = (78.0f32, 230.0f32, 44.0f32, 56.0f32);
    let (px0, py0, pw, ph) = (ml, mt, w - ml - mr, h - mt - mb);
    let keep = |&(x, y): &(f64, f64)| x.is_finite() && y.is_finite() && (!log_y || y > 0.0);
    let pts: Vec<Vec<(f64, f64)>> = series
        .iter()
        .map(|s| s.points.iter().copied().filter(keep).collect())
        .collect();
    let all: Vec<(f64, f64)> = pts.iter().flatten().copied().collect();

    let mut s = String::new();
    chart_frame(
        &mut s,
        (w, h),
        (px0, py0, pw, ph),
        title,
        x_label,
        y_label,
        log_y,
    );
    if all.is_empty() {
        let _ = writeln!(
            s,
            r##"<text class="no-data" x="{}" y="{}" font-size="14" text-anchor="middle" fill="#888888">no data</text>"##,
            num(px0 + pw / 2.0),
            num(py0 + ph / 2.0)
        );
        s.push_str("</svg>\n");
        return s;
    }

    let (xlo, xhi) = x_range(&all);
    let (xstep, xticks) = linear_ticks(xlo, xhi, 6);
    let (ylo, yhi, yticks) = y_axis(&all, log_y);
    let tr = |v: f64| if log_y { v.log10() } else { v };
    let map_x = |x: f64| px0 + ((x - xlo) / (xhi - xlo)) as f32 * pw;
    let map_y = |y: f64| py0 + ph - ((tr(y) - ylo) / (yhi - ylo)) as f32 * ph;
    let map_ty = |t: f64| py0 + ph - ((t - ylo) / (yhi - ylo)) as f32 * ph;

    s.push_str("<g class=\"x-ticks\">\n");
    for &x in &xticks {
        let xp = map_x(x);
        let _ = writeln!(
            s,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#e4e4e4"/><line x1="{0}" y1="{2}" x2="{0}" y2="{3}" stroke="#333333"/><text x="{0}" y="{4}" font-size="11" text-anchor="middle">{5}</text>"##,
            num(xp),
            num(py0),
            num(py0 + ph),
            num(py0 + ph + 5.0),
            num(py0 + ph + 18.0),
            xml_escape(&fmt_tick(x, xstep))
        );
    }
    s.push_str("</g>\n<g class=\"y-ticks\">\n");
    for (t, label) in &yticks {
        let yp = map_ty(*t);
        let _ = writeln!(
            s,
            r##"<line x1="{0}" y1="{2}" x2="{1}" y2="{2}" stroke="#e4e4e4"/><line x1="{3}" y1="{2}" x2="{0}" y2="{2}" stroke="#333333"/><text x="{4}" y="{5}" font-size="11" text-anchor="end">{6}</text>"##,
            num(px0),
            num(px0 + pw),
            num(yp),
            num(px0 - 5.0),
            num(px0 - 8.0),
            num(yp + 4.0),
            xml_escape(label)
        );
    }
    s.push_str("</g>\n");

    draw_series(&mut s, series, &pts, &map_x, &map_y);
    chart_legend(&mut s, series, (px0 + pw + 14.0, py0));
    s.push_str("</g>\n</svg>\n");
    s
}

/// The chart's background, title, plot area and axis labels.
fn chart_frame(
    s: &mut String,
    (w, h): (f32, f32),
    (px0, py0, pw, ph): (f32, f32, f32, f32),
    title: &str,
    x_label: &str,
    y_label: &str,
    log_y: bool,
) {
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"#
    );
    let _ = writeln!(
        s,
        r#"<rect class="background" x="0" y="0" width="{w}" height="{h}" fill="white"/>"#
    );
    let _ = writeln!(
        s,
        r#"<text class="title" x="{}" y="26" font-size="16" font-weight="bold" text-anchor="middle">{}</text>"#,
        num(px0 + pw / 2.0),
        xml_escape(title)
    );
    let _ = writeln!(
        s,
        r##"<rect class="plot-area" x="{}" y="{}" width="{}" height="{}" fill="#fcfcfc" stroke="#333333"/>"##,
        num(px0),
        num(py0),
        num(pw),
        num(ph)
    );
    let _ = writeln!(
        s,
        r#"<text class="x-label" x="{}" y="{}" font-size="13" text-anchor="middle">{}</text>"#,
        num(px0 + pw / 2.0),
        num(h - 14.0),
        xml_escape(x_label)
    );
    let _ = writeln!(
        s,
        r#"<text class="y-label" x="18" y="{}" font-size="13" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>"#,
        num(py0 + ph / 2.0),
        num(py0 + ph / 2.0),
        xml_escape(&if log_y {
            format!("{y_label} (log)")
        } else {
            y_label.to_string()
        })
    );
}

/// The x range of the points, widened when they all share one x.
fn x_range(all: &[(f64, f64)]) -> (f64, f64) {
    let (mut xlo, mut xhi) = all
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
    if xhi - xlo <= 0.0 {
        let pad = if xlo == 0.0 { 1.0 } else { xlo.abs() * 0.1 };
        xlo -= pad;
        xhi += pad;
    }
    (xlo, xhi)
}

/// The y range (log10 of it with `log_y`) and its ticks: positions in that scale and labels.
fn y_axis(all: &[(f64, f64)], log_y: bool) -> (f64, f64, Vec<(f64, String)>) {
    let (ylo_raw, yhi_raw) = all
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    if log_y {
        let mut lo = ylo_raw.log10().floor();
        let mut hi = yhi_raw.log10().ceil();
        if hi <= lo {
            hi = lo + 1.0;
        }
        if hi - lo > 12.0 {
            lo = hi - 12.0;
        }
        let decades = (hi - lo) as i32;
        let mults: &[f64] = if decades <= 2 {
            &[1.0, 2.0, 5.0]
        } else {
            &[1.0]
        };
        let every = ((decades + 5) / 6).max(1);
        let mut ticks = Vec::new();
        for k in (lo as i32)..=(hi as i32) {
            for &m in mults {
                let v = m * 10f64.powi(k);
                if v.log10() <= hi + 1e-9 && (m != 1.0 || (k - lo as i32) % every == 0) {
                    ticks.push((v.log10(), fmt_tick(v, v)));
                }
            }
        }
        (lo, hi, ticks)
    } else {
        let (mut lo, mut hi) = (ylo_raw, yhi_raw);
        if hi - lo <= 0.0 {
            let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
            lo -= pad;
            hi += pad;
        }
        let step = nice_125((hi - lo) / 5.0);
        lo = (lo / step).floor() * step;
        hi = (hi / step).ceil() * step;
        let (step, t) = linear_ticks(lo, hi, 5);
        (
            lo,
            hi,
            t.into_iter().map(|v| (v, fmt_tick(v, step))).collect(),
        )
    }
}

/// Each series as a polyline, with markers when it has few points.
fn draw_series(
    s: &mut String,
    series: &[Series],
    pts: &[Vec<(f64, f64)>],
    map_x: &dyn Fn(f64) -> f32,
    map_y: &dyn Fn(f64) -> f32,
) {
    for (i, (ser, p)) in series.iter().zip(pts).enumerate() {
        let color = PALETTE[ser.color.unwrap_or(i) % PALETTE.len()];
        let dash = if ser.dashed {
            r#" stroke-dasharray="7 4""#
        } else {
            ""
        };
        let coords: Vec<String> = p
            .iter()
            .map(|&(x, y)| format!("{},{}", num(map_x(x)), num(map_y(y))))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline class="series" data-series="{}" points="{}" fill="none" stroke="{color}" stroke-width="2"{dash} stroke-linejoin="round"/>"#,
            xml_escape(&ser.name),
            coords.join(" ")
        );
        if p.len() <= 30 {
            for &(x, y) in p {
                let _ = writeln!(
                    s,
                    r#"<circle class="marker" cx="{}" cy="{}" r="3" fill="{}" stroke="{color}" stroke-width="1.5"/>"#,
                    num(map_x(x)),
                    num(map_y(y)),
                    if ser.dashed { "white" } else { color }
                );
            }
        }
    }
}

/// The legend: a swatch and the name of each series, from `(lx, ly)` down.
fn chart_legend(s: &mut String, series: &[Series], (lx, ly): (f32, f32)) {
    s.push_str("<g class=\"legend\">\n");
    for (i, ser) in series.iter().enumerate() {
        let color = PALETTE[ser.color.unwrap_or(i) % PALETTE.len()];
        let y = ly + 10.0 + 18.0 * i as f32;
        let dash = if ser.dashed {
            r#" stroke-dasharray="7 4""#
        } else {
            ""
        };
        let _ = writeln!(
            s,
            r#"<line class="legend-swatch" x1="{}" y1="{}" x2="{}" y2="{}" stroke="{color}" stroke-width="2"{dash}/><text x="{}" y="{}" font-size="12">{}</text>"#,
            num(lx),
            num(y),
            num(lx + 26.0),
            num(y),
            num(lx + 32.0),
            num(y + 4.0),
            xml_escape(&ser.name)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_range() {
        let (step, t) = linear_ticks(0.0, 1000.0, 5);
        assert_eq!(step, 200.0);
        assert_eq!(t, vec![0.0, 200.0, 400.0, 600.0, 800.0, 1000.0]);
        assert_eq!(fmt_tick(0.25, 0.05), "0.25");
        assert_eq!(fmt_tick(1e-4, 1e-4), "1e-4");
        assert_eq!(nice_125(7.0), 5.0);
        assert_eq!(nice_125(12.0), 10.0);
    }
}
