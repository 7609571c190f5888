//! The spacecraft as built: a scenario with its `fixed` dispersions applied to the
//! truth-side values (in the file's units), for the plant and the bus. The flight
//! software is configured from the nominal scenario, so it does not know them.

use aocs_plant::dynamics::to_scalar_last;
use nalgebra::{Rotation3, UnitQuaternion, Vector3};

use super::attitude::initial_attitude;
use super::consistency::Failure;
use super::units::deg;
use crate::scenario::KeyPath;
use crate::scenario::edge::ScenarioFile;
use crate::scenario::edge_dispersions::{Quantity, Spread, Values};

/// `s` with every `fixed` dispersion applied; `normal` and `uniform` ones are left out
/// (`aocs mc` draws them into `fixed` ones first).
pub fn truth(s: &ScenarioFile) -> ScenarioFile {
    let mut t = s.clone();
    apply_fixed(&mut t);
    t
}

/// Checks every spread: finite, non-negative widths, and a `fixed` list with one value
/// per element of its quantity.
///
/// # Errors
/// The first bad entry, at its key.
pub fn check(s: &ScenarioFile) -> Result<(), Failure> {
    for q in Quantity::ALL {
        let Some(spread) = s.dispersions.get(q) else { continue };
        let at = KeyPath::root().key("dispersions").key(q.key());
        let bad = |kind: &str, message: String| Err((at.key(kind), message));
        match spread {
            Spread::Normal(w) | Spread::Uniform(w) if !(w.is_finite() && *w >= 0.0) => {
                return bad(
                    if matches!(spread, Spread::Normal(_)) { "normal" } else { "uniform" },
                    format!("must be >= 0, got {w}"),
                );
            }
            Spread::Fixed(Values::One(v)) if !v.is_finite() => return bad("fixed", format!("must be finite, got {v}")),
            Spread::Fixed(Values::Each(v)) if v.len() != q.count(s) => {
                return bad("fixed", format!("must have {} values (one per element), got {}", q.count(s), v.len()));
            }
            Spread::Fixed(Values::Each(v)) if !v.iter().all(|x| x.is_finite()) => {
                return bad("fixed", "must be finite".to_owned());
            }
            _ => {}
        }
    }
    Ok(())
}

/// Applies every `fixed` dispersion of `e` to its truth-side values.
pub fn apply_fixed(e: &mut ScenarioFile) {
    for q in Quantity::ALL {
        let Some(spread) = e.dispersions.get(q) else { continue };
        let values: Option<Vec<f64>> = (0..q.count(e)).map(|i| spread.fixed(i)).collect();
        if let Some(v) = values {
            apply(e, q, &v);
        }
    }
}

fn v3(v: &[f64]) -> Vector3<f64> {
    Vector3::new(v.first().copied().unwrap_or(0.0), v.get(1).copied().unwrap_or(0.0), v.get(2).copied().unwrap_or(0.0))
}

fn add3(a: &mut [f64; 3], d: &[f64], scale: f64) {
    for (x, dx) in a.iter_mut().zip(d) {
        *x += scale * dx;
    }
}

/// `axis` turned by the rotation vector `angles_deg` \[deg\].
fn rotated(axis: [f64; 3], angles_deg: &[f64]) -> [f64; 3] {
    let r = Rotation3::new(v3(angles_deg).map(deg)) * Vector3::from(axis);
    [r.x, r.y, r.z]
}

/// A relative error as a factor, never negative (a noise level or an area).
fn factor(v: &[f64]) -> f64 {
    (1.0 + v.first().copied().unwrap_or(0.0)).max(0.0)
}

fn apply(e: &mut ScenarioFile, q: Quantity, v: &[f64]) {
    let sc = &mut e.spacecraft;
    match q {
        Quantity::InertiaScale => {
            for (i, d) in v.iter().enumerate().take(3) {
                if let Some(x) = sc.inertia_kg_m2.get_mut(i).and_then(|row| row.get_mut(i)) {
                    *x *= 1.0 + d;
                }
            }
        }
        Quantity::ComOffset => {
            for t in &mut sc.thrusters {
                add3(&mut t.position_m, v, -1.0);
            }
            add3(&mut sc.srp_cp_offset_m, v, -1.0);
        }
        Quantity::WheelMisalignment => {
            for (w, a) in sc.wheels.iter_mut().zip(v.chunks(3)) {
                w.axis = rotated(w.axis, a);
            }
        }
        Quantity::ThrusterMisalignment => {
            for (t, a) in sc.thrusters.iter_mut().zip(v.chunks(3)) {
                t.direction = rotated(t.direction, a);
            }
        }
        Quantity::GyroBias => {
            if let Some(g) = &mut sc.sensors.gyro {
                add3(&mut g.bias_deg_s, v, 1.0);
            }
        }
        Quantity::SensorNoiseScale => scale_noise(&mut sc.sensors, factor(v)),
        Quantity::InitialAttitude => {
            let turn = UnitQuaternion::from_scaled_axis(v3(v).map(deg));
            sc.initial_attitude_q = Some(to_scalar_last(&(initial_attitude(sc) * turn)));
            sc.initial_attitude_euler_deg = None;
        }
        Quantity::InitialRate => add3(&mut sc.initial_rate_deg_s, v, 1.0),
        Quantity::ResidualDipoleScale => {
            let k = 1.0 + v.first().copied().unwrap_or(0.0);
            sc.residual_dipole_am2 = sc.residual_dipole_am2.map(|m| m * k);
        }
        Quantity::SolarPressureScale => sc.srp_area_m2 *= factor(v),
    }
}

fn scale_noise(x: &mut crate::scenario::edge::Sensors, k: f64) {
    if let Some(s) = &mut x.gyro {
        s.noise_deg_s *= k;
        s.angle_random_walk_deg_rt_h *= k;
        s.rate_random_walk_deg_h_rt_h *= k;
        s.bias_instability_deg_h *= k;
    }
    if let Some(s) = &mut x.star_tracker {
        s.noise_arcsec *= k;
        s.about_boresight_noise_arcsec = s.about_boresight_noise_arcsec.map(|n| n * k);
    }
    if let Some(s) = &mut x.sun_sensor {
        s.noise_deg *= k;
    }
    if let Some(s) = &mut x.coarse_sun_sensor {
        s.noise_deg *= k;
    }
    if let Some(s) = &mut x.earth_sensor {
        s.noise_deg *= k;
    }
    if let Some(s) = &mut x.magnetometer {
        s.noise_nt *= k;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leo() -> crate::scenario::Scenario {
        crate::scenario::load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/configs/leo_rw_slew.toml")))
            .unwrap()
    }

    #[test]
    fn fixed_offsets_change_the_truth_by_their_amount() {
        let mut s = leo();
        let d = &mut s.edge.dispersions;
        d.inertia_scale = Some(Spread::Fixed(Values::Each(vec![0.1, -0.1, 0.0])));
        d.wheel_misalignment_deg = Some(Spread::Fixed(Values::One(0.5)));
        d.initial_attitude_deg = Some(Spread::Fixed(Values::Each(vec![0.0, 0.0, 2.0])));
        d.sensor_noise_scale = Some(Spread::Fixed(Values::One(-0.5)));
        let t = truth(&s.edge);
        let (n, x) = (&s.edge.spacecraft, &t.spacecraft);
        assert!((x.inertia_kg_m2[0][0] - 132.0).abs() < 1e-12 && (x.inertia_kg_m2[1][1] - 90.0).abs() < 1e-12);
        // Each axis turned by |(0.5, 0.5, 0.5)| deg = 0.866 deg at most.
        for (a, b) in n.wheels.iter().zip(&x.wheels) {
            let angle = Vector3::from(a.axis).angle(&Vector3::from(b.axis)).to_degrees();
            assert!(angle > 0.0 && angle <= 0.5 * 3f64.sqrt() + 1e-9, "{angle}");
        }
        let turn = initial_attitude(n).angle_to(&initial_attitude(x));
        assert!((turn.to_degrees() - 2.0).abs() < 1e-9, "{}", turn.to_degrees());
        assert!((x.sensors.star_tracker.as_ref().unwrap().noise_arcsec - 2.5).abs() < 1e-12);
        // The flight software's inputs are untouched.
        assert_eq!(t.fsw, s.edge.fsw);
    }

    #[test]
    fn drawn_spreads_are_not_applied_by_run() {
        let mut s = leo();
        s.edge.dispersions.initial_rate_deg_s = Some(Spread::Normal(1.0));
        assert_eq!(truth(&s.edge).spacecraft, s.edge.spacecraft);
    }
}
