//! Telemetry: the MCAP log of a run ([`writer`]), its channels ([`messages`]) and the
//! file it goes to ([`sink`]).

pub mod messages;
pub mod sink;
pub mod writer;

pub use messages::{Message, Topic};
pub use writer::{McapLog, RunInfo, TelemetryError};
