//! Run configuration: one JSON file per preset in `configs/`, `--set section.key=value` overrides,
//! unknown keys rejected. The resolved config is written next to every output, so any run can be
//! repeated from its directory alone.

use std::path::Path;

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};

use crate::features::dims;

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Preset name, shown in reports.
    pub name: String,
    pub data: DataConfig,
    pub model: ModelConfig,
    pub pretrain: PretrainConfig,
    pub finetune: FinetuneConfig,
    pub train: TrainConfig,
    pub pack: PackConfig,
    /// `planmae simulate` (closed loop in SUMO); defaults for configs that predate it, so
    /// older checkpoints still load.
    #[serde(default)]
    pub simulate: SimulateConfig,
}

/// Feature geometry; the paper's "Dataset" paragraph. The `*_dim` entries are fixed by the feature
/// definitions (`features::dims`) and only checked, so a config states every number it runs with.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DataConfig {
    /// Seconds between frames.
    pub dt: f64,
    /// T_h: history frames before the current one.
    pub history: usize,
    /// T_f: future frames predicted and planned.
    pub future: usize,
    /// N: nearest agents kept.
    pub agents: usize,
    /// M: nearest lane segments kept.
    pub lanes: usize,
    /// P_m: points per lane segment.
    pub lane_points: usize,
    /// Spacing of lane points (m).
    pub lane_spacing: f64,
    /// Lanes are searched within this radius of the ego (m).
    pub map_radius: f64,
    /// P_r: points of the navigation route.
    pub route_points: usize,
    /// Spacing of route points (m); P_r * spacing is how far the route reaches (paper: 1500 m).
    pub route_spacing: f64,
    pub ego_dim: usize,
    pub agent_dim: usize,
    pub lane_dim: usize,
    pub route_dim: usize,
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum DecoderKind {
    /// Points generated chunk by chunk, each conditioned on those before (the paper).
    Autoregressive,
    /// All T_f points from one head (GameFormer's level heads), for comparison.
    OneShot,
}

/// How the decoder's trajectory heads express a trajectory.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum TrajectoryKind {
    /// Positions relative to the actor's current position (GameFormer); the default for
    /// configs that predate the key, so their checkpoints keep their meaning.
    #[default]
    Absolute,
    /// Per-frame displacements, integrated, on top of the actor's constant-velocity
    /// extrapolation (`model::kinematic`): an untrained head plans "keep driving", and a
    /// trajectory is as smooth as its displacements.
    Anchored,
    /// As `anchored`, but the ego's anchor follows the navigation route at its current speed
    /// (the `route-following` baseline): the plan then only has to learn how the speed and the
    /// lane position depart from it. Agents keep the constant-velocity anchor.
    RouteAnchored,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// D: embedding width.
    pub dim: usize,
    pub heads: usize,
    /// K_T: fusion encoder blocks.
    pub encoder_layers: usize,
    /// K_C: decoder levels (each a cross-attention stage over the scene).
    pub decoder_levels: usize,
    /// m: modes per agent.
    pub modes: usize,
    /// Feed-forward width as a multiple of D.
    pub ff_mult: usize,
    pub dropout: f64,
    /// PlanTF state dropout probability for velocity, acceleration and steer tokens.
    pub state_dropout: f64,
    pub decoder: DecoderKind,
    /// Points per autoregressive step (T_f must be a multiple).
    pub ar_chunk: usize,
    /// Vanilla IL: one decoder level, one planned trajectory, no prediction head.
    pub single_trajectory: bool,
    #[serde(default)]
    pub trajectory: TrajectoryKind,
    /// What the score heads see besides the mode's query.
    #[serde(default)]
    pub score_head: ScoreHeadKind,
}

/// The input of the decoder's score heads.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum ScoreHeadKind {
    /// The mode's query content alone (GameFormer, the paper); the default for configs that
    /// predate the key.
    #[default]
    Query,
    /// The query plus an encoding of the trajectory this level decoded from it (detached), so a
    /// score judges the plan it ranks rather than the query that made it.
    Trajectory,
    /// `Trajectory`, and for the ego the query with its path attends to the level's keys (the
    /// scene, and the other actors' futures after the first level) once more before its score:
    /// the path itself meets the traffic lights and the other cars.
    Scene,
}

impl ScoreHeadKind {
    /// Scores see the decoded trajectory.
    pub fn sees_trajectory(self) -> bool {
        self != ScoreHeadKind::Query
    }
}

/// One masked-reconstruction task. `ratio` is the masked fraction; `ratio_end`, when set, moves
/// the ratio linearly from `ratio` to `ratio_end` over training.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MaskTask {
    pub enabled: bool,
    pub weight: f64,
    pub ratio: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ratio_end: Option<f64>,
    /// Tracks (MTR) or lanes (MRR) shorter than this many metres are never masked.
    pub min_length: f64,
    /// Where the masked span sits: anywhere (the paper), or pinned to the start, middle or end
    /// (for MTR "end" is the frames just before the current one).
    #[serde(default)]
    pub span: SpanPlacement,
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum SpanPlacement {
    #[default]
    Random,
    Start,
    Middle,
    End,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RouteTask {
    pub enabled: bool,
    pub weight: f64,
    /// Route points nearest the ego the navigation encoder sees.
    pub input_points: usize,
    /// Following points it must predict.
    pub target_points: usize,
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Alignment {
    /// Ego tail from head through the fusion encoder (Plan-MAE).
    Etr,
    /// MNR through the fusion encoder instead (ablation "ETR -> MNR").
    Mnr,
    /// No alignment task.
    None,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PretrainConfig {
    pub mtr: MaskTask,
    pub mrr: MaskTask,
    pub mnr: RouteTask,
    pub etr: AlignTask,
    /// Forecast-MAE: agents also get complementary history/future masking.
    pub complementary_future: bool,
    /// SEPT: agents' history tails predicted from heads through the fusion encoder.
    pub agent_subprediction: bool,
    /// Traj-MAE: the ego is an ordinary agent and encoders train separately.
    pub ego_as_agent: bool,
    pub separate_encoders: bool,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AlignTask {
    pub alignment: Alignment,
    pub weight: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FinetuneConfig {
    /// PlanTF state perturbation probability (0 = off).
    pub perturb_prob: f64,
    /// Uniform noise bounds for x, y, yaw, v, a, steer, yaw rate.
    pub perturb_bounds: [f64; 7],
    /// Weight of the prediction loss relative to planning.
    pub prediction_weight: f64,
    /// Keep the encoders (`finetune::ENCODER_PREFIXES`) fixed and train only the decoder: a
    /// probe of what pretraining put into the representation (off in the paper).
    #[serde(default)]
    pub freeze_encoders: bool,
    /// Fraction of the train split's shards the fine-tune sees (evenly spaced; 1 = all): the
    /// scarce-label regime, with pretraining still on the whole split.
    #[serde(default = "one")]
    pub train_fraction: f64,
    /// Label smoothing of the mode-score cross-entropy (GameFormer uses 0.2): the target puts
    /// this much probability evenly over all modes, so the scores of a few hundred scenes do
    /// not grow overconfident.
    #[serde(default)]
    pub score_smoothing: f64,
    /// 0: the score target is the best mode alone (the paper). Above 0: soft targets, the
    /// softmax of -ADE / this many metres over the modes, so every mode's score learns how
    /// close it came, not only the winner's.
    #[serde(default)]
    pub score_temperature: f64,
    /// Weight of the ego modes' mean |jerk| (m/s^3) in the loss (0 = off, the paper): the
    /// plans of a few hundred scenes otherwise keep the jerk of their knots.
    #[serde(default)]
    pub jerk_weight: f64,
    /// Weight of the ego's expected ADE under its own scores (metres; 0 = off, the paper): the
    /// cross-entropy's argmax is the mode most often best, this term's the mode least far off
    /// on average, which is the plan topADE judges (`model::loss`).
    #[serde(default)]
    pub score_risk_weight: f64,
    /// Weight of the ADE of the ego's most probable mode (metres; 0 = off, the paper):
    /// winner-take-all trains only the best mode, so the mode the planner drives learns only
    /// on the scenes where it happens to be best; this term trains it on every scene
    /// (`model::loss`).
    #[serde(default)]
    pub top_reg_weight: f64,
    /// Weight of every ego mode's ADE weighted by its own (detached) probability (metres; 0 =
    /// off, the paper): the soft form of `top_reg_weight`, which draws the modes together
    /// (`model::loss`).
    #[serde(default)]
    pub prob_reg_weight: f64,
    /// Weight of the ego's mode-score cross-entropy (1 = the paper). AdamW rescales each
    /// parameter's step, so this moves only what the scores share with the trajectories (the
    /// queries and the encoders): how much of them serves ranking the plans.
    #[serde(default = "one")]
    pub plan_score_weight: f64,
    /// A second stage for the score heads alone: `--init` is then a fine-tuned run whose
    /// weights are all taken, and every tensor but the ego and agent score heads
    /// (`finetune::is_score_head`) stays fixed (off in the paper). The score loss rises as the
    /// plans improve (the best mode keeps changing under it); with the trajectory weights
    /// fixed the heads can fit which plan is best. The plans still move a little: level 0's
    /// scores weight the futures level 1 sees (README, "A score stage").
    #[serde(default)]
    pub scores_only: bool,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    pub seed: u64,
    pub batch_size: usize,
    pub epochs: usize,
    /// Stop after this many optimizer steps (0 = run all epochs).
    pub max_steps: usize,
    pub lr: f64,
    /// Cosine decay ends here.
    pub min_lr: f64,
    pub warmup_steps: usize,
    pub weight_decay: f64,
    pub grad_clip: f64,
    /// libtorch intra-op threads (0 = libtorch's default).
    pub threads: usize,
    pub checkpoint_every: usize,
    pub log_every: usize,
    /// Validate every this many steps; 0 = at every epoch end. On small data, where an epoch
    /// is a few dozen steps, validating each epoch costs a fifth of the run.
    #[serde(default)]
    pub val_every: usize,
    /// Data-parallel runs: a collective (or the rendezvous) that waits longer than this for
    /// another rank fails, and the run exits naming the lost rank.
    #[serde(default = "default_dist_timeout_s")]
    pub dist_timeout_s: f64,
    /// Data-parallel runs on CUDA: the c10d backend of the device tensors; see [`DistBackend`].
    #[serde(default)]
    pub dist_backend: DistBackend,
    /// Arithmetic of the forward passes (training, validation, `eval`, `bench`); see
    /// [`Precision`]. Configs written before the key train in fp32.
    #[serde(default = "fp32")]
    pub precision: Precision,
}

fn default_dist_timeout_s() -> f64 {
    300.0
}

fn fp32() -> Precision {
    Precision::Fp32
}

/// How a data-parallel run reduces CUDA tensors (host tensors always go through Gloo).
/// `nccl`: ProcessGroupNCCL, device to device (a CUDA build, one GPU a rank); `gloo`: staged
/// through host memory (works with ranks sharing a GPU); `auto`: `nccl` when the run is on
/// CUDA, the build has NCCL and the node has a GPU for each of its ranks, else `gloo`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum DistBackend {
    #[default]
    Auto,
    Gloo,
    Nccl,
}

/// Forward-pass arithmetic. `bf16` is mixed precision through libtorch's CPU autocast
/// (`crate::autocast`): matmuls, linear layers and attention in bfloat16 on the CPU's matrix
/// units, with fp32 master weights, optimiser moments, normalisation, softmax, losses and
/// metrics. `auto` is `bf16` on CUDA and, for models at least `autocast::BF16_MIN_DIM` wide, on a
/// CPU with AMX or AVX-512 BF16; `fp32` elsewhere.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Precision {
    Auto,
    Fp32,
    Bf16,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PackConfig {
    /// Frames between windows of scenes longer than one window.
    pub stride: usize,
    /// Fractions of scene groups in train/val/test; they must sum to 1.
    pub split: SplitFractions,
    /// Samples per shard file.
    pub shard_size: usize,
    /// Scene groups pinned to a split ("train", "val" or "test"), e.g. a held-out simulation;
    /// every other group is placed by hash.
    #[serde(default)]
    pub split_groups: std::collections::BTreeMap<String, String>,
}

/// Closed-loop driving (`planmae simulate`, `src/sim/`): how often the planner replans, how
/// long an episode lasts, and the limits of the tracking controller and of the IDM planner.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SimulateConfig {
    /// Frames (0.1 s steps) between two plans; 1 = every frame, nuPlan's 10 Hz. Replanning
    /// once a second (10) left the demo's learned planners rear-ending the car ahead in 28-40 %
    /// of the episodes on grid-s8, against 6-8 % at every frame (README, `planmae simulate`).
    pub replan_every: usize,
    /// Seconds the planner drives in an episode (it ends earlier at a collision).
    pub horizon_s: f64,
    /// Controller limits: longitudinal acceleration range (m/s^2), front-wheel angle (rad)
    /// and its rate (rad/s).
    pub max_accel: f64,
    pub max_decel: f64,
    pub max_steer: f64,
    pub max_steer_rate: f64,
    /// Pure pursuit look-ahead: `lookahead_s` seconds of the current speed, at least
    /// `min_lookahead` metres.
    pub lookahead_s: f64,
    pub min_lookahead: f64,
    /// Speed PID gains (acceleration per m/s of error, per m/s*s, per m/s^2).
    pub speed_kp: f64,
    pub speed_ki: f64,
    pub speed_kd: f64,
    /// IDM planner: desired time headway (s), standstill gap (m), maximum acceleration and
    /// comfortable deceleration (m/s^2).
    pub idm_headway: f64,
    pub idm_min_gap: f64,
    pub idm_accel: f64,
    pub idm_decel: f64,
}

impl Default for SimulateConfig {
    fn default() -> Self {
        SimulateConfig {
            replan_every: 1,
            horizon_s: 15.0,
            max_accel: 3.0,
            max_decel: 6.0,
            max_steer: 0.6,
            max_steer_rate: 0.8,
            lookahead_s: 1.0,
            min_lookahead: 4.0,
            speed_kp: 1.5,
            speed_ki: 0.1,
            speed_kd: 0.0,
            idm_headway: 1.5,
            idm_min_gap: 2.5,
            idm_accel: 1.5,
            idm_decel: 3.0,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SplitFractions {
    pub train: f64,
    pub val: f64,
    pub test: f64,
}

impl Config {
    /// The training settings with `train.precision` made concrete for this model on `device`
    /// (what the training loop runs; the config itself keeps `auto`, so a checkpoint evaluated
    /// on another machine chooses again there).
    pub fn train_on(&self, device: tch::Device) -> TrainConfig {
        TrainConfig {
            precision: self.train.precision.resolve(device, self.model.dim),
            ..self.train.clone()
        }
    }

    /// Loads a config file, applies `--set` overrides, validates. Errors name the file and key.
    pub fn load(path: &Path, overrides: &[String]) -> Result<Config> {
        Self::load_with_presets(path, &[], overrides)
    }

    /// Loads a config, merges presets (method patches, `configs/presets/*.json`) over it in
    /// order, then `--set` overrides. A preset may only set keys the config has.
    pub fn load_with_presets(
        path: &Path,
        presets: &[String],
        overrides: &[String],
    ) -> Result<Config> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading config {}", path.display()))?;
        let mut value: serde_json::Value = serde_json::from_str(&text)
            .with_context(|| format!("config {}: malformed JSON", path.display()))?;
        for p in presets {
            let file = preset_path(p)?;
            let text = std::fs::read_to_string(&file)
                .with_context(|| format!("reading preset {}", file.display()))?;
            let patch: serde_json::Value = serde_json::from_str(&text)
                .with_context(|| format!("preset {}: malformed JSON", file.display()))?;
            apply_patch(&mut value, &patch, "")
                .with_context(|| format!("preset {}", file.display()))?;
        }
        for o in overrides {
            apply_override(&mut value, o).with_context(|| format!("--set {o}"))?;
        }
        let cfg: Config = serde_path_to_error::deserialize(value).map_err(|e| {
            anyhow::anyhow!(
                "config {}: key `{}`: {}",
                path.display(),
                e.path(),
                e.inner()
            )
        })?;
        cfg.validate()
            .with_context(|| format!("config {}", path.display()))?;
        Ok(cfg)
    }

    pub fn from_json_str(text: &str) -> Result<Config> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let cfg: Config = serde_path_to_error::deserialize(de)
            .map_err(|e| anyhow::anyhow!("key `{}`: {}", e.path(), e.inner()))?;
        cfg.validate()?;
        Ok(cfg)
    }

    pub fn validate(&self) -> Result<()> {
        let d = &self.data;
        for (name, got, want) in [
            ("data.ego_dim", d.ego_dim, dims::EGO),
            ("data.agent_dim", d.agent_dim, dims::AGENT),
            ("data.lane_dim", d.lane_dim, dims::LANE),
            ("data.route_dim", d.route_dim, dims::ROUTE),
        ] {
            if got != want {
                bail!("{name} = {got}, but the features define {want} attributes");
            }
        }
        for (name, v) in [
            ("data.history", d.history),
            ("data.future", d.future),
            ("data.agents", d.agents),
            ("data.lanes", d.lanes),
            ("data.lane_points", d.lane_points),
            ("data.route_points", d.route_points),
            ("model.dim", self.model.dim),
            ("model.heads", self.model.heads),
            ("model.modes", self.model.modes),
            ("model.ar_chunk", self.model.ar_chunk),
            ("train.batch_size", self.train.batch_size),
            ("pack.stride", self.pack.stride),
            ("pack.shard_size", self.pack.shard_size),
        ] {
            if v == 0 {
                bail!("{name} must be positive");
            }
        }
        let t = self.train.dist_timeout_s;
        if t.is_nan() || t <= 0.0 {
            bail!("train.dist_timeout_s = {t} must be positive (seconds)");
        }
        if !d.history.is_multiple_of(2) {
            bail!(
                "data.history = {} must be even (ETR splits it into head and tail)",
                d.history
            );
        }
        if !self.model.dim.is_multiple_of(self.model.heads) {
            bail!(
                "model.dim = {} is not a multiple of model.heads = {}",
                self.model.dim,
                self.model.heads
            );
        }
        if !d.future.is_multiple_of(self.model.ar_chunk) {
            bail!(
                "data.future = {} is not a multiple of model.ar_chunk = {}",
                d.future,
                self.model.ar_chunk
            );
        }
        let f = self.finetune.train_fraction;
        if !(f > 0.0 && f <= 1.0) {
            bail!("finetune.train_fraction = {f} must be in (0, 1]");
        }
        if !(0.0..1.0).contains(&self.model.state_dropout) {
            bail!(
                "model.state_dropout = {} must be in [0, 1)",
                self.model.state_dropout
            );
        }
        for (name, t) in [
            ("pretrain.mtr", &self.pretrain.mtr),
            ("pretrain.mrr", &self.pretrain.mrr),
        ] {
            for r in std::iter::once(t.ratio).chain(t.ratio_end) {
                if !(r > 0.0 && r < 1.0) {
                    bail!("{name}.ratio = {r} must be in (0, 1)");
                }
            }
        }
        let mnr = &self.pretrain.mnr;
        if mnr.input_points + mnr.target_points > d.route_points {
            bail!(
                "pretrain.mnr: input_points + target_points = {} exceeds data.route_points = {}",
                mnr.input_points + mnr.target_points,
                d.route_points
            );
        }
        if let Some((g, s)) = self
            .pack
            .split_groups
            .iter()
            .find(|(_, s)| !["train", "val", "test"].contains(&s.as_str()))
        {
            bail!("pack.split_groups: group `{g}` -> `{s}`, expected train, val or test");
        }
        let s = &self.pack.split;
        if (s.train + s.val + s.test - 1.0).abs() > 1e-6
            || s.train < 0.0
            || s.val < 0.0
            || s.test < 0.0
        {
            bail!("pack.split fractions must be non-negative and sum to 1");
        }
        Ok(())
    }

    /// Frames in one sample window: history + current + future.
    pub fn window(&self) -> usize {
        self.data.history + 1 + self.data.future
    }

    pub fn save(&self, path: &Path) -> Result<()> {
        crate::util::write_json(path, self)
    }
}

/// Where a preset named on the command line lives: a path as given, else
/// `configs/presets/NAME.json` under the working directory.
pub fn preset_path(name: &str) -> Result<std::path::PathBuf> {
    let p = Path::new(name);
    if p.is_file() {
        return Ok(p.to_path_buf());
    }
    let dir = Path::new("configs/presets");
    let file = dir.join(format!("{name}.json"));
    if file.is_file() {
        return Ok(file);
    }
    let mut known: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.flatten()
                .filter_map(|e| {
                    e.path()
                        .file_stem()
                        .map(|s| s.to_string_lossy().to_string())
                })
                .collect()
        })
        .unwrap_or_default();
    known.sort();
    bail!(
        "no preset `{name}` (known in {}: {})",
        dir.display(),
        known.join(", ")
    )
}

/// Merges every leaf of `patch` into `root` through [`apply_override`]'s key checks.
pub fn apply_patch(
    root: &mut serde_json::Value,
    patch: &serde_json::Value,
    prefix: &str,
) -> Result<()> {
    // A section is a non-empty object in the base; an empty one is a free-form map
    // (`pack.split_groups`) and takes the patch's object whole.
    let base_is_section = prefix.is_empty()
        || root
            .pointer(&format!("/{}", prefix.replace('.', "/")))
            .is_some_and(|v| v.as_object().is_some_and(|o| !o.is_empty()));
    match patch {
        serde_json::Value::Object(map) if base_is_section => {
            for (k, v) in map {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                apply_patch(root, v, &key)?;
            }
            Ok(())
        }
        leaf => apply_override(root, &format!("{prefix}={leaf}")),
    }
}

/// Sets `a.b.c=value` in a JSON tree. The value is parsed as JSON when it parses (numbers,
/// booleans, arrays), otherwise taken as a string. The key must already exist, so a typo is an
/// error here rather than a silently ignored setting.
pub fn apply_override(root: &mut serde_json::Value, assignment: &str) -> Result<()> {
    let (path, raw) = assignment
        .split_once('=')
        .context("expected section.key=value")?;
    let value: serde_json::Value =
        serde_json::from_str(raw).unwrap_or_else(|_| serde_json::Value::String(raw.to_string()));
    let mut node = root;
    let keys: Vec<&str> = path.split('.').collect();
    for (i, k) in keys.iter().enumerate() {
        let obj = node
            .as_object_mut()
            .with_context(|| format!("`{}` is not a section", keys[..i].join(".")))?;
        if !obj.contains_key(*k) && (i + 1 != keys.len() || !k.ends_with("_end")) {
            let known: Vec<&String> = obj.keys().collect();
            bail!(
                "unknown key `{}` (known here: {known:?})",
                keys[..=i].join(".")
            );
        }
        if i + 1 == keys.len() {
            obj.insert(k.to_string(), value);
            return Ok(());
        }
        node = obj.get_mut(*k).unwrap();
    }
    unreachable!()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> std::path::PathBuf {
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs")
    }

    #[test]
    fn paper_config_has_the_papers_numbers() {
        let c = Config::load(&root().join("paper.json"), &[]).unwrap();
        let d = &c.data;
        assert_eq!((d.history, d.future, d.agents, d.lanes), (40, 50, 30, 30));
        assert_eq!((d.lane_points, d.route_points), (200, 500));
        assert_eq!(d.lane_spacing, 0.5);
        assert_eq!(d.map_radius, 200.0);
        assert_eq!(
            (d.ego_dim, d.agent_dim, d.lane_dim, d.route_dim),
            (11, 13, 8, 3)
        );
        assert!((d.route_points as f64 * d.route_spacing - 1500.0).abs() < 1e-9);
        let m = &c.model;
        assert_eq!(
            (m.dim, m.modes, m.encoder_layers, m.decoder_levels),
            (256, 12, 6, 6)
        );
        assert_eq!(m.state_dropout, 0.75);
        assert_eq!((c.pretrain.mtr.ratio, c.pretrain.mrr.ratio), (0.5, 0.5));
        assert_eq!(
            (c.pretrain.mtr.min_length, c.pretrain.mrr.min_length),
            (15.0, 20.0)
        );
        assert_eq!(
            (c.pretrain.mnr.input_points, c.pretrain.mnr.target_points),
            (20, 20)
        );
        assert_eq!(c.train.lr, 1e-4);
        assert_eq!(c.train.batch_size, 32);
    }

    #[test]
    fn every_preset_loads() {
        for e in std::fs::read_dir(root()).unwrap().flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "json") {
                Config::load(&p, &[]).unwrap_or_else(|e| panic!("{}: {e:#}", p.display()));
            }
        }
    }

    #[test]
    fn overrides_set_values_and_reject_unknown_keys() {
        let p = root().join("test-tiny.json");
        let c = Config::load(
            &p,
            &[
                "train.max_steps=7".into(),
                "pretrain.mrr.ratio=0.3".into(),
                "model.decoder=one_shot".into(),
            ],
        )
        .unwrap();
        assert_eq!(c.train.max_steps, 7);
        assert_eq!(c.pretrain.mrr.ratio, 0.3);
        assert_eq!(c.model.decoder, DecoderKind::OneShot);
        let e = Config::load(&p, &["train.max_stepz=7".into()]).unwrap_err();
        assert!(
            format!("{e:#}").contains("unknown key `train.max_stepz`"),
            "{e:#}"
        );
        let e = Config::load(&p, &["train.max_steps=many".into()]).unwrap_err();
        assert!(format!("{e:#}").contains("max_steps"), "{e:#}");
        let e = Config::load(&p, &["pretrain.mrr.ratio=1.5".into()]).unwrap_err();
        assert!(format!("{e:#}").contains("pretrain.mrr.ratio"), "{e:#}");
        let e = Config::load(&p, &["data.agent_dim=12".into()]).unwrap_err();
        assert!(format!("{e:#}").contains("data.agent_dim"), "{e:#}");
    }

    #[test]
    fn presets_patch_the_config_and_reject_unknown_keys() {
        let base = root().join("test-tiny.json");
        let c = Config::load_with_presets(
            &base,
            &[root().join("presets/wo-mrr.json").display().to_string()],
            &[],
        )
        .unwrap();
        assert!(!c.pretrain.mrr.enabled && c.pretrain.mtr.enabled);
        assert_eq!(c.name, "plan-mae-wo-mrr");
        assert_eq!(c.data.history, 10, "the base config's sizes stay");
        let dir = tempfile::tempdir().unwrap();
        let bad = dir.path().join("bad.json");
        std::fs::write(&bad, r#"{"pretrain": {"mrr": {"enabledd": false}}}"#).unwrap();
        let e = Config::load_with_presets(&base, &[bad.display().to_string()], &[]).unwrap_err();
        assert!(format!("{e:#}").contains("pretrain.mrr.enabledd"), "{e:#}");
        let e = Config::load_with_presets(&base, &["no-such-preset".into()], &[]).unwrap_err();
        assert!(format!("{e:#}").contains("no preset"), "{e:#}");
    }

    #[test]
    fn unknown_keys_in_a_file_are_an_error() {
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(root().join("test-tiny.json")).unwrap())
                .unwrap();
        v["model"]["dimm"] = serde_json::json!(3);
        let e = Config::from_json_str(&v.to_string()).unwrap_err();
        assert!(format!("{e:#}").contains("dimm"), "{e:#}");
    }
}
