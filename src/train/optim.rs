//! AdamW (Loshchilov & Hutter) with state we can save: `tch`'s optimizers keep theirs inside
//! libtorch where it cannot be written out, which rules out an exact resume.
//!
//! The update and the gradient norm run as libtorch's multi-tensor kernels
//! (`_fused_adamw_`, `_foreach_norm`, through `csrc/optim.cpp`): one call for all parameters
//! instead of ~10 ops each (the paper model has ~500 tensors). [`AdamW::step_reference`] is the
//! same update op by op, which the tests compare it with.
//!
//! Semantics follow `torch.optim.AdamW` with `zero_grad(set_to_none=False)`: moment state is
//! created the first time a parameter has a gradient, and from then on a step without a gradient
//! counts as a zero gradient. State existence is therefore part of the checkpoint, so a resumed
//! run (whose gradients all start undefined) updates exactly the parameters the uninterrupted one
//! would have.

use std::collections::HashMap;
use std::os::raw::{c_char, c_int};
use std::path::Path;

use anyhow::{bail, Context, Result};
use tch::{nn::VarStore, Kind, Tensor};

/// Parameters that get no weight decay: biases, normalisation gains, embeddings and learned
/// tokens, by name. Decaying them shrinks scales and lookup tables towards zero for no
/// regularisation benefit (the usual BERT/MAE recipe).
pub fn default_no_decay(name: &str) -> bool {
    let last = name.rsplit('.').next().unwrap_or(name);
    if last == "bias" || last.ends_with("_bias") {
        return true;
    }
    name.split('.').any(|seg| {
        let s = seg.to_ascii_lowercase();
        let ln = s == "ln"
            || s.starts_with("ln_")
            || s.ends_with("_ln")
            || (s.starts_with("ln") && s[2..].chars().all(|c| c.is_ascii_digit()));
        ln || s.contains("norm") || s.contains("embed") || s.contains("token")
    })
}

extern "C" {
    fn planmae_optim_last_error() -> *const c_char;
    fn planmae_fused_adamw(
        params: *mut *mut torch_sys::C_tensor,
        grads: *mut *mut torch_sys::C_tensor,
        exp_avgs: *mut *mut torch_sys::C_tensor,
        exp_avg_sqs: *mut *mut torch_sys::C_tensor,
        steps: *mut *mut torch_sys::C_tensor,
        n: usize,
        lr: f64,
        beta1: f64,
        beta2: f64,
        weight_decay: f64,
        eps: f64,
    ) -> c_int;
    fn planmae_clip_grad_norm(
        grads: *mut *mut torch_sys::C_tensor,
        n: usize,
        max_norm: f64,
        total: *mut *mut torch_sys::C_tensor,
    ) -> c_int;
}

/// A failed shim call: libtorch's message.
fn shim_error(rc: c_int, what: &str) -> Result<()> {
    crate::util::shim_result(rc, planmae_optim_last_error, what)
}

/// tch handles of `ts` for a tensor-list call; the tensors must outlive the call.
fn handles(ts: &[&Tensor]) -> Vec<*mut torch_sys::C_tensor> {
    ts.iter()
        .map(|t| t.as_ptr() as *mut torch_sys::C_tensor)
        .collect()
}

struct State {
    exp_avg: Tensor,
    exp_avg_sq: Tensor,
    step: i64,
    /// `step` as the 0-d fp32 tensor the fused kernel reads (and increments).
    step_t: Tensor,
}

impl State {
    fn new(exp_avg: Tensor, exp_avg_sq: Tensor, step: i64) -> State {
        let step_t = Tensor::from(step as f32).to_device(exp_avg.device());
        State {
            exp_avg,
            exp_avg_sq,
            step,
            step_t,
        }
    }
}

struct Param {
    name: String,
    var: Tensor,
    decay: bool,
    state: Option<State>,
}

pub struct AdamW {
    params: Vec<Param>,
    pub beta1: f64,
    pub beta2: f64,
    pub eps: f64,
    pub weight_decay: f64,
    steps: i64,
}

impl AdamW {
    /// Optimises every trainable variable of `vs`, decaying all but [`default_no_decay`] names.
    pub fn new(vs: &VarStore, weight_decay: f64) -> AdamW {
        Self::with_no_decay(vs, weight_decay, default_no_decay)
    }

    pub fn with_no_decay(
        vs: &VarStore,
        weight_decay: f64,
        no_decay: impl Fn(&str) -> bool,
    ) -> AdamW {
        let mut vars: Vec<(String, Tensor)> = vs
            .variables()
            .into_iter()
            .filter(|(_, t)| t.requires_grad())
            .collect();
        // The var store is a HashMap: a fixed order keeps the grad-norm sum, and so the run,
        // bit-identical across processes.
        vars.sort_by(|a, b| a.0.cmp(&b.0));
        let params = vars
            .into_iter()
            .map(|(name, var)| Param {
                decay: !no_decay(&name),
                name,
                var,
                state: None,
            })
            .collect();
        AdamW {
            params,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            weight_decay,
            steps: 0,
        }
    }

    /// Optimizer steps taken (restored by [`AdamW::load`]).
    pub fn steps(&self) -> i64 {
        self.steps
    }

    /// (name, decayed) for every optimised parameter, sorted by name.
    pub fn param_names(&self) -> Vec<(String, bool)> {
        self.params
            .iter()
            .map(|p| (p.name.clone(), p.decay))
            .collect()
    }

    /// The optimised parameters (shallow handles), sorted by name: the same order in every
    /// process, which the data-parallel gradient buckets rely on.
    pub fn params(&self) -> Vec<Tensor> {
        self.params.iter().map(|p| p.var.shallow_clone()).collect()
    }

    pub fn zero_grad(&mut self) {
        for p in &mut self.params {
            p.var.zero_grad();
        }
    }

    /// Global L2 norm of all gradients before clipping; when `max_norm > 0`, gradients are
    /// scaled in place so the norm is at most `max_norm`. Returned as a 0-d tensor so the caller
    /// decides when to synchronise.
    pub fn clip_grad_norm(&mut self, max_norm: f64) -> Result<Tensor> {
        let grads: Vec<Tensor> = self
            .params
            .iter()
            .map(|p| p.var.grad())
            .filter(|g| g.defined())
            .collect();
        if grads.is_empty() {
            return Ok(Tensor::zeros([], (Kind::Float, tch::Device::Cpu)));
        }
        let mut h = handles(&grads.iter().collect::<Vec<_>>());
        let mut total: *mut torch_sys::C_tensor = std::ptr::null_mut();
        // SAFETY: `h` holds live handles of `grads` for the call's duration; on success the
        // shim stores a new heap tensor in `total`, which `from_ptr` takes ownership of.
        let rc = tch::no_grad(|| unsafe {
            planmae_clip_grad_norm(h.as_mut_ptr(), h.len(), max_norm, &mut total)
        });
        shim_error(rc, "gradient norm")?;
        Ok(unsafe { Tensor::from_ptr(total) })
    }

    /// One AdamW update at learning rate `lr`, in place, by the fused multi-tensor kernel (two
    /// calls: the decayed parameters and the others).
    pub fn step(&mut self, lr: f64) -> Result<()> {
        let (b1, b2, eps, wd) = (self.beta1, self.beta2, self.eps, self.weight_decay);
        self.steps += 1;
        let mut groups: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
        // Gradients of stateful parameters without one this step count as zeros.
        let mut zeros: HashMap<usize, Tensor> = HashMap::new();
        for (i, p) in self.params.iter_mut().enumerate() {
            let g = p.var.grad();
            if !g.defined() && p.state.is_none() {
                continue;
            }
            if !g.defined() {
                zeros.insert(i, p.var.zeros_like());
            }
            let st = p
                .state
                .get_or_insert_with(|| State::new(p.var.zeros_like(), p.var.zeros_like(), 0));
            st.step += 1;
            groups[usize::from(p.decay && wd != 0.0)].push(i);
        }
        for (decayed, idx) in groups.iter().enumerate() {
            if idx.is_empty() {
                continue;
            }
            let grads: Vec<Tensor> = idx
                .iter()
                .map(|i| match zeros.get(i) {
                    Some(z) => z.shallow_clone(),
                    None => self.params[*i].var.grad(),
                })
                .collect();
            let ps: Vec<&Param> = idx.iter().map(|&i| &self.params[i]).collect();
            let sts: Vec<&State> = ps
                .iter()
                .map(|p| p.state.as_ref().expect("state created above"))
                .collect();
            let mut vars = handles(&ps.iter().map(|p| &p.var).collect::<Vec<_>>());
            let mut g = handles(&grads.iter().collect::<Vec<_>>());
            let mut m = handles(&sts.iter().map(|s| &s.exp_avg).collect::<Vec<_>>());
            let mut v = handles(&sts.iter().map(|s| &s.exp_avg_sq).collect::<Vec<_>>());
            let mut s = handles(&sts.iter().map(|s| &s.step_t).collect::<Vec<_>>());
            let decay = if decayed == 1 { wd } else { 0.0 };
            // SAFETY: every handle points at a tensor owned by `self.params` or `grads`, alive
            // and not otherwise borrowed during the call, which updates them in place.
            let rc = tch::no_grad(|| unsafe {
                planmae_fused_adamw(
                    vars.as_mut_ptr(),
                    g.as_mut_ptr(),
                    m.as_mut_ptr(),
                    v.as_mut_ptr(),
                    s.as_mut_ptr(),
                    idx.len(),
                    lr,
                    b1,
                    b2,
                    decay,
                    eps,
                )
            });
            shim_error(rc, "fused AdamW")?;
        }
        Ok(())
    }

    /// [`AdamW::step`] op by op (the same arithmetic, ~10 ops a parameter), for tests.
    pub fn step_reference(&mut self, lr: f64) {
        let (b1, b2, eps, wd) = (self.beta1, self.beta2, self.eps, self.weight_decay);
        self.steps += 1;
        tch::no_grad(|| {
            for p in &mut self.params {
                let g = p.var.grad();
                if !g.defined() && p.state.is_none() {
                    continue;
                }
                let g = if g.defined() { g } else { p.var.zeros_like() };
                let st = p
                    .state
                    .get_or_insert_with(|| State::new(p.var.zeros_like(), p.var.zeros_like(), 0));
                st.step += 1;
                let _ = st.step_t.g_add_scalar_(1.0);
                if p.decay && wd != 0.0 {
                    let _ = p.var.g_mul_scalar_(1.0 - lr * wd);
                }
                let _ = st.exp_avg.lerp_(&g, 1.0 - b1);
                let _ = st.exp_avg_sq.g_mul_scalar_(b2);
                let _ = st.exp_avg_sq.addcmul_(&g, &(&g * (1.0 - b2)));
                let bc1 = 1.0 - b1.powi(st.step as i32);
                let bc2 = 1.0 - b2.powi(st.step as i32);
                let mut denom = st.exp_avg_sq.sqrt() / bc2.sqrt();
                let _ = denom.g_add_scalar_(eps);
                let _ = p.var.addcdiv_(&(&st.exp_avg * (-lr / bc1)), &denom);
            }
        });
    }

    /// Writes the moment state as safetensors keyed by parameter name, atomically.
    pub fn save(&self, path: &Path) -> Result<()> {
        let mut named: Vec<(String, Tensor)> =
            vec![("steps".into(), Tensor::from_slice(&[self.steps]))];
        for p in &self.params {
            if let Some(st) = &p.state {
                named.push((format!("exp_avg/{}", p.name), st.exp_avg.shallow_clone()));
                named.push((
                    format!("exp_avg_sq/{}", p.name),
                    st.exp_avg_sq.shallow_clone(),
                ));
                named.push((format!("step/{}", p.name), Tensor::from_slice(&[st.step])));
            }
        }
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(dir)?;
        let name = path
            .file_name()
            .context("optimizer path has no file name")?
            .to_string_lossy();
        let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
        Tensor::write_safetensors(&named, &tmp)
            .with_context(|| format!("writing {}", tmp.display()))?;
        std::fs::rename(&tmp, path)
            .with_context(|| format!("renaming {} -> {}", tmp.display(), path.display()))?;
        Ok(())
    }

    /// Restores state written by [`AdamW::save`] for the same parameters; a key naming a
    /// parameter this optimizer does not have, or a shape mismatch, is an error (wrong model).
    pub fn load(&mut self, path: &Path) -> Result<()> {
        let mut map: HashMap<String, Tensor> = Tensor::read_safetensors(path)
            .with_context(|| format!("reading optimizer state {}", path.display()))?
            .into_iter()
            .collect();
        let steps = map
            .remove("steps")
            .with_context(|| format!("{}: no `steps` entry", path.display()))?;
        for p in &mut self.params {
            let key = |k: &str| format!("{k}/{}", p.name);
            p.state = match (
                map.remove(&key("exp_avg")),
                map.remove(&key("exp_avg_sq")),
                map.remove(&key("step")),
            ) {
                (None, None, None) => None,
                (Some(m), Some(v), Some(s)) => {
                    for (what, t) in [("exp_avg", &m), ("exp_avg_sq", &v)] {
                        if t.size() != p.var.size() {
                            bail!(
                                "{}: {what} of `{}` has shape {:?}, parameter {:?}",
                                path.display(),
                                p.name,
                                t.size(),
                                p.var.size()
                            );
                        }
                    }
                    let dev = p.var.device();
                    let kind = p.var.kind();
                    Some(State::new(
                        m.to_device(dev).to_kind(kind),
                        v.to_device(dev).to_kind(kind),
                        s.int64_value(&[0]),
                    ))
                }
                _ => bail!("{}: incomplete state for `{}`", path.display(), p.name),
            };
        }
        if let Some(k) = map.keys().next() {
            bail!(
                "{}: state `{k}` belongs to no parameter of this model",
                path.display()
            );
        }
        self.steps = steps.int64_value(&[0]);
        Ok(())
    }
}
