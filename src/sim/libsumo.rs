//! libsumo, SUMO's in-process API, through the shim in `csrc/sumo.cpp` (built by build.rs when
//! SUMO is installed in `.sumo/`, which sets `cfg(planmae_sumo)`). libsumo holds one global
//! simulation per process, so [`Sumo`] takes a process-wide lock for its whole life: a second
//! simulation in another thread waits until the first is dropped.

use std::sync::{Mutex, MutexGuard};

use anyhow::{bail, Result};

/// One vehicle as SUMO reports it.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    pub id: String,
    /// Lane id, empty when SUMO has it off the network.
    pub lane: String,
    pub vclass: String,
    /// Front bumper (m), SUMO's reference point.
    pub x: f64,
    pub y: f64,
    /// SUMO angle: degrees, 0 = north, clockwise.
    pub angle: f64,
    /// m/s.
    pub speed: f64,
    pub length: f64,
    pub width: f64,
}

/// One signal-controlled link: from an incoming lane through a junction lane, and its state.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub from_lane: String,
    pub via_lane: String,
    /// SUMO's state character: 'r'/'y'/'u' stop, 'g'/'G'/'s'/'o'/'O' go.
    pub state: char,
}

impl Signal {
    pub fn is_stop(&self) -> bool {
        matches!(self.state, 'r' | 'y' | 'u')
    }
}

static LOCK: Mutex<()> = Mutex::new(());

/// Whether this binary was built with libsumo.
pub const AVAILABLE: bool = cfg!(planmae_sumo);

/// What to do when SUMO is missing.
pub const INSTALL_HINT: &str = "planmae was built without SUMO (libsumo): run scripts/sumo-install.sh (or scripts/setup.sh), then rebuild (cargo build --release); build.rs links libsumo from .sumo/ or $PLANMAE_SUMO_HOME";

/// A running simulation; closed when dropped.
pub struct Sumo {
    _guard: MutexGuard<'static, ()>,
    pub time: f64,
}

#[cfg(planmae_sumo)]
mod ffi {
    use std::ffi::{c_char, c_int};
    extern "C" {
        pub fn planmae_sumo_free(p: *mut c_char);
        pub fn planmae_sumo_load(args: *const *const c_char, n: c_int) -> *mut c_char;
        pub fn planmae_sumo_close() -> *mut c_char;
        pub fn planmae_sumo_step(time: *mut f64) -> *mut c_char;
        pub fn planmae_sumo_snapshot(
            ids: *mut *mut c_char,
            lanes: *mut *mut c_char,
            classes: *mut *mut c_char,
            data: *mut *mut f64,
            n: *mut c_int,
        ) -> *mut c_char;
        pub fn planmae_sumo_take_control(id: *const c_char) -> *mut c_char;
        pub fn planmae_sumo_move(
            id: *const c_char,
            x: f64,
            y: f64,
            angle: f64,
            speed: f64,
        ) -> *mut c_char;
        pub fn planmae_sumo_signals(out: *mut *mut c_char) -> *mut c_char;
        pub fn planmae_sumo_light_states(out: *mut *mut c_char) -> *mut c_char;
    }
}

#[cfg(planmae_sumo)]
mod imp {
    use std::ffi::{c_char, CStr, CString};

    use anyhow::{anyhow, bail, Result};

    use super::ffi;

    /// Takes a malloc'd C string from the shim (NULL = none).
    pub fn take(p: *mut c_char) -> Option<String> {
        if p.is_null() {
            return None;
        }
        // SAFETY: the shim returns NUL-terminated strings from malloc, freed here once.
        let s = unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        unsafe { ffi::planmae_sumo_free(p) };
        Some(s)
    }

    pub fn check(err: *mut c_char) -> Result<()> {
        match take(err) {
            None => Ok(()),
            Some(e) => bail!("{e}"),
        }
    }

    pub fn cstr(s: &str) -> Result<CString> {
        CString::new(s).map_err(|_| anyhow!("{s:?} holds a NUL byte"))
    }

    pub fn lines(s: Option<String>) -> Vec<String> {
        s.unwrap_or_default().lines().map(String::from).collect()
    }
}

impl Sumo {
    /// Starts SUMO with these command-line options (no program name), e.g. `-n net.net.xml`.
    pub fn start(args: &[String]) -> Result<Sumo> {
        let guard = LOCK.lock().unwrap_or_else(|p| p.into_inner());
        #[cfg(planmae_sumo)]
        {
            // OSM networks carry a projection: let PROJ find its database in the wheel.
            if std::env::var_os("PROJ_DATA").is_none() {
                let proj = concat!(env!("PLANMAE_SUMO_HOME"), "/data/proj");
                // Under LOCK, before SUMO starts any thread of its own.
                std::env::set_var("PROJ_DATA", proj);
                std::env::set_var("PROJ_LIB", proj);
            }
            let owned = args
                .iter()
                .map(|a| imp::cstr(a))
                .collect::<Result<Vec<_>>>()?;
            let ptrs: Vec<*const std::ffi::c_char> = owned.iter().map(|c| c.as_ptr()).collect();
            // SAFETY: `ptrs` points into `owned`, alive for the call.
            imp::check(unsafe { ffi::planmae_sumo_load(ptrs.as_ptr(), ptrs.len() as i32) })?;
            Ok(Sumo {
                _guard: guard,
                time: 0.0,
            })
        }
        #[cfg(not(planmae_sumo))]
        {
            let _ = (args, guard);
            bail!("{INSTALL_HINT}")
        }
    }

    /// Advances one step (the `--step-length`); returns the new time (s).
    pub fn step(&mut self) -> Result<f64> {
        #[cfg(planmae_sumo)]
        {
            let mut t = 0.0;
            // SAFETY: writes one double.
            imp::check(unsafe { ffi::planmae_sumo_step(&mut t) })?;
            self.time = t;
            Ok(t)
        }
        #[cfg(not(planmae_sumo))]
        bail!("{INSTALL_HINT}")
    }

    /// Every vehicle in the network now.
    pub fn vehicles(&mut self) -> Result<Vec<Vehicle>> {
        #[cfg(planmae_sumo)]
        {
            use std::ptr::null_mut;
            let (mut ids, mut lanes, mut classes, mut data, mut n) =
                (null_mut(), null_mut(), null_mut(), null_mut::<f64>(), 0);
            // SAFETY: the shim fills the five out-pointers (malloc'd, taken below).
            let err = unsafe {
                ffi::planmae_sumo_snapshot(&mut ids, &mut lanes, &mut classes, &mut data, &mut n)
            };
            let (ids, lanes, classes) = (
                imp::lines(imp::take(ids)),
                imp::lines(imp::take(lanes)),
                imp::lines(imp::take(classes)),
            );
            let nums: Vec<f64> = if data.is_null() {
                Vec::new()
            } else {
                // SAFETY: 6 doubles a vehicle, n vehicles, malloc'd by the shim.
                let v = unsafe { std::slice::from_raw_parts(data, 6 * n as usize) }.to_vec();
                unsafe { libc::free(data as *mut libc::c_void) };
                v
            };
            imp::check(err)?;
            let n = n as usize;
            if ids.len() != n || lanes.len() != n || classes.len() != n {
                bail!(
                    "SUMO snapshot: {n} vehicles but {} ids / {} lanes",
                    ids.len(),
                    lanes.len()
                );
            }
            Ok((0..n)
                .map(|k| {
                    let d = &nums[6 * k..6 * k + 6];
                    Vehicle {
                        id: ids[k].clone(),
                        lane: lanes[k].clone(),
                        vclass: classes[k].clone(),
                        x: d[0],
                        y: d[1],
                        angle: d[2],
                        speed: d[3],
                        length: d[4],
                        width: d[5],
                    }
                })
                .collect())
        }
        #[cfg(not(planmae_sumo))]
        bail!("{INSTALL_HINT}")
    }

    /// Switches off SUMO's speed and lane-change models for this vehicle.
    pub fn take_control(&mut self, id: &str) -> Result<()> {
        #[cfg(planmae_sumo)]
        {
            let c = imp::cstr(id)?;
            // SAFETY: a valid C string for the call.
            imp::check(unsafe { ffi::planmae_sumo_take_control(c.as_ptr()) })
        }
        #[cfg(not(planmae_sumo))]
        {
            let _ = id;
            bail!("{INSTALL_HINT}")
        }
    }

    /// Puts the vehicle's front bumper at (x, y) with SUMO angle `angle` (deg) and speed at
    /// the next step.
    pub fn move_to(&mut self, id: &str, x: f64, y: f64, angle: f64, speed: f64) -> Result<()> {
        #[cfg(planmae_sumo)]
        {
            let c = imp::cstr(id)?;
            // SAFETY: a valid C string for the call.
            imp::check(unsafe { ffi::planmae_sumo_move(c.as_ptr(), x, y, angle, speed) })
        }
        #[cfg(not(planmae_sumo))]
        {
            let _ = (id, x, y, angle, speed);
            bail!("{INSTALL_HINT}")
        }
    }

    /// Every traffic light's state string now: (light id, one character a link index).
    pub fn light_states(&mut self) -> Result<Vec<(String, String)>> {
        #[cfg(planmae_sumo)]
        {
            let mut out = std::ptr::null_mut();
            // SAFETY: the shim fills `out` (malloc'd, taken below).
            let err = unsafe { ffi::planmae_sumo_light_states(&mut out) };
            let text = imp::take(out);
            imp::check(err)?;
            Ok(imp::lines(text)
                .iter()
                .filter_map(|l| {
                    let (id, st) = l.split_once(' ')?;
                    Some((id.to_string(), st.to_string()))
                })
                .collect())
        }
        #[cfg(not(planmae_sumo))]
        bail!("{INSTALL_HINT}")
    }

    /// Every signal-controlled link and its state now.
    pub fn signals(&mut self) -> Result<Vec<Signal>> {
        #[cfg(planmae_sumo)]
        {
            let mut out = std::ptr::null_mut();
            // SAFETY: the shim fills `out` (malloc'd, taken below).
            let err = unsafe { ffi::planmae_sumo_signals(&mut out) };
            let text = imp::take(out);
            imp::check(err)?;
            Ok(imp::lines(text)
                .iter()
                .filter_map(|l| {
                    let mut it = l.split(' ');
                    let (from, via, st) = (it.next()?, it.next()?, it.next()?);
                    Some(Signal {
                        from_lane: from.to_string(),
                        via_lane: via.to_string(),
                        state: st.chars().next()?,
                    })
                })
                .collect())
        }
        #[cfg(not(planmae_sumo))]
        bail!("{INSTALL_HINT}")
    }
}

impl Drop for Sumo {
    fn drop(&mut self) {
        #[cfg(planmae_sumo)]
        {
            // SAFETY: closes the one simulation this value owns (errors on close are dropped).
            let _ = imp::take(unsafe { ffi::planmae_sumo_close() });
        }
    }
}
