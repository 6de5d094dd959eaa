//! A map over a slice on a few threads, its results in the slice's order.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `f` of every item, on `workers` threads (each takes the next item not yet taken), in the items'
/// order whatever the scheduling, so that what follows is deterministic.
pub fn par_map<T: Sync, R: Send>(items: &[T], workers: usize, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let out: Vec<Mutex<Option<R>>> = items.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..workers.clamp(1, items.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(item) = items.get(i) else { break };
                    let r = f(item);
                    *out[i].lock().expect("no worker panics holding the lock") = Some(r);
                }
            });
        }
    });
    out.into_iter()
        .map(|m| {
            m.into_inner()
                .expect("workers finished")
                .expect("every item was mapped")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::par_map;

    #[test]
    fn results_come_in_the_items_order_on_any_number_of_workers() {
        let items: Vec<u64> = (0..100).collect();
        for workers in [0, 1, 2, 7, 200] {
            // Uneven work, so that the threads finish out of order.
            let out = par_map(&items, workers, |&i| {
                std::thread::sleep(std::time::Duration::from_micros((i * 37) % 11 * 50));
                i * i
            });
            assert_eq!(
                out,
                items.iter().map(|i| i * i).collect::<Vec<_>>(),
                "{workers} workers"
            );
        }
        assert!(par_map(&[] as &[u64], 2, |&i| i).is_empty());
    }
}
