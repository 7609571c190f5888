//! Telemetry: the MCAP log of a run ([`writer`]) and its channels ([`messages`]).

pub mod messages;
pub mod writer;

pub use messages::{Message, Topic};
pub use writer::{McapLog, RunInfo, TelemetryError};
