//! Checks of set-ups that are wrong as a whole even when every value is in range:
//! a non-positive-definite inertia, wheels that cannot torque about an axis, rates that
//! are not whole numbers of dynamics steps, a timeline past the duration, a fault on a
//! wheel that does not exist, a sensor error term given twice.

use aocs_fsw::capacity::{MAX_THRUSTERS, MAX_WHEELS};
use aocs_fsw::modes::ModeId;
use nalgebra::{Matrix3, SymmetricEigen};

use crate::scenario::KeyPath;
use crate::scenario::edge::{
    CommandKind, FaultEntry, FaultKind, Pass, ScenarioFile, SensorKind, Sensors, ThrusterBranch, TimelineEntry,
};

/// Mean equatorial radius of the earth, WGS-84 \[m\].
pub const EARTH_RADIUS_M: f64 = 6_378_137.0;

/// A failed check: the key and the message that follows it.
pub type Failure = (KeyPath, String);

/// Runs every consistency check.
///
/// # Errors
/// The first failure.
pub fn check(s: &ScenarioFile) -> Result<(), Failure> {
    check_name(&s.name)?;
    check_rates(s)?;
    check_capacity(s)?;
    check_modes(s)?;
    check_inertia(s)?;
    check_directions(s)?;
    check_wheels(s)?;
    check_gyro(s)?;
    check_structure(s)?;
    check_orbit(s)?;
    for (i, entry) in s.timeline.iter().enumerate() {
        check_timeline_entry(s, &KeyPath::root().key("timeline").index(i), entry)?;
    }
    for (i, fault) in s.faults.iter().enumerate() {
        check_fault(s, &KeyPath::root().key("faults").index(i), fault)?;
    }
    let after = s.pass.pointing_after_s;
    if after >= s.sim.duration_s && s.pass.max_pointing_error_deg.is_some() {
        return Err((
            path("pass.pointing_after_s"),
            format!("must be before sim.duration_s = {}, got {after}", s.sim.duration_s),
        ));
    }
    Ok(())
}

/// Checks that exactly the arguments `needs` of a variant (`what`, e.g. `command
/// set_mode`) are present among `given` (name, present) under `at`.
///
/// # Errors
/// The first argument missing or not used.
pub fn arguments(at: &KeyPath, given: &[(&str, bool)], needs: &[&str], what: &str) -> Result<(), Failure> {
    for (name, present) in given {
        let needed = needs.contains(name);
        if needed && !present {
            return Err((at.key(name), format!("is required by {what}")));
        }
        if !needed && *present {
            return Err((at.key(name), format!("is not used by {what}")));
        }
    }
    Ok(())
}

fn path(text: &str) -> KeyPath {
    KeyPath::parse(text)
}

/// How many dynamics steps of `dt_s` make one period of `rate_hz`, if whole.
pub fn steps_per_period(dt_s: f64, rate_hz: f64) -> Option<u64> {
    let ratio = 1.0 / (rate_hz * dt_s);
    let whole = ratio.round();
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    ((whole - ratio).abs() <= 1e-9 * ratio.max(1.0) && whole >= 1.0).then_some(whole as u64)
}

/// The longest name accepted, in characters.
pub const MAX_NAME_LEN: usize = 64;

/// The name goes into the default output directory, `out/<name>-<seed>`: an identifier
/// of letters, digits, `_`, `-` and `.`, not starting with `.`, so that it cannot leave
/// `out/` or hide there.
fn check_name(name: &str) -> Result<(), Failure> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.');
    let problem = if name.is_empty() {
        Some("must not be empty".to_owned())
    } else if name.len() > MAX_NAME_LEN {
        Some(format!("must have at most {MAX_NAME_LEN} characters, got {}", name.len()))
    } else if name.starts_with('.') {
        Some(format!("must not start with '.', got {name:?}"))
    } else {
        name.chars().find(|c| !allowed(*c)).map(|c| {
            format!("must hold only letters, digits, '_', '-' and '.' (it names the output directory), got {c:?} in {name:?}")
        })
    };
    problem.map_or(Ok(()), |p| Err((path("name"), p)))
}

fn check_rates(s: &ScenarioFile) -> Result<(), Failure> {
    let groups = crate::scenario::log_group::LogGroup::ALL.into_iter().zip(s.sim.log.by_group());
    let log_groups =
        groups.filter_map(|(g, rate)| rate.filter(|r| *r != 0.0).map(|r| (format!("sim.log.{}", g.key()), r)));
    let rates = [("sim.fsw_rate_hz".to_owned(), s.sim.fsw_rate_hz), ("sim.log_rate_hz".to_owned(), s.sim.log_rate_hz)];
    for (key, rate) in rates.into_iter().chain(log_groups) {
        if steps_per_period(s.sim.dt_s, rate).is_none() {
            return Err((
                path(&key),
                format!("must have a period that is a whole number (>= 1) of sim.dt_s = {} s, got {rate}", s.sim.dt_s),
            ));
        }
    }
    if s.sim.dt_s > s.sim.duration_s {
        return Err((
            path("sim.dt_s"),
            format!("must not exceed sim.duration_s = {}, got {}", s.sim.duration_s, s.sim.dt_s),
        ));
    }
    Ok(())
}

/// Symmetric, positive definite, and principal moments meeting the triangle inequality
/// (a physical body has J1 + J2 >= J3 for every ordering).
fn check_inertia(s: &ScenarioFile) -> Result<(), Failure> {
    let key = path("spacecraft.inertia_kg_m2");
    let j = Matrix3::from_fn(|r, c| s.spacecraft.inertia_kg_m2[r][c]);
    let scale = j.abs().max();
    if (j - j.transpose()).abs().max() > 1e-9 * scale {
        return Err((key, "must be symmetric".to_owned()));
    }
    let eig = SymmetricEigen::new(j).eigenvalues;
    let min = eig.min();
    if min <= 0.0 {
        return Err((key, format!("must be positive definite, got smallest principal moment {min}")));
    }
    let (a, b, c) = (eig.x, eig.y, eig.z);
    let tol = 1e-9 * scale;
    if a + b < c - tol || a + c < b - tol || b + c < a - tol {
        return Err((key, format!("violates the triangle inequality of principal moments ({a}, {b}, {c})")));
    }
    Ok(())
}

fn nonzero(v: [f64; 3]) -> bool {
    v.iter().map(|x| x * x).sum::<f64>().sqrt() > 1e-12
}

fn check_directions(s: &ScenarioFile) -> Result<(), Failure> {
    let sc = &s.spacecraft;
    let mut vectors: Vec<(KeyPath, [f64; 3])> = Vec::new();
    let base = KeyPath::root().key("spacecraft");
    vectors.extend(sc.wheels.iter().enumerate().map(|(i, w)| (base.key("wheels").index(i).key("axis"), w.axis)));
    vectors.extend(
        sc.thrusters.iter().enumerate().map(|(i, t)| (base.key("thrusters").index(i).key("direction"), t.direction)),
    );
    vectors.extend(sc.torquers.iter().enumerate().map(|(i, t)| (base.key("torquers").index(i).key("axis"), t.axis)));
    if let Some(sun) = &sc.sensors.sun_sensor {
        vectors.push((path("spacecraft.sensors.sun_sensor.boresight"), sun.boresight));
    }
    vectors
        .extend(sc.appendages.iter().enumerate().map(|(i, a)| (base.key("appendages").index(i).key("axis"), a.axis)));
    for (i, t) in sc.tanks.iter().enumerate() {
        if let Some(slosh) = &t.slosh {
            let at = base.key("tanks").index(i).key("slosh");
            vectors.extend([(at.key("axis"), slosh.axis), (at.key("thrust_axis"), slosh.thrust_axis)]);
        }
    }
    match vectors.into_iter().find(|(_, v)| !nonzero(*v)) {
        Some((key, _)) => Err((key, "must be a non-zero direction".to_owned())),
        None => Ok(()),
    }
}

/// The gyro's angle random walk is set once (`noise_deg_s` per sample or
/// `angle_random_walk_deg_rt_h` as a density), and its misalignment matrix holds only
/// cross-axis terms (the diagonal is the scale factor's).
fn check_gyro(s: &ScenarioFile) -> Result<(), Failure> {
    let Some(g) = &s.spacecraft.sensors.gyro else { return Ok(()) };
    let at = path("spacecraft.sensors.gyro");
    if g.noise_deg_s > 0.0 && g.angle_random_walk_deg_rt_h > 0.0 {
        return Err((
            at.key("angle_random_walk_deg_rt_h"),
            format!("must not be given with noise_deg_s = {} (both set the angle random walk)", g.noise_deg_s),
        ));
    }
    match (0..3).map(|i| (i, g.misalignment_arcsec[i][i])).find(|(_, m)| *m != 0.0) {
        Some((i, m)) => Err((
            at.key("misalignment_arcsec").index(i).index(i),
            format!("must be 0 on the diagonal (an axis's own error is scale_factor_ppm), got {m}"),
        )),
        None => Ok(()),
    }
}

/// Three or more wheels are a three-axis set and must span all three axes (Sidi §7.3:
/// the distribution matrix needs rank 3); one or two wheels are a momentum-bias set.
fn check_wheels(s: &ScenarioFile) -> Result<(), Failure> {
    let wheels = &s.spacecraft.wheels;
    for (i, w) in wheels.iter().enumerate() {
        let key = |k: &str| KeyPath::root().key("spacecraft").key("wheels").index(i).key(k);
        if w.initial_speed_rpm.abs() > w.max_speed_rpm {
            return Err((
                key("initial_speed_rpm"),
                format!("must be within max_speed_rpm = {}, got {}", w.max_speed_rpm, w.initial_speed_rpm),
            ));
        }
        if let Some(band) = w.speed_limit_band_rpm.filter(|b| *b > w.max_speed_rpm) {
            return Err((
                key("speed_limit_band_rpm"),
                format!("must be at most max_speed_rpm = {}, got {band}", w.max_speed_rpm),
            ));
        }
        if w.coulomb_friction_nm >= w.max_torque_nm {
            return Err((
                key("coulomb_friction_nm"),
                format!(
                    "must be below max_torque_nm = {} (the motor could not turn the wheel), got {}",
                    w.max_torque_nm, w.coulomb_friction_nm
                ),
            ));
        }
    }
    if wheels.len() < 3 {
        return Ok(());
    }
    let mut gram = Matrix3::zeros();
    for w in wheels {
        let a = nalgebra::Vector3::from(w.axis).normalize();
        gram += a * a.transpose();
    }
    let smallest = SymmetricEigen::new(gram).eigenvalues.min();
    if smallest < 1e-6 {
        return Err((
            path("spacecraft.wheels"),
            format!("geometry cannot produce torque about every axis ({} wheels span fewer than 3 axes)", wheels.len()),
        ));
    }
    Ok(())
}

/// The panels are part of the inertia about their axis (Sidi Example 10.2.1:
/// J = J_0 + 2 m L², J_0 > 0); the tanks' propellant is part of the mass and fits the
/// tank; a slosh mass is part of its tank's propellant and moves normal to the thrust.
fn check_structure(s: &ScenarioFile) -> Result<(), Failure> {
    let sc = &s.spacecraft;
    let base = KeyPath::root().key("spacecraft");
    let inertia = Matrix3::from_fn(|r, c| sc.inertia_kg_m2[r][c]);
    for (i, a) in sc.appendages.iter().enumerate() {
        let axis = nalgebra::Vector3::from(a.axis).normalize();
        let about = axis.dot(&(inertia * axis));
        let panels = 2.0 * a.mass_kg * a.arm_m * a.arm_m;
        if panels >= about {
            return Err((
                base.key("appendages").index(i).key("arm_m"),
                format!(
                    "the panels' 2 m L² = {panels} kg·m² must be below the inertia about their axis, {about} kg·m²"
                ),
            ));
        }
    }
    let mut propellant = 0.0;
    for (i, t) in sc.tanks.iter().enumerate() {
        let at = base.key("tanks").index(i);
        if t.propellant_kg > t.capacity_kg {
            return Err((
                at.key("propellant_kg"),
                format!("must be at most capacity_kg = {}, got {}", t.capacity_kg, t.propellant_kg),
            ));
        }
        propellant += t.propellant_kg;
        let Some(slosh) = &t.slosh else { continue };
        if slosh.mass_kg > t.propellant_kg {
            return Err((
                at.key("slosh").key("mass_kg"),
                format!("must be at most the tank's propellant_kg = {}, got {}", t.propellant_kg, slosh.mass_kg),
            ));
        }
        let (axis, thrust) =
            (nalgebra::Vector3::from(slosh.axis).normalize(), nalgebra::Vector3::from(slosh.thrust_axis).normalize());
        if axis.dot(&thrust).abs() > 1e-6 {
            return Err((at.key("slosh").key("thrust_axis"), "must be normal to the slosh axis".to_owned()));
        }
    }
    if propellant >= sc.mass_kg {
        return Err((
            base.key("tanks"),
            format!("hold {propellant} kg of propellant, which must be below spacecraft.mass_kg = {}", sc.mass_kg),
        ));
    }
    Ok(())
}

fn check_orbit(s: &ScenarioFile) -> Result<(), Failure> {
    let o = &s.orbit;
    let perigee = o.semi_major_axis_m * (1.0 - o.eccentricity);
    if perigee <= EARTH_RADIUS_M {
        return Err((
            path("orbit.semi_major_axis_m"),
            format!("gives a perigee radius of {perigee} m, inside the earth (radius {EARTH_RADIUS_M} m)"),
        ));
    }
    // A body listed twice would add its attraction twice.
    for (i, body) in o.third_body.iter().enumerate() {
        if o.third_body[..i].contains(body) {
            return Err((path("orbit.third_body").index(i), "repeats an earlier third body".to_owned()));
        }
    }
    Ok(())
}

fn check_time(s: &ScenarioFile, at: &KeyPath, time_s: f64) -> Result<(), Failure> {
    if time_s > s.sim.duration_s {
        return Err((at.key("time_s"), format!("must be within sim.duration_s = {}, got {time_s}", s.sim.duration_s)));
    }
    Ok(())
}

fn check_mode(at: KeyPath, name: &str) -> Result<(), Failure> {
    if ModeId::from_name(name).is_some() {
        return Ok(());
    }
    let names: Vec<&str> = ModeId::ALL.iter().map(|m| m.name()).collect();
    Err((at, format!("must be a mode name ({}), got \"{name}\"", names.join(", "))))
}

/// The mode names of a `[pass]` table, with their keys under `prefix`.
fn pass_modes<'a>(prefix: &str, p: &'a Pass) -> Vec<(KeyPath, &'a str)> {
    let sequence = p.mode_sequence.iter().flatten().enumerate();
    let sequence = sequence.map(|(i, m)| (path(&format!("{prefix}.mode_sequence")).index(i), m.as_str()));
    p.final_mode.as_deref().map(|m| (path(&format!("{prefix}.final_mode")), m)).into_iter().chain(sequence).collect()
}

fn check_modes(s: &ScenarioFile) -> Result<(), Failure> {
    let mut named: Vec<(KeyPath, &str)> = Vec::new();
    named.extend(pass_modes("pass", &s.pass));
    if let Some(ci) = &s.ci {
        named.extend(pass_modes("ci.pass", &ci.pass));
    }
    named.into_iter().try_for_each(|(at, m)| check_mode(at, m))
}

fn check_capacity(s: &ScenarioFile) -> Result<(), Failure> {
    let sc = &s.spacecraft;
    for (key, count, max) in [
        ("spacecraft.wheels", sc.wheels.len(), MAX_WHEELS),
        ("spacecraft.thrusters", sc.thrusters.len(), MAX_THRUSTERS),
    ] {
        if count > max {
            return Err((path(key), format!("has {count} entries, more than the flight software's capacity of {max}")));
        }
    }
    Ok(())
}

fn check_timeline_entry(s: &ScenarioFile, at: &KeyPath, e: &TimelineEntry) -> Result<(), Failure> {
    check_time(s, at, e.time_s)?;
    let (needs, name): (&[&str], &str) = match e.command {
        CommandKind::SetMode => (&["mode"], "set_mode"),
        CommandKind::PointAt => (&["target_euler_deg"], "point_at"),
        CommandKind::SetWheelHealth => (&["wheel", "healthy"], "set_wheel_health"),
        CommandKind::LoadBurn => (&["delta_v_m_s", "max_duration_s"], "load_burn"),
        CommandKind::SelectThrusterBranch => (&["branch"], "select_thruster_branch"),
    };
    let given = [
        ("mode", e.mode.is_some()),
        ("target_euler_deg", e.target_euler_deg.is_some()),
        ("wheel", e.wheel.is_some()),
        ("healthy", e.healthy.is_some()),
        ("delta_v_m_s", e.delta_v_m_s.is_some()),
        ("max_duration_s", e.max_duration_s.is_some()),
        ("branch", e.branch.is_some()),
    ];
    arguments(at, &given, needs, &format!("command {name}"))?;
    if e.command == CommandKind::LoadBurn && s.fsw.apogee_boost.is_none() {
        return Err((at.key("command"), "load_burn needs [fsw.apogee_boost]".to_owned()));
    }
    if let Some(mode) = &e.mode {
        check_mode(at.key("mode"), mode)?;
    }
    if e.branch == Some(ThrusterBranch::Redundant)
        && !s.spacecraft.thrusters.iter().any(|t| t.branch == ThrusterBranch::Redundant)
    {
        return Err((at.key("branch"), "no spacecraft.thrusters have branch = \"redundant\"".to_owned()));
    }
    if let Some(w) = e.wheel
        && w >= s.spacecraft.wheels.len()
    {
        return Err((
            at.key("wheel"),
            format!("must name one of the {} spacecraft.wheels (from 0), got {w}", s.spacecraft.wheels.len()),
        ));
    }
    Ok(())
}

fn sensor_present(sensors: &Sensors, kind: SensorKind) -> bool {
    match kind {
        SensorKind::Gyro => sensors.gyro.is_some(),
        SensorKind::StarTracker => sensors.star_tracker.is_some(),
        SensorKind::SunSensor => sensors.sun_sensor.is_some(),
        SensorKind::CoarseSunSensor => sensors.coarse_sun_sensor.is_some(),
        SensorKind::EarthSensor => sensors.earth_sensor.is_some(),
        SensorKind::Magnetometer => sensors.magnetometer.is_some(),
    }
}

fn check_fault(s: &ScenarioFile, at: &KeyPath, f: &FaultEntry) -> Result<(), Failure> {
    check_time(s, at, f.time_s)?;
    let sc = &s.spacecraft;
    let indexed = match f.kind {
        FaultKind::WheelFailure | FaultKind::WheelStuck => Some(("wheels", sc.wheels.len())),
        FaultKind::ThrusterStuckOn | FaultKind::ThrusterStuckOff => Some(("thrusters", sc.thrusters.len())),
        FaultKind::SensorBiasJump | FaultKind::SensorDropout => None,
    };
    if let Some((what, count)) = indexed {
        match f.index {
            None => return Err((at.key("index"), format!("is required by a fault on {what}"))),
            Some(i) if i >= count => {
                return Err((
                    at.key("index"),
                    format!("must name one of the {count} spacecraft.{what} (from 0), got {i}"),
                ));
            }
            Some(_) => {}
        }
    } else {
        let Some(sensor) = f.sensor else { return Err((at.key("sensor"), "is required by a sensor fault".to_owned())) };
        if !sensor_present(&sc.sensors, sensor) {
            return Err((at.key("sensor"), "names a sensor the spacecraft does not have".to_owned()));
        }
        if f.kind == FaultKind::SensorBiasJump && f.bias.is_none() {
            return Err((at.key("bias"), "is required by sensor_bias_jump".to_owned()));
        }
    }
    Ok(())
}
