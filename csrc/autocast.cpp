// libtorch's autocast state for one device type, which tch does not expose: mixed precision
// (src/autocast.rs). The state is thread-local in libtorch, so every call acts on the calling
// thread. Each function returns 0 on success and -1 on a C++ exception, whose message
// planmae_autocast_last_error() then returns (valid until the next failing call on the thread).
#include <ATen/autocast_mode.h>

#include "guard.h"

namespace {
c10::DeviceType device_type(int device) {
  return static_cast<c10::DeviceType>(static_cast<int8_t>(device));
}
}  // namespace

extern "C" {

const char* planmae_autocast_last_error() { return last_error.c_str(); }

// The state now: *enabled (0/1) and *dtype (a c10::ScalarType code) for `device`
// (a c10::DeviceType code: 0 = CPU, 1 = CUDA).
int planmae_autocast_get(int device, int* enabled, int* dtype) {
  return guarded([&] {
    auto t = device_type(device);
    *enabled = at::autocast::is_autocast_enabled(t) ? 1 : 0;
    *dtype = static_cast<int>(at::autocast::get_autocast_dtype(t));
  });
}

// Sets the state for `device`.
int planmae_autocast_set(int device, int enabled, int dtype) {
  return guarded([&] {
    auto t = device_type(device);
    at::autocast::set_autocast_dtype(t, static_cast<c10::ScalarType>(dtype));
    at::autocast::set_autocast_enabled(t, enabled != 0);
  });
}

// Entering a region: like torch.autocast's __enter__, counts the nesting.
int planmae_autocast_enter() {
  return guarded([] { at::autocast::increment_nesting(); });
}

// Leaving a region: the cache of casted weights is dropped when the outermost one ends, so
// weights updated in place by the optimiser are cast afresh next time.
int planmae_autocast_exit() {
  return guarded([] {
    if (at::autocast::decrement_nesting() == 0) {
      at::autocast::clear_cache();
    }
  });
}

}  // extern "C"
