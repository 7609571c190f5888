//! The MCAP telemetry log: chunked, compressed, one protobuf channel per [`Topic`],
//! written by [`McapFile`].
//!
//! Log and publish times are simulation time; the file carries no wall-clock quantity
//! (attachment and metadata times are zero), so the same scenario, seed and build give
//! identical payloads and log times. [`McapLog::into_inner`] writes the summary section and
//! footer; call it on every exit path (error, interrupt) so the file stays readable.

use std::fmt;
use std::io::Write;

use super::mcap_file::{Compression, McapFile};
use super::messages::{Channel, Payload, Topic};

/// Target uncompressed chunk size \[bytes\]: large enough to compress well and to keep
/// the chunk index (held in memory until the summary is written) small, a few hundred
/// bytes per MiB of telemetry; a run killed without a chance to finish its file keeps
/// every chunk written before.
pub const CHUNK_SIZE: usize = 1 << 20;

/// Chunk compression: zstd's fast level -10. This telemetry is binary doubles, mostly
/// noise in their low bits, so the levels differ little in size and much in time. The
/// writer thread must not be slower than the simulation thread, or it holds the run up
/// (back-pressure). configs/leo_rw_slew.toml's \[ci\] run with every group at 10 Hz
/// (callgrind, instructions): simulation thread 620 M (579 M without logging); writer
/// 662 M at level -5 (20.5 MB file), 595 M at level -10 (22.7 MB); zstd is about half of
/// the writer's work, protobuf encoding a fifth (benches/README.md).
pub const COMPRESSION: Compression = Compression::Zstd(-10);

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
    /// Writing the file failed.
    Io(std::io::Error),
    /// A payload could not be encoded.
    Encode(prost::EncodeError),
    /// The writer thread stopped without a result (it panicked).
    WriterLost,
    /// The log was already finished.
    Finished,
}

impl fmt::Display for TelemetryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TelemetryError::Io(e) => write!(f, "MCAP write failed: {e}"),
            TelemetryError::Encode(e) => write!(f, "telemetry encoding failed: {e}"),
            TelemetryError::WriterLost => f.write_str("the telemetry writer thread stopped"),
            TelemetryError::Finished => f.write_str("telemetry log already finished"),
        }
    }
}

impl std::error::Error for TelemetryError {}

impl From<std::io::Error> for TelemetryError {
    fn from(e: std::io::Error) -> Self {
        TelemetryError::Io(e)
    }
}

impl From<prost::EncodeError> for TelemetryError {
    fn from(e: prost::EncodeError) -> Self {
        TelemetryError::Encode(e)
    }
}

/// Simulation time to MCAP log time \[ns\].
pub fn log_time_ns(time_s: f64) -> u64 {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let ns = (time_s * 1e9).round().max(0.0) as u64;
    ns
}

/// An open MCAP log.
pub struct McapLog<W: Write> {
    file: Option<McapFile<W>>,
    /// Channel id of each topic, by [`Topic::ALL`] index.
    channels: [u16; Topic::ALL.len()],
    /// Messages logged on each topic, by [`Topic::ALL`] index.
    counts: [u32; Topic::ALL.len()],
    /// The encoded payload of the message being written (reused: no allocation per
    /// message).
    buffer: Vec<u8>,
}

impl<W: Write> std::fmt::Debug for McapLog<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("McapLog").field("file", &self.file).field("counts", &self.counts).finish_non_exhaustive()
    }
}

impl<W: Write> McapLog<W> {
    /// Starts a log on `w`: schemas, channels, the run metadata and the scenario file.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn create(w: W, info: &RunInfo<'_>) -> Result<Self, TelemetryError> {
        let library = format!("aocs {BUILD_VERSION}");
        let mut file = McapFile::create(w, "", &library, COMPRESSION, CHUNK_SIZE)?;
        let mut channels = [0; Topic::ALL.len()];
        let mut schema_ids: Vec<(String, u16)> = Vec::new();
        for (id, topic) in channels.iter_mut().zip(Topic::ALL) {
            let schema = topic.schema();
            // Channels of one payload type share its schema record.
            let schema_id = match schema_ids.iter().find(|(name, _)| *name == schema.name) {
                Some((_, id)) => *id,
                None => {
                    let id = file.add_schema(&schema.name, schema.encoding, &schema.data)?;
                    schema_ids.push((schema.name.clone(), id));
                    id
                }
            };
            *id = file.add_channel(schema_id, topic.name(), schema.encoding)?;
        }
        let metadata = [
            ("build_version", BUILD_VERSION.to_owned()),
            ("ci", info.ci.to_string()),
            ("scenario", info.scenario_name.to_owned()),
            ("scenario_file", info.scenario_file.to_owned()),
            ("seed", info.seed.to_string()),
        ]
        .map(|(k, v)| (k.to_owned(), v));
        file.write_metadata("aocs_run", &metadata)?;
        file.attach(info.scenario_file, "application/toml", info.scenario_text.as_bytes())?;
        Ok(Self { file: Some(file), channels, counts: [0; Topic::ALL.len()], buffer: Vec::with_capacity(1024) })
    }

    /// Logs `message` on `channel` at simulation time `time_s` \[s\].
    ///
    /// # Errors
    /// An I/O or encoding failure, or a log already finished.
    pub fn log<M: Payload>(&mut self, channel: Channel<M>, time_s: f64, message: &M) -> Result<(), TelemetryError> {
        self.log_encoded(channel, time_s, |buffer| message.encode(buffer))
    }

    /// Logs on `channel` at simulation time `time_s` \[s\] the payload `encode` appends to
    /// the buffer it is given (an `M` encoded some other way than [`prost::Message::encode`]).
    ///
    /// # Errors
    /// An I/O or encoding failure, or a log already finished.
    pub fn log_encoded<M: Payload>(
        &mut self,
        channel: Channel<M>,
        time_s: f64,
        encode: impl FnOnce(&mut Vec<u8>) -> Result<(), prost::EncodeError>,
    ) -> Result<(), TelemetryError> {
        let file = self.file.as_mut().ok_or(TelemetryError::Finished)?;
        self.buffer.clear();
        encode(&mut self.buffer)?;
        let index = channel.topic as usize;
        file.write_message(self.channels[index], self.counts[index], log_time_ns(time_s), &self.buffer)?;
        self.counts[index] += 1;
        Ok(())
    }

    /// Messages logged so far on `topic`.
    pub fn count(&self, topic: Topic) -> u32 {
        self.counts.get(topic as usize).copied().unwrap_or(0)
    }

    /// Writes the chunk being filled, so a reader of the file as it is now sees every
    /// message logged so far.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn flush(&mut self) -> Result<(), TelemetryError> {
        self.file.as_mut().ok_or(TelemetryError::Finished)?.flush_chunk()?;
        Ok(())
    }

    /// Finishes the log (summary section and footer) and returns the stream it wrote to.
    ///
    /// # Errors
    /// An I/O failure, or a log already finished.
    pub fn into_inner(mut self) -> Result<W, TelemetryError> {
        let file = self.file.take().ok_or(TelemetryError::Finished)?;
        Ok(file.finish()?)
    }
}

impl<W: Write> Drop for McapLog<W> {
    fn drop(&mut self) {
        // Every exit path finishes the log and reports its error; this covers an
        // unwinding panic so that even then the file gets its footer.
        if let Some(file) = self.file.take() {
            let _ = file.finish();
        }
    }
}
