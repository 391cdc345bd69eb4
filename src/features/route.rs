//! The navigation route: where the ego is meant to go, as a polyline in the global frame.
//!
//! The paper derives it "by backtracking from the ego vehicle's future trajectory"; it "always
//! originates near the ego vehicle and extends forward up to 1500 m". We match the ego's logged
//! future onto the lane graph, follow the matched lanes, and extend along the straightest
//! successors. Matching frame by frame to the nearest lane flips between overlapping lanes inside
//! junctions, so the lane sequence is chosen by dynamic programming (Viterbi) over frames, where
//! staying on a lane or moving to a successor is cheap and any other jump (a lane change) costs
//! a fixed penalty.

use std::collections::{HashMap, HashSet};

use crate::geometry::{dedup, dist, interpolate, polyline_length, project, resample, wrap_angle};
use crate::scenario::lanegraph::{end_heading, start_heading, LaneGraph};
use crate::scenario::Scenario;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RouteParams {
    /// Metres between consecutive route points.
    pub spacing: f64,
    /// P_r: the route has at most this many points.
    pub max_points: usize,
    /// A future position matches a lane within this lateral distance (m).
    pub match_radius: f64,
    /// ... and when the ego's heading agrees with the lane's within this many degrees.
    pub max_heading_deg: f64,
}

impl Default for RouteParams {
    /// The paper's 500 points, 3 m apart: 1500 m.
    fn default() -> Self {
        Self {
            spacing: 3.0,
            max_points: 500,
            match_radius: 3.5,
            max_heading_deg: 45.0,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RouteSource {
    /// The scenario's own route (`Scenario::route` lane ids), e.g. from SUMO.
    Given,
    /// The ego's logged future matched onto the lane graph.
    Matched,
    /// No lane matched: the logged future itself, extended straight.
    Trajectory,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// Global frame: (x, y) in metres and heading in radians, `spacing` apart along the route,
    /// starting at the ego's projection at the current frame.
    pub points: Vec<([f64; 2], f64)>,
    /// Lane indices followed, in order (consecutive repeats removed).
    pub lanes: Vec<usize>,
    pub source: RouteSource,
}

impl Route {
    /// Length of the point sequence in metres.
    pub fn length(&self) -> f64 {
        self.points.windows(2).map(|w| dist(w[0].0, w[1].0)).sum()
    }
}

/// Metres of lateral distance one radian of heading mismatch is worth in the matching cost.
const HEADING_WEIGHT: f64 = 2.0;
/// Cost of moving to a successor lane, per hop: small, so staying on a lane is preferred
/// while both fit equally.
const HOP_COST: f64 = 0.2;
/// Successor hops allowed between two consecutive matched frames: short internal lanes of a
/// junction can be crossed within one frame.
const MAX_HOPS: usize = 3;
/// Cost of a transition that is not along the graph (a lane change, or a gap in the map):
/// larger than the per-frame cost difference of two overlapping lanes, so the path does not
/// flip between them.
const JUMP_COST: f64 = 4.0;
/// The trajectory fallback is extended straight to at least this length (m).
const MIN_TRAJECTORY_ROUTE: f64 = 100.0;

/// Builds the ego's route for the window whose current frame is `current` and whose last
/// future frame (inclusive) is `last`. `graph` must be `LaneGraph::new(&scn.lanes)`.
pub fn build_route(
    scn: &Scenario,
    graph: &LaneGraph,
    ego: usize,
    current: usize,
    last: usize,
    p: &RouteParams,
) -> Route {
    let t = &scn.tracks[ego];
    let n = t.valid.len();
    let frames: Vec<usize> = (current..=last.min(n.saturating_sub(1)))
        .filter(|&f| t.valid[f])
        .collect();
    let Some(&f0) = frames.first() else {
        return Route {
            points: Vec::new(),
            lanes: Vec::new(),
            source: RouteSource::Trajectory,
        };
    };
    let start_pos = [t.x[f0], t.y[f0]];
    let reach = p.spacing * p.max_points as f64;

    if let Some(ids) = &scn.route {
        let given: Vec<usize> = ids
            .iter()
            .filter_map(|id| graph.index.get(id).copied())
            .filter(|&l| graph.lines[l].len() >= 2)
            .collect();
        if !given.is_empty() {
            let (k0, _) = given
                .iter()
                .enumerate()
                .map(|(k, &l)| (k, project(&graph.lines[l], &graph.cum[l], start_pos).1))
                .fold((0, f64::INFINITY), |b, x| if x.1 < b.1 { x } else { b });
            let first = given[k0];
            let s0 = project(&graph.lines[first], &graph.cum[first], start_pos).0;
            let mut pieces = vec![Piece {
                lane: first,
                s0,
                s1: graph.length(first),
            }];
            pieces.extend(given[k0 + 1..].iter().map(|&l| Piece {
                lane: l,
                s0: 0.0,
                s1: graph.length(l),
            }));
            return finish(graph, Vec::new(), pieces, RouteSource::Given, p);
        }
    }

    if let Some((mut pieces, first)) = match_future(t, &frames, graph, p) {
        let l0 = pieces[0].lane;
        let (s0, d0, _) = project(&graph.lines[l0], &graph.cum[l0], start_pos);
        // An ego off the map at the current frame (a car park, a missing lane) drives its
        // logged path until it first matches a lane, so the route still starts at the ego.
        let prefix: Vec<[f64; 2]> = if d0 <= p.match_radius {
            pieces[0].s0 = s0.min(pieces[0].s1);
            Vec::new()
        } else {
            frames[..first].iter().map(|&f| [t.x[f], t.y[f]]).collect()
        };
        extend_straightest(graph, &mut pieces, reach);
        return finish(graph, prefix, pieces, RouteSource::Matched, p);
    }

    let mut line: Vec<[f64; 2]> =
        dedup(&frames.iter().map(|&f| [t.x[f], t.y[f]]).collect::<Vec<_>>());
    let len = polyline_length(&line);
    if len < MIN_TRAJECTORY_ROUTE {
        let fl = *frames.last().unwrap();
        let (s, c) = t.heading[fl].sin_cos();
        let end = *line.last().unwrap();
        let extra = MIN_TRAJECTORY_ROUTE - len;
        line.push([end[0] + c * extra, end[1] + s * extra]);
    }
    Route {
        points: resample(&line, p.spacing, 0.0, p.max_points),
        lanes: Vec::new(),
        source: RouteSource::Trajectory,
    }
}

/// Part [s0, s1] (m of arc length) of one lane's centerline.
#[derive(Debug, Clone, Copy)]
struct Piece {
    lane: usize,
    s0: f64,
    s1: f64,
}

#[derive(Debug, Clone, Copy)]
struct Cand {
    lane: usize,
    s: f64,
    cost: f64,
}

/// Lanes reachable from one lane within `MAX_HOPS` successor hops: target -> (hops, previous).
type Reach = HashMap<usize, (usize, usize)>;

fn reachable(graph: &LaneGraph, from: usize) -> Reach {
    let mut out: Reach = HashMap::new();
    let mut frontier = vec![from];
    for hops in 1..=MAX_HOPS {
        let mut next = Vec::new();
        for &a in &frontier {
            for &b in &graph.successors[a] {
                if b != from && !out.contains_key(&b) {
                    out.insert(b, (hops, a));
                    next.push(b);
                }
            }
        }
        frontier = next;
    }
    out
}

/// Viterbi over the matched frames; returns the pieces of the chosen lane sequence (the first
/// starting at the first match, the last running to its lane's end) and the position in
/// `frames` of the first matched frame, or `None` when no frame matched any lane.
fn match_future(
    t: &crate::scenario::Track,
    frames: &[usize],
    graph: &LaneGraph,
    p: &RouteParams,
) -> Option<(Vec<Piece>, usize)> {
    let max_dh = p.max_heading_deg.to_radians();
    let all: Vec<Vec<Cand>> = frames
        .iter()
        .map(|&f| {
            let q = [t.x[f], t.y[f]];
            graph
                .lanes_near(q, p.match_radius)
                .into_iter()
                .filter_map(|l| {
                    let (s, d, h) = project(&graph.lines[l], &graph.cum[l], q);
                    let dh = wrap_angle(t.heading[f] - h).abs();
                    (d <= p.match_radius && dh <= max_dh).then_some(Cand {
                        lane: l,
                        s,
                        cost: d + HEADING_WEIGHT * dh,
                    })
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let first = all.iter().position(|c| !c.is_empty())?;
    let layers: Vec<Vec<Cand>> = all.into_iter().filter(|c| !c.is_empty()).collect();
    let mut reach_cache: HashMap<usize, Reach> = HashMap::new();
    let mut cost: Vec<f64> = layers[0].iter().map(|c| c.cost).collect();
    let mut back: Vec<Vec<usize>> = vec![Vec::new()];
    for k in 1..layers.len() {
        let (prev, cur) = (&layers[k - 1], &layers[k]);
        for c in prev {
            reach_cache
                .entry(c.lane)
                .or_insert_with(|| reachable(graph, c.lane));
        }
        let mut next_cost = Vec::with_capacity(cur.len());
        let mut next_back = Vec::with_capacity(cur.len());
        for c in cur {
            let mut best = (f64::INFINITY, 0);
            for (i, pc) in prev.iter().enumerate() {
                let tr = if pc.lane == c.lane {
                    0.0
                } else if let Some(&(hops, _)) = reach_cache[&pc.lane].get(&c.lane) {
                    HOP_COST * hops as f64
                } else {
                    JUMP_COST
                };
                let v = cost[i] + tr;
                if v < best.0 {
                    best = (v, i);
                }
            }
            next_cost.push(best.0 + c.cost);
            next_back.push(best.1);
        }
        cost = next_cost;
        back.push(next_back);
    }
    let mut j = (0..cost.len()).fold(0, |b, i| if cost[i] < cost[b] { i } else { b });
    let mut path = vec![layers[layers.len() - 1][j]];
    for k in (1..layers.len()).rev() {
        j = back[k][j];
        path.push(layers[k - 1][j]);
    }
    path.reverse();

    let mut pieces = vec![Piece {
        lane: path[0].lane,
        s0: path[0].s,
        s1: graph.length(path[0].lane),
    }];
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        if a.lane == b.lane {
            continue;
        }
        if let Some(reach) = reach_cache.get(&a.lane).filter(|r| r.contains_key(&b.lane)) {
            let mut chain = vec![b.lane];
            let mut x = b.lane;
            while let Some(&(_, prev)) = reach.get(&x) {
                if prev == a.lane {
                    break;
                }
                chain.push(prev);
                x = prev;
            }
            chain.reverse();
            pieces.extend(chain.into_iter().map(|l| Piece {
                lane: l,
                s0: 0.0,
                s1: graph.length(l),
            }));
        } else {
            let last = pieces.last_mut().unwrap();
            last.s1 = a.s.max(last.s0);
            pieces.push(Piece {
                lane: b.lane,
                s0: b.s,
                s1: graph.length(b.lane),
            });
        }
    }
    Some((pieces, first))
}

/// Appends successors, each time the one whose start best continues the current lane's end,
/// until `reach` metres are covered, a lane has no successor, or a lane would repeat.
fn extend_straightest(graph: &LaneGraph, pieces: &mut Vec<Piece>, reach: f64) {
    let mut seen: HashSet<usize> = pieces.iter().map(|pc| pc.lane).collect();
    let mut total: f64 = pieces.iter().map(|pc| pc.s1 - pc.s0).sum();
    while total < reach {
        let cur = pieces.last().unwrap().lane;
        let Some(he) = end_heading(&graph.lines[cur]) else {
            break;
        };
        let best = graph.successors[cur]
            .iter()
            .filter_map(|&s| start_heading(&graph.lines[s]).map(|h| (s, wrap_angle(h - he).abs())))
            .fold(None, |b: Option<(usize, f64)>, x| {
                if b.is_none_or(|b| x.1 < b.1) {
                    Some(x)
                } else {
                    b
                }
            });
        let Some((next, _)) = best else { break };
        if !seen.insert(next) {
            break;
        }
        let len = graph.length(next);
        pieces.push(Piece {
            lane: next,
            s0: 0.0,
            s1: len,
        });
        total += len;
    }
}

fn finish(
    graph: &LaneGraph,
    prefix: Vec<[f64; 2]>,
    pieces: Vec<Piece>,
    source: RouteSource,
    p: &RouteParams,
) -> Route {
    let mut line = prefix;
    let mut lanes: Vec<usize> = Vec::new();
    for pc in pieces.iter().filter(|pc| graph.lines[pc.lane].len() >= 2) {
        let (l, cum) = (&graph.lines[pc.lane], &graph.cum[pc.lane]);
        line.push(interpolate(l, cum, pc.s0).0);
        line.extend(
            l.iter()
                .zip(cum)
                .filter(|(_, &s)| s > pc.s0 && s < pc.s1)
                .map(|(q, _)| *q),
        );
        line.push(interpolate(l, cum, pc.s1).0);
        if lanes.last() != Some(&pc.lane) {
            lanes.push(pc.lane);
        }
    }
    Route {
        points: resample(&line, p.spacing, 0.0, p.max_points),
        lanes,
        source,
    }
}
