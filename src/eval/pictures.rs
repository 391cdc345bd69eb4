//! Samples and model outputs -> the report layer's picture types. Runs on a handful of
//! single-sample batches for the report, so reading tensors into vectors here is fine.

use tch::{Kind, Tensor};

use crate::data::Batch;
use crate::model::ModelOutput;
use crate::report::svg::{BoxShape, ScenePicture};

fn points(xy: &Tensor, mask: &Tensor) -> Vec<[f32; 2]> {
    // xy [T, >=2], mask [T]
    let keep = mask.to_kind(Kind::Bool).nonzero().squeeze_dim(1);
    let sel = xy.index_select(0, &keep).narrow(-1, 0, 2).contiguous();
    let v = Vec::<f32>::try_from(sel.flatten(0, -1)).unwrap_or_default();
    v.chunks(2).map(|c| [c[0], c[1]]).collect()
}

fn all_points(xy: &Tensor) -> Vec<[f32; 2]> {
    let v =
        Vec::<f32>::try_from(xy.narrow(-1, 0, 2).contiguous().flatten(0, -1)).unwrap_or_default();
    v.chunks(2).map(|c| [c[0], c[1]]).collect()
}

/// The box of an agent from its feature row (features::mod: x, y, cos h, sin h, .., length, width).
pub fn agent_box(row: &[f32]) -> BoxShape {
    BoxShape {
        x: row[0],
        y: row[1],
        heading: row[3].atan2(row[2]),
        length: row[8],
        width: row[9],
    }
}

/// The picture of sample 0 of `b` with the model's last-level output: lanes, route, agents at
/// the current frame with their histories and top predictions, the ego's history (red), logged
/// future (green) and top-3 plans (blue) with their probabilities, the driven mode `driven`
/// (thickest) among them.
pub fn scene_picture(
    b: &Batch,
    out: &ModelOutput,
    driven: i64,
    title: String,
    notes: Vec<String>,
) -> ScenePicture {
    let last = out.last();
    let mut p = ScenePicture {
        title,
        notes,
        ..Default::default()
    };
    let map = b.map.get(0);
    let mm = b.map_mask.get(0);
    for l in 0..map.size()[0] {
        let pts = points(&map.get(l), &mm.get(l));
        if pts.len() >= 2 {
            // The signal column (features::mod) is the same at every point of a lane.
            let signal = map.get(l).get(0).double_value(&[7]).round() as u8;
            if signal > 0 {
                p.signals.push((pts.clone(), signal));
            }
            p.lanes.push(pts);
        }
    }
    p.route = points(&b.route.get(0), &b.route_mask.get(0));
    let agents = b.agents.get(0);
    let am = b.agents_mask.get(0);
    let h = agents.size()[1];
    let has_pred = last.agents_traj.size()[2] > 0;
    for a in 0..agents.size()[0] {
        let cur_valid = am.get(a).get(h - 1).int64_value(&[]) != 0;
        if !cur_valid {
            continue;
        }
        let row = Vec::<f32>::try_from(agents.get(a).get(h - 1)).unwrap_or_default();
        p.agents.push(agent_box(&row));
        p.agent_histories.push(points(&agents.get(a), &am.get(a)));
        if has_pred {
            let best = last
                .agents_scores
                .get(0)
                .get(a)
                .argmax(0, false)
                .int64_value(&[]);
            p.predictions
                .push(all_points(&last.agents_traj.get(0).get(a).get(best)));
        }
    }
    let es = Vec::<f32>::try_from(b.ego_state.get(0)).unwrap_or_default();
    p.ego = BoxShape {
        x: es[0],
        y: es[1],
        heading: es[2],
        length: es[8],
        width: es[9],
    };
    p.ego_history = points(&b.ego_history.get(0), &b.ego_history_mask.get(0));
    p.ego_future = points(&b.ego_future.get(0), &b.ego_future_mask.get(0));
    let probs = last.ego_scores.get(0).softmax(-1, Kind::Float);
    let m = probs.size()[0];
    let (top, idx) = probs.topk(3.min(m), 0, true, true);
    let mut top = Vec::<f32>::try_from(top).unwrap_or_default();
    let mut idx = Vec::<i64>::try_from(idx).unwrap_or_default();
    if !idx.contains(&driven) {
        idx.push(driven);
        top.push(probs.double_value(&[driven]) as f32);
    }
    for (pr, i) in top.iter().zip(&idx) {
        p.plans
            .push((all_points(&last.ego_traj.get(0).get(*i)), *pr));
    }
    p.driven = idx.iter().position(|&i| i == driven);
    p
}
