//! E2 as the xApp speaks it through SD-RAN's E2T: the generated E2T and topology APIs, the
//! E2SM-KPM / E2SM-RC codecs ([`sm`]), the topology ([`topology`]), the control loop's decoded
//! messages ([`pb`], from `proto/uav_handover/control/v1/decoded.proto`) and their conversions
//! to domain types: NR CGI (validated), causes, and the cell identities of a scenario.
//!
//! Both ends derive a scenario cell's NR CGI with [`cell_cgi`]: PLMN 001-01 (MCC 001 is reserved
//! for test networks by ITU-T E.212) and NR cell identity
//! `gnb_id << 14 | 1` with `gnb_id = 1 + cell index` (TS 38.413 section 9.3.1.7: a 22- to 32-bit
//! gNB id in the leading bits of the 36-bit NCI; we use 22 bits, leaving 14 for the cell).

#![allow(missing_docs)] // generated code

/// The control loop's decoded E2SM messages (`uav_handover.control.v1`: generated protobuf
/// types, no service; nothing puts them on a wire).
pub mod pb {
    tonic::include_proto!("uav_handover.control.v1");
}

/// SD-RAN's E2T northbound and topology APIs, generated from the vendored `onos-api` protos
/// (`proto/VENDORED.md`).
pub mod onos {
    /// `onos.e2t.e2.v1beta1`: subscriptions (indications) and control through E2T.
    pub mod e2t {
        tonic::include_proto!("onos.e2t.e2.v1beta1");
    }
    /// `onos.topo`: the topology service (E2 nodes, cells, relations).
    pub mod topo {
        tonic::include_proto!("onos.topo");
    }
}

/// The emulator-only pacing side channel (`proto/uav_handover/emulator/v1/pacing.proto`).
pub mod pacing {
    tonic::include_proto!("uav_handover.emulator.v1");
}

/// `google.rpc.Status`, the shape of gRPC's `grpc-status-details-bin`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct RpcStatus {
    /// The status code.
    #[prost(int32, tag = "1")]
    pub code: i32,
    /// The message.
    #[prost(string, tag = "2")]
    pub message: String,
    /// Typed details.
    #[prost(message, repeated, tag = "3")]
    pub details: Vec<prost_types::Any>,
}

/// Response header by which the emulator's E2T offers the pacing side channel (its value names
/// the subscription).
pub const PACING_HEADER: &str = "uav-handover-pacing";
/// Request metadata on `Control` naming the paced subscription it belongs to.
pub const SUBSCRIPTION_HEADER: &str = "uav-handover-subscription";

pub mod sm;
pub mod topology;

/// RAN function id the emulator gives KPM.
pub const KPM_FUNCTION_ID: u32 = 2;
/// RAN function id the emulator gives RC.
pub const RC_FUNCTION_ID: u32 = 3;
/// E2SM-RC control style 3: connected mode mobility control.
pub const RC_STYLE_MOBILITY: u32 = 3;
/// E2SM-RC style 3 control action 1: handover control.
pub const RC_ACTION_HANDOVER: u32 = 1;
/// The measurements the xApp subscribes to (TS 28.552 names).
pub const KPM_MEASUREMENTS: [&str; 4] = [
    "L3 serving SS-RSRP",
    "L3 serving SS-SINR",
    "L3 neighbor SS-RSRP",
    "L3 neighbor SS-SINR",
];

/// The test PLMN 001-01 in TBCD (TS 38.413 section 9.3.3.5): MCC digits 0,0,1, MNC 0,1, filler F.
pub const TEST_PLMN: [u8; 3] = [0x00, 0xF1, 0x10];
/// Bits of the NR cell identity (TS 38.413 section 9.3.1.7).
pub const NCI_BITS: u32 = 36;
/// Bits of the gNB id we use (22, the minimum TS 38.413 allows).
pub const GNB_ID_BITS: u32 = 22;

/// A validated NR Cell Global Identity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cgi {
    /// PLMN identity, TBCD, 3 octets.
    pub plmn: [u8; 3],
    /// 36-bit NR cell identity.
    pub nci: u64,
}

/// Why an identity from the wire is not valid.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CgiError {
    /// The NR CGI field is absent.
    #[error("{0}: NR CGI missing")]
    Missing(&'static str),
    /// The PLMN is not 3 octets.
    #[error("{field}: PLMN identity must be 3 octets, got {len}")]
    PlmnLength {
        /// Which field.
        field: &'static str,
        /// Its length.
        len: usize,
    },
    /// A PLMN nibble is not a decimal digit (only the MNC's third digit may be the filler F).
    #[error(
        "{field}: PLMN identity {plmn:02x?} is not TBCD (digits 0-9, filler F only as the MNC's third digit)"
    )]
    PlmnDigits {
        /// Which field.
        field: &'static str,
        /// The octets.
        plmn: Vec<u8>,
    },
    /// The NCI does not fit in 36 bits.
    #[error("{field}: NR cell identity {nci:#x} does not fit in 36 bits")]
    NciRange {
        /// Which field.
        field: &'static str,
        /// The value.
        nci: u64,
    },
}

impl Cgi {
    /// Validates a wire NR CGI; `field` names it in errors.
    pub fn from_pb(c: Option<&pb::NrCgi>, field: &'static str) -> Result<Self, CgiError> {
        let c = c.ok_or(CgiError::Missing(field))?;
        let plmn: [u8; 3] = c
            .plmn_id
            .as_slice()
            .try_into()
            .map_err(|_| CgiError::PlmnLength {
                field,
                len: c.plmn_id.len(),
            })?;
        // Octet 1: MCC2 MCC1; octet 2: MNC3 MCC3; octet 3: MNC2 MNC1.
        let digit = |n: u8| n <= 9;
        let ok = digit(plmn[0] & 0xF)
            && digit(plmn[0] >> 4)
            && digit(plmn[1] & 0xF)
            && (digit(plmn[1] >> 4) || plmn[1] >> 4 == 0xF)
            && digit(plmn[2] & 0xF)
            && digit(plmn[2] >> 4);
        if !ok {
            return Err(CgiError::PlmnDigits {
                field,
                plmn: plmn.to_vec(),
            });
        }
        if c.nr_cell_id >> NCI_BITS != 0 {
            return Err(CgiError::NciRange {
                field,
                nci: c.nr_cell_id,
            });
        }
        Ok(Cgi {
            plmn,
            nci: c.nr_cell_id,
        })
    }

    /// A CGI from its parts: the PLMN must be TBCD and the NCI fit in 36 bits.
    pub fn new(plmn: [u8; 3], nci: u64) -> Result<Self, CgiError> {
        Cgi::from_pb(
            Some(&pb::NrCgi {
                plmn_id: plmn.to_vec(),
                nr_cell_id: nci,
            }),
            "nr_cgi",
        )
    }

    /// Parses the [`Display`](std::fmt::Display) form `MCC-MNC-NCI` (NCI in hex, `0x`
    /// optional), e.g. `001-01-0x000004001`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let bad =
            || format!("{s:?} is not an NR CGI written MCC-MNC-NCI (e.g. 001-01-0x000004001)");
        let mut it = s.splitn(3, '-');
        let (Some(mcc), Some(mnc), Some(nci)) = (it.next(), it.next(), it.next()) else {
            return Err(bad());
        };
        let digits =
            |d: &str, n: &[usize]| n.contains(&d.len()) && d.bytes().all(|b| b.is_ascii_digit());
        if !digits(mcc, &[3]) || !digits(mnc, &[2, 3]) {
            return Err(bad());
        }
        let d: Vec<u8> = mcc.bytes().chain(mnc.bytes()).map(|b| b - b'0').collect();
        let mnc3 = if mnc.len() == 3 { d[5] } else { 0xF };
        let plmn = [d[1] << 4 | d[0], mnc3 << 4 | d[2], d[4] << 4 | d[3]];
        let hex = nci.strip_prefix("0x").unwrap_or(nci);
        let nci = u64::from_str_radix(hex, 16).map_err(|_| bad())?;
        Cgi::new(plmn, nci).map_err(|e| e.to_string())
    }

    /// The wire form.
    pub fn to_pb(self) -> pb::NrCgi {
        pb::NrCgi {
            plmn_id: self.plmn.to_vec(),
            nr_cell_id: self.nci,
        }
    }

    /// The gNB id in the leading [`GNB_ID_BITS`] bits.
    pub fn gnb_id(self) -> u32 {
        (self.nci >> (NCI_BITS - GNB_ID_BITS)) as u32
    }
}

impl Cgi {
    /// The PLMN as `MCC-MNC`, e.g. `001-01`.
    pub fn plmn_string(&self) -> String {
        let p = self.plmn;
        let mcc = format!("{}{}{}", p[0] & 0xF, p[0] >> 4, p[1] & 0xF);
        let mnc = if p[1] >> 4 == 0xF {
            format!("{}{}", p[2] & 0xF, p[2] >> 4)
        } else {
            format!("{}{}{}", p[2] & 0xF, p[2] >> 4, p[1] >> 4)
        };
        format!("{mcc}-{mnc}")
    }
}

impl std::fmt::Display for Cgi {
    /// `MCC-MNC-NCI` with the NCI in hex, e.g. `001-01-0x000004001`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}-{:#011x}", self.plmn_string(), self.nci)
    }
}

/// The NR CGI of scenario cell `index` (see the module docs).
pub fn cell_cgi(index: usize) -> Cgi {
    let gnb_id = 1 + index as u64;
    Cgi {
        plmn: TEST_PLMN,
        nci: (gnb_id << (NCI_BITS - GNB_ID_BITS)) | 1,
    }
}

/// The scenario cell index of `cgi`, if it is one of the first `n_cells`: the inverse of
/// [`cell_cgi`], read off the gNB id (no table to keep in step).
pub fn cell_index(cgi: Cgi, n_cells: usize) -> Option<usize> {
    let gnb_id = cgi.nci >> (NCI_BITS - GNB_ID_BITS);
    let index = usize::try_from(gnb_id.checked_sub(1)?).ok()?;
    (index < n_cells && cell_cgi(index) == cgi).then_some(index)
}

/// The control loop's decoded indication carrying the reports of `ind` (UE ids in decimal).
pub fn indication_to_pb(ind: &sm::Indication, sequence: u64) -> pb::RicIndication {
    pb::RicIndication {
        ric_request_id: None,
        ran_function_id: KPM_FUNCTION_ID,
        sequence_number: sequence,
        collection_time_ms: ind.collection_time_ms,
        ue_reports: ind
            .ues
            .iter()
            .map(|u| pb::UeReport {
                ue_id: u.ue.to_string(),
                serving: Some(u.serving.to_pb()),
                cells: u
                    .cells
                    .iter()
                    .map(|c| pb::CellMeasurement {
                        cgi: Some(c.cgi.to_pb()),
                        ss_rsrp_dbm: c.rsrp_dbm,
                        ss_sinr_db: c.sinr_db,
                    })
                    .collect(),
            })
            .collect(),
    }
}

/// The KPM payload's values of a decoded-form indication, as the emulator's E2T encodes it
/// (UE ids must be AMF UE NGAP IDs: a report
/// whose UE id is not a number is left out, logged); `None` when no report is left.
pub fn indication_from_pb(ind: &pb::RicIndication) -> Option<sm::Indication> {
    let mut ues = Vec::with_capacity(ind.ue_reports.len());
    for r in &ind.ue_reports {
        let Ok(ue) = r.ue_id.parse::<u64>() else {
            tracing::warn!(
                "UE {:?} left out of the E2T indication: over E2T a UE is its AMF UE NGAP ID (a number)",
                r.ue_id
            );
            continue;
        };
        let cgi = |c: Option<&pb::NrCgi>| Cgi::from_pb(c, "cgi").ok();
        let Some(serving) = cgi(r.serving.as_ref()) else {
            continue;
        };
        ues.push(sm::UeReport {
            ue,
            serving,
            cells: r
                .cells
                .iter()
                .filter_map(|c| {
                    Some(sm::CellMeasurement {
                        cgi: cgi(c.cgi.as_ref())?,
                        rsrp_dbm: c.ss_rsrp_dbm,
                        sinr_db: c.ss_sinr_db,
                    })
                })
                .collect(),
        });
    }
    (!ues.is_empty()).then_some(sm::Indication {
        collection_time_ms: ind.collection_time_ms,
        ues,
    })
}

/// A cause (E2AP section 9.2.1).
pub fn cause(group: pb::cause::Group, value: &str, detail: impl Into<String>) -> pb::Cause {
    pb::Cause {
        group: group as i32,
        value: value.into(),
        detail: detail.into(),
    }
}

/// The cause values a metric label may carry (E2AP section 9.2.1 Cause, with the spaces as
/// dashes, and the values our E2SM-RC handover control uses). Anything else a peer sends is
/// labelled `other`, so a peer cannot create series without bound.
pub const KNOWN_CAUSE_VALUES: &[&str] = &[
    // RIC request (E2AP 9.2.1: CauseRICrequest).
    "ran-function-id-invalid",
    "action-not-supported",
    "excessive-actions",
    "duplicate-action",
    "duplicate-event-trigger",
    "function-resource-limit",
    "request-id-unknown",
    "inconsistent-action-subsequent-action-sequence",
    "control-message-invalid",
    "ric-call-process-id-invalid",
    "control-timer-expired",
    "control-failed-to-execute",
    "system-not-ready",
    "unknown-ue",
    "cell-not-declared",
    "target-is-serving",
    // RIC service (CauseRICservice).
    "ran-function-not-supported",
    "excessive-functions",
    "ric-resource-limit",
    // E2 node (CauseE2node).
    "e2node-component-unknown",
    "control-processing-overload",
    "handover-in-progress",
    // Transport (CauseTransport).
    "transport-resource-unavailable",
    // Protocol (CauseProtocol).
    "transfer-syntax-error",
    "abstract-syntax-error-reject",
    "abstract-syntax-error-ignore-and-notify",
    "message-not-compatible-with-receiver-state",
    "semantic-error",
    "abstract-syntax-error-falsely-constructed-message",
    // Miscellaneous (CauseMisc).
    "hardware-failure",
    "om-intervention",
    "unspecified",
];

/// A peer's cause as a metric label: `group/value` with the value kept only when it is one of
/// [`KNOWN_CAUSE_VALUES`] (else `group/other`): a closed set of series whatever peers send.
pub fn cause_metric_label(c: Option<&pb::Cause>) -> String {
    let label = cause_label(c);
    match label.split_once('/') {
        Some((g, v)) if !KNOWN_CAUSE_VALUES.contains(&v) => format!("{g}/other"),
        _ => label,
    }
}

/// A cause as `group/value` for metric labels and logs.
pub fn cause_label(c: Option<&pb::Cause>) -> String {
    match c {
        None => "unspecified".into(),
        Some(c) => {
            let g = pb::cause::Group::try_from(c.group)
                .map(|g| g.as_str_name().to_ascii_lowercase().replace('_', "-"))
                .unwrap_or_else(|_| "unknown-group".into());
            let v = if c.value.is_empty() {
                "unspecified"
            } else {
                &c.value
            };
            format!("{g}/{v}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_cgis_round_trip_and_are_distinct() {
        for i in 0..100 {
            let c = cell_cgi(i);
            let back = Cgi::from_pb(Some(&c.to_pb()), "cgi").unwrap();
            assert_eq!(back, c);
            assert_eq!(cell_index(c, 100), Some(i));
            assert_eq!(c.gnb_id() as usize, i + 1);
        }
        assert_eq!(cell_cgi(0).to_string(), "001-01-0x000004001");
        assert_eq!(Cgi::parse("001-01-0x000004001"), Ok(cell_cgi(0)));
        assert_eq!(Cgi::parse(&cell_cgi(7).to_string()), Ok(cell_cgi(7)));
        let three = Cgi::parse("310-410-0x1").unwrap();
        assert_eq!(three.plmn_string(), "310-410");
        assert!(Cgi::parse("001-01").is_err() && Cgi::parse("1-01-0x1").is_err());
        // Outside the network, another PLMN, another cell of the gNB: not a scenario cell.
        assert_eq!(cell_index(cell_cgi(5), 5), None);
        let other_plmn = Cgi {
            plmn: [0x21, 0xf3, 0x54],
            ..cell_cgi(1)
        };
        assert_eq!(cell_index(other_plmn, 5), None);
        let other_cell = Cgi {
            nci: cell_cgi(1).nci + 1,
            ..cell_cgi(1)
        };
        assert_eq!(cell_index(other_cell, 5), None);
        assert_eq!(
            cell_index(
                Cgi {
                    nci: 0,
                    ..cell_cgi(0)
                },
                5
            ),
            None
        );
    }

    #[test]
    fn cause_labels_from_peers_form_a_closed_set() {
        let mut labels = std::collections::HashSet::new();
        for i in 0..3000 {
            let c = cause(pb::cause::Group::E2Node, &format!("made-up-{i}"), "x");
            labels.insert(cause_metric_label(Some(&c)));
        }
        assert_eq!(labels.len(), 1, "{labels:?}");
        assert!(labels.contains("e2-node/other"));
        let known = cause(pb::cause::Group::E2Node, "control-processing-overload", "");
        assert_eq!(
            cause_metric_label(Some(&known)),
            "e2-node/control-processing-overload"
        );
        let bad_group = pb::Cause {
            group: 999,
            value: "x\ny".into(),
            detail: String::new(),
        };
        assert_eq!(cause_metric_label(Some(&bad_group)), "unknown-group/other");
    }

    #[test]
    fn invalid_cgis_are_refused_with_the_field_named() {
        let bad_len = pb::NrCgi {
            plmn_id: vec![0, 1],
            nr_cell_id: 1,
        };
        let e = Cgi::from_pb(Some(&bad_len), "target_cell").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("target_cell: PLMN identity must be 3 octets")
        );
        let bad_digit = pb::NrCgi {
            plmn_id: vec![0xA0, 0xF1, 0x10],
            nr_cell_id: 1,
        };
        assert!(matches!(
            Cgi::from_pb(Some(&bad_digit), "x"),
            Err(CgiError::PlmnDigits { .. })
        ));
        let big = pb::NrCgi {
            plmn_id: TEST_PLMN.to_vec(),
            nr_cell_id: 1 << 36,
        };
        assert!(matches!(
            Cgi::from_pb(Some(&big), "x"),
            Err(CgiError::NciRange { .. })
        ));
        assert_eq!(
            Cgi::from_pb(None, "serving"),
            Err(CgiError::Missing("serving"))
        );
    }

    #[test]
    fn cause_labels_name_group_and_value() {
        let c = cause(pb::cause::Group::RicRequest, "unknown-ue", "x");
        assert_eq!(cause_label(Some(&c)), "ric-request/unknown-ue");
        assert_eq!(cause_label(None), "unspecified");
    }
}
