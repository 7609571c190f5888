//! [`Pipeline`]: the MCAP log written on its own thread, so that encoding and
//! compression stay off the simulation thread.
//!
//! The simulation thread fills [`Frame`]s in batches; a full batch goes to the writer
//! thread through a bounded queue and comes back empty to be filled again. When the
//! writer falls behind, the queue fills and the simulation waits (back-pressure: no
//! sample is dropped); a handful of batches are ever allocated, so memory does not grow
//! with the run.

use std::io::Write;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use super::frame::Frame;
use super::scene::SceneEncoder;
use super::writer::{McapLog, TelemetryError};

/// Frames per batch: one hand-over (and at most one wake-up of the writer) per this many
/// steps with telemetry.
pub const BATCH_FRAMES: usize = 32;

/// Full batches the queue holds before the simulation waits: 2,048 frames, enough to ride
/// out the compression of a chunk (a 1 MiB chunk is about 650 frames at 10 Hz; with 2
/// batches the simulation waited through most of each compression: leo_rw_slew at 10 Hz
/// took 0.87 s against 0.64 s with 64, and 0.57 s without a log). The frames' buffers
/// are reused, so memory stays flat in duration (benches/README.md).
pub const QUEUED_BATCHES: usize = 64;

/// Frames handed over together; `used` of them hold telemetry.
#[derive(Debug, Default)]
struct Batch {
    frames: Vec<Frame>,
    used: usize,
}

/// An MCAP log written on a writer thread.
pub struct Pipeline<W: Write + Send + 'static> {
    to_writer: Option<SyncSender<Batch>>,
    returned: Receiver<Batch>,
    batch: Batch,
    worker: Option<JoinHandle<Result<W, TelemetryError>>>,
}

impl<W: Write + Send + 'static> std::fmt::Debug for Pipeline<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pipeline").field("frames_in_batch", &self.batch.used).finish_non_exhaustive()
    }
}

/// The writer thread: writes every frame of each batch it receives and returns the
/// batch; when the simulation side hangs up, finishes the file.
fn write_batches<W: Write>(
    mut log: McapLog<W>,
    batches: &Receiver<Batch>,
    back: &SyncSender<Batch>,
) -> Result<W, TelemetryError> {
    let mut scene = SceneEncoder::default();
    while let Ok(mut batch) = batches.recv() {
        for frame in batch.frames.iter().take(batch.used) {
            frame.write(&mut log, &mut scene)?;
        }
        batch.used = 0;
        // The simulation side may be gone already; the batch is then just dropped.
        let _ = back.try_send(batch);
    }
    log.into_inner()
}

impl<W: Write + Send + 'static> Pipeline<W> {
    /// Starts the writer thread on `log`.
    ///
    /// # Errors
    /// The thread cannot be started.
    pub fn start(log: McapLog<W>) -> Result<Self, TelemetryError> {
        let (to_writer, batches) = sync_channel::<Batch>(QUEUED_BATCHES);
        // Room for every batch that can exist, so returning one never blocks the writer.
        let (back, returned) = sync_channel::<Batch>(QUEUED_BATCHES + 2);
        let worker = std::thread::Builder::new()
            .name("aocs-mcap".to_owned())
            .spawn(move || write_batches(log, &batches, &back))
            .map_err(TelemetryError::Io)?;
        Ok(Self { to_writer: Some(to_writer), returned, batch: Batch::default(), worker: Some(worker) })
    }

    /// The frame to fill next: its events are cleared and no group is due; its other
    /// buffers hold a previous step's values (each group's fill rewrites them whole).
    pub fn begin_frame(&mut self) -> &mut Frame {
        let frame = self.current();
        frame.events.clear();
        frame.due = Default::default();
        frame
    }

    /// The frame being filled (the one [`Pipeline::begin_frame`] returned last).
    pub fn current(&mut self) -> &mut Frame {
        let used = self.batch.used;
        if self.batch.frames.len() <= used {
            self.batch.frames.resize_with(used + 1, Frame::default);
        }
        &mut self.batch.frames[used]
    }

    /// Hands the frame being filled to the writer (with its
    /// batch, once the batch is full). A frame with nothing in it is not kept.
    ///
    /// # Errors
    /// The writer thread failed (its error), or the pipeline is finished.
    pub fn commit(&mut self) -> Result<(), TelemetryError> {
        if self.batch.frames.get(self.batch.used).is_none_or(Frame::is_empty) {
            return Ok(());
        }
        self.batch.used += 1;
        if self.batch.used < BATCH_FRAMES {
            return Ok(());
        }
        // A batch the writer has emptied, or a new one while it holds them all.
        let next = self.returned.try_recv().unwrap_or_default();
        let full = std::mem::replace(&mut self.batch, next);
        let sent = self.to_writer.as_ref().ok_or(TelemetryError::Finished)?.send(full);
        match sent {
            Ok(()) => Ok(()),
            Err(_) => Err(self.join().err().unwrap_or(TelemetryError::WriterLost)),
        }
    }

    /// Hands over the last frames, waits for the writer to finish the file (summary
    /// section and footer) and returns the stream.
    ///
    /// # Errors
    /// The writer's error, or the pipeline already finished.
    pub fn finish(&mut self) -> Result<W, TelemetryError> {
        let last = std::mem::take(&mut self.batch);
        let sender = self.to_writer.take().ok_or(TelemetryError::Finished)?;
        // A failed send means the writer stopped: its error comes from the join.
        let _ = (last.used > 0).then(|| sender.send(last));
        drop(sender);
        self.join()
    }

    fn join(&mut self) -> Result<W, TelemetryError> {
        self.to_writer = None;
        let worker = self.worker.take().ok_or(TelemetryError::Finished)?;
        worker.join().map_err(|_| TelemetryError::WriterLost)?
    }
}

impl<W: Write + Send + 'static> Drop for Pipeline<W> {
    fn drop(&mut self) {
        // Every exit path calls `finish` and reports its error; this covers an unwinding
        // panic, so that the writer still finishes the file.
        let _ = self.finish();
    }
}
