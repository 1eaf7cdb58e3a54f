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

/// One stream entry as read: its id, then its fields and values in turn.
pub type StreamEntry = (String, Vec<String>);

/// The value of field `name` in a stream entry's fields.
pub fn stream_field<'a>(fields: &'a [String], name: &str) -> Option<&'a String> {
    fields
        .chunks(2)
        .find(|kv| kv.first().is_some_and(|k| k == name))
        .and_then(|kv| kv.get(1))
}

/// Entries read from a stream after a cursor ([`Redis::read_stream`]).
#[derive(Debug, Default)]
pub struct StreamRead {
    /// The entries, oldest first.
    pub entries: Vec<StreamEntry>,
    /// A whole batch: read again from the last.
    pub full: bool,
    /// Entries after the cursor may have been trimmed before they were read (the stream's
    /// first entry is later than the cursor; a cursor `0-0` reads from the start and never
    /// finds a gap).
    pub gap: bool,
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

    /// Up to `count` entries of the stream `key` after entry `since`, and the stream's first
    /// entry to tell whether some were trimmed unread: one round trip.
    pub async fn read_stream(
        &self,
        op: &'static str,
        key: &str,
        since: &str,
        count: usize,
    ) -> Result<StreamRead, ReplicaError> {
        let mut pipe = redis::pipe();
        pipe.cmd("XRANGE")
            .arg(key)
            .arg(format!("({since}"))
            .arg("+")
            .arg("COUNT")
            .arg(count);
        pipe.cmd("XRANGE")
            .arg(key)
            .arg("-")
            .arg("+")
            .arg("COUNT")
            .arg(1);
        let (entries, first): (Vec<StreamEntry>, Vec<StreamEntry>) = self.pipe(op, &pipe).await?;
        let gap = match (
            first.first().and_then(|(id, _)| entry_id(id)),
            entry_id(since),
        ) {
            (Some(first), Some(c)) => c != (0, 0) && first > c,
            _ => false,
        };
        Ok(StreamRead {
            full: entries.len() >= count,
            entries,
            gap,
        })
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
