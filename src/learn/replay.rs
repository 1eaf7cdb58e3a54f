//! Uniform experience replay (a ring buffer of the last `capacity` transitions).

use rand::Rng;

/// A minibatch, laid out for the network: `[batch, dim]` states.
#[derive(Debug, Clone, Default)]
pub struct Batch {
    /// States `s`.
    pub s: Vec<f32>,
    /// Actions.
    pub a: Vec<usize>,
    /// Rewards.
    pub r: Vec<f32>,
    /// Next states `s'`.
    pub s2: Vec<f32>,
    /// 1 where `s'` is terminal (no bootstrap), else 0.
    pub terminal: Vec<f32>,
}

/// The replay buffer.
#[derive(Debug, Clone)]
pub struct Replay {
    capacity: usize,
    dim: usize,
    len: usize,
    next: usize,
    s: Vec<f32>,
    a: Vec<u8>,
    r: Vec<f32>,
    s2: Vec<f32>,
    terminal: Vec<bool>,
}

impl Replay {
    /// An empty buffer holding at most `capacity` transitions (paper: 10,000) of states of
    /// `dim` features.
    pub fn new(capacity: usize, dim: usize) -> Self {
        let capacity = capacity.max(1);
        Replay {
            capacity,
            dim,
            len: 0,
            next: 0,
            s: vec![0.0; capacity * dim],
            a: vec![0; capacity],
            r: vec![0.0; capacity],
            s2: vec![0.0; capacity * dim],
            terminal: vec![false; capacity],
        }
    }

    /// Transitions held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the buffer is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Stores a transition, overwriting the oldest when full. `terminal` is true only for a
    /// real end of the episode, not a time limit. `s` and `s2` hold `dim` features each.
    pub fn push(&mut self, s: &[f32], a: usize, r: f32, s2: &[f32], terminal: bool) {
        let (i, d) = (self.next, self.dim);
        self.s[i * d..(i + 1) * d].copy_from_slice(s);
        self.s2[i * d..(i + 1) * d].copy_from_slice(s2);
        self.a[i] = a as u8;
        self.r[i] = r;
        self.terminal[i] = terminal;
        self.next = (i + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// Samples `n` transitions uniformly with replacement into `out`.
    pub fn sample<R: Rng + ?Sized>(&self, n: usize, rng: &mut R, out: &mut Batch) {
        out.s.clear();
        out.a.clear();
        out.r.clear();
        out.s2.clear();
        out.terminal.clear();
        let d = self.dim;
        for _ in 0..n {
            let i = rng.random_range(0..self.len.max(1));
            out.s.extend_from_slice(&self.s[i * d..(i + 1) * d]);
            out.s2.extend_from_slice(&self.s2[i * d..(i + 1) * d]);
            out.a.push(self.a[i] as usize);
            out.r.push(self.r[i]);
            out.terminal.push(if self.terminal[i] { 1.0 } else { 0.0 });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_buffer_keeps_the_newest_transitions() {
        let mut b = Replay::new(3, 13);
        for k in 0..5 {
            b.push(&[k as f32; 13], k % 3, k as f32, &[0.0; 13], k == 4);
        }
        assert_eq!(b.len(), 3);
        let mut rng = crate::rng::stream(crate::rng::Purpose::Other, &[1]);
        let mut batch = Batch::default();
        b.sample(100, &mut rng, &mut batch);
        assert!(batch.r.iter().all(|&r| r >= 2.0), "only 2, 3, 4 remain");
        assert!(
            batch
                .terminal
                .iter()
                .zip(&batch.r)
                .all(|(&t, &r)| (t == 1.0) == (r == 4.0))
        );
    }
}
