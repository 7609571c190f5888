//! One log sample of every channel: truth from the plant, the frame the flight software
//! read, and what it estimated and commanded.

use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_plant::dynamics::to_scalar_last;

use super::ClosedLoop;
use crate::run::{Outputs, RunError};
use crate::scenario::si::to_rpm;
use crate::telemetry::messages::{
    AttitudeError, Commands, EarthSensor, Estimate, FrameTransform, Gyro, Magnetometer, Mode, StarTracker, SunSensor,
    TruthAttitude, TruthOrbit, Wheels,
};
use crate::telemetry::writer::log_time_ns;

fn a3(v: &nalgebra::Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn euler_321_deg(q: &Quaternion) -> [f64; 3] {
    let e = EulerAngles::from_dcm(&q.dcm(), EulerSequence::S321);
    [e.roll.to_degrees(), e.pitch.to_degrees(), e.yaw.to_degrees()]
}

fn log_truth(sim: &ClosedLoop, t: f64, out: &mut Outputs<'_>) -> Result<(), RunError> {
    let q = Quaternion { q: to_scalar_last(&sim.plant.attitude()) };
    let truth = TruthAttitude { q: q.q, rate_rad_s: a3(&sim.plant.body_rate()), euler_deg: euler_321_deg(&q) };
    out.log.log(t, &truth)?;
    out.log.log(t, &FrameTransform::body_in_inertial(log_time_ns(t), q.q))?;
    let orbit = sim.plant.orbit();
    out.log.log(t, &TruthOrbit { position_m: a3(&orbit.position), velocity_m_s: a3(&orbit.velocity) })?;
    Ok(())
}

fn log_sensors(sim: &ClosedLoop, t: f64, out: &mut Outputs<'_>) -> Result<(), RunError> {
    let f = &sim.frame;
    out.log.log(t, &Gyro { valid: f.gyro.valid, rate_rad_s: a3(&f.gyro.value) })?;
    out.log.log(t, &StarTracker { valid: f.star_tracker.valid, q: f.star_tracker.value.q })?;
    let sun = if f.sun.valid { &f.sun } else { &f.coarse_sun };
    out.log.log(t, &SunSensor { valid: sun.valid, direction: a3(&sun.value) })?;
    out.log
        .log(t, &EarthSensor { valid: f.earth.valid, roll_rad: f.earth.value.roll, pitch_rad: f.earth.value.pitch })?;
    out.log.log(t, &Magnetometer { valid: f.magnetometer.valid, field_t: a3(&f.magnetometer.value) })?;
    Ok(())
}

fn log_fsw(sim: &ClosedLoop, t: f64, out: &mut Outputs<'_>) -> Result<(), RunError> {
    let tm = &sim.last.telemetry;
    out.log.log(t, &Estimate { q: tm.attitude.q, rate_rad_s: a3(&tm.rate), valid: tm.estimator_initialised })?;
    let e = sim.truth_error();
    out.log.log(
        t,
        &AttitudeError {
            roll_deg: e.x.to_degrees(),
            pitch_deg: e.y.to_degrees(),
            yaw_deg: e.z.to_degrees(),
            q_error: tm.error_quaternion.q,
        },
    )?;
    let c = &sim.last.commands;
    out.log.log(
        t,
        &Commands {
            wheel_torque_nm: sim.inputs.wheel_torques.clone(),
            thruster_on_time_s: c.thruster_on_time.iter().take(sim.thrusters.len()).copied().collect(),
            dipole_am2: a3(&c.dipole).to_vec(),
            thruster_branch: c.thruster_branch.name().to_owned(),
        },
    )?;
    let mode = sim.fsw.mode();
    out.log.log(t, &Mode { mode: mode.name().to_owned(), mode_id: i64::from(mode as u8) })?;
    Ok(())
}

fn log_wheels(sim: &ClosedLoop, t: f64, out: &mut Outputs<'_>) -> Result<(), RunError> {
    let speeds = sim.plant.wheel_speeds();
    out.log.log(
        t,
        &Wheels {
            speed_rad_s: speeds.to_vec(),
            speed_rpm: speeds.iter().map(|w| to_rpm(*w)).collect(),
            momentum_nms: speeds.iter().zip(&sim.wheel_inertia).map(|(w, j)| w * j).collect(),
            torque_nm: sim.inputs.wheel_torques.clone(),
        },
    )?;
    Ok(())
}

/// Writes one sample of every channel at time `t` [s].
///
/// # Errors
/// A telemetry write failure.
pub fn log_all(sim: &ClosedLoop, t: f64, out: &mut Outputs<'_>) -> Result<(), RunError> {
    log_truth(sim, t, out)?;
    log_sensors(sim, t, out)?;
    log_fsw(sim, t, out)?;
    log_wheels(sim, t, out)
}
