//! One radio map from every replica's reports. Each replica maps the reports it receives into
//! its own contribution and publishes it under `{namespace},map:<replica>`; the map it decides
//! on is its own contribution plus every other replica's last published one
//! ([`RadioMap::merge`], exact: integer sums). A report one replica maps informs another's
//! decisions once the first has published and the second gathered: within one publish period
//! plus one gather period.

use std::sync::Arc;

use crate::radio::map::RadioMap;

use super::ReplicaError;
use super::redis::{Redis, sdl_key};

/// One replica's side of the map exchange.
#[derive(Debug, Clone)]
pub struct MapExchange {
    redis: Arc<Redis>,
    namespace: String,
    me: String,
    ttl: std::time::Duration,
}

/// What [`MapExchange::gather`] built.
#[derive(Debug)]
pub struct Gathered {
    /// Own contribution plus the others'.
    pub map: RadioMap,
    /// The replicas whose contributions were merged (not counting this one).
    pub merged: Vec<String>,
    /// Contributions left out, each with why (another network, another cell count, not a map).
    pub skipped: Vec<(String, String)>,
}

impl MapExchange {
    /// The exchange of replica `me` in `namespace`. Its contribution expires `ttl` after it
    /// was last published (publish more often than that): a replica gone for good drops out
    /// of the others' maps instead of staying in them under a name nobody uses.
    pub fn new(redis: Arc<Redis>, namespace: &str, me: &str, ttl: std::time::Duration) -> Self {
        MapExchange {
            redis,
            namespace: namespace.to_string(),
            me: me.to_string(),
            ttl,
        }
    }

    /// The Redis it uses.
    pub fn redis(&self) -> &Arc<Redis> {
        &self.redis
    }

    fn key(&self, replica: &str) -> String {
        sdl_key(&self.namespace, &format!("map:{replica}"))
    }

    /// Publishes `own`, this replica's contribution (the versioned JSON of
    /// [`RadioMap::to_json`]).
    pub async fn publish(&self, own: &RadioMap) -> Result<(), ReplicaError> {
        self.redis
            .run(
                "SET map",
                redis::cmd("SET")
                    .arg(self.key(&self.me))
                    .arg(own.to_json())
                    .arg("PX")
                    .arg(self.ttl.as_millis().max(1).to_string()),
            )
            .await
    }

    /// `own` plus every other replica's published contribution of the same network.
    pub async fn gather(&self, own: &RadioMap) -> Result<Gathered, ReplicaError> {
        let prefix = sdl_key(&self.namespace, "map:");
        let mine = self.key(&self.me);
        let mut keys = self.redis.keys("SCAN maps", &format!("{prefix}*")).await?;
        keys.retain(|k| *k != mine);
        let mut map = own.clone();
        let mut merged = Vec::new();
        let mut skipped = Vec::new();
        for key in keys {
            let replica = key.strip_prefix(&prefix).unwrap_or(&key).to_string();
            let text: Option<String> = self
                .redis
                .run("GET map", redis::cmd("GET").arg(&key))
                .await?;
            let Some(text) = text else {
                continue; // deleted since the scan
            };
            match RadioMap::from_json(&text, Some(own.network_hash()))
                .and_then(|other| map.merge(&other))
            {
                Ok(()) => merged.push(replica),
                Err(e) => skipped.push((replica, e.to_string())),
            }
        }
        Ok(Gathered {
            map,
            merged,
            skipped,
        })
    }
}
