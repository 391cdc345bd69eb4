//! A polyline encoder's MLP fused with its max pool (`csrc/pool.cpp`): the pool's gradient
//! reaches one point per polyline and channel, so the MLP's gradients are sums over those
//! points instead of products over every point of the batch (with the dense -inf layout for
//! the max, ~15-20 % of a `cpu-small` training step went to rows whose gradient is zero).
//! Same values as the MLP then a masked max; CPU, float or bf16.

use std::os::raw::{c_char, c_int};

use tch::{nn, Kind, Tensor};

use super::layers::Mlp;

extern "C" {
    fn planmae_pool_last_error() -> *const c_char;
    fn planmae_pooled_mlp(
        x: *const torch_sys::C_tensor,
        w1: *const torch_sys::C_tensor,
        b1: *const torch_sys::C_tensor,
        w2: *const torch_sys::C_tensor,
        b2: *const torch_sys::C_tensor,
        counts: *const torch_sys::C_tensor,
        out: *mut *mut torch_sys::C_tensor,
    ) -> c_int;
}

/// For each of the N segments, the max over its rows of `mlp(x)`, zeros for a segment without
/// rows; differentiable in `x` and the MLP's parameters. Everything runs in `kind` (bf16 under
/// autocast, as autocast would run the two layers), the casts differentiable.
// x: [V, Cin] on the CPU, rows grouped by segment in order; counts: [N] of any integer kind
// (rows a segment, summing to V) -> [N, D] of `kind`
pub fn pooled_mlp(x: &Tensor, mlp: &Mlp, counts: &Tensor, kind: Kind) -> Tensor {
    let cast = |t: &Tensor| {
        if t.kind() == kind {
            t.shallow_clone()
        } else {
            t.to_kind(kind)
        }
    };
    let layer = |l: &nn::Linear| (cast(&l.ws), l.bs.as_ref().map(cast));
    let (x, (w1, b1), (w2, b2)) = (cast(x), layer(&mlp.fc1), layer(&mlp.fc2));
    let opt = |t: &Option<Tensor>| t.as_ref().map_or(std::ptr::null(), |t| t.as_ptr());
    let mut out: *mut torch_sys::C_tensor = std::ptr::null_mut();
    // SAFETY: the tensors live for the call (a null bias means none); on success the shim
    // stores a new heap tensor in `out`, owned from here by the returned `Tensor`.
    let rc = unsafe {
        planmae_pooled_mlp(
            x.as_ptr(),
            w1.as_ptr(),
            opt(&b1),
            w2.as_ptr(),
            opt(&b2),
            counts.as_ptr(),
            &mut out,
        )
    };
    // Fails only on shapes the encoder never builds or on allocation.
    if let Err(e) = crate::util::shim_result(rc, planmae_pool_last_error, "polyline pool") {
        panic!("{e}");
    }
    unsafe { Tensor::from_ptr(out) }
}
