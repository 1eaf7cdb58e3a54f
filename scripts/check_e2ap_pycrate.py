#!/usr/bin/env python3
"""Checks the xApp's E2AP PDUs (src/e2/e2ap/) against a second ASN.1 implementation, pycrate,
compiling the same modules (asn1/e2ap/fixed/*.asn, E2AP v03.01) for aligned PER. asn1tools
0.169.0 cannot compile E2AP (its parameterised containers); pycrate resolves the information
object classes, so it decodes every IE's open type by its id, as an E2 node or e2term does.

Set up once (the versions these fixtures were checked with):

    python3 -m venv /tmp/e2sm-venv
    /tmp/e2sm-venv/bin/pip install asn1tools==0.169.0 pycrate==0.8.1

Then, from the repository root:

    /tmp/e2sm-venv/bin/python scripts/check_e2ap_pycrate.py                    # check
    /tmp/e2sm-venv/bin/python scripts/check_e2ap_pycrate.py --write-reference  # rewrite py/

The check (default):
  (a) decodes every tests/fixtures/e2ap/rust/*.per (written by the Rust codec,
      `UPDATE_FIXTURES=1 cargo test --release --lib e2ap::`) as an E2AP-PDU, reads the values
      out of it (this script's own reading) and compares them with rust/expected.json;
  (b) re-encodes each decoded value with pycrate and requires the same bytes;
  (c) checks every IE's criticality, and the procedure's, against the ASN.1's own tables
      (the `<message>-IEs E2AP-PROTOCOL-IES` sets and the elementary procedures, read from
      the .asn text here), and that every mandatory IE is present;
  (d) rebuilds tests/fixtures/e2ap/py/ from this script's values and requires the committed
      files to be the same.

--write-reference writes tests/fixtures/e2ap/py/*.per and py/values.json from values built
here (other ids and octets than the Rust side's); src/e2/e2ap/tests.rs decodes them and
compares with values.json. Exits 1 naming each difference.
"""
import argparse
import glob
import importlib.util
import json
import os
import re
import sys
import tempfile

try:
    from pycrate_asn1c.asnproc import PycrateGenerator, compile_text, generate_modules
except ImportError:
    sys.exit("check_e2ap_pycrate: needs pycrate==0.8.1 (see the docstring)")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASN = os.path.join(ROOT, "asn1", "e2ap", "fixed")
FIX = os.path.join(ROOT, "tests", "fixtures", "e2ap")

# Protocol IE ids (E2AP-Constants) and the names the fixtures' JSON uses.
IDS = {29: "request", 5: "ran_function", 15: "action", 27: "sn", 28: "type", 25: "header",
       26: "message", 20: "call_process_id", 22: "header", 23: "message", 21: "ack_request",
       32: "outcome", 1: "cause"}
ID_OF = {"RICrequestID": 29, "RANfunctionID": 5, "RICactionID": 15, "RICindicationSN": 27,
         "RICindicationType": 28, "RICindicationHeader": 25, "RICindicationMessage": 26,
         "RICcallProcessID": 20, "RICcontrolHeader": 22, "RICcontrolMessage": 23,
         "RICcontrolAckRequest": 21, "RICcontrolOutcome": 32, "Cause": 1}
OCTETS = {"RICindicationHeader", "RICindicationMessage", "RICcallProcessID", "RICcontrolHeader",
          "RICcontrolMessage", "RICcontrolOutcome"}
# (PDU kind, procedure code) of each message.
KIND = {"RICindication": ("initiatingMessage", 5), "RICcontrolRequest": ("initiatingMessage", 4),
        "RICcontrolAcknowledge": ("successfulOutcome", 4),
        "RICcontrolFailure": ("unsuccessfulOutcome", 4)}


def compile_e2ap():
    files = sorted(glob.glob(os.path.join(ASN, "*.asn")))
    texts = [open(f).read() for f in files]
    compile_text(texts, filenames=files)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "e2ap_pycrate.py")
        generate_modules(PycrateGenerator, path)
        spec = importlib.util.spec_from_file_location("e2ap_pycrate", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    return mod


def ie_tables():
    """{message: {ie id: (criticality, presence)}} and {procedure code: criticality}, read from
    the .asn text (independently of both codecs)."""
    text = open(os.path.join(ASN, "e2ap-pdu-v03.01.asn")).read()
    consts = open(os.path.join(ASN, "e2ap-constant-v03.01.asn")).read()
    ids = {m.group(1): int(m.group(2)) for m in
           re.finditer(r"^(id-[A-Za-z0-9-]+)\s+(?:ProtocolIE-ID|ProcedureCode)\s*::=\s*(\d+)",
                       consts, re.M)}
    tables = {}
    for m in re.finditer(r"^(\w+)-IEs E2AP-PROTOCOL-IES ::= \{(.*?)^\}", text, re.M | re.S):
        rows = {}
        for r in re.finditer(r"ID\s+(id-[\w-]+)\s+CRITICALITY\s+(\w+)\s+TYPE\s+[\w-]+\s+"
                             r"PRESENCE\s+(\w+)", m.group(2)):
            rows[ids[r.group(1)]] = (r.group(2), r.group(3))
        tables[m.group(1)] = rows
    epd = open(os.path.join(ASN, "e2ap-epd-v03.01.asn")).read()
    procs = {}
    for m in re.finditer(r"PROCEDURE CODE\s+(id-\w+)\s+CRITICALITY\s+(\w+)", epd):
        procs[ids[m.group(1)]] = m.group(2)
    return tables, procs


def values_of(val, tables, procs, name, errors):
    """The fixtures' JSON values of a decoded E2AP-PDU; checks criticalities and presence."""
    kind, body = val
    msg, content = body["value"]
    if KIND.get(msg) != (kind, body["procedureCode"]):
        errors.append(f"{name}: {kind} {msg} of procedure {body['procedureCode']}")
    if procs.get(body["procedureCode"]) != body["criticality"]:
        errors.append(f"{name}: procedure criticality {body['criticality']}, the ASN.1 says "
                      f"{procs.get(body['procedureCode'])}")
    table = tables[msg]
    out = {"pdu": msg}
    seen = set()
    for ie in content["protocolIEs"]:
        i, crit, (tname, v) = ie["id"], ie["criticality"], ie["value"]
        seen.add(i)
        if i not in table:
            errors.append(f"{name}: IE {i} is not in {msg}-IEs")
        elif table[i][0] != crit:
            errors.append(f"{name}: IE {i} criticality {crit}, {msg}-IEs says {table[i][0]}")
        key = IDS[i]
        if tname == "RICrequestID":
            v = {"requestor": v["ricRequestorID"], "instance": v["ricInstanceID"]}
        elif tname in OCTETS:
            v = v.hex()
        elif tname == "Cause":
            group, value = v
            v = {"group": group, "value": CAUSES[group].index(value)}
        out[key] = v
    for i, (_, presence) in table.items():
        if presence == "mandatory" and i not in seen:
            errors.append(f"{name}: mandatory IE {i} of {msg} missing")
    # The JSON spells an absent optional IE as null.
    optional = {"RICindication": ["sn", "call_process_id"],
                "RICcontrolRequest": ["call_process_id", "ack_request"],
                "RICcontrolAcknowledge": ["call_process_id", "outcome"],
                "RICcontrolFailure": ["call_process_id", "outcome"]}[msg]
    for k in optional:
        out.setdefault(k, None)
    return out


def build(values, mod):
    """An E2AP-PDU value (pycrate's) from the fixtures' JSON values, IEs in the ASN.1's order."""
    msg = values["pdu"]
    kind, code = KIND[msg]
    order = {"RICindication": ["RICrequestID", "RANfunctionID", "RICactionID", "RICindicationSN",
                               "RICindicationType", "RICindicationHeader",
                               "RICindicationMessage", "RICcallProcessID"],
             "RICcontrolRequest": ["RICrequestID", "RANfunctionID", "RICcallProcessID",
                                   "RICcontrolHeader", "RICcontrolMessage",
                                   "RICcontrolAckRequest"],
             "RICcontrolAcknowledge": ["RICrequestID", "RANfunctionID", "RICcallProcessID",
                                       "RICcontrolOutcome"],
             "RICcontrolFailure": ["RICrequestID", "RANfunctionID", "RICcallProcessID", "Cause",
                                   "RICcontrolOutcome"]}[msg]
    tables, procs = ie_tables()
    ies = []
    for tname in order:
        i = ID_OF[tname]
        v = values.get(IDS[i])
        if v is None:
            continue
        if tname == "RICrequestID":
            v = {"ricRequestorID": v["requestor"], "ricInstanceID": v["instance"]}
        elif tname in OCTETS:
            v = bytes.fromhex(v)
        elif tname == "Cause":
            v = (v["group"], CAUSES[v["group"]][v["value"]])
        ies.append({"id": i, "criticality": tables[msg][i][0], "value": (tname, v)})
    return (kind, {"procedureCode": code, "criticality": procs[code],
                   "value": (msg, {"protocolIEs": ies})})


# Cause values in ASN.1 order (E2AP-IEs), for the JSON's numeric value.
CAUSES = {}


def load_causes():
    text = open(os.path.join(ASN, "e2ap-ied-v03.01.asn")).read()
    groups = {"ricRequest": "CauseRICrequest", "ricService": "CauseRICservice",
              "e2Node": "CauseE2node", "transport": "CauseTransport",
              "protocol": "CauseProtocol", "misc": "CauseMisc"}
    for g, t in groups.items():
        m = re.search(rf"^{t} ::= ENUMERATED\s*\{{(.*?)\}}", text, re.M | re.S)
        names = [n.strip() for n in m.group(1).split(",")]
        CAUSES[g] = [n for n in names if n and n != "..."]


def reference():
    """This script's own values: other ids, octets and options than the Rust fixtures'."""
    return {
        "indication": {"pdu": "RICindication", "request": {"requestor": 123, "instance": 65534},
                       "ran_function": 4095, "action": 255, "sn": None, "type": "insert",
                       "header": "00", "message": bytes(range(200)).hex(),
                       "call_process_id": "c0ffee"},
        "control_request": {"pdu": "RICcontrolRequest",
                            "request": {"requestor": 0, "instance": 1}, "ran_function": 3,
                            "call_process_id": "01", "header": "a1b2", "message": "",
                            "ack_request": "noAck"},
        "control_ack": {"pdu": "RICcontrolAcknowledge",
                        "request": {"requestor": 65535, "instance": 9}, "ran_function": 0,
                        "call_process_id": None, "outcome": None},
        "control_failure": {"pdu": "RICcontrolFailure",
                            "request": {"requestor": 7, "instance": 8}, "ran_function": 3,
                            "call_process_id": None,
                            "cause": {"group": "misc", "value": 1}, "outcome": "ff00"},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write-reference", action="store_true")
    a = ap.parse_args()
    mod = compile_e2ap()
    load_causes()
    PDU = mod.E2AP_PDU_Descriptions.E2AP_PDU
    tables, procs = ie_tables()
    errors = []
    ref = reference()
    if a.write_reference:
        os.makedirs(os.path.join(FIX, "py"), exist_ok=True)
        for name, v in ref.items():
            PDU.set_val(build(v, mod))
            with open(os.path.join(FIX, "py", name + ".per"), "wb") as f:
                f.write(PDU.to_aper())
        with open(os.path.join(FIX, "py", "values.json"), "w") as f:
            json.dump(ref, f, indent=2, sort_keys=True)
            f.write("\n")
        print(f"check_e2ap_pycrate: wrote {len(ref)} reference PDUs to tests/fixtures/e2ap/py/")
        return
    expected = json.load(open(os.path.join(FIX, "rust", "expected.json")))
    for name, want in sorted(expected.items()):
        b = open(os.path.join(FIX, "rust", name + ".per"), "rb").read()
        try:
            PDU.from_aper(b)
        except Exception as e:  # pycrate raises its own error types
            errors.append(f"rust/{name}.per: pycrate cannot decode it: {e}")
            continue
        val = PDU.get_val()
        got = values_of(val, tables, procs, f"rust/{name}", errors)
        if got != want:
            errors.append(f"rust/{name}: pycrate reads {got}, expected.json says {want}")
        PDU.set_val(val)
        if PDU.to_aper() != b:
            errors.append(f"rust/{name}: pycrate re-encodes other bytes")
        PDU.set_val(build(want, mod))
        if PDU.to_aper() != b:
            errors.append(f"rust/{name}: pycrate builds other bytes from the same values")
        print(f"  rust/{name}.per: {len(b)} B, {want['pdu']}")
    vals = json.load(open(os.path.join(FIX, "py", "values.json")))
    if vals != ref:
        errors.append("py/values.json is stale: run --write-reference")
    for name, v in ref.items():
        PDU.set_val(build(v, mod))
        b = PDU.to_aper()
        path = os.path.join(FIX, "py", name + ".per")
        if not os.path.exists(path) or open(path, "rb").read() != b:
            errors.append(f"py/{name}.per is stale: run --write-reference")
        PDU.from_aper(b)
        values_of(PDU.get_val(), tables, procs, f"py/{name}", errors)
    for e in errors:
        print("FAIL", e)
    if errors:
        sys.exit(1)
    print(f"check_e2ap_pycrate: {len(expected)} Rust PDUs and {len(ref)} reference PDUs agree "
          "with pycrate 0.8.1 on E2AP v03.01")


if __name__ == "__main__":
    main()
