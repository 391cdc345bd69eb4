//! The `--input` paths of a pack -> the files (or SUMO simulation directories) to read, and the
//! inputs that cannot be read at all, each with the reason: a missing path, a dangling symbolic
//! link, a FIFO or other special file, the same file given twice. Those are listed as skipped
//! by the caller; they never stop the other inputs from packing.
//!
//! Directories are searched one level deep. A symbolic link is followed unless it points at a
//! directory the walk is already inside (`a -> .`), so a directory with self-links is listed in
//! one pass of its entries, never recursively. Special files are recognised from their metadata
//! and never opened (opening a FIFO would block).

use std::collections::HashMap;
use std::fs::FileType;
use std::path::{Path, PathBuf};

use super::{av2, scenarionet, sumo, Format};

/// An input that could not become a unit: what (the path as given) and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Refused {
    pub path: String,
    pub reason: String,
}

/// What the walk found.
#[derive(Debug, Default)]
pub struct Discovered {
    /// Files (SUMO, AV2: scenario directories) to read, in order: inputs as given, entries of a
    /// directory sorted by name.
    pub units: Vec<(Format, PathBuf)>,
    pub refused: Vec<Refused>,
}

fn kind_name(t: &FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if t.is_fifo() {
        "a FIFO (named pipe)"
    } else if t.is_socket() {
        "a socket"
    } else if t.is_block_device() || t.is_char_device() {
        "a device"
    } else {
        "not a regular file or directory"
    }
}

/// Does `name` look like an input of `format` inside a directory?
fn wanted_name(format: Format, name: &str) -> bool {
    match format {
        Format::Json | Format::Gpudrive => name.ends_with(".json"),
        Format::Womd => name.contains("tfrecord"),
        // Directories (SUMO simulations, AV2 scenarios) or a database's own listing.
        Format::Sumo | Format::Av2 | Format::Scenarionet => false,
    }
}

/// A directory that is one unit of its format (a SUMO simulation, an AV2 scenario).
fn is_unit_dir(format: Format, p: &Path) -> bool {
    match format {
        Format::Sumo => sumo::looks_like_simulation(p),
        Format::Av2 => av2::is_scenario_dir(p),
        _ => false,
    }
}

/// Files a pack writes into its `--out` directory; never read back as scenes.
const PACK_OUTPUTS: [&str; 2] = ["config.json", "manifest.json"];

struct Walk<'a> {
    out: Option<PathBuf>,
    seen: HashMap<PathBuf, String>,
    found: &'a mut Discovered,
}

impl Walk<'_> {
    fn refuse(&mut self, p: &Path, reason: impl Into<String>) {
        self.found.refused.push(Refused {
            path: p.display().to_string(),
            reason: reason.into(),
        });
    }

    /// Adds a unit unless its canonical path was added already.
    fn add(&mut self, format: Format, p: &Path) {
        let canon = p.canonicalize().unwrap_or_else(|_| p.to_path_buf());
        if let Some(first) = self.seen.get(&canon) {
            let first = first.clone();
            self.refuse(p, format!("the same input as {first} (given twice)"));
            return;
        }
        self.seen.insert(canon, p.display().to_string());
        self.found.units.push((format, p.to_path_buf()));
    }

    fn input(&mut self, format: Format, p: &Path) {
        let link = match p.symlink_metadata() {
            Ok(m) => m,
            Err(e) => return self.refuse(p, format!("cannot read the input: {e}")),
        };
        let meta = match p.metadata() {
            Ok(m) => m,
            Err(e) if link.file_type().is_symlink() => {
                let to = std::fs::read_link(p).unwrap_or_default();
                return self.refuse(
                    p,
                    format!("dangling symbolic link to {} ({e})", to.display()),
                );
            }
            Err(e) => return self.refuse(p, format!("cannot read the input: {e}")),
        };
        let t = meta.file_type();
        if t.is_file() {
            if format == Format::Sumo {
                return self.refuse(
                    p,
                    "a SUMO input is a simulation directory (net, routes, FCD), not a file",
                );
            }
            return self.add(format, p);
        }
        if !t.is_dir() {
            return self.refuse(p, kind_name(&t));
        }
        if is_unit_dir(format, p) {
            return self.add(format, p);
        }
        if format == Format::Scenarionet {
            // A database lists its scene files; else the pickles here and one level below.
            return match scenarionet::discover_dir(p) {
                Ok(found) if found.is_empty() => {
                    self.refuse(p, "no ScenarioNet scene (*.pkl) or database found here")
                }
                Ok(found) => {
                    for f in found {
                        self.add(format, &f);
                    }
                }
                Err(e) => self.refuse(p, format!("{e:#}")),
            };
        }
        self.directory(format, p);
    }

    fn directory(&mut self, format: Format, dir: &Path) {
        let entries = match std::fs::read_dir(dir) {
            Ok(d) => d,
            Err(e) => return self.refuse(dir, format!("cannot list the directory: {e}")),
        };
        let canon_dir = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
        let is_out = self.out.as_deref() == Some(canon_dir.as_path());
        let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
        paths.sort();
        let before = self.found.units.len();
        for e in paths {
            let name = e
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let Ok(link) = e.symlink_metadata() else {
                continue;
            };
            let meta = match e.metadata() {
                Ok(m) => m,
                Err(err) => {
                    if link.file_type().is_symlink() && wanted_name(format, &name) {
                        let to = std::fs::read_link(&e).unwrap_or_default();
                        self.refuse(
                            &e,
                            format!("dangling symbolic link to {} ({err})", to.display()),
                        );
                    }
                    continue;
                }
            };
            let t = meta.file_type();
            if t.is_dir() {
                // Never into a directory the walk is inside (`a -> .`, `up -> ..`).
                let canon = e.canonicalize().unwrap_or_else(|_| e.clone());
                if canon_dir.starts_with(&canon) {
                    continue;
                }
                if is_unit_dir(format, &e) {
                    self.add(format, &e);
                }
                continue;
            }
            if !wanted_name(format, &name) || (is_out && PACK_OUTPUTS.contains(&name.as_str())) {
                continue;
            }
            if t.is_file() {
                self.add(format, &e);
            } else {
                self.refuse(&e, kind_name(&t));
            }
        }
        if self.found.units.len() == before {
            let what = match format {
                Format::Json | Format::Gpudrive => "*.json files",
                Format::Womd => "*tfrecord* files",
                Format::Sumo => "SUMO simulation directories (with *.net.xml, *.rou.xml, FCD)",
                Format::Av2 => "AV2 scenario directories (with scenario_*.parquet)",
                Format::Scenarionet => "ScenarioNet scenes",
            };
            self.refuse(
                dir,
                format!("no {format:?} input found here (looked for {what}, one level deep)"),
            );
        }
    }
}

/// Walks the inputs. `out` (the pack's output directory) keeps the pack's own `config.json`
/// and `manifest.json` out when it is also an input directory.
pub fn discover(inputs: &[(Format, PathBuf)], out: Option<&Path>) -> Discovered {
    let mut found = Discovered::default();
    let mut walk = Walk {
        out: out.and_then(|o| o.canonicalize().ok()),
        seen: HashMap::new(),
        found: &mut found,
    };
    for (format, p) in inputs {
        walk.input(*format, p);
    }
    found
}

/// Bytes of a unit: the file, or the regular files directly inside a SUMO directory (links to
/// directories are not followed).
pub fn unit_bytes(p: &Path) -> u64 {
    match p.metadata() {
        Ok(m) if m.is_file() => m.len(),
        Ok(m) if m.is_dir() => std::fs::read_dir(p)
            .map(|d| {
                d.flatten()
                    .filter_map(|e| e.path().metadata().ok())
                    .filter(|m| m.is_file())
                    .map(|m| m.len())
                    .sum()
            })
            .unwrap_or(0),
        _ => 0,
    }
}
