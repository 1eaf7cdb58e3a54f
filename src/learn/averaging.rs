//! Centralised weight averaging (paper Algorithm "Centralised Weight Averaging and Transfer
//! Learning") and the similarity measures of its Fig. "Transfer Learning Effectiveness".

use super::qnet::QNet;

/// The element-wise mean of the models' parameters, `theta_global = (1/N) sum_i theta_i`.
/// All models must share one architecture; returns `None` when there is none or they differ.
pub fn average(models: &[QNet]) -> Option<QNet> {
    let first = models.first()?;
    let shape = |m: &QNet| {
        m.layers
            .iter()
            .map(|l| (l.in_dim, l.out_dim))
            .collect::<Vec<_>>()
    };
    if models.iter().any(|m| shape(m) != shape(first)) {
        return None;
    }
    let n = models.len() as f32;
    let mut out = first.clone();
    for (l, layer) in out.layers.iter_mut().enumerate() {
        for (i, w) in layer.w.iter_mut().enumerate() {
            *w = models.iter().map(|m| m.layers[l].w[i]).sum::<f32>() / n;
        }
        for (i, b) in layer.b.iter_mut().enumerate() {
            *b = models.iter().map(|m| m.layers[l].b[i]).sum::<f32>() / n;
        }
    }
    Some(out)
}

/// Cosine similarity of the flattened parameter vectors.
pub fn cosine_similarity(a: &QNet, b: &QNet) -> f64 {
    let (x, y) = (a.flat(), b.flat());
    let dot: f64 = x.iter().zip(&y).map(|(p, q)| *p as f64 * *q as f64).sum();
    let nx: f64 = x.iter().map(|p| (*p as f64).powi(2)).sum::<f64>().sqrt();
    let ny: f64 = y.iter().map(|p| (*p as f64).powi(2)).sum::<f64>().sqrt();
    dot / (nx * ny).max(f64::MIN_POSITIVE)
}

/// Euclidean distance between the flattened parameter vectors.
pub fn euclidean_distance(a: &QNet, b: &QNet) -> f64 {
    a.flat()
        .iter()
        .zip(b.flat())
        .map(|(p, q)| (*p as f64 - q as f64).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    #[test]
    fn average_of_two_models_is_their_midpoint() {
        let a = QNet::new(&[3, 4, 2], &mut stream(Purpose::Other, &[1]));
        let b = QNet::new(&[3, 4, 2], &mut stream(Purpose::Other, &[2]));
        let m = average(&[a.clone(), b.clone()]).unwrap();
        let (fa, fb, fm) = (a.flat(), b.flat(), m.flat());
        for i in 0..fa.len() {
            assert!((fm[i] - (fa[i] + fb[i]) / 2.0).abs() < 1e-7);
        }
        assert!((euclidean_distance(&a, &m) - euclidean_distance(&a, &b) / 2.0).abs() < 1e-5);
        assert!((cosine_similarity(&a, &a) - 1.0).abs() < 1e-9);
        assert!(average(&[a, QNet::new(&[3, 5, 2], &mut stream(Purpose::Other, &[3]))]).is_none());
    }
}
