//! The MCAP writer, read back with the mcap crate's reader.

mod runner_support;

use std::cell::RefCell;
use std::io::Cursor;
use std::rc::Rc;

use aocs::fsw::Vector3;
use aocs::fsw::attitude::Quaternion;
use aocs::telemetry::channels::body_in_inertial;
use aocs::telemetry::messages::{self, *};
use aocs::telemetry::{McapLog, RunInfo, Topic};
use runner_support::{decode, read_mcap};

const SCENARIO: &str = "schema_version = 1\nname = \"t\"\n";

fn info() -> RunInfo<'static> {
    RunInfo { scenario_name: "t", scenario_file: "configs/t.toml", scenario_text: SCENARIO, seed: 42, ci: false }
}

/// One message on every channel at `t` \[s\] (an event every tenth sample).
fn log_all<W: std::io::Write>(log: &mut McapLog<W>, i: usize) {
    let t = i as f64 * 0.1;
    let q = vec![0.0, 0.0, (t / 2.0).sin(), (t / 2.0).cos()];
    let three = |x: f64| vec![x, 0.0, -x];
    log.log(TRUTH_ATTITUDE, t, &TruthAttitude { q: q.clone(), rate_rad_s: three(1.0), euler_deg: three(t) }).unwrap();
    let error = AttitudeError { target_q: q.clone(), q_error: vec![0.0, 0.0, 0.0, 1.0], ..AttitudeError::default() };
    log.log(TRUTH_ATTITUDE_ERROR, t, &error).unwrap();
    log.log(TRUTH_ORBIT, t, &TruthOrbit { position_m: three(7e6), velocity_m_s: three(7.5e3) }).unwrap();
    log.log(TRUTH_FLEX, t, &Flex { displacement_m: vec![1e-3 * t], velocity_m_s: vec![1e-3] }).unwrap();
    log.log(TF, t, &FrameTransform::default()).unwrap();
    log.log(SCENE, t, &SceneUpdate::default()).unwrap();
    log.log(SENSOR_GYRO, t, &Gyro { valid: true, rate_rad_s: three(1e-3) }).unwrap();
    log.log(SENSOR_STAR_TRACKER, t, &StarTracker { valid: i.is_multiple_of(2), q }).unwrap();
    log.log(SENSOR_SUN, t, &SunSensor { valid: true, direction: three(0.5) }).unwrap();
    log.log(SENSOR_EARTH, t, &EarthSensor { valid: true, roll_rad: 0.0, pitch_rad: 0.01 }).unwrap();
    log.log(SENSOR_MAGNETOMETER, t, &Magnetometer { valid: true, field_t: three(2e-5) }).unwrap();
    log.log(FSW_ESTIMATE, t, &Estimate::default()).unwrap();
    log.log(FSW_ATTITUDE_ERROR, t, &error).unwrap();
    log.log(FSW_MODE, t, &Mode { mode: "normal".into(), mode_id: 3, ..Mode::default() }).unwrap();
    log.log(FSW_LAW, t, &Law { status: "nominal".into(), ..Law::default() }).unwrap();
    log.log(FSW_COMMANDS, t, &Commands { wheel_torque_nm: vec![0.01; 4], ..Commands::default() }).unwrap();
    log.log(ACTUATORS_APPLIED, t, &Applied { interval_s: 0.1, ..Applied::default() }).unwrap();
    log.log(WHEELS, t, &wheels(t)).unwrap();
    if i.is_multiple_of(10) {
        let event =
            Event { kind: "telecommand".into(), severity: "info".into(), name: "slew".into(), reason: "x".into() };
        log.log(FSW_EVENTS, t, &event).unwrap();
        log.log(LOG, t, &LogLine { message: "slew: x".into(), ..LogLine::default() }).unwrap();
    }
}

/// Logs `n` samples on every channel at 10 Hz.
fn write_log(n: usize) -> Vec<u8> {
    let mut log = McapLog::create(Cursor::new(Vec::new()), &info()).unwrap();
    for i in 0..n {
        log_all(&mut log, i);
    }
    log.into_inner().unwrap().into_inner()
}

fn wheels(t: f64) -> Wheels {
    Wheels { speed_rad_s: vec![t; 4], speed_rpm: vec![t; 4], momentum_nms: vec![t; 4] }
}

#[test]
fn every_channel_has_its_protobuf_schema_and_every_message_decodes() {
    let c = read_mcap(&write_log(50));
    assert_eq!(c.channels.len(), Topic::ALL.len());
    for topic in Topic::ALL {
        let (schema, schema_encoding, encoding) = &c.channels[topic.name()];
        assert_eq!(schema, &topic.schema().name);
        assert_eq!((schema_encoding.as_str(), encoding.as_str()), ("protobuf", "protobuf"));
    }
    assert_eq!(c.channels["/tf"].0, "foxglove.FrameTransform");
    assert_eq!(c.channels["/scene"].0, "foxglove.SceneUpdate");
    assert_eq!(c.channels["/log"].0, "foxglove.Log");
    assert_eq!(c.channels["/truth/attitude_error"].0, "aocs.AttitudeError");
    assert_eq!(c.channels["/fsw/attitude_error"].0, "aocs.AttitudeError");
    assert_eq!(c.messages["/sensors/star_tracker"][1].1["valid"], false);
}

#[test]
fn message_counts_and_log_times_follow_the_logging() {
    let c = read_mcap(&write_log(50));
    for topic in Topic::ALL {
        let expected = if topic.group().is_none() { 5 } else { 50 };
        assert_eq!(c.messages[topic.name()].len(), expected, "{}", topic.name());
    }
    let sampled = Topic::ALL.iter().filter(|t| t.group().is_some()).count() as u64;
    assert_eq!(c.stats_message_count, sampled * 50 + 2 * 5);
    let times: Vec<u64> = c.messages["/truth/attitude"].iter().map(|(t, _)| *t).collect();
    assert_eq!(times[1], 100_000_000);
    assert_eq!(times[49], 4_900_000_000);
}

#[test]
fn large_logs_are_chunked_with_a_chunk_index_each() {
    let c = read_mcap(&write_log(12_000));
    assert!(c.chunk_count >= 2, "{} chunks", c.chunk_count);
    assert_eq!(c.messages["/wheels"].len(), 12_000);
}

#[test]
fn every_message_is_listed_in_the_chunk_and_message_indexes() {
    let bytes = write_log(12_000);
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let mut found = 0;
    for chunk in &summary.chunk_indexes {
        let indexes = summary.read_message_indexes(&bytes, chunk).unwrap();
        let listed = chunk.message_index_offsets.len();
        assert_eq!(indexes.len(), listed, "one message index per channel of the chunk");
        for (channel, entries) in &indexes {
            // The first and the last (each seek decompresses the chunk).
            for entry in entries.iter().take(1).chain(entries.last()) {
                let message = summary.seek_message(&bytes, chunk, entry).unwrap();
                assert_eq!((message.channel.id, message.log_time), (channel.id, entry.log_time));
            }
            found += entries.len();
        }
    }
    assert_eq!(found, read_mcap(&bytes).messages.values().map(Vec::len).sum::<usize>());
}

/// The CRC (little-endian `uint32`) stored at `at` in `bytes`.
fn crc_at(bytes: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap())
}

#[test]
fn data_and_summary_crcs_match() {
    let bytes = write_log(3_000);
    let footer = bytes.len() - 8 - 29;
    let summary_start = u64::from_le_bytes(bytes[footer + 9..footer + 17].try_into().unwrap()) as usize;
    let data_end = summary_start - 13;
    assert_eq!(bytes[data_end], 0x0F, "data end record before the summary");
    assert_eq!(crc_at(&bytes, data_end + 9), crc32fast::hash(&bytes[..data_end]));
    assert_eq!(crc_at(&bytes, footer + 25), crc32fast::hash(&bytes[summary_start..footer + 25]));
}

#[test]
fn scenario_is_attached_and_seed_and_version_are_metadata() {
    let c = read_mcap(&write_log(1));
    assert_eq!(c.attachments["configs/t.toml"], SCENARIO.as_bytes());
    let meta = &c.metadata["aocs_run"];
    assert_eq!(meta["seed"], "42");
    assert_eq!(meta["build_version"], env!("CARGO_PKG_VERSION"));
}

#[test]
fn same_input_gives_identical_bytes() {
    assert_eq!(write_log(200), write_log(200));
}

#[test]
fn frame_transform_rotation_maps_body_to_inertial() {
    // 30 deg about a skew axis; Foxglove's rotation must be A(q)^T (body -> inertial).
    let q = Quaternion::from_axis_angle(&Vector3::new(1.0, 2.0, 2.0).normalize(), 30f64.to_radians());
    let mut tf = FrameTransform::default();
    body_in_inertial(&mut tf, 12.5, &q);
    let r = tf.rotation.unwrap();
    let hamilton = nalgebra::UnitQuaternion::new_normalize(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z));
    let a_t = q.dcm().0.transpose();
    assert!((hamilton.to_rotation_matrix().matrix() - a_t).abs().max() < 1e-12);
    let stamp = tf.timestamp.unwrap();
    assert_eq!((stamp.sec(), stamp.nsec()), (12, 500_000_000));
    assert_eq!((tf.parent_frame_id.as_str(), tf.child_frame_id.as_str()), ("inertial", "body"));
}

#[test]
fn decoding_rejects_a_payload_its_schema_does_not_describe() {
    // A Law read as a TruthAttitude: protobuf skips its fields 8 and 12, which the
    // TruthAttitude schema lacks, so the round trip loses them and the check fails.
    let law = prost::Message::encode_to_vec(&Law { wheels_saturated: true, scale: 0.5, ..Law::default() });
    assert!(decode(Topic::TruthAttitude, &law).is_err());
    let attitude = prost::Message::encode_to_vec(&TruthAttitude { q: vec![0.0, 0.0, 0.0, 1.0], ..Default::default() });
    assert!(decode(Topic::TruthAttitude, &attitude).is_ok());
}

/// A stream that accepts `limit` bytes and then fails every write, as a full disk does;
/// the bytes it accepted stay readable through the shared buffer.
struct FailingStream {
    inner: Rc<RefCell<Vec<u8>>>,
    limit: usize,
}

impl std::io::Write for FailingStream {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let mut inner = self.inner.borrow_mut();
        if inner.len() + buf.len() > self.limit {
            return Err(std::io::Error::other("disk full (test)"));
        }
        inner.extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[test]
fn stream_error_leaves_every_complete_chunk_readable() {
    let shared = Rc::new(RefCell::new(Vec::new()));
    let mut log = McapLog::create(FailingStream { inner: Rc::clone(&shared), limit: 3_000_000 }, &info()).unwrap();
    let mut written = 0u64;
    let error = loop {
        match log.log(messages::WHEELS, written as f64 * 0.01, &wheels(written as f64 * 0.01)) {
            Ok(()) => written += 1,
            Err(e) => break e,
        }
    };
    assert!(error.to_string().contains("disk full"), "{error}");
    drop(log);
    let bytes = shared.borrow().clone();
    let mut read = 0u64;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let Ok(m) = m else { break };
        assert_eq!(u64::from(m.sequence), read);
        decode(Topic::Wheels, &m.data).unwrap();
        read += 1;
    }
    // Every message of the complete chunks (at least two 1 MiB chunks) is readable;
    // only the chunk being written when the stream failed is lost.
    assert!(read > 0 && read <= written, "read {read} of {written}");
    let record = 31 + prost::Message::encoded_len(&wheels(1.0)) as u64;
    let per_chunk = aocs::telemetry::writer::CHUNK_SIZE as u64 / record;
    assert!(written - read <= 2 * per_chunk, "lost {} messages, a chunk holds about {per_chunk}", written - read);
}
