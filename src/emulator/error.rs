//! Why an emulation failed.

/// Why the emulation failed.
#[derive(Debug, thiserror::Error)]
pub enum EmulatorError {
    /// The xApp's HTTP endpoint failed.
    #[error("xApp HTTP at {addr}: {detail}")]
    Http {
        /// Address.
        addr: String,
        /// What happened.
        detail: String,
    },
    /// Bad options.
    #[error("{0}")]
    Options(String),
    /// The E2T endpoint's TLS configuration was refused.
    #[error("E2T TLS: {0}")]
    Tls(#[source] tonic::transport::Error),
    /// The xApp stopped answering.
    #[error("{0}")]
    Stalled(String),
    /// The offline twin of a UAV could not be flown.
    #[error("offline twin: {0}")]
    Offline(#[from] crate::sim::SimError),
    /// The offline twin's policy could not be built.
    #[error("offline twin: {0}")]
    Policy(#[from] crate::policy::PolicyError),
}
