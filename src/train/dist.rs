//! Data-parallel training over libtorch's own c10d (csrc/c10d.cpp): a `TCPStore` rendezvous and
//! a Gloo process group, reached through a narrow C surface that tch does not have.
//!
//! A job is launched like any PyTorch job: torchrun's variables (`WORLD_SIZE`, `RANK`,
//! `LOCAL_RANK`, `MASTER_ADDR`, `MASTER_PORT`) or Slurm's (`SLURM_NTASKS`, `SLURM_PROCID`,
//! `SLURM_LOCALID`, the master from `MASTER_ADDR` or the first host of `SLURM_JOB_NODELIST`).
//! Without them, or with a world of one, nothing here is used and training is the
//! single-process code path unchanged.
//!
//! What makes `world x batch` equal one process with the global batch, step for step:
//! - the loader gives rank r rows [r*B, (r+1)*B) of each global batch of the epoch's order;
//! - every random draw shaped [B, ..] ([`batch_rand`]) is drawn for the global batch (the
//!   ranks' libtorch generators are seeded alike per step) and sliced, so a sample's masks and
//!   augmentation do not depend on the rank it lands on;
//! - losses averaged over masked entries of a batch divide by the global count
//!   ([`mean_denominator`]), so the mean over ranks of the gradients is the gradient of the
//!   global batch's loss (then all-reduced in buckets, before clipping).
//!
//! Model dropout (`model.dropout`, 0 in `cpu-small`) is libtorch's own and draws per rank.

use std::cell::Cell;
use std::ffi::{c_char, CStr, CString};
use std::ptr::NonNull;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use tch::{Device, Kind, Tensor};

use crate::config::DistBackend;

mod ffi {
    use std::ffi::c_char;

    #[repr(C)]
    pub struct PmDist {
        _opaque: [u8; 0],
    }

    extern "C" {
        pub fn pm_dist_free_str(s: *mut c_char);
        pub fn pm_dist_has_nccl() -> i32;
        #[allow(clippy::too_many_arguments)]
        pub fn pm_dist_new(
            host: *const c_char,
            port: i32,
            rank: i32,
            world: i32,
            is_server: i32,
            prefix: *const c_char,
            iface: *const c_char,
            bind_host: *const c_char,
            timeout_ms: i64,
            threads: i32,
            nccl: i32,
            out: *mut *mut PmDist,
        ) -> *mut c_char;
        pub fn pm_dist_free(d: *mut PmDist);
        pub fn pm_dist_all_reduce_sum(d: *mut PmDist, t: *mut torch_sys::C_tensor) -> *mut c_char;
        pub fn pm_dist_broadcast(
            d: *mut PmDist,
            t: *mut torch_sys::C_tensor,
            root: i32,
        ) -> *mut c_char;
        pub fn pm_dist_barrier(d: *mut PmDist) -> *mut c_char;
        pub fn pm_dist_lost_ranks(
            d: *mut PmDist,
            wait_ms: i64,
            lost: *mut i32,
            n_lost: *mut i32,
        ) -> *mut c_char;
    }
}

/// Gradients are all-reduced in flat buckets of at most this many bytes (DDP's default).
const BUCKET_BYTES: i64 = 25 << 20;
/// How long a rank whose collective failed waits for the others to answer the roll call.
const ROLL_CALL: Duration = Duration::from_secs(3);

/// Where this process sits in a multi-process job, from the launcher's environment.
#[derive(Debug, Clone, PartialEq)]
pub struct Launch {
    pub rank: usize,
    pub world: usize,
    pub local_rank: usize,
    /// Ranks on this node, when the launcher says (`LOCAL_WORLD_SIZE`, `SLURM_NTASKS_PER_NODE`).
    pub local_world: Option<usize>,
    pub master_addr: String,
    pub master_port: u16,
    /// torchrun hosts the store itself (`TORCHELASTIC_USE_AGENT_STORE`): every rank is a
    /// client, and keys live under this prefix.
    pub agent_store_prefix: Option<String>,
}

impl Launch {
    /// The job this process belongs to; `None` without launcher variables or for a world of 1.
    pub fn from_env() -> Result<Option<Launch>> {
        Self::from_vars(|k| std::env::var(k).ok().filter(|v| !v.is_empty()))
    }

    /// [`Launch::from_env`] over any variable lookup (tests).
    pub fn from_vars(get: impl Fn(&str) -> Option<String>) -> Result<Option<Launch>> {
        let num = |k: &str| -> Result<Option<usize>> {
            get(k)
                .map(|v| v.trim().parse::<usize>())
                .transpose()
                .with_context(|| format!("environment variable {k} is not a number"))
        };
        // Slurm writes tasks per node as "8", "8(x4)" or "2,1": the leading count.
        let lead = |k: &str| {
            get(k).and_then(|v| {
                let d: String = v
                    .trim()
                    .chars()
                    .take_while(|c| c.is_ascii_digit())
                    .collect();
                d.parse::<usize>().ok()
            })
        };
        let (world, rank, local, local_world, from) = if let Some(w) = num("WORLD_SIZE")? {
            let rank = num("RANK")?.context("WORLD_SIZE is set but RANK is not")?;
            let local = num("LOCAL_RANK")?.unwrap_or(0);
            (w, rank, local, num("LOCAL_WORLD_SIZE")?, "torchrun")
        } else if let Some(w) = num("SLURM_NTASKS")? {
            let rank =
                num("SLURM_PROCID")?.context("SLURM_NTASKS is set but SLURM_PROCID is not")?;
            let local = num("SLURM_LOCALID")?.unwrap_or(0);
            (w, rank, local, lead("SLURM_NTASKS_PER_NODE"), "slurm")
        } else {
            return Ok(None);
        };
        if world <= 1 {
            return Ok(None);
        }
        if rank >= world {
            bail!("rank {rank} is not below the world size {world}");
        }
        let master_addr = match (get("MASTER_ADDR"), from) {
            (Some(a), _) => a,
            (None, "slurm") => first_host(
                &get("SLURM_JOB_NODELIST")
                    .or_else(|| get("SLURM_NODELIST"))
                    .context("Slurm job without MASTER_ADDR or SLURM_JOB_NODELIST")?,
            )?,
            (None, _) => bail!("WORLD_SIZE is set but MASTER_ADDR is not"),
        };
        let master_port = match get("MASTER_PORT") {
            Some(p) => p
                .trim()
                .parse()
                .with_context(|| format!("MASTER_PORT = {p:?} is not a port"))?,
            None if from == "slurm" => 29500,
            None => bail!("WORLD_SIZE is set but MASTER_PORT is not"),
        };
        let agent_store_prefix = (get("TORCHELASTIC_USE_AGENT_STORE").as_deref() == Some("True"))
            .then(|| {
                let restart = get("TORCHELASTIC_RESTART_COUNT").unwrap_or_else(|| "0".into());
                format!("/worker/attempt_{restart}")
            });
        Ok(Some(Launch {
            rank,
            world,
            local_rank: local,
            local_world,
            master_addr,
            master_port,
            agent_store_prefix,
        }))
    }
}

/// The first host of a Slurm node list: `node[03-05,7],gpu1` -> `node03`.
pub fn first_host(list: &str) -> Result<String> {
    let list = list.trim();
    let end = list
        .char_indices()
        .scan(0i32, |depth, (i, c)| {
            match c {
                '[' => *depth += 1,
                ']' => *depth -= 1,
                _ => {}
            }
            Some((i, c, *depth))
        })
        .find(|&(_, c, d)| c == ',' && d == 0)
        .map_or(list.len(), |(i, _, _)| i);
    let first = &list[..end];
    let host = match first.find('[') {
        None => first.to_string(),
        Some(open) => {
            let inner = first[open + 1..].trim_end_matches(']');
            let pick = inner.split([',', '-']).next().unwrap_or("");
            format!("{}{}", &first[..open], pick)
        }
    };
    if host.is_empty() {
        bail!("cannot read a host from the Slurm node list {list:?}");
    }
    Ok(host)
}

/// A connected process group. Collectives must be called in the same order on every rank.
pub struct Group {
    raw: NonNull<ffi::PmDist>,
    pub rank: usize,
    pub world: usize,
    pub local_rank: usize,
    /// CUDA tensors go through NCCL (else through Gloo via host memory).
    pub nccl: bool,
    /// Whether rank 0 hosts the store (else torchrun's agent does).
    own_store: bool,
}

// SAFETY: c10d's process group and store are thread-safe objects; the training loop calls
// them from one thread at a time, in the same order on every rank.
unsafe impl Send for Group {}
unsafe impl Sync for Group {}

impl Drop for Group {
    fn drop(&mut self) {
        unsafe { ffi::pm_dist_free(self.raw.as_ptr()) }
    }
}

/// Turns a C error string into `Err`, freeing it.
fn check(err: *mut c_char) -> std::result::Result<(), String> {
    if err.is_null() {
        return Ok(());
    }
    let msg = unsafe { CStr::from_ptr(err) }
        .to_string_lossy()
        .into_owned();
    unsafe { ffi::pm_dist_free_str(err) };
    Err(msg)
}

/// c10d's messages carry a C++ stack trace after the first line.
fn first_line(msg: &str) -> &str {
    msg.lines().next().unwrap_or(msg).trim()
}

/// Whether this build can reduce CUDA tensors over NCCL (a CUDA libtorch, `setup.sh --cuda`).
pub fn has_nccl() -> bool {
    unsafe { ffi::pm_dist_has_nccl() != 0 }
}

/// Whether a run of `launch` on CUDA (`cuda`) with `gpus` local GPUs reduces over NCCL.
/// `auto` needs a GPU for each rank of the node: NCCL refuses two ranks on one device.
pub fn use_nccl(
    backend: DistBackend,
    cuda: bool,
    nccl_built: bool,
    launch: &Launch,
    gpus: usize,
) -> Result<bool> {
    match backend {
        DistBackend::Gloo => Ok(false),
        DistBackend::Nccl if !cuda => bail!("train.dist_backend = nccl needs --device cuda"),
        DistBackend::Nccl if !nccl_built => bail!(
            "train.dist_backend = nccl: this planmae was built without NCCL \
             (install with scripts/setup.sh --cuda and rebuild)"
        ),
        DistBackend::Nccl => Ok(true),
        DistBackend::Auto => Ok(cuda
            && nccl_built
            && launch
                .local_world
                .map_or(launch.local_rank < gpus, |n| n <= gpus)),
    }
}

impl Group {
    /// Rendezvous, a Gloo group and, with `nccl`, an NCCL group for CUDA tensors; `timeout`
    /// bounds the rendezvous and every later collective. Gloo binds to `GLOO_SOCKET_IFNAME`
    /// when set, to 127.0.0.1 when the master is this machine's loopback, else to this
    /// machine's hostname.
    pub fn connect(l: &Launch, timeout: Duration, nccl: bool) -> Result<Group> {
        let loopback = l.master_addr == "localhost" || l.master_addr.starts_with("127.");
        let iface = std::env::var("GLOO_SOCKET_IFNAME").unwrap_or_default();
        let bind = if loopback { "127.0.0.1" } else { "" };
        let cstr = |s: &str| CString::new(s).context("a NUL byte in a rendezvous setting");
        let (host, prefix) = (
            cstr(&l.master_addr)?,
            cstr(l.agent_store_prefix.as_deref().unwrap_or(""))?,
        );
        let (iface, bind) = (cstr(&iface)?, cstr(bind)?);
        let own_store = l.agent_store_prefix.is_none();
        let mut raw = std::ptr::null_mut();
        let err = unsafe {
            ffi::pm_dist_new(
                host.as_ptr(),
                l.master_port as i32,
                l.rank as i32,
                l.world as i32,
                (own_store && l.rank == 0) as i32,
                prefix.as_ptr(),
                iface.as_ptr(),
                bind.as_ptr(),
                timeout.as_millis().min(i64::MAX as u128) as i64,
                1,
                nccl as i32,
                &mut raw,
            )
        };
        check(err).map_err(|e| {
            anyhow::anyhow!(
                "rank {} of {}: rendezvous at {}:{} failed within {:.0} s: {}",
                l.rank,
                l.world,
                l.master_addr,
                l.master_port,
                timeout.as_secs_f64(),
                first_line(&e)
            )
        })?;
        let g = Group {
            raw: NonNull::new(raw).context("c10d returned no process group")?,
            rank: l.rank,
            world: l.world,
            local_rank: l.local_rank,
            nccl,
            own_store,
        };
        // Every rank must send its CUDA tensors the same way, or the collectives mismatch.
        let votes = Tensor::from_slice(&[nccl as u8 as f32]);
        g.all_reduce_sum(&votes)?;
        let votes = votes.double_value(&[0]) as usize;
        if votes != 0 && votes != g.world {
            bail!(
                "rank {} of {}: {votes} of {} ranks chose NCCL (give every node as many GPUs \
                 as ranks, or set train.dist_backend)",
                g.rank,
                g.world,
                g.world
            );
        }
        Ok(g)
    }

    /// `t` (any device) becomes the sum of every rank's `t`.
    pub fn all_reduce_sum(&self, t: &Tensor) -> Result<()> {
        self.collective(t, "all-reduce", |d, p| unsafe {
            ffi::pm_dist_all_reduce_sum(d, p)
        })
    }

    /// `t` becomes rank `root`'s `t`.
    pub fn broadcast(&self, t: &Tensor, root: usize) -> Result<()> {
        self.collective(t, "broadcast", |d, p| unsafe {
            ffi::pm_dist_broadcast(d, p, root as i32)
        })
    }

    pub fn barrier(&self) -> Result<()> {
        check(unsafe { ffi::pm_dist_barrier(self.raw.as_ptr()) }).map_err(|e| self.lost(&e))
    }

    /// Runs a collective on `t` itself when its backend takes it (a host tensor: Gloo; a CUDA
    /// one with NCCL), else on a contiguous host copy that is written back.
    fn collective(
        &self,
        t: &Tensor,
        what: &str,
        f: impl FnOnce(*mut ffi::PmDist, *mut torch_sys::C_tensor) -> *mut c_char,
    ) -> Result<()> {
        let direct = t.is_contiguous() && (t.device() == Device::Cpu || self.nccl);
        let mut host = if direct {
            t.shallow_clone()
        } else {
            t.to_device(Device::Cpu).contiguous()
        };
        check(f(self.raw.as_ptr(), host.as_mut_ptr()))
            .map_err(|e| self.lost(&e).context(format!("{what} failed")))?;
        if !direct {
            tch::no_grad(|| t.shallow_clone().copy_(&host));
        }
        Ok(())
    }

    /// After a failed collective: which ranks are gone (a roll call through the store), as the
    /// error to exit with.
    fn lost(&self, cause: &str) -> anyhow::Error {
        let mut lost = vec![0i32; self.world];
        let mut n = 0i32;
        let wait = ROLL_CALL.as_millis() as i64;
        let r = check(unsafe {
            ffi::pm_dist_lost_ranks(self.raw.as_ptr(), wait, lost.as_mut_ptr(), &mut n)
        });
        let who = match r {
            Ok(()) if n > 0 => {
                let l: Vec<String> = lost[..n as usize].iter().map(|r| r.to_string()).collect();
                format!(
                    "lost rank {} (no answer within {} s)",
                    l.join(", "),
                    ROLL_CALL.as_secs()
                )
            }
            Ok(()) => "every rank answered the roll call (a stalled collective?)".into(),
            Err(e) if self.own_store => format!(
                "lost rank 0 (it hosts the rendezvous store, which is unreachable: {})",
                first_line(&e)
            ),
            Err(e) => format!(
                "torchrun's rendezvous store is unreachable: {}",
                first_line(&e)
            ),
        };
        anyhow::anyhow!(
            "rank {} of {}: {who}; cause: {}",
            self.rank,
            self.world,
            first_line(cause)
        )
    }

    /// Every variable of `vars` becomes rank 0's (flattened in buckets).
    pub fn broadcast_vars(&self, vars: &[Tensor]) -> Result<()> {
        for bucket in buckets(vars) {
            let flat = flatten(&vars[bucket.clone()]);
            self.broadcast(&flat, 0)?;
            unflatten(&flat, &vars[bucket]);
        }
        Ok(())
    }

    /// Averages the gradients of `params` over the ranks (flatten, one all-reduce a bucket,
    /// unflatten), and with them `extra` (a 1-d vector: the step's scalars); returns the
    /// averaged `extra`. Parameters without a gradient on any rank (the decoder in
    /// pretraining) are left out, agreed by one small all-reduce of the flags; one without a
    /// gradient here but with one elsewhere counts as zero and stays undefined here.
    pub fn average_gradients(&self, params: &[Tensor], extra: &Tensor) -> Result<Tensor> {
        tch::no_grad(|| {
            let local: Vec<Tensor> = params.iter().map(|p| p.grad()).collect();
            let flags: Vec<f32> = local.iter().map(|g| g.defined() as u8 as f32).collect();
            let flags = Tensor::from_slice(&flags);
            self.all_reduce_sum(&flags)?;
            let flags = Vec::<f32>::try_from(&flags)?;
            let grads: Vec<Tensor> = local
                .into_iter()
                .zip(params)
                .zip(flags)
                .filter(|(_, f)| *f > 0.0)
                .map(|((g, p), _)| if g.defined() { g } else { p.zeros_like() })
                .collect();
            let all = buckets(&grads);
            let last = all.len().saturating_sub(1);
            let mut extra_out = extra.shallow_clone();
            let scale = 1.0 / self.world as f64;
            for (k, bucket) in all.into_iter().enumerate() {
                let flat = flatten(&grads[bucket.clone()]);
                if k != last {
                    self.all_reduce_sum(&flat)?;
                    unflatten(&(flat * scale), &grads[bucket]);
                    continue;
                }
                let n = flat.numel() as i64;
                let e = extra.to_device(flat.device()).to_kind(flat.kind());
                let joined = Tensor::cat(&[flat, e], 0);
                self.all_reduce_sum(&joined)?;
                let joined = joined * scale;
                unflatten(&joined.narrow(0, 0, n), &grads[bucket]);
                extra_out = joined
                    .narrow(0, n, extra.numel() as i64)
                    .to_kind(extra.kind())
                    .to_device(extra.device());
            }
            Ok(extra_out)
        })
    }
}

/// Index ranges of `ts` whose bytes stay within [`BUCKET_BYTES`] (a larger tensor is a bucket
/// of its own); at least one (empty) bucket.
fn buckets(ts: &[Tensor]) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    let (mut start, mut bytes) = (0usize, 0i64);
    for (i, t) in ts.iter().enumerate() {
        let b = t.numel() as i64 * t.kind().elt_size_in_bytes() as i64;
        if i > start && bytes + b > BUCKET_BYTES {
            out.push(start..i);
            start = i;
            bytes = 0;
        }
        bytes += b;
    }
    out.push(start..ts.len());
    out
}

/// One contiguous f32 vector of `ts` (in order); empty for none.
fn flatten(ts: &[Tensor]) -> Tensor {
    if ts.is_empty() {
        return Tensor::zeros([0], (Kind::Float, Device::Cpu));
    }
    let parts: Vec<Tensor> = ts.iter().map(|t| t.detach().reshape([-1])).collect();
    Tensor::cat(&parts, 0)
}

/// Copies into each of `ts` its slice of `flat` (in place).
fn unflatten(flat: &Tensor, ts: &[Tensor]) {
    let mut at = 0i64;
    for t in ts {
        let n = t.numel() as i64;
        let part = flat.narrow(0, at, n).view_as(t);
        tch::no_grad(|| t.shallow_clone().copy_(&part));
        at += n;
    }
}

static GROUP: OnceLock<Group> = OnceLock::new();

/// Joins the job the environment describes (once per process), with collectives bounded by
/// `timeout_s` and CUDA tensors (`cuda`: the run is on a GPU) reduced as `backend` says;
/// `None` when the process trains alone.
pub fn init_from_env(
    timeout_s: f64,
    backend: DistBackend,
    cuda: bool,
) -> Result<Option<&'static Group>> {
    if let Some(g) = GROUP.get() {
        return Ok(Some(g));
    }
    let Some(launch) = Launch::from_env()? else {
        return Ok(None);
    };
    if timeout_s.is_nan() || timeout_s <= 0.0 {
        bail!("train.dist_timeout_s = {timeout_s} must be positive");
    }
    let gpus = if cuda {
        tch::Cuda::device_count().max(0) as usize
    } else {
        0
    };
    let nccl = use_nccl(backend, cuda, has_nccl(), &launch, gpus)?;
    let t = Instant::now();
    let g = Group::connect(&launch, Duration::from_secs_f64(timeout_s), nccl)?;
    if launch.rank == 0 {
        let how = match (cuda, nccl) {
            (true, true) => "NCCL (CUDA tensors, device to device) and Gloo",
            (true, false) => "Gloo (CUDA tensors staged through host memory)",
            _ => "Gloo",
        };
        eprintln!(
            "data-parallel: {} ranks over {how} (rendezvous {}:{}, {:.1} s)",
            launch.world,
            launch.master_addr,
            launch.master_port,
            t.elapsed().as_secs_f64()
        );
    }
    Ok(Some(GROUP.get_or_init(|| g)))
}

/// The process group, once [`init_from_env`] joined one.
pub fn group() -> Option<&'static Group> {
    GROUP.get()
}

/// (rank, world) of this process: (0, 1) when it trains alone.
pub fn part() -> (usize, usize) {
    group().map_or((0, 1), |g| (g.rank, g.world))
}

thread_local! {
    /// Set while a training step's forward runs: batch-shaped draws and loss denominators are
    /// then the global batch's.
    static IN_STEP: Cell<bool> = const { Cell::new(false) };
    /// The first collective that failed inside a forward, reported after it.
    static FAILED: std::cell::RefCell<Option<anyhow::Error>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f` (a training step's forward) with global-batch draws and denominators, then
/// reports a collective that failed inside it.
pub fn in_step<R>(f: impl FnOnce() -> Result<R>) -> Result<R> {
    IN_STEP.with(|s| s.set(true));
    let r = f();
    IN_STEP.with(|s| s.set(false));
    if let Some(e) = FAILED.with(|x| x.borrow_mut().take()) {
        return Err(e);
    }
    r
}

fn stepping() -> Option<&'static Group> {
    group().filter(|_| IN_STEP.with(|s| s.get()))
}

/// `Tensor::rand(shape)` for a tensor whose first axis is this rank's slice of the batch:
/// inside a distributed training step, drawn for the global batch and sliced, so each sample
/// draws what it would in one process with the global batch.
pub fn batch_rand(shape: &[i64], opts: (Kind, Device)) -> Tensor {
    match stepping() {
        None => Tensor::rand(shape, opts),
        Some(g) => {
            let mut global = shape.to_vec();
            global[0] *= g.world as i64;
            Tensor::rand(&global, opts).narrow(0, g.rank as i64 * shape[0], shape[0])
        }
    }
}

/// The denominator of a mean over the masked entries of a batch, `count` (a 0-d count) at
/// least 1: inside a distributed step, the global count / world, so that averaging the ranks'
/// gradients gives the global batch's.
pub fn mean_denominator(count: &Tensor) -> Tensor {
    let Some(g) = stepping() else {
        return count.clamp_min(1.0);
    };
    // On its own device: the collective stages it through the host when its backend needs.
    let total = count.detach().to_kind(Kind::Double).reshape([1]);
    if let Err(e) = g.all_reduce_sum(&total) {
        FAILED.with(|x| {
            let mut x = x.borrow_mut();
            if x.is_none() {
                *x = Some(e.context("a loss denominator"));
            }
        });
    }
    (total.clamp_min(1.0) / g.world as f64)
        .to_kind(count.kind())
        .to_device(count.device())
        .reshape(count.size())
}

/// Test hook for the fault tests: `PLANMAE_TEST_KILL=RANK:STEP` makes that rank SIGKILL itself
/// right after finishing step STEP (and its checkpoint, when one is due).
pub fn fault_hook(step: usize) {
    let Some(g) = group() else { return };
    let Ok(spec) = std::env::var("PLANMAE_TEST_KILL") else {
        return;
    };
    if spec.split_once(':').map(|(r, s)| (r.parse(), s.parse())) == Some((Ok(g.rank), Ok(step))) {
        eprintln!("rank {}: PLANMAE_TEST_KILL after step {step}", g.rank);
        unsafe { libc::kill(libc::getpid(), libc::SIGKILL) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vars<'a>(kv: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |k| kv.iter().find(|(a, _)| *a == k).map(|(_, v)| v.to_string())
    }

    #[test]
    fn launch_contracts() {
        assert_eq!(Launch::from_vars(vars(&[])).unwrap(), None);
        assert_eq!(
            Launch::from_vars(vars(&[("WORLD_SIZE", "1"), ("RANK", "0")])).unwrap(),
            None
        );
        let t = Launch::from_vars(vars(&[
            ("WORLD_SIZE", "8"),
            ("RANK", "5"),
            ("LOCAL_RANK", "1"),
            ("MASTER_ADDR", "n1"),
            ("MASTER_PORT", "29400"),
            ("TORCHELASTIC_USE_AGENT_STORE", "True"),
        ]))
        .unwrap()
        .unwrap();
        assert_eq!(
            (t.rank, t.world, t.local_rank, t.master_port),
            (5, 8, 1, 29400)
        );
        assert_eq!(t.agent_store_prefix.as_deref(), Some("/worker/attempt_0"));
        assert_eq!(t.local_world, None);
        let s = Launch::from_vars(vars(&[
            ("SLURM_NTASKS", "4"),
            ("SLURM_PROCID", "3"),
            ("SLURM_LOCALID", "1"),
            ("SLURM_NTASKS_PER_NODE", "2(x2)"),
            ("SLURM_JOB_NODELIST", "gpu[07-08],cpu1"),
        ]))
        .unwrap()
        .unwrap();
        assert_eq!(s.local_world, Some(2));
        assert_eq!(
            (s.master_addr.as_str(), s.master_port, s.rank),
            ("gpu07", 29500, 3)
        );
        let e = Launch::from_vars(vars(&[("WORLD_SIZE", "2"), ("RANK", "2")])).unwrap_err();
        assert!(e.to_string().contains("not below"), "{e}");
        let e = Launch::from_vars(vars(&[("WORLD_SIZE", "2"), ("RANK", "1")])).unwrap_err();
        assert!(e.to_string().contains("MASTER_ADDR"), "{e}");
    }

    #[test]
    fn backend_choice() {
        let at = |local_rank, local_world| Launch {
            rank: local_rank,
            world: 8,
            local_rank,
            local_world,
            master_addr: "n1".into(),
            master_port: 29500,
            agent_store_prefix: None,
        };
        let auto = |cuda, built, l: &Launch, gpus| {
            use_nccl(DistBackend::Auto, cuda, built, l, gpus).unwrap()
        };
        // One GPU a rank on a CUDA build: NCCL; otherwise Gloo, never an error.
        assert!(auto(true, true, &at(3, Some(4)), 4));
        assert!(
            !auto(true, true, &at(1, Some(2)), 1),
            "two ranks share a GPU"
        );
        assert!(!auto(true, false, &at(0, Some(2)), 2), "built without NCCL");
        assert!(!auto(false, true, &at(0, Some(2)), 2), "a CPU run");
        // Without the node's rank count, the rank's own GPU decides.
        assert!(auto(true, true, &at(1, None), 2));
        assert!(!auto(true, true, &at(2, None), 2));
        assert!(!use_nccl(DistBackend::Gloo, true, true, &at(0, Some(1)), 8).unwrap());
        let e = use_nccl(DistBackend::Nccl, false, true, &at(0, None), 0).unwrap_err();
        assert!(e.to_string().contains("--device cuda"), "{e}");
        let e = use_nccl(DistBackend::Nccl, true, false, &at(0, None), 1).unwrap_err();
        assert!(e.to_string().contains("setup.sh --cuda"), "{e}");
    }

    #[test]
    fn slurm_first_host() {
        assert_eq!(first_host("node1").unwrap(), "node1");
        assert_eq!(first_host("a[3,5-7],b").unwrap(), "a3");
        assert_eq!(first_host("x-1,y").unwrap(), "x-1");
    }

    #[test]
    fn buckets_split_by_bytes() {
        let big = Tensor::zeros([(BUCKET_BYTES / 4) - 10], (Kind::Float, Device::Cpu));
        let small = Tensor::zeros([20], (Kind::Float, Device::Cpu));
        let ts = [small.shallow_clone(), big, small.shallow_clone(), small];
        assert_eq!(buckets(&ts), vec![0..1, 1..2, 2..4]);
        assert_eq!(buckets(&[]), vec![0..0]);
    }
}
