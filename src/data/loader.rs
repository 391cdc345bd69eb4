//! Seeded, shuffled batches over a split of packed shards, assembled on a background thread.
//!
//! Shards of a split are loaded as whole tensors (a shard is one read and one copy), grouped
//! into blocks of `block_shards` shards; each epoch the shard order and then the samples within a
//! block are permuted with the seed and the epoch, and batches are gathered with `index_select`.
//! With one block (the default whenever the split fits `memory_budget`) this is a full shuffle.
//! The order depends only on (seed, epoch), so a resumed run skips `skip_batches` and sees
//! exactly the batches the interrupted one would have.
//!
//! A split that fits in one block is read from disk once per [`SplitSource`] and kept: later
//! epochs (and validation passes) only shuffle and gather. On small data an epoch is a few
//! dozen steps, and re-reading and concatenating every shard each epoch on the loader thread
//! competed with the model for the cores.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{sync_channel, Receiver};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use anyhow::{Context, Result};
use tch::{Kind, Tensor};

use super::batch::{sample_shapes, Batch};
use crate::features::extract::SampleMeta;
use crate::shards::{read_shard, read_shard_meta, Manifest};
use crate::util::Rng;

#[derive(Debug, Clone)]
pub struct LoaderOptions {
    pub batch_size: usize,
    pub shuffle: bool,
    pub seed: u64,
    pub epoch: u64,
    /// Drop a last batch smaller than `batch_size` (training) or keep it (evaluation).
    pub drop_last: bool,
    /// Batches to skip at the start of the epoch (exact resume).
    pub skip_batches: usize,
    /// Batches prepared ahead of the consumer.
    pub prefetch: usize,
    /// Bytes of shards held at once; decides the block size of the shuffle.
    pub memory_budget: u64,
    /// (rank, world) of data-parallel training: batches are of `world x batch_size` in the
    /// epoch's order, and this rank gets rows [rank x batch_size, (rank + 1) x batch_size) of
    /// each. (0, 1) alone.
    pub part: (usize, usize),
}

impl Default for LoaderOptions {
    fn default() -> Self {
        Self {
            batch_size: 32,
            shuffle: true,
            seed: 0,
            epoch: 0,
            drop_last: true,
            skip_batches: 0,
            prefetch: 4,
            memory_budget: 4 << 30,
            part: (0, 1),
        }
    }
}

/// A split of a packed directory: what the loader needs to know about it.
#[derive(Debug, Clone)]
pub struct SplitSource {
    pub dir: PathBuf,
    pub files: Vec<(PathBuf, usize, u64)>,
    pub manifest: Manifest,
    /// The whole split as one block (in file order), once read; shared by clones.
    cache: Arc<Mutex<Option<Vec<Tensor>>>>,
}

impl SplitSource {
    pub fn open(dir: &Path, split: &str) -> Result<SplitSource> {
        let manifest = Manifest::load(dir)?;
        let info = manifest.split(split)?;
        let files = info
            .shards
            .iter()
            .map(|s| (dir.join(&s.file), s.num_samples, s.bytes))
            .collect();
        Ok(SplitSource {
            dir: dir.to_path_buf(),
            files,
            manifest,
            cache: Default::default(),
        })
    }

    /// Evenly spaced shards holding about `fraction` of the split (at least one): the
    /// scarce-label fine-tune. Whole shards keep reads sequential; spacing keeps every part of
    /// the split (shards follow the scene order) represented.
    pub fn subset(&self, fraction: f64) -> SplitSource {
        let n = self.files.len();
        let keep = ((n as f64 * fraction).round() as usize).clamp(1, n.max(1));
        let files = (0..keep)
            .filter_map(|k| self.files.get(k * n / keep).cloned())
            .collect();
        SplitSource {
            dir: self.dir.clone(),
            files,
            manifest: self.manifest.clone(),
            cache: Default::default(),
        }
    }

    /// Where each sample came from, in split order (the shards' headers only). A shard
    /// without metadata (packed before it existed) gives default entries for its samples.
    pub fn sample_meta(&self) -> Result<Vec<SampleMeta>> {
        let mut out = Vec::with_capacity(self.num_samples());
        for (path, n, _) in &self.files {
            let mut m = read_shard_meta(path)?;
            m.resize(*n, SampleMeta::default());
            out.extend(m);
        }
        Ok(out)
    }

    pub fn num_samples(&self) -> usize {
        self.files.iter().map(|f| f.1).sum()
    }

    /// Batches one epoch yields with these options (global batches of `world x batch_size`).
    pub fn num_batches(&self, opts: &LoaderOptions) -> usize {
        let n = self.num_samples();
        let global = opts.batch_size * opts.part.1.max(1);
        if opts.drop_last {
            n / global
        } else {
            n.div_ceil(global)
        }
    }
}

/// Iterator over one epoch's batches; errors (an unreadable shard) arrive as `Err` items.
/// A split that fits one block is gathered on the consumer's thread from the cached split (a
/// few index_selects a batch): a producer thread's libtorch ops would start thread teams of
/// their own that compete with the model's for the cores. Larger splits stream from a thread.
pub struct Loader {
    rx: Receiver<Result<Batch>>,
    handle: Option<JoinHandle<()>>,
    inline: Option<Inline>,
}

/// One epoch of a cached split: the block, its rows in epoch order, and the next batch.
struct Inline {
    block: Vec<Tensor>,
    rows: Vec<i64>,
    next: usize,
    batch_size: usize,
    /// (rank, world): see [`LoaderOptions::part`].
    part: (usize, usize),
    drop_last: bool,
    error: Option<anyhow::Error>,
}

impl Iterator for Inline {
    type Item = Result<Batch>;
    fn next(&mut self) -> Option<Self::Item> {
        if let Some(e) = self.error.take() {
            return Some(Err(e));
        }
        let global = self.batch_size * self.part.1;
        let start = self.next * global;
        let end = (start + global).min(self.rows.len());
        if start >= end || (self.drop_last && end - start < global) {
            return None;
        }
        self.next += 1;
        let rows = part_rows(&self.rows[start..end], self.batch_size, self.part);
        if rows.is_empty() {
            return None;
        }
        let t = Tensor::from_slice(rows);
        Some(Ok(Batch::from_ordered(
            self.block.iter().map(|x| x.index_select(0, &t)).collect(),
        )))
    }
}

/// Whether the split fits one block of `opts.memory_budget` (then it is cached and gathered
/// inline).
fn single_block(src: &SplitSource, opts: &LoaderOptions) -> bool {
    let total: u64 = src.files.iter().map(|f| f.2).sum();
    total / opts.memory_budget.max(1) == 0
}

/// The epoch of a single-block split: the cached block and its rows in the order the threaded
/// path would emit them (the same RNG draws: the shard order, then the rows).
fn inline_epoch(src: &SplitSource, opts: &LoaderOptions) -> Result<(Vec<Tensor>, Vec<i64>)> {
    let shapes = sample_shapes(&src.manifest.data);
    let mut rng = Rng::new(opts.seed.wrapping_mul(1_000_003).wrapping_add(opts.epoch));
    let mut order: Vec<usize> = (0..src.files.len()).collect();
    if opts.shuffle {
        rng.shuffle(&mut order);
    }
    let (block, base) = cached_split(src, &shapes, &order)?;
    let mut idx: Vec<i64> = (0..base.len() as i64).collect();
    if opts.shuffle {
        rng.shuffle(&mut idx);
    }
    Ok((block, idx.into_iter().map(|i| base[i as usize]).collect()))
}

impl Loader {
    pub fn new(src: &SplitSource, opts: LoaderOptions) -> Loader {
        if single_block(src, &opts) {
            let (block, rows, error) = match inline_epoch(src, &opts) {
                Ok((b, r)) => (b, r, None),
                Err(e) => (Vec::new(), Vec::new(), Some(e)),
            };
            let (_, rx) = sync_channel(1);
            return Loader {
                rx,
                handle: None,
                inline: Some(Inline {
                    block,
                    rows,
                    next: opts.skip_batches,
                    batch_size: opts.batch_size.max(1),
                    part: (opts.part.0, opts.part.1.max(1)),
                    drop_last: opts.drop_last,
                    error,
                }),
            };
        }
        let (tx, rx) = sync_channel(opts.prefetch.max(1));
        let src = src.clone();
        let handle = std::thread::spawn(move || {
            // Batches are assembled with one libtorch thread, leaving the rest to the model.
            if let Err(e) = produce(&src, &opts, &tx) {
                let _ = tx.send(Err(e));
            }
        });
        Loader {
            rx,
            handle: Some(handle),
            inline: None,
        }
    }
}

impl Iterator for Loader {
    type Item = Result<Batch>;
    fn next(&mut self) -> Option<Self::Item> {
        match &mut self.inline {
            Some(inline) => inline.next(),
            None => self.rx.recv().ok(),
        }
    }
}

impl Drop for Loader {
    fn drop(&mut self) {
        // Unblock a producer waiting on a full channel, then wait for it.
        while self.rx.try_recv().is_ok() {}
        if let Some(h) = self.handle.take() {
            drop(std::mem::replace(&mut self.rx, sync_channel(1).1));
            let _ = h.join();
        }
    }
}

/// The streaming path, for a split larger than one block: blocks read from disk in turn.
fn produce(
    src: &SplitSource,
    opts: &LoaderOptions,
    tx: &std::sync::mpsc::SyncSender<Result<Batch>>,
) -> Result<()> {
    let shapes = sample_shapes(&src.manifest.data);
    let mut rng = Rng::new(opts.seed.wrapping_mul(1_000_003).wrapping_add(opts.epoch));
    let mut order: Vec<usize> = (0..src.files.len()).collect();
    if opts.shuffle {
        rng.shuffle(&mut order);
    }
    let total: u64 = src.files.iter().map(|f| f.2).sum();
    let blocks = (total / opts.memory_budget.max(1) + 1) as usize;
    let per_block = order.len().div_ceil(blocks).max(1);
    let bs = opts.batch_size * opts.part.1.max(1);
    let mut emitted = 0usize;
    // Samples left over at a block's end join the next block, so batches are full.
    let mut carry: Option<Vec<Tensor>> = None;
    let chunks: Vec<Vec<usize>> = order.chunks(per_block).map(|c| c.to_vec()).collect();
    for (bi, chunk) in chunks.iter().enumerate() {
        let mut parts: Vec<Vec<Tensor>> = Vec::new();
        if let Some(c) = carry.take() {
            parts.push(c);
        }
        for &fi in chunk {
            parts.push(read(src, fi, &shapes)?);
        }
        let block = cat_parts(&parts, shapes.len());
        let n = block[0].size()[0] as usize;
        let mut idx: Vec<i64> = (0..n as i64).collect();
        if opts.shuffle {
            rng.shuffle(&mut idx);
        }
        let last_block = bi + 1 == chunks.len();
        let full = n / bs;
        for b in 0..full {
            emit(&block, &idx[b * bs..(b + 1) * bs], &mut emitted, opts, tx)?;
        }
        let rest = &idx[full * bs..];
        if !rest.is_empty() {
            if last_block {
                if !opts.drop_last {
                    emit(&block, rest, &mut emitted, opts, tx)?;
                }
            } else {
                let t = Tensor::from_slice(rest);
                carry = Some(block.iter().map(|x| x.index_select(0, &t)).collect());
            }
        }
    }
    Ok(())
}

fn read(src: &SplitSource, fi: usize, shapes: &[(&'static str, Vec<i64>)]) -> Result<Vec<Tensor>> {
    let path = &src.files[fi].0;
    Ok(read_shard(path, shapes)
        .with_context(|| format!("loading {}", path.display()))?
        .tensors)
}

fn cat_parts(parts: &[Vec<Tensor>], n: usize) -> Vec<Tensor> {
    (0..n)
        .map(|k| Tensor::cat(&parts.iter().map(|p| &p[k]).collect::<Vec<_>>(), 0))
        .collect()
}

/// The whole split as one block, read once and kept in `src`'s cache (samples in file order),
/// and for each position of the block the shards in `order` would make, its row there: so a
/// cached epoch gives exactly the batches reading the shards in that order would.
fn cached_split(
    src: &SplitSource,
    shapes: &[(&'static str, Vec<i64>)],
    order: &[usize],
) -> Result<(Vec<Tensor>, Vec<i64>)> {
    let mut guard = src.cache.lock().unwrap_or_else(|e| e.into_inner());
    if guard.is_none() {
        let parts = (0..src.files.len())
            .map(|fi| read(src, fi, shapes))
            .collect::<Result<Vec<_>>>()?;
        *guard = Some(cat_parts(&parts, shapes.len()));
    }
    let whole: Vec<Tensor> = guard
        .as_ref()
        .unwrap()
        .iter()
        .map(|t| t.shallow_clone())
        .collect();
    drop(guard);
    let mut start = Vec::with_capacity(src.files.len());
    let mut at = 0i64;
    for f in &src.files {
        start.push(at);
        at += f.1 as i64;
    }
    let rows = order
        .iter()
        .flat_map(|&fi| start[fi]..start[fi] + src.files[fi].1 as i64)
        .collect();
    Ok((whole, rows))
}

fn emit(
    block: &[Tensor],
    rows: &[i64],
    emitted: &mut usize,
    opts: &LoaderOptions,
    tx: &std::sync::mpsc::SyncSender<Result<Batch>>,
) -> Result<()> {
    let k = *emitted;
    *emitted += 1;
    if k < opts.skip_batches {
        return Ok(());
    }
    let rows = part_rows(rows, opts.batch_size, (opts.part.0, opts.part.1.max(1)));
    if rows.is_empty() {
        return Ok(());
    }
    let t = Tensor::from_slice(rows);
    let batch = Batch::from_ordered(block.iter().map(|x| x.index_select(0, &t)).collect());
    // A closed channel means the consumer stopped early: not an error.
    let _ = tx.send(Ok(batch));
    Ok(())
}

/// This rank's rows of a global batch's `rows`: [rank x bs, (rank + 1) x bs), cut at the end.
fn part_rows(rows: &[i64], bs: usize, (rank, world): (usize, usize)) -> &[i64] {
    if world <= 1 {
        return rows;
    }
    let start = (rank * bs).min(rows.len());
    &rows[start..(start + bs).min(rows.len())]
}

/// Loads a whole split as one batch (small evaluation sets, tests).
pub fn load_all(src: &SplitSource) -> Result<Batch> {
    let opts = LoaderOptions {
        batch_size: src.num_samples().max(1),
        shuffle: false,
        drop_last: false,
        ..Default::default()
    };
    Loader::new(src, opts).next().context("empty split")?
}

pub fn mask_count(t: &Tensor) -> i64 {
    t.to_kind(Kind::Int64).sum(Kind::Int64).int64_value(&[])
}
