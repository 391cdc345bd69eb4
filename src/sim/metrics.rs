//! Closed-loop metrics of one episode, in the spirit of nuPlan's (the README's "planmae
//! simulate" section defines each): collisions with fault, off-road, progress against SUMO's
//! own driver, time-to-collision, comfort, speed-limit compliance, and a CLS-like score.

use serde::Serialize;

use super::control::EgoState;
use super::libsumo::Signal;
use crate::geometry::{arc_lengths, box_corners, boxes_overlap, dist, project, wrap_angle, Pose};
use crate::scenario::sumo::{LiveVehicle, Net};

/// nuPlan's comfort bounds (`ego_is_comfortable`).
pub const MAX_LON_ACCEL: f64 = 2.40;
pub const MIN_LON_ACCEL: f64 = -4.05;
pub const MAX_LAT_ACCEL: f64 = 4.89;
pub const MAX_LON_JERK: f64 = 4.13;
pub const MAX_YAW_RATE: f64 = 0.95;
/// Frames either side of a comfort derivative (5 = differences over 1 s at 10 Hz).
const COMFORT_HALF_WINDOW: usize = 5;
/// Time-to-collision threshold (s) and look-ahead step.
pub const TTC_THRESHOLD: f64 = 1.0;
const TTC_STEP: f64 = 0.1;
/// Overspeed (m/s) at which the speed-limit score reaches 0 (nuPlan's 2.23 m/s).
pub const MAX_OVERSPEED: f64 = 2.23;
/// A progress ratio below this is "not making progress" (a gate).
pub const MIN_PROGRESS_RATIO: f64 = 0.2;
/// Below this reference progress (m) the expert stood still: progress counts as complete.
pub const MIN_REFERENCE_PROGRESS: f64 = 5.0;
/// A lateral collision counts as the ego's fault when it was changing lanes: its centre this
/// far (m) from the nearest lane centre, or its heading this far (rad) from the lane's.
const LANE_CHANGE_OFFSET: f64 = 0.8;
const LANE_CHANGE_HEADING: f64 = 0.2;
/// A lateral collision this many seconds after the ego ran a red light is its fault.
const RED_LIGHT_BLAME_S: f64 = 5.0;

/// Weights of the averaged part of the score (nuPlan's CLS: progress 5, TTC 5, speed 4,
/// comfort 2).
const W_PROGRESS: f64 = 5.0;
const W_TTC: f64 = 5.0;
const W_SPEED: f64 = 4.0;
const W_COMFORT: f64 = 2.0;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Collision {
    pub time_s: f64,
    pub other: String,
    /// "ego rear-ended another", "ego hit from behind", "lateral, ego ran a red light",
    /// "lateral, ego changing lanes", "lateral", "ego stopped".
    pub kind: String,
    pub at_fault: bool,
}

/// A vehicle as the metrics see it: box centre, heading, velocity.
#[derive(Debug, Clone, Copy)]
pub struct Actor {
    pub c: [f64; 2],
    pub heading: f64,
    pub speed: f64,
    pub length: f64,
    pub width: f64,
}

impl Actor {
    pub fn from_live(v: &LiveVehicle) -> Actor {
        let h = v.length / 2.0;
        Actor {
            c: [v.x - h * v.heading.cos(), v.y - h * v.heading.sin()],
            heading: v.heading,
            speed: v.speed,
            length: v.length,
            width: v.width,
        }
    }

    fn from_ego(e: &EgoState) -> Actor {
        Actor {
            c: [e.x, e.y],
            heading: e.heading,
            speed: e.speed,
            length: e.length,
            width: e.width,
        }
    }

    fn corners_at(&self, t: f64) -> [[f64; 2]; 4] {
        let (s, c) = self.heading.sin_cos();
        box_corners(
            self.c[0] + c * self.speed * t,
            self.c[1] + s * self.speed * t,
            self.heading,
            self.length,
            self.width,
        )
    }
}

/// Nearest lane to a point: (distance beyond half its width, its speed limit, heading error,
/// its index in `net.lanes`).
pub fn nearest_lane(net: &Net, p: [f64; 2], heading: f64) -> (f64, f64, f64, usize) {
    let mut best = (f64::INFINITY, 0.0, 0.0, 0);
    for (i, l) in net.lanes.iter().enumerate() {
        let b = l.bbox;
        let m = l.width + 2.0;
        if p[0] < b[0] - m || p[0] > b[2] + m || p[1] < b[1] - m || p[1] > b[3] + m {
            continue;
        }
        let (_, d, h) = project(&l.shape, &arc_lengths(&l.shape), p);
        let beyond = d - l.width / 2.0;
        // Among lanes the point is on, prefer the one whose direction agrees.
        let herr = wrap_angle(heading - h).abs();
        let key = beyond.max(0.0) + 0.01 * herr;
        if key < best.0.max(0.0) + 0.01 * best.2 || best.0.is_infinite() {
            best = (beyond, l.speed, herr, i);
        }
    }
    best
}

/// Everything measured on one episode.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeMetrics {
    pub duration_s: f64,
    pub collision: Option<Collision>,
    pub at_fault_collision: bool,
    pub off_road: bool,
    /// Largest distance (m) of the ego centre beyond half a lane width from the nearest lane.
    pub max_off_road_m: f64,
    pub progress_m: f64,
    pub reference_progress_m: f64,
    /// min(1, progress / reference progress); 1 when the reference barely moved.
    pub progress_ratio: f64,
    pub ttc_below_1s: bool,
    /// The ego entered a junction on a link whose signal was red (a gate of the score).
    pub ran_red_light: bool,
    /// Fraction of steps with time-to-collision below 1 s.
    pub ttc_fraction: f64,
    pub max_abs_lon_accel: f64,
    pub max_abs_lat_accel: f64,
    pub max_abs_lon_jerk: f64,
    pub max_abs_yaw_rate: f64,
    pub comfortable: bool,
    /// Mean overspeed (m/s) over the steps, and the score it gives.
    pub mean_overspeed: f64,
    pub speed_limit_score: f64,
    pub mean_speed: f64,
    /// The CLS-like score in [0, 100].
    pub score: f64,
}

/// Accumulates the metrics step by step.
pub struct Tracker {
    dt: f64,
    reference: Vec<[f64; 2]>,
    ref_cum: Vec<f64>,
    pub states: Vec<EgoState>,
    pub collision: Option<Collision>,
    progress: f64,
    ttc_steps: usize,
    max_off: f64,
    overspeed: f64,
    lane: Option<usize>,
    red_light: Option<f64>,
}

impl Tracker {
    /// `reference`: SUMO's own driver's box centres from the takeover frame on, `dt` apart.
    pub fn new(dt: f64, reference: Vec<[f64; 2]>, start: &EgoState) -> Self {
        let ref_cum = arc_lengths(&reference);
        Tracker {
            dt,
            reference,
            ref_cum,
            states: vec![*start],
            collision: None,
            progress: 0.0,
            ttc_steps: 0,
            max_off: f64::NEG_INFINITY,
            overspeed: 0.0,
            lane: None,
            red_light: None,
        }
    }

    /// One step: the ego's new state, the others' and the signals after it. True at a
    /// collision.
    pub fn update(
        &mut self,
        net: &Net,
        ego: &EgoState,
        others: &[&LiveVehicle],
        signals: &[Signal],
    ) -> bool {
        self.states.push(*ego);
        let t = (self.states.len() - 1) as f64 * self.dt;
        let e = Actor::from_ego(ego);
        let (off, limit, herr, lane) = nearest_lane(net, e.c, ego.heading);
        if let Some(prev) = self.lane.filter(|&p| p != lane && off <= 0.0) {
            let (from, via) = (&net.lanes[prev].id, &net.lanes[lane].id);
            let red = signals
                .iter()
                .any(|s| s.state == 'r' && &s.from_lane == from && &s.via_lane == via);
            if red && self.red_light.is_none() {
                self.red_light = Some(t);
            }
        }
        if off <= 0.0 {
            self.lane = Some(lane);
        }
        self.max_off = self.max_off.max(off);
        self.overspeed += (ego.speed - limit).max(0.0);
        if self.reference.len() >= 2 {
            let (s, _, _) = project(&self.reference, &self.ref_cum, e.c);
            self.progress = self.progress.max(s);
        }
        let pose = Pose::new(e.c[0], e.c[1], e.heading);
        let ego_now = e.corners_at(0.0);
        let mut ttc = false;
        for v in others {
            let o = &Actor::from_live(v);
            if dist(o.c, e.c) > 40.0 {
                continue;
            }
            if boxes_overlap(&ego_now, &o.corners_at(0.0)) {
                if self.collision.is_none() {
                    let red = self.red_light.is_some_and(|t0| t - t0 <= RED_LIGHT_BLAME_S);
                    let (kind, at_fault) =
                        classify(ego, &pose, o, off + ego.width / 2.0, herr, red);
                    self.collision = Some(Collision {
                        time_s: t,
                        other: v.id.clone(),
                        kind: kind.to_string(),
                        at_fault,
                    });
                }
                continue;
            }
            // Only what is ahead: being closed in on from behind is not the ego's TTC.
            if pose.to_local(o.c)[0] <= 0.0 {
                continue;
            }
            let mut tau = TTC_STEP;
            while tau <= TTC_THRESHOLD + 1e-9 && !ttc {
                ttc = boxes_overlap(&e.corners_at(tau), &o.corners_at(tau));
                tau += TTC_STEP;
            }
        }
        self.ttc_steps += ttc as usize;
        self.collision.is_some()
    }

    pub fn finish(&self) -> EpisodeMetrics {
        let steps = self.states.len().saturating_sub(1).max(1);
        let ref_idx = steps.min(self.reference.len().saturating_sub(1));
        let reference = self.ref_cum.get(ref_idx).copied().unwrap_or(0.0);
        let ratio = if reference < MIN_REFERENCE_PROGRESS {
            1.0
        } else {
            (self.progress / reference).min(1.0)
        };
        let comfort = comfort(&self.states, self.dt);
        let comfortable = comfort[0] <= MAX_LON_ACCEL
            && comfort[1] >= MIN_LON_ACCEL
            && comfort[2] <= MAX_LAT_ACCEL
            && comfort[3] <= MAX_LON_JERK
            && comfort[4] <= MAX_YAW_RATE;
        let mean_over = self.overspeed / steps as f64;
        let speed_score = (1.0 - mean_over / MAX_OVERSPEED).max(0.0);
        let at_fault = self.collision.as_ref().is_some_and(|c| c.at_fault);
        let off_road = self.max_off > 0.0;
        let ttc_bad = self.ttc_steps > 0;
        let ran_red = self.red_light.is_some();
        let gates = !at_fault && !off_road && !ran_red && ratio >= MIN_PROGRESS_RATIO;
        let avg = (W_PROGRESS * ratio
            + W_TTC * (!ttc_bad as u8 as f64)
            + W_SPEED * speed_score
            + W_COMFORT * (comfortable as u8 as f64))
            / (W_PROGRESS + W_TTC + W_SPEED + W_COMFORT);
        let speeds: f64 = self.states[1..].iter().map(|s| s.speed).sum();
        EpisodeMetrics {
            duration_s: steps as f64 * self.dt,
            collision: self.collision.clone(),
            at_fault_collision: at_fault,
            off_road,
            max_off_road_m: self.max_off.max(0.0),
            progress_m: self.progress,
            reference_progress_m: reference,
            progress_ratio: ratio,
            ttc_below_1s: ttc_bad,
            ran_red_light: ran_red,
            ttc_fraction: self.ttc_steps as f64 / steps as f64,
            max_abs_lon_accel: comfort[0].max(-comfort[1]),
            max_abs_lat_accel: comfort[2],
            max_abs_lon_jerk: comfort[3],
            max_abs_yaw_rate: comfort[4],
            comfortable,
            mean_overspeed: mean_over,
            speed_limit_score: speed_score,
            mean_speed: speeds / steps as f64,
            score: if gates { 100.0 * avg } else { 0.0 },
        }
    }
}

/// Who is at fault, from where the other is in the ego's frame.
fn classify(
    ego: &EgoState,
    pose: &Pose,
    o: &Actor,
    lane_offset: f64,
    heading_err: f64,
    ran_red: bool,
) -> (&'static str, bool) {
    if ego.speed < 0.5 {
        return ("ego stopped", false);
    }
    let rel = pose.to_local(o.c);
    let corridor = 0.5 * (ego.width + o.width);
    if rel[1].abs() < corridor {
        if rel[0] > 0.0 {
            return ("ego rear-ended another", true);
        }
        return ("ego hit from behind", false);
    }
    if ran_red {
        return ("lateral, ego ran a red light", true);
    }
    if lane_offset > LANE_CHANGE_OFFSET || heading_err > LANE_CHANGE_HEADING {
        ("lateral, ego changing lanes", true)
    } else {
        ("lateral", false)
    }
}

/// Max longitudinal acceleration, min, max |lateral acceleration|, max |longitudinal jerk|,
/// max |yaw rate| over the executed states. Derivatives are central differences over 1 s
/// (nuPlan smooths with a 1.5 s Savitzky-Golay filter): SUMO's own vehicles jump in heading
/// where one lane joins the next, which finer differences would count as yaw.
fn comfort(states: &[EgoState], dt: f64) -> [f64; 5] {
    let n = states.len();
    let k = COMFORT_HALF_WINDOW;
    if n < 2 * k + 1 {
        return [0.0; 5];
    }
    let diff = |f: &dyn Fn(usize) -> f64, i: usize| (f(i + k) - f(i - k)) / (2.0 * k as f64 * dt);
    let speed = |i: usize| states[i].speed;
    // Unwrapped heading relative to the first.
    let mut unwrapped = vec![0.0; n];
    for j in 1..n {
        unwrapped[j] = unwrapped[j - 1] + wrap_angle(states[j].heading - states[j - 1].heading);
    }
    let yaw = |i: usize| unwrapped[i];
    let yaw_rates: Vec<f64> = (k..n - k).map(|i| diff(&yaw, i)).collect();
    let acc: Vec<f64> = (k..n - k).map(|i| diff(&speed, i)).collect();
    let mut out = [f64::NEG_INFINITY, f64::INFINITY, 0.0, 0.0, 0.0];
    for (j, (&a, &r)) in acc.iter().zip(&yaw_rates).enumerate() {
        out[0] = out[0].max(a);
        out[1] = out[1].min(a);
        out[2] = f64::max(out[2], (states[j + k].speed * r).abs());
        out[4] = f64::max(out[4], r.abs());
    }
    if acc.len() > 2 * k {
        for i in k..acc.len() - k {
            let j = (acc[i + k] - acc[i - k]) / (2.0 * k as f64 * dt);
            out[3] = f64::max(out[3], j.abs());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn states(speeds: &[f64], yaw_rate: f64) -> Vec<EgoState> {
        let mut s = EgoState {
            x: 0.0,
            y: 0.0,
            heading: 0.0,
            speed: speeds[0],
            accel: 0.0,
            steer: 0.0,
            length: 5.0,
            width: 1.8,
        };
        speeds
            .iter()
            .map(|&v| {
                s.speed = v;
                s.x += v * s.heading.cos() * 0.1;
                s.y += v * s.heading.sin() * 0.1;
                s.heading = wrap_angle(s.heading + yaw_rate * 0.1);
                s
            })
            .collect()
    }

    /// Steady driving is comfortable; braking at 8 m/s^2 and a 1.5 rad/s swerve are not.
    #[test]
    fn comfort_bounds() {
        let c = comfort(&states(&[10.0; 60], 0.0), 0.1);
        assert!(
            c[0].abs() < 1e-9 && c[1].abs() < 1e-9 && c[2] < 1e-9 && c[4] < 1e-9,
            "{c:?}"
        );
        let brake: Vec<f64> = (0..60).map(|k| (12.0 - 0.8 * k as f64).max(0.0)).collect();
        let c = comfort(&states(&brake, 0.0), 0.1);
        assert!(c[1] < MIN_LON_ACCEL, "braking {c:?}");
        let c = comfort(&states(&[8.0; 60], 1.5), 0.1);
        assert!(c[4] > MAX_YAW_RATE && c[2] > MAX_LAT_ACCEL, "swerve {c:?}");
    }

    /// Fault by the other's place in the ego's frame.
    #[test]
    fn fault_attribution() {
        let ego = EgoState {
            x: 0.0,
            y: 0.0,
            heading: 0.0,
            speed: 10.0,
            accel: 0.0,
            steer: 0.0,
            length: 5.0,
            width: 1.8,
        };
        let pose = Pose::new(0.0, 0.0, 0.0);
        let at = |x: f64, y: f64| Actor {
            c: [x, y],
            heading: 0.0,
            speed: 0.0,
            length: 5.0,
            width: 1.8,
        };
        assert_eq!(
            classify(&ego, &pose, &at(4.5, 0.3), 0.0, 0.0, false),
            ("ego rear-ended another", true)
        );
        assert_eq!(
            classify(&ego, &pose, &at(-4.5, 0.0), 0.0, 0.0, false),
            ("ego hit from behind", false)
        );
        assert_eq!(
            classify(&ego, &pose, &at(1.0, 1.9), 0.1, 0.0, false),
            ("lateral", false)
        );
        assert!(classify(&ego, &pose, &at(1.0, 1.9), 1.2, 0.0, false).1);
        assert!(classify(&ego, &pose, &at(1.0, 1.9), 0.1, 0.0, true).1);
        let stopped = EgoState { speed: 0.1, ..ego };
        assert!(!classify(&stopped, &pose, &at(4.5, 0.0), 0.0, 0.0, false).1);
    }
}
