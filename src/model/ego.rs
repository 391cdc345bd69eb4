//! Ego-state encoder with PlanTF state dropout (paper, "Ego-state encoder"; PlanTF
//! `src/models/planTF/`). Each state variable gets its own `Linear(k, D)` plus a learned token
//! embedding (the paper's "position encoding"); one learned query attends over the kept tokens
//! and gives the [B, 1, D] ego embedding.
//!
//! Tokens, in order: x, y, heading, velocity (v_lon, v_lat), acceleration (a_lon, a_lat), steer,
//! shape (length, width, height). The paper lists six variables; the shape token is our addition
//! (the box size is needed for collision-aware planning and is no kinematic shortcut), and like
//! x, y and heading it is never dropped. In training, velocity, acceleration and steer are each
//! dropped independently with p = `state_dropout` by removing them from the query's keys.

use tch::nn::{self, Module};
use tch::{Kind, Tensor};

use super::layers::{Attention, Mlp};

/// (first column in `ego_state`, width) per token; `features::ego_state` documents the columns.
const TOKENS: [(i64, i64); 7] = [(0, 1), (1, 1), (2, 1), (3, 2), (5, 2), (7, 1), (8, 3)];
/// Tokens subject to state dropout: velocity, acceleration, steer.
const DROPPABLE: [bool; 7] = [false, false, false, true, true, true, false];

#[derive(Debug)]
pub struct EgoStateEncoder {
    proj: Vec<nn::Linear>,
    token_embed: Tensor,
    norm: nn::LayerNorm,
    query: Tensor,
    attn: Attention,
    out: Mlp,
    state_dropout: f64,
}

impl EgoStateEncoder {
    pub fn new(p: &nn::Path, dim: i64, heads: i64, state_dropout: f64) -> Self {
        let proj = TOKENS
            .iter()
            .enumerate()
            .map(|(i, &(_, k))| nn::linear(p / format!("proj{i}"), k, dim, Default::default()))
            .collect();
        Self {
            proj,
            token_embed: p.randn("token_embed", &[TOKENS.len() as i64, dim], 0.0, 1.0),
            norm: nn::layer_norm(p / "norm", vec![dim], Default::default()),
            query: p.randn("query", &[1, 1, dim], 0.0, 1.0),
            attn: Attention::new(&(p / "attn"), dim, heads, 0.0),
            out: Mlp::new(&(p / "out"), dim, dim, dim),
            state_dropout,
        }
    }

    /// The tokens and which are kept: all at eval, the droppable ones each with 1 - p in training.
    // ego_state: [B, D_e] -> tokens [B, 7, D], keep [B, 7] bool
    pub fn tokens(&self, ego_state: &Tensor, train: bool) -> (Tensor, Tensor) {
        let b = ego_state.size()[0];
        let toks: Vec<Tensor> = TOKENS
            .iter()
            .zip(&self.proj)
            .map(|(&(start, k), lin)| lin.forward(&ego_state.narrow(1, start, k)))
            .collect();
        // Normalised so that raw magnitudes (speeds of 30 m/s) cannot saturate the attention.
        let tokens = self
            .norm
            .forward(&(Tensor::stack(&toks, 1) + self.token_embed.unsqueeze(0)));
        let opts = (Kind::Bool, ego_state.device());
        let droppable = Tensor::from_slice(&DROPPABLE).to_device(ego_state.device());
        let keep = if train && self.state_dropout > 0.0 {
            let kept = crate::train::dist::batch_rand(
                &[b, TOKENS.len() as i64],
                (Kind::Float, ego_state.device()),
            )
            .ge(self.state_dropout);
            kept.logical_or(&droppable.logical_not().unsqueeze(0))
        } else {
            Tensor::ones([b, TOKENS.len() as i64], opts)
        };
        (tokens, keep)
    }

    // ego_state: [B, D_e] -> [B, 1, D]
    pub fn forward(&self, ego_state: &Tensor, train: bool) -> Tensor {
        let (tokens, keep) = self.tokens(ego_state, train);
        let b = tokens.size()[0];
        let q = self.query.expand([b, 1, -1], false);
        let pooled = self.attn.forward(&q, &tokens, &keep.unsqueeze(1), train);
        &pooled + self.out.forward(&pooled)
    }
}
