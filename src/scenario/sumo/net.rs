//! The lane graph of a SUMO `*.net.xml`: lanes drivable by cars or bicycles, internal junction
//! lanes included (they are what links one edge to the next), and their connections.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use anyhow::{anyhow, bail, Result};

use super::xml::{parse_shape, Attrs, Tag, XmlFile};
use crate::scenario::{BoundaryType, LaneType};

/// Above this speed limit (m/s, 90 km/h) a road counts as a freeway.
const FREEWAY_SPEED: f64 = 25.0;

#[derive(Debug, Clone)]
pub struct NetLane {
    pub id: String,
    /// Index into [`Net::edges`].
    pub edge: usize,
    /// SUMO's lane index: 0 is the rightmost lane of the edge.
    pub index: usize,
    pub shape: Vec<[f64; 2]>,
    /// m/s.
    pub speed: f64,
    /// Metres (SUMO's default 3.2 where the file gives none).
    pub width: f64,
    pub kind: LaneType,
    pub left: BoundaryType,
    pub right: BoundaryType,
    pub successors: Vec<u32>,
    pub predecessors: Vec<u32>,
    /// min x, min y, max x, max y of the shape, for cheap distance culling.
    pub bbox: [f64; 4],
}

#[derive(Debug, Clone)]
pub struct NetEdge {
    pub id: String,
    pub internal: bool,
    from: Option<String>,
    to: Option<String>,
    /// Kept lanes of the edge, rightmost first.
    pub lanes: Vec<u32>,
}

#[derive(Debug, Default)]
pub struct Net {
    pub lanes: Vec<NetLane>,
    pub lane_index: HashMap<String, u32>,
    /// Every lane id of the file, also sidewalks, rail and bus-only lanes that are not kept:
    /// a vehicle on one of those is odd but not an error, a vehicle on an unknown lane is.
    pub all_lanes: HashSet<String>,
    pub edges: Vec<NetEdge>,
    pub edge_index: HashMap<String, usize>,
    /// Signal-controlled lanes, in file order.
    pub signal_links: Vec<SignalLink>,
}

/// SUMO permissions: `allow` wins over `disallow`; neither means every class may use the lane.
fn permits(class: &str, allow: Option<&str>, disallow: Option<&str>) -> bool {
    let has = |list: &str| {
        list.split_ascii_whitespace()
            .any(|c| c == class || c == "all")
    };
    match (allow, disallow) {
        (Some(a), _) => has(a),
        (None, Some(d)) => !has(d),
        (None, None) => true,
    }
}

struct RawConnection {
    from: String,
    from_lane: String,
    to: String,
    to_lane: String,
    via: Option<String>,
    /// The traffic light controlling the connection and its index in the light's state string.
    tl: Option<(String, usize)>,
}

/// A lane whose vehicles obey character `link` of traffic light `tl`'s state string: the
/// connection's internal (via) lane, or its from-lane when the net has no internal lanes.
#[derive(Debug, Clone)]
pub struct SignalLink {
    pub lane: u32,
    pub tl: String,
    pub link: usize,
}

impl Net {
    pub fn read(path: &Path) -> Result<Net> {
        let mut xf = XmlFile::open(path)?;
        let mut buf = Vec::new();
        let mut net = Net::default();
        let mut conns: Vec<RawConnection> = Vec::new();
        // Edge being read, and whether its lanes are kept at all (walking areas and crossings are not).
        let mut cur_edge: Option<(usize, bool)> = None;
        while let Some(tag) = xf.next(&mut buf)? {
            match tag {
                Tag::Open(el) => match el.name().as_ref() {
                    b"edge" => {
                        let a = Attrs::new(&el, "edge");
                        let edge = net
                            .add_edge(&a)
                            .map_err(|e| anyhow!("{}: {e}", xf.here()))?;
                        cur_edge = Some(edge);
                    }
                    b"lane" => {
                        let Some((edge, keep)) = cur_edge else {
                            continue;
                        };
                        let a = Attrs::new(&el, "lane");
                        net.add_lane(&a, edge, keep)
                            .map_err(|e| anyhow!("{}: {e}", xf.here()))?;
                    }
                    b"connection" => {
                        let a = Attrs::new(&el, "connection");
                        let res: Result<RawConnection> = (|| {
                            Ok(RawConnection {
                                from: a.req_str("from")?,
                                from_lane: a.req_str("fromLane")?,
                                to: a.req_str("to")?,
                                to_lane: a.req_str("toLane")?,
                                via: a.str("via")?,
                                tl: match (a.str("tl")?, a.f64("linkIndex")?) {
                                    (Some(tl), Some(k)) if k >= 0.0 => Some((tl, k as usize)),
                                    _ => None,
                                },
                            })
                        })();
                        conns.push(res.map_err(|e| anyhow!("{}: {e}", xf.here()))?);
                    }
                    _ => {}
                },
                Tag::Close(el) => {
                    if el.name().as_ref() == b"edge" {
                        cur_edge = None;
                    }
                }
                Tag::Skip => {}
            }
        }
        if net.lanes.is_empty() {
            return Err(anyhow!(
                "{}: no drivable <lane> elements",
                super::xml::file_name(path)
            ));
        }
        net.set_boundaries();
        net.link(&conns);
        Ok(net)
    }

    /// An `<edge>`: its index and whether its lanes are kept at all (walking areas and crossings
    /// are not).
    fn add_edge(&mut self, a: &Attrs) -> Result<(usize, bool)> {
        let id = a.req_str("id")?;
        let function = a.str("function")?.unwrap_or_default();
        let keep = !matches!(function.as_str(), "walkingarea" | "crossing");
        let idx = self.edges.len();
        self.edge_index.insert(id.clone(), idx);
        self.edges.push(NetEdge {
            internal: function == "internal" || id.starts_with(':'),
            from: a.str("from")?,
            to: a.str("to")?,
            id,
            lanes: Vec::new(),
        });
        Ok((idx, keep))
    }

    /// A `<lane>` of edge `edge`: every lane id is remembered, only drivable lanes of kept edges
    /// are kept.
    fn add_lane(&mut self, a: &Attrs, edge: usize, keep: bool) -> Result<()> {
        let id = a.req_str("id")?;
        self.all_lanes.insert(id.clone());
        if !keep {
            return Ok(());
        }
        let allow = a.str("allow")?;
        let disallow = a.str("disallow")?;
        let speed = a.req_f64("speed")?;
        let max = crate::scenario::bounds::MAX_SPEED_LIMIT;
        if !(0.0..=max).contains(&speed) {
            bail!(
                "<lane> {id}: attribute `speed` = {} m/s is outside 0..={max} m/s",
                crate::scenario::bounds::show(speed)
            );
        }
        let kind = if permits("passenger", allow.as_deref(), disallow.as_deref()) {
            if speed > FREEWAY_SPEED {
                LaneType::Freeway
            } else {
                LaneType::SurfaceStreet
            }
        } else if permits("bicycle", allow.as_deref(), disallow.as_deref()) {
            LaneType::BikeLane
        } else {
            return Ok(());
        };
        let shape = parse_shape(&a.req_str("shape")?)
            .map_err(|e| anyhow!("lane {id}: field `shape`: {e}"))?;
        if shape.len() < 2 {
            return Err(anyhow!(
                "lane {id}: field `shape` has {} points, needs 2",
                shape.len()
            ));
        }
        let index = a.f64("index")?.unwrap_or(0.0) as usize;
        let width = a.f64("width")?.unwrap_or(3.2);
        let mut bbox = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for p in &shape {
            bbox = [
                bbox[0].min(p[0]),
                bbox[1].min(p[1]),
                bbox[2].max(p[0]),
                bbox[3].max(p[1]),
            ];
        }
        let li = self.lanes.len() as u32;
        self.lane_index.insert(id.clone(), li);
        self.edges[edge].lanes.push(li);
        self.lanes.push(NetLane {
            id,
            edge,
            index,
            shape,
            speed,
            width,
            kind,
            left: BoundaryType::Unknown,
            right: BoundaryType::Unknown,
            successors: Vec::new(),
            predecessors: Vec::new(),
            bbox,
        });
        Ok(())
    }

    fn set_boundaries(&mut self) {
        let pairs: HashSet<(&str, &str)> = self
            .edges
            .iter()
            .filter(|e| !e.internal)
            .filter_map(|e| Some((e.from.as_deref()?, e.to.as_deref()?)))
            .collect();
        let mut sides = Vec::new();
        for e in &self.edges {
            if e.internal {
                continue;
            }
            let opposite = match (e.from.as_deref(), e.to.as_deref()) {
                (Some(f), Some(t)) => pairs.contains(&(t, f)),
                _ => false,
            };
            let mut lanes = e.lanes.clone();
            lanes.sort_by_key(|&l| self.lanes[l as usize].index);
            let n = lanes.len();
            for (k, &l) in lanes.iter().enumerate() {
                let right = if k == 0 {
                    BoundaryType::RoadEdge
                } else {
                    BoundaryType::BrokenWhite
                };
                let left = if k + 1 < n {
                    BoundaryType::BrokenWhite
                } else if opposite {
                    BoundaryType::SolidYellow
                } else {
                    BoundaryType::RoadEdge
                };
                sides.push((l, left, right));
            }
        }
        for (l, left, right) in sides {
            let lane = &mut self.lanes[l as usize];
            lane.left = left;
            lane.right = right;
        }
        for e in &mut self.edges {
            let lanes = &self.lanes;
            e.lanes.sort_by_key(|&l| lanes[l as usize].index);
        }
    }

    /// from-lane -> via (internal) lane when `via` is set, else from-lane -> to-lane. The via
    /// lane's own exit comes from the connection that starts at it; when the file lacks that
    /// one, via -> to-lane stands in for it.
    fn link(&mut self, conns: &[RawConnection]) {
        let add = |lanes: &mut Vec<NetLane>, a: u32, b: u32| {
            if !lanes[a as usize].successors.contains(&b) {
                lanes[a as usize].successors.push(b);
            }
            if !lanes[b as usize].predecessors.contains(&a) {
                lanes[b as usize].predecessors.push(a);
            }
        };
        let mut fallback = Vec::new();
        for c in conns {
            let from = self
                .lane_index
                .get(&format!("{}_{}", c.from, c.from_lane))
                .copied();
            let to = self
                .lane_index
                .get(&format!("{}_{}", c.to, c.to_lane))
                .copied();
            let via = c.via.as_ref().and_then(|v| self.lane_index.get(v).copied());
            if let (Some((tl, link)), Some(lane)) = (&c.tl, via.or(from)) {
                self.signal_links.push(SignalLink {
                    lane,
                    tl: tl.clone(),
                    link: *link,
                });
            }
            match (from, via, to) {
                (Some(f), Some(v), t) => {
                    add(&mut self.lanes, f, v);
                    if let Some(t) = t {
                        fallback.push((v, t));
                    }
                }
                (Some(f), None, Some(t)) if c.via.is_none() => add(&mut self.lanes, f, t),
                _ => {}
            }
        }
        for (v, t) in fallback {
            if self.lanes[v as usize].successors.is_empty() {
                add(&mut self.lanes, v, t);
            }
        }
    }

    pub fn lane(&self, i: u32) -> &NetLane {
        &self.lanes[i as usize]
    }

    pub fn lane_by_id(&self, id: &str) -> Option<u32> {
        self.lane_index.get(id).copied()
    }
}
