//! The deployment artefacts: the O-RAN SC descriptor validates against the onboarder's schema
//! (with our controls schema in place of its placeholder, as the onboarder does), and its
//! `controls` are a configuration the xApp accepts.

use std::path::Path;

fn json(path: &str) -> serde_json::Value {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn onboarder_schema() -> serde_json::Value {
    // Vendored unchanged from shared/vendor/o-ran-sc (O-RAN SC ric-plt-appmgr, Apache-2.0).
    let mut schema = json("deploy/vendor/xapp-descriptor-schema.json");
    schema["properties"]["controls"] = json("deploy/controls-schema.json");
    schema
}

#[test]
fn descriptor_validates_against_the_onboarder_schema() {
    let schema = onboarder_schema();
    let validator = jsonschema::draft7::new(&schema).expect("schema compiles");
    let descriptor = json("xapp-descriptor.json");
    let errors: Vec<String> = validator
        .iter_errors(&descriptor)
        .map(|e| format!("{}: {e}", e.instance_path()))
        .collect();
    assert!(errors.is_empty(), "{errors:#?}");
}

#[test]
fn schema_rejects_a_descriptor_with_a_bad_version_or_control() {
    let schema = onboarder_schema();
    let validator = jsonschema::draft7::new(&schema).expect("schema compiles");
    let mut d = json("xapp-descriptor.json");
    d["version"] = "one".into();
    assert!(!validator.is_valid(&d));
    let mut d = json("xapp-descriptor.json");
    d["controls"]["policy"] = "oracle".into();
    assert!(!validator.is_valid(&d));
}

#[test]
fn descriptor_controls_are_a_valid_xapp_configuration() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("config-file.json");
    std::fs::write(&f, json("xapp-descriptor.json").to_string()).unwrap();
    let c = uav_handover::xapp::XappConfig::load(None, Some(&f)).expect("controls load");
    assert!(c.validate().is_empty(), "{:?}", c.validate());
    assert_eq!(c.grpc_listen, "0.0.0.0:50051");
}

/// The ports the onboarder's `xapp-std/templates/service-rmr.yaml` (ric-plt-appmgr) puts in the
/// rmr Service: the one named `rmrdata`, then every other whose name contains `rmr`.
fn rmr_service_ports(descriptor: &serde_json::Value) -> Vec<(String, u64)> {
    let ports = descriptor["messaging"]["ports"].as_array().unwrap();
    let named = |p: &serde_json::Value| p["name"].as_str().unwrap_or("").to_string();
    let data = ports.iter().filter(|p| named(p) == "rmrdata");
    let others = ports
        .iter()
        .filter(|p| named(p) != "rmrdata" && named(p).contains("rmr"));
    data.chain(others)
        .map(|p| (named(p), p["port"].as_u64().unwrap()))
        .collect()
}

#[test]
fn the_onboarders_rmr_service_renders_with_the_xapps_rmr_ports() {
    let d = json("xapp-descriptor.json");
    // The data port is the xApp's default rmr_listen, and declares what it sends and takes.
    let ports = d["messaging"]["ports"].as_array().unwrap();
    let data = ports.iter().find(|p| p["name"] == "rmrdata").unwrap();
    let default = uav_handover::xapp::XappConfig::default();
    assert!(default.rmr_listen.ends_with(&format!(":{}", data["port"])));
    assert_eq!(data["txMessages"][0], "RIC_CONTROL_REQ");
    assert!(
        data["rxMessages"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m == "RIC_INDICATION")
    );
    let notify = ports.iter().find(|p| p["name"] == "httpnotify").unwrap();
    assert!(
        default
            .oran_sc_notify_listen
            .ends_with(&format!(":{}", notify["port"]))
    );
    // Without an rmr* port the template renders `ports:` empty, which Kubernetes refuses.
    let rmr = rmr_service_ports(&d);
    assert!(!rmr.is_empty(), "the rmr Service would have no ports");
    let c = &d["controls"];
    for (name, port) in &rmr {
        for key in ["grpc_listen", "http_listen"] {
            let listen = c[key].as_str().unwrap();
            assert!(
                !listen.ends_with(&format!(":{port}")),
                "{name} ({port}) collides with {key} {listen}"
            );
        }
    }
    // Each declared port names the xApp's container (the deployment template matches on it).
    let container = d["containers"][0]["name"].as_str().unwrap();
    for p in d["messaging"]["ports"].as_array().unwrap() {
        assert_eq!(p["container"], container, "{p}");
    }
    let mut without = d.clone();
    without["messaging"]["ports"]
        .as_array_mut()
        .unwrap()
        .retain(|p| !p["name"].as_str().unwrap().contains("rmr"));
    assert!(rmr_service_ports(&without).is_empty());
}

#[test]
fn the_controls_schema_offers_exactly_the_policies_the_xapp_runs() {
    let schema = json("deploy/controls-schema.json");
    let offered: Vec<String> = schema["properties"]["policy"]["enum"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    let runs: Vec<String> = uav_handover::policy::PolicyKind::online_names()
        .into_iter()
        .chain([uav_handover::xapp::config::AUTO_POLICY])
        .map(String::from)
        .collect();
    let (mut a, mut b) = (offered.clone(), runs.clone());
    a.sort();
    b.sort();
    assert_eq!(
        a, b,
        "deploy/controls-schema.json policy enum vs PolicyKind::online() and `auto`"
    );
}

#[test]
fn the_controls_schema_names_every_configuration_key() {
    let schema = json("deploy/controls-schema.json");
    let props = schema["properties"].as_object().unwrap();
    let config = serde_json::to_value(uav_handover::xapp::XappConfig::default()).unwrap();
    for key in config.as_object().unwrap().keys() {
        assert!(
            props.contains_key(key),
            "XappConfig key `{key}` is missing from deploy/controls-schema.json"
        );
    }
    for key in props.keys() {
        assert!(
            config.get(key).is_some(),
            "deploy/controls-schema.json offers `{key}`, which XappConfig does not have"
        );
    }
}

#[test]
fn the_dashboard_and_alert_rules_use_only_metrics_the_xapp_exports() {
    let exported: Vec<&str> = uav_handover::wire::metric_names::EXPORTED
        .iter()
        .map(|(_, e, _)| *e)
        .collect();
    for file in [
        "deploy/grafana-dashboard.json",
        "deploy/uav-handover-alerts.yaml",
    ] {
        let text = std::fs::read_to_string(file).unwrap();
        let mut used = 0;
        for (i, _) in text.match_indices("uav_handover_") {
            let name: String = text[i..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            let base = name.strip_suffix("_bucket").unwrap_or(&name);
            assert!(exported.contains(&base), "{file}: `{name}` is not exported");
            used += 1;
        }
        assert!(used > 5, "{file} names only {used} metrics");
    }
}

/// The configuration a manifest's ConfigMap gives (its `config-file.json: |` block, up to the
/// next key or document): valid against the controls schema, loaded and validated as the xApp
/// does.
fn manifest_config(text: &str) -> uav_handover::xapp::XappConfig {
    let c = manifest_controls(text);
    assert!(c.validate().is_empty(), "{:?}", c.validate());
    c
}

/// [`manifest_config`] before the xApp's own validation (a key the pod's environment sets
/// may be missing).
fn manifest_controls(text: &str) -> uav_handover::xapp::XappConfig {
    let block: String = text
        .split("config-file.json: |")
        .nth(1)
        .and_then(|rest| rest.split("\n---").next())
        .and_then(|rest| rest.split("\n  topology.json: |").next())
        .expect("the ConfigMap carries config-file.json")
        .lines()
        .map(str::trim)
        .filter(|l| !l.starts_with('#'))
        .collect();
    let v: serde_json::Value = serde_json::from_str(&block).expect("config-file.json is JSON");
    let validator = jsonschema::draft7::new(&json("deploy/controls-schema.json")).unwrap();
    assert!(validator.is_valid(&v["controls"]), "{}", v["controls"]);
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("config-file.json");
    std::fs::write(&f, block).unwrap();
    uav_handover::xapp::XappConfig::load(None, Some(&f)).expect("controls load")
}

#[test]
fn the_sd_ran_manifest_configures_an_e2t_client_the_xapp_accepts() {
    let text = std::fs::read_to_string("deploy/sd-ran/uav-handover.yaml").unwrap();
    let c = manifest_config(&text);
    assert_eq!(c.e2t_address.as_deref(), Some("onos-e2t:5150"));
    assert_eq!(c.topo_address.as_deref(), Some("onos-topo:5150"));
    assert!(c.e2t_ca_file.is_some() && c.e2t_cert_file.is_some());
}

#[test]
fn the_manifests_secrets_are_readable_by_the_user_the_pod_runs_as() {
    // Kubelet mounts a Secret's files owned by root, in the fsGroup when one is set, with the
    // volume's defaultMode: uid 10001 reads them only through a group-read bit and fsGroup.
    for file in [
        "deploy/uav-handover.yaml",
        "deploy/sd-ran/uav-handover.yaml",
    ] {
        let text = std::fs::read_to_string(file).unwrap();
        let value = |key: &str| -> Vec<String> {
            text.lines()
                .filter_map(|l| l.trim().strip_prefix(key))
                .map(|v| v.trim().to_string())
                .collect()
        };
        let group = value("runAsGroup:");
        assert_eq!(group.len(), 1, "{file}: one pod securityContext");
        assert_eq!(value("fsGroup:"), group, "{file}: fsGroup = runAsGroup");
        let modes: Vec<u32> = text
            .split("defaultMode: ")
            .skip(1)
            .map(|rest| {
                let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
                u32::from_str_radix(&digits, 8).unwrap()
            })
            .collect();
        assert!(!modes.is_empty(), "{file}: its Secrets name their mode");
        for m in modes {
            assert!(
                m & 0o040 != 0,
                "{file}: defaultMode {m:o} has no group read"
            );
            assert!(
                m & 0o007 == 0,
                "{file}: defaultMode {m:o} lets others read a secret"
            );
        }
    }
}

#[test]
fn the_oran_sc_manifest_configures_what_the_platform_derives_and_the_xapp_accepts() {
    let text = std::fs::read_to_string("deploy/oran-sc/uav-handover.yaml").unwrap();
    // A `key: |` block of the ConfigMap, up to the next key or document.
    let block = |key: &str| -> String {
        text.split(&format!("{key}: |"))
            .nth(1)
            .and_then(|rest| rest.split("\n---").next())
            .map(|b| {
                b.lines()
                    .take_while(|l| l.is_empty() || l.starts_with("    "))
                    .map(str::trim)
                    .collect()
            })
            .unwrap_or_else(|| panic!("the ConfigMap carries {key}"))
    };
    let config = block("config-file.json");
    let v: serde_json::Value = serde_json::from_str(&config).expect("config-file.json is JSON");
    let validator = jsonschema::draft7::new(&json("deploy/controls-schema.json")).unwrap();
    assert!(validator.is_valid(&v["controls"]), "{}", v["controls"]);
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("config-file.json");
    std::fs::write(&f, &config).unwrap();
    let c = uav_handover::xapp::XappConfig::load(None, Some(&f)).expect("controls load");
    assert!(c.validate().is_empty(), "{:?}", c.validate());
    assert_eq!(c.ric, uav_handover::xapp::config::Ric::OranSc);
    // Its topology parses.
    let t = dir.path().join("topology.json");
    std::fs::write(&t, block("topology.json")).unwrap();
    uav_handover::e2::topology::Topology::from_file(&t).expect("topology.json is a topology");
    // The subscription manager notifies `ClientEndpoint.Host` at the notification port, and
    // sends indications to that host with `http` replaced by `rmr`, at the RMR port: both
    // Services must exist under those names with those ports.
    let host = c.oran_sc_client_host.clone().unwrap();
    let (http_service, namespace) = host.split_once('.').unwrap();
    assert!(text.contains(&format!("namespace: {namespace}")));
    let rmr_service = http_service.replace("http", "rmr");
    let service = |name: &str| -> String {
        text.split("\n---")
            .find(|d| d.contains("kind: Service") && d.contains(&format!("name: {name}\n")))
            .unwrap_or_else(|| panic!("no Service {name}"))
            .to_string()
    };
    let port = |addr: &str| addr.rsplit(':').next().unwrap().to_string();
    let notify = port(&c.oran_sc_notify_listen);
    assert!(service(http_service).contains(&format!("port: {notify},")));
    assert!(service(&rmr_service).contains(&format!("port: {},", port(&c.rmr_listen))));
    let route = c
        .rmr_route_listen
        .clone()
        .expect("the routing manager's port");
    assert!(service(&rmr_service).contains(&format!("port: {},", port(&route))));
    assert_eq!(
        c.rmr_source.as_deref(),
        Some(format!("{rmr_service}.{namespace}:{}", port(&c.rmr_listen)).as_str())
    );
}

#[test]
fn the_replicas_manifest_runs_three_replicas_over_one_redis_with_a_disruption_budget() {
    let text = std::fs::read_to_string("deploy/sd-ran/uav-handover-replicas.yaml").unwrap();
    let c = manifest_config(&text);
    assert_eq!(
        c.redis_address.as_deref(),
        Some("redis://uav-handover-redis:6379")
    );
    // The Redis it names is the one the manifest ships, on the port its Service opens.
    assert!(text.contains("name: uav-handover-redis") && text.contains("port: 6379"));
    three_replicas_with_a_budget(&text);
    assert!(!text.contains("type: Recreate\n  selector:\n    matchLabels: {app: uav-handover}\n"));
}

/// A replicas manifest's deployment: three replicas, a disruption budget of one, spread by
/// host, each replica's id in Redis its pod's name.
fn three_replicas_with_a_budget(text: &str) {
    let line = |prefix: &str| {
        text.lines()
            .map(str::trim)
            .filter(|l| l.starts_with(prefix))
            .map(str::to_string)
            .collect::<Vec<_>>()
    };
    assert!(line("replicas:").contains(&"replicas: 3".to_string()));
    assert!(
        text.contains("kind: PodDisruptionBudget") && line("minAvailable:") == ["minAvailable: 2"]
    );
    assert!(
        text.contains("podAntiAffinity:") && text.contains("topologyKey: kubernetes.io/hostname")
    );
    assert!(text.contains("fieldPath: metadata.name"));
}

#[test]
fn the_oran_sc_replicas_manifest_gives_each_replica_its_own_endpoint_over_sdls_redis() {
    let text = std::fs::read_to_string("deploy/oran-sc/uav-handover-replicas.yaml").unwrap();
    let mut c = manifest_controls(&text);
    // What the Downward API gives each pod (the manifest's environment).
    assert!(text.contains("fieldPath: status.podIP"));
    assert!(text.contains("{name: UAV_HANDOVER_ORAN_SC_CLIENT_HOST, value: \"$(POD_IP)\"}"));
    assert!(text.contains("{name: UAV_HANDOVER_RMR_SOURCE, value: \"$(POD_IP):4560\"}"));
    c.oran_sc_client_host = Some("10.1.2.3".into());
    c.rmr_source = Some("10.1.2.3:4560".into());
    assert!(c.validate().is_empty(), "{:?}", c.validate());
    assert_eq!(c.ric, uav_handover::xapp::config::Ric::OranSc);
    // The endpoint the subscription manager derives from the pod IP is the replica's RMR port.
    let ep = uav_handover::e2::oransc::submgr::ClientEndpoint {
        host: c.oran_sc_client_host.clone().unwrap(),
        http_port: Some(8090),
        rmr_port: Some(4560),
    };
    assert_eq!(ep.rmr_endpoint().as_deref(), c.rmr_source.as_deref());
    assert!(c.rmr_listen.ends_with(":4560") && c.oran_sc_notify_listen.ends_with(":8090"));
    // O-RAN SC's SDL Redis (the dbaas service), three replicas, a budget, spread by host.
    assert_eq!(
        c.redis_address.as_deref(),
        Some("redis://service-ricplt-dbaas-tcp.ricplt:6379")
    );
    three_replicas_with_a_budget(&text);
    assert!(!text.contains("type: Recreate"));
    // Its topology parses.
    let topo: String = text
        .split("topology.json: |")
        .nth(1)
        .and_then(|rest| rest.split("\n---").next())
        .unwrap()
        .lines()
        .map(str::trim)
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("topology.json");
    std::fs::write(&t, topo).unwrap();
    uav_handover::e2::topology::Topology::from_file(&t).expect("topology.json is a topology");
}
