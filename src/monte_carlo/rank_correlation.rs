//! Spearman's rank correlation: how monotonically one campaign column moves with
//! another, whatever the shape of the dependence, so that a drawn quantity can be
//! ranked by how much it moves a criterion.

/// The ranks of `x` from 1, ties sharing the mean of the ranks they span (the
/// "fractional" ranking Spearman's coefficient takes with ties).
pub fn ranks(x: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..x.len()).collect();
    order.sort_by(|a, b| x[*a].total_cmp(&x[*b]));
    let mut r = vec![0.0; x.len()];
    let mut start = 0;
    while start < order.len() {
        let end = order[start..].iter().position(|i| x[*i] != x[order[start]]).map_or(order.len(), |d| start + d);
        #[allow(clippy::cast_precision_loss)]
        let mean = (start + end + 1) as f64 / 2.0;
        for i in &order[start..end] {
            r[*i] = mean;
        }
        start = end;
    }
    r
}

/// Pearson's correlation of `x` and `y` (same length), `None` when either is constant
/// or there are fewer than two pairs.
fn pearson(x: &[f64], y: &[f64]) -> Option<f64> {
    #[allow(clippy::cast_precision_loss)]
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let syy: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    (x.len() >= 2 && sxx > 0.0 && syy > 0.0).then(|| sxy / (sxx * syy).sqrt())
}

/// Spearman's rank correlation of the pairs `(x, y)`: Pearson's correlation of their
/// fractional ranks, in [-1, 1]; `None` when one side is constant or there are fewer
/// than two pairs.
pub fn spearman(pairs: &[(f64, f64)]) -> Option<f64> {
    let (x, y): (Vec<f64>, Vec<f64>) = pairs.iter().copied().unzip();
    pearson(&ranks(&x), &ranks(&y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_share_their_mean_rank() {
        assert_eq!(ranks(&[3.0, 1.0, 2.0, 2.0, 5.0]), vec![4.0, 1.0, 2.5, 2.5, 5.0]);
        assert_eq!(ranks(&[7.0, 7.0, 7.0]), vec![2.0, 2.0, 2.0]);
    }

    #[test]
    fn spearman_matches_a_hand_computed_case_with_ties() {
        // Ranks x (1, 2.5, 2.5, 4, 5), y (1, 4, 2.5, 2.5, 5), both of mean 3: the
        // centred products sum to 4 - 0.5 + 0.25 - 0.5 + 4 = 7.25 and each sum of
        // squares is 9.5, so rho = 7.25 / 9.5 = 29/38.
        let pairs = [(1.0, 10.0), (2.0, 30.0), (2.0, 20.0), (3.0, 20.0), (4.0, 50.0)];
        assert!((spearman(&pairs).unwrap() - 29.0 / 38.0).abs() < 1e-15);
        // Any monotone dependence is +-1, however curved.
        let cubic: Vec<(f64, f64)> = (0..10).map(|i| (f64::from(i), f64::from(i).powi(3))).collect();
        assert!((spearman(&cubic).unwrap() - 1.0).abs() < 1e-15);
        let falling: Vec<(f64, f64)> = (0..10).map(|i| (f64::from(i), (-f64::from(i)).exp())).collect();
        assert!((spearman(&falling).unwrap() + 1.0).abs() < 1e-15);
        assert_eq!(spearman(&[(1.0, 2.0), (1.0, 3.0)]), None);
        assert_eq!(spearman(&[(1.0, 2.0)]), None);
    }
}
