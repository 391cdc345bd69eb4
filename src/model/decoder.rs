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
//! With `model.score_head = "trajectory"` a mode's score is the score MLP of its query plus an
//! encoding (the trajectory encoder's architecture, weights of its own) of the whole path the
//! mode decoded, detached: a query-only score must guess what the trajectory head will make of
//! the query, and on the demo it stayed near chance for the ego (see the README's recipe).
//! `"scene"` adds, for the ego only, one cross block in which that sum attends to the level's
//! keys before the score MLP, so the scored path meets the scene it has to fit.
//!
//! `single_trajectory` (the paper's Vanilla IL baseline) is one level, one mode, ego only: no
//! prediction head and no score head; its agent outputs have zero modes and its ego score is a
//! constant zero.

use tch::nn::{self, Module};
use tch::{Kind, Tensor};

use super::fusion::SceneEncoding;
use super::layers::{Block, Mlp};
use crate::autocast::Autocast;
use crate::config::{Config, DecoderKind, ScoreHeadKind, TrajectoryKind};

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

/// The cubic Hermite basis of a chunk of `chunk` frames, [4, chunk]: row i weighs knot value i
/// of (p0, v0, p1, v1) at tau = k / chunk, k = 1..=chunk, the velocity rows times `chunk` (the
/// knots' velocities are per frame). Computed here rather than with tensor ops because it is
/// the same for every chunk, level and batch.
fn hermite_basis(chunk: i64, device: tch::Device) -> Tensor {
    let c = chunk as f32;
    let mut rows = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    for k in 1..=chunk {
        let t = k as f32 / c;
        let (t2, t3) = (t * t, t * t * t);
        rows[0].push(2.0 * t3 - 3.0 * t2 + 1.0);
        rows[1].push((t3 - 2.0 * t2 + t) * c);
        rows[2].push(3.0 * t2 - 2.0 * t3);
        rows[3].push((t3 - t2) * c);
    }
    Tensor::from_slice(&rows.concat())
        .view([4, chunk])
        .to_device(device)
}

/// The frames of one chunk as a cubic Hermite segment from position `p0` with velocity `v0`
/// (metres/frame) to `p1` with `v1` ([.., 2] each), one product with `hermite_basis` ->
/// [.., chunk, 2]. Knots carry both, so consecutive chunks join with equal position and
/// velocity (C1), and each output moves only the frames near its knot, which keeps the
/// gradients as well-conditioned as for plain positions.
fn hermite_chunk(p0: &Tensor, v0: &Tensor, p1: &Tensor, v1: &Tensor, basis: &Tensor) -> Tensor {
    // [.., 2, 4] x [4, chunk], with autocast off: in bf16, positions of 100 m would round to
    // 0.4 m. (A broadcast product and a sum instead cost ~10 % of a cpu-small step.)
    let k = Tensor::stack(&[p0, v0, p1, v1], -1).to_kind(Kind::Float);
    let _fp32 = Autocast::suspend(k.device());
    k.matmul(basis).transpose(-1, -2)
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

/// Outside training, the narrow modules (the chunk recurrence and the trajectory encoders,
/// width W = max(D/4, 32)) run in fp32 inside a bf16 region: their products are a few rows by
/// W, where a bf16 product costs ~20 us of fixed overhead against ~5 us in fp32 on the
/// AVX512-BF16 CPU measured ([12, 64] x [64, 64]: 20.3 vs 5.5 us; even at [360, 64] x [64, 64]
/// 29.7 vs 21.8), and a `paper` plan makes ~300 of them. Training keeps bf16 there (its rows
/// are thousands). Returns the suspension (held while the module runs) and `x` in fp32.
fn narrow_fp32(x: &Tensor, planning: bool) -> (Option<Autocast>, Tensor) {
    if !planning {
        return (None, x.shallow_clone());
    }
    (Some(Autocast::suspend(x.device())), x.to_kind(Kind::Float))
}

/// Variables of the modules that [`narrow_fp32`] runs in fp32 when planning: what
/// [`crate::model::store_linear_weights_bf16`] leaves in fp32.
pub fn plans_in_fp32(var: &str) -> bool {
    const AR: [&str; 4] = [
        ".traj.context.",
        ".traj.prev.",
        ".traj.hidden.",
        ".traj.out.",
    ];
    var.contains(".score_traj.")
        || var.contains(".future_encoder.")
        || AR.iter().any(|l| var.contains(l))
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
        if !self.integrate {
            return self.forward_points(q);
        }
        let lead = &q.size()[..q.dim() - 1];
        let with = |tail: &[i64]| [lead, tail].concat();
        let ctx = self.context.forward(q);
        let opts = (q.kind(), q.device());
        let basis = hermite_basis(self.chunk, q.device());
        let prev_w = self.prev.as_ref().map(|l| self.knot_weight(l, &basis));
        let mut last = Tensor::zeros(with(&[2]).as_slice(), opts);
        let (mut v0, mut vel, mut dp) = (last.zeros_like(), last.zeros_like(), last.zeros_like());
        let (mut ends, mut vels) = (Vec::new(), Vec::new());
        for c in 0..self.chunks {
            let seen = match (&self.prev, &prev_w, c > 0) {
                (Some(l), Some(w), true) => {
                    let knots = Tensor::cat(&[&dp, &v0, &vel, &last], -1);
                    Some(knots.linear(w, l.bs.as_ref()))
                }
                _ => None,
            };
            let (step_dp, v1) = knot(&self.chunk_output(&ctx, c, seen));
            last = &last + &step_dp;
            (v0, vel, dp) = (vel, v1, step_dp);
            ends.push(last.shallow_clone());
            vels.push(vel.shallow_clone());
        }
        // Every chunk's segment at once: [.., C, 2] knots, each chunk from the one before it
        // (the first from rest at the origin).
        let (p1, v1) = (Tensor::stack(&ends, -2), Tensor::stack(&vels, -2));
        let shift = |x: &Tensor| {
            let rest = x.narrow(-2, 0, self.chunks - 1);
            Tensor::cat(&[&x.narrow(-2, 0, 1).zeros_like(), &rest], -2)
        };
        hermite_chunk(&shift(&p1), &shift(&v1), &p1, &v1, &basis).flatten(-3, -2)
    }

    /// One chunk's raw output from the context, its step embedding and what it sees of the
    /// chunk before (the `prev` layer's output; none for the first chunk): the body both
    /// recurrences share.
    // ctx: [.., W] -> [.., out]
    fn chunk_output(&self, ctx: &Tensor, c: i64, seen: Option<Tensor>) -> Tensor {
        let h = ctx + self.step.get(c);
        let h = match seen {
            Some(seen) => h + seen,
            None => h,
        };
        self.out.forward(&self.hidden.forward(&h.relu()).relu())
    }

    /// The `prev` layer's weight [W, 8] on the previous chunk's knots (dp, v0, v1, last) instead
    /// of its 2 * chunk + 2 inputs: the previous chunk's frames relative to its end are a linear
    /// function of those knots (the basis's position rows sum to one, so they are
    /// -dp * h00 + v0 * h10 + v1 * h11), which folds into the weight once a forward, so the
    /// loop computes no segment, only knots. The same function as the weight on the frames.
    fn knot_weight(&self, l: &nn::Linear, basis: &Tensor) -> Tensor {
        let _fp32 = Autocast::suspend(basis.device());
        let (w, c) = (l.ws.to_kind(Kind::Float), self.chunk);
        let width = w.size()[0];
        // [W, 2, chunk] x [chunk, 3] (the basis rows of p0, v0 and v1) -> [W, 2, 3]
        let rows = Tensor::stack(&[-basis.get(0), basis.get(1), basis.get(3)], 1);
        let frames = w.narrow(1, 0, 2 * c).view([width, c, 2]).transpose(1, 2);
        let folded = frames.matmul(&rows).transpose(1, 2).reshape([width, 6]);
        Tensor::cat(&[folded, w.narrow(1, 2 * c, 2)], 1) / TRAJ_INPUT_SCALE
    }

    /// Absolute heads: each chunk outputs its frames, the next chunk sees them.
    // q: [.., D] -> [.., T_f, 2]
    fn forward_points(&self, q: &Tensor) -> Tensor {
        let lead = q.size()[..q.dim() - 1].to_vec();
        let shape = [&lead[..], &[self.chunk, 2]].concat();
        self.recur_on_frames(q, |last, vel, raw| {
            let pts = last.unsqueeze(-2) + raw.view(shape.as_slice()) * OUTPUT_SCALE;
            (pts, vel.shallow_clone())
        })
    }

    /// The recurrence as first written for anchored heads, the previous chunk's frames
    /// computed in the loop: what `forward`'s folded weight must equal.
    #[cfg(test)]
    fn forward_frames(&self, q: &Tensor) -> Tensor {
        let basis = hermite_basis(self.chunk, q.device());
        self.recur_on_frames(q, |last, vel, raw| {
            let (dp, v1) = knot(raw);
            let p1 = last + dp;
            (hermite_chunk(last, vel, &p1, &v1, &basis), v1)
        })
    }

    /// The chunk loop on frames: `frames(last point, velocity there, raw output)` gives a
    /// chunk's frames [.., chunk, 2] and the velocity at its end; the next chunk sees those
    /// frames relative to their end, and the last point.
    // q: [.., D] -> [.., T_f, 2]
    fn recur_on_frames(
        &self,
        q: &Tensor,
        frames: impl Fn(&Tensor, &Tensor, &Tensor) -> (Tensor, Tensor),
    ) -> Tensor {
        let lead = &q.size()[..q.dim() - 1];
        let with = |tail: &[i64]| [lead, tail].concat();
        let ctx = self.context.forward(q);
        let opts = (q.kind(), q.device());
        let mut last = Tensor::zeros(with(&[2]).as_slice(), opts);
        let mut prev = Tensor::zeros(with(&[2 * self.chunk]).as_slice(), opts);
        let mut vel = last.zeros_like();
        let mut points = Vec::with_capacity(self.chunks as usize);
        for c in 0..self.chunks {
            let seen = match (&self.prev, c > 0) {
                (Some(prev_proj), true) => {
                    Some(prev_proj.forward(&(Tensor::cat(&[&prev, &last], -1) / TRAJ_INPUT_SCALE)))
                }
                _ => None,
            };
            let (pts, v) = frames(&last, &vel, &self.chunk_output(&ctx, c, seen));
            vel = v;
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
    /// `planning`: see [`narrow_fp32`].
    fn forward(
        &self,
        q: &Tensor,
        future: i64,
        integrate: bool,
        chunk: i64,
        planning: bool,
    ) -> Tensor {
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
                    let basis = hermite_basis(chunk, q.device());
                    hermite_chunk(&shift(&p1), &shift(&v1), &p1, &v1, &basis).flatten(-3, -2)
                } else {
                    raw.view([lead, &[future, 2]].concat().as_slice()) * OUTPUT_SCALE
                }
            }
            TrajHead::Autoregressive(ar) => {
                let (_fp32, q) = narrow_fp32(q, planning);
                ar.forward(&q)
            }
        }
    }
}

/// Trajectories and scores for one group of actors (planning or prediction).
#[derive(Debug)]
struct Head {
    traj: TrajHead,
    score: Option<Mlp>,
    /// `model.score_head = "trajectory"`: encodes the decoded trajectories for the scores.
    score_traj: Option<FutureEncoder>,
    /// `model.score_head = "scene"`, planning head only: the cross block in which each plan's
    /// query and path encoding attend to the level's keys before the score MLP.
    score_scene: Option<Block>,
    future: i64,
    integrate: bool,
    chunk: i64,
}

impl Head {
    /// `plan`: the ego's head (the only one a `"scene"` score head applies to).
    fn new(p: &nn::Path, cfg: &Config, scored: bool, plan: bool) -> Self {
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
        let score_traj = (scored && cfg.model.score_head.sees_trajectory()).then(|| {
            FutureEncoder::new(
                &(p / "score_traj"),
                d,
                narrow_width(cfg.model.dim) as i64,
                cfg.model.ar_chunk as i64,
            )
        });
        let mc = &cfg.model;
        let score_scene = (scored && plan && mc.score_head == ScoreHeadKind::Scene).then(|| {
            let (heads, ff) = (mc.heads as i64, mc.ff_mult as i64);
            Block::new(&(p / "score_scene"), d, heads, ff, mc.dropout, true)
        });
        Self {
            traj,
            score,
            score_traj,
            score_scene,
            future: f,
            integrate,
            chunk: cfg.model.ar_chunk as i64,
        }
    }

    // content: [V, m, D], anchor: [V, 1, T_f, 2] (ego frame), scene: the level's keys
    // [V, Lk, D] and their mask [V, m, Lk] for a `"scene"` score head (the ego's) ->
    // traj [V, m, T_f, 2] (relative to the anchor), scores [V, m]
    fn forward(
        &self,
        content: &Tensor,
        anchor: &Tensor,
        scene: Option<(&Tensor, &Tensor)>,
        train: bool,
    ) -> (Tensor, Tensor) {
        // The query content grows through the residual levels; the heads see it normalised
        // (no affine parameters: the heads' own first layers provide the scale), so initial
        // trajectories are metres, not kilometres, and the autoregressive chunks stay stable.
        let d = *content.size().last().unwrap();
        let content = &content.layer_norm([d], None::<&Tensor>, None::<&Tensor>, 1e-5, false);
        let traj = self
            .traj
            .forward(content, self.future, self.integrate, self.chunk, !train);
        let scores = match (&self.score, &self.score_traj) {
            // Detached: the score loss ranks the plans, it does not move them.
            // The whole path (anchor + residual) from the anchor's first frame, so the score
            // knows the speed even where state dropout hid it from the query.
            (Some(mlp), Some(enc)) => {
                let path = traj.detach() + (anchor - anchor.narrow(-2, 0, 1));
                let x = content + enc.forward(&path, !train);
                let x = match (&self.score_scene, scene) {
                    (Some(block), Some((keys, mask))) => block.forward(&x, Some(keys), mask, train),
                    _ => x,
                };
                mlp.forward(&x).squeeze_dim(-1)
            }
            (Some(mlp), None) => mlp.forward(content).squeeze_dim(-1),
            (None, _) => content.zeros_like().select(-1, 0),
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

    /// `planning`: see [`narrow_fp32`].
    // traj: [.., m, T_f, 2] -> [.., m, D]
    fn forward(&self, traj: &Tensor, planning: bool) -> Tensor {
        let (_fp32, traj) = narrow_fp32(traj, planning);
        let size = traj.size();
        let (lead, f) = (&size[..size.len() - 2], size[size.len() - 2]);
        let shape = [lead, &[f / self.chunk_len, 2 * self.chunk_len]].concat();
        let chunks = traj.reshape(shape.as_slice()) / TRAJ_INPUT_SCALE;
        let pooled = super::layers::max_pool(&self.chunk.forward(&chunks), -2);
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
                    plan: Head::new(&(&lp / "plan"), cfg, !single, true),
                    pred: (!single).then(|| Head::new(&(&lp / "pred"), cfg, true, false)),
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
    ///
    /// The per-query work (projections, feed-forward, heads, trajectory encoder) runs on the
    /// real actors' rows only, [V, m, D] with V = B egos then the valid agents: padded agent
    /// slots are most of a packed scene (6.8 % of the agent frames of the cpu reproduction's
    /// SUMO data are valid) and their outputs were masked anyway. Attention scatters the
    /// rows into the dense [B, A * m] query layout; the outputs are dense again, a padded
    /// agent's trajectory its anchor with zero scores.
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
        let dev = scene.tokens.device();
        let f = anchor.size()[2];
        // The real actors as flat indices into [B * A]: the B egos first (always real), then
        // the valid agents in order.
        let egos = Tensor::arange(b, (Kind::Int64, dev)) * a;
        let idx = if a > 1 {
            let k = actors_mask
                .narrow(1, 1, a - 1)
                .reshape([-1])
                .nonzero()
                .squeeze_dim(1);
            let agents = k.floor_divide_scalar(a - 1) * a + k.remainder(a - 1) + 1;
            Tensor::cat(&[&egos, &agents], 0)
        } else {
            egos
        };
        let v = idx.size()[0];
        // [V * m]: each real row's place in the dense [B * Q] query layout.
        let query_idx =
            (idx.unsqueeze(1) * m + Tensor::arange(m, (Kind::Int64, dev))).reshape([-1]);
        let rows = |x: &Tensor, width: &[i64]| {
            x.reshape([&[b * a][..], width].concat().as_slice())
                .index_select(0, &idx)
        };
        let dense = |x: &Tensor, width: &[i64]| {
            let shape = [&[b * a][..], width].concat();
            Tensor::zeros(shape.as_slice(), (x.kind(), dev)).index_copy(0, &idx, x)
        };
        // [V, 1, T_f, 2]
        let origin = rows(&anchor, &[f, 2]).unsqueeze(1);
        let scene_mask = scene.mask.view([b, 1, t]).expand([b, q, t], false);
        let not_own = Tensor::eye(a, (Kind::Bool, dev))
            .logical_not()
            .repeat_interleave_self_int(m, 0, None);
        // [B, Q, A]
        let future_mask = actors_mask
            .view([b, 1, a])
            .logical_and(&not_own.unsqueeze(0));
        let actors_key_mask = actors_mask.view([b, 1, a]);

        // [V, m, D]
        let mut content = rows(&actors, &[d]).unsqueeze(1) + self.mode_embed.view([1, m, d]);
        let mut levels: Vec<LevelOutput> = Vec::with_capacity(self.levels.len());
        let mut prev: Option<(Tensor, Tensor)> = None;
        for level in &self.levels {
            let (keys, mask) = match (&level.interaction, &prev) {
                (Some((encoder, interaction)), Some((traj, scores))) => {
                    let fut = encoder.forward(traj, !train);
                    let weights = scores.softmax(-1, Kind::Float).unsqueeze(-1);
                    let pooled = (&fut * weights).sum_dim_intlist(1, false, Kind::Float);
                    let pooled = dense(&pooled, &[d]).view([b, a, d]);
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
                .forward_rows(
                    &content.view([v * m, d]),
                    (&query_idx, b, q),
                    &keys,
                    &mask,
                    train,
                )
                .view([v, m, d]);
            // The B egos are the first rows, and the first m queries of each scene's Q.
            let (ego_traj, ego_scores) = level.plan.forward(
                &content.narrow(0, 0, b),
                &origin.narrow(0, 0, b),
                Some((&keys, &mask.narrow(1, 0, m))),
                train,
            );
            let (traj, scores) = match &level.pred {
                Some(pred) => {
                    let (at, asc) = pred.forward(
                        &content.narrow(0, b, v - b),
                        &origin.narrow(0, b, v - b),
                        None,
                        train,
                    );
                    (
                        Tensor::cat(&[ego_traj, at], 0),
                        Tensor::cat(&[ego_scores, asc], 0),
                    )
                }
                None => (ego_traj, ego_scores),
            };
            // [B, A, m, T_f, 2] and [V, m, T_f, 2] in the ego frame
            let full_traj = dense(&traj, &[m, f, 2]).view([b, a, m, f, 2]) + anchor.unsqueeze(2);
            let traj = traj + &origin;
            let full_scores = dense(&scores, &[m]).view([b, a, m]);
            levels.push(split_actors(&full_traj, &full_scores, n, self.single));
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The basis reproduces the cubic Hermite segment: a straight line at constant velocity
    /// stays one, a curve ends at its end knot, and leading dimensions pass through.
    #[test]
    fn hermite_chunk_hits_its_knots_and_keeps_a_line_straight() {
        let chunk = 10;
        let basis = hermite_basis(chunk, tch::Device::Cpu);
        let t = |v: &[f32]| Tensor::from_slice(v);
        // A line: from p0 = (0, 0) at velocity (1, 0.5) per frame to p1 = chunk * v.
        let (p0, v) = (t(&[0.0, 0.0]), t(&[1.0, 0.5]));
        let p1 = &v * chunk as f64;
        let pts = hermite_chunk(&p0, &v, &p1, &v, &basis);
        assert_eq!(pts.size(), vec![chunk, 2]);
        let expect = Tensor::arange_start(1, chunk + 1, (Kind::Float, tch::Device::Cpu))
            .unsqueeze(-1)
            * v.unsqueeze(0);
        let diff = (&pts - expect).abs().max().double_value(&[]);
        assert!(diff < 1e-5, "a line stays a line: {diff}");
        // A curve ends at its knot.
        let (p1, v1) = (t(&[4.0, -2.0]), t(&[0.3, 0.1]));
        let pts = hermite_chunk(&p0, &t(&[0.0, 0.0]), &p1, &v1, &basis);
        let end = pts.select(0, chunk - 1);
        assert!((&end - &p1).abs().max().double_value(&[]) < 1e-6);
        // Batched: leading dimensions pass through.
        let many = hermite_chunk(
            &p0.expand([3, 5, 2], false),
            &v.expand([3, 5, 2], false),
            &p1.expand([3, 5, 2], false),
            &v1.expand([3, 5, 2], false),
            &basis,
        );
        assert_eq!(many.size(), vec![3, 5, chunk, 2]);
    }

    /// The loop on knots with the folded `prev` weight is the recurrence on frames: the same
    /// trajectories and the same gradients, for trained-looking weights (the anchored head's
    /// output layer starts 1000x small, which would hide a wrong fold).
    #[test]
    fn folded_chunk_recurrence_equals_the_recurrence_on_frames() {
        tch::manual_seed(3);
        let vs = nn::VarStore::new(tch::Device::Cpu);
        let head = ArHead::new(&vs.root(), 32, 16, 50, 10, true);
        tch::no_grad(|| {
            let _ = head.out.ws.shallow_clone().g_mul_scalar_(300.0);
            let _ = head
                .prev
                .as_ref()
                .unwrap()
                .ws
                .shallow_clone()
                .g_mul_scalar_(5.0);
        });
        let q = Tensor::randn([3, 6, 32], (Kind::Float, tch::Device::Cpu));
        let g = Tensor::randn([3, 6, 50, 2], (Kind::Float, tch::Device::Cpu));
        let run = |f: &dyn Fn(&Tensor) -> Tensor| {
            for mut v in vs.trainable_variables() {
                v.zero_grad();
            }
            let out = f(&q);
            (&out * &g).sum(Kind::Float).backward();
            let grads: Vec<Tensor> = vs
                .trainable_variables()
                .iter()
                .map(|v| v.grad().copy())
                .collect();
            (out.detach(), grads)
        };
        let (a, ga) = run(&|q| head.forward(q));
        let (b, gb) = run(&|q| head.forward_frames(q));
        assert_eq!(a.size(), vec![3, 6, 50, 2]);
        let scale = b.abs().max().double_value(&[]);
        assert!(scale > 5.0, "trajectories of metres: {scale}");
        let diff = (&a - &b).abs().max().double_value(&[]);
        assert!(
            diff < 1e-5 * scale,
            "trajectories differ by {diff} (of {scale})"
        );
        // The chunks see each other: a changed first chunk moves the later ones.
        let steps = (&b.narrow(2, 10, 40) - b.narrow(2, 9, 1))
            .abs()
            .max()
            .double_value(&[]);
        assert!(steps > 0.1);
        for (x, y) in ga.iter().zip(&gb) {
            let s = y.abs().max().double_value(&[]).max(1e-3);
            let d = (x - y).abs().max().double_value(&[]);
            assert!(d < 1e-4 * s, "gradient differs by {d} (of {s})");
        }
    }

    /// Outside training the chunk recurrence runs in fp32 inside a bf16 region, to the bit as
    /// outside any region; training keeps it in bf16.
    #[test]
    fn planning_runs_the_chunk_recurrence_in_fp32() {
        use crate::config::Precision;
        let dev = tch::Device::Cpu;
        tch::manual_seed(4);
        let vs = nn::VarStore::new(dev);
        let head = TrajHead::Autoregressive(ArHead::new(&vs.root(), 64, 32, 50, 10, true));
        tch::no_grad(|| {
            if let TrajHead::Autoregressive(ar) = &head {
                let _ = ar.out.ws.shallow_clone().g_mul_scalar_(300.0);
            }
        });
        let q = Tensor::randn([4, 6, 64], (Kind::Float, dev));
        let run = |planning| tch::no_grad(|| head.forward(&q, 50, true, 10, planning));
        let fp32 = run(true);
        let region = Autocast::new(Precision::Bf16, dev).unwrap();
        let planned = run(true);
        let trained = run(false);
        drop(region);
        assert!(planned.equal(&fp32), "planning in a bf16 region is fp32");
        let diff = (&trained.to_kind(Kind::Float) - &fp32)
            .abs()
            .max()
            .double_value(&[]);
        assert!(diff > 1e-3, "training in the region is bf16: {diff}");
    }

    /// Inside a bf16 autocast region the segment stays fp32: a bf16 product would round a
    /// knot 100 m out to 0.5 m. The region is on again afterwards.
    #[test]
    fn hermite_chunk_stays_fp32_under_autocast() {
        use crate::config::Precision;
        let dev = tch::Device::Cpu;
        let basis = hermite_basis(10, dev);
        let t = |v: &[f32]| Tensor::from_slice(v);
        let (p0, v0, p1, v1) = (
            t(&[100.3, -7.1]),
            t(&[1.3, 0.2]),
            t(&[113.7, -5.3]),
            t(&[1.4, 0.1]),
        );
        let fp32 = hermite_chunk(&p0, &v0, &p1, &v1, &basis);
        let _region = Autocast::new(Precision::Bf16, dev).unwrap();
        let mixed = hermite_chunk(&p0, &v0, &p1, &v1, &basis);
        assert_eq!(mixed.kind(), Kind::Float);
        let diff = (&mixed - &fp32).abs().max().double_value(&[]);
        assert!(diff < 1e-5, "fp32 inside the region: {diff}");
        assert!(
            Autocast::is_enabled(dev).unwrap(),
            "the region resumes after the product"
        );
        // What the suspension prevents.
        let k = Tensor::stack(&[&p0, &v0, &p1, &v1], -1);
        let bf16 = k.matmul(&basis).transpose(-1, -2).to_kind(Kind::Float);
        assert!((&bf16 - &fp32).abs().max().double_value(&[]) > 0.01);
    }
}
