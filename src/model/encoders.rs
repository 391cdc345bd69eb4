//! Per-element encoders (paper, "Agent encoder", "Map and navigation encoder"): a two-layer MLP
//! with ReLU over every point of a polyline, then max pooling over its valid points. Agents, map
//! lanes and the route use this one architecture, each with its own weights. Features are already
//! in the ego frame, so every pooled embedding carries its element's position and no separate
//! position encoding is added.

use tch::{nn, Tensor};

use super::layers::{masked_max, Mlp};

#[derive(Debug)]
pub struct PolylineEncoder {
    mlp: Mlp,
    /// [C] fixed divisors bringing each input column to order one (metres to tens of metres,
    /// m/s to tens of m/s...). Raw coordinates of +-200 m would otherwise give initial outputs
    /// of hundreds of metres and a first loss in the thousands.
    scale: Tensor,
}

impl PolylineEncoder {
    pub fn new(p: &nn::Path, input: i64, dim: i64) -> Self {
        Self::with_scale(p, input, dim, &vec![1.0; input as usize])
    }

    pub fn with_scale(p: &nn::Path, input: i64, dim: i64, scale: &[f32]) -> Self {
        assert_eq!(scale.len() as i64, input, "one scale per input column");
        Self {
            mlp: Mlp::new(p, input, dim, dim),
            scale: Tensor::from_slice(scale).to_device(p.device()),
        }
    }

    /// Per-point features before pooling, for pretraining heads that want them.
    // x: [B, S, P, C] -> [B, S, P, D]
    pub fn points(&self, x: &Tensor) -> Tensor {
        self.mlp.forward(&(x / &self.scale))
    }

    /// An element without a valid point encodes to zeros; callers mask it out of attention.
    // x: [B, S, P, C], mask: [B, S, P] -> [B, S, D]
    pub fn forward(&self, x: &Tensor, mask: &Tensor) -> Tensor {
        masked_max(self.points(x), mask, -2)
    }
}
