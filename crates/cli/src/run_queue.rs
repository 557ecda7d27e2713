//! A queue of independent jobs on a fixed number of threads, the costliest expected first.
//!
//! `reproduce` runs its 20 plans in worker processes, one per core. Under a rayon `par_iter`
//! (which splits the list into contiguous blocks and steals blocks, not single runs, with so
//! few threads) the full run of session 9 (`5590a2b`) took 21.9 min for runs whose times add up
//! to 33.6 min, 16.8 on each of 2 cores if balanced; one core idled for the last 3.5 min while
//! the 211 s no-sequencing run of case 5, the last in the list, ran alone. Taking the jobs from
//! a shared queue in decreasing expected cost (the longest-processing-time rule) leaves the
//! short ones for the end.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// `job` applied to every item on `workers` threads (at least one), started in decreasing
/// `expected_cost` (ties in item order); the results come back in item order.
pub fn run_costliest_first<T: Sync, R: Send>(
    items: &[T],
    workers: usize,
    expected_cost: impl Fn(&T) -> f64,
    job: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&a, &b| expected_cost(&items[b]).total_cmp(&expected_cost(&items[a])));
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<R>>> = Mutex::new((0..items.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..workers.clamp(1, items.len().max(1)) {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                let Some(&i) = order.get(k) else { break };
                let r = job(&items[i]);
                results
                    .lock()
                    .expect("no job panics while holding the lock")[i] = Some(r);
            });
        }
    });
    results
        .into_inner()
        .expect("every worker has finished")
        .into_iter()
        .map(|r| r.expect("every item was taken from the queue once"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every item once, results in item order, jobs started costliest first.
    #[test]
    fn jobs_start_costliest_first_and_results_keep_item_order() {
        let items: Vec<u32> = vec![3, 9, 1, 9, 5, 0, 7];
        let started = Mutex::new(Vec::new());
        let results = run_costliest_first(
            &items,
            1,
            |&v| f64::from(v),
            |&v| {
                started.lock().unwrap().push(v);
                v * 10
            },
        );
        assert_eq!(results, vec![30, 90, 10, 90, 50, 0, 70]);
        assert_eq!(started.into_inner().unwrap(), vec![9, 9, 7, 5, 3, 1, 0]);
    }

    /// With more threads than items each item still runs once; no items, no threads.
    #[test]
    fn every_item_runs_once_on_many_threads() {
        let items: Vec<usize> = (0..50).collect();
        let count = AtomicUsize::new(0);
        let results = run_costliest_first(
            &items,
            8,
            |&v| (v % 7) as f64,
            |&v| {
                count.fetch_add(1, Ordering::SeqCst);
                v + 1
            },
        );
        assert_eq!(count.load(Ordering::SeqCst), 50);
        assert_eq!(results, (1..=50).collect::<Vec<_>>());
        let none: Vec<usize> = run_costliest_first(&[], 4, |_: &usize| 0.0, |&v| v);
        assert!(none.is_empty());
    }
}
