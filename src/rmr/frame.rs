//! One RMR message as librmr's SI95 transport puts it on TCP (RMR 4.9.4, the version
//! O-RAN SC's Python xApp framework binds; layout in `docs/oran-sc/rmr-wire.md` §1-2).
//!
//! ```text
//! | transport header (50) | RMR header (len0 = 280) | trace (len1) | data1 (len2 = 4) | data2 (len3) | payload (plen) |
//! ```
//!
//! The transport header carries the frame's total length (itself included) twice: little-endian
//! at 0 (the word librmr reads), big-endian at 4, then `'$'` at 8 and zeros. The RMR header's
//! integers are big-endian except `flags` (written in host order by librmr: little-endian on
//! every platform it runs on). Strings are NUL-terminated in fixed fields.
//!
//! Errors come in two kinds ([`FrameError::ends_stream`]): a length that cannot delimit a frame
//! ends the connection (nothing after it can be trusted), while a frame whose length is sound
//! but whose contents are not is dropped alone, and the stream goes on.

use thiserror::Error;

/// Bytes of the SI95 transport header in front of every message (`TP_HDR_LEN`).
pub const TP_HDR_LEN: usize = 50;
/// Bytes of the version-3 RMR header (`sizeof(uta_mhdr_t)`, sent as `len0`).
pub const HDR_LEN: usize = 280;
/// Bytes of data1 librmr always sends (`len2`; byte 0 is the call id).
pub const D1_LEN: usize = 4;
/// Transaction id bytes (`RMR_MAX_XID`).
pub const XID_LEN: usize = 32;
/// MEID field bytes (`RMR_MAX_MEID`); at most 31 characters and a NUL.
pub const MEID_LEN: usize = 32;
/// Source field bytes (`RMR_MAX_SRC`, also `srcip`); at most 63 characters and a NUL.
pub const SRC_LEN: usize = 64;
/// The header version written (`RMR_MSG_VER`).
pub const RMR_VERSION: i32 = 3;
/// `sub_id` of a message that belongs to no subscription (`UNSET_SUBID`).
pub const SUB_ID_UNSET: i32 = -1;
/// `flags` bit of a call (`HFL_CALL_MSG`): the sender waits for the answer.
pub const FLAG_CALL: u32 = 0x04;
/// The size marker at transport header byte 8 (`TP_SZ_MARKER`).
const SZ_MARKER: u8 = b'$';

// Offsets in the RMR header (rmr_agnostic.h's uta_mhdr_t on LP64).
const OFF_MTYPE: usize = 0;
const OFF_PLEN: usize = 4;
const OFF_VER: usize = 8;
const OFF_XID: usize = 12;
const OFF_SRC: usize = 76;
const OFF_MEID: usize = 140;
const OFF_FLAGS: usize = 192;
const OFF_LEN0: usize = 196;
const OFF_LEN1: usize = 200;
const OFF_LEN2: usize = 204;
const OFF_LEN3: usize = 208;
const OFF_SUB_ID: usize = 212;
const OFF_SRCIP: usize = 216;

/// What was wrong with a frame.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum FrameError {
    /// The frame's length is shorter than the two headers: it cannot be delimited.
    #[error("RMR frame length {0} is shorter than the 330-byte headers")]
    TooShort(usize),
    /// The frame's length is over the configured limit (`rmr.max_message_bytes`).
    #[error("RMR frame of {len} bytes is over the {max}-byte limit (rmr.max_message_bytes)")]
    TooLong {
        /// The frame's length.
        len: usize,
        /// The limit.
        max: usize,
    },
    /// The header's section lengths or payload length do not fit the frame.
    #[error("RMR header inconsistent with its frame: {0}")]
    Inconsistent(String),
    /// A string field is not ASCII/UTF-8 text.
    #[error("RMR header field {0} is not text")]
    NotText(&'static str),
    /// A field to send is longer than its slot.
    #[error("RMR field {field} is {len} bytes, at most {max} fit")]
    FieldTooLong {
        /// The field.
        field: &'static str,
        /// Its length.
        len: usize,
        /// The most that fits (its slot less the NUL).
        max: usize,
    },
}

impl FrameError {
    /// True when the stream cannot go on after this error (the length did not delimit a frame).
    pub fn ends_stream(&self) -> bool {
        matches!(self, FrameError::TooShort(_) | FrameError::TooLong { .. })
    }
}

/// One RMR message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Message {
    /// Message type (`RIC_message_types.h`; [`crate::rmr::mtype`]).
    pub mtype: i32,
    /// Subscription id, [`SUB_ID_UNSET`] when none.
    pub sub_id: i32,
    /// Transaction id (32 raw bytes; librmr compares all of them).
    pub xid: [u8; XID_LEN],
    /// Managed element id: the E2 node's inventory name.
    pub meid: String,
    /// The sender's `host:port` (where a return-to-sender goes).
    pub src: String,
    /// The sender's `ip:port`.
    pub srcip: String,
    /// Header flags ([`FLAG_CALL`]).
    pub flags: u32,
    /// Trace data (opaque).
    pub trace: Vec<u8>,
    /// data1 (4 bytes on the wire; byte 0 the call id, 0 on a plain send).
    pub d1: [u8; D1_LEN],
    /// The payload (an E2AP PDU for the E2 types).
    pub payload: Vec<u8>,
}

impl Message {
    /// A plain message of `mtype` carrying `payload`: no subscription, no MEID, empty xid.
    pub fn new(mtype: i32, payload: Vec<u8>) -> Self {
        Message {
            mtype,
            sub_id: SUB_ID_UNSET,
            xid: [0; XID_LEN],
            meid: String::new(),
            src: String::new(),
            srcip: String::new(),
            flags: 0,
            trace: Vec::new(),
            d1: [0; D1_LEN],
            payload,
        }
    }

    /// The transaction id as text (up to its first NUL), lossy.
    pub fn xid_text(&self) -> String {
        let end = self.xid.iter().position(|&b| b == 0).unwrap_or(XID_LEN);
        String::from_utf8_lossy(&self.xid[..end]).into_owned()
    }

    /// Sets the transaction id from text (at most 32 bytes; longer is cut).
    pub fn set_xid(&mut self, xid: &str) {
        self.xid = [0; XID_LEN];
        let n = xid.len().min(XID_LEN);
        self.xid[..n].copy_from_slice(&xid.as_bytes()[..n]);
    }

    /// Bytes of this message on the wire.
    pub fn frame_len(&self) -> usize {
        TP_HDR_LEN + HDR_LEN + self.trace.len() + D1_LEN + self.payload.len()
    }

    /// Appends the frame of this message to `out`.
    pub fn encode_into(&self, out: &mut Vec<u8>) -> Result<(), FrameError> {
        check_field("meid", &self.meid, MEID_LEN)?;
        check_field("src", &self.src, SRC_LEN)?;
        check_field("srcip", &self.srcip, SRC_LEN)?;
        let total = self.frame_len();
        let total32 = u32::try_from(total).map_err(|_| FrameError::TooLong {
            len: total,
            max: i32::MAX as usize,
        })?;
        if total32 > i32::MAX as u32 {
            return Err(FrameError::TooLong {
                len: total,
                max: i32::MAX as usize,
            });
        }
        let start = out.len();
        out.resize(start + TP_HDR_LEN + HDR_LEN, 0);
        let tp = &mut out[start..start + TP_HDR_LEN];
        tp[0..4].copy_from_slice(&total32.to_le_bytes());
        tp[4..8].copy_from_slice(&total32.to_be_bytes());
        tp[8] = SZ_MARKER;
        let h = &mut out[start + TP_HDR_LEN..];
        put_i32(h, OFF_MTYPE, self.mtype);
        put_i32(h, OFF_PLEN, self.payload.len() as i32);
        put_i32(h, OFF_VER, RMR_VERSION);
        h[OFF_XID..OFF_XID + XID_LEN].copy_from_slice(&self.xid);
        h[OFF_SRC..OFF_SRC + self.src.len()].copy_from_slice(self.src.as_bytes());
        h[OFF_MEID..OFF_MEID + self.meid.len()].copy_from_slice(self.meid.as_bytes());
        h[OFF_FLAGS..OFF_FLAGS + 4].copy_from_slice(&self.flags.to_le_bytes());
        put_i32(h, OFF_LEN0, HDR_LEN as i32);
        put_i32(h, OFF_LEN1, self.trace.len() as i32);
        put_i32(h, OFF_LEN2, D1_LEN as i32);
        put_i32(h, OFF_LEN3, 0);
        put_i32(h, OFF_SUB_ID, self.sub_id);
        h[OFF_SRCIP..OFF_SRCIP + self.srcip.len()].copy_from_slice(self.srcip.as_bytes());
        out.extend_from_slice(&self.trace);
        out.extend_from_slice(&self.d1);
        out.extend_from_slice(&self.payload);
        Ok(())
    }

    /// The frame of this message.
    pub fn encode(&self) -> Result<Vec<u8>, FrameError> {
        let mut out = Vec::with_capacity(self.frame_len());
        self.encode_into(&mut out)?;
        Ok(out)
    }

    /// Decodes one whole frame (transport header included).
    pub fn decode(frame: &[u8], max_frame: usize) -> Result<Message, FrameError> {
        let head: &[u8; TP_HDR_LEN] = frame
            .get(..TP_HDR_LEN)
            .and_then(|h| h.try_into().ok())
            .ok_or(FrameError::TooShort(frame.len()))?;
        let len = frame_len(head, max_frame)?;
        if frame.len() != len {
            return Err(FrameError::Inconsistent(format!(
                "the transport header says {len} bytes, the frame has {}",
                frame.len()
            )));
        }
        Message::decode_body(&frame[TP_HDR_LEN..])
    }

    /// Decodes what follows the transport header (`body`: the frame's length less 50 bytes).
    pub fn decode_body(body: &[u8]) -> Result<Message, FrameError> {
        if body.len() < HDR_LEN {
            return Err(FrameError::TooShort(body.len() + TP_HDR_LEN));
        }
        let len = |off: usize, what: &str| -> Result<usize, FrameError> {
            let v = get_i32(body, off);
            usize::try_from(v)
                .map_err(|_| FrameError::Inconsistent(format!("{what} is negative ({v})")))
        };
        let len0 = len(OFF_LEN0, "len0 (header length)")?;
        let len1 = len(OFF_LEN1, "len1 (trace length)")?;
        let len2 = len(OFF_LEN2, "len2 (data1 length)")?;
        let len3 = len(OFF_LEN3, "len3 (data2 length)")?;
        let plen = len(OFF_PLEN, "plen (payload length)")?;
        if len0 < HDR_LEN {
            return Err(FrameError::Inconsistent(format!(
                "len0 {len0} is shorter than the {HDR_LEN}-byte version-3 header"
            )));
        }
        let payload_at = [len0, len1, len2, len3]
            .iter()
            .try_fold(0usize, |a, &b| a.checked_add(b))
            .filter(|&p| p <= body.len())
            .ok_or_else(|| {
                FrameError::Inconsistent(format!(
                    "header sections {len0}+{len1}+{len2}+{len3} exceed the {} bytes after the \
                     transport header",
                    body.len()
                ))
            })?;
        if body.len() - payload_at < plen {
            return Err(FrameError::Inconsistent(format!(
                "plen {plen} but {} payload bytes follow the header",
                body.len() - payload_at
            )));
        }
        let mut xid = [0u8; XID_LEN];
        xid.copy_from_slice(&body[OFF_XID..OFF_XID + XID_LEN]);
        let mut d1 = [0u8; D1_LEN];
        let d1_at = len0 + len1;
        let n = len2.min(D1_LEN);
        d1[..n].copy_from_slice(&body[d1_at..d1_at + n]);
        let ver = get_i32(body, OFF_VER);
        Ok(Message {
            mtype: get_i32(body, OFF_MTYPE),
            sub_id: get_i32(body, OFF_SUB_ID),
            xid,
            meid: text(body, OFF_MEID, MEID_LEN, "meid")?,
            src: text(body, OFF_SRC, SRC_LEN, "src")?,
            // Versions before 3 had no srcip (librmr reads it only above 2).
            srcip: if ver > 2 {
                text(body, OFF_SRCIP, SRC_LEN, "srcip")?
            } else {
                String::new()
            },
            flags: u32::from_le_bytes(
                body[OFF_FLAGS..OFF_FLAGS + 4]
                    .try_into()
                    .expect("4 bytes inside the checked header"),
            ),
            trace: body[len0..len0 + len1].to_vec(),
            d1,
            payload: body[payload_at..payload_at + plen].to_vec(),
        })
    }
}

/// The total frame length a transport header announces, checked against `max_frame`.
///
/// librmr reads the little-endian word (the big-endian copy only marks the format), so this
/// does too.
pub fn frame_len(head: &[u8; TP_HDR_LEN], max_frame: usize) -> Result<usize, FrameError> {
    let len = u32::from_le_bytes([head[0], head[1], head[2], head[3]]) as usize;
    if len > max_frame {
        return Err(FrameError::TooLong {
            len,
            max: max_frame,
        });
    }
    if len < TP_HDR_LEN + HDR_LEN {
        return Err(FrameError::TooShort(len));
    }
    Ok(len)
}

fn check_field(field: &'static str, v: &str, slot: usize) -> Result<(), FrameError> {
    if v.len() >= slot || v.as_bytes().contains(&0) {
        return Err(FrameError::FieldTooLong {
            field,
            len: v.len(),
            max: slot - 1,
        });
    }
    Ok(())
}

fn put_i32(h: &mut [u8], off: usize, v: i32) {
    h[off..off + 4].copy_from_slice(&v.to_be_bytes());
}

fn get_i32(h: &[u8], off: usize) -> i32 {
    i32::from_be_bytes([h[off], h[off + 1], h[off + 2], h[off + 3]])
}

fn text(h: &[u8], off: usize, slot: usize, field: &'static str) -> Result<String, FrameError> {
    let f = &h[off..off + slot];
    let end = f.iter().position(|&b| b == 0).unwrap_or(slot);
    std::str::from_utf8(&f[..end])
        .map(str::to_string)
        .map_err(|_| FrameError::NotText(field))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The health-check frame of `docs/oran-sc/rmr-wire.md` §2.3, which librmr 4.9.4 accepted.
    fn health_check() -> Message {
        Message {
            src: "xapp:4560".into(),
            srcip: "10.0.0.5:4560".into(),
            ..Message::new(100, b"ping".to_vec())
        }
    }

    #[test]
    fn a_health_check_encodes_to_the_bytes_librmr_accepted() {
        let f = health_check().encode().expect("fits");
        assert_eq!(f.len(), 338);
        assert_eq!(&f[..9], &[0x52, 1, 0, 0, 0, 0, 1, 0x52, b'$']);
        assert!(f[9..50].iter().all(|&b| b == 0));
        assert_eq!(&f[50..62], &[0, 0, 0, 100, 0, 0, 0, 4, 0, 0, 0, 3]);
        assert_eq!(&f[0x7e..0x87], b"xapp:4560");
        assert_eq!(&f[0xf6..0xfa], &[0, 0, 1, 0x18]);
        assert_eq!(&f[0x106..0x10a], &[0xff; 4]);
        assert_eq!(&f[0x10a..0x117], b"10.0.0.5:4560");
        assert_eq!(&f[0x14a..0x14e], &[0; 4]);
        assert_eq!(&f[0x14e..], b"ping");
    }

    #[test]
    fn a_frame_captured_from_librmr_decodes() {
        // librmr's own frame (§2.3 capture): junk in the transport header's unused bytes and
        // in data1[1..], which a reader must ignore.
        let mut m = Message {
            sub_id: 7,
            meid: "gnb-1".into(),
            src: "vm:4570".into(),
            srcip: "192.0.2.2:4570".into(),
            ..Message::new(12050, b"hello".to_vec())
        };
        m.set_xid("XID-1");
        let mut f = m.encode().expect("fits");
        f[13..20].copy_from_slice(&[0x7f, 0, 0, 0, 0x42, 0x49, 0x41]);
        f[0x14b] = 0x01;
        let got = Message::decode(&f, 1 << 20).expect("decodes");
        assert_eq!(got.mtype, 12050);
        assert_eq!(got.sub_id, 7);
        assert_eq!(got.xid_text(), "XID-1");
        assert_eq!(got.meid, "gnb-1");
        assert_eq!(got.src, "vm:4570");
        assert_eq!(got.payload, b"hello");
        assert_eq!(got.d1[0], 0, "a plain send has call id 0");
    }

    #[test]
    fn a_length_over_the_limit_ends_the_stream() {
        let f = health_check().encode().expect("fits");
        let e = Message::decode(&f, 300).expect_err("over the limit");
        assert!(matches!(e, FrameError::TooLong { len: 338, max: 300 }));
        assert!(e.ends_stream());
    }

    #[test]
    fn a_payload_length_past_the_frame_drops_the_frame_only() {
        let mut f = health_check().encode().expect("fits");
        f[50 + OFF_PLEN + 3] = 200;
        let e = Message::decode(&f, 1 << 20).expect_err("plen past the end");
        assert!(matches!(e, FrameError::Inconsistent(_)), "{e}");
        assert!(!e.ends_stream());
    }

    #[test]
    fn a_negative_section_length_is_named() {
        let mut f = health_check().encode().expect("fits");
        f[50 + OFF_LEN1..50 + OFF_LEN1 + 4].copy_from_slice(&(-4i32).to_be_bytes());
        let e = Message::decode(&f, 1 << 20).expect_err("negative len1");
        assert!(e.to_string().contains("len1"), "{e}");
    }

    #[test]
    fn a_meid_that_does_not_fit_is_refused_before_sending() {
        let m = Message {
            meid: "m".repeat(32),
            ..Message::new(12040, vec![])
        };
        assert!(matches!(
            m.encode(),
            Err(FrameError::FieldTooLong {
                field: "meid",
                max: 31,
                ..
            })
        ));
    }

    proptest! {
        #[test]
        fn every_message_round_trips(
            mtype in any::<i32>(), sub_id in any::<i32>(), xid in any::<[u8; 32]>(),
            meid in "[a-z0-9_]{0,31}", src in "[a-z0-9.:-]{0,63}", srcip in "[0-9.:]{0,63}",
            flags in any::<u32>(), trace in proptest::collection::vec(any::<u8>(), 0..40),
            call in any::<u8>(), payload in proptest::collection::vec(any::<u8>(), 0..3000),
        ) {
            let m = Message { mtype, sub_id, xid, meid, src, srcip, flags, trace,
                d1: [call, 0, 0, 0], payload };
            let f = m.encode().expect("fits");
            prop_assert_eq!(f.len(), m.frame_len());
            prop_assert_eq!(Message::decode(&f, usize::MAX).expect("decodes"), m);
        }

        #[test]
        fn any_bytes_after_a_sound_length_decode_or_error_without_panic(
            body in proptest::collection::vec(any::<u8>(), HDR_LEN..HDR_LEN + 600),
        ) {
            let _ = Message::decode_body(&body);
        }
    }
}
