//! PlanTF's state perturbation of the ego: the scene re-centred on a slightly moved ego, so the
//! logged future teaches recovery.

use tch::{Kind, Tensor};

use crate::data::transform::recenter;
use crate::data::Batch;
use crate::eval::collision::{corners, overlap};
use crate::train::dist::batch_rand;

/// Agents considered for the overlap test of a perturbed ego (PlanTF checks the 10 nearest).
const PERTURB_CHECK_AGENTS: i64 = 10;

/// PlanTF state perturbation: with probability `prob` per sample, uniform noise within
/// +-bounds on the ego's x, y, yaw (the scene is re-centred on the perturbed pose, so the logged
/// future teaches recovery), v_lon (clamped at 0), a_lon and steer. Bound 7 (yaw rate) has no
/// column in our ego state and is unused. A perturbation whose ego box would overlap one of the
/// 10 nearest agents is rejected: that sample stays as logged.
pub fn perturb(b: &Batch, prob: f64, bounds: &[f64; 7]) -> Batch {
    let bs = b.size();
    let dev = b.ego_state.device();
    let u = |k: usize| (batch_rand(&[bs], (Kind::Float, dev)) * 2.0 - 1.0) * bounds[k];
    let pose = Tensor::stack(&[u(0), u(1), u(2)], -1);
    // Ego box at the perturbed pose vs agents' boxes at the current frame, in the current frame.
    let ego = &b.ego_state;
    let ego_box = corners(
        &pose.narrow(-1, 0, 2),
        &pose.select(-1, 2),
        &ego.select(-1, 8),
        &ego.select(-1, 9),
    ); // [B, 4, 2]
    let cur = b.agents.select(2, b.agents.size()[2] - 1); // [B, N, D_n]
    let valid = b
        .agents_mask
        .select(2, b.agents_mask.size()[2] - 1)
        .to_kind(Kind::Bool);
    let heading = cur.select(-1, 3).atan2(&cur.select(-1, 2));
    let boxes = corners(
        &cur.narrow(-1, 0, 2),
        &heading,
        &cur.select(-1, 8),
        &cur.select(-1, 9),
    ); // [B, N, 4, 2]
    let dist = cur
        .narrow(-1, 0, 2)
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .masked_fill(&valid.logical_not(), f64::INFINITY);
    let k = PERTURB_CHECK_AGENTS.min(dist.size()[1]);
    let nearest = dist.topk(k, -1, false, true).1; // [B, k]
    let near_valid = valid.gather(1, &nearest, false);
    let near_boxes = boxes.gather(
        1,
        &nearest.view([bs, k, 1, 1]).expand([bs, k, 4, 2], false),
        false,
    );
    let hits = overlap(&ego_box.unsqueeze(1), &near_boxes)
        .logical_and(&near_valid)
        .any_dim(1, false);
    let apply = batch_rand(&[bs], (Kind::Float, dev))
        .lt(prob)
        .logical_and(&hits.logical_not());
    let pose = pose * apply.to_kind(Kind::Float).unsqueeze(-1);
    let mut out = recenter(b, &pose);
    let state = b.ego_state.copy();
    let f = apply.to_kind(Kind::Float);
    let v = (state.select(-1, 3) + u(3) * &f).clamp_min(0.0);
    state.select(-1, 3).copy_(&v);
    state
        .select(-1, 5)
        .copy_(&(state.select(-1, 5) + u(4) * &f));
    state
        .select(-1, 7)
        .copy_(&(state.select(-1, 7) + u(5) * &f));
    out.ego_state = state;
    out
}
