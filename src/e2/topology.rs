//! The RAN topology an xApp needs: the E2 nodes, the cells each serves and the neighbours of
//! those cells. Read from SD-RAN's `onos-topo` (`onos.topo.Topo/List`), or from a static
//! JSON file where no topology service runs, and written as topo objects by the emulator.
//!
//! In `onos-topo` (onos-api `onos/topo/ran.proto`): E2 nodes are entities of kind `e2node`,
//! cells entities of kind `e2cell` whose `onos.topo.E2Cell` aspect carries the NR CGI
//! (`cellGlobalId.value`, the 36-bit NCI in hex) and the neighbours (`neighborCellIds`), and a
//! relation of kind `contains` links a node to each cell it serves. Aspect values are JSON
//! (gogo jsonpb: lowerCamel names), not protobuf, as `onos-topo` stores them.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::Cgi;
use super::onos::topo;

/// Entity kind of an E2 node in `onos-topo`.
pub const KIND_E2NODE: &str = "e2node";
/// Entity kind of a cell.
pub const KIND_E2CELL: &str = "e2cell";
/// Relation kind from a node to a cell it serves.
pub const KIND_CONTAINS: &str = "contains";
/// Aspect (and `Any.type_url`) of a cell, as `onos-topo` names it.
pub const ASPECT_E2CELL: &str = "onos.topo.E2Cell";

/// One E2 node.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct NodeTopology {
    /// The E2 node id as E2T names it (e.g. `e2:1/5153`): `RequestHeaders.e2_node_id`.
    pub id: String,
    /// Cells it serves.
    pub cells: Vec<CgiText>,
    /// Cells its cells list as neighbours (handover targets besides its own cells).
    #[serde(default)]
    pub neighbours: Vec<CgiText>,
}

/// The whole RAN.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Topology {
    /// The E2 nodes.
    pub nodes: Vec<NodeTopology>,
}

/// An NR CGI as text: `MCC-MNC-NCI` with the NCI in hex, as [`Cgi`] displays it
/// (`001-01-0x000004001`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CgiText(pub Cgi);

impl Serialize for CgiText {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(&self.0)
    }
}

impl<'de> Deserialize<'de> for CgiText {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Cgi::parse(&s)
            .map(CgiText)
            .map_err(serde::de::Error::custom)
    }
}

/// Why a topology cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum TopologyError {
    /// The file could not be read.
    #[error("topology_file {path}: {detail}")]
    File {
        /// The file.
        path: String,
        /// What went wrong.
        detail: String,
    },
    /// A topo object is not what its kind promises.
    #[error("onos-topo object {id}: {detail}")]
    Object {
        /// The object id.
        id: String,
        /// What is wrong.
        detail: String,
    },
    /// No node, or a node without cells.
    #[error("topology: {0}")]
    Empty(String),
}

/// Longest topology object id used, bytes (onos-topo's ids are URIs of tens of bytes).
pub const MAX_ID_BYTES: usize = 256;

/// A cell's aspect (the fields of `onos.topo.E2Cell` an xApp reads), in `onos-topo`'s JSON.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct E2CellAspect {
    /// `<node id>/<NCI hex>`.
    #[serde(default)]
    pub cell_object_id: String,
    /// The cell's global id.
    #[serde(default)]
    pub cell_global_id: Option<CellGlobalId>,
    /// PLMN, the 3 TBCD octets as a big-endian integer (as `onos-topo` stores it).
    #[serde(default)]
    pub plmn_id: u32,
    /// Its neighbours.
    #[serde(default)]
    pub neighbor_cell_ids: Vec<NeighborCellId>,
}

/// `onos.topo.CellGlobalID`: the NCI in hex; type `NRCGI` (the default, omitted in JSON).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct CellGlobalId {
    /// NCI, hex.
    pub value: String,
    /// `NRCGI` or `ECGI`; absent means `NRCGI`.
    #[serde(default, rename = "type", skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
}

/// `onos.topo.NeighborCellID`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct NeighborCellId {
    /// The neighbour's global id.
    pub cell_global_id: CellGlobalId,
    /// PLMN, 6 hex digits of the TBCD octets.
    #[serde(default)]
    pub plmn_id: String,
}

fn plmn_hex(p: [u8; 3]) -> String {
    format!("{:02x}{:02x}{:02x}", p[0], p[1], p[2])
}

fn parse_plmn_hex(s: &str) -> Option<[u8; 3]> {
    let v = u32::from_str_radix(s, 16).ok().filter(|_| s.len() == 6)?;
    Some([(v >> 16) as u8, (v >> 8) as u8, v as u8])
}

impl Topology {
    /// Reads a static topology (JSON, this type's shape) from `path`.
    pub fn from_file(path: &Path) -> Result<Self, TopologyError> {
        let err = |detail: String| TopologyError::File {
            path: path.display().to_string(),
            detail,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
        let t: Topology = serde_json::from_str(&text).map_err(|e| err(e.to_string()))?;
        t.check().map_err(|e| err(e.to_string()))?;
        Ok(t)
    }

    /// At least one node, each with at least one cell and a unique id.
    pub fn check(&self) -> Result<(), TopologyError> {
        if self.nodes.is_empty() {
            return Err(TopologyError::Empty("no E2 node".into()));
        }
        let mut seen = std::collections::BTreeSet::new();
        for n in &self.nodes {
            if n.cells.is_empty() {
                return Err(TopologyError::Empty(format!(
                    "E2 node {} serves no cell",
                    n.id
                )));
            }
            if !seen.insert(&n.id) {
                return Err(TopologyError::Empty(format!(
                    "E2 node {} listed twice",
                    n.id
                )));
            }
        }
        Ok(())
    }

    /// The topology in `objects` (entities `e2node`, `e2cell` with their aspect, relations
    /// `contains`; anything else is ignored). A cell's neighbours are those of its aspect. A
    /// cell that cannot be read refuses the whole listing (see
    /// [`Topology::from_objects_skipping`]).
    pub fn from_objects(objects: &[topo::Object]) -> Result<Self, TopologyError> {
        let (t, skipped) = Self::from_objects_skipping(objects)?;
        match skipped.into_iter().next() {
            Some(e) => Err(e),
            None => Ok(t),
        }
    }

    /// [`Topology::from_objects`], leaving out each cell that cannot be read (an LTE cell, a
    /// damaged aspect) with why: one such object does not cost the xApp every other node.
    pub fn from_objects_skipping(
        objects: &[topo::Object],
    ) -> Result<(Self, Vec<TopologyError>), TopologyError> {
        use topo::object::Obj;
        let mut skipped = Vec::new();
        let mut nodes: BTreeMap<String, NodeTopology> = BTreeMap::new();
        let mut cells: BTreeMap<String, (Cgi, Vec<Cgi>)> = BTreeMap::new();
        // A relation listed many times counts once (40,000 copies of one took 14 s of CPU).
        let mut contains = Vec::new();
        let mut listed = std::collections::HashSet::new();
        for o in objects {
            // An id that could forge a log line (a newline, any control character) or that
            // no operator could type is not used.
            if o.id.chars().any(char::is_control) || o.id.len() > MAX_ID_BYTES {
                skipped.push(TopologyError::Object {
                    id: o
                        .id
                        .chars()
                        .take(64)
                        .collect::<String>()
                        .escape_debug()
                        .to_string(),
                    detail: format!(
                        "an id with control characters or over {MAX_ID_BYTES} bytes is not used"
                    ),
                });
                continue;
            }
            match &o.obj {
                Some(Obj::Entity(e)) if e.kind_id == KIND_E2NODE => {
                    nodes.insert(
                        o.id.clone(),
                        NodeTopology {
                            id: o.id.clone(),
                            cells: Vec::new(),
                            neighbours: Vec::new(),
                        },
                    );
                }
                Some(Obj::Entity(e)) if e.kind_id == KIND_E2CELL => match cell_of(o) {
                    Ok(c) => {
                        cells.insert(o.id.clone(), c);
                    }
                    Err(e) => skipped.push(e),
                },
                Some(Obj::Relation(r)) if r.kind_id == KIND_CONTAINS => {
                    let rel = (r.src_entity_id.clone(), r.tgt_entity_id.clone());
                    if listed.insert(rel.clone()) {
                        contains.push(rel);
                    }
                }
                _ => {}
            }
        }
        // Each node's neighbours once each, in the order first listed.
        let mut seen: BTreeMap<&str, std::collections::HashSet<CgiText>> = BTreeMap::new();
        for (src, tgt) in &contains {
            let (Some(n), Some((cgi, neigh))) = (nodes.get_mut(src), cells.get(tgt)) else {
                continue;
            };
            if !n.cells.contains(&CgiText(*cgi)) {
                n.cells.push(CgiText(*cgi));
            }
            let known = seen.entry(src.as_str()).or_default();
            for c in neigh {
                if known.insert(CgiText(*c)) {
                    n.neighbours.push(CgiText(*c));
                }
            }
        }
        let mut t = Topology {
            nodes: nodes
                .into_values()
                .filter(|n| !n.cells.is_empty())
                .collect(),
        };
        for n in &mut t.nodes {
            let own = n.cells.clone();
            n.neighbours.retain(|c| !own.contains(c));
        }
        if let Err(e) = t.check() {
            // Nothing usable left: the first object left out says why better than "no node".
            return Err(skipped.into_iter().next().unwrap_or(e));
        }
        Ok((t, skipped))
    }

    /// The topology as `onos-topo` objects: what the emulator's topology service lists.
    pub fn to_objects(&self) -> Vec<topo::Object> {
        use topo::object::{Obj, Type};
        let mut out = Vec::new();
        for n in &self.nodes {
            out.push(topo::Object {
                id: n.id.clone(),
                r#type: Type::Entity as i32,
                obj: Some(Obj::Entity(topo::Entity {
                    kind_id: KIND_E2NODE.into(),
                    ..Default::default()
                })),
                ..Default::default()
            });
            for c in &n.cells {
                let cell_id = format!("{}/{:x}", n.id, c.0.nci);
                let aspect = E2CellAspect {
                    cell_object_id: cell_id.clone(),
                    cell_global_id: Some(CellGlobalId {
                        value: format!("{:x}", c.0.nci),
                        kind: None,
                    }),
                    plmn_id: u32::from_be_bytes([0, c.0.plmn[0], c.0.plmn[1], c.0.plmn[2]]),
                    neighbor_cell_ids: n
                        .neighbours
                        .iter()
                        .map(|k| NeighborCellId {
                            cell_global_id: CellGlobalId {
                                value: format!("{:x}", k.0.nci),
                                kind: None,
                            },
                            plmn_id: plmn_hex(k.0.plmn),
                        })
                        .collect(),
                };
                let json = serde_json::to_vec(&aspect).unwrap_or_default();
                out.push(topo::Object {
                    id: cell_id.clone(),
                    r#type: Type::Entity as i32,
                    obj: Some(Obj::Entity(topo::Entity {
                        kind_id: KIND_E2CELL.into(),
                        ..Default::default()
                    })),
                    aspects: [(
                        ASPECT_E2CELL.to_string(),
                        prost_types::Any {
                            type_url: ASPECT_E2CELL.into(),
                            value: json,
                        },
                    )]
                    .into(),
                    ..Default::default()
                });
                out.push(topo::Object {
                    id: format!("{}/contains/{}", n.id, cell_id),
                    r#type: Type::Relation as i32,
                    obj: Some(Obj::Relation(topo::Relation {
                        kind_id: KIND_CONTAINS.into(),
                        src_entity_id: n.id.clone(),
                        tgt_entity_id: cell_id,
                    })),
                    ..Default::default()
                });
            }
        }
        out
    }
}

/// A cell entity's NR CGI and neighbours, from its `onos.topo.E2Cell` aspect.
fn cell_of(o: &topo::Object) -> Result<(Cgi, Vec<Cgi>), TopologyError> {
    let err = |detail: String| TopologyError::Object {
        id: o.id.clone(),
        detail,
    };
    let any = o
        .aspects
        .get(ASPECT_E2CELL)
        .ok_or_else(|| err(format!("no {ASPECT_E2CELL} aspect")))?;
    let a: E2CellAspect = serde_json::from_slice(&any.value)
        .map_err(|e| err(format!("{ASPECT_E2CELL} aspect is not its JSON: {e}")))?;
    let b = a.plmn_id.to_be_bytes();
    let plmn = [b[1], b[2], b[3]];
    let gid = a
        .cell_global_id
        .as_ref()
        .ok_or_else(|| err("cellGlobalId missing".into()))?;
    let nr = |g: &CellGlobalId, plmn: [u8; 3], what: &str| -> Result<Cgi, TopologyError> {
        if g.kind.as_deref().is_some_and(|k| k != "NRCGI") {
            return Err(err(format!("{what}: only NR cells (NRCGI) are handled")));
        }
        let nci = u64::from_str_radix(&g.value, 16)
            .map_err(|_| err(format!("{what}: NCI {:?} is not hex", g.value)))?;
        Cgi::new(plmn, nci).map_err(|e| err(format!("{what}: {e}")))
    };
    let cgi = nr(gid, plmn, "cellGlobalId")?;
    let neigh = a
        .neighbor_cell_ids
        .iter()
        .map(|n| {
            let p = parse_plmn_hex(&n.plmn_id).unwrap_or(plmn);
            nr(&n.cell_global_id, p, "neighborCellIds")
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok((cgi, neigh))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::e2::cell_cgi;

    fn two_nodes() -> Topology {
        Topology {
            nodes: vec![
                NodeTopology {
                    id: "e2:1/1".into(),
                    cells: vec![CgiText(cell_cgi(0)), CgiText(cell_cgi(1))],
                    neighbours: vec![CgiText(cell_cgi(2))],
                },
                NodeTopology {
                    id: "e2:1/2".into(),
                    cells: vec![CgiText(cell_cgi(2))],
                    neighbours: vec![CgiText(cell_cgi(0)), CgiText(cell_cgi(1))],
                },
            ],
        }
    }

    #[test]
    fn topo_objects_round_trip_to_the_same_topology() {
        let t = two_nodes();
        let back = Topology::from_objects(&t.to_objects()).unwrap();
        assert_eq!(back, t);
    }

    #[test]
    fn a_static_topology_file_reads_and_names_bad_cells() {
        let t = two_nodes();
        let json = serde_json::to_string(&t).unwrap();
        assert!(json.contains("\"001-01-0x000004001\""), "{json}");
        let back: Topology = serde_json::from_str(&json).unwrap();
        assert_eq!(back, t);
        let bad = json.replace("001-01-0x000004001", "001-01-zz");
        let e = serde_json::from_str::<Topology>(&bad).unwrap_err();
        assert!(e.to_string().contains("001-01-zz"), "{e}");
    }

    #[test]
    fn a_cell_without_its_aspect_is_an_error_naming_the_object() {
        let mut objects = two_nodes().to_objects();
        for o in &mut objects {
            o.aspects.clear();
        }
        let e = Topology::from_objects(&objects).unwrap_err().to_string();
        assert!(e.contains("e2:1/1/") && e.contains("aspect"), "{e}");
    }

    #[test]
    fn an_unreadable_cell_is_left_out_and_the_other_nodes_kept() {
        let mut objects = two_nodes().to_objects();
        // The second node's only cell loses its aspect (as an LTE cell's would not parse).
        let cell = objects
            .iter()
            .position(|o| o.id.starts_with("e2:1/2/") && !o.aspects.is_empty())
            .unwrap();
        objects[cell].aspects.clear();
        let (t, skipped) = Topology::from_objects_skipping(&objects).unwrap();
        assert_eq!(skipped.len(), 1, "{skipped:?}");
        assert_eq!(
            t.nodes.len(),
            1,
            "the node left without a cell goes, the other stays"
        );
        assert_eq!(t.nodes[0].id, "e2:1/1");
        assert!(
            Topology::from_objects(&objects).is_err(),
            "the strict form refuses it"
        );
    }

    #[test]
    fn an_id_that_could_forge_a_log_line_is_left_out() {
        let mut t = two_nodes();
        t.nodes[1].id = "e2:1/2\nERROR forged".into();
        let (back, skipped) = Topology::from_objects_skipping(&t.to_objects()).unwrap();
        assert_eq!(back.nodes.len(), 1);
        assert_eq!(back.nodes[0].id, "e2:1/1");
        let said = skipped[0].to_string();
        assert!(
            said.contains("control characters") && !said.contains('\n'),
            "{said}"
        );
    }

    #[test]
    fn a_relation_listed_many_times_counts_once() {
        let mut t = two_nodes();
        // A cell with 1,000 neighbours, its `contains` relation listed 40,000 times.
        t.nodes[0].neighbours = (10..1010).map(|k| CgiText(cell_cgi(k))).collect();
        let mut objects = t.to_objects();
        let rel = objects
            .iter()
            .find(|o| matches!(&o.obj, Some(topo::object::Obj::Relation(_))))
            .cloned()
            .unwrap();
        objects.extend(std::iter::repeat_n(rel, 40_000));
        let (back, skipped) = Topology::from_objects_skipping(&objects).unwrap();
        assert!(skipped.is_empty());
        assert_eq!(back, Topology::from_objects(&t.to_objects()).unwrap());
        let n = &back.nodes[0];
        let mut unique = n.neighbours.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), n.neighbours.len(), "a neighbour listed twice");
    }
}
