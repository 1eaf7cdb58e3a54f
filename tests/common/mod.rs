//! What the loopback integration tests share: an xApp on ephemeral ports, its metrics, and a
//! small HTTP client. Each test crate uses part of it.
#![allow(dead_code)]

pub mod fake_e2t;
pub mod redis_server;

use std::sync::Arc;

use tokio_util::sync::CancellationToken;
use uav_handover::emulator::{EmulatorOptions, Faults, NodeLayout, Speed};
use uav_handover::policy::ddqn::QModel;
use uav_handover::scenario::Scenario;
use uav_handover::wire::plan::PlanFrame;
use uav_handover::wire::prometheus::sample;
use uav_handover::xapp::{self, Listeners, Shared, XappConfig};

/// Resident set size of this process, bytes (Linux `/proc/self/statm`, pages of 4 KiB); `None`
/// where there is no `/proc`.
pub fn rss_bytes() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}

/// An xApp serving on loopback.
pub struct Running {
    /// Its state.
    pub shared: Arc<Shared>,
    /// gRPC (health, reflection) address.
    pub grpc: String,
    /// HTTP address.
    pub http: String,
    cancel: CancellationToken,
    task: tokio::task::JoinHandle<Result<(), xapp::XappError>>,
}

/// Starts an xApp with `config` (and `model` for a learned policy) on ephemeral loopback ports.
pub async fn start(config: XappConfig, model: Option<QModel>) -> Running {
    let http = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    start_on(config, model, http).await
}

/// [`start`], its HTTP endpoint on `http` (to start an xApp again where the emulator's UTM
/// and metrics reader expect it).
pub async fn start_on(
    config: XappConfig,
    model: Option<QModel>,
    http: tokio::net::TcpListener,
) -> Running {
    start_in(Scenario::default_scenario(), config, model, http).await
}

/// [`start_on`] for the network of `scenario`.
pub async fn start_in(
    scenario: Scenario,
    config: XappConfig,
    model: Option<QModel>,
    http: tokio::net::TcpListener,
) -> Running {
    let shared = Shared::new(config, scenario, model).unwrap();
    let grpc = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let (grpca, httpa) = (
        grpc.local_addr().unwrap().to_string(),
        http.local_addr().unwrap().to_string(),
    );
    let cancel = CancellationToken::new();
    let task = tokio::spawn(xapp::run(
        shared.clone(),
        Listeners { grpc, http },
        cancel.clone(),
    ));
    Running {
        shared,
        grpc: grpca,
        http: httpa,
        cancel,
        task,
    }
}

/// A paced, deterministic fleet against the xApp whose HTTP endpoint is `http`: one UAV per
/// path of `paths`, realisation 0, flights stopped after `max_steps`, no faults. UEs are named
/// by AMF UE NGAP IDs (decimal), as E2T reports them.
pub fn fleet(http: &str, paths: Vec<usize>, max_steps: usize) -> EmulatorOptions {
    let s = Scenario::default_scenario();
    EmulatorOptions {
        xapp_http: http.into(),
        uavs: paths.len(),
        paths,
        speed: Speed::Max,
        layout: NodeLayout::PerCell,
        ho_delay_steps: 0,
        max_steps: Some(max_steps),
        episode: 0,
        world_seed: s.seeds.world_seed,
        seed: s.seeds.seed,
        plan_frame: PlanFrame::Wgs84,
        faults: Faults::default(),
        flight_seed: 0,
        ues_per_indication: 0,
    }
}

/// An xApp that is a client of an emulator E2T bound here (SD-RAN's path: it lists the
/// topology there and subscribes per node), and that E2T, to fly with [`fly_over_e2t`].
pub async fn start_over_e2t(
    mut config: XappConfig,
    model: Option<QModel>,
) -> (Running, uav_handover::emulator::e2t::E2tEndpoint) {
    // Not port 0: a test may fly a second emulator on the same address once the first is gone.
    let ep = uav_handover::emulator::e2t::E2tEndpoint::bind(&free_addr())
        .await
        .unwrap();
    let addr = ep.local_addr().unwrap().to_string();
    config.e2t_address = Some(addr.clone());
    config.topo_address = Some(addr);
    (start(config, model).await, ep)
}

/// [`fleet`] against `x`.
pub fn e2t_fleet(x: &Running, paths: Vec<usize>, max_steps: usize) -> EmulatorOptions {
    fleet(&x.http, paths, max_steps)
}

/// Flies `o` with the emulator serving E2T on `ep` (the default scenario, no progress
/// output).
pub async fn fly_over_e2t(
    o: EmulatorOptions,
    ep: uav_handover::emulator::e2t::E2tEndpoint,
) -> uav_handover::emulator::EmulatorReport {
    uav_handover::emulator::run(
        &Scenario::default_scenario(),
        o,
        ep,
        CancellationToken::new(),
        &|_, _| {},
    )
    .await
    .unwrap()
}

/// The configuration running `policy` with every other key at its default.
pub fn policy(policy: &str) -> XappConfig {
    XappConfig {
        policy: policy.into(),
        ..XappConfig::default()
    }
}

impl Running {
    /// Stops it and checks it stopped cleanly.
    pub async fn stop(self) {
        self.cancel.cancel();
        self.task.await.unwrap().unwrap();
    }

    /// One metric sample (0 when absent).
    pub fn metric(&self, name: &str) -> f64 {
        sample(&xapp::metrics::render(&self.shared.registry), name).unwrap_or(0.0)
    }
}

/// One HTTP request with a JSON content type; the status and the JSON body (null if none).
pub async fn request(
    http: &str,
    method: hyper::Method,
    path: &str,
    body: Vec<u8>,
) -> (u16, serde_json::Value) {
    try_request(http, method, path, body)
        .await
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// [`request`], with a refused or closed connection as an error instead of a panic.
pub async fn try_request(
    http: &str,
    method: hyper::Method,
    path: &str,
    body: Vec<u8>,
) -> Result<(u16, serde_json::Value), String> {
    use http_body_util::{BodyExt, Full};
    let client = hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
        .build_http::<Full<hyper::body::Bytes>>();
    let req = hyper::Request::builder()
        .method(method)
        .uri(format!("http://{http}{path}"))
        .header("content-type", "application/json")
        .body(Full::new(body.into()))
        .unwrap();
    let resp = client.request(req).await.map_err(|e| e.to_string())?;
    let code = resp.status().as_u16();
    let bytes = resp
        .into_body()
        .collect()
        .await
        .map_err(|e| e.to_string())?
        .to_bytes();
    Ok((
        code,
        serde_json::from_slice(&bytes).unwrap_or(serde_json::Value::Null),
    ))
}

/// A loopback address with a port free now, for a child process (or a later bind) to listen on.
///
/// The port is let go before it is used, so it must not be one the kernel hands out meanwhile:
/// a port from `bind(":0")` or a `connect()` elsewhere in the tests could take it (CI once
/// failed with "Address already in use" on a port picked that way and bound again after a
/// restart). So it is picked outside the ephemeral range (`ip_local_port_range`), whose ports
/// alone the kernel hands out, each call in this process a different one, and checked free by
/// binding it.
pub fn free_addr() -> String {
    use std::sync::atomic::{AtomicU32, Ordering};
    static NEXT: AtomicU32 = AtomicU32::new(0);
    // The ephemeral range (Linux default 32768-60999); the ports used lie below it, from
    // 10000 and below 30000 (Kubernetes' NodePorts start at 30000), or above it.
    let (low, high) = std::fs::read_to_string("/proc/sys/net/ipv4/ip_local_port_range")
        .ok()
        .and_then(|r| {
            let mut it = r.split_whitespace().map(|v| v.parse::<u32>().ok());
            Some((it.next()??, it.next()??))
        })
        .unwrap_or((32768, 60999));
    let (base, span) = if low.min(30000) >= 12000 {
        (10000, low.min(30000) - 10000)
    } else if high < 63000 {
        (high + 1, 65535 - high)
    } else {
        panic!(
            "the ephemeral port range {low}-{high} leaves no room for ports the tests let go \
             and bind again: narrow net.ipv4.ip_local_port_range"
        )
    };
    // Another test binary running beside this one starts elsewhere in the span.
    let start = std::process::id().wrapping_mul(7919) % span;
    for _ in 0..span {
        let port = base + (start + NEXT.fetch_add(1, Ordering::Relaxed)) % span;
        let addr = format!("127.0.0.1:{port}");
        if std::net::TcpListener::bind(&addr).is_ok() {
            return addr;
        }
    }
    panic!("no free loopback port in {base}..{}", base + span)
}

/// A chaos run lost nothing: handovers happened, counters = ground truth, and each of the 10
/// UAVs' episodes is the offline evaluator's despite the drops.
pub fn assert_lost_nothing(
    r: &uav_handover::emulator::EmulatorReport,
    offline: &[uav_handover::sim::kpis::Kpis],
) {
    assert!(
        r.handovers_applied > 50,
        "greedy hands over: {}",
        r.handovers_applied
    );
    assert!(
        r.ground_truth_match,
        "acknowledged {} applied {}",
        r.xapp_acknowledged, r.handovers_applied
    );
    assert_eq!(
        uav_handover::emulator::report::agreeing(&r.uavs, offline),
        10,
        "every UAV's episode equals the offline evaluator's despite 99 drops"
    );
}

/// Each E2 node's served cells and neighbour cells (`emulator::node_cells`).
pub type NodeCells = Vec<(Vec<usize>, Vec<usize>)>;

/// The default scenario's E2 nodes (one per cell) and the O-RAN SC topology file naming them,
/// written into `dir` as `topology.json`: the layout and the file.
pub fn oran_sc_topology(dir: &std::path::Path) -> (NodeCells, std::path::PathBuf) {
    let s = Scenario::default_scenario();
    let layout = uav_handover::emulator::node_cells(NodeLayout::PerCell, s.cells.len());
    let topo =
        uav_handover::emulator::oransc::topology(&layout, &uav_handover::e2::CellTable::new(&s));
    let path = dir.join("topology.json");
    std::fs::write(&path, serde_json::to_vec(&topo).unwrap()).unwrap();
    (layout, path)
}

/// Ends the test binary if the test holding it has not finished within its bound: a test that
/// waits on other processes (a Redis, several `serve`s) fails loudly in bounded time instead
/// of holding CI until its machine is taken away.
pub struct Watchdog {
    done: std::sync::Arc<std::sync::atomic::AtomicBool>,
}

impl Watchdog {
    /// Arms a watchdog of `within` for the test `name`.
    pub fn arm(name: &'static str, within: std::time::Duration) -> Watchdog {
        let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let seen = done.clone();
        std::thread::spawn(move || {
            let t = std::time::Instant::now();
            while t.elapsed() < within {
                if seen.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
            eprintln!("test {name} not done within {within:?}: ending the test binary");
            std::process::exit(101);
        });
        Watchdog { done }
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        self.done.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}
