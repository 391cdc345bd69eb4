//! AdamW (Loshchilov & Hutter) with state we can save: `tch`'s optimizers keep theirs inside
//! libtorch where it cannot be written out, which rules out an exact resume.
//!
//! Semantics follow `torch.optim.AdamW` with `zero_grad(set_to_none=False)`: moment state is
//! created the first time a parameter has a gradient, and from then on a step without a gradient
//! counts as a zero gradient. State existence is therefore part of the checkpoint, so a resumed
//! run (whose gradients all start undefined) updates exactly the parameters the uninterrupted one
//! would have.

use std::collections::HashMap;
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

struct State {
    exp_avg: Tensor,
    exp_avg_sq: Tensor,
    step: i64,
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
    pub fn clip_grad_norm(&mut self, max_norm: f64) -> Tensor {
        tch::no_grad(|| {
            let mut grads: Vec<Tensor> = self
                .params
                .iter()
                .map(|p| p.var.grad())
                .filter(|g| g.defined())
                .collect();
            if grads.is_empty() {
                return Tensor::zeros([], (Kind::Float, tch::Device::Cpu));
            }
            let norms: Vec<Tensor> = grads
                .iter()
                .map(|g| g.to_kind(Kind::Float).norm())
                .collect();
            let total = Tensor::stack(&norms, 0).norm();
            if max_norm > 0.0 {
                let coef = ((&total + 1e-6).reciprocal() * max_norm).clamp_max(1.0);
                for g in &mut grads {
                    let _ = g.g_mul_(&coef.to_kind(g.kind()));
                }
            }
            total
        })
    }

    /// One AdamW update at learning rate `lr`, in place.
    pub fn step(&mut self, lr: f64) {
        let (b1, b2, eps, wd) = (self.beta1, self.beta2, self.eps, self.weight_decay);
        self.steps += 1;
        tch::no_grad(|| {
            for p in &mut self.params {
                let g = p.var.grad();
                if !g.defined() && p.state.is_none() {
                    continue;
                }
                let g = if g.defined() { g } else { p.var.zeros_like() };
                let st = p.state.get_or_insert_with(|| State {
                    exp_avg: p.var.zeros_like(),
                    exp_avg_sq: p.var.zeros_like(),
                    step: 0,
                });
                st.step += 1;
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
                    Some(State {
                        exp_avg: m.to_device(dev).to_kind(kind),
                        exp_avg_sq: v.to_device(dev).to_kind(kind),
                        step: s.int64_value(&[0]),
                    })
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
