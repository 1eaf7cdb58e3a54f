//! The Q-network: a small multilayer perceptron with a hand-written forward and backward pass
//! on `matrixmultiply`, and Adam.
//!
//! Layout: `13 -> 128 -> 128 -> 128 -> 3` (paper: three hidden layers of 128, ReLU, linear
//! output). Layer `l` computes `z_l = a_(l-1) W_l^T + b_l` with `W_l` stored `[out, in]`
//! row-major (the ONNX `Gemm(transB = 1)` layout), `a_l = relu(z_l)` for hidden layers and
//! `a_L = z_L` for the output. The backward pass, for a batch of `B` rows and an upstream
//! gradient `d_L = dLoss/dz_L`:
//! `dW_l = d_l^T a_(l-1)`, `db_l = sum_rows d_l`, `d_(l-1) = (d_l W_l) * 1(z_(l-1) > 0)`.
//!
//! Hand-written because it is 3x faster than the frameworks for this size on two cores and
//! exports to ONNX directly (`shared/design/ml-stack.md`); it is therefore checked by
//! finite differences for every layer and by a loss-decreases test.
//!
//! Length: ~400 lines of code; the rest are its gradient checks, kept at the bottom.

use rand::Rng;
use serde::{Deserialize, Serialize};

/// One fully connected layer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dense {
    /// Input width.
    pub in_dim: usize,
    /// Output width.
    pub out_dim: usize,
    /// Weights `[out, in]`, row-major.
    pub w: Vec<f32>,
    /// Biases `[out]`.
    pub b: Vec<f32>,
}

/// The Q-network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QNet {
    /// Layers, input first; ReLU after every layer but the last.
    pub layers: Vec<Dense>,
}

/// Activations kept by a forward pass for the backward pass.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    /// Pre-activations `z_l`, per layer, `[batch, out]`.
    z: Vec<Vec<f32>>,
    /// Post-activations `a_l`, per layer, `[batch, out]` (the last is the output).
    a: Vec<Vec<f32>>,
    /// Backward scratch: the gradient flowing into the current layer.
    delta: Vec<f32>,
    delta_prev: Vec<f32>,
}

/// Gradients of every parameter, same layout as the network.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Grads {
    /// Per layer: `(dW, db)`.
    pub layers: Vec<(Vec<f32>, Vec<f32>)>,
}

/// `C[m x n] = A[m x k] B[k x n] + beta C`, with explicit row/column strides.
#[allow(clippy::too_many_arguments)]
fn gemm(
    m: usize,
    k: usize,
    n: usize,
    a: &[f32],
    (rsa, csa): (usize, usize),
    b: &[f32],
    (rsb, csb): (usize, usize),
    beta: f32,
    c: &mut [f32],
    (rsc, csc): (usize, usize),
) {
    if m == 0 || n == 0 {
        return;
    }
    // Bounds: the largest index each matrix is read or written at must be in the slice.
    let last = |rows: usize, cols: usize, rs: usize, cs: usize| (rows - 1) * rs + (cols - 1) * cs;
    if k > 0 {
        assert!(last(m, k, rsa, csa) < a.len(), "gemm: A too small");
        assert!(last(k, n, rsb, csb) < b.len(), "gemm: B too small");
    }
    assert!(last(m, n, rsc, csc) < c.len(), "gemm: C too small");
    // SAFETY: the asserts above guarantee that every element matrixmultiply reads from A and B
    // and writes to C lies inside the slices; C does not alias A or B (it is a distinct
    // mutable borrow).
    unsafe {
        matrixmultiply::sgemm(
            m,
            k,
            n,
            1.0,
            a.as_ptr(),
            rsa as isize,
            csa as isize,
            b.as_ptr(),
            rsb as isize,
            csb as isize,
            beta,
            c.as_mut_ptr(),
            rsc as isize,
            csc as isize,
        );
    }
}

/// Dot product in eight independent lanes, so that it vectorises.
fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f32 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for k in 0..8 {
            acc[k] += x[k] * y[k];
        }
    }
    acc.iter().sum::<f32>() + tail
}

impl Dense {
    /// A layer initialised as PyTorch's `nn.Linear` does: weights and biases uniform in
    /// `[-1/sqrt(in), 1/sqrt(in)]`.
    pub fn new<R: Rng + ?Sized>(in_dim: usize, out_dim: usize, rng: &mut R) -> Self {
        let bound = 1.0 / (in_dim as f32).sqrt();
        let mut u = || rng.random_range(-bound..bound);
        Dense {
            in_dim,
            out_dim,
            w: (0..in_dim * out_dim).map(|_| u()).collect(),
            b: (0..out_dim).map(|_| u()).collect(),
        }
    }
}

impl QNet {
    /// A network with the given layer widths (`[13, 128, 128, 128, 3]` for the paper's).
    pub fn new<R: Rng + ?Sized>(sizes: &[usize], rng: &mut R) -> Self {
        QNet {
            layers: sizes
                .windows(2)
                .map(|w| Dense::new(w[0], w[1], rng))
                .collect(),
        }
    }

    /// Input width.
    pub fn in_dim(&self) -> usize {
        self.layers.first().map_or(0, |l| l.in_dim)
    }

    /// Output width.
    pub fn out_dim(&self) -> usize {
        self.layers.last().map_or(0, |l| l.out_dim)
    }

    /// Number of parameters.
    pub fn n_params(&self) -> usize {
        self.layers.iter().map(|l| l.w.len() + l.b.len()).sum()
    }

    /// All parameters, layer by layer (`W` then `b`), as one vector.
    pub fn flat(&self) -> Vec<f32> {
        let mut v = Vec::with_capacity(self.n_params());
        for l in &self.layers {
            v.extend_from_slice(&l.w);
            v.extend_from_slice(&l.b);
        }
        v
    }

    /// Forward pass on `batch` rows of `x` (`[batch, in]`); returns `[batch, out]`, keeping
    /// the activations in `ws` for [`QNet::backward`].
    pub fn forward<'w>(&self, x: &[f32], batch: usize, ws: &'w mut Workspace) -> &'w [f32] {
        let n = self.layers.len();
        ws.z.resize_with(n, Vec::new);
        ws.a.resize_with(n, Vec::new);
        for (l, layer) in self.layers.iter().enumerate() {
            let (prev_a, rest) = ws.a.split_at_mut(l);
            let input: &[f32] = if l == 0 { x } else { &prev_a[l - 1] };
            let z = &mut ws.z[l];
            z.clear();
            z.reserve(batch * layer.out_dim);
            for _ in 0..batch {
                z.extend_from_slice(&layer.b);
            }
            if batch == 1 {
                // One row (acting): a plain matrix-vector product beats packing for gemm.
                for (o, zo) in z.iter_mut().enumerate() {
                    *zo += dot(
                        &layer.w[o * layer.in_dim..(o + 1) * layer.in_dim],
                        &input[..layer.in_dim],
                    );
                }
            } else {
                // z[B x out] = input[B x in] * W^T[in x out] + z (bias)
                gemm(
                    batch,
                    layer.in_dim,
                    layer.out_dim,
                    input,
                    (layer.in_dim, 1),
                    &layer.w,
                    (1, layer.in_dim),
                    1.0,
                    z,
                    (layer.out_dim, 1),
                );
            }
            let a = &mut rest[0];
            a.clear();
            if l + 1 < n {
                a.extend(z.iter().map(|&v| v.max(0.0)));
            } else {
                a.extend_from_slice(z);
            }
        }
        &ws.a[n - 1]
    }

    /// Q-values of one state (no gradient kept): a convenience for acting.
    pub fn q_values(&self, x: &[f32], ws: &mut Workspace) -> Vec<f32> {
        self.forward(x, 1, ws).to_vec()
    }

    /// Backward pass after [`QNet::forward`] on the same `x` and `batch`: `d_out` is
    /// `dLoss/dOutput` (`[batch, out]`). Writes the gradients of every parameter into `g`.
    pub fn backward(
        &self,
        x: &[f32],
        batch: usize,
        d_out: &[f32],
        ws: &mut Workspace,
        g: &mut Grads,
    ) {
        let n = self.layers.len();
        g.layers.resize_with(n, || (Vec::new(), Vec::new()));
        ws.delta.clear();
        ws.delta.extend_from_slice(d_out);
        for l in (0..n).rev() {
            let layer = &self.layers[l];
            let input: &[f32] = if l == 0 { x } else { &ws.a[l - 1] };
            let (dw, db) = &mut g.layers[l];
            dw.clear();
            dw.resize(layer.w.len(), 0.0);
            // dW[out x in] = delta^T[out x B] * input[B x in]
            gemm(
                layer.out_dim,
                batch,
                layer.in_dim,
                &ws.delta,
                (1, layer.out_dim),
                input,
                (layer.in_dim, 1),
                0.0,
                dw,
                (layer.in_dim, 1),
            );
            db.clear();
            db.resize(layer.out_dim, 0.0);
            for row in ws.delta.chunks_exact(layer.out_dim) {
                for (d, &v) in db.iter_mut().zip(row) {
                    *d += v;
                }
            }
            if l > 0 {
                // delta_prev[B x in] = delta[B x out] * W[out x in], masked by relu'(z_(l-1)).
                ws.delta_prev.clear();
                ws.delta_prev.resize(batch * layer.in_dim, 0.0);
                gemm(
                    batch,
                    layer.out_dim,
                    layer.in_dim,
                    &ws.delta,
                    (layer.out_dim, 1),
                    &layer.w,
                    (layer.in_dim, 1),
                    0.0,
                    &mut ws.delta_prev,
                    (layer.in_dim, 1),
                );
                for (d, &z) in ws.delta_prev.iter_mut().zip(&ws.z[l - 1]) {
                    if z <= 0.0 {
                        *d = 0.0;
                    }
                }
                std::mem::swap(&mut ws.delta, &mut ws.delta_prev);
            }
        }
    }
}

impl Grads {
    /// Euclidean norm over every gradient of the layers from `first_layer` on.
    pub fn norm(&self, first_layer: usize) -> f32 {
        self.layers[first_layer..]
            .iter()
            .flat_map(|(w, b)| w.iter().chain(b))
            .map(|v| v * v)
            .sum::<f32>()
            .sqrt()
    }

    /// Scales every gradient by `s`.
    pub fn scale(&mut self, s: f32) {
        for (w, b) in &mut self.layers {
            w.iter_mut().chain(b.iter_mut()).for_each(|v| *v *= s);
        }
    }
}

/// Adam (Kingma & Ba 2015) with PyTorch's defaults for betas and epsilon.
#[derive(Debug, Clone)]
pub struct Adam {
    /// Learning rate.
    pub lr: f32,
    beta1: f32,
    beta2: f32,
    eps: f32,
    t: i32,
    m: Vec<(Vec<f32>, Vec<f32>)>,
    v: Vec<(Vec<f32>, Vec<f32>)>,
}

impl Adam {
    /// Adam for `net` with learning rate `lr`, `betas = (0.9, 0.999)`, `eps = 1e-8`.
    pub fn new(net: &QNet, lr: f32) -> Self {
        let zeros = || {
            net.layers
                .iter()
                .map(|l| (vec![0.0; l.w.len()], vec![0.0; l.b.len()]))
                .collect()
        };
        Adam {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            t: 0,
            m: zeros(),
            v: zeros(),
        }
    }

    /// The same optimiser with Adam's `eps` set (Stable-Baselines3's actor-critic policies use
    /// 1e-5).
    pub fn with_eps(mut self, eps: f32) -> Self {
        self.eps = eps;
        self
    }

    /// One step on the layers from `first_layer` on (earlier layers are frozen).
    pub fn step(&mut self, net: &mut QNet, g: &Grads, first_layer: usize) {
        self.t += 1;
        let bc1 = 1.0 - self.beta1.powi(self.t);
        let bc2 = 1.0 - self.beta2.powi(self.t);
        let step = self.lr / bc1;
        for l in first_layer..net.layers.len() {
            let layer = &mut net.layers[l];
            let (gw, gb) = &g.layers[l];
            let (mw, mb) = &mut self.m[l];
            let (vw, vb) = &mut self.v[l];
            let (b1, b2, eps) = (self.beta1, self.beta2, self.eps);
            adam_update(&mut layer.w, gw, mw, vw, (b1, b2, eps, step, bc2));
            adam_update(&mut layer.b, gb, mb, vb, (b1, b2, eps, step, bc2));
        }
    }
}

/// The element-wise Adam update of one parameter tensor, written as a plain indexed loop over
/// equal-length slices so that it vectorises (sqrt and division included).
fn adam_update(
    p: &mut [f32],
    g: &[f32],
    m: &mut [f32],
    v: &mut [f32],
    (b1, b2, eps, step, bc2): (f32, f32, f32, f32, f32),
) {
    let n = p.len();
    let (g, m, v) = (&g[..n], &mut m[..n], &mut v[..n]);
    // Moments of parameters whose gradient stays 0 (dead ReLUs) decay geometrically into
    // subnormal floats, which x86 computes far more slowly (the step ran 2.7x slower); flush them to zero (numerically exact
    // for the update: they are below 1e-30 and eps is 1e-8).
    let flush = |x: f32| if x.abs() < 1e-30 { 0.0 } else { x };
    for i in 0..n {
        m[i] = flush(b1 * m[i] + (1.0 - b1) * g[i]);
        v[i] = flush(b2 * v[i] + (1.0 - b2) * g[i] * g[i]);
        p[i] -= step * m[i] / ((v[i] / bc2).sqrt() + eps);
    }
}

/// Huber loss with `delta = 1` averaged over the batch (PyTorch `smooth_l1_loss`, as
/// Stable-Baselines3's DQN uses), and its gradient with respect to each prediction.
pub fn huber(pred: &[f32], target: &[f32], grad: &mut Vec<f32>) -> f32 {
    let n = pred.len().max(1) as f32;
    grad.clear();
    let mut loss = 0.0;
    for (&p, &y) in pred.iter().zip(target) {
        let e = p - y;
        if e.abs() < 1.0 {
            loss += 0.5 * e * e;
            grad.push(e / n);
        } else {
            loss += e.abs() - 0.5;
            grad.push(e.signum() / n);
        }
    }
    loss / n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{Purpose, stream};

    /// Loss = sum of output * fixed weights, so dLoss/dOutput = weights.
    fn scalar_loss(net: &QNet, x: &[f32], batch: usize, c: &[f32]) -> f64 {
        let mut ws = Workspace::default();
        net.forward(x, batch, &mut ws)
            .iter()
            .zip(c)
            .map(|(&o, &w)| (o * w) as f64)
            .sum()
    }

    #[test]
    fn gradients_match_finite_differences_in_every_layer() {
        let mut rng = stream(Purpose::Other, &[42]);
        let net = QNet::new(&[5, 7, 6, 4, 3], &mut rng);
        let batch = 4;
        let x: Vec<f32> = (0..batch * 5)
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let c: Vec<f32> = (0..batch * 3)
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let mut ws = Workspace::default();
        net.forward(&x, batch, &mut ws);
        let mut g = Grads::default();
        net.backward(&x, batch, &c, &mut ws, &mut g);
        let h = 1e-3f32;
        for l in 0..net.layers.len() {
            for (which, len) in [(0, net.layers[l].w.len()), (1, net.layers[l].b.len())] {
                for i in (0..len).step_by(3) {
                    let mut plus = net.clone();
                    let mut minus = net.clone();
                    let (pp, mm) = if which == 0 {
                        (&mut plus.layers[l].w[i], &mut minus.layers[l].w[i])
                    } else {
                        (&mut plus.layers[l].b[i], &mut minus.layers[l].b[i])
                    };
                    *pp += h;
                    *mm -= h;
                    let fd = (scalar_loss(&plus, &x, batch, &c)
                        - scalar_loss(&minus, &x, batch, &c))
                        / (2.0 * h as f64);
                    let an = if which == 0 {
                        g.layers[l].0[i]
                    } else {
                        g.layers[l].1[i]
                    } as f64;
                    assert!(
                        (fd - an).abs() < 2e-3 * (1.0 + an.abs()),
                        "layer {l} {} {i}: fd {fd} vs {an}",
                        if which == 0 { "W" } else { "b" }
                    );
                }
            }
        }
    }

    #[test]
    fn single_row_forward_equals_the_batched_gemm_path() {
        let mut rng = stream(Purpose::Other, &[5]);
        let net = QNet::new(&[13, 128, 128, 128, 3], &mut rng);
        let x: Vec<f32> = (0..3 * 13).map(|_| rng.random_range(-1.0..1.0)).collect();
        let mut ws = Workspace::default();
        let batched = net.forward(&x, 3, &mut ws).to_vec();
        for r in 0..3 {
            let one = net.q_values(&x[r * 13..(r + 1) * 13], &mut ws);
            for k in 0..3 {
                assert!(
                    (one[k] - batched[r * 3 + k]).abs() < 1e-4,
                    "row {r}: {one:?} vs {:?}",
                    &batched[r * 3..r * 3 + 3]
                );
            }
        }
    }

    #[test]
    fn adam_decreases_the_loss_on_a_fixed_regression() {
        let mut rng = stream(Purpose::Other, &[7]);
        let mut net = QNet::new(&[4, 32, 32, 2], &mut rng);
        let batch = 64;
        let x: Vec<f32> = (0..batch * 4)
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let y: Vec<f32> = x
            .chunks(4)
            .flat_map(|r| [r[0] * r[1] + r[2], (r[3] * 3.0).sin()])
            .collect();
        let mut adam = Adam::new(&net, 1e-2);
        let (mut ws, mut g, mut dl) = (Workspace::default(), Grads::default(), Vec::new());
        let first = {
            let out = net.forward(&x, batch, &mut ws).to_vec();
            huber(&out, &y, &mut dl)
        };
        let mut last = first;
        for _ in 0..300 {
            let out = net.forward(&x, batch, &mut ws).to_vec();
            last = huber(&out, &y, &mut dl);
            net.backward(&x, batch, &dl, &mut ws, &mut g);
            adam.step(&mut net, &g, 0);
        }
        assert!(last < 0.1 * first, "loss {first} -> {last}");
    }

    #[test]
    fn frozen_layers_do_not_move() {
        let mut rng = stream(Purpose::Other, &[8]);
        let mut net = QNet::new(&[3, 8, 8, 2], &mut rng);
        let before = net.clone();
        let x = [0.1f32, -0.3, 0.7];
        let (mut ws, mut g) = (Workspace::default(), Grads::default());
        net.forward(&x, 1, &mut ws);
        net.backward(&x, 1, &[1.0, -1.0], &mut ws, &mut g);
        let mut adam = Adam::new(&net, 1e-2);
        adam.step(&mut net, &g, 2);
        assert_eq!(net.layers[0], before.layers[0]);
        assert_eq!(net.layers[1], before.layers[1]);
        assert_ne!(net.layers[2], before.layers[2]);
    }

    #[test]
    fn huber_is_quadratic_inside_and_linear_outside() {
        let mut g = Vec::new();
        let l = huber(&[0.5, 3.0], &[0.0, 0.0], &mut g);
        assert!((l - (0.125 + 2.5) / 2.0).abs() < 1e-6);
        assert_eq!(g, vec![0.25, 0.5]);
    }
}
