// Dropout masks from a counter-based generator, for src/model/layers.rs. libtorch's CPU dropout
// draws every element from its mt19937 generator one at a time on one thread (its MKL path is
// taken on Intel CPUs only), which made dropout ~20 % of a paper training step here. This fills
// the mask in parallel from SplitMix64 of (seed, index), the seed drawn from libtorch's default
// CPU generator, so `manual_seed` still fixes every mask. Returns 0 on success, -1 on a C++
// exception (message in planmae_dropout_last_error(), valid until the next failing call).
#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>
#include <ATen/Parallel.h>

#include <cstdint>
#include <exception>
#include <mutex>
#include <string>

#include "guard.h"

namespace {
inline uint64_t splitmix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

template <class T>
void fill(T* out, int64_t n, uint64_t seed, uint32_t threshold, T scale) {
  // Two 32-bit draws per hash: element 2k from its low half, 2k + 1 from its high half.
  at::parallel_for(0, (n + 1) / 2, 2048, [&](int64_t begin, int64_t end) {
    for (int64_t k = begin; k < end; ++k) {
      uint64_t z = splitmix64(seed ^ (static_cast<uint64_t>(k) * 0xD1B54A32D192ED03ull));
      int64_t i = 2 * k;
      out[i] = static_cast<uint32_t>(z) >= threshold ? scale : T(0);
      if (i + 1 < n) out[i + 1] = static_cast<uint32_t>(z >> 32) >= threshold ? scale : T(0);
    }
  });
}
}  // namespace

extern "C" {

const char* planmae_dropout_last_error() { return last_error.c_str(); }

// *out = a new CPU tensor shaped like `like`, of its dtype, each entry 1 / (1 - p) with
// probability 1 - p and 0 otherwise (p in [0, 1); p is rounded to a multiple of 2^-32).
int planmae_dropout_mask(const at::Tensor* like, double p, at::Tensor** out) {
  return guarded([&] {
    uint64_t seed;
    {
      auto gen = at::detail::getDefaultCPUGenerator();
      std::lock_guard<std::mutex> lock(gen.mutex());
      seed = at::check_generator<at::CPUGeneratorImpl>(gen)->random64();
    }
    auto mask = at::empty(like->sizes(), like->options().device(at::kCPU));
    auto threshold = static_cast<uint32_t>(p * 4294967296.0);
    double scale = 1.0 / (1.0 - p);
    AT_DISPATCH_FLOATING_TYPES_AND2(at::kBFloat16, at::kHalf, mask.scalar_type(), "dropout_mask", [&] {
      fill<scalar_t>(mask.data_ptr<scalar_t>(), mask.numel(), seed, threshold,
                     static_cast<scalar_t>(scale));
    });
    *out = new at::Tensor(mask);
  });
}

}  // extern "C"
