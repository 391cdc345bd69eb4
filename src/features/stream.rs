//! The samples of one input file, streamed: scenes are read one at a time
//! ([`scenario::load_each`]) and their windows extracted in small parallel chunks, each result
//! handed on as soon as its chunk is done. What a file holds at once is therefore one chunk of
//! scenes ([`chunk_len`]) and one chunk of samples ([`SAMPLES_PER_CHUNK`]), however many frames
//! or scenes it has.

use std::path::Path;

use rayon::prelude::*;

use super::extract::{egos_for_window, extract, Sample};
use crate::config::Config;
use crate::scenario::lanegraph::{connect_lanes, LaneGraph};
use crate::scenario::{self, EgoPolicy, Format, ImportOptions, Loaded, Scenario};

/// What reading one file produces, in order.
#[derive(Debug)]
pub enum Event {
    /// A scene that was read (before its samples): its id, and lane statistics.
    Scene {
        record: String,
        id: String,
        links_added: usize,
        lanes: usize,
        lanes_with_successor: usize,
        /// What the importer did to the scene beyond reading it (`Loaded::note`).
        note: Option<String>,
    },
    Sample(Box<Sample>),
    /// A scene, window or the whole file that could not be used.
    Skipped {
        record: String,
        reason: String,
    },
}

/// Scenes read and prepared together: two a thread, so every thread has work.
pub fn chunk_len() -> usize {
    2 * rayon::current_num_threads().max(1)
}

/// Windows extracted together (in parallel) before their samples are handed on: large enough
/// that waking the threads is cheap next to the work, small enough to bound memory (64 samples
/// of the paper's geometry are ~17 MB).
pub const SAMPLES_PER_CHUNK: usize = 64;

enum Prepared {
    Bad(String, String),
    /// Read, but too short for one window (counted as a scene, skipped).
    Short(String, String, String),
    Ok(
        String,
        Box<(Scenario, LaneGraph)>,
        [usize; 3],
        Option<String>,
    ),
}

fn prepare(l: Loaded, cfg: &Config) -> Prepared {
    let note = l.note;
    let mut scn = match l.scenario {
        Ok(s) => s,
        Err(e) => return Prepared::Bad(l.record, format!("{e:#}")),
    };
    let (n, window) = (scn.num_frames(), cfg.window());
    if n < window {
        let why = format!(
            "too few frames: {n}, a sample needs {window} (T_h + 1 + T_f = {} + 1 + {})",
            cfg.data.history, cfg.data.future
        );
        return Prepared::Short(l.record, scn.id, why);
    }
    let links = if scn.lanes.iter().all(|x| x.successors.is_empty()) {
        connect_lanes(&mut scn.lanes, 1.5, 45.0)
    } else {
        0
    };
    let graph = LaneGraph::new(&scn.lanes);
    let linked = scn
        .lanes
        .iter()
        .filter(|x| !x.successors.is_empty())
        .count();
    let stats = [links, scn.lanes.len(), linked];
    Prepared::Ok(l.record, Box::new((scn, graph)), stats, note)
}

/// Processes a chunk of scenes; false once `emit` refused an event.
fn flush(
    loaded: &mut Vec<Loaded>,
    cfg: &Config,
    ego: EgoPolicy,
    emit: &mut dyn FnMut(Event) -> bool,
) -> bool {
    let prepared: Vec<Prepared> = std::mem::take(loaded)
        .into_par_iter()
        .map(|l| prepare(l, cfg))
        .collect();
    let window = cfg.window();
    let chunk = SAMPLES_PER_CHUNK.max(chunk_len());
    for p in prepared {
        let (record, scn, graph) = match p {
            Prepared::Bad(record, reason) => {
                if !emit(Event::Skipped { record, reason }) {
                    return false;
                }
                continue;
            }
            Prepared::Short(record, id, reason) => {
                // Counted as a scene, but not what was done to it (as before streaming).
                let scene = Event::Scene {
                    record: record.clone(),
                    id,
                    links_added: 0,
                    lanes: 0,
                    lanes_with_successor: 0,
                    note: None,
                };
                if !emit(scene) || !emit(Event::Skipped { record, reason }) {
                    return false;
                }
                continue;
            }
            Prepared::Ok(record, sg, s, note) => {
                let (scn, graph) = *sg;
                let scene = Event::Scene {
                    record: record.clone(),
                    id: scn.id.clone(),
                    links_added: s[0],
                    lanes: s[1],
                    lanes_with_successor: s[2],
                    note,
                };
                if !emit(scene) {
                    return false;
                }
                (record, scn, graph)
            }
        };
        let n = scn.num_frames();
        let starts = (0..)
            .map(|k| k * cfg.pack.stride)
            .take_while(|s| s + window <= n);
        let mut jobs = starts.flat_map(|start| {
            egos_for_window(&scn, ego, start, window)
                .into_iter()
                .map(move |e| (start, e))
        });
        loop {
            let batch: Vec<(usize, usize)> = jobs.by_ref().take(chunk).collect();
            if batch.is_empty() {
                break;
            }
            let results: Vec<_> = batch
                .par_iter()
                .map(|&(start, e)| (start, e, extract(&scn, &graph, e, start, &cfg.data)))
                .collect();
            for (start, e, r) in results {
                let ev = match r {
                    Ok(s) => Event::Sample(Box::new(s)),
                    Err(err) => {
                        let rec = if record.is_empty() {
                            String::new()
                        } else {
                            format!("{record}, ")
                        };
                        Event::Skipped {
                            record: format!(
                                "{rec}ego {} window at frame {start}",
                                scn.tracks[e].id
                            ),
                            reason: format!("{err:#}"),
                        }
                    }
                };
                if !emit(ev) {
                    return false;
                }
            }
        }
    }
    true
}

/// Reads one input unit and emits its scenes, samples and skips in order. A unit that yields
/// nothing at all (no scene, no error) is reported as skipped rather than passed over.
pub fn process_file(
    path: &Path,
    format: Format,
    cfg: &Config,
    ego: EgoPolicy,
    emit: &mut dyn FnMut(Event) -> bool,
) {
    let iopts = ImportOptions {
        ego,
        window: cfg.window(),
        stride: cfg.pack.stride,
        dt: cfg.data.dt,
    };
    let chunk = chunk_len();
    let mut pending: Vec<Loaded> = Vec::new();
    let mut go = true;
    let mut records = 0usize;
    let res = scenario::load_each(path, format, &iopts, |l| {
        records += 1;
        pending.push(l);
        if pending.len() >= chunk {
            go = flush(&mut pending, cfg, ego, emit);
        }
        Ok(go)
    });
    if go && !pending.is_empty() {
        go = flush(&mut pending, cfg, ego, emit);
    }
    if !go {
        return;
    }
    match res {
        Err(e) => {
            emit(Event::Skipped {
                record: String::new(),
                reason: format!("{e:#}"),
            });
        }
        Ok(()) if records == 0 => {
            emit(Event::Skipped {
                record: String::new(),
                reason: "no scene in this input".into(),
            });
        }
        Ok(()) => {}
    }
}
