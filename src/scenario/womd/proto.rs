//! The subset of the WOMD `Scenario` protobuf (`scenario.proto`, `map.proto` in
//! waymo-research/waymo-open-dataset, proto2) that the importer reads. Field numbers are the
//! official ones; everything not declared here (dynamic map states, lidar, crosswalks, ...) is
//! skipped by prost as an unknown field. Enums are kept as raw `i32` so that a value newer than
//! this file still decodes; the constants below name the ones we map.

/// `Track.ObjectType`.
pub mod object_type {
    pub const VEHICLE: i32 = 1;
    pub const PEDESTRIAN: i32 = 2;
    pub const CYCLIST: i32 = 3;
    pub const OTHER: i32 = 4;
}

/// `LaneCenter.LaneType`.
pub mod lane_type {
    pub const FREEWAY: i32 = 1;
    pub const SURFACE_STREET: i32 = 2;
    pub const BIKE_LANE: i32 = 3;
}

/// `RoadLine.RoadLineType`.
pub mod road_line_type {
    pub const UNKNOWN: i32 = 0;
    pub const BROKEN_SINGLE_WHITE: i32 = 1;
    pub const SOLID_SINGLE_WHITE: i32 = 2;
    pub const SOLID_DOUBLE_WHITE: i32 = 3;
    pub const BROKEN_SINGLE_YELLOW: i32 = 4;
    pub const BROKEN_DOUBLE_YELLOW: i32 = 5;
    pub const SOLID_SINGLE_YELLOW: i32 = 6;
    pub const SOLID_DOUBLE_YELLOW: i32 = 7;
    pub const PASSING_DOUBLE_YELLOW: i32 = 8;
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct Scenario {
    #[prost(string, optional, tag = "5")]
    pub scenario_id: Option<String>,
    #[prost(double, repeated, packed = "false", tag = "1")]
    pub timestamps_seconds: Vec<f64>,
    /// int32 in the .proto; read as int64 (the same varint) so an out-of-range value is seen
    /// as such instead of wrapping to a valid index.
    #[prost(int64, optional, tag = "10")]
    pub current_time_index: Option<i64>,
    #[prost(message, repeated, tag = "2")]
    pub tracks: Vec<Track>,
    #[prost(message, repeated, tag = "8")]
    pub map_features: Vec<MapFeature>,
    /// int32 in the .proto; int64 here for the reason above.
    #[prost(int64, optional, tag = "6")]
    pub sdc_track_index: Option<i64>,
    /// One a frame: the signal of each lane a traffic light controls.
    #[prost(message, repeated, tag = "7")]
    pub dynamic_map_states: Vec<DynamicMapState>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct DynamicMapState {
    #[prost(message, repeated, tag = "1")]
    pub lane_states: Vec<TrafficSignalLaneState>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct TrafficSignalLaneState {
    #[prost(int64, optional, tag = "1")]
    pub lane: Option<i64>,
    /// `TrafficSignalLaneState.State`: 0 unknown, 1-3 arrow stop/caution/go, 4-6 stop/caution/
    /// go, 7-8 flashing stop/caution.
    #[prost(int32, optional, tag = "2")]
    pub state: Option<i32>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct Track {
    #[prost(int32, optional, tag = "1")]
    pub id: Option<i32>,
    #[prost(int32, optional, tag = "2")]
    pub object_type: Option<i32>,
    #[prost(message, repeated, tag = "3")]
    pub states: Vec<ObjectState>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct ObjectState {
    #[prost(double, optional, tag = "2")]
    pub center_x: Option<f64>,
    #[prost(double, optional, tag = "3")]
    pub center_y: Option<f64>,
    #[prost(double, optional, tag = "4")]
    pub center_z: Option<f64>,
    #[prost(float, optional, tag = "5")]
    pub length: Option<f32>,
    #[prost(float, optional, tag = "6")]
    pub width: Option<f32>,
    #[prost(float, optional, tag = "7")]
    pub height: Option<f32>,
    #[prost(float, optional, tag = "8")]
    pub heading: Option<f32>,
    #[prost(float, optional, tag = "9")]
    pub velocity_x: Option<f32>,
    #[prost(float, optional, tag = "10")]
    pub velocity_y: Option<f32>,
    #[prost(bool, optional, tag = "11")]
    pub valid: Option<bool>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct MapFeature {
    #[prost(int64, optional, tag = "1")]
    pub id: Option<i64>,
    #[prost(oneof = "FeatureData", tags = "3, 4, 5")]
    pub feature_data: Option<FeatureData>,
}

/// `MapFeature.feature_data`; stop signs, crosswalks, speed bumps and driveways are not read.
#[derive(Clone, PartialEq, prost::Oneof)]
pub enum FeatureData {
    #[prost(message, tag = "3")]
    Lane(LaneCenter),
    #[prost(message, tag = "4")]
    RoadLine(RoadLine),
    #[prost(message, tag = "5")]
    RoadEdge(RoadEdge),
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct MapPoint {
    #[prost(double, optional, tag = "1")]
    pub x: Option<f64>,
    #[prost(double, optional, tag = "2")]
    pub y: Option<f64>,
    #[prost(double, optional, tag = "3")]
    pub z: Option<f64>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct BoundarySegment {
    /// Index into the lane's polyline where this boundary starts.
    #[prost(int32, optional, tag = "1")]
    pub lane_start_index: Option<i32>,
    #[prost(int32, optional, tag = "2")]
    pub lane_end_index: Option<i32>,
    /// A `RoadLine` or `RoadEdge` feature.
    #[prost(int64, optional, tag = "3")]
    pub boundary_feature_id: Option<i64>,
    /// `RoadLine.RoadLineType`; `TYPE_UNKNOWN` when the boundary is a road edge.
    #[prost(int32, optional, tag = "4")]
    pub boundary_type: Option<i32>,
}

/// Neighbours (fields 11, 12) are not declared: the canonical lane has no neighbour field.
#[derive(Clone, PartialEq, prost::Message)]
pub struct LaneCenter {
    #[prost(double, optional, tag = "1")]
    pub speed_limit_mph: Option<f64>,
    #[prost(int32, optional, tag = "2")]
    pub r#type: Option<i32>,
    #[prost(bool, optional, tag = "3")]
    pub interpolating: Option<bool>,
    #[prost(message, repeated, tag = "8")]
    pub polyline: Vec<MapPoint>,
    #[prost(int64, repeated, tag = "9")]
    pub entry_lanes: Vec<i64>,
    #[prost(int64, repeated, tag = "10")]
    pub exit_lanes: Vec<i64>,
    #[prost(message, repeated, tag = "13")]
    pub left_boundaries: Vec<BoundarySegment>,
    #[prost(message, repeated, tag = "14")]
    pub right_boundaries: Vec<BoundarySegment>,
}

/// The polyline is not declared: the canonical scenario has no road-line geometry, only the
/// boundary type a lane borrows from its line.
#[derive(Clone, PartialEq, prost::Message)]
pub struct RoadLine {
    #[prost(int32, optional, tag = "1")]
    pub r#type: Option<i32>,
}

#[derive(Clone, PartialEq, prost::Message)]
pub struct RoadEdge {
    #[prost(int32, optional, tag = "1")]
    pub r#type: Option<i32>,
}
