//! The MCAP telemetry log: chunked, zstd-compressed, one JSON channel per [`Topic`].
//!
//! Log and publish times are simulation time; the file carries no wall-clock quantity
//! (attachment and metadata times are zero), so the same scenario, seed and build give
//! identical payloads and log times. [`McapLog::finish`] writes the summary section and
//! footer; call it on every exit path (error, interrupt) so the file stays readable.

use std::collections::BTreeMap;
use std::fmt;
use std::io::{Seek, Write};

use mcap::records::MessageHeader;
use mcap::{Attachment, Compression, WriteOptions, Writer};

use super::messages::{Message, Topic};

/// Target uncompressed chunk size [bytes]: small enough that an interrupted run has
/// complete chunks on disk early, large enough to compress well.
pub const CHUNK_SIZE: u64 = 256 * 1024;

/// The build version recorded in the file.
pub const BUILD_VERSION: &str = env!("CARGO_PKG_VERSION");

/// What the file records about the run.
#[derive(Debug, Clone, Copy)]
pub struct RunInfo<'a> {
    /// Scenario name.
    pub scenario_name: &'a str,
    /// Scenario file as named on the command line.
    pub scenario_file: &'a str,
    /// Scenario file bytes (attached unchanged).
    pub scenario_text: &'a str,
    /// Noise seed.
    pub seed: u64,
    /// Whether this is the `[ci]` variant.
    pub ci: bool,
}

/// A failure writing the log.
#[derive(Debug)]
pub enum TelemetryError {
    /// The MCAP writer failed (I/O or format).
    Mcap(mcap::McapError),
    /// A payload could not be encoded.
    Json(serde_json::Error),
    /// The log was already finished.
    Finished,
}

impl fmt::Display for TelemetryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TelemetryError::Mcap(e) => match std::error::Error::source(e) {
                Some(cause) => write!(f, "MCAP write failed: {e}: {cause}"),
                None => write!(f, "MCAP write failed: {e}"),
            },
            TelemetryError::Json(e) => write!(f, "telemetry encoding failed: {e}"),
            TelemetryError::Finished => f.write_str("telemetry log already finished"),
        }
    }
}

impl std::error::Error for TelemetryError {}

impl From<mcap::McapError> for TelemetryError {
    fn from(e: mcap::McapError) -> Self {
        TelemetryError::Mcap(e)
    }
}

impl From<serde_json::Error> for TelemetryError {
    fn from(e: serde_json::Error) -> Self {
        TelemetryError::Json(e)
    }
}

/// Simulation time to MCAP log time [ns].
pub fn log_time_ns(time_s: f64) -> u64 {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let ns = (time_s * 1e9).round().max(0.0) as u64;
    ns
}

/// An open MCAP log.
pub struct McapLog<W: Write + Seek> {
    writer: Option<Writer<W>>,
    channels: BTreeMap<Topic, u16>,
    counts: BTreeMap<Topic, u32>,
}

impl<W: Write + Seek> McapLog<W> {
    /// Starts a log on `w`: schemas, channels, the run metadata and the scenario file.
    ///
    /// # Errors
    /// An I/O or encoding failure.
    pub fn create(w: W, info: &RunInfo<'_>) -> Result<Self, TelemetryError> {
        let options = WriteOptions::new()
            .compression(Some(Compression::Zstd))
            // zstd level 1 rather than the default 3: 30 % less run time at 10 Hz
            // logging (configs/leo_rw_slew.toml --ci: 0.40 -> 0.28 s) and, on this
            // telemetry, a file 10 % smaller (benches/README.md).
            .compression_level(1)
            .chunk_size(Some(CHUNK_SIZE))
            .profile("")
            .library(format!("aocs {BUILD_VERSION}"))
            .compression_threads(0);
        let mut writer = options.create(w)?;
        let mut channels = BTreeMap::new();
        for topic in Topic::ALL {
            let schema = serde_json::to_vec(&topic.schema())?;
            let schema_id = writer.add_schema(topic.schema_name(), "jsonschema", &schema)?;
            let id = writer.add_channel(schema_id, topic.name(), "json", &BTreeMap::new())?;
            channels.insert(topic, id);
        }
        let metadata = BTreeMap::from([
            ("scenario".to_owned(), info.scenario_name.to_owned()),
            ("scenario_file".to_owned(), info.scenario_file.to_owned()),
            ("seed".to_owned(), info.seed.to_string()),
            ("build_version".to_owned(), BUILD_VERSION.to_owned()),
            ("ci".to_owned(), info.ci.to_string()),
        ]);
        writer.write_metadata(&mcap::records::Metadata { name: "aocs_run".to_owned(), metadata })?;
        writer.attach(&Attachment {
            log_time: 0,
            create_time: 0,
            name: info.scenario_file.to_owned(),
            media_type: "application/toml".to_owned(),
            data: std::borrow::Cow::Borrowed(info.scenario_text.as_bytes()),
        })?;
        Ok(Self { writer: Some(writer), channels, counts: BTreeMap::new() })
    }

    /// Logs `message` at simulation time `time_s` [s].
    ///
    /// # Errors
    /// An I/O or encoding failure, or a log already finished.
    pub fn log<M: Message>(&mut self, time_s: f64, message: &M) -> Result<(), TelemetryError> {
        let data = serde_json::to_vec(message)?;
        let writer = self.writer.as_mut().ok_or(TelemetryError::Finished)?;
        let channel_id = self.channels.get(&M::TOPIC).copied().unwrap_or_default();
        let sequence = self.counts.entry(M::TOPIC).or_insert(0);
        let time = log_time_ns(time_s);
        writer.write_to_known_channel(
            &MessageHeader { channel_id, sequence: *sequence, log_time: time, publish_time: time },
            &data,
        )?;
        *sequence += 1;
        Ok(())
    }

    /// Messages logged so far on `topic`.
    pub fn count(&self, topic: Topic) -> u32 {
        self.counts.get(&topic).copied().unwrap_or(0)
    }

    /// Ends the current chunk and flushes it to the file, so a reader of the file as it
    /// is now sees every message logged so far.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn flush(&mut self) -> Result<(), TelemetryError> {
        self.writer.as_mut().ok_or(TelemetryError::Finished)?.flush()?;
        Ok(())
    }

    /// Writes the summary section and footer; later calls do nothing.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn finish(&mut self) -> Result<(), TelemetryError> {
        match self.writer.take() {
            Some(mut w) => {
                w.finish()?;
                w.into_inner().flush().map_err(|e| TelemetryError::Mcap(e.into()))
            }
            None => Ok(()),
        }
    }
}

impl<W: Write + Seek> McapLog<W> {
    /// Finishes the log and returns the stream it wrote to.
    ///
    /// # Errors
    /// An I/O failure, or a log already finished.
    pub fn into_inner(mut self) -> Result<W, TelemetryError> {
        let mut writer = self.writer.take().ok_or(TelemetryError::Finished)?;
        writer.finish()?;
        Ok(writer.into_inner())
    }
}

impl<W: Write + Seek> Drop for McapLog<W> {
    fn drop(&mut self) {
        // Every exit path calls `finish` and reports its error; this covers an unwinding
        // panic so that even then the file gets its footer.
        let _ = self.finish();
    }
}
