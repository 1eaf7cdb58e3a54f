//! Summary statistics: mean, sample standard deviation and a 95 % confidence interval.

use serde::{Deserialize, Serialize};

/// Mean, standard deviation and 95 % confidence half-width of a sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct Stat {
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation (n - 1 denominator); 0 for fewer than two values.
    pub std: f64,
    /// Half-width of the 95 % confidence interval of the mean, `t_(0.975, n-1) * std / sqrt(n)`.
    pub ci95: f64,
}

impl Stat {
    /// Summarises `xs` (empty: all zeros).
    pub fn of(xs: &[f64]) -> Self {
        let n = xs.len();
        if n == 0 {
            return Stat::default();
        }
        let mean = xs.iter().sum::<f64>() / n as f64;
        if n < 2 {
            return Stat {
                mean,
                std: 0.0,
                ci95: 0.0,
            };
        }
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let std = var.sqrt();
        Stat {
            mean,
            std,
            ci95: t975(n - 1) * std / (n as f64).sqrt(),
        }
    }
}

/// The 0.975 quantile of Student's t with `dof` degrees of freedom: exact table values up to
/// 30 (e.g. NIST/SEMATECH e-Handbook Table 1.3.6.7.2), then the Cornish-Fisher expansion around
/// z = 1.959964, which is within 1e-4 beyond 30.
pub fn t975(dof: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    if dof == 0 {
        return f64::INFINITY;
    }
    if dof <= 30 {
        return TABLE[dof - 1];
    }
    let z: f64 = 1.959_963_985;
    let v = dof as f64;
    z + (z.powi(3) + z) / (4.0 * v)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * v * v)
        + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / (384.0 * v.powi(3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stat_matches_a_hand_computed_sample() {
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sample std sqrt(32/7) = 2.13809, t(7) = 2.365.
        let s = Stat::of(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]);
        assert_eq!(s.mean, 5.0);
        assert!((s.std - 2.138_090).abs() < 1e-6);
        assert!((s.ci95 - 2.365 * 2.138_090 / 8f64.sqrt()).abs() < 1e-6);
    }

    #[test]
    fn t_quantile_is_continuous_past_the_table() {
        // t(40) = 2.021, t(60) = 2.000, t(120) = 1.980 (NIST table).
        assert!((t975(40) - 2.021).abs() < 1e-3);
        assert!((t975(60) - 2.000).abs() < 1e-3);
        assert!((t975(120) - 1.980).abs() < 1e-3);
        assert!((t975(31) - 2.040).abs() < 1e-3);
    }
}
