//! The confidence interval of a pass rate: the Wilson score interval (Wilson 1927),
//! which stays inside [0, 1] and keeps its coverage at 0 or N passes out of N, where
//! the normal approximation collapses to a point.

/// The standard normal quantile of 0.975: a two-sided 95 % interval.
pub const Z_95: f64 = 1.959_963_984_540_054;

/// The Wilson score interval of `hits` successes in `n` trials at normal quantile `z`:
/// (`p + z²/2n ± z √(p(1-p)/n + z²/4n²)`) / (1 + z²/n) with `p = hits / n`. `None`
/// for no trial.
pub fn wilson(hits: usize, n: usize, z: f64) -> Option<(f64, f64)> {
    if n == 0 {
        return None;
    }
    #[allow(clippy::cast_precision_loss)]
    let (k, n) = (hits as f64, n as f64);
    let p = k / n;
    let z2 = z * z;
    let denominator = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denominator;
    let half = z / denominator * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    Some(((centre - half).clamp(0.0, 1.0), (centre + half).clamp(0.0, 1.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Newcombe, "Two-sided confidence intervals for the single proportion: comparison
    /// of seven methods", Statistics in Medicine 17 (1998) 857-872, Table II, method 3
    /// (Wilson score, no continuity correction), published to 4 decimals.
    #[test]
    fn wilson_matches_the_published_intervals() {
        let published =
            [(81, 263, 0.2553, 0.3662), (15, 148, 0.0624, 0.1605), (0, 20, 0.0, 0.1611), (1, 29, 0.0061, 0.1718)];
        for (k, n, lo, hi) in published {
            let (a, b) = wilson(k, n, Z_95).unwrap();
            // Half a unit of the fourth decimal: the rounding of the table.
            assert!((a - lo).abs() <= 5e-5 && (b - hi).abs() <= 5e-5, "{k}/{n}: {a} {b}");
        }
        // 0 and 10 of 10: the closed forms z²/(n + z²) and n/(n + z²) at the bound.
        let bound = Z_95 * Z_95 / (10.0 + Z_95 * Z_95);
        let (a, b) = wilson(0, 10, Z_95).unwrap();
        assert!(a == 0.0 && (b - bound).abs() < 1e-15 && (b - 0.2775).abs() < 5e-5, "{b}");
        let (a, b) = wilson(10, 10, Z_95).unwrap();
        assert!((a - (1.0 - bound)).abs() < 1e-15 && (b - 1.0).abs() < 1e-15, "{a} {b}");
        assert_eq!(wilson(0, 0, Z_95), None);
    }
}
