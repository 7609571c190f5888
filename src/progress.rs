//! The progress line on stderr: simulated time, mode, speed (simulated over wall time)
//! and the wall time left. Shown only when stderr is a terminal and `--quiet` is not
//! given; wall-clock quantities go nowhere else.
//!
//! Written by hand rather than with a progress-bar library: one line redrawn with `\r`
//! at most every 200 ms is all it takes, and the campaign's line
//! ([`crate::monte_carlo::progress`]) shares [`eta`].

use std::io::{IsTerminal, Write};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

/// Minimum wall time between redraws.
const REDRAW: Duration = Duration::from_millis(200);

/// `ETA m:ss` (or `h:mm:ss`) for `seconds` of wall time left; `ETA -` while unknown.
pub fn eta(seconds: f64) -> String {
    if !(seconds.is_finite() && seconds >= 0.0) {
        return "ETA -".to_owned();
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let s = seconds.round() as u64;
    match s / 3600 {
        0 => format!("ETA {}:{:02}", s / 60, s % 60),
        h => format!("ETA {h}:{:02}:{:02}", s / 60 % 60, s % 60),
    }
}

/// Where a run stands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Simulated time \[s\].
    pub time: f64,
    /// The run's duration \[s\].
    pub duration: f64,
    /// The flight software's mode (snake_case).
    pub mode: &'static str,
}

/// The latest [`Sample`] of a run, for a watcher on another thread (the Python
/// bindings' `progress=`): set at most every 200 ms and at the end.
#[derive(Debug, Default)]
pub struct Watch(Mutex<Option<Sample>>);

impl Watch {
    /// The latest sample, once the run has set one.
    pub fn latest(&self) -> Option<Sample> {
        *self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn set(&self, sample: Sample) {
        *self.0.lock().unwrap_or_else(PoisonError::into_inner) = Some(sample);
    }
}

/// A progress line that redraws itself at most every 200 ms, and the [`Watch`] it
/// keeps up to date if it has one.
#[derive(Debug)]
pub struct Progress {
    enabled: bool,
    start: Instant,
    last: Option<Instant>,
    duration: f64,
    watch: Option<Arc<Watch>>,
}

impl Progress {
    /// A progress line for a run of `duration` \[s\]; disabled when `quiet` or stderr is
    /// not a terminal.
    pub fn new(duration: f64, quiet: bool) -> Self {
        let enabled = !quiet && std::io::stderr().is_terminal();
        Self { enabled, start: Instant::now(), last: None, duration, watch: None }
    }

    /// The same, also setting `watch` (when given) as it redraws.
    #[must_use]
    pub fn watched(self, watch: Option<Arc<Watch>>) -> Self {
        Self { watch, ..self }
    }

    /// Redraws at simulated time `time` \[s\] in `mode`, if due.
    pub fn update(&mut self, time: f64, mode: &'static str) {
        if !self.enabled && self.watch.is_none() || self.last.is_some_and(|l| l.elapsed() < REDRAW) {
            return;
        }
        self.last = Some(Instant::now());
        if let Some(watch) = &self.watch {
            watch.set(Sample { time, duration: self.duration, mode });
        }
        if !self.enabled {
            return;
        }
        let wall = self.start.elapsed().as_secs_f64().max(1e-9);
        let pct = 100.0 * time / self.duration.max(1e-9);
        let speed = time / wall;
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r\x1b[K{time:10.1} / {:.1} s ({pct:5.1}%)  mode {mode:<22} {speed:8.0}x real time  {}",
            self.duration,
            eta((self.duration - time) / speed)
        );
        let _ = err.flush();
    }

    /// Sets the watch to the final time `time` \[s\] and `mode`; clears the line and
    /// reports the wall time, unless disabled.
    pub fn finish(&mut self, time: f64, mode: &'static str) {
        if let Some(watch) = &self.watch {
            watch.set(Sample { time, duration: self.duration, mode });
        }
        if self.enabled {
            crate::err!("\r\x1b[Kdone in {:.2} s wall time", self.start.elapsed().as_secs_f64());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::eta;

    #[test]
    fn eta_reads_as_a_clock() {
        assert_eq!(eta(59.4), "ETA 0:59");
        assert_eq!(eta(200.0), "ETA 3:20");
        assert_eq!(eta(3725.0), "ETA 1:02:05");
        assert_eq!(eta(f64::INFINITY), "ETA -");
    }
}
