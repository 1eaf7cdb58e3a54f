use super::*;
use proptest::prelude::*;

fn indication() -> Indication {
    Indication {
        request: RequestId {
            requestor: 123,
            instance: 7,
        },
        ran_function: 2,
        action: 1,
        sn: Some(41),
        report: true,
        header: vec![0x3a, 0x01, 0x02],
        message: (0..=255).collect(),
        call_process_id: None,
    }
}

fn control() -> ControlRequest {
    ControlRequest {
        request: RequestId {
            requestor: 1001,
            instance: 7,
        },
        ran_function: 3,
        call_process_id: None,
        header: vec![1, 2, 3, 4],
        message: vec![9; 40],
        ack_request: Some(true),
    }
}

#[test]
fn each_pdu_round_trips() {
    let pdus = [
        Pdu::Indication(indication()),
        Pdu::ControlRequest(control()),
        Pdu::ControlAck(ControlAck {
            request: control().request,
            ran_function: 3,
            call_process_id: Some(vec![5]),
            outcome: Some(vec![0xaa]),
        }),
        Pdu::ControlFailure(ControlFailure {
            request: control().request,
            ran_function: 3,
            call_process_id: None,
            cause: Cause::ricRequest(r#gen::e2_ap_ies::CauseRICrequest::control_message_invalid),
            outcome: None,
        }),
    ];
    for p in pdus {
        let b = encode(&p);
        assert_eq!(decode(&b).expect("decodes"), p, "{b:02x?}");
    }
}

#[test]
fn an_indication_starts_as_x691_says_an_initiating_message_of_procedure_5_does() {
    // E2AP-PDU CHOICE (extensible): extension bit 0, index 0 (initiatingMessage) in 2 bits;
    // then procedureCode 5 in one octet, criticality ignore (1) in 2 bits, then the open
    // type's length.
    let b = encode(&Pdu::Indication(indication()));
    assert_eq!(b[0], 0x00);
    assert_eq!(b[1], PROC_RIC_INDICATION);
    assert_eq!(b[2] >> 6, 1, "criticality ignore");
}

#[test]
fn a_truncated_pdu_is_an_error_not_a_panic() {
    let b = encode(&Pdu::ControlRequest(control()));
    for n in 0..b.len() {
        assert!(decode(&b[..n]).is_err(), "{n} of {} bytes decoded", b.len());
    }
}

#[test]
fn a_missing_mandatory_ie_is_named() {
    let mut ies = Ies::new();
    ies.push(
        ID_RIC_REQUEST_ID,
        Criticality::reject,
        &ric_request_id(control().request),
    );
    let msg = c::RICcontrolRequest::new(list_of!(
        RICcontrolRequestProtocolIEs,
        AnonymousRICcontrolRequestProtocolIEs,
        ies
    ));
    let pdu = E2APPDU::initiatingMessage(InitiatingMessage::new(
        ProcedureCode(PROC_RIC_CONTROL),
        Criticality::reject,
        open_type(&msg),
    ));
    let e = decode(&rasn::aper::encode(&pdu).expect("encodes")).expect_err("no RANfunctionID");
    assert!(
        matches!(
            e,
            E2apError::Missing {
                ie: "RANfunctionID",
                id: 5,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn another_procedure_is_unsupported_by_its_code() {
    let pdu = E2APPDU::initiatingMessage(InitiatingMessage::new(
        ProcedureCode(1),
        Criticality::reject,
        Any::new(vec![0]),
    ));
    let e = decode(&rasn::aper::encode(&pdu).expect("encodes")).expect_err("E2 setup");
    assert_eq!(
        e,
        E2apError::Unsupported {
            kind: "initiatingMessage",
            code: 1
        }
    );
}

proptest! {
    #[test]
    fn any_indication_round_trips(
        requestor in any::<u16>(), instance in any::<u16>(), ran_function in 0u16..4096,
        action in any::<u8>(), sn in proptest::option::of(any::<u16>()), report in any::<bool>(),
        header in proptest::collection::vec(any::<u8>(), 0..64),
        message in proptest::collection::vec(any::<u8>(), 0..70_000),
    ) {
        let i = Indication { request: RequestId { requestor, instance }, ran_function, action,
            sn, report, header, message, call_process_id: None };
        let p = Pdu::Indication(i);
        prop_assert_eq!(decode(&encode(&p)).expect("decodes"), p);
    }

    #[test]
    fn any_bytes_decode_or_error_without_panic(b in proptest::collection::vec(any::<u8>(), 0..200)) {
        let _ = decode(&b);
    }
}

/// The PDUs `scripts/check_e2ap_pycrate.py` decodes with pycrate (tests/fixtures/e2ap/rust/).
fn fixtures() -> Vec<(&'static str, Pdu)> {
    vec![
        ("indication", Pdu::Indication(indication())),
        ("control_request", Pdu::ControlRequest(control())),
        (
            "control_ack",
            Pdu::ControlAck(ControlAck {
                request: control().request,
                ran_function: 3,
                call_process_id: Some(vec![5, 6]),
                outcome: Some(vec![0xaa, 0xbb]),
            }),
        ),
        (
            "control_failure",
            Pdu::ControlFailure(ControlFailure {
                request: control().request,
                ran_function: 3,
                call_process_id: None,
                cause: Cause::ricRequest(
                    r#gen::e2_ap_ies::CauseRICrequest::control_message_invalid,
                ),
                outcome: None,
            }),
        ),
    ]
}

fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

/// The values of a PDU as the fixtures' JSON spells them (both sides write and read this).
fn values(p: &Pdu) -> serde_json::Value {
    use serde_json::json;
    let rid = |r: &RequestId| json!({"requestor": r.requestor, "instance": r.instance});
    let opt = |o: &Option<Vec<u8>>| o.as_deref().map(hex);
    match p {
        Pdu::Indication(i) => json!({"pdu": "RICindication", "request": rid(&i.request),
            "ran_function": i.ran_function, "action": i.action, "sn": i.sn,
            "type": if i.report { "report" } else { "insert" }, "header": hex(&i.header),
            "message": hex(&i.message), "call_process_id": opt(&i.call_process_id)}),
        Pdu::ControlRequest(r) => json!({"pdu": "RICcontrolRequest", "request": rid(&r.request),
            "ran_function": r.ran_function, "call_process_id": opt(&r.call_process_id),
            "header": hex(&r.header), "message": hex(&r.message),
            "ack_request": r.ack_request.map(|a| if a { "ack" } else { "noAck" })}),
        Pdu::ControlAck(a) => json!({"pdu": "RICcontrolAcknowledge", "request": rid(&a.request),
            "ran_function": a.ran_function, "call_process_id": opt(&a.call_process_id),
            "outcome": opt(&a.outcome)}),
        Pdu::ControlFailure(f) => {
            let (group, value) = match &f.cause {
                Cause::ricRequest(v) => ("ricRequest", *v as i64),
                Cause::ricService(v) => ("ricService", *v as i64),
                Cause::e2Node(v) => ("e2Node", *v as i64),
                Cause::transport(v) => ("transport", *v as i64),
                Cause::protocol(v) => ("protocol", *v as i64),
                Cause::misc(v) => ("misc", *v as i64),
            };
            json!({"pdu": "RICcontrolFailure", "request": rid(&f.request),
                "ran_function": f.ran_function, "call_process_id": opt(&f.call_process_id),
                "cause": {"group": group, "value": value}, "outcome": opt(&f.outcome)})
        }
    }
}

fn fixture_dir(side: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/e2ap")
        .join(side)
}

/// Our PDUs as committed for the pycrate check; `UPDATE_FIXTURES=1` rewrites them.
#[test]
fn the_committed_rust_fixtures_are_what_the_codec_writes() {
    let dir = fixture_dir("rust");
    let expected: serde_json::Map<String, serde_json::Value> = fixtures()
        .iter()
        .map(|(name, p)| (name.to_string(), values(p)))
        .collect();
    if std::env::var_os("UPDATE_FIXTURES").is_some() {
        std::fs::create_dir_all(&dir).expect("dir");
        for (name, p) in fixtures() {
            std::fs::write(dir.join(format!("{name}.per")), encode(&p)).expect("write");
        }
        let json = serde_json::to_string_pretty(&expected).expect("json") + "\n";
        std::fs::write(dir.join("expected.json"), json).expect("write");
    }
    for (name, p) in fixtures() {
        let committed = std::fs::read(dir.join(format!("{name}.per")))
            .unwrap_or_else(|e| panic!("{name}.per: {e} (UPDATE_FIXTURES=1 writes it)"));
        assert_eq!(
            committed,
            encode(&p),
            "{name}: rerun with UPDATE_FIXTURES=1"
        );
    }
    let committed: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("expected.json")).expect("expected.json"),
    )
    .expect("json");
    assert_eq!(committed, serde_json::Value::Object(expected));
}

/// pycrate's encodings (`scripts/check_e2ap_pycrate.py --write-reference`) decode in ours to
/// the values it wrote beside them.
#[test]
fn pycrates_encodings_decode_to_its_values() {
    let dir = fixture_dir("py");
    let want: serde_json::Map<String, serde_json::Value> = serde_json::from_str(
        &std::fs::read_to_string(dir.join("values.json")).expect("py/values.json"),
    )
    .expect("json");
    assert!(want.len() >= 4, "one per PDU kind");
    for (name, v) in &want {
        let b = std::fs::read(dir.join(format!("{name}.per"))).expect("fixture");
        let got = decode(&b).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(&values(&got), v, "{name}");
        assert_eq!(
            encode(&got),
            b,
            "{name}: our encoding of the same values differs"
        );
    }
}
