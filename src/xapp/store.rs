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
/// redb's page cache, bytes (its own default is 1 GiB, the whole pod: with 100,000 sessions
/// it took ~250 MB more resident). 32 MiB: the sessions' and plans' hot pages; counted in
/// the memory budget.
pub const CACHE_BYTES: usize = 32 << 20;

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

/// Why `path` (the state file in `dir`) cannot be the state file: a link (its target could be
/// anywhere, and a dangling one would be created empty), or a directory or file the xApp
/// cannot write.
fn check_file(path: &Path, dir: &Path) -> Result<(), String> {
    use std::io::ErrorKind;
    let unwritable = |e: std::io::Error| {
        format!(
            "cannot be written ({e}): state_dir must be a writable volume owned by the xApp's \
             user (uid 10001 in the image; the pod's fsGroup), not a read-only mount"
        )
    };
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => Err(
            "is a symbolic link: the state file must be a regular file in state_dir; remove the \
             link"
                .into(),
        ),
        Ok(m) if !m.is_file() => Err("is not a regular file; remove it".into()),
        Ok(_) => std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(path)
            .map(drop)
            .map_err(unwritable),
        Err(e) if e.kind() == ErrorKind::NotFound => {
            let probe = dir.join(".uav-handover-write-test");
            let made = std::fs::OpenOptions::new()
                .write(true)
                .create(true)
                .truncate(true)
                .open(&probe);
            let _ = std::fs::remove_file(&probe);
            made.map(drop).map_err(unwritable)
        }
        Err(e) => Err(format!("cannot be read: {e}")),
    }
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

/// How the state file's writes are going, as the metrics show it.
#[derive(Debug, Clone, Default)]
pub struct WriteHealth {
    /// Failed writes (`state_write_errors_total`).
    pub errors: prometheus_client::metrics::counter::Counter,
    /// 1 while the last write succeeded (`state_durable`).
    pub durable: prometheus_client::metrics::gauge::Gauge,
}

impl WriteHealth {
    /// A write failed.
    pub(crate) fn failed(&self) {
        self.errors.inc();
        self.durable.set(0);
    }

    /// A write succeeded.
    pub(crate) fn ok(&self) {
        self.durable.set(1);
    }
}

/// Opens the database (the file, or in tests a backend that fails on demand).
type Opener = Box<dyn Fn() -> Result<Database, redb::DatabaseError> + Send + Sync>;

/// The open state file.
pub struct Store {
    /// `None` while it is closed to be opened again after a failed write.
    db: std::sync::RwLock<Option<Database>>,
    path: PathBuf,
    created: bool,
    opener: Opener,
    /// Set by a failed write: redb refuses every write after an I/O error until the file is
    /// opened again, so the next write first does that.
    broken: std::sync::atomic::AtomicBool,
    /// The write metrics.
    pub(crate) health: WriteHealth,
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
        check_file(&path, dir).map_err(open_err)?;
        let file = path.clone();
        let opener: Opener = Box::new(move || {
            Database::builder()
                .set_cache_size(CACHE_BYTES)
                .create(&file)
        });
        Self::open_with(path, network_hash, opener)
    }

    /// [`Store::open`] through `opener` (a test's failing backend).
    fn open_with(
        path: PathBuf,
        network_hash: &str,
        opener: Opener,
    ) -> Result<Self, StateFileError> {
        let open_err = |detail: String| StateFileError::Open {
            path: path.clone(),
            detail,
        };
        let db = opener().map_err(|e| {
            open_err(format!(
                "not a uav-handover state file ({e}); move it away or pick another --state-dir"
            ))
        })?;
        let mut store = Store {
            db: std::sync::RwLock::new(Some(db)),
            path: path.clone(),
            created: false,
            opener,
            broken: Default::default(),
            health: WriteHealth::default(),
        };
        let (version, hash) = {
            let g = store.read_db();
            let Some(db) = g.as_ref() else {
                return Err(open_err("closed".into()));
            };
            let r = db.begin_read().map_err(io)?;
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
                store.write(|db| {
                    let w = db.begin_write().map_err(io)?;
                    {
                        let mut t = w.open_table(META).map_err(io)?;
                        t.insert("version", STATE_VERSION).map_err(io)?;
                        t.insert("network_hash", network_hash).map_err(io)?;
                    }
                    w.commit().map_err(io)
                })?;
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
        // Pages freed by earlier snapshots given back: the file is as small as what it holds
        // each time the xApp starts.
        if !store.created {
            let mut g = store.db.write().unwrap_or_else(|p| p.into_inner());
            if let Some(db) = g.as_mut() {
                if let Err(e) = db.compact() {
                    tracing::warn!(file = %path.display(), "state file not compacted: {e}");
                }
            }
        }
        Ok(store)
    }

    fn read_db(&self) -> std::sync::RwLockReadGuard<'_, Option<Database>> {
        self.db.read().unwrap_or_else(|p| p.into_inner())
    }

    /// Runs the write `f`: on the file opened again first when an earlier write failed;
    /// counted in the write metrics either way.
    fn write(
        &self,
        f: impl FnOnce(&Database) -> Result<(), StateFileError>,
    ) -> Result<(), StateFileError> {
        use std::sync::atomic::Ordering;
        if self.broken.load(Ordering::Acquire) {
            self.reopen();
        }
        let r = match self.read_db().as_ref() {
            Some(db) => f(db),
            None => Err(StateFileError::Open {
                path: self.path.clone(),
                detail: "closed after a failed write and not opened again yet".into(),
            }),
        };
        match &r {
            Ok(()) => self.health.ok(),
            Err(_) => {
                self.health.failed();
                self.broken.store(true, Ordering::Release);
            }
        }
        r
    }

    /// Closes the file and opens it again (after a failed write: a full disk that has space
    /// again, a transient I/O error).
    fn reopen(&self) {
        use std::sync::atomic::Ordering;
        let mut g = self.db.write().unwrap_or_else(|p| p.into_inner());
        if !self.broken.load(Ordering::Acquire) {
            return;
        }
        // The old one first: it holds the file's lock.
        *g = None;
        match (self.opener)() {
            Ok(db) => {
                *g = Some(db);
                self.broken.store(false, Ordering::Release);
                tracing::info!(file = %self.path.display(), "state file opened again after a failed write");
            }
            Err(e) => {
                tracing::warn!(file = %self.path.display(), "state file not opened again yet: {e}")
            }
        }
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
        let g = self.read_db();
        let Some(db) = g.as_ref() else {
            return Err(StateFileError::Open {
                path: self.path.clone(),
                detail: "closed after a failed write".into(),
            });
        };
        let r = db.begin_read().map_err(io)?;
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
        self.write(|db| {
            let w = db.begin_write().map_err(io)?;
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
        })
    }

    /// Replaces the stored radio map with `json`.
    pub fn put_map(&self, json: &str) -> Result<(), StateFileError> {
        self.write(|db| {
            let w = db.begin_write().map_err(io)?;
            {
                let mut t = w.open_table(MAP).map_err(io)?;
                t.insert(MAP_KEY, json.as_bytes()).map_err(io)?;
            }
            w.commit().map_err(io)
        })
    }

    /// Writes these sessions (replacing their rows; the others stay) and the counters; the
    /// counters hold the journal's records up to `journal_seq`. A removed session's row goes
    /// with its plan ([`Store::put_plans`]).
    pub fn snapshot(
        &self,
        sessions: &[(String, StoredSession)],
        counters: &[(&str, u64)],
        journal_seq: u64,
    ) -> Result<(), StateFileError> {
        self.write(|db| {
            let w = db.begin_write().map_err(io)?;
            {
                let mut m = w.open_table(META).map_err(io)?;
                m.insert(JOURNAL_SEQ, journal_seq.to_string().as_str())
                    .map_err(io)?;
                let mut s = w.open_table(SESSIONS).map_err(io)?;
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
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The state file through a backend whose writes fail while `fail` is set (a full disk).
    #[derive(Debug)]
    struct Faulty {
        inner: redb::backends::FileBackend,
        fail: std::sync::Arc<std::sync::atomic::AtomicBool>,
    }

    impl Faulty {
        fn check(&self) -> std::io::Result<()> {
            if self.fail.load(std::sync::atomic::Ordering::Relaxed) {
                return Err(std::io::Error::new(
                    std::io::ErrorKind::StorageFull,
                    "No space left on device",
                ));
            }
            Ok(())
        }
    }

    impl redb::StorageBackend for Faulty {
        fn len(&self) -> std::io::Result<u64> {
            self.inner.len()
        }
        fn read(&self, offset: u64, out: &mut [u8]) -> std::io::Result<()> {
            self.inner.read(offset, out)
        }
        fn set_len(&self, len: u64) -> std::io::Result<()> {
            self.check()?;
            self.inner.set_len(len)
        }
        fn sync_data(&self) -> std::io::Result<()> {
            self.check()?;
            self.inner.sync_data()
        }
        fn write(&self, offset: u64, data: &[u8]) -> std::io::Result<()> {
            self.check()?;
            self.inner.write(offset, data)
        }
    }

    #[test]
    fn after_a_full_disk_the_file_is_opened_again_and_writes_resume() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(STATE_FILE);
        let fail = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let (p, f) = (path.clone(), fail.clone());
        let opener: Opener = Box::new(move || {
            let file = std::fs::OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&p)
                .map_err(|e| redb::DatabaseError::Storage(e.into()))?;
            Database::builder().create_with_backend(Faulty {
                inner: redb::backends::FileBackend::new(file)?,
                fail: f.clone(),
            })
        });
        let s = Store::open_with(path, "net-1", opener).unwrap();
        s.put_plans(&[plan("1")], &[]).unwrap();
        assert_eq!(s.health.durable.get(), 1);
        fail.store(true, std::sync::atomic::Ordering::Relaxed);
        assert!(s.put_plans(&[plan("2")], &[]).is_err());
        assert!(
            s.put_plans(&[plan("2")], &[]).is_err(),
            "the disk is still full"
        );
        assert_eq!((s.health.durable.get(), s.health.errors.get()), (0, 2));
        // Space again: the next write opens the file again and succeeds; nothing is lost.
        fail.store(false, std::sync::atomic::Ordering::Relaxed);
        s.put_plans(&[plan("3")], &[]).unwrap();
        assert_eq!(s.health.durable.get(), 1);
        let ues: Vec<String> = s
            .load()
            .unwrap()
            .plans
            .into_iter()
            .map(|p| p.ue_id)
            .collect();
        assert_eq!(ues, ["1", "3"]);
    }

    #[test]
    fn a_linked_or_unwritable_state_file_is_refused_with_the_right_advice() {
        let dir = tempfile::tempdir().unwrap();
        let elsewhere = dir.path().join("elsewhere.redb");
        std::os::unix::fs::symlink(&elsewhere, dir.path().join(STATE_FILE)).unwrap();
        let e = Store::open(dir.path(), "net-1").unwrap_err().to_string();
        assert!(e.contains("symbolic link") && e.contains(STATE_FILE), "{e}");
        assert!(
            !elsewhere.exists(),
            "the dangling link's target was created"
        );
    }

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
