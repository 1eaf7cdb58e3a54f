//! RMR's route table: which endpoints a message of a type (and subscription) goes to, in
//! the record format of librmr's seed file (`RMR_SEED_RT`) and of the routing manager's
//! pushes (`docs/oran-sc/rmr-wire.md` §4).
//!
//! ```text
//! newrt|start|<table id>
//! rte|<mtype>[,<sender>]|<groups>               sub_id -1
//! mse|<mtype>[,<sender>]|<sub_id>|<groups>      groups: g1;g2 ... each a,b,c (round robin)
//! del|<mtype>[,<sender>]|<sub_id>
//! newrt|end[|<record count>]
//! updatert|start|<id> ... updatert|end[|<count>]     changes to the live table
//! meid_map|start|<id>  mme_ar|<owner>|<meid> <meid>  mme_del|<meid> ...  meid_map|end|<count>
//! ```
//!
//! A message is sent to one endpoint of every group (round robin within a group); a lookup of
//! (mtype, sub_id) falls back to (mtype, -1); `%meid` routes to the owner of the message's MEID.

use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};

use thiserror::Error;

use crate::rmr::frame::SUB_ID_UNSET;

/// A record the table could not take.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum RouteError {
    /// A record that names no known kind or misses a field.
    #[error("route table line {line}: {why}: {text:?}")]
    Record {
        /// 1-based line of the file or message.
        line: usize,
        /// What was wrong.
        why: String,
        /// The record.
        text: String,
    },
    /// `newrt|end|<count>` did not match the records received.
    #[error("route table {id:?} announced {announced} records, {received} arrived: discarded")]
    Count {
        /// The table's id.
        id: String,
        /// The count on its end record.
        announced: usize,
        /// The records between start and end.
        received: usize,
    },
}

/// One round-robin group: a message goes to one of its members.
#[derive(Debug, Default)]
pub struct Group {
    members: Vec<String>,
    next: AtomicUsize,
}

impl Clone for Group {
    fn clone(&self) -> Self {
        Group {
            members: self.members.clone(),
            next: AtomicUsize::new(self.next.load(Ordering::Relaxed)),
        }
    }
}

impl PartialEq for Group {
    fn eq(&self, o: &Self) -> bool {
        self.members == o.members
    }
}

impl Group {
    /// A group of `members` (`host:port`), the first one's turn first.
    pub fn of(members: Vec<String>) -> Self {
        Group {
            members,
            next: AtomicUsize::new(0),
        }
    }

    /// The members, `host:port`.
    pub fn members(&self) -> &[String] {
        &self.members
    }

    /// The next member in turn.
    pub fn pick(&self) -> Option<&str> {
        if self.members.is_empty() {
            return None;
        }
        let i = self.next.fetch_add(1, Ordering::Relaxed) % self.members.len();
        Some(&self.members[i])
    }
}

/// Where messages of one (mtype, sub_id) go.
#[derive(Debug, Clone, PartialEq)]
pub enum Route {
    /// To one member of each group.
    Groups(Vec<Group>),
    /// To the owner of the message's MEID (`%meid`).
    ByMeid,
}

/// A route table and MEID map.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RouteTable {
    /// The table's id (from `newrt|start|<id>`).
    pub id: String,
    routes: HashMap<(i32, i32), Route>,
    meid_owner: HashMap<String, String>,
}

impl RouteTable {
    /// The route of (mtype, sub_id), else of (mtype, -1).
    pub fn route(&self, mtype: i32, sub_id: i32) -> Option<&Route> {
        self.routes
            .get(&(mtype, sub_id))
            .or_else(|| self.routes.get(&(mtype, SUB_ID_UNSET)))
    }

    /// The endpoints a message goes to now: one per group (advancing each group's turn), or
    /// the MEID's owner.
    pub fn destinations(&self, mtype: i32, sub_id: i32, meid: &str) -> Vec<String> {
        match self.route(mtype, sub_id) {
            None => Vec::new(),
            Some(Route::ByMeid) => self.meid_owner.get(meid).cloned().into_iter().collect(),
            Some(Route::Groups(gs)) => gs
                .iter()
                .filter_map(|g| g.pick().map(str::to_string))
                .collect(),
        }
    }

    /// The endpoint owning `meid`.
    pub fn meid_owner(&self, meid: &str) -> Option<&str> {
        self.meid_owner.get(meid).map(String::as_str)
    }

    /// Entries (mtype, sub_id) held.
    pub fn len(&self) -> usize {
        self.routes.len()
    }

    /// True without entries.
    pub fn is_empty(&self) -> bool {
        self.routes.is_empty()
    }

    /// Adds or replaces the route of (mtype, sub_id) (for callers building a table in code).
    pub fn insert(&mut self, mtype: i32, sub_id: i32, route: Route) {
        self.routes.insert((mtype, sub_id), route);
    }

    /// A table from a seed file's text: every block applied in order, errors returned with
    /// their line (a table that starts but never ends is an error too).
    pub fn parse(text: &str, me: &[&str]) -> Result<RouteTable, RouteError> {
        let mut b = Builder::new(me);
        for (i, line) in text.lines().enumerate() {
            b.record(line, i + 1)?;
        }
        if let Some(p) = b.pending.take() {
            return Err(RouteError::Record {
                line: text.lines().count(),
                why: format!("table {:?} has no end record", p.table.id),
                text: String::new(),
            });
        }
        Ok(b.live.take().unwrap_or_default())
    }
}

/// Groups from `a,b;c`: whitespace trimmed, endpoints that are this process dropped (one does
/// not send to itself), empty groups left out.
fn groups(field: &str, me: &[&str]) -> Vec<Group> {
    field
        .split(';')
        .map(|g| Group {
            members: g
                .split(',')
                .map(str::trim)
                .filter(|m| !m.is_empty() && !me.contains(m))
                .map(str::to_string)
                .collect(),
            next: AtomicUsize::new(0),
        })
        .filter(|g| !g.members.is_empty())
        .collect()
}

/// What the end of a block asks the caller to do.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BlockEnd {
    /// A table (or update, or MEID map) with this id is now live: acknowledge it.
    Installed(String),
    /// The block was refused: negative acknowledgement with the reason.
    Refused(String, String),
}

/// A `meid_map` block in progress: its id, owners added, MEIDs deleted, records.
type MeidBlock = (String, HashMap<String, String>, Vec<String>, usize);

struct Pending {
    table: RouteTable,
    records: usize,
}

/// Applies records one at a time, as they arrive (a seed file or routing-manager messages).
pub struct Builder {
    me: Vec<String>,
    /// The live table, once one was installed.
    pub live: Option<RouteTable>,
    pending: Option<Pending>,
    meid: Option<MeidBlock>,
    /// A full table came from the routing manager (updates apply only after one).
    full_from_manager: bool,
}

impl Builder {
    /// A builder for a process known as `me` (its `host:port` names).
    pub fn new(me: &[&str]) -> Self {
        Builder {
            me: me.iter().map(|s| s.to_string()).collect(),
            live: None,
            pending: None,
            meid: None,
            full_from_manager: false,
        }
    }

    /// Marks the records that follow as the routing manager's (an update applies only on top of
    /// a full table it sent, as librmr does).
    pub fn from_manager(&mut self) {
        self.full_from_manager |= self.live.is_some() && self.pending.is_none();
    }

    /// Applies one record; `Some` when it closed a block.
    pub fn record(&mut self, raw: &str, line: usize) -> Result<Option<BlockEnd>, RouteError> {
        let rec = clip(raw);
        if rec.is_empty() {
            return Ok(None);
        }
        let f: Vec<&str> = rec.split('|').map(str::trim).collect();
        let bad = |why: &str| RouteError::Record {
            line,
            why: why.to_string(),
            text: rec.to_string(),
        };
        let me: Vec<&str> = self.me.iter().map(String::as_str).collect();
        let kind = f[0];
        match kind {
            "newrt" | "updatert" => {
                let update = kind == "updatert";
                let what = f.get(1).copied().unwrap_or("");
                if what == "end" {
                    let Some(p) = self.pending.take() else {
                        return Err(bad("end without start"));
                    };
                    let id = p.table.id.clone();
                    if let Some(n) = f.get(2).filter(|s| !s.is_empty()) {
                        let n: usize = n.parse().map_err(|_| bad("count is not a number"))?;
                        if n != p.records {
                            return Ok(Some(BlockEnd::Refused(
                                id.clone(),
                                RouteError::Count {
                                    id,
                                    announced: n,
                                    received: p.records,
                                }
                                .to_string(),
                            )));
                        }
                    }
                    let mut t = p.table;
                    if let Some(old) = &self.live {
                        t.meid_owner = old.meid_owner.clone();
                    }
                    self.live = Some(t);
                    return Ok(Some(BlockEnd::Installed(id)));
                }
                let id = f.get(2).copied().unwrap_or("").to_string();
                if update && !self.full_from_manager {
                    // librmr ignores updates until the routing manager sent a whole table.
                    return Ok(Some(BlockEnd::Refused(
                        id,
                        "update before any full table from the routing manager".into(),
                    )));
                }
                let mut table = if update {
                    self.live.clone().unwrap_or_default()
                } else {
                    RouteTable::default()
                };
                table.id = id;
                self.pending = Some(Pending { table, records: 0 });
                Ok(None)
            }
            "rte" | "mse" | "del" => {
                let Some(p) = self.pending.as_mut() else {
                    return Err(bad("entry outside a newrt/updatert block"));
                };
                let key = f.get(1).ok_or_else(|| bad("no message type"))?;
                let mut parts = key.split(',').map(str::trim);
                let mtype: i32 = parts
                    .next()
                    .unwrap_or("")
                    .parse()
                    .map_err(|_| bad("message type is not a number"))?;
                let senders: Vec<&str> = parts.filter(|s| !s.is_empty()).collect();
                p.records += 1;
                // A record qualified by senders applies only to those senders.
                if !senders.is_empty() && !senders.iter().any(|s| me.contains(s)) {
                    return Ok(None);
                }
                let (sub_id, target) = match kind {
                    "rte" => (
                        f.get(3)
                            .map(|s| s.parse().map_err(|_| bad("sub_id is not a number")))
                            .transpose()?
                            .unwrap_or(SUB_ID_UNSET),
                        f.get(2).copied(),
                    ),
                    _ => (
                        f.get(2)
                            .ok_or_else(|| bad("no sub_id"))?
                            .parse()
                            .map_err(|_| bad("sub_id is not a number"))?,
                        f.get(3).copied(),
                    ),
                };
                if kind == "del" {
                    p.table.routes.remove(&(mtype, sub_id));
                    return Ok(None);
                }
                let target = target.ok_or_else(|| bad("no endpoints"))?;
                let route = if target == "%meid" {
                    Route::ByMeid
                } else {
                    Route::Groups(groups(target, &me))
                };
                p.table.routes.insert((mtype, sub_id), route);
                Ok(None)
            }
            "meid_map" => {
                let what = f.get(1).copied().unwrap_or("");
                if what == "end" {
                    let Some((id, adds, dels, records)) = self.meid.take() else {
                        return Err(bad("meid_map end without start"));
                    };
                    if let Some(n) = f.get(2).filter(|s| !s.is_empty()) {
                        let n: usize = n.parse().map_err(|_| bad("count is not a number"))?;
                        if n != records {
                            return Ok(Some(BlockEnd::Refused(
                                id.clone(),
                                RouteError::Count {
                                    id,
                                    announced: n,
                                    received: records,
                                }
                                .to_string(),
                            )));
                        }
                    }
                    let live = self.live.get_or_insert_with(RouteTable::default);
                    for d in dels {
                        live.meid_owner.remove(&d);
                    }
                    live.meid_owner.extend(adds);
                    return Ok(Some(BlockEnd::Installed(id)));
                }
                let id = f.get(2).copied().unwrap_or("").to_string();
                self.meid = Some((id, HashMap::new(), Vec::new(), 0));
                Ok(None)
            }
            "mme_ar" | "mme_del" => {
                let Some((_, adds, dels, records)) = self.meid.as_mut() else {
                    return Err(bad("MEID record outside a meid_map block"));
                };
                *records += 1;
                if kind == "mme_ar" {
                    let owner = f
                        .get(1)
                        .filter(|s| !s.is_empty())
                        .ok_or_else(|| bad("no owner"))?;
                    for m in f.get(2).copied().unwrap_or("").split_whitespace() {
                        adds.insert(m.to_string(), owner.to_string());
                    }
                } else {
                    for m in f.get(1).copied().unwrap_or("").split_whitespace() {
                        adds.remove(m);
                        dels.push(m.to_string());
                    }
                }
                Ok(None)
            }
            _ => Err(bad("unknown record kind")),
        }
    }
}

/// The record without its comment (`#` at the start, or after whitespace) and surrounding
/// whitespace.
fn clip(raw: &str) -> &str {
    let t = raw.trim();
    if t.starts_with('#') {
        return "";
    }
    let b = t.as_bytes();
    for i in 1..b.len() {
        if b[i] == b'#' && b[i - 1].is_ascii_whitespace() {
            return t[..i].trim_end();
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    const SEED: &str = "\
# the xApp and two loggers
newrt|start|seed-1
mse|12050|-1|xapp-a:4560,xapp-b:4560;logger:4560
mse|12050|7|xapp-c:4560   # subscription 7 only
rte|12040|e2term:38000
rte|100,other:4560|nobody:1
mse|12041|-1|%meid
newrt|end|5
meid_map|start|m1
mme_ar|e2term-a:38000|gnb_1 gnb_2
mme_ar|e2term-b:38000|gnb_3
meid_map|end|2
";

    #[test]
    fn a_seed_table_routes_by_type_and_subscription() {
        let t = RouteTable::parse(SEED, &["me:4560"]).expect("parses");
        assert_eq!(t.id, "seed-1");
        assert_eq!(t.destinations(12050, 7, ""), vec!["xapp-c:4560"]);
        // Falls back to sub_id -1: one of each group, round robin within the first.
        assert_eq!(
            t.destinations(12050, 3, ""),
            vec!["xapp-a:4560", "logger:4560"]
        );
        assert_eq!(
            t.destinations(12050, 3, ""),
            vec!["xapp-b:4560", "logger:4560"]
        );
        assert_eq!(t.destinations(12040, -1, ""), vec!["e2term:38000"]);
        assert!(
            t.destinations(100, -1, "").is_empty(),
            "another sender's record"
        );
        assert_eq!(t.destinations(12041, -1, "gnb_3"), vec!["e2term-b:38000"]);
        assert!(t.destinations(12041, -1, "gnb_9").is_empty());
        assert!(t.destinations(999, -1, "").is_empty());
    }

    #[test]
    fn a_table_whose_count_is_wrong_is_refused_and_the_live_one_stays() {
        let mut b = Builder::new(&[]);
        for l in ["newrt|start|a", "rte|1|x:1", "newrt|end|1"] {
            b.record(l, 1).expect("valid");
        }
        b.record("newrt|start|b", 1).expect("valid");
        b.record("rte|1|y:1", 2).expect("valid");
        let end = b.record("newrt|end|2", 3).expect("valid");
        assert!(matches!(end, Some(BlockEnd::Refused(id, _)) if id == "b"));
        let live = b.live.as_ref().expect("table a");
        assert_eq!(live.destinations(1, -1, ""), vec!["x:1"]);
    }

    #[test]
    fn an_update_changes_the_live_table_after_a_full_one_from_the_manager() {
        let mut b = Builder::new(&[]);
        b.from_manager();
        for l in ["newrt|start|a", "rte|1|x:1", "rte|2|x:2", "newrt|end|2"] {
            b.record(l, 1).expect("valid");
        }
        b.from_manager();
        for l in [
            "updatert|start|u",
            "del|1|-1",
            "rte|3|z:3",
            "updatert|end|2",
        ] {
            b.record(l, 1).expect("valid");
        }
        let t = b.live.as_ref().expect("live");
        assert!(t.destinations(1, -1, "").is_empty());
        assert_eq!(t.destinations(2, -1, ""), vec!["x:2"]);
        assert_eq!(t.destinations(3, -1, ""), vec!["z:3"]);
    }

    #[test]
    fn an_update_from_a_seed_file_alone_is_refused() {
        let mut b = Builder::new(&[]);
        for l in ["newrt|start|a", "rte|1|x:1", "newrt|end"] {
            b.record(l, 1).expect("valid");
        }
        let r = b
            .record("updatert|start|u", 4)
            .expect("a refusal, not an error");
        assert!(matches!(r, Some(BlockEnd::Refused(..))));
    }

    #[test]
    fn a_bad_record_names_its_line() {
        let e = RouteTable::parse("newrt|start\nrte|twelve|x:1\nnewrt|end\n", &[])
            .expect_err("not a number");
        assert!(e.to_string().contains("line 2"), "{e}");
        let e = RouteTable::parse("newrt|start\nrte|1|x:1\n", &[]).expect_err("no end");
        assert!(e.to_string().contains("no end"), "{e}");
    }

    #[test]
    fn endpoints_that_are_this_process_are_left_out() {
        let t = RouteTable::parse("newrt|start\nrte|1|me:4560,x:1\nnewrt|end\n", &["me:4560"])
            .expect("parses");
        for _ in 0..3 {
            assert_eq!(t.destinations(1, -1, ""), vec!["x:1"]);
        }
    }
}
