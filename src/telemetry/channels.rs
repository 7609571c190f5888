//! What the closed loop puts on each channel: each group's messages filled into a
//! [`Frame`] from the [`Harness`] (truth from the plant, the frame the flight software
//! read, what it estimated and commanded, what the plant applied) and the messages of
//! each run event. Buffers are overwritten in place, so filling allocates nothing once
//! a frame has been used.

use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_fsw::laws::{LawChoice, LawStatus};
use aocs_fsw::modes::{ModeProfile, SubState};
use foxglove::messages::log::Level;
use foxglove::messages::{Quaternion as FoxQuaternion, Timestamp, Vector3 as FoxVector3};

use super::frame::Frame;
use super::messages::{AttitudeError, Event, FrameTransform, Group, LogLine, Mode};
use super::scene;
use crate::closed_loop::flows::Flows;
use crate::closed_loop::{Harness, RunEvent};
use crate::resolve::units::to_rpm;

/// Replaces the contents of `v` by `values` (keeping its capacity).
fn set(v: &mut Vec<f64>, values: impl IntoIterator<Item = f64>) {
    v.clear();
    v.extend(values);
}

/// Replaces the contents of `s` by `text` (keeping its capacity).
fn set_text(s: &mut String, text: &str) {
    s.clear();
    s.push_str(text);
}

/// Roll, pitch, yaw (3-2-1) of `q` \[deg\].
pub fn euler_321_deg(q: &Quaternion) -> [f64; 3] {
    let e = EulerAngles::from_dcm(&q.dcm(), EulerSequence::S321);
    [e.roll.to_degrees(), e.pitch.to_degrees(), e.yaw.to_degrees()]
}

/// A `foxglove.Time` for simulation time `t` \[s\] (whole nanoseconds, as the log time).
pub fn timestamp(t: f64) -> Timestamp {
    let ns = super::writer::log_time_ns(t);
    #[allow(clippy::cast_possible_truncation)]
    Timestamp::new((ns / 1_000_000_000) as u32, (ns % 1_000_000_000) as u32)
}

/// `attitude` against `target`: the error quaternion, `2 q_vec` and its angle.
fn attitude_error(m: &mut AttitudeError, attitude: &Quaternion, target: &Quaternion) {
    let e = attitude.error_to(target);
    set(&mut m.target_q, target.q);
    set(&mut m.q_error, e.q);
    set(&mut m.error_deg, (e.vector() * 2.0).iter().map(|x| x.to_degrees()));
    m.angle_deg = (2.0 * e.q[3].clamp(-1.0, 1.0).acos()).to_degrees();
}

fn truth(h: &Harness, f: &mut Frame) {
    let q = h.true_attitude();
    let plant = h.plant();
    set(&mut f.truth_attitude.q, q.q);
    set(&mut f.truth_attitude.rate_rad_s, plant.body_rate().iter().copied());
    set(&mut f.truth_attitude.euler_deg, euler_321_deg(&q));
    attitude_error(&mut f.truth_error, &q, &h.last_output().telemetry.target);
    let orbit = plant.orbit();
    set(&mut f.orbit.position_m, orbit.position.iter().copied());
    set(&mut f.orbit.velocity_m_s, orbit.velocity.iter().copied());
    set(&mut f.flex.displacement_m, plant.modal_displacements().iter().copied());
    set(&mut f.flex.velocity_m_s, plant.modal_velocities().iter().copied());
    body_in_inertial(&mut f.tf, f.time, &q);
    let sun = h.frame().navigation.value.sun_direction;
    scene::update(&mut f.scene, timestamp(f.time), &sun, &(-orbit.position));
}

/// `/tf`: the body frame in the inertial frame for the book's quaternion `q` (body from
/// inertial, scalar last). Foxglove's rotation is active, child (body) to parent
/// (inertial): the rotation matrix `A(q)ᵀ`, which is the Hamilton quaternion with the
/// same four components (see [`aocs_fsw::attitude`], "Relation to nalgebra").
pub fn body_in_inertial(tf: &mut FrameTransform, t: f64, q: &Quaternion) {
    let [x, y, z, w] = q.q;
    tf.timestamp = Some(timestamp(t));
    set_text(&mut tf.parent_frame_id, scene::INERTIAL);
    set_text(&mut tf.child_frame_id, scene::BODY);
    tf.translation = Some(FoxVector3 { x: 0.0, y: 0.0, z: 0.0 });
    tf.rotation = Some(FoxQuaternion { x, y, z, w });
}

fn sensors(h: &Harness, f: &mut Frame) {
    let s = h.frame();
    f.gyro.valid = s.gyro.valid;
    set(&mut f.gyro.rate_rad_s, s.gyro.value.iter().copied());
    f.star_tracker.valid = s.star_tracker.valid;
    set(&mut f.star_tracker.q, s.star_tracker.value.q);
    let sun = if s.sun.valid { &s.sun } else { &s.coarse_sun };
    f.sun.valid = sun.valid;
    set(&mut f.sun.direction, sun.value.iter().copied());
    f.earth.valid = s.earth.valid;
    f.earth.roll_rad = s.earth.value.roll;
    f.earth.pitch_rad = s.earth.value.pitch;
    f.magnetometer.valid = s.magnetometer.valid;
    set(&mut f.magnetometer.field_t, s.magnetometer.value.iter().copied());
}

fn estimate(h: &Harness, f: &mut Frame) {
    let tm = &h.last_output().telemetry;
    let e = &mut f.estimate;
    e.valid = tm.estimator_initialised;
    set(&mut e.q, tm.attitude.q);
    set(&mut e.rate_rad_s, tm.rate.iter().copied());
    set(&mut e.gyro_bias_rad_s, tm.gyro_bias.iter().copied());
    set(&mut e.attitude_sigma_rad, tm.attitude_sigma.iter().copied());
    set(&mut e.gyro_bias_sigma_rad_s, tm.gyro_bias_sigma.iter().copied());
    attitude_error(&mut f.fsw_error, &tm.attitude, &tm.target);
    let mode = h.fsw().mode();
    set_text(&mut f.mode.mode, mode.name());
    f.mode.mode_id = i64::from(mode as u8);
    profile(&mut f.mode, &tm.profile, tm.sub_state);
}

/// The methods the mode flies and its sub-state, by their scenario names.
fn profile(m: &mut Mode, p: &ModeProfile, sub_state: SubState) {
    set_text(&mut m.law, p.law.name());
    let sequence = if let LawChoice::EulerAngle(s) = p.law { s.name() } else { "" };
    set_text(&mut m.euler_sequence, sequence);
    set_text(&mut m.estimator, p.source.name());
    set_text(&mut m.actuation, p.actuation.name());
    set_text(&mut m.sub_state, sub_state.name());
    set_text(&mut m.thrusters, p.thrusters.name());
}

const fn status_name(s: LawStatus) -> &'static str {
    match s {
        LawStatus::Nominal => "nominal",
        LawStatus::Saturated => "saturated",
        LawStatus::HeldNonFinite => "held_non_finite",
    }
}

fn commands(h: &Harness, f: &mut Frame) {
    let tm = &h.last_output().telemetry;
    let (l, law) = (&mut f.law, &tm.law);
    set(&mut l.error_rad, law.error.iter().copied());
    set(&mut l.relative_rate_rad_s, law.relative_rate.iter().copied());
    set(&mut l.proportional_nm, law.proportional.iter().copied());
    set(&mut l.derivative_nm, law.derivative.iter().copied());
    set(&mut l.rate_feed_forward_nm, law.rate_feed_forward.iter().copied());
    set(&mut l.acceleration_feed_forward_nm, law.acceleration_feed_forward.iter().copied());
    set(&mut l.unsaturated_nm, law.unsaturated.iter().copied());
    l.scale = law.scale;
    set(&mut l.torque_nm, law.torque.iter().copied());
    set_text(&mut l.status, status_name(law.status));
    set(&mut l.torque_command_nm, tm.torque_command.iter().copied());
    l.wheels_saturated = tm.wheels_saturated;
    let c = &h.last_output().commands;
    let hw = h.hardware();
    set(&mut f.commands.wheel_torque_nm, c.wheel_torque.iter().take(hw.wheel_inertia.len()).copied());
    set(&mut f.commands.thruster_on_time_s, c.thruster_on_time.iter().take(hw.thrusters.len()).copied());
    set(&mut f.commands.dipole_am2, c.dipole.iter().copied());
    set_text(&mut f.commands.thruster_branch, c.thruster_branch.name());
    f.commands.engine_on = c.engine_on;
}

fn wheels(h: &Harness, f: &mut Frame) {
    let plant = h.plant();
    let speeds = plant.wheel_speeds();
    set(&mut f.wheels.speed_rad_s, speeds.iter().copied());
    set(&mut f.wheels.speed_rpm, speeds.iter().map(|w| to_rpm(*w)));
    set(&mut f.wheels.momentum_nms, plant.body().axial_momenta());
}

/// Fills the groups due in `f` (at `f.time`) from the state of `h` at the start of its
/// step, after the step's FSW cycle: everything but what the plant applies over the step.
pub fn sample(h: &Harness, f: &mut Frame) {
    let fills: [fn(&Harness, &mut Frame); 5] = [truth, sensors, estimate, commands, wheels];
    for (group, fill) in Group::ALL.into_iter().zip(fills) {
        if f.is_due(group) {
            fill(h, f);
        }
    }
}

/// Fills `/actuators/applied` (when the commands group is due) from the step `h` has just
/// taken and the sums `interval` of the steps before it since the last message.
pub fn applied(h: &Harness, interval: &Flows, f: &mut Frame) {
    if !f.is_due(Group::Commands) {
        return;
    }
    let plant = h.plant();
    let a = &mut f.applied;
    set(&mut a.wheel_torque_nm, plant.wheel_torques().iter().map(|w| w.axial));
    a.wheel_saturated.clear();
    a.wheel_saturated.extend(plant.wheel_torques().iter().map(|w| w.saturated));
    set(&mut a.thruster_on_time_s, plant.thruster_pulses().iter().map(|p| p.on_time));
    set(&mut a.dipole_am2, plant.dipole().iter().copied());
    a.engine_on = plant.engine_burn().burn_time > 0.0;
    a.interval_s = interval.duration;
    set(&mut a.thruster_on_time_sum_s, interval.thruster_on_time.iter().copied());
    set(&mut a.wheel_impulse_sum_nms, interval.wheel_impulse.iter().copied());
    set(&mut a.dipole_time_sum_am2s, interval.dipole_time);
    a.propellant_sum_kg = interval.total_propellant();
    a.engine_burn_sum_s = interval.engine_burn;
}

/// Adds `event` to the frame's events: its `/fsw/events` message and the same as a
/// `foxglove.Log` line.
pub fn event(event: &RunEvent, f: &mut Frame) {
    let (kind, severity, name, reason) = (event.kind(), event.severity(), event.name(), event.reason());
    let level = match severity {
        "error" => Level::Error,
        "warning" => Level::Warning,
        _ => Level::Info,
    };
    let line = LogLine {
        timestamp: Some(timestamp(event.time)),
        level: level as i32,
        message: format!("{name}: {reason}"),
        name: kind.to_owned(),
        file: String::new(),
        line: 0,
    };
    let message = Event { kind: kind.to_owned(), severity: severity.to_owned(), name, reason };
    f.events.push((event.time, message, line));
}
