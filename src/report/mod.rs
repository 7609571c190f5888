//! Stage 5 of the runner: what a run reports. [`record`] gathers the statistics during
//! the run, [`summary`] writes them as `summary.json`, [`results`] shows them on stderr
//! at the end of `aocs run`, and [`plots`] draws the SVG plots from the finished MCAP
//! file.

pub mod plots;
pub mod record;
pub mod results;
pub mod summary;
