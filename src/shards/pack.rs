//! The pack driver (`planmae pack`): input scenes -> features -> shards + manifest, in parallel,
//! deterministically.
//!
//! Files are read by worker threads and their samples written in input order
//! (`shards::pipeline`), so the same inputs always give byte-identical shards whatever the
//! thread count, and memory stays bounded per worker (`features::stream`). A bad input, scene
//! or window is skipped and recorded in the manifest's `skipped`; `--strict` turns the first
//! one into a failure.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};

use crate::config::Config;
use crate::data::batch::sample_shapes;
use crate::features::stream::{process_file, Event};
use crate::scenario::{self, EgoPolicy, Format};
use crate::shards::{self, dtype_of, Manifest, ShardWriter, Skipped, SplitInfo, MANIFEST_FORMAT};
use crate::util::{stable_hash, Rng};

/// Events (samples, skips) a worker may have ready before the writer takes them; with the
/// scenes and samples of one chunk (`features::stream::chunk_len`) this bounds what a worker
/// holds beyond its parsed scene.
pub const EVENTS_IN_FLIGHT: usize = 16;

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

/// Where the events of the files go, in input order: samples to the shard writer of their
/// split, skips to the list, scene counts to the summary.
struct Sink<'a> {
    cfg: &'a Config,
    opts: &'a PackOptions,
    writers: &'a mut BTreeMap<&'static str, ShardWriter>,
    summary: &'a mut PackSummary,
    skipped: &'a mut Vec<Skipped>,
    /// Scene id -> where it was first packed; a repeat is skipped and its samples dropped.
    ids: HashMap<String, String>,
    dropping: bool,
}

impl Sink<'_> {
    /// Takes one event of `file`; false once `--limit` scenes are packed.
    fn take(&mut self, file: &str, ev: Event) -> Result<bool> {
        let strict = |what: &str, record: &str, reason: &str| -> Result<()> {
            let rec = if record.is_empty() {
                String::new()
            } else {
                format!(", {record}")
            };
            bail!("{file}{rec}: {reason} (--strict stops at the first bad {what})")
        };
        match ev {
            Event::Scene {
                record,
                id,
                links_added,
                lanes,
                lanes_with_successor,
                note,
            } => {
                if self.opts.limit > 0 && self.summary.scenes >= self.opts.limit {
                    return Ok(false);
                }
                if let Some(first) = self.ids.get(&id) {
                    self.dropping = true;
                    let reason = format!("scene id {id:?} repeats the scene of {first}");
                    if self.opts.strict {
                        strict("scene", &record, &reason)?;
                    }
                    self.skip(file, record, reason);
                    return Ok(true);
                }
                self.dropping = false;
                let here = if record.is_empty() {
                    file.to_string()
                } else {
                    format!("{file} {record}")
                };
                self.ids.insert(id, here);
                let s = &mut *self.summary;
                s.scenes += 1;
                s.lane_links_added += links_added;
                s.lanes += lanes;
                s.lanes_with_successor += lanes_with_successor;
                if let Some(n) = note {
                    *s.notes.entry(n).or_default() += 1;
                }
            }
            Event::Skipped { .. } | Event::Sample(_) if self.dropping => {}
            Event::Skipped { record, reason } => {
                if self.opts.strict {
                    strict("scene", &record, &reason)?;
                }
                self.skip(file, record, reason);
            }
            Event::Sample(s) => {
                *self
                    .summary
                    .route_sources
                    .entry(s.meta.route_source.clone())
                    .or_default() += 1;
                let split = split_of(&s.meta.group, self.cfg);
                self.writers.get_mut(split).unwrap().push(*s)?;
                self.summary.samples += 1;
            }
        }
        Ok(true)
    }

    fn skip(&mut self, file: &str, record: String, reason: String) {
        self.skipped.push(Skipped {
            file: file.to_string(),
            record,
            reason,
        });
    }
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
    if opts.out.exists() && !opts.out.is_dir() {
        bail!(
            "--out {}: exists and is not a directory (give a directory to pack into)",
            opts.out.display()
        );
    }
    // Unreadable inputs (missing, dangling links, FIFOs, duplicates) are skipped and listed.
    let found = scenario::inputs::discover(&opts.inputs, Some(&opts.out));
    let files = found.units;
    let mut skipped: Vec<Skipped> = found
        .refused
        .into_iter()
        .map(|r| Skipped {
            file: r.path,
            record: String::new(),
            reason: r.reason,
        })
        .collect();
    if let (true, Some(s)) = (opts.strict, skipped.first()) {
        bail!(
            "{}: {} (--strict stops at the first bad input)",
            s.file,
            s.reason
        );
    }
    if files.is_empty() {
        let first = skipped
            .first()
            .map(|s| format!("{}: {}", s.file, s.reason))
            .unwrap_or_default();
        bail!(
            "no inputs to pack ({} skipped; first: {first})",
            skipped.len()
        );
    }
    clear_output(&opts.out)?;
    let input_bytes: u64 = files
        .iter()
        .map(|(_, f)| scenario::inputs::unit_bytes(f))
        .sum();
    let mut writers: BTreeMap<&'static str, ShardWriter> = ["train", "val", "test"]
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
    let mut sink = Sink {
        cfg,
        opts,
        writers: &mut writers,
        summary: &mut summary,
        skipped: &mut skipped,
        ids: HashMap::new(),
        dropping: false,
    };
    let mut last_file = usize::MAX;
    shards::pipeline::ordered(
        &files,
        rayon::current_num_threads(),
        EVENTS_IN_FLIGHT,
        |(fmt, f), emit| process_file(f, *fmt, cfg, opts.ego, emit),
        |k, ev| {
            if k != last_file {
                if last_file != usize::MAX {
                    bar.inc(1);
                }
                last_file = k;
            }
            let go = sink.take(&files[k].1.display().to_string(), ev)?;
            bar.set_message(format!(
                "{} samples, {} skipped",
                sink.summary.samples,
                sink.skipped.len()
            ));
            Ok(go)
        },
    )?;
    if last_file != usize::MAX {
        bar.inc(1);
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
