//! SVG pictures written as text: driving scenes with plans (the paper's Figure 3), pretraining
//! reconstructions (Figure 2) and line charts (loss curves, Figure 4). Scene coordinates are
//! metres in the ego frame; the ego heading (+x) is always drawn pointing up and +y to the left,
//! so the picture is a top view without mirroring. Every drawn part carries a `class` so tests
//! and readers can find it. The output has no XML declaration, so it can be inlined into HTML.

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

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScenePicture {
    pub title: String,
    pub lanes: Vec<Vec<[f32; 2]>>,
    pub route: Vec<[f32; 2]>,
    pub agents: Vec<BoxShape>,
    pub agent_histories: Vec<Vec<[f32; 2]>>,
    pub predictions: Vec<Vec<[f32; 2]>>,
    pub ego: BoxShape,
    pub ego_history: Vec<[f32; 2]>,
    pub ego_future: Vec<[f32; 2]>,
    /// Planned trajectories with their probabilities; the most probable is drawn thickest.
    pub plans: Vec<(Vec<[f32; 2]>, f32)>,
    pub notes: Vec<String>,
}

/// A pretraining reconstruction: what the encoder saw, the ground truth of what was masked and
/// what the decoders put back, for lanes (MRR), tracks (MTR), the route (MNR) and the ego tail (ETR).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReconPicture {
    pub title: String,
    pub lanes_visible: Vec<Vec<[f32; 2]>>,
    pub lanes_masked_truth: Vec<Vec<[f32; 2]>>,
    pub lanes_reconstructed: Vec<Vec<[f32; 2]>>,
    pub tracks_visible: Vec<Vec<[f32; 2]>>,
    pub tracks_masked_truth: Vec<Vec<[f32; 2]>>,
    pub tracks_reconstructed: Vec<Vec<[f32; 2]>>,
    pub route_visible: Vec<[f32; 2]>,
    pub route_truth: Vec<[f32; 2]>,
    pub route_predicted: Vec<[f32; 2]>,
    pub ego_head: Vec<[f32; 2]>,
    pub ego_tail_truth: Vec<[f32; 2]>,
    pub ego_tail_predicted: Vec<[f32; 2]>,
    pub ego: BoxShape,
    pub agents: Vec<BoxShape>,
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

pub fn render_scene(p: &ScenePicture, view: &View) -> String {
    let mut c = Canvas::new(view);
    let top = header(&mut c, &p.title, &p.notes);
    let rect = (
        6.0,
        top,
        c.width as f32 - 12.0,
        (c.height as f32 - top - 6.0).max(60.0),
    );
    let plan_pts = p.plans.iter().flat_map(|(t, _)| t.iter());
    let focus = p
        .ego_history
        .iter()
        .chain(p.ego_future.iter())
        .chain(plan_pts);
    let f = Frame::new(view, rect, &p.ego, focus);

    let mut scene = Canvas {
        body: String::new(),
        width: c.width,
        height: c.height,
    };
    let mut entries: Vec<(&str, Swatch)> = Vec::new();
    let lane = Stroke::solid(LANE, 1.6);
    if p.lanes
        .iter()
        .fold(false, |any, l| scene.polyline(&f, l, "lane", lane) | any)
    {
        entries.push(("lane centerline", Swatch::Line(lane)));
    }
    let route = Stroke::dashed(ROUTE, 3.0, "9 6").alpha(0.75);
    if scene.polyline(&f, &p.route, "route", route) {
        entries.push(("route", Swatch::Line(route)));
    }
    let hist = Stroke::solid(HISTORY, 1.0);
    if p.agent_histories.iter().fold(false, |any, h| {
        scene.polyline(&f, h, "agent-history", hist) | any
    }) {
        entries.push(("agent history", Swatch::Line(hist)));
    }
    let pred = Stroke::solid(PREDICTION, 1.3).alpha(0.85);
    if p.predictions.iter().fold(false, |any, t| {
        scene.polyline(&f, t, "prediction", pred) | any
    }) {
        entries.push(("predicted agents", Swatch::Line(pred)));
    }
    if p.agents.iter().fold(false, |any, a| {
        scene.boxed(&f, a, "agent", AGENT, "#ffffff", 1.3) | any
    }) {
        entries.push((
            "agent",
            Swatch::Box {
                stroke: AGENT,
                fill: "#ffffff",
            },
        ));
    }
    let ego_hist = Stroke::solid(EGO, 2.2);
    if scene.polyline(&f, &p.ego_history, "ego-history", ego_hist) {
        entries.push(("ego history", Swatch::Line(ego_hist)));
    }

    let best = p
        .plans
        .iter()
        .enumerate()
        .filter(|(_, (_, pr))| pr.is_finite())
        .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
        .map(|(i, _)| i);
    let mut order: Vec<usize> = (0..p.plans.len()).filter(|i| Some(*i) != best).collect();
    order.extend(best);
    let mut labels = String::new();
    let mut any_plan = false;
    for i in order {
        let (traj, prob) = &p.plans[i];
        let is_best = Some(i) == best;
        let st = if is_best {
            Stroke::solid(PLAN, 3.6)
        } else {
            Stroke::solid(PLAN, 1.8).alpha(0.55)
        };
        let class = if is_best { "plan best" } else { "plan" };
        if scene.polyline(&f, traj, class, st) {
            any_plan = true;
            if let Some(end) = traj.iter().rev().find(|q| finite(q)) {
                let (x, y) = f.px(*end);
                let _ = writeln!(
                    labels,
                    r#"<text class="plan-prob" x="{}" y="{}" font-size="{}" fill="{PLAN}" stroke="white" stroke-width="3" paint-order="stroke" font-weight="{}">{}</text>"#,
                    num(x + 5.0),
                    num(y - 4.0),
                    if is_best { 13 } else { 11 },
                    if is_best { "bold" } else { "normal" },
                    xml_escape(&format!("{prob:.2}"))
                );
            }
        }
    }
    let future = Stroke::solid(FUTURE, 2.2);
    if scene.polyline(&f, &p.ego_future, "ego-future", future) {
        entries.push(("logged future", Swatch::Line(future)));
    }
    if any_plan {
        entries.push((
            "plans, labelled with p",
            Swatch::Line(Stroke::solid(PLAN, 3.0)),
        ));
    }
    if scene.boxed(&f, &p.ego, "ego", EGO, "#f6c6c6", 1.8) {
        let r = (p.ego.width * f.scale * 0.35).clamp(4.0, 9.0);
        scene.diamond(f.px([p.ego.x, p.ego.y]), r, "ego-marker", EGO);
        entries.push(("ego", Swatch::Diamond(EGO)));
    }
    scene.body.push_str(&labels);

    let mut overlay = String::new();
    legend(&mut overlay, rect.0 + 8.0, rect.1 + 8.0, &entries);
    scale_bar(&mut overlay, &f);
    c.finish(&scene.body, rect, &overlay)
}

pub fn render_recon(p: &ReconPicture, view: &View) -> String {
    let mut c = Canvas::new(view);
    let top = header(&mut c, &p.title, &[]);
    let rect = (
        6.0,
        top,
        c.width as f32 - 12.0,
        (c.height as f32 - top - 6.0).max(60.0),
    );
    let focus = p
        .lanes_masked_truth
        .iter()
        .chain(&p.lanes_reconstructed)
        .chain(&p.tracks_visible)
        .chain(&p.tracks_masked_truth)
        .chain(&p.tracks_reconstructed)
        .flatten()
        .chain(p.route_visible.iter())
        .chain(&p.route_truth)
        .chain(&p.route_predicted)
        .chain(&p.ego_head)
        .chain(&p.ego_tail_truth)
        .chain(&p.ego_tail_predicted);
    let f = Frame::new(view, rect, &p.ego, focus);

    let mut scene = Canvas {
        body: String::new(),
        width: c.width,
        height: c.height,
    };
    let mut entries: Vec<(&str, Swatch)> = Vec::new();
    let many = |scene: &mut Canvas, lines: &[Vec<[f32; 2]>], class: &str, st: Stroke| {
        lines
            .iter()
            .fold(false, |any, l| scene.polyline(&f, l, class, st) | any)
    };
    let lane_vis = Stroke::solid(LANE, 1.6);
    let track_vis = Stroke::solid("#555555", 1.6);
    let route_vis = Stroke::solid("#8fd19e", 3.0);
    let ego_head = Stroke::solid("#555555", 2.2);
    let truth = |w: f32| Stroke::dashed("#000000", w, "5 4");
    let drew_lane_vis = many(&mut scene, &p.lanes_visible, "lane-visible", lane_vis);
    let drew_route_vis = scene.polyline(&f, &p.route_visible, "route-visible", route_vis);
    let drew_track_vis = many(&mut scene, &p.tracks_visible, "track-visible", track_vis);
    let drew_head = scene.polyline(&f, &p.ego_head, "ego-head", ego_head);
    let lane_rec = Stroke::solid(RECON_LANE, 2.0).alpha(0.9);
    let track_rec = Stroke::solid(RECON_TRACK, 2.0).alpha(0.9);
    let route_rec = Stroke::solid(RECON_ROUTE, 2.6).alpha(0.9);
    let tail_rec = Stroke::solid(MAGENTA, 2.4).alpha(0.9);
    let drew_lane_rec = many(&mut scene, &p.lanes_reconstructed, "lane-recon", lane_rec);
    let drew_track_rec = many(
        &mut scene,
        &p.tracks_reconstructed,
        "track-recon",
        track_rec,
    );
    let drew_route_rec = scene.polyline(&f, &p.route_predicted, "route-recon", route_rec);
    let drew_tail_rec = scene.polyline(&f, &p.ego_tail_predicted, "ego-tail-recon", tail_rec);
    let mut drew_truth = many(&mut scene, &p.lanes_masked_truth, "lane-truth", truth(1.4));
    drew_truth |= many(
        &mut scene,
        &p.tracks_masked_truth,
        "track-truth",
        truth(1.4),
    );
    drew_truth |= scene.polyline(&f, &p.route_truth, "route-truth", truth(1.8));
    drew_truth |= scene.polyline(&f, &p.ego_tail_truth, "ego-tail-truth", truth(1.8));
    let drew_agents = p.agents.iter().fold(false, |any, a| {
        scene.boxed(&f, a, "agent", AGENT, "none", 1.3) | any
    });
    let drew_ego = scene.boxed(&f, &p.ego, "ego", MAGENTA, "#f7d0f7", 1.8);

    let flags = [
        (drew_lane_vis, "visible lanes", Swatch::Line(lane_vis)),
        (drew_track_vis, "visible tracks", Swatch::Line(track_vis)),
        (drew_route_vis, "visible route", Swatch::Line(route_vis)),
        (drew_head, "ego history (visible)", Swatch::Line(ego_head)),
        (drew_truth, "masked ground truth", Swatch::Line(truth(1.6))),
        (
            drew_lane_rec,
            "reconstructed lanes (MRR)",
            Swatch::Line(lane_rec),
        ),
        (
            drew_track_rec,
            "reconstructed tracks (MTR)",
            Swatch::Line(track_rec),
        ),
        (
            drew_route_rec,
            "predicted route (MNR)",
            Swatch::Line(route_rec),
        ),
        (
            drew_tail_rec,
            "reconstructed ego tail (ETR)",
            Swatch::Line(tail_rec),
        ),
        (
            drew_agents,
            "agent",
            Swatch::Box {
                stroke: AGENT,
                fill: "none",
            },
        ),
        (
            drew_ego,
            "ego",
            Swatch::Box {
                stroke: MAGENTA,
                fill: "#f7d0f7",
            },
        ),
    ];
    for (drew, label, sw) in flags {
        if drew {
            entries.push((label, sw));
        }
    }
    let mut overlay = String::new();
    legend(&mut overlay, rect.0 + 8.0, rect.1 + 8.0, &entries);
    scale_bar(&mut overlay, &f);
    c.finish(&scene.body, rect, &overlay)
}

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
    let (xstep, xticks) = linear_ticks(xlo, xhi, 6);

    let (ylo_raw, yhi_raw) = all
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let tr = |v: f64| if log_y { v.log10() } else { v };
    let (ylo, yhi, yticks): (f64, f64, Vec<(f64, String)>) = if log_y {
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
    };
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

    for (i, (ser, p)) in series.iter().zip(&pts).enumerate() {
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

    let (lx, ly) = (px0 + pw + 14.0, py0);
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
    s.push_str("</g>\n</svg>\n");
    s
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
    fn ticks_are_round_and_cover_range() {
        let (step, t) = linear_ticks(0.0, 1000.0, 5);
        assert_eq!(step, 200.0);
        assert_eq!(t, vec![0.0, 200.0, 400.0, 600.0, 800.0, 1000.0]);
        assert_eq!(fmt_tick(0.25, 0.05), "0.25");
        assert_eq!(fmt_tick(1e-4, 1e-4), "1e-4");
        assert_eq!(nice_125(7.0), 5.0);
        assert_eq!(nice_125(12.0), 10.0);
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
