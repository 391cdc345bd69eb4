//! An ordered, bounded producer pipeline: items (input files) are claimed in order by worker
//! threads, each producing a stream of outputs into its own bounded channel, and one consumer
//! takes the outputs of item 0, then item 1, ... So output order is input order whatever the
//! thread count (packs are byte-identical), and memory is bounded by `capacity` outputs a
//! worker, however much one item produces: a worker whose channel is full waits for the
//! consumer.
//!
//! No deadlock: items are claimed in increasing order, so the item the consumer waits on has
//! been claimed by a worker that is either producing into the channel being drained or done.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

use anyhow::Result;

/// Runs `produce(item, emit)` for every item on `workers` threads and hands each output to
/// `consume(item index, output)` in item order, an item's outputs in the order emitted.
/// `emit` returns false once the consumer has stopped (then `produce` should return soon);
/// `consume` returns false to stop early, or an error, which is returned after the workers end.
pub fn ordered<I, T, P, C>(
    items: &[I],
    workers: usize,
    capacity: usize,
    produce: P,
    mut consume: C,
) -> Result<()>
where
    I: Sync,
    T: Send,
    P: Fn(&I, &mut dyn FnMut(T) -> bool) + Sync,
    C: FnMut(usize, T) -> Result<bool>,
{
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (ctl_tx, ctl_rx) = mpsc::channel::<(usize, mpsc::Receiver<T>)>();
    std::thread::scope(|scope| {
        for _ in 0..workers.clamp(1, items.len().max(1)) {
            let ctl_tx = ctl_tx.clone();
            let (next, stop, produce) = (&next, &stop, &produce);
            scope.spawn(move || loop {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                let k = next.fetch_add(1, Ordering::SeqCst);
                if k >= items.len() {
                    return;
                }
                let (tx, rx) = mpsc::sync_channel(capacity.max(1));
                if ctl_tx.send((k, rx)).is_err() {
                    return;
                }
                produce(&items[k], &mut |t| tx.send(t).is_ok());
            });
        }
        drop(ctl_tx);
        let mut pending: BTreeMap<usize, mpsc::Receiver<T>> = BTreeMap::new();
        let result = (|| {
            for k in 0..items.len() {
                let rx = loop {
                    if let Some(rx) = pending.remove(&k) {
                        break rx;
                    }
                    match ctl_rx.recv() {
                        Ok((j, rx)) => {
                            pending.insert(j, rx);
                        }
                        Err(_) => return Ok(()), // every worker stopped
                    }
                };
                for t in rx.iter() {
                    if !consume(k, t)? {
                        return Ok(());
                    }
                }
            }
            Ok(())
        })();
        // Stop the workers: no new items, and sends into dropped channels fail.
        stop.store(true, Ordering::Relaxed);
        drop(pending);
        drop(ctl_rx);
        result
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_come_in_item_order_and_stop_early() {
        let items: Vec<usize> = (0..20).collect();
        for workers in [1, 3, 8] {
            let mut got = Vec::new();
            ordered(
                &items,
                workers,
                2,
                |&i, emit| {
                    for j in 0..(i % 5) * 10 {
                        if !emit((i, j)) {
                            return;
                        }
                    }
                },
                |k, (i, _)| {
                    assert_eq!(k, i);
                    got.push(i);
                    Ok(got.len() < 150)
                },
            )
            .unwrap();
            let want: Vec<usize> = items
                .iter()
                .flat_map(|&i| std::iter::repeat_n(i, (i % 5) * 10))
                .take(150)
                .collect();
            assert_eq!(got, want, "{workers} workers");
        }
        let err = ordered(
            &items,
            2,
            1,
            |&i, emit| {
                emit(i);
            },
            |_, i| {
                anyhow::ensure!(i < 3, "item {i}");
                Ok(true)
            },
        );
        assert_eq!(err.unwrap_err().to_string(), "item 3");
    }
}
