//! Building blocks shared by the encoders and the decoder: a two-layer MLP, multi-head attention
//! on `Tensor::scaled_dot_product_attention` with boolean masks, and pre-norm transformer
//! blocks.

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
        self.o
            .forward(&self.attend(&self.q.forward(query), kv, mask, train))
    }

    /// `forward` for queries given as the real rows of a dense layout: `query` [R, D] are rows
    /// `index` of [B * Lq, D]. The projections run on the R rows; the attention on the dense
    /// layout, whose other rows are zero queries whose outputs are dropped.
    // query: [R, D], index: [R], kv: [B, Lk, D], mask: [B, 1|Lq, Lk] -> [R, D]
    pub fn forward_rows(
        &self,
        query: &Tensor,
        (index, b, lq): (&Tensor, i64, i64),
        kv: &Tensor,
        mask: &Tensor,
        train: bool,
    ) -> Tensor {
        let d = query.size()[1];
        let q = self.q.forward(query);
        let q = Tensor::zeros([b * lq, d], (q.kind(), q.device()))
            .index_copy(0, index, &q)
            .view([b, lq, d]);
        let out = self.attend(&q, kv, mask, train);
        self.o
            .forward(&out.view([b * lq, d]).index_select(0, index))
    }

    /// Attention of projected queries [B, Lq, D] over `kv` [B, Lk, D] -> [B, Lq, D], before
    /// the output projection.
    fn attend(&self, q: &Tensor, kv: &Tensor, mask: &Tensor, train: bool) -> Tensor {
        let (b, lq, d) = q.size3().unwrap();
        let lk = kv.size()[1];
        let dh = d / self.heads;
        let split = |t: Tensor, l: i64| t.view([b, l, self.heads, dh]).transpose(1, 2);
        let q = split(q.shallow_clone(), lq);
        let k = split(self.k.forward(kv), lk);
        let v = split(self.v.forward(kv), lk);
        // A row with no key would give NaN; let it attend everywhere instead (its output is
        // masked downstream).
        let mask = mask
            .logical_or(&mask.any_dim(-1, true).logical_not())
            .unsqueeze(1);
        // On the CPU, dropout forces the generic attention path anyway: ours with cheaper
        // masks; on CUDA libtorch's fused kernels do dropout themselves. Training in bf16 on
        // the CPU takes it too: the fused kernel's bf16 backward ran 5x slower than its fp32
        // one on an AVX512-BF16 CPU without AMX (cpu-small: 45 of 139 ms a step), while the
        // generic path's bf16 products are fast wherever bf16 is. Narrow heads train faster
        // on it as well ([`GENERIC_MAX_HEAD_DIM`]).
        let p = if train { self.dropout } else { 0.0 };
        let cpu = q.device() == tch::Device::Cpu;
        let generic_train = q.kind() == Kind::BFloat16 || dh <= GENERIC_MAX_HEAD_DIM;
        let out = if cpu && (p > 0.0 || (train && generic_train)) {
            attention_with_dropout(&q, &k, &v, &mask, p)
        } else {
            Tensor::scaled_dot_product_attention(&q, &k, &v, Some(mask), p, false, None, false)
        };
        out.transpose(1, 2).contiguous().view([b, lq, d])
    }
}

/// Heads at most this wide train on the CPU with the generic attention path (three products
/// and a softmax) instead of libtorch's fused kernel, whose backward costs more than the
/// products at this width. `bench` on cpu-small (heads of 16), 1 thread, fp32, the demo's data,
/// two rounds: a training step took 160-166 ms instead of 180-191 (2 threads: 0.99-1.09x the
/// time); `paper`'s heads of 32 trained 6-10 % slower with it, so they keep the kernel.
/// Evaluation always takes the kernel.
pub const GENERIC_MAX_HEAD_DIM: i64 = 16;

/// What `scaled_dot_product_attention` computes with dropout on the CPU (it then takes its
/// generic path anyway: the fused kernels have no dropout), with fewer passes over the
/// [B, H, Lq, Lk] scores: the scale goes on q ([B, H, Lq, Dh]), the mask is added as 0 / -inf
/// (an addition's backward passes the gradient on; `masked_fill`'s writes a masked copy), and
/// in bf16 the probabilities stay bf16: libtorch's CPU softmax on bf16 accumulates in fp32 and
/// rounds once (the fp32 softmax rounded to bf16, to the bit), which is what the bf16 product
/// with v consumed anyway, so the four casts of the scores a call (two forward, two backward)
/// are gone. One `paper` decoder attention ([16, 8, 372, 93] scores, dropout 0.1) forward and
/// backward: 53 ms instead of 85 in bf16, 87 instead of 101 in fp32 (2 threads, medians of 27).
///
/// In bf16 the keys are padded to a multiple of [`BF16_SOFTMAX_KEYS`] (zero keys and values,
/// a -inf bias): libtorch's CPU softmax on bf16 takes a slow path for a last axis that is not
/// a multiple of its vector width, 6.3 ms on [16, 8, 372, 93] against 1.9 on [.., 96], and
/// 6.0 on [16, 8, 372, 62] against 1.3 on [.., 64] (2 threads; fp32 1.98 and 1.17 unpadded),
/// the `paper` decoder's and encoders' attention shapes. A padded key gets probability exactly
/// 0 and adds exact zeros.
// q: [B, H, Lq, Dh], k, v: [B, H, Lk, Dh], mask: bool [B, 1|H, 1|Lq, Lk]
fn attention_with_dropout(q: &Tensor, k: &Tensor, v: &Tensor, mask: &Tensor, p: f64) -> Tensor {
    let dh = *q.size().last().unwrap();
    let bf16 = q.kind() == Kind::BFloat16;
    let lk = k.size()[2];
    let pad = if bf16 {
        (-lk).rem_euclid(BF16_SOFTMAX_KEYS)
    } else {
        0
    };
    let q = q * (1.0 / (dh as f64).sqrt());
    let bias = Tensor::zeros([1], (q.kind(), q.device()))
        .masked_fill(&mask.logical_not(), f64::NEG_INFINITY);
    let (k, v, bias) = match pad {
        0 => (k.shallow_clone(), v.shallow_clone(), bias),
        _ => (
            k.constant_pad_nd([0, 0, 0, pad]),
            v.constant_pad_nd([0, 0, 0, pad]),
            bias.pad([0, pad], "constant", f64::NEG_INFINITY),
        ),
    };
    let scores = q.matmul(&k.transpose(-2, -1)) + bias;
    let kind = if bf16 { Kind::BFloat16 } else { Kind::Float };
    dropout(&scores.softmax(-1, kind), p, true).matmul(&v)
}

/// The key axis of bf16 attention is padded to a multiple of this (see
/// [`attention_with_dropout`]): 32 bf16 values are one AVX-512 vector (measured, [16, 8, 372,
/// L] bf16, 2 threads: L = 64 / 96 / 128 in 1.4 / 2.3 / 3.9 ms, 80 / 112 in 3.8 / 4.5).
pub const BF16_SOFTMAX_KEYS: i64 = 32;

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

    /// A cross block's `forward` on the real rows of a dense query layout (see
    /// `Attention::forward_rows`): the norms and the feed-forward, row-wise, run on those rows
    /// only.
    // x: [R, D], index: [R] into [B * L], kv: [B, Lk, D], mask: [B, 1|L, Lk] -> [R, D]
    pub fn forward_rows(
        &self,
        x: &Tensor,
        layout: (&Tensor, i64, i64),
        kv: &Tensor,
        mask: &Tensor,
        train: bool,
    ) -> Tensor {
        let norm_kv = self
            .norm_kv
            .as_ref()
            .expect("forward_rows is for cross blocks");
        let q = self.norm_q.forward(x);
        let a = self
            .attn
            .forward_rows(&q, layout, &norm_kv.forward(kv), mask, train);
        let x = x + dropout(&a, self.dropout, train);
        let f = self.ff.forward(&self.norm_ff.forward(&x), train);
        x + dropout(&f, self.dropout, train)
    }
}

pub fn float(t: &Tensor) -> Tensor {
    t.to_kind(Kind::Float)
}

/// The max over `dim` (removed). With autograd this is `max_dim`, whose backward scatters into
/// the one arg-max (cheap); without, `amax`, which skips the indices and ran the map pool of
/// a cpu-small batch ([32, 24, 80, 64] over the points) in 1.0 ms instead of 7.7. (`amax`'s own
/// backward, a mask of the whole input, cost more than it saved in training.)
pub fn max_pool(x: &Tensor, dim: i64) -> Tensor {
    if x.requires_grad() {
        x.max_dim(dim, false).0
    } else {
        x.amax(dim, false)
    }
}
