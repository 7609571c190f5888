//! [`McapFile`]: an MCAP writer for many small messages (MCAP specification, major
//! version 0: <https://mcap.dev/spec>).
//!
//! Each message record is appended to the chunk in memory; a full chunk is compressed in
//! one call, written with its message indexes and remembered for the chunk index. The
//! file then has the layout the mcap crate's writer gives (magic, header, schemas and
//! channels, metadata, attachment, chunks with message indexes, data end, summary
//! section grouped by opcode, summary offsets, footer, magic), CRCs included, and reads
//! back with the mcap crate, Python's `mcap` and Foxglove. The mcap crate's writer
//! streams every field of every record through its compressor: about 0.5 µs per
//! message, which at the runner's twenty channels is more than a whole simulation step.

use std::io::{self, Write};

/// Opcodes of the MCAP records written here.
mod op {
    pub const HEADER: u8 = 0x01;
    pub const FOOTER: u8 = 0x02;
    pub const SCHEMA: u8 = 0x03;
    pub const CHANNEL: u8 = 0x04;
    pub const MESSAGE: u8 = 0x05;
    pub const CHUNK: u8 = 0x06;
    pub const MESSAGE_INDEX: u8 = 0x07;
    pub const CHUNK_INDEX: u8 = 0x08;
    pub const ATTACHMENT: u8 = 0x09;
    pub const ATTACHMENT_INDEX: u8 = 0x0A;
    pub const STATISTICS: u8 = 0x0B;
    pub const METADATA: u8 = 0x0C;
    pub const METADATA_INDEX: u8 = 0x0D;
    pub const SUMMARY_OFFSET: u8 = 0x0E;
    pub const DATA_END: u8 = 0x0F;
}

/// The magic bytes at both ends of the file.
const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";

/// Bytes of a message record before its data: opcode, length, channel id, sequence,
/// log time, publish time.
const MESSAGE_HEADER: usize = 1 + 8 + 2 + 4 + 8 + 8;

/// How chunks are compressed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compression {
    /// LZ4 frames (MCAP `lz4`).
    Lz4,
    /// Zstandard at the given level (MCAP `zstd`).
    Zstd(i32),
}

impl Compression {
    const fn name(self) -> &'static str {
        match self {
            Compression::Lz4 => "lz4",
            Compression::Zstd(_) => "zstd",
        }
    }
}

/// A record body being built: little-endian fields (MCAP "Serialization").
#[derive(Debug, Default)]
struct Body(Vec<u8>);

impl Body {
    fn u8(&mut self, v: u8) -> &mut Self {
        self.0.push(v);
        self
    }
    fn u16(&mut self, v: u16) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn u32(&mut self, v: u32) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn u64(&mut self, v: u64) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    /// A `uint32` length prefix for `n` bytes (checked by the callers' sizes: names,
    /// schemas and maps far below 4 GiB).
    fn len32(&mut self, n: usize) -> &mut Self {
        self.u32(u32::try_from(n).unwrap_or(u32::MAX))
    }
    fn string(&mut self, s: &str) -> &mut Self {
        self.len32(s.len());
        self.0.extend_from_slice(s.as_bytes());
        self
    }
    fn bytes32(&mut self, b: &[u8]) -> &mut Self {
        self.len32(b.len());
        self.0.extend_from_slice(b);
        self
    }
    fn string_map(&mut self, entries: &[(String, String)]) -> &mut Self {
        let mut m = Body::default();
        for (k, v) in entries {
            m.string(k).string(v);
        }
        self.bytes32(&m.0)
    }
    fn id_map(&mut self, entries: &[(u16, u64)]) -> &mut Self {
        let mut m = Body::default();
        for (k, v) in entries {
            m.u16(*k).u64(*v);
        }
        self.bytes32(&m.0)
    }
}

/// `op` with its length prefix and `body`, as a record.
fn record(op: u8, body: &Body) -> Vec<u8> {
    let mut r = Vec::with_capacity(9 + body.0.len());
    r.push(op);
    r.extend_from_slice(&(body.0.len() as u64).to_le_bytes());
    r.extend_from_slice(&body.0);
    r
}

/// A schema as the file records it.
#[derive(Debug, Clone)]
struct SchemaRecord {
    id: u16,
    name: String,
    encoding: String,
    data: Vec<u8>,
}

/// A channel as the file records it.
#[derive(Debug, Clone)]
struct ChannelRecord {
    id: u16,
    schema_id: u16,
    topic: String,
    encoding: String,
}

/// Where a chunk and its message indexes are, for its chunk index (the message index
/// offsets are in [`McapFile`]'s `index_offsets`). Kept for every chunk until the summary
/// is written: 56 bytes, plus 8 per channel in `index_offsets`, and no allocation of its
/// own, so memory grows by about 220 bytes per chunk at twenty channels.
#[derive(Debug, Clone, Copy)]
struct ChunkEntry {
    start_time: u64,
    end_time: u64,
    offset: u64,
    length: u64,
    index_length: u64,
    compressed_size: u64,
    uncompressed_size: u64,
}

/// (channel id, offset) of the message index records among one chunk's `offsets` (by
/// channel id, zero for a channel without a message in the chunk).
fn index_entries(offsets: &[u64]) -> Vec<(u16, u64)> {
    let ids = (0..=u16::MAX).zip(offsets.iter().copied());
    ids.filter(|(_, offset)| *offset > 0).collect()
}

/// The output stream with its position and the CRC of what was written: of everything
/// up to the data end record, then of the summary section on.
struct Output<W: Write> {
    w: W,
    position: u64,
    crc: crc32fast::Hasher,
}

impl<W: Write> Output<W> {
    fn write(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.w.write_all(bytes)?;
        self.crc.update(bytes);
        self.position += bytes.len() as u64;
        Ok(())
    }
}

/// The chunk being filled.
#[derive(Debug, Default)]
struct Chunk {
    records: Vec<u8>,
    times: Option<(u64, u64)>,
    /// (log time, offset in `records`) of each message, by channel id.
    index: Vec<Vec<(u64, u64)>>,
}

/// An MCAP file being written.
pub struct McapFile<W: Write> {
    out: Output<W>,
    compression: Compression,
    chunk_size: usize,
    chunk: Chunk,
    compressed: Vec<u8>,
    zstd: Option<zstd::bulk::Compressor<'static>>,
    schemas: Vec<SchemaRecord>,
    channels: Vec<ChannelRecord>,
    chunks: Vec<ChunkEntry>,
    /// File offset of each chunk's message index record of each channel, chunk after
    /// chunk, by channel id within a chunk; zero for a channel without a message in the
    /// chunk (offset zero is the magic).
    index_offsets: Vec<u64>,
    /// (offset, length, log time, create time, data size, name, media type).
    attachments: Vec<(u64, u64, u64, u64, u64, String, String)>,
    /// (offset, length, name).
    metadata: Vec<(u64, u64, String)>,
    /// Messages per channel id.
    counts: Vec<u64>,
    times: Option<(u64, u64)>,
}

impl<W: Write> std::fmt::Debug for McapFile<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("McapFile").field("position", &self.out.position).field("chunks", &self.chunks.len()).finish()
    }
}

fn widen(times: Option<(u64, u64)>, t: u64) -> Option<(u64, u64)> {
    Some(times.map_or((t, t), |(a, b)| (a.min(t), b.max(t))))
}

impl<W: Write> McapFile<W> {
    /// Starts a file on `w`: magic and header (`profile`, `library`); chunks of about
    /// `chunk_size` uncompressed bytes.
    ///
    /// # Errors
    /// An I/O failure, or a compressor that cannot be set up.
    pub fn create(w: W, profile: &str, library: &str, compression: Compression, chunk_size: usize) -> io::Result<Self> {
        let zstd = match compression {
            Compression::Zstd(level) => Some(zstd::bulk::Compressor::new(level)?),
            Compression::Lz4 => None,
        };
        let mut file = Self {
            out: Output { w, position: 0, crc: crc32fast::Hasher::new() },
            compression,
            chunk_size,
            chunk: Chunk::default(),
            compressed: Vec::new(),
            zstd,
            schemas: Vec::new(),
            channels: Vec::new(),
            chunks: Vec::new(),
            index_offsets: Vec::new(),
            attachments: Vec::new(),
            metadata: Vec::new(),
            counts: Vec::new(),
            times: None,
        };
        file.out.write(MAGIC)?;
        file.out.write(&record(op::HEADER, Body::default().string(profile).string(library)))?;
        Ok(file)
    }

    fn schema_body(s: &SchemaRecord) -> Body {
        let mut b = Body::default();
        b.u16(s.id).string(&s.name).string(&s.encoding).bytes32(&s.data);
        b
    }

    fn channel_body(c: &ChannelRecord) -> Body {
        let mut b = Body::default();
        b.u16(c.id).u16(c.schema_id).string(&c.topic).string(&c.encoding).string_map(&[]);
        b
    }

    /// Adds a schema; returns its id.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn add_schema(&mut self, name: &str, encoding: &str, data: &[u8]) -> io::Result<u16> {
        let id = u16::try_from(self.schemas.len() + 1).map_err(|_| io::Error::other("too many schemas"))?;
        let s = SchemaRecord { id, name: name.to_owned(), encoding: encoding.to_owned(), data: data.to_vec() };
        self.out.write(&record(op::SCHEMA, &Self::schema_body(&s)))?;
        self.schemas.push(s);
        Ok(id)
    }

    /// Adds a channel of `topic` with schema `schema_id` and message encoding `encoding`;
    /// returns its id. Every channel is added before the first message (the chunk index
    /// rows have one offset per channel).
    ///
    /// # Errors
    /// A message was written already, or an I/O failure.
    pub fn add_channel(&mut self, schema_id: u16, topic: &str, encoding: &str) -> io::Result<u16> {
        if self.chunk.times.is_some() || !self.chunks.is_empty() {
            return Err(io::Error::other("channels are added before the first message"));
        }
        let id = u16::try_from(self.channels.len()).map_err(|_| io::Error::other("too many channels"))?;
        let c = ChannelRecord { id, schema_id, topic: topic.to_owned(), encoding: encoding.to_owned() };
        self.out.write(&record(op::CHANNEL, &Self::channel_body(&c)))?;
        self.channels.push(c);
        self.counts.push(0);
        self.chunk.index.push(Vec::new());
        Ok(id)
    }

    /// Writes a metadata record `name` with `entries`.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn write_metadata(&mut self, name: &str, entries: &[(String, String)]) -> io::Result<()> {
        let r = record(op::METADATA, Body::default().string(name).string_map(entries));
        self.metadata.push((self.out.position, r.len() as u64, name.to_owned()));
        self.out.write(&r)
    }

    /// Writes an attachment (log and create time zero).
    ///
    /// # Errors
    /// An I/O failure.
    pub fn attach(&mut self, name: &str, media_type: &str, data: &[u8]) -> io::Result<()> {
        let mut b = Body::default();
        b.u64(0).u64(0).string(name).string(media_type).u64(data.len() as u64);
        b.0.extend_from_slice(data);
        let crc = crc32fast::hash(&b.0);
        b.u32(crc);
        let r = record(op::ATTACHMENT, &b);
        let entry =
            (self.out.position, r.len() as u64, 0, 0, data.len() as u64, name.to_owned(), media_type.to_owned());
        self.attachments.push(entry);
        self.out.write(&r)
    }

    /// Appends a message on channel `channel` (an id from [`McapFile::add_channel`]) to
    /// the chunk, writing the chunk out once it is full.
    ///
    /// # Errors
    /// An unknown channel, or an I/O failure.
    pub fn write_message(&mut self, channel: u16, sequence: u32, log_time: u64, data: &[u8]) -> io::Result<()> {
        let index =
            self.chunk.index.get_mut(usize::from(channel)).ok_or_else(|| io::Error::other("unknown channel"))?;
        let r = &mut self.chunk.records;
        index.push((log_time, r.len() as u64));
        r.reserve(MESSAGE_HEADER + data.len());
        r.push(op::MESSAGE);
        r.extend_from_slice(&((MESSAGE_HEADER - 9 + data.len()) as u64).to_le_bytes());
        r.extend_from_slice(&channel.to_le_bytes());
        r.extend_from_slice(&sequence.to_le_bytes());
        r.extend_from_slice(&log_time.to_le_bytes());
        r.extend_from_slice(&log_time.to_le_bytes());
        r.extend_from_slice(data);
        self.chunk.times = widen(self.chunk.times, log_time);
        if let Some(n) = self.counts.get_mut(usize::from(channel)) {
            *n += 1;
        }
        if self.chunk.records.len() >= self.chunk_size {
            self.flush_chunk()?;
        }
        Ok(())
    }

    fn compress(&mut self) -> io::Result<()> {
        self.compressed.clear();
        match (self.compression, self.zstd.as_mut()) {
            (Compression::Zstd(_), Some(z)) => {
                let bound = zstd::zstd_safe::compress_bound(self.chunk.records.len());
                self.compressed.reserve(bound);
                z.compress_to_buffer(&self.chunk.records, &mut self.compressed)?;
            }
            _ => {
                let mut e = lz4::EncoderBuilder::new()
                    .checksum(lz4::ContentChecksum::NoChecksum)
                    .block_checksum(lz4::liblz4::BlockChecksum::NoBlockChecksum)
                    .build(std::mem::take(&mut self.compressed))?;
                e.write_all(&self.chunk.records)?;
                let (buffer, result) = e.finish();
                self.compressed = buffer;
                result?;
            }
        }
        Ok(())
    }

    /// Writes the chunk being filled, if it holds a message, and its message indexes.
    ///
    /// # Errors
    /// An I/O failure.
    pub fn flush_chunk(&mut self) -> io::Result<()> {
        let Some((start_time, end_time)) = self.chunk.times.take() else { return Ok(()) };
        self.compress()?;
        let uncompressed_size = self.chunk.records.len() as u64;
        let mut head = Body::default();
        head.u64(start_time)
            .u64(end_time)
            .u64(uncompressed_size)
            .u32(crc32fast::hash(&self.chunk.records))
            .string(self.compression.name())
            .u64(self.compressed.len() as u64);
        let offset = self.out.position;
        let body_length = head.0.len() + self.compressed.len();
        let mut prefix = vec![op::CHUNK];
        prefix.extend_from_slice(&(body_length as u64).to_le_bytes());
        self.out.write(&prefix)?;
        self.out.write(&head.0)?;
        let compressed = std::mem::take(&mut self.compressed);
        let written = self.out.write(&compressed);
        self.compressed = compressed;
        written?;
        let length = self.out.position - offset;
        let index_start = self.out.position;
        self.write_message_indexes()?;
        self.chunks.push(ChunkEntry {
            start_time,
            end_time,
            offset,
            length,
            index_length: self.out.position - index_start,
            compressed_size: self.compressed.len() as u64,
            uncompressed_size,
        });
        self.times =
            self.times.map_or(Some((start_time, end_time)), |(a, b)| Some((a.min(start_time), b.max(end_time))));
        self.chunk.records.clear();
        Ok(())
    }

    /// Writes the message index record of each channel with messages in the chunk,
    /// appends the chunk's row of `index_offsets` and empties the chunk's index.
    fn write_message_indexes(&mut self) -> io::Result<()> {
        for (id, entries) in (0..=u16::MAX).zip(self.chunk.index.iter_mut()) {
            if entries.is_empty() {
                self.index_offsets.push(0);
                continue;
            }
            let mut tuples = Body::default();
            for (t, o) in entries.iter() {
                tuples.u64(*t).u64(*o);
            }
            self.index_offsets.push(self.out.position);
            self.out.write(&record(op::MESSAGE_INDEX, Body::default().u16(id).bytes32(&tuples.0)))?;
            entries.clear();
        }
        Ok(())
    }

    /// Writes the summary section, its records grouped by opcode, straight to the file (no
    /// copy of it is held); returns the summary offset records of the groups.
    fn write_summary(&mut self) -> io::Result<Vec<u8>> {
        let mut offsets = Vec::new();
        let schemas = self.schemas.iter().map(|s| record(op::SCHEMA, &Self::schema_body(s)));
        write_group(&mut self.out, op::SCHEMA, schemas, &mut offsets)?;
        let channels = self.channels.iter().map(|c| record(op::CHANNEL, &Self::channel_body(c)));
        write_group(&mut self.out, op::CHANNEL, channels, &mut offsets)?;
        let statistics = record(op::STATISTICS, &self.statistics());
        write_group(&mut self.out, op::STATISTICS, [statistics], &mut offsets)?;
        let compression = self.compression;
        let rows = self.index_offsets.chunks_exact(self.channels.len().max(1));
        let chunk_indexes = self
            .chunks
            .iter()
            .zip(rows)
            .map(|(c, offsets)| record(op::CHUNK_INDEX, &chunk_index(c, offsets, compression)));
        write_group(&mut self.out, op::CHUNK_INDEX, chunk_indexes, &mut offsets)?;
        let attachment_indexes =
            self.attachments.iter().map(|(offset, length, log_time, create_time, size, name, media)| {
                let mut b = Body::default();
                b.u64(*offset).u64(*length).u64(*log_time).u64(*create_time).u64(*size).string(name).string(media);
                record(op::ATTACHMENT_INDEX, &b)
            });
        write_group(&mut self.out, op::ATTACHMENT_INDEX, attachment_indexes, &mut offsets)?;
        let metadata_indexes = self.metadata.iter().map(|(offset, length, name)| {
            record(op::METADATA_INDEX, Body::default().u64(*offset).u64(*length).string(name))
        });
        write_group(&mut self.out, op::METADATA_INDEX, metadata_indexes, &mut offsets)?;
        Ok(offsets)
    }

    fn statistics(&self) -> Body {
        let (start, end) = self.times.unwrap_or((0, 0));
        let counts: Vec<(u16, u64)> = self.channels.iter().zip(&self.counts).map(|(c, n)| (c.id, *n)).collect();
        let mut b = Body::default();
        b.u64(self.counts.iter().sum())
            .u16(u16::try_from(self.schemas.len()).unwrap_or(u16::MAX))
            .len32(self.channels.len())
            .len32(self.attachments.len())
            .len32(self.metadata.len())
            .len32(self.chunks.len())
            .u64(start)
            .u64(end)
            .id_map(&counts);
        b
    }

    /// Writes the last chunk, the data end, the summary section, the summary offsets,
    /// the footer and the closing magic, and returns the stream (flushed).
    ///
    /// # Errors
    /// An I/O failure.
    pub fn finish(mut self) -> io::Result<W> {
        self.flush_chunk()?;
        let crc = std::mem::take(&mut self.out.crc).finalize();
        self.out.write(&record(op::DATA_END, Body::default().u32(crc)))?;
        // From here on the CRC is the summary CRC: summary section to the footer's
        // summary offset start.
        self.out.crc = crc32fast::Hasher::new();
        let summary_start = self.out.position;
        let offsets = self.write_summary()?;
        let offsets_start = self.out.position;
        let mut footer = offsets;
        footer.push(op::FOOTER);
        footer.extend_from_slice(&20u64.to_le_bytes());
        footer.extend_from_slice(&summary_start.to_le_bytes());
        footer.extend_from_slice(&offsets_start.to_le_bytes());
        self.out.write(&footer)?;
        let summary_crc = std::mem::take(&mut self.out.crc).finalize();
        self.out.w.write_all(&summary_crc.to_le_bytes())?;
        self.out.w.write_all(MAGIC)?;
        self.out.w.flush()?;
        Ok(self.out.w)
    }
}

/// Writes `records` as the summary group of opcode `op` (nothing for none) and appends
/// its summary offset record to `offsets`.
fn write_group<W: Write>(
    out: &mut Output<W>,
    op: u8,
    records: impl IntoIterator<Item = Vec<u8>>,
    offsets: &mut Vec<u8>,
) -> io::Result<()> {
    let start = out.position;
    for r in records {
        out.write(&r)?;
    }
    if out.position > start {
        let mut b = Body::default();
        b.u8(op).u64(start).u64(out.position - start);
        offsets.extend_from_slice(&record(op::SUMMARY_OFFSET, &b));
    }
    Ok(())
}

/// The chunk index record's body for `c`, with its message index `offsets` (by channel
/// id) and compressed with `compression`.
fn chunk_index(c: &ChunkEntry, offsets: &[u64], compression: Compression) -> Body {
    let mut b = Body::default();
    b.u64(c.start_time)
        .u64(c.end_time)
        .u64(c.offset)
        .u64(c.length)
        .id_map(&index_entries(offsets))
        .u64(c.index_length)
        .string(compression.name())
        .u64(c.compressed_size)
        .u64(c.uncompressed_size);
    b
}
