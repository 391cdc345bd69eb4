//! Vehicle types and routes (`*.rou.xml`, `*.add.xml`) and the FCD trajectory output.

use std::collections::HashMap;
use std::path::Path;

use anyhow::{anyhow, bail, Result};
use quick_xml::events::BytesStart;

use super::net::Net;
use super::xml::{file_name, Attrs, Tag, XmlFile};
use crate::geometry::wrap_angle;
use crate::scenario::AgentType;

#[derive(Debug, Clone, PartialEq)]
pub struct VType {
    pub vclass: String,
    /// Metres.
    pub length: f64,
    pub width: f64,
    pub height: f64,
}

impl VType {
    /// SUMO's defaults of a vehicle class (the `vClass` page of its documentation), used for
    /// any size a `vType` leaves out.
    pub fn default_for(vclass: &str) -> VType {
        let (length, width, height) = match vclass {
            "bicycle" => (1.6, 0.65, 1.7),
            "pedestrian" => (0.215, 0.478, 1.719),
            "motorcycle" | "moped" => (2.2, 0.9, 1.5),
            "truck" => (7.1, 2.4, 2.4),
            "trailer" => (16.5, 2.55, 4.0),
            "bus" | "coach" => (12.0, 2.5, 3.4),
            "delivery" => (6.5, 2.16, 2.86),
            _ => (5.0, 1.8, 1.5),
        };
        VType {
            vclass: vclass.to_string(),
            length,
            width,
            height,
        }
    }

    /// The type of SUMO's built-in ids, or of an id no file defines.
    fn builtin(id: &str) -> VType {
        match id {
            "DEFAULT_BIKETYPE" => VType::default_for("bicycle"),
            "DEFAULT_PEDTYPE" => VType::default_for("pedestrian"),
            _ => VType::default_for("passenger"),
        }
    }

    pub fn agent_type(&self) -> AgentType {
        match self.vclass.as_str() {
            "bicycle" => AgentType::Cyclist,
            "pedestrian" => AgentType::Pedestrian,
            _ => AgentType::Vehicle,
        }
    }
}

/// What the route and additional files say about vehicles.
#[derive(Debug, Default)]
pub struct Demand {
    pub vtypes: HashMap<String, VType>,
    /// Vehicle id -> route as edge ids.
    pub routes: HashMap<String, Vec<String>>,
}

impl Demand {
    pub fn vtype(&self, id: &str) -> VType {
        self.vtypes
            .get(id)
            .cloned()
            .unwrap_or_else(|| VType::builtin(id))
    }

    /// Adds the vTypes and vehicle routes of one file. Vehicles name a route inline
    /// (`<vehicle><route edges/></vehicle>`, or the `last` one of a `<routeDistribution>`)
    /// or by id (`<vehicle route="r1">` with a top-level `<route id="r1">`); trips and
    /// flows have no fixed route and are left out.
    pub fn read(&mut self, path: &Path) -> Result<()> {
        let mut xf = XmlFile::open(path)?;
        let mut buf = Vec::new();
        let mut named: HashMap<String, Vec<String>> = HashMap::new();
        let mut by_ref: Vec<(String, String)> = Vec::new();
        // Vehicle being read: id, the routes seen inside it, and the chosen alternative.
        let mut veh: Option<(String, Vec<Vec<String>>, usize)> = None;
        while let Some(tag) = xf.next(&mut buf)? {
            match tag {
                Tag::Open(el) => {
                    let res: Result<()> = (|| {
                        match el.name().as_ref() {
                            b"vType" => {
                                let a = Attrs::new(&el, "vType");
                                let id = a.req_str("id")?;
                                let vclass = a.str("vClass")?.unwrap_or_else(|| "passenger".into());
                                let d = VType::default_for(&vclass);
                                let vt = VType {
                                    length: a.f64("length")?.unwrap_or(d.length),
                                    width: a.f64("width")?.unwrap_or(d.width),
                                    height: a.f64("height")?.unwrap_or(d.height),
                                    vclass,
                                };
                                // Checked here, so a bad type is blamed on its file and line
                                // once, not on every track of every window.
                                let max = crate::scenario::bounds::MAX_SIZE;
                                for (name, v) in [
                                    ("length", vt.length),
                                    ("width", vt.width),
                                    ("height", vt.height),
                                ] {
                                    if !(0.0..=max).contains(&v) {
                                        bail!("vType {id}: attribute `{name}` = {} m is outside 0..={max} m", crate::scenario::bounds::show(v));
                                    }
                                }
                                self.vtypes.insert(id, vt);
                            }
                            b"vehicle" => {
                                let a = Attrs::new(&el, "vehicle");
                                let id = a.req_str("id")?;
                                if let Some(r) = a.str("route")? {
                                    by_ref.push((id.clone(), r));
                                }
                                veh = Some((id, Vec::new(), 0));
                            }
                            b"routeDistribution" => {
                                if let Some((_, _, last)) = veh.as_mut() {
                                    let a = Attrs::new(&el, "routeDistribution");
                                    *last = a.f64("last")?.unwrap_or(0.0) as usize;
                                }
                            }
                            b"route" => {
                                let a = Attrs::new(&el, "route");
                                let edges: Vec<String> = a
                                    .str("edges")?
                                    .unwrap_or_default()
                                    .split_ascii_whitespace()
                                    .map(String::from)
                                    .collect();
                                match veh.as_mut() {
                                    Some((_, inner, _)) => inner.push(edges),
                                    None => {
                                        if let Some(id) = a.str("id")? {
                                            named.insert(id, edges);
                                        }
                                    }
                                }
                            }
                            _ => {}
                        }
                        Ok(())
                    })();
                    res.map_err(|e| anyhow!("{}: {e}", xf.here()))?;
                }
                Tag::Close(el) => {
                    if el.name().as_ref() == b"vehicle" {
                        if let Some((id, mut inner, last)) = veh.take() {
                            if !inner.is_empty() {
                                let k = last.min(inner.len() - 1);
                                self.routes.insert(id, inner.swap_remove(k));
                            }
                        }
                    }
                }
                Tag::Skip => {}
            }
        }
        for (veh, r) in by_ref {
            match named.get(&r) {
                Some(edges) => {
                    self.routes.entry(veh).or_insert_with(|| edges.clone());
                }
                None if self.routes.contains_key(&veh) => {}
                None => bail!(
                    "{}: vehicle {veh}: field `route` = {r:?} names no <route> of the file",
                    file_name(path)
                ),
            }
        }
        Ok(())
    }
}

/// One FCD sample. Position is SUMO's: the front bumper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub frame: u32,
    pub x: f64,
    pub y: f64,
    /// Radians counter-clockwise from +x.
    pub heading: f32,
    /// m/s along the heading.
    pub speed: f32,
    /// Index into [`Net::lanes`], or [`NO_LANE`] when off the kept lanes.
    pub lane: u32,
}

pub const NO_LANE: u32 = u32::MAX;

#[derive(Debug)]
pub struct FcdVehicle {
    pub id: String,
    pub vtype: String,
    /// Sorted by frame; a gap is a teleport.
    pub samples: Vec<Sample>,
}

impl FcdVehicle {
    /// The samples of frames `start..start + len`, when the vehicle is present in all of them.
    pub fn full_window(&self, start: usize, len: usize) -> Option<&[Sample]> {
        let i = self.samples.partition_point(|s| (s.frame as usize) < start);
        let w = self.samples.get(i..i + len)?;
        (w[0].frame as usize == start && w[len - 1].frame as usize == start + len - 1).then_some(w)
    }

    /// The samples that fall in frames `start..end`.
    pub fn in_frames(&self, start: usize, end: usize) -> &[Sample] {
        let i = self.samples.partition_point(|s| (s.frame as usize) < start);
        let j = self.samples.partition_point(|s| (s.frame as usize) < end);
        &self.samples[i..j]
    }
}

#[derive(Debug)]
pub struct Fcd {
    pub vehicles: Vec<FcdVehicle>,
    /// Timesteps in the file.
    pub num_frames: usize,
    /// Time (s) of the first timestep and between timesteps: frame f is at
    /// `start_time + f * dt`.
    pub start_time: f64,
    pub dt: f64,
}

/// SUMO angle (degrees, 0 = north, clockwise) -> heading (radians, 0 = east, counter-clockwise).
pub fn sumo_heading(angle_deg: f64) -> f64 {
    wrap_angle(std::f64::consts::FRAC_PI_2 - angle_deg.to_radians())
}

fn num(v: &[u8], field: &str) -> Result<f64> {
    std::str::from_utf8(v)
        .ok()
        .and_then(|s| s.trim().parse::<f64>().ok())
        .filter(|x| x.is_finite())
        .ok_or_else(|| {
            anyhow!(
                "field `{field}` = {:?} is not a finite number",
                String::from_utf8_lossy(v)
            )
        })
}

/// Checks the time `t` of timestep `frame`: the second one fixes `dt` (which must match
/// `expected_dt`), later ones must follow it evenly.
fn check_time(
    times: &mut (Option<f64>, Option<f64>),
    dt: &mut f64,
    t: f64,
    frame: i64,
    expected_dt: f64,
    xf: &XmlFile,
) -> Result<()> {
    match *times {
        (None, _) => times.0 = Some(t),
        (Some(t0), None) => {
            *dt = t - t0;
            times.1 = Some(t);
            crate::scenario::check_dt(*dt, expected_dt)
                .map_err(|e| anyhow!("{}: timestep {frame} (time {t}): {e}", xf.here()))?;
        }
        (Some(t0), Some(_)) => {
            let want = t0 + frame as f64 * *dt;
            if (t - want).abs() > 1e-3 + 1e-6 * t.abs() {
                bail!(
                    "{}: timestep {frame}: field `time` = {t}, expected {want:.3} (timesteps must be evenly spaced)",
                    xf.here()
                );
            }
        }
    }
    Ok(())
}

/// The kept lane a vehicle's `lane` field names, [`NO_LANE`] for a lane of the network that
/// was not kept, an error for one the network does not have.
fn lane_index(net: &Net, l: &[u8]) -> Result<u32> {
    let l = String::from_utf8_lossy(l);
    match net.lane_by_id(&l) {
        Some(i) => Ok(i),
        None if net.all_lanes.contains(l.as_ref()) => Ok(NO_LANE),
        None => bail!("field `lane` = {l:?} is not a lane of the network"),
    }
}

impl Fcd {
    /// Streams the FCD file. `expected_dt` is checked as soon as the second timestep is read,
    /// so a wrong rate fails before the whole file is parsed.
    pub fn read(path: &Path, net: &Net, expected_dt: f64) -> Result<Fcd> {
        let mut xf = XmlFile::open(path)?;
        let mut buf = Vec::new();
        let mut index: HashMap<Vec<u8>, u32> = HashMap::new();
        let mut vehicles: Vec<FcdVehicle> = Vec::new();
        let mut times: (Option<f64>, Option<f64>) = (None, None);
        let mut dt = expected_dt;
        let mut frame: i64 = -1;
        while let Some(tag) = xf.next(&mut buf)? {
            let Tag::Open(el) = tag else { continue };
            match el.name().as_ref() {
                b"timestep" => {
                    frame += 1;
                    let t = Attrs::new(&el, "timestep")
                        .req_f64("time")
                        .map_err(|e| anyhow!("{}: {e}", xf.here()))?;
                    check_time(&mut times, &mut dt, t, frame, expected_dt, &xf)?;
                }
                b"vehicle" => {
                    if frame < 0 {
                        bail!("{}: <vehicle> outside a <timestep>", xf.here());
                    }
                    push_sample(&el, &xf, net, frame, &mut index, &mut vehicles)?;
                }
                _ => {}
            }
        }
        if frame < 0 {
            bail!("{}: no <timestep> elements", file_name(path));
        }
        if vehicles.is_empty() {
            bail!(
                "{}: {} timesteps but no <vehicle> in any of them",
                file_name(path),
                frame + 1
            );
        }
        for v in &mut vehicles {
            v.samples.shrink_to_fit();
        }
        Ok(Fcd {
            vehicles,
            num_frames: (frame + 1) as usize,
            start_time: times.0.unwrap_or(0.0),
            dt,
        })
    }
}

/// The fields of one FCD `<vehicle>`; kept as far as they were read when one is bad, so the
/// error can name the vehicle.
#[derive(Default)]
struct VehicleFields<'e> {
    /// Borrowed from the element: most samples are of a vehicle already seen.
    id: Option<&'e [u8]>,
    x: Option<f64>,
    y: Option<f64>,
    angle: Option<f64>,
    /// 0 when absent.
    speed: f64,
    vtype: Option<Vec<u8>>,
    lane: Option<Vec<u8>>,
}

impl<'e> VehicleFields<'e> {
    fn parse(&mut self, el: &'e BytesStart<'_>) -> Result<()> {
        for a in el.attributes().with_checks(false) {
            let a = a.map_err(|e| anyhow!("bad attribute: {e}"))?;
            match a.key.as_ref() {
                b"id" => {
                    self.id = Some(match a.value {
                        std::borrow::Cow::Borrowed(b) => b,
                        std::borrow::Cow::Owned(_) => {
                            bail!("field `id` is not plain")
                        }
                    })
                }
                b"x" => self.x = Some(num(&a.value, "x")?),
                b"y" => self.y = Some(num(&a.value, "y")?),
                b"angle" => self.angle = Some(num(&a.value, "angle")?),
                b"speed" => {
                    self.speed = num(&a.value, "speed")?;
                    let max = crate::scenario::bounds::MAX_SPEED;
                    if self.speed.abs() > max {
                        bail!(
                            "field `speed` = {} m/s is beyond the bound of {max} m/s",
                            crate::scenario::bounds::show(self.speed)
                        );
                    }
                }
                b"type" => self.vtype = Some(a.value.into_owned()),
                b"lane" => self.lane = Some(a.value.into_owned()),
                _ => {}
            }
        }
        Ok(())
    }
}

/// Reads one `<vehicle>` of timestep `frame` and appends its sample to its vehicle (a new one
/// on its first sample, `index` mapping ids to positions in `vehicles`).
fn push_sample(
    el: &BytesStart<'_>,
    xf: &XmlFile,
    net: &Net,
    frame: i64,
    index: &mut HashMap<Vec<u8>, u32>,
    vehicles: &mut Vec<FcdVehicle>,
) -> Result<()> {
    let mut f = VehicleFields::default();
    let parsed = f.parse(el);
    let who = || String::from_utf8_lossy(f.id.unwrap_or(b"?")).into_owned();
    parsed.map_err(|e| anyhow!("{}: vehicle {}: {e}", xf.here(), who()))?;
    let (Some(idb), Some(x), Some(y), Some(angle)) = (f.id, f.x, f.y, f.angle) else {
        bail!(
            "{}: vehicle {}: needs the fields `id`, `x`, `y` and `angle`",
            xf.here(),
            who()
        );
    };
    let lane = match &f.lane {
        None => NO_LANE,
        Some(l) => lane_index(net, l)
            .map_err(|e| anyhow!("{}: vehicle {} at timestep {frame}: {e}", xf.here(), who()))?,
    };
    let vi = match index.get(idb) {
        Some(&i) => i as usize,
        None => {
            index.insert(idb.to_vec(), vehicles.len() as u32);
            vehicles.push(FcdVehicle {
                id: who(),
                vtype: f
                    .vtype
                    .as_deref()
                    .map(|v| String::from_utf8_lossy(v).into_owned())
                    .unwrap_or_else(|| "DEFAULT_VEHTYPE".into()),
                samples: Vec::new(),
            });
            vehicles.len() - 1
        }
    };
    let v = &mut vehicles[vi];
    if v.samples.last().is_some_and(|s| s.frame as i64 == frame) {
        bail!(
            "{}: vehicle {} appears twice in timestep {frame}",
            xf.here(),
            v.id
        );
    }
    v.samples.push(Sample {
        frame: frame as u32,
        x,
        y,
        heading: sumo_heading(angle) as f32,
        speed: f.speed as f32,
        lane,
    });
    Ok(())
}
