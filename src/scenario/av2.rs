//! Importer for Argoverse 2 motion-forecasting scenarios: a directory `<id>/` holding
//! `scenario_<id>.parquet` (one row per track and timestep) and `log_map_archive_<id>.json` (the
//! local vector map). Layout as in argoverse/av2-api (`scenario_serialization.py`, `map_api.py`):
//!
//! - parquet columns: `observed`, `track_id`, `object_type` (`vehicle`, `pedestrian`,
//!   `motorcyclist`, `cyclist`, `bus`, `static`, `background`, `construction`,
//!   `riderless_bicycle`, `unknown`), `object_category` (0 fragment .. 3 focal), `timestep`,
//!   `position_x`, `position_y`, `heading`, `velocity_x`, `velocity_y`, `scenario_id`,
//!   `start_timestamp`, `end_timestamp` (ns), `num_timestamps`, `focal_track_id`, `city`; the
//!   autonomous vehicle is track `AV`; 110 frames (11 s) at 10 Hz;
//! - map: `lane_segments[id]` with `left_lane_boundary` / `right_lane_boundary` (lists of
//!   `{x, y, z}`), `left_lane_mark_type` / `right_lane_mark_type`, `lane_type` (`VEHICLE`, `BIKE`,
//!   `BUS`), `successors`, `predecessors`. The centerline is the midpoint of the two boundaries
//!   (both resampled to the same number of points by arc length), as AV2's own API computes it.
//!
//! AV2 stores no object sizes: tracks get typical sizes for their type ([`default_size`]).
//! Parquet is read with the Apache Arrow project's `parquet` crate (record API, no Arrow).

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context, Result};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::Field;
use serde::Deserialize;

use super::{
    AgentType, BoundaryType, EgoPolicy, ImportOptions, Lane, LaneType, Loaded, Scenario, Track,
    FORMAT_TAG,
};
use crate::geometry;

/// A directory holding one scenario's parquet file.
pub fn is_scenario_dir(p: &Path) -> bool {
    scenario_file(p).is_some()
}

fn scenario_file(dir: &Path) -> Option<PathBuf> {
    if !dir.is_dir() {
        return None;
    }
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && p.file_name().is_some_and(|n| {
                    let n = n.to_string_lossy();
                    n.starts_with("scenario_") && n.ends_with(".parquet")
                })
        })
        .collect();
    found.sort();
    found.into_iter().next()
}

/// Reads one scenario: a scenario directory, or its parquet file (the map beside it).
pub fn load(path: &Path, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    let parquet = if path.is_dir() {
        scenario_file(path)
            .ok_or_else(|| anyhow!("{}: no scenario_*.parquet in it", path.display()))?
    } else {
        path.to_path_buf()
    };
    // The parquet crate panics on some corrupt files (bit-unpacking asserts) instead of
    // returning an error; such a file is a skipped scene like any other bad input.
    let scenario = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| read(&parquet, opts)))
        .unwrap_or_else(|p| {
            let msg = p
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| p.downcast_ref::<&str>().copied())
                .unwrap_or("?");
            Err(anyhow!(
                "corrupt parquet file (the parquet reader failed: {msg})"
            ))
        });
    Ok(vec![Loaded {
        record: String::new(),
        scenario,
        note: None,
    }])
}

/// Typical (length, width, height) in metres for an AV2 object type, which AV2 does not record.
pub fn default_size(object_type: &str) -> (f64, f64, f64) {
    match object_type {
        "vehicle" => (4.7, 2.0, 1.6),
        "bus" => (12.0, 2.6, 3.2),
        "pedestrian" => (0.6, 0.6, 1.7),
        "cyclist" | "motorcyclist" | "riderless_bicycle" => (1.9, 0.8, 1.6),
        _ => (1.0, 1.0, 1.0),
    }
}

fn agent_type(object_type: &str) -> AgentType {
    match object_type {
        "vehicle" | "bus" => AgentType::Vehicle,
        "pedestrian" => AgentType::Pedestrian,
        "cyclist" | "motorcyclist" | "riderless_bicycle" => AgentType::Cyclist,
        _ => AgentType::Other,
    }
}

/// The columns we read, in this order.
const COLUMNS: [&str; 12] = [
    "track_id",
    "object_type",
    "timestep",
    "position_x",
    "position_y",
    "heading",
    "velocity_x",
    "velocity_y",
    "scenario_id",
    "focal_track_id",
    "start_timestamp",
    "end_timestamp",
];

fn num(f: &Field) -> Option<f64> {
    Some(match f {
        Field::Double(v) => *v,
        Field::Float(v) => *v as f64,
        Field::Long(v) => *v as f64,
        Field::Int(v) => *v as f64,
        Field::Short(v) => *v as f64,
        Field::Byte(v) => *v as f64,
        Field::ULong(v) => *v as f64,
        Field::UInt(v) => *v as f64,
        Field::UShort(v) => *v as f64,
        Field::UByte(v) => *v as f64,
        _ => return None,
    })
}

fn string(f: &Field) -> Option<String> {
    match f {
        Field::Str(s) => Some(s.clone()),
        Field::Long(v) => Some(v.to_string()),
        Field::Int(v) => Some(v.to_string()),
        _ => None,
    }
}

struct Raw {
    track: String,
    kind: String,
    t: usize,
    v: [f64; 5],
}

/// The per-scenario columns, read from the first row.
struct Header {
    id: String,
    focal: String,
    t0: f64,
    t1: f64,
    num_timestamps: Option<f64>,
}

fn read(parquet: &Path, opts: &ImportOptions) -> Result<Scenario> {
    let (rows, header) = read_rows(parquet)?;
    let Some(Header {
        id,
        focal,
        t0,
        t1,
        num_timestamps,
    }) = header
    else {
        bail!("no rows (an empty scenario)");
    };
    let n = frame_count(&rows, num_timestamps)?;
    let dt = if n > 1 {
        (t1 - t0) / (n - 1) as f64 * 1e-9
    } else {
        opts.dt
    };
    super::check_dt(dt, opts.dt)
        .map_err(|e| anyhow!("columns `start_timestamp`/`end_timestamp`: {e}"))?;
    let tracks = build_tracks(&rows, n);
    let ego = ego_index(&tracks, &focal, opts)?;
    let map = map_path(parquet, &id);
    let lanes = read_map(&map)?;
    let scn = Scenario {
        format: FORMAT_TAG.to_string(),
        id,
        dt: opts.dt,
        tracks,
        ego,
        group: None,
        lanes,
        route: None,
        signals: vec![],
    };
    scn.validate()?;
    Ok(scn)
}

/// Every row of the parquet file, and the header (`None` when there are no rows).
fn read_rows(parquet: &Path) -> Result<(Vec<Raw>, Option<Header>)> {
    let name = parquet.display();
    let file = std::fs::File::open(parquet).with_context(|| format!("reading {name}"))?;
    let reader =
        SerializedFileReader::new(file).map_err(|e| anyhow!("not a readable parquet file: {e}"))?;
    let (index, num_ts) = column_index(&reader)?;
    let mut rows = Vec::new();
    let mut header = None;
    for (r, row) in reader
        .get_row_iter(None)
        .map_err(|e| anyhow!("reading rows: {e}"))?
        .enumerate()
    {
        let row = row.map_err(|e| anyhow!("row {r}: {e}"))?;
        let fields: Vec<&Field> = row.get_column_iter().map(|(_, f)| f).collect();
        let get = |k: usize| -> Result<&Field> {
            fields
                .get(index[k])
                .copied()
                .ok_or_else(|| anyhow!("row {r}: column `{}` absent", COLUMNS[k]))
        };
        let text = |k: usize| -> Result<String> {
            string(get(k)?)
                .ok_or_else(|| anyhow!("row {r}: column `{}` is not a string", COLUMNS[k]))
        };
        let number = |k: usize| -> Result<f64> {
            num(get(k)?).ok_or_else(|| anyhow!("row {r}: column `{}` is not a number", COLUMNS[k]))
        };
        if r == 0 {
            header = Some(Header {
                id: text(8)?,
                focal: text(9)?,
                t0: number(10)?,
                t1: number(11)?,
                num_timestamps: match num_ts {
                    Some(i) => fields.get(i).and_then(|f| num(f)),
                    None => None,
                },
            });
        }
        let t = number(2)?;
        if !(t >= 0.0 && t.fract() == 0.0 && t < 100_000.0) {
            bail!("row {r}: column `timestep` = {t} is not a frame index");
        }
        let mut v = [0.0; 5];
        for (j, slot) in v.iter_mut().enumerate() {
            *slot = number(3 + j)?;
        }
        rows.push(Raw {
            track: text(0)?,
            kind: text(1)?,
            t: t as usize,
            v,
        });
    }
    Ok((rows, header))
}

/// Where each of [`COLUMNS`] sits in a row (all are required), and `num_timestamps` (optional).
fn column_index(
    reader: &SerializedFileReader<std::fs::File>,
) -> Result<([usize; COLUMNS.len()], Option<usize>)> {
    // Top-level fields, in the order a row holds them.
    let schema = reader
        .metadata()
        .file_metadata()
        .schema_descr()
        .root_schema();
    let names: Vec<String> = schema
        .get_fields()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    let mut index = [0usize; COLUMNS.len()];
    for (k, c) in COLUMNS.iter().enumerate() {
        index[k] = names
            .iter()
            .position(|n| n == c)
            .ok_or_else(|| anyhow!("column `{c}`: missing (columns: {})", names.join(", ")))?;
    }
    let num_ts = names.iter().position(|n| n == "num_timestamps");
    Ok((index, num_ts))
}

/// The number of frames: `num_timestamps` when the file has it (it must cover every row's
/// timestep), else one past the last timestep.
fn frame_count(rows: &[Raw], num_timestamps: Option<f64>) -> Result<usize> {
    let max_t = rows.iter().map(|r| r.t).max().unwrap_or(0);
    Ok(match num_timestamps {
        Some(k) if (1.0..=100_000.0).contains(&k) && (k as usize) > max_t => k as usize,
        Some(k) => {
            bail!("column `num_timestamps` = {k}, but a row has timestep {max_t} (or it is absurd)")
        }
        None => max_t + 1,
    })
}

/// One track per `track_id`, in order of first appearance.
fn build_tracks(rows: &[Raw], n: usize) -> Vec<Track> {
    let mut order: Vec<String> = Vec::new();
    let mut by_id: HashMap<String, Track> = HashMap::new();
    for r in rows {
        let t = by_id.entry(r.track.clone()).or_insert_with(|| {
            order.push(r.track.clone());
            let (l, w, h) = default_size(&r.kind);
            Track {
                id: r.track.clone(),
                kind: agent_type(&r.kind),
                length: l,
                width: w,
                height: h,
                valid: vec![false; n],
                x: vec![0.0; n],
                y: vec![0.0; n],
                heading: vec![0.0; n],
                vx: vec![0.0; n],
                vy: vec![0.0; n],
            }
        });
        t.valid[r.t] = true;
        t.x[r.t] = r.v[0];
        t.y[r.t] = r.v[1];
        t.heading[r.t] = r.v[2];
        t.vx[r.t] = r.v[3];
        t.vy[r.t] = r.v[4];
    }
    order.iter().map(|k| by_id.remove(k).unwrap()).collect()
}

/// The ego: the focal track under [`EgoPolicy::Focal`], else the autonomous vehicle (`AV`).
fn ego_index(tracks: &[Track], focal: &str, opts: &ImportOptions) -> Result<usize> {
    Ok(match opts.ego {
        EgoPolicy::Focal => tracks
            .iter()
            .position(|t| t.id == focal)
            .ok_or_else(|| anyhow!("column `focal_track_id`: track `{focal}` has no rows"))?,
        _ => tracks
            .iter()
            .position(|t| t.id == "AV")
            .ok_or_else(|| anyhow!("column `track_id`: no `AV` track (missing ego)"))?,
    })
}

/// `log_map_archive_<id>.json` beside the parquet file (else the only `log_map_archive_*.json`).
fn map_path(parquet: &Path, id: &str) -> PathBuf {
    let dir = parquet.parent().unwrap_or(Path::new("."));
    let exact = dir.join(format!("log_map_archive_{id}.json"));
    if exact.is_file() {
        return exact;
    }
    let mut any: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.file_name().is_some_and(|n| {
                        let n = n.to_string_lossy();
                        n.starts_with("log_map_archive_") && n.ends_with(".json")
                    })
                })
                .collect()
        })
        .unwrap_or_default();
    any.sort();
    any.into_iter().next().unwrap_or(exact)
}

#[derive(Deserialize)]
struct RawMap {
    #[serde(default)]
    lane_segments: HashMap<String, RawLane>,
}

#[derive(Deserialize)]
struct RawPoint {
    x: f64,
    y: f64,
}

#[derive(Deserialize)]
struct RawLane {
    id: serde_json::Value,
    #[serde(default)]
    lane_type: Option<String>,
    left_lane_boundary: Vec<RawPoint>,
    right_lane_boundary: Vec<RawPoint>,
    #[serde(default)]
    left_lane_mark_type: Option<String>,
    #[serde(default)]
    right_lane_mark_type: Option<String>,
    #[serde(default)]
    successors: Vec<serde_json::Value>,
    #[serde(default)]
    predecessors: Vec<serde_json::Value>,
}

fn id_text(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn mark(t: Option<&str>) -> BoundaryType {
    match t.unwrap_or("UNKNOWN") {
        "DASHED_WHITE" | "DOUBLE_DASH_WHITE" => BoundaryType::BrokenWhite,
        "SOLID_WHITE" | "DASH_SOLID_WHITE" | "SOLID_DASH_WHITE" => BoundaryType::SolidWhite,
        "DOUBLE_SOLID_WHITE" => BoundaryType::DoubleWhite,
        "DASHED_YELLOW" | "DOUBLE_DASH_YELLOW" => BoundaryType::BrokenYellow,
        "SOLID_YELLOW" => BoundaryType::SolidYellow,
        "DOUBLE_SOLID_YELLOW" | "DASH_SOLID_YELLOW" | "SOLID_DASH_YELLOW" => {
            BoundaryType::DoubleYellow
        }
        _ => BoundaryType::Unknown,
    }
}

/// `k` points evenly spaced by arc length along a polyline of at least two distinct points.
fn even(line: &[[f64; 2]], k: usize) -> Vec<[f64; 2]> {
    let cum = geometry::arc_lengths(line);
    let total = *cum.last().unwrap();
    (0..k)
        .map(|i| geometry::interpolate(line, &cum, total * i as f64 / (k - 1) as f64).0)
        .collect()
}

fn read_map(path: &Path) -> Result<Vec<Lane>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("map {}: cannot be read", path.display()))?;
    let raw: RawMap = serde_json::from_str(&text).map_err(|e| {
        anyhow!(
            "map {}: malformed JSON at line {}: {e}",
            path.display(),
            e.line()
        )
    })?;
    let mut keys: Vec<&String> = raw.lane_segments.keys().collect();
    keys.sort_by(|a, b| (a.len(), a.as_str()).cmp(&(b.len(), b.as_str())));
    let mut lanes = Vec::with_capacity(keys.len());
    for k in keys {
        let l = &raw.lane_segments[k];
        let side = |b: &[RawPoint], which: &str| -> Result<Vec<[f64; 2]>> {
            let pts: Vec<[f64; 2]> = b.iter().map(|p| [p.x, p.y]).collect();
            if pts.iter().any(|p| !(p[0].is_finite() && p[1].is_finite())) {
                bail!("map: lane segment {k}: `{which}` has a non-finite point");
            }
            Ok(geometry::dedup(&pts))
        };
        let left = side(&l.left_lane_boundary, "left_lane_boundary")?;
        let right = side(&l.right_lane_boundary, "right_lane_boundary")?;
        if left.len() < 2 || right.len() < 2 {
            continue;
        }
        let len = geometry::polyline_length(&left).max(geometry::polyline_length(&right));
        let m = ((len / 1.0).ceil() as usize + 1).clamp(left.len().max(right.len()), 1000);
        let (a, b) = (even(&left, m), even(&right, m));
        let centerline: Vec<[f64; 2]> = a
            .iter()
            .zip(&b)
            .map(|(p, q)| [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0])
            .collect();
        let centerline = geometry::dedup(&centerline);
        if centerline.len() < 2 {
            continue;
        }
        lanes.push(Lane {
            id: id_text(&l.id),
            centerline,
            kind: match l.lane_type.as_deref() {
                Some("BIKE") => LaneType::BikeLane,
                Some("VEHICLE") | Some("BUS") => LaneType::SurfaceStreet,
                _ => LaneType::Unknown,
            },
            left_boundary: mark(l.left_lane_mark_type.as_deref()),
            right_boundary: mark(l.right_lane_mark_type.as_deref()),
            successors: l.successors.iter().map(id_text).collect(),
            predecessors: l.predecessors.iter().map(id_text).collect(),
            speed_limit: None,
        });
    }
    let present: HashSet<String> = lanes.iter().map(|l| l.id.clone()).collect();
    for l in &mut lanes {
        for links in [&mut l.successors, &mut l.predecessors] {
            let mut kept = HashSet::new();
            links.retain(|x| present.contains(x) && kept.insert(x.clone()));
        }
    }
    Ok(lanes)
}
