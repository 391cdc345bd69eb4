//! Tracking a plan: a kinematic bicycle moved by pure pursuit (steering) and a speed PID
//! (acceleration), with the limits of `SimulateConfig` (acceleration range, front-wheel angle
//! and its rate). The ego's reference point is its box centre, as in the features; the
//! wheelbase is 0.6 x length, as `features::extract::steer_angle` assumes.

use crate::config::SimulateConfig;
use crate::geometry::{arc_lengths, dist, interpolate, project, wrap_angle};

/// The ego's state in the global frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EgoState {
    /// Box centre (m).
    pub x: f64,
    pub y: f64,
    /// Radians counter-clockwise from +x.
    pub heading: f64,
    /// m/s, never negative (no reversing).
    pub speed: f64,
    /// Last commanded longitudinal acceleration (m/s^2) and front-wheel angle (rad).
    pub accel: f64,
    pub steer: f64,
    pub length: f64,
    pub width: f64,
}

impl EgoState {
    pub fn wheelbase(&self) -> f64 {
        0.6 * self.length
    }

    /// SUMO's reference point: the front bumper.
    pub fn front(&self) -> [f64; 2] {
        let h = self.length / 2.0;
        [
            self.x + h * self.heading.cos(),
            self.y + h * self.heading.sin(),
        ]
    }
}

/// A plan to track: global positions `dt` apart, the first being the ego at planning time.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub points: Vec<[f64; 2]>,
    pub dt: f64,
}

impl Plan {
    /// Planned speed at `t` seconds after planning (finite differences, held after the end).
    pub fn speed_at(&self, t: f64) -> f64 {
        let n = self.points.len();
        if n < 2 {
            return 0.0;
        }
        let k = ((t / self.dt).floor() as usize).min(n - 2);
        dist(self.points[k], self.points[k + 1]) / self.dt
    }
}

/// Pure pursuit + speed PID over a kinematic bicycle.
#[derive(Debug, Clone, Default)]
pub struct Controller {
    integral: f64,
    last_error: Option<f64>,
}

/// Seconds ahead at which the plan's speed is the PID's target (the bicycle lags the plan).
const SPEED_PREVIEW: f64 = 0.3;

impl Controller {
    /// Forgets the integral (a new plan).
    pub fn reset(&mut self) {
        self.integral = 0.0;
        self.last_error = None;
    }

    /// Moves `s` one step of `dt` seconds along `plan`, `t` seconds after it was made.
    pub fn step(
        &mut self,
        s: &EgoState,
        plan: &Plan,
        t: f64,
        dt: f64,
        c: &SimulateConfig,
    ) -> EgoState {
        let target_v = plan.speed_at(t + SPEED_PREVIEW);
        let e = target_v - s.speed;
        self.integral = (self.integral + e * dt).clamp(-5.0, 5.0);
        let de = self.last_error.map_or(0.0, |l| (e - l) / dt);
        self.last_error = Some(e);
        let ff = (plan.speed_at(t + SPEED_PREVIEW + dt) - target_v) / dt;
        let mut a = c.speed_kp * e + c.speed_ki * self.integral + c.speed_kd * de + ff;
        if target_v < 0.2 && s.speed < 0.5 {
            // Hold a stop rather than creep.
            a = -c.max_decel;
        }
        let a = a.clamp(-c.max_decel, c.max_accel);

        let want = pure_pursuit(s, plan, c);
        let max_d = c.max_steer_rate * dt;
        let steer =
            (s.steer + (want - s.steer).clamp(-max_d, max_d)).clamp(-c.max_steer, c.max_steer);
        bicycle(s, a, steer, dt)
    }
}

/// Front-wheel angle that puts the rear axle on an arc through the plan point one look-ahead
/// distance ahead of the ego's projection on the plan.
fn pure_pursuit(s: &EgoState, plan: &Plan, c: &SimulateConfig) -> f64 {
    let l = s.wheelbase();
    let (hc, hs) = (s.heading.cos(), s.heading.sin());
    let rear = [s.x - 0.5 * l * hc, s.y - 0.5 * l * hs];
    let ld = (c.lookahead_s * s.speed).max(c.min_lookahead);
    let pts = &plan.points;
    if pts.len() < 2 {
        return 0.0;
    }
    let cum = arc_lengths(pts);
    let total = *cum.last().unwrap();
    if total < 0.5 {
        return s.steer;
    }
    let (s0, _, _) = project(pts, &cum, [s.x, s.y]);
    let goal_s = s0 + ld;
    let target = if goal_s <= total {
        interpolate(pts, &cum, goal_s).0
    } else {
        // Beyond the plan: continue its last direction.
        let n = pts.len();
        let (a, b) = (pts[n - 2], pts[n - 1]);
        let d = dist(a, b).max(1e-6);
        let extra = goal_s - total;
        [
            b[0] + (b[0] - a[0]) / d * extra,
            b[1] + (b[1] - a[1]) / d * extra,
        ]
    };
    let (dx, dy) = (target[0] - rear[0], target[1] - rear[1]);
    let alpha = wrap_angle(dy.atan2(dx) - s.heading);
    let dist_t = dx.hypot(dy).max(1e-3);
    (2.0 * l * alpha.sin() / dist_t).atan()
}

/// One step of the kinematic bicycle about the box centre.
pub fn bicycle(s: &EgoState, accel: f64, steer: f64, dt: f64) -> EgoState {
    let v = s.speed;
    let yaw_rate = v * steer.tan() / s.wheelbase();
    let heading = wrap_angle(s.heading + yaw_rate * dt);
    let mid = s.heading + 0.5 * yaw_rate * dt;
    EgoState {
        x: s.x + v * mid.cos() * dt,
        y: s.y + v * mid.sin() * dt,
        heading,
        speed: (v + accel * dt).max(0.0),
        accel,
        steer,
        ..*s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ego(speed: f64) -> EgoState {
        EgoState {
            x: 0.0,
            y: 0.0,
            heading: 0.0,
            speed,
            accel: 0.0,
            steer: 0.0,
            length: 5.0,
            width: 1.8,
        }
    }

    /// A straight plan at 10 m/s, offset 1 m to the left: the ego converges onto it and
    /// reaches its speed, within the limits.
    #[test]
    fn tracks_an_offset_straight_plan() {
        let c = SimulateConfig::default();
        let plan = Plan {
            points: (0..200).map(|k| [k as f64 * 1.0, 1.0]).collect(),
            dt: 0.1,
        };
        let mut s = ego(5.0);
        let mut ctl = Controller::default();
        for k in 0..100 {
            let n = ctl.step(&s, &plan, k as f64 * 0.1, 0.1, &c);
            assert!(n.accel <= c.max_accel + 1e-9 && n.accel >= -c.max_decel - 1e-9);
            assert!(n.steer.abs() <= c.max_steer + 1e-9);
            assert!((n.steer - s.steer).abs() <= c.max_steer_rate * 0.1 + 1e-9);
            s = n;
        }
        assert!((s.y - 1.0).abs() < 0.1, "lateral error {}", s.y - 1.0);
        assert!((s.speed - 10.0).abs() < 0.5, "speed {}", s.speed);
        assert!(s.heading.abs() < 0.05);
    }

    /// A plan that stops: the ego stops and stays stopped.
    #[test]
    fn stops_with_a_stopping_plan() {
        let c = SimulateConfig::default();
        let mut pts = vec![];
        let (mut x, mut v) = (0.0, 8.0);
        for _ in 0..100 {
            pts.push([x, 0.0]);
            x += v * 0.1;
            v = (v - 0.3f64).max(0.0);
        }
        let plan = Plan {
            points: pts,
            dt: 0.1,
        };
        let mut s = ego(8.0);
        let mut ctl = Controller::default();
        for k in 0..150 {
            s = ctl.step(&s, &plan, k as f64 * 0.1, 0.1, &c);
        }
        assert!(s.speed < 0.05, "speed {}", s.speed);
        assert!(s.x < x + 3.0, "overshoot: {} vs stop at {x}", s.x);
    }
}
