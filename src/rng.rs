//! Named, derived random streams.
//!
//! Every random number comes from a stream derived from a purpose tag and the indices that
//! identify what it is for, never from a global or a thread-local generator, so results do not
//! depend on thread count or on the order tasks run in (`shared/design/channel-model.md`,
//! "Stochastic parts"):
//!
//! - the world from `(world_seed, BS, field)`;
//! - a flight from `(seed, path, episode, UAV)`;
//! - a flight plan from `(flight_seed, mission)`.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The generator every stream uses: ChaCha8, portable and reproducible across platforms.
pub type Stream = ChaCha8Rng;

/// Purpose tags, so that two streams with the same indices but different purposes differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u64)]
pub enum Purpose {
    /// Per-BS world fields (LoS state, shadowing).
    World = 0x5745_4f52_4c44_0001,
    /// Per-flight randomness (measurement error, fading, jitter).
    Flight = 0x464c_4947_4854_0002,
    /// Flight-plan generation.
    Plan = 0x504c_414e_0000_0003,
    /// Anything else a caller needs (training, exploration); give it its own index.
    Other = 0x4f54_4845_5200_0004,
}

/// SplitMix64's finaliser: a bijective 64-bit mixer with good avalanche.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The stream for `purpose` and the identifying `indices` (order matters).
pub fn stream(purpose: Purpose, indices: &[u64]) -> Stream {
    let mut h = mix(purpose as u64);
    for &i in indices {
        h = mix(h ^ mix(i));
    }
    ChaCha8Rng::seed_from_u64(h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn same_indices_give_the_same_stream_and_others_differ() {
        let a: u64 = stream(Purpose::Flight, &[0, 3, 7, 0]).random();
        let b: u64 = stream(Purpose::Flight, &[0, 3, 7, 0]).random();
        let c: u64 = stream(Purpose::Flight, &[0, 3, 8, 0]).random();
        let d: u64 = stream(Purpose::World, &[0, 3, 7, 0]).random();
        let e: u64 = stream(Purpose::Flight, &[3, 0, 7, 0]).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
        assert_ne!(a, e);
    }
}
