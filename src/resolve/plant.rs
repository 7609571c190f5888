//! The scenario's spacecraft and orbit (as built: the truth), converted into the
//! plant's SI [`PlantConfig`].
//!
//! Sensor mounting: the gyro, star tracker, earth sensor and magnetometer are aligned
//! with the body axes (nominally: each has its misalignment key); the fine sun sensor
//! looks along its configured boresight; the
//! coarse sun sensors are six cosine detectors on the faces ±X, ±Y, ±Z (the usual
//! 4π-steradian set, Sidi App. B.3). The gyro and the earth sensor sample at the FSW
//! rate. A residual dipole is one more rod, always on
//! at its magnitude, after the scenario's torquers.

use aocs_plant::PlantConfig;
use aocs_plant::actuators::WheelDriveConfig;
use aocs_plant::dynamics::TankConfig;
use aocs_plant::dynamics::{RigidBodyConfig, WheelConfig};
use aocs_plant::eclipse::ShadowModel;
use aocs_plant::environment::EngineConfig;
use aocs_plant::environment::{ExponentialAtmosphere, Surface, TiltedDipoleConfig};
use aocs_plant::ephemeris::SOLAR_PRESSURE_1AU;
use aocs_plant::error::PlantConfigError;
use aocs_plant::flex::{PanelPairConfig, TankSloshConfig};
use aocs_plant::orbit::{CentralBody, CowellConfig, DragConfig, Elements, Perturbations, SrpConfig};
use aocs_plant::plant::{MagneticFieldModel, PlantEngineConfig, ThrusterConfig, TorquerConfig};
use aocs_plant::sensors::{
    ChannelConfig, CoarseSunSensorConfig, EarthSensorConfig, FineSunSensorConfig, MagnetometerConfig, RateGyroConfig,
    StarTrackerConfig, WheelTachometerConfig,
};
use nalgebra::{Matrix3, Rotation3, Vector3};

use super::units::{STANDARD_GRAVITY_M_S2, arcsec, deg, deg_per_h, deg_per_h_rt_h, deg_per_rt_h, nanotesla, ppm, rpm};
use crate::scenario::edge::{self, J2, ScenarioFile, Sensors, SolarPressure, Spacecraft, ThirdBody};
use crate::scenario::edge_structure::{Appendage, Tank};

/// Default speed-limit band of a wheel, as a fraction of its speed limit [-] (the
/// plant's default 300 rpm at 6,000 rpm).
pub const DEFAULT_SPEED_LIMIT_BAND: f64 = 0.05;

/// Seconds per day, for the epoch [s/day].
const DAY_S: f64 = 86_400.0;

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// The rotation that maps body components into the frame of a sensor whose boresight
/// (+Z_S) is `boresight` in body axes.
pub fn sensor_from_body(boresight: &Vector3<f64>) -> Rotation3<f64> {
    let b = boresight.normalize();
    Rotation3::rotation_between(&b, &Vector3::z())
        .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::x_axis(), core::f64::consts::PI))
}

/// The six coarse-sun-sensor normals ±X, ±Y, ±Z, body axes.
pub const COARSE_SUN_NORMALS: [[f64; 3]; 6] =
    [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];

fn body(s: &Spacecraft) -> RigidBodyConfig {
    let j = s.inertia_kg_m2;
    RigidBodyConfig {
        inertia: Matrix3::from_fn(|r, c| j[r][c]),
        wheels: s
            .wheels
            .iter()
            .map(|w| WheelConfig {
                axis_body: v3(w.axis).normalize(),
                spin_inertia: w.inertia_kg_m2,
                initial_speed: rpm(w.initial_speed_rpm),
                max_motor_torque: Some(w.max_torque_nm),
            })
            .collect(),
        initial_attitude: super::attitude::initial_attitude(s),
        initial_rate: v3(s.initial_rate_deg_s.map(deg)),
        ..RigidBodyConfig::default()
    }
}

/// The drive electronics and bearings of wheel `w` (Sidi §7.3.1, Figs. C.4.2-C.4.3).
fn wheel_drive(w: &edge::Wheel) -> WheelDriveConfig {
    WheelDriveConfig {
        max_speed: rpm(w.max_speed_rpm),
        speed_limit_band: rpm(w.speed_limit_band_rpm.unwrap_or(DEFAULT_SPEED_LIMIT_BAND * w.max_speed_rpm)),
        viscous_friction: w.viscous_friction_nms_per_rad,
        coulomb_friction: w.coulomb_friction_nm,
        torque_lsb: w.torque_lsb_nm,
        torque_noise: w.torque_noise_nm,
        ..WheelDriveConfig::default()
    }
}

/// A panel pair of the scenario as the plant's appendage (Sidi §10.2.2).
fn appendage(a: &Appendage) -> aocs_plant::flex::Appendage {
    aocs_plant::flex::Appendage::PanelPair(PanelPairConfig {
        mass: a.mass_kg,
        arm: a.arm_m,
        frequency: a.frequency_rad_s,
        damping_ratio: a.damping_ratio,
        axis_body: v3(a.axis).normalize(),
        initial_deflection: a.initial_deflection_m,
    })
}

/// A tank of the scenario as the plant's, its slosh mode included (Sidi §10.4.3).
fn tank(t: &Tank) -> TankConfig {
    TankConfig {
        position_body: v3(t.position_m),
        capacity: t.capacity_kg,
        initial_propellant: t.propellant_kg,
        inertia_per_mass: Matrix3::identity() * (0.4 * t.radius_m * t.radius_m),
        slosh: t.slosh.as_ref().map(|s| TankSloshConfig {
            mass: s.mass_kg,
            frequency: s.frequency_rad_s,
            arm: s.arm_m,
            damping_ratio: s.damping_ratio,
            axis_body: v3(s.axis).normalize(),
            thrust_axis_body: v3(s.thrust_axis).normalize(),
            initial_displacement: 0.0,
        }),
    }
}

/// The orbit propagator's configuration for the elements and perturbations of `o` and
/// the initial `mass` \[kg\]: the central body of Sidi's examples ([`CentralBody::SIDI`],
/// its J2 replaced by a given coefficient), J2 (Sidi Example 2.8.3), the third bodies of
/// Eq. 2.8.16 and the cannonball solar pressure of Eq. 2.8.23 (P = 1358 W/m² / c at 1 AU,
/// §2.8.4, scaled by the inverse square of the sun's distance and by the illuminated
/// fraction of the plant's default shadow model) and the drag of Example 2.7.1 as the
/// scenario switches them.
///
/// # Errors
/// Elements out of range.
pub fn orbit(o: &edge::Orbit, mass: f64) -> Result<CowellConfig, PlantConfigError> {
    let j2 = match o.j2 {
        J2::On(on) => on.then_some(CentralBody::SIDI.j2),
        J2::Coefficient(j2) => Some(j2),
    };
    let body = CentralBody { j2: j2.unwrap_or(CentralBody::SIDI.j2), ..CentralBody::SIDI };
    let elements = Elements::try_from_true_anomaly(
        o.semi_major_axis_m,
        o.eccentricity,
        deg(o.inclination_deg),
        deg(o.raan_deg),
        deg(o.arg_perigee_deg),
        deg(o.true_anomaly_deg),
    )?;
    let srp = match o.solar_pressure {
        SolarPressure::Orbit(p) => Some(SrpConfig {
            area: p.area_m2,
            pressure_coefficient: p.cr,
            pressure_at_1au: SOLAR_PRESSURE_1AU,
            shadow: ShadowModel::default(),
        }),
        SolarPressure::On(_) => None,
    };
    Ok(CowellConfig {
        body,
        perturbations: Perturbations {
            j2: j2.is_some(),
            sun: o.third_body.contains(&ThirdBody::Sun),
            moon: o.third_body.contains(&ThirdBody::Moon),
            srp,
            drag: o.drag.map(drag),
        },
        epoch: o.epoch_j2000_day * DAY_S,
        initial: elements.to_state(body.mu),
        initial_mass: mass,
    })
}

/// The orbit's drag of `orbit.drag` (Sidi Example 2.7.1) with its exponential atmosphere.
fn drag(d: edge::OrbitDrag) -> DragConfig {
    let atmosphere = ExponentialAtmosphere {
        reference_density: d.density_kg_m3,
        reference_altitude: d.reference_altitude_m,
        scale_height: d.scale_height_m,
    };
    DragConfig { area: d.area_m2, drag_coefficient: d.cd, atmosphere }
}

/// The tachometer of wheel `wheel`: `counts` per revolution in its gate (the plant's
/// default period), so one count is `2π / (counts · period)` [rad/s].
fn tachometer(wheel: usize, counts: f64) -> WheelTachometerConfig {
    let base = WheelTachometerConfig::default();
    let channel = ChannelConfig { lsb: std::f64::consts::TAU / (counts * base.period), ..base.channel };
    WheelTachometerConfig { wheel, channel, ..base }
}

/// The gyro of the scenario, sampled at the FSW period `fsw_period` \[s\]: its angle
/// random walk from `angle_random_walk_deg_rt_h`, or else from the per-sample noise
/// `noise_deg_s` as `N = σ·√T` (the two are exclusive, `resolve::consistency`).
fn rate_gyro(g: &edge::Gyro, fsw_period: f64) -> RateGyroConfig {
    let angle_random_walk = if g.angle_random_walk_deg_rt_h > 0.0 {
        deg_per_rt_h(g.angle_random_walk_deg_rt_h)
    } else {
        deg(g.noise_deg_s) * fsw_period.sqrt()
    };
    RateGyroConfig {
        initial_bias: v3(g.bias_deg_s.map(deg)),
        scale_factor: v3(g.scale_factor_ppm.map(ppm)),
        angle_random_walk,
        rate_random_walk: deg_per_h_rt_h(g.rate_random_walk_deg_h_rt_h),
        misalignment: Matrix3::from_fn(|r, c| arcsec(g.misalignment_arcsec[r][c])),
        bias_instability: deg_per_h(g.bias_instability_deg_h),
        bias_correlation_time: g.bias_correlation_time_s,
        lsb: deg(g.lsb_deg_s),
        range: deg(g.range_deg_s),
        period: fsw_period,
        ..RateGyroConfig::default()
    }
}

fn star_tracker(st: &edge::StarTracker) -> StarTrackerConfig {
    StarTrackerConfig {
        cross_boresight_noise: arcsec(st.noise_arcsec),
        about_boresight_noise: arcsec(st.about_boresight_noise_arcsec.unwrap_or(st.noise_arcsec)),
        bias: v3(st.bias_arcsec.map(arcsec)),
        sun_exclusion: deg(st.sun_exclusion_deg),
        earth_limb_exclusion: deg(st.earth_limb_exclusion_deg),
        moon_exclusion: deg(st.moon_exclusion_deg),
        max_rate: deg(st.max_rate_deg_s),
        period: 1.0 / st.update_rate_hz,
        latency: st.latency_s,
        ..StarTrackerConfig::default()
    }
}

fn sensors(x: &Sensors, fsw_period: f64, wheels: &[edge::Wheel]) -> aocs_plant::plant::SensorSuiteConfig {
    let mut suite = aocs_plant::plant::SensorSuiteConfig::default();
    suite.rate_gyros.extend(x.gyro.iter().map(|g| rate_gyro(g, fsw_period)));
    suite.star_trackers.extend(x.star_tracker.iter().map(star_tracker));
    if let Some(ss) = &x.sun_sensor {
        suite.fine_sun_sensors.push(FineSunSensorConfig {
            sensor_from_body: sensor_from_body(&v3(ss.boresight)),
            misalignment: v3(ss.misalignment_deg.map(deg)),
            field_of_view: deg(ss.fov_deg),
            channel: ChannelConfig { noise: deg(ss.noise_deg), lsb: deg(ss.lsb_deg), ..ChannelConfig::IDEAL },
            ..FineSunSensorConfig::default()
        });
    }
    if let Some(cs) = &x.coarse_sun_sensor {
        for n in COARSE_SUN_NORMALS {
            suite.coarse_sun_sensors.push(CoarseSunSensorConfig {
                normal: v3(n),
                field_of_view: deg(90.0),
                min_illumination: 0.5,
                channel: ChannelConfig { noise: deg(cs.noise_deg), ..ChannelConfig::IDEAL },
                ..CoarseSunSensorConfig::default()
            });
        }
    }
    if let Some(es) = &x.earth_sensor {
        let axis = ChannelConfig { noise: deg(es.noise_deg), lsb: deg(es.lsb_deg), ..ChannelConfig::IDEAL };
        suite.earth_sensors.push(EarthSensorConfig {
            misalignment: v3(es.misalignment_deg.map(deg)),
            roll: axis,
            pitch: axis,
            period: fsw_period,
            ..EarthSensorConfig::default()
        });
    }
    if let Some(m) = &x.magnetometer {
        let axis = ChannelConfig {
            noise: nanotesla(m.noise_nt),
            lsb: nanotesla(m.lsb_nt),
            range: 65e-6,
            ..ChannelConfig::IDEAL
        };
        suite.magnetometers.push(MagnetometerConfig {
            misalignment: v3(m.misalignment_deg.map(deg)),
            axes: [axis; 3],
            ..MagnetometerConfig::default()
        });
    }
    suite.tachometers = wheels.iter().enumerate().map(|(i, w)| tachometer(i, w.tachometer_counts_per_rev)).collect();
    suite
}

/// The apogee engine: thrust along its nominal direction turned by the misalignment,
/// applied at `position_m` (a misaligned thrust line gives the disturbance torque the
/// apogee-boost mode must hold against, Sidi §1.2.1).
fn engine(e: &edge::Engine) -> PlantEngineConfig {
    PlantEngineConfig {
        engine: EngineConfig {
            thrust: e.thrust_n,
            application_point_body: v3(e.position_m),
            nominal_direction_body: v3(e.direction).normalize(),
            misalignment_angle: deg(e.misalignment_deg),
            misalignment_azimuth: deg(e.misalignment_azimuth_deg),
        },
        isp: e.isp_s,
    }
}

/// The residual dipole as a rod along it, or `None` when off or zero [A·m²].
pub fn residual_rod(s: &ScenarioFile) -> Option<TorquerConfig> {
    let m = v3(s.spacecraft.residual_dipole_am2);
    (s.orbit.magnetic && m.norm() > 0.0).then(|| TorquerConfig { axis_body: m.normalize(), max_dipole: m.norm() })
}

fn environment(s: &ScenarioFile) -> aocs_plant::plant::EnvironmentConfig {
    let (sc, o) = (&s.spacecraft, &s.orbit);
    let magnetic = o.magnetic || !sc.torquers.is_empty() || sc.sensors.magnetometer.is_some();
    let surfaces = if o.solar_pressure.is_on() && sc.srp_area_m2 > 0.0 {
        // One sun-facing flat plate whose centre of pressure is offset from the CoM.
        let offset = v3(sc.srp_cp_offset_m);
        vec![Surface {
            area: sc.srp_area_m2,
            normal_body: -Vector3::x(),
            centre_body: offset,
            reflectivity: 0.0,
            drag_coefficient: 0.0,
        }]
    } else {
        Vec::new()
    };
    aocs_plant::plant::EnvironmentConfig {
        gravity_gradient: o.gravity_gradient,
        magnetic_field: if magnetic {
            MagneticFieldModel::TiltedDipole(TiltedDipoleConfig::default())
        } else {
            MagneticFieldModel::Off
        },
        solar_pressure: !surfaces.is_empty(),
        surfaces,
        constant_torque: v3(sc.disturbance_torque_nm),
        ..aocs_plant::plant::EnvironmentConfig::default()
    }
}

/// The plant of scenario `s` with noise seed `seed`.
///
/// # Errors
/// An orbit the plant's element conversion rejects (the scenario checks catch the rest).
pub fn plant_config(s: &ScenarioFile, seed: u64) -> Result<PlantConfig, PlantConfigError> {
    let sc = &s.spacecraft;
    let fsw_period = 1.0 / s.sim.fsw_rate_hz;
    let orbit = orbit(&s.orbit, sc.mass_kg)?;
    let mut config = PlantConfig::new(body(sc), orbit);
    config.environment = environment(s);
    config.wheel_drives = sc.wheels.iter().map(wheel_drive).collect();
    config.appendages = sc.appendages.iter().map(appendage).collect();
    config.tanks = sc.tanks.iter().map(tank).collect();
    config.thrusters = sc
        .thrusters
        .iter()
        .map(|t| ThrusterConfig {
            position_body: v3(t.position_m),
            direction_body: v3(t.direction).normalize(),
            force: t.force_n,
            isp: t.isp_s,
        })
        .collect();
    config.torquers = sc
        .torquers
        .iter()
        .map(|t| TorquerConfig { axis_body: v3(t.axis).normalize(), max_dipole: t.max_dipole_am2 })
        .chain(residual_rod(s))
        .collect();
    config.engine = sc.engine.as_ref().map(engine);
    config.standard_gravity = STANDARD_GRAVITY_M_S2;
    config.sensors = sensors(&sc.sensors, fsw_period, &sc.wheels);
    config.seed = seed;
    Ok(config)
}
