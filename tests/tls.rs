//! Authenticated peers: TLS on both listeners, mutual TLS for the gRPC listener's clients, a
//! bearer token for writes. Certificates are made per test run with rcgen (a CA, the xApp's
//! server certificate, a client certificate, and a stranger's from another CA). Mutual TLS
//! toward E2T, where the xApp is the client, is tested in `tests/e2t.rs`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use rcgen::{BasicConstraints, CertificateParams, CertifiedIssuer, IsCa, KeyPair};
use tokio_rustls::rustls;
use uav_handover::xapp::XappConfig;

/// A CA, and PEM files of leaf certificates it signs.
struct Pki {
    dir: tempfile::TempDir,
    ca: CertifiedIssuer<'static, KeyPair>,
}

impl Pki {
    fn new() -> Self {
        let mut p = CertificateParams::new(Vec::<String>::new()).unwrap();
        p.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
        Pki {
            dir: tempfile::tempdir().unwrap(),
            ca: CertifiedIssuer::self_signed(p, KeyPair::generate().unwrap()).unwrap(),
        }
    }

    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    /// The CA certificate's file.
    fn ca_file(&self) -> PathBuf {
        self.write("ca.pem", &self.ca.pem())
    }

    /// A leaf for `name` (DNS name), its certificate and key files.
    fn leaf(&self, name: &str) -> (PathBuf, PathBuf, String, String) {
        let key = KeyPair::generate().unwrap();
        let cert = CertificateParams::new(vec![name.to_string()])
            .unwrap()
            .signed_by(&key, &self.ca)
            .unwrap();
        let (c, k) = (cert.pem(), key.serialize_pem());
        (
            self.write(&format!("{name}.crt"), &c),
            self.write(&format!("{name}.key"), &k),
            c,
            k,
        )
    }
}

use crate::common;

/// An xApp with `config`, once its servers are up.
async fn start(config: XappConfig) -> common::Running {
    let x = common::start(config, None).await;
    tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    x
}

/// One gRPC health check on the xApp's gRPC listener over TLS (trusting `ca_pem`, presenting
/// `identity` if any): the serving status, or the error.
async fn health_over_tls(
    addr: &str,
    ca_pem: &str,
    identity: Option<(&str, &str)>,
) -> Result<i32, String> {
    let mut tls = tonic::transport::ClientTlsConfig::new()
        .ca_certificate(tonic::transport::Certificate::from_pem(ca_pem))
        .domain_name("localhost");
    if let Some((c, k)) = identity {
        tls = tls.identity(tonic::transport::Identity::from_pem(c, k));
    }
    let channel = tonic::transport::Endpoint::from_shared(format!("https://{addr}"))
        .map_err(|e| e.to_string())?
        .tls_config(tls)
        .map_err(|e| e.to_string())?
        .connect()
        .await
        .map_err(|e| format!("connect: {e:?}"))?;
    let mut health = tonic_health::pb::health_client::HealthClient::new(channel);
    health
        .check(tonic_health::pb::HealthCheckRequest::default())
        .await
        .map(|r| r.into_inner().status)
        .map_err(|e| format!("check: {e:?}"))
}

fn tls_config(pki: &Pki, mtls: bool) -> (XappConfig, String) {
    let (cert, key, _, _) = pki.leaf("localhost");
    let config = XappConfig {
        policy: "a3".into(),
        tls_cert_file: Some(cert),
        tls_key_file: Some(key),
        grpc_client_ca_file: mtls.then(|| pki.ca_file()),
        ..XappConfig::default()
    };
    (config, pki.ca.pem())
}

const SERVING: i32 = tonic_health::pb::health_check_response::ServingStatus::Serving as i32;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_grpc_client_with_a_certificate_from_the_ca_gets_its_health_answered() {
    let pki = Pki::new();
    let (config, ca) = tls_config(&pki, true);
    let x = start(config).await;
    let (_, _, c, k) = pki.leaf("probe.ric");
    assert_eq!(
        health_over_tls(&x.grpc, &ca, Some((&c, &k))).await,
        Ok(SERVING)
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_grpc_client_without_a_client_certificate_is_refused() {
    let pki = Pki::new();
    let (config, ca) = tls_config(&pki, true);
    let x = start(config).await;
    let r = health_over_tls(&x.grpc, &ca, None).await;
    assert!(r.is_err(), "{r:?}");
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_grpc_client_with_another_cas_certificate_is_refused() {
    let pki = Pki::new();
    let (config, ca) = tls_config(&pki, true);
    let x = start(config).await;
    let stranger = Pki::new();
    let (_, _, c, k) = stranger.leaf("probe.ric");
    let r = health_over_tls(&x.grpc, &ca, Some((&c, &k))).await;
    assert!(r.is_err(), "{r:?}");
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn plaintext_grpc_is_refused_when_tls_is_on() {
    let pki = Pki::new();
    let (config, ca) = tls_config(&pki, false);
    let x = start(config).await;
    // Positive control: over TLS (no client certificate needed without mTLS) it answers.
    assert_eq!(health_over_tls(&x.grpc, &ca, None).await, Ok(SERVING));
    let plain = async {
        let channel = tonic::transport::Endpoint::from_shared(format!("http://{}", x.grpc))
            .map_err(|e| e.to_string())?
            .connect()
            .await
            .map_err(|e| e.to_string())?;
        tonic_health::pb::health_client::HealthClient::new(channel)
            .check(tonic_health::pb::HealthCheckRequest::default())
            .await
            .map_err(|e| e.to_string())
    };
    let r = tokio::time::timeout(std::time::Duration::from_secs(10), plain).await;
    assert!(!matches!(r, Ok(Ok(_))), "plaintext health answered: {r:?}");
    x.stop().await;
}

/// One HTTP/1.1 request over TLS trusting `ca`; the status line.
async fn https_get(addr: &str, ca: &Path, path: &str) -> std::io::Result<String> {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let mut roots = rustls::RootCertStore::empty();
    let pem = std::fs::read(ca)?;
    use rustls::pki_types::pem::PemObject;
    for c in rustls::pki_types::CertificateDer::pem_slice_iter(&pem) {
        roots.add(c.unwrap()).unwrap();
    }
    #[allow(deprecated)]
    let provider = Arc::new(rustls::crypto::ring::default_provider());
    let config = rustls::ClientConfig::builder_with_provider(provider)
        .with_safe_default_protocol_versions()
        .unwrap()
        .with_root_certificates(roots)
        .with_no_client_auth();
    let connector = tokio_rustls::TlsConnector::from(Arc::new(config));
    let tcp = tokio::net::TcpStream::connect(addr).await?;
    let name = rustls::pki_types::ServerName::try_from("localhost").unwrap();
    let mut tls = connector.connect(name, tcp).await?;
    tls.write_all(
        format!("GET {path} HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n").as_bytes(),
    )
    .await?;
    let mut out = String::new();
    tls.read_to_string(&mut out).await?;
    Ok(out.lines().next().unwrap_or("").to_string())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn http_is_served_over_tls_and_plain_http_gets_no_answer() {
    let pki = Pki::new();
    let (config, _) = tls_config(&pki, false);
    let x = start(config).await;
    let status = https_get(&x.http, &pki.ca_file(), "/ric/v1/health/alive")
        .await
        .unwrap();
    assert!(status.contains("200"), "{status}");
    // Plain HTTP: the TLS acceptor does not answer it with an HTTP response.
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let mut tcp = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    tcp.write_all(b"GET /ric/v1/health/alive HTTP/1.1\r\nHost: x\r\n\r\n")
        .await
        .unwrap();
    let mut buf = Vec::new();
    let _ = tokio::time::timeout(
        std::time::Duration::from_secs(15),
        tcp.read_to_end(&mut buf),
    )
    .await;
    assert!(!String::from_utf8_lossy(&buf).contains("200 OK"));
    x.stop().await;
}

async fn write(http: &str, token: Option<&str>) -> u16 {
    use http_body_util::Full;
    let client = hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
        .build_http::<Full<hyper::body::Bytes>>();
    let mut req = hyper::Request::post(format!("http://{http}/a1-ei/v1/ei-jobs/j/results"))
        .header("content-type", "application/json");
    if let Some(t) = token {
        req = req.header("authorization", format!("Bearer {t}"));
    }
    let body = r#"{"ue_id": "u1", "waypoints": [
        {"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"},
        {"x": 200, "y": 100, "z": 40, "time": "2026-12-13T21:00:10Z"}]}"#;
    let resp = client
        .request(
            req.body(Full::new(body.as_bytes().to_vec().into()))
                .unwrap(),
        )
        .await
        .unwrap();
    resp.status().as_u16()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_write_without_the_token_is_refused_and_reads_stay_open() {
    let dir = tempfile::tempdir().unwrap();
    let token = "s3cret-token-0123456789";
    let f = dir.path().join("token");
    std::fs::write(&f, format!("{token}\n")).unwrap();
    let x = start(XappConfig {
        policy: "a3".into(),
        api_token_file: Some(f),
        ..XappConfig::default()
    })
    .await;
    assert_eq!(write(&x.http, None).await, 401);
    assert_eq!(write(&x.http, Some("s3cret-token-0123456780")).await, 401);
    assert_eq!(write(&x.http, Some(token)).await, 204);
    use http_body_util::Full;
    let client = hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
        .build_http::<Full<hyper::body::Bytes>>();
    let r = client
        .get(
            format!("http://{}/ric/v1/health/ready", x.http)
                .parse()
                .unwrap(),
        )
        .await
        .unwrap();
    assert_eq!(r.status(), 200, "probes need no token");
    x.stop().await;
}
