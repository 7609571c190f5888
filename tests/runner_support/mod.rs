//! Shared test helpers: read an MCAP file back and validate JSON against JSON Schema.
#![allow(dead_code)]

use std::collections::BTreeMap;

use serde_json::Value;

/// A minimal JSON Schema validator for the subset the telemetry schemas use: `type`,
/// `properties`, `required`, `additionalProperties: false`, `items`, `minItems`,
/// `maxItems`, `minimum`, `maximum`.
pub fn validate(schema: &Value, value: &Value, at: &str) -> Result<(), String> {
    let fail = |what: &str| Err(format!("{at}: {what}: {value}"));
    if let Some(t) = schema.get("type").and_then(Value::as_str) {
        let ok = match t {
            "object" => value.is_object(),
            "array" => value.is_array(),
            "number" => value.is_number(),
            "integer" => value.is_i64() || value.is_u64(),
            "string" => value.is_string(),
            "boolean" => value.is_boolean(),
            _ => false,
        };
        if !ok {
            return fail(&format!("not of type {t}"));
        }
    }
    if let (Some(min), Some(v)) = (schema.get("minimum").and_then(Value::as_f64), value.as_f64())
        && v < min
    {
        return fail("below minimum");
    }
    if let (Some(max), Some(v)) = (schema.get("maximum").and_then(Value::as_f64), value.as_f64())
        && v > max
    {
        return fail("above maximum");
    }
    if let Some(obj) = value.as_object() {
        let props = schema.get("properties").and_then(Value::as_object);
        for req in schema.get("required").and_then(Value::as_array).into_iter().flatten() {
            if !obj.contains_key(req.as_str().unwrap_or("")) {
                return fail(&format!("missing required {req}"));
            }
        }
        for (k, v) in obj {
            match props.and_then(|p| p.get(k)) {
                Some(s) => validate(s, v, &format!("{at}.{k}"))?,
                None if schema.get("additionalProperties") == Some(&Value::Bool(false)) => {
                    return fail(&format!("unexpected property {k}"));
                }
                None => {}
            }
        }
    }
    if let Some(arr) = value.as_array() {
        if let Some(n) = schema.get("minItems").and_then(Value::as_u64)
            && (arr.len() as u64) < n
        {
            return fail("too few items");
        }
        if let Some(n) = schema.get("maxItems").and_then(Value::as_u64)
            && (arr.len() as u64) > n
        {
            return fail("too many items");
        }
        if let Some(items) = schema.get("items") {
            for (i, v) in arr.iter().enumerate() {
                validate(items, v, &format!("{at}[{i}]"))?;
            }
        }
    }
    Ok(())
}

/// What a test wants to know about an MCAP file.
#[derive(Debug, Default)]
pub struct McapContents {
    /// Topic -> (schema name, schema encoding, message encoding).
    pub channels: BTreeMap<String, (String, String, String)>,
    /// Topic -> messages as (log time [ns], JSON payload).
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
/// message, each validated against its channel's JSON Schema.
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
    let mut schemas: BTreeMap<String, Value> = BTreeMap::new();
    for message in mcap::MessageStream::new(bytes).expect("stream") {
        let message = message.expect("message readable");
        let topic = message.channel.topic.clone();
        let schema = schemas.entry(topic.clone()).or_insert_with(|| {
            serde_json::from_slice(&message.channel.schema.as_ref().unwrap().data).expect("schema is JSON")
        });
        let value: Value = serde_json::from_slice(&message.data).expect("payload is JSON");
        validate(schema, &value, &topic).unwrap();
        out.messages.entry(topic).or_default().push((message.log_time, value));
    }
    out
}
