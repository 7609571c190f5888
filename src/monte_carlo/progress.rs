//! The campaign's progress line on stderr: runs done, pass rate so far, runs per wall
//! second and the wall time left ([`crate::progress::eta`]). Shown only on a terminal and without `--quiet`; like the
//! runner's, wall-clock quantities go nowhere else.

use std::io::{IsTerminal, Write};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Minimum wall time between redraws.
const REDRAW: Duration = Duration::from_millis(200);

/// A progress line shared by the worker threads.
#[derive(Debug)]
pub struct CampaignProgress {
    enabled: bool,
    total: usize,
    done: AtomicUsize,
    passed: AtomicUsize,
    start: Instant,
    last: Mutex<Option<Instant>>,
}

impl CampaignProgress {
    /// A progress line for `total` runs; disabled when `quiet` or stderr is not a
    /// terminal.
    pub fn new(total: usize, quiet: bool) -> Self {
        Self {
            enabled: !quiet && std::io::stderr().is_terminal(),
            total,
            done: AtomicUsize::new(0),
            passed: AtomicUsize::new(0),
            start: Instant::now(),
            last: Mutex::new(None),
        }
    }

    /// Counts a finished run and redraws if due.
    pub fn run_done(&self, passed: bool) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        let ok = self.passed.fetch_add(usize::from(passed), Ordering::Relaxed) + usize::from(passed);
        if !self.enabled {
            return;
        }
        let Ok(mut last) = self.last.try_lock() else { return };
        if last.is_some_and(|l| l.elapsed() < REDRAW) && done < self.total {
            return;
        }
        *last = Some(Instant::now());
        #[allow(clippy::cast_precision_loss)]
        let (d, t, p) = (done as f64, self.total as f64, ok as f64);
        let rate = d / self.start.elapsed().as_secs_f64().max(1e-9);
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r\x1b[Krun {done}/{} ({:5.1}%)  passed {:5.1}%  {rate:7.1} runs/s  {}",
            self.total,
            100.0 * d / t,
            100.0 * p / d,
            crate::progress::eta((t - d) / rate)
        );
        let _ = err.flush();
    }

    /// Ends the line and reports the wall time on stderr, unless `quiet`.
    pub fn finish(&self, quiet: bool, jobs: usize) {
        if self.enabled {
            let _ = write!(std::io::stderr(), "\r\x1b[K");
        }
        if !quiet {
            crate::err!(
                "{} runs in {:.2} s wall time on {jobs} jobs",
                self.done.load(Ordering::Relaxed),
                self.start.elapsed().as_secs_f64()
            );
        }
    }
}
