//! The pack driver (`planmae pack`): input scenes -> features -> shards + manifest, in parallel,
//! deterministically.
//!
//! Files are processed in order-preserving parallel chunks (rayon), so the same inputs always
//! give byte-identical shards whatever the thread count. A bad scene is skipped and recorded in
//! the manifest's `skipped`; `--strict` turns the first one into a failure.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use rayon::prelude::*;

use crate::config::Config;
use crate::data::batch::sample_shapes;
use crate::features::extract::{egos_for_window, extract, Sample};
use crate::scenario::lanegraph::{connect_lanes, LaneGraph};
use crate::scenario::{self, EgoPolicy, Format, ImportOptions};
use crate::shards::{dtype_of, Manifest, ShardWriter, Skipped, SplitInfo, MANIFEST_FORMAT};
use crate::util::{stable_hash, Rng};

#[derive(Debug, Clone)]
pub struct PackOptions {
    /// Input paths with their formats; one pack may mix formats (SUMO with WOMD scenes, say).
    pub inputs: Vec<(Format, PathBuf)>,
    pub out: PathBuf,
    pub ego: EgoPolicy,
    pub strict: bool,
    /// Stop after this many scenes (0 = all); handy for a quick look at a big dataset.
    pub limit: usize,
    pub progress: bool,
}

#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct PackSummary {
    pub files: usize,
    pub scenes: usize,
    pub samples: usize,
    pub skipped: usize,
    pub seconds: f64,
    pub input_bytes: u64,
    pub output_bytes: u64,
    pub route_sources: BTreeMap<String, usize>,
    /// Links `pack` added itself (for inputs without any connectivity).
    pub lane_links_added: usize,
    pub lanes: usize,
    pub lanes_with_successor: usize,
    /// What importers did to scenes beyond reading them, e.g. "resampled 2 Hz -> 10 Hz ..."
    /// (ScenarioNet scenes at another frame rate), with how many scenes each.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub notes: BTreeMap<String, usize>,
}

/// Which split a scene group belongs to: `pack.split_groups` when it names the group, else a
/// stable hash of the group against the `pack.split` fractions, so adding scenes never moves
/// existing ones between splits. (FNV-1a alone barely changes its top bits for names differing
/// in a last character, so it is mixed through SplitMix64 first.)
pub fn split_of(group: &str, cfg: &Config) -> &'static str {
    if let Some(s) = cfg.pack.split_groups.get(group) {
        return match s.as_str() {
            "val" => "val",
            "test" => "test",
            _ => "train",
        };
    }
    let u = Rng::new(stable_hash(group)).uniform();
    let s = &cfg.pack.split;
    if u < s.train {
        "train"
    } else if u < s.train + s.val {
        "val"
    } else {
        "test"
    }
}

struct FileResult {
    samples: Vec<Sample>,
    skipped: Vec<Skipped>,
    scenes: usize,
    links_added: usize,
    lanes: usize,
    lanes_with_successor: usize,
    notes: Vec<String>,
}

fn process_file(
    path: &Path,
    format: Format,
    cfg: &Config,
    opts: &PackOptions,
    iopts: &ImportOptions,
) -> FileResult {
    let file = path.display().to_string();
    let mut out = FileResult {
        samples: Vec::new(),
        skipped: Vec::new(),
        scenes: 0,
        links_added: 0,
        lanes: 0,
        lanes_with_successor: 0,
        notes: Vec::new(),
    };
    let loaded = match scenario::load(path, format, iopts) {
        Ok(l) => l,
        Err(e) => {
            out.skipped.push(Skipped {
                file,
                record: String::new(),
                reason: format!("{e:#}"),
            });
            return out;
        }
    };
    let window = cfg.window();
    let per_record: Vec<_> = loaded
        .into_par_iter()
        .map(|l| {
            let note = l.note;
            let mut scn = match l.scenario {
                Ok(s) => s,
                Err(e) => {
                    return (
                        Vec::new(),
                        vec![(l.record, format!("{e:#}"))],
                        0,
                        [0; 3],
                        None,
                    )
                }
            };
            let n = scn.num_frames();
            if n < window {
                let why = format!(
                    "too few frames: {n}, a sample needs {window} (T_h + 1 + T_f = {} + 1 + {})",
                    cfg.data.history, cfg.data.future
                );
                return (Vec::new(), vec![(l.record, why)], 1, [0; 3], None);
            }
            let links = if scn.lanes.iter().all(|x| x.successors.is_empty()) {
                connect_lanes(&mut scn.lanes, 1.5, 45.0)
            } else {
                0
            };
            let graph = LaneGraph::new(&scn.lanes);
            let mut samples = Vec::new();
            let mut errs = Vec::new();
            let mut start = 0;
            while start + window <= n {
                for ego in egos_for_window(&scn, opts.ego, start, window) {
                    match extract(&scn, &graph, ego, start, &cfg.data) {
                        Ok(s) => samples.push(s),
                        Err(e) => {
                            let rec = if l.record.is_empty() {
                                String::new()
                            } else {
                                format!("{}, ", l.record)
                            };
                            errs.push((
                                format!("{rec}ego {} window at frame {start}", scn.tracks[ego].id),
                                format!("{e:#}"),
                            ));
                        }
                    }
                }
                start += cfg.pack.stride;
            }
            let linked = scn
                .lanes
                .iter()
                .filter(|x| !x.successors.is_empty())
                .count();
            (samples, errs, 1, [links, scn.lanes.len(), linked], note)
        })
        .collect();
    for (samples, errs, scenes, links, note) in per_record {
        out.notes.extend(note);
        out.samples.extend(samples);
        out.scenes += scenes;
        out.links_added += links[0];
        out.lanes += links[1];
        out.lanes_with_successor += links[2];
        out.skipped
            .extend(errs.into_iter().map(|(record, reason)| Skipped {
                file: file.clone(),
                record,
                reason,
            }));
    }
    out
}

/// Parses `--input` values: `FORMAT:PATH` names its own format (`sumo:sims/`,
/// `womd:training.tfrecord-00000`), a bare path takes `default` (`--format`).
pub fn parse_inputs(raw: &[String], default: Option<Format>) -> Result<Vec<(Format, PathBuf)>> {
    use clap::ValueEnum;
    raw.iter()
        .map(|r| {
            if let Some((prefix, rest)) = r.split_once(':') {
                if let Ok(f) = Format::from_str(prefix, true) {
                    return Ok((f, PathBuf::from(rest)));
                }
            }
            match default {
                Some(f) => Ok((f, PathBuf::from(r))),
                None => bail!("--input {r}: no format; give --format or write it as FORMAT:PATH (json, gpudrive, womd, sumo, scenarionet, av2)"),
            }
        })
        .collect()
}

pub fn run(cfg: &Config, opts: &PackOptions) -> Result<(Manifest, PackSummary)> {
    let t0 = Instant::now();
    let files = discover_inputs(&opts.inputs)?;
    clear_output(&opts.out)?;
    let iopts = ImportOptions {
        ego: opts.ego,
        window: cfg.window(),
        stride: cfg.pack.stride,
        dt: cfg.data.dt,
    };
    let input_bytes: u64 = files.iter().map(|(_, f)| dir_or_file_size(f)).sum();
    let mut writers: BTreeMap<&str, ShardWriter> = ["train", "val", "test"]
        .iter()
        .map(|s| {
            (
                *s,
                ShardWriter::new(&opts.out, s, cfg.pack.shard_size, &cfg.data),
            )
        })
        .collect();
    let bar = crate::progress::bar(files.len() as u64, "packing", "files", opts.progress);
    let mut summary = PackSummary {
        files: files.len(),
        input_bytes,
        ..Default::default()
    };
    let mut skipped = Vec::new();
    let chunk = (rayon::current_num_threads() * 2).max(1);
    'outer: for group in files.chunks(chunk) {
        let results: Vec<FileResult> = group
            .par_iter()
            .map(|(fmt, f)| process_file(f, *fmt, cfg, opts, &iopts))
            .collect();
        for r in results {
            if opts.strict {
                if let Some(s) = r.skipped.first() {
                    let rec = if s.record.is_empty() {
                        String::new()
                    } else {
                        format!(", {}", s.record)
                    };
                    bail!(
                        "{}{rec}: {} (--strict stops at the first bad scene)",
                        s.file,
                        s.reason
                    );
                }
            }
            summary.scenes += r.scenes;
            summary.lane_links_added += r.links_added;
            summary.lanes += r.lanes;
            summary.lanes_with_successor += r.lanes_with_successor;
            for n in r.notes {
                *summary.notes.entry(n).or_default() += 1;
            }
            skipped.extend(r.skipped);
            for s in r.samples {
                *summary
                    .route_sources
                    .entry(s.meta.route_source.clone())
                    .or_default() += 1;
                let split = split_of(&s.meta.group, cfg);
                writers.get_mut(split).unwrap().push(s)?;
                summary.samples += 1;
            }
            bar.inc(1);
            bar.set_message(format!(
                "{} samples, {} skipped",
                summary.samples,
                skipped.len()
            ));
            if opts.limit > 0 && summary.scenes >= opts.limit {
                break 'outer;
            }
        }
    }
    bar.finish_and_clear();
    let mut splits = BTreeMap::new();
    for (name, w) in writers {
        splits.insert(name.to_string(), w.finish()?);
    }
    summary.skipped = skipped.len();
    summary.seconds = t0.elapsed().as_secs_f64();
    summary.output_bytes = splits
        .values()
        .flat_map(|s| s.shards.iter())
        .map(|s| s.bytes)
        .sum();
    if summary.samples == 0 {
        let first = skipped
            .first()
            .map(|s| format!("{} {}: {}", s.file, s.record, s.reason))
            .unwrap_or_default();
        bail!(
            "nothing could be packed from {} files ({} skipped; first: {first})",
            files.len(),
            skipped.len()
        );
    }
    let manifest = manifest(cfg, opts, &summary, splits, skipped);
    cfg.save(&opts.out.join("config.json"))?;
    crate::util::write_json(&opts.out.join("manifest.json"), &manifest)?;
    Ok((manifest, summary))
}

/// Every input file, with its format; an input with none is an error.
fn discover_inputs(inputs: &[(Format, PathBuf)]) -> Result<Vec<(Format, PathBuf)>> {
    let mut files: Vec<(Format, PathBuf)> = Vec::new();
    for (format, path) in inputs {
        let found = scenario::discover(std::slice::from_ref(path), *format)?;
        if found.is_empty() {
            bail!("no {format:?} inputs found under {}", path.display());
        }
        files.extend(found.into_iter().map(|f| (*format, f)));
    }
    Ok(files)
}

/// Creates `out`; a previous pack's shards would mix with ours, so removes the files this tool
/// writes (only those).
fn clear_output(out: &Path) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    for e in std::fs::read_dir(out)?.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        if name.ends_with(".safetensors") || name == "manifest.json" {
            std::fs::remove_file(e.path())?;
        }
    }
    Ok(())
}

/// The manifest of a finished pack.
fn manifest(
    cfg: &Config,
    opts: &PackOptions,
    summary: &PackSummary,
    splits: BTreeMap<String, SplitInfo>,
    skipped: Vec<Skipped>,
) -> Manifest {
    let shapes = sample_shapes(&cfg.data);
    Manifest {
        format: MANIFEST_FORMAT.to_string(),
        created_by: format!("planmae {}", env!("CARGO_PKG_VERSION")),
        num_samples: summary.samples,
        shapes: shapes
            .iter()
            .map(|(n, s)| (n.to_string(), s.clone()))
            .collect(),
        dtypes: shapes
            .iter()
            .map(|(n, _)| (n.to_string(), dtype_of(n).to_string()))
            .collect(),
        splits,
        skipped,
        data: cfg.data.clone(),
        provenance: serde_json::json!({
            "inputs": opts.inputs.iter().map(|(f, p)| serde_json::json!({"format": f, "path": p})).collect::<Vec<_>>(),
            "ego": opts.ego,
            "stride": cfg.pack.stride,
            "shard_size": cfg.pack.shard_size,
            "split": cfg.pack.split,
            "summary": summary,
        }),
    }
}

fn dir_or_file_size(p: &Path) -> u64 {
    if p.is_dir() {
        std::fs::read_dir(p)
            .map(|d| d.flatten().map(|e| dir_or_file_size(&e.path())).sum())
            .unwrap_or(0)
    } else {
        p.metadata().map(|m| m.len()).unwrap_or(0)
    }
}
