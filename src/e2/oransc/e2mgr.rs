//! The E2 manager's REST view of the E2 nodes (O-RAN SC ric-plt-e2mgr, `/v1/nodeb/...`; the
//! JSON is its R-NIB protobuf entities through Go's `jsonpb` defaults: lowerCamelCase names,
//! enums as strings, defaults left out, 64-bit integers as strings).
//! `docs/oran-sc/e2-interfaces.md` §4 has the facts and their sources.
//!
//! - `GET /v1/nodeb/states`: a [`NbIdentity`] per node;
//! - `GET /v1/nodeb/{inventoryName}`: its [`NodebInfo`], whose `gnb.ranFunctions` carry the RAN
//!   function definitions as hex (whitespace-separated byte pairs).

use serde::{Deserialize, Serialize};

/// The node list, under the manager's host.
pub const STATES_PATH: &str = "/v1/nodeb/states";
/// One node's record: this, then `/{inventoryName}`.
pub const NODEB_PATH: &str = "/v1/nodeb";
/// The manager's service in an O-RAN SC deployment.
pub const DEFAULT_E2MGR: &str = "service-ricplt-e2mgr-http.ricplt:3800";

/// One node in the list.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct NbIdentity {
    /// The node's name: the MEID of its RMR messages and the subscription's `Meid`.
    pub inventory_name: String,
    /// Its global id.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub global_nb_id: Option<GlobalNbId>,
    /// `CONNECTED`, `DISCONNECTED`, ... (left out when unknown).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub connection_status: Option<String>,
}

impl NbIdentity {
    /// The node is connected (the only state the subscription manager accepts).
    pub fn connected(&self) -> bool {
        self.connection_status.as_deref() == Some("CONNECTED")
    }
}

/// A node's global id as the manager prints it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct GlobalNbId {
    /// PLMN octets in hex.
    #[serde(default)]
    pub plmn_id: String,
    /// The node id bits as `0`/`1` characters.
    #[serde(default)]
    pub nb_id: String,
}

/// One node's record (the fields the xApp reads).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct NodebInfo {
    /// The inventory name.
    pub ran_name: String,
    /// Connection state.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub connection_status: Option<String>,
    /// Its global id.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub global_nb_id: Option<GlobalNbId>,
    /// `GNB`, `ENB`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub node_type: Option<String>,
    /// A gNB's part.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnb: Option<Gnb>,
}

/// A gNB's record.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase")]
pub struct Gnb {
    /// The RAN functions it declared at E2 setup.
    #[serde(default)]
    pub ran_functions: Vec<RanFunction>,
}

/// One RAN function.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct RanFunction {
    /// Its id (the subscription's `RANFunctionID`; left out when 0).
    #[serde(default)]
    pub ran_function_id: u16,
    /// The APER RAN function definition in hex, byte pairs separated by whitespace.
    #[serde(default)]
    pub ran_function_definition: String,
    /// Its revision.
    #[serde(default)]
    pub ran_function_revision: u16,
    /// The service model's OID (E2SM-KPM `1.3.6.1.4.1.53148.1.2.2.2`).
    #[serde(default)]
    pub ran_function_oid: String,
}

impl RanFunction {
    /// The definition's octets (whitespace stripped, hex decoded).
    pub fn definition(&self) -> Result<Vec<u8>, String> {
        let hex: Vec<u8> = self
            .ran_function_definition
            .bytes()
            .filter(|b| !b.is_ascii_whitespace())
            .collect();
        if hex.len() % 2 != 0 {
            return Err(format!(
                "RAN function {}: ranFunctionDefinition has an odd number of hex digits",
                self.ran_function_id
            ));
        }
        hex.chunks(2)
            .map(|p| {
                std::str::from_utf8(p)
                    .ok()
                    .and_then(|s| u8::from_str_radix(s, 16).ok())
                    .ok_or_else(|| {
                        format!(
                            "RAN function {}: ranFunctionDefinition is not hex",
                            self.ran_function_id
                        )
                    })
            })
            .collect()
    }

    /// The definition of `octets` as the manager prints it (upper-case pairs, 16 a line).
    pub fn hex_of(octets: &[u8]) -> String {
        let mut s = String::from("\n");
        for line in octets.chunks(16) {
            s.push_str("    ");
            let pairs: Vec<String> = line.iter().map(|b| format!("{b:02X}")).collect();
            s.push_str(&pairs.join(" "));
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_node_list_reads_with_defaults_left_out() {
        let v: Vec<NbIdentity> = serde_json::from_str(
            r#"[{"inventoryName": "gnb_208_092_303030",
                 "globalNbId": {"plmnId": "02F829", "nbId": "0000000000000000000000000001"},
                 "connectionStatus": "CONNECTED", "healthCheckTimestampSent": "1690000000000"},
                {"inventoryName": "gnb_2"}]"#,
        )
        .expect("reads");
        assert!(v[0].connected());
        assert!(
            !v[1].connected(),
            "an unknown state is left out and is not connected"
        );
    }

    #[test]
    fn a_ran_function_definition_round_trips_through_the_managers_hex() {
        let octets: Vec<u8> = (0..40).map(|i| (i * 7) as u8).collect();
        let f = RanFunction {
            ran_function_id: 2,
            ran_function_definition: RanFunction::hex_of(&octets),
            ran_function_revision: 1,
            ran_function_oid: "1.3.6.1.4.1.53148.1.2.2.2".into(),
        };
        assert!(
            f.ran_function_definition
                .starts_with("\n    00 07 0E 15 1C")
        );
        assert!(f.ran_function_definition.contains("\n    70 77 7E"));
        assert_eq!(f.definition().expect("hex"), octets);
        let bad = RanFunction {
            ran_function_definition: "0G".into(),
            ..f
        };
        assert!(bad.definition().unwrap_err().contains("not hex"));
    }
}
