//! A driving scene with the model's plans and predictions (the paper's Figure 3).

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use super::{
    finite, header, legend, num, scale_bar, xml_escape, BoxShape, Canvas, Frame, Stroke, Swatch,
    View, AGENT, EGO, FUTURE, HISTORY, LANE, PLAN, PREDICTION, ROUTE,
};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScenePicture {
    pub title: String,
    pub lanes: Vec<Vec<[f32; 2]>>,
    /// Signal-controlled lanes and their colour code at the current frame
    /// (`scenario::SignalState::code`: 1 go, 2 caution, 3 stop).
    #[serde(default)]
    pub signals: Vec<(Vec<[f32; 2]>, u8)>,
    pub route: Vec<[f32; 2]>,
    pub agents: Vec<BoxShape>,
    pub agent_histories: Vec<Vec<[f32; 2]>>,
    pub predictions: Vec<Vec<[f32; 2]>>,
    pub ego: BoxShape,
    pub ego_history: Vec<[f32; 2]>,
    pub ego_future: Vec<[f32; 2]>,
    /// Planned trajectories with their probabilities; the driven one is drawn thickest.
    pub plans: Vec<(Vec<[f32; 2]>, f32)>,
    /// Index into `plans` of the plan the planner drives; none: the most probable.
    #[serde(default)]
    pub driven: Option<usize>,
    pub notes: Vec<String>,
}

/// Lane centerlines, then the signalled ones overdrawn dashed in their light's colour.
fn draw_lanes(scene: &mut Canvas, f: &Frame, p: &ScenePicture, entries: &mut Vec<(&str, Swatch)>) {
    let lane = Stroke::solid(LANE, 1.6);
    if p.lanes
        .iter()
        .fold(false, |any, l| scene.polyline(f, l, "lane", lane) | any)
    {
        entries.push(("lane centerline", Swatch::Line(lane)));
    }
    for (code, name, color) in [
        (1, "signal: go", "#33a02c"),
        (2, "signal: caution", "#e6a800"),
        (3, "signal: stop", "#e31a1c"),
    ] {
        let st = Stroke::dashed(color, 4.0, "3 3").alpha(0.6);
        let drawn = p
            .signals
            .iter()
            .filter(|(_, c)| *c == code)
            .fold(false, |any, (l, _)| {
                scene.polyline(f, l, "signal", st) | any
            });
        if drawn {
            entries.push((name, Swatch::Line(st)));
        }
    }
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
    draw_lanes(&mut scene, &f, p, &mut entries);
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

    let best = p.driven.filter(|&i| i < p.plans.len()).or_else(|| {
        p.plans
            .iter()
            .enumerate()
            .filter(|(_, (_, pr))| pr.is_finite())
            .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
            .map(|(i, _)| i)
    });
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
