//! Importer for ScenarioNet databases: one pickle a scene (a dict of numpy arrays, the
//! `ScenarioDescription` layout MetaDrive and ScenarioNet share), converted from nuPlan,
//! nuScenes, WOMD, Lyft, AV2 and others by `scenarionet convert_*`. The pickles are read by our
//! own reader (`pickle.rs`), which executes nothing and accepts only numpy's array globals.
//!
//! Layout (facts read off the converters and the WOMD files in `../shared/data`):
//! - top level: `id`, `version`, `length`, `tracks`, `dynamic_map_states`, `map_features`,
//!   `metadata`;
//! - `tracks[id]`: `type` (`VEHICLE`, `PEDESTRIAN`, `CYCLIST`, `TRAFFIC_CONE`, ...), `state` with
//!   per-frame `position` [T, 3], `heading` [T], `velocity` [T, 2], `valid` [T], and `length`,
//!   `width`, `height` as [T] or [T, 1] (or a scalar);
//! - `map_features[id]`: `type` (`LANE_SURFACE_STREET`, `LANE_FREEWAY`, `LANE_BIKE_LANE`,
//!   `LANE_UNKNOWN`, `ROAD_LINE_*`, `ROAD_EDGE_*`, `CROSSWALK`, ...), `polyline` [P, 2|3]; lanes
//!   also `entry_lanes`, `exit_lanes`, `left_boundaries`/`right_boundaries` (WOMD; segments with
//!   `boundary_type` and `boundary_feature_id`), `speed_limit_mph` / `speed_limit_kmh`;
//! - `dynamic_map_states[id]`: a traffic light, `state.object_state` per frame (WOMD's state
//!   numbers, or names: `LANE_STATE_STOP`, `TRAFFIC_LIGHT_GREEN`, ...) and the lane it
//!   controls: `state.lane` per frame (newer converters) or `lane` (older ones), else the key;
//! - `metadata`: `sdc_id` (the ego's track key), `ts` (frame times in s; ScenarioNet's
//!   `SD.TIMESTEP`), `dataset`, `scenario_id`, optionally `current_time_index`, `sample_rate`.
//!
//! A database directory holds `dataset_summary.pkl` (scene file -> summary) and
//! `dataset_mapping.pkl` (scene file -> its directory relative to the database, so merged
//! databases nest); both are honoured by [`discover_dir`].

pub mod pickle;

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context, Result};

use super::{
    AgentType, BoundaryType, ImportOptions, Lane, LaneSignal, LaneType, Loaded, Scenario,
    SignalState, SignalTable, Track, FORMAT_TAG,
};
use crate::geometry;
use pickle::Py;

const MPH_TO_MPS: f64 = 0.44704;
const KMH_TO_MPS: f64 = 1.0 / 3.6;

/// A source whose frame steps stay within this fraction of the configured `dt` is taken frame
/// by frame (WOMD's clock jitters by up to ~11 % in a few 20 s scenes); otherwise it is
/// resampled from its timestamps.
const JITTER: f64 = 0.25;

pub const SUMMARY: &str = "dataset_summary.pkl";
pub const MAPPING: &str = "dataset_mapping.pkl";

/// Reads one scene pickle. The outer error is a file that cannot be read; everything about its
/// content (the pickle, a missing key, a wrong dtype) is the scene's error, naming the key.
pub fn load(path: &Path, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let (scenario, note) = match parse(&bytes, opts) {
        Ok((s, n)) => (Ok(s), n),
        Err(e) => (Err(e), None),
    };
    Ok(vec![Loaded {
        record: String::new(),
        scenario,
        note,
    }])
}

/// Pickle bytes -> validated scenario, and a note when it was resampled ("2 Hz -> 10 Hz").
pub fn parse(bytes: &[u8], opts: &ImportOptions) -> Result<(Scenario, Option<String>)> {
    let root = pickle::parse(bytes)?;
    convert(&root, opts)
}

/// Expands a directory: a database (its mapping, else its summary), else the scene pickles in
/// it and the databases one level below, in name order.
pub fn discover_dir(dir: &Path) -> Result<Vec<PathBuf>> {
    let mapping = dir.join(MAPPING);
    let summary = dir.join(SUMMARY);
    if mapping.is_file() {
        let m = read_index(&mapping)?;
        let Py::Dict(items) = &m else {
            bail!(
                "{}: a {}, expected a dict of scene file -> directory",
                mapping.display(),
                m.type_name()
            );
        };
        let mut out = Vec::with_capacity(items.len());
        for (k, v) in items {
            let (Some(name), Some(sub)) = (k.as_str(), v.as_str()) else {
                bail!("{}: entries must be str -> str", mapping.display());
            };
            out.push(dir.join(sub).join(name));
        }
        out.sort();
        return Ok(out);
    }
    if summary.is_file() {
        let s = read_index(&summary)?;
        let Py::Dict(items) = &s else {
            bail!(
                "{}: a {}, expected a dict of scene file -> summary",
                summary.display(),
                s.type_name()
            );
        };
        let mut out = Vec::with_capacity(items.len());
        for (k, _) in items {
            let Some(name) = k.as_str() else {
                bail!("{}: keys must be scene file names", summary.display());
            };
            out.push(dir.join(name));
        }
        out.sort();
        return Ok(out);
    }
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("input {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    let mut out = Vec::new();
    for e in entries {
        let is_index = e.file_name().is_some_and(|n| n == SUMMARY || n == MAPPING);
        if e.is_file() && e.extension().is_some_and(|x| x == "pkl") && !is_index {
            out.push(e);
        } else if e.is_dir() && (e.join(MAPPING).is_file() || e.join(SUMMARY).is_file()) {
            out.extend(discover_dir(&e)?);
        }
    }
    Ok(out)
}

fn read_index(path: &Path) -> Result<Py> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    pickle::parse(&bytes).with_context(|| format!("{}", path.display()))
}

fn key<'a>(d: &'a Py, k: &str, path: &str) -> Result<&'a Py> {
    match d {
        Py::Dict(_) => d.get(k).ok_or_else(|| anyhow!("key `{path}{k}`: missing")),
        other => bail!(
            "key `{}`: a {}, expected a dict",
            path.trim_end_matches('.'),
            other.type_name()
        ),
    }
}

fn text(v: &Py, path: &str) -> Result<String> {
    match v {
        Py::Str(s) => Ok(s.clone()),
        Py::Int(i) => Ok(i.to_string()),
        other => bail!("key `{path}`: a {}, expected a string", other.type_name()),
    }
}

/// A per-frame column of a numeric array of shape [n], [n, 1] or [n, c] (then column `col`).
fn column(v: &Py, path: &str, n: usize, col: usize) -> Result<Vec<f64>> {
    let Py::Array(a) = v else {
        bail!("key `{path}`: a {}, expected a numpy array", v.type_name());
    };
    let Some(data) = a.numbers() else {
        bail!(
            "key `{path}`: numpy dtype {}, expected numbers",
            a.dtype.name()
        );
    };
    let width = match a.shape[..] {
        [m] if m == n && col == 0 => 1,
        [m, c] if m == n && col < c => c,
        _ => bail!(
            "key `{path}`: shape {:?}, expected [{n}]{}",
            a.shape,
            if col > 0 {
                format!(", [{n}, >{col}]")
            } else {
                format!(" or [{n}, 1]")
            }
        ),
    };
    Ok((0..n).map(|i| data[i * width + col]).collect())
}

/// A size: per frame ([n] or [n, 1]) or one number.
fn size(v: Option<&Py>, path: &str, n: usize) -> Result<Option<Vec<f64>>> {
    match v {
        None | Some(Py::None) => Ok(None),
        Some(x @ Py::Array(a)) if !(a.len() == 1 && n != 1) => column(x, path, n, 0).map(Some),
        Some(x) => match x.as_f64() {
            Some(s) => Ok(Some(vec![s; n])),
            None => bail!(
                "key `{path}`: a {}, expected a size in metres",
                x.type_name()
            ),
        },
    }
}

/// Frame times of the scene: `metadata.ts` ([n]), else `n` steps of `metadata.sample_rate` or
/// a scalar `metadata.ts` / `metadata.timestep` (seconds).
fn frame_times(md: &Py, n: usize) -> Result<Vec<f64>> {
    let scalar = |v: &Py| match v {
        Py::Array(a) if a.len() != 1 || n == 1 => None,
        _ => v.as_f64(),
    };
    for k in ["ts", "timestep"] {
        match md.get(k) {
            Some(v @ Py::Array(_)) if scalar(v).is_none() => {
                return column(v, &format!("metadata.{k}"), n, 0)
            }
            Some(v) => {
                if let Some(step) = scalar(v) {
                    return Ok((0..n).map(|i| i as f64 * step).collect());
                }
            }
            None => {}
        }
    }
    if let Some(step) = md.get("sample_rate").and_then(scalar) {
        return Ok((0..n).map(|i| i as f64 * step).collect());
    }
    bail!("key `metadata.ts`: missing (the frame times are unknown)")
}

/// ScenarioNet -> canonical scenario, resampled to `opts.dt` when its frame rate differs.
pub fn convert(root: &Py, opts: &ImportOptions) -> Result<(Scenario, Option<String>)> {
    let md = key(root, "metadata", "")?;
    let id = match md.get("scenario_id").or_else(|| root.get("id")) {
        Some(v) => text(v, "metadata.scenario_id")?,
        None => bail!("key `metadata.scenario_id`: missing (and no top-level `id`)"),
    };
    let sdc = text(key(md, "sdc_id", "metadata.")?, "metadata.sdc_id")?;
    let Py::Dict(track_items) = key(root, "tracks", "")? else {
        bail!("key `tracks`: expected a dict of track id -> track");
    };
    let ego = track_items
        .iter()
        .position(|(k, _)| text(k, "tracks").ok().as_deref() == Some(sdc.as_str()))
        .ok_or_else(|| {
            anyhow!(
                "key `metadata.sdc_id`: `{sdc}` is not one of the {} tracks (missing ego)",
                track_items.len()
            )
        })?;
    let n = match &track_items[ego].1.get("state").and_then(|s| s.get("valid")) {
        Some(Py::Array(a)) => a.shape.first().copied().unwrap_or(0),
        _ => bail!("key `tracks.{sdc}.state.valid`: missing or not an array"),
    };
    let current = md
        .get("current_time_index")
        .and_then(Py::as_f64)
        .map(|c| c as usize)
        .filter(|&c| c < n);
    let mut tracks = Vec::with_capacity(track_items.len());
    for (k, t) in track_items {
        let tid = text(k, "tracks")?;
        tracks.push(convert_track(&tid, t, n, current)?);
    }
    let ts = frame_times(md, n)?;
    let (tracks, note) = retime(tracks, &ts, opts.dt)?;
    let lanes = match root.get("map_features") {
        None | Some(Py::None) => Vec::new(),
        Some(m) => convert_lanes(m)?,
    };
    let frames = tracks.first().map_or(n, |t| t.valid.len());
    let signals = match root.get("dynamic_map_states") {
        None | Some(Py::None) => Vec::new(),
        Some(d) => {
            let sig = convert_signals(d, &lanes, n)?;
            // retime's note says it resampled the tracks; the lights follow them.
            if note.is_some() {
                resample_signals(sig, &ts, opts.dt, frames)
            } else {
                sig
            }
        }
    };
    let scn = Scenario {
        format: FORMAT_TAG.to_string(),
        id,
        dt: opts.dt,
        tracks,
        ego,
        group: None,
        lanes,
        route: None,
        signals,
    };
    scn.validate()?;
    Ok((scn, note))
}

fn convert_track(tid: &str, t: &Py, n: usize, current: Option<usize>) -> Result<Track> {
    let p = format!("tracks.{tid}.");
    let state = key(t, "state", &p)?;
    let sp = format!("{p}state.");
    let kind = match t.get("type").and_then(Py::as_str) {
        Some("VEHICLE") => AgentType::Vehicle,
        Some("PEDESTRIAN") => AgentType::Pedestrian,
        Some("CYCLIST") => AgentType::Cyclist,
        _ => AgentType::Other,
    };
    let valid_raw = column(key(state, "valid", &sp)?, &format!("{sp}valid"), n, 0)?;
    let valid: Vec<bool> = valid_raw.iter().map(|&v| v != 0.0).collect();
    let pos = key(state, "position", &sp)?;
    let x = column(pos, &format!("{sp}position"), n, 0)?;
    let y = column(pos, &format!("{sp}position"), n, 1)?;
    let heading = column(key(state, "heading", &sp)?, &format!("{sp}heading"), n, 0)?;
    let vel = key(state, "velocity", &sp)?;
    let vx = column(vel, &format!("{sp}velocity"), n, 0)?;
    let vy = column(vel, &format!("{sp}velocity"), n, 1)?;
    let pick = |name: &str, required: bool| -> Result<f64> {
        let v = size(state.get(name), &format!("{sp}{name}"), n)?;
        let Some(v) = v else {
            if required {
                bail!("key `{sp}{name}`: missing");
            }
            return Ok(0.0);
        };
        Ok(match current.filter(|&c| valid[c]) {
            Some(c) => v[c],
            None => v
                .iter()
                .zip(&valid)
                .filter(|(_, &ok)| ok)
                .map(|(s, _)| *s)
                .fold(0.0, f64::max),
        })
    };
    let zero_invalid = |v: Vec<f64>| -> Vec<f64> {
        v.into_iter()
            .zip(&valid)
            .map(|(x, &ok)| if ok { x } else { 0.0 })
            .collect()
    };
    Ok(Track {
        id: tid.to_string(),
        kind,
        length: pick("length", true)?,
        width: pick("width", true)?,
        height: pick("height", false)?,
        x: zero_invalid(x),
        y: zero_invalid(y),
        heading: zero_invalid(heading),
        vx: zero_invalid(vx),
        vy: zero_invalid(vy),
        valid,
    })
}

/// `dynamic_map_states` as lane signals over the `n` source frames, for the lanes of the
/// scene's map (a light on a lane the map lacks is dropped).
fn convert_signals(states: &Py, lanes: &[Lane], n: usize) -> Result<Vec<LaneSignal>> {
    let Py::Dict(items) = states else {
        bail!(
            "key `dynamic_map_states`: a {}, expected a dict",
            states.type_name()
        );
    };
    let mut table = SignalTable::new(lanes, n);
    for (k, light) in items {
        let id = text(k, "dynamic_map_states")?;
        let p = format!("dynamic_map_states.{id}.");
        let state = key(light, "state", &p)?;
        let sp = format!("{p}state.");
        let codes = signal_column(
            key(state, "object_state", &sp)?,
            &format!("{sp}object_state"),
        )?;
        if codes.len() != n {
            bail!(
                "key `{sp}object_state`: {} frames, the tracks have {n}",
                codes.len()
            );
        }
        // The controlled lane: per frame, one for all frames, or the light's key.
        let lane_at: Vec<String> = match state.get("lane").or_else(|| light.get("lane")) {
            None | Some(Py::None) => vec![id.clone(); n],
            Some(v) => match v.as_seq().map(<[Py]>::to_vec).or_else(|| match v {
                Py::Array(a) => a
                    .numbers()
                    .map(|d| d.iter().map(|&x| Py::Int(x as i64)).collect()),
                _ => None,
            }) {
                Some(per) if per.len() == n => per
                    .iter()
                    .map(|x| text(x, &format!("{sp}lane")))
                    .collect::<Result<_>>()?,
                Some(per) if per.len() == 1 => vec![text(&per[0], &format!("{sp}lane"))?; n],
                Some(per) => bail!("key `{sp}lane`: {} entries, expected {n}", per.len()),
                None => vec![text(v, &format!("{sp}lane"))?; n],
            },
        };
        for (f, (code, lane)) in codes.into_iter().zip(lane_at).enumerate() {
            let st = code.with_context(|| format!("key `{sp}object_state[{f}]`"))?;
            table.set(lane, f, st);
        }
    }
    Ok(table.finish())
}

/// A per-frame signal column: WOMD's numbers or state names, as an array or a list; each
/// entry's error says what it was.
fn signal_column(v: &Py, path: &str) -> Result<Vec<Result<SignalState>>> {
    let num = |x: f64| {
        SignalState::from_womd(x as i64)
            .filter(|_| x.fract() == 0.0)
            .ok_or_else(|| anyhow!("{x} is no WOMD signal state"))
    };
    let name = |s: &str| SignalState::from_name(s).ok_or_else(|| anyhow!("unknown state {s:?}"));
    let elem = |x: &Py| match x {
        // A frame the light was not observed in (the older converters write None).
        Py::None => Ok(SignalState::Unknown),
        Py::Str(s) => name(s),
        other => match other.as_f64() {
            Some(x) => num(x),
            None => Err(anyhow!("a {}, expected a state", other.type_name())),
        },
    };
    Ok(match v {
        Py::Array(a) => match &a.data {
            pickle::ArrayData::Num(d) => d.iter().map(|&x| num(x)).collect(),
            pickle::ArrayData::Str(d) => d.iter().map(|s| name(s)).collect(),
            pickle::ArrayData::Obj(d) => d.iter().map(elem).collect(),
            pickle::ArrayData::Unsupported => {
                bail!(
                    "key `{path}`: numpy dtype {}, expected states",
                    a.dtype.name()
                )
            }
        },
        other => match other.as_seq() {
            Some(items) => items.iter().map(elem).collect(),
            None => bail!(
                "key `{path}`: a {}, expected a list of states",
                other.type_name()
            ),
        },
    })
}

/// Signals at the frames [`retime`] made (`frames` of them, `dt` apart from `ts[0]`): each
/// takes the state of the nearest source frame.
fn resample_signals(
    signals: Vec<LaneSignal>,
    ts: &[f64],
    dt: f64,
    frames: usize,
) -> Vec<LaneSignal> {
    if ts.is_empty() {
        return signals;
    }
    let nearest: Vec<usize> = (0..frames)
        .map(|k| {
            let t = ts[0] + k as f64 * dt;
            let j = ts.partition_point(|&x| x < t).min(ts.len() - 1);
            if j > 0 && (t - ts[j - 1]) <= (ts[j] - t) {
                j - 1
            } else {
                j
            }
        })
        .collect();
    signals
        .into_iter()
        .map(|s| LaneSignal {
            states: nearest.iter().map(|&j| s.states[j]).collect(),
            lane: s.lane,
        })
        .collect()
}

/// Keeps the frames when they are `dt` apart (within [`JITTER`]); otherwise interpolates every
/// track at `ts[0] + k dt` (positions and velocities linearly, headings the short way round; a
/// frame is valid when both neighbours are) and says so.
fn retime(tracks: Vec<Track>, ts: &[f64], dt: f64) -> Result<(Vec<Track>, Option<String>)> {
    let n = ts.len();
    if n < 2 {
        return Ok((tracks, None));
    }
    for (i, w) in ts.windows(2).enumerate() {
        if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
            bail!(
                "key `metadata.ts`: frame times not increasing at frames {i}->{}",
                i + 1
            );
        }
    }
    let mut steps: Vec<f64> = ts.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    let even = steps.iter().all(|s| (s - dt).abs() <= JITTER * dt);
    if even && (median - dt).abs() <= 1e-3 {
        return Ok((tracks, None));
    }
    let span = ts[n - 1] - ts[0];
    // A corrupt time (1e30 s) must not become a huge allocation: 20x the source frames is more
    // than any real rate change (nuScenes' 2 Hz is 5x).
    let m = (span / dt + 1e-6).floor();
    if m.is_nan() || m >= (20 * n + 100) as f64 {
        bail!("key `metadata.ts`: {n} frames span {span:.3e} s, not a plausible scene");
    }
    let m = m as usize + 1;
    let mut out = Vec::with_capacity(tracks.len());
    for t in tracks {
        let mut r = Track {
            valid: Vec::with_capacity(m),
            x: Vec::with_capacity(m),
            y: Vec::with_capacity(m),
            heading: Vec::with_capacity(m),
            vx: Vec::with_capacity(m),
            vy: Vec::with_capacity(m),
            ..t.clone()
        };
        let mut j = 0;
        for k in 0..m {
            let tk = ts[0] + k as f64 * dt;
            while j + 2 < n && ts[j + 1] < tk - 1e-9 {
                j += 1;
            }
            let w = ((tk - ts[j]) / (ts[j + 1] - ts[j])).clamp(0.0, 1.0);
            let (a, b) = (j, j + 1);
            let ok = if w < 1e-6 {
                t.valid[a]
            } else if w > 1.0 - 1e-6 {
                t.valid[b]
            } else {
                t.valid[a] && t.valid[b]
            };
            let lerp = |v: &[f64]| v[a] + (v[b] - v[a]) * w;
            r.valid.push(ok);
            if ok {
                let (ha, hb) = (t.heading[a], t.heading[b]);
                let h = if !t.valid[a] {
                    hb
                } else if !t.valid[b] {
                    ha
                } else {
                    geometry::wrap_angle(ha + geometry::wrap_angle(hb - ha) * w)
                };
                let pick = |v: &[f64]| {
                    if !t.valid[a] {
                        v[b]
                    } else if !t.valid[b] {
                        v[a]
                    } else {
                        lerp(v)
                    }
                };
                r.x.push(pick(&t.x));
                r.y.push(pick(&t.y));
                r.heading.push(h);
                r.vx.push(pick(&t.vx));
                r.vy.push(pick(&t.vy));
            } else {
                for v in [&mut r.x, &mut r.y, &mut r.heading, &mut r.vx, &mut r.vy] {
                    v.push(0.0);
                }
            }
        }
        out.push(r);
    }
    let hz = |s: f64| {
        let f = 1.0 / s;
        if (f - f.round()).abs() < 0.05 {
            format!("{:.0} Hz", f)
        } else {
            format!("{f:.2} Hz")
        }
    };
    let note = format!(
        "resampled {} -> {} ({n} -> {m} frames, linear interpolation)",
        hz(median),
        hz(dt)
    );
    Ok((out, Some(note)))
}

/// What a boundary feature id points at.
#[derive(Clone, Copy)]
enum Feature {
    Line(BoundaryType),
    Edge,
}

fn line_type(name: &str) -> Option<Feature> {
    if name.starts_with("ROAD_EDGE") {
        return Some(Feature::Edge);
    }
    let t = match name.strip_prefix("ROAD_LINE_")? {
        "BROKEN_SINGLE_WHITE" => BoundaryType::BrokenWhite,
        "SOLID_SINGLE_WHITE" => BoundaryType::SolidWhite,
        "SOLID_DOUBLE_WHITE" => BoundaryType::DoubleWhite,
        "BROKEN_SINGLE_YELLOW" | "BROKEN_DOUBLE_YELLOW" => BoundaryType::BrokenYellow,
        "SOLID_SINGLE_YELLOW" => BoundaryType::SolidYellow,
        "SOLID_DOUBLE_YELLOW" | "PASSING_DOUBLE_YELLOW" => BoundaryType::DoubleYellow,
        _ => BoundaryType::Unknown,
    };
    Some(Feature::Line(t))
}

fn id_list(v: Option<&Py>, path: &str) -> Result<Vec<String>> {
    match v {
        None | Some(Py::None) => Ok(Vec::new()),
        Some(Py::Array(a)) if a.numbers().is_some() => Ok(a
            .numbers()
            .unwrap()
            .iter()
            .map(|x| format!("{}", *x as i64))
            .collect()),
        Some(x) => match x.as_seq() {
            Some(items) => items
                .iter()
                .map(|i| text(i, path))
                .collect::<Result<Vec<_>>>(),
            None => bail!(
                "key `{path}`: a {}, expected a list of lane ids",
                x.type_name()
            ),
        },
    }
}

fn convert_lanes(features: &Py) -> Result<Vec<Lane>> {
    let Py::Dict(items) = features else {
        bail!(
            "key `map_features`: a {}, expected a dict",
            features.type_name()
        );
    };
    let mut bounds: HashMap<String, Feature> = HashMap::new();
    for (k, f) in items {
        if let (Ok(id), Some(t)) = (text(k, "map_features"), f.get("type").and_then(Py::as_str)) {
            if let Some(b) = line_type(t) {
                bounds.insert(id, b);
            }
        }
    }
    let mut lanes = Vec::new();
    let mut seen = HashSet::new();
    for (k, f) in items {
        let id = text(k, "map_features")?;
        let p = format!("map_features.{id}.");
        let Some(t) = f.get("type").and_then(Py::as_str) else {
            bail!("key `{p}type`: missing or not a string");
        };
        let kind = match t {
            "LANE_FREEWAY" => LaneType::Freeway,
            "LANE_SURFACE_STREET" | "LANE_SURFACE_UNSTRUCTURE" => LaneType::SurfaceStreet,
            "LANE_BIKE_LANE" => LaneType::BikeLane,
            _ if t.starts_with("LANE") => LaneType::Unknown,
            _ => continue,
        };
        if !seen.insert(id.clone()) {
            bail!("key `{p}`: lane id appears twice");
        }
        let poly = key(f, "polyline", &p)?;
        let Py::Array(a) = poly else {
            bail!(
                "key `{p}polyline`: a {}, expected a numpy array",
                poly.type_name()
            );
        };
        let rows = a.shape.first().copied().unwrap_or(0);
        let xs = column(poly, &format!("{p}polyline"), rows, 0)?;
        let ys = column(poly, &format!("{p}polyline"), rows, 1)?;
        let mut points = Vec::with_capacity(rows);
        for (i, (&x, &y)) in xs.iter().zip(&ys).enumerate() {
            if !(x.is_finite() && y.is_finite()) {
                bail!("key `{p}polyline`: non-finite point [{x}, {y}] at row {i}");
            }
            points.push([x, y]);
        }
        let centerline = geometry::dedup(&points);
        if centerline.len() < 2 {
            continue;
        }
        let speed = match (
            f.get("speed_limit_mph").and_then(Py::as_f64),
            f.get("speed_limit_kmh").and_then(Py::as_f64),
        ) {
            (Some(mph), _) if mph.is_finite() && mph > 0.0 => Some(mph * MPH_TO_MPS),
            (_, Some(kmh)) if kmh.is_finite() && kmh > 0.0 => Some(kmh * KMH_TO_MPS),
            _ => None,
        };
        lanes.push(Lane {
            id,
            kind,
            left_boundary: boundary(f.get("left_boundaries"), rows, &bounds),
            right_boundary: boundary(f.get("right_boundaries"), rows, &bounds),
            successors: id_list(f.get("exit_lanes"), &format!("{p}exit_lanes"))?,
            predecessors: id_list(f.get("entry_lanes"), &format!("{p}entry_lanes"))?,
            speed_limit: speed,
            centerline,
        });
    }
    // Converters that keep no boundary lists (nuPlan, nuScenes): the nearest painted line or
    // edge on each side, found geometrically as for GPUDrive files.
    let has_lists = items.iter().any(|(_, f)| {
        ["left_boundaries", "right_boundaries"]
            .iter()
            .any(|k| f.get(k).and_then(Py::as_seq).is_some_and(|s| !s.is_empty()))
    });
    if !has_lists {
        let mut roads = Vec::new();
        for (_, f) in items {
            let t = match f.get("type").and_then(Py::as_str).and_then(line_type) {
                Some(Feature::Edge) => BoundaryType::RoadEdge,
                Some(Feature::Line(t)) => t,
                None => continue,
            };
            let Some(Py::Array(a)) = f.get("polyline") else {
                continue;
            };
            let (Some(v), &[rows, cols]) = (a.numbers(), &a.shape[..]) else {
                continue;
            };
            if cols < 2 {
                continue;
            }
            let pts: Vec<[f64; 2]> = (0..rows)
                .map(|i| [v[i * cols], v[i * cols + 1]])
                .filter(|p| p[0].is_finite() && p[1].is_finite())
                .collect();
            roads.push((pts, t));
        }
        super::gpudrive::assign_boundaries_from_lines(&mut lanes, roads.into_iter());
    }
    // Converters crop the map and we dropped degenerate lanes: keep links to lanes present.
    let present: HashSet<String> = lanes.iter().map(|l| l.id.clone()).collect();
    for l in &mut lanes {
        for links in [&mut l.successors, &mut l.predecessors] {
            let mut kept = HashSet::new();
            links.retain(|x| present.contains(x) && kept.insert(x.clone()));
        }
    }
    Ok(lanes)
}

/// One type per side, as for WOMD protobufs: the segment covering the middle vertex, else the
/// first; its own `boundary_type`, else the type of the feature it names.
fn boundary(
    segments: Option<&Py>,
    points: usize,
    features: &HashMap<String, Feature>,
) -> BoundaryType {
    let Some(segs) = segments.and_then(Py::as_seq) else {
        return BoundaryType::Unknown;
    };
    let index = |s: &Py, k: &str| -> Option<f64> {
        let v = s.get(k)?;
        v.as_f64()
            .or_else(|| v.as_str().and_then(|x| x.parse().ok()))
    };
    let mid = (points.saturating_sub(1) / 2) as f64;
    let covers = |s: &&Py| match (index(s, "lane_start_index"), index(s, "lane_end_index")) {
        (Some(a), Some(b)) => a.min(b) <= mid && mid <= a.max(b),
        _ => false,
    };
    let Some(seg) = segs.iter().find(covers).or(segs.first()) else {
        return BoundaryType::Unknown;
    };
    let feature = seg
        .get("boundary_feature_id")
        .and_then(|v| text(v, "").ok())
        .and_then(|id| features.get(&id).copied());
    let own = seg
        .get("boundary_type")
        .and_then(Py::as_str)
        .and_then(line_type);
    match (feature, own) {
        (Some(Feature::Edge), _) | (_, Some(Feature::Edge)) => BoundaryType::RoadEdge,
        (_, Some(Feature::Line(t))) if t != BoundaryType::Unknown => t,
        (Some(Feature::Line(t)), _) => t,
        _ => BoundaryType::Unknown,
    }
}
