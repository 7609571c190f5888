//! Sun acquisition on the sun sensor alone, before any attitude fix (Sidi §1.2: the −X_B
//! axis to the sun after separation; Table 1.1 events 5-6).

use super::{LawOutput, LawStatus, PdGains, scale_into_limits};
use crate::Vector3;

/// The error rotation from the body axis `b` to the measured sun direction `s` (both
/// unit, body axes): about `b × s` by the angle between them, `(α e, α)` \[rad\]. At
/// α = 180° any axis perpendicular to `b` serves.
pub fn sun_error(b: &Vector3, s: &Vector3) -> (Vector3, f64) {
    let angle = libm::acos(b.dot(s).clamp(-1.0, 1.0));
    let axis = b.cross(s).try_normalize(1e-9).unwrap_or_else(|| perpendicular(b));
    (axis * angle, angle)
}

/// The sun-vector law: the PD of `gains` written as a rate loop, the approach rate
/// limited to `max_rate` [rad/s], `T = K_d ∘ (sat(K/K_d ∘ e) − ω_rel)` with
/// `ω_rel = ω − ω_ref` [rad/s] (the reference rate being the roll about the sun line,
/// or the search rate), scaled as a whole into `limit` [N·m] (§7.4.3). `error` and
/// `angle` from [`sun_error`] \[rad\].
pub fn sun_vector_law(
    gains: &PdGains,
    error: &Vector3,
    angle: f64,
    relative_rate: &Vector3,
    max_rate: f64,
    limit: &Vector3,
) -> LawOutput {
    let approach = gains.k.component_mul(error).zip_map(&gains.kd, |ke, kd| if kd > 0.0 { ke / kd } else { 0.0 });
    let approach = if approach.norm() > max_rate { approach * (max_rate / approach.norm()) } else { approach };
    let proportional = gains.kd.component_mul(&approach);
    let derivative = -gains.kd.component_mul(relative_rate);
    let unsaturated = proportional + derivative;
    let scaled = scale_into_limits(&unsaturated, limit);
    LawOutput {
        error: *error,
        error_angle: angle,
        relative_rate: *relative_rate,
        proportional,
        derivative,
        unsaturated,
        scale: scaled.scale,
        torque: scaled.value,
        status: if scaled.scale < 1.0 { LawStatus::Saturated } else { LawStatus::Nominal },
        ..Default::default()
    }
}

/// A unit vector perpendicular to the unit vector `v`.
fn perpendicular(v: &Vector3) -> Vector3 {
    let trial = if libm::fabs(v.x) < 0.9 { Vector3::x() } else { Vector3::y() };
    v.cross(&trial).try_normalize(0.0).unwrap_or(Vector3::z())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::laws::LoopShape;

    fn gains() -> PdGains {
        PdGains::design(&Vector3::new(120.0, 100.0, 80.0), &LoopShape::uniform(0.1, 0.9)).unwrap()
    }

    #[test]
    fn the_error_turns_the_axis_onto_the_sun_and_survives_the_antipode() {
        let (e, a) = sun_error(&-Vector3::x(), &Vector3::y());
        assert!((a - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((e - Vector3::z() * -a).amax() < 1e-15);
        let (e, a) = sun_error(&-Vector3::x(), &Vector3::x());
        assert!((a - core::f64::consts::PI).abs() < 1e-15);
        assert!(e.dot(&Vector3::x()).abs() < 1e-15 && (e.norm() - a).abs() < 1e-12);
    }

    #[test]
    fn small_errors_are_the_pd_and_large_ones_approach_at_the_rate_limit() {
        let g = gains();
        let limit = Vector3::repeat(100.0);
        let e = Vector3::new(0.0, 0.0, 1e-3);
        let out = sun_vector_law(&g, &e, 1e-3, &Vector3::zeros(), 0.01, &limit);
        assert!((out.torque.z - g.k.z * 1e-3).abs() < 1e-12);
        // At rest 1 rad off, the approach K/K_d e is clipped to the 0.01 rad/s limit.
        let out = sun_vector_law(&g, &(Vector3::z() * 1.0), 1.0, &Vector3::zeros(), 0.01, &limit);
        assert!((out.torque.z - g.kd.z * 0.01).abs() < 1e-12);
        // Moving at that rate towards the sun, no torque.
        let out = sun_vector_law(&g, &(Vector3::z() * 1.0), 1.0, &(Vector3::z() * 0.01), 0.01, &limit);
        assert!(out.torque.norm() < 1e-12);
    }

    #[test]
    fn the_torque_is_scaled_as_a_whole_into_the_limits() {
        let out = sun_vector_law(
            &gains(),
            &Vector3::new(0.0, 0.0, 0.1),
            0.1,
            &Vector3::new(0.5, 0.0, 0.0),
            1.0,
            &Vector3::repeat(0.2),
        );
        assert_eq!(out.status, LawStatus::Saturated);
        assert!(out.torque.amax() <= 0.2 + 1e-15);
        assert!((out.torque.normalize() - out.unsaturated.normalize()).amax() < 1e-12);
    }
}
