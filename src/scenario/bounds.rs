//! Plausibility bounds every scene must meet before features are made from it.
//!
//! The features are f32 and ego-centric; a value beyond f32 range becomes inf when cast, and a
//! physically impossible one (a car at 300,000 km/h, a 1e39 m truck) is a corrupt source, not
//! data. So [`check`] makes such a value an error of the scene, naming the track or lane and the
//! field, and the pack skips the scene instead of writing inf/NaN or nonsense into a shard. The
//! bounds are generous: no real driving log comes near them. They also bound the work a scene
//! can cost (lane lengths, grid cells), whatever the coordinates say.

use std::collections::HashMap;

use anyhow::{bail, Result};

use super::Scenario;

/// |x|, |y| of any valid position or lane vertex in the source's frame (m). UTM coordinates
/// (up to 1e7 m) pass; f64 still resolves 1e-8 m at this magnitude.
pub const MAX_ABS_COORD: f64 = 1e8;
/// Largest distance (m, per axis) of any valid position or lane vertex from the scene's centre
/// (the ego's first valid position): a scene is a few km across.
pub const MAX_OFFSET: f64 = 1e6;
/// Largest speed (m/s) of a valid frame: 360 km/h.
pub const MAX_SPEED: f64 = 100.0;
/// Largest length, width or height (m) of an object.
pub const MAX_SIZE: f64 = 50.0;
/// Largest lane speed limit (m/s).
pub const MAX_SPEED_LIMIT: f64 = 100.0;

/// The point the offset bound is measured from: the ego's first valid position, else the first
/// valid position of any track, else the first lane vertex.
pub fn centre(scn: &Scenario) -> Option<[f64; 2]> {
    let first = |t: &super::Track| {
        t.valid
            .iter()
            .position(|&v| v)
            .map(|f| [t.x[f], t.y[f]])
            .filter(|p| p[0].is_finite() && p[1].is_finite())
    };
    scn.tracks
        .get(scn.ego)
        .and_then(first)
        .or_else(|| scn.tracks.iter().find_map(first))
        .or_else(|| scn.lanes.iter().find_map(|l| l.centerline.first().copied()))
}

/// A number for a message: plain when moderate, else in exponent form (`1e39`, not 40 digits).
pub fn show(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn check_point(what: &dyn Fn() -> String, p: [f64; 2], c: [f64; 2]) -> Result<()> {
    for (axis, v, cv) in [("x", p[0], c[0]), ("y", p[1], c[1])] {
        if v.abs() > MAX_ABS_COORD {
            bail!(
                "{}: {axis} = {} m is beyond the bound |{axis}| <= {MAX_ABS_COORD:e} m",
                what(),
                show(v)
            );
        }
        if (v - cv).abs() > MAX_OFFSET {
            bail!(
                "{}: {axis} = {} m is {:.3e} m from the scene's centre ({}), beyond the bound of {MAX_OFFSET:e} m",
                what(),
                show(v),
                (v - cv).abs(),
                show(cv)
            );
        }
    }
    Ok(())
}

/// The bounds above, plus unique track and lane ids. Assumes the finiteness and length checks
/// of [`Scenario::validate`] passed.
pub fn check(scn: &Scenario) -> Result<()> {
    let mut ids: HashMap<&str, usize> = HashMap::new();
    for (i, t) in scn.tracks.iter().enumerate() {
        if let Some(j) = ids.insert(&t.id, i) {
            bail!(
                "track {i} (id {}): field `id` repeats the id of track {j}",
                t.id
            );
        }
    }
    let mut ids: HashMap<&str, usize> = HashMap::new();
    for (i, l) in scn.lanes.iter().enumerate() {
        if let Some(j) = ids.insert(&l.id, i) {
            bail!(
                "lane {i} (id {}): field `id` repeats the id of lane {j}",
                l.id
            );
        }
    }
    let Some(c) = centre(scn) else { return Ok(()) };
    for (i, t) in scn.tracks.iter().enumerate() {
        for (name, v) in [
            ("length", t.length),
            ("width", t.width),
            ("height", t.height),
        ] {
            if v > MAX_SIZE {
                bail!(
                    "track {i} (id {}): field `{name}` = {} m is beyond the bound of {MAX_SIZE} m",
                    t.id,
                    show(v)
                );
            }
        }
        for f in (0..t.valid.len()).filter(|&f| t.valid[f]) {
            check_point(
                &|| format!("track {i} (id {}) frame {f}: field `x`/`y`", t.id),
                [t.x[f], t.y[f]],
                c,
            )?;
            let speed = t.vx[f].hypot(t.vy[f]);
            if speed.is_nan() || speed > MAX_SPEED {
                bail!(
                    "track {i} (id {}) frame {f}: field `vx`/`vy` gives a speed of {speed:.4e} m/s, beyond the bound of {MAX_SPEED} m/s",
                    t.id
                );
            }
        }
    }
    for (i, l) in scn.lanes.iter().enumerate() {
        for (k, p) in l.centerline.iter().enumerate() {
            check_point(
                &|| format!("lane {i} (id {}): field `centerline` point {k}", l.id),
                *p,
                c,
            )?;
        }
        if let Some(v) = l.speed_limit {
            if !(0.0..=MAX_SPEED_LIMIT).contains(&v) {
                bail!(
                    "lane {i} (id {}): field `speed_limit` = {} m/s is outside 0..={MAX_SPEED_LIMIT} m/s",
                    l.id,
                    show(v)
                );
            }
        }
    }
    Ok(())
}
