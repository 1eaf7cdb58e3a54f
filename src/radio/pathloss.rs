//! Path loss, LoS probability and shadow-fading statistics of the 3GPP aerial scenarios.
//!
//! One struct per 3GPP scenario behind [`PropagationModel`]; every formula cites its table.
//! Units are in the names: `d2d_m`, `d3d_m`, `h_ut_m` (UAV height), `h_bs_m`, `fc_ghz`.
//! The paper's typos are corrected as `shared/design/channel-model.md` lists
//! (`p1 = 233.98 log10(h) - 0.95`, `d1` from the UAV height, free-space loss with `fc` in GHz).

/// Speed of light in m/s (for the TR 38.901 breakpoint distance).
const C_MPS: f64 = 299_792_458.0;

/// Where a UAV is with respect to one BS.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Horizontal BS-UAV distance in metres.
    pub d2d_m: f64,
    /// 3-D distance between the antennas in metres.
    pub d3d_m: f64,
    /// UAV height above ground in metres (`h_UT`).
    pub h_ut_m: f64,
    /// BS antenna height above ground in metres.
    pub h_bs_m: f64,
}

impl Link {
    /// Builds a link from horizontal distance and the two heights, clamping as the design says:
    /// `h_ut >= 1.5 m` (a UAV on the ground) and `d3d >= 1 m`, so no formula takes `log10(0)`.
    pub fn new(d2d_m: f64, h_ut_m: f64, h_bs_m: f64) -> Self {
        let h_ut_m = h_ut_m.max(1.5);
        let dz = h_bs_m - h_ut_m;
        let d3d_m = (d2d_m * d2d_m + dz * dz).sqrt().max(1.0);
        Link {
            d2d_m: d2d_m.max(0.0),
            d3d_m,
            h_ut_m,
            h_bs_m,
        }
    }
}

/// One 3GPP propagation scenario.
pub trait PropagationModel: Send + Sync {
    /// Short name, for logs and plots.
    fn name(&self) -> &'static str;
    /// Probability of line of sight, in `[0, 1]`.
    fn p_los(&self, l: &Link) -> f64;
    /// LoS path loss in dB.
    fn pl_los_db(&self, l: &Link, fc_ghz: f64) -> f64;
    /// NLoS path loss in dB, never below the LoS loss.
    fn pl_nlos_db(&self, l: &Link, fc_ghz: f64) -> f64;
    /// Shadow fading standard deviation for a LoS link, in dB.
    fn sigma_los_db(&self, h_ut_m: f64) -> f64;
    /// Shadow fading standard deviation for an NLoS link, in dB.
    fn sigma_nlos_db(&self, h_ut_m: f64) -> f64;
    /// Shadow fading decorrelation distance of LoS links (TR 38.901 Table 7.5-6), in metres.
    fn corr_los_m(&self) -> f64;
    /// Shadow fading decorrelation distance of NLoS links (TR 38.901 Table 7.5-6), in metres.
    fn corr_nlos_m(&self) -> f64;

    /// The P_LOS-weighted path loss in dB, `P_LOS PL_LOS + (1 - P_LOS) PL_NLOS`: the paper's
    /// effective path loss, and the ensemble expectation the model-based predictors use.
    fn pl_expected_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let p = self.p_los(l);
        p * self.pl_los_db(l, fc_ghz) + (1.0 - p) * self.pl_nlos_db(l, fc_ghz)
    }
}

/// Free-space path loss `32.44 + 20 log10(fc[GHz]) + 20 log10(d3D)` (TR 36.777 Table B-2,
/// `PL_FS`; the paper's `-147.55` constant is for fc in Hz).
pub fn free_space_db(d3d_m: f64, fc_ghz: f64) -> f64 {
    32.44 + 20.0 * fc_ghz.log10() + 20.0 * d3d_m.log10()
}

/// TR 36.777 Annex B UMi-AV, valid for `22.5 m < h_UT <= 300 m` (Tables B-1, B-2).
#[derive(Debug, Clone, Copy, Default)]
pub struct UmiAv;

impl PropagationModel for UmiAv {
    fn name(&self) -> &'static str {
        "36.777 UMi-AV"
    }
    /// TR 36.777 Table B-1, UMi-AV: `P_LOS = 1` for `d2D <= d1`, else
    /// `d1/d2D + exp(-d2D/p1)(1 - d1/d2D)`, `p1 = 233.98 log10(h) - 0.95`,
    /// `d1 = max(294.05 log10(h) - 432.94, 18)`.
    fn p_los(&self, l: &Link) -> f64 {
        let h = l.h_ut_m;
        let p1 = 233.98 * h.log10() - 0.95;
        let d1 = (294.05 * h.log10() - 432.94).max(18.0);
        los_36777(l.d2d_m, d1, p1)
    }
    /// TR 36.777 Table B-2, UMi-AV LoS: `max(PL_FS, 30.9 + (22.25 - 0.5 log10 h) log10 d3D +
    /// 20 log10 fc)`.
    fn pl_los_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let h = l.h_ut_m;
        let pl = 30.9 + (22.25 - 0.5 * h.log10()) * l.d3d_m.log10() + 20.0 * fc_ghz.log10();
        pl.max(free_space_db(l.d3d_m, fc_ghz))
    }
    /// TR 36.777 Table B-2, UMi-AV NLoS: `max(PL_LOS, 32.4 + (43.2 - 7.6 log10 h) log10 d3D +
    /// 20 log10 fc)`.
    fn pl_nlos_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let h = l.h_ut_m;
        let pl = 32.4 + (43.2 - 7.6 * h.log10()) * l.d3d_m.log10() + 20.0 * fc_ghz.log10();
        pl.max(self.pl_los_db(l, fc_ghz))
    }
    /// The trait's `P_LOS PL_LOS + (1 - P_LOS) PL_NLOS` with the three logarithms it repeats
    /// (`log10 h`, `log10 d3D`, `log10 fc`: 15 calls in the composed form) taken once, the same
    /// expressions in the same order, so the result is bit-identical (a unit test checks). It is
    /// what the xApp evaluates at every step of every plan it predicts along.
    fn pl_expected_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let (lh, ld, lf) = (l.h_ut_m.log10(), l.d3d_m.log10(), fc_ghz.log10());
        let p1 = 233.98 * lh - 0.95;
        let d1 = (294.05 * lh - 432.94).max(18.0);
        let p = los_36777(l.d2d_m, d1, p1);
        let free_space = 32.44 + 20.0 * lf + 20.0 * ld;
        let los = (30.9 + (22.25 - 0.5 * lh) * ld + 20.0 * lf).max(free_space);
        let nlos = (32.4 + (43.2 - 7.6 * lh) * ld + 20.0 * lf).max(los);
        p * los + (1.0 - p) * nlos
    }
    /// TR 36.777 Table B-2: `max(5 exp(-0.01 h), 2)` dB.
    fn sigma_los_db(&self, h_ut_m: f64) -> f64 {
        (5.0 * (-0.01 * h_ut_m).exp()).max(2.0)
    }
    /// TR 36.777 Table B-2: 8 dB.
    fn sigma_nlos_db(&self, _h_ut_m: f64) -> f64 {
        8.0
    }
    fn corr_los_m(&self) -> f64 {
        10.0
    }
    fn corr_nlos_m(&self) -> f64 {
        13.0
    }
}

/// TR 38.901 UMi-Street Canyon, for `1.5 m <= h_UT <= 22.5 m` (Tables 7.4.1-1, 7.4.2-1).
#[derive(Debug, Clone, Copy, Default)]
pub struct UmiStreetCanyon;

impl PropagationModel for UmiStreetCanyon {
    fn name(&self) -> &'static str {
        "38.901 UMi-SC"
    }
    /// TR 38.901 Table 7.4.2-1, UMi-Street Canyon: `1` for `d2D <= 18`, else
    /// `18/d2D + exp(-d2D/36)(1 - 18/d2D)`.
    fn p_los(&self, l: &Link) -> f64 {
        los_36777(l.d2d_m, 18.0, 36.0)
    }
    /// TR 38.901 Table 7.4.1-1, UMi-SC LoS: `PL1` up to the breakpoint `d'BP`, `PL2` beyond.
    fn pl_los_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let d_bp = breakpoint_m(l.h_bs_m, l.h_ut_m, fc_ghz);
        if l.d2d_m <= d_bp {
            32.4 + 21.0 * l.d3d_m.log10() + 20.0 * fc_ghz.log10()
        } else {
            let dh = l.h_bs_m - l.h_ut_m;
            32.4 + 40.0 * l.d3d_m.log10() + 20.0 * fc_ghz.log10()
                - 9.5 * (d_bp * d_bp + dh * dh).log10()
        }
    }
    /// TR 38.901 Table 7.4.1-1, UMi-SC NLoS: `max(PL_LOS, 35.3 log10 d3D + 22.4 +
    /// 21.3 log10 fc - 0.3 (h - 1.5))`.
    fn pl_nlos_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let pl = 35.3 * l.d3d_m.log10() + 22.4 + 21.3 * fc_ghz.log10() - 0.3 * (l.h_ut_m - 1.5);
        pl.max(self.pl_los_db(l, fc_ghz))
    }
    /// TR 38.901 Table 7.4.1-1: 4 dB.
    fn sigma_los_db(&self, _h_ut_m: f64) -> f64 {
        4.0
    }
    /// TR 38.901 Table 7.4.1-1: 7.82 dB.
    fn sigma_nlos_db(&self, _h_ut_m: f64) -> f64 {
        7.82
    }
    fn corr_los_m(&self) -> f64 {
        10.0
    }
    fn corr_nlos_m(&self) -> f64 {
        13.0
    }
}

/// TR 36.777 Annex B UMa-AV, for `22.5 m < h_UT <= 300 m` (Tables B-1, B-2).
#[derive(Debug, Clone, Copy, Default)]
pub struct UmaAv;

impl PropagationModel for UmaAv {
    fn name(&self) -> &'static str {
        "36.777 UMa-AV"
    }
    /// TR 36.777 Table B-1, UMa-AV: `p1 = 4300 log10(h) - 3800`,
    /// `d1 = max(460 log10(h) - 700, 18)` for `22.5 < h <= 100`; `P_LOS = 1` above 100 m.
    fn p_los(&self, l: &Link) -> f64 {
        let h = l.h_ut_m;
        if h > 100.0 {
            return 1.0;
        }
        let p1 = 4300.0 * h.log10() - 3800.0;
        let d1 = (460.0 * h.log10() - 700.0).max(18.0);
        los_36777(l.d2d_m, d1, p1)
    }
    /// TR 36.777 Table B-2, UMa-AV LoS: `28.0 + 22 log10 d3D + 20 log10 fc`.
    fn pl_los_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        28.0 + 22.0 * l.d3d_m.log10() + 20.0 * fc_ghz.log10()
    }
    /// TR 36.777 Table B-2, UMa-AV NLoS: `-17.5 + (46 - 7 log10 h) log10 d3D +
    /// 20 log10(40 pi fc / 3)`. The table does not `max` it with the LoS loss; we do (as
    /// TR 38.901 does for every NLoS model) because within ~10 m of the mast the raw NLoS
    /// formula falls below LoS, which no physical blockage can do.
    fn pl_nlos_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let h = l.h_ut_m;
        let pl = -17.5
            + (46.0 - 7.0 * h.log10()) * l.d3d_m.log10()
            + 20.0 * (40.0 * std::f64::consts::PI * fc_ghz / 3.0).log10();
        pl.max(self.pl_los_db(l, fc_ghz))
    }
    /// TR 36.777 Table B-2: `4.64 exp(-0.0066 h)` dB.
    fn sigma_los_db(&self, h_ut_m: f64) -> f64 {
        4.64 * (-0.0066 * h_ut_m).exp()
    }
    /// TR 36.777 Table B-2: 6 dB.
    fn sigma_nlos_db(&self, _h_ut_m: f64) -> f64 {
        6.0
    }
    fn corr_los_m(&self) -> f64 {
        37.0
    }
    fn corr_nlos_m(&self) -> f64 {
        50.0
    }
}

/// TR 38.901 UMa, for `1.5 m <= h_UT <= 22.5 m` (Tables 7.4.1-1, 7.4.2-1).
///
/// The effective environment height is fixed at `h_E = 1 m` (the table's value with probability
/// `1/(1 + C(d2D, h_UT))`); drawing `h_E` per link would add a random breakpoint for little.
#[derive(Debug, Clone, Copy, Default)]
pub struct Uma;

impl PropagationModel for Uma {
    fn name(&self) -> &'static str {
        "38.901 UMa"
    }
    /// TR 38.901 Table 7.4.2-1, UMa: `1` for `d2D <= 18`, else
    /// `[18/d2D + exp(-d2D/63)(1 - 18/d2D)] (1 + C'(h) 5/4 (d2D/100)^3 exp(-d2D/150))`,
    /// `C'(h) = 0` for `h <= 13`, `((h - 13)/10)^1.5` for `13 < h <= 23`.
    fn p_los(&self, l: &Link) -> f64 {
        if l.d2d_m <= 18.0 {
            return 1.0;
        }
        let h = l.h_ut_m.min(23.0);
        let c = if h <= 13.0 {
            0.0
        } else {
            ((h - 13.0) / 10.0).powf(1.5)
        };
        let d = l.d2d_m;
        let base = 18.0 / d + (-d / 63.0).exp() * (1.0 - 18.0 / d);
        (base * (1.0 + c * 1.25 * (d / 100.0).powi(3) * (-d / 150.0).exp())).clamp(0.0, 1.0)
    }
    /// TR 38.901 Table 7.4.1-1, UMa LoS: `PL1 = 28 + 22 log10 d3D + 20 log10 fc` up to
    /// `d'BP`, `PL2 = 28 + 40 log10 d3D + 20 log10 fc - 9 log10(d'BP^2 + (h_BS - h_UT)^2)`.
    fn pl_los_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let d_bp = breakpoint_m(l.h_bs_m, l.h_ut_m, fc_ghz);
        if l.d2d_m <= d_bp {
            28.0 + 22.0 * l.d3d_m.log10() + 20.0 * fc_ghz.log10()
        } else {
            let dh = l.h_bs_m - l.h_ut_m;
            28.0 + 40.0 * l.d3d_m.log10() + 20.0 * fc_ghz.log10()
                - 9.0 * (d_bp * d_bp + dh * dh).log10()
        }
    }
    /// TR 38.901 Table 7.4.1-1, UMa NLoS: `max(PL_LOS, 13.54 + 39.08 log10 d3D +
    /// 20 log10 fc - 0.6 (h - 1.5))`.
    fn pl_nlos_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        let pl = 13.54 + 39.08 * l.d3d_m.log10() + 20.0 * fc_ghz.log10() - 0.6 * (l.h_ut_m - 1.5);
        pl.max(self.pl_los_db(l, fc_ghz))
    }
    /// TR 38.901 Table 7.4.1-1: 4 dB.
    fn sigma_los_db(&self, _h_ut_m: f64) -> f64 {
        4.0
    }
    /// TR 38.901 Table 7.4.1-1: 6 dB.
    fn sigma_nlos_db(&self, _h_ut_m: f64) -> f64 {
        6.0
    }
    fn corr_los_m(&self) -> f64 {
        37.0
    }
    fn corr_nlos_m(&self) -> f64 {
        50.0
    }
}

/// A terrestrial model below `split_m` and an aerial one above, as TR 36.777 prescribes
/// (the AV formulas hold for `22.5 m < h_UT <= 300 m`; below, TR 38.901 applies). The jump at
/// the split is what the standard says.
pub struct HeightSplit<L, H> {
    /// Model for `h_UT <= split_m`.
    pub low: L,
    /// Model for `h_UT > split_m`.
    pub high: H,
    /// The split height in metres (22.5).
    pub split_m: f64,
}

impl<L: PropagationModel, H: PropagationModel> HeightSplit<L, H> {
    fn pick(&self, h_ut_m: f64) -> &dyn PropagationModel {
        if h_ut_m > self.split_m {
            &self.high
        } else {
            &self.low
        }
    }
}

impl<L: PropagationModel, H: PropagationModel> PropagationModel for HeightSplit<L, H> {
    fn name(&self) -> &'static str {
        self.high.name()
    }
    fn p_los(&self, l: &Link) -> f64 {
        self.pick(l.h_ut_m).p_los(l)
    }
    fn pl_los_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        self.pick(l.h_ut_m).pl_los_db(l, fc_ghz)
    }
    fn pl_nlos_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        self.pick(l.h_ut_m).pl_nlos_db(l, fc_ghz)
    }
    fn pl_expected_db(&self, l: &Link, fc_ghz: f64) -> f64 {
        self.pick(l.h_ut_m).pl_expected_db(l, fc_ghz)
    }
    fn sigma_los_db(&self, h_ut_m: f64) -> f64 {
        self.pick(h_ut_m).sigma_los_db(h_ut_m)
    }
    fn sigma_nlos_db(&self, h_ut_m: f64) -> f64 {
        self.pick(h_ut_m).sigma_nlos_db(h_ut_m)
    }
    fn corr_los_m(&self) -> f64 {
        self.low.corr_los_m()
    }
    fn corr_nlos_m(&self) -> f64 {
        self.low.corr_nlos_m()
    }
}

/// TR 36.777's split height between the terrestrial and aerial formulas, metres (Table B-1:
/// the AV formulas hold for `22.5 m < h_UT <= 300 m`).
pub const AERIAL_SPLIT_M: f64 = 22.5;

/// The propagation model a preset runs (the one mapping from preset to formulas):
/// - `paper`: UMi-AV at every height (the paper's equations, corrected);
/// - `3gpp-umi`: TR 38.901 UMi-Street Canyon up to 22.5 m, UMi-AV above;
/// - `3gpp-uma`: TR 38.901 UMa up to 22.5 m, UMa-AV above.
pub fn model_for(preset: crate::scenario::Preset) -> Box<dyn PropagationModel> {
    use crate::scenario::Preset;
    match preset {
        Preset::Paper => Box::new(UmiAv),
        Preset::ThreeGppUmi => Box::new(HeightSplit {
            low: UmiStreetCanyon,
            high: UmiAv,
            split_m: AERIAL_SPLIT_M,
        }),
        Preset::ThreeGppUma => Box::new(HeightSplit {
            low: Uma,
            high: UmaAv,
            split_m: AERIAL_SPLIT_M,
        }),
    }
}

/// The common LoS-probability shape of TR 36.777 Table B-1 and TR 38.901 Table 7.4.2-1:
/// `1` up to `d1`, then `d1/d + exp(-d/p1)(1 - d1/d)`.
fn los_36777(d2d_m: f64, d1_m: f64, p1_m: f64) -> f64 {
    if d2d_m <= d1_m {
        1.0
    } else {
        let r = d1_m / d2d_m;
        (r + (-d2d_m / p1_m).exp() * (1.0 - r)).clamp(0.0, 1.0)
    }
}

/// TR 38.901 Table 7.4.1-1 note 1: `d'BP = 4 h'BS h'UT fc / c` with `h' = h - h_E`,
/// `h_E = 1 m`, `fc` in Hz.
fn breakpoint_m(h_bs_m: f64, h_ut_m: f64, fc_ghz: f64) -> f64 {
    4.0 * (h_bs_m - 1.0) * (h_ut_m - 1.0) * fc_ghz * 1e9 / C_MPS
}

#[cfg(test)]
mod tests {
    //! Reference values were computed by hand-typed formulas in an independent Python script
    //! (`python3 -c` with only `math`, typed from TR 36.777 Table B-1/B-2 and TR 38.901
    //! Tables 7.4.1-1/7.4.2-1, not from this file); the script is `scripts/pathloss_vectors.py`.
    use super::*;
    use proptest::prelude::*;

    const FC: f64 = 2.1;

    fn close(a: f64, b: f64, tol: f64) {
        assert!((a - b).abs() <= tol, "{a} vs {b} (tol {tol})");
    }

    #[test]
    fn umi_av_reference_vectors() {
        // h = 25 m, h_BS = 10 m, d2D = 500 m: d3D = 500.225 m
        let l = Link::new(500.0, 25.0, 10.0);
        close(l.d3d_m, 500.2249, 1e-3);
        close(UmiAv.p_los(&l), 0.244098, 1e-5);
        close(UmiAv.pl_los_db(&l, FC), 95.5142, 0.05);
        close(UmiAv.pl_nlos_db(&l, FC), 126.7715, 0.05);
        close(UmiAv.sigma_los_db(25.0), 3.894004, 1e-5);
        // h = 30 m, d2D = 100 m: d3D = 101.98 m
        let l = Link::new(100.0, 30.0, 10.0);
        close(UmiAv.p_los(&l), 0.793493, 1e-5);
        close(UmiAv.pl_los_db(&l, FC), 80.5505, 0.05);
        close(UmiAv.pl_nlos_db(&l, FC), 103.0645, 0.05);
        close(UmiAv.sigma_los_db(30.0), 3.704091, 1e-5);
    }

    #[test]
    fn umi_street_canyon_reference_vectors() {
        // h = 20 m, h_BS = 10 m, d2D = 500 m; d'BP = 4*9*19*2.1e9/c = 4791.4 m (LoS PL1)
        let l = Link::new(500.0, 20.0, 10.0);
        close(breakpoint_m(10.0, 20.0, FC), 4791.3147, 0.01);
        close(UmiStreetCanyon.p_los(&l), 0.036001, 1e-5);
        close(UmiStreetCanyon.pl_los_db(&l, FC), 95.5246, 0.05);
        close(UmiStreetCanyon.pl_nlos_db(&l, FC), 118.9900, 0.05);
        // h = 1.5 m, d2D = 300 m: d'BP = 4*9*0.5*2.1e9/c = 126.1 m -> PL2
        let l = Link::new(300.0, 1.5, 10.0);
        close(UmiStreetCanyon.p_los(&l), 0.060226, 1e-5);
        close(UmiStreetCanyon.pl_los_db(&l, FC), 98.0047, 0.05);
        close(UmiStreetCanyon.pl_nlos_db(&l, FC), 116.7118, 0.05);
    }

    #[test]
    fn uma_av_reference_vectors() {
        // h = 30 m, h_BS = 25 m, d2D = 500 m
        let l = Link::new(500.0, 30.0, 25.0);
        close(UmaAv.p_los(&l), 0.828456, 1e-5);
        close(UmaAv.pl_los_db(&l, FC), 93.8222, 0.05);
        close(UmaAv.pl_nlos_db(&l, FC), 117.6326, 0.05);
        close(UmaAv.sigma_los_db(30.0), 3.806516, 1e-5);
    }

    #[test]
    fn paper_typo_would_break_p_los_but_corrected_form_does_not() {
        // The paper's p1 = 233.98 log10(h - 0.95) would be negative near h = 1.5 m and push
        // P_LOS above 1; the corrected p1 stays positive and P_LOS in [0, 1].
        let l = Link::new(200.0, 1.5, 10.0);
        let p = UmiAv.p_los(&l);
        assert!((0.0..=1.0).contains(&p));
    }

    #[test]
    fn umi_av_fused_expected_loss_is_bit_identical_to_the_composed_formula() {
        let mut n = 0;
        for d2d in [0.0, 5.0, 17.9, 18.0, 40.0, 123.4, 500.0, 1999.0, 5000.0] {
            for h in [1.5, 10.0, 22.5, 22.6, 30.0, 75.0, 150.0, 300.0] {
                for h_bs in [10.0, 25.0] {
                    for fc in [2.0, 3.5, 28.0] {
                        let l = Link::new(d2d, h, h_bs);
                        let p = UmiAv.p_los(&l);
                        let composed =
                            p * UmiAv.pl_los_db(&l, fc) + (1.0 - p) * UmiAv.pl_nlos_db(&l, fc);
                        let fused = UmiAv.pl_expected_db(&l, fc);
                        assert_eq!(fused.to_bits(), composed.to_bits(), "{l:?} at {fc} GHz");
                        n += 1;
                    }
                }
            }
        }
        assert_eq!(n, 9 * 8 * 2 * 3);
    }

    #[test]
    fn height_split_jumps_at_22_5_m_as_the_standard_says() {
        let m = HeightSplit {
            low: UmiStreetCanyon,
            high: UmiAv,
            split_m: 22.5,
        };
        let below = m.p_los(&Link::new(500.0, 22.5, 10.0));
        let above = m.p_los(&Link::new(500.0, 22.51, 10.0));
        close(below, 0.036, 1e-3);
        close(above, 0.234, 5e-3);
    }

    fn models() -> Vec<Box<dyn PropagationModel>> {
        vec![
            Box::new(UmiAv),
            Box::new(UmiStreetCanyon),
            Box::new(UmaAv),
            Box::new(Uma),
        ]
    }

    proptest! {
        #[test]
        fn p_los_is_a_probability(d in 0.0f64..3000.0, h in 0.0f64..300.0) {
            for m in models() {
                let p = m.p_los(&Link::new(d, h, 10.0));
                prop_assert!((0.0..=1.0).contains(&p), "{} {p}", m.name());
            }
        }

        #[test]
        fn nlos_loss_is_never_below_los(d in 0.0f64..3000.0, h in 0.0f64..300.0) {
            for m in models() {
                let l = Link::new(d, h, 10.0);
                prop_assert!(m.pl_nlos_db(&l, FC) >= m.pl_los_db(&l, FC));
            }
        }

        #[test]
        fn path_loss_grows_with_distance(d in 1.0f64..2500.0, dd in 0.5f64..500.0, h in 1.5f64..120.0) {
            for m in models() {
                let a = Link::new(d, h, 10.0);
                let b = Link::new(d + dd, h, 10.0);
                prop_assert!(m.pl_los_db(&b, FC) >= m.pl_los_db(&a, FC) - 1e-9, "{} LoS", m.name());
                prop_assert!(m.pl_nlos_db(&b, FC) >= m.pl_nlos_db(&a, FC) - 1e-9, "{} NLoS", m.name());
            }
        }
    }
}
