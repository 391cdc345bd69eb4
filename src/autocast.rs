//! Mixed precision through libtorch's own autocast (`csrc/autocast.cpp`; tch does not expose
//! it). Inside an [`Autocast`] region, libtorch runs the ops on its lower-precision list
//! (linear, matmul, bmm, addmm, scaled_dot_product_attention, ...) in bfloat16 on the CPU's
//! matrix units, casting fp32 weights once per region (cached) and differentiably, so the
//! gradients reach the fp32 master weights in fp32; the ops on its fp32 list (losses, norms of
//! linear algebra) and everything that mixes a bf16 and an fp32 tensor run in fp32. That is
//! why this uses autocast rather than casts at our layer boundaries: libtorch's op lists are
//! maintained with its kernels, and our residual streams, layer norms, the softmaxes of scores
//! and losses (called with `Kind::Float`) and the losses stay fp32 without any change to the
//! model code. (Attention's probabilities in training are the one bf16 softmax: libtorch
//! accumulates it in fp32 and rounds once, and the bf16 product with v consumes it; see
//! `layers::attention_with_dropout`.)
//!
//! Autocast state is thread-local in libtorch: a region covers only the thread that opens it.
//! A training step opens one around the task's forward and loss and closes it before
//! `backward` (which on the CPU runs on the calling thread, and replays the dtypes the forward
//! chose), as `torch.autocast` recommends.

use std::marker::PhantomData;
use std::os::raw::{c_char, c_int};

use anyhow::{bail, Result};
use tch::Device;

use crate::config::Precision;

extern "C" {
    fn planmae_autocast_last_error() -> *const c_char;
    fn planmae_autocast_get(device: c_int, enabled: *mut c_int, dtype: *mut c_int) -> c_int;
    fn planmae_autocast_set(device: c_int, enabled: c_int, dtype: c_int) -> c_int;
    fn planmae_autocast_enter() -> c_int;
    fn planmae_autocast_exit() -> c_int;
}

/// c10::ScalarType codes (c10/core/ScalarType.h).
const SCALAR_FLOAT: c_int = 6;
const SCALAR_BFLOAT16: c_int = 15;

fn check(rc: c_int, what: &str) -> Result<()> {
    crate::util::shim_result(
        rc,
        planmae_autocast_last_error,
        format_args!("autocast ({what})"),
    )
}

/// c10::DeviceType code of a tch device.
fn device_code(device: Device) -> Result<c_int> {
    match device {
        Device::Cpu => Ok(0),
        Device::Cuda(_) => Ok(1),
        d => bail!("mixed precision is not supported on {d:?}"),
    }
}

/// Whether this CPU has bfloat16 matrix arithmetic (AMX-BF16 or AVX-512 BF16), by the flags
/// the kernel reports in /proc/cpuinfo (none: false); read once.
pub fn cpu_has_bf16() -> bool {
    cpu_bf16_unit().is_some()
}

/// The bf16 unit this CPU has, "AMX-BF16" (preferred when both are there) or "AVX512-BF16",
/// by /proc/cpuinfo's flags; read once. The two differ ~3x in bf16 matmul speed, so runs name it.
pub fn cpu_bf16_unit() -> Option<&'static str> {
    static UNIT: std::sync::OnceLock<Option<&'static str>> = std::sync::OnceLock::new();
    *UNIT.get_or_init(|| {
        std::fs::read_to_string("/proc/cpuinfo")
            .ok()
            .and_then(|s| bf16_unit_in(&s))
    })
}

/// The bf16 unit named by the first `flags` line of a /proc/cpuinfo text.
pub fn bf16_unit_in(cpuinfo: &str) -> Option<&'static str> {
    let flags: Vec<&str> = cpuinfo
        .lines()
        .find(|l| l.starts_with("flags"))?
        .split_whitespace()
        .collect();
    if flags.contains(&"amx_bf16") {
        Some("AMX-BF16")
    } else if flags.contains(&"avx512_bf16") {
        Some("AVX512-BF16")
    } else {
        None
    }
}

/// The narrowest model (`model.dim`) that `auto` runs in bf16 on a CPU. Measured with `bench`
/// on an AVX512-BF16 CPU without AMX (bf16 matmul peak 4.3x fp32's): `dim` 256 trained 1.5x
/// faster in bf16 and planned one scene in 0.65x the time; `dim` 128 trained 1.1-1.2x faster
/// but planned 1.8x slower; `dim` 64 trained 0.65-0.75x as fast. Narrow models spend their time
/// in small element-wise ops, which bf16 makes slower (casts, and no faster arithmetic), not in
/// the products bf16 speeds up.
pub const BF16_MIN_DIM: usize = 256;

impl Precision {
    /// `auto` made concrete for a model of width `dim` on `device`: bf16 on CUDA, and on a CPU
    /// with bf16 matrix units for models at least [`BF16_MIN_DIM`] wide; fp32 elsewhere.
    /// Explicit choices are returned as they are.
    pub fn resolve(self, device: Device, dim: usize) -> Precision {
        match self {
            Precision::Auto => match device {
                Device::Cpu if cpu_has_bf16() && dim >= BF16_MIN_DIM => Precision::Bf16,
                Device::Cuda(_) => Precision::Bf16,
                _ => Precision::Fp32,
            },
            p => p,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Precision::Auto => "auto",
            Precision::Fp32 => "fp32",
            Precision::Bf16 => "bf16",
        }
    }

    /// The line printed at the start of a run: what `auto` chose and why.
    pub fn describe(self, device: Device, dim: usize) -> String {
        let r = self.resolve(device, dim);
        match (self, device) {
            (Precision::Auto, Device::Cpu) => match cpu_bf16_unit() {
                Some(unit) if dim < BF16_MIN_DIM => format!(
                    "precision {} (train.precision = auto: this CPU has {unit}, but model.dim \
                     {dim} < {BF16_MIN_DIM}, where bf16 runs slower than fp32)",
                    r.name()
                ),
                Some(unit) => format!(
                    "precision {} (train.precision = auto: this CPU has {unit})",
                    r.name()
                ),
                None => format!(
                    "precision {} (train.precision = auto: this CPU lacks AMX-BF16 and \
                     AVX512-BF16)",
                    r.name()
                ),
            },
            (Precision::Auto, _) => {
                format!(
                    "precision {} (train.precision = auto on {device:?})",
                    r.name()
                )
            }
            _ => format!("precision {}", r.name()),
        }
    }
}

/// An autocast region on the calling thread (or a suspension of one, [`Autocast::suspend`]),
/// restored to what it was when dropped. Not `Send`: the state it changed belongs to this
/// thread.
pub struct Autocast {
    restore: Option<(c_int, c_int, c_int)>,
    /// Entered a nesting level (a region), which the drop leaves; a suspension enters none.
    nested: bool,
    _thread: PhantomData<*const ()>,
}

impl Autocast {
    /// Opens a region running `precision` on `device`; fp32 opens none. `auto` is an error:
    /// what it means depends on the model ([`Precision::resolve`]).
    pub fn new(precision: Precision, device: Device) -> Result<Autocast> {
        if precision == Precision::Auto {
            bail!("internal: precision auto reached an autocast region unresolved");
        }
        if precision != Precision::Bf16 {
            return Ok(Autocast {
                restore: None,
                nested: false,
                _thread: PhantomData,
            });
        }
        let dev = device_code(device)?;
        let (mut enabled, mut dtype) = (0, SCALAR_FLOAT);
        // SAFETY: plain C calls on this thread's state; out-pointers are to live locals.
        unsafe {
            check(planmae_autocast_get(dev, &mut enabled, &mut dtype), "query")?;
            check(planmae_autocast_set(dev, 1, SCALAR_BFLOAT16), "enable")?;
            check(planmae_autocast_enter(), "enter")?;
        }
        Ok(Autocast {
            restore: Some((dev, enabled, dtype)),
            nested: true,
            _thread: PhantomData,
        })
    }

    /// Switches an open region off until dropped, for a product that must stay fp32 inside it;
    /// a no-op where autocast is off (or the device has none). Errors leave autocast as it is.
    pub fn suspend(device: Device) -> Autocast {
        let restore = device_code(device).ok().and_then(|dev| {
            let (mut enabled, mut dtype) = (0, SCALAR_FLOAT);
            // SAFETY: as in `new`.
            let rc = unsafe { planmae_autocast_get(dev, &mut enabled, &mut dtype) };
            if rc != 0 || enabled == 0 {
                return None;
            }
            // SAFETY: as in `new`.
            let rc = unsafe { planmae_autocast_set(dev, 0, dtype) };
            (rc == 0).then_some((dev, enabled, dtype))
        });
        Autocast {
            restore,
            nested: false,
            _thread: PhantomData,
        }
    }

    /// Whether libtorch's autocast is on for `device` on this thread now.
    pub fn is_enabled(device: Device) -> Result<bool> {
        let dev = device_code(device)?;
        let (mut enabled, mut dtype) = (0, 0);
        // SAFETY: as in `new`.
        unsafe { check(planmae_autocast_get(dev, &mut enabled, &mut dtype), "query")? };
        Ok(enabled != 0)
    }

    /// Runs `f` inside a region (see [`Autocast::new`]).
    pub fn run<T>(precision: Precision, device: Device, f: impl FnOnce() -> T) -> Result<T> {
        let _region = Autocast::new(precision, device)?;
        Ok(f())
    }
}

impl Drop for Autocast {
    fn drop(&mut self) {
        if let Some((dev, enabled, dtype)) = self.restore {
            // SAFETY: as in `new`. Errors cannot propagate from a drop; these calls only set
            // flags and cannot fail in practice, so a failure is reported and ignored.
            let rc = unsafe {
                (if self.nested {
                    planmae_autocast_exit()
                } else {
                    0
                }) | planmae_autocast_set(dev, enabled, dtype)
            };
            if let Err(e) = check(rc, "restore") {
                eprintln!("warning: {e:#}");
            }
        }
    }
}
