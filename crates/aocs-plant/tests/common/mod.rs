//! Helpers shared by the plant's integration tests.
#![allow(dead_code)]

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// A Basilisk fixture: column names and rows of numbers.
pub struct Fixture {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Fixture {
    /// Reads `tests/fixtures/basilisk/<name>` (line 1 a comment, line 2 the header).
    pub fn load(name: &str) -> Self {
        let path = format!("{}/tests/fixtures/basilisk/{name}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let columns = lines.next().unwrap().split(',').map(str::to_owned).collect();
        let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
        Self { columns, rows }
    }

    /// Index of column `name`.
    pub fn col(&self, name: &str) -> usize {
        self.columns.iter().position(|c| c == name).unwrap_or_else(|| panic!("no column {name}"))
    }

    /// The 3-vector in columns `prefix1..3` of `row`.
    pub fn vec3(&self, row: &[f64], prefix: &str, suffix: &str) -> Vector3<f64> {
        Vector3::from_fn(|i, _| row[self.col(&format!("{prefix}{}{suffix}", i + 1))])
    }

    /// The scalar-last quaternion in columns q1..q4 of `row`.
    pub fn quaternion(&self, row: &[f64]) -> [f64; 4] {
        std::array::from_fn(|i| row[self.col(&format!("q{}", i + 1))])
    }
}

/// Attitude from modified Rodrigues parameters: q_v = 2 s / (1 + s.s), q4 = (1 - s.s)/(1 + s.s).
pub fn from_mrp(s: [f64; 3]) -> UnitQuaternion<f64> {
    let s = Vector3::from(s);
    let ss = s.norm_squared();
    let v = s * (2.0 / (1.0 + ss));
    UnitQuaternion::from_quaternion(Quaternion::new((1.0 - ss) / (1.0 + ss), v.x, v.y, v.z))
}

/// Largest component difference of two scalar-last quaternions after flipping both to q4 >= 0.
pub fn quaternion_difference(a: [f64; 4], b: [f64; 4]) -> f64 {
    let canon = |q: [f64; 4]| if q[3] < 0.0 { q.map(|x| -x) } else { q };
    let (a, b) = (canon(a), canon(b));
    a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Frequency [rad/s] of the largest peak of the DFT magnitude of `samples` (spacing `dt` [s])
/// after removing the mean and a linear trend, refined by a golden-section search of the
/// continuous DTFT magnitude around the coarse bin (so the resolution is not limited to
/// 2 pi / (N dt)). Searches between `w_min` and `w_max` [rad/s].
pub fn dominant_frequency(samples: &[f64], dt: f64, w_min: f64, w_max: f64) -> f64 {
    let n = samples.len() as f64;
    let t_mean = (n - 1.0) / 2.0;
    let y_mean = samples.iter().sum::<f64>() / n;
    let slope = samples.iter().enumerate().map(|(i, y)| (i as f64 - t_mean) * (y - y_mean)).sum::<f64>()
        / samples.iter().enumerate().map(|(i, _)| (i as f64 - t_mean).powi(2)).sum::<f64>();
    let detrended: Vec<f64> =
        samples.iter().enumerate().map(|(i, y)| y - y_mean - slope * (i as f64 - t_mean)).collect();
    // Hann window against leakage from the truncated record.
    let windowed: Vec<f64> = detrended
        .iter()
        .enumerate()
        .map(|(i, y)| y * (0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / (n - 1.0)).cos()))
        .collect();
    let magnitude = |w: f64| {
        let (mut re, mut im) = (0.0, 0.0);
        for (i, y) in windowed.iter().enumerate() {
            let phase = w * dt * i as f64;
            re += y * phase.cos();
            im -= y * phase.sin();
        }
        re.hypot(im)
    };
    let bin = 2.0 * std::f64::consts::PI / (n * dt);
    let mut best = (w_min, 0.0);
    let mut w = w_min;
    while w <= w_max {
        let m = magnitude(w);
        if m > best.1 {
            best = (w, m);
        }
        w += bin / 4.0;
    }
    let (mut a, mut b) = (best.0 - bin / 2.0, best.0 + bin / 2.0);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let c = b - g * (b - a);
        let d = a + g * (b - a);
        if magnitude(c) > magnitude(d) {
            b = d;
        } else {
            a = c;
        }
    }
    0.5 * (a + b)
}
