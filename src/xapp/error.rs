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
    #[error("{0}")]
    E2t(String),
    /// A listener or server failed.
    #[error("{0}")]
    Io(String),
}
