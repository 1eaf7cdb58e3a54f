//! The subscription manager's REST API as xApps speak it (O-RAN SC xapp-frame
//! `api/xapp_rest_api.yaml`, basePath `/ric/v1`; field names exactly as the Swagger file spells
//! them, PascalCase). `docs/oran-sc/e2-interfaces.md` §1 has the facts and their sources.
//!
//! - `POST /ric/v1/subscriptions` with [`SubscriptionParams`]: `201` with a
//!   [`SubscriptionResponse`] whose `SubscriptionInstances` is `null`;
//! - then, per E2 subscription, the manager POSTs a [`SubscriptionResponse`] with one
//!   [`SubscriptionInstance`] to the xApp's [`NOTIFICATION_PATH`], which must answer `200`;
//!   `E2EventInstanceId != 0` is success (the RMR `sub_id` of its indications);
//! - `DELETE /ric/v1/subscriptions/{SubscriptionId}`: `204`.
//!
//! E2SM octets (event trigger, action definition) travel as JSON arrays of integers, one per
//! byte ([`Octets`]).

use serde::{Deserialize, Serialize};

/// Where the subscription manager's API lives under its host.
pub const BASE_PATH: &str = "/ric/v1";
/// The subscriptions collection, under [`BASE_PATH`].
pub const SUBSCRIPTIONS_PATH: &str = "/ric/v1/subscriptions";
/// Where the manager POSTs a subscription's outcome on the xApp's HTTP port.
pub const NOTIFICATION_PATH: &str = "/ric/v1/subscriptions/response";
/// The manager's service in an O-RAN SC deployment (`ric-plt-ric-dep`; a headless service, the
/// process listens on 8088).
pub const DEFAULT_SUBMGR: &str = "service-ricplt-submgr-http.ricplt:8088";

/// E2SM octets as the API carries them: a JSON array with one integer 0..=255 per byte.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Octets(pub Vec<u8>);

impl Serialize for Octets {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter())
    }
}

impl<'de> Deserialize<'de> for Octets {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        // The manager casts each number to a byte unchecked; we refuse what is not one.
        let v: Vec<u16> = Vec::deserialize(d)?;
        v.into_iter()
            .map(|b| {
                u8::try_from(b)
                    .map_err(|_| serde::de::Error::custom(format!("{b} is not an octet (0..=255)")))
            })
            .collect::<Result<Vec<u8>, _>>()
            .map(Octets)
    }
}

/// The body of `POST /ric/v1/subscriptions`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SubscriptionParams {
    /// An id the manager returned earlier (to resend the same request); left out otherwise.
    #[serde(
        rename = "SubscriptionId",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub subscription_id: Option<String>,
    /// Where the xApp takes notifications (HTTP) and indications (RMR).
    #[serde(rename = "ClientEndpoint")]
    pub client_endpoint: ClientEndpoint,
    /// The E2 node's inventory name (the E2 manager's `inventoryName`, RMR's MEID).
    #[serde(rename = "Meid")]
    pub meid: String,
    /// The RAN function (0..=4095).
    #[serde(rename = "RANFunctionID")]
    pub ran_function_id: u16,
    /// Timeouts, retries, and whether the manager has routes made.
    #[serde(
        rename = "E2SubscriptionDirectives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub directives: Option<E2SubscriptionDirectives>,
    /// One E2 subscription each.
    #[serde(rename = "SubscriptionDetails")]
    pub details: Vec<SubscriptionDetail>,
}

/// The xApp's endpoints. The manager derives the RMR endpoint as `Host` with every `http`
/// replaced by `rmr`, then `:RMRPort`: name the xApp's `-http` service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ClientEndpoint {
    /// The xApp's HTTP service name.
    #[serde(rename = "Host")]
    pub host: String,
    /// Its HTTP port (the notification's).
    #[serde(rename = "HTTPPort", default, skip_serializing_if = "Option::is_none")]
    pub http_port: Option<u16>,
    /// Its RMR data port.
    #[serde(rename = "RMRPort", default, skip_serializing_if = "Option::is_none")]
    pub rmr_port: Option<u16>,
}

impl ClientEndpoint {
    /// The RMR endpoint the manager has routes made to (`host` with `http` -> `rmr`).
    pub fn rmr_endpoint(&self) -> Option<String> {
        self.rmr_port
            .map(|p| format!("{}:{p}", self.host.replace("http", "rmr")))
    }
}

/// How the manager runs the E2 subscription.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct E2SubscriptionDirectives {
    /// Seconds to wait for the node (1..=10; required when the object is given).
    #[serde(rename = "E2TimeoutTimerValue")]
    pub timeout_s: u8,
    /// Retries after the first try (0..=10).
    #[serde(
        rename = "E2RetryCount",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub retry_count: Option<u8>,
    /// Routes made for the indications: absent counts as false (no indications). Always true.
    #[serde(rename = "RMRRoutingNeeded", default)]
    pub rmr_routing_needed: bool,
}

/// One E2 subscription of the request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SubscriptionDetail {
    /// The xApp's id for it, echoed in the notification (0..=65535; not sent on E2).
    #[serde(rename = "XappEventInstanceId")]
    pub xapp_event_instance_id: u16,
    /// The E2SM event trigger definition.
    #[serde(rename = "EventTriggers")]
    pub event_triggers: Octets,
    /// The actions (1..=16).
    #[serde(rename = "ActionToBeSetupList")]
    pub actions: Vec<ActionToBeSetup>,
}

/// One action.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActionToBeSetup {
    /// Its id (0..=255).
    #[serde(rename = "ActionID")]
    pub action_id: u8,
    /// `"report"`, `"insert"` or `"policy"`.
    #[serde(rename = "ActionType")]
    pub action_type: ActionType,
    /// The E2SM action definition.
    #[serde(
        rename = "ActionDefinition",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub action_definition: Option<Octets>,
    /// What follows an insert.
    #[serde(
        rename = "SubsequentAction",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub subsequent_action: Option<SubsequentAction>,
}

/// An action's type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ActionType {
    /// REPORT: the node sends indications.
    Report,
    /// INSERT.
    Insert,
    /// POLICY.
    Policy,
}

/// An action's subsequent action.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SubsequentAction {
    /// `"continue"` or `"wait"`.
    #[serde(rename = "SubsequentActionType")]
    pub kind: String,
    /// `"zero"`, `"w1ms"` ... `"w60s"`.
    #[serde(rename = "TimeToWait")]
    pub time_to_wait: String,
}

/// The `201` body, and each notification.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SubscriptionResponse {
    /// The REST subscription id (keep it for the DELETE).
    #[serde(rename = "SubscriptionId")]
    pub subscription_id: String,
    /// `null` in the `201`; one instance per notification.
    #[serde(rename = "SubscriptionInstances", default)]
    pub instances: Option<Vec<SubscriptionInstance>>,
}

/// One E2 subscription's outcome.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SubscriptionInstance {
    /// The xApp's id from the request.
    #[serde(rename = "XappEventInstanceId")]
    pub xapp_event_instance_id: u16,
    /// The manager's (1..=65534; 0: the subscription failed). Indications carry it as RMR
    /// `sub_id` and as the E2AP `ricInstanceID`.
    #[serde(rename = "E2EventInstanceId")]
    pub e2_event_instance_id: u16,
    /// Why it failed (a successful one may still carry `" "`).
    #[serde(
        rename = "ErrorCause",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub error_cause: Option<String>,
    /// `SUBMGR`, `RTMGR`, `DBAAS`, `ASN1` or `E2Node` (present on success too).
    #[serde(
        rename = "ErrorSource",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub error_source: Option<String>,
    /// `E2-Timeout`, `RTMGR-Timeout` or `DBAAS-Timeout`.
    #[serde(
        rename = "TimeoutType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub timeout_type: Option<String>,
}

/// One entry of `GET /ric/v1/subscriptions` (`SubscriptionList`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SubscriptionData {
    /// The E2 event instance id (an integer here, not the REST id).
    #[serde(rename = "SubscriptionId")]
    pub subscription_id: i64,
    /// The node.
    #[serde(rename = "Meid")]
    pub meid: String,
    /// The xApps' RMR endpoints.
    #[serde(rename = "ClientEndpoint", default)]
    pub client_endpoint: Vec<String>,
}

impl SubscriptionInstance {
    /// The E2 subscription exists (`E2EventInstanceId != 0`; the error fields do not decide).
    pub fn succeeded(&self) -> bool {
        self.e2_event_instance_id != 0
    }
}

impl SubscriptionParams {
    /// One REPORT subscription to `meid`'s RAN function: one E2 subscription (the xApp's
    /// `xapp_event_instance_id`) with one action (id 1) of `action_definition`, routes made
    /// (`RMRRoutingNeeded`), the node given `timeout_s` and 2 retries.
    #[allow(clippy::too_many_arguments)]
    pub fn report(
        client: ClientEndpoint,
        meid: &str,
        ran_function_id: u16,
        xapp_event_instance_id: u16,
        event_trigger: Vec<u8>,
        action_definition: Vec<u8>,
        timeout_s: u8,
    ) -> Self {
        SubscriptionParams {
            subscription_id: None,
            client_endpoint: client,
            meid: meid.to_string(),
            ran_function_id,
            directives: Some(E2SubscriptionDirectives {
                timeout_s,
                retry_count: Some(2),
                rmr_routing_needed: true,
            }),
            details: vec![SubscriptionDetail {
                xapp_event_instance_id,
                event_triggers: Octets(event_trigger),
                actions: vec![ActionToBeSetup {
                    action_id: 1,
                    action_type: ActionType::Report,
                    action_definition: Some(Octets(action_definition)),
                    subsequent_action: None,
                }],
            }],
        }
    }

    /// What the manager refuses with `400` (or its Swagger layer with `422`), named by field.
    pub fn validate(&self) -> Result<(), String> {
        if self.client_endpoint.host.is_empty() {
            return Err("ClientEndpoint.Host is empty".into());
        }
        if self.client_endpoint.http_port.unwrap_or(0) == 0
            && self.client_endpoint.rmr_port.unwrap_or(0) == 0
        {
            return Err("ClientEndpoint: neither HTTPPort nor RMRPort is given".into());
        }
        if self.meid.is_empty() {
            return Err("Meid is empty".into());
        }
        if self.ran_function_id > 4095 {
            return Err(format!(
                "RANFunctionID {} is over 4095",
                self.ran_function_id
            ));
        }
        if let Some(d) = &self.directives {
            if !(1..=10).contains(&d.timeout_s) {
                return Err(format!(
                    "E2SubscriptionDirectives.E2TimeoutTimerValue {} is not 1..10",
                    d.timeout_s
                ));
            }
            if d.retry_count.is_some_and(|r| r > 10) {
                return Err("E2SubscriptionDirectives.E2RetryCount is over 10".into());
            }
        }
        if self.details.is_empty() {
            return Err("SubscriptionDetails is empty".into());
        }
        for (i, d) in self.details.iter().enumerate() {
            if d.actions.is_empty() || d.actions.len() > 16 {
                return Err(format!(
                    "SubscriptionDetails[{i}].ActionToBeSetupList has {} actions, 1..16 allowed",
                    d.actions.len()
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixture_dir(side: &str) -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/oransc")
            .join(side)
    }

    /// A KPM subscription as the xApp builds it (the action definition: the E2SM-KPM octets of
    /// the ordered form for node 0), committed for `scripts/check_submgr_models.py`, which
    /// rebuilds it with ricxappframe's generated models; `UPDATE_FIXTURES=1` rewrites it.
    #[test]
    fn the_committed_subscription_request_is_what_the_xapp_builds() {
        use crate::e2::{cell_cgi, sm};
        let cells: Vec<_> = (0..5).map(cell_cgi).collect();
        let layout = sm::MeasurementLayout::for_cells(&cells[..1], &cells);
        let (trigger, action) = sm::encode_kpm_subscription(&sm::KpmSubscription {
            period_ms: 100,
            measurements: layout.names(),
        })
        .expect("encodes");
        let p = SubscriptionParams::report(
            ClientEndpoint {
                host: "service-ricxapp-uav-handover-http.ricxapp".into(),
                http_port: Some(8080),
                rmr_port: Some(4560),
            },
            "gnb_001_001_00000001",
            2,
            1,
            trigger,
            action,
            2,
        );
        p.validate().expect("valid");
        let json = serde_json::to_string_pretty(&p).expect("json") + "\n";
        let path = fixture_dir("rust").join("subscription_params.json");
        if std::env::var_os("UPDATE_FIXTURES").is_some() {
            std::fs::create_dir_all(path.parent().expect("dir")).expect("dir");
            std::fs::write(&path, &json).expect("write");
        }
        assert_eq!(
            std::fs::read_to_string(&path).expect("the fixture (UPDATE_FIXTURES=1 writes it)"),
            json
        );
    }

    /// Notifications serialised by ricxappframe's models read here (success and failure).
    #[test]
    fn ricxappframes_notifications_read() {
        let text = std::fs::read_to_string(fixture_dir("py").join("notifications.json"))
            .expect("py/notifications.json (scripts/check_submgr_models.py --write-reference)");
        let ns: Vec<SubscriptionResponse> = serde_json::from_str(&text).expect("reads");
        assert_eq!(ns.len(), 2);
        let ok = &ns[0].instances.as_ref().expect("one")[0];
        assert!(ok.succeeded());
        let failed = &ns[1].instances.as_ref().expect("one")[0];
        assert!(!failed.succeeded());
        assert_eq!(failed.timeout_type.as_deref(), Some("E2-Timeout"));
    }

    /// The request of `docs/oran-sc/e2-interfaces.md` §1.3, as xapp-frame's API spells it.
    const EXAMPLE: &str = r#"{
      "ClientEndpoint": { "Host": "service-ricxapp-uav-handover-http.ricxapp", "HTTPPort": 8080, "RMRPort": 4560 },
      "Meid": "gnb_208_092_303030",
      "RANFunctionID": 2,
      "E2SubscriptionDirectives": { "E2TimeoutTimerValue": 2, "E2RetryCount": 2, "RMRRoutingNeeded": true },
      "SubscriptionDetails": [ { "XappEventInstanceId": 12345, "EventTriggers": [8, 3, 231],
        "ActionToBeSetupList": [ { "ActionID": 1, "ActionType": "report", "ActionDefinition": [0, 1, 2, 3, 255],
          "SubsequentAction": { "SubsequentActionType": "continue", "TimeToWait": "zero" } } ] } ]
    }"#;

    #[test]
    fn the_documented_request_reads_and_writes_back_the_same_json() {
        let p: SubscriptionParams = serde_json::from_str(EXAMPLE).expect("reads");
        p.validate().expect("valid");
        assert_eq!(p.details[0].event_triggers.0, [8, 3, 231]);
        assert_eq!(
            p.client_endpoint.rmr_endpoint().as_deref(),
            Some("service-ricxapp-uav-handover-rmr.ricxapp:4560")
        );
        let back: serde_json::Value = serde_json::to_value(&p).expect("writes");
        let want: serde_json::Value = serde_json::from_str(EXAMPLE).expect("json");
        assert_eq!(back, want);
    }

    #[test]
    fn an_octet_over_255_is_refused_naming_it() {
        let bad = EXAMPLE.replace("[8, 3, 231]", "[8, 3, 300]");
        let e = serde_json::from_str::<SubscriptionParams>(&bad).expect_err("300");
        assert!(e.to_string().contains("300 is not an octet"), "{e}");
    }

    #[test]
    fn validation_names_the_field() {
        let mut p: SubscriptionParams = serde_json::from_str(EXAMPLE).expect("reads");
        p.details[0].actions.clear();
        assert!(p.validate().unwrap_err().contains("ActionToBeSetupList"));
        let mut p: SubscriptionParams = serde_json::from_str(EXAMPLE).expect("reads");
        p.directives.as_mut().expect("given").timeout_s = 0;
        assert!(p.validate().unwrap_err().contains("E2TimeoutTimerValue"));
    }

    #[test]
    fn a_created_subscription_has_null_instances_and_a_notification_one() {
        let created: SubscriptionResponse = serde_json::from_str(
            r#"{"SubscriptionId": "2Hw0bzSYQ5G5oI0Z2i6zYaYGkq1", "SubscriptionInstances": null}"#,
        )
        .expect("reads");
        assert_eq!(created.instances, None);
        let n: SubscriptionResponse = serde_json::from_str(
            r#"{"SubscriptionId": "2Hw0bzSYQ5G5oI0Z2i6zYaYGkq1", "SubscriptionInstances": [
              {"E2EventInstanceId": 7, "ErrorCause": " ", "ErrorSource": "E2Node", "XappEventInstanceId": 12345}]}"#,
        )
        .expect("reads");
        let i = &n.instances.expect("one")[0];
        assert!(i.succeeded(), "an error source on success is not a failure");
        assert_eq!(i.e2_event_instance_id, 7);
    }
}
