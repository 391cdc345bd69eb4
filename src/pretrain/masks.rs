//! The masking rules of the four Plan-MAE tasks, as pure tensor functions of a batch.
//! Randomness comes from libtorch's generator, which the training engine seeds per step.
//!
//! - MTR: agents that are real (some valid frame) and whose history path is at least
//!   `min_length` m long get one contiguous span of round(ratio * T_h) history frames masked;
//!   the current frame is never masked (the author's code: the anchor stays visible).
//! - MRR: lane pieces that are real and at least `min_length` m long get one contiguous span of
//!   round(ratio * valid points) points masked (halves round up) (100 of 200 for a full piece: the paper's
//!   "100 points within the middle 200").
//! - MNR: the encoder sees the first `input_points` route points (nearest the ego); the next
//!   `target_points` are the targets.

use tch::{Kind, Tensor};

pub use crate::config::SpanPlacement;

/// Which entries a masking task hides and which it scores.
#[derive(Debug)]
pub struct TaskMask {
    /// Entries the encoder still sees (a subset of the valid ones).
    pub visible: Tensor,
    /// Valid entries hidden from the encoder: the reconstruction targets.
    pub target: Tensor,
    /// Elements (agents, lanes, samples) the task applies to.
    pub eligible: Tensor,
}

/// Path length [..] of points [.., T, >=2] over consecutive valid frames `mask` [.., T].
pub fn path_length(xy: &Tensor, mask: &Tensor) -> Tensor {
    let t = xy.size()[xy.dim() - 2];
    let p = xy.narrow(-1, 0, 2);
    let step = (p.narrow(-2, 1, t - 1) - p.narrow(-2, 0, t - 1))
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .sqrt();
    let m = mask.to_kind(Kind::Float);
    let both = m.narrow(-1, 1, t - 1) * m.narrow(-1, 0, t - 1);
    (step * both).sum_dim_intlist(-1, false, Kind::Float)
}

/// A contiguous span [start, start + len) per element over an axis of `size`, `start` in
/// [lo, hi - len] as `place` says (uniform for `Random`; `len`, `hi` are [..] integer tensors).
fn span(
    shape: &[i64],
    size: i64,
    lo: i64,
    hi: &Tensor,
    len: &Tensor,
    place: SpanPlacement,
    device: tch::Device,
) -> Tensor {
    let room = (hi - len - lo + 1).clamp_min(1).to_kind(Kind::Float);
    let offset = match place {
        SpanPlacement::Random => (crate::train::dist::batch_rand(shape, (Kind::Float, device))
            * &room)
            .floor()
            .minimum(&(&room - 1.0)),
        SpanPlacement::Start => room.zeros_like(),
        SpanPlacement::Middle => ((&room - 1.0) / 2.0).floor(),
        SpanPlacement::End => &room - 1.0,
    };
    let start = offset + lo as f64;
    let idx = Tensor::arange(size, (Kind::Float, device));
    let start = start.unsqueeze(-1);
    let end = &start + len.to_kind(Kind::Float).unsqueeze(-1);
    idx.ge_tensor(&start).logical_and(&idx.lt_tensor(&end))
}

/// MTR on `agents` [B, N, H, D_n] with `mask` [B, N, H]; H = T_h + 1 (the last is current).
pub fn mtr(
    agents: &Tensor,
    mask: &Tensor,
    ratio: f64,
    min_length: f64,
    place: SpanPlacement,
) -> TaskMask {
    let (b, n, h) = (mask.size()[0], mask.size()[1], mask.size()[2]);
    let th = h - 1;
    let len_frames = ((ratio * th as f64 + 0.5).floor() as i64).clamp(1, th);
    let mask = mask.to_kind(Kind::Bool);
    let real = mask.any_dim(-1, false);
    let eligible = real.logical_and(&path_length(agents, &mask).ge(min_length));
    let dev = agents.device();
    let hi = Tensor::full([b, n], th, (Kind::Int64, dev));
    let len = Tensor::full([b, n], len_frames, (Kind::Int64, dev));
    let in_span = span(&[b, n], h, 0, &hi, &len, place, dev).logical_and(&eligible.unsqueeze(-1));
    TaskMask {
        visible: mask.logical_and(&in_span.logical_not()),
        target: mask.logical_and(&in_span),
        eligible,
    }
}

/// MRR on lane pieces `map` [B, M, P, D_m] with `mask` [B, M, P], points `spacing` m apart.
pub fn mrr(
    mask: &Tensor,
    spacing: f64,
    ratio: f64,
    min_length: f64,
    place: SpanPlacement,
) -> TaskMask {
    let (b, m, p) = (mask.size()[0], mask.size()[1], mask.size()[2]);
    let mask = mask.to_kind(Kind::Bool);
    let n_valid = mask
        .to_kind(Kind::Int64)
        .sum_dim_intlist(-1, false, Kind::Int64); // [B, M]
    let length = (n_valid.to_kind(Kind::Float) - 1.0).clamp_min(0.0) * spacing;
    let eligible = n_valid.gt(0).logical_and(&length.ge(min_length - 1e-6));
    let len = (n_valid.to_kind(Kind::Float) * ratio + 0.5)
        .floor()
        .to_kind(Kind::Int64)
        .clamp_min(1);
    // Valid points of a piece are contiguous from index 0, so the span stays inside them.
    let in_span = span(&[b, m], p, 0, &n_valid, &len, place, mask.device())
        .logical_and(&eligible.unsqueeze(-1));
    TaskMask {
        visible: mask.logical_and(&in_span.logical_not()),
        target: mask.logical_and(&in_span),
        eligible,
    }
}

/// MNR on `route_mask` [B, R]: the first `input` points visible, the next `target` scored.
pub fn mnr(route_mask: &Tensor, input: i64, target: i64) -> TaskMask {
    let r = route_mask.size()[1];
    let mask = route_mask.to_kind(Kind::Bool);
    let idx = Tensor::arange(r, (Kind::Int64, mask.device()));
    let visible = mask.logical_and(&idx.lt(input));
    let tgt = mask.logical_and(&idx.ge(input).logical_and(&idx.lt(input + target)));
    let eligible = tgt
        .any_dim(-1, false)
        .logical_and(&visible.any_dim(-1, false));
    TaskMask {
        visible,
        target: tgt,
        eligible,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::Device;

    fn count(t: &Tensor) -> i64 {
        t.to_kind(Kind::Int64).sum(Kind::Int64).int64_value(&[])
    }

    /// Agents moving along x at `speed` m/frame for H frames; agent 2 is padding.
    fn agents(speeds: &[f32], h: i64) -> (Tensor, Tensor) {
        let n = speeds.len() as i64;
        let t = Tensor::arange(h, (Kind::Float, Device::Cpu));
        let x = Tensor::from_slice(speeds).unsqueeze(-1) * t.unsqueeze(0); // [N, H]
        let a = Tensor::zeros([1, n, h, 13], (Kind::Float, Device::Cpu));
        a.select(-1, 0).copy_(&x.unsqueeze(0));
        let m = Tensor::ones([1, n, h], (Kind::Bool, Device::Cpu));
        let _ = m.select(1, 2).fill_(0);
        (a * m.unsqueeze(-1).to_kind(Kind::Float), m)
    }

    #[test]
    fn mtr_masks_exactly_half_the_history_of_long_real_tracks() {
        tch::manual_seed(3);
        // 41 frames: agent 0 drives 40 m, agent 1 only 4 m (short), agent 2 is padding.
        let (a, m) = agents(&[1.0, 0.1, 1.0], 41);
        for _ in 0..20 {
            let t = mtr(&a, &m, 0.5, 15.0, SpanPlacement::Random);
            assert_eq!(
                Vec::<bool>::try_from(t.eligible.flatten(0, -1)).unwrap(),
                vec![true, false, false]
            );
            assert_eq!(count(&t.target.select(1, 0)), 20, "T_h / 2 frames");
            assert_eq!(
                count(&t.target.select(1, 1)) + count(&t.target.select(1, 2)),
                0
            );
            assert_eq!(
                count(&t.target.select(-1, 40)),
                0,
                "the current frame is never masked"
            );
            // One contiguous span: exactly two edges in the 0/1 sequence (or one at the start).
            let row = Vec::<bool>::try_from(t.target.select(1, 0).flatten(0, -1)).unwrap();
            let edges = row.windows(2).filter(|w| w[0] != w[1]).count();
            assert!(edges <= 2, "{row:?}");
            assert_eq!(count(&t.visible) + count(&t.target), count(&m));
        }
        // The span position varies between calls.
        let spans: std::collections::HashSet<Vec<bool>> = (0..10)
            .map(|_| {
                Vec::<bool>::try_from(
                    mtr(&a, &m, 0.5, 15.0, SpanPlacement::Random)
                        .target
                        .select(1, 0)
                        .flatten(0, -1),
                )
                .unwrap()
            })
            .collect();
        assert!(spans.len() > 1);
        // Another ratio: round(0.3 * 40) = 12 frames.
        assert_eq!(
            count(&mtr(&a, &m, 0.3, 15.0, SpanPlacement::Random).target),
            12
        );
    }

    #[test]
    fn mrr_masks_half_of_long_lanes_only() {
        tch::manual_seed(5);
        // Lanes with 200, 41 (20 m at 0.5 m), 30 (14.5 m: short) and 0 valid points.
        let p = 200;
        let counts = [200i64, 41, 30, 0];
        let idx = Tensor::arange(p, (Kind::Int64, Device::Cpu));
        let m =
            Tensor::stack(&counts.iter().map(|&c| idx.lt(c)).collect::<Vec<_>>(), 0).unsqueeze(0);
        let t = mrr(&m, 0.5, 0.5, 20.0, SpanPlacement::Random);
        assert_eq!(
            Vec::<bool>::try_from(t.eligible.flatten(0, -1)).unwrap(),
            vec![true, true, false, false]
        );
        assert_eq!(count(&t.target.select(1, 0)), 100);
        assert_eq!(count(&t.target.select(1, 1)), 21, "round(0.5 * 41)");
        assert_eq!(
            count(&t.target.select(1, 2)) + count(&t.target.select(1, 3)),
            0
        );
        assert_eq!(
            count(&t.target.logical_and(&m.logical_not())),
            0,
            "padding never masked"
        );
    }

    #[test]
    fn pinned_spans_sit_where_asked() {
        let (a, m) = agents(&[1.0, 1.0, 1.0], 41);
        let rows = |place| {
            Vec::<bool>::try_from(
                mtr(&a, &m, 0.5, 15.0, place)
                    .target
                    .select(1, 0)
                    .flatten(0, -1),
            )
            .unwrap()
        };
        let first = |r: &[bool]| r.iter().position(|x| *x).unwrap();
        assert_eq!(first(&rows(SpanPlacement::Start)), 0);
        assert_eq!(
            first(&rows(SpanPlacement::End)),
            20,
            "frames 20..40, the current frame 40 kept"
        );
        assert_eq!(first(&rows(SpanPlacement::Middle)), 10);
    }

    #[test]
    fn mnr_splits_the_route_into_seen_and_predicted() {
        let idx = Tensor::arange(500, (Kind::Int64, Device::Cpu));
        let full = idx.lt(500).unsqueeze(0);
        let short = idx.lt(30).unsqueeze(0);
        let none = idx.lt(0).unsqueeze(0);
        let m = Tensor::cat(&[full, short, none], 0);
        let t = mnr(&m, 20, 20);
        assert_eq!(count(&t.visible.select(0, 0)), 20);
        assert_eq!(count(&t.target.select(0, 0)), 20);
        assert_eq!(count(&t.target.select(0, 1)), 10);
        assert_eq!(
            Vec::<bool>::try_from(t.eligible).unwrap(),
            vec![true, true, false]
        );
    }
}
