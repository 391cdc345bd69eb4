//! libtorch's op-level profiler (`csrc/profiler.cpp`; tch does not expose it), for
//! `planmae bench --profile`: which kernels a training step spends its time in, by self time
//! (an op's time less that of the ops it called), and libtorch's Chrome trace of the same steps
//! (open it in Perfetto or chrome://tracing). Records the calling thread only, which on the CPU
//! covers forward and backward.

use std::ffi::{CStr, CString};
use std::marker::PhantomData;
use std::os::raw::{c_char, c_int};
use std::path::Path;

use anyhow::{Context, Result};

extern "C" {
    fn planmae_profiler_last_error() -> *const c_char;
    fn planmae_profiler_start(shapes: c_int) -> c_int;
    fn planmae_profiler_stop(trace: *const c_char, rows: *mut i64) -> c_int;
    fn planmae_profiler_row(
        i: i64,
        name: *mut *const c_char,
        calls: *mut i64,
        self_ns: *mut i64,
        total_ns: *mut i64,
    ) -> c_int;
}

fn check(rc: c_int, what: &str) -> Result<()> {
    crate::util::shim_result(
        rc,
        planmae_profiler_last_error,
        format_args!("profiler ({what})"),
    )
}

/// One op's totals over the profiled region.
#[derive(Debug, Clone, serde::Serialize)]
pub struct OpTime {
    /// The op (`aten::addmm`, `AddmmBackward0`, ...), with its input shapes when recorded.
    pub name: String,
    pub calls: i64,
    pub self_ms: f64,
    /// Including the ops it called.
    pub total_ms: f64,
}

/// A recording region on this thread; [`Profiler::stop`] ends it. Not `Send`: libtorch's
/// profiler state is per thread.
pub struct Profiler {
    _thread: PhantomData<*const ()>,
}

impl Profiler {
    /// `shapes`: also record input shapes (the table then has a row per op and shapes).
    pub fn start(shapes: bool) -> Result<Self> {
        // SAFETY: plain call; errors come back as a code.
        check(unsafe { planmae_profiler_start(shapes as c_int) }, "start")?;
        Ok(Self {
            _thread: PhantomData,
        })
    }

    /// Ends recording, writes the Chrome trace to `trace` and returns the ops by self time,
    /// largest first.
    pub fn stop(self, trace: Option<&Path>) -> Result<Vec<OpTime>> {
        let path = trace
            .map(|p| CString::new(p.to_string_lossy().as_bytes()).context("trace path"))
            .transpose()?;
        let mut rows = 0i64;
        let ptr = path.as_ref().map_or(std::ptr::null(), |p| p.as_ptr());
        // SAFETY: `ptr` is null or a NUL-terminated string alive for the call.
        check(unsafe { planmae_profiler_stop(ptr, &mut rows) }, "stop")?;
        std::mem::forget(self);
        (0..rows)
            .map(|i| {
                let (mut name, mut calls, mut self_ns, mut total_ns) =
                    (std::ptr::null(), 0i64, 0i64, 0i64);
                // SAFETY: i < rows; the shim fills the out-parameters, `name` stays valid until
                // the next stop and is copied at once.
                check(
                    unsafe {
                        planmae_profiler_row(i, &mut name, &mut calls, &mut self_ns, &mut total_ns)
                    },
                    "row",
                )?;
                Ok(OpTime {
                    name: unsafe { CStr::from_ptr(name) }
                        .to_string_lossy()
                        .into_owned(),
                    calls,
                    self_ms: self_ns as f64 * 1e-6,
                    total_ms: total_ns as f64 * 1e-6,
                })
            })
            .collect()
    }
}

impl Drop for Profiler {
    /// A region left by an error still ends, so a later start does not fail.
    fn drop(&mut self) {
        let mut rows = 0i64;
        // SAFETY: as in `stop`, without a trace.
        let _ = unsafe { planmae_profiler_stop(std::ptr::null(), &mut rows) };
    }
}

/// The top `n` rows as a fixed-width table, with each row's share of `total_ms`.
pub fn table(ops: &[OpTime], total_ms: f64, n: usize) -> String {
    let mut s = format!(
        "    {:<52} {:>7} {:>10} {:>6} {:>10}\n",
        "op (by self time)", "calls", "self ms", "%", "total ms"
    );
    for op in ops.iter().take(n) {
        let name: String = op.name.chars().take(52).collect();
        s += &format!(
            "    {:<52} {:>7} {:>10.1} {:>6.1} {:>10.1}\n",
            name,
            op.calls,
            op.self_ms,
            100.0 * op.self_ms / total_ms,
            op.total_ms
        );
    }
    s
}
