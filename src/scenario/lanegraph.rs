//! Lane connectivity rebuilt from geometry, and the indexed lane graph the route builder walks.
//!
//! Some sources (the GPUDrive JSON layout) carry lane centerlines but no successor ids, so
//! [`connect_lanes`] links lane A to lane B when A ends where B starts and the two point the
//! same way. [`LaneGraph`] turns the id-based links into index lists and keeps a spatial grid so
//! "which lanes are near this point" does not scan the whole map.

use std::collections::HashMap;

use crate::geometry::{arc_lengths, dedup, dist, wrap_angle};

use super::Lane;

/// Metres between A's end and B's start that still count as "touching"; WOMD lanes meet within
/// centimetres, so 1.5 m tolerates sloppy maps without bridging real gaps.
pub const DEFAULT_MAX_GAP: f64 = 1.5;
/// Degrees the heading may turn across a lane joint; sharper joints are not one driving path.
pub const DEFAULT_MAX_HEADING_DEG: f64 = 45.0;

/// Heading sampled over this many metres at a lane end, so one tiny end segment (a few cm,
/// common in digitised maps) cannot give a wild direction.
const END_HEADING_SPAN: f64 = 1.0;

/// Direction (rad) of the first `END_HEADING_SPAN` metres of a polyline; `None` when degenerate.
pub fn start_heading(line: &[[f64; 2]]) -> Option<f64> {
    let a = *line.first()?;
    let b = line
        .iter()
        .skip(1)
        .find(|p| dist(a, **p) >= END_HEADING_SPAN)
        .or(line.last())?;
    (dist(a, *b) > 1e-9).then(|| (b[1] - a[1]).atan2(b[0] - a[0]))
}

/// Direction (rad) of the last `END_HEADING_SPAN` metres of a polyline; `None` when degenerate.
pub fn end_heading(line: &[[f64; 2]]) -> Option<f64> {
    let b = *line.last()?;
    let a = line
        .iter()
        .rev()
        .skip(1)
        .find(|p| dist(b, **p) >= END_HEADING_SPAN)
        .or(line.first())?;
    (dist(*a, b) > 1e-9).then(|| (b[1] - a[1]).atan2(b[0] - a[0]))
}

/// Adds the successor/predecessor links that geometry implies: B follows A when A's last point
/// is within `max_gap` m of B's first point and the headings there differ by at most
/// `max_heading_deg`. Existing links are kept; a lane is never linked to itself (by index or id).
/// Returns how many successor links were added.
pub fn connect_lanes(lanes: &mut [Lane], max_gap: f64, max_heading_deg: f64) -> usize {
    let max_dh = max_heading_deg.to_radians();
    let cell = max_gap.max(1e-3);
    let key = |p: [f64; 2]| ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
    // (start point, start heading, end point, end heading); None for a degenerate lane.
    type Ends = Option<([f64; 2], f64, [f64; 2], f64)>;
    let ends: Vec<Ends> = lanes
        .iter()
        .map(|l| {
            let line = &l.centerline;
            Some((
                *line.first()?,
                start_heading(line)?,
                *line.last()?,
                end_heading(line)?,
            ))
        })
        .collect();
    let mut starts: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, e) in ends.iter().enumerate() {
        if let Some((p, ..)) = e {
            starts.entry(key(*p)).or_default().push(i);
        }
    }
    let mut found = Vec::new();
    for (a, e) in ends.iter().enumerate() {
        let Some((_, _, pe, he)) = *e else { continue };
        let (kx, ky) = key(pe);
        for dx in -1..=1 {
            for dy in -1..=1 {
                let Some(cands) = starts.get(&(kx + dx, ky + dy)) else {
                    continue;
                };
                for &b in cands {
                    let (pb, hb, ..) = ends[b].unwrap();
                    if b != a
                        && lanes[b].id != lanes[a].id
                        && dist(pe, pb) <= max_gap
                        && wrap_angle(hb - he).abs() <= max_dh
                    {
                        found.push((a, b));
                    }
                }
            }
        }
    }
    found.sort_unstable();
    let mut added = 0;
    for (a, b) in found {
        let (aid, bid) = (lanes[a].id.clone(), lanes[b].id.clone());
        if !lanes[a].successors.contains(&bid) {
            lanes[a].successors.push(bid);
            added += 1;
        }
        if !lanes[b].predecessors.contains(&aid) {
            lanes[b].predecessors.push(aid);
        }
    }
    added
}

/// Uniform grid over polyline segments: answers "which segments may lie in this box" without a
/// scan over the whole map. Entries are (polyline index, index of the segment's first vertex).
///
/// A segment is entered in the cells its bounding box covers, up to [`MAX_CELLS_PER_SEGMENT`];
/// a longer one (a vertex far from the rest, a very long straight) goes to a list every query
/// visits. Memory is therefore at most that many entries a segment, and a query box larger than
/// the grid's extent is answered by a scan of the filled cells: neither grows with how large the
/// coordinates are.
#[derive(Debug, Clone)]
pub struct SegmentGrid {
    cell: f64,
    cells: HashMap<(i64, i64), Vec<(u32, u32)>>,
    long: Vec<(u32, u32)>,
}

/// Most grid cells one segment is entered in (a 5 m grid: a segment of ~300 m diagonal).
pub const MAX_CELLS_PER_SEGMENT: u64 = 4096;

impl SegmentGrid {
    /// `cell` in metres; about the typical query radius works well.
    pub fn new(cell: f64) -> Self {
        Self {
            cell: cell.max(1e-3),
            cells: HashMap::new(),
            long: Vec::new(),
        }
    }

    /// Cell index of a coordinate; saturates for coordinates beyond i64 cells (and NaN -> 0).
    fn key(&self, v: f64) -> i64 {
        (v / self.cell).floor() as i64
    }

    /// Cells a box spans, without overflow.
    fn span(&self, lo: [f64; 2], hi: [f64; 2]) -> ((i64, i64), (i64, i64), u128) {
        let (x0, x1) = (self.key(lo[0]), self.key(hi[0]));
        let (y0, y1) = (self.key(lo[1]), self.key(hi[1]));
        let n = |a: i64, b: i64| (b as i128 - a as i128 + 1).max(0) as u128;
        ((x0, x1), (y0, y1), n(x0, x1) * n(y0, y1))
    }

    pub fn insert(&mut self, poly: usize, line: &[[f64; 2]]) {
        for (k, w) in line.windows(2).enumerate() {
            let lo = [w[0][0].min(w[1][0]), w[0][1].min(w[1][1])];
            let hi = [w[0][0].max(w[1][0]), w[0][1].max(w[1][1])];
            let ((x0, x1), (y0, y1), n) = self.span(lo, hi);
            let entry = (poly as u32, k as u32);
            if n > MAX_CELLS_PER_SEGMENT as u128 {
                self.long.push(entry);
                continue;
            }
            for cx in x0..=x1 {
                for cy in y0..=y1 {
                    self.cells.entry((cx, cy)).or_default().push(entry);
                }
            }
        }
    }

    /// Segments whose cells meet the box [lo, hi]; may repeat a segment and include some
    /// outside the box (callers test the real geometry).
    pub fn query(&self, lo: [f64; 2], hi: [f64; 2], mut f: impl FnMut(usize, usize)) {
        for &(p, s) in &self.long {
            f(p as usize, s as usize);
        }
        let ((x0, x1), (y0, y1), n) = self.span(lo, hi);
        if n > self.cells.len() as u128 {
            // Sorted, so the visiting order is the same as the cell loop's below.
            let mut keys: Vec<&(i64, i64)> = self
                .cells
                .keys()
                .filter(|(cx, cy)| (x0..=x1).contains(cx) && (y0..=y1).contains(cy))
                .collect();
            keys.sort_unstable();
            for k in keys {
                for &(p, s) in &self.cells[k] {
                    f(p as usize, s as usize);
                }
            }
            return;
        }
        for cx in x0..=x1 {
            for cy in y0..=y1 {
                if let Some(v) = self.cells.get(&(cx, cy)) {
                    for &(p, s) in v {
                        f(p as usize, s as usize);
                    }
                }
            }
        }
    }
}

/// The lanes of one scenario as an index graph. Centerlines are stored de-duplicated so every
/// segment has a heading; arc lengths refer to these lines, not the raw ones.
#[derive(Debug, Clone)]
pub struct LaneGraph {
    /// Lane id -> index into the scenario's `lanes` (the first lane, if an id repeats).
    pub index: HashMap<String, usize>,
    pub successors: Vec<Vec<usize>>,
    pub predecessors: Vec<Vec<usize>>,
    pub lines: Vec<Vec<[f64; 2]>>,
    /// Cumulative arc length (m) at each vertex of `lines[i]`.
    pub cum: Vec<Vec<f64>>,
    grid: SegmentGrid,
}

/// Grid cell of the lane lookup (m): about the route matching radius.
const LANE_GRID_CELL: f64 = 5.0;

impl LaneGraph {
    pub fn new(lanes: &[Lane]) -> Self {
        let mut index = HashMap::with_capacity(lanes.len());
        for (i, l) in lanes.iter().enumerate() {
            index.entry(l.id.clone()).or_insert(i);
        }
        let resolve = |ids: &[String], me: usize| {
            let mut v: Vec<usize> = ids
                .iter()
                .filter_map(|id| index.get(id).copied())
                .filter(|&j| j != me)
                .collect();
            v.dedup();
            v
        };
        let successors = lanes
            .iter()
            .enumerate()
            .map(|(i, l)| resolve(&l.successors, i))
            .collect();
        let predecessors = lanes
            .iter()
            .enumerate()
            .map(|(i, l)| resolve(&l.predecessors, i))
            .collect();
        let lines: Vec<Vec<[f64; 2]>> = lanes.iter().map(|l| dedup(&l.centerline)).collect();
        let cum = lines.iter().map(|l| arc_lengths(l)).collect();
        let mut grid = SegmentGrid::new(LANE_GRID_CELL);
        for (i, l) in lines.iter().enumerate() {
            grid.insert(i, l);
        }
        Self {
            index,
            successors,
            predecessors,
            lines,
            cum,
            grid,
        }
    }

    pub fn len(&self) -> usize {
        self.lines.len()
    }

    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// Centerline length of lane `i` in metres.
    pub fn length(&self, i: usize) -> f64 {
        self.cum[i].last().copied().unwrap_or(0.0)
    }

    /// Lanes with a segment possibly within `radius` m of `p`, ascending, without repeats.
    pub fn lanes_near(&self, p: [f64; 2], radius: f64) -> Vec<usize> {
        let mut out = Vec::new();
        self.grid.query(
            [p[0] - radius, p[1] - radius],
            [p[0] + radius, p[1] + radius],
            |l, _| out.push(l),
        );
        out.sort_unstable();
        out.dedup();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lane(id: &str, pts: &[[f64; 2]]) -> Lane {
        Lane {
            id: id.into(),
            centerline: pts.to_vec(),
            kind: Default::default(),
            left_boundary: Default::default(),
            right_boundary: Default::default(),
            successors: vec![],
            predecessors: vec![],
            speed_limit: None,
        }
    }

    #[test]
    fn keeps_existing_links_and_never_self_links() {
        // A loop-shaped lane whose end touches its own start must not become its own successor.
        let mut lanes = vec![
            lane(
                "a",
                &[
                    [0.0, 0.0],
                    [10.0, 0.0],
                    [10.0, 10.0],
                    [0.0, 10.0],
                    [0.0, 0.5],
                ],
            ),
            lane("b", &[[0.0, 0.0], [-10.0, 0.0]]),
        ];
        lanes[0].successors.push("zzz".into());
        let added = connect_lanes(&mut lanes, DEFAULT_MAX_GAP, 100.0);
        assert_eq!(added, 1);
        assert_eq!(
            lanes[0].successors,
            vec!["zzz".to_string(), "b".to_string()]
        );
        assert_eq!(lanes[1].predecessors, vec!["a".to_string()]);
        // Running again adds nothing.
        assert_eq!(connect_lanes(&mut lanes, DEFAULT_MAX_GAP, 100.0), 0);
        let g = LaneGraph::new(&lanes);
        assert_eq!(g.successors[0], vec![1]);
        assert_eq!(g.predecessors[1], vec![0]);
        assert!((g.length(0) - 39.5).abs() < 1e-9);
    }

    #[test]
    fn end_headings_ignore_tiny_end_segments() {
        let line = [[0.0, 0.0], [5.0, 0.0], [5.0, 0.01]];
        assert!(end_heading(&line).unwrap().abs() < 0.01);
        assert!(start_heading(&[[0.0, 0.0], [0.0, 0.0]]).is_none());
    }
}
