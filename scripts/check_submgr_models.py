#!/usr/bin/env python3
"""Checks the xApp's subscription manager REST bodies (src/e2/oransc/submgr.rs) against O-RAN
SC's own generated models: ricxappframe 3.2.2's `ricxappframe.subsclient` (swagger-codegen of
xapp-frame's `xapp_rest_api.yaml`, the API the subscription manager serves).

    python3 -m venv /tmp/rxf && /tmp/rxf/bin/pip install --no-deps ricxappframe==3.2.2 \\
        six urllib3 certifi python-dateutil
    /tmp/rxf/bin/python scripts/check_submgr_models.py                    # check
    /tmp/rxf/bin/python scripts/check_submgr_models.py --write-reference  # rewrite py/

(a) tests/fixtures/oransc/rust/subscription_params.json (what the xApp sends, written by
    `UPDATE_FIXTURES=1 cargo test --release --lib oransc::`) is rebuilt with the generated
    models, whose setters check required fields, ranges and enums, nested items included
    (the models' list typedefs are empty classes, so each item is built by hand), and their
    serialisation (`ApiClient.sanitize_for_serialization`, the client's own) must equal it;
(b) tests/fixtures/oransc/py/notifications.json, two notifications (success, E2 timeout)
    serialised from the generated models, is what the committed file holds; the Rust tests
    read it (`ricxappframes_notifications_read`).
"""
import argparse
import json
import os
import sys

try:
    from ricxappframe.subsclient import ApiClient
    from ricxappframe.subsclient.models import (
        ActionToBeSetup, SubscriptionDetail, SubscriptionInstance, SubscriptionParams,
        SubscriptionParamsClientEndpoint, SubscriptionParamsE2SubscriptionDirectives,
        SubscriptionResponse, SubsequentAction)
except ImportError as e:
    sys.exit(f"check_submgr_models: needs ricxappframe==3.2.2 (+ six urllib3 certifi "
             f"python-dateutil): {e}")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIX = os.path.join(ROOT, "tests", "fixtures", "oransc")


def rebuild(d):
    """SubscriptionParams from our JSON through the generated models (KeyError or ValueError
    on anything they do not take)."""
    ce = d["ClientEndpoint"]
    directives = d.get("E2SubscriptionDirectives")
    details = []
    for det in d["SubscriptionDetails"]:
        actions = []
        for a in det["ActionToBeSetupList"]:
            sub = a.get("SubsequentAction")
            actions.append(ActionToBeSetup(
                action_id=a["ActionID"], action_type=a["ActionType"],
                action_definition=a.get("ActionDefinition"),
                subsequent_action=None if sub is None else SubsequentAction(
                    subsequent_action_type=sub["SubsequentActionType"],
                    time_to_wait=sub["TimeToWait"])))
        for b in det["EventTriggers"] + [x for a in det["ActionToBeSetupList"]
                                         for x in a.get("ActionDefinition", [])]:
            if not (isinstance(b, int) and 0 <= b <= 255):
                raise ValueError(f"{b!r} is not an octet")
        details.append(SubscriptionDetail(
            xapp_event_instance_id=det["XappEventInstanceId"],
            event_triggers=det["EventTriggers"], action_to_be_setup_list=actions))
    known = {"SubscriptionId", "ClientEndpoint", "Meid", "RANFunctionID",
             "E2SubscriptionDirectives", "SubscriptionDetails"}
    if set(d) - known:
        raise KeyError(f"not in the API: {sorted(set(d) - known)}")
    return SubscriptionParams(
        subscription_id=d.get("SubscriptionId"),
        client_endpoint=SubscriptionParamsClientEndpoint(
            host=ce["Host"], http_port=ce.get("HTTPPort"), rmr_port=ce.get("RMRPort")),
        meid=d["Meid"], ran_function_id=d["RANFunctionID"],
        e2_subscription_directives=None if directives is None else
        SubscriptionParamsE2SubscriptionDirectives(
            e2_timeout_timer_value=directives["E2TimeoutTimerValue"],
            e2_retry_count=directives.get("E2RetryCount"),
            rmr_routing_needed=directives.get("RMRRoutingNeeded")),
        subscription_details=details)


def notifications():
    api = ApiClient()
    ok = SubscriptionResponse(subscription_id="2Hw0bzSYQ5G5oI0Z2i6zYaYGkq1", subscription_instances=[
        SubscriptionInstance(xapp_event_instance_id=1, e2_event_instance_id=7, error_cause=" ",
                             error_source="E2Node")])
    failed = SubscriptionResponse(subscription_id="2Hw0bzSYQ5G5oI0Z2i6zYaYGkq1", subscription_instances=[
        SubscriptionInstance(xapp_event_instance_id=2, e2_event_instance_id=0,
                             error_cause="E2 RICSubscriptionResponse timeout",
                             error_source="SUBMGR", timeout_type="E2-Timeout")])
    return [api.sanitize_for_serialization(n) for n in (ok, failed)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write-reference", action="store_true")
    a = ap.parse_args()
    path = os.path.join(FIX, "py", "notifications.json")
    if a.write_reference:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            json.dump(notifications(), f, indent=2, sort_keys=True)
            f.write("\n")
        print("check_submgr_models: wrote", os.path.relpath(path, ROOT))
        return
    errors = []
    ours = json.load(open(os.path.join(FIX, "rust", "subscription_params.json")))
    try:
        theirs = ApiClient().sanitize_for_serialization(rebuild(ours))
        if theirs != ours:
            errors.append(f"ricxappframe serialises our request as {theirs}, we sent {ours}")
    except (KeyError, ValueError, TypeError) as e:
        errors.append(f"ricxappframe's models refuse our request: {e!r}")
    if json.load(open(path)) != notifications():
        errors.append("py/notifications.json is stale: run --write-reference")
    for e in errors:
        print("FAIL", e)
    if errors:
        sys.exit(1)
    print("check_submgr_models: our SubscriptionParams is what ricxappframe 3.2.2's models "
          f"build ({len(json.dumps(ours))} B), its notifications committed for the Rust tests")


if __name__ == "__main__":
    main()
