//! The xApp's durable state under `--state-dir` (config `state_dir`): flight plans, the
//! sessions' serving cells and counters, and the metric counters' values, in one redb file
//! (`uav-handover.redb`). redb: embedded (no server), pure Rust (no C build), ACID with
//! copy-on-write pages, so a `kill -9` between two commits leaves the last commit intact;
//! well kept, and small in the dependency tree.
//!
//! When each part is written:
//! - plans: in the request that stores or deletes them, before it answers (write-through; a
//!   plan answered 204 is on disk, so no plan is lost);
//! - sessions and counters: snapshotted every `state_snapshot_ms` and on shutdown (they change
//!   on every report; a crash loses at most one period of the report counters). Handover
//!   commands and their answers (the pending command, the handover and failure counts, the
//!   sent and acknowledged counters) are also written ahead to the journal
//!   ([`crate::xapp::journal`]), so a `kill -9` loses none of them: the snapshot records the
//!   last journal record it holds, the rest is replayed at start;
//! - the radio map (versioned JSON, `src/radio/map.rs`): every `map_snapshot_ms` when it
//!   changed, and on shutdown.
//!
//! A file that is not a redb database, or whose version or network hash differ from this
//! xApp's, is refused at start naming the file.

use std::path::{Path, PathBuf};

use redb::{Database, ReadableDatabase, ReadableTable, TableDefinition};
use serde::{Deserialize, Serialize};

use crate::wire::plan::PlanRecord;
use crate::xapp::sessions::SessionStats;

/// The state file in the state directory.
pub const STATE_FILE: &str = "uav-handover.redb";
/// Version of what the tables hold; a file of another version is refused.
pub const STATE_VERSION: &str = "uav-handover.state.v1";

const META: TableDefinition<&str, &str> = TableDefinition::new("meta");
const PLANS: TableDefinition<&str, &[u8]> = TableDefinition::new("plans");
const SESSIONS: TableDefinition<&str, &[u8]> = TableDefinition::new("sessions");
const COUNTERS: TableDefinition<&str, u64> = TableDefinition::new("counters");
const MAP: TableDefinition<&str, &[u8]> = TableDefinition::new("radio_map");
/// The [`META`] row of the last journal record the counters hold.
const JOURNAL_SEQ: &str = "journal_seq";
/// The one row of [`MAP`].
const MAP_KEY: &str = "map";

/// Why the state could not be opened, read or written.
#[derive(Debug, thiserror::Error)]
pub enum StateFileError {
    /// The file could not be opened or is not a state file.
    #[error("state_dir: {}: {detail}", path.display())]
    Open {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        detail: String,
    },
    /// A read or write of the state file failed.
    #[error("state_dir: {0}")]
    Io(#[source] Box<dyn std::error::Error + Send + Sync>),
    /// A file of the state directory could not be read or written.
    #[error("state_dir: {}: {source}", path.display())]
    File {
        /// The file (or the directory).
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
}

fn io(e: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> StateFileError {
    StateFileError::Io(e.into())
}

/// A command in flight when the snapshot was taken.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct StoredPending {
    /// Target cell.
    pub target: usize,
    /// RIC request instance id.
    pub instance: u32,
    /// Collection time of the indication it answers, Unix ms.
    pub after_ms: i64,
}

/// One session's durable part.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct StoredSession {
    /// The serving cell as last reported.
    pub serving: Option<usize>,
    /// Its counters.
    pub stats: SessionStats,
    /// The command in flight.
    #[serde(default)]
    pub pending: Option<StoredPending>,
    /// The last journal record applied to it.
    #[serde(default)]
    pub journal_seq: u64,
    /// Commands a report showed done whose acknowledgement had not come.
    #[serde(default)]
    pub seen: Vec<StoredPending>,
}

/// Everything loaded at start.
#[derive(Debug, Default)]
pub struct Loaded {
    /// The held plans.
    pub plans: Vec<PlanRecord>,
    /// The sessions' durable parts, by UE id.
    pub sessions: Vec<(String, StoredSession)>,
    /// Counter values, by metric name.
    pub counters: Vec<(String, u64)>,
    /// The radio map's JSON, when one was saved.
    pub map: Option<String>,
    /// The last journal record the counters hold (0: none).
    pub journal_seq: u64,
}

/// The open state file.
pub struct Store {
    db: Database,
    path: PathBuf,
    created: bool,
}

impl std::fmt::Debug for Store {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Store").field("path", &self.path).finish()
    }
}

impl Store {
    /// Opens (or creates) the state file in `dir` for the network `network_hash`.
    pub fn open(dir: &Path, network_hash: &str) -> Result<Self, StateFileError> {
        let path = dir.join(STATE_FILE);
        let open_err = |detail: String| StateFileError::Open {
            path: path.clone(),
            detail,
        };
        std::fs::create_dir_all(dir).map_err(|e| open_err(format!("cannot create: {e}")))?;
        let db = Database::create(&path).map_err(|e| {
            open_err(format!(
                "not a uav-handover state file ({e}); move it away or pick another --state-dir"
            ))
        })?;
        let mut store = Store {
            db,
            path: path.clone(),
            created: false,
        };
        let (version, hash) = {
            let r = store.db.begin_read().map_err(io)?;
            match r.open_table(META) {
                Ok(t) => (
                    t.get("version").map_err(io)?.map(|v| v.value().to_string()),
                    t.get("network_hash")
                        .map_err(io)?
                        .map(|v| v.value().to_string()),
                ),
                Err(redb::TableError::TableDoesNotExist(_)) => (None, None),
                Err(e) => return Err(io(e)),
            }
        };
        match (version, hash) {
            (None, None) => {
                let w = store.db.begin_write().map_err(io)?;
                {
                    let mut t = w.open_table(META).map_err(io)?;
                    t.insert("version", STATE_VERSION).map_err(io)?;
                    t.insert("network_hash", network_hash).map_err(io)?;
                }
                w.commit().map_err(io)?;
                store.created = true;
            }
            (Some(v), _) if v != STATE_VERSION => {
                return Err(open_err(format!(
                    "state version {v}, this xApp reads {STATE_VERSION}"
                )));
            }
            (_, Some(h)) if h != network_hash => {
                return Err(open_err(format!(
                    "state of network {h}, this xApp's scenario is {network_hash}: another \
                     network's plans and cells do not apply"
                )));
            }
            _ => {}
        }
        Ok(store)
    }

    /// Whether this open created the state (no file, or an empty one, was there).
    pub fn created(&self) -> bool {
        self.created
    }

    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Everything stored.
    pub fn load(&self) -> Result<Loaded, StateFileError> {
        let r = self.db.begin_read().map_err(io)?;
        let mut out = Loaded::default();
        if let Ok(t) = r.open_table(META) {
            if let Some(v) = t.get(JOURNAL_SEQ).map_err(io)? {
                out.journal_seq = v.value().parse().map_err(|_| StateFileError::Open {
                    path: self.path.clone(),
                    detail: format!("{JOURNAL_SEQ} `{}` is not a number", v.value()),
                })?;
            }
        }
        let bad = |what: &str, k: &str, e: serde_json::Error| StateFileError::Open {
            path: self.path.clone(),
            detail: format!("{what} `{k}` does not decode ({e}): the file is damaged"),
        };
        if let Ok(t) = r.open_table(PLANS) {
            for row in t.iter().map_err(io)? {
                let (k, v) = row.map_err(io)?;
                let p: PlanRecord =
                    serde_json::from_slice(v.value()).map_err(|e| bad("plan", k.value(), e))?;
                out.plans.push(p);
            }
        }
        if let Ok(t) = r.open_table(SESSIONS) {
            for row in t.iter().map_err(io)? {
                let (k, v) = row.map_err(io)?;
                let s: StoredSession =
                    serde_json::from_slice(v.value()).map_err(|e| bad("session", k.value(), e))?;
                out.sessions.push((k.value().to_string(), s));
            }
        }
        if let Ok(t) = r.open_table(COUNTERS) {
            for row in t.iter().map_err(io)? {
                let (k, v) = row.map_err(io)?;
                out.counters.push((k.value().to_string(), v.value()));
            }
        }
        if let Ok(t) = r.open_table(MAP) {
            if let Some(v) = t.get(MAP_KEY).map_err(io)? {
                let text =
                    String::from_utf8(v.value().to_vec()).map_err(|_| StateFileError::Open {
                        path: self.path.clone(),
                        detail: "its radio map is not UTF-8 text: the file is damaged".into(),
                    })?;
                out.map = Some(text);
            }
        }
        Ok(out)
    }

    /// Writes `plans` (replacing each UE's) and removes the plans of `removed` UEs, in one
    /// transaction, durable when it returns.
    pub fn put_plans(
        &self,
        plans: &[PlanRecord],
        removed: &[String],
    ) -> Result<(), StateFileError> {
        let w = self.db.begin_write().map_err(io)?;
        {
            let mut t = w.open_table(PLANS).map_err(io)?;
            for p in plans {
                let bytes = serde_json::to_vec(p).map_err(io)?;
                t.insert(p.ue_id.as_str(), bytes.as_slice()).map_err(io)?;
            }
            let mut s = w.open_table(SESSIONS).map_err(io)?;
            for ue in removed {
                t.remove(ue.as_str()).map_err(io)?;
                s.remove(ue.as_str()).map_err(io)?;
            }
        }
        w.commit().map_err(io)
    }

    /// Replaces the stored radio map with `json`.
    pub fn put_map(&self, json: &str) -> Result<(), StateFileError> {
        let w = self.db.begin_write().map_err(io)?;
        {
            let mut t = w.open_table(MAP).map_err(io)?;
            t.insert(MAP_KEY, json.as_bytes()).map_err(io)?;
        }
        w.commit().map_err(io)
    }

    /// Replaces the stored sessions and counters with these; the counters hold the journal's
    /// records up to `journal_seq`.
    pub fn snapshot(
        &self,
        sessions: &[(String, StoredSession)],
        counters: &[(&str, u64)],
        journal_seq: u64,
    ) -> Result<(), StateFileError> {
        let w = self.db.begin_write().map_err(io)?;
        {
            let mut m = w.open_table(META).map_err(io)?;
            m.insert(JOURNAL_SEQ, journal_seq.to_string().as_str())
                .map_err(io)?;
            let mut s = w.open_table(SESSIONS).map_err(io)?;
            s.retain(|_, _| false).map_err(io)?;
            for (ue, st) in sessions {
                let bytes = serde_json::to_vec(st).map_err(io)?;
                s.insert(ue.as_str(), bytes.as_slice()).map_err(io)?;
            }
            let mut c = w.open_table(COUNTERS).map_err(io)?;
            for (name, v) in counters {
                c.insert(*name, *v).map_err(io)?;
            }
        }
        w.commit().map_err(io)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(ue: &str) -> PlanRecord {
        crate::wire::plan::test_plan(ue)
    }

    #[test]
    fn plans_sessions_and_counters_survive_reopening() {
        let dir = tempfile::tempdir().unwrap();
        {
            let s = Store::open(dir.path(), "net-1").unwrap();
            s.put_plans(&[plan("u1"), plan("u2")], &[]).unwrap();
            s.put_plans(&[], &["u2".into()]).unwrap();
            let st = StoredSession {
                serving: Some(3),
                stats: SessionStats {
                    handovers: 4,
                    ..SessionStats::default()
                },
                pending: Some(StoredPending {
                    target: 2,
                    instance: 9,
                    after_ms: 5,
                }),
                journal_seq: 11,
                seen: Vec::new(),
            };
            s.snapshot(&[("u1".into(), st)], &[("acked", 4)], 12)
                .unwrap();
        }
        let s = Store::open(dir.path(), "net-1").unwrap();
        let l = s.load().unwrap();
        assert_eq!(l.plans.len(), 1);
        assert_eq!(l.plans[0].ue_id, "u1");
        assert_eq!(l.plans[0].plan.waypoints, plan("u1").plan.waypoints);
        assert_eq!(l.sessions[0].1.serving, Some(3));
        assert_eq!(l.sessions[0].1.pending.map(|p| p.target), Some(2));
        assert_eq!(l.sessions[0].1.journal_seq, 11);
        assert_eq!(l.counters, vec![("acked".to_string(), 4)]);
        assert_eq!(l.journal_seq, 12);
    }

    #[test]
    fn a_foreign_or_corrupt_file_is_refused_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        Store::open(dir.path(), "net-1").unwrap();
        let e = Store::open(dir.path(), "net-2").unwrap_err().to_string();
        assert!(e.contains("net-1") && e.contains(STATE_FILE), "{e}");
        let other = tempfile::tempdir().unwrap();
        std::fs::write(other.path().join(STATE_FILE), b"garbage, not redb").unwrap();
        let e = Store::open(other.path(), "net-1").unwrap_err().to_string();
        assert!(e.contains(STATE_FILE) && e.starts_with("state_dir"), "{e}");
    }
}
