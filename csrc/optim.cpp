// Multi-tensor optimiser kernels of libtorch that tch does not expose (its generator skips
// tensor-list ops): the fused CPU/CUDA AdamW update and the foreach gradient norm, for
// src/train/optim.rs. One call replaces ~10 ops per parameter. Tensors arrive as tch's
// handles (torch::Tensor*). Each function returns 0 on success and -1 on a C++ exception, whose
// message planmae_optim_last_error() then returns (valid until the next failing call).
#include <ATen/ATen.h>

#include <exception>
#include <string>
#include <vector>

#include "guard.h"

namespace {
std::vector<at::Tensor> list(at::Tensor** ts, size_t n) {
  std::vector<at::Tensor> v;
  v.reserve(n);
  for (size_t i = 0; i < n; ++i) v.push_back(*ts[i]);
  return v;
}
}  // namespace

extern "C" {

const char* planmae_optim_last_error() { return last_error.c_str(); }

// One AdamW step (torch.optim.AdamW(fused=True), amsgrad off) on n parameters in place: each
// step count (a 0-d float tensor) is incremented first, then used for the bias corrections.
int planmae_fused_adamw(at::Tensor** params, at::Tensor** grads, at::Tensor** exp_avgs,
                        at::Tensor** exp_avg_sqs, at::Tensor** steps, size_t n, double lr,
                        double beta1, double beta2, double weight_decay, double eps) {
  return guarded([&] {
    auto st = list(steps, n);
    at::_foreach_add_(st, 1.0);
    at::_fused_adamw_(list(params, n), list(grads, n), list(exp_avgs, n), list(exp_avg_sqs, n),
                      {}, st, lr, beta1, beta2, weight_decay, eps, /*amsgrad=*/false,
                      /*maximize=*/false);
  });
}

// The global L2 norm of n gradients into *total (a new 0-d float tensor the caller owns); when
// max_norm > 0 the gradients are scaled in place so that it is at most max_norm.
int planmae_clip_grad_norm(at::Tensor** grads, size_t n, double max_norm, at::Tensor** total) {
  return guarded([&] {
    auto g = list(grads, n);
    auto norms = at::_foreach_norm(g, 2);
    auto t = at::linalg_vector_norm(at::stack(norms), 2).to(at::kFloat);
    if (max_norm > 0) {
      auto coef = (max_norm / (t + 1e-6)).clamp_max(1.0);
      at::_foreach_mul_(g, coef);
    }
    *total = new at::Tensor(t);
  });
}

}  // extern "C"
