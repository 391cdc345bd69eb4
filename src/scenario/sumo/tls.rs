//! Traffic-light states written by SUMO's `SaveTLSSwitchStates` (or `SaveTLSStates`) output:
//! `<tlsState time=".." id="J1" programID="0" phase="2" state="GGrrGGrr"/>`, one element a
//! switch (or a step). Character k of `state` is the signal of the connections whose
//! `linkIndex` is k (`net::SignalLink`).

use std::collections::HashMap;
use std::path::Path;

use anyhow::{anyhow, Result};

use super::xml::{Attrs, Tag, XmlFile};
use crate::scenario::SignalState;

/// Each light's states from the time they took effect, in time order.
#[derive(Debug, Default)]
pub struct TlsStates {
    lights: HashMap<String, Vec<(f64, Vec<SignalState>)>>,
}

/// SUMO's link state characters (sumo.dlr.de "Simulation/Traffic_Lights"): green (major and
/// minor), yellow and red-yellow, red and the stop-first right-turn arrow, blinking (yield) and
/// off.
pub fn link_state(c: u8) -> Option<SignalState> {
    Some(match c {
        b'G' | b'g' => SignalState::Go,
        b'y' | b'Y' | b'u' | b'o' => SignalState::Caution,
        b'r' | b'R' | b's' => SignalState::Stop,
        b'O' => SignalState::Unknown,
        _ => return None,
    })
}

impl TlsStates {
    pub fn read(path: &Path) -> Result<TlsStates> {
        let mut xf = XmlFile::open(path)?;
        let mut buf = Vec::new();
        let mut out = TlsStates::default();
        while let Some(tag) = xf.next(&mut buf)? {
            let Tag::Open(el) = tag else { continue };
            if el.name().as_ref() != b"tlsState" {
                continue;
            }
            let a = Attrs::new(&el, "tlsState");
            let read = || -> Result<(String, f64, Vec<SignalState>)> {
                let id = a.req_str("id")?;
                let time = a.req_f64("time")?;
                let text = a.req_str("state")?;
                let states = text
                    .bytes()
                    .map(|c| {
                        link_state(c).ok_or_else(|| {
                            anyhow!(
                                "field `state` = {text:?}: {:?} is no SUMO link state",
                                c as char
                            )
                        })
                    })
                    .collect::<Result<_>>()?;
                Ok((id, time, states))
            };
            let (id, time, states) = read().map_err(|e| anyhow!("{}: {e}", xf.here()))?;
            out.lights.entry(id).or_default().push((time, states));
        }
        for v in out.lights.values_mut() {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        Ok(out)
    }

    /// Adds light `id`'s state string (SUMO's characters) from `time` on (`planmae simulate`
    /// records the live lights this way); an unknown character reads as `Unknown`.
    pub fn push(&mut self, id: &str, time: f64, state: &str) {
        let states = state
            .bytes()
            .map(|c| link_state(c).unwrap_or_default())
            .collect();
        self.lights
            .entry(id.to_string())
            .or_default()
            .push((time, states));
    }

    /// The signal of link `link` of light `tl` at `time` (s): the last state switched to at
    /// or before it; `Unknown` before the first or for a light or link the file lacks.
    pub fn at(&self, tl: &str, link: usize, time: f64) -> SignalState {
        let Some(v) = self.lights.get(tl) else {
            return SignalState::Unknown;
        };
        let k = v.partition_point(|(t, _)| *t <= time + 1e-6);
        if k == 0 {
            return SignalState::Unknown;
        }
        v[k - 1].1.get(link).copied().unwrap_or_default()
    }

    pub fn is_empty(&self) -> bool {
        self.lights.is_empty()
    }
}
