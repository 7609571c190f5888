//! Atmospheric drag on the orbit: the decay of a circular orbit against Sidi Eq. 2.7.17
//! (Example 2.7.1) and the drag make-up propellant of §3.3.3 (Eq. 3.3.8).

use aocs_plant::environment::{EARTH_ROTATION_RATE, circular_orbit_decay_rate};
use aocs_plant::orbit::{
    CentralBody, Cowell, CowellConfig, DragConfig, Elements, OrbitState, Perturbations, ThrustInput,
};
use aocs_plant::plant::ExponentialAtmosphere;

const BODY: CentralBody = CentralBody { j2: 0.0, ..CentralBody::SIDI };
const CD: f64 = 2.2;
const AREA: f64 = 4.0;
const MASS: f64 = 500.0;
/// Sidi's year in §3.3.3, 3,600 × 24 × 365 s.
const YEAR: f64 = 3_600.0 * 24.0 * 365.0;

/// A constant density `density` [kg/m³], as Example 2.7.1 assumes: a scale height of
/// 10¹² m changes it by 10⁻⁹ over the few kilometres of decay.
fn constant(density: f64) -> DragConfig {
    let atmosphere = ExponentialAtmosphere { reference_density: density, reference_altitude: 0.0, scale_height: 1e12 };
    DragConfig { area: AREA, drag_coefficient: CD, atmosphere }
}

/// A drag-only propagator on the circular orbit of altitude `altitude` \[m\] and
/// inclination `inclination` \[deg\].
fn circular(altitude: f64, inclination: f64, drag: DragConfig) -> Cowell {
    let a = BODY.radius + altitude;
    let elements = Elements::try_from_true_anomaly(a, 0.0, inclination.to_radians(), 0.0, 0.0, 0.0).unwrap();
    let perturbations = Perturbations { drag: Some(drag), ..Perturbations::default() };
    let initial = elements.to_state(BODY.mu);
    Cowell::try_new(CowellConfig { body: BODY, perturbations, epoch: 0.0, initial, initial_mass: MASS }).unwrap()
}

/// Osculating semi-major axis from the energy v²/2 − μ/r = −μ/(2a) (Sidi Eq. 2.4.19) \[m\].
fn semi_major_axis(s: &OrbitState) -> f64 {
    1.0 / (2.0 / s.position.norm() - s.velocity.norm_squared() / BODY.mu)
}

/// RK4 step \[s\]: at 400 km the integrator's own drift of a is 0.1 m in 10 days (8 m
/// with 30 s steps), against a drag decay of kilometres.
const STEP: f64 = 10.0;

/// The decay of the semi-major axis \[m\] over `days` of [`STEP`]s, and the time \[s\].
fn decay(cowell: &mut Cowell, days: f64) -> (f64, f64) {
    let dt = STEP;
    let a0 = semi_major_axis(&cowell.state());
    let steps = (days * 86_400.0 / dt).round() as usize;
    for _ in 0..steps {
        cowell.step(dt, &ThrustInput::default());
    }
    (semi_major_axis(&cowell.state()) - a0, steps as f64 * dt)
}

/// Eq. 2.7.17 integrated at constant density, da/dt = −k √a: √a = √a₀ − k t / 2, so
/// the decay over `t` \[s\] from `a0` \[m\] for the rate `rate0` [m/s] at `a0`.
fn integrated_decay(a0: f64, rate0: f64, t: f64) -> f64 {
    let k = -rate0 / a0.sqrt();
    (a0.sqrt() - 0.5 * k * t).powi(2) - a0
}

#[test]
fn sidi_example_2_7_1_a_400_km_polar_orbit_decays_at_eq_2_7_17() {
    // On a polar orbit the atmosphere's rotation, ω_E × r, is normal to the orbit plane:
    // the along-track velocity relative to the air is the inertial v of the example and
    // |v_rel| exceeds it by at most (ω_E r / v)² / 2 = 0.2 %.
    let density = 3e-12;
    let mut cowell = circular(400e3, 90.0, constant(density));
    let a0 = semi_major_axis(&cowell.state());
    let (da, t) = decay(&mut cowell, 10.0);
    let rate0 = circular_orbit_decay_rate(density, a0, BODY.mu, CD, AREA, MASS);
    let expected = integrated_decay(a0, rate0, t);
    println!("400 km polar: decay {da:.1} m in 10 days, Eq. 2.7.17 {expected:.1} m ({:.2} m/day)", rate0 * 86_400.0);
    assert!((da / expected - 1.0).abs() < 0.02, "{da} vs {expected}");
}

#[test]
fn an_exponential_atmosphere_decays_at_eq_2_7_17_for_the_density_at_the_mean_altitude() {
    // H = 60 km from 3e-12 kg/m³ at 400 km, polar: over 2 days the orbit drops ~480 m and
    // the density rises 0.8 %; Eq. 2.7.17 at the mean semi-major axis and its density.
    let atmosphere = ExponentialAtmosphere { reference_density: 3e-12, reference_altitude: 400e3, scale_height: 60e3 };
    let mut cowell = circular(400e3, 90.0, DragConfig { atmosphere, ..constant(0.0) });
    let a0 = semi_major_axis(&cowell.state());
    let (da, t) = decay(&mut cowell, 2.0);
    let mean = a0 + 0.5 * da;
    let density = atmosphere.density(mean - BODY.radius);
    let expected = circular_orbit_decay_rate(density, mean, BODY.mu, CD, AREA, MASS) * t;
    println!("400 km polar, H = 60 km: decay {da:.2} m in 2 days, Eq. 2.7.17 at the mean altitude {expected:.2} m");
    assert!((da / expected - 1.0).abs() < 0.02, "{da} vs {expected}");
}

#[test]
fn an_equatorial_orbit_decays_slower_by_the_atmosphere_rotation() {
    // Prograde in the equator the air moves with the spacecraft at ω_E r: the along-track
    // relative speed is v − ω_E r, and Eq. 2.7.17 scales by (1 − ω_E r / v)² = 0.875.
    let density = 3e-12;
    let mut cowell = circular(400e3, 0.0, constant(density));
    let a0 = semi_major_axis(&cowell.state());
    let (da, t) = decay(&mut cowell, 10.0);
    let ratio = 1.0 - EARTH_ROTATION_RATE * a0 / (BODY.mu / a0).sqrt();
    let rate0 = circular_orbit_decay_rate(density, a0, BODY.mu, CD, AREA, MASS) * ratio * ratio;
    let expected = integrated_decay(a0, rate0, t);
    println!("400 km equatorial: decay {da:.1} m in 10 days, Eq. 2.7.17 x {:.4}: {expected:.1} m", ratio * ratio);
    assert!((da / expected - 1.0).abs() < 0.02, "{da} vs {expected}");
}

/// Standard gravity and specific impulse of the §3.3.3 example [m/s², s].
const G: f64 = 9.81;
const ISP: f64 = 250.0;

/// The §3.3.3 satellite: 450 km circular and polar, with the constant density that makes
/// F_d = ½ ρ v² C_d S (Example 2.7.1) 10⁻³ N at the circular speed v.
fn section_3_3_3() -> Cowell {
    let a = BODY.radius + 450e3;
    let density = 2.0 * 1e-3 / (CD * AREA * BODY.mu / a);
    circular(450e3, 90.0, constant(density))
}

#[test]
fn sidi_3_3_3_drag_make_up_from_the_decay_rate_is_12_8_kg_per_year() {
    // The decay over 5 days, converted to the tangential Δv that restores it (Eq. 2.7.11
    // on a circular orbit, da = 2 Δv / n), per year, and to propellant by Eq. 3.3.7.
    // Sidi prints 12.8 kg/yr for 10⁻³ N × 3,600 × 24 × 365 s / (9.81 × 250 s) = 12.86:
    // the propellant is held to 1 % of that and to the book's last printed digit.
    let mut cowell = section_3_3_3();
    let a0 = semi_major_axis(&cowell.state());
    let (da, t) = decay(&mut cowell, 5.0);
    let dv_per_year = -da * (BODY.mu / a0.powi(3)).sqrt() / 2.0 * YEAR / t;
    let propellant = MASS * dv_per_year / (G * ISP);
    let book = 1e-3 * YEAR / (G * ISP);
    println!("450 km, F_d = 1e-3 N: decay {da:.1} m in 5 days, make-up {propellant:.3} kg/yr (Eq. 3.3.8 {book:.3})");
    assert!((propellant / book - 1.0).abs() < 0.01, "{propellant} vs {book}");
    assert!((propellant - 12.8).abs() < 0.1, "{propellant}");
}

#[test]
fn sidi_3_3_3_thrust_against_drag_for_a_year_burns_12_8_kg_and_holds_the_orbit() {
    // Each step a thrust cancels the drag force at its start, F = −m a_D with the
    // current mass, drawing ṁ = |F| / (g I_sp) (Eq. C.2.1); a year of it burns Eq. 3.3.8's
    // propellant, to the same tolerance as above, and the orbit keeps its altitude.
    let mut cowell = section_3_3_3();
    let a0 = semi_major_axis(&cowell.state());
    let dt = STEP;
    for _ in 0..(YEAR / dt).round() as usize {
        let (state, mass) = (cowell.state(), cowell.mass());
        let force = -mass * cowell.perturbing_acceleration(cowell.time(), &state, mass);
        cowell.step(dt, &ThrustInput { force, mass_flow: force.norm() / (G * ISP) });
    }
    let propellant = MASS - cowell.mass();
    let book = 1e-3 * YEAR / (G * ISP);
    let da = semi_major_axis(&cowell.state()) - a0;
    println!("450 km make-up for a year: {propellant:.3} kg (Eq. 3.3.8 {book:.3}), a changed by {da:.1} m");
    assert!((propellant / book - 1.0).abs() < 0.01, "{propellant} vs {book}");
    assert!((propellant - 12.8).abs() < 0.1, "{propellant}");
    assert!(da.abs() < 1e3, "{da}");
}
