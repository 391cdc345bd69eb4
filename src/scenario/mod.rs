//! The canonical scenario: one recorded scene in a global metric frame, whatever it was read from.
//!
//! Every importer (`json`, `gpudrive`, `womd`, `sumo`) produces [`Scenario`]s; everything after
//! (features, shards, training) sees only this type. Units: metres, radians (counter-clockwise from
//! +x), seconds, m/s. Per-frame arrays of a track all have `num_frames` entries; a frame whose
//! `valid` is false carries no information (its numbers are ignored, conventionally 0).
//!
//! The JSON form (`"format": "planmae-scenario/1"`) is this type serialised with serde; see the
//! README section "Scenario format" for the field-by-field reference.

pub mod av2;
pub mod bounds;
pub mod gpudrive;
pub mod inputs;
pub mod json;
pub mod lanegraph;
pub mod scenarionet;
pub mod sumo;
pub mod womd;

use std::path::Path;

use anyhow::{bail, Result};
use serde::{Deserialize, Serialize};

/// Input formats `planmae pack --format` accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// Our canonical scenario JSON (`planmae-scenario/1`), one scene per file.
    Json,
    /// WOMD scenes in the GPUDrive/Nocturne JSON layout, one scene per file.
    Gpudrive,
    /// Official WOMD `Scenario` protobufs in TFRecord files, many scenes per file.
    Womd,
    /// A SUMO simulation directory: `*.net.xml`, FCD output and routes.
    Sumo,
    /// ScenarioNet scene pickles (nuPlan, nuScenes, WOMD, Lyft, ... converted by ScenarioNet),
    /// or a database directory with `dataset_summary.pkl` / `dataset_mapping.pkl`.
    Scenarionet,
    /// Argoverse 2 motion-forecasting scenario directories (`scenario_<id>.parquet` and
    /// `log_map_archive_<id>.json`).
    Av2,
}

/// Which vehicles of a scene become the ego of a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum EgoPolicy {
    /// The logged self-driving car (`Scenario::ego`).
    #[default]
    Sdc,
    /// The last track (old GPUDrive files store the SDC last and have no index).
    Last,
    /// Every vehicle valid in all frames of the window: more training samples per scene.
    All,
    /// The focal track of an Argoverse 2 scenario (the track its forecasting task is about).
    Focal,
}

/// What importers need to know beyond the file itself.
#[derive(Debug, Clone)]
pub struct ImportOptions {
    pub ego: EgoPolicy,
    /// Frames one sample spans: T_h + 1 + T_f.
    pub window: usize,
    /// Frames between the starts of consecutive windows of a long scene.
    pub stride: usize,
    /// Seconds between frames the features assume.
    pub dt: f64,
}

/// One scene read from a file, or why it could not be read. A file holds one record (JSON) or
/// many (TFRecord, SUMO); a bad record is skipped and reported, the others still pack.
#[derive(Debug)]
pub struct Loaded {
    /// Which record of the file: "record 3", "ego veh12 t=40.0s", or "" for one-scene files.
    pub record: String,
    pub scenario: Result<Scenario>,
    /// What the importer did to the scene beyond reading it ("resampled 2 Hz -> 10 Hz"); the
    /// manifest counts each note.
    pub note: Option<String>,
}

/// Reads every scene of one input path in the given format.
/// The outer error is a file that cannot be read at all.
pub fn load(path: &Path, format: Format, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    if opts.ego == EgoPolicy::Focal && format != Format::Av2 {
        bail!("--ego focal: only av2 scenarios name a focal track ({format:?} input)");
    }
    match format {
        Format::Json => json::load(path, opts),
        Format::Gpudrive => gpudrive::load(path, opts),
        Format::Womd => womd::load(path, opts),
        Format::Sumo => sumo::load(path, opts),
        Format::Scenarionet => scenarionet::load(path, opts),
        Format::Av2 => av2::load(path, opts),
    }
}

/// Largest one-scene file (JSON, GPUDrive) read: the text and the parsed scene are held in
/// memory together (a 10^6-frame scene is ~60 MB), so a bigger file is refused, not read.
pub const MAX_SCENE_FILE_BYTES: u64 = 1 << 30;

/// Reads a one-scene file as text, refusing files over [`MAX_SCENE_FILE_BYTES`].
pub fn read_scene_file(path: &Path) -> Result<String> {
    use anyhow::Context;
    use std::io::Read;
    let f = std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let mut text = String::new();
    f.take(MAX_SCENE_FILE_BYTES + 1)
        .read_to_string(&mut text)
        .with_context(|| format!("reading {}", path.display()))?;
    if text.len() as u64 > MAX_SCENE_FILE_BYTES {
        bail!(
            "{}: larger than the {} MiB a one-scene file may have",
            path.display(),
            MAX_SCENE_FILE_BYTES >> 20
        );
    }
    Ok(text)
}

/// Expands the `--input` paths of a format into the files (or, for SUMO, directories) to read;
/// see [`inputs::discover`] for the walk and the inputs it refuses. Here a refused input is an
/// error (the pack lists them as skipped instead).
pub fn discover(inputs: &[std::path::PathBuf], format: Format) -> Result<Vec<std::path::PathBuf>> {
    let list: Vec<_> = inputs.iter().map(|p| (format, p.clone())).collect();
    let found = inputs::discover(&list, None);
    if let Some(r) = found.refused.first() {
        bail!("input {}: {}", r.path, r.reason);
    }
    Ok(found.units.into_iter().map(|(_, p)| p).collect())
}

/// Reads the scenes of one unit one at a time, handing each to `f` (false: stop reading), so a
/// file of many scenes (TFRecord, SUMO) never holds more than one. The error is a unit that
/// cannot be read at all (or stops being readable: the records before it were handed over).
pub fn load_each(
    path: &Path,
    format: Format,
    opts: &ImportOptions,
    mut f: impl FnMut(Loaded) -> Result<bool>,
) -> Result<()> {
    if opts.ego == EgoPolicy::Focal && format != Format::Av2 {
        bail!("--ego focal: only av2 scenarios name a focal track ({format:?} input)");
    }
    fn each(loaded: Vec<Loaded>, f: &mut impl FnMut(Loaded) -> Result<bool>) -> Result<()> {
        for l in loaded {
            if !f(l)? {
                break;
            }
        }
        Ok(())
    }
    match format {
        // One scene a unit: nothing to stream.
        Format::Json => each(json::load(path, opts)?, &mut f),
        Format::Gpudrive => each(gpudrive::load(path, opts)?, &mut f),
        Format::Scenarionet => each(scenarionet::load(path, opts)?, &mut f),
        Format::Av2 => each(av2::load(path, opts)?, &mut f),
        Format::Womd => womd::load_each(path, womd::open(path)?, opts, f),
        Format::Sumo => {
            #[derive(Debug)]
            struct Stop;
            impl std::fmt::Display for Stop {
                fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                    f.write_str("stopped")
                }
            }
            impl std::error::Error for Stop {}
            let r = sumo::load_each(
                path,
                opts,
                |l| {
                    if f(l)? {
                        Ok(())
                    } else {
                        Err(Stop.into())
                    }
                },
            );
            match r {
                Err(e) if e.is::<Stop>() => Ok(()),
                r => r,
            }
        }
    }
}

/// The format tag of the canonical JSON scenario; bump on any incompatible change.
pub const FORMAT_TAG: &str = "planmae-scenario/1";

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Always [`FORMAT_TAG`].
    pub format: String,
    /// Unique scene id; splits are made by it, so all windows of a scene land in one split.
    pub id: String,
    /// Seconds between frames (0.1 for every dataset the paper's numbers assume).
    pub dt: f64,
    pub tracks: Vec<Track>,
    /// Index into `tracks` of the logged ego vehicle (the self-driving car).
    pub ego: usize,
    /// Scenes with the same group always land in the same split (e.g. overlapping windows of
    /// one simulation); `None` means the scene is its own group.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    pub lanes: Vec<Lane>,
    /// Navigation route of the ego as an ordered list of lane ids, when the source knows it
    /// (SUMO does); otherwise it is derived from the ego's logged future (see `features::route`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub route: Option<Vec<String>>,
    /// Traffic-light states of the lanes a signal controls, one per frame; lanes not listed
    /// have no signal (or the source records none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub signals: Vec<LaneSignal>,
}

/// The signal a lane's vehicles see, frame by frame (`states` has `num_frames` entries).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LaneSignal {
    pub lane: String,
    pub states: Vec<SignalState>,
}

/// A traffic light's colour for one lane; the number is what the map feature carries.
/// Arrows and flashing lights fold into the colour (WOMD's nine states, SUMO's link states).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Hash, Default)]
#[serde(rename_all = "snake_case")]
pub enum SignalState {
    /// No signal known for this frame.
    #[default]
    Unknown,
    Go,
    Caution,
    Stop,
}

/// Lane signals gathered frame by frame for the lanes of a scene's map, one [`LaneSignal`] a
/// lane in the order first seen; a light on a lane the map lacks is dropped, a frame no light
/// covers stays `Unknown`.
pub struct SignalTable<'a> {
    known: std::collections::HashSet<&'a str>,
    frames: usize,
    out: Vec<LaneSignal>,
    index: std::collections::HashMap<String, usize>,
}

impl<'a> SignalTable<'a> {
    pub fn new(lanes: &'a [Lane], frames: usize) -> Self {
        SignalTable {
            known: lanes.iter().map(|l| l.id.as_str()).collect(),
            frames,
            out: Vec::new(),
            index: Default::default(),
        }
    }

    pub fn set(&mut self, lane: String, frame: usize, state: SignalState) {
        if !self.known.contains(lane.as_str()) {
            return;
        }
        let (out, frames) = (&mut self.out, self.frames);
        let i = *self.index.entry(lane.clone()).or_insert_with(|| {
            out.push(LaneSignal {
                lane,
                states: vec![SignalState::Unknown; frames],
            });
            out.len() - 1
        });
        let s = &mut self.out[i].states[frame];
        *s = s.combine(state);
    }

    pub fn finish(self) -> Vec<LaneSignal> {
        self.out
    }
}

impl SignalState {
    /// Two signals on one lane (several links or lights): the lane may go when any of its
    /// movements may; a known state beats an unknown one.
    pub fn combine(self, other: SignalState) -> SignalState {
        let rank = |s: SignalState| match s {
            SignalState::Unknown => 0,
            SignalState::Stop => 1,
            SignalState::Caution => 2,
            SignalState::Go => 3,
        };
        if rank(other) > rank(self) {
            other
        } else {
            self
        }
    }

    /// WOMD's `TrafficSignalLaneState` numbers: 0 unknown; 1, 4, 7 stop (arrow, plain,
    /// flashing); 2, 5, 8 caution; 3, 6 go.
    pub fn from_womd(code: i64) -> Option<SignalState> {
        Some(match code {
            0 => SignalState::Unknown,
            1 | 4 | 7 => SignalState::Stop,
            2 | 5 | 8 => SignalState::Caution,
            3 | 6 => SignalState::Go,
            _ => return None,
        })
    }

    /// A state's name as the converters write it, in any case: WOMD's (`stop`, `arrow_go`,
    /// `flashing_caution`, ... as GPUDrive has them), ScenarioNet's `LANE_STATE_*` and
    /// MetaDrive's `TRAFFIC_LIGHT_GREEN` / `_YELLOW` / `_RED` / `_UNKNOWN`.
    pub fn from_name(name: &str) -> Option<SignalState> {
        let n = name.to_ascii_lowercase();
        let n = n
            .strip_prefix("lane_state_")
            .or_else(|| n.strip_prefix("traffic_light_"))
            .unwrap_or(&n);
        let n = n
            .strip_prefix("arrow_")
            .or_else(|| n.strip_prefix("flashing_"))
            .unwrap_or(n);
        Some(match n {
            "unknown" => SignalState::Unknown,
            "go" | "green" => SignalState::Go,
            "caution" | "yellow" => SignalState::Caution,
            "stop" | "red" => SignalState::Stop,
            _ => return None,
        })
    }

    pub fn code(self) -> f32 {
        match self {
            SignalState::Unknown => 0.0,
            SignalState::Go => 1.0,
            SignalState::Caution => 2.0,
            SignalState::Stop => 3.0,
        }
    }
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Hash)]
#[serde(rename_all = "snake_case")]
pub enum AgentType {
    Vehicle,
    Pedestrian,
    Cyclist,
    Other,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Track {
    pub id: String,
    #[serde(rename = "type")]
    pub kind: AgentType,
    pub length: f64,
    pub width: f64,
    pub height: f64,
    pub valid: Vec<bool>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub heading: Vec<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
}

/// Lane categories; the number is what the map feature carries (`features` documents it).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Hash, Default)]
#[serde(rename_all = "snake_case")]
pub enum LaneType {
    #[default]
    Unknown,
    Freeway,
    SurfaceStreet,
    BikeLane,
}

impl LaneType {
    pub fn code(self) -> f32 {
        match self {
            LaneType::Unknown => 0.0,
            LaneType::Freeway => 1.0,
            LaneType::SurfaceStreet => 2.0,
            LaneType::BikeLane => 3.0,
        }
    }
}

/// What bounds a lane on one side; colour is folded in (WOMD's road-line types).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Hash, Default)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryType {
    /// No information, or another lane with no painted line.
    #[default]
    Unknown,
    BrokenWhite,
    SolidWhite,
    DoubleWhite,
    BrokenYellow,
    SolidYellow,
    DoubleYellow,
    /// Curb or road edge: leaving the road.
    RoadEdge,
}

impl BoundaryType {
    pub fn code(self) -> f32 {
        match self {
            BoundaryType::Unknown => 0.0,
            BoundaryType::BrokenWhite => 1.0,
            BoundaryType::SolidWhite => 2.0,
            BoundaryType::DoubleWhite => 3.0,
            BoundaryType::BrokenYellow => 4.0,
            BoundaryType::SolidYellow => 5.0,
            BoundaryType::DoubleYellow => 6.0,
            BoundaryType::RoadEdge => 7.0,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Lane {
    pub id: String,
    /// Centerline in driving direction, at least two points.
    #[serde(deserialize_with = "points_2d")]
    pub centerline: Vec<[f64; 2]>,
    #[serde(rename = "type", default)]
    pub kind: LaneType,
    #[serde(default)]
    pub left_boundary: BoundaryType,
    #[serde(default)]
    pub right_boundary: BoundaryType,
    /// Lanes this one leads into; empty when unknown (importers may rebuild them, see `lanegraph`).
    #[serde(default)]
    pub successors: Vec<String>,
    #[serde(default)]
    pub predecessors: Vec<String>,
    /// m/s, when the source knows it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_limit: Option<f64>,
}

impl Scenario {
    pub fn group_key(&self) -> &str {
        self.group.as_deref().unwrap_or(&self.id)
    }

    pub fn num_frames(&self) -> usize {
        self.tracks.get(self.ego).map_or(0, |t| t.valid.len())
    }

    /// Checks the invariants every consumer relies on. Errors name the track/lane and the field;
    /// callers add the file and record.
    pub fn validate(&self) -> Result<()> {
        if self.format != FORMAT_TAG {
            bail!(
                "field `format`: expected \"{FORMAT_TAG}\", found \"{}\"",
                self.format
            );
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            bail!(
                "field `dt`: must be a positive number of seconds, found {}",
                self.dt
            );
        }
        if self.tracks.is_empty() {
            bail!("field `tracks`: empty, so there is no ego vehicle");
        }
        if self.ego >= self.tracks.len() {
            bail!(
                "field `ego`: index {} but only {} tracks (missing ego)",
                self.ego,
                self.tracks.len()
            );
        }
        let n = self.num_frames();
        for (i, t) in self.tracks.iter().enumerate() {
            let who = || format!("track {i} (id {})", t.id);
            for (name, len) in [
                ("x", t.x.len()),
                ("y", t.y.len()),
                ("heading", t.heading.len()),
                ("vx", t.vx.len()),
                ("vy", t.vy.len()),
                ("valid", t.valid.len()),
            ] {
                if len != n {
                    bail!(
                        "{}: field `{name}` has {len} frames, the ego has {n}",
                        who()
                    );
                }
            }
            for (name, v) in [
                ("length", t.length),
                ("width", t.width),
                ("height", t.height),
            ] {
                if !v.is_finite() || v < 0.0 {
                    bail!("{}: field `{name}` = {v} is not a finite size", who());
                }
            }
            for f in 0..n {
                if !t.valid[f] {
                    continue;
                }
                for (name, v) in [
                    ("x", t.x[f]),
                    ("y", t.y[f]),
                    ("heading", t.heading[f]),
                    ("vx", t.vx[f]),
                    ("vy", t.vy[f]),
                ] {
                    if !v.is_finite() {
                        bail!("{}: field `{name}` is {v} at frame {f}", who());
                    }
                }
            }
        }
        for (i, l) in self.lanes.iter().enumerate() {
            if l.centerline.len() < 2 {
                bail!(
                    "lane {i} (id {}): field `centerline` has {} points, needs 2",
                    l.id,
                    l.centerline.len()
                );
            }
            if let Some(p) = l
                .centerline
                .iter()
                .find(|p| !(p[0].is_finite() && p[1].is_finite()))
            {
                bail!(
                    "lane {i} (id {}): field `centerline` has a non-finite point {p:?}",
                    l.id
                );
            }
        }
        let lane_ids: std::collections::HashSet<&str> =
            self.lanes.iter().map(|l| l.id.as_str()).collect();
        for (i, sig) in self.signals.iter().enumerate() {
            if sig.states.len() != n {
                bail!(
                    "signal {i} (lane {}): field `states` has {} frames, the ego has {n}",
                    sig.lane,
                    sig.states.len()
                );
            }
            if !lane_ids.contains(sig.lane.as_str()) {
                bail!(
                    "signal {i}: field `lane` = {:?} names no lane of the scene",
                    sig.lane
                );
            }
        }
        bounds::check(self)
    }
}

/// Checks that a source's frame interval is the one the features assume.
pub fn check_dt(dt: f64, expected: f64) -> Result<()> {
    if (dt - expected).abs() > 1e-3 {
        bail!("field `dt`: {dt} s between frames, the config expects {expected} s (resample the source first)");
    }
    Ok(())
}

/// `[[x, y], ...]`, with an error that says which point has the wrong number of coordinates
/// (serde's own for `[f64; 2]` reads a third coordinate as "trailing characters").
fn points_2d<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<[f64; 2]>, D::Error> {
    use serde::de::{Error, SeqAccess, Visitor};
    struct Points;
    impl<'de> Visitor<'de> for Points {
        type Value = Vec<[f64; 2]>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("an array of [x, y] points")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut out = Vec::new();
            while let Some(p) = seq.next_element::<Vec<f64>>()? {
                if p.len() != 2 {
                    return Err(A::Error::custom(format!(
                        "point {} has {} coordinates {p:?}, expected [x, y]",
                        out.len(),
                        p.len()
                    )));
                }
                out.push([p[0], p[1]]);
            }
            Ok(out)
        }
    }
    d.deserialize_seq(Points)
}
