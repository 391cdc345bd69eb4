//! SUMO simulations: a directory with `*.net.xml`, `*.rou.xml` and FCD output (`*fcd*.xml`,
//! optionally gzipped), as `scripts/sumo-generate.sh` writes it.
//!
//! A simulation is one long scene, so it is cut into windows of `opts.window` frames, one
//! every `opts.stride` frames (frame = FCD timestep), and each window yields one scenario per
//! ego. Every passenger car present in all frames of a window may be its ego, whatever
//! `opts.ego` says (SUMO has no logged self-driving car, and `Last` means nothing here), but
//! at most [`EGOS_PER_WINDOW`] per window start: the ones with the smallest
//! `stable_hash("<vehicle>/<start frame>")`, which is deterministic yet does not follow the
//! same few cars through all their windows. All windows of a directory share the group (the
//! directory name), so they land in one split.
//!
//! A window keeps the tracks within [`TRACK_RADIUS`] of the ego at some frame of it and the
//! lanes within [`LANE_RADIUS`] of the ego at its middle frame. `route` is the ego's lane-level
//! navigation route: the lanes it drives in the window (internal junction lanes included, gaps
//! between samples bridged through the lane graph, a lane driven twice cut back to its first
//! visit), continued over the rest of its SUMO route by lane connections while the lanes stay
//! in the window's lane set. Consecutive route lanes are linked or side by side on one edge.

mod fcd;
mod net;
mod tls;
mod xml;

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context, Result};

pub use fcd::{sumo_heading, VType};
pub use net::{Net, NetLane};

use self::fcd::{Demand, Fcd, FcdVehicle, Sample, NO_LANE};
use self::tls::TlsStates;
use super::{ImportOptions, Lane, LaneSignal, Loaded, Scenario, SignalState, Track, FORMAT_TAG};
use crate::geometry::{arc_lengths, dist, project};
use crate::util::stable_hash;

/// Most egos taken from one window start: bounds the samples of a dense simulation.
pub const EGOS_PER_WINDOW: usize = 8;
/// Metres from the ego, at any frame of the window, within which other tracks are kept.
pub const TRACK_RADIUS: f64 = 150.0;
/// Metres from the ego at the window's middle frame within which lanes are kept.
pub const LANE_RADIUS: f64 = 250.0;

/// A SUMO simulation directory holds a `*.net.xml` (or `.net.xml.gz`) file.
pub fn is_simulation_dir(p: &Path) -> bool {
    p.is_dir()
        && std::fs::read_dir(p)
            .map(|d| {
                d.flatten()
                    .any(|e| is_net_file(&e.file_name().to_string_lossy()))
            })
            .unwrap_or(false)
}

/// A directory that holds any SUMO simulation file (network, routes or FCD): packed as a
/// simulation, so one that lacks a file is skipped naming it rather than passed over.
pub fn looks_like_simulation(p: &Path) -> bool {
    p.is_dir()
        && std::fs::read_dir(p)
            .map(|d| {
                d.flatten().any(|e| {
                    let n = e.file_name().to_string_lossy().into_owned();
                    let xml = n.ends_with(".xml") || n.ends_with(".xml.gz");
                    is_net_file(&n) || (xml && (n.contains(".rou.") || n.contains("fcd")))
                })
            })
            .unwrap_or(false)
}

fn is_net_file(name: &str) -> bool {
    name.ends_with(".net.xml") || name.ends_with(".net.xml.gz")
}

/// The files of one simulation directory.
#[derive(Debug)]
struct SimFiles {
    net: PathBuf,
    fcd: PathBuf,
    /// Route files, then additional files: both may define vTypes.
    demand: Vec<PathBuf>,
    /// Traffic-light states (`*tls*.xml[.gz]`), when the simulation wrote them.
    tls: Option<PathBuf>,
}

impl SimFiles {
    fn find(dir: &Path) -> Result<SimFiles> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .with_context(|| "cannot list the directory".to_string())?
            .flatten()
            .filter(|e| e.path().is_file())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        let is_xml = |n: &str| n.ends_with(".xml") || n.ends_with(".xml.gz");
        let pick = |what: &str, pat: &str, found: Vec<&String>| -> Result<PathBuf> {
            match found.as_slice() {
                [one] => Ok(dir.join(one)),
                [] => bail!("no {what} file ({pat}) in the simulation directory"),
                many => bail!(
                    "{} {what} files ({}) in the simulation directory, expected one",
                    many.len(),
                    many.iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
        };
        let net = pick(
            "network",
            "*.net.xml[.gz]",
            names.iter().filter(|n| is_net_file(n)).collect(),
        )?;
        let fcd = pick(
            "FCD",
            "*fcd*.xml[.gz]",
            names
                .iter()
                .filter(|n| is_xml(n) && n.contains("fcd") && !is_net_file(n))
                .collect(),
        )?;
        let mut demand: Vec<PathBuf> = names
            .iter()
            .filter(|n| n.ends_with(".rou.xml") || n.ends_with(".rou.xml.gz"))
            .map(|n| dir.join(n))
            .collect();
        if demand.is_empty() {
            bail!("no routes file (*.rou.xml[.gz]) in the simulation directory");
        }
        demand.extend(
            names
                .iter()
                .filter(|n| n.ends_with(".add.xml") || n.ends_with(".add.xml.gz"))
                .map(|n| dir.join(n)),
        );
        let tls: Vec<&String> = names
            .iter()
            .filter(|n| is_xml(n) && n.contains("tls") && !is_net_file(n) && !n.contains(".add."))
            .collect();
        let tls = match tls.len() {
            0 => None,
            _ => Some(pick("traffic-light state", "*tls*.xml[.gz]", tls)?),
        };
        Ok(SimFiles {
            net,
            fcd,
            demand,
            tls,
        })
    }
}

/// A parsed simulation, ready to be cut into windows.
struct Simulation {
    name: String,
    net: Net,
    demand: Demand,
    fcd: Fcd,
    /// Vehicle index -> its vType, resolved once.
    vtypes: Vec<VType>,
    /// Empty when the directory has no traffic-light output (every signal then `Unknown`).
    tls: TlsStates,
}

/// Reads every (ego, window) scenario of a simulation directory. The outer error is a
/// directory whose files cannot be read; see [`load_each`] to avoid holding all windows.
pub fn load(path: &Path, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    let mut out = Vec::new();
    load_each(path, opts, |l| {
        out.push(l);
        Ok(())
    })?;
    Ok(out)
}

/// Like [`load`], handing each window to `f` as it is cut, so memory stays that of the parsed
/// simulation (compact per-vehicle samples) plus one scenario.
pub fn load_each(
    path: &Path,
    opts: &ImportOptions,
    mut f: impl FnMut(Loaded) -> Result<()>,
) -> Result<()> {
    if opts.window == 0 || opts.stride == 0 {
        bail!(
            "window ({}) and stride ({}) must be positive",
            opts.window,
            opts.stride
        );
    }
    let sim = Simulation::read(path, opts)?;
    let w = opts.window;
    let mut start = 0;
    let mut windows = 0;
    while start + w <= sim.fcd.num_frames {
        for ego in sim.egos(start, w) {
            let v = &sim.fcd.vehicles[ego];
            let record = format!("ego {} frames {}..{}", v.id, start, start + w);
            let scenario = sim.window(ego, start, w, w / 2, opts.dt);
            windows += 1;
            f(Loaded {
                record,
                scenario,
                note: None,
            })?;
        }
        start += opts.stride;
    }
    if windows == 0 {
        bail!(
            "no window to pack: {} timesteps and {} vehicles, but no passenger car is present in {w} consecutive timesteps (T_h + 1 + T_f) at a window start",
            sim.fcd.num_frames,
            sim.fcd.vehicles.len()
        );
    }
    Ok(())
}

impl Simulation {
    fn read(dir: &Path, opts: &ImportOptions) -> Result<Simulation> {
        let files = SimFiles::find(dir)?;
        let net = Net::read(&files.net)?;
        let mut demand = Demand::default();
        for p in &files.demand {
            demand.read(p)?;
        }
        let fcd = Fcd::read(&files.fcd, &net, opts.dt)?;
        let tls = match &files.tls {
            Some(p) => TlsStates::read(p)?,
            None => TlsStates::default(),
        };
        let vtypes = fcd
            .vehicles
            .iter()
            .map(|v| demand.vtype(&v.vtype))
            .collect();
        let name = dir
            .canonicalize()
            .ok()
            .as_deref()
            .unwrap_or(dir)
            .file_name()
            .map_or_else(|| "sumo".to_string(), |n| n.to_string_lossy().into_owned());
        Ok(Simulation {
            name,
            net,
            demand,
            fcd,
            vtypes,
            tls,
        })
    }

    /// The signal of every kept lane a light controls, at frames start..start + w.
    fn signals(&self, kept: &HashSet<u32>, start: usize, w: usize) -> Vec<LaneSignal> {
        if self.tls.is_empty() {
            return Vec::new();
        }
        let mut by_lane: Vec<(u32, Vec<SignalState>)> = Vec::new();
        for link in &self.net.signal_links {
            if !kept.contains(&link.lane) {
                continue;
            }
            let states: Vec<SignalState> = (start..start + w)
                .map(|f| {
                    let t = self.fcd.start_time + f as f64 * self.fcd.dt;
                    self.tls.at(&link.tl, link.link, t)
                })
                .collect();
            match by_lane.iter_mut().find(|(l, _)| *l == link.lane) {
                Some((_, old)) => {
                    for (o, n) in old.iter_mut().zip(states) {
                        *o = o.combine(n);
                    }
                }
                None => by_lane.push((link.lane, states)),
            }
        }
        by_lane
            .into_iter()
            .map(|(l, states)| LaneSignal {
                lane: self.net.lane(l).id.clone(),
                states,
            })
            .collect()
    }

    /// Passenger cars present in all frames of the window, capped as the module doc says.
    fn egos(&self, start: usize, w: usize) -> Vec<usize> {
        let mut c: Vec<(u64, usize)> = self
            .fcd
            .vehicles
            .iter()
            .enumerate()
            .filter(|(i, v)| {
                self.vtypes[*i].vclass == "passenger" && v.full_window(start, w).is_some()
            })
            .map(|(i, v)| (stable_hash(&format!("{}/{start}", v.id)), i))
            .collect();
        c.sort_unstable();
        c.truncate(EGOS_PER_WINDOW);
        let mut out: Vec<usize> = c.into_iter().map(|(_, i)| i).collect();
        out.sort_unstable();
        out
    }

    /// Centre of the vehicle box: SUMO reports the front bumper.
    fn centre(&self, vi: usize, s: &Sample) -> [f64; 2] {
        let half = self.vtypes[vi].length / 2.0;
        let h = s.heading as f64;
        [s.x - half * h.cos(), s.y - half * h.sin()]
    }

    fn track(&self, vi: usize, start: usize, w: usize) -> Track {
        let v = &self.fcd.vehicles[vi];
        let vt = &self.vtypes[vi];
        let mut t = Track {
            id: v.id.clone(),
            kind: vt.agent_type(),
            length: vt.length,
            width: vt.width,
            height: vt.height,
            valid: vec![false; w],
            x: vec![0.0; w],
            y: vec![0.0; w],
            heading: vec![0.0; w],
            vx: vec![0.0; w],
            vy: vec![0.0; w],
        };
        for s in v.in_frames(start, start + w) {
            let f = s.frame as usize - start;
            let c = self.centre(vi, s);
            let h = s.heading as f64;
            t.valid[f] = true;
            t.x[f] = c[0];
            t.y[f] = c[1];
            t.heading[f] = h;
            t.vx[f] = s.speed as f64 * h.cos();
            t.vy[f] = s.speed as f64 * h.sin();
        }
        t
    }

    /// The scenario of `w` frames from `start` with vehicle `ego`; lanes are kept around the
    /// ego at window frame `centre` (the middle frame when packing).
    fn window(
        &self,
        ego: usize,
        start: usize,
        w: usize,
        centre: usize,
        dt: f64,
    ) -> Result<Scenario> {
        let ev = &self.fcd.vehicles[ego];
        let ego_s = ev
            .full_window(start, w)
            .ok_or_else(|| anyhow!("ego not present in all frames"))?;
        let ego_c: Vec<[f64; 2]> = ego_s.iter().map(|s| self.centre(ego, s)).collect();
        let mut tracks = vec![self.track(ego, start, w)];
        for (vi, v) in self.fcd.vehicles.iter().enumerate() {
            if vi == ego {
                continue;
            }
            let near = v
                .in_frames(start, start + w)
                .iter()
                .any(|s| dist(self.centre(vi, s), ego_c[s.frame as usize - start]) <= TRACK_RADIUS);
            if near {
                tracks.push(self.track(vi, start, w));
            }
        }

        let mid = ego_c[centre.min(w - 1)];
        let keep: Vec<u32> = (0..self.net.lanes.len() as u32)
            .filter(|&i| {
                let l = self.net.lane(i);
                let b = l.bbox;
                let dx = (b[0] - mid[0]).max(mid[0] - b[2]).max(0.0);
                let dy = (b[1] - mid[1]).max(mid[1] - b[3]).max(0.0);
                dx.hypot(dy) <= LANE_RADIUS
                    && project(&l.shape, &arc_lengths(&l.shape), mid).1 <= LANE_RADIUS
            })
            .collect();
        let kept: HashSet<u32> = keep.iter().copied().collect();
        let ids = |v: &[u32]| -> Vec<String> {
            v.iter()
                .filter(|i| kept.contains(i))
                .map(|&i| self.net.lane(i).id.clone())
                .collect()
        };
        let lanes: Vec<Lane> = keep
            .iter()
            .map(|&i| {
                let l = self.net.lane(i);
                Lane {
                    id: l.id.clone(),
                    centerline: l.shape.clone(),
                    kind: l.kind,
                    left_boundary: l.left,
                    right_boundary: l.right,
                    successors: ids(&l.successors),
                    predecessors: ids(&l.predecessors),
                    speed_limit: Some(l.speed),
                }
            })
            .collect();
        let route = self.route(ev, ego_s, &kept);
        let signals = self.signals(&kept, start, w);
        let sc = Scenario {
            format: FORMAT_TAG.to_string(),
            id: format!("{}/{}/{}", self.name, ev.id, start),
            dt,
            tracks,
            ego: 0,
            group: Some(self.name.clone()),
            lanes,
            route: Some(
                route
                    .into_iter()
                    .map(|i| self.net.lane(i).id.clone())
                    .collect(),
            ),
            signals,
        };
        sc.validate()?;
        Ok(sc)
    }

    /// The lane-level route of the module doc, as net lane indices.
    fn route(&self, v: &FcdVehicle, window: &[Sample], kept: &HashSet<u32>) -> Vec<u32> {
        fn visit(lanes: &mut Vec<u32>, l: u32) {
            match lanes.iter().position(|&x| x == l) {
                Some(k) => lanes.truncate(k + 1),
                None => lanes.push(l),
            }
        }
        let mut lanes: Vec<u32> = Vec::new();
        for s in window {
            if s.lane == NO_LANE || !kept.contains(&s.lane) || lanes.last() == Some(&s.lane) {
                continue;
            }
            // A lane passed within one 0.1 s step, or a lane change right where a junction
            // ends, leaves a gap in the samples: bridge it through the lane graph.
            if let Some(&prev) = lanes.last() {
                let (a, b) = (self.net.lane(prev), self.net.lane(s.lane));
                if a.edge != b.edge && !a.successors.contains(&s.lane) {
                    if let Some(path) = self.bridge(prev, b.edge) {
                        for l in path
                            .into_iter()
                            .filter(|l| *l != s.lane && kept.contains(l))
                        {
                            visit(&mut lanes, l);
                        }
                    }
                }
            }
            visit(&mut lanes, s.lane);
        }
        let Some(edges) = self.demand.routes.get(&v.id) else {
            return lanes;
        };
        let Some(&last) = lanes.last() else {
            return lanes;
        };
        // Position in the route edge list of the last normal edge driven.
        let mut pos: Option<usize> = None;
        for &l in &lanes {
            let e = &self.net.edges[self.net.lane(l).edge];
            if e.internal {
                continue;
            }
            let from = pos.unwrap_or(0);
            if let Some(k) = edges[from..].iter().position(|x| *x == e.id) {
                pos = Some(from + k);
            }
        }
        let Some(mut pos) = pos else { return lanes };
        let mut cur = last;
        while pos + 1 < edges.len() {
            let Some(&target) = self.net.edge_index.get(&edges[pos + 1]) else {
                break;
            };
            let mut path = self.path_to_edge(cur, target);
            if path.is_none() {
                // The car would change lanes first: try the neighbours on its edge, nearest first.
                let l = self.net.lane(cur);
                let mut sib: Vec<u32> = self.net.edges[l.edge].lanes.clone();
                sib.retain(|&s| s != cur);
                sib.sort_by_key(|&s| (self.net.lane(s).index as i64 - l.index as i64).abs());
                path = sib.into_iter().find_map(|s| {
                    self.path_to_edge(s, target).map(|p| {
                        let mut q = vec![s];
                        q.extend(p);
                        q
                    })
                });
            }
            let Some(path) = path else { break };
            let mut complete = true;
            for l in path {
                if !kept.contains(&l) {
                    complete = false;
                    break;
                }
                visit(&mut lanes, l);
            }
            if !complete {
                break;
            }
            cur = *lanes.last().unwrap();
            pos += 1;
        }
        lanes
    }

    /// Shortest lane sequence after `from` up to a lane of edge `target`, over any lanes, at
    /// most four steps: what a car passed between two samples.
    fn bridge(&self, from: u32, target: usize) -> Option<Vec<u32>> {
        let mut prev: std::collections::HashMap<u32, u32> = std::collections::HashMap::new();
        let mut frontier = vec![from];
        for _ in 0..4 {
            let mut next = Vec::new();
            for &a in &frontier {
                for &b in &self.net.lane(a).successors {
                    if b == from || prev.contains_key(&b) {
                        continue;
                    }
                    prev.insert(b, a);
                    if self.net.lane(b).edge == target {
                        let mut path = vec![b];
                        while let Some(&p) = prev.get(path.last().unwrap()) {
                            if p == from {
                                break;
                            }
                            path.push(p);
                        }
                        path.reverse();
                        return Some(path);
                    }
                    next.push(b);
                }
            }
            frontier = next;
        }
        None
    }

    /// Lanes after `from` up to and including the first lane of edge `target`, through internal
    /// lanes only; among several, the first successor in file order.
    fn path_to_edge(&self, from: u32, target: usize) -> Option<Vec<u32>> {
        fn go(net: &Net, at: u32, target: usize, depth: usize, path: &mut Vec<u32>) -> bool {
            for &s in &net.lane(at).successors {
                let l = net.lane(s);
                if l.edge == target {
                    path.push(s);
                    return true;
                }
                if depth > 0 && net.edges[l.edge].internal && !path.contains(&s) {
                    path.push(s);
                    if go(net, s, target, depth - 1, path) {
                        return true;
                    }
                    path.pop();
                }
            }
            false
        }
        let mut path = Vec::new();
        go(&self.net, from, target, 6, &mut path).then_some(path)
    }
}

/// One vehicle of the live simulation at one 0.1 s step (`planmae simulate`).
#[derive(Debug, Clone, PartialEq)]
pub struct LiveVehicle {
    pub id: String,
    /// SUMO lane id ("" off the network).
    pub lane: String,
    pub vclass: String,
    /// Front bumper (m), as SUMO and its FCD report it.
    pub x: f64,
    pub y: f64,
    /// Radians counter-clockwise from +x.
    pub heading: f64,
    pub speed: f64,
    pub length: f64,
    pub width: f64,
}

/// A recorded vehicle of the FCD, for choosing episodes and as SUMO's own driving.
pub struct RecordedVehicle<'a> {
    pub id: &'a str,
    pub passenger: bool,
    /// Consecutive frames present from the first (a teleport ends the run).
    pub first_frame: usize,
    pub frames: usize,
    /// Box centres at those frames.
    pub centres: Vec<[f64; 2]>,
}

/// A simulation directory opened for closed-loop driving: the network, the demand and the
/// recorded FCD (where episodes start, and what SUMO's own driver did), and scenarios built
/// from live states exactly as [`load`] cuts them from the FCD.
pub struct LiveSimulation {
    sim: Simulation,
    pub net_file: PathBuf,
    pub route_files: Vec<PathBuf>,
}

impl LiveSimulation {
    pub fn open(dir: &Path, dt: f64) -> Result<LiveSimulation> {
        let files = SimFiles::find(dir).with_context(|| dir.display().to_string())?;
        let opts = ImportOptions {
            ego: super::EgoPolicy::All,
            window: 1,
            stride: 1,
            dt,
        };
        let sim = Simulation::read(dir, &opts).with_context(|| dir.display().to_string())?;
        let route_files = files
            .demand
            .iter()
            .filter(|p| p.to_string_lossy().contains(".rou."))
            .cloned()
            .collect();
        Ok(LiveSimulation {
            sim,
            net_file: files.net,
            route_files,
        })
    }

    pub fn name(&self) -> &str {
        &self.sim.name
    }

    pub fn net(&self) -> &Net {
        &self.sim.net
    }

    /// Simulation time (s) of the FCD's first frame.
    pub fn fcd_start_time(&self) -> f64 {
        self.sim.fcd.start_time
    }

    /// Every recorded vehicle's first uninterrupted run of frames.
    pub fn recorded(&self) -> Vec<RecordedVehicle<'_>> {
        self.sim
            .fcd
            .vehicles
            .iter()
            .enumerate()
            .filter_map(|(vi, v)| {
                let first = v.samples.first()?.frame as usize;
                let run = v
                    .samples
                    .iter()
                    .enumerate()
                    .take_while(|(k, s)| s.frame as usize == first + k)
                    .count();
                Some(RecordedVehicle {
                    id: &v.id,
                    passenger: self.sim.vtypes[vi].vclass == "passenger",
                    first_frame: first,
                    frames: run,
                    centres: v.samples[..run]
                        .iter()
                        .map(|s| self.sim.centre(vi, s))
                        .collect(),
                })
            })
            .collect()
    }

    /// The scenario of the last `history.len()` steps (oldest first; the last is the current
    /// frame) with vehicle `ego` as the ego, padded with `future` invalid frames: what `pack`
    /// extracts from the FCD, except that the lanes are kept around the ego's current position
    /// (the future that `pack` centres on is not known yet).
    ///
    /// `lights`: every traffic light's state string (SUMO's characters) at the same frames,
    /// for the lanes' signals.
    pub fn scenario(
        &mut self,
        history: &[Vec<LiveVehicle>],
        lights: &[Vec<(String, String)>],
        ego: &str,
        future: usize,
        dt: f64,
    ) -> Result<Scenario> {
        let (mut fcd, vtypes) = self.live_fcd(history);
        fcd.dt = dt;
        // Before anything is swapped in: an error must leave the recorded simulation intact.
        let ego_i = fcd
            .vehicles
            .iter()
            .position(|v| v.id == ego)
            .ok_or_else(|| anyhow!("ego {ego} is not in the live simulation"))?;
        let mut tls = TlsStates::default();
        for (f, frame) in lights.iter().enumerate() {
            for (id, state) in frame {
                tls.push(id, f as f64 * dt, state);
            }
        }
        let recorded_tls = std::mem::replace(&mut self.sim.tls, tls);
        let recorded_fcd = std::mem::replace(&mut self.sim.fcd, fcd);
        let recorded_types = std::mem::replace(&mut self.sim.vtypes, vtypes);
        let w = history.len();
        let out = self.sim.window(ego_i, 0, w, w - 1, dt);
        self.sim.fcd = recorded_fcd;
        self.sim.vtypes = recorded_types;
        self.sim.tls = recorded_tls;
        let mut sc = out?;
        for t in &mut sc.tracks {
            t.valid.resize(w + future, false);
            for v in [&mut t.x, &mut t.y, &mut t.heading, &mut t.vx, &mut t.vy] {
                v.resize(w + future, 0.0);
            }
        }
        Ok(sc)
    }

    fn live_fcd(&self, history: &[Vec<LiveVehicle>]) -> (Fcd, Vec<VType>) {
        let mut index: std::collections::HashMap<&str, usize> = Default::default();
        let mut vehicles: Vec<FcdVehicle> = Vec::new();
        let mut vtypes: Vec<VType> = Vec::new();
        for (f, step) in history.iter().enumerate() {
            for v in step {
                let k = *index.entry(v.id.as_str()).or_insert_with(|| {
                    vehicles.push(FcdVehicle {
                        id: v.id.clone(),
                        vtype: String::new(),
                        samples: Vec::new(),
                    });
                    let d = VType::default_for(&v.vclass);
                    vtypes.push(VType {
                        length: v.length,
                        width: v.width,
                        ..d
                    });
                    vehicles.len() - 1
                });
                vehicles[k].samples.push(Sample {
                    frame: f as u32,
                    x: v.x,
                    y: v.y,
                    heading: v.heading as f32,
                    speed: v.speed as f32,
                    lane: self.sim.net.lane_by_id(&v.lane).unwrap_or(NO_LANE),
                });
            }
        }
        let fcd = Fcd {
            vehicles,
            num_frames: history.len(),
            start_time: 0.0,
            dt: self.sim.fcd.dt,
        };
        (fcd, vtypes)
    }
}
