//! The E2 domain: what the control loop takes in and gives out, whatever RIC carried it.
//!
//! A RIC adapter decodes what its RIC sends (for SD-RAN's E2T, an E2SM-KPM indication in
//! APER: [`super::sm::Indication`], NR CGIs as the wire names cells) and resolves it once,
//! through the scenario's [`CellTable`], into an [`Indication`]: UE reports whose serving
//! cell is a scenario cell served by the reporting node and measured, with one SINR per
//! scenario cell. What the adapter hands the control loop is valid by construction; what it
//! could not resolve is counted by [`InvalidReport`]. The loop answers with [`Command`]s
//! (scenario cells, which the adapter encodes with the same table), and the RIC's answers come
//! back as [`Answer`]s with a typed [`Cause`].

use super::cause::Cause;
use super::cgi::CellTable;
use super::sm;
use crate::policy::CellId;
use crate::wire::label::label_values;

/// A UE as E2 names it: its AMF UE NGAP ID (TS 38.413 section 9.3.3.1, 0 to 2^40 - 1).
pub type UeId = u64;

/// SINR given to a cell a report does not measure, dB: below anything real, so no policy picks
/// it and the observation clamps it to its floor.
pub const NOT_MEASURED_DB: f64 = -200.0;

label_values! {
    /// Why a UE report could not be used (`invalid_ue_reports_total{reason}`).
    pub enum InvalidReport {
        /// The serving NR CGI is not a cell of the scenario.
        BadServingNrCgi => "bad-serving-nr-cgi",
        /// The serving cell is not one the reporting node serves.
        ServingCellNotServedByNode => "serving-cell-not-served-by-node",
        /// A measurement names no scenario cell or is not finite (the report is used without
        /// it).
        BadCellMeasurement => "bad-cell-measurement",
        /// The report does not measure its serving cell.
        ServingCellNotMeasured => "serving-cell-not-measured",
        /// No session could be opened for the UE (`max_sessions`).
        SessionLimit => "session-limit",
        /// The UE is served by another node, which still reports it: no handover we commanded
        /// (and no silence of its node) explains this node's claim.
        OtherNodesUe => "other-nodes-ue",
    }
}

/// One UE's report in an [`Indication`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Report<'a> {
    /// The UE.
    pub ue: UeId,
    /// Its serving cell (served by the reporting node, and measured).
    pub serving: CellId,
    /// SINR per scenario cell, dB ([`NOT_MEASURED_DB`] where the report measured nothing).
    pub sinr_db: &'a [f64],
}

/// One indication's UE reports, resolved to scenario cells: valid by construction (built by
/// [`Indication::push`], which checks what [`Report`] promises).
#[derive(Debug, Clone, PartialEq)]
pub struct Indication {
    /// Collection start time, ms since the Unix epoch (E2SM-KPM indication header).
    pub collection_time_ms: i64,
    /// Scenario cells: the length of each report's SINR row.
    n_cells: usize,
    /// UE and serving cell of each report.
    reports: Vec<(UeId, CellId)>,
    /// The reports' SINR rows, `n_cells` each, in order.
    sinr_db: Vec<f64>,
    /// UE reports the message carried, usable or not.
    received: usize,
}

impl Indication {
    /// An empty indication collected at `collection_time_ms`, for `n_cells` scenario cells.
    pub fn new(collection_time_ms: i64, n_cells: usize) -> Self {
        Indication {
            collection_time_ms,
            n_cells,
            reports: Vec::new(),
            sinr_db: Vec::new(),
            received: 0,
        }
    }

    /// Adds UE `ue`'s report: serving `serving`, SINR `sinr_db` per scenario cell (finite, or
    /// [`NOT_MEASURED_DB`]). Refused (and counted as received) when the serving cell is not a
    /// scenario cell or not measured, or a value is not finite.
    pub fn push(
        &mut self,
        ue: UeId,
        serving: CellId,
        sinr_db: &[f64],
    ) -> Result<(), InvalidReport> {
        self.received += 1;
        debug_assert_eq!(sinr_db.len(), self.n_cells, "a row per scenario cell");
        if sinr_db.len() != self.n_cells {
            return Err(InvalidReport::BadCellMeasurement);
        }
        if serving >= self.n_cells {
            return Err(InvalidReport::BadServingNrCgi);
        }
        if sinr_db.iter().any(|v| !v.is_finite()) {
            return Err(InvalidReport::BadCellMeasurement);
        }
        if sinr_db[serving] == NOT_MEASURED_DB {
            return Err(InvalidReport::ServingCellNotMeasured);
        }
        self.reports.push((ue, serving));
        self.sinr_db.extend_from_slice(sinr_db);
        Ok(())
    }

    /// Counts a report refused before [`Indication::push`] (by the adapter).
    pub fn refused(&mut self) {
        self.received += 1;
    }

    /// The usable reports.
    pub fn reports(&self) -> impl ExactSizeIterator<Item = Report<'_>> + '_ {
        let n = self.n_cells.max(1);
        self.reports
            .iter()
            .zip(self.sinr_db.chunks_exact(n))
            .map(|(&(ue, serving), sinr_db)| Report {
                ue,
                serving,
                sinr_db,
            })
    }

    /// Report `i`.
    pub fn report(&self, i: usize) -> Option<Report<'_>> {
        let &(ue, serving) = self.reports.get(i)?;
        let n = self.n_cells;
        Some(Report {
            ue,
            serving,
            sinr_db: &self.sinr_db[i * n..(i + 1) * n],
        })
    }

    /// Usable reports.
    pub fn len(&self) -> usize {
        self.reports.len()
    }

    /// Whether no report is usable.
    pub fn is_empty(&self) -> bool {
        self.reports.is_empty()
    }

    /// UE reports the message carried, usable or not.
    pub fn received(&self) -> usize {
        self.received
    }
}

/// A handover the control loop decided: UE `ue` to `target`, named by `instance` (the id
/// its answer carries back).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Command {
    /// The UE.
    pub ue: UeId,
    /// The target cell.
    pub target: CellId,
    /// The command's instance id.
    pub instance: u32,
    /// The cell serving the UE when it was decided.
    pub serving: CellId,
}

/// What became of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The node executed it.
    Acked,
    /// The node refused it, or it could not be delivered.
    Failed {
        /// Why.
        cause: Cause,
    },
}

/// The RIC's answer to command `instance` of UE `ue`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Answer {
    /// The UE.
    pub ue: UeId,
    /// The command's instance id.
    pub instance: u32,
    /// What happened.
    pub outcome: Outcome,
}

impl CellTable {
    /// Resolves a decoded KPM indication from a node serving the cells marked in `served`:
    /// each report's CGIs become scenario cells, unmeasured cells [`NOT_MEASURED_DB`]. A
    /// report that cannot be used is left out and its reason pushed to `invalid` (as is
    /// `BadCellMeasurement` for a report used without some measurement).
    pub fn resolve(
        &self,
        ind: &sm::Indication,
        served: &[bool],
        invalid: &mut Vec<InvalidReport>,
    ) -> Indication {
        let n = self.len();
        let mut out = Indication::new(ind.collection_time_ms, n);
        // What the peer declares is not reserved ahead (a 4 MiB message of tiny reports would
        // reserve rows for them all); the rows grow with the reports kept.
        let mut row = vec![NOT_MEASURED_DB; n];
        for u in &ind.ues {
            let serving = match self.cell(u.serving) {
                Some(c) if served.get(c).copied().unwrap_or(false) => c,
                Some(_) => {
                    out.refused();
                    invalid.push(InvalidReport::ServingCellNotServedByNode);
                    continue;
                }
                None => {
                    out.refused();
                    invalid.push(InvalidReport::BadServingNrCgi);
                    continue;
                }
            };
            row.fill(NOT_MEASURED_DB);
            let mut bad = false;
            for c in &u.cells {
                match self.cell(c.cgi) {
                    Some(k) if c.sinr_db.is_finite() => row[k] = c.sinr_db,
                    _ => bad = true,
                }
            }
            if bad {
                invalid.push(InvalidReport::BadCellMeasurement);
            }
            if let Err(e) = out.push(u.ue, serving, &row) {
                invalid.push(e);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::e2::cgi::cell_cgi;

    fn report(ue: u64, serving: usize, cells: &[(usize, f64)]) -> sm::UeReport {
        sm::UeReport {
            ue,
            serving: cell_cgi(serving),
            cells: cells
                .iter()
                .map(|&(k, s)| sm::CellMeasurement {
                    cgi: cell_cgi(k),
                    rsrp_dbm: -90.0,
                    sinr_db: s,
                })
                .collect(),
        }
    }

    #[test]
    fn resolution_keeps_valid_reports_and_names_why_the_others_are_left_out() {
        let table = CellTable::numbered(3);
        let served = [true, false, false];
        let ind = sm::Indication {
            collection_time_ms: 7,
            ues: vec![
                report(1, 0, &[(0, 3.0), (1, 1.0)]),
                report(2, 1, &[(1, 3.0)]),
                report(3, 9, &[(0, 3.0)]),
                report(4, 0, &[(1, 3.0)]),
                report(5, 0, &[(0, 2.0), (8, 1.0), (1, f64::NAN)]),
            ],
        };
        let mut invalid = Vec::new();
        let r = table.resolve(&ind, &served, &mut invalid);
        assert_eq!(r.collection_time_ms, 7);
        assert_eq!(r.received(), 5);
        let kept: Vec<_> = r.reports().collect();
        assert_eq!(kept.len(), 2);
        assert_eq!(kept[0].ue, 1);
        assert_eq!(kept[0].sinr_db, &[3.0, 1.0, NOT_MEASURED_DB]);
        assert_eq!(kept[1].ue, 5);
        assert_eq!(kept[1].sinr_db, &[2.0, NOT_MEASURED_DB, NOT_MEASURED_DB]);
        assert_eq!(r.report(1), Some(kept[1]));
        assert_eq!(
            invalid,
            [
                InvalidReport::ServingCellNotServedByNode,
                InvalidReport::BadServingNrCgi,
                InvalidReport::ServingCellNotMeasured,
                InvalidReport::BadCellMeasurement,
            ]
        );
    }

    #[test]
    fn push_refuses_what_a_report_cannot_be() {
        let mut ind = Indication::new(0, 2);
        assert_eq!(
            ind.push(1, 2, &[0.0, 0.0]),
            Err(InvalidReport::BadServingNrCgi)
        );
        assert_eq!(
            ind.push(1, 0, &[f64::INFINITY, 0.0]),
            Err(InvalidReport::BadCellMeasurement)
        );
        assert_eq!(
            ind.push(1, 0, &[NOT_MEASURED_DB, 0.0]),
            Err(InvalidReport::ServingCellNotMeasured)
        );
        assert!(ind.is_empty());
        assert_eq!(ind.received(), 3);
        ind.push(1, 1, &[NOT_MEASURED_DB, 0.0]).unwrap();
        assert_eq!(ind.len(), 1);
    }
}
