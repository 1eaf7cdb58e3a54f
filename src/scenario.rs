//! One typed configuration for the network, the radio channel, the flights and the handover
//! thresholds.
//!
//! The defaults are the paper's Table "Network Configuration and Simulation Parameters"
//! (2000 x 2000 m, 5 BSs at 45 dBm, noise -100 dBm, 2.1 GHz, UAV at 10 m/s, step 0.1 s, max
//! altitude 30 m) plus what the paper leaves unsaid, each with the reason for its value in
//! `config/default.toml`. The same file is embedded in the binary ([`DEFAULT_TOML`]), so
//! `Scenario::default_scenario()` and `config/default.toml` can never disagree.
//!
//! Loading goes through the `config` crate and serde with `deny_unknown_fields`; after parsing,
//! [`Scenario::validate`] checks every value and reports *all* problems at once, each naming its
//! key (`cells[2].tx_power_dbm: must be finite`).
//!
//! Length: every key sits beside its default, its reason and its range check (one typed
//! tree, all errors reported at once), so the file is as long as the configuration (~520
//! lines of code, then its tests).

use std::fmt;
use std::path::Path;

use serde::{Deserialize, Serialize};

/// The default scenario, `config/default.toml`, compiled into the binary.
pub const DEFAULT_TOML: &str = include_str!("../config/default.toml");

/// Which channel model to simulate (see `shared/design/channel-model.md`, "Presets").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Preset {
    /// The paper's equations exactly: UMi-AV at every height, P_LOS-weighted path loss in dB,
    /// no shadowing, no measurement noise. Every episode is the same.
    Paper,
    /// TR 36.777 UMi-AV above 22.5 m, TR 38.901 UMi-Street Canyon below; frozen world fields
    /// for LoS state and shadowing; measurement noise per flight. The default.
    ThreeGppUmi,
    /// TR 36.777 UMa-AV above 22.5 m, TR 38.901 UMa below; a second, harder scenario.
    ThreeGppUma,
}

impl TryFrom<String> for Preset {
    type Error = String;
    fn try_from(s: String) -> Result<Self, Self::Error> {
        s.parse()
    }
}

impl From<Preset> for String {
    fn from(p: Preset) -> String {
        p.as_str().to_string()
    }
}

impl Preset {
    /// All presets, in a stable order.
    pub const ALL: [Preset; 3] = [Preset::Paper, Preset::ThreeGppUmi, Preset::ThreeGppUma];

    /// The name used in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Preset::Paper => "paper",
            Preset::ThreeGppUmi => "3gpp-umi",
            Preset::ThreeGppUma => "3gpp-uma",
        }
    }

    /// Whether the preset draws a frozen world (LoS-state and shadowing fields) and flight noise.
    pub fn is_stochastic(self) -> bool {
        !matches!(self, Preset::Paper)
    }

    /// The standard BS antenna height of the preset's scenario: 10 m for UMi (TR 36.777 Table
    /// B-1), 25 m for UMa. Used when a cell does not give its own `height_m`.
    pub fn default_bs_height_m(self) -> f64 {
        match self {
            Preset::Paper | Preset::ThreeGppUmi => 10.0,
            Preset::ThreeGppUma => 25.0,
        }
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for Preset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Preset::ALL
            .into_iter()
            .find(|p| p.as_str() == s)
            .ok_or_else(|| {
                format!("unknown preset `{s}`: expected one of paper, 3gpp-umi, 3gpp-uma")
            })
    }
}

/// The simulated area: a rectangle in a local East-North-Up frame whose south-west corner is
/// `(origin_lat_deg, origin_lon_deg)` at ground level.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Area {
    /// East-west extent in metres (paper: 2000).
    pub width_m: f64,
    /// North-south extent in metres (paper: 2000).
    pub height_m: f64,
    /// WGS84 latitude of the local frame's origin (used only to write GeoJSON and to read
    /// WGS84 flight plans).
    pub origin_lat_deg: f64,
    /// WGS84 longitude of the local frame's origin.
    pub origin_lon_deg: f64,
}

/// One base station (one cell, omnidirectional antenna).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cell {
    /// Human-readable name, used in tables and plots.
    pub name: String,
    /// East coordinate in metres in the local frame.
    pub x_m: f64,
    /// North coordinate in metres in the local frame.
    pub y_m: f64,
    /// Antenna height above ground in metres; absent means the preset's standard height.
    #[serde(default)]
    pub height_m: Option<f64>,
    /// Transmit power in dBm (paper: 45).
    pub tx_power_dbm: f64,
    /// The cell's NR CGI as E2 names it (`MCC-MNC-NCI`, NCI in hex, e.g.
    /// `310-410-0x5153a0001`); absent means the test network's numbering
    /// ([`crate::e2::cell_cgi`]). Not part of the network hash: it names the cell, it does not
    /// change the radio.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nr_cgi: Option<crate::e2::Cgi>,
}

/// Channel and measurement settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Radio {
    /// Which channel model to simulate.
    pub preset: Preset,
    /// Carrier frequency in GHz (paper: 2.1); all cells share it (worst-case interference).
    pub carrier_ghz: f64,
    /// Total noise power in dBm over the channel bandwidth (paper: -100).
    pub noise_dbm: f64,
    /// Standard deviation of the i.i.d. Gaussian error on each reported value, in dB.
    pub meas_error_db: f64,
    /// L3 filter coefficient k of TS 38.331 §5.5.3.2 (`a = 1/2^(k/4)`); 0 disables filtering.
    pub l3_filter_k: u32,
    /// Whether to draw fast fading (Rician for LoS, Rayleigh for NLoS).
    pub fast_fading: bool,
    /// Independent fading samples averaged over one measurement period.
    pub fading_samples: u32,
    /// Standard deviation of the UAV's horizontal position error around its plan, in metres.
    pub position_jitter_m: f64,
    /// Number of sinusoids per spatially correlated world field.
    pub field_sinusoids: u32,
    /// The LoS-state field without components of wavelength below this, metres (0: the
    /// exponential covariance as TR 38.901 §7.6.3 gives it). A smoother field crosses the LoS
    /// threshold less often; see `config/default.toml`.
    #[serde(default)]
    pub los_min_wavelength_m: f64,
    /// The shadowing fields without components of wavelength below this, metres (0: none
    /// dropped): the local-mean scale of the shadowing (20-40 wavelengths of the carrier is the
    /// classic local-mean window, 3-6 m at 2.1 GHz).
    #[serde(default)]
    pub shadow_min_wavelength_m: f64,
}

/// UAV flight settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uav {
    /// Ground speed along the plan in m/s (paper: 10).
    pub speed_mps: f64,
    /// Highest altitude a generated plan may reach, in metres (paper: 30).
    pub max_altitude_m: f64,
    /// Simulation and measurement step in seconds (paper: 0.1, i.e. 1 m per step at 10 m/s).
    pub step_s: f64,
}

/// Handover thresholds shared by the baselines, the KPIs and the cost.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Handover {
    /// SINR below which a step counts as outage, in dB (the paper does not state it).
    pub sinr_threshold_db: f64,
    /// Greedy margin and A3 hysteresis, in dB (paper: Psi = 3 dB).
    pub margin_db: f64,
    /// A3 offset (TS 38.331 `a3-Offset`), in dB.
    pub a3_offset_db: f64,
    /// A3 time-to-trigger in seconds (paper: Omega = 2 s).
    pub ttt_s: f64,
    /// MOP prediction horizon in steps (paper: H = 5).
    pub mop_horizon_steps: u32,
    /// A handover back to the cell just left within this time is a ping-pong, in seconds.
    pub ping_pong_s: f64,
    /// Steps of interruption after each handover, counted as outage.
    pub interruption_steps: u32,
    /// Margin of `greedy-tuned` and of `map-planner`'s unmapped steps, in dB: the best greedy
    /// margin on the training paths 0-7 (see `config/default.toml` for the sweep).
    #[serde(default = "default_tuned_margin_db")]
    pub tuned_margin_db: f64,
    /// Event A2 gate on `greedy` and `greedy-tuned` (and so on `map-planner`'s unmapped
    /// steps), in dB: hand over only while the serving cell's report is below this (TS 38.331
    /// §5.5.4.3 event A2, "serving becomes worse than threshold", gating the A3-like margin
    /// rule). Unset (the default): no gate, the paper's greedy.
    #[serde(default)]
    pub greedy_a2_threshold_db: Option<f64>,
    /// `map-planner`: standard deviation of one report around a square's value, in dB, used
    /// below two reports in a square.
    #[serde(default = "default_map_prior_sd_db")]
    pub map_prior_sd_db: f64,
    /// `map-planner`: weight of the live de-filtered report in the next step's estimate.
    #[serde(default = "default_map_live_weight")]
    pub map_live_weight: f64,
    /// `map-planner`: rms change of a cell's SINR from one step to the next, dB (how well the
    /// live report of one step predicts the next).
    #[serde(default = "default_map_step_sd_db")]
    pub map_step_sd_db: f64,
}

fn default_tuned_margin_db() -> f64 {
    6.0
}
fn default_map_prior_sd_db() -> f64 {
    1.0
}
fn default_map_live_weight() -> f64 {
    1.0
}
fn default_map_step_sd_db() -> f64 {
    8.0
}

/// Radio link failure detection (TS 38.331 §5.3.10, TR 36.839 §5.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rlf {
    /// Out-of-sync SINR level Qout, in dB.
    pub qout_db: f64,
    /// T310: how long the serving SINR must stay below Qout before an RLF, in seconds.
    pub t310_s: f64,
}

/// Weights of the episode cost `alpha * outage steps + beta * handovers`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cost {
    /// Weight of one outage step.
    pub alpha: f64,
    /// Weight of one handover.
    pub beta: f64,
}

/// Parameters of the paper's soft handover penalty (Eq. soft_HO), used by the agents' reward.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reward {
    /// Scaling eta of the soft handover penalty.
    pub eta: f64,
    /// Sharpness tau of the sigmoid, in dB.
    pub tau_db: f64,
}

/// The two seeds: the city, and what varies per flight.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Seeds {
    /// Seeds the world: per-BS LoS-state and shadowing fields.
    pub world_seed: u64,
    /// Seeds what differs between flights: measurement error, fading, jitter.
    pub seed: u64,
}

/// The whole scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The simulated area and its geographic origin.
    pub area: Area,
    /// The base stations.
    pub cells: Vec<Cell>,
    /// Channel and measurement settings.
    pub radio: Radio,
    /// UAV flight settings.
    pub uav: Uav,
    /// Handover thresholds.
    pub handover: Handover,
    /// Radio link failure detection.
    pub rlf: Rlf,
    /// Cost weights.
    pub cost: Cost,
    /// Soft handover penalty parameters.
    pub reward: Reward,
    /// Seeds.
    pub seeds: Seeds,
    /// How the radio map is keyed and bounded.
    #[serde(default)]
    pub map: crate::radio::map::MapConfig,
}

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read or parsed (syntax, unknown key, wrong type).
    #[error("{source_name}: {message}")]
    Parse {
        /// The file (or "default scenario").
        source_name: String,
        /// What the parser said, with the key where it names one.
        message: String,
    },
    /// Values parsed but are not acceptable; every problem is listed, each naming its key.
    #[error("{source_name}: invalid scenario:\n  {}", problems.join("\n  "))]
    Invalid {
        /// The file (or "default scenario").
        source_name: String,
        /// One line per problem: `key: what is wrong`.
        problems: Vec<String>,
    },
}

impl Scenario {
    /// The embedded default scenario (`config/default.toml`).
    pub fn default_scenario() -> Self {
        // The embedded default is checked by a unit test; failing here is a build defect.
        Self::from_toml_str(DEFAULT_TOML, "default scenario")
            .expect("embedded config/default.toml must be a valid scenario")
    }

    /// Parses a complete scenario from TOML text and validates it.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self, ScenarioError> {
        Self::load_layers(&[text], source_name)
    }

    /// Loads the default scenario overridden by the TOML file at `path`: keys the file does not
    /// set keep their defaults, except `cells`, which the file replaces as a whole when given.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Parse {
            source_name: name.clone(),
            message: format!("cannot read the scenario file: {e}"),
        })?;
        Self::load_layers(&[DEFAULT_TOML, &text], &name)
    }

    fn load_layers(layers: &[&str], source_name: &str) -> Result<Self, ScenarioError> {
        let mut builder = config::Config::builder();
        for layer in layers {
            builder = builder.add_source(config::File::from_str(layer, config::FileFormat::Toml));
        }
        let parse_err = |e: config::ConfigError| ScenarioError::Parse {
            source_name: source_name.to_string(),
            message: e.to_string(),
        };
        let scenario: Scenario = builder
            .build()
            .map_err(parse_err)?
            .try_deserialize()
            .map_err(parse_err)?;
        let problems = scenario.validate();
        if problems.is_empty() {
            Ok(scenario)
        } else {
            Err(ScenarioError::Invalid {
                source_name: source_name.to_string(),
                problems,
            })
        }
    }

    /// Checks every value and returns one `key: problem` line per problem (empty when valid).
    pub fn validate(&self) -> Vec<String> {
        let mut p = Problems::default();
        p.positive("area.width_m", self.area.width_m);
        p.positive("area.height_m", self.area.height_m);
        p.range("area.origin_lat_deg", self.area.origin_lat_deg, -89.0, 89.0);
        p.range(
            "area.origin_lon_deg",
            self.area.origin_lon_deg,
            -180.0,
            180.0,
        );
        if self.cells.len() < 2 {
            p.push("cells", "at least two cells are needed for a handover");
        }
        if self.cells.len() > u16::MAX as usize {
            p.push("cells", "too many cells");
        }
        for (i, c) in self.cells.iter().enumerate() {
            let key = |f: &str| format!("cells[{i}].{f}");
            if c.name.trim().is_empty() {
                p.push(&key("name"), "must not be empty");
            }
            if self.cells[..i].iter().any(|o| o.name == c.name) {
                p.push(&key("name"), &format!("duplicate cell name `{}`", c.name));
            }
            p.range(&key("x_m"), c.x_m, 0.0, self.area.width_m);
            p.range(&key("y_m"), c.y_m, 0.0, self.area.height_m);
            if let Some(h) = c.height_m {
                p.range(&key("height_m"), h, 1.5, 150.0);
            }
            p.range(&key("tx_power_dbm"), c.tx_power_dbm, -30.0, 80.0);
            let cgi = self.cell_nr_cgi(i);
            if (0..i).any(|o| self.cell_nr_cgi(o) == cgi) {
                p.push(&key("nr_cgi"), &format!("duplicate NR CGI {cgi}"));
            }
        }
        let r = &self.radio;
        p.range("radio.carrier_ghz", r.carrier_ghz, 0.5, 100.0);
        p.range("radio.noise_dbm", r.noise_dbm, -200.0, 0.0);
        p.range("radio.meas_error_db", r.meas_error_db, 0.0, 20.0);
        p.range(
            "radio.los_min_wavelength_m",
            r.los_min_wavelength_m,
            0.0,
            1000.0,
        );
        p.range(
            "radio.shadow_min_wavelength_m",
            r.shadow_min_wavelength_m,
            0.0,
            1000.0,
        );
        if r.l3_filter_k > 19 {
            p.push(
                "radio.l3_filter_k",
                "must be 0..=19 (TS 38.331 FilterCoefficient)",
            );
        }
        if r.fading_samples == 0 {
            p.push("radio.fading_samples", "must be at least 1");
        }
        p.range("radio.position_jitter_m", r.position_jitter_m, 0.0, 100.0);
        if !(16..=4096).contains(&r.field_sinusoids) {
            p.push("radio.field_sinusoids", "must be 16..=4096");
        }
        let u = &self.uav;
        p.range("uav.speed_mps", u.speed_mps, 0.1, 100.0);
        p.range("uav.max_altitude_m", u.max_altitude_m, 1.5, 300.0);
        p.range("uav.step_s", u.step_s, 0.001, 10.0);
        let h = &self.handover;
        p.range(
            "handover.sinr_threshold_db",
            h.sinr_threshold_db,
            -50.0,
            50.0,
        );
        p.range("handover.margin_db", h.margin_db, 0.0, 30.0);
        p.range("handover.a3_offset_db", h.a3_offset_db, -15.0, 15.0);
        p.range("handover.ttt_s", h.ttt_s, 0.0, 60.0);
        if h.mop_horizon_steps == 0 {
            p.push("handover.mop_horizon_steps", "must be at least 1");
        }
        p.range("handover.ping_pong_s", h.ping_pong_s, 0.0, 60.0);
        p.range("handover.tuned_margin_db", h.tuned_margin_db, 0.0, 30.0);
        if let Some(g) = h.greedy_a2_threshold_db {
            p.range("handover.greedy_a2_threshold_db", g, -50.0, 50.0);
        }
        p.range("handover.map_prior_sd_db", h.map_prior_sd_db, 0.01, 30.0);
        p.range("handover.map_live_weight", h.map_live_weight, 0.0, 1.0);
        p.range("handover.map_step_sd_db", h.map_step_sd_db, 0.01, 100.0);
        for problem in self.map.problems("map.") {
            p.0.push(problem);
        }
        p.range("rlf.qout_db", self.rlf.qout_db, -50.0, 50.0);
        p.range("rlf.t310_s", self.rlf.t310_s, 0.0, 60.0);
        p.range("cost.alpha", self.cost.alpha, 0.0, 1e6);
        p.range("cost.beta", self.cost.beta, 0.0, 1e6);
        p.range("reward.eta", self.reward.eta, 0.0, 1e6);
        if !(self.reward.tau_db.is_finite() && self.reward.tau_db > 0.0) {
            p.push("reward.tau_db", "must be a positive number");
        }
        p.0
    }

    /// The NR CGI of cell `i`: its `nr_cgi`, or the default numbering.
    pub fn cell_nr_cgi(&self, i: usize) -> crate::e2::Cgi {
        self.cells[i]
            .nr_cgi
            .unwrap_or_else(|| crate::e2::cell_cgi(i))
    }

    /// The antenna height of cell `i`, in metres (its own, or the preset's standard one).
    pub fn bs_height_m(&self, i: usize) -> f64 {
        self.cells[i]
            .height_m
            .unwrap_or_else(|| self.radio.preset.default_bs_height_m())
    }

    /// A hash of what a trained model depends on: the cells (positions, heights, powers), the
    /// carrier, the noise, the preset and the area (the observation's normalisation); not the
    /// flights, nor the thresholds. FNV-1a 64 over a canonical text, hex.
    pub fn network_hash(&self) -> String {
        let mut text = format!(
            "preset={};fc={};noise={};area={}x{};",
            self.radio.preset,
            self.radio.carrier_ghz,
            self.radio.noise_dbm,
            self.area.width_m,
            self.area.height_m
        );
        for (i, c) in self.cells.iter().enumerate() {
            text.push_str(&format!(
                "cell={},{},{},{};",
                c.x_m,
                c.y_m,
                self.bs_height_m(i),
                c.tx_power_dbm
            ));
        }
        text.push_str(&format!("zmax={}", self.uav.max_altitude_m));
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in text.bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        format!("{h:016x}")
    }

    /// The handover parameters the policies and KPIs read, in simulation units.
    pub fn handover_params(&self) -> HandoverParams {
        HandoverParams {
            step_s: self.uav.step_s,
            sinr_threshold_db: self.handover.sinr_threshold_db,
            margin_db: self.handover.margin_db,
            a3_offset_db: self.handover.a3_offset_db,
            ttt_s: self.handover.ttt_s,
            mop_horizon_steps: self.handover.mop_horizon_steps as usize,
            ping_pong_s: self.handover.ping_pong_s,
            interruption_steps: self.handover.interruption_steps,
            qout_db: self.rlf.qout_db,
            t310_s: self.rlf.t310_s,
            alpha: self.cost.alpha,
            beta: self.cost.beta,
            l3_filter_k: self.radio.l3_filter_k,
            tuned_margin_db: self.handover.tuned_margin_db,
            greedy_a2_threshold_db: self.handover.greedy_a2_threshold_db,
            map_prior_sd_db: self.handover.map_prior_sd_db,
            map_live_weight: self.handover.map_live_weight,
            map_step_sd_db: self.handover.map_step_sd_db,
        }
    }
}

/// The handover-related numbers policies and KPIs need, flattened from [`Scenario`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HandoverParams {
    /// Step length in seconds.
    pub step_s: f64,
    /// Outage threshold in dB.
    pub sinr_threshold_db: f64,
    /// Greedy margin / A3 hysteresis in dB.
    pub margin_db: f64,
    /// A3 offset in dB.
    pub a3_offset_db: f64,
    /// A3 time-to-trigger in seconds.
    pub ttt_s: f64,
    /// MOP horizon in steps.
    pub mop_horizon_steps: usize,
    /// Ping-pong window in seconds.
    pub ping_pong_s: f64,
    /// Interruption steps after a handover, counted as outage.
    pub interruption_steps: u32,
    /// RLF out-of-sync level in dB.
    pub qout_db: f64,
    /// RLF timer T310 in seconds.
    pub t310_s: f64,
    /// Cost weight of an outage step.
    pub alpha: f64,
    /// Cost weight of a handover.
    pub beta: f64,
    /// L3 filter coefficient k the reports went through (the map de-filters with it).
    pub l3_filter_k: u32,
    /// Margin of `greedy-tuned` and of `map-planner`'s unmapped steps, dB.
    pub tuned_margin_db: f64,
    /// Event A2 gate of the greedy rules, dB (`None`: ungated).
    pub greedy_a2_threshold_db: Option<f64>,
    /// `map-planner`: one report's standard deviation around a square's value, dB.
    pub map_prior_sd_db: f64,
    /// `map-planner`: scale of the live report's gain in the next step's estimate (0: never).
    pub map_live_weight: f64,
    /// `map-planner`: rms step-to-step change of a cell's SINR, dB.
    pub map_step_sd_db: f64,
}

impl HandoverParams {
    /// Converts a duration to whole steps, rounding to nearest (2 s at 0.1 s is 20 steps).
    pub fn steps(&self, seconds: f64) -> usize {
        (seconds / self.step_s).round().max(0.0) as usize
    }

    /// The number of report periods a timer of `seconds` needs to expire: reports come once a
    /// step, so a 40 ms time-to-trigger expires at the next report (1 step), 2 s after 20.
    pub fn timer_steps(&self, seconds: f64) -> usize {
        (seconds / self.step_s - 1e-9).ceil().max(0.0) as usize
    }
}

/// Collects validation problems, each `key: message`.
#[derive(Default)]
struct Problems(Vec<String>);

impl Problems {
    fn push(&mut self, key: &str, msg: &str) {
        self.0.push(format!("{key}: {msg}"));
    }
    fn positive(&mut self, key: &str, v: f64) {
        if !v.is_finite() {
            self.push(key, "must be finite");
        } else if v <= 0.0 {
            self.push(key, &format!("must be positive, got {v}"));
        }
    }
    fn range(&mut self, key: &str, v: f64, lo: f64, hi: f64) {
        if !v.is_finite() {
            self.push(key, "must be finite");
        } else if v < lo || v > hi {
            self.push(key, &format!("must be in [{lo}, {hi}], got {v}"));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_is_valid_and_matches_the_paper_table() {
        let s = Scenario::from_toml_str(DEFAULT_TOML, "default").unwrap();
        assert_eq!(s.cells.len(), 5);
        assert_eq!(s.area.width_m, 2000.0);
        assert!(s.cells.iter().all(|c| c.tx_power_dbm == 45.0));
        assert_eq!(s.radio.noise_dbm, -100.0);
        assert_eq!(s.radio.carrier_ghz, 2.1);
        assert_eq!(s.uav.speed_mps, 10.0);
        assert_eq!(s.uav.step_s, 0.1);
        assert_eq!(s.handover.margin_db, 3.0);
        assert_eq!(s.handover.ttt_s, 2.0);
        assert_eq!(s.radio.preset, Preset::ThreeGppUmi);
    }

    #[test]
    fn cells_take_their_nr_cgi_from_the_file_or_the_default_numbering() {
        let text = DEFAULT_TOML.replacen(
            "[[cells]]\n",
            "[[cells]]\nnr_cgi = \"310-410-0x5153a0001\"\n",
            1,
        );
        let s = Scenario::from_toml_str(&text, "cgi.toml").unwrap();
        assert_eq!(s.cell_nr_cgi(0).to_string(), "310-410-0x5153a0001");
        assert_eq!(s.cell_nr_cgi(1), crate::e2::cell_cgi(1));
        assert_eq!(
            s.network_hash(),
            Scenario::default_scenario().network_hash(),
            "a cell's name is not its radio"
        );
        let table = crate::e2::CellTable::new(&s);
        assert_eq!(table.cell(s.cell_nr_cgi(0)), Some(0));
        assert_eq!(table.cell(crate::e2::cell_cgi(0)), None);
        // Two cells with one CGI are refused, naming the key.
        let mut dup = s.clone();
        dup.cells[3].nr_cgi = Some(s.cell_nr_cgi(0));
        assert!(
            dup.validate()
                .iter()
                .any(|p| p.starts_with("cells[3].nr_cgi: duplicate NR CGI")),
            "{:?}",
            dup.validate()
        );
        let bad = DEFAULT_TOML.replacen("[[cells]]\n", "[[cells]]\nnr_cgi = \"001-01\"\n", 1);
        assert!(Scenario::from_toml_str(&bad, "bad.toml").is_err());
    }

    #[test]
    fn bad_value_names_its_key() {
        let mut s = Scenario::default_scenario();
        s.cells[2].tx_power_dbm = f64::NAN;
        s.uav.step_s = -1.0;
        let problems = s.validate();
        assert!(
            problems.contains(&"cells[2].tx_power_dbm: must be finite".to_string()),
            "{problems:?}"
        );
        assert!(
            problems.iter().any(|p| p.starts_with("uav.step_s:")),
            "{problems:?}"
        );
    }

    #[test]
    fn unknown_key_is_rejected_with_its_name() {
        let text = format!("{DEFAULT_TOML}\n[uav2]\nspeed = 3\n");
        let err = Scenario::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .to_string();
        assert!(err.contains("uav2"), "{err}");
        let text = DEFAULT_TOML.replace("speed_mps", "sped_mps");
        let err = Scenario::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .to_string();
        assert!(err.contains("sped_mps"), "{err}");
    }

    #[test]
    fn override_file_keeps_unset_defaults() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.toml");
        std::fs::write(&path, "[radio]\npreset = \"paper\"\nmeas_error_db = 0.0\n").unwrap();
        let s = Scenario::load(&path).unwrap();
        assert_eq!(s.radio.preset, Preset::Paper);
        assert_eq!(s.cells.len(), 5);
        assert_eq!(s.uav.speed_mps, 10.0);
    }

    #[test]
    fn network_hash_follows_the_radio_not_the_thresholds() {
        let a = Scenario::default_scenario();
        let mut b = a.clone();
        b.handover.sinr_threshold_db = -3.0;
        assert_eq!(a.network_hash(), b.network_hash());
        b.cells[0].tx_power_dbm = 43.0;
        assert_ne!(a.network_hash(), b.network_hash());
        let mut c = a.clone();
        c.radio.preset = Preset::Paper;
        assert_ne!(a.network_hash(), c.network_hash());
    }

    #[test]
    fn ttt_converts_to_whole_steps() {
        let p = Scenario::default_scenario().handover_params();
        assert_eq!(p.steps(2.0), 20);
        assert_eq!(p.timer_steps(2.0), 20);
        assert_eq!(p.timer_steps(0.04), 1);
        assert_eq!(p.timer_steps(0.0), 0);
    }
}
