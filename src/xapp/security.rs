//! Who may talk to the xApp: TLS on both listeners (rustls), mutual TLS for gRPC clients, and a
//! bearer token for the A1/REST writes. Off by default (a loopback demo needs none of it); on in
//! `deploy/` (material mounted from a Secret).
//!
//! - `tls_cert_file` + `tls_key_file` (PEM): the xApp's identity on its gRPC and HTTP listeners.
//! - `grpc_client_ca_file` (PEM): gRPC clients must present a certificate this CA signed; a call
//!   without one, or with another CA's, fails its TLS handshake.
//! - `api_token_file`: POST and DELETE need `Authorization: Bearer <token>` (401 otherwise);
//!   health, metrics and the read-only views stay open to the scraper and the probes.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use tokio_rustls::rustls;
use tokio_rustls::rustls::pki_types::pem::PemObject;
use tokio_rustls::rustls::pki_types::{CertificateDer, PrivateKeyDer};

use crate::xapp::config::XappConfig;

/// Why the security material could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum SecurityError {
    /// A file could not be read.
    #[error("{key}: cannot read {}: {source}", path.display())]
    Read {
        /// The configuration key naming it.
        key: &'static str,
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A file is not what the key says it holds.
    #[error("{key}: {}: {detail}", path.display())]
    Invalid {
        /// The configuration key naming it.
        key: &'static str,
        /// The file.
        path: PathBuf,
        /// What is wrong.
        detail: String,
    },
}

/// The loaded material.
#[derive(Clone)]
pub struct Security {
    /// tonic's TLS configuration of the gRPC listener, if TLS is on.
    pub grpc_tls: Option<tonic::transport::ServerTlsConfig>,
    /// The HTTP endpoint's TLS acceptor, if TLS is on.
    pub http_tls: Option<tokio_rustls::TlsAcceptor>,
    /// The bearer token writes need, if one is configured.
    pub api_token: Option<Arc<str>>,
}

impl std::fmt::Debug for Security {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Security")
            .field("tls", &self.http_tls.is_some())
            .field("grpc_mtls", &self.grpc_tls.is_some())
            .field("api_token", &self.api_token.is_some())
            .finish()
    }
}

fn read(key: &'static str, path: &Path) -> Result<Vec<u8>, SecurityError> {
    std::fs::read(path).map_err(|source| SecurityError::Read {
        key,
        path: path.to_path_buf(),
        source,
    })
}

fn invalid(key: &'static str, path: &Path, detail: impl Into<String>) -> SecurityError {
    SecurityError::Invalid {
        key,
        path: path.to_path_buf(),
        detail: detail.into(),
    }
}

impl Security {
    /// Nothing on: plaintext, no token.
    pub fn none() -> Self {
        Security {
            grpc_tls: None,
            http_tls: None,
            api_token: None,
        }
    }

    /// Loads what `config` names; every file is read and checked now, so a bad one stops
    /// start-up naming its key.
    pub fn load(config: &XappConfig) -> Result<Self, SecurityError> {
        let mut s = Security::none();
        if let (Some(cert), Some(key)) = (&config.tls_cert_file, &config.tls_key_file) {
            let cert_pem = read("tls_cert_file", cert)?;
            let key_pem = read("tls_key_file", key)?;
            let certs: Vec<CertificateDer<'static>> = CertificateDer::pem_slice_iter(&cert_pem)
                .collect::<Result<_, _>>()
                .map_err(|e| {
                    invalid("tls_cert_file", cert, format!("not PEM certificates: {e}"))
                })?;
            if certs.is_empty() {
                return Err(invalid("tls_cert_file", cert, "no certificate in the file"));
            }
            let private = PrivateKeyDer::from_pem_slice(&key_pem)
                .map_err(|e| invalid("tls_key_file", key, format!("not a PEM private key: {e}")))?;
            // ring, as tonic's `tls-ring` (rustls marks it deprecated for lacking post-quantum
            // key exchange; aws-lc-rs has it but needs a C and CMake build on every machine).
            #[allow(deprecated)]
            let provider = Arc::new(rustls::crypto::ring::default_provider());
            let http = rustls::ServerConfig::builder_with_provider(provider)
                .with_safe_default_protocol_versions()
                .map_err(|e| invalid("tls_cert_file", cert, e.to_string()))?
                .with_no_client_auth()
                .with_single_cert(certs, private)
                .map_err(|e| {
                    invalid(
                        "tls_key_file",
                        key,
                        format!("does not fit the certificate: {e}"),
                    )
                })?;
            s.http_tls = Some(tokio_rustls::TlsAcceptor::from(Arc::new(http)));
            let identity = tonic::transport::Identity::from_pem(&cert_pem, &key_pem);
            let mut grpc = tonic::transport::ServerTlsConfig::new().identity(identity);
            if let Some(ca) = &config.grpc_client_ca_file {
                let ca_pem = read("grpc_client_ca_file", ca)?;
                CertificateDer::pem_slice_iter(&ca_pem)
                    .next()
                    .ok_or_else(|| {
                        invalid("grpc_client_ca_file", ca, "no certificate in the file")
                    })?
                    .map_err(|e| invalid("grpc_client_ca_file", ca, format!("not PEM: {e}")))?;
                grpc = grpc.client_ca_root(tonic::transport::Certificate::from_pem(ca_pem));
            }
            s.grpc_tls = Some(grpc);
        }
        if let Some(path) = &config.api_token_file {
            let text = String::from_utf8(read("api_token_file", path)?)
                .map_err(|_| invalid("api_token_file", path, "not UTF-8"))?;
            let token = text.trim();
            if token.len() < 16 || token.chars().any(|c| c.is_whitespace() || c.is_control()) {
                return Err(invalid(
                    "api_token_file",
                    path,
                    "the token must be at least 16 printable characters without spaces",
                ));
            }
            s.api_token = Some(token.into());
        }
        Ok(s)
    }
}

/// Whether `presented` equals `expected`, in time independent of where they differ.
pub fn token_matches(presented: &[u8], expected: &[u8]) -> bool {
    if presented.len() != expected.len() {
        return false;
    }
    presented
        .iter()
        .zip(expected)
        .fold(0u8, |acc, (a, b)| acc | (a ^ b))
        == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_compare_exactly() {
        assert!(token_matches(b"0123456789abcdef", b"0123456789abcdef"));
        assert!(!token_matches(b"0123456789abcdeF", b"0123456789abcdef"));
        assert!(!token_matches(b"0123456789abcde", b"0123456789abcdef"));
    }

    #[test]
    fn a_missing_or_bad_file_is_named_by_its_key() {
        let dir = tempfile::tempdir().unwrap();
        let bad = dir.path().join("cert.pem");
        std::fs::write(&bad, "not a certificate").unwrap();
        let c = XappConfig {
            tls_cert_file: Some(bad.clone()),
            tls_key_file: Some(dir.path().join("missing.pem")),
            ..XappConfig::default()
        };
        let e = Security::load(&c).unwrap_err().to_string();
        assert!(e.starts_with("tls_key_file"), "{e}");
        let short = dir.path().join("token");
        std::fs::write(&short, "abc\n").unwrap();
        let c = XappConfig {
            api_token_file: Some(short),
            ..XappConfig::default()
        };
        let e = Security::load(&c).unwrap_err().to_string();
        assert!(e.starts_with("api_token_file"), "{e}");
    }
}
