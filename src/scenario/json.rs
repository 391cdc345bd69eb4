//! Importer for our canonical scenario JSON (`"format": "planmae-scenario/1"`).

use std::path::Path;

use anyhow::Result;

use super::{ImportOptions, Loaded, Scenario};

pub fn load(path: &Path, opts: &ImportOptions) -> Result<Vec<Loaded>> {
    let text = super::read_scene_file(path)?;
    Ok(vec![Loaded {
        record: String::new(),
        scenario: parse(&text, opts),
        note: None,
    }])
}

pub fn parse(text: &str, opts: &ImportOptions) -> Result<Scenario> {
    let scn: Scenario = serde_json::from_str(text).map_err(|e| {
        anyhow::anyhow!(
            "malformed scenario JSON at line {} column {}: {e}",
            e.line(),
            e.column()
        )
    })?;
    scn.validate()?;
    super::check_dt(scn.dt, opts.dt)?;
    Ok(scn)
}

/// Writes a scenario atomically as pretty JSON.
pub fn save(path: &Path, scn: &Scenario) -> Result<()> {
    crate::util::write_atomic(path, serde_json::to_string_pretty(scn)?.as_bytes())
}
