//! The agents' observation and action mapping: the one place they are computed, for training,
//! evaluation and the xApp alike.
//!
//! The paper's State equation, `S_t = {p_t, p_(t+1), gamma_t, BS_t, BS_serving}`: 13 floats,
//!
//! | index | feature | normalisation |
//! |---|---|---|
//! | 0-2 | position now `x, y, z` | `2x/W - 1`, `2y/H - 1`, `z / z_max` |
//! | 3-5 | planned position at the next step | same |
//! | 6-8 | SINR report of the three candidates | `(clamp(sinr, -40, 40) - offset) / scale` |
//! | 9-11 | the candidates' cell indices | `index / (cells - 1)` |
//! | 12 | the serving cell's index | `index / (cells - 1)` |
//!
//! Candidates: the serving cell first, then the two strongest other cells (ties: lowest index).
//! Actions: 0 stay, 1 hand over to the strongest other cell, 2 to the second strongest.
//! The constants travel in the ONNX model's metadata ([`Normalisation::to_metadata`]).

use serde::{Deserialize, Serialize};

use super::{CellId, Decision, Measurement, StepContext};
use crate::scenario::Scenario;

/// Width of the observation.
pub const OBS_DIM: usize = 13;
/// Number of actions.
pub const N_ACTIONS: usize = 3;
/// Version of the layout above; stored in every exported model and checked at load.
pub const LAYOUT_VERSION: &str = "uav-handover.observation.v1";

/// Normalisation constants of the observation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Normalisation {
    /// Area width, metres.
    pub width_m: f64,
    /// Area height, metres.
    pub height_m: f64,
    /// Altitude scale, metres.
    pub z_scale_m: f64,
    /// SINR offset, dB.
    pub sinr_offset_db: f64,
    /// SINR scale, dB.
    pub sinr_scale_db: f64,
    /// Number of cells.
    pub n_cells: usize,
}

impl Normalisation {
    /// The constants for a scenario: the area, the maximum altitude, SINR centred on 0 dB and
    /// scaled by 20 dB.
    pub fn for_scenario(s: &Scenario) -> Self {
        Normalisation {
            width_m: s.area.width_m,
            height_m: s.area.height_m,
            z_scale_m: s.uav.max_altitude_m,
            sinr_offset_db: 0.0,
            sinr_scale_db: 20.0,
            n_cells: s.cells.len(),
        }
    }

    /// As `(key, value)` pairs for ONNX `metadata_props`.
    pub fn to_metadata(&self) -> Vec<(String, String)> {
        vec![
            ("obs.layout".into(), LAYOUT_VERSION.into()),
            ("obs.width_m".into(), self.width_m.to_string()),
            ("obs.height_m".into(), self.height_m.to_string()),
            ("obs.z_scale_m".into(), self.z_scale_m.to_string()),
            ("obs.sinr_offset_db".into(), self.sinr_offset_db.to_string()),
            ("obs.sinr_scale_db".into(), self.sinr_scale_db.to_string()),
            ("obs.n_cells".into(), self.n_cells.to_string()),
        ]
    }

    /// Reads the constants back from metadata, naming the missing or bad key.
    pub fn from_metadata(get: impl Fn(&str) -> Option<String>) -> Result<Self, String> {
        let layout = get("obs.layout").ok_or("missing metadata key obs.layout")?;
        if layout != LAYOUT_VERSION {
            return Err(format!(
                "observation layout `{layout}` is not `{LAYOUT_VERSION}`"
            ));
        }
        let num = |k: &str| -> Result<f64, String> {
            get(k)
                .ok_or_else(|| format!("missing metadata key {k}"))?
                .parse::<f64>()
                .map_err(|e| format!("metadata key {k}: {e}"))
        };
        Ok(Normalisation {
            width_m: num("obs.width_m")?,
            height_m: num("obs.height_m")?,
            z_scale_m: num("obs.z_scale_m")?,
            sinr_offset_db: num("obs.sinr_offset_db")?,
            sinr_scale_db: num("obs.sinr_scale_db")?,
            n_cells: num("obs.n_cells")? as usize,
        })
    }
}

/// One observation and the cells its actions refer to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// The 13 normalised features.
    pub features: [f32; OBS_DIM],
    /// Serving cell, strongest other, second strongest other.
    pub candidates: [CellId; 3],
}

/// The candidates of a report: serving first, then the two strongest others.
pub fn candidates(sinr_db: &[f64], serving: CellId) -> [CellId; 3] {
    let (mut first, mut second): (Option<CellId>, Option<CellId>) = (None, None);
    for (k, &v) in sinr_db.iter().enumerate() {
        if k == serving {
            continue;
        }
        if first.is_none_or(|f| v > sinr_db[f]) {
            second = first;
            first = Some(k);
        } else if second.is_none_or(|s| v > sinr_db[s]) {
            second = Some(k);
        }
    }
    let first = first.unwrap_or(serving);
    [serving, first, second.unwrap_or(first)]
}

/// Computes the observation of report `m` at `ctx`.
pub fn observe(m: &Measurement<'_>, ctx: &StepContext, n: &Normalisation) -> Observation {
    let c = candidates(m.sinr_db, m.serving);
    let cell = |k: CellId| (k as f64 / (n.n_cells.max(2) - 1) as f64) as f32;
    let sinr =
        |k: CellId| ((m.sinr_db[k].clamp(-40.0, 40.0) - n.sinr_offset_db) / n.sinr_scale_db) as f32;
    let px = |v: f64, s: f64| (2.0 * v / s - 1.0) as f32;
    let (p, q) = (ctx.position, ctx.next_position);
    Observation {
        features: [
            px(p.x, n.width_m),
            px(p.y, n.height_m),
            (p.z / n.z_scale_m) as f32,
            px(q.x, n.width_m),
            px(q.y, n.height_m),
            (q.z / n.z_scale_m) as f32,
            sinr(c[0]),
            sinr(c[1]),
            sinr(c[2]),
            cell(c[0]),
            cell(c[1]),
            cell(c[2]),
            cell(m.serving),
        ],
        candidates: c,
    }
}

/// The decision an action stands for (an action naming the serving cell, possible only with
/// fewer than three cells, is a stay).
pub fn decision(action: usize, obs: &Observation) -> Decision {
    match action {
        1 | 2 if obs.candidates[action] != obs.candidates[0] => {
            Decision::HandoverTo(obs.candidates[action])
        }
        _ => Decision::Stay,
    }
}

/// The index of the largest value (ties: the lowest index), for greedy action selection.
pub fn argmax(q: &[f32]) -> usize {
    let mut best = 0;
    for (i, &v) in q.iter().enumerate() {
        if v > q[best] {
            best = i;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radio::Position;

    #[test]
    fn candidates_are_serving_then_the_two_strongest_others() {
        assert_eq!(candidates(&[0.0, 5.0, -3.0, 7.0, 1.0], 2), [2, 3, 1]);
        assert_eq!(candidates(&[0.0, 5.0], 0), [0, 1, 1]);
    }

    #[test]
    fn observation_is_normalised_as_documented() {
        let s = Scenario::default_scenario();
        let n = Normalisation::for_scenario(&s);
        let sinr = [0.0, 5.0, -3.0, 7.0, 1.0];
        let m = Measurement {
            step: 0,
            serving: 2,
            sinr_db: &sinr,
        };
        let ctx = StepContext {
            step: 0,
            position: Position::new(1000.0, 500.0, 15.0),
            next_position: Position::new(1001.0, 500.0, 15.0),
        };
        let o = observe(&m, &ctx, &n);
        assert_eq!(o.features[0], 0.0);
        assert_eq!(o.features[1], -0.5);
        assert_eq!(o.features[2], 0.5);
        assert_eq!(&o.features[6..9], &[-0.15, 0.35, 0.25]);
        assert_eq!(&o.features[9..13], &[0.5, 0.75, 0.25, 0.5]);
        assert_eq!(decision(0, &o), Decision::Stay);
        assert_eq!(decision(1, &o), Decision::HandoverTo(3));
        assert_eq!(decision(2, &o), Decision::HandoverTo(1));
    }

    #[test]
    fn metadata_round_trips_and_rejects_another_layout() {
        let n = Normalisation::for_scenario(&Scenario::default_scenario());
        let md = n.to_metadata();
        let get = |k: &str| md.iter().find(|(a, _)| a == k).map(|(_, v)| v.clone());
        assert_eq!(Normalisation::from_metadata(get).unwrap(), n);
        let bad = |k: &str| {
            if k == "obs.layout" {
                Some("v0".to_string())
            } else {
                get(k)
            }
        };
        assert!(Normalisation::from_metadata(bad).is_err());
    }
}
