//! Per-run seeds and the resolution of a scenario's dispersions into fixed values.
//!
//! Run `k` of a campaign with seed `S` has its own seed `s_k` = [`run_seed`]`(S, k)`:
//! it seeds the plant's sensor and actuator noise (`[sim] seed`) and the draws of the
//! dispersions, each quantity on its own stream (`StreamKind::Scenario`, the quantity's
//! index in `Quantity::ALL`), so adding a dispersion does not change what the others
//! draw, and run `k` can be redone alone from `(S, k)`.
//!
//! What a run drew goes into its row of `runs.csv` ([`drawn_columns`], [`drawn_values`]):
//! one column per element, `drawn.<key>[i]` for a quantity of the body (`i` the axis)
//! and `drawn.<key>[n][i]` for one of each wheel or thruster `n`, in the key's unit.

use aocs_plant::rng::{NoiseStream, StreamKind, stream_id};

use crate::scenario::edge::ScenarioFile;
use crate::scenario::edge_dispersions::{Quantity, Spread, Values};

/// SplitMix64's output function (Steele, Lea and Flood 2014): a bijection of `u64` that
/// decorrelates neighbouring inputs.
const fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of run `index` of a campaign seeded with `seed`: 53 bits, so that it is a
/// valid `[sim] seed` (a non-negative TOML integer) and exact as a JSON number.
pub const fn run_seed(seed: u64, index: u64) -> u64 {
    splitmix64(seed ^ splitmix64(index)) >> 11
}

/// The draws of one spread for `n` elements, in the key's unit.
fn draws(spread: &Spread, n: usize, stream: &mut NoiseStream) -> Vec<f64> {
    (0..n)
        .map(|i| match spread {
            Spread::Normal(sigma) => sigma * stream.gaussian(),
            Spread::Uniform(half) => half * (2.0 * stream.uniform() - 1.0),
            Spread::Fixed(_) => spread.fixed(i).unwrap_or(0.0),
        })
        .collect()
}

/// The scenario of one run: every dispersion drawn with `run_seed` and written as
/// `fixed`, and `[sim] seed = run_seed`.
pub fn draw(edge: &ScenarioFile, run_seed: u64) -> ScenarioFile {
    let mut e = edge.clone();
    e.sim.seed = run_seed;
    for (index, q) in Quantity::ALL.into_iter().enumerate() {
        let Some(spread) = edge.dispersions.get(q) else { continue };
        #[allow(clippy::cast_possible_truncation)]
        let mut stream = NoiseStream::new(run_seed, stream_id(StreamKind::Scenario, index as u32));
        *e.dispersions.slot(q) = Some(Spread::Fixed(Values::Each(draws(spread, q.count(edge), &mut stream))));
    }
    e
}

/// The column names of the elements of `q` in scenario `s`, in the order of its
/// `fixed` list (element `3 n + i` of a per-wheel or per-thruster quantity is `[n][i]`).
fn element_names(q: Quantity, s: &ScenarioFile) -> Vec<String> {
    let per_unit = matches!(q, Quantity::WheelMisalignment | Quantity::ThrusterMisalignment);
    (0..q.count(s))
        .map(|e| {
            if per_unit {
                format!("drawn.{}[{}][{}]", q.key(), e / 3, e % 3)
            } else {
                format!("drawn.{}[{e}]", q.key())
            }
        })
        .collect()
}

/// The drawn-value columns of a campaign over `s`: every element of every quantity its
/// `[dispersions]` holds, in stream order.
pub fn drawn_columns(s: &ScenarioFile) -> Vec<String> {
    Quantity::ALL.into_iter().filter(|q| s.dispersions.get(*q).is_some()).flat_map(|q| element_names(q, s)).collect()
}

/// The values a run drew, by [`drawn_columns`] name, from its scenario as [`draw`]
/// made it (every spread `fixed`).
pub fn drawn_values(drawn: &ScenarioFile) -> Vec<(String, f64)> {
    Quantity::ALL
        .into_iter()
        .filter_map(|q| drawn.dispersions.get(q).map(|spread| (q, spread)))
        .flat_map(|(q, spread)| {
            element_names(q, drawn).into_iter().enumerate().filter_map(|(i, name)| spread.fixed(i).map(|v| (name, v)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_seeds_differ_and_fit_a_toml_integer() {
        let seeds: std::collections::BTreeSet<u64> = (0..1000).map(|k| run_seed(7, k)).collect();
        assert_eq!(seeds.len(), 1000);
        assert!(seeds.iter().all(|s| *s < (1 << 53)));
        assert_ne!(run_seed(7, 0), run_seed(8, 0));
    }

    #[test]
    fn draws_have_their_spread() {
        let mut stream = NoiseStream::new(3, 0);
        let n = 20_000;
        let g = draws(&Spread::Normal(2.0), n, &mut stream);
        #[allow(clippy::cast_precision_loss)]
        let sd = (g.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt();
        // The standard error of a sample sigma is sigma / sqrt(2 n) = 0.01.
        assert!((sd - 2.0).abs() < 0.05, "{sd}");
        let u = draws(&Spread::Uniform(0.5), n, &mut stream);
        assert!(u.iter().all(|x| x.abs() <= 0.5));
        assert!(u.iter().any(|x| *x > 0.49) && u.iter().any(|x| *x < -0.49));
        assert_eq!(draws(&Spread::Fixed(Values::Each(vec![1.0, 2.0])), 2, &mut stream), vec![1.0, 2.0]);
    }

    #[test]
    fn every_drawn_element_is_a_named_column_with_its_fixed_value() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/configs/leo_rw_slew.toml");
        let edge = crate::scenario::parse(path, &std::fs::read_to_string(path).unwrap()).unwrap().edge;
        let columns = drawn_columns(&edge);
        // inertia 3, four wheels' axes 12, gyro bias 3, noise scale 1, attitude 3, rate 3.
        assert_eq!(columns.len(), 25, "{columns:?}");
        assert_eq!(columns[0], "drawn.inertia_scale[0]");
        assert_eq!(columns[3], "drawn.wheel_misalignment_deg[0][0]");
        assert_eq!(columns[14], "drawn.wheel_misalignment_deg[3][2]");
        assert_eq!(columns[18], "drawn.sensor_noise_scale[0]");
        let drawn = draw(&edge, 42);
        let values = drawn_values(&drawn);
        assert_eq!(values.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(), columns);
        let Some(Spread::Fixed(Values::Each(wheels))) = &drawn.dispersions.wheel_misalignment_deg else { panic!() };
        assert_eq!(values[3..15].iter().map(|(_, v)| *v).collect::<Vec<_>>(), *wheels);
    }
}
