//! Analytic cost of the model: parameter count and forward FLOPs per sample, counted from the
//! config by mirroring the module structure (a test checks the parameter count against a built
//! var store). FLOPs are 2 x the multiply-accumulates of every linear layer and of the two
//! attention products (QK^T and AV); element-wise ops, norms, softmax and pooling are not counted,
//! so measured time per FLOP slightly overstates the matmul throughput.

use serde_json::json;

use super::decoder::{narrow_width, CHUNK_COEFFS};
use crate::config::{Config, DecoderKind, ScoreHeadKind, TrajectoryKind};
use crate::features::dims;

/// Per-module values (FLOPs per sample or parameter counts).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Breakdown {
    pub agent_encoder: f64,
    pub ego_encoder: f64,
    pub map_encoder: f64,
    pub route_encoder: f64,
    pub fusion: f64,
    pub decoder: f64,
}

impl Breakdown {
    pub fn total(&self) -> f64 {
        self.agent_encoder
            + self.ego_encoder
            + self.map_encoder
            + self.route_encoder
            + self.fusion
            + self.decoder
    }

    pub fn to_json(&self, scale: f64) -> serde_json::Value {
        json!({
            "agent_encoder": self.agent_encoder / scale,
            "ego_encoder": self.ego_encoder / scale,
            "map_encoder": self.map_encoder / scale,
            "route_encoder": self.route_encoder / scale,
            "fusion": self.fusion / scale,
            "decoder": self.decoder / scale,
        })
    }
}

/// Sizes the decoder works with.
struct Shape {
    d: f64,
    ff: f64,
    w: f64,
    chunk: f64,
    chunks: f64,
    modes: f64,
    actors: f64,
    levels: usize,
    single: bool,
    ar: bool,
    /// The score heads encode their trajectories (`model.score_head = "trajectory"`).
    score_traj: bool,
    /// The ego's score block (`model.score_head = "scene"`).
    score_scene: bool,
    /// Outputs of one autoregressive step, and of a one-shot head.
    ar_out: f64,
    one_shot_out: f64,
}

fn shape(cfg: &Config) -> Shape {
    let m = &cfg.model;
    let single = m.single_trajectory;
    let smooth = m.trajectory != TrajectoryKind::Absolute;
    Shape {
        d: m.dim as f64,
        ff: (m.dim * m.ff_mult) as f64,
        w: narrow_width(m.dim) as f64,
        chunk: m.ar_chunk as f64,
        chunks: (cfg.data.future / m.ar_chunk) as f64,
        modes: if single { 1.0 } else { m.modes as f64 },
        actors: if single {
            1.0
        } else {
            1.0 + cfg.data.agents as f64
        },
        levels: if single { 1 } else { m.decoder_levels.max(1) },
        single,
        ar: m.decoder == DecoderKind::Autoregressive,
        score_traj: m.score_head.sees_trajectory(),
        score_scene: !single && m.score_head == ScoreHeadKind::Scene,
        ar_out: if smooth {
            CHUNK_COEFFS as f64
        } else {
            2.0 * m.ar_chunk as f64
        },
        one_shot_out: if smooth {
            (CHUNK_COEFFS * cfg.data.future / m.ar_chunk) as f64
        } else {
            2.0 * cfg.data.future as f64
        },
    }
}

fn lin(i: f64, o: f64) -> f64 {
    i * o + o
}

fn mlp(i: f64, h: f64, o: f64) -> f64 {
    lin(i, h) + lin(h, o)
}

fn block_params(s: &Shape, cross: bool) -> f64 {
    let norms = if cross { 3.0 } else { 2.0 } * 2.0 * s.d;
    norms + 4.0 * s.d * s.d + 3.0 * s.d + mlp(s.d, s.ff, s.d)
}

fn head_params(s: &Shape, scored: bool) -> f64 {
    let traj = if s.ar {
        let prev = if s.chunks > 1.0 {
            lin(2.0 * s.chunk + 2.0, s.w)
        } else {
            0.0
        };
        lin(s.d, s.w) + prev + s.chunks * s.w + lin(s.w, s.w) + lin(s.w, s.ar_out)
    } else {
        mlp(s.d, s.d, s.one_shot_out)
    };
    let score = match (scored, s.score_traj) {
        (true, true) => lin(s.d, s.d) + s.d + future_encoder_params(s),
        (true, false) => lin(s.d, s.d) + s.d,
        (false, _) => 0.0,
    };
    traj + score
}

/// The trajectory encoder of decoder levels after the first (and of trajectory score heads).
fn future_encoder_params(s: &Shape) -> f64 {
    mlp(2.0 * s.chunk, s.w, s.w) + lin(s.w, s.d)
}

pub fn parameter_breakdown(cfg: &Config) -> Breakdown {
    let s = shape(cfg);
    let d = s.d;
    let ego_inputs = dims::EGO as f64;
    let ego_tokens = 7.0;
    let mut decoder = s.modes * d;
    for k in 0..s.levels {
        if k > 0 {
            decoder += future_encoder_params(&s) + block_params(&s, false);
        }
        decoder += block_params(&s, true) + head_params(&s, !s.single);
        if s.score_scene {
            decoder += block_params(&s, true);
        }
        if !s.single {
            decoder += head_params(&s, true);
        }
    }
    Breakdown {
        agent_encoder: mlp(dims::AGENT as f64, d, d),
        ego_encoder: ego_inputs * d
            + ego_tokens * d
            + ego_tokens * d
            + 2.0 * d
            + d
            + 4.0 * d * d
            + 3.0 * d
            + mlp(d, d, d),
        map_encoder: mlp(dims::LANE as f64, d, d),
        route_encoder: mlp(dims::ROUTE as f64, d, d),
        fusion: 4.0 * d + cfg.model.encoder_layers as f64 * block_params(&s, false) + 2.0 * d,
        decoder,
    }
}

pub fn parameter_count(cfg: &Config) -> u64 {
    parameter_breakdown(cfg).total() as u64
}

/// Multiply-accumulates of one attention block: `lq` queries over `lk` keys, with FF on queries.
fn block_macs(s: &Shape, lq: f64, lk: f64) -> f64 {
    let proj = lq * s.d * s.d * 2.0 + lk * s.d * s.d * 2.0;
    proj + 2.0 * lq * lk * s.d + 2.0 * lq * s.d * s.ff
}

pub fn forward_flops(cfg: &Config) -> Breakdown {
    let s = shape(cfg);
    let dc = &cfg.data;
    let d = s.d;
    let mlp_macs = |rows: f64, i: f64| rows * (i * d + d * d);
    let tokens = 2.0 + (dc.agents + dc.lanes) as f64;
    let q = s.actors * s.modes;
    let future_encoder_macs =
        |rows: f64| rows * s.chunks * (2.0 * s.chunk * s.w + s.w * s.w) + rows * s.w * d;
    let head_macs = |rows: f64, scored: bool| {
        let traj = if s.ar {
            rows * (d * s.w
                + s.chunks * (s.w * s.w + s.w * s.ar_out)
                + (s.chunks - 1.0) * (2.0 * s.chunk + 2.0) * s.w)
        } else {
            rows * (d * d + d * s.one_shot_out)
        };
        let encode = if s.score_traj {
            future_encoder_macs(rows)
        } else {
            0.0
        };
        traj + if scored {
            rows * (d * d + d) + encode
        } else {
            0.0
        }
    };
    let mut decoder = 0.0;
    for k in 0..s.levels {
        let mut keys = tokens;
        if k > 0 {
            decoder += future_encoder_macs(q);
            decoder += block_macs(&s, s.actors, s.actors);
            keys += s.actors;
        }
        decoder += block_macs(&s, q, keys) + head_macs(q, !s.single);
        if s.score_scene {
            decoder += block_macs(&s, s.modes, keys);
        }
    }
    let ego_tokens = 7.0;
    let macs = Breakdown {
        agent_encoder: mlp_macs((dc.agents * (dc.history + 1)) as f64, dims::AGENT as f64),
        ego_encoder: dims::EGO as f64 * d
            + 2.0 * d * d
            + 2.0 * ego_tokens * d * d
            + 2.0 * ego_tokens * d
            + 2.0 * d * d,
        map_encoder: mlp_macs((dc.lanes * dc.lane_points) as f64, dims::LANE as f64),
        route_encoder: mlp_macs(dc.route_points as f64, dims::ROUTE as f64),
        fusion: cfg.model.encoder_layers as f64 * block_macs(&s, tokens, tokens),
        decoder,
    };
    Breakdown {
        agent_encoder: 2.0 * macs.agent_encoder,
        ego_encoder: 2.0 * macs.ego_encoder,
        map_encoder: 2.0 * macs.map_encoder,
        route_encoder: 2.0 * macs.route_encoder,
        fusion: 2.0 * macs.fusion,
        decoder: 2.0 * macs.decoder,
    }
}

/// For `planmae inspect --model CONFIG --json`.
pub fn model_summary(cfg: &Config) -> serde_json::Value {
    let fwd = forward_flops(cfg);
    let params = parameter_breakdown(cfg);
    json!({
        "config": cfg.name,
        "parameters": parameter_count(cfg),
        "parameters_by_module": params.to_json(1.0),
        "forward_gflops_per_sample": fwd.total() / 1e9,
        "train_step_gflops_per_sample": 3.0 * fwd.total() / 1e9,
        "forward_gflops_by_module": fwd.to_json(1e9),
        "decoder": cfg.model.decoder,
        "single_trajectory": cfg.model.single_trajectory,
        "flops_method": "analytic: 2 x multiply-accumulates of linear layers and attention products; \
                         element-wise ops, norms, softmax and pooling not counted; train step = 3 x forward",
    })
}
