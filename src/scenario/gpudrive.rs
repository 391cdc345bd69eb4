//! Importer for WOMD scenes in the GPUDrive/Nocturne JSON layout, one scene per file.
//!
//! Facts the layout forces on us (see `../shared/data/README.md` for the field list):
//! - no timestamps: frames are taken to be 0.1 s apart, WOMD's 10 Hz;
//! - the ego is `metadata.sdc_track_index` when present, else the last object (older files
//!   store the self-driving car last); `EgoPolicy::Last` forces the last object;
//! - objects may lack `id` (the object index is used) and `height` (1.5 m for vehicles and
//!   other objects, 1.8 m for pedestrians, 1.7 m for cyclists: typical heights, only used as a
//!   feature);
//! - `heading` is radians in most files but degrees in older Nocturne exports (12 of the 13
//!   unlabeled files here), and may be unwrapped (10.02 rad); the unit is decided per file by
//!   which reading agrees with the velocity direction of moving objects (see
//!   [`heading_in_degrees`]), and headings are stored wrapped to (-pi, pi];
//! - invalid frames hold the sentinel -10000; they are stored as 0;
//! - lanes carry no successor ids, so [`lanegraph::connect_lanes`] rebuilds them from geometry,
//!   and no boundary types, so each lane looks sideways for the nearest painted line or edge;
//! - files written by Python may hold bare `NaN`/`Infinity` tokens; they are read as "not a
//!   number" and rejected where the frame is valid, naming the field.

use std::borrow::Cow;
use std::fmt;
use std::marker::PhantomData;
use std::path::Path;

use anyhow::{bail, Context, Result};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::Deserialize;

use crate::geometry::{arc_lengths, dedup, interpolate, wrap_angle};

use super::lanegraph::{self, SegmentGrid};
use super::{
    AgentType, BoundaryType, EgoPolicy, ImportOptions, Lane, LaneSignal, LaneType, Loaded,
    Scenario, SignalState, SignalTable, Track, FORMAT_TAG,
};

/// Seconds between frames: the layout has no timestamps and WOMD is recorded at 10 Hz.
pub const DT: f64 = 0.1;

/// How far (m) a lane looks sideways for its boundary: past half a wide lane, short of the
/// far line of the neighbouring lane.
const BOUNDARY_REACH: f64 = 4.0;
/// Fractions of a lane's length where the sideways look is taken; the majority type wins.
const BOUNDARY_SAMPLES: [f64; 3] = [0.25, 0.5, 0.75];
/// A line counts as a boundary only when it runs within this angle (either direction) of the
/// lane, so crossing streets' edges inside a junction are not taken.
const BOUNDARY_MAX_ANGLE_DEG: f64 = 45.0;

pub fn load(path: &Path, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    let text = super::read_scene_file(path)?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Ok(vec![Loaded {
        record: String::new(),
        scenario: parse(&text, &stem, opts),
        note: None,
    }])
}

/// Parses one scene; `fallback_id` (the file stem) names it when the file has neither
/// `scenario_id` nor `name`.
pub fn parse(text: &str, fallback_id: &str, opts: &ImportOptions) -> Result<Scenario> {
    let text = nonfinite_to_strings(text);
    let raw: RawScene = serde_json::from_str(&text).map_err(|e| {
        anyhow::anyhow!(
            "malformed JSON at line {} column {}: {}",
            e.line(),
            e.column(),
            strip_location(&e.to_string())
        )
    })?;
    let id = raw
        .scenario_id
        .as_ref()
        .map(Id::text)
        .or_else(|| {
            raw.name
                .as_ref()
                .map(|n| n.trim_end_matches(".json").to_string())
        })
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| fallback_id.to_string());

    let Some(objects) = raw.objects else {
        bail!("field `objects`: missing")
    };
    let objects = objects.0;
    if objects.is_empty() {
        bail!("field `objects`: empty, so there is no ego vehicle");
    }
    let n_obj = objects.len();
    let sdc = raw.metadata.and_then(|m| m.sdc_track_index);
    let ego = match (opts.ego, sdc) {
        (EgoPolicy::Last, _) | (_, None) => n_obj - 1,
        (_, Some(i)) if i >= 0 && (i as usize) < n_obj => i as usize,
        (_, Some(i)) => bail!("metadata.sdc_track_index: {i} but {n_obj} objects"),
    };
    let frames = objects[ego]
        .valid
        .as_ref()
        .with_context(|| format!("objects[{ego}].valid: missing (the ego's)"))?
        .len();
    let degrees = heading_in_degrees(&objects);
    let tracks = objects
        .iter()
        .enumerate()
        .map(|(i, o)| convert_object(i, o, frames, degrees))
        .collect::<Result<Vec<_>>>()?;

    let roads = raw.roads.map(|r| r.0).unwrap_or_default();
    let mut lanes = convert_lanes(&roads)?;
    assign_boundaries(&mut lanes, &roads);
    lanegraph::connect_lanes(
        &mut lanes,
        lanegraph::DEFAULT_MAX_GAP,
        lanegraph::DEFAULT_MAX_HEADING_DEG,
    );

    let scn = Scenario {
        format: FORMAT_TAG.to_string(),
        id,
        dt: DT,
        tracks,
        ego,
        group: None,
        signals: convert_signals(raw.tl_states, &lanes, frames)?,
        lanes,
        route: None,
    };
    scn.validate()?;
    super::check_dt(scn.dt, opts.dt)?;
    Ok(scn)
}

/// Speed (m/s) above which the velocity direction tells the heading unit: slower objects
/// (parked, creeping, reversing) are noisy and left out.
const UNIT_VOTE_MIN_SPEED: f64 = 2.0;
/// A heading "agrees" with the direction of motion within this many radians.
const UNIT_VOTE_TOLERANCE: f64 = 0.35;

/// Whether the file's headings are degrees: the reading that agrees with the velocity
/// direction of more moving objects wins; with nothing moving, values beyond 4 pi can only be
/// degrees.
fn heading_in_degrees(objects: &[RawObject]) -> bool {
    let (mut rad, mut deg, mut max_abs) = (0usize, 0usize, 0.0f64);
    for o in objects {
        let (Some(valid), Some(h), Some(v)) = (&o.valid, &o.heading, &o.velocity) else {
            continue;
        };
        for ((&ok, h), v) in valid.iter().zip(h).zip(v) {
            let h = h.0;
            if !ok || !h.is_finite() {
                continue;
            }
            max_abs = max_abs.max(h.abs());
            if !(v.x.0.is_finite() && v.y.0.is_finite()) || v.x.0.hypot(v.y.0) < UNIT_VOTE_MIN_SPEED
            {
                continue;
            }
            let m = v.y.0.atan2(v.x.0);
            rad += usize::from(wrap_angle(h - m).abs() < UNIT_VOTE_TOLERANCE);
            deg += usize::from(wrap_angle(h.to_radians() - m).abs() < UNIT_VOTE_TOLERANCE);
        }
    }
    if rad + deg > 0 {
        deg > rad
    } else {
        max_abs > 4.0 * std::f64::consts::PI
    }
}

fn convert_object(i: usize, o: &RawObject, frames: usize, degrees: bool) -> Result<Track> {
    let kind = match o.kind.as_deref() {
        Some("vehicle") => AgentType::Vehicle,
        Some("pedestrian") => AgentType::Pedestrian,
        Some("cyclist") => AgentType::Cyclist,
        _ => AgentType::Other,
    };
    let size = |name: &str, v: Option<F>, default: Option<f64>| -> Result<f64> {
        let v = match (v, default) {
            (Some(F(v)), _) => v,
            (None, Some(d)) => d,
            (None, None) => bail!("objects[{i}].{name}: missing"),
        };
        if !v.is_finite() || v < 0.0 {
            bail!("objects[{i}].{name}: {v} is not a finite size in metres");
        }
        Ok(v)
    };
    let default_height = match kind {
        AgentType::Pedestrian => 1.8,
        AgentType::Cyclist => 1.7,
        AgentType::Vehicle | AgentType::Other => 1.5,
    };
    let length = size("length", o.length, None)?;
    let width = size("width", o.width, None)?;
    let height = size("height", o.height, Some(default_height))?;

    fn frames_of<'a, T>(
        i: usize,
        name: &str,
        v: &'a Option<Vec<T>>,
        frames: usize,
    ) -> Result<&'a [T]> {
        let v = v
            .as_deref()
            .with_context(|| format!("objects[{i}].{name}: missing"))?;
        if v.len() != frames {
            bail!(
                "objects[{i}].{name}: {} frames, expected {frames} (as the ego)",
                v.len()
            );
        }
        Ok(v)
    }
    let valid = frames_of(i, "valid", &o.valid, frames)?;
    let position = frames_of(i, "position", &o.position, frames)?;
    let heading = frames_of(i, "heading", &o.heading, frames)?;
    let velocity = frames_of(i, "velocity", &o.velocity, frames)?;

    let mut t = Track {
        id: o.id.as_ref().map_or_else(|| i.to_string(), Id::text),
        kind,
        length,
        width,
        height,
        valid: valid.to_vec(),
        x: vec![0.0; frames],
        y: vec![0.0; frames],
        heading: vec![0.0; frames],
        vx: vec![0.0; frames],
        vy: vec![0.0; frames],
    };
    for f in (0..frames).filter(|&f| valid[f]) {
        for (name, v) in [
            ("position", "x", position[f].x.0),
            ("position", "y", position[f].y.0),
            ("heading", "", heading[f].0),
            ("velocity", "x", velocity[f].x.0),
            ("velocity", "y", velocity[f].y.0),
        ]
        .map(|(a, b, v)| {
            (
                if b.is_empty() {
                    format!("{a}[{f}]")
                } else {
                    format!("{a}[{f}].{b}")
                },
                v,
            )
        }) {
            if !v.is_finite() {
                bail!("objects[{i}].{name}: {v} in a valid frame");
            }
        }
        t.x[f] = position[f].x.0;
        t.y[f] = position[f].y.0;
        t.heading[f] = wrap_angle(if degrees {
            heading[f].0.to_radians()
        } else {
            heading[f].0
        });
        t.vx[f] = velocity[f].x.0;
        t.vy[f] = velocity[f].y.0;
    }
    Ok(t)
}

fn convert_lanes(roads: &[RawRoad]) -> Result<Vec<Lane>> {
    let mut lanes = Vec::new();
    for (i, r) in roads.iter().enumerate() {
        if r.kind.as_deref() != Some("lane") {
            continue;
        }
        let mut pts = Vec::with_capacity(r.geometry.len());
        for (k, p) in r.geometry.iter().enumerate() {
            if !(p.x.0.is_finite() && p.y.0.is_finite()) {
                bail!(
                    "roads[{i}].geometry[{k}]: point ({}, {}) is not finite",
                    p.x.0,
                    p.y.0
                );
            }
            pts.push([p.x.0, p.y.0]);
        }
        let centerline = dedup(&pts);
        if centerline.len() < 2 {
            continue;
        }
        let kind = match r.map_element_id {
            Some(1) => LaneType::Freeway,
            Some(2) => LaneType::SurfaceStreet,
            Some(3) => LaneType::BikeLane,
            _ => LaneType::Unknown,
        };
        lanes.push(Lane {
            id: r.id.as_ref().map_or_else(|| format!("r{i}"), Id::text),
            centerline,
            kind,
            left_boundary: BoundaryType::Unknown,
            right_boundary: BoundaryType::Unknown,
            successors: Vec::new(),
            predecessors: Vec::new(),
            speed_limit: None,
        });
    }
    Ok(lanes)
}

/// WOMD `RoadLine.Type` / road edge -> our boundary type; `None` for roads that bound nothing.
fn boundary_type(r: &RawRoad) -> Option<BoundaryType> {
    match r.kind.as_deref()? {
        "road_edge" => Some(BoundaryType::RoadEdge),
        "road_line" => Some(match r.map_element_id {
            Some(6) => BoundaryType::BrokenWhite,
            Some(7) => BoundaryType::SolidWhite,
            Some(8) => BoundaryType::DoubleWhite,
            Some(9) | Some(10) => BoundaryType::BrokenYellow,
            Some(11) => BoundaryType::SolidYellow,
            Some(12) | Some(13) => BoundaryType::DoubleYellow,
            _ => BoundaryType::Unknown,
        }),
        _ => None,
    }
}

fn assign_boundaries(lanes: &mut [Lane], roads: &[RawRoad]) {
    let lines = roads.iter().filter_map(|r| {
        let t = boundary_type(r)?;
        let pts: Vec<[f64; 2]> = r
            .geometry
            .iter()
            .filter(|p| p.x.0.is_finite() && p.y.0.is_finite())
            .map(|p| [p.x.0, p.y.0])
            .collect();
        Some((pts, t))
    });
    assign_boundaries_from_lines(lanes, lines);
}

/// Sets each lane's left/right boundary to the nearest line or edge met by a perpendicular ray
/// from a few points along it; the type seen most often wins, ties go to the nearer one.
/// `roads` are the painted lines and edges with their types (finite points); also used by the
/// ScenarioNet importer for converters that keep no boundary lists (nuPlan, nuScenes).
pub(crate) fn assign_boundaries_from_lines(
    lanes: &mut [Lane],
    roads: impl Iterator<Item = (Vec<[f64; 2]>, BoundaryType)>,
) {
    let mut lines: Vec<(Vec<[f64; 2]>, BoundaryType)> = Vec::new();
    let mut grid = SegmentGrid::new(BOUNDARY_REACH);
    for (pts, t) in roads {
        let pts = dedup(&pts);
        if pts.len() >= 2 {
            grid.insert(lines.len(), &pts);
            lines.push((pts, t));
        }
    }
    if lines.is_empty() {
        return;
    }
    let min_cos = BOUNDARY_MAX_ANGLE_DEG.to_radians().cos();
    for lane in lanes.iter_mut() {
        let cum = arc_lengths(&lane.centerline);
        let total = *cum.last().unwrap();
        let mut votes: [Vec<(BoundaryType, f64)>; 2] = [Vec::new(), Vec::new()];
        for frac in BOUNDARY_SAMPLES {
            let (p, h) = interpolate(&lane.centerline, &cum, frac * total);
            let (s, c) = h.sin_cos();
            for (side, sign) in [(0usize, 1.0), (1, -1.0)] {
                let q = [
                    p[0] - sign * s * BOUNDARY_REACH,
                    p[1] + sign * c * BOUNDARY_REACH,
                ];
                let mut best: Option<(f64, BoundaryType)> = None;
                grid.query(
                    [p[0].min(q[0]), p[1].min(q[1])],
                    [p[0].max(q[0]), p[1].max(q[1])],
                    |li, k| {
                        let (a, b) = (lines[li].0[k], lines[li].0[k + 1]);
                        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                        let len = dx.hypot(dy);
                        if (dx * c + dy * s).abs() < min_cos * len {
                            return;
                        }
                        if let Some(t) = ray_hit(p, q, a, b) {
                            if best.is_none_or(|(d, _)| t < d) {
                                best = Some((t, lines[li].1));
                            }
                        }
                    },
                );
                if let Some((t, ty)) = best {
                    votes[side].push((ty, t));
                }
            }
        }
        let pick = |v: &[(BoundaryType, f64)]| {
            let mut best: Option<(usize, f64, BoundaryType)> = None;
            for &(ty, _) in v {
                let n = v.iter().filter(|(t, _)| *t == ty).count();
                let d: f64 = v
                    .iter()
                    .filter(|(t, _)| *t == ty)
                    .map(|(_, d)| d)
                    .sum::<f64>()
                    / n as f64;
                if best.is_none_or(|(bn, bd, _)| n > bn || (n == bn && d < bd)) {
                    best = Some((n, d, ty));
                }
            }
            best.map_or(BoundaryType::Unknown, |b| b.2)
        };
        lane.left_boundary = pick(&votes[0]);
        lane.right_boundary = pick(&votes[1]);
    }
}

/// Where segment p->q crosses segment a->b, as a fraction of p->q; `None` when they miss.
fn ray_hit(p: [f64; 2], q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> Option<f64> {
    let r = [q[0] - p[0], q[1] - p[1]];
    let s = [b[0] - a[0], b[1] - a[1]];
    let den = r[0] * s[1] - r[1] * s[0];
    if den.abs() < 1e-12 {
        return None;
    }
    let w = [a[0] - p[0], a[1] - p[1]];
    let t = (w[0] * s[1] - w[1] * s[0]) / den;
    let u = (w[0] * r[1] - w[1] * r[0]) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then_some(t)
}

/// Python's `json.dump` writes NaN and infinities as bare tokens serde_json rejects; they become
/// the strings `"NaN"`, `"Infinity"`, `"-Infinity"`, which the number fields ([`F`]) read as
/// those values. Text inside strings is left alone.
fn nonfinite_to_strings(text: &str) -> Cow<'_, str> {
    if !text.contains("NaN") && !text.contains("Infinity") {
        return Cow::Borrowed(text);
    }
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let (mut i, mut last, mut in_str, mut esc) = (0, 0, false, false);
    while i < b.len() {
        let ch = b[i];
        if in_str {
            if esc {
                esc = false;
            } else if ch == b'\\' {
                esc = true;
            } else if ch == b'"' {
                in_str = false;
            }
            i += 1;
            continue;
        }
        if ch == b'"' {
            in_str = true;
            i += 1;
            continue;
        }
        let token = ["-Infinity", "Infinity", "NaN"]
            .into_iter()
            .find(|t| b[i..].starts_with(t.as_bytes()));
        if let Some(t) = token {
            out.push_str(&text[last..i]);
            out.push('"');
            out.push_str(t);
            out.push('"');
            i += t.len();
            last = i;
        } else {
            i += 1;
        }
    }
    out.push_str(&text[last..]);
    Cow::Owned(out)
}

/// serde_json's messages end in " at line L column C"; we print the location once, ourselves.
fn strip_location(msg: &str) -> &str {
    if let Some(k) = msg.rfind(" at line ") {
        let rest = &msg[k + " at line ".len()..];
        let mut parts = rest.splitn(2, " column ");
        if let (Some(l), Some(c)) = (parts.next(), parts.next()) {
            if !l.is_empty()
                && l.bytes().all(|b| b.is_ascii_digit())
                && !c.is_empty()
                && c.bytes().all(|b| b.is_ascii_digit())
            {
                return &msg[..k];
            }
        }
    }
    msg
}

/// A number that may be `null` (read as NaN) or a bare `NaN`/`Infinity`/`-Infinity` token
/// (quoted by [`nonfinite_to_strings`], read as that value, so messages name it right).
#[derive(Debug, Clone, Copy)]
struct F(f64);

impl Default for F {
    fn default() -> Self {
        F(f64::NAN)
    }
}

impl<'de> Deserialize<'de> for F {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = F;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number, null, NaN or Infinity")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<F, E> {
                Ok(F(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<F, E> {
                Ok(F(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<F, E> {
                Ok(F(v as f64))
            }
            fn visit_unit<E: de::Error>(self) -> Result<F, E> {
                Ok(F(f64::NAN))
            }
            fn visit_none<E: de::Error>(self) -> Result<F, E> {
                Ok(F(f64::NAN))
            }
            fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<F, D::Error> {
                d.deserialize_any(V)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<F, E> {
                // The bare tokens, quoted by `nonfinite_to_strings`.
                match v {
                    "NaN" => Ok(F(f64::NAN)),
                    "Infinity" => Ok(F(f64::INFINITY)),
                    "-Infinity" => Ok(F(f64::NEG_INFINITY)),
                    _ => Err(E::invalid_type(de::Unexpected::Str(v), &self)),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// Ids are integers in WOMD-derived files; strings are accepted too.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum Id {
    Int(i64),
    Float(f64),
    Str(String),
}

impl Id {
    fn text(&self) -> String {
        match self {
            Id::Int(v) => v.to_string(),
            Id::Float(v) => v.to_string(),
            Id::Str(s) => s.clone(),
        }
    }
}

trait Label {
    const NAME: &'static str;
}
struct ObjectsLabel;
impl Label for ObjectsLabel {
    const NAME: &'static str = "objects";
}
struct RoadsLabel;
impl Label for RoadsLabel {
    const NAME: &'static str = "roads";
}

/// An array whose element errors say which element (`objects[3]: missing field ...`); the files
/// are one long line, so a column number alone does not find the record.
struct Items<T, L>(Vec<T>, PhantomData<L>);

impl<'de, T: Deserialize<'de>, L: Label> Deserialize<'de> for Items<T, L> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T, L>(PhantomData<(T, L)>);
        impl<'de, T: Deserialize<'de>, L: Label> Visitor<'de> for V<T, L> {
            type Value = Items<T, L>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                write!(f, "an array of {}", L::NAME)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0));
                loop {
                    match seq.next_element::<T>() {
                        Ok(Some(v)) => out.push(v),
                        Ok(None) => return Ok(Items(out, PhantomData)),
                        Err(e) => {
                            let msg = e.to_string();
                            return Err(de::Error::custom(format!(
                                "{}[{}]: {}",
                                L::NAME,
                                out.len(),
                                strip_location(&msg)
                            )));
                        }
                    }
                }
            }
        }
        d.deserialize_seq(V(PhantomData))
    }
}

#[derive(Deserialize)]
struct RawScene {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    scenario_id: Option<Id>,
    #[serde(default)]
    objects: Option<Items<RawObject, ObjectsLabel>>,
    #[serde(default)]
    roads: Option<Items<RawRoad, RoadsLabel>>,
    #[serde(default)]
    metadata: Option<RawMetadata>,
    /// Lane id -> that lane's signal per frame.
    #[serde(default)]
    tl_states: Option<std::collections::BTreeMap<String, RawSignal>>,
}

#[derive(Deserialize)]
struct RawSignal {
    #[serde(default)]
    state: Vec<String>,
    /// The frame of each `state` entry; files omit the frames a light was not seen.
    #[serde(default)]
    time_index: Option<Vec<i64>>,
}

/// `tl_states` as lane signals of the lanes the scene kept; a light on a lane that was
/// dropped (too short) is dropped with it.
fn convert_signals(
    raw: Option<std::collections::BTreeMap<String, RawSignal>>,
    lanes: &[Lane],
    frames: usize,
) -> Result<Vec<LaneSignal>> {
    let mut table = SignalTable::new(lanes, frames);
    for (lane, sig) in raw.unwrap_or_default() {
        let frame_of: Vec<i64> = match &sig.time_index {
            Some(ti) if ti.len() == sig.state.len() => ti.clone(),
            Some(ti) => bail!(
                "tl_states.{lane}: {} `time_index` entries for {} states",
                ti.len(),
                sig.state.len()
            ),
            None if sig.state.len() == frames => (0..frames as i64).collect(),
            None => bail!(
                "tl_states.{lane}.state: {} frames, the ego has {frames} (and no `time_index`)",
                sig.state.len()
            ),
        };
        for (k, (n, &f)) in sig.state.iter().zip(&frame_of).enumerate() {
            let s = SignalState::from_name(n)
                .with_context(|| format!("tl_states.{lane}.state[{k}]: unknown state {n:?}"))?;
            if f < 0 || f as usize >= frames {
                bail!("tl_states.{lane}.time_index[{k}]: frame {f} outside 0..{frames}");
            }
            table.set(lane.clone(), f as usize, s);
        }
    }
    Ok(table.finish())
}

#[derive(Deserialize)]
struct RawMetadata {
    #[serde(default)]
    sdc_track_index: Option<i64>,
}

#[derive(Deserialize)]
struct RawObject {
    #[serde(default)]
    id: Option<Id>,
    #[serde(rename = "type", default)]
    kind: Option<String>,
    #[serde(default)]
    length: Option<F>,
    #[serde(default)]
    width: Option<F>,
    #[serde(default)]
    height: Option<F>,
    #[serde(default)]
    position: Option<Vec<RawXy>>,
    #[serde(default)]
    heading: Option<Vec<F>>,
    #[serde(default)]
    velocity: Option<Vec<RawXy>>,
    #[serde(default)]
    valid: Option<Vec<bool>>,
}

#[derive(Deserialize)]
struct RawXy {
    #[serde(default)]
    x: F,
    #[serde(default)]
    y: F,
}

#[derive(Deserialize)]
struct RawRoad {
    #[serde(default)]
    id: Option<Id>,
    #[serde(rename = "type", default)]
    kind: Option<String>,
    #[serde(default)]
    map_element_id: Option<i64>,
    #[serde(default)]
    geometry: Vec<RawXy>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nonfinite_tokens_become_strings_outside_strings() {
        let s = r#"{"a": NaN, "b": "NaN \"Infinity", "c": [-Infinity, Infinity]}"#;
        assert_eq!(
            nonfinite_to_strings(s),
            r#"{"a": "NaN", "b": "NaN \"Infinity", "c": ["-Infinity", "Infinity"]}"#
        );
        assert!(matches!(
            nonfinite_to_strings("{\"a\": 1}"),
            Cow::Borrowed(_)
        ));
    }

    #[test]
    fn location_suffix_is_stripped_once() {
        assert_eq!(
            strip_location("missing field `x` at line 1 column 50"),
            "missing field `x`"
        );
        assert_eq!(strip_location("at line 1 is fine"), "at line 1 is fine");
    }

    #[test]
    fn ray_crosses_segment() {
        let t = ray_hit([0.0, 0.0], [0.0, 4.0], [-1.0, 2.0], [1.0, 2.0]).unwrap();
        assert!((t - 0.5).abs() < 1e-12);
        assert!(ray_hit([0.0, 0.0], [0.0, 4.0], [-1.0, 5.0], [1.0, 5.0]).is_none());
    }
}
