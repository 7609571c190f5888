//! Classic fixed-step fourth-order Runge-Kutta for the orbit state.

/// One RK4 step of x' = f(t, x) from `(t, x)` over `h`, in the stage layout of the
/// Basilisk fixtures: x + (k1/6 + k2/3 + k3/3 + k4/6) h.
pub(crate) fn rk4_step<const N: usize>(
    t: f64,
    x: &[f64; N],
    h: f64,
    f: impl Fn(f64, &[f64; N]) -> [f64; N],
) -> [f64; N] {
    let offset = |k: &[f64; N], c: f64| -> [f64; N] { core::array::from_fn(|i| x[i] + k[i] * c) };
    let k1 = f(t, x);
    let k2 = f(t + 0.5 * h, &offset(&k1, 0.5 * h));
    let k3 = f(t + 0.5 * h, &offset(&k2, 0.5 * h));
    let k4 = f(t + h, &offset(&k3, h));
    core::array::from_fn(|i| x[i] + (k1[i] / 6.0 + k2[i] / 3.0 + k3[i] / 3.0 + k4[i] / 6.0) * h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fourth_order_on_the_exponential() {
        let run = |h: f64| {
            let mut x = [1.0];
            let mut t = 0.0;
            while t < 1.0 - 1e-12 {
                x = rk4_step(t, &x, h, |_, x| [x[0]]);
                t += h;
            }
            (x[0] - 1f64.exp()).abs()
        };
        let ratio = run(0.1) / run(0.05);
        assert!((ratio - 16.0).abs() < 1.5, "ratio {ratio}");
    }
}
