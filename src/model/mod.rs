//! The integrated prediction and planning model (paper, "Model for Integrated Prediction and
//! Planning"): element encoders -> fusion encoder -> GameFormer-style level decoder.
//!
//! Var-store paths are stable so that pretrained encoders load into a fine-tune model by name:
//! `agent_encoder`, `ego_encoder`, `map_encoder`, `route_encoder`, `fusion`, `decoder`.

pub mod decoder;
pub mod dropout;
pub mod ego;
pub mod encoders;
pub mod flops;
pub mod fusion;
pub mod kinematic;
pub mod layers;
pub mod loss;
pub mod pool;

use tch::{nn, Tensor};

use crate::config::{Config, TrajectoryKind};
use crate::data::batch::Batch;
use crate::features::dims;

pub use decoder::{Decoder, LevelOutput, ModelOutput};
pub use ego::EgoStateEncoder;
pub use encoders::PolylineEncoder;
pub use fusion::{FusionEncoder, SceneEncoding, SceneParts};
pub use loss::{finetune_loss, finetune_loss_with, FinetuneLoss, LossOptions};

/// Input column divisors (features::mod layouts): positions /50 m, directions 1, velocities
/// /10 m/s, accelerations /5 m/s^2, sizes /5 m, own-frame offsets /20 m, codes by their largest
/// value (lane type 3, boundary 7, signal 3), route heading /pi.
pub const AGENT_SCALE: [f32; 13] = [50., 50., 1., 1., 10., 10., 5., 5., 5., 5., 5., 20., 20.];
pub const LANE_SCALE: [f32; 8] = [50., 50., 1., 1., 3., 7., 7., 3.];
pub const ROUTE_SCALE: [f32; 3] = [50., 50., std::f32::consts::PI];

#[derive(Debug)]
pub struct PlanModel {
    pub agent_encoder: PolylineEncoder,
    pub ego_encoder: EgoStateEncoder,
    pub map_encoder: PolylineEncoder,
    pub route_encoder: PolylineEncoder,
    pub fusion: FusionEncoder,
    pub decoder: Decoder,
    trajectory: TrajectoryKind,
    future: i64,
    dt: f64,
}

impl PlanModel {
    pub fn new(p: &nn::Path, cfg: &Config) -> Self {
        let m = &cfg.model;
        let d = m.dim as i64;
        Self {
            agent_encoder: PolylineEncoder::with_scale(
                &(p / "agent_encoder"),
                dims::AGENT as i64,
                d,
                &AGENT_SCALE,
            ),
            ego_encoder: EgoStateEncoder::new(
                &(p / "ego_encoder"),
                d,
                m.heads as i64,
                m.state_dropout,
            ),
            map_encoder: PolylineEncoder::with_scale(
                &(p / "map_encoder"),
                dims::LANE as i64,
                d,
                &LANE_SCALE,
            ),
            route_encoder: PolylineEncoder::with_scale(
                &(p / "route_encoder"),
                dims::ROUTE as i64,
                d,
                &ROUTE_SCALE,
            ),
            fusion: FusionEncoder::new(&(p / "fusion"), m),
            decoder: Decoder::new(&(p / "decoder"), cfg),
            trajectory: m.trajectory,
            future: cfg.data.future as i64,
            dt: cfg.data.dt,
        }
    }

    // agents: [B, N, H, D_n], mask: [B, N, H] -> [B, N, D]
    pub fn encode_agents(&self, agents: &Tensor, mask: &Tensor) -> Tensor {
        self.agent_encoder.forward(agents, mask)
    }

    // map: [B, M, P, D_m], mask: [B, M, P] -> [B, M, D]
    pub fn encode_map(&self, map: &Tensor, mask: &Tensor) -> Tensor {
        self.map_encoder.forward(map, mask)
    }

    // route: [B, R, D_r], mask: [B, R] -> [B, 1, D]
    pub fn encode_route(&self, route: &Tensor, mask: &Tensor) -> Tensor {
        self.route_encoder
            .forward(&route.unsqueeze(1), &mask.unsqueeze(1))
    }

    /// State dropout applies only when `train`.
    // ego_state: [B, D_e] -> [B, 1, D]
    pub fn encode_ego_state(&self, ego_state: &Tensor, train: bool) -> Tensor {
        self.ego_encoder.forward(ego_state, train)
    }

    /// All element encoders on a batch.
    pub fn encode(&self, batch: &Batch, train: bool) -> SceneParts {
        SceneParts {
            ego: self.encode_ego_state(&batch.ego_state, train),
            agents: self.encode_agents(&batch.agents, &batch.agents_mask),
            agents_valid: batch.agents_mask.any_dim(-1, false),
            map: self.encode_map(&batch.map, &batch.map_mask),
            map_valid: batch.map_mask.any_dim(-1, false),
            route: self.encode_route(&batch.route, &batch.route_mask),
        }
    }

    pub fn fuse(&self, parts: &SceneParts, train: bool) -> SceneEncoding {
        self.fusion.forward(parts, train)
    }

    /// What each actor's trajectory is relative to (`model.trajectory`): its current position
    /// held, or its constant-velocity extrapolation. The ego's comes from `ego_state`, which a
    /// fine-tune may have perturbed: the plan then starts from the perturbed state.
    // -> [B, 1 + N, T_f, 2] in the ego frame, the ego first
    pub fn anchors(&self, batch: &Batch) -> Tensor {
        let s = kinematic::ActorStates::from_batch(batch);
        match self.trajectory {
            TrajectoryKind::Absolute => s
                .position
                .unsqueeze(2)
                .expand([-1, -1, self.future, -1], false),
            TrajectoryKind::Anchored => kinematic::constant_velocity(&s, self.future, self.dt),
            TrajectoryKind::RouteAnchored => {
                let cv = kinematic::constant_velocity(&s, self.future, self.dt);
                let n = cv.size()[1] - 1;
                let ego = kinematic::ego_along_route(batch, &s, self.future, self.dt);
                Tensor::cat(&[ego.unsqueeze(1), cv.narrow(1, 1, n)], 1)
            }
        }
    }

    // anchors: [B, 1 + N, T_f, 2] (`anchors`)
    pub fn decode(&self, scene: &SceneEncoding, anchors: &Tensor, train: bool) -> ModelOutput {
        self.decoder.forward(scene, anchors, train)
    }

    pub fn forward(&self, batch: &Batch, train: bool) -> ModelOutput {
        let scene = self.fuse(&self.encode(batch, train), train);
        self.decode(&scene, &self.anchors(batch), train)
    }
}

/// For a model that will only plan from now on, in bf16: stores every linear layer's weight
/// and bias in bf16 once. Autocast casts those fp32 parameters to bf16 in every forward (a
/// region's cache lives one region), which at batch 1 was ~15 % of a `paper` plan (1,200
/// casts a forward); a parameter already bf16 is not cast again, and the values are the ones
/// autocast would have made, so the outputs are the same to the bit. Norms, embeddings, the
/// narrow modules that plan in fp32 ([`decoder::plans_in_fp32`]) and every other parameter
/// stay fp32. Returns how many tensors it converted. The model must not
/// train or be saved afterwards (its master weights are gone).
pub fn store_linear_weights_bf16(vs: &nn::VarStore) -> usize {
    let vars = vs.variables();
    let mut n = 0;
    tch::no_grad(|| {
        for (name, w) in &vars {
            let Some(layer) = name.strip_suffix(".weight") else {
                continue;
            };
            // nn::linear's weight is the only 2-D `.weight` the model has (norms' are 1-D).
            if w.dim() != 2 || w.kind() != tch::Kind::Float || decoder::plans_in_fp32(name) {
                continue;
            }
            let bias = vars.get(&format!("{layer}.bias"));
            for t in std::iter::once(w).chain(bias) {
                let mut t = t.shallow_clone();
                t.set_data(&t.to_kind(tch::Kind::BFloat16));
                n += 1;
            }
        }
    });
    n
}
