//! Collision of a planned trajectory with the logged agents, as oriented boxes, in tensors.
//!
//! The ego box follows the plan with heading from the direction of travel (atan2 of step
//! differences, the previous heading kept while nearly stopped, 0 = the current heading before
//! the first move); agents use their logged future poses and their current length/width. A
//! scene collides when any future step overlaps any valid agent at that step (separating-axis
//! test; touching counts).

use tch::{Kind, Tensor};

/// Headings along a path [.., T, 2] that starts at the origin with heading 0.
pub fn path_headings(path: &Tensor) -> Tensor {
    let zero = path.narrow(-2, 0, 1).zeros_like();
    let prev = Tensor::cat(
        &[&zero, &path.narrow(-2, 0, path.size()[path.dim() - 2] - 1)],
        -2,
    );
    let step = path - prev;
    let moving = step
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .gt(1e-4);
    let raw = step.select(-1, 1).atan2(&step.select(-1, 0));
    // Hold the last moving heading through stops: cummax of the index of the last moving step.
    let t = path.size()[path.dim() - 2];
    let idx = Tensor::arange(t, (Kind::Int64, path.device())).expand_as(&moving);
    let held = (idx.shallow_clone() * moving.to_kind(Kind::Int64)
        + moving.logical_not().to_kind(Kind::Int64) * -1)
        .cummax(-1)
        .0;
    let raw0 = Tensor::cat(&[&raw.narrow(-1, 0, 1).zeros_like(), &raw], -1); // index shift: -1 -> 0
    raw0.gather(-1, &(held + 1), false)
}

/// Corners [.., 4, 2] of boxes given centre [.., 2], heading [..], length [..], width [..].
pub fn corners(center: &Tensor, heading: &Tensor, length: &Tensor, width: &Tensor) -> Tensor {
    let (c, s) = (heading.cos(), heading.sin());
    let (hl, hw) = (length / 2.0, width / 2.0);
    let signs = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)];
    let pts: Vec<Tensor> = signs
        .iter()
        .map(|(a, b)| {
            let lx = &hl * *a;
            let ly = &hw * *b;
            let x = center.select(-1, 0) + &c * &lx - &s * &ly;
            let y = center.select(-1, 1) + &s * &lx + &c * &ly;
            Tensor::stack(&[x, y], -1)
        })
        .collect();
    Tensor::stack(&pts, -2)
}

/// Separating-axis overlap of box corner sets a, b [.., 4, 2] (broadcasting) -> [..] bool.
pub fn overlap(a: &Tensor, b: &Tensor) -> Tensor {
    let edge_normals = |p: &Tensor| {
        let e1 = p.select(-2, 1) - p.select(-2, 0);
        let e2 = p.select(-2, 2) - p.select(-2, 1);
        let n = |e: &Tensor| Tensor::stack(&[-e.select(-1, 1), e.select(-1, 0)], -1);
        Tensor::stack(&[n(&e1), n(&e2)], -2) // [.., 2, 2]
    };
    let shape = broadcast(&a.size(), &b.size(), 2);
    let axes = Tensor::cat(
        &[
            edge_normals(a).expand(shape.as_slice(), false),
            edge_normals(b).expand(shape.as_slice(), false),
        ],
        -2,
    ); // [.., 4, 2]
       // Projections [.., 4 axes, 4 corners]
    let pa = axes.matmul(&a.transpose(-1, -2));
    let pb = axes.matmul(&b.transpose(-1, -2));
    let (amin, amax) = (pa.amin(-1, false), pa.amax(-1, false));
    let (bmin, bmax) = (pb.amin(-1, false), pb.amax(-1, false));
    let tol = 1e-6;
    let separated = amax
        .lt_tensor(&(bmin - tol))
        .logical_or(&bmax.lt_tensor(&(amin - tol)));
    separated.any_dim(-1, false).logical_not()
}

/// Broadcast shape of two [.., 4, 2] tensors with the last two dims replaced by [k, 2].
fn broadcast(a: &[i64], b: &[i64], k: i64) -> Vec<i64> {
    let (la, lb) = (a.len() - 2, b.len() - 2);
    let n = la.max(lb);
    let mut out = Vec::with_capacity(n + 2);
    for i in 0..n {
        let da = if i + la >= n { a[i + la - n] } else { 1 };
        let db = if i + lb >= n { b[i + lb - n] } else { 1 };
        out.push(da.max(db));
    }
    out.extend([k, 2]);
    out
}

/// Whether the ego following `plan` [B, T, 2] hits any agent: `agents_future` [B, N, T, 3]
/// (x, y, heading), `agents_future_mask` [B, N, T], agent sizes `agent_len`, `agent_wid` [B, N],
/// ego size `ego_len`, `ego_wid` [B]. Returns [B] bool.
pub fn collides(
    plan: &Tensor,
    agents_future: &Tensor,
    agents_future_mask: &Tensor,
    agent_len: &Tensor,
    agent_wid: &Tensor,
    ego_len: &Tensor,
    ego_wid: &Tensor,
) -> Tensor {
    let heading = path_headings(plan); // [B, T]
    collides_with_heading(
        plan,
        &heading,
        agents_future,
        agents_future_mask,
        agent_len,
        agent_wid,
        ego_len,
        ego_wid,
    )
}

/// Frames averaged by [`smoothed_headings`]: 0.5 s at 10 Hz.
pub const SMOOTHING_FRAMES: i64 = 5;

/// Headings of a path [B, T, 2] (starting after the origin) taken from the path smoothed by a
/// centred moving average of [`SMOOTHING_FRAMES`] frames (the origin included, the ends
/// replicated): a metre of wiggle between two points no longer turns the box sideways.
pub fn smoothed_headings(path: &Tensor) -> Tensor {
    let t = path.size()[1];
    let with_origin = Tensor::cat(&[&path.narrow(1, 0, 1).zeros_like(), path], 1);
    let k = SMOOTHING_FRAMES;
    let x = with_origin.transpose(1, 2); // [B, 2, T + 1]
    let padded = x.pad([k / 2, k / 2], "replicate", None);
    let smooth = padded
        .avg_pool1d([k], [1], [0], false, true)
        .transpose(1, 2); // [B, T + 1, 2]
    let smooth = &smooth - smooth.narrow(1, 0, 1);
    path_headings(&smooth.narrow(1, 1, t))
}

/// [`collides`] with the ego's headings given ([B, T]).
#[allow(clippy::too_many_arguments)]
pub fn collides_with_heading(
    plan: &Tensor,
    heading: &Tensor,
    agents_future: &Tensor,
    agents_future_mask: &Tensor,
    agent_len: &Tensor,
    agent_wid: &Tensor,
    ego_len: &Tensor,
    ego_wid: &Tensor,
) -> Tensor {
    let t = plan.size()[1];
    let ego = corners(
        plan,
        heading,
        &ego_len.unsqueeze(-1).expand_as(heading),
        &ego_wid.unsqueeze(-1).expand_as(heading),
    ); // [B, T, 4, 2]
    let af = agents_future.narrow(2, 0, t);
    let len = agent_len.unsqueeze(-1).expand_as(&af.select(-1, 0));
    let wid = agent_wid.unsqueeze(-1).expand_as(&af.select(-1, 0));
    let ag = corners(&af.narrow(-1, 0, 2), &af.select(-1, 2), &len, &wid); // [B, N, T, 4, 2]
    let hit = overlap(&ego.unsqueeze(1), &ag); // [B, N, T]
    hit.logical_and(&agents_future_mask.narrow(2, 0, t).to_kind(Kind::Bool))
        .flatten(1, 2)
        .any_dim(1, false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn box_(x: f64, y: f64, h: f64, l: f64, w: f64) -> Tensor {
        let f = |v: f64| Tensor::from_slice(&[v as f32]);
        corners(
            &Tensor::from_slice(&[x as f32, y as f32]).reshape([1, 2]),
            &f(h),
            &f(l),
            &f(w),
        )
    }

    fn hit(a: &Tensor, b: &Tensor) -> bool {
        overlap(a, b).int64_value(&[0]) != 0
    }

    #[test]
    fn rotated_boxes_that_just_touch_and_just_miss() {
        let a = box_(0.0, 0.0, 0.0, 4.0, 2.0);
        assert!(
            hit(&a, &box_(0.0, 2.0, 0.0, 4.0, 2.0)),
            "side by side, touching"
        );
        assert!(!hit(&a, &box_(0.0, 2.01, 0.0, 4.0, 2.0)));
        let h = 2f64.sqrt() / 2.0;
        assert!(
            hit(&a, &box_(2.0 + h - 1e-4, 0.0, PI / 4.0, 1.0, 1.0)),
            "diamond corner touches the front"
        );
        assert!(!hit(&a, &box_(2.0 + h + 0.01, 0.0, PI / 4.0, 1.0, 1.0)));
        // Near the corner of A, a 45-degree box misses although the axis-aligned bounding boxes overlap.
        assert!(!hit(&a, &box_(2.0 + 0.6, 1.0 + 0.6, PI / 4.0, 1.0, 1.0)));
        assert!(hit(&a, &box_(1.0, 0.5, 0.3, 1.0, 1.0)), "inside");
    }

    #[test]
    fn headings_follow_the_path_and_hold_through_stops() {
        // Moves +x, stops (repeats its point), then moves +y.
        let path =
            Tensor::from_slice(&[1.0f32, 0.0, 2.0, 0.0, 2.0, 0.0, 2.0, 1.0]).reshape([1, 4, 2]);
        let h = Vec::<f32>::try_from(path_headings(&path).flatten(0, -1)).unwrap();
        assert!(h[0].abs() < 1e-6 && h[1].abs() < 1e-6 && h[2].abs() < 1e-6);
        assert!((h[3] as f64 - PI / 2.0).abs() < 1e-6);
        // Never moving: heading stays 0.
        let still = Tensor::zeros([1, 3, 2], (Kind::Float, tch::Device::Cpu));
        assert!(path_headings(&still).abs().max().double_value(&[]) < 1e-9);
    }

    #[test]
    fn plan_through_an_agent_collides_only_when_the_agent_is_there() {
        // Ego plan along +x at 1 m/step for 5 steps; an agent parked at x = 3.
        let plan =
            Tensor::from_slice(&[1.0f32, 0., 2., 0., 3., 0., 4., 0., 5., 0.]).reshape([1, 5, 2]);
        let af = Tensor::from_slice(&[3.0f32, 0.0, 0.0])
            .reshape([1, 1, 1, 3])
            .repeat([1, 1, 5, 1]);
        let one = Tensor::ones([1, 1], (Kind::Float, tch::Device::Cpu));
        let e = Tensor::from_slice(&[4.0f32]);
        let w = Tensor::from_slice(&[2.0f32]);
        let valid = Tensor::ones([1, 1, 5], (Kind::Bool, tch::Device::Cpu));
        assert_eq!(
            collides(&plan, &af, &valid, &one, &one, &e, &w).int64_value(&[0]),
            1
        );
        // The agent is 3 m to the side: no collision; invalid frames never collide.
        let side = &af + Tensor::from_slice(&[0.0f32, 3.0, 0.0]);
        assert_eq!(
            collides(&plan, &side, &valid, &one, &one, &e, &w).int64_value(&[0]),
            0
        );
        let invalid = valid.zeros_like();
        assert_eq!(
            collides(&plan, &af, &invalid, &one, &one, &e, &w).int64_value(&[0]),
            0
        );
    }
}
