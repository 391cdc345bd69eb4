//! Scenario -> the paper's fixed-size, ego-centric feature tensors (section "Input
//! Representations"). Everything is expressed in the ego frame at the current frame: origin at
//! the ego's centre, +x along its heading.
//!
//! Columns (the README's "Features" section is the user-facing copy of this list):
//! - `ego_state` [D_e = 11]: x, y, heading, v_lon, v_lat, a_lon, a_lat, steer, length, width,
//!   height. Velocities and accelerations are in the vehicle's own body frame at that frame;
//!   steer is the front-wheel angle of a kinematic bicycle (wheelbase 0.6 * length) that would
//!   produce the observed yaw rate.
//! - `agents` [N, T_h+1, D_n = 13]: x, y, cos h, sin h, vx, vy, ax, ay (ego frame), length,
//!   width, height, dx, dy (the position in the agent's own frame at the current frame).
//! - `map` [M, P_m, D_m = 8]: x, y, cos h, sin h, lane type, left boundary, right boundary,
//!   signal (the lane's traffic-light colour at the current frame: the paper's "color").
//!   Codes: `scenario::LaneType::code`, `scenario::BoundaryType::code`,
//!   `scenario::SignalState::code` (0 none or unknown, 1 go, 2 caution, 3 stop).
//! - `route` [P_r, D_r = 3]: x, y, heading.

/// Attribute counts of each feature (the paper's D_e, D_n, D_m, D_r).
pub mod dims {
    pub const EGO: usize = 11;
    pub const AGENT: usize = 13;
    pub const LANE: usize = 8;
    pub const ROUTE: usize = 3;
}

pub mod extract;
pub mod route;
pub mod stream;

/// Largest |x| or |y| (m) of a feature position in the ego frame: scenes lie within
/// `scenario::bounds::MAX_OFFSET` per axis of their centre, so two points are at most
/// 2 sqrt(2) x 1e6 m apart, plus a route extended beyond the scene.
pub const MAX_FEATURE_POSITION: f64 = 4e6;

/// The largest magnitude a feature column can hold after the scene bounds
/// (`scenario::bounds`) and the feature caps, by column name ([`column_names`]);
/// `planmae inspect` warns about values beyond it.
pub fn column_bound(column: &str) -> f64 {
    use crate::scenario::bounds::{MAX_SIZE, MAX_SPEED};
    match column {
        "x" | "y" | "dx" | "dy" => MAX_FEATURE_POSITION,
        "heading" => std::f64::consts::PI + 1e-3,
        "cos_h" | "sin_h" => 1.0 + 1e-3,
        "v_lon" | "v_lat" | "vx" | "vy" => MAX_SPEED + 1e-3,
        "a_lon" | "a_lat" | "ax" | "ay" => extract::MAX_ACCEL + 1e-3,
        "steer" => 0.7 + 1e-3,
        "length" | "width" | "height" => MAX_SIZE,
        "type" | "left" | "right" => 7.0,
        "signal" => 3.0,
        _ => f64::INFINITY,
    }
}

/// Column names per feature (the module doc lists them), for `planmae inspect`'s table and
/// [`column_bound`].
pub fn column_names(feature: &str) -> &'static [&'static str] {
    match feature {
        "ego_state" | "ego_history" => &[
            "x", "y", "heading", "v_lon", "v_lat", "a_lon", "a_lat", "steer", "length", "width",
            "height",
        ],
        "agents" => &[
            "x", "y", "cos_h", "sin_h", "vx", "vy", "ax", "ay", "length", "width", "height", "dx",
            "dy",
        ],
        "map" => &[
            "x", "y", "cos_h", "sin_h", "type", "left", "right", "signal",
        ],
        "route" => &["x", "y", "heading"],
        "ego_future" | "agents_future" => &["x", "y", "heading"],
        _ => &[],
    }
}
