//! Why the xApp cannot start or stopped.

/// Why the xApp cannot start.
#[derive(Debug, thiserror::Error)]
pub enum XappError {
    /// The configuration is not usable.
    #[error(transparent)]
    Config(#[from] crate::xapp::config::ConfigError),
    /// The model is not usable.
    #[error(transparent)]
    Model(#[from] crate::policy::ddqn::ModelError),
    /// The policy cannot run online.
    #[error(transparent)]
    Policy(#[from] crate::policy::PolicyError),
    /// No model is shipped for this preset and none was given.
    #[error(
        "policy `{policy}` needs a model: none is shipped for preset `{preset}`; pass --model FILE (see `uav-handover train`)"
    )]
    NoModel {
        /// The policy.
        policy: String,
        /// The preset.
        preset: String,
    },
    /// The TLS material or the API token could not be loaded.
    #[error(transparent)]
    Security(#[from] crate::xapp::security::SecurityError),
    /// The durable state could not be opened or read.
    #[error(transparent)]
    State(#[from] crate::xapp::store::StateFileError),
    /// The E2T client cannot be set up (its keys named).
    #[error(transparent)]
    E2t(#[from] crate::xapp::ric::e2t::E2tSetupError),
    /// The Redis of several replicas cannot be used (`redis_address`).
    #[error("redis_address: {0}")]
    Replica(#[from] crate::replica::ReplicaError),
    /// A listener's address could not be read.
    #[error("{which} listener: {source}")]
    Listener {
        /// Which listener (`grpc_listen`, `http_listen`).
        which: &'static str,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The gRPC reflection service could not be built (a bug: the descriptor sets are ours).
    #[error("gRPC reflection: {0}")]
    Reflection(#[from] tonic_reflection::server::Error),
    /// The gRPC listener's TLS configuration was refused.
    #[error("tls_cert_file / tls_key_file: {0}")]
    Tls(#[source] tonic::transport::Error),
    /// The plans in the state file could not be restored within this configuration's limits.
    #[error("state_dir: restoring plans: {0}")]
    RestorePlans(#[source] crate::xapp::state::StoreError),
    /// A server failed while serving.
    #[error("{which}: {source}")]
    Serve {
        /// Which server.
        which: &'static str,
        /// Its error.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A server's task panicked or was cancelled.
    #[error("{which}: task failed: {source}")]
    Task {
        /// Which server.
        which: &'static str,
        /// The join error.
        source: tokio::task::JoinError,
    },
    /// A server stopped although nobody asked it to.
    #[error("{which} stopped before shutdown")]
    Stopped {
        /// Which server.
        which: &'static str,
    },
}
