//! The typed batch every model, loss and metric consumes. Shapes use B = batch, N = agents,
//! H = T_h + 1 history frames, F = T_f future frames, M = lanes, P = lane points, R = route points.
//! Masks are Bool, true = real data; padded entries hold zeros.

use tch::{Device, Kind, Tensor};

use crate::config::DataConfig;
use crate::features::dims;

#[derive(Debug)]
pub struct Batch {
    /// [B, D_e] ego state at the current frame (features::ego_state documents the columns).
    pub ego_state: Tensor,
    /// [B] true for every real sample (all are; kept for uniformity with the shard layout).
    pub ego_state_mask: Tensor,
    /// [B, N, H, D_n] agent histories in the ego frame.
    pub agents: Tensor,
    /// [B, N, H] frame valid.
    pub agents_mask: Tensor,
    /// [B, M, P, D_m] lane segments.
    pub map: Tensor,
    /// [B, M, P] point valid.
    pub map_mask: Tensor,
    /// [B, R, D_r] navigation route (x, y, heading).
    pub route: Tensor,
    /// [B, R]
    pub route_mask: Tensor,
    /// [B, F, 3] ego future (x, y, heading) in the ego frame: the planning label.
    pub ego_future: Tensor,
    /// [B, F]
    pub ego_future_mask: Tensor,
    /// [B, N, F, 3] agents' futures: the prediction label.
    pub agents_future: Tensor,
    /// [B, N, F]
    pub agents_future_mask: Tensor,
    /// [B, H, D_e] the ego's own history, same columns as `ego_state`; ETR only, never a model
    /// input in fine-tuning (the paper excludes it to avoid the copycat problem).
    pub ego_history: Tensor,
    /// [B, H]
    pub ego_history_mask: Tensor,
}

/// The tensor names as stored in shards and listed in `manifest.json`, in order.
pub const TENSOR_NAMES: [&str; 14] = [
    "ego_state",
    "ego_state_mask",
    "agents",
    "agents_mask",
    "map",
    "map_mask",
    "route",
    "route_mask",
    "ego_future",
    "ego_future_mask",
    "agents_future",
    "agents_future_mask",
    "ego_history",
    "ego_history_mask",
];

/// Per-sample shape of each tensor in [`TENSOR_NAMES`] order.
pub fn sample_shapes(d: &DataConfig) -> Vec<(&'static str, Vec<i64>)> {
    let (n, h, f) = (d.agents as i64, d.history as i64 + 1, d.future as i64);
    let (m, p, r) = (d.lanes as i64, d.lane_points as i64, d.route_points as i64);
    let e = dims::EGO as i64;
    vec![
        ("ego_state", vec![e]),
        ("ego_state_mask", vec![]),
        ("agents", vec![n, h, dims::AGENT as i64]),
        ("agents_mask", vec![n, h]),
        ("map", vec![m, p, dims::LANE as i64]),
        ("map_mask", vec![m, p]),
        ("route", vec![r, dims::ROUTE as i64]),
        ("route_mask", vec![r]),
        ("ego_future", vec![f, 3]),
        ("ego_future_mask", vec![f]),
        ("agents_future", vec![n, f, 3]),
        ("agents_future_mask", vec![n, f]),
        ("ego_history", vec![h, e]),
        ("ego_history_mask", vec![h]),
    ]
}

impl Batch {
    pub fn size(&self) -> i64 {
        self.ego_state.size()[0]
    }

    pub fn to_device(&self, device: Device) -> Batch {
        self.map_tensors(|t| t.to_device(device))
    }

    /// Applies `f` to every tensor (device moves, index selection, narrowing).
    pub fn map_tensors(&self, f: impl Fn(&Tensor) -> Tensor) -> Batch {
        Batch {
            ego_state: f(&self.ego_state),
            ego_state_mask: f(&self.ego_state_mask),
            agents: f(&self.agents),
            agents_mask: f(&self.agents_mask),
            map: f(&self.map),
            map_mask: f(&self.map_mask),
            route: f(&self.route),
            route_mask: f(&self.route_mask),
            ego_future: f(&self.ego_future),
            ego_future_mask: f(&self.ego_future_mask),
            agents_future: f(&self.agents_future),
            agents_future_mask: f(&self.agents_future_mask),
            ego_history: f(&self.ego_history),
            ego_history_mask: f(&self.ego_history_mask),
        }
    }

    /// The tensors with their shard names, in [`TENSOR_NAMES`] order.
    pub fn named(&self) -> [(&'static str, &Tensor); 14] {
        [
            ("ego_state", &self.ego_state),
            ("ego_state_mask", &self.ego_state_mask),
            ("agents", &self.agents),
            ("agents_mask", &self.agents_mask),
            ("map", &self.map),
            ("map_mask", &self.map_mask),
            ("route", &self.route),
            ("route_mask", &self.route_mask),
            ("ego_future", &self.ego_future),
            ("ego_future_mask", &self.ego_future_mask),
            ("agents_future", &self.agents_future),
            ("agents_future_mask", &self.agents_future_mask),
            ("ego_history", &self.ego_history),
            ("ego_history_mask", &self.ego_history_mask),
        ]
    }

    /// Builds a batch from tensors in [`TENSOR_NAMES`] order (masks converted to Bool).
    pub fn from_ordered(mut t: Vec<Tensor>) -> Batch {
        assert_eq!(t.len(), 14, "a batch has 14 tensors");
        let mut next = |mask: bool| {
            let x = t.remove(0);
            if mask {
                x.to_kind(Kind::Bool)
            } else {
                x.to_kind(Kind::Float)
            }
        };
        Batch {
            ego_state: next(false),
            ego_state_mask: next(true),
            agents: next(false),
            agents_mask: next(true),
            map: next(false),
            map_mask: next(true),
            route: next(false),
            route_mask: next(true),
            ego_future: next(false),
            ego_future_mask: next(true),
            agents_future: next(false),
            agents_future_mask: next(true),
            ego_history: next(false),
            ego_history_mask: next(true),
        }
    }

    /// A batch of one from an extracted sample (what `pack` would have stored for it).
    pub fn from_sample(s: &crate::features::extract::Sample, d: &DataConfig) -> Batch {
        let f = |v: &[f32], shape: &[i64]| {
            let mut full = vec![1];
            full.extend_from_slice(shape);
            Tensor::from_slice(v).view(full.as_slice())
        };
        let m = |v: &[u8], shape: &[i64]| {
            let mut full = vec![1];
            full.extend_from_slice(shape);
            Tensor::from_slice(v).view(full.as_slice())
        };
        let shapes = sample_shapes(d);
        let sh = |k: usize| shapes[k].1.clone();
        Batch::from_ordered(vec![
            f(&s.ego_state, &sh(0)),
            Tensor::from_slice(&[1u8]),
            f(&s.agents, &sh(2)),
            m(&s.agents_mask, &sh(3)),
            f(&s.map, &sh(4)),
            m(&s.map_mask, &sh(5)),
            f(&s.route, &sh(6)),
            m(&s.route_mask, &sh(7)),
            f(&s.ego_future, &sh(8)),
            m(&s.ego_future_mask, &sh(9)),
            f(&s.agents_future, &sh(10)),
            m(&s.agents_future_mask, &sh(11)),
            f(&s.ego_history, &sh(12)),
            m(&s.ego_history_mask, &sh(13)),
        ])
    }

    /// A random batch of the configured shapes with plausible magnitudes and random padding, for
    /// benchmarks and model tests. Deterministic for a seed.
    pub fn random(d: &DataConfig, batch: i64, seed: i64, device: Device) -> Batch {
        tch::manual_seed(seed);
        let opts = (Kind::Float, device);
        let shapes = sample_shapes(d);
        let mut ts = Vec::with_capacity(14);
        for (name, shape) in &shapes {
            let mut full = vec![batch];
            full.extend(shape);
            let t = if name.ends_with("_mask") {
                if *name == "ego_state_mask" {
                    Tensor::ones(full.as_slice(), opts)
                } else {
                    Tensor::rand(full.as_slice(), opts)
                        .lt(0.8)
                        .to_kind(Kind::Float)
                }
            } else {
                Tensor::randn(full.as_slice(), opts) * 10.0
            };
            ts.push(t);
        }
        let b = Batch::from_ordered(ts);
        // Zero what the masks say is padding, as shards do.
        let zero = |x: &Tensor, m: &Tensor| x * m.unsqueeze(-1).to_kind(Kind::Float);
        Batch {
            agents: zero(&b.agents, &b.agents_mask),
            map: zero(&b.map, &b.map_mask),
            route: zero(&b.route, &b.route_mask),
            ego_future: zero(&b.ego_future, &b.ego_future_mask),
            agents_future: zero(&b.agents_future, &b.agents_future_mask),
            ego_history: zero(&b.ego_history, &b.ego_history_mask),
            ..b
        }
    }
}
