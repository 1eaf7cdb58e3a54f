//! Layer-3 measurement filtering, TS 38.331 §5.5.3.2.
//!
//! `F_n = (1 - a) F_{n-1} + a M_n`, `a = 1/2^(k/4)`, with `F_0 = M_1` at the first measurement.
//! Filtering is done in the logarithmic (dB) domain, the domain the reporting criteria use.

/// An L3 filter over one value per cell.
#[derive(Debug, Clone)]
pub struct L3Filter {
    a: f64,
    state: Vec<f64>,
    primed: bool,
}

impl L3Filter {
    /// A filter with coefficient `k` (0 = no filtering) for `n` values.
    pub fn new(k: u32, n: usize) -> Self {
        L3Filter {
            a: 1.0 / 2f64.powf(k as f64 / 4.0),
            state: vec![0.0; n],
            primed: false,
        }
    }

    /// The filter weight `a`.
    pub fn a(&self) -> f64 {
        self.a
    }

    /// Feeds one measurement per value and returns the filtered values.
    pub fn update(&mut self, m: &[f64]) -> &[f64] {
        if !self.primed {
            self.state.copy_from_slice(m);
            self.primed = true;
        } else {
            for (f, &x) in self.state.iter_mut().zip(m) {
                *f = (1.0 - self.a) * *f + self.a * x;
            }
        }
        &self.state
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn k4_halves_the_step_each_report() {
        // k = 4: a = 1/2. A step from 0 to 8 dB is seen as 0, 4, 6, 7.
        let mut f = L3Filter::new(4, 1);
        assert_eq!(f.a(), 0.5);
        assert_eq!(f.update(&[0.0]), &[0.0]);
        assert_eq!(f.update(&[8.0]), &[4.0]);
        assert_eq!(f.update(&[8.0]), &[6.0]);
        assert_eq!(f.update(&[8.0]), &[7.0]);
    }

    #[test]
    fn k0_passes_measurements_through() {
        let mut f = L3Filter::new(0, 2);
        f.update(&[1.0, 2.0]);
        assert_eq!(f.update(&[-3.0, 5.0]), &[-3.0, 5.0]);
    }
}
