//! Kinematic extrapolations of the actors' current states, in tensors. They are the trivial
//! baselines every learned number is judged against (`eval::baselines`), and the anchor the
//! decoder's trajectories are offsets from (`model.trajectory = "anchored"`): an untrained head
//! then starts at the constant-velocity guess instead of at a standstill.
//!
//! Everything is in the ego frame at the current frame (ego at the origin, heading 0). Actor 0
//! is the ego; actors 1..=N are the agents, taken at their last valid history frame.

use tch::{Kind, Tensor};

use crate::data::batch::Batch;

/// Below this speed (m/s) an actor counts as standing: path followers keep it in place.
pub const STANDING_SPEED: f64 = 0.2;
/// Metres over which a path follower's offset from its path fades (about a lane change).
pub const PATH_BLEND: f64 = 30.0;

/// The actors' current motion.
#[derive(Debug)]
pub struct ActorStates {
    /// [B, A, 2] position.
    pub position: Tensor,
    /// [B, A, 2] velocity.
    pub velocity: Tensor,
    /// [B, A, 2] acceleration.
    pub acceleration: Tensor,
}

impl ActorStates {
    /// The ego (from `ego_state`: v_lon, v_lat, a_lon, a_lat are its ego-frame velocity and
    /// acceleration, since its heading is 0) followed by the agents at their last valid frame
    /// (zeros for an agent without one).
    pub fn from_batch(b: &Batch) -> Self {
        let es = &b.ego_state;
        let ego_pos = es.narrow(-1, 0, 2).zeros_like().unsqueeze(1);
        let ego_vel = es.narrow(-1, 3, 2).unsqueeze(1);
        let ego_acc = es.narrow(-1, 5, 2).unsqueeze(1);
        let cur = last_valid_frame(&b.agents, &b.agents_mask); // [B, N, D_n]
        Self {
            position: Tensor::cat(&[ego_pos, cur.narrow(-1, 0, 2)], 1),
            velocity: Tensor::cat(&[ego_vel, cur.narrow(-1, 4, 2)], 1),
            acceleration: Tensor::cat(&[ego_acc, cur.narrow(-1, 6, 2)], 1),
        }
    }

    /// Actors `start..start + len`.
    pub fn narrow(&self, start: i64, len: i64) -> Self {
        Self {
            position: self.position.narrow(1, start, len),
            velocity: self.velocity.narrow(1, start, len),
            acceleration: self.acceleration.narrow(1, start, len),
        }
    }
}

/// Each agent's features at its last valid history frame, zeros for an agent without one.
// agents: [B, N, H, D], mask: [B, N, H] -> [B, N, D]
pub fn last_valid_frame(agents: &Tensor, mask: &Tensor) -> Tensor {
    let h = mask.size()[2];
    let d = agents.size()[3];
    let frame = Tensor::arange(h, (Kind::Float, agents.device())) + 1.0;
    let last = (mask.to_kind(Kind::Float) * frame).argmax(-1, true); // [B, N, 1]
    let picked = agents
        .gather(2, &last.unsqueeze(-1).expand([-1, -1, 1, d], false), false)
        .squeeze_dim(2);
    let any = mask.any_dim(-1, true);
    picked.where_self(&any, &picked.zeros_like())
}

/// Future times dt, 2 dt, ..., T dt: [T].
pub fn future_times(future: i64, dt: f64, device: tch::Device) -> Tensor {
    (Tensor::arange(future, (Kind::Float, device)) + 1.0) * dt
}

/// Constant velocity: p + v t. -> [B, A, T, 2]
pub fn constant_velocity(s: &ActorStates, future: i64, dt: f64) -> Tensor {
    let t = future_times(future, dt, s.position.device()).view([1, 1, future, 1]);
    s.position.unsqueeze(2) + s.velocity.unsqueeze(2) * t
}

/// Constant acceleration, clamped so nobody reverses: an actor decelerating along its velocity
/// stops where its speed along the initial direction reaches zero and stays there. A standing
/// actor stays put (its logged acceleration is noise). -> [B, A, T, 2]
pub fn constant_acceleration(s: &ActorStates, future: i64, dt: f64) -> Tensor {
    let t = future_times(future, dt, s.position.device()).view([1, 1, future]);
    let (v, a) = (&s.velocity, &s.acceleration);
    let speed2 = v.square().sum_dim_intlist(-1, false, Kind::Float); // [B, A]
    let along = (v * a).sum_dim_intlist(-1, false, Kind::Float);
    // Time at which the speed along the initial direction reaches zero (inf if never).
    let t_stop = (-&speed2 / along.clamp_max(-1e-9))
        .where_self(&along.lt(0.0), &Tensor::full_like(&along, f64::INFINITY));
    let moving = speed2.gt(STANDING_SPEED * STANDING_SPEED);
    let t_stop = t_stop.where_self(&moving, &t_stop.zeros_like());
    let te = t.minimum(&t_stop.unsqueeze(-1)).unsqueeze(-1); // [B, A, T, 1]
    s.position.unsqueeze(2) + v.unsqueeze(2) * &te + a.unsqueeze(2) * te.square() * 0.5
}

/// Positions at arc lengths `dist` [X, T] ahead of `start` [X, 2] along the polyline `points`
/// [X, P, 2] with `mask` [X, P] (valid points first, as the features store them): the start is
/// projected onto the nearest segment, and past the last point the path goes on straight along
/// the last segment. The start's offset from the polyline fades out linearly over the first
/// `blend` metres travelled (0: jump onto it), so a start beside the path does not step
/// sideways. A polyline with fewer than two valid points keeps the start in place.
pub fn follow_path(
    points: &Tensor,
    mask: &Tensor,
    start: &Tensor,
    dist: &Tensor,
    blend: f64,
) -> Tensor {
    let p = points.size()[1];
    let t = dist.size()[1];
    let a = points.narrow(1, 0, p - 1);
    let seg = points.narrow(1, 1, p - 1) - &a; // [X, S, 2]
    let seg_valid = mask
        .narrow(1, 0, p - 1)
        .logical_and(&mask.narrow(1, 1, p - 1));
    let len = seg.square().sum_dim_intlist(-1, false, Kind::Float).sqrt()
        * seg_valid.to_kind(Kind::Float); // [X, S]
    let cum = len.cumsum(-1, Kind::Float); // arc length at each segment's end
    let cum0 = &cum - &len; // ... and at its start
                            // Projection of the start on every segment; the nearest valid one gives s0.
    let rel = start.unsqueeze(1) - &a;
    let l2 = len.square().clamp_min(1e-9);
    let u = ((&rel * &seg).sum_dim_intlist(-1, false, Kind::Float) / &l2).clamp(0.0, 1.0);
    let off = rel - &seg * u.unsqueeze(-1); // [X, S, 2]
    let d2 = off
        .square()
        .sum_dim_intlist(-1, false, Kind::Float)
        .masked_fill(&seg_valid.logical_not(), f64::INFINITY);
    let j = d2.argmin(-1, true); // [X, 1]
    let s0 = cum0.gather(-1, &j, false) + (&u * &len).gather(-1, &j, false);
    let off0 = off
        .gather(1, &j.unsqueeze(-1).expand([-1, 1, 2], false), false)
        .squeeze_dim(1); // [X, 2]
    let fade = if blend > 0.0 {
        (-(dist / blend) + 1.0).clamp(0.0, 1.0)
    } else {
        dist.zeros_like()
    }; // [X, T]
    let s = s0 + dist; // [X, T]
                       // Segment holding each target arc length: the first whose end reaches it, else the last
                       // valid one (then extrapolated along it).
    let n_valid = seg_valid
        .to_kind(Kind::Int64)
        .sum_dim_intlist(-1, true, Kind::Int64);
    let last_seg = (&n_valid - 1).clamp_min(0); // [X, 1]
    let k = s
        .contiguous()
        .searchsorted(&cum.contiguous(), false, false, "left", None::<&Tensor>)
        .minimum(&last_seg); // [X, T]
    let gather2 = |x: &Tensor| x.gather(1, &k.unsqueeze(-1).expand([-1, t, 2], false), false);
    let a_k = gather2(&a);
    let seg_k = gather2(&seg);
    let len_k = len.gather(-1, &k, false);
    let frac = ((&s - cum0.gather(-1, &k, false)) / len_k.clamp_min(1e-6)).clamp_min(0.0);
    let on_path = a_k + seg_k * frac.unsqueeze(-1) + off0.unsqueeze(1) * fade.unsqueeze(-1);
    let usable = n_valid.ge(1).expand([-1, t], false).unsqueeze(-1);
    on_path.where_self(&usable, &start.unsqueeze(1).expand([-1, t, 2], false))
}

/// The ego at its current forward speed along the route; constant velocity without a route.
// -> [B, T, 2]
pub fn ego_along_route(b: &Batch, s: &ActorStates, future: i64, dt: f64) -> Tensor {
    let speed = s.velocity.select(1, 0).select(-1, 0).clamp_min(0.0); // v_lon [B]
    let t = future_times(future, dt, speed.device());
    let dist = speed.unsqueeze(-1) * t.unsqueeze(0);
    let start = s.position.select(1, 0);
    let along = follow_path(
        &b.route.narrow(-1, 0, 2),
        &b.route_mask,
        &start,
        &dist,
        PATH_BLEND,
    );
    let cv = constant_velocity(&s.narrow(0, 1), future, dt).select(1, 0);
    let has_route = b
        .route_mask
        .to_kind(Kind::Int64)
        .sum_dim_intlist(-1, false, Kind::Int64)
        .ge(2);
    along.where_self(&has_route.reshape([-1, 1, 1]), &cv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(v: &[f32], shape: &[i64]) -> Tensor {
        Tensor::from_slice(v).reshape(shape)
    }

    fn close(a: &Tensor, b: &[f32], tol: f64) {
        let a: Vec<f32> = Vec::try_from(a.flatten(0, -1)).unwrap();
        assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
        for (x, y) in a.iter().zip(b) {
            assert!(((x - y) as f64).abs() < tol, "{a:?} vs {b:?}");
        }
    }

    fn states(p: &[f32], v: &[f32], a: &[f32]) -> ActorStates {
        ActorStates {
            position: t(p, &[1, 1, 2]),
            velocity: t(v, &[1, 1, 2]),
            acceleration: t(a, &[1, 1, 2]),
        }
    }

    #[test]
    fn constant_velocity_by_hand() {
        let s = states(&[1., 2.], &[10., -2.], &[0., 0.]);
        let tr = constant_velocity(&s, 3, 0.5);
        close(&tr, &[6., 1., 11., 0., 16., -1.], 1e-5);
    }

    #[test]
    fn constant_acceleration_stops_instead_of_reversing() {
        // 4 m/s braking at 2 m/s^2 stops after 2 s at x = 4 m and stays there.
        let s = states(&[0., 0.], &[4., 0.], &[-2., 0.]);
        let tr = constant_acceleration(&s, 4, 1.0);
        close(&tr, &[3., 0., 4., 0., 4., 0., 4., 0.], 1e-5);
        // Accelerating: x = v t + a t^2 / 2.
        let s = states(&[0., 1.], &[1., 0.], &[2., 0.]);
        close(&constant_acceleration(&s, 2, 1.0), &[2., 1., 6., 1.], 1e-5);
        // Standing with a noisy acceleration: stays.
        let s = states(&[5., 5.], &[0., 0.], &[3., 1.]);
        close(&constant_acceleration(&s, 2, 1.0), &[5., 5., 5., 5.], 1e-5);
    }

    #[test]
    fn path_following_turns_with_the_polyline_and_extrapolates_past_its_end() {
        // An L: (0,0) -> (10,0) -> (10,10), one padded point. Start at (2, 0.5): projected to
        // s0 = 2; 5 m on is (7, 0); 10 m on is (10, 2); 20 m on is past the end, straight up.
        let pts = t(&[0., 0., 10., 0., 10., 10., 0., 0.], &[1, 4, 2]);
        let mask = t(&[1., 1., 1., 0.], &[1, 4]).to_kind(Kind::Bool);
        let start = t(&[2., 0.5], &[1, 2]);
        let dist = t(&[5., 10., 20.], &[1, 3]);
        let tr = follow_path(&pts, &mask, &start, &dist, 0.0);
        close(&tr, &[7., 0., 10., 2., 10., 12.], 1e-4);
        // Blended over 10 m: the 0.5 m offset is half gone after 5 m, gone after 10.
        let tr = follow_path(&pts, &mask, &start, &dist, 10.0);
        close(&tr, &[7., 0.25, 10., 2., 10., 12.], 1e-4);
        // No usable polyline: stays at the start.
        let none = Tensor::zeros([1, 4], (Kind::Bool, tch::Device::Cpu));
        close(
            &follow_path(&pts, &none, &start, &dist, 0.0),
            &[2., 0.5, 2., 0.5, 2., 0.5],
            1e-6,
        );
    }

    #[test]
    fn last_valid_frame_skips_trailing_gaps() {
        // Agent 0 valid at frames 0, 1 (not 2); agent 1 never valid.
        let agents = t(
            &[1., 1., 2., 2., 9., 9., 5., 5., 5., 5., 5., 5.],
            &[1, 2, 3, 2],
        );
        let mask = t(&[1., 1., 0., 0., 0., 0.], &[1, 2, 3]).to_kind(Kind::Bool);
        close(&last_valid_frame(&agents, &mask), &[2., 2., 0., 0.], 1e-6);
    }
}
