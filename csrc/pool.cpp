// A polyline encoder's two-layer MLP and its max pool as one autograd function, for
// src/model/pool.rs. A max pool's gradient reaches one point per polyline and channel (the
// arg-max), so the MLP's gradients are sums over those N x D points, not over all V points of
// the batch: autograd through linear, relu, linear and max computes [D, V] x [V, H] and
// [V, D] x [D, H] products of a gradient that is ~98 % zeros, relu's backward and the first
// layer's weight gradient over all V rows, and the max needs the points written into a dense
// -inf layout and its gradient gathered back out of it. Here the forward is the same two
// products, then a max over each polyline's consecutive rows that keeps its arg-max; the
// backward visits only the arg-max rows. Returns 0 on success, -1 on a C++ exception (message
// in planmae_pool_last_error(), valid until the next failing call on the thread).
#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <torch/csrc/autograd/custom_function.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <type_traits>
#include <cstring>
#include <vector>

#include "guard.h"

namespace {
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// The inner loops, on float and on bf16 as raw bits (no ATen types, so they compile for each
// target_clones ISA: the shims are built for the baseline x86-64, and these loops vectorise
// 4-16 floats wide with AVX2 / AVX-512 instead of SSE2's 4 or scalar).
// (GCC >= 12 on x86-64 ELF; elsewhere one baseline build. Vectorised at -O3, cargo's release.)
#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__) && !defined(__clang__) && \
    __GNUC__ >= 12
#define PLANMAE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define PLANMAE_CLONES
#endif

inline float ld(float x) { return x; }
inline float ld(uint16_t x) {
  uint32_t u = static_cast<uint32_t>(x) << 16;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// Rows [r0, r1) of y [.., d] into best / arg (arg: the first row of the max; NaN wins).
template <class T>
inline void max_rows_impl(const T* y, int64_t d, int64_t r0, int64_t r1, float* best,
                          int32_t* arg) {
  for (int64_t c = 0; c < d; ++c) {
    best[c] = ld(y[r0 * d + c]);
    arg[c] = static_cast<int32_t>(r0);
  }
  for (int64_t r = r0 + 1; r < r1; ++r) {
    const T* row = y + r * d;
    int32_t ri = static_cast<int32_t>(r);
    for (int64_t c = 0; c < d; ++c) {
      float v = ld(row[c]);
      bool take = (v > best[c]) | ((v != v) & (best[c] == best[c]));
      best[c] = take ? v : best[c];
      arg[c] = take ? ri : arg[c];
    }
  }
}

// dst[k] += a * x[k]
template <class T>
inline void axpy_impl(float* __restrict dst, const T* __restrict x, float a, int64_t n) {
  for (int64_t k = 0; k < n; ++k) dst[k] += a * ld(x[k]);
}

// One clone set a dtype (target_clones takes functions, not templates).
PLANMAE_CLONES void max_rows(const float* y, int64_t d, int64_t r0, int64_t r1, float* best,
                             int32_t* arg) {
  max_rows_impl(y, d, r0, r1, best, arg);
}
PLANMAE_CLONES void max_rows(const uint16_t* y, int64_t d, int64_t r0, int64_t r1, float* best,
                             int32_t* arg) {
  max_rows_impl(y, d, r0, r1, best, arg);
}
PLANMAE_CLONES void axpy(float* __restrict dst, const float* __restrict x, float a, int64_t n) {
  axpy_impl(dst, x, a, n);
}
PLANMAE_CLONES void axpy(float* __restrict dst, const uint16_t* __restrict x, float a,
                         int64_t n) {
  axpy_impl(dst, x, a, n);
}

// out[s, c] = max over rows [off[s], off[s + 1]) of y[r, c], arg[s, c] its first row; an
// empty segment gives 0 and arg -1.
template <class T>
void segment_max(const T* y, int64_t d, const int64_t* off, int64_t n, T* out, int32_t* arg) {
  at::parallel_for(0, n, 8, [&](int64_t begin, int64_t end) {
    std::vector<float> best(d);
    for (int64_t s = begin; s < end; ++s) {
      T* o = out + s * d;
      int32_t* a = arg + s * d;
      if (off[s] == off[s + 1]) {
        for (int64_t c = 0; c < d; ++c) {
          o[c] = T(0);
          a[c] = -1;
        }
        continue;
      }
      max_rows(y, d, off[s], off[s + 1], best.data(), a);
      for (int64_t c = 0; c < d; ++c) o[c] = y[static_cast<int64_t>(a[c]) * d + c];
    }
  });
}

// The gradients from g [N, D] (fp32) for the MLP x -> h = relu(x w1^T + b1) -> h w2^T + b2
// whose rows are pooled: only each segment's arg-max rows carry a gradient, so only they are
// visited. gw1t [Cin, H] (w1's gradient transposed), gb1 [H], gw2 [D, H], gb2 [D] in fp32;
// gx [V, Cin] (zeroed by the caller) when not null. w1f [H, Cin] and w2f [D, H] are the
// weights in fp32. Every sum runs in a fixed order (per-thread partial sums of gw1t and gb1
// are added in thread order), so a run repeats itself for a given thread count.
template <class T>
void backward_kernel(const float* g, const int32_t* arg, const int64_t* off, int64_t n,
                     int64_t d, const T* x, int64_t cin, const T* h, int64_t hid,
                     const float* w1f, const float* w2f, float* gw1t, float* gb1, float* gw2,
                     float* gb2, float* gx) {
  int64_t threads = at::get_num_threads();
  std::vector<float> part(threads * (cin + 1) * hid, 0.0f);
  at::parallel_for(0, n, 8, [&](int64_t begin, int64_t end) {
    float* mine = part.data() + at::get_thread_num() * (cin + 1) * hid;
    std::vector<int32_t> slot;
    std::vector<int64_t> touched;
    std::vector<float> acc;
    for (int64_t s = begin; s < end; ++s) {
      int64_t r0 = off[s], rows = off[s + 1] - r0;
      slot.assign(rows, -1);
      touched.clear();
      acc.clear();
      for (int64_t c = 0; c < d; ++c) {
        int64_t r = arg[s * d + c];
        if (r < 0) continue;
        int32_t& k = slot[r - r0];
        if (k < 0) {
          k = static_cast<int32_t>(touched.size());
          touched.push_back(r);
          acc.resize(acc.size() + hid, 0.0f);
        }
        axpy(acc.data() + k * hid, w2f + c * hid, g[s * d + c], hid);
      }
      for (size_t k = 0; k < touched.size(); ++k) {
        int64_t r = touched[k];
        float* gp = acc.data() + k * hid;  // d loss / d h, then / d (x w1^T + b1)
        const T* hr = h + r * hid;
        // relu's backward as libtorch's: the gradient passes unless h <= 0 (NaN passes).
        for (int64_t j = 0; j < hid; ++j) gp[j] = ld(hr[j]) <= 0.0f ? 0.0f : gp[j];
        axpy(mine + cin * hid, gp, 1.0f, hid);
        for (int64_t i = 0; i < cin; ++i) axpy(mine + i * hid, gp, ld(x[r * cin + i]), hid);
        if (gx) {
          for (int64_t j = 0; j < hid; ++j) axpy(gx + r * cin, w1f + j * cin, gp[j], cin);
        }
      }
    }
  });
  std::fill(gw1t, gw1t + cin * hid, 0.0f);
  std::fill(gb1, gb1 + hid, 0.0f);
  for (int64_t t = 0; t < threads; ++t) {
    const float* p = part.data() + t * (cin + 1) * hid;
    axpy(gw1t, p, 1.0f, cin * hid);
    axpy(gb1, p + cin * hid, 1.0f, hid);
  }
  // Each thread owns channels [begin, end) of gw2 and walks the segments in order, so that
  // the arg-max rows it reads are one segment's (a few kB to ~100 kB) at a time.
  at::parallel_for(0, d, 1, [&](int64_t begin, int64_t end) {
    std::fill(gw2 + begin * hid, gw2 + end * hid, 0.0f);
    std::fill(gb2 + begin, gb2 + end, 0.0f);
    for (int64_t s = 0; s < n; ++s) {
      for (int64_t c = begin; c < end; ++c) {
        int64_t r = arg[s * d + c];
        if (r < 0) continue;
        float gv = g[s * d + c];
        gb2[c] += gv;
        axpy(gw2 + c * hid, h + r * hid, gv, hid);
      }
    }
  });
}

// T for a tensor's dtype: float, or bf16 as its bits.
template <class F>
void dispatch(const at::Tensor& t, F f) {
  if (t.scalar_type() == at::kFloat) {
    f(static_cast<float*>(nullptr));
  } else if (t.scalar_type() == at::kBFloat16) {
    f(static_cast<uint16_t*>(nullptr));
  } else {
    TORCH_CHECK(false, "the fused polyline pool takes float or bfloat16, got ", t.scalar_type());
  }
}

// x [V, Cin] -> relu(x w1^T + b1) -> (..) w2^T + b2 -> the max over each segment's rows,
// [N, D]; counts [N] int (rows a segment, in order, summing to V). A bias left out is an empty
// tensor (libtorch's custom functions take no undefined tensor inputs).
struct PooledMlp : public torch::autograd::Function<PooledMlp> {
  static at::Tensor forward(AutogradContext* ctx, const at::Tensor& x, const at::Tensor& w1,
                            const at::Tensor& b1, const at::Tensor& w2, const at::Tensor& b2,
                            const at::Tensor& counts) {
    TORCH_CHECK(x.dim() == 2 && w1.dim() == 2 && w2.dim() == 2 && x.size(1) == w1.size(1) &&
                    w1.size(0) == w2.size(1),
                "x [V, Cin], w1 [H, Cin], w2 [D, H] expected, got ", x.sizes(), ", ",
                w1.sizes(), ", ", w2.sizes());
    // Autocast would run the products in bf16 behind the caller's back (addmm is on its list),
    // and the backward reads x and h as one dtype: the caller casts instead (pool.rs).
    c10::impl::ExcludeDispatchKeyGuard no_autocast(c10::autocast_dispatch_keyset);
    for (const at::Tensor* t : {&x, &w1, &b1, &w2, &b2, &counts}) {
      TORCH_CHECK(t->device().is_cpu(), "the fused polyline pool runs on the CPU");
    }
    TORCH_CHECK(counts.dim() == 1, "counts [N] expected, got ", counts.sizes());
    TORCH_CHECK(counts.numel() == 0 || counts.min().item<int64_t>() >= 0,
                "segment counts must not be negative");
    TORCH_CHECK(x.scalar_type() == w1.scalar_type() && x.scalar_type() == w2.scalar_type(),
                "x, w1 and w2 of one dtype expected");
    TORCH_CHECK(x.size(0) < INT32_MAX, "the fused polyline pool takes < 2^31 rows");
    auto off = at::cat({at::zeros({1}, counts.options().dtype(at::kLong)),
                        counts.to(at::kLong).cumsum(0)});
    TORCH_CHECK(off[-1].item<int64_t>() == x.size(0), "segment counts sum to ",
                off[-1].item<int64_t>(), " rows, x has ", x.size(0));
    bool has_b1 = b1.numel() > 0, has_b2 = b2.numel() > 0;
    auto pre = has_b1 ? at::addmm(b1, x, w1.t()) : at::mm(x, w1.t());
    auto h = pre.relu_().contiguous();
    TORCH_CHECK(h.scalar_type() == x.scalar_type(), "the products ran in ", h.scalar_type(),
                " for ", x.scalar_type(), " inputs");
    auto y = (has_b2 ? at::addmm(b2, h, w2.t()) : at::mm(h, w2.t())).contiguous();
    int64_t n = counts.numel(), d = w2.size(0);
    auto out = at::empty({n, d}, y.options());
    auto arg = at::empty({n, d}, counts.options().dtype(at::kInt));
    dispatch(y, [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      segment_max<T>(static_cast<const T*>(y.data_ptr()), d, off.data_ptr<int64_t>(), n,
                     static_cast<T*>(out.data_ptr()), arg.data_ptr<int32_t>());
    });
    ctx->save_for_backward({x, w1, w2, h, arg, off});
    ctx->saved_data["b1"] = has_b1;
    ctx->saved_data["b2"] = has_b2;
    return out;
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    if (!grads[0].defined()) return variable_list(6);
    // The gradients it returns carry no graph of their own.
    TORCH_CHECK(!at::GradMode::is_enabled(), "the fused polyline pool has no double backward");
    auto saved = ctx->get_saved_variables();
    auto x = saved[0].contiguous(), w1 = saved[1], w2 = saved[2], h = saved[3];
    auto arg = saved[4], off = saved[5];
    auto g = grads[0].to(at::kFloat).contiguous();
    int64_t n = arg.size(0), d = arg.size(1), cin = x.size(1), hid = h.size(1);
    auto f32 = x.options().dtype(at::kFloat);
    auto w1f = w1.to(at::kFloat).contiguous(), w2f = w2.to(at::kFloat).contiguous();
    auto gw1t = at::empty({cin, hid}, f32), gb1 = at::empty({hid}, f32);
    auto gw2 = at::empty({d, hid}, f32), gb2 = at::empty({d}, f32);
    bool want_x = ctx->needs_input_grad(0);
    auto gx = want_x ? at::zeros({x.size(0), cin}, f32) : at::Tensor();
    dispatch(h, [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      backward_kernel<T>(g.data_ptr<float>(), arg.data_ptr<int32_t>(), off.data_ptr<int64_t>(),
                         n, d, static_cast<const T*>(x.data_ptr()), cin,
                         static_cast<const T*>(h.data_ptr()), hid, w1f.data_ptr<float>(),
                         w2f.data_ptr<float>(), gw1t.data_ptr<float>(), gb1.data_ptr<float>(),
                         gw2.data_ptr<float>(), gb2.data_ptr<float>(),
                         want_x ? gx.data_ptr<float>() : nullptr);
    });
    auto kind = w1.scalar_type();
    auto gb1_out = ctx->saved_data["b1"].toBool() ? gb1.to(kind) : at::Tensor();
    auto gb2_out = ctx->saved_data["b2"].toBool() ? gb2.to(kind) : at::Tensor();
    return {want_x ? gx.to(x.scalar_type()) : at::Tensor(), gw1t.t().to(kind).contiguous(),
            gb1_out, gw2.to(kind), gb2_out, at::Tensor()};
  }
};
}  // namespace

extern "C" {

const char* planmae_pool_last_error() { return last_error.c_str(); }

// *out = [N, D]: for each of the N segments of `counts` (consecutive rows of x), the max over
// its rows of relu(x w1^T + b1) w2^T + b2 (a bias may be null), 0 for a segment without rows;
// differentiable in every tensor but counts.
int planmae_pooled_mlp(const at::Tensor* x, const at::Tensor* w1, const at::Tensor* b1,
                       const at::Tensor* w2, const at::Tensor* b2, const at::Tensor* counts,
                       at::Tensor** out) {
  return guarded([&] {
    auto opt = [&](const at::Tensor* t) { return t ? *t : at::empty({0}, x->options()); };
    *out = new at::Tensor(PooledMlp::apply(*x, *w1, opt(b1), *w2, opt(b2), *counts));
  });
}

}  // extern "C"
