//! One Redis connection shared by a replica's tasks: opened on first use and again after a
//! failure, every round trip bounded by a deadline (a partitioned Redis never answers, and a
//! lease holder must learn that in time to stop).

use std::time::Duration;

use redis::aio::MultiplexedConnection;
use redis::{FromRedisValue, Script};

use super::ReplicaError;

/// SDL's Redis key for `key` in `namespace`: `{namespace},key`. The braces are a Redis
/// Cluster hash tag, so one namespace lives in one slot (O-RAN SC's SDL clients, e.g. ricsdl's
/// Redis backend, write keys this way).
pub fn sdl_key(namespace: &str, key: &str) -> String {
    format!("{{{namespace}}},{key}")
}

/// A stream entry id `ms-seq` as a pair, for ordering (`None` if malformed).
pub fn entry_id(id: &str) -> Option<(u64, u64)> {
    let (a, b) = id.split_once('-')?;
    Some((a.parse().ok()?, b.parse().ok()?))
}

/// A reconnecting connection to one Redis.
pub struct Redis {
    client: redis::Client,
    conn: tokio::sync::Mutex<Option<MultiplexedConnection>>,
    deadline: Duration,
}

impl std::fmt::Debug for Redis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Redis")
            .field("deadline", &self.deadline)
            .finish()
    }
}

impl Redis {
    /// A client of the Redis at `url` (`redis://HOST:PORT[/DB]`); nothing is connected yet.
    /// Each connect and round trip must finish within `deadline`.
    pub fn open(url: &str, deadline: Duration) -> Result<Self, ReplicaError> {
        let client = redis::Client::open(url).map_err(|e| ReplicaError::Address {
            url: url.to_string(),
            detail: e.to_string(),
        })?;
        Ok(Redis {
            client,
            conn: tokio::sync::Mutex::new(None),
            deadline,
        })
    }

    /// The deadline of one round trip.
    pub fn deadline(&self) -> Duration {
        self.deadline
    }

    async fn connection(&self, op: &'static str) -> Result<MultiplexedConnection, ReplicaError> {
        let mut held = self.conn.lock().await;
        if let Some(c) = held.as_ref() {
            return Ok(c.clone());
        }
        let c = tokio::time::timeout(
            self.deadline,
            self.client.get_multiplexed_async_connection(),
        )
        .await
        .map_err(|_| ReplicaError::Timeout {
            op,
            ms: self.deadline.as_millis(),
        })?
        .map_err(|e| ReplicaError::Redis {
            op,
            detail: e.to_string(),
        })?;
        *held = Some(c.clone());
        Ok(c)
    }

    /// Forgets the connection: the next round trip connects again.
    async fn reset(&self) {
        *self.conn.lock().await = None;
    }

    async fn finish<T>(
        &self,
        op: &'static str,
        r: Result<redis::RedisResult<T>, tokio::time::error::Elapsed>,
    ) -> Result<T, ReplicaError> {
        match r {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(e)) => {
                if e.is_io_error() || e.is_connection_dropped() || e.is_unrecoverable_error() {
                    self.reset().await;
                }
                Err(ReplicaError::Redis {
                    op,
                    detail: e.to_string(),
                })
            }
            Err(_) => {
                self.reset().await;
                Err(ReplicaError::Timeout {
                    op,
                    ms: self.deadline.as_millis(),
                })
            }
        }
    }

    /// Runs `cmd` (named `op` in errors) within the deadline.
    pub async fn run<T: FromRedisValue>(
        &self,
        op: &'static str,
        cmd: &redis::Cmd,
    ) -> Result<T, ReplicaError> {
        let mut c = self.connection(op).await?;
        let r = tokio::time::timeout(self.deadline, cmd.query_async::<T>(&mut c)).await;
        self.finish(op, r).await
    }

    /// Every key matching `pattern` (`SCAN ... MATCH pattern`, 1000 at a time), sorted, each
    /// once.
    pub async fn keys(&self, op: &'static str, pattern: &str) -> Result<Vec<String>, ReplicaError> {
        let mut keys = Vec::new();
        let mut cursor = 0u64;
        loop {
            let (next, batch): (u64, Vec<String>) = self
                .run(
                    op,
                    redis::cmd("SCAN")
                        .arg(cursor)
                        .arg("MATCH")
                        .arg(pattern)
                        .arg("COUNT")
                        .arg(1000),
                )
                .await?;
            keys.extend(batch);
            cursor = next;
            if cursor == 0 {
                break;
            }
        }
        keys.sort();
        keys.dedup();
        Ok(keys)
    }

    /// Runs `pipe` (named `op` in errors) as one round trip within the deadline.
    pub async fn pipe<T: FromRedisValue>(
        &self,
        op: &'static str,
        pipe: &redis::Pipeline,
    ) -> Result<T, ReplicaError> {
        let mut c = self.connection(op).await?;
        let r = tokio::time::timeout(self.deadline, pipe.query_async::<T>(&mut c)).await;
        self.finish(op, r).await
    }

    /// Runs the Lua `script` on `keys` with `args` within the deadline.
    pub async fn script<T: FromRedisValue>(
        &self,
        op: &'static str,
        script: &Script,
        keys: &[&str],
        args: &[&str],
    ) -> Result<T, ReplicaError> {
        let mut c = self.connection(op).await?;
        let mut inv = script.prepare_invoke();
        for k in keys {
            inv.key(*k);
        }
        for a in args {
            inv.arg(*a);
        }
        let r = tokio::time::timeout(self.deadline, inv.invoke_async::<T>(&mut c)).await;
        self.finish(op, r).await
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stream_ids_order_by_time_then_sequence() {
        assert!(entry_id("5-1") > entry_id("4-9"));
        assert!(entry_id("5-2") > entry_id("5-1"));
        assert_eq!(entry_id("0-0"), Some((0, 0)));
        assert_eq!(entry_id("x"), None);
    }

    #[test]
    fn sdl_keys_carry_the_namespace_as_a_cluster_hash_tag() {
        assert_eq!(sdl_key("uav-handover", "map:log"), "{uav-handover},map:log");
    }
}
