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
//!   speed limit (m/s, 0 = unknown). Type and boundary codes: `scenario::LaneType::code`,
//!   `scenario::BoundaryType::code`.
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
