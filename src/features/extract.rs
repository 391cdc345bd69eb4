//! One (scene, ego, window) -> one [`Sample`] of the paper's fixed-size features, in plain Rust
//! (this runs in parallel at pack time, not in the training loop).

use anyhow::{bail, Result};
use serde::{Deserialize, Serialize};

use super::dims;
use super::route::{build_route, RouteParams, RouteSource};
use crate::config::DataConfig;
use crate::geometry::{dist, wrap_angle, Pose};
use crate::scenario::lanegraph::LaneGraph;
use crate::scenario::{Scenario, Track};

/// Where a sample came from; stored beside the tensors so reports can name scenes.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct SampleMeta {
    pub scenario: String,
    pub group: String,
    pub ego: String,
    /// First frame of the window in the source scene.
    pub start: usize,
    pub route_source: String,
    /// Ego pose at the current frame in the source's global frame (to map outputs back).
    pub origin: [f64; 3],
}

/// Flat row-major buffers, one per tensor of `data::batch::TENSOR_NAMES`; masks are 0/1 bytes.
#[derive(Debug, Clone, Default)]
pub struct Sample {
    pub ego_state: Vec<f32>,
    pub agents: Vec<f32>,
    pub agents_mask: Vec<u8>,
    pub map: Vec<f32>,
    pub map_mask: Vec<u8>,
    pub route: Vec<f32>,
    pub route_mask: Vec<u8>,
    pub ego_future: Vec<f32>,
    pub ego_future_mask: Vec<u8>,
    pub agents_future: Vec<f32>,
    pub agents_future_mask: Vec<u8>,
    pub ego_history: Vec<f32>,
    pub ego_history_mask: Vec<u8>,
    pub meta: SampleMeta,
}

/// Velocity, acceleration (global frame) and yaw rate of a track at frame `f`, by finite
/// differences over valid neighbours; the logged velocity is used where the source has one.
#[derive(Debug, Clone, Copy, Default)]
pub struct Kinematics {
    pub vx: f64,
    pub vy: f64,
    pub ax: f64,
    pub ay: f64,
    pub yaw_rate: f64,
}

/// m/s^2; see `kinematics`.
pub const MAX_ACCEL: f64 = 10.0;
/// rad/s; heading noise of slow or parked objects otherwise gives spurious spins.
pub const MAX_YAW_RATE: f64 = 2.0;

pub fn kinematics(t: &Track, f: usize, dt: f64) -> Kinematics {
    let (vx, vy) = (t.vx[f], t.vy[f]);
    let prev = (f > 0 && t.valid[f - 1]).then(|| f - 1);
    let next = (f + 1 < t.valid.len() && t.valid[f + 1]).then_some(f + 1);
    let (a, b) = match (prev, next) {
        (Some(p), _) => (p, f),
        (None, Some(n)) => (f, n),
        _ => {
            return Kinematics {
                vx,
                vy,
                ..Default::default()
            }
        }
    };
    // Differences of logged (noisy) velocities reach hundreds of m/s^2 in WOMD; no road vehicle
    // exceeds ~1 g, so the magnitude is capped at MAX_ACCEL to keep outliers out of the features.
    let (ax, ay) = ((t.vx[b] - t.vx[a]) / dt, (t.vy[b] - t.vy[a]) / dt);
    let scale = (MAX_ACCEL / ax.hypot(ay).max(1e-9)).min(1.0);
    Kinematics {
        vx,
        vy,
        ax: ax * scale,
        ay: ay * scale,
        yaw_rate: (wrap_angle(t.heading[b] - t.heading[a]) / dt).clamp(-MAX_YAW_RATE, MAX_YAW_RATE),
    }
}

/// Front-wheel angle of a kinematic bicycle with wheelbase 0.6 * length turning at the observed
/// yaw rate; 0 when nearly stopped, where the yaw rate says nothing about steering.
pub fn steer_angle(speed: f64, yaw_rate: f64, length: f64) -> f64 {
    if speed < 1.0 {
        return 0.0;
    }
    (0.6 * length.max(1.0) * yaw_rate / speed)
        .atan()
        .clamp(-0.7, 0.7)
}

/// The ego-state columns (features::mod docs) of track `t` at frame `f`, relative to `frame`.
fn ego_columns(t: &Track, f: usize, dt: f64, frame: &Pose) -> [f32; dims::EGO] {
    let k = kinematics(t, f, dt);
    let body = Pose::new(0.0, 0.0, t.heading[f]);
    let v = body.rotate_to_local([k.vx, k.vy]);
    let a = body.rotate_to_local([k.ax, k.ay]);
    let p = frame.to_local([t.x[f], t.y[f]]);
    let speed = k.vx.hypot(k.vy);
    [
        p[0] as f32,
        p[1] as f32,
        frame.heading_to_local(t.heading[f]) as f32,
        v[0] as f32,
        v[1] as f32,
        a[0] as f32,
        a[1] as f32,
        steer_angle(speed, k.yaw_rate, t.length) as f32,
        t.length as f32,
        t.width as f32,
        t.height as f32,
    ]
}

/// A lane cut into pieces of at most P_m points (adjacent pieces share their joint point), each
/// a candidate map element; this is how lanes longer than P_m * spacing enter the map.
struct LanePiece {
    lane: usize,
    points: Vec<([f64; 2], f64)>,
    dist: f64,
}

fn lane_pieces(scn: &Scenario, frame: &Pose, cfg: &DataConfig) -> Vec<LanePiece> {
    let origin = [frame.x, frame.y];
    let mut out = Vec::new();
    for (li, lane) in scn.lanes.iter().enumerate() {
        // Cheap reject: every vertex far beyond the radius plus the longest segment.
        let near = lane.centerline.windows(2).any(|w| {
            let seg = dist(w[0], w[1]);
            dist(w[0], origin) <= cfg.map_radius + seg
        }) || lane
            .centerline
            .last()
            .is_some_and(|p| dist(*p, origin) <= cfg.map_radius);
        if !near {
            continue;
        }
        for points in near_pieces(&lane.centerline, origin, cfg) {
            let d = points
                .iter()
                .map(|(p, _)| dist(*p, origin))
                .fold(f64::INFINITY, f64::min);
            if d <= cfg.map_radius {
                out.push(LanePiece {
                    lane: li,
                    points,
                    dist: d,
                });
            }
        }
    }
    out.sort_by(|a, b| a.dist.total_cmp(&b.dist));
    out
}

/// The pieces of a lane that may come within `map_radius` of `origin`, ascending: the lane is
/// resampled every `lane_spacing` m from its start (`geometry::resample`) and cut into pieces
/// of `lane_points` points, adjacent pieces sharing a point; only the pieces whose arc range
/// meets a part of a segment within the radius (plus a margin) are materialised, so a lane of
/// any length (a vertex 1e6 m away) costs points near the ego only. Same points as resampling
/// the whole lane.
fn near_pieces(
    centerline: &[[f64; 2]],
    origin: [f64; 2],
    cfg: &DataConfig,
) -> Vec<Vec<([f64; 2], f64)>> {
    let line = crate::geometry::dedup(centerline);
    if line.len() < 2 {
        return Vec::new();
    }
    let cum = crate::geometry::arc_lengths(&line);
    let total = *cum.last().unwrap();
    let sp = cfg.lane_spacing;
    let r = cfg.map_radius;
    // Resampled point k sits at arc length k * sp while that is <= total (+1e-9).
    let mut n = ((total + 1e-9) / sp).floor().max(0.0) as usize + 1;
    while (n as f64) * sp <= total + 1e-9 {
        n += 1;
    }
    while n > 0 && ((n - 1) as f64) * sp > total + 1e-9 {
        n -= 1;
    }
    if n < 2 {
        return Vec::new();
    }
    let p = cfg.lane_points.max(1);
    let step = p.saturating_sub(1).max(1);
    let pieces = (n - 2) / step + 1; // piece j starts at j * step while j * step + 1 < n
    let margin = 1.0 + 2.0 * sp;
    let mut wanted = std::collections::BTreeSet::new();
    for i in 1..line.len() {
        let (a, b) = (line[i - 1], line[i]);
        let seg = cum[i] - cum[i - 1];
        if seg <= 0.0 {
            continue;
        }
        let u = [(b[0] - a[0]) / seg, (b[1] - a[1]) / seg];
        let w = [origin[0] - a[0], origin[1] - a[1]];
        let t0 = w[0] * u[0] + w[1] * u[1];
        let perp = (w[0] * u[1] - w[1] * u[0]).abs();
        if perp > r + margin {
            continue;
        }
        let half = ((r + margin).powi(2) - perp * perp).max(0.0).sqrt();
        let (lo, hi) = ((t0 - half).max(0.0), (t0 + half).min(seg));
        if lo > hi {
            continue;
        }
        let (lo, hi) = (cum[i - 1] + lo - margin, cum[i - 1] + hi + margin);
        // Piece j spans arc [j * step * sp, (j * step + p - 1) * sp].
        let first = ((lo - (p - 1) as f64 * sp) / (step as f64 * sp))
            .floor()
            .max(0.0);
        let last = (hi / (step as f64 * sp)).ceil().max(0.0);
        let first = (first as usize).min(pieces);
        let last = (last as usize).min(pieces.saturating_sub(1));
        for j in first..=last {
            wanted.insert(j);
        }
    }
    wanted
        .into_iter()
        .filter(|&j| j < pieces)
        .map(|j| {
            let s = j * step;
            (s..(s + p).min(n))
                .map(|k| crate::geometry::interpolate(&line, &cum, k as f64 * sp))
                .collect()
        })
        .collect()
}

/// Extracts the sample whose window starts at frame `start` with track `ego` as the ego.
/// The current frame is `start + T_h`; the ego must be valid there.
pub fn extract(
    scn: &Scenario,
    graph: &LaneGraph,
    ego: usize,
    start: usize,
    cfg: &DataConfig,
) -> Result<Sample> {
    let (th, tf) = (cfg.history, cfg.future);
    let window = th + 1 + tf;
    let n_frames = scn.num_frames();
    if start + window > n_frames {
        bail!("too few frames: {n_frames}, a sample needs {window} (T_h + 1 + T_f) from frame {start}");
    }
    let cur = start + th;
    let dt = scn.dt;
    let et = &scn.tracks[ego];
    if !et.valid[cur] {
        bail!(
            "ego track {} is not valid at the current frame {cur}",
            et.id
        );
    }
    let frame = Pose::new(et.x[cur], et.y[cur], et.heading[cur]);
    let h = th + 1;
    let (n, m, p, r) = (cfg.agents, cfg.lanes, cfg.lane_points, cfg.route_points);
    let mut s = Sample {
        ego_state: ego_columns(et, cur, dt, &frame).to_vec(),
        agents: vec![0.0; n * h * dims::AGENT],
        agents_mask: vec![0; n * h],
        map: vec![0.0; m * p * dims::LANE],
        map_mask: vec![0; m * p],
        route: vec![0.0; r * dims::ROUTE],
        route_mask: vec![0; r],
        ego_future: vec![0.0; tf * 3],
        ego_future_mask: vec![0; tf],
        agents_future: vec![0.0; n * tf * 3],
        agents_future_mask: vec![0; n * tf],
        ego_history: vec![0.0; h * dims::EGO],
        ego_history_mask: vec![0; h],
        meta: SampleMeta {
            scenario: scn.id.clone(),
            group: scn.group_key().to_string(),
            ego: et.id.clone(),
            start,
            route_source: String::new(),
            origin: [frame.x, frame.y, frame.heading],
        },
    };

    for k in 0..h {
        let f = start + k;
        if et.valid[f] {
            s.ego_history[k * dims::EGO..(k + 1) * dims::EGO]
                .copy_from_slice(&ego_columns(et, f, dt, &frame));
            s.ego_history_mask[k] = 1;
        }
    }
    write_future(
        et,
        cur,
        tf,
        &frame,
        &mut s.ego_future,
        &mut s.ego_future_mask,
    );

    write_agents(scn, ego, start, &frame, cfg, &mut s);
    write_lanes(scn, cur, &frame, cfg, &mut s);

    let params = RouteParams {
        spacing: cfg.route_spacing,
        max_points: r,
        match_radius: 3.5,
        max_heading_deg: 45.0,
    };
    let route = build_route(scn, graph, ego, cur, cur + tf, &params);
    s.meta.route_source = match route.source {
        RouteSource::Given => "given",
        RouteSource::Matched => "matched",
        RouteSource::Trajectory => "trajectory",
    }
    .to_string();
    for (k, (pt, hd)) in route.points.iter().take(r).enumerate() {
        let q = frame.to_local(*pt);
        s.route[k * 3..k * 3 + 3].copy_from_slice(&[
            q[0] as f32,
            q[1] as f32,
            frame.heading_to_local(*hd) as f32,
        ]);
        s.route_mask[k] = 1;
    }
    Ok(s)
}

/// The N agents nearest the ego at the current frame `start + T_h`: their history rows, masks
/// and logged futures.
fn write_agents(
    scn: &Scenario,
    ego: usize,
    start: usize,
    frame: &Pose,
    cfg: &DataConfig,
    s: &mut Sample,
) {
    let (th, tf, n) = (cfg.history, cfg.future, cfg.agents);
    let (cur, h, dt) = (start + th, th + 1, scn.dt);
    let mut cand: Vec<(f64, usize)> = scn
        .tracks
        .iter()
        .enumerate()
        .filter(|(i, t)| *i != ego && t.valid[cur])
        .map(|(i, t)| (dist([t.x[cur], t.y[cur]], [frame.x, frame.y]), i))
        .collect();
    cand.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for (slot, &(_, ti)) in cand.iter().take(n).enumerate() {
        let t = &scn.tracks[ti];
        let own = Pose::new(t.x[cur], t.y[cur], t.heading[cur]);
        for k in 0..h {
            let f = start + k;
            if !t.valid[f] {
                continue;
            }
            let kin = kinematics(t, f, dt);
            let pos = frame.to_local([t.x[f], t.y[f]]);
            let hd = frame.heading_to_local(t.heading[f]);
            let v = frame.rotate_to_local([kin.vx, kin.vy]);
            let a = frame.rotate_to_local([kin.ax, kin.ay]);
            let off = own.to_local([t.x[f], t.y[f]]);
            let row = [
                pos[0],
                pos[1],
                hd.cos(),
                hd.sin(),
                v[0],
                v[1],
                a[0],
                a[1],
                t.length,
                t.width,
                t.height,
                off[0],
                off[1],
            ];
            let o = (slot * h + k) * dims::AGENT;
            for (dst, src) in s.agents[o..o + dims::AGENT].iter_mut().zip(row) {
                *dst = src as f32;
            }
            s.agents_mask[slot * h + k] = 1;
        }
        let o = slot * tf;
        write_future(
            t,
            cur,
            tf,
            frame,
            &mut s.agents_future[o * 3..(o + tf) * 3],
            &mut s.agents_future_mask[o..o + tf],
        );
    }
}

/// The M lane pieces nearest the ego, resampled, as map rows and masks; the signal column is
/// the lane's traffic light at the current frame `cur`.
fn write_lanes(scn: &Scenario, cur: usize, frame: &Pose, cfg: &DataConfig, s: &mut Sample) {
    let (m, p) = (cfg.lanes, cfg.lane_points);
    let signal = |lane: &str| {
        scn.signals
            .iter()
            .find(|sig| sig.lane == lane)
            .map_or(0.0, |sig| sig.states[cur].code())
    };
    for (slot, piece) in lane_pieces(scn, frame, cfg).into_iter().take(m).enumerate() {
        let lane = &scn.lanes[piece.lane];
        let light = signal(&lane.id);
        for (k, (pt, hd)) in piece.points.iter().enumerate() {
            let q = frame.to_local(*pt);
            let lh = frame.heading_to_local(*hd);
            let row = [
                q[0] as f32,
                q[1] as f32,
                lh.cos() as f32,
                lh.sin() as f32,
                lane.kind.code(),
                lane.left_boundary.code(),
                lane.right_boundary.code(),
                light,
            ];
            let o = (slot * p + k) * dims::LANE;
            s.map[o..o + dims::LANE].copy_from_slice(&row);
            s.map_mask[slot * p + k] = 1;
        }
    }
}

/// Future frames cur+1 ..= cur+tf as (x, y, heading) in `frame`.
fn write_future(t: &Track, cur: usize, tf: usize, frame: &Pose, out: &mut [f32], mask: &mut [u8]) {
    for k in 0..tf {
        let f = cur + 1 + k;
        if !t.valid[f] {
            continue;
        }
        let q = frame.to_local([t.x[f], t.y[f]]);
        out[k * 3..k * 3 + 3].copy_from_slice(&[
            q[0] as f32,
            q[1] as f32,
            frame.heading_to_local(t.heading[f]) as f32,
        ]);
        mask[k] = 1;
    }
}

/// Which tracks serve as ego for the window starting at `start` under a policy.
pub fn egos_for_window(
    scn: &Scenario,
    policy: crate::scenario::EgoPolicy,
    start: usize,
    window: usize,
) -> Vec<usize> {
    use crate::scenario::{AgentType, EgoPolicy};
    match policy {
        // The importer puts the focal track (AV2) in `scn.ego` when asked for it.
        EgoPolicy::Sdc | EgoPolicy::Focal => vec![scn.ego],
        EgoPolicy::Last => vec![scn.tracks.len() - 1],
        EgoPolicy::All => scn
            .tracks
            .iter()
            .enumerate()
            .filter(|(i, t)| {
                *i == scn.ego
                    || (t.kind == AgentType::Vehicle
                        && t.valid[start..start + window].iter().all(|v| *v))
            })
            .map(|(i, _)| i)
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pieces near the origin are exactly those of resampling the whole lane.
    #[test]
    fn near_pieces_match_the_full_resampling() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/test-tiny.json");
        let mut cfg = crate::config::Config::load(&path, &[]).unwrap().data;
        let mut rng = crate::util::Rng::new(7);
        for case in 0..300 {
            cfg.lane_points = [2, 5, 20][case % 3];
            cfg.lane_spacing = [0.5, 1.0, 3.0][case % 3];
            let n = 2 + case % 9;
            let line: Vec<[f64; 2]> = (0..n)
                .map(|_| {
                    let s = if case % 5 == 0 { 2000.0 } else { 150.0 };
                    [s * (rng.uniform() - 0.5), s * (rng.uniform() - 0.5)]
                })
                .collect();
            let origin = [40.0 * (rng.uniform() - 0.5), 40.0 * (rng.uniform() - 0.5)];
            let pts = crate::geometry::resample(&line, cfg.lane_spacing, 0.0, usize::MAX);
            let step = cfg.lane_points.saturating_sub(1).max(1);
            let mut want = Vec::new();
            let mut s = 0;
            while s + 1 < pts.len() {
                let piece = pts[s..(s + cfg.lane_points).min(pts.len())].to_vec();
                if piece
                    .iter()
                    .any(|(p, _)| dist(*p, origin) <= cfg.map_radius)
                {
                    want.push(piece);
                }
                s += step;
            }
            let got: Vec<_> = near_pieces(&line, origin, &cfg)
                .into_iter()
                .filter(|pc| pc.iter().any(|(p, _)| dist(*p, origin) <= cfg.map_radius))
                .collect();
            assert_eq!(got, want, "case {case}");
        }
    }
}
