//! Pictures of pretraining (`planmae viz --pretrain RUN`), like the paper's Figure 2: for a few
//! scenes, what each pretraining task saw (solid), the masked truth (dashed) and what it
//! reconstructed, plus the run's loss curves. Reads a handful of samples into vectors; nothing
//! here is a hot path.

use std::path::Path;

use anyhow::{Context, Result};
use tch::{nn, Kind, Tensor};

use super::tasks::Recon;
use super::PretrainTask;
use crate::data::{Batch, Loader, LoaderOptions, SplitSource};
use crate::eval::pictures::agent_box;
use crate::report::svg::{render_recon, BoxShape, ReconPicture, View};
use crate::report::xml_escape;
use crate::train::checkpoint::read_state;
use crate::util::write_atomic;

fn floats(t: &Tensor) -> Vec<f32> {
    Vec::<f32>::try_from(t.to_kind(Kind::Float).contiguous().flatten(0, -1)).unwrap_or_default()
}

fn bools(t: &Tensor) -> Vec<bool> {
    Vec::<bool>::try_from(t.to_kind(Kind::Bool).contiguous().flatten(0, -1)).unwrap_or_default()
}

/// Points [T, C>=2] as (x, y) pairs.
fn xy(t: &Tensor) -> Vec<[f32; 2]> {
    let c = t.size()[t.dim() - 1] as usize;
    floats(t).chunks(c).map(|r| [r[0], r[1]]).collect()
}

/// Maximal runs of consecutive points where `keep` holds, as polylines of >= 2 points.
pub fn runs(pts: &[[f32; 2]], keep: &[bool]) -> Vec<Vec<[f32; 2]>> {
    let mut out = Vec::new();
    let mut cur: Vec<[f32; 2]> = Vec::new();
    for (p, k) in pts.iter().zip(keep) {
        if *k {
            cur.push(*p);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out.retain(|r| r.len() >= 2);
    out
}

/// The Figure 2 picture of sample `i`.
pub fn recon_picture(b: &Batch, r: &Recon, i: i64, half: i64, title: String) -> ReconPicture {
    let mut p = ReconPicture {
        title,
        ..Default::default()
    };
    let m = b.map.size()[1];
    for l in 0..m {
        let truth = xy(&b.map.get(i).get(l));
        let valid = bools(&b.map_mask.get(i).get(l));
        match &r.mrr {
            Some((mask, rec)) => {
                let vis = bools(&mask.visible.get(i).get(l));
                let tgt = bools(&mask.target.get(i).get(l));
                p.lanes_visible.extend(runs(&truth, &vis));
                p.lanes_masked_truth.extend(runs(&truth, &tgt));
                p.lanes_reconstructed
                    .extend(runs(&xy(&rec.get(i).get(l)), &tgt));
            }
            None => p.lanes_visible.extend(runs(&truth, &valid)),
        }
    }
    let cur = b.agents.size()[2] - 1;
    for a in 0..b.agents.size()[1] {
        if b.agents_mask.get(i).get(a).get(cur).int64_value(&[]) != 0 {
            p.agents
                .push(agent_box(&floats(&b.agents.get(i).get(a).get(cur))));
        }
    }
    match &r.mtr {
        Some((mask, agents, rec)) => {
            for a in 0..agents.size()[1] {
                let truth = xy(&agents.get(i).get(a));
                let vis = bools(&mask.visible.get(i).get(a));
                let tgt = bools(&mask.target.get(i).get(a));
                p.tracks_visible.extend(runs(&truth, &vis));
                p.tracks_masked_truth.extend(runs(&truth, &tgt));
                p.tracks_reconstructed
                    .extend(runs(&xy(&rec.get(i).get(a)), &tgt));
            }
        }
        None => {
            for a in 0..b.agents.size()[1] {
                p.tracks_visible.extend(runs(
                    &xy(&b.agents.get(i).get(a)),
                    &bools(&b.agents_mask.get(i).get(a)),
                ));
            }
        }
    }
    let route = xy(&b.route.get(i));
    let rvalid = bools(&b.route_mask.get(i));
    match &r.mnr {
        Some((mask, pred)) => {
            p.route_visible = runs(&route, &bools(&mask.visible.get(i))).concat();
            p.route_truth = runs(&route, &bools(&mask.target.get(i))).concat();
            let n_tgt = bools(&mask.target.get(i)).iter().filter(|x| **x).count();
            p.route_predicted = xy(&pred.get(i)).into_iter().take(n_tgt).collect();
        }
        None => p.route_visible = runs(&route, &rvalid).concat(),
    }
    let es = floats(&b.ego_state.get(i));
    p.ego = BoxShape {
        x: 0.0,
        y: 0.0,
        heading: 0.0,
        length: es[8],
        width: es[9],
    };
    let hist = xy(&b.ego_history.get(i));
    let hvalid = bools(&b.ego_history_mask.get(i));
    let head_mask: Vec<bool> = hvalid
        .iter()
        .enumerate()
        .map(|(k, v)| *v && (k as i64) <= half)
        .collect();
    p.ego_head = runs(&hist, &head_mask).concat();
    let tail_mask: Vec<bool> = hvalid
        .iter()
        .enumerate()
        .map(|(k, v)| *v && (k as i64) >= half)
        .collect();
    p.ego_tail_truth = runs(&hist, &tail_mask).concat();
    if let Some((pose, pred, tm)) = &r.etr {
        let q = floats(&pose.get(i));
        let (s, c) = q[2].sin_cos();
        let valid = bools(&tm.get(i));
        p.ego_tail_predicted = xy(&pred.get(i))
            .into_iter()
            .zip(valid)
            .filter(|(_, v)| *v)
            .map(|(pt, _)| [q[0] + c * pt[0] - s * pt[1], q[1] + s * pt[0] + c * pt[1]])
            .collect();
    }
    p
}

/// Draws `scenes` samples of `split` (the first ones, masks seeded by the run's seed) and the
/// loss curves of a pretraining run into `out`.
pub fn write(
    run_dir: &Path,
    data: &Path,
    split: &str,
    out: &Path,
    scenes: usize,
) -> Result<Vec<String>> {
    let ckpt = crate::train::checkpoint::resolve(run_dir)?;
    let state = read_state(&ckpt)?;
    let cfg = state
        .config
        .clone()
        .with_context(|| format!("{}: no config in the checkpoint", ckpt.display()))?;
    let vs = nn::VarStore::new(tch::Device::Cpu);
    let task = PretrainTask::new(&vs.root(), &cfg, state.total_steps);
    crate::train::load_weights(&vs, &ckpt, true)
        .with_context(|| format!("{} is not a planmae pretraining run", run_dir.display()))?;
    let src = SplitSource::open(data, split).or_else(|_| SplitSource::open(data, "train"))?;
    src.manifest.check_data(&cfg.data, "the run's config")?;
    let opts = LoaderOptions {
        batch_size: scenes.max(1),
        shuffle: false,
        drop_last: false,
        ..Default::default()
    };
    let b = Loader::new(&src, opts).next().context("no samples")??;
    tch::manual_seed(cfg.train.seed as i64);
    let (losses, recon) = tch::no_grad(|| task.compute_with_recon(&b, false, state.step));
    std::fs::create_dir_all(out)?;
    let mut files = Vec::new();
    let half = cfg.data.history as i64 / 2;
    for i in 0..b.size() {
        let pic = recon_picture(
            &b,
            &recon,
            i,
            half,
            format!(
                "{} — sample {i}: pretraining reconstructions at step {}",
                cfg.name, state.step
            ),
        );
        let name = format!("recon-{i:02}.svg");
        write_atomic(
            &out.join(&name),
            render_recon(&pic, &View::default()).as_bytes(),
        )?;
        files.push(name);
    }
    let metrics = run_dir.join("metrics.jsonl");
    if metrics.exists() {
        write_atomic(
            &out.join("loss-curves.svg"),
            crate::report::curves::loss_curves_svg(&metrics)?.as_bytes(),
        )?;
        files.push("loss-curves.svg".into());
    }
    let parts: Vec<String> = losses
        .parts
        .iter()
        .map(|(k, v)| format!("{k} {:.3}", v.double_value(&[])))
        .collect();
    let mut html = format!(
        "<!doctype html><meta charset=\"utf-8\"><title>{0}</title><h1>Pretraining reconstructions: {0}</h1>\n<p>Solid: what the encoders saw; dashed black: the masked truth; colour: the reconstruction (tracks blue, lanes orange, route green, ego tail magenta). Losses on these samples: {1}.</p>\n",
        xml_escape(&cfg.name),
        xml_escape(&parts.join(", "))
    );
    for f in &files {
        html.push_str(&format!("<figure><img src=\"{f}\" style=\"max-width:100%\"><figcaption>{f}</figcaption></figure>\n"));
    }
    write_atomic(&out.join("index.html"), html.as_bytes())?;
    Ok(files)
}
