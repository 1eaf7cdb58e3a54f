//! The radio map: what the UEs' own reports say about the city, square by square.
//!
//! Sparse, keyed by (horizontal square, height band); each mapped square holds, for every cell,
//! the count, mean and variance (exact fixed-point sums, [`CellStat`]) of the **de-filtered**
//! SINR reported there. Reports
//! arrive L3-filtered (TS 38.331 §5.5.3.2, `F_t = (1 - a) F_(t-1) + a M_t`, `a = 1/2^(k/4)`);
//! averaging filtered values maps a lagged field (one step of lag costs ~4 dB rms that more
//! flights never remove, `shared/research/q1.md`), so [`Defilter`] inverts the filter first:
//! `M_t = (F_t - (1 - a) F_(t-1)) / a`, exact for the filter's own arithmetic.
//!
//! **Why SINR, not RSRP.** The reports this xApp receives (E2SM-KPM SS-SINR, the paper's state)
//! carry SINR per cell, and every cell transmits at full load, so a cell's SINR is a fixed
//! function of the RSRP vector at the point: mapping RSRP would need a report the UEs do not
//! send, and composing SINR from mapped powers gains nothing while the load is not modelled.
//! Mapping per-cell SINR also keeps the map in the unit the outage threshold is in.
//!
//! **Unknown is unknown.** A query where no report was ever mapped answers count 0; it never
//! falls back to the channel model's expectation (the old 10 m `rem-planner` did, and its
//! 1121-1463 costs on never-flown paths came from exactly that).
//!
//! **Bounded.** At most `max_squares` squares. When a new square would exceed the cap, the
//! eighth of the squares updated longest ago is evicted in one pass (least recently updated
//! first; amortised O(1) per report). Evictions are counted.
//!
//! Pure: no I/O. Serialised as versioned JSON with the network hash; a map of another network,
//! cell count or format version is refused.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use crate::geometry::Position;
use crate::series::Series;

/// Format version of the serialised map.
pub const MAP_FORMAT_VERSION: u32 = 1;

/// How the map is keyed and bounded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapConfig {
    /// Side of a horizontal square, metres (default 1: SINR moves 7.7-10 dB rms per metre).
    pub square_m: f64,
    /// Height of a band, metres (default 5).
    pub band_m: f64,
    /// Most squares held; beyond, the least recently updated eighth is evicted.
    pub max_squares: usize,
}

impl Default for MapConfig {
    fn default() -> Self {
        MapConfig {
            square_m: 1.0,
            band_m: 5.0,
            max_squares: 1_000_000,
        }
    }
}

impl MapConfig {
    /// Every problem with the values, each `key: message` under `prefix`.
    pub fn problems(&self, prefix: &str) -> Vec<String> {
        let mut out = Vec::new();
        if !(self.square_m.is_finite() && (0.05..=100.0).contains(&self.square_m)) {
            out.push(format!("{prefix}square_m: must be within 0.05..=100 m"));
        }
        if !(self.band_m.is_finite() && (0.5..=500.0).contains(&self.band_m)) {
            out.push(format!("{prefix}band_m: must be within 0.5..=500 m"));
        }
        if !(8..=100_000_000).contains(&self.max_squares) {
            out.push(format!("{prefix}max_squares: must be within 8..=100000000"));
        }
        out
    }
}

/// Fixed-point steps per dB of the map's sums (2^-10 dB, far below any measurement error).
const Q_PER_DB: f64 = 1024.0;
/// Values are clamped to +-this many dB before they are summed.
const MAX_ABS_DB: f64 = 500.0;

/// What the map knows of one cell in one square: the count and the fixed-point sum and sum of
/// squares of the values mapped. Integer sums make the map independent of the order reports
/// arrive in (the xApp's node streams interleave them), so an xApp and the offline evaluator
/// that map the same reports hold the same map, bit for bit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CellStat {
    /// Reports mapped.
    pub count: u32,
    /// Sum of the values, in 2^-10 dB.
    pub sum: i64,
    /// Sum of their squares, in 2^-20 dB².
    pub sumsq: u64,
}

impl CellStat {
    /// Folds in one value, dB.
    fn push(&mut self, x: f64) {
        let q = (x.clamp(-MAX_ABS_DB, MAX_ABS_DB) * Q_PER_DB).round() as i64;
        self.count = self.count.saturating_add(1);
        self.sum = self.sum.saturating_add(q);
        self.sumsq = self
            .sumsq
            .saturating_add(q.unsigned_abs() * q.unsigned_abs());
    }

    /// Mean, dB (0 with no report).
    pub fn mean(&self) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        self.sum as f64 / self.count as f64 / Q_PER_DB
    }

    /// Sample variance, dB² (`None` below two reports), computed exactly from the sums.
    pub fn variance(&self) -> Option<f64> {
        if self.count < 2 {
            return None;
        }
        let n = self.count as i128;
        let num = n * self.sumsq as i128 - (self.sum as i128) * (self.sum as i128);
        Some((num.max(0) as f64 / (n * (n - 1)) as f64) / (Q_PER_DB * Q_PER_DB))
    }
}

/// A square's key: horizontal indices and height band.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
struct Key {
    ix: i32,
    iy: i32,
    band: i16,
}

/// Inverts the L3 filter for one UE: from the filtered reports back to the measurements.
#[derive(Debug, Clone)]
pub struct Defilter {
    a: f64,
    prev: Vec<f64>,
    out: Vec<f64>,
    primed: bool,
}

impl Defilter {
    /// For filter coefficient `k` (TS 38.331 `a = 1/2^(k/4)`; 0: no filtering) and `n` cells.
    pub fn new(k: u32, n: usize) -> Self {
        Defilter {
            a: 1.0 / 2f64.powf(k as f64 / 4.0),
            prev: vec![0.0; n],
            out: vec![0.0; n],
            primed: false,
        }
    }

    /// The measurement behind the filtered report `f` (the filter starts at the first
    /// measurement, so the first report is returned as it is).
    pub fn push(&mut self, f: &[f64]) -> &[f64] {
        if self.prev.len() != f.len() {
            self.prev = vec![0.0; f.len()];
            self.out = vec![0.0; f.len()];
            self.primed = false;
        }
        if self.primed {
            for ((o, &x), p) in self.out.iter_mut().zip(f).zip(&self.prev) {
                *o = (x - (1.0 - self.a) * p) / self.a;
            }
        } else {
            self.out.copy_from_slice(f);
            self.primed = true;
        }
        self.prev.copy_from_slice(f);
        &self.out
    }

    /// Forgets the previous report (a new flight, or a gap in the reports).
    pub fn restart(&mut self) {
        self.primed = false;
    }
}

/// One UE's reports on their way into the map: the de-filtered measurement of each report whose
/// filter history is known, step by step.
#[derive(Debug, Clone)]
pub struct ReportFeed {
    defilter: Defilter,
    last: Option<usize>,
}

impl ReportFeed {
    /// For filter coefficient `k` and `n` cells.
    pub fn new(k: u32, n: usize) -> Self {
        ReportFeed {
            defilter: Defilter::new(k, n),
            last: None,
        }
    }

    /// The measurement behind the filtered report `f` of plan step `step`, when it can be
    /// recovered: the flight's first report (step 0, where the filter starts at the
    /// measurement) or the report one step after the previous one. After a gap, a repeat or a
    /// start mid-flight the filter's history is unknown: the report only primes the inversion
    /// and `None` is returned. Unmeasured cells are NaN in `f` and stay NaN.
    pub fn push(&mut self, step: usize, f: &[f64]) -> Option<&[f64]> {
        let follows = match self.last {
            None => step == 0,
            Some(l) => step == l + 1,
        };
        if !follows {
            self.defilter.restart();
        }
        self.last = Some(step);
        let out = self.defilter.push(f);
        follows.then_some(out)
    }
}

/// What the map says along a plan: per step and cell, the count, mean and variance.
#[derive(Debug, Clone)]
pub struct PlanEstimate {
    /// Mean de-filtered SINR, dB (0 where the count is 0).
    pub mean: Series,
    /// Sample variance, dB² (NaN below two reports).
    pub variance: Series,
    /// Reports per step and cell, row-major (steps x cells).
    pub count: Vec<u32>,
    n_cells: usize,
}

impl PlanEstimate {
    /// Reports behind step `t`, cell `k`.
    pub fn count(&self, t: usize, k: usize) -> u32 {
        self.count[t * self.n_cells + k]
    }

    /// Whether every cell is mapped at step `t`.
    pub fn mapped(&self, t: usize) -> bool {
        t < self.mean.steps() && (0..self.n_cells).all(|k| self.count(t, k) > 0)
    }

    /// Fraction of steps where every cell is mapped.
    pub fn coverage(&self) -> f64 {
        let steps = self.mean.steps();
        if steps == 0 {
            return 0.0;
        }
        (0..steps).filter(|&t| self.mapped(t)).count() as f64 / steps as f64
    }
}

/// Why a serialised map was refused.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    /// Not a map (bad JSON, or a field missing or of the wrong type).
    #[error("not a radio map: {0}")]
    Parse(#[from] serde_json::Error),
    /// Written by another format version.
    #[error("radio map format version {found}, this build reads version {MAP_FORMAT_VERSION}")]
    Version {
        /// The file's version.
        found: u32,
    },
    /// Built in another network.
    #[error(
        "radio map of network {found}, the scenario is network {expected}: a map of another network is refused"
    )]
    Network {
        /// The map's network hash.
        found: String,
        /// The scenario's.
        expected: String,
    },
    /// Inconsistent content.
    #[error("radio map is inconsistent: {0}")]
    Invalid(String),
}

/// The radio map.
#[derive(Debug, Clone)]
pub struct RadioMap {
    config: MapConfig,
    n_cells: usize,
    network_hash: String,
    index: HashMap<Key, u32>,
    keys: Vec<Key>,
    stamps: Vec<u64>,
    stats: Vec<CellStat>,
    clock: u64,
    reports: u64,
    evicted: u64,
}

/// The serialised form.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MapFile {
    format_version: u32,
    network_hash: String,
    n_cells: usize,
    config: MapConfig,
    reports: u64,
    evicted: u64,
    /// `(ix, iy, band, [count, sum, sumsq] per cell)`, in key order.
    squares: Vec<(i32, i32, i16, Vec<CellStat>)>,
}

impl RadioMap {
    /// An empty map of `n_cells` cells in the network `network_hash`.
    pub fn new(config: MapConfig, n_cells: usize, network_hash: impl Into<String>) -> Self {
        RadioMap {
            config,
            n_cells,
            network_hash: network_hash.into(),
            index: HashMap::new(),
            keys: Vec::new(),
            stamps: Vec::new(),
            stats: Vec::new(),
            clock: 0,
            reports: 0,
            evicted: 0,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &MapConfig {
        &self.config
    }

    /// Number of cells.
    pub fn n_cells(&self) -> usize {
        self.n_cells
    }

    /// Network hash of the scenario the map belongs to.
    pub fn network_hash(&self) -> &str {
        &self.network_hash
    }

    /// Squares mapped.
    pub fn squares(&self) -> usize {
        self.keys.len()
    }

    /// Reports mapped since the map was made.
    pub fn reports(&self) -> u64 {
        self.reports
    }

    /// Squares evicted by the cap since the map was made.
    pub fn evicted(&self) -> u64 {
        self.evicted
    }

    /// Bytes one mapped square costs: its key, stamp and cell statistics, plus its index entry
    /// (key, slot and the hash table's control byte, at the table's 7/8 load).
    pub fn bytes_per_square(&self) -> usize {
        let entry = std::mem::size_of::<Key>() + std::mem::size_of::<u32>() + 1;
        std::mem::size_of::<Key>()
            + std::mem::size_of::<u64>()
            + self.n_cells * std::mem::size_of::<CellStat>()
            + entry * 8 / 7
    }

    /// Memory held by the map's tables (capacity, not just length), bytes.
    pub fn memory_bytes(&self) -> usize {
        let entry = std::mem::size_of::<Key>() + std::mem::size_of::<u32>() + 1;
        self.index.capacity() * entry
            + self.keys.capacity() * std::mem::size_of::<Key>()
            + self.stamps.capacity() * std::mem::size_of::<u64>()
            + self.stats.capacity() * std::mem::size_of::<CellStat>()
    }

    fn key(&self, p: &Position) -> Option<Key> {
        // Squares and bands are centred on multiples of their size: plans sampled at whole
        // metres (axis-aligned legs from whole-metre waypoints) sit at centres, far from a
        // boundary, so the nanometre error of a WGS84 round trip never moves a sample across.
        let ix = (p.x / self.config.square_m + 0.5).floor();
        let iy = (p.y / self.config.square_m + 0.5).floor();
        let band = (p.z / self.config.band_m + 0.5).floor();
        let fits = |v: f64, lim: f64| v.is_finite() && v.abs() < lim;
        (fits(ix, i32::MAX as f64) && fits(iy, i32::MAX as f64) && fits(band, i16::MAX as f64))
            .then_some(Key {
                ix: ix as i32,
                iy: iy as i32,
                band: band as i16,
            })
    }

    /// Maps one de-filtered measurement (`m[k]`: SINR of cell `k`, dB) taken at `p`. A cell
    /// whose value is not finite (not measured) is skipped; a report with no finite value, of
    /// another cell count, or at a position off the key range is ignored (returns false).
    pub fn add(&mut self, p: &Position, m: &[f64]) -> bool {
        if m.len() != self.n_cells || !m.iter().any(|v| v.is_finite()) {
            return false;
        }
        let Some(key) = self.key(p) else {
            return false;
        };
        let slot = self.touch(key);
        let n = self.n_cells;
        for (st, &x) in self.stats[slot * n..(slot + 1) * n].iter_mut().zip(m) {
            if x.is_finite() {
                st.push(x);
            }
        }
        self.reports += 1;
        true
    }

    /// The slot of square `key`, made (evicting first at the cap) if it is new, stamped as
    /// updated now.
    fn touch(&mut self, key: Key) -> usize {
        self.clock += 1;
        let slot = match self.index.get(&key) {
            Some(&s) => s as usize,
            None => {
                if self.keys.len() >= self.config.max_squares {
                    self.evict();
                }
                let s = self.keys.len();
                self.index.insert(key, s as u32);
                self.keys.push(key);
                self.stamps.push(0);
                self.stats
                    .extend(std::iter::repeat_n(CellStat::default(), self.n_cells));
                s
            }
        };
        self.stamps[slot] = self.clock;
        slot
    }

    /// Drops the eighth of the squares updated longest ago (at least one).
    fn evict(&mut self) {
        let drop = (self.keys.len() / 8).max(1);
        let mut order: Vec<u64> = self.stamps.clone();
        let (_, &mut cut, _) = order.select_nth_unstable(drop - 1);
        let n = self.n_cells;
        let mut kept = 0;
        let mut removed = 0;
        for s in 0..self.keys.len() {
            if self.stamps[s] <= cut && removed < drop {
                removed += 1;
                continue;
            }
            if kept != s {
                self.keys[kept] = self.keys[s];
                self.stamps[kept] = self.stamps[s];
                self.stats.copy_within(s * n..(s + 1) * n, kept * n);
            }
            kept += 1;
        }
        self.keys.truncate(kept);
        self.stamps.truncate(kept);
        self.stats.truncate(kept * n);
        self.index.clear();
        for (s, k) in self.keys.iter().enumerate() {
            self.index.insert(*k, s as u32);
        }
        self.evicted += removed as u64;
    }

    /// What the map holds at `p`, one entry per cell (`None`: never mapped).
    pub fn at(&self, p: &Position) -> Option<&[CellStat]> {
        let s = *self.index.get(&self.key(p)?)? as usize;
        Some(&self.stats[s * self.n_cells..(s + 1) * self.n_cells])
    }

    /// Maps a whole flight: the filtered reports `reported` at `positions`, de-filtered with
    /// coefficient `l3_filter_k`.
    pub fn add_flight(&mut self, positions: &[Position], reported: &Series, l3_filter_k: u32) {
        let mut feed = ReportFeed::new(l3_filter_k, reported.n_cells());
        for (t, p) in positions.iter().enumerate().take(reported.steps()) {
            if let Some(m) = feed.push(t, reported.row(t)) {
                let m = m.to_vec();
                self.add(p, &m);
            }
        }
    }

    /// The map along `plan`: count, mean and variance per step and cell.
    pub fn along(&self, plan: &[Position]) -> PlanEstimate {
        let n = self.n_cells;
        let mut mean = Series::zeros(plan.len(), n);
        let mut variance = Series::zeros(plan.len(), n);
        let mut count = vec![0; plan.len() * n];
        for (t, p) in plan.iter().enumerate() {
            let cells = self.at(p);
            for k in 0..n {
                let st = cells.map(|c| c[k]).unwrap_or_default();
                count[t * n + k] = st.count;
                mean.row_mut(t)[k] = st.mean();
                variance.row_mut(t)[k] = st.variance().unwrap_or(f64::NAN);
            }
        }
        PlanEstimate {
            mean,
            variance,
            count,
            n_cells: n,
        }
    }

    /// Adds `other`'s reports to this map: every square's counts and fixed-point sums added,
    /// squares this map lacks inserted (in key order, so the result does not depend on how
    /// either map was filled). Integer sums make the merge exact: maps built by several xApp
    /// replicas from disjoint shares of the reports, merged, equal bit for bit the one map a
    /// single replica builds from all of them, as long as neither the cap (`max_squares`)
    /// evicted nor a sum saturated (2^63 in 2^-10 dB: never in practice). Refused, leaving this
    /// map unchanged, for a map of another network, cell count or square/band size.
    pub fn merge(&mut self, other: &RadioMap) -> Result<(), MapError> {
        if other.network_hash != self.network_hash {
            return Err(MapError::Network {
                found: other.network_hash.clone(),
                expected: self.network_hash.clone(),
            });
        }
        if other.n_cells != self.n_cells
            || other.config.square_m != self.config.square_m
            || other.config.band_m != self.config.band_m
        {
            return Err(MapError::Invalid(format!(
                "cannot merge a map of {} cells in {} m squares and {} m bands into one of {} \
                 cells in {} m squares and {} m bands",
                other.n_cells,
                other.config.square_m,
                other.config.band_m,
                self.n_cells,
                self.config.square_m,
                self.config.band_m
            )));
        }
        let n = self.n_cells;
        let mut order: Vec<usize> = (0..other.keys.len()).collect();
        order.sort_by_key(|&s| other.keys[s]);
        for s in order {
            let slot = self.touch(other.keys[s]);
            let from = &other.stats[s * n..(s + 1) * n];
            for (to, add) in self.stats[slot * n..(slot + 1) * n].iter_mut().zip(from) {
                to.count = to.count.saturating_add(add.count);
                to.sum = to.sum.saturating_add(add.sum);
                to.sumsq = to.sumsq.saturating_add(add.sumsq);
            }
        }
        self.reports += other.reports;
        self.evicted += other.evicted;
        Ok(())
    }

    /// The map as versioned JSON, squares in key order (the same map writes the same bytes).
    pub fn to_json(&self) -> String {
        let mut order: Vec<usize> = (0..self.keys.len()).collect();
        order.sort_by_key(|&s| self.keys[s]);
        let n = self.n_cells;
        let file = MapFile {
            format_version: MAP_FORMAT_VERSION,
            network_hash: self.network_hash.clone(),
            n_cells: n,
            config: self.config.clone(),
            reports: self.reports,
            evicted: self.evicted,
            squares: order
                .into_iter()
                .map(|s| {
                    let k = self.keys[s];
                    (k.ix, k.iy, k.band, self.stats[s * n..(s + 1) * n].to_vec())
                })
                .collect(),
        };
        serde_json::to_string(&file).unwrap_or_default()
    }

    /// Reads a map written by [`RadioMap::to_json`]; `network_hash`, when given, must match.
    pub fn from_json(text: &str, network_hash: Option<&str>) -> Result<Self, MapError> {
        #[derive(Deserialize)]
        struct Version {
            format_version: u32,
        }
        let v: Version = serde_json::from_str(text)?;
        if v.format_version != MAP_FORMAT_VERSION {
            return Err(MapError::Version {
                found: v.format_version,
            });
        }
        let f: MapFile = serde_json::from_str(text)?;
        if let Some(h) = network_hash.filter(|h| *h != f.network_hash) {
            return Err(MapError::Network {
                found: f.network_hash,
                expected: h.to_string(),
            });
        }
        let problems = f.config.problems("config.");
        if !problems.is_empty() {
            return Err(MapError::Invalid(problems.join("; ")));
        }
        if f.squares.len() > f.config.max_squares {
            return Err(MapError::Invalid(format!(
                "{} squares, more than its cap {}",
                f.squares.len(),
                f.config.max_squares
            )));
        }
        let mut map = RadioMap::new(f.config, f.n_cells, f.network_hash);
        map.reports = f.reports;
        map.evicted = f.evicted;
        for (ix, iy, band, cells) in f.squares {
            if cells.len() != f.n_cells {
                return Err(MapError::Invalid(format!(
                    "square ({ix}, {iy}, {band}) has {} cells, the map {}",
                    cells.len(),
                    f.n_cells
                )));
            }
            let limit = (MAX_ABS_DB * Q_PER_DB) as i128;
            if cells
                .iter()
                .any(|c| (c.sum as i128).abs() > limit * c.count as i128)
            {
                return Err(MapError::Invalid(format!(
                    "square ({ix}, {iy}, {band}) holds a mean beyond +-{MAX_ABS_DB} dB"
                )));
            }
            let key = Key { ix, iy, band };
            let s = map.keys.len();
            if map.index.insert(key, s as u32).is_some() {
                return Err(MapError::Invalid(format!(
                    "square ({ix}, {iy}, {band}) appears twice"
                )));
            }
            map.keys.push(key);
            map.stamps.push(0);
            map.stats.extend(cells);
        }
        Ok(map)
    }
}

/// What a map policy reads: the map along a plan. [`RadioMap`] itself (offline: a map fixed for
/// the run) and a lock around one (the xApp: the map its reports keep updating) both are.
pub trait MapView: Send + Sync + std::fmt::Debug {
    /// Number of cells.
    fn n_cells(&self) -> usize;
    /// The map along `plan`.
    fn along(&self, plan: &[Position]) -> PlanEstimate;
}

impl MapView for RadioMap {
    fn n_cells(&self) -> usize {
        self.n_cells
    }
    fn along(&self, plan: &[Position]) -> PlanEstimate {
        RadioMap::along(self, plan)
    }
}

impl MapView for std::sync::RwLock<RadioMap> {
    fn n_cells(&self) -> usize {
        self.read().unwrap_or_else(|p| p.into_inner()).n_cells
    }
    fn along(&self, plan: &[Position]) -> PlanEstimate {
        self.read().unwrap_or_else(|p| p.into_inner()).along(plan)
    }
}

impl PartialEq for RadioMap {
    fn eq(&self, other: &Self) -> bool {
        self.to_json() == other.to_json()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radio::l3::L3Filter;

    fn map(n: usize) -> RadioMap {
        RadioMap::new(MapConfig::default(), n, "net")
    }

    #[test]
    fn defilter_recovers_the_measurements_behind_l3_filtered_reports() {
        for k in [0, 4, 8] {
            let mut f = L3Filter::new(k, 2);
            let mut d = Defilter::new(k, 2);
            for t in 0..50 {
                let m = [(t as f64 * 0.7).sin() * 10.0, -(t as f64) * 0.3];
                let back = d.push(f.update(&m)).to_vec();
                assert!((back[0] - m[0]).abs() < 1e-9 && (back[1] - m[1]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_feed_maps_only_reports_whose_filter_history_it_knows() {
        let mut f = L3Filter::new(4, 1);
        let mut feed = ReportFeed::new(4, 1);
        let m: Vec<f64> = (0..6).map(|t| t as f64 * 3.0).collect();
        let filtered: Vec<f64> = m.iter().map(|&x| f.update(&[x])[0]).collect();
        assert_eq!(feed.push(0, &[filtered[0]]), Some(&[0.0][..]));
        assert_eq!(feed.push(1, &[filtered[1]]), Some(&[3.0][..]));
        // Step 2 lost: step 3 only primes; step 4 follows it again.
        assert_eq!(feed.push(3, &[filtered[3]]), None);
        let back = feed.push(4, &[filtered[4]]).unwrap()[0];
        assert!((back - 12.0).abs() < 1e-9);
        // A start mid-flight is not mapped either.
        assert_eq!(ReportFeed::new(4, 1).push(5, &[filtered[5]]), None);
    }

    #[test]
    fn a_square_holds_count_mean_and_variance_per_cell() {
        let mut m = map(2);
        let p = Position::new(10.2, 3.9, 25.0);
        assert!(m.add(&p, &[1.0, -4.0]));
        assert!(m.add(&Position::new(9.6, 4.4, 26.0), &[3.0, -2.0]));
        let c = m.at(&p).unwrap();
        assert_eq!(c[0].count, 2);
        assert_eq!(c[0].mean(), 2.0);
        assert_eq!(c[1].mean(), -3.0);
        assert_eq!(c[0].variance(), Some(2.0));
        // Another square, another height band: unknown, never a model's guess.
        assert!(m.at(&Position::new(10.6, 3.9, 25.0)).is_none());
        assert!(m.at(&Position::new(10.2, 3.9, 28.0)).is_none());
        assert!(
            m.at(&Position::new(10.0 - 1e-9, 4.0 + 1e-9, 25.0 + 1e-9))
                .is_some()
        );
        let est = m.along(&[p, Position::new(500.0, 0.0, 25.0)]);
        assert!(est.mapped(0) && !est.mapped(1));
        assert_eq!(est.count(1, 0), 0);
        assert_eq!(est.coverage(), 0.5);
    }

    #[test]
    fn unmeasured_cells_are_skipped_and_unusable_reports_ignored() {
        let mut m = map(2);
        let p = Position::new(0.0, 0.0, 20.0);
        assert!(!m.add(&p, &[f64::NAN, f64::NEG_INFINITY]));
        assert!(!m.add(&p, &[0.0]));
        assert_eq!(m.squares(), 0);
        assert!(m.add(&p, &[f64::NAN, 3.0]));
        let c = m.at(&p).unwrap();
        assert_eq!((c[0].count, c[1].count, c[1].mean()), (0, 1, 3.0));
        assert!(!m.along(&[p]).mapped(0));
        let mut m = map(2);
        assert!(!m.add(&Position::new(f64::INFINITY, 0.0, 20.0), &[0.0, 0.0]));
        assert!(!m.add(&Position::new(1e300, 0.0, 20.0), &[0.0, 0.0]));
        assert_eq!(m.squares(), 0);
    }

    #[test]
    fn maps_of_shares_of_the_reports_merged_equal_the_map_of_them_all_bit_for_bit() {
        // Reports on a few squares (many shared), split among three "replicas" in a scrambled
        // order: merged in any order, the maps write the bytes of the single map.
        let mut all = map(3);
        let mut shares = [map(3), map(3), map(3)];
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for _ in 0..2000 {
            let r = next();
            let p = Position::new(
                (r % 7) as f64,
                ((r >> 8) % 5) as f64,
                20.0 + ((r >> 16) % 3) as f64 * 5.0,
            );
            let v = |k: u64| ((r >> (24 + 8 * k)) % 4000) as f64 / 37.0 - 50.0;
            let m = [v(0), if r % 5 == 0 { f64::NAN } else { v(1) }, v(2)];
            assert!(all.add(&p, &m));
            assert!(shares[(next() % 3) as usize].add(&p, &m));
        }
        for order in [[0, 1, 2], [2, 0, 1], [1, 2, 0]] {
            let mut merged = map(3);
            for i in order {
                merged.merge(&shares[i]).expect("same network");
            }
            assert_eq!(merged.to_json(), all.to_json());
            assert_eq!(merged.reports(), 2000);
        }
        // Another network, or another cell count, is refused and changes nothing.
        let mut merged = shares[0].clone();
        let before = merged.to_json();
        assert!(matches!(
            merged.merge(&RadioMap::new(MapConfig::default(), 3, "other")),
            Err(MapError::Network { .. })
        ));
        assert!(matches!(merged.merge(&map(2)), Err(MapError::Invalid(_))));
        assert_eq!(merged.to_json(), before);
    }

    #[test]
    fn the_cap_evicts_the_squares_updated_longest_ago() {
        let cfg = MapConfig {
            max_squares: 16,
            ..MapConfig::default()
        };
        let mut m = RadioMap::new(cfg, 1, "net");
        for i in 0..16 {
            m.add(&Position::new(i as f64, 0.0, 20.0), &[i as f64]);
        }
        // Square 0 is refreshed: square 1 and 2 are now the oldest.
        m.add(&Position::new(0.0, 0.0, 20.0), &[0.0]);
        m.add(&Position::new(100.0, 0.0, 20.0), &[5.0]);
        assert_eq!(m.squares(), 15);
        assert_eq!(m.evicted(), 2);
        assert!(m.at(&Position::new(0.0, 0.0, 20.0)).is_some());
        assert!(m.at(&Position::new(1.0, 0.0, 20.0)).is_none());
        assert!(m.at(&Position::new(2.0, 0.0, 20.0)).is_none());
        assert_eq!(
            m.at(&Position::new(15.0, 0.0, 20.0)).unwrap()[0].mean(),
            15.0
        );
        assert_eq!(
            m.at(&Position::new(100.0, 0.0, 20.0)).unwrap()[0].mean(),
            5.0
        );
        assert!(m.squares() <= 16);
    }

    #[test]
    fn a_map_survives_json_and_a_foreign_or_corrupt_one_is_refused() {
        let mut m = map(2);
        m.add(&Position::new(3.0, 4.0, 25.0), &[1.0, 2.0]);
        m.add(&Position::new(-3.0, 4.0, 25.0), &[5.0, 6.0]);
        let text = m.to_json();
        let back = RadioMap::from_json(&text, Some("net")).unwrap();
        assert_eq!(back, m);
        assert_eq!(back.to_json(), text);
        assert!(matches!(
            RadioMap::from_json(&text, Some("other")),
            Err(MapError::Network { .. })
        ));
        let old = text.replace("\"format_version\":1", "\"format_version\":0");
        assert!(matches!(
            RadioMap::from_json(&old, None),
            Err(MapError::Version { found: 0 })
        ));
        assert!(matches!(
            RadioMap::from_json(&text[..text.len() / 2], None),
            Err(MapError::Parse(_))
        ));
        let twice = text.replace("[-3,4,5,", "[3,4,5,");
        assert!(matches!(
            RadioMap::from_json(&twice, None),
            Err(MapError::Invalid(_))
        ));
    }

    #[test]
    fn bytes_per_square_counts_keys_stamps_stats_and_index() {
        let m = map(5);
        // 12-byte key, 8-byte stamp, 5 x 24-byte stats, index entry 17 bytes at 7/8 load.
        assert_eq!(m.bytes_per_square(), 12 + 8 + 120 + 19);
    }

    #[test]
    fn the_map_does_not_depend_on_the_order_reports_arrive_in() {
        let reports: Vec<(Position, [f64; 2])> = (0..200)
            .map(|i| {
                let x = (i as f64 * 0.37).sin() * 20.0;
                (
                    Position::new((i % 7) as f64, 0.0, 25.0),
                    [x, -x / 3.0 + 0.1],
                )
            })
            .collect();
        let mut a = map(2);
        let mut b = map(2);
        for (p, r) in &reports {
            a.add(p, r);
        }
        for (p, r) in reports.iter().rev() {
            b.add(p, r);
        }
        assert_eq!(a.to_json(), b.to_json());
    }
}
