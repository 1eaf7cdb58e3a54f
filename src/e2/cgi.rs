//! NR Cell Global Identities (TS 38.413 section 9.3.1.7), validated, and the table that
//! resolves them to the scenario's cells.
//!
//! Every scenario cell has an NR CGI: the one its `nr_cgi` key gives, or by default
//! [`cell_cgi`]'s numbering: PLMN 001-01 (MCC 001 is reserved for test networks by ITU-T
//! E.212) and NR cell identity `gnb_id << 14 | 1` with `gnb_id = 1 + cell index` (TS 38.413
//! section 9.3.1.7: a 22- to 32-bit gNB id in the leading bits of the 36-bit NCI; we use 22
//! bits, leaving 14 for the cell). Code that talks to E2 resolves CGIs through a
//! [`CellTable`] built from the scenario, never through the numbering.

use crate::policy::CellId;
use crate::scenario::Scenario;

/// The test PLMN 001-01 in TBCD (TS 38.413 section 9.3.3.5): MCC digits 0,0,1, MNC 0,1, filler F.
pub const TEST_PLMN: [u8; 3] = [0x00, 0xF1, 0x10];
/// Bits of the NR cell identity (TS 38.413 section 9.3.1.7).
pub const NCI_BITS: u32 = 36;
/// Bits of the gNB id we use (22, the minimum TS 38.413 allows).
pub const GNB_ID_BITS: u32 = 22;

/// A validated NR Cell Global Identity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cgi {
    /// PLMN identity, TBCD, 3 octets.
    pub plmn: [u8; 3],
    /// 36-bit NR cell identity.
    pub nci: u64,
}

/// Why an identity from the wire is not valid.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CgiError {
    /// The PLMN is not 3 octets.
    #[error("{field}: PLMN identity must be 3 octets, got {len}")]
    PlmnLength {
        /// Which field.
        field: &'static str,
        /// Its length.
        len: usize,
    },
    /// A PLMN nibble is not a decimal digit (only the MNC's third digit may be the filler F).
    #[error(
        "{field}: PLMN identity {plmn:02x?} is not TBCD (digits 0-9, filler F only as the MNC's third digit)"
    )]
    PlmnDigits {
        /// Which field.
        field: &'static str,
        /// The octets.
        plmn: Vec<u8>,
    },
    /// Text that is not `MCC-MNC-NCI`.
    #[error("{0:?} is not an NR CGI written MCC-MNC-NCI (e.g. 001-01-0x000004001)")]
    Text(String),
    /// The NCI does not fit in 36 bits.
    #[error("{field}: NR cell identity {nci:#x} does not fit in 36 bits")]
    NciRange {
        /// Which field.
        field: &'static str,
        /// The value.
        nci: u64,
    },
}

impl Cgi {
    /// A CGI from its parts: the PLMN must be TBCD (TS 38.413 section 9.3.3.5) and the NCI fit
    /// in 36 bits (section 9.3.1.7).
    pub fn new(plmn: [u8; 3], nci: u64) -> Result<Self, CgiError> {
        Cgi::checked(plmn, nci, "nr_cgi")
    }

    /// A CGI from a peer's PLMN octets and NCI; `field` names it in errors.
    pub fn from_octets(plmn: &[u8], nci: u64, field: &'static str) -> Result<Self, CgiError> {
        let plmn: [u8; 3] = plmn.try_into().map_err(|_| CgiError::PlmnLength {
            field,
            len: plmn.len(),
        })?;
        Cgi::checked(plmn, nci, field)
    }

    fn checked(plmn: [u8; 3], nci: u64, field: &'static str) -> Result<Self, CgiError> {
        // Octet 1: MCC2 MCC1; octet 2: MNC3 MCC3; octet 3: MNC2 MNC1.
        let digit = |n: u8| n <= 9;
        let ok = digit(plmn[0] & 0xF)
            && digit(plmn[0] >> 4)
            && digit(plmn[1] & 0xF)
            && (digit(plmn[1] >> 4) || plmn[1] >> 4 == 0xF)
            && digit(plmn[2] & 0xF)
            && digit(plmn[2] >> 4);
        if !ok {
            return Err(CgiError::PlmnDigits {
                field,
                plmn: plmn.to_vec(),
            });
        }
        if nci >> NCI_BITS != 0 {
            return Err(CgiError::NciRange { field, nci });
        }
        Ok(Cgi { plmn, nci })
    }

    /// Parses the [`Display`](std::fmt::Display) form `MCC-MNC-NCI` (NCI in hex, `0x`
    /// optional), e.g. `001-01-0x000004001`.
    pub fn parse(s: &str) -> Result<Self, CgiError> {
        let bad = || CgiError::Text(s.to_string());
        let mut it = s.splitn(3, '-');
        let (Some(mcc), Some(mnc), Some(nci)) = (it.next(), it.next(), it.next()) else {
            return Err(bad());
        };
        let digits =
            |d: &str, n: &[usize]| n.contains(&d.len()) && d.bytes().all(|b| b.is_ascii_digit());
        if !digits(mcc, &[3]) || !digits(mnc, &[2, 3]) {
            return Err(bad());
        }
        let d: Vec<u8> = mcc.bytes().chain(mnc.bytes()).map(|b| b - b'0').collect();
        let mnc3 = if mnc.len() == 3 { d[5] } else { 0xF };
        let plmn = [d[1] << 4 | d[0], mnc3 << 4 | d[2], d[4] << 4 | d[3]];
        let hex = nci.strip_prefix("0x").unwrap_or(nci);
        let nci = u64::from_str_radix(hex, 16).map_err(|_| bad())?;
        Cgi::new(plmn, nci)
    }

    /// The gNB id in the leading [`GNB_ID_BITS`] bits.
    pub fn gnb_id(self) -> u32 {
        (self.nci >> (NCI_BITS - GNB_ID_BITS)) as u32
    }
}

impl Cgi {
    /// The PLMN as `MCC-MNC`, e.g. `001-01`.
    pub fn plmn_string(&self) -> String {
        let p = self.plmn;
        let mcc = format!("{}{}{}", p[0] & 0xF, p[0] >> 4, p[1] & 0xF);
        let mnc = if p[1] >> 4 == 0xF {
            format!("{}{}", p[2] & 0xF, p[2] >> 4)
        } else {
            format!("{}{}{}", p[2] & 0xF, p[2] >> 4, p[1] >> 4)
        };
        format!("{mcc}-{mnc}")
    }
}

impl std::fmt::Display for Cgi {
    /// `MCC-MNC-NCI` with the NCI in hex, e.g. `001-01-0x000004001`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}-{:#011x}", self.plmn_string(), self.nci)
    }
}

impl serde::Serialize for Cgi {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for Cgi {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Cgi::parse(&s).map_err(serde::de::Error::custom)
    }
}

/// The default NR CGI of scenario cell `index` (see the module docs): what a cell without an
/// `nr_cgi` key gets.
pub fn cell_cgi(index: usize) -> Cgi {
    let gnb_id = 1 + index as u64;
    Cgi {
        plmn: TEST_PLMN,
        nci: (gnb_id << (NCI_BITS - GNB_ID_BITS)) | 1,
    }
}

/// The scenario's cells by NR CGI and back: built once from the scenario (its cells' `nr_cgi`
/// keys, or the default numbering), shared by every E2 adapter and the emulator.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CellTable {
    cgis: Vec<Cgi>,
    /// hashbrown's foldhash, not std's SipHash: six lookups per UE report (1.2 % of the
    /// xApp's CPU in SipHash at line rate).
    cells: hashbrown::HashMap<Cgi, CellId>,
}

impl CellTable {
    /// The table of `scenario`'s cells (validated scenarios have distinct CGIs).
    pub fn new(scenario: &Scenario) -> Self {
        CellTable::from_cgis(
            (0..scenario.cells.len())
                .map(|i| scenario.cell_nr_cgi(i))
                .collect(),
        )
    }

    /// The table of cells whose CGIs are `cgis`, by index (a repeated CGI resolves to its
    /// first cell).
    pub fn from_cgis(cgis: Vec<Cgi>) -> Self {
        let mut cells = hashbrown::HashMap::with_capacity(cgis.len());
        for (i, &c) in cgis.iter().enumerate() {
            cells.entry(c).or_insert(i);
        }
        CellTable { cgis, cells }
    }

    /// The default numbering ([`cell_cgi`]) for `n` cells.
    pub fn numbered(n: usize) -> Self {
        CellTable::from_cgis((0..n).map(cell_cgi).collect())
    }

    /// The cell of `cgi`, if the scenario has it.
    pub fn cell(&self, cgi: Cgi) -> Option<CellId> {
        self.cells.get(&cgi).copied()
    }

    /// The NR CGI of `cell`, a cell of this table (every cell id the xApp and the emulator
    /// hold comes from the same scenario: one out of range is a bug, and panics).
    pub fn cgi(&self, cell: CellId) -> Cgi {
        self.cgis[cell]
    }

    /// Cells in the table.
    pub fn len(&self) -> usize {
        self.cgis.len()
    }

    /// Whether it has no cell.
    pub fn is_empty(&self) -> bool {
        self.cgis.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_cgis_round_trip_through_the_table_and_are_distinct() {
        let t = CellTable::numbered(100);
        for i in 0..100 {
            let c = cell_cgi(i);
            assert_eq!(Cgi::new(c.plmn, c.nci), Ok(c));
            assert_eq!(t.cell(c), Some(i));
            assert_eq!(t.cgi(i), c);
            assert_eq!(c.gnb_id() as usize, i + 1);
        }
        assert_eq!(cell_cgi(0).to_string(), "001-01-0x000004001");
        assert_eq!(Cgi::parse("001-01-0x000004001"), Ok(cell_cgi(0)));
        assert_eq!(Cgi::parse(&cell_cgi(7).to_string()), Ok(cell_cgi(7)));
        let three = Cgi::parse("310-410-0x1").unwrap();
        assert_eq!(three.plmn_string(), "310-410");
        assert!(Cgi::parse("001-01").is_err() && Cgi::parse("1-01-0x1").is_err());
        // Outside the network, another PLMN, another cell of the gNB: not a scenario cell.
        let five = CellTable::numbered(5);
        assert_eq!(five.cell(cell_cgi(5)), None);
        let other_plmn = Cgi {
            plmn: [0x21, 0xf3, 0x54],
            ..cell_cgi(1)
        };
        assert_eq!(five.cell(other_plmn), None);
        let other_cell = Cgi {
            nci: cell_cgi(1).nci + 1,
            ..cell_cgi(1)
        };
        assert_eq!(five.cell(other_cell), None);
    }

    #[test]
    fn a_table_of_operator_cgis_resolves_them_and_not_the_default_numbering() {
        // A real network's cells: another PLMN, 32-bit gNB ids, several cells per gNB.
        let cgis: Vec<Cgi> = [
            "310-410-0x5153a0001",
            "310-410-0x5153a0002",
            "310-410-0x000d2c101",
        ]
        .iter()
        .map(|s| Cgi::parse(s).unwrap())
        .collect();
        let t = CellTable::from_cgis(cgis.clone());
        for (i, &c) in cgis.iter().enumerate() {
            assert_eq!(t.cell(c), Some(i));
            assert_eq!(t.cgi(i), c);
        }
        assert_eq!(
            t.cell(cell_cgi(0)),
            None,
            "the default numbering is not this network's"
        );
    }

    #[test]
    fn invalid_cgis_are_refused_with_the_field_named() {
        let e = Cgi::from_octets(&[0, 1], 1, "target_cell").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("target_cell: PLMN identity must be 3 octets")
        );
        assert!(matches!(
            Cgi::from_octets(&[0xA0, 0xF1, 0x10], 1, "x"),
            Err(CgiError::PlmnDigits { .. })
        ));
        assert!(matches!(
            Cgi::from_octets(&TEST_PLMN, 1 << 36, "x"),
            Err(CgiError::NciRange { .. })
        ));
    }

    #[test]
    fn cgis_serialise_as_their_text_form() {
        let j = serde_json::to_string(&cell_cgi(2)).unwrap();
        assert_eq!(j, "\"001-01-0x00000c001\"");
        assert_eq!(serde_json::from_str::<Cgi>(&j).unwrap(), cell_cgi(2));
        assert!(serde_json::from_str::<Cgi>("\"001-01\"").is_err());
    }
}
