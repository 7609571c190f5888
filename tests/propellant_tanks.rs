//! `[[spacecraft.tanks]]` in the closed loop: the propellant the thrusters use comes out
//! of the tank, and the plant's mass, centre of mass and inertia follow it by the
//! parallel-axis theorem, while the flight software (which keeps the scenario's inertia)
//! holds the attitude through the change.

mod closed_loop_support;

use aocs::scenario::edge_structure::Tank;
use closed_loop_support::{run, shipped};
use nalgebra::{Matrix3, Vector3};

/// `S(d) = |d|² E − d dᵀ`: a unit point mass at `d` about the origin [m²].
fn point(d: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * d.norm_squared() - d * d.transpose()
}

/// The centre of mass and the inertia about the initial centre of mass [m, kg·m²] of a
/// spacecraft of `mass` [kg] and inertia `j` whose spherical tank of `radius` at `r` has
/// given `used` kg: the propellant's part, `S(r) + 2/5 a² E` per kg, shrinks with the
/// load and the centre of mass moves away from the tank.
fn after_use(j: &Matrix3<f64>, mass: f64, r: &Vector3<f64>, radius: f64, used: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let per_kg = point(r) + Matrix3::identity() * (0.4 * radius * radius);
    let m = mass - used;
    let c = -r * used / m;
    (c, j - per_kg * used - point(&c) * m)
}

#[test]
fn the_tank_empties_and_the_inertia_follows_the_parallel_axis_theorem() {
    // thruster_hold_pwpf's three-axis hold on six thrusters, 10 kg of its 200 kg in a
    // tank 0.3 m off the centre of mass.
    let mut s = shipped("thruster_hold_pwpf");
    let r = Vector3::new(0.3, -0.1, 0.2);
    let (radius, load) = (0.15, 10.0);
    s.edge.spacecraft.tanks =
        vec![Tank { position_m: r.into(), capacity_kg: 12.0, propellant_kg: load, radius_m: radius, slosh: None }];
    let mass = s.edge.spacecraft.mass_kg;
    let j = Matrix3::from_fn(|a, b| s.edge.spacecraft.inertia_kg_m2[a][b]);
    let mut used = 0.0;
    let h = run(&s, 600.0, |h, _, _| used += h.plant().thruster_pulses().iter().map(|p| p.propellant).sum::<f64>());
    let plant = h.plant();
    let left = plant.propellant().unwrap();
    assert!(used > 1e-3, "the hold uses {used} kg");
    assert!((load - left - used).abs() < 1e-12, "left {left} kg after {used} kg");
    assert!((plant.mass() - (mass - used)).abs() < 1e-9);
    let (c, expected) = after_use(&j, mass, &r, radius, used);
    assert!((plant.centre_of_mass() - c).norm() < 1e-12 * r.norm(), "{:?} vs {c:?}", plant.centre_of_mass());
    let relative = (plant.inertia() - expected).amax() / j.amax();
    assert!(relative < 1e-9, "inertia off by {relative:.2e}: {} vs {expected}", plant.inertia());
    // The hold still holds: the 0.1 deg pointing of the scenario's [pass].
    let target = h.last_output().telemetry.target;
    let error = h.true_attitude().error_to(&target).angle().to_degrees();
    assert!(error < 0.1, "{error} deg");
}

#[test]
fn geo_mission_s_inertia_after_the_three_boosts_is_the_tank_model_s_and_it_still_points() {
    // geo_mission's 2500 kg at separation with its propellant in one tank 0.3 m along
    // +X_B, the engine's thrust line, from the centre of mass (off that line the moving
    // centre of mass would turn the 420 N into a torque beyond the thrusters' 10 N m):
    // the three apogee burns (490, 490, 498 m/s at I_sp 320 s, about 940 kg by the
    // rocket equation) and the thrusters draw from it.
    let mut s = shipped("geo_mission");
    let r = Vector3::new(0.3, 0.0, 0.0);
    let (radius, load) = (0.6, 1100.0);
    s.edge.spacecraft.tanks =
        vec![Tank { position_m: r.into(), capacity_kg: 1200.0, propellant_kg: load, radius_m: radius, slosh: None }];
    let mass = s.edge.spacecraft.mass_kg;
    let j = Matrix3::from_fn(|a, b| s.edge.spacecraft.inertia_kg_m2[a][b]);
    let h = run(&s, s.edge.sim.duration_s, |_, _, _| {});
    let plant = h.plant();
    let used = load - plant.propellant().unwrap();
    let dv = 490.0 + 490.0 + 498.0;
    let rocket = mass * (1.0 - (-dv / (320.0 * 9.80665_f64)).exp());
    println!("used {used:.3} kg (rocket equation for the burns {rocket:.3} kg)");
    assert!(used > rocket && used < 1.05 * rocket, "{used} kg");
    assert!((plant.mass() - (mass - used)).abs() < 1e-9 * mass);
    let (c, expected) = after_use(&j, mass, &r, radius, used);
    assert!((plant.centre_of_mass() - c).norm() < 1e-12 * r.norm(), "{:?} vs {c:?}", plant.centre_of_mass());
    let relative = (plant.inertia() - expected).amax() / j.amax();
    assert!(relative < 1e-9, "inertia off by {relative:.2e}: {} vs {expected}", plant.inertia());
    // The flight software keeps its separation inertia and still reaches normal mode
    // within the scenario's 0.2 deg.
    let tm = h.last_output().telemetry;
    assert_eq!(tm.mode, aocs::fsw::modes::ModeId::Normal);
    let error = h.true_attitude().error_to(&tm.target).angle().to_degrees();
    assert!(error < 0.2, "{error} deg");
}
