//! Building blocks shared by the encoders and the decoder: a two-layer MLP, multi-head attention
//! on `Tensor::scaled_dot_product_attention` with boolean masks, pre-norm transformer blocks, and
//! masked max pooling.

use tch::nn::{self, Module};
use tch::{Kind, Tensor};

use super::dropout::dropout;

/// Linear -> ReLU -> Linear; the paper's "two linear layers with ReLU" in every encoder.
#[derive(Debug)]
pub struct Mlp {
    pub fc1: nn::Linear,
    pub fc2: nn::Linear,
}

impl Mlp {
    pub fn new(p: &nn::Path, input: i64, hidden: i64, output: i64) -> Self {
        Self::with_out_bias(p, input, hidden, output, true)
    }

    /// `out_bias = false` for outputs whose constant shift is meaningless (softmax logits), so
    /// that no parameter is left without a gradient.
    pub fn with_out_bias(
        p: &nn::Path,
        input: i64,
        hidden: i64,
        output: i64,
        out_bias: bool,
    ) -> Self {
        let out_cfg = nn::LinearConfig {
            bias: out_bias,
            ..Default::default()
        };
        Self {
            fc1: nn::linear(p / "fc1", input, hidden, Default::default()),
            fc2: nn::linear(p / "fc2", hidden, output, out_cfg),
        }
    }

    pub fn forward(&self, x: &Tensor) -> Tensor {
        self.fc2.forward(&self.fc1.forward(x).relu())
    }
}

/// Max over `dim` of the entries whose mask is true; a slice with no true entry gives zeros, so
/// padded elements are identical whatever their (ignored) values. `x` is consumed: without
/// gradients (eval) its masked entries are overwritten in place rather than copied (the map
/// encoder's activation is 98 MB at the paper's B = 16). With gradients it is copied: a linear
/// layer's 4-d output is a view of a matmul, and writing into it would make autograd copy the
/// whole base back in the backward.
// x: [.., S, .., D], mask: x's shape without D, bool.
pub fn masked_max(mut x: Tensor, mask: &Tensor, dim: i64) -> Tensor {
    let m = mask.unsqueeze(-1);
    let x = if x.requires_grad() {
        x.masked_fill(&m.logical_not(), f64::NEG_INFINITY)
    } else {
        let _ = x.masked_fill_(&m.logical_not(), f64::NEG_INFINITY);
        x
    };
    let (max, _) = x.max_dim(dim, false);
    let any = m.any_dim(dim, false);
    max.where_self(&any, &max.zeros_like())
}

/// Multi-head attention. `mask` is bool, broadcastable to [B, heads, Lq, Lk], true = may attend.
#[derive(Debug)]
pub struct Attention {
    q: nn::Linear,
    k: nn::Linear,
    v: nn::Linear,
    o: nn::Linear,
    heads: i64,
    dropout: f64,
}

impl Attention {
    pub fn new(p: &nn::Path, dim: i64, heads: i64, dropout: f64) -> Self {
        let lin = |name: &str, bias: bool| {
            nn::linear(
                p / name,
                dim,
                dim,
                nn::LinearConfig {
                    bias,
                    ..Default::default()
                },
            )
        };
        // A key bias adds the same logit to every key of a query: softmax ignores it.
        Self {
            q: lin("q", true),
            k: lin("k", false),
            v: lin("v", true),
            o: lin("o", true),
            heads,
            dropout,
        }
    }

    // query: [B, Lq, D], kv: [B, Lk, D], mask: [B, 1|Lq, Lk] -> [B, Lq, D]
    pub fn forward(&self, query: &Tensor, kv: &Tensor, mask: &Tensor, train: bool) -> Tensor {
        let (b, lq, d) = query.size3().unwrap();
        let lk = kv.size()[1];
        let dh = d / self.heads;
        let split = |t: Tensor, l: i64| t.view([b, l, self.heads, dh]).transpose(1, 2);
        let q = split(self.q.forward(query), lq);
        let k = split(self.k.forward(kv), lk);
        let v = split(self.v.forward(kv), lk);
        // A row with no key would give NaN; let it attend everywhere instead (its output is
        // masked downstream).
        let mask = mask
            .logical_or(&mask.any_dim(-1, true).logical_not())
            .unsqueeze(1);
        // On the CPU, dropout forces the generic attention path anyway: ours with cheaper
        // masks; on CUDA libtorch's fused kernels do dropout themselves.
        let p = if train { self.dropout } else { 0.0 };
        let out = if p > 0.0 && q.device() == tch::Device::Cpu {
            attention_with_dropout(&q, &k, &v, &mask, p)
        } else {
            Tensor::scaled_dot_product_attention(&q, &k, &v, Some(mask), p, false, None, false)
        };
        self.o
            .forward(&out.transpose(1, 2).contiguous().view([b, lq, d]))
    }
}

/// What `scaled_dot_product_attention` computes with dropout on the CPU (it then takes its
/// generic path anyway: the fused kernels have no dropout), with our cheaper masks.
// q: [B, H, Lq, Dh], k, v: [B, H, Lk, Dh], mask: bool broadcastable to [B, H, Lq, Lk]
fn attention_with_dropout(q: &Tensor, k: &Tensor, v: &Tensor, mask: &Tensor, p: f64) -> Tensor {
    let dh = *q.size().last().unwrap();
    let scores = q.matmul(&k.transpose(-2, -1)) * (1.0 / (dh as f64).sqrt());
    let probs = scores
        .masked_fill(&mask.logical_not(), f64::NEG_INFINITY)
        .softmax(-1, Kind::Float);
    dropout(&probs, p, true).matmul(v)
}

#[derive(Debug)]
pub struct FeedForward {
    mlp: Mlp,
    dropout: f64,
}

impl FeedForward {
    pub fn new(p: &nn::Path, dim: i64, ff_mult: i64, dropout: f64) -> Self {
        Self {
            mlp: Mlp::new(p, dim, dim * ff_mult, dim),
            dropout,
        }
    }

    pub fn forward(&self, x: &Tensor, train: bool) -> Tensor {
        let h = self.mlp.fc1.forward(x).gelu("none");
        let h = dropout(&h, self.dropout, train);
        self.mlp.fc2.forward(&h)
    }
}

fn layer_norm(p: &nn::Path, dim: i64) -> nn::LayerNorm {
    nn::layer_norm(p, vec![dim], Default::default())
}

/// Pre-norm block: x + Attn(LN(x), LN(kv)), then x + FF(LN(x)). With `kv = None` it is a
/// self-attention block; otherwise keys and values come from `kv`, normalised by their own norm.
#[derive(Debug)]
pub struct Block {
    norm_q: nn::LayerNorm,
    norm_kv: Option<nn::LayerNorm>,
    attn: Attention,
    norm_ff: nn::LayerNorm,
    ff: FeedForward,
    dropout: f64,
}

impl Block {
    pub fn new(
        p: &nn::Path,
        dim: i64,
        heads: i64,
        ff_mult: i64,
        dropout: f64,
        cross: bool,
    ) -> Self {
        Self {
            norm_q: layer_norm(&(p / "norm_q"), dim),
            norm_kv: cross.then(|| layer_norm(&(p / "norm_kv"), dim)),
            attn: Attention::new(&(p / "attn"), dim, heads, dropout),
            norm_ff: layer_norm(&(p / "norm_ff"), dim),
            ff: FeedForward::new(&(p / "ff"), dim, ff_mult, dropout),
            dropout,
        }
    }

    // x: [B, L, D], kv: [B, Lk, D] (cross blocks), mask: [B, 1|L, Lk] -> [B, L, D]
    pub fn forward(&self, x: &Tensor, kv: Option<&Tensor>, mask: &Tensor, train: bool) -> Tensor {
        let q = self.norm_q.forward(x);
        let a = match (kv, &self.norm_kv) {
            (Some(kv), Some(norm)) => self.attn.forward(&q, &norm.forward(kv), mask, train),
            _ => self.attn.forward(&q, &q, mask, train),
        };
        let x = x + dropout(&a, self.dropout, train);
        let f = self.ff.forward(&self.norm_ff.forward(&x), train);
        x + dropout(&f, self.dropout, train)
    }
}

pub fn float(t: &Tensor) -> Tensor {
    t.to_kind(Kind::Float)
}
