//! Small shared helpers: atomic writes, a reproducible RNG for data preparation, and the
//! allocator's settings for tensor work.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};

/// Writes `bytes` to `path` through a temp file in the same directory and a rename, so readers
/// never see a half-written file, even if the process dies mid-write.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let name = path
        .file_name()
        .context("path has no file name")?
        .to_string_lossy();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    {
        let mut f =
            std::fs::File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
        f.write_all(bytes)
            .with_context(|| format!("writing {}", tmp.display()))?;
        f.sync_all().ok();
    }
    std::fs::rename(&tmp, path)
        .with_context(|| format!("renaming {} -> {}", tmp.display(), path.display()))?;
    Ok(())
}

/// Writes pretty JSON atomically.
pub fn write_json<T: serde::Serialize>(path: &Path, value: &T) -> Result<()> {
    let mut s = serde_json::to_string_pretty(value)?;
    s.push('\n');
    write_atomic(path, s.as_bytes())
}

/// SplitMix64: tiny, fast, and its stream never changes with a crate upgrade, which keeps
/// splits, shuffles and masks reproducible across versions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rng(pub u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed ^ 0x9E37_79B9_7F4A_7C15)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.uniform() * n as f64) as usize % n.max(1)
    }
    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i + 1);
            v.swap(i, j);
        }
    }
}

/// Stable 64-bit FNV-1a hash of a string (split assignment must not depend on std's hasher).
pub fn stable_hash(s: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in s.as_bytes() {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// The Rust side of the `csrc/` shims' error convention (`csrc/guard.h`): a call returns 0, or
/// -1 with libtorch's message left for the shim's `*_last_error()`. `what` names the call in
/// the error ("libtorch {what}: {message}").
pub fn shim_result(
    rc: std::os::raw::c_int,
    last_error: unsafe extern "C" fn() -> *const std::os::raw::c_char,
    what: impl std::fmt::Display,
) -> Result<()> {
    if rc == 0 {
        return Ok(());
    }
    // SAFETY: the shim returns a NUL-terminated thread-local string that lives until the next
    // failing call on this thread; it is copied at once.
    let msg = unsafe { std::ffi::CStr::from_ptr(last_error()) }.to_string_lossy();
    anyhow::bail!("libtorch {what}: {msg}")
}

/// glibc's environment variables for the settings [`tune_allocator`] makes: a user who sets
/// any of them keeps glibc's allocator as they chose.
pub const MALLOC_ENV: [&str; 3] = [
    "MALLOC_MMAP_MAX_",
    "MALLOC_TRIM_THRESHOLD_",
    "MALLOC_TOP_PAD_",
];

/// glibc's allocator, set for tensor work: big blocks from its heap, not one `mmap` each, and
/// freed memory kept for the next step instead of returned to the kernel. By default every
/// main-thread activation above the mmap threshold (the `paper` step's 17-98 MB tensors,
/// `cpu-small`'s 12-16 MB) is a fresh mapping whose pages fault in one by one when first
/// written, and is unmapped when freed. Measured with `bench`, this against the same code
/// without it, alternating processes (2026-12-21, a slow hour of a shared host, where faults
/// cost most): minor faults a run 0.18-0.66 M -> 0.09-0.10 M (`cpu-small`) and 0.96-1.20 M ->
/// 0.50 M (`paper`); training 0.89-1.26x as fast (`cpu-small`, median 1.04x of 6 pairs) and
/// 0.94-1.35x (`paper` B=16, median 1.16x of 4); peak resident memory the same (440-470 MB,
/// 2.05-2.08 GB). Other threads' arenas mmap large blocks whatever the settings. Skipped when
/// the user set any of glibc's `MALLOC_MMAP_MAX_`, `MALLOC_TRIM_THRESHOLD_`, `MALLOC_TOP_PAD_`;
/// returns whether it applied them.
pub fn tune_allocator() -> bool {
    if MALLOC_ENV.iter().any(|v| std::env::var_os(v).is_some()) {
        return false;
    }
    // SAFETY: mallopt only changes glibc's allocation parameters; it is thread-safe.
    unsafe {
        libc::mallopt(libc::M_MMAP_MAX, 0) == 1
            && libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX) == 1
            && libc::mallopt(libc::M_TOP_PAD, 512 << 20) == 1
    }
}
