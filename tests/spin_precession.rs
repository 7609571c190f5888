//! Reasenberg TM98-05 precession by gas-jet kicks against the plant's full rigid-body
//! dynamics: I₃/I₁ = 1.25, θ₀ = 45°, P = 7,200 s (the memo's worked case).

use aocs_fsw::spin::precession::{
    Kick, MAX_JETS, PairCycle, PrecessionConfig, PrecessionPlan, PrecessionPlanner, PrecessionRequest, Scheme,
    body_components,
};
use aocs_plant::dynamics::rigid_body::{RigidBody, RigidBodyConfig, inertia_tensor};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

const I1: f64 = 1000.0;
const I3: f64 = 1250.0;
const P: f64 = 7200.0;
const THETA0: f64 = PI / 4.0;
/// Burn duration of one kick, centred on its epoch [s].
const BURN: f64 = 1.0;
/// Largest coast step [s].
const COAST: f64 = 10.0;

fn spin_rate() -> f64 {
    2.0 * PI / P
}

/// Tangent basis (ê_θ, ê_φ) at the unit vector `z` (θ from the inertial Z = sun).
fn tangent_basis(z: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let e_phi = Vector3::z().cross(z).normalize();
    (e_phi.cross(z), e_phi)
}

/// Spin phase ψ of body X' from the node line X'' = ê_φ about Z'.
fn spin_phase(a_bi: &Matrix3<f64>) -> f64 {
    let (x, z) = (a_bi.row(0).transpose(), a_bi.row(2).transpose());
    let (_, e_phi) = tangent_basis(&z);
    let node_y = z.cross(&e_phi);
    x.dot(&node_y).atan2(x.dot(&e_phi))
}

/// A spinner with Z' at (θ₀, φ = 0), spin phase `psi`, no nutation.
fn spinner(psi: f64) -> RigidBody {
    let z = Vector3::new(THETA0.sin(), 0.0, THETA0.cos());
    let (e_theta, e_phi) = tangent_basis(&z);
    let x = -psi.sin() * e_theta + psi.cos() * e_phi;
    let y = -psi.cos() * e_theta - psi.sin() * e_phi;
    let active = Matrix3::from_columns(&[x, y, z]);
    RigidBody::try_new(RigidBodyConfig {
        inertia: inertia_tensor(I1, I1, I3, 0.0, 0.0, 0.0),
        initial_attitude: UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(active)),
        initial_rate: Vector3::new(0.0, 0.0, spin_rate()),
        ..RigidBodyConfig::default()
    })
    .unwrap()
}

fn spin_axis(body: &RigidBody) -> Vector3<f64> {
    body.dcm_body_from_inertial().row(2).transpose()
}

fn momentum_direction(body: &RigidBody) -> Vector3<f64> {
    body.angular_momentum_inertial().normalize()
}

/// Coasts to the absolute time `t_end` [s] with steps no longer than [`COAST`].
fn coast_to(body: &mut RigidBody, t_end: f64) {
    while body.time() < t_end - 1e-9 {
        let dt = (t_end - body.time()).min(COAST);
        body.step(dt, &[], &Vector3::zeros());
    }
}

/// Applies the inertial torque impulse `m` [N·m·s] as a constant inertial torque over
/// [`BURN`] centred on `epoch`, returning the body components at mid-burn.
fn kick(body: &mut RigidBody, epoch: f64, m: &Vector3<f64>) -> Vector3<f64> {
    coast_to(body, epoch - 0.5 * BURN);
    let mut body_at_mid = Vector3::zeros();
    for i in 0..10 {
        let a_bi = body.dcm_body_from_inertial();
        if i == 5 {
            body_at_mid = a_bi * m;
        }
        let torque = a_bi * m / BURN;
        body.step(BURN / 10.0, &[], &torque);
    }
    body_at_mid
}

/// The planner's tangent-plane impulse as an inertial vector in the basis at `z`.
fn inertial(k: &Kick, z: &Vector3<f64>) -> Vector3<f64> {
    let (e_theta, e_phi) = tangent_basis(z);
    k.impulse[0] * e_theta + k.impulse[1] * e_phi
}

fn planner() -> PrecessionPlanner {
    let mut jets = [[0.0; 2]; MAX_JETS];
    for (k, jet) in jets.iter_mut().take(5).enumerate() {
        let angle = k as f64 * 2.0 * PI / 5.0;
        *jet = [0.02 * angle.cos(), 0.02 * angle.sin()];
    }
    PrecessionPlanner::try_new(PrecessionConfig {
        transverse_inertia: I1,
        spin_inertia: I3,
        spin_rate: spin_rate(),
        jets,
        jet_count: 5,
        minimum_on_time: 0.02,
    })
    .unwrap()
}

fn angle(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.cross(b).norm().atan2(a.dot(b))
}

fn phi(v: &Vector3<f64>) -> f64 {
    v.y.atan2(v.x)
}

#[test]
fn reasenberg_single_kick_cones_at_a_and_moves_h_along_e_phi() {
    let a = I3 / I1 * spin_rate();
    let rho = 0.005;
    let m0 = rho * I1 * a;
    let mut body = spinner(0.0);
    let z0 = spin_axis(&body);
    let (_, e_phi) = tangent_basis(&z0);
    kick(&mut body, 0.5 * BURN, &(m0 * e_phi));
    let h = momentum_direction(&body);
    // H moved by the arc M₀/(I₁ a) along ê_φ: Δφ = M₀/(I₁ a sin θ₀).
    let arc = angle(&z0, &h);
    assert!((arc - rho).abs() < 1e-3 * rho, "arc {arc}");
    let dphi = phi(&h) - phi(&z0);
    assert!((dphi - m0 / (I1 * a * THETA0.sin())).abs() < 1e-3 * dphi.abs(), "dphi {dphi}");
    assert!(((h - z0).normalize().dot(&e_phi) - 1.0).abs() < 1e-3);
    // Z' cones about H at radius ρ and at the inertial rate a.
    let (u, v) = tangent_basis(&h);
    let phase = |z: &Vector3<f64>| z.dot(&v).atan2(z.dot(&u));
    let t0 = body.time();
    let start = phase(&spin_axis(&body));
    let mut unwrapped = 0.0;
    let mut last = start;
    let samples = 400;
    let span = 2.0 * PI / a;
    for i in 1..=samples {
        coast_to(&mut body, t0 + span * i as f64 / samples as f64);
        let z = spin_axis(&body);
        assert!((angle(&z, &h) - rho).abs() < 1e-3 * rho);
        let p = phase(&z);
        unwrapped += aocs_fsw::attitude::wrap_pi(p - last);
        last = p;
    }
    let rate = unwrapped / (body.time() - t0);
    println!("single kick: arc/rho = {:.6}, cone rate / a = {:.6}", arc / rho, rate / a);
    assert!((rate - a).abs() < 1e-3 * a, "rate {rate} vs {a}");
}

fn run_pair(kappa: f64) -> (f64, f64, f64, PrecessionPlan) {
    let request = PrecessionRequest {
        cone_angle: THETA0,
        phase: 0.5 * PI,
        scheme: Scheme::KickPair {
            separation: kappa,
            precession_per_pair: 0.5f64.to_radians(),
            cycle: PairCycle::EveryRotation,
        },
    };
    let plan = planner().plan(&request).unwrap();
    let first = plan.kicks()[0];
    let mut body = spinner(first.spin_phase);
    assert!((spin_phase(&body.dcm_body_from_inertial()) - first.spin_phase).abs() < 1e-12);
    let z0 = spin_axis(&body);
    let mut body_error: f64 = 0.0;
    for k in plan.kicks() {
        // Both kicks of the pair in the tangent basis at the pair's first kick.
        let m = inertial(k, &z0);
        let mid = kick(&mut body, 0.5 * BURN + k.time, &m);
        let predicted = body_components(k.impulse, k.spin_phase);
        let norm = m.norm();
        body_error = body_error.max(((mid.x - predicted[0]).powi(2) + (mid.y - predicted[1]).powi(2)).sqrt() / norm);
    }
    let end = body.time() + P;
    coast_to(&mut body, end);
    let z = spin_axis(&body);
    let residual = angle(&z, &momentum_direction(&body));
    let precession = phi(&z) - phi(&z0);
    (precession, residual, body_error, plan)
}

#[test]
fn reasenberg_scheme_b_pair_precesses_by_the_commanded_step() {
    for kappa in [0.1, 0.25, 0.4] {
        let (precession, residual, body_error, plan) = run_pair(kappa);
        let step = 0.5f64.to_radians();
        println!(
            "scheme B kappa {kappa}: precession {:.6} deg, residual nutation {:.3e} of rho, body-axis prediction error {:.2e}",
            precession.to_degrees(),
            residual / plan.nutation_radius,
            body_error
        );
        assert!((precession - step).abs() < 1e-3 * step, "kappa {kappa}: {}", precession.to_degrees());
        assert!(residual < 1e-3 * plan.nutation_radius, "kappa {kappa}: residual {residual}");
        // The planned body components (nominal spin phase) agree with the plant's at firing.
        assert!(body_error < 2e-2, "kappa {kappa}: {body_error}");
    }
}

#[test]
fn reasenberg_scheme_a_holds_the_mean_rate_and_smear() {
    let request = PrecessionRequest {
        cone_angle: THETA0,
        phase: 0.0,
        scheme: Scheme::SmallKicks {
            kick_angle: 0.5 * PI,
            precession_per_rotation: 0.5f64.to_radians(),
            intervals: 25,
        },
    };
    let plan = planner().plan(&request).unwrap();
    let mut body = spinner(0.0);
    let z0 = spin_axis(&body);
    let mut smear: f64 = 0.0;
    for k in plan.kicks() {
        let epoch = 0.5 * BURN + k.time;
        // Coast to the kick, sampling β = |ω⊥|/ω_z between kicks.
        while body.time() < epoch - 0.5 * BURN - 1e-9 {
            let dt = (epoch - 0.5 * BURN - body.time()).min(COAST);
            body.step(dt, &[], &Vector3::zeros());
            let w = body.body_rate();
            smear = smear.max(w.x.hypot(w.y) / w.z);
        }
        // Each scheme-A kick in the tangent basis at the current Z'.
        let m = inertial(k, &spin_axis(&body));
        kick(&mut body, epoch, &m);
    }
    let elapsed = plan.kicks().last().unwrap().time;
    let rate = (phi(&spin_axis(&body)) - phi(&z0)) / elapsed;
    println!(
        "scheme A: mean rate {:.5} deg/rev (plan {:.5}), smear {:.5} deg (plan {:.5}), residual {:.2e} rad",
        (rate * P).to_degrees(),
        (plan.mean_rate * P).to_degrees(),
        smear.to_degrees(),
        plan.smear.to_degrees(),
        angle(&spin_axis(&body), &momentum_direction(&body))
    );
    assert!((rate - plan.mean_rate).abs() < 0.02 * plan.mean_rate);
    assert!((smear.to_degrees() - 0.0884).abs() < 0.05 * 0.0884, "{}", smear.to_degrees());
    assert!((plan.smear.to_degrees() - 0.0884).abs() < 0.05 * 0.0884);
}
