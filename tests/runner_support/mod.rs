//! Shared test helpers: read an MCAP file back, every message decoded with its channel's
//! protobuf type.
#![allow(dead_code)]

use std::collections::BTreeMap;

use aocs::telemetry::Topic;
use serde_json::Value;

/// Decodes `data` as `topic`'s payload and checks that the schema describes every byte:
/// re-encoded, the message gives the same bytes (no unknown field, canonical encoding).
pub fn decode(topic: Topic, data: &[u8]) -> Result<Value, String> {
    let value = topic.decode_json(data)?;
    let again = topic.reencode(data)?;
    if again != data {
        return Err(format!("{}: payload has bytes its schema does not describe", topic.name()));
    }
    Ok(value)
}

/// What a test wants to know about an MCAP file.
#[derive(Debug, Default)]
pub struct McapContents {
    /// Topic -> (schema name, schema encoding, message encoding).
    pub channels: BTreeMap<String, (String, String, String)>,
    /// Topic -> messages as (log time [ns], payload decoded into JSON).
    pub messages: BTreeMap<String, Vec<(u64, Value)>>,
    /// Chunk indexes in the summary.
    pub chunk_count: usize,
    /// Attachments: name -> bytes.
    pub attachments: BTreeMap<String, Vec<u8>>,
    /// Metadata records: name -> map.
    pub metadata: BTreeMap<String, BTreeMap<String, String>>,
    /// Message count from the statistics record.
    pub stats_message_count: u64,
}

/// Reads a finished MCAP file: summary, chunk indexes, attachments, metadata, and every
/// message, each decoded with its channel's type ([`decode`]).
pub fn read_mcap(bytes: &[u8]) -> McapContents {
    let summary = mcap::Summary::read(bytes).expect("summary readable").expect("file has a summary");
    let mut out = McapContents { chunk_count: summary.chunk_indexes.len(), ..McapContents::default() };
    out.stats_message_count = summary.stats.as_ref().expect("statistics").message_count;
    for ch in summary.channels.values() {
        let schema = ch.schema.as_ref().expect("every channel has a schema");
        out.channels
            .insert(ch.topic.clone(), (schema.name.clone(), schema.encoding.clone(), ch.message_encoding.clone()));
    }
    for index in &summary.attachment_indexes {
        let a = mcap::read::attachment(bytes, index).expect("attachment");
        out.attachments.insert(a.name.clone(), a.data.to_vec());
    }
    for index in &summary.metadata_indexes {
        let m = mcap::read::metadata(bytes, index).expect("metadata");
        out.metadata.insert(m.name.clone(), m.metadata.clone());
    }
    for message in mcap::MessageStream::new(bytes).expect("stream") {
        let message = message.expect("message readable");
        let topic = message.channel.topic.clone();
        let known = Topic::ALL.into_iter().find(|t| t.name() == topic).expect("a channel of ours");
        let value = decode(known, &message.data).unwrap();
        out.messages.entry(topic).or_default().push((message.log_time, value));
    }
    out
}

/// The small test spacecraft's `[spacecraft]` table header, mass (100 kg) and inertia
/// (diag 10, 12, 8 kg·m²): a string literal for `concat!`, its other keys may follow.
#[allow(unused_macros)] // each test crate uses a part of this module
macro_rules! small_spacecraft {
    () => {
        r#"[spacecraft]
mass_kg = 100.0
inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 8.0]]
"#
    };
}
#[allow(unused_imports)]
pub(crate) use small_spacecraft;

/// The small test spacecraft's three orthogonal reaction wheels (0.01 kg·m², 0.05 N·m,
/// 6000 rpm), as `[[spacecraft.wheels]]` tables: a string literal for `concat!`.
#[allow(unused_macros)] // each test crate uses a part of this module
macro_rules! three_wheels {
    () => {
        r#"[[spacecraft.wheels]]
axis = [1.0, 0.0, 0.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.05
max_speed_rpm = 6000.0
[[spacecraft.wheels]]
axis = [0.0, 1.0, 0.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.05
max_speed_rpm = 6000.0
[[spacecraft.wheels]]
axis = [0.0, 0.0, 1.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.05
max_speed_rpm = 6000.0
"#
    };
}
#[allow(unused_imports)]
pub(crate) use three_wheels;
