//! Rigid re-centring of a whole batch on another pose, in tensors.
//!
//! Used where the ego frame moves: ETR pretraining treats the history frame T_h/2 as "now", and
//! fine-tuning's state perturbation re-normalises the scene on the perturbed ego pose. Every
//! column of the feature layout (features::mod) is transformed consistently: points are moved
//! and rotated, directions (cos/sin, velocities, accelerations) rotated, angles shifted, and
//! body-frame or own-frame columns (the ego's v/a, agents' dx/dy, sizes) left as they are.

use tch::{Kind, Tensor};

use super::Batch;

/// The 2-D rotation/translation taking current-ego-frame coordinates into the frame whose
/// origin/heading in the current frame is `pose` [B, 3] = (x, y, heading).
pub struct Frame {
    x: Tensor,
    y: Tensor,
    c: Tensor,
    s: Tensor,
    h: Tensor,
}

impl Frame {
    pub fn new(pose: &Tensor) -> Frame {
        let h = pose.select(-1, 2);
        Frame {
            x: pose.select(-1, 0),
            y: pose.select(-1, 1),
            c: h.cos(),
            s: h.sin(),
            h,
        }
    }

    /// Broadcast a [B] tensor against [B, ...] with `extra` trailing dims.
    fn b(t: &Tensor, extra: usize) -> Tensor {
        let mut shape = t.size();
        shape.extend(std::iter::repeat_n(1, extra));
        t.reshape(shape.as_slice())
    }

    /// Points in columns (i, i+1) of `t` [B, ..., C], optionally masked to stay zero on padding.
    fn points(&self, t: &Tensor, i: i64, mask: Option<&Tensor>) -> Tensor {
        let extra = t.dim() - 2;
        let (x, y) = (
            t.select(-1, i) - Self::b(&self.x, extra),
            t.select(-1, i + 1) - Self::b(&self.y, extra),
        );
        let (c, s) = (Self::b(&self.c, extra), Self::b(&self.s, extra));
        let nx = &c * &x + &s * &y;
        let ny = -&s * &x + &c * &y;
        self.put(t, i, nx, ny, mask)
    }

    fn directions(&self, t: &Tensor, i: i64, mask: Option<&Tensor>) -> Tensor {
        let extra = t.dim() - 2;
        let (x, y) = (t.select(-1, i), t.select(-1, i + 1));
        let (c, s) = (Self::b(&self.c, extra), Self::b(&self.s, extra));
        let nx = &c * &x + &s * &y;
        let ny = -&s * &x + &c * &y;
        self.put(t, i, nx, ny, mask)
    }

    fn angle(&self, t: &Tensor, i: i64, mask: Option<&Tensor>) -> Tensor {
        let extra = t.dim() - 2;
        let a = t.select(-1, i) - Self::b(&self.h, extra);
        let wrapped = a.sin().atan2(&a.cos());
        let wrapped = match mask {
            Some(m) => wrapped * m.to_kind(Kind::Float),
            None => wrapped,
        };
        let out = t.copy();
        out.select(-1, i).copy_(&wrapped);
        out
    }

    fn put(&self, t: &Tensor, i: i64, nx: Tensor, ny: Tensor, mask: Option<&Tensor>) -> Tensor {
        let (nx, ny) = match mask {
            Some(m) => {
                let m = m.to_kind(Kind::Float);
                (nx * &m, ny * &m)
            }
            None => (nx, ny),
        };
        let out = t.copy();
        out.select(-1, i).copy_(&nx);
        out.select(-1, i + 1).copy_(&ny);
        out
    }
}

/// The batch seen from `pose` [B, 3] (x, y, heading in the current ego frame). The ego state is
/// left alone: callers that move "now" supply the new ego state themselves.
pub fn recenter(b: &Batch, pose: &Tensor) -> Batch {
    let f = Frame::new(pose);
    let am = Some(&b.agents_mask);
    let agents = f.directions(
        &f.directions(&f.directions(&f.points(&b.agents, 0, am), 2, am), 4, am),
        6,
        am,
    );
    let mm = Some(&b.map_mask);
    let map = f.directions(&f.points(&b.map, 0, mm), 2, mm);
    let rm = Some(&b.route_mask);
    let route = f.angle(&f.points(&b.route, 0, rm), 2, rm);
    let em = Some(&b.ego_future_mask);
    let ego_future = f.angle(&f.points(&b.ego_future, 0, em), 2, em);
    let afm = Some(&b.agents_future_mask);
    let agents_future = f.angle(&f.points(&b.agents_future, 0, afm), 2, afm);
    let hm = Some(&b.ego_history_mask);
    let ego_history = f.angle(&f.points(&b.ego_history, 0, hm), 2, hm);
    Batch {
        ego_state: b.ego_state.shallow_clone(),
        ego_state_mask: b.ego_state_mask.shallow_clone(),
        agents,
        agents_mask: b.agents_mask.shallow_clone(),
        map,
        map_mask: b.map_mask.shallow_clone(),
        route,
        route_mask: b.route_mask.shallow_clone(),
        ego_future,
        ego_future_mask: b.ego_future_mask.shallow_clone(),
        agents_future,
        agents_future_mask: b.agents_future_mask.shallow_clone(),
        ego_history,
        ego_history_mask: b.ego_history_mask.shallow_clone(),
    }
}

/// The inverse pose of `pose` [B, 3]: recentring on it undoes recentring on `pose`.
pub fn inverse_pose(pose: &Tensor) -> Tensor {
    let (x, y, h) = (pose.select(-1, 0), pose.select(-1, 1), pose.select(-1, 2));
    let (c, s) = (h.cos(), h.sin());
    let ix = -(&c * &x + &s * &y);
    let iy = &s * &x - &c * &y;
    Tensor::stack(&[ix, iy, -h], -1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn recentring_round_trips_and_moves_points_rigidly() {
        tch::set_num_threads(1);
        let cfg = Config::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/test-tiny.json"),
            &[],
        )
        .unwrap();
        let b = Batch::random(&cfg.data, 3, 1, tch::Device::Cpu);
        // cos/sin columns must be a unit vector for the rotation to mean anything.
        let a = b.agents.copy();
        let h = Tensor::rand_like(&a.select(-1, 2)) * 6.0;
        a.select(-1, 2)
            .copy_(&(h.cos() * b.agents_mask.to_kind(Kind::Float)));
        a.select(-1, 3)
            .copy_(&(h.sin() * b.agents_mask.to_kind(Kind::Float)));
        let b = Batch { agents: a, ..b };
        let pose =
            Tensor::from_slice(&[1.0f32, 2.0, 0.5, -3.0, 0.0, -2.0, 0.0, 0.0, 3.0]).reshape([3, 3]);
        let there = recenter(&b, &pose);
        let back = recenter(&there, &inverse_pose(&pose));
        for ((name, x), (_, y)) in b.named().iter().zip(back.named().iter()) {
            if name.ends_with("_mask") {
                continue;
            }
            let d = (*x - *y).abs();
            // Angles come back wrapped to (-pi, pi]: compare them on the circle.
            if ["route", "ego_future", "agents_future", "ego_history"].contains(name) {
                let a = x.select(-1, 2) - y.select(-1, 2);
                d.select(-1, 2).copy_(&a.sin().atan2(&a.cos()).abs());
            }
            let err = d.max().double_value(&[]);
            assert!(err < 1e-3, "{name}: {err}");
        }
        // A point's distance to the new origin equals its distance to the pose.
        let p = b.map.get(0).get(0).get(0);
        let q = there.map.get(0).get(0).get(0);
        let (px, py) = (p.double_value(&[0]) - 1.0, p.double_value(&[1]) - 2.0);
        let (qx, qy) = (q.double_value(&[0]), q.double_value(&[1]));
        if b.map_mask.get(0).get(0).get(0).int64_value(&[]) != 0 {
            assert!(((px * px + py * py).sqrt() - (qx * qx + qy * qy).sqrt()).abs() < 1e-3);
        }
        // Padding stays zero.
        let pad = b.map_mask.logical_not().unsqueeze(-1).to_kind(Kind::Float);
        assert_eq!(
            (there.map * pad).abs().sum(Kind::Float).double_value(&[]),
            0.0
        );
    }
}
