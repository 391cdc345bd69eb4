//! Fusion encoder (paper, "Fusion encoder"): the scene tokens [ego; agents; lanes; route] plus a
//! learned embedding of each token's kind, through K_T pre-norm self-attention blocks in which
//! padded agents and lanes are masked out as keys. The ego and route tokens are always valid, so
//! no query ever sees an empty key set, even in a scene without agents or lanes.

use tch::nn::{self, Module};
use tch::{Kind, Tensor};

use super::layers::Block;
use crate::config::ModelConfig;

/// The fused scene: token layout [ego (1); agents (N); lanes (M); route (1)].
#[derive(Debug)]
pub struct SceneEncoding {
    /// [B, 1+N+M+1, D]
    pub tokens: Tensor,
    /// [B, 1+N+M+1] bool, true = real element.
    pub mask: Tensor,
    pub agents: i64,
    pub lanes: i64,
}

impl SceneEncoding {
    // -> [B, D]
    pub fn ego(&self) -> Tensor {
        self.tokens.select(1, 0)
    }
    /// Ego then agents, the actors the decoder predicts for.
    // -> [B, 1+N, D]
    pub fn actors(&self) -> Tensor {
        self.tokens.narrow(1, 0, 1 + self.agents)
    }
    // -> [B, 1+N] bool
    pub fn actors_mask(&self) -> Tensor {
        self.mask.narrow(1, 0, 1 + self.agents)
    }
}

/// Inputs to the fusion encoder, as the element encoders produce them.
#[derive(Debug)]
pub struct SceneParts {
    /// [B, 1, D]
    pub ego: Tensor,
    /// [B, N, D]
    pub agents: Tensor,
    /// [B, N] bool: the agent has at least one valid history frame.
    pub agents_valid: Tensor,
    /// [B, M, D]
    pub map: Tensor,
    /// [B, M] bool
    pub map_valid: Tensor,
    /// [B, 1, D]
    pub route: Tensor,
}

#[derive(Debug)]
pub struct FusionEncoder {
    type_embed: Tensor,
    blocks: Vec<Block>,
    norm: nn::LayerNorm,
}

impl FusionEncoder {
    pub fn new(p: &nn::Path, cfg: &ModelConfig) -> Self {
        let d = cfg.dim as i64;
        let blocks = (0..cfg.encoder_layers)
            .map(|i| {
                Block::new(
                    &(p / "blocks" / i),
                    d,
                    cfg.heads as i64,
                    cfg.ff_mult as i64,
                    cfg.dropout,
                    false,
                )
            })
            .collect();
        Self {
            type_embed: p.randn("type_embed", &[4, d], 0.0, 0.02),
            blocks,
            norm: nn::layer_norm(p / "norm", vec![d], Default::default()),
        }
    }

    pub fn forward(&self, parts: &SceneParts, train: bool) -> SceneEncoding {
        let (b, n, _) = parts.agents.size3().unwrap();
        let m = parts.map.size()[1];
        let typed = |x: &Tensor, kind: i64| x + self.type_embed.get(kind);
        let tokens = Tensor::cat(
            &[
                typed(&parts.ego, 0),
                typed(&parts.agents, 1),
                typed(&parts.map, 2),
                typed(&parts.route, 3),
            ],
            1,
        );
        let always = Tensor::ones([b, 1], (Kind::Bool, tokens.device()));
        let mask = Tensor::cat(
            &[&always, &parts.agents_valid, &parts.map_valid, &always],
            1,
        );
        let key_mask = mask.unsqueeze(1);
        let mut x = tokens;
        for block in &self.blocks {
            x = block.forward(&x, None, &key_mask, train);
        }
        SceneEncoding {
            tokens: self.norm.forward(&x),
            mask,
            agents: n,
            lanes: m,
        }
    }
}
