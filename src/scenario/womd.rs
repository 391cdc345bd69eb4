//! Importer for official WOMD `Scenario` protobufs in (uncompressed) TFRecord files, many scenes
//! per file. WOMD keeps the full lane graph (entry/exit lanes, boundaries, speed limits), so
//! unlike the GPUDrive layout nothing has to be rebuilt geometrically.

pub mod proto;
pub mod tfrecord;

use std::collections::{HashMap, HashSet};
use std::io::{BufRead, BufReader};
use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};
use prost::Message;

use super::{
    AgentType, BoundaryType, ImportOptions, Lane, LaneSignal, LaneType, Loaded, Scenario,
    SignalState, SignalTable, Track, FORMAT_TAG,
};
use crate::geometry;
use proto::{object_type, road_line_type, FeatureData};

const MPH_TO_MPS: f64 = 0.44704;

/// Reads every record of a TFRecord file. Records are numbered from 0; a bad record becomes an
/// `Err` whose message starts with its label ("record 3 (scenario ab12): field ...") and the
/// others still import. The outer error is a file that cannot be opened or is gzip-compressed.
pub fn load(path: &Path, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    let reader = open(path)?;
    let mut out = Vec::new();
    load_each(path, reader, opts, |l| {
        out.push(l);
        Ok(true)
    })?;
    Ok(out)
}

/// Hands each record of an opened TFRecord file to `f` as it is read (one scene in memory at a
/// time); `f` returns false to stop. A file without any record is an error.
pub fn load_each(
    path: &Path,
    reader: impl std::io::Read,
    opts: &ImportOptions,
    mut f: impl FnMut(Loaded) -> Result<bool>,
) -> Result<()> {
    let mut n = 0;
    for (k, rec) in tfrecord::Records::new(reader).enumerate() {
        n += 1;
        let loaded = match rec {
            Err(e) => Loaded {
                record: format!("record {k}"),
                scenario: Err(e),
                note: None,
            },
            Ok(payload) => {
                if k == 0 {
                    if let Some(feature) = tf_example_feature(&payload) {
                        bail!(
                            "{}: record 0 is a tf.Example (feature `{feature}`), the WOMD \
                             `tf_example` distribution; planmae reads the `Scenario` protobufs of \
                             the `scenario` distribution (uncompressed/scenario/training/\
                             training.tfrecord-*), which carry the lane graph",
                            path.display()
                        );
                    }
                }
                import_record(k, &payload, opts)
            }
        };
        if !f(loaded)? {
            return Ok(());
        }
    }
    if n == 0 {
        bail!("{}: no records (an empty TFRecord file)", path.display());
    }
    Ok(())
}

/// Opens a TFRecord file for [`load_each`], refusing gzip-compressed ones.
pub fn open(path: &Path) -> Result<BufReader<std::fs::File>> {
    let file = std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let mut reader = BufReader::with_capacity(1 << 20, file);
    let head = reader
        .fill_buf()
        .with_context(|| format!("reading {}", path.display()))?;
    if head.starts_with(&[0x1f, 0x8b]) {
        bail!(
            "{}: gzip-compressed TFRecord; decompress it first (gunzip -c in > out)",
            path.display()
        );
    }
    Ok(reader)
}

/// The first feature name of a `tf.Example` record that looks like WOMD's `tf_example` layout
/// (`state/x`, `roadgraph_samples/xyz`, `traffic_light_state/...`, `scenario/id`), else `None`.
/// A tf.Example is `Features features = 1`, `map<string, Feature> feature = 1`, so the payload
/// starts with two nested length-delimited fields 1 whose entry's key (field 1) is the name; a
/// `Scenario` starts with field 1 too (packed timestamps) but holds doubles there, not a name.
pub fn tf_example_feature(payload: &[u8]) -> Option<String> {
    fn varint(b: &[u8], i: &mut usize) -> Option<usize> {
        let mut v: u64 = 0;
        for shift in (0..64).step_by(7) {
            let x = *b.get(*i)?;
            *i += 1;
            v |= ((x & 0x7f) as u64) << shift;
            if x < 0x80 {
                return usize::try_from(v).ok();
            }
        }
        None
    }
    let mut i = 0;
    let mut len = 0;
    for _ in 0..3 {
        // Example.features, Features.feature (a map entry), the entry's key
        if *payload.get(i)? != 0x0a {
            return None;
        }
        i += 1;
        len = varint(payload, &mut i)?;
        if len > payload.len() - i {
            return None;
        }
    }
    let key = std::str::from_utf8(&payload[i..i + len]).ok()?;
    let womd = [
        "state/",
        "roadgraph_samples/",
        "traffic_light_state/",
        "scenario/",
    ];
    (womd.iter().any(|p| key.starts_with(p))).then(|| key.to_string())
}

fn import_record(k: usize, payload: &[u8], opts: &ImportOptions) -> Loaded {
    let msg = match proto::Scenario::decode(payload) {
        Ok(m) => m,
        Err(e) => {
            return Loaded {
                record: format!("record {k}"),
                scenario: Err(anyhow!("record {k}: not a WOMD Scenario protobuf: {e}")),
                note: None,
            }
        }
    };
    let record = match &msg.scenario_id {
        Some(id) => format!("record {k} (scenario {id})"),
        None => format!("record {k}"),
    };
    let scenario = convert(&msg, opts).map_err(|e| anyhow!("{record}: {e:#}"));
    Loaded {
        record,
        scenario,
        note: None,
    }
}

/// Decoded WOMD scenario -> canonical [`Scenario`], validated. Errors name the proto field.
pub fn convert(msg: &proto::Scenario, opts: &ImportOptions) -> Result<Scenario> {
    let id = msg
        .scenario_id
        .clone()
        .filter(|s| !s.is_empty())
        .ok_or_else(|| anyhow!("field `scenario_id`: missing"))?;
    let dt = frame_interval(&msg.timestamps_seconds)?;
    super::check_dt(dt, opts.dt).map_err(|e| anyhow!("field `timestamps_seconds`: {e}"))?;
    let n = msg.timestamps_seconds.len();

    let current = match msg.current_time_index {
        None => None,
        Some(c) if c >= 0 && (c as u64) < n as u64 => Some(c as usize),
        Some(c) => bail!("field `current_time_index`: {c}, but the scene has {n} frames"),
    };
    let tracks = msg
        .tracks
        .iter()
        .enumerate()
        .map(|(i, t)| convert_track(i, t, n, current))
        .collect::<Result<Vec<_>>>()?;

    let ego = match msg.sdc_track_index {
        None => bail!("field `sdc_track_index`: not set (missing ego)"),
        Some(e) if e < 0 || e as usize >= tracks.len() => {
            bail!(
                "field `sdc_track_index`: index {e} but only {} tracks (missing ego)",
                tracks.len()
            )
        }
        Some(e) => e as usize,
    };

    let lanes = convert_lanes(&msg.map_features)?;
    let signals = convert_signals(&msg.dynamic_map_states, &lanes, n)?;
    let scn = Scenario {
        format: FORMAT_TAG.to_string(),
        id,
        dt,
        tracks,
        ego,
        group: None,
        lanes,
        route: None,
        signals,
    };
    scn.validate()?;
    Ok(scn)
}

/// The mean step, after checking every step agrees with it (a scene with a gap would otherwise
/// pass with a plausible average).
fn frame_interval(ts: &[f64]) -> Result<f64> {
    let n = ts.len();
    if n < 2 {
        bail!("field `timestamps_seconds`: {n} entries, needs at least 2 frames");
    }
    let dt = (ts[n - 1] - ts[0]) / (n - 1) as f64;
    if !(dt.is_finite() && dt > 0.0) {
        bail!(
            "field `timestamps_seconds`: runs from {} to {} s, not forward in time",
            ts[0],
            ts[n - 1]
        );
    }
    for (i, w) in ts.windows(2).enumerate() {
        let step = w[1] - w[0];
        let even = (step - dt).abs() <= 1e-3; // false for NaN too
        if !even {
            bail!(
                "field `timestamps_seconds`: step {i}->{} is {step} s, the mean step is {dt} s (uneven frames)",
                i + 1
            );
        }
    }
    Ok(dt)
}

fn convert_track(i: usize, t: &proto::Track, n: usize, current: Option<usize>) -> Result<Track> {
    if t.states.len() != n {
        bail!(
            "field `tracks[{i}].states`: {} states, `timestamps_seconds` has {n}",
            t.states.len()
        );
    }
    let kind = match t.object_type.unwrap_or(0) {
        object_type::VEHICLE => AgentType::Vehicle,
        object_type::PEDESTRIAN => AgentType::Pedestrian,
        object_type::CYCLIST => AgentType::Cyclist,
        _ => AgentType::Other,
    };
    let valid: Vec<bool> = t.states.iter().map(|s| s.valid.unwrap_or(false)).collect();
    for (f, s) in t.states.iter().enumerate().filter(|(f, _)| valid[*f]) {
        for (name, present) in [
            ("center_x", s.center_x.is_some()),
            ("center_y", s.center_y.is_some()),
            ("heading", s.heading.is_some()),
        ] {
            if !present {
                bail!("field `tracks[{i}].states[{f}].{name}`: missing in a valid state");
            }
        }
    }
    let per_frame = |f: &dyn Fn(&proto::ObjectState) -> f64| -> Vec<f64> {
        t.states
            .iter()
            .zip(&valid)
            .map(|(s, &v)| if v { f(s) } else { 0.0 })
            .collect()
    };
    let size = |f: &dyn Fn(&proto::ObjectState) -> Option<f32>| -> f64 {
        match current.filter(|&c| valid[c]) {
            Some(c) => f(&t.states[c]).unwrap_or(0.0) as f64,
            None => t
                .states
                .iter()
                .zip(&valid)
                .filter(|(_, &v)| v)
                .map(|(s, _)| f(s).unwrap_or(0.0) as f64)
                .fold(0.0, f64::max),
        }
    };
    Ok(Track {
        id: t
            .id
            .map_or_else(|| format!("track{i}"), |id| id.to_string()),
        kind,
        length: size(&|s| s.length),
        width: size(&|s| s.width),
        height: size(&|s| s.height),
        x: per_frame(&|s| s.center_x.unwrap_or(0.0)),
        y: per_frame(&|s| s.center_y.unwrap_or(0.0)),
        heading: per_frame(&|s| s.heading.unwrap_or(0.0) as f64),
        vx: per_frame(&|s| s.velocity_x.unwrap_or(0.0) as f64),
        vy: per_frame(&|s| s.velocity_y.unwrap_or(0.0) as f64),
        valid,
    })
}

/// What a lane boundary's feature id points at.
#[derive(Clone, Copy)]
enum BoundaryFeature {
    Line(i32),
    Edge,
}

fn convert_lanes(features: &[proto::MapFeature]) -> Result<Vec<Lane>> {
    let mut boundaries = HashMap::new();
    for f in features {
        match (&f.feature_data, f.id) {
            (Some(FeatureData::RoadLine(l)), Some(id)) => {
                boundaries.insert(id, BoundaryFeature::Line(l.r#type.unwrap_or(0)));
            }
            (Some(FeatureData::RoadEdge(_)), Some(id)) => {
                boundaries.insert(id, BoundaryFeature::Edge);
            }
            _ => {}
        }
    }

    let mut lanes = Vec::new();
    let mut seen = HashSet::new();
    for (j, f) in features.iter().enumerate() {
        let Some(FeatureData::Lane(lane)) = &f.feature_data else {
            continue;
        };
        let id =
            f.id.ok_or_else(|| anyhow!("field `map_features[{j}].id`: missing on a lane"))?;
        if !seen.insert(id) {
            bail!("field `map_features[{j}].id`: lane id {id} appears twice");
        }
        let mut points = Vec::with_capacity(lane.polyline.len());
        for (p, q) in lane.polyline.iter().enumerate() {
            let (Some(x), Some(y)) = (q.x, q.y) else {
                bail!("field `map_features[{j}].lane.polyline[{p}]`: no x or y (lane {id})");
            };
            let pt = [x, y];
            if !(pt[0].is_finite() && pt[1].is_finite()) {
                bail!("field `map_features[{j}].lane.polyline[{p}]`: non-finite point {pt:?} (lane {id})");
            }
            points.push(pt);
        }
        let centerline = geometry::dedup(&points);
        if centerline.len() < 2 {
            continue;
        }
        let speed = lane.speed_limit_mph.unwrap_or(0.0);
        lanes.push(Lane {
            id: id.to_string(),
            centerline,
            kind: match lane.r#type.unwrap_or(0) {
                proto::lane_type::FREEWAY => LaneType::Freeway,
                proto::lane_type::SURFACE_STREET => LaneType::SurfaceStreet,
                proto::lane_type::BIKE_LANE => LaneType::BikeLane,
                _ => LaneType::Unknown,
            },
            left_boundary: boundary_type(&lane.left_boundaries, points.len(), &boundaries),
            right_boundary: boundary_type(&lane.right_boundaries, points.len(), &boundaries),
            successors: lane.exit_lanes.iter().map(|x| x.to_string()).collect(),
            predecessors: lane.entry_lanes.iter().map(|x| x.to_string()).collect(),
            speed_limit: (speed.is_finite() && speed > 0.0).then_some(speed * MPH_TO_MPS),
        });
    }

    // WOMD crops the map around the scene, and degenerate lanes were dropped above: keep only
    // links to lanes that exist here, so consumers can index the graph without checks.
    let present: HashSet<String> = lanes.iter().map(|l| l.id.clone()).collect();
    for l in &mut lanes {
        for links in [&mut l.successors, &mut l.predecessors] {
            let mut kept = HashSet::new();
            links.retain(|x| present.contains(x) && kept.insert(x.clone()));
        }
    }
    Ok(lanes)
}

/// One type per side: the segment covering the middle vertex of the lane's polyline (boundaries
/// vary along a lane; the middle is the most representative single value), else the first.
fn boundary_type(
    segments: &[proto::BoundarySegment],
    num_points: usize,
    features: &HashMap<i64, BoundaryFeature>,
) -> BoundaryType {
    let mid = (num_points.saturating_sub(1) / 2) as i64;
    let covers = |s: &&proto::BoundarySegment| {
        let a = s.lane_start_index.unwrap_or(0) as i64;
        let b = s.lane_end_index.unwrap_or(0) as i64;
        a.min(b) <= mid && mid <= a.max(b)
    };
    let Some(seg) = segments.iter().find(covers).or(segments.first()) else {
        return BoundaryType::Unknown;
    };
    let feature = seg
        .boundary_feature_id
        .and_then(|id| features.get(&id))
        .copied();
    match (
        feature,
        seg.boundary_type.unwrap_or(road_line_type::UNKNOWN),
    ) {
        (Some(BoundaryFeature::Edge), _) => BoundaryType::RoadEdge,
        (Some(BoundaryFeature::Line(line)), road_line_type::UNKNOWN) => road_line(line),
        (_, t) => road_line(t),
    }
}

fn road_line(t: i32) -> BoundaryType {
    use road_line_type::*;
    match t {
        BROKEN_SINGLE_WHITE => BoundaryType::BrokenWhite,
        SOLID_SINGLE_WHITE => BoundaryType::SolidWhite,
        SOLID_DOUBLE_WHITE => BoundaryType::DoubleWhite,
        BROKEN_SINGLE_YELLOW | BROKEN_DOUBLE_YELLOW => BoundaryType::BrokenYellow,
        SOLID_SINGLE_YELLOW => BoundaryType::SolidYellow,
        SOLID_DOUBLE_YELLOW | PASSING_DOUBLE_YELLOW => BoundaryType::DoubleYellow,
        _ => BoundaryType::Unknown,
    }
}

/// `dynamic_map_states` (one a frame, or none) as lane signals of the scene's lanes; a frame
/// that does not list a lane leaves it `Unknown`.
fn convert_signals(
    states: &[proto::DynamicMapState],
    lanes: &[Lane],
    n: usize,
) -> Result<Vec<LaneSignal>> {
    if states.is_empty() {
        return Ok(Vec::new());
    }
    if states.len() != n {
        bail!(
            "field `dynamic_map_states`: {} entries, `timestamps_seconds` has {n}",
            states.len()
        );
    }
    let mut table = SignalTable::new(lanes, n);
    for (f, d) in states.iter().enumerate() {
        for (k, ls) in d.lane_states.iter().enumerate() {
            let at = || format!("field `dynamic_map_states[{f}].lane_states[{k}]`");
            let lane = ls
                .lane
                .ok_or_else(|| anyhow!("{}.lane: missing", at()))?
                .to_string();
            let code = ls.state.unwrap_or(0);
            let state = SignalState::from_womd(code.into())
                .ok_or_else(|| anyhow!("{}.state: {code} is no WOMD signal state", at()))?;
            table.set(lane, f, state);
        }
    }
    Ok(table.finish())
}
