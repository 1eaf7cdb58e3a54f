//! The write-ahead journal of handover commands under `--state-dir`: every command sent, every
//! answer that settles one (acknowledged, failed, timed out), and the start of each new session
//! are appended as one JSON line *before* the counters and the session change, so that a `kill -9` between two
//! snapshots loses none of them. A snapshot ([`crate::xapp::store::Store::snapshot`]) records
//! the last sequence number it holds; at start the records after it are replayed onto the
//! snapshot's sessions and counters.
//!
//! Why a journal beside redb and not a redb commit per answer: a redb commit is an `fsync`
//! (redb 3 has no "eventual" durability), milliseconds on a busy disk, on the control path.
//! An append is one `write(2)` of ~100 bytes to the page cache, which a killed process cannot
//! lose; what it does not survive is the machine losing power before the kernel writes it back
//! (then up to one snapshot period of commands is lost, as without a journal).
//!
//! Files: `journal-<generation>.jsonl`. A snapshot switches appends to the next generation
//! (under the journal's lock, while it reads the counters) and, once committed, deletes the
//! older ones, so the journal holds at most about one snapshot period of records. A torn last
//! line (a kill in the middle of a write) is skipped; a damaged line elsewhere is refused at
//! start naming the file and line.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use crate::policy::CellId;
use crate::xapp::store::StateFileError;

/// What happened to a UE's command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "kebab-case")]
pub enum Event {
    /// A handover command was sent (about to be).
    Sent {
        /// Target cell.
        target: CellId,
        /// RIC request instance id.
        instance: u32,
        /// Collection time of the indication it answers, Unix ms: a report collected later
        /// shows whether it was executed.
        after_ms: i64,
    },
    /// A handover was acknowledged (or, after a restart, confirmed by a report).
    Acked {
        /// The cell the UE moved to.
        target: CellId,
        /// The command's instance id: it clears the pending command only if it is that one.
        instance: u32,
        /// Confirmed by a report after a restart, not by an acknowledgement.
        #[serde(default)]
        confirmed: bool,
    },
    /// A command failed (the node's answer), or was lost with a restart. (Journals written
    /// before `timed-out` existed record timeouts as this too.)
    Failed {
        /// The command's instance id.
        instance: u32,
    },
    /// No answer came within `control_timeout_ms`: counted failed; a late acknowledgement
    /// still counts the handover.
    TimedOut {
        /// The command's instance id.
        instance: u32,
    },
    /// A report named a new serving cell (the UE's first, or after a handover): a command
    /// to that cell is done, waiting for its acknowledgement.
    Serving {
        /// The cell now serving.
        cell: CellId,
    },
    /// A new session began (a plan for a UE the xApp held no session of): what an earlier
    /// session of the same UE journalled does not apply to it.
    Started,
}

/// One journal line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// Sequence number, increasing over the journal's life (across restarts).
    pub seq: u64,
    /// The UE.
    pub ue: String,
    /// What happened.
    #[serde(flatten)]
    pub event: Event,
}

/// Everything read from the journal files at start.
#[derive(Debug, Default)]
pub struct Replay {
    /// The records, by sequence number.
    pub records: Vec<Record>,
    /// The highest generation found (0: none).
    pub generation: u64,
}

impl Replay {
    /// The highest sequence number read (0: none).
    pub fn last_seq(&self) -> u64 {
        self.records.last().map_or(0, |r| r.seq)
    }
}

/// Largest journal file read, bytes: one generation holds the commands between two snapshots
/// (about 100 bytes each). 64 MiB: 600,000 commands.
pub const MAX_FILE_BYTES: u64 = 64 << 20;
/// Longest journal line read, bytes (a record is about 100; its UE id at most
/// `MAX_UE_ID_BYTES`).
pub const MAX_LINE_BYTES: usize = 4096;
/// Highest sequence number read: room for 2^63 appends after it, so numbers never wrap.
pub const MAX_SEQ: u64 = 1 << 63;

fn file_name(generation: u64) -> String {
    format!("journal-{generation}.jsonl")
}

fn generation_of(name: &str) -> Option<u64> {
    name.strip_prefix("journal-")?
        .strip_suffix(".jsonl")?
        .parse()
        .ok()
}

fn io(path: &Path, source: std::io::Error) -> StateFileError {
    StateFileError::File {
        path: path.to_path_buf(),
        source,
    }
}

/// The journal files in `dir`, by generation.
fn files(dir: &Path) -> Result<Vec<(u64, PathBuf)>, StateFileError> {
    let mut out = Vec::new();
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(out),
        Err(e) => return Err(io(dir, e)),
    };
    for entry in entries {
        let entry = entry.map_err(|e| io(dir, e))?;
        if let Some(g) = entry.file_name().to_str().and_then(generation_of) {
            // A link could point the replay (or the next append) anywhere: refused.
            let kind = entry.file_type().map_err(|e| io(&entry.path(), e))?;
            if g > MAX_SEQ {
                return Err(StateFileError::Open {
                    path: entry.path(),
                    detail: format!(
                        "generation {g} is over {MAX_SEQ}: not a file the xApp wrote; remove it"
                    ),
                });
            }
            if !kind.is_file() {
                return Err(StateFileError::Open {
                    path: entry.path(),
                    detail: "is not a regular file (a symbolic link?): the journal is only \
                             read from files the xApp wrote; remove it"
                        .into(),
                });
            }
            out.push((g, entry.path()));
        }
    }
    out.sort();
    Ok(out)
}

/// Reads every journal file in `dir`.
pub fn read(dir: &Path) -> Result<Replay, StateFileError> {
    let mut replay = Replay::default();
    for (generation, path) in files(dir)? {
        replay.generation = generation;
        let damaged = |detail: String| StateFileError::Open {
            path: path.clone(),
            detail: format!(
                "{detail}: the journal is damaged; move it away to start from the last snapshot"
            ),
        };
        let size = std::fs::metadata(&path).map_err(|e| io(&path, e))?.len();
        if size > MAX_FILE_BYTES {
            return Err(damaged(format!(
                "{size} bytes, over the {MAX_FILE_BYTES} one generation (the commands between \
                 two snapshots) can hold"
            )));
        }
        let text = std::fs::read_to_string(&path).map_err(|e| io(&path, e))?;
        let lines: Vec<&str> = text.lines().collect();
        for (n, line) in lines.iter().enumerate() {
            if line.len() > MAX_LINE_BYTES {
                return Err(damaged(format!(
                    "line {} is {} bytes, over the {MAX_LINE_BYTES} a record takes",
                    n + 1,
                    line.len()
                )));
            }
            match serde_json::from_str::<Record>(line) {
                Ok(r) if r.seq == 0 || r.seq > MAX_SEQ => {
                    return Err(damaged(format!(
                        "line {} has sequence number {}, outside 1..={MAX_SEQ}",
                        n + 1,
                        r.seq
                    )));
                }
                Ok(r) if r.ue.len() > crate::wire::plan::MAX_UE_ID_BYTES => {
                    return Err(damaged(format!(
                        "line {} names a UE id of {} bytes, over {}",
                        n + 1,
                        r.ue.len(),
                        crate::wire::plan::MAX_UE_ID_BYTES
                    )));
                }
                Ok(r) => replay.records.push(r),
                // A kill in the middle of an append leaves a torn last line (in this file, or
                // in an older one when a later process was killed before its first snapshot).
                Err(_) if n + 1 == lines.len() && !text.ends_with('\n') => {
                    tracing::warn!(file = %path.display(), "torn last journal line skipped");
                }
                Err(e) => {
                    return Err(StateFileError::Open {
                        path: path.clone(),
                        detail: format!(
                            "line {} does not decode ({e}): the journal is damaged; move it away \
                             to start from the last snapshot",
                            n + 1
                        ),
                    });
                }
            }
        }
    }
    replay.records.sort_by_key(|r| r.seq);
    Ok(replay)
}

struct Inner {
    file: File,
    /// Bytes in `file`: a failed write is cut back to it, so no torn line is followed by
    /// whole ones.
    len: u64,
    generation: u64,
    seq: u64,
}

/// The open journal (appends go to its current generation).
pub struct Journal {
    dir: PathBuf,
    inner: Mutex<Inner>,
    /// The write metrics (a failed append counts).
    pub(crate) health: crate::xapp::store::WriteHealth,
}

impl std::fmt::Debug for Journal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Journal").field("dir", &self.dir).finish()
    }
}

fn create(dir: &Path, generation: u64) -> Result<File, StateFileError> {
    let path = dir.join(file_name(generation));
    OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .map_err(|e| io(&path, e))
}

impl Journal {
    /// Opens a new generation after `replay`'s, numbering records after `last_seq`.
    pub fn open(dir: &Path, replay: &Replay, last_seq: u64) -> Result<Self, StateFileError> {
        if last_seq > MAX_SEQ {
            return Err(StateFileError::Open {
                path: dir.to_path_buf(),
                detail: format!(
                    "the snapshot holds journal record {last_seq}, over {MAX_SEQ}: the state is \
                     damaged; move state_dir's files away"
                ),
            });
        }
        let generation = replay.generation + 1;
        Ok(Journal {
            dir: dir.to_path_buf(),
            inner: Mutex::new(Inner {
                file: create(dir, generation)?,
                len: 0,
                generation,
                seq: last_seq.max(replay.last_seq()),
            }),
            health: Default::default(),
        })
    }

    /// Appends `event` of `ue` and then runs `apply` (the global counters' change), both under
    /// the journal's lock, so that a snapshot sees either both or neither. The caller holds
    /// the UE's session lock and records the returned sequence number in the session. A write
    /// that fails is logged and the event still applied: the journal then cannot replay it.
    pub fn append(&self, ue: &str, event: Event, apply: impl FnOnce()) -> u64 {
        let mut g = crate::xapp::session_store::lock(&self.inner);
        g.seq += 1;
        let rec = Record {
            seq: g.seq,
            ue: ue.to_string(),
            event,
        };
        let mut line = match serde_json::to_vec(&rec) {
            Ok(l) => l,
            // A plain struct of numbers and a validated id: cannot fail; if it did, writing
            // nothing keeps the journal readable.
            Err(e) => {
                tracing::warn!("journal record not encoded, not written: {e}");
                apply();
                return g.seq;
            }
        };
        line.push(b'\n');
        // One write(2): the page cache keeps it through a kill of this process.
        match g.file.write_all(&line) {
            Ok(()) => g.len += line.len() as u64,
            Err(e) => {
                self.health.failed();
                // E.g. a full disk: cut a partial line off, so that later lines stay whole.
                let len = g.len;
                let cut = g.file.set_len(len);
                tracing::warn!(
                    dir = %self.dir.display(),
                    cut_back = cut.is_ok(),
                    "journal append failed, this record will not be replayed: {e}"
                );
            }
        }
        apply();
        g.seq
    }

    /// Starts the next generation and runs `read` (the counters to snapshot) under the lock.
    /// Returns the last sequence number `read` saw the effect of, the new generation (older
    /// ones may go once the snapshot is committed: [`Self::remove_before`]) and `read`'s value.
    pub fn rotate<T>(&self, read: impl FnOnce() -> T) -> Result<(u64, u64, T), StateFileError> {
        let mut g = crate::xapp::session_store::lock(&self.inner);
        // A generation with no record goes on (a snapshot that failed, or an idle second,
        // leaves no empty file behind).
        if g.len == 0 {
            let current = g.generation;
            return Ok((g.seq, current, read()));
        }
        let next = g.generation + 1;
        g.file = create(&self.dir, next)?;
        g.len = 0;
        g.generation = next;
        Ok((g.seq, next, read()))
    }

    /// Deletes the generations before `generation` (their records are in a committed
    /// snapshot).
    pub fn remove_before(&self, generation: u64) -> Result<(), StateFileError> {
        for (g, path) in files(&self.dir)? {
            if g < generation {
                std::fs::remove_file(&path).map_err(|e| io(&path, e))?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_survive_reopening_in_order_and_a_torn_last_line_is_skipped() {
        let dir = tempfile::tempdir().unwrap();
        let j = Journal::open(dir.path(), &Replay::default(), 0).unwrap();
        let sent = Event::Sent {
            target: 3,
            instance: 7,
            after_ms: 100,
        };
        assert_eq!(j.append("u1", sent, || {}), 1);
        let (seq, g, ()) = j.rotate(|| {}).unwrap();
        assert_eq!((seq, g), (1, 2));
        let acked = Event::Acked {
            target: 3,
            instance: 7,
            confirmed: false,
        };
        assert_eq!(j.append("u1", acked, || {}), 2);
        drop(j);
        // A kill in the middle of an append.
        let mut f = OpenOptions::new()
            .append(true)
            .open(dir.path().join(file_name(2)))
            .unwrap();
        f.write_all(br#"{"seq":3,"ue":"u1","ev"#).unwrap();
        let r = read(dir.path()).unwrap();
        assert_eq!(r.generation, 2);
        let seqs: Vec<u64> = r.records.iter().map(|r| r.seq).collect();
        assert_eq!(seqs, [1, 2]);
        assert_eq!(r.records[0].event, sent);
        // The next journal numbers on and writes a new generation.
        let j = Journal::open(dir.path(), &r, 0).unwrap();
        assert_eq!(j.append("u2", Event::Failed { instance: 1 }, || {}), 3);
        // The torn line is now in an older generation: still skipped.
        assert_eq!(read(dir.path()).unwrap().records.len(), 3);
        j.remove_before(3).unwrap();
        let r = read(dir.path()).unwrap();
        assert_eq!(r.records.len(), 1);
        assert_eq!(r.records[0].ue, "u2");
    }

    #[test]
    fn a_damaged_line_before_the_last_is_refused_naming_the_file_and_line() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join(file_name(1)),
            "garbage\n{\"seq\":2,\"ue\":\"u\",\"event\":\"failed\",\"instance\":1}\n",
        )
        .unwrap();
        let e = read(dir.path()).unwrap_err().to_string();
        assert!(e.contains("journal-1.jsonl") && e.contains("line 1"), "{e}");
    }

    #[test]
    fn a_snapshot_with_no_new_record_leaves_no_empty_journal_file() {
        let dir = tempfile::tempdir().unwrap();
        let j = Journal::open(dir.path(), &Replay::default(), 0).unwrap();
        // Failed snapshots (or idle seconds) one after the other: one file, not one each.
        for _ in 0..5 {
            let (_, g, ()) = j.rotate(|| {}).unwrap();
            assert_eq!(g, 1);
        }
        assert_eq!(files(dir.path()).unwrap().len(), 1);
        j.append("u1", Event::Failed { instance: 1 }, || {});
        let (seq, g, ()) = j.rotate(|| {}).unwrap();
        assert_eq!((seq, g), (1, 2));
    }

    #[test]
    fn a_planted_journal_is_refused_naming_what_is_wrong() {
        let cases: [(&str, String, &str); 4] = [
            (
                "journal-1.jsonl",
                format!(
                    "{{\"seq\":{},\"ue\":\"u\",\"event\":\"failed\",\"instance\":1}}\n",
                    u64::MAX
                ),
                "sequence number",
            ),
            (
                "journal-1.jsonl",
                format!(
                    "{{\"seq\":1,\"ue\":\"{}\",\"event\":\"failed\",\"instance\":1}}\n",
                    "u".repeat(5000)
                ),
                "bytes, over",
            ),
            (
                "journal-1.jsonl",
                format!(
                    "{{\"seq\":1,\"ue\":\"{}\",\"event\":\"failed\",\"instance\":1}}\n",
                    "u".repeat(100)
                ),
                "UE id",
            ),
            (
                "journal-18446744073709551615.jsonl",
                String::new(),
                "generation",
            ),
        ];
        for (name, text, says) in cases {
            let dir = tempfile::tempdir().unwrap();
            std::fs::write(dir.path().join(name), text).unwrap();
            let e = read(dir.path()).unwrap_err().to_string();
            assert!(e.contains(name) && e.contains(says), "{name}: {e}");
        }
        // A link is not followed.
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("elsewhere");
        std::fs::write(&target, "").unwrap();
        std::os::unix::fs::symlink(&target, dir.path().join(file_name(1))).unwrap();
        let e = read(dir.path()).unwrap_err().to_string();
        assert!(e.contains("not a regular file"), "{e}");
        // And a snapshot that names a record past the bound stops the journal opening.
        let dir = tempfile::tempdir().unwrap();
        assert!(Journal::open(dir.path(), &Replay::default(), u64::MAX).is_err());
    }
}
