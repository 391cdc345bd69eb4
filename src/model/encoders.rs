//! Per-element encoders (paper, "Agent encoder", "Map and navigation encoder"): a two-layer MLP
//! with ReLU over every point of a polyline, then max pooling over its valid points. Agents, map
//! lanes and the route use this one architecture, each with its own weights. Features are already
//! in the ego frame, so every pooled embedding carries its element's position and no separate
//! position encoding is added.

use tch::nn::Module;
use tch::{nn, Device, Kind, Tensor};

use super::layers::{max_pool, Mlp};
use super::pool::pooled_mlp;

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

    /// Every point's features before pooling, padding included: what `forward` pools.
    // x: [B, S, P, C] -> [B, S, P, D]
    pub fn points(&self, x: &Tensor) -> Tensor {
        self.mlp.forward(&(x / &self.scale))
    }

    /// An element without a valid point encodes to zeros; callers mask it out of attention.
    ///
    /// Only the valid points go through the MLP: they are gathered into one [V, C] matrix
    /// (padding is most of a packed scene: lanes shorter than P_m points, slots beyond the
    /// scene's agents and lanes). On the CPU the MLP and the max are one fused op
    /// ([`super::pool`]) over each element's consecutive rows, whose backward visits only the
    /// arg-max points. Elsewhere the outputs are written into a [B, S, P, D] tensor of -inf
    /// for `max_dim` ([`max_pool`] without autograd). Among equal points (a standing car's
    /// identical frames) the gradient goes to one, the first in the fused op; libtorch's
    /// `segment_reduce` would pool without the scatter, but its backward scales only positive
    /// gradients among ties.
    // x: [B, S, P, C], mask: [B, S, P] bool -> [B, S, D]
    pub fn forward(&self, x: &Tensor, mask: &Tensor) -> Tensor {
        let (b, s, p, c) = x.size4().expect("polyline input is [B, S, P, C]");
        let mask = mask.to_kind(Kind::Bool);
        let idx = mask.reshape([-1]).nonzero().squeeze_dim(1);
        let pts = x.reshape([-1, c]).index_select(0, &idx) / &self.scale;
        if x.device() == Device::Cpu {
            // Autocast would run both layers in bf16; bf16-stored weights (planning) run in bf16.
            let kind = match crate::autocast::Autocast::is_enabled(Device::Cpu) {
                Ok(true) => Kind::BFloat16,
                _ => self.mlp.fc1.ws.kind(),
            };
            if matches!(kind, Kind::Float | Kind::BFloat16) {
                let counts = mask
                    .reshape([b * s, p])
                    .sum_dim_intlist(-1, false, Kind::Int64);
                let d = self.mlp.fc2.ws.size()[0];
                return pooled_mlp(&pts, &self.mlp, &counts, kind).view([b, s, d]);
            }
        }
        let hidden = linear_narrow(&self.mlp.fc1, &pts).relu();
        let y = self.mlp.fc2.forward(&hidden);
        let d = y.size()[1];
        let mut dense = Tensor::full([b * s * p, d], f64::NEG_INFINITY, (y.kind(), y.device()));
        let _ = dense.index_copy_(0, &idx, &y);
        let max = max_pool(&dense.view([b, s, p, d]), 2);
        let any = mask.any_dim(-1, true);
        max.where_self(&any, &max.zeros_like())
    }
}

/// `l` on rows `x` [R, in] with a narrow input (a handful of feature columns): the weight
/// enters as a row-major [in, out] copy, so that autograd's weight gradient is x^T g, an
/// [in, out] product over R that MKL runs ~8x faster than the g^T x ([out, in]) it computes
/// for `linear` when `in` is 8 (206 -> ~20 ms a paper step for the map encoder).
// x: [R, in] -> [R, out]
fn linear_narrow(l: &nn::Linear, x: &Tensor) -> Tensor {
    let w = l.ws.transpose(0, 1).contiguous();
    match &l.bs {
        Some(bias) => bias.addmm(x, &w),
        None => x.mm(&w),
    }
}
