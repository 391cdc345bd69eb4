//! Level decoder (paper, "Decoder"; GameFormer `model/modules.py`). m learned mode embeddings
//! added to each actor's fused encoding form the level-0 queries [B, A, m, D] (A = 1 + N: the
//! ego, then the agents); every level refines them by cross-attention over the scene and decodes
//! trajectories and scores with separate planning (ego) and prediction (agents) heads.
//!
//! Level k > 0 follows GameFormer: each actor's level k-1 trajectories are encoded (a narrow MLP
//! per chunk of points, max over time, then a projection to D), averaged with the softmax of its scores,
//! mixed across actors by one self-attention block and appended to the scene keys. An actor's
//! queries do not see its own appended future, and the query becomes the previous content plus
//! the actor's own per-mode future encoding.
//!
//! Autoregressive decoding (the paper's "sequence generated thus far") runs in chunks of
//! `ar_chunk` points: a chunk is an MLP of width W = max(D/4, 32) over a projection of the query,
//! a learned chunk-index embedding and the previous chunk with the last point generated, so the
//! recurrence lives in a narrow state and costs less than a one-shot D -> D -> 2 T_f head (see
//! `flops.rs`). Trajectories are produced relative to each actor's anchor and returned in the ego
//! frame. With `model.trajectory = "absolute"` the anchor is the actor's current position (the
//! ego frame origin for the ego, the last valid history position for an agent) and the heads
//! output positions. With `"anchored"` / `"route_anchored"` it is a kinematic extrapolation
//! (`model::kinematic`) and the heads output a smooth residual: per chunk, the residual position
//! and velocity at the chunk's end, joined to the previous chunk's end (the current frame at
//! rest for the first) by a cubic Hermite segment. So a plan starts at the actor's own
//! velocity, position and velocity are continuous, there is no point-to-point zig-zag, and an
//! untrained head plans the anchor.
//!
//! `single_trajectory` (the paper's Vanilla IL baseline) is one level, one mode, ego only: no
//! prediction head and no score head; its agent outputs have zero modes and its ego score is a
//! constant zero.

use tch::nn::{self, Module};
use tch::{Kind, Tensor};

use super::fusion::SceneEncoding;
use super::layers::{Block, Mlp};
use crate::config::{Config, DecoderKind, TrajectoryKind};

/// One decoder level's outputs, in the ego frame.
#[derive(Debug)]
pub struct LevelOutput {
    /// [B, m, T_f, 2]
    pub ego_traj: Tensor,
    /// [B, m] logits
    pub ego_scores: Tensor,
    /// [B, N, m, T_f, 2] (m = 0 for single-trajectory models)
    pub agents_traj: Tensor,
    /// [B, N, m] logits
    pub agents_scores: Tensor,
}

#[derive(Debug)]
pub struct ModelOutput {
    /// One entry per decoder level, the last being the model's answer.
    pub levels: Vec<LevelOutput>,
}

impl ModelOutput {
    pub fn last(&self) -> &LevelOutput {
        self.levels
            .last()
            .expect("a model has at least one decoder level")
    }
}

/// Trajectory heads output tens of metres: a unit head output is this many metres, so an
/// initialised head starts near zero displacement instead of far off.
const OUTPUT_SCALE: f64 = 10.0;
/// Anchored heads: a unit velocity output is this many metres per frame (10 m/s at 10 Hz).
const VEL_SCALE: f64 = 1.0;
/// Outputs of one chunk of an anchored head: the residual position at the chunk's end (x, y,
/// in units of `OUTPUT_SCALE` metres) and the residual velocity there (x, y).
pub const CHUNK_COEFFS: usize = 4;

/// The frames of one chunk of `chunk` frames as a cubic Hermite segment from position `p0`
/// with velocity `v0` (metres/frame) to `p1` with `v1` ([.., 2] each), at tau = k / chunk,
/// k = 1..=chunk -> [.., chunk, 2]. Knots carry both, so consecutive chunks join with equal
/// position and velocity (C1), and each output moves only the frames near its knot, which
/// keeps the gradients as well-conditioned as for plain positions.
fn hermite_chunk(p0: &Tensor, v0: &Tensor, p1: &Tensor, v1: &Tensor, chunk: i64) -> Tensor {
    let tau = (Tensor::arange_start(1, chunk + 1, (Kind::Float, p0.device())) / chunk as f64)
        .unsqueeze(-1); // [chunk, 1]
    let (t2, t3) = (tau.square(), tau.pow_tensor_scalar(3));
    let h00 = &t3 * 2.0 - &t2 * 3.0 + 1.0;
    let h10 = &t3 - &t2 * 2.0 + &tau;
    let h01 = &t2 * 3.0 - &t3 * 2.0;
    let h11 = &t3 - &t2;
    let c = chunk as f64;
    p0.unsqueeze(-2) * h00
        + (v0 * c).unsqueeze(-2) * h10
        + p1.unsqueeze(-2) * h01
        + (v1 * c).unsqueeze(-2) * h11
}

/// Splits anchored-head outputs [.., 4] into the knot's position and velocity.
fn knot(raw: &Tensor) -> (Tensor, Tensor) {
    (
        raw.narrow(-1, 0, 2) * OUTPUT_SCALE,
        raw.narrow(-1, 2, 2) * VEL_SCALE,
    )
}

/// The previous level's trajectories enter the trajectory encoder divided by this (metres).
const TRAJ_INPUT_SCALE: f64 = 50.0;

/// Shrinks a fresh output layer 10x: the first trajectories stay within metres of the actor,
/// and the chunk recurrence (whose input is its own output) starts with a gain well below one.
fn small_init(l: nn::Linear) -> nn::Linear {
    scaled_init(l, 0.1)
}

/// Anchored heads start 1000x below the default initialisation (and with a zero bias): a fresh
/// model's trajectories are then its anchors to within centimetres, while the modes still
/// differ a little, so winner-take-all training spreads them from the first step.
const ANCHORED_INIT: f64 = 0.001;

fn scaled_init(l: nn::Linear, factor: f64) -> nn::Linear {
    tch::no_grad(|| {
        let _ = l.ws.shallow_clone().g_mul_scalar_(factor);
        if factor < 0.1 {
            if let Some(b) = &l.bs {
                let _ = b.shallow_clone().zero_();
            }
        }
    });
    l
}

/// Width of the narrow autoregressive state and of the trajectory encoder.
pub fn narrow_width(dim: usize) -> usize {
    (dim / 4).max(32)
}

#[derive(Debug)]
struct ArHead {
    context: nn::Linear,
    prev: Option<nn::Linear>,
    step: Tensor,
    hidden: nn::Linear,
    out: nn::Linear,
    chunk: i64,
    chunks: i64,
    integrate: bool,
}

impl ArHead {
    fn new(p: &nn::Path, dim: i64, width: i64, future: i64, chunk: i64, integrate: bool) -> Self {
        let chunks = future / chunk;
        let lin = |name: &str, i: i64, o: i64| nn::linear(p / name, i, o, Default::default());
        Self {
            context: lin("context", dim, width),
            prev: (chunks > 1).then(|| lin("prev", 2 * chunk + 2, width)),
            step: p.randn("step_embed", &[chunks, width], 0.0, 0.02),
            hidden: lin("hidden", width, width),
            out: if integrate {
                scaled_init(lin("out", width, CHUNK_COEFFS as i64), ANCHORED_INIT)
            } else {
                small_init(lin("out", width, 2 * chunk))
            },
            chunk,
            chunks,
            integrate,
        }
    }

    // q: [.., D] -> [.., T_f, 2]
    fn forward(&self, q: &Tensor) -> Tensor {
        let lead = &q.size()[..q.dim() - 1];
        let with = |tail: &[i64]| [lead, tail].concat();
        let ctx = self.context.forward(q);
        let opts = (q.kind(), q.device());
        let mut last = Tensor::zeros(with(&[2]).as_slice(), opts);
        let mut prev = Tensor::zeros(with(&[2 * self.chunk]).as_slice(), opts);
        let mut vel = Tensor::zeros(with(&[2]).as_slice(), opts);
        let mut points = Vec::with_capacity(self.chunks as usize);
        for c in 0..self.chunks {
            let h = &ctx + self.step.get(c);
            let h = match (&self.prev, c > 0) {
                (Some(prev_proj), true) => {
                    h + prev_proj.forward(&(Tensor::cat(&[&prev, &last], -1) / TRAJ_INPUT_SCALE))
                }
                _ => h,
            };
            let h = self.hidden.forward(&h.relu()).relu();
            let raw = self.out.forward(&h);
            let pts = if self.integrate {
                let (dp, v1) = knot(&raw);
                let p1 = &last + dp;
                let pts = hermite_chunk(&last, &vel, &p1, &v1, self.chunk);
                vel = v1;
                pts
            } else {
                last.unsqueeze(-2) + raw.view(with(&[self.chunk, 2]).as_slice()) * OUTPUT_SCALE
            };
            last = pts.select(-2, self.chunk - 1);
            prev = (&pts - last.unsqueeze(-2)).flatten(-2, -1);
            points.push(pts);
        }
        Tensor::cat(&points, -2)
    }
}

#[derive(Debug)]
enum TrajHead {
    OneShot(Mlp),
    Autoregressive(ArHead),
}

impl TrajHead {
    // q: [.., D] -> [.., T_f, 2]
    fn forward(&self, q: &Tensor, future: i64, integrate: bool, chunk: i64) -> Tensor {
        match self {
            TrajHead::OneShot(mlp) => {
                let lead = &q.size()[..q.dim() - 1];
                let raw = mlp.forward(q);
                if integrate {
                    // All knots at once (positions relative to the actor's anchor), each chunk
                    // from the knot before it; the first from rest at the origin.
                    let chunks = future / chunk;
                    let coef = raw.view([lead, &[chunks, CHUNK_COEFFS as i64]].concat().as_slice());
                    let (p1, v1) = knot(&coef);
                    let shift = |x: &Tensor| {
                        Tensor::cat(
                            &[
                                &x.narrow(-2, 0, 1).zeros_like(),
                                &x.narrow(-2, 0, chunks - 1),
                            ],
                            -2,
                        )
                    };
                    hermite_chunk(&shift(&p1), &shift(&v1), &p1, &v1, chunk).flatten(-3, -2)
                } else {
                    raw.view([lead, &[future, 2]].concat().as_slice()) * OUTPUT_SCALE
                }
            }
            TrajHead::Autoregressive(ar) => ar.forward(q),
        }
    }
}

/// Trajectories and scores for one group of actors (planning or prediction).
#[derive(Debug)]
struct Head {
    traj: TrajHead,
    score: Option<Mlp>,
    future: i64,
    integrate: bool,
    chunk: i64,
}

impl Head {
    fn new(p: &nn::Path, cfg: &Config, scored: bool) -> Self {
        let d = cfg.model.dim as i64;
        let f = cfg.data.future as i64;
        let integrate = cfg.model.trajectory != TrajectoryKind::Absolute;
        let traj = match cfg.model.decoder {
            DecoderKind::OneShot => {
                let out = if integrate {
                    CHUNK_COEFFS as i64 * f / cfg.model.ar_chunk as i64
                } else {
                    2 * f
                };
                let mut mlp = Mlp::new(&(p / "traj"), d, d, out);
                if integrate {
                    mlp.fc2 = scaled_init(mlp.fc2, ANCHORED_INIT);
                }
                TrajHead::OneShot(mlp)
            }
            DecoderKind::Autoregressive => TrajHead::Autoregressive(ArHead::new(
                &(p / "traj"),
                d,
                narrow_width(cfg.model.dim) as i64,
                f,
                cfg.model.ar_chunk as i64,
                integrate,
            )),
        };
        let score = scored.then(|| Mlp::with_out_bias(&(p / "score"), d, d, 1, false));
        Self {
            traj,
            score,
            future: f,
            integrate,
            chunk: cfg.model.ar_chunk as i64,
        }
    }

    // content: [B, A, m, D] -> traj [B, A, m, T_f, 2] (actor frame), scores [B, A, m]
    fn forward(&self, content: &Tensor) -> (Tensor, Tensor) {
        // The query content grows through the residual levels; the heads see it normalised
        // (no affine parameters: the heads' own first layers provide the scale), so initial
        // trajectories are metres, not kilometres, and the autoregressive chunks stay stable.
        let d = *content.size().last().unwrap();
        let content = &content.layer_norm([d], None::<&Tensor>, None::<&Tensor>, 1e-5, false);
        let traj = self
            .traj
            .forward(content, self.future, self.integrate, self.chunk);
        let scores = match &self.score {
            Some(mlp) => mlp.forward(content).squeeze_dim(-1),
            None => content.zeros_like().select(-1, 0),
        };
        (traj, scores)
    }
}

/// Encodes trajectories: a narrow MLP per chunk of `ar_chunk` points, max over the chunks,
/// projection to D. Chunks rather than single points cut this encoder's cost ~5x (paper
/// config: 0.9 -> 0.2 GFLOP per sample) at no loss of temporal detail inside a chunk.
#[derive(Debug)]
struct FutureEncoder {
    chunk: Mlp,
    out: nn::Linear,
    chunk_len: i64,
}

impl FutureEncoder {
    fn new(p: &nn::Path, dim: i64, width: i64, chunk_len: i64) -> Self {
        Self {
            chunk: Mlp::new(&(p / "chunk"), 2 * chunk_len, width, width),
            out: nn::linear(p / "out", width, dim, Default::default()),
            chunk_len,
        }
    }

    // traj: [B, A, m, T_f, 2] -> [B, A, m, D]
    fn forward(&self, traj: &Tensor) -> Tensor {
        let (b, a, m, f, _) = traj.size5().unwrap();
        let chunks =
            traj.reshape([b, a, m, f / self.chunk_len, 2 * self.chunk_len]) / TRAJ_INPUT_SCALE;
        let (pooled, _) = self.chunk.forward(&chunks).max_dim(-2, false);
        self.out.forward(&pooled)
    }
}

#[derive(Debug)]
struct Level {
    /// Levels after the first: the trajectory encoder and the actor interaction block.
    interaction: Option<(FutureEncoder, Block)>,
    cross: Block,
    plan: Head,
    pred: Option<Head>,
}

#[derive(Debug)]
pub struct Decoder {
    mode_embed: Tensor,
    levels: Vec<Level>,
    modes: i64,
    single: bool,
}

impl Decoder {
    pub fn new(p: &nn::Path, cfg: &Config) -> Self {
        let mc = &cfg.model;
        let d = mc.dim as i64;
        let (heads, ff, drop) = (mc.heads as i64, mc.ff_mult as i64, mc.dropout);
        let single = mc.single_trajectory;
        let modes = if single { 1 } else { mc.modes as i64 };
        let n_levels = if single { 1 } else { mc.decoder_levels.max(1) };
        let width = narrow_width(mc.dim) as i64;
        let levels = (0..n_levels)
            .map(|k| {
                let lp = p / "levels" / k;
                Level {
                    interaction: (k > 0).then(|| {
                        (
                            FutureEncoder::new(
                                &(&lp / "future_encoder"),
                                d,
                                width,
                                mc.ar_chunk as i64,
                            ),
                            Block::new(&(&lp / "interaction"), d, heads, ff, drop, false),
                        )
                    }),
                    cross: Block::new(&(&lp / "cross"), d, heads, ff, drop, true),
                    plan: Head::new(&(&lp / "plan"), cfg, !single),
                    pred: (!single).then(|| Head::new(&(&lp / "pred"), cfg, true)),
                }
            })
            .collect();
        Self {
            mode_embed: p.randn("mode_embed", &[modes, d], 0.0, 1.0),
            levels,
            modes,
            single,
        }
    }

    /// `anchors` are where each actor's trajectory starts from, in the ego frame, the ego
    /// first ([`crate::model::PlanModel::anchors`]).
    // scene: [B, T, D]; anchors: [B, 1 + N, T_f, 2]
    pub fn forward(&self, scene: &SceneEncoding, anchors: &Tensor, train: bool) -> ModelOutput {
        let (b, t, d) = scene.tokens.size3().unwrap();
        let n = scene.agents;
        let m = self.modes;
        let (actors, actors_mask, anchor) = if self.single {
            (
                scene.tokens.narrow(1, 0, 1),
                scene.mask.narrow(1, 0, 1),
                anchors.narrow(1, 0, 1),
            )
        } else {
            (scene.actors(), scene.actors_mask(), anchors.shallow_clone())
        };
        let a = actors.size()[1];
        let q = a * m;
        // [B, A, 1, T_f, 2]
        let origin = anchor.unsqueeze(2);
        let scene_mask = scene.mask.view([b, 1, t]).expand([b, q, t], false);
        let not_own = Tensor::eye(a, (Kind::Bool, scene.tokens.device()))
            .logical_not()
            .repeat_interleave_self_int(m, 0, None);
        // [B, Q, A]
        let future_mask = actors_mask
            .view([b, 1, a])
            .logical_and(&not_own.unsqueeze(0));
        let actors_key_mask = actors_mask.view([b, 1, a]);

        let mut content = actors.unsqueeze(2) + self.mode_embed.view([1, 1, m, d]);
        let mut levels: Vec<LevelOutput> = Vec::with_capacity(self.levels.len());
        let mut prev: Option<(Tensor, Tensor)> = None;
        for level in &self.levels {
            let (keys, mask) = match (&level.interaction, &prev) {
                (Some((encoder, interaction)), Some((traj, scores))) => {
                    let fut = encoder.forward(traj);
                    let weights = scores.softmax(-1, Kind::Float).unsqueeze(-1);
                    let pooled = (&fut * weights).sum_dim_intlist(2, false, Kind::Float);
                    let mixed = interaction.forward(&pooled, None, &actors_key_mask, train);
                    content = &content + fut;
                    (
                        Tensor::cat(&[&scene.tokens, &mixed], 1),
                        Tensor::cat(&[&scene_mask, &future_mask], -1),
                    )
                }
                _ => (scene.tokens.shallow_clone(), scene_mask.shallow_clone()),
            };
            content = level
                .cross
                .forward(&content.view([b, q, d]), Some(&keys), &mask, train)
                .view([b, a, m, d]);
            let (ego_traj, ego_scores) = level.plan.forward(&content.narrow(1, 0, 1));
            let (traj, scores) = match &level.pred {
                Some(pred) => {
                    let (at, asc) = pred.forward(&content.narrow(1, 1, n));
                    (
                        Tensor::cat(&[ego_traj, at], 1),
                        Tensor::cat(&[ego_scores, asc], 1),
                    )
                }
                None => (ego_traj, ego_scores),
            };
            // [B, A, m, T_f, 2] in the ego frame
            let traj = traj + &origin;
            levels.push(split_actors(&traj, &scores, n, self.single));
            prev = Some((traj, scores));
        }
        ModelOutput { levels }
    }
}

/// Outputs are fp32 whatever the forward ran in (under bf16 autocast the score heads are bf16).
fn split_actors(traj: &Tensor, scores: &Tensor, n: i64, single: bool) -> LevelOutput {
    let (traj, scores) = (&traj.to_kind(Kind::Float), &scores.to_kind(Kind::Float));
    let ego_traj = traj.select(1, 0);
    let ego_scores = scores.select(1, 0);
    if single {
        let (b, _, f, c) = ego_traj.size4().unwrap();
        let opts = (Kind::Float, traj.device());
        return LevelOutput {
            ego_traj,
            ego_scores,
            agents_traj: Tensor::zeros([b, n, 0, f, c], opts),
            agents_scores: Tensor::zeros([b, n, 0], opts),
        };
    }
    LevelOutput {
        ego_traj,
        ego_scores,
        agents_traj: traj.narrow(1, 1, n),
        agents_scores: scores.narrow(1, 1, n),
    }
}
