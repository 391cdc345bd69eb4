//! A pretraining reconstruction (the paper's Figure 2).

use serde::{Deserialize, Serialize};

use super::{
    header, legend, scale_bar, BoxShape, Canvas, Frame, Stroke, Swatch, View, AGENT, LANE, MAGENTA,
    RECON_LANE, RECON_ROUTE, RECON_TRACK,
};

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

pub fn render_recon(p: &ReconPicture, view: &View) -> String {
    let mut c = Canvas::new(view);
    let top = header(&mut c, &p.title, &[]);
    let rect = (
        6.0,
        top,
        c.width as f32 - 12.0,
        (c.height as f32 - top - 6.0).max(60.0),
    );
    let f = Frame::new(view, rect, &p.ego, focus(p));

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

    let lines = [
        (drew_lane_vis, "visible lanes", lane_vis),
        (drew_track_vis, "visible tracks", track_vis),
        (drew_route_vis, "visible route", route_vis),
        (drew_head, "ego history (visible)", ego_head),
        (drew_truth, "masked ground truth", truth(1.6)),
        (drew_lane_rec, "reconstructed lanes (MRR)", lane_rec),
        (drew_track_rec, "reconstructed tracks (MTR)", track_rec),
        (drew_route_rec, "predicted route (MNR)", route_rec),
        (drew_tail_rec, "reconstructed ego tail (ETR)", tail_rec),
    ];
    for (drew, label, st) in lines {
        if drew {
            entries.push((label, Swatch::Line(st)));
        }
    }
    if drew_agents {
        let (stroke, fill) = (AGENT, "none");
        entries.push(("agent", Swatch::Box { stroke, fill }));
    }
    if drew_ego {
        let (stroke, fill) = (MAGENTA, "#f7d0f7");
        entries.push(("ego", Swatch::Box { stroke, fill }));
    }
    let mut overlay = String::new();
    legend(&mut overlay, rect.0 + 8.0, rect.1 + 8.0, &entries);
    scale_bar(&mut overlay, &f);
    c.finish(&scene.body, rect, &overlay)
}

/// The points the auto-fitted view keeps in the picture: everything masked, reconstructed or
/// seen of the tracks, route and ego (the visible lanes are not among them).
fn focus(p: &ReconPicture) -> impl Iterator<Item = &[f32; 2]> {
    p.lanes_masked_truth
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
        .chain(&p.ego_tail_predicted)
}
