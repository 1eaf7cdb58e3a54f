//! E2SM-KPM v03.00 (O-RAN.WG3.E2SM-KPM-R003-v03.00) as this xApp speaks it: the subscription
//! (event trigger format 1, §8.2.1.1.1; action definition format 4 for report style 4,
//! §7.4.5, §8.2.1.2.4) and the UE-level indication (header format 1, §8.2.1.3.1; message
//! format 3, one format-1 report per UE, §8.2.1.4.3). The conventions it fills in are in the
//! [parent module](super)'s docs.

use rasn::prelude::*;

use super::kpm::e2_sm_common_ies as kc;
use super::kpm::e2_sm_kpm_ies as k;
use super::{
    KPM_STYLE_UE_LEVEL, NTP_UNIX_OFFSET_S, SmError, check_ue, decode, encode, unsupported,
};
use crate::e2::Cgi;

/// One cell's measurement in a UE report (TS 38.215 §5.1.1 SS-RSRP, §5.1.5 SS-SINR), L3
/// filtered by the UE (TS 38.331 §5.5.3.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellMeasurement {
    /// The measured cell.
    pub cgi: Cgi,
    /// SS-RSRP, dBm.
    pub rsrp_dbm: f64,
    /// SS-SINR, dB.
    pub sinr_db: f64,
}

/// One UE's report.
#[derive(Debug, Clone, PartialEq)]
pub struct UeReport {
    /// The UE's AMF UE NGAP ID (0..2^40-1).
    pub ue: u64,
    /// Its serving cell.
    pub serving: Cgi,
    /// Every cell it measured, the serving one included.
    pub cells: Vec<CellMeasurement>,
}

/// A KPM indication: the collection time and the UE reports.
#[derive(Debug, Clone, PartialEq)]
pub struct Indication {
    /// Collection start time, milliseconds since the Unix epoch.
    pub collection_time_ms: i64,
    /// The reports.
    pub ues: Vec<UeReport>,
}

/// What a KPM subscription asks for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KpmSubscription {
    /// Report period, ms (event trigger).
    pub period_ms: u32,
    /// Measurement names (action definition).
    pub measurements: Vec<String>,
}

fn cgi_hex(c: Cgi) -> String {
    format!(
        "{:02x}{:02x}{:02x}{:09x}",
        c.plmn[0], c.plmn[1], c.plmn[2], c.nci
    )
}

fn parse_cgi_hex(s: &str) -> Option<Cgi> {
    if s.len() != 15 || !s.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let p = u32::from_str_radix(&s[..6], 16).ok()?;
    let nci = u64::from_str_radix(&s[6..], 16).ok()?;
    Cgi::new([(p >> 16) as u8, (p >> 8) as u8, p as u8], nci).ok()
}

/// The subscription's event trigger (format 1) and action definition (style 4, format 4,
/// with the condition "RSRP present": every UE that reports).
pub fn encode_kpm_subscription(s: &KpmSubscription) -> Result<(Vec<u8>, Vec<u8>), SmError> {
    let trigger = k::E2SMKPMEventTriggerDefinition::new(
        k::E2SMKPMEventTriggerDefinitionFormat1::new(s.period_ms.max(1)).into(),
    );
    let info = measurement_info(s.measurements.iter().map(String::as_str))?;
    let f1 = k::E2SMKPMActionDefinitionFormat1::new(
        info,
        k::GranularityPeriod(s.period_ms.max(1)),
        None,
        None,
    );
    let cond = k::MatchingUeCondPerSubList(vec![k::MatchingUeCondPerSubItem::new(
        k::TestCondInfo::new(
            k::TestCondType::rSRP(k::TestCondTypeRSRP::R_true),
            Some(k::TestCondExpression::present),
            None,
        ),
        None,
    )]);
    let action = k::E2SMKPMActionDefinition::new(
        kc::RICStyleType(KPM_STYLE_UE_LEVEL.into()),
        k::E2SMKPMActionDefinitionFormat4::new(cond, f1).into(),
    );
    Ok((
        encode("E2SM-KPM-EventTriggerDefinition", &trigger)?,
        encode("E2SM-KPM-ActionDefinition", &action)?,
    ))
}

/// Reads a subscription's event trigger and action definition (what the emulator accepts:
/// format 1 trigger, style 4 format 4 action).
pub fn decode_kpm_subscription(trigger: &[u8], action: &[u8]) -> Result<KpmSubscription, SmError> {
    let t: k::E2SMKPMEventTriggerDefinition = decode("E2SM-KPM-EventTriggerDefinition", trigger)?;
    let period_ms = match t.event_definition_formats {
        k::E2SMKPMEventTriggerDefinitionEventDefinitionFormats::eventDefinition_Format1(f) => {
            f.reporting_period
        }
    };
    let a: k::E2SMKPMActionDefinition = decode("E2SM-KPM-ActionDefinition", action)?;
    const WHAT: &str = "E2SM-KPM-ActionDefinition";
    if a.ric_style_type.0 != KPM_STYLE_UE_LEVEL.into() {
        return Err(unsupported(
            WHAT,
            format!(
                "report style {}: only style 4 (UE-level)",
                a.ric_style_type.0
            ),
        ));
    }
    let k::E2SMKPMActionDefinitionActionDefinitionFormats::actionDefinition_Format4(f4) =
        a.action_definition_formats
    else {
        return Err(unsupported(WHAT, "only action definition format 4"));
    };
    let measurements = f4
        .subscription_info
        .meas_info_list
        .0
        .iter()
        .map(|m| match &m.meas_type {
            k::MeasurementType::measName(n) => {
                Ok(String::from_utf8_lossy(n.0.as_bytes()).into_owned())
            }
            _ => Err(unsupported(WHAT, "measurements by id: only by name")),
        })
        .collect::<Result<_, _>>()?;
    Ok(KpmSubscription {
        period_ms,
        measurements,
    })
}

fn no_label() -> k::MeasurementLabel {
    k::MeasurementLabel::new(
        Some(k::MeasurementLabelNoLabel::R_true),
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
    )
}

fn measurement_info<'a>(
    names: impl Iterator<Item = &'a str>,
) -> Result<k::MeasurementInfoList, SmError> {
    names
        .map(|n| {
            let name = PrintableString::try_from(n).map_err(|e| SmError::Encode {
                what: "MeasurementTypeName",
                detail: format!("{n:?}: {e}"),
            })?;
            Ok(k::MeasurementInfoItem::new(
                k::MeasurementType::measName(k::MeasurementTypeName(name)),
                k::LabelInfoList(vec![k::LabelInfoItem::new(no_label())]),
            ))
        })
        .collect::<Result<_, _>>()
        .map(k::MeasurementInfoList)
}

/// The four measurements per cell, as [`crate::e2::KPM_MEASUREMENTS`] names them: serving
/// RSRP, serving SINR, neighbour RSRP, neighbour SINR.
fn names_for(serving: bool) -> (&'static str, &'static str) {
    let m = &crate::e2::KPM_MEASUREMENTS;
    if serving { (m[0], m[1]) } else { (m[2], m[3]) }
}

/// Encodes an indication: header format 1 (collection time, sender) and message format 3.
/// Format 3 needs at least one UE report (`UEMeasurementReportList` is `SIZE(1..65535)`).
pub fn encode_indication(ind: &Indication, sender: &str) -> Result<(Vec<u8>, Vec<u8>), SmError> {
    if ind.ues.is_empty() || ind.ues.len() > 65535 {
        return Err(SmError::Encode {
            what: "E2SM-KPM-IndicationMessage-Format3",
            detail: format!("{} UE reports: 1 to 65535 fit", ind.ues.len()),
        });
    }
    let ms = ind.collection_time_ms;
    let secs = ms.div_euclid(1000) + NTP_UNIX_OFFSET_S;
    let frac = ((ms.rem_euclid(1000) as u64) << 32).div_ceil(1000);
    let mut ts = [0u8; 8];
    ts[..4].copy_from_slice(&(secs as u32).to_be_bytes());
    ts[4..].copy_from_slice(&(frac as u32).to_be_bytes());
    let text = |s: &str| PrintableString::try_from(s).ok();
    let header = k::E2SMKPMIndicationHeader::new(
        k::E2SMKPMIndicationHeaderFormat1::new(
            k::TimeStamp(FixedOctetString::new(ts)),
            None,
            text(sender),
            text("DU"),
            text("uav-handover"),
        )
        .into(),
    );
    let items = ind
        .ues
        .iter()
        .map(|u| {
            let mut names = Vec::with_capacity(2 * u.cells.len());
            let mut records = Vec::with_capacity(2 * u.cells.len());
            for c in &u.cells {
                let (rsrp, sinr) = names_for(c.cgi == u.serving);
                let hex = cgi_hex(c.cgi);
                names.push(format!("{rsrp}:{hex}"));
                names.push(format!("{sinr}:{hex}"));
                records.push(k::MeasurementRecordItem::real(c.rsrp_dbm.into()));
                records.push(k::MeasurementRecordItem::real(c.sinr_db.into()));
            }
            let f1 = k::E2SMKPMIndicationMessageFormat1::new(
                k::MeasurementData(vec![k::MeasurementDataItem::new(
                    k::MeasurementRecord(records),
                    None,
                )]),
                Some(measurement_info(names.iter().map(String::as_str))?),
                None,
            );
            Ok(k::UEMeasurementReportItem::new(
                ueid!(kc, check_ue("UEID", u.ue)?),
                f1,
            ))
        })
        .collect::<Result<Vec<_>, SmError>>()?;
    let message = k::E2SMKPMIndicationMessage::new(
        k::E2SMKPMIndicationMessageFormat3::new(k::UEMeasurementReportList(items)).into(),
    );
    Ok((
        encode("E2SM-KPM-IndicationHeader", &header)?,
        encode("E2SM-KPM-IndicationMessage", &message)?,
    ))
}

/// An indication message of `ues` UE reports of `items` measurements each, every one a
/// one-letter name without labels and a `noValue` record: the densest message in decoded
/// objects per byte (a few bytes on the wire, a name and a label list decoded), what
/// `e2_decode_memory_bytes` is sized by (`DECODE_AMPLIFICATION`, measured by
/// `tests/memory.rs`). It decodes as APER and is refused after (the names name no cell). For
/// the memory tests; the xApp never sends it.
#[doc(hidden)]
pub fn novalue_flood(ues: usize, items: usize) -> Result<Vec<u8>, SmError> {
    let n = items.max(1);
    let list = (0..ues.max(1))
        .map(|u| {
            let f1 = k::E2SMKPMIndicationMessageFormat1::new(
                k::MeasurementData(vec![k::MeasurementDataItem::new(
                    k::MeasurementRecord(vec![k::MeasurementRecordItem::noValue(()); n]),
                    None,
                )]),
                Some(measurement_info(std::iter::repeat_n("x", n))?),
                None,
            );
            Ok(k::UEMeasurementReportItem::new(
                ueid!(kc, check_ue("UEID", u as u64 + 1)?),
                f1,
            ))
        })
        .collect::<Result<Vec<_>, SmError>>()?;
    let message = k::E2SMKPMIndicationMessage::new(
        k::E2SMKPMIndicationMessageFormat3::new(k::UEMeasurementReportList(list)).into(),
    );
    encode("E2SM-KPM-IndicationMessage", &message)
}

/// Decodes only an indication header's collection start time, Unix ms (the cheap part: what
/// the xApp reads to shed a stale indication without decoding its message).
pub fn decode_indication_time(header: &[u8]) -> Result<i64, SmError> {
    let h: k::E2SMKPMIndicationHeader = decode("E2SM-KPM-IndicationHeader", header)?;
    let k::E2SMKPMIndicationHeaderIndicationHeaderFormats::indicationHeader_Format1(h1) =
        h.indication_header_formats;
    let ts = h1.collet_start_time.0;
    let secs = i64::from(u32::from_be_bytes([ts[0], ts[1], ts[2], ts[3]])) - NTP_UNIX_OFFSET_S;
    let frac = u64::from(u32::from_be_bytes([ts[4], ts[5], ts[6], ts[7]]));
    Ok(secs * 1000 + ((frac * 1000) >> 32) as i64)
}

/// Decodes an indication. A UE report whose measurements do not follow the naming above is an
/// error naming the UE; the serving cell is the cell of the `serving` measurements.
pub fn decode_indication(header: &[u8], message: &[u8]) -> Result<Indication, SmError> {
    decode_indication_message(decode_indication_time(header)?, message)
}

/// Decodes an indication's message (format 3) into the reports collected at
/// `collection_time_ms` (from [`decode_indication_time`]: a caller that read the header
/// already does not decode it twice).
pub fn decode_indication_message(
    collection_time_ms: i64,
    message: &[u8],
) -> Result<Indication, SmError> {
    let m: k::E2SMKPMIndicationMessage = decode("E2SM-KPM-IndicationMessage", message)?;
    const WHAT: &str = "E2SM-KPM-IndicationMessage";
    let k::E2SMKPMIndicationMessageIndicationMessageFormats::indicationMessage_Format3(f3) =
        m.indication_message_formats
    else {
        return Err(unsupported(
            WHAT,
            "only indication message format 3 (UE-level)",
        ));
    };
    let mut ues = Vec::with_capacity(f3.ue_meas_report_list.0.len());
    for item in &f3.ue_meas_report_list.0 {
        let ue = amf_of!(kc, &item.ue_id, WHAT)?;
        let bad = |d: String| unsupported(WHAT, format!("UE {ue}: {d}"));
        let f1 = &item.meas_report;
        let info = f1
            .meas_info_list
            .as_ref()
            .ok_or_else(|| bad("no measInfoList".into()))?;
        let data = f1
            .meas_data
            .0
            .last()
            .ok_or_else(|| bad("no measData".into()))?;
        let records = &data.meas_record.0;
        if records.len() != info.0.len() {
            return Err(bad(format!(
                "{} records for {} measurements",
                records.len(),
                info.0.len()
            )));
        }
        let mut cells: Vec<CellMeasurement> = Vec::new();
        let mut serving = None;
        for (mi, rec) in info.0.iter().zip(records) {
            let k::MeasurementType::measName(n) = &mi.meas_type else {
                return Err(bad("a measurement by id".into()));
            };
            let name = String::from_utf8_lossy(n.0.as_bytes()).into_owned();
            let (base, hex) = name
                .rsplit_once(':')
                .ok_or_else(|| bad(format!("measurement {name:?} names no cell")))?;
            let cgi = parse_cgi_hex(hex)
                .ok_or_else(|| bad(format!("measurement {name:?}: {hex:?} is not a CGI")))?;
            let value = match rec {
                k::MeasurementRecordItem::real(v) => v.0,
                k::MeasurementRecordItem::integer(v) => f64::from(*v),
                _ => f64::NAN,
            };
            let m = &crate::e2::KPM_MEASUREMENTS;
            let (is_serving, is_rsrp) = match base {
                b if b == m[0] => (true, true),
                b if b == m[1] => (true, false),
                b if b == m[2] => (false, true),
                b if b == m[3] => (false, false),
                _ => continue,
            };
            if is_serving {
                match serving {
                    Some(s) if s != cgi => {
                        return Err(bad("two serving cells".into()));
                    }
                    _ => serving = Some(cgi),
                }
            }
            let at = match cells.iter().position(|c| c.cgi == cgi) {
                Some(i) => i,
                None => {
                    cells.push(CellMeasurement {
                        cgi,
                        rsrp_dbm: f64::NAN,
                        sinr_db: f64::NAN,
                    });
                    cells.len() - 1
                }
            };
            if is_rsrp {
                cells[at].rsrp_dbm = value;
            } else {
                cells[at].sinr_db = value;
            }
        }
        let serving = serving.ok_or_else(|| bad("no serving-cell measurement".into()))?;
        ues.push(UeReport { ue, serving, cells });
    }
    Ok(Indication {
        collection_time_ms,
        ues,
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::e2::cell_cgi;

    /// `n_ues` UE reports over the five default cells.
    pub(crate) fn sample(n_ues: usize) -> Indication {
        Indication {
            collection_time_ms: 1_765_843_200_123,
            ues: (0..n_ues)
                .map(|u| UeReport {
                    ue: 1 + u as u64,
                    serving: cell_cgi(u % 5),
                    cells: (0..5)
                        .map(|k| CellMeasurement {
                            cgi: cell_cgi(k),
                            rsrp_dbm: -80.0 - k as f64 * 1.125 - u as f64 / 7.0,
                            sinr_db: 3.0 - k as f64 * 0.3 + u as f64 / 9.0,
                        })
                        .collect(),
                })
                .collect(),
        }
    }

    #[test]
    fn an_indication_round_trips_exactly_through_aligned_per() {
        for n in [1, 37] {
            let ind = sample(n);
            let (h, m) = encode_indication(&ind, "gnb-1").unwrap();
            assert_eq!(decode_indication(&h, &m).unwrap(), ind);
        }
    }

    #[test]
    fn collection_times_keep_their_milliseconds() {
        for ms in [0, 1, 999, 1000, 1_765_843_200_001, 1_765_843_200_999] {
            let ind = Indication {
                collection_time_ms: ms,
                ..sample(1)
            };
            let (h, m) = encode_indication(&ind, "x").unwrap();
            assert_eq!(decode_indication(&h, &m).unwrap().collection_time_ms, ms);
            assert_eq!(decode_indication_time(&h).unwrap(), ms, "header alone");
        }
    }

    #[test]
    fn a_subscription_round_trips() {
        let s = KpmSubscription {
            period_ms: 100,
            measurements: crate::e2::KPM_MEASUREMENTS.map(String::from).to_vec(),
        };
        let (t, a) = encode_kpm_subscription(&s).unwrap();
        assert_eq!(decode_kpm_subscription(&t, &a).unwrap(), s);
    }
}
