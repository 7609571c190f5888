//! Scenario parsing: fixtures parse into their sections, and errors name file:line:col
//! and the dotted key. (The key reference, the range checks and the JSON Schema against
//! the parser: tests/scenario_schema.rs.)

use aocs::scenario::{self, KeyPath};

/// A valid scenario with one element in every array of tables and every optional table
/// present but empty, so every default applies.
const MINIMAL: &str = r#"
schema_version = 1
name = "minimal"

[sim]
duration_s = 10.0

[spacecraft]
mass_kg = 100.0
inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 8.0]]

[[spacecraft.wheels]]
axis = [1.0, 0.0, 0.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.1
max_speed_rpm = 6000.0

[[spacecraft.wheels]]
axis = [0.0, 1.0, 0.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.1
max_speed_rpm = 6000.0

[[spacecraft.wheels]]
axis = [0.0, 0.0, 1.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.1
max_speed_rpm = 6000.0

[[spacecraft.thrusters]]
position_m = [0.0, 1.0, 0.0]
direction = [1.0, 0.0, 0.0]
force_n = 1.0

[[spacecraft.torquers]]
axis = [0.0, 0.0, 1.0]
max_dipole_am2 = 10.0

[spacecraft.sensors.gyro]
[spacecraft.sensors.star_tracker]
[spacecraft.sensors.sun_sensor]
[spacecraft.sensors.coarse_sun_sensor]
[spacecraft.sensors.earth_sensor]
[spacecraft.sensors.magnetometer]

[fsw.unloading]
gain_per_s = 0.001
start_nms = 0.5
stop_nms = 0.1

[[fsw.modes]]
mode = "standby"
[[fsw.modes.transitions]]
to = "safe"
guard = "elapsed_in_mode"
elapsed_s = 5.0

[[timeline]]
time_s = 1.0
command = "set_mode"
mode = "normal"

[[faults]]
time_s = 2.0
kind = "wheel_failure"
index = 0

[ci]
duration_s = 5.0
"#;

/// A valid momentum-bias and spinning spacecraft with every mission section present and
/// its optional sub-tables empty, for the defaults of the keys [`MINIMAL`] lacks.
const MISSION: &str = r#"
schema_version = 1
name = "mission"

[sim]
duration_s = 10.0

[spacecraft]
mass_kg = 2500.0
inertia_kg_m2 = [[1000.0, 0.0, 0.0], [0.0, 1000.0, 0.0], [0.0, 0.0, 1250.0]]

[[spacecraft.wheels]]
axis = [0.0, 1.0, 0.0]
inertia_kg_m2 = 0.07
max_torque_nm = 0.1
max_speed_rpm = 6000.0

[[spacecraft.thrusters]]
position_m = [0.0, 0.0, 1.0]
direction = [0.0, -1.0, 0.0]
force_n = 10.0
[[spacecraft.thrusters]]
position_m = [0.0, 0.0, 1.0]
direction = [0.0, 1.0, 0.0]
force_n = 10.0
[[spacecraft.thrusters]]
position_m = [0.0, 0.0, 1.0]
direction = [1.0, 0.0, 0.0]
force_n = 10.0
[[spacecraft.thrusters]]
position_m = [0.0, 0.0, 1.0]
direction = [-1.0, 0.0, 0.0]
force_n = 10.0
[[spacecraft.thrusters]]
position_m = [1.0, 0.0, 0.0]
direction = [0.0, 1.0, 0.0]
force_n = 10.0
[[spacecraft.thrusters]]
position_m = [1.0, 0.0, 0.0]
direction = [0.0, -1.0, 0.0]
force_n = 10.0

[spacecraft.engine]
thrust_n = 420.0
isp_s = 320.0
position_m = [-1.0, 0.0, 0.0]
direction = [1.0, 0.0, 0.0]

[spacecraft.sensors.gyro]

[orbit]
semi_major_axis_m = 42164000.0

[fsw.thrusters.pwpf]
gain = 1.0
time_constant_s = 0.1
u_on_nm = 1.5
u_off_nm = 0.5

[fsw.apogee_boost]
delta_v_m_s = 490.0

[fsw.momentum_wheel]
nominal_momentum_nms = -35.0
run_up_torque_nm = 0.04
[fsw.momentum_wheel.pitch]
[fsw.momentum_wheel.whecon]
[fsw.momentum_wheel.dumping]
start_nms = 1.0
stop_nms = 0.2

[fsw.spin]
spin_rate_rpm = 0.5
max_spin_torque_nm = 10.0
[fsw.spin.anc]
band_low_rad_s = 0.005
band_high_rad_s = 0.02
torque_nm = 10.0
on_threshold_deg_s = 0.001
off_threshold_deg_s = 0.0001
[fsw.spin.despin]
torque_nm = [10.0, 10.0, 10.0]
dead_zone_deg_s = [0.01, 0.01, 0.01]
[fsw.spin.precession]
scheme = "small_kicks"
jets = [0, 1, 2, 3]
kick_angle_deg = 90.0
precession_per_rotation_deg = 0.5
intervals = 25

[[timeline]]
time_s = 1.0
command = "load_burn"
delta_v_m_s = 100.0
max_duration_s = 600.0
"#;

fn err(text: &str) -> String {
    scenario::parse("x.toml", text).and_then(|s| aocs::resolve::check(&s)).expect_err("must be rejected").to_string()
}

#[test]
fn mission_scenario_parses_into_the_mission_sections() {
    let s = scenario::parse("mission.toml", MISSION).unwrap();
    let c = aocs::resolve::fsw_config::fsw_config(&s.edge).unwrap();
    let (t, w) = (c.thrusters.unwrap(), c.momentum_wheel.unwrap());
    assert_eq!(t.set.count, 6);
    // One 10 N thruster at a 1 m arm gives 10 N·m about each axis: the PWPF output level.
    assert_eq!(t.pwpf.unwrap().map(|p| p.u_max), [10.0; 3]);
    // Sidi §8.3.2 design: k_x = T_dx/φ_ss − ω_o h with 5e-6 N·m, 0.05°, GEO.
    let wo = (3.986e14f64 / 42_164_000f64.powi(3)).sqrt();
    let kx = 5e-6 / 0.05f64.to_radians() - wo * 35.0;
    assert!((w.whecon.gains.kx - kx).abs() < 1e-12 * kx.abs().max(1.0), "{}", w.whecon.gains.kx);
    // Eq. 8.8.10 pitch gains for I_y = 1000 kg·m², wn = 0.05 rad/s, zeta = 0.7.
    assert!((w.pitch.proportional - 2.5).abs() < 1e-12 && (w.pitch.derivative - 70.0).abs() < 1e-9);
    let e = c.engine.unwrap();
    assert_eq!((e.thrust, e.specific_impulse, e.initial_mass, e.delta_v), (420.0, 320.0, 2500.0, 490.0));
    let p = c.spin.unwrap().precession.unwrap();
    // Jet 2 (+X force at +Z) torques +Y by 10 N·m.
    assert_eq!(p.planner.jets[2], [0.0, 10.0]);
    assert!((p.planner.spin_rate - 0.5 * std::f64::consts::TAU / 60.0).abs() < 1e-15);
}

#[test]
fn mission_sections_are_checked_against_the_spacecraft() {
    let bad_bias = MISSION.replace("nominal_momentum_nms = -35.0", "nominal_momentum_nms = 35.0");
    assert!(err(&bad_bias).contains("fsw.momentum_wheel.nominal_momentum_nms must put the bias along −Y_B"));
    let engine = "[spacecraft.engine]\nthrust_n = 420.0\nisp_s = 320.0\nposition_m = [-1.0, 0.0, 0.0]\ndirection = [1.0, 0.0, 0.0]\n";
    assert!(MISSION.contains(engine));
    let no_engine = MISSION.replace(engine, "");
    assert!(err(&no_engine).contains("fsw.apogee_boost needs [spacecraft.engine]"), "{}", err(&no_engine));
    let tight = MISSION.replace("[fsw.momentum_wheel.whecon]", "[fsw.momentum_wheel.whecon]\nroll_error_deg = 10.0");
    assert!(err(&tight).contains("fsw.momentum_wheel.whecon has no WHECON design"), "{}", err(&tight));
    let jet = MISSION.replace("jets = [0, 1, 2, 3]", "jets = [0, 1, 2, 9]");
    assert!(err(&jet).contains("fsw.spin.precession.jets[3] must name one of the 6 spacecraft.thrusters"));
    let scheme = MISSION.replace("intervals = 25", "cycle = \"every_rotation\"");
    assert!(err(&scheme).contains("fsw.spin.precession.intervals is required by scheme small_kicks"));
    let burn = MISSION.replace("max_duration_s = 600.0", "");
    assert!(err(&burn).contains("timeline[0].max_duration_s is required by command load_burn"));
}

#[test]
fn minimal_scenario_parses() {
    let s = scenario::parse("minimal.toml", MINIMAL).unwrap();
    assert_eq!(s.edge.spacecraft.wheels.len(), 3);
    assert_eq!(s.text, MINIMAL);
}

#[test]
fn out_of_range_names_line_column_and_key() {
    let text = MINIMAL.replace("max_torque_nm = 0.1", "max_torque_nm = -0.1");
    let line = text.lines().position(|l| l.contains("-0.1")).unwrap() + 1;
    assert_eq!(err(&text), format!("x.toml:{line}:17: spacecraft.wheels[0].max_torque_nm must be > 0, got -0.1"));
}

#[test]
fn unknown_key_is_named_with_its_line() {
    let text = MINIMAL.replace("force_n = 1.0", "force_n = 1.0\nforce_lbf = 2.0");
    let line = text.lines().position(|l| l.contains("force_lbf")).unwrap() + 1;
    let e = err(&text);
    assert!(e.starts_with(&format!("x.toml:{line}:1: spacecraft.thrusters[0].force_lbf is not a known key")), "{e}");
}

#[test]
fn wrong_type_and_missing_key_are_named() {
    let e = err(&MINIMAL.replace("mass_kg = 100.0", "mass_kg = \"heavy\""));
    assert!(e.contains(": spacecraft.mass_kg invalid type"), "{e}");
    let e = err(&MINIMAL.replace("mass_kg = 100.0", ""));
    assert!(e.contains(" spacecraft.mass_kg is required"), "{e}");
}

#[test]
fn other_schema_version_gets_a_clear_error() {
    let e = err(&MINIMAL.replace("schema_version = 1", "schema_version = 2\nnew_key = 1"));
    assert_eq!(e, "x.toml:2:18: schema_version is 2, but this build reads schema version 1 only");
}

#[test]
fn inconsistent_set_ups_are_rejected() {
    let not_pd = MINIMAL.replace("[0.0, 0.0, 8.0]]", "[0.0, 0.0, -8.0]]");
    assert!(err(&not_pd).contains("spacecraft.inertia_kg_m2 must be positive definite"));
    let late = MINIMAL.replace("time_s = 1.0", "time_s = 11.0");
    assert!(err(&late).contains("timeline[0].time_s must be within sim.duration_s = 10"));
    let rate = MINIMAL.replace("duration_s = 10.0\n", "duration_s = 10.0\nfsw_rate_hz = 3.0\n");
    assert!(err(&rate).contains("sim.fsw_rate_hz must have a period that is a whole number"));
}

#[test]
fn key_paths_point_where_the_message_says() {
    let s = scenario::SpanIndex::parse(MINIMAL).unwrap();
    let span = s.span_of(&KeyPath::parse("spacecraft.torquers[0].max_dipole_am2"));
    assert_eq!(&MINIMAL[span], "10.0");
}

/// The star tracker's bias and the tachometers' resolution come from the scenario, with
/// defaults that keep the plant's (3 arcsec per axis; 64 counts per revolution in the
/// 0.1 s gate, one count 2π/6.4 rad/s).
#[test]
fn star_tracker_bias_and_tachometer_resolution_reach_the_plant() {
    use aocs::resolve::plant::plant_config;
    let arcsec = std::f64::consts::PI / 180.0 / 3600.0;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let default = plant_config(&scenario::parse("leo.toml", &text).unwrap().edge, 1).unwrap();
    assert!((default.sensors.star_trackers[0].bias - nalgebra::Vector3::repeat(3.0 * arcsec)).norm() < 1e-15);
    let lsb = std::f64::consts::TAU / (64.0 * 0.1);
    assert!(default.sensors.tachometers.iter().all(|t| (t.channel.lsb - lsb).abs() < 1e-12));
    let edited = text
        .replace("noise_arcsec = 5.0\n", "noise_arcsec = 5.0\nbias_arcsec = [0.0, -1.0, 2.0]\n")
        .replace("max_speed_rpm = 6000.0\n", "max_speed_rpm = 6000.0\ntachometer_counts_per_rev = 4096.0\n");
    let config = plant_config(&scenario::parse("leo.toml", &edited).unwrap().edge, 1).unwrap();
    let bias = config.sensors.star_trackers[0].bias / arcsec;
    assert!((bias - nalgebra::Vector3::new(0.0, -1.0, 2.0)).norm() < 1e-9, "{bias:?}");
    assert_eq!(config.sensors.tachometers.len(), 4);
    let fine = std::f64::consts::TAU / (4096.0 * 0.1);
    assert!(config.sensors.tachometers.iter().all(|t| (t.channel.lsb - fine).abs() < 1e-12));
}

/// The sensors' data-sheet error terms reach the plant in SI; absent, they keep the
/// plant's previous mapping (per-sample gyro noise at the FSW rate, no rate random walk,
/// ±15 deg/s; the tracker's noise about the boresight equal to that across it, 10 Hz, no
/// latency; no quantisation or misalignment on the sun sensor, earth sensor and
/// magnetometer).
#[test]
fn sensor_error_keys_reach_the_plant() {
    use aocs::resolve::plant::plant_config;
    let (deg, arcsec) = (std::f64::consts::PI / 180.0, std::f64::consts::PI / 180.0 / 3600.0);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml");
    let text = std::fs::read_to_string(&path).unwrap() + "\n[spacecraft.sensors.earth_sensor]\nnoise_deg = 0.03\n";
    let plant = |text: &str| plant_config(&scenario::parse("leo.toml", text).unwrap().edge, 1).unwrap().sensors;
    let default = plant(&text);
    let (g, st) = (&default.rate_gyros[0], &default.star_trackers[0]);
    assert!((g.angle_random_walk - 0.0018 * deg * 0.1f64.sqrt()).abs() < 1e-18);
    assert_eq!((g.rate_random_walk, g.bias_instability, g.lsb), (0.0, 0.0, 0.0));
    assert_eq!((g.scale_factor, g.misalignment), (nalgebra::Vector3::zeros(), nalgebra::Matrix3::zeros()));
    assert!((g.range - 15.0 * deg).abs() < 1e-15);
    assert_eq!((st.about_boresight_noise, st.period, st.latency), (st.cross_boresight_noise, 0.1, 0.0));
    assert_eq!((default.fine_sun_sensors[0].channel.lsb, default.magnetometers[0].axes[0].lsb), (0.0, 0.0));
    assert_eq!(default.earth_sensors[0].roll.lsb, 0.0);
    let edited = text
        .replace(
            "noise_deg_s = 0.0018\n",
            "angle_random_walk_deg_rt_h = 0.15\nrate_random_walk_deg_h_rt_h = 2.0\nbias_instability_deg_h = 3.0\n\
             bias_correlation_time_s = 50.0\nscale_factor_ppm = [100.0, -200.0, 300.0]\n\
             misalignment_arcsec = [[0.0, 10.0, 0.0], [0.0, 0.0, -20.0], [30.0, 0.0, 0.0]]\n\
             lsb_deg_s = 0.001\nrange_deg_s = 100.0\n",
        )
        .replace(
            "noise_arcsec = 5.0\n",
            "noise_arcsec = 5.0\nabout_boresight_noise_arcsec = 40.0\nearth_limb_exclusion_deg = 25.0\n\
             moon_exclusion_deg = 12.0\nmax_rate_deg_s = 2.0\nupdate_rate_hz = 5.0\nlatency_s = 0.2\n",
        )
        .replace("noise_deg = 0.05\n", "noise_deg = 0.05\nlsb_deg = 0.004\nmisalignment_deg = [0.1, 0.0, 0.0]\n")
        .replace("noise_deg = 0.03\n", "noise_deg = 0.03\nlsb_deg = 0.01\nmisalignment_deg = [0.0, 0.2, 0.0]\n")
        .replace("noise_nt = 50.0\n", "noise_nt = 50.0\nlsb_nt = 5.0\nmisalignment_deg = [0.0, 0.0, 0.3]\n");
    let x = plant(&edited);
    let (g, st) = (&x.rate_gyros[0], &x.star_trackers[0]);
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
    // 1 deg/√h = (π/180)/60 rad/√s; 1 deg/h/√h = (π/180)/216,000 rad/s^1.5.
    assert!(close(g.angle_random_walk, 0.15 * deg / 60.0) && close(g.rate_random_walk, 2.0 * deg / 216_000.0));
    assert!(close(g.bias_instability, 3.0 * deg / 3600.0) && g.bias_correlation_time == 50.0);
    assert!((g.scale_factor - nalgebra::Vector3::new(1e-4, -2e-4, 3e-4)).norm() < 1e-18);
    assert!(close(g.misalignment[(0, 1)], 10.0 * arcsec) && close(g.misalignment[(2, 0)], 30.0 * arcsec));
    assert!(close(g.misalignment[(1, 2)], -20.0 * arcsec) && g.misalignment[(1, 0)] == 0.0);
    assert!(close(g.lsb, 0.001 * deg) && close(g.range, 100.0 * deg));
    assert!(close(st.cross_boresight_noise, 5.0 * arcsec) && close(st.about_boresight_noise, 40.0 * arcsec));
    assert!(close(st.earth_limb_exclusion, 25.0 * deg) && close(st.moon_exclusion, 12.0 * deg));
    assert!(close(st.max_rate, 2.0 * deg) && close(st.period, 0.2) && st.latency == 0.2);
    let (sun, earth, mag) = (&x.fine_sun_sensors[0], &x.earth_sensors[0], &x.magnetometers[0]);
    assert!(close(sun.channel.lsb, 0.004 * deg) && close(sun.misalignment.x, 0.1 * deg));
    assert!(close(earth.roll.lsb, 0.01 * deg) && close(earth.pitch.lsb, 0.01 * deg));
    assert!(close(earth.misalignment.y, 0.2 * deg));
    assert!(mag.axes.iter().all(|a| close(a.lsb, 5e-9)) && close(mag.misalignment.z, 0.3 * deg));
}

#[test]
fn orbit_perturbation_keys_reach_the_propagator() {
    use aocs::plant::orbit::{CentralBody, Perturbations};
    let with = |keys: &str| format!("{MINIMAL}\n[orbit]\nsemi_major_axis_m = 7.0e6\n{keys}\n");
    let orbit = |keys: &str| {
        let s = scenario::parse("orbit.toml", &with(keys)).unwrap();
        aocs::resolve::plant::orbit(&s.edge.orbit, s.edge.spacecraft.mass_kg).unwrap()
    };
    assert_eq!(orbit("").perturbations, Perturbations::default());
    let all = orbit("j2 = true\nthird_body = [\"sun\", \"moon\"]\nsolar_pressure = { area_m2 = 4.0, cr = 1.5 }");
    assert!(all.perturbations.j2 && all.perturbations.sun && all.perturbations.moon);
    assert_eq!(all.body, CentralBody::SIDI);
    let srp = all.perturbations.srp.expect("the orbit's solar pressure");
    assert_eq!((srp.area, srp.pressure_coefficient), (4.0, 1.5));
    // Sidi §2.8.4: P = 1358 W/m^2 / c at 1 AU.
    assert!((srp.pressure_at_1au / (1358.0 / 299_792_458.0) - 1.0).abs() < 1e-12);
    let given = orbit("j2 = 1.08e-3\nthird_body = [\"moon\"]\nsolar_pressure = true");
    assert!(given.perturbations.j2 && !given.perturbations.sun && given.perturbations.moon);
    assert_eq!(given.body.j2, 1.08e-3);
    assert!(given.perturbations.srp.is_none(), "solar_pressure = true is the attitude torque only");

    let drag = orbit(
        "drag = { area_m2 = 4.0, cd = 2.2, density_kg_m3 = 3e-12, reference_altitude_m = 4e5, scale_height_m = 6e4 }",
    );
    let d = drag.perturbations.drag.expect("the orbit's drag");
    assert_eq!((d.area, d.drag_coefficient), (4.0, 2.2));
    let a = d.atmosphere;
    assert_eq!((a.reference_density, a.reference_altitude, a.scale_height), (3e-12, 4e5, 6e4));
    assert!(all.perturbations.drag.is_none(), "no drag without its table");

    let e = err(&with(
        "drag = { area_m2 = 4.0, cd = 2.2, density_kg_m3 = 3e-12, reference_altitude_m = 4e5, scale_height_m = 0.0 }",
    ));
    assert!(e.contains("orbit.drag.scale_height_m must be > 0"), "{e}");
    let e = err(&with("solar_pressure = { area_m2 = 4.0, cr = 2.5 }"));
    assert!(e.contains("orbit.solar_pressure.cr must be in [0, 2], got 2.5"), "{e}");
    let e = err(&with("j2 = -1.0e-3"));
    assert!(e.contains("orbit.j2 must be >= 0"), "{e}");
    let e = err(&with("third_body = [\"mars\"]"));
    assert!(e.contains("orbit.third_body"), "{e}");
}
