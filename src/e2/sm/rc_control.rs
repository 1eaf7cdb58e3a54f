//! E2SM-RC v01.03 (O-RAN.WG3.E2SM-RC-R003-v01.03) as this xApp speaks it: the handover
//! control of control style 3 "connected mode mobility", action 1 "handover control"
//! (§7.6.4.1): control header format 1 and control message format 1 (§8.2.2.1, §8.2.2.2),
//! whose RAN parameters (§8.4.4.1) are `Target Primary Cell ID` (1) > `CHOICE Target Cell`
//! (2) > `NR Cell` (3) > `NR CGI` (4).

use rasn::prelude::*;

use super::rc::e2_sm_common_ies as rcc;
use super::rc::e2_sm_rc_ies as r;
use super::{
    RC_PARAM_NR_CELL, RC_PARAM_NR_CGI, RC_PARAM_TARGET_CELL, RC_PARAM_TARGET_PRIMARY_CELL, SmError,
    check_ue, decode, encode, unsupported,
};
use crate::e2::Cgi;

/// A handover command: E2SM-RC style 3 action 1 for `ue` to `target`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Handover {
    /// The UE's AMF UE NGAP ID.
    pub ue: u64,
    /// The target primary cell.
    pub target: Cgi,
}

fn structure(id: u32, inner: r::RANParameterValueType) -> r::RANParameterValueType {
    r::RANParameterValueType::ranP_Choice_Structure(r::RANParameterValueTypeChoiceStructure::new(
        r::RANParameterSTRUCTURE::new(Some(vec![r::RANParameterSTRUCTUREItem::new(
            r::RANParameterID(id.into()),
            inner,
        )])),
    ))
}

/// The NR CGI RAN parameter's octets: 3 PLMN octets, the NCI left-aligned in 5.
fn nr_cgi_octets(c: Cgi) -> Vec<u8> {
    let mut o = c.plmn.to_vec();
    o.extend_from_slice(&(c.nci << 4).to_be_bytes()[3..8]);
    o
}

/// Encodes a handover command: control header format 1 (the UE, style 3, action 1) and
/// control message format 1 (the target's NR CGI).
pub fn encode_handover(h: &Handover) -> Result<(Vec<u8>, Vec<u8>), SmError> {
    let header = r::E2SMRCControlHeader::new(
        r::E2SMRCControlHeaderFormat1::new(
            ueid!(rcc, check_ue("UEID", h.ue)?),
            rcc::RICStyleType(i64::from(crate::e2::RC_STYLE_MOBILITY).into()),
            r::RICControlActionID(i64::from(crate::e2::RC_ACTION_HANDOVER).into()),
            None,
        )
        .into(),
    );
    let cgi = r::RANParameterValueType::ranP_Choice_ElementFalse(
        r::RANParameterValueTypeChoiceElementFalse::new(Some(r::RANParameterValue::valueOctS(
            nr_cgi_octets(h.target).into(),
        ))),
    );
    let value = structure(
        RC_PARAM_TARGET_CELL,
        structure(RC_PARAM_NR_CELL, structure(RC_PARAM_NR_CGI, cgi)),
    );
    let message = r::E2SMRCControlMessage::new(
        r::E2SMRCControlMessageFormat1::new(vec![r::E2SMRCControlMessageFormat1Item::new(
            r::RANParameterID(RC_PARAM_TARGET_PRIMARY_CELL.into()),
            value,
        )])
        .into(),
    );
    Ok((
        encode("E2SM-RC-ControlHeader", &header)?,
        encode("E2SM-RC-ControlMessage", &message)?,
    ))
}

/// The one child of RAN parameter structure `v` with id `id`.
fn child(v: &r::RANParameterValueType, id: u32) -> Result<&r::RANParameterValueType, SmError> {
    const WHAT: &str = "E2SM-RC-ControlMessage";
    let r::RANParameterValueType::ranP_Choice_Structure(s) = v else {
        return Err(unsupported(
            WHAT,
            format!("RAN parameter {id}'s parent is not a structure"),
        ));
    };
    s.ran_parameter_structure
        .sequence_of_ran_parameters
        .iter()
        .flatten()
        .find(|i| i.ran_parameter_id.0 == id.into())
        .map(|i| &i.ran_parameter_value_type)
        .ok_or_else(|| unsupported(WHAT, format!("RAN parameter {id} missing")))
}

/// Decodes a handover command (style 3, action 1, an NR target cell).
pub fn decode_handover(header: &[u8], message: &[u8]) -> Result<Handover, SmError> {
    let h: r::E2SMRCControlHeader = decode("E2SM-RC-ControlHeader", header)?;
    const HDR: &str = "E2SM-RC-ControlHeader";
    let r::E2SMRCControlHeaderRicControlHeaderFormats::controlHeader_Format1(h1) =
        h.ric_control_header_formats
    else {
        return Err(unsupported(HDR, "only control header format 1"));
    };
    let style_action = (
        h1.ric_style_type.0.clone(),
        h1.ric_control_action_id.0.clone(),
    );
    let want = (
        Integer::from(i64::from(crate::e2::RC_STYLE_MOBILITY)),
        Integer::from(i64::from(crate::e2::RC_ACTION_HANDOVER)),
    );
    if style_action != want {
        return Err(unsupported(
            HDR,
            format!(
                "style {} action {}: only style 3 action 1 (handover control)",
                style_action.0, style_action.1
            ),
        ));
    }
    let ue = amf_of!(rcc, &h1.ue_id, HDR)?;
    let m: r::E2SMRCControlMessage = decode("E2SM-RC-ControlMessage", message)?;
    const MSG: &str = "E2SM-RC-ControlMessage";
    let r::E2SMRCControlMessageRicControlMessageFormats::controlMessage_Format1(m1) =
        m.ric_control_message_formats
    else {
        return Err(unsupported(MSG, "only control message format 1"));
    };
    let top = m1
        .ran_p_list
        .iter()
        .find(|i| i.ran_parameter_id.0 == RC_PARAM_TARGET_PRIMARY_CELL.into())
        .ok_or_else(|| unsupported(MSG, "RAN parameter 1 (Target Primary Cell ID) missing"))?;
    let cell = child(
        child(
            child(&top.ran_parameter_value_type, RC_PARAM_TARGET_CELL)?,
            RC_PARAM_NR_CELL,
        )?,
        RC_PARAM_NR_CGI,
    )?;
    let octets = match cell {
        r::RANParameterValueType::ranP_Choice_ElementFalse(e) => match &e.ran_parameter_value {
            Some(r::RANParameterValue::valueOctS(o)) => o.to_vec(),
            _ => return Err(unsupported(MSG, "NR CGI is not an OCTET STRING")),
        },
        r::RANParameterValueType::ranP_Choice_ElementTrue(e) => match &e.ran_parameter_value {
            r::RANParameterValue::valueOctS(o) => o.to_vec(),
            _ => return Err(unsupported(MSG, "NR CGI is not an OCTET STRING")),
        },
        _ => return Err(unsupported(MSG, "NR CGI is not an element")),
    };
    if octets.len() != 8 {
        return Err(unsupported(
            MSG,
            format!("NR CGI of {} octets, expected 8", octets.len()),
        ));
    }
    let mut n = [0u8; 8];
    n[3..].copy_from_slice(&octets[3..]);
    let target = Cgi::new(
        [octets[0], octets[1], octets[2]],
        u64::from_be_bytes(n) >> 4,
    )
    .map_err(|e| unsupported(MSG, e.to_string()))?;
    Ok(Handover { ue, target })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::e2::cell_cgi;
    use crate::e2::sm::{decode_indication, encode_indication, kpm_report::tests::sample};

    #[test]
    fn a_handover_round_trips_with_the_nci_left_aligned_after_the_plmn() {
        let h = Handover {
            ue: (1 << 40) - 1,
            target: cell_cgi(3),
        };
        let (hd, m) = encode_handover(&h).unwrap();
        assert_eq!(decode_handover(&hd, &m).unwrap(), h);
        // NCI 0x000010001 (gNB 4, cell 1) in the top 36 of 40 bits: 0x00_0010_0010.
        assert_eq!(
            nr_cgi_octets(cell_cgi(3)),
            [0x00, 0xF1, 0x10, 0x00, 0x00, 0x10, 0x00, 0x10]
        );
        let too_big = Handover {
            ue: 1 << 40,
            target: cell_cgi(0),
        };
        assert!(matches!(
            encode_handover(&too_big),
            Err(SmError::Encode { .. })
        ));
    }

    #[test]
    fn garbage_is_an_error_naming_the_type_never_a_panic() {
        let (h, m) = encode_indication(&sample(3), "g").unwrap();
        for cut in [0, 1, m.len() / 2, m.len() - 1] {
            let e = decode_indication(&h, &m[..cut]).unwrap_err().to_string();
            assert!(e.contains("E2SM-KPM-IndicationMessage"), "{e}");
        }
        let e = decode_handover(&[0xff; 4], &[0xff; 9])
            .unwrap_err()
            .to_string();
        assert!(e.contains("E2SM-RC-ControlHeader"), "{e}");
        // A KPM message where an RC one belongs.
        assert!(decode_handover(&h, &m).is_err());
    }
}
