//! Torque saturation that keeps the direction of the command (Sidi §7.4.3: scale all
//! commands by the factor of the most saturated channel, so the Euler axis is kept).

use crate::Vector3;

/// A command scaled into its per-axis limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scaled {
    /// The scaled command, `scale · input` [same unit as the input].
    pub value: Vector3,
    /// The common factor applied to every axis, in [0, 1] (1 = not saturated) [-].
    pub scale: f64,
}

/// Scales `command` as a whole so that `|command_i| <= limits_i` on every axis
/// (§7.4.3). A limit of `f64::INFINITY` leaves that axis unlimited. Non-finite commands
/// are the caller's business (the laws hold their last output instead).
pub fn scale_into_limits(command: &Vector3, limits: &Vector3) -> Scaled {
    let scale = command.iter().zip(limits.iter()).fold(1.0_f64, |s, (&c, &l)| {
        let c = libm::fabs(c);
        if c > l { libm::fmin(s, l / c) } else { s }
    });
    Scaled { value: command * scale, scale }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_the_whole_vector_by_the_most_saturated_axis() {
        let s = scale_into_limits(&Vector3::new(2.0, -0.5, 8.0), &Vector3::new(1.0, 1.0, 2.0));
        assert!((s.scale - 0.25).abs() < 1e-15);
        assert!((s.value - Vector3::new(0.5, -0.125, 2.0)).amax() < 1e-15);
        // The direction (the rotation axis) is kept.
        assert!((s.value.normalize() - Vector3::new(2.0, -0.5, 8.0).normalize()).amax() < 1e-15);
    }

    #[test]
    fn inside_the_limits_or_unlimited_is_unchanged() {
        let t = Vector3::new(0.3, -0.9, 1e6);
        let s = scale_into_limits(&t, &Vector3::new(1.0, 1.0, f64::INFINITY));
        assert_eq!(s.scale, 1.0);
        assert_eq!(s.value, t);
    }
}
