//! Dropout with masks drawn by `csrc/dropout.cpp`: libtorch's CPU dropout draws each element
//! from its generator serially (its parallel MKL path runs on Intel CPUs only), which cost ~20 %
//! of a paper training step on this machine's AMD cores; the shim fills the mask in parallel
//! from a counter-based hash seeded by libtorch's generator, so `tch::manual_seed` still fixes
//! every mask. Same semantics as `Tensor::dropout`: zero with probability p, the rest scaled by
//! 1 / (1 - p); gradients flow through the product with the mask.

use std::os::raw::{c_char, c_int};

use tch::{Device, Tensor};

extern "C" {
    fn planmae_dropout_last_error() -> *const c_char;
    fn planmae_dropout_mask(
        like: *const torch_sys::C_tensor,
        p: f64,
        out: *mut *mut torch_sys::C_tensor,
    ) -> c_int;
}

/// A {0, 1 / (1 - p)} mask shaped and typed like `like` (a CPU tensor), p in [0, 1).
pub fn mask(like: &Tensor, p: f64) -> Tensor {
    let mut out: *mut torch_sys::C_tensor = std::ptr::null_mut();
    // SAFETY: `like` is a live tensor for the call; on success the shim stores a new heap
    // tensor in `out`, owned from here by the returned `Tensor`.
    let rc = unsafe { planmae_dropout_mask(like.as_ptr(), p, &mut out) };
    // Only allocation can fail here; libtorch's own dropout panics the same way.
    if let Err(e) = crate::util::shim_result(rc, planmae_dropout_last_error, "dropout mask") {
        panic!("{e}");
    }
    unsafe { Tensor::from_ptr(out) }
}

/// `x` with dropout `p` when `train` (as `x.dropout(p, train)`; other devices use libtorch's).
pub fn dropout(x: &Tensor, p: f64, train: bool) -> Tensor {
    if !train || p <= 0.0 {
        return x.shallow_clone();
    }
    if x.device() != Device::Cpu || p >= 1.0 {
        return x.dropout(p, train);
    }
    x * mask(x, p)
}
