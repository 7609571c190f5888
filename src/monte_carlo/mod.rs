//! Monte Carlo campaigns (`aocs mc`): the scenario's `[dispersions]` drawn per run with
//! seeds derived from the campaign seed and the run index ([`draw`]), applied to the
//! truth only (`crate::resolve::truth`), runs in parallel over cores ([`campaign()`]), and the tables
//! of the results ([`table`]) with their report ([`report`]: confidence intervals,
//! worst runs by [`margins`], histograms and Spearman sensitivity).

pub mod campaign;
pub mod charts;
pub mod confidence;
pub mod draw;
pub mod margins;
pub mod progress;
pub mod rank_correlation;
pub mod report;
pub mod table;

pub use campaign::{McOptions, campaign, replay};
