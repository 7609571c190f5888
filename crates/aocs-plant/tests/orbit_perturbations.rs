//! Third-body and solar-radiation-pressure perturbations (Sidi §2.8.3, §2.8.4, §2.9.4).

use aocs_plant::eclipse::ShadowModel;
use aocs_plant::ephemeris::{AU, MOON_DISTANCE, MU_MOON, MU_SUN, sun_direction};
use aocs_plant::orbit::{
    CentralBody, Cowell, CowellConfig, DragConfig, OrbitState, Perturbations, SrpConfig, ThrustInput,
    drag_acceleration, srp_acceleration, third_body_acceleration,
};
use aocs_plant::plant::ExponentialAtmosphere;
use nalgebra::Vector3;

const MU: f64 = 3.986e14;

#[test]
fn sidi_2_8_3_third_body_strengths_and_tidal_form() {
    // Sidi §2.8.3: mu_p/r_p^3 = 8.6e-14 (moon) and 3.96e-14 s^-2 (sun); derived 8.63e-14,
    // 3.964e-14.
    let k_moon = MU_MOON / MOON_DISTANCE.powi(3);
    let k_sun = MU_SUN / AU.powi(3);
    assert!((k_moon / 8.63e-14 - 1.0).abs() < 0.005, "{k_moon:e}");
    assert!((k_sun / 3.964e-14 - 1.0).abs() < 0.005, "{k_sun:e}");
    // Exact Eq. 2.8.16 against its expansion in e = r/r_p (Eq. 2.8.19-2.8.21): along the
    // line to the body 2kr(1 + 1.5e), across it -kr(1 - 1.5e^2) with a component
    // -1.5kre toward the body.
    let r = 42_164e3;
    let e = r / MOON_DISTANCE;
    let moon = Vector3::new(MOON_DISTANCE, 0.0, 0.0);
    let along = third_body_acceleration(&Vector3::new(r, 0.0, 0.0), &moon, MU_MOON);
    let across = third_body_acceleration(&Vector3::new(0.0, r, 0.0), &moon, MU_MOON);
    assert!((along.x / (2.0 * k_moon * r * (1.0 + 1.5 * e)) - 1.0).abs() < 3.0 * e * e, "{along:?}");
    assert!((across.y / (-k_moon * r * (1.0 - 1.5 * e * e)) - 1.0).abs() < 2.0 * e.powi(4), "{across:?}");
    assert!((across.x / (-1.5 * k_moon * r * e) - 1.0).abs() < 2.0 * e * e, "{across:?}");
    assert!(along.y.abs() < 1e-20);
}

fn srp() -> SrpConfig {
    // §2.9.4 example: C_P = 1.5, A = 10 m^2, M = 1,500 kg, P = 4.5e-6 N/m^2.
    SrpConfig { area: 10.0, pressure_coefficient: 1.5, pressure_at_1au: 4.5e-6, shadow: ShadowModel::Conical }
}

#[test]
fn srp_points_away_from_the_sun_scales_with_distance_and_is_off_in_shadow() {
    let sun = Vector3::new(AU, 0.0, 0.0);
    let re = 6_378e3;
    let a = srp_acceleration(&Vector3::new(0.0, 42_164e3, 0.0), &sun, 1500.0, &srp(), re);
    let sigma = 1.5 * 10.0 / 1500.0 * 4.5e-6;
    assert!((a.norm() / sigma - 1.0).abs() < 1e-3, "{a:?}");
    assert!(a.normalize().dot(&-Vector3::x()) > 0.9999);
    let far = srp_acceleration(&Vector3::new(0.0, 42_164e3, 0.0), &(2.0 * sun), 1500.0, &srp(), re);
    assert!((far.norm() / (sigma / 4.0) - 1.0).abs() < 1e-6);
    let shadow = srp_acceleration(&Vector3::new(-7e6, 0.0, 0.0), &sun, 1500.0, &srp(), re);
    assert_eq!(shadow, Vector3::zeros());
}

#[test]
fn sidi_2_9_4_srp_drives_the_geo_eccentricity_vector_at_3_sigma_over_2_n_a() {
    // Eq. 2.9.40: |de/dt| = (3/2) sigma/(n a), perpendicular to the sun line, 90 deg ahead
    // of it (S is the earth-to-sun direction, though the text calls it sun-earth), with
    // sigma the in-equator part of the SRP acceleration: at the June solstice (no GEO
    // eclipses) it is scaled by cos(declination) = 0.917 and by (1 AU/d)^2 = 0.968 for
    // the aphelion distance.
    let a: f64 = 42_164.2e3;
    let n = (MU / a.powi(3)).sqrt();
    let epoch = 171.0 * 86_400.0;
    let start = OrbitState::new(Vector3::new(a, 0.0, 0.0), Vector3::new(0.0, n * a, 0.0));
    let body = CentralBody { mu: MU, radius: 6_378_140.0, j2: 0.0 };
    let config = |srp_on: bool| CowellConfig {
        body,
        perturbations: Perturbations { srp: srp_on.then(srp), ..Perturbations::default() },
        epoch,
        initial: start,
        initial_mass: 1500.0,
    };
    let eccentricity_vector = |s: &OrbitState| {
        let (r, v) = (s.position, s.velocity);
        ((v.norm_squared() - MU / r.norm()) * r - r.dot(&v) * v) / MU
    };
    let days: f64 = 10.0;
    let dt = 60.0;
    let steps = (days * 86_164.1 / dt).round() as usize;
    let mut with = Cowell::try_new(config(true)).unwrap();
    let mut without = Cowell::try_new(config(false)).unwrap();
    for _ in 0..steps {
        with.step(dt, &ThrustInput::default());
        without.step(dt, &ThrustInput::default());
    }
    let de = eccentricity_vector(&with.state()) - eccentricity_vector(&without.state());
    let sun = aocs_plant::ephemeris::sun_position(epoch + 0.5 * days * 86_400.0);
    let in_equator = sun.xy().norm() / sun.norm() * (AU / sun.norm()).powi(2);
    let sigma = 1.5 * 10.0 / 1500.0 * 4.5e-6 * in_equator;
    let rate = 1.5 * sigma / (n * a);
    // The sun turns 9.86 deg in 10 days: the chord of the e-vector arc is 2 sin(x/2)/x of it.
    let turn = (0.9856 * days).to_radians();
    let expected = rate * steps as f64 * dt * 2.0 * (turn / 2.0).sin() / turn;
    println!("SRP e-vector drift {:e} over {days} days, Eq. 2.9.40 {expected:e}", de.norm());
    assert!((de.norm() / expected - 1.0).abs() < 0.02);
    let mid_sun = sun_direction(epoch + 0.5 * days * 86_400.0);
    let ahead = Vector3::new(-mid_sun.y, mid_sun.x, 0.0).normalize();
    assert!(de.normalize().dot(&ahead) > 10f64.to_radians().cos(), "direction {de:?} vs {ahead:?}");
}

#[test]
fn cowell_adds_each_switched_perturbation() {
    let r = Vector3::new(42_164.2e3, 1.0e6, 2.0e5);
    let start = OrbitState::new(r, Vector3::new(0.0, 3_074.7, 0.0));
    let body = CentralBody::SIDI;
    let epoch = 1.0e8;
    let cowell = |perturbations| {
        Cowell::try_new(CowellConfig { body, perturbations, epoch, initial: start, initial_mass: 1500.0 }).unwrap()
    };
    let drag = DragConfig {
        area: 10.0,
        drag_coefficient: 2.2,
        atmosphere: ExponentialAtmosphere { reference_density: 1e-18, reference_altitude: 0.0, scale_height: 1e9 },
    };
    let all = Perturbations { j2: true, sun: true, moon: true, srp: Some(srp()), drag: Some(drag) };
    let t = 100.0;
    let total = cowell(all).perturbing_acceleration(t, &start, 1500.0);
    let sun = aocs_plant::ephemeris::sun_position(epoch + t);
    let moon = aocs_plant::ephemeris::moon_position(epoch + t);
    let expected = aocs_plant::orbit::j2_acceleration(&r, &body)
        + third_body_acceleration(&r, &sun, MU_SUN)
        + third_body_acceleration(&r, &moon, MU_MOON)
        + srp_acceleration(&r, &sun, 1500.0, &srp(), body.radius)
        + drag_acceleration(&r, &start.velocity, 1500.0, &drag, body.radius);
    assert!((total - expected).norm() < 1e-20, "{total:?} vs {expected:?}");
    assert_eq!(cowell(Perturbations::default()).perturbing_acceleration(t, &start, 1500.0), Vector3::zeros());
    let bad = SrpConfig { pressure_coefficient: 2.5, ..srp() };
    let config = CowellConfig {
        body,
        perturbations: Perturbations { srp: Some(bad), ..Perturbations::default() },
        epoch,
        initial: start,
        initial_mass: 1500.0,
    };
    assert_eq!(Cowell::try_new(config).unwrap_err().parameter, "pressure_coefficient");
    let bad = Perturbations { drag: Some(DragConfig { area: -1.0, ..drag }), ..Perturbations::default() };
    assert_eq!(Cowell::try_new(CowellConfig { perturbations: bad, ..config }).unwrap_err().parameter, "drag.area");
}
