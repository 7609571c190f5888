//! The MCAP writer, read back with the mcap crate's reader.

mod runner_support;

use std::cell::RefCell;
use std::io::Cursor;
use std::rc::Rc;

use aocs::fsw::Vector3;
use aocs::fsw::attitude::Quaternion;
use aocs::telemetry::messages::*;
use aocs::telemetry::writer::log_time_ns;
use aocs::telemetry::{McapLog, RunInfo, Topic};
use runner_support::{read_mcap, validate};

const SCENARIO: &str = "schema_version = 1\nname = \"t\"\n";

fn info() -> RunInfo<'static> {
    RunInfo { scenario_name: "t", scenario_file: "configs/t.toml", scenario_text: SCENARIO, seed: 42, ci: false }
}

/// Logs `n` samples on every channel at 10 Hz.
fn write_log(n: usize) -> Vec<u8> {
    let mut log = McapLog::create(Cursor::new(Vec::new()), &info()).unwrap();
    for i in 0..n {
        let t = i as f64 * 0.1;
        let q = [0.0, 0.0, (t / 2.0).sin(), (t / 2.0).cos()];
        log.log(t, &TruthAttitude { q, rate_rad_s: [0.0, 0.0, 1.0], euler_deg: [0.0, 0.0, t.to_degrees()] }).unwrap();
        log.log(t, &TruthOrbit { position_m: [7e6, 0.0, 0.0], velocity_m_s: [0.0, 7.5e3, 0.0] }).unwrap();
        log.log(t, &Gyro { valid: true, rate_rad_s: [0.0; 3] }).unwrap();
        log.log(t, &StarTracker { valid: i % 2 == 0, q }).unwrap();
        log.log(t, &SunSensor { valid: true, direction: [1.0, 0.0, 0.0] }).unwrap();
        log.log(t, &EarthSensor { valid: true, roll_rad: 0.0, pitch_rad: 0.01 }).unwrap();
        log.log(t, &Magnetometer { valid: true, field_t: [2e-5, 0.0, 0.0] }).unwrap();
        log.log(t, &Estimate { q, rate_rad_s: [0.0; 3], valid: true }).unwrap();
        log.log(t, &AttitudeError { roll_deg: 0.1, pitch_deg: -0.2, yaw_deg: 0.3, q_error: [0.0, 0.0, 0.0, 1.0] })
            .unwrap();
        log.log(
            t,
            &Commands {
                wheel_torque_nm: vec![0.01; 4],
                thruster_on_time_s: vec![],
                dipole_am2: vec![1.0; 3],
                thruster_branch: "primary".to_owned(),
            },
        )
        .unwrap();
        log.log(
            t,
            &Wheels {
                speed_rad_s: vec![1.0; 4],
                speed_rpm: vec![9.5; 4],
                momentum_nms: vec![0.1; 4],
                torque_nm: vec![0.0; 4],
            },
        )
        .unwrap();
        log.log(t, &Mode { mode: "normal".into(), mode_id: 3 }).unwrap();
        log.log(t, &FrameTransform::body_in_inertial(log_time_ns(t), q)).unwrap();
        if i % 10 == 0 {
            log.log(
                t,
                &Event {
                    kind: "telecommand".into(),
                    severity: "info".into(),
                    name: "slew".into(),
                    reason: "timeline".into(),
                },
            )
            .unwrap();
        }
    }
    log.into_inner().unwrap().into_inner()
}

#[test]
fn every_channel_has_its_json_schema_and_every_message_validates() {
    let c = read_mcap(&write_log(50));
    assert_eq!(c.channels.len(), Topic::ALL.len());
    for topic in Topic::ALL {
        let (schema, schema_encoding, encoding) = &c.channels[topic.name()];
        assert_eq!(schema, topic.schema_name());
        assert_eq!(schema_encoding, "jsonschema");
        assert_eq!(encoding, "json");
    }
    assert_eq!(c.channels["/tf"].0, "foxglove.FrameTransform");
}

#[test]
fn message_counts_and_log_times_follow_the_logging() {
    let c = read_mcap(&write_log(50));
    for topic in Topic::ALL {
        let expected = if topic == Topic::FswEvents { 5 } else { 50 };
        assert_eq!(c.messages[topic.name()].len(), expected, "{}", topic.name());
    }
    assert_eq!(c.stats_message_count, 13 * 50 + 5);
    let times: Vec<u64> = c.messages["/truth/attitude"].iter().map(|(t, _)| *t).collect();
    assert_eq!(times[1], 100_000_000);
    assert_eq!(times[49], 4_900_000_000);
}

#[test]
fn large_logs_are_chunked_with_a_chunk_index_each() {
    let c = read_mcap(&write_log(3000));
    assert!(c.chunk_count >= 2, "{} chunks", c.chunk_count);
    assert_eq!(c.messages["/wheels"].len(), 3000);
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
    let tf = FrameTransform::body_in_inertial(0, q.q);
    let r = tf.rotation;
    let hamilton = nalgebra::UnitQuaternion::new_normalize(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z));
    let a_t = q.dcm().0.transpose();
    assert!((hamilton.to_rotation_matrix().matrix() - a_t).abs().max() < 1e-12);
    let json = serde_json::to_value(&tf).unwrap();
    validate(&Topic::Tf.schema(), &json, "/tf").unwrap();
}

#[test]
fn validator_rejects_a_payload_that_breaks_the_schema() {
    let bad = serde_json::json!({"q": [0.0, 0.0, 1.0], "rate_rad_s": [0.0, 0.0, 0.0], "euler_deg": [0.0, 0.0, 0.0]});
    assert!(validate(&Topic::TruthAttitude.schema(), &bad, "x").is_err());
}

/// A stream that accepts `limit` bytes and then fails every write, as a full disk does;
/// the bytes it accepted stay readable through the shared buffer.
struct FailingStream {
    inner: Rc<RefCell<Cursor<Vec<u8>>>>,
    limit: usize,
}

impl std::io::Write for FailingStream {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let mut inner = self.inner.borrow_mut();
        if inner.position() as usize + buf.len() > self.limit {
            return Err(std::io::Error::other("disk full (test)"));
        }
        inner.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl std::io::Seek for FailingStream {
    fn seek(&mut self, pos: std::io::SeekFrom) -> std::io::Result<u64> {
        self.inner.borrow_mut().seek(pos)
    }
}

fn wheels(t: f64) -> Wheels {
    Wheels { speed_rad_s: vec![t; 4], speed_rpm: vec![t; 4], momentum_nms: vec![t; 4], torque_nm: vec![t; 4] }
}

#[test]
fn stream_error_leaves_every_complete_chunk_readable() {
    let shared = Rc::new(RefCell::new(Cursor::new(Vec::new())));
    let mut log = McapLog::create(FailingStream { inner: Rc::clone(&shared), limit: 600_000 }, &info()).unwrap();
    let mut written = 0u64;
    let error = loop {
        match log.log(written as f64 * 0.01, &wheels(written as f64 * 0.01)) {
            Ok(()) => written += 1,
            Err(e) => break e,
        }
    };
    assert!(error.to_string().contains("disk full"), "{error}");
    drop(log);
    let bytes = shared.borrow().get_ref().clone();
    let mut read = 0u64;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let Ok(m) = m else { break };
        assert_eq!(u64::from(m.sequence), read);
        let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
        validate(&Topic::Wheels.schema(), &v, "/wheels").unwrap();
        read += 1;
    }
    // Every message of the complete chunks (at least one 256 KiB chunk) is readable;
    // only the chunk being written when the stream failed is lost.
    assert!(read > 0 && read <= written, "read {read} of {written}");
    let per_chunk = aocs::telemetry::writer::CHUNK_SIZE / serde_json::to_vec(&wheels(1.0)).unwrap().len() as u64;
    assert!(written - read <= 2 * per_chunk, "lost {} messages, a chunk holds about {per_chunk}", written - read);
}
