//! SVG pictures written as text: driving scenes with plans (the paper's Figure 3), pretraining
//! reconstructions (Figure 2) and line charts (loss curves, Figure 4). Scene coordinates are
//! metres in the ego frame; the ego heading (+x) is always drawn pointing up and +y to the left,
//! so the picture is a top view without mirroring. Every drawn part carries a `class` so tests
//! and readers can find it. The output has no XML declaration, so it can be inlined into HTML.
//!
//! One file a kind of picture: `scene.rs` (a scene with plans), `recon.rs` (a pretraining
//! reconstruction), `chart.rs` (line charts); this file holds what the pictures share: the view,
//! the metre-to-pixel frame, strokes, the canvas, legends and the scale bar.

mod chart;
mod recon;
mod scene;

pub use chart::{line_chart, line_chart_series, Series};
pub use recon::{render_recon, ReconPicture};
pub use scene::{render_scene, ScenePicture};

use super::xml_escape;
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// An oriented rectangle: centre, heading (radians, from +x towards +y) and size in metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BoxShape {
    pub x: f32,
    pub y: f32,
    pub heading: f32,
    pub length: f32,
    pub width: f32,
}

impl BoxShape {
    /// Corners front-left, front-right, rear-right, rear-left.
    pub fn corners(&self) -> [[f32; 2]; 4] {
        let (s, c) = self.heading.sin_cos();
        let (hl, hw) = (self.length / 2.0, self.width / 2.0);
        [(hl, hw), (hl, -hw), (-hl, -hw), (-hl, hw)]
            .map(|(a, b)| [self.x + c * a - s * b, self.y + s * a + c * b])
    }
}

/// Picture size and zoom. With `span_m` the shorter side of the plot covers that many metres,
/// centred a quarter span ahead of the ego, so pictures of the same scene from two models share
/// one framing; without it the view fits the ego's history, future and plans with a margin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct View {
    pub width_px: u32,
    pub height_px: u32,
    pub span_m: Option<f32>,
}

impl Default for View {
    fn default() -> Self {
        View {
            width_px: 800,
            height_px: 800,
            span_m: None,
        }
    }
}

/// Smallest extent an auto-fitted view covers, so a parked ego does not fill the picture.
const MIN_FIT_SPAN_M: f32 = 20.0;
const FIT_MARGIN: f32 = 0.12;
/// Pixel coordinates are clamped here: far-away padding points must not print as 1e30.
const PX_LIMIT: f32 = 1.0e5;

const LANE: &str = "#a8a8a8";
const ROUTE: &str = "#20a39e";
const AGENT: &str = "#111111";
const HISTORY: &str = "#8a8a8a";
const PREDICTION: &str = "#ff8c1a";
const EGO: &str = "#d62728";
const FUTURE: &str = "#2ca02c";
const PLAN: &str = "#1f5fbf";
const MAGENTA: &str = "#d000d0";
const RECON_TRACK: &str = "#1f77b4";
const RECON_LANE: &str = "#ff7f0e";
const RECON_ROUTE: &str = "#2ca02c";

#[derive(Clone, Copy)]
struct Stroke {
    color: &'static str,
    width: f32,
    dash: Option<&'static str>,
    opacity: f32,
}

impl Stroke {
    const fn solid(color: &'static str, width: f32) -> Self {
        Stroke {
            color,
            width,
            dash: None,
            opacity: 1.0,
        }
    }
    const fn dashed(color: &'static str, width: f32, dash: &'static str) -> Self {
        Stroke {
            color,
            width,
            dash: Some(dash),
            opacity: 1.0,
        }
    }
    const fn alpha(mut self, opacity: f32) -> Self {
        self.opacity = opacity;
        self
    }
    fn attrs(&self) -> String {
        let mut s = format!(
            r#"stroke="{}" stroke-width="{}""#,
            self.color,
            num(self.width)
        );
        if let Some(d) = self.dash {
            let _ = write!(s, r#" stroke-dasharray="{d}""#);
        }
        if self.opacity < 1.0 {
            let _ = write!(s, r#" stroke-opacity="{}""#, num(self.opacity));
        }
        s
    }
}

enum Swatch {
    Line(Stroke),
    Box {
        stroke: &'static str,
        fill: &'static str,
    },
    Diamond(&'static str),
}

/// Formats a pixel quantity with at most two decimals and no trailing zeros.
fn num(v: f32) -> String {
    let v = if v.is_finite() {
        v.clamp(-PX_LIMIT, PX_LIMIT)
    } else {
        0.0
    };
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".into()
    } else {
        s.to_string()
    }
}

fn finite(p: &[f32; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

/// Maps ego-frame metres to pixels inside the plot rectangle.
struct Frame {
    center: [f32; 2],
    scale: f32,
    rect: (f32, f32, f32, f32),
}

impl Frame {
    fn new<'a>(
        view: &View,
        rect: (f32, f32, f32, f32),
        ego: &BoxShape,
        focus: impl Iterator<Item = &'a [f32; 2]>,
    ) -> Self {
        let (_, _, w, h) = rect;
        if let Some(span) = view.span_m.filter(|s| s.is_finite() && *s > 0.0) {
            let (s, c) = if ego.heading.is_finite() {
                ego.heading.sin_cos()
            } else {
                (0.0, 1.0)
            };
            let (ex, ey) = if finite(&[ego.x, ego.y]) {
                (ego.x, ego.y)
            } else {
                (0.0, 0.0)
            };
            let center = [ex + c * span / 4.0, ey + s * span / 4.0];
            return Frame {
                center,
                scale: w.min(h) / span,
                rect,
            };
        }
        let mut lo = [f32::INFINITY; 2];
        let mut hi = [f32::NEG_INFINITY; 2];
        let corners = ego.corners();
        for p in focus.copied().chain(corners).filter(finite) {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if !lo[0].is_finite() {
            lo = [-MIN_FIT_SPAN_M / 2.0; 2];
            hi = [MIN_FIT_SPAN_M / 2.0; 2];
        }
        let center = [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0];
        let ext_x = (hi[0] - lo[0]).max(MIN_FIT_SPAN_M) * (1.0 + 2.0 * FIT_MARGIN);
        let ext_y = (hi[1] - lo[1]).max(MIN_FIT_SPAN_M) * (1.0 + 2.0 * FIT_MARGIN);
        Frame {
            center,
            scale: (h / ext_x).min(w / ext_y),
            rect,
        }
    }

    fn px(&self, p: [f32; 2]) -> (f32, f32) {
        let (x0, y0, w, h) = self.rect;
        (
            x0 + w / 2.0 - (p[1] - self.center[1]) * self.scale,
            y0 + h / 2.0 - (p[0] - self.center[0]) * self.scale,
        )
    }

    fn points(&self, pts: &[[f32; 2]]) -> String {
        let mut s = String::new();
        for p in pts.iter().filter(|p| finite(p)) {
            let (x, y) = self.px(*p);
            if !s.is_empty() {
                s.push(' ');
            }
            let _ = write!(s, "{},{}", num(x), num(y));
        }
        s
    }

    fn metres_per_width(&self) -> f32 {
        self.rect.2 / self.scale
    }
}

/// Collects the SVG body; the clip id is derived from the body so several pictures inlined in one
/// HTML page do not share ids yet the output stays deterministic.
struct Canvas {
    body: String,
    width: u32,
    height: u32,
}

impl Canvas {
    fn new(view: &View) -> Self {
        Canvas {
            body: String::new(),
            width: view.width_px.max(120),
            height: view.height_px.max(120),
        }
    }

    fn polyline(&mut self, f: &Frame, pts: &[[f32; 2]], class: &str, st: Stroke) -> bool {
        if pts.iter().filter(|p| finite(p)).count() < 2 {
            return false;
        }
        let _ = writeln!(
            self.body,
            r#"<polyline class="{class}" points="{}" fill="none" {} stroke-linecap="round" stroke-linejoin="round"/>"#,
            f.points(pts),
            st.attrs()
        );
        true
    }

    fn boxed(
        &mut self,
        f: &Frame,
        b: &BoxShape,
        class: &str,
        stroke: &str,
        fill: &str,
        width: f32,
    ) -> bool {
        if !(finite(&[b.x, b.y])
            && b.heading.is_finite()
            && b.length.is_finite()
            && b.width.is_finite())
        {
            return false;
        }
        let c = b.corners();
        let _ = writeln!(
            self.body,
            r#"<polygon class="{class}" points="{}" fill="{fill}" stroke="{stroke}" stroke-width="{}" stroke-linejoin="round"/>"#,
            f.points(&c),
            num(width)
        );
        let front = [(c[0][0] + c[1][0]) / 2.0, (c[0][1] + c[1][1]) / 2.0];
        let _ = writeln!(
            self.body,
            r#"<polyline class="{class}-heading" points="{}" fill="none" stroke="{stroke}" stroke-width="{}"/>"#,
            f.points(&[[b.x, b.y], front]),
            num(width * 0.7)
        );
        true
    }

    fn diamond(&mut self, center: (f32, f32), r: f32, class: &str, color: &str) {
        let (x, y) = center;
        let _ = writeln!(
            self.body,
            r#"<polygon class="{class}" points="{},{} {},{} {},{} {},{}" fill="{color}" stroke="white" stroke-width="1"/>"#,
            num(x),
            num(y - r),
            num(x + r),
            num(y),
            num(x),
            num(y + r),
            num(x - r),
            num(y)
        );
    }

    fn text(&mut self, x: f32, y: f32, size: f32, class: &str, text: &str, extra: &str) {
        let _ = writeln!(
            self.body,
            r#"<text class="{class}" x="{}" y="{}" font-size="{}"{extra}>{}</text>"#,
            num(x),
            num(y),
            num(size),
            xml_escape(text)
        );
    }

    fn finish(self, clipped: &str, clip_rect: (f32, f32, f32, f32), overlay: &str) -> String {
        let hash = fnv(&[clipped.as_bytes(), self.body.as_bytes(), overlay.as_bytes()]);
        let id = format!("pm-clip-{hash:016x}");
        let (x, y, w, h) = clip_rect;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w0}" height="{h0}" viewBox="0 0 {w0} {h0}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"#,
            w0 = self.width,
            h0 = self.height
        );
        let _ = writeln!(
            s,
            r#"<defs><clipPath id="{id}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath></defs>"#,
            num(x),
            num(y),
            num(w),
            num(h)
        );
        let _ = writeln!(
            s,
            r#"<rect class="background" x="0" y="0" width="{}" height="{}" fill="white"/>"#,
            self.width, self.height
        );
        let _ = writeln!(
            s,
            r##"<rect class="plot-area" x="{}" y="{}" width="{}" height="{}" fill="#fbfbfb" stroke="#cccccc"/>"##,
            num(x),
            num(y),
            num(w),
            num(h)
        );
        let _ = writeln!(s, r#"<g class="scene" clip-path="url(#{id})">"#);
        s.push_str(clipped);
        s.push_str("</g>\n");
        s.push_str(&self.body);
        s.push_str(overlay);
        s.push_str("</svg>\n");
        s
    }
}

fn fnv(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for p in parts {
        for b in p.iter() {
            h ^= *b as u64;
            h = h.wrapping_mul(0x100000001b3);
        }
    }
    h
}

/// Title and note lines above the plot; returns the header height.
fn header(c: &mut Canvas, title: &str, notes: &[String]) -> f32 {
    let mut y = 26.0;
    c.text(12.0, y, 17.0, "title", title, r#" font-weight="bold""#);
    for n in notes {
        y += 17.0;
        c.text(12.0, y, 13.0, "note", n, "");
    }
    y + 10.0
}

fn legend(out: &mut String, x: f32, y: f32, entries: &[(&str, Swatch)]) {
    if entries.is_empty() {
        return;
    }
    let row = 17.0;
    let longest = entries
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0) as f32;
    let w = 44.0 + longest * 6.6;
    let h = 8.0 + row * entries.len() as f32;
    let _ = writeln!(out, r#"<g class="legend">"#);
    let _ = writeln!(
        out,
        r##"<rect x="{}" y="{}" width="{}" height="{}" fill="white" fill-opacity="0.88" stroke="#bbbbbb" rx="3"/>"##,
        num(x),
        num(y),
        num(w),
        num(h)
    );
    for (i, (label, sw)) in entries.iter().enumerate() {
        let cy = y + 4.0 + row * (i as f32 + 0.5);
        let (x0, x1) = (x + 8.0, x + 32.0);
        match sw {
            Swatch::Line(st) => {
                let _ = writeln!(
                    out,
                    r#"<line class="legend-swatch" x1="{}" y1="{}" x2="{}" y2="{}" {}/>"#,
                    num(x0),
                    num(cy),
                    num(x1),
                    num(cy),
                    st.attrs()
                );
            }
            Swatch::Box { stroke, fill } => {
                let _ = writeln!(
                    out,
                    r#"<rect class="legend-swatch" x="{}" y="{}" width="20" height="9" fill="{fill}" stroke="{stroke}" stroke-width="1.5"/>"#,
                    num(x0 + 2.0),
                    num(cy - 4.5)
                );
            }
            Swatch::Diamond(color) => {
                let (cx, r) = ((x0 + x1) / 2.0, 5.5);
                let _ = writeln!(
                    out,
                    r#"<polygon class="legend-swatch" points="{},{} {},{} {},{} {},{}" fill="{color}"/>"#,
                    num(cx),
                    num(cy - r),
                    num(cx + r),
                    num(cy),
                    num(cx),
                    num(cy + r),
                    num(cx - r),
                    num(cy)
                );
            }
        }
        let _ = writeln!(
            out,
            r##"<text x="{}" y="{}" font-size="12" fill="#222222">{}</text>"##,
            num(x + 38.0),
            num(cy + 4.0),
            xml_escape(label)
        );
    }
    out.push_str("</g>\n");
}

/// A 1-2-5 length near a fifth of the plot width, with an arrow showing the ego heading.
fn scale_bar(out: &mut String, f: &Frame) {
    let (x0, y0, w, h) = f.rect;
    let target = f.metres_per_width() / 5.0;
    let len_m = nice_125(target as f64) as f32;
    let len_px = len_m * f.scale;
    let (xe, y) = (x0 + w - 16.0, y0 + h - 16.0);
    let xs = xe - len_px;
    let label = if len_m >= 1.0 {
        format!("{} m", len_m.round() as i64)
    } else {
        format!("{len_m} m")
    };
    let _ = writeln!(out, r#"<g class="scale-bar">"#);
    let _ = writeln!(
        out,
        r##"<rect x="{}" y="{}" width="{}" height="30" fill="white" fill-opacity="0.8"/>"##,
        num(xs - 6.0),
        num(y - 22.0),
        num(len_px + 12.0)
    );
    let _ = writeln!(
        out,
        r##"<polyline points="{},{} {},{} {},{} {},{}" fill="none" stroke="#222222" stroke-width="2"/>"##,
        num(xs),
        num(y - 5.0),
        num(xs),
        num(y),
        num(xe),
        num(y),
        num(xe),
        num(y - 5.0)
    );
    let _ = writeln!(
        out,
        r##"<text x="{}" y="{}" font-size="12" text-anchor="middle" fill="#222222">{}</text>"##,
        num((xs + xe) / 2.0),
        num(y - 8.0),
        xml_escape(&label)
    );
    out.push_str("</g>\n");
    let (ax, ay) = (x0 + 22.0, y0 + h - 14.0);
    let _ = writeln!(
        out,
        r##"<g class="heading-arrow"><polyline points="{},{} {},{}" stroke="#555555" stroke-width="1.5"/><polygon points="{},{} {},{} {},{}" fill="#555555"/><text x="{}" y="{}" font-size="11" fill="#555555">ego +x</text></g>"##,
        num(ax),
        num(ay),
        num(ax),
        num(ay - 22.0),
        num(ax - 4.0),
        num(ay - 20.0),
        num(ax + 4.0),
        num(ay - 20.0),
        num(ax),
        num(ay - 28.0),
        num(ax + 8.0),
        num(ay - 8.0)
    );
}

/// The smallest of 1, 2, 5 times a power of ten that is at least `v`'s order of magnitude.
fn nice_125(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(v.log10().floor());
    let norm = v / mag;
    let m = if norm < 1.5 {
        1.0
    } else if norm < 3.5 {
        2.0
    } else if norm < 7.5 {
        5.0
    } else {
        10.0
    };
    m * mag
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heading_points_up_and_left_is_plus_y() {
        let view = View {
            width_px: 200,
            height_px: 200,
            span_m: Some(40.0),
        };
        let f = Frame::new(
            &view,
            (0.0, 0.0, 200.0, 200.0),
            &BoxShape::default(),
            std::iter::empty(),
        );
        let (x0, y0) = f.px([0.0, 0.0]);
        let (x1, y1) = f.px([10.0, 0.0]);
        let (x2, y2) = f.px([0.0, 10.0]);
        assert!((x1 - x0).abs() < 1e-4 && y1 < y0, "+x must be up");
        assert!(x2 < x0 && (y2 - y0).abs() < 1e-4, "+y must be left");
        assert!((y0 - y1 - 50.0).abs() < 1e-3, "40 m over 200 px is 5 px/m");
    }

    #[test]
    fn fit_contains_focus_points() {
        let view = View::default();
        let pts = [[-30.0f32, 2.0], [60.0, -5.0]];
        let rect = (0.0, 50.0, 800.0, 750.0);
        let f = Frame::new(&view, rect, &BoxShape::default(), pts.iter());
        for p in pts {
            let (x, y) = f.px(p);
            assert!(
                x > rect.0 && x < rect.0 + rect.2 && y > rect.1 && y < rect.1 + rect.3,
                "{p:?} -> {x},{y}"
            );
        }
    }

    #[test]
    fn box_corners_follow_heading() {
        let b = BoxShape {
            x: 1.0,
            y: 2.0,
            heading: std::f32::consts::FRAC_PI_2,
            length: 4.0,
            width: 2.0,
        };
        let c = b.corners();
        assert!(
            (c[0][0] - 0.0).abs() < 1e-5 && (c[0][1] - 4.0).abs() < 1e-5,
            "{c:?}"
        );
    }
}
