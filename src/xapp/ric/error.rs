//! Why the E2T client cannot start ([`E2tSetupError`], naming the key) and why one
//! subscription ended ([`SubscriptionError`], classified by gRPC code, never by message text).

use crate::e2::sm;
use crate::e2::topology::TopologyError;
use crate::xapp::XappError;

/// Why the E2T client cannot be set up (the key named).
#[derive(Debug, thiserror::Error)]
pub enum E2tSetupError {
    /// An address does not parse.
    #[error("{key}: `{addr}` is not HOST:PORT: {source}")]
    Address {
        /// The configuration key.
        key: &'static str,
        /// Its value.
        addr: String,
        /// Why.
        #[source]
        source: tonic::transport::Error,
    },
    /// A TLS file could not be read.
    #[error("{key}: {}: {source}", path.display())]
    File {
        /// The configuration key.
        key: &'static str,
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The TLS configuration is refused.
    #[error("e2t_ca_file: {0}")]
    Tls(#[source] tonic::transport::Error),
    /// The topology file is not usable.
    #[error(transparent)]
    Topology(#[from] TopologyError),
    /// No source of E2 nodes.
    #[error("e2t_address needs topo_address or topology_file (where the E2 nodes are listed)")]
    NoTopology,
}

/// Why a subscription ended with an error.
#[derive(Debug, thiserror::Error)]
pub enum SubscriptionError {
    /// The node serves no scenario cell.
    #[error("E2 node {0} serves no cell of the scenario; check the xApp's --scenario")]
    NoScenarioCell(String),
    /// The subscription could not be encoded (a bug, or a period out of range).
    #[error("KPM subscription: {0}")]
    Encode(#[source] sm::SmError),
    /// E2T refused the subscription.
    #[error("Subscribe: {0}")]
    Subscribe(#[source] tonic::Status),
    /// Another subscription holds the node.
    #[error("E2 node {node} already subscribed on connection {connection}")]
    AlreadySubscribed {
        /// The node.
        node: String,
        /// The subscription holding it.
        connection: u64,
    },
    /// The worker could not be built (its model batch).
    #[error(transparent)]
    Worker(#[from] XappError),
    /// The stream ended with a status.
    #[error("stream ended: {0}")]
    Stream(#[source] tonic::Status),
    /// An indication does not decode.
    #[error("indication: {0}")]
    Indication(#[source] sm::SmError),
    /// The pacing side channel failed.
    #[error("pacing: {0}")]
    Pacing(#[source] tonic::Status),
}

impl SubscriptionError {
    /// A protocol error of E2T's (an undecodable or oversized message): counted, and the next
    /// subscription waits longer.
    pub fn is_protocol(&self) -> bool {
        match self {
            // tonic's decoder answers an oversized message OUT_OF_RANGE, a malformed frame
            // INTERNAL.
            SubscriptionError::Stream(s) => {
                matches!(s.code(), tonic::Code::OutOfRange | tonic::Code::Internal)
            }
            SubscriptionError::Indication(_) => true,
            _ => false,
        }
    }

    /// An end that is part of normal operation (E2T ending the stream as a node goes, or
    /// the emulator stopping): logged at debug.
    pub fn is_expected(&self) -> bool {
        matches!(self, SubscriptionError::Stream(s) if s.code() == tonic::Code::Unavailable)
    }
}
