//! [`Series`]: one value per step and cell (SINR, received power), the matrix the channel
//! produces and the policies, the simulator and the evaluator read.

/// A steps x cells matrix of values (dB or dBm), row-major: one row per step.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    n_cells: usize,
    data: Vec<f64>,
}

impl Series {
    /// An all-zero matrix.
    pub fn zeros(steps: usize, n_cells: usize) -> Self {
        Series {
            n_cells,
            data: vec![0.0; steps * n_cells],
        }
    }
    /// Builds a matrix from rows; every row must have `n_cells` values.
    pub fn from_rows(n_cells: usize, rows: impl IntoIterator<Item = Vec<f64>>) -> Self {
        let mut data = Vec::new();
        for r in rows {
            assert_eq!(r.len(), n_cells, "every row needs one value per cell");
            data.extend(r);
        }
        Series { n_cells, data }
    }
    /// Number of steps (rows).
    pub fn steps(&self) -> usize {
        self.data.len().checked_div(self.n_cells).unwrap_or(0)
    }
    /// Number of cells (columns).
    pub fn n_cells(&self) -> usize {
        self.n_cells
    }
    /// The values of every cell at step `t`.
    pub fn row(&self, t: usize) -> &[f64] {
        &self.data[t * self.n_cells..(t + 1) * self.n_cells]
    }
    /// The first `steps` rows (all of them when there are fewer).
    pub fn truncated(&self, steps: usize) -> Self {
        let n = steps.min(self.steps());
        Series::from_rows(self.n_cells, (0..n).map(|t| self.row(t).to_vec()))
    }
    /// Mutable row `t`.
    pub fn row_mut(&mut self, t: usize) -> &mut [f64] {
        &mut self.data[t * self.n_cells..(t + 1) * self.n_cells]
    }
    /// The value of cell `k` at step `t`.
    pub fn at(&self, t: usize, k: usize) -> f64 {
        self.data[t * self.n_cells + k]
    }
}
