#[allow(
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    unused,
    clippy::too_many_arguments
)]
pub mod e2_sm_common_ies {
    extern crate alloc;
    use core::borrow::Borrow;
    use rasn::prelude::*;
    use std::sync::LazyLock;
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "AMF-UE-NGAP-ID", value("0..=1099511627775"))]
    pub struct AMFUENGAPID(pub u64);
    #[doc = "   **************************************************************"]
    #[doc = "   IEs derived from 3GPP 38.413 (NGAP)"]
    #[doc = "   Extension fields removed and replaced with ..."]
    #[doc = "   **************************************************************"]
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct AMFPointer(pub FixedBitString<6usize>);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct AMFRegionID(pub FixedBitString<8usize>);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct AMFSetID(pub FixedBitString<10usize>);
    #[doc = " "]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = " E2SM Commmon IEs"]
    #[doc = " "]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum CGI {
        #[rasn(identifier = "nR-CGI")]
        nR_CGI(NRCGI),
        #[rasn(identifier = "eUTRA-CGI")]
        eUTRA_CGI(EUTRACGI),
    }
    impl From<NRCGI> for CGI {
        fn from(value: NRCGI) -> Self {
            Self::nR_CGI(value)
        }
    }
    impl From<EUTRACGI> for CGI {
        fn from(value: EUTRACGI) -> Self {
            Self::eUTRA_CGI(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum CoreCPID {
        fiveGC(GUAMI),
        ePC(GUMMEI),
    }
    impl From<GUAMI> for CoreCPID {
        fn from(value: GUAMI) -> Self {
            Self::fiveGC(value)
        }
    }
    impl From<GUMMEI> for CoreCPID {
        fn from(value: GUMMEI) -> Self {
            Self::ePC(value)
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "E-UTRA-ARFCN", value("0..=65535"))]
    pub struct EUTRAARFCN(pub u16);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "E-UTRA-PCI", value("0..=503", extensible))]
    pub struct EUTRAPCI(pub Integer);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "E-UTRA-TAC")]
    pub struct EUTRATAC(pub FixedOctetString<2usize>);
    #[doc = "   **************************************************************"]
    #[doc = "   IEs derived from 3GPP 36.423 (X2AP)"]
    #[doc = "   **************************************************************"]
    #[doc = "   Extension fields removed."]
    #[doc = "   GNB-ID renamed ENGNB-ID,"]
    #[doc = "   GlobalGNB-ID renamed GlobalenGNB-ID,"]
    #[doc = "   UE-X2AP-ID renamed ENB-UE-X2AP-ID"]
    #[doc = "   UE-X2AP-ID-Extension renamed ENB-UE-X2AP-ID-Extension"]
    #[doc = "   **************************************************************"]
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "EN-GNB-ID")]
    #[non_exhaustive]
    pub enum ENGNBID {
        #[rasn(size("22..=32"), identifier = "en-gNB-ID")]
        en_gNB_ID(BitString),
    }
    impl From<BitString> for ENGNBID {
        fn from(value: BitString) -> Self {
            Self::en_gNB_ID(value)
        }
    }
    #[doc = " **************************************************************"]
    #[doc = " 3GPP derived IEs"]
    #[doc = "   **************************************************************"]
    #[doc = "   NOTE:"]
    #[doc = "   - Extension fields removed and replaced with \"...\""]
    #[doc = "   - IE names modified across all extracts to use \"PLMNIdentity\""]
    #[doc = "   **************************************************************"]
    #[doc = "   IEs derived from 3GPP 36.413 (S1AP)"]
    #[doc = "   **************************************************************"]
    #[doc = "   **************************************************************"]
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "ENB-ID")]
    #[non_exhaustive]
    pub enum ENBID {
        #[rasn(size("20"), identifier = "macro-eNB-ID")]
        macro_eNB_ID(BitString),
        #[rasn(size("28"), identifier = "home-eNB-ID")]
        home_eNB_ID(BitString),
        #[rasn(extension_addition, size("18"), identifier = "short-Macro-eNB-ID")]
        short_Macro_eNB_ID(BitString),
        #[rasn(extension_addition, size("21"), identifier = "long-Macro-eNB-ID")]
        long_Macro_eNB_ID(BitString),
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "ENB-UE-X2AP-ID", value("0..=4095"))]
    pub struct ENBUEX2APID(pub u16);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "ENB-UE-X2AP-ID-Extension",
        value("0..=4095", extensible)
    )]
    pub struct ENBUEX2APIDExtension(pub Integer);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EUTRA-CGI")]
    #[non_exhaustive]
    pub struct EUTRACGI {
        #[rasn(identifier = "pLMNIdentity")]
        pub p_lmnidentity: PLMNIdentity,
        #[rasn(identifier = "eUTRACellIdentity")]
        pub e_utracell_identity: EUTRACellIdentity,
    }
    impl EUTRACGI {
        pub fn new(p_lmnidentity: PLMNIdentity, e_utracell_identity: EUTRACellIdentity) -> Self {
            Self {
                p_lmnidentity,
                e_utracell_identity,
            }
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct EUTRACellIdentity(pub FixedBitString<28usize>);
    #[doc = " **************************************************************"]
    #[doc = " IEs derived from 3GPP 38.473 (F1AP)"]
    #[doc = " **************************************************************"]
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "FiveGS-TAC")]
    pub struct FiveGSTAC(pub FixedOctetString<3usize>);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("0..=255", extensible))]
    pub struct FiveQI(pub Integer);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct FreqBandNrItem {
        #[rasn(value("1..=1024", extensible), identifier = "freqBandIndicatorNr")]
        pub freq_band_indicator_nr: Integer,
    }
    impl FreqBandNrItem {
        pub fn new(freq_band_indicator_nr: Integer) -> Self {
            Self {
                freq_band_indicator_nr,
            }
        }
    }
    #[doc = " **************************************************************"]
    #[doc = " IEs derived from 3GPP 38.463 (E1AP)"]
    #[doc = " **************************************************************"]
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "GNB-CU-CP-UE-E1AP-ID", value("0..=4294967295"))]
    pub struct GNBCUCPUEE1APID(pub u32);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "GNB-CU-UE-F1AP-ID", value("0..=4294967295"))]
    pub struct GNBCUUEF1APID(pub u32);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "GNB-CU-UP-ID", value("0..=68719476735"))]
    pub struct GNBCUUPID(pub u64);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "GNB-DU-ID", value("0..=68719476735"))]
    pub struct GNBDUID(pub u64);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "GNB-ID")]
    #[non_exhaustive]
    pub enum GNBID {
        #[rasn(size("22..=32"), identifier = "gNB-ID")]
        gNB_ID(BitString),
    }
    impl From<BitString> for GNBID {
        fn from(value: BitString) -> Self {
            Self::gNB_ID(value)
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct GUAMI {
        #[rasn(identifier = "pLMNIdentity")]
        pub p_lmnidentity: PLMNIdentity,
        #[rasn(identifier = "aMFRegionID")]
        pub a_mfregion_id: AMFRegionID,
        #[rasn(identifier = "aMFSetID")]
        pub a_mfset_id: AMFSetID,
        #[rasn(identifier = "aMFPointer")]
        pub a_mfpointer: AMFPointer,
    }
    impl GUAMI {
        pub fn new(
            p_lmnidentity: PLMNIdentity,
            a_mfregion_id: AMFRegionID,
            a_mfset_id: AMFSetID,
            a_mfpointer: AMFPointer,
        ) -> Self {
            Self {
                p_lmnidentity,
                a_mfregion_id,
                a_mfset_id,
                a_mfpointer,
            }
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct GUMMEI {
        #[rasn(identifier = "pLMN-Identity")]
        pub p_lmn_identity: PLMNIdentity,
        #[rasn(identifier = "mME-Group-ID")]
        pub m_me_group_id: MMEGroupID,
        #[rasn(identifier = "mME-Code")]
        pub m_me_code: MMECode,
    }
    impl GUMMEI {
        pub fn new(
            p_lmn_identity: PLMNIdentity,
            m_me_group_id: MMEGroupID,
            m_me_code: MMECode,
        ) -> Self {
            Self {
                p_lmn_identity,
                m_me_group_id,
                m_me_code,
            }
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "GlobalENB-ID")]
    #[non_exhaustive]
    pub struct GlobalENBID {
        #[rasn(identifier = "pLMNIdentity")]
        pub p_lmnidentity: PLMNIdentity,
        #[rasn(identifier = "eNB-ID")]
        pub e_nb_id: ENBID,
    }
    impl GlobalENBID {
        pub fn new(p_lmnidentity: PLMNIdentity, e_nb_id: ENBID) -> Self {
            Self {
                p_lmnidentity,
                e_nb_id,
            }
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "GlobalGNB-ID")]
    #[non_exhaustive]
    pub struct GlobalGNBID {
        #[rasn(identifier = "pLMNIdentity")]
        pub p_lmnidentity: PLMNIdentity,
        #[rasn(identifier = "gNB-ID")]
        pub g_nb_id: GNBID,
    }
    impl GlobalGNBID {
        pub fn new(p_lmnidentity: PLMNIdentity, g_nb_id: GNBID) -> Self {
            Self {
                p_lmnidentity,
                g_nb_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum GlobalNGRANNodeID {
        gNB(GlobalGNBID),
        #[rasn(identifier = "ng-eNB")]
        ng_eNB(GlobalNgENBID),
    }
    impl From<GlobalGNBID> for GlobalNGRANNodeID {
        fn from(value: GlobalGNBID) -> Self {
            Self::gNB(value)
        }
    }
    impl From<GlobalNgENBID> for GlobalNGRANNodeID {
        fn from(value: GlobalNgENBID) -> Self {
            Self::ng_eNB(value)
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "GlobalNgENB-ID")]
    #[non_exhaustive]
    pub struct GlobalNgENBID {
        #[rasn(identifier = "pLMNIdentity")]
        pub p_lmnidentity: PLMNIdentity,
        #[rasn(identifier = "ngENB-ID")]
        pub ng_enb_id: NgENBID,
    }
    impl GlobalNgENBID {
        pub fn new(p_lmnidentity: PLMNIdentity, ng_enb_id: NgENBID) -> Self {
            Self {
                p_lmnidentity,
                ng_enb_id,
            }
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "GlobalenGNB-ID")]
    #[non_exhaustive]
    pub struct GlobalenGNBID {
        #[rasn(identifier = "pLMN-Identity")]
        pub p_lmn_identity: PLMNIdentity,
        #[rasn(identifier = "en-gNB-ID")]
        pub en_g_nb_id: ENGNBID,
    }
    impl GlobalenGNBID {
        pub fn new(p_lmn_identity: PLMNIdentity, en_g_nb_id: ENGNBID) -> Self {
            Self {
                p_lmn_identity,
                en_g_nb_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum GroupID {
        fiveGC(FiveQI),
        ePC(QCI),
    }
    impl From<FiveQI> for GroupID {
        fn from(value: FiveQI) -> Self {
            Self::fiveGC(value)
        }
    }
    impl From<QCI> for GroupID {
        fn from(value: QCI) -> Self {
            Self::ePC(value)
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("1..=256", extensible))]
    pub struct IndexToRFSP(pub Integer);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum InterfaceMessageIDMessageType {
        initiatingMessage = 0,
        successfulOutcome = 1,
        unsuccessfulOutcome = 2,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "Interface-MessageID")]
    #[non_exhaustive]
    pub struct InterfaceMessageID {
        #[rasn(identifier = "interfaceProcedureID")]
        pub interface_procedure_id: Integer,
        #[rasn(identifier = "messageType")]
        pub message_type: InterfaceMessageIDMessageType,
    }
    impl InterfaceMessageID {
        pub fn new(
            interface_procedure_id: Integer,
            message_type: InterfaceMessageIDMessageType,
        ) -> Self {
            Self {
                interface_procedure_id,
                message_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-E1")]
    #[non_exhaustive]
    pub struct InterfaceIDE1 {
        #[rasn(identifier = "globalGNB-ID")]
        pub global_gnb_id: GlobalGNBID,
        #[rasn(identifier = "gNB-CU-UP-ID")]
        pub g_nb_cu_up_id: GNBCUUPID,
    }
    impl InterfaceIDE1 {
        pub fn new(global_gnb_id: GlobalGNBID, g_nb_cu_up_id: GNBCUUPID) -> Self {
            Self {
                global_gnb_id,
                g_nb_cu_up_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-F1")]
    #[non_exhaustive]
    pub struct InterfaceIDF1 {
        #[rasn(identifier = "globalGNB-ID")]
        pub global_gnb_id: GlobalGNBID,
        #[rasn(identifier = "gNB-DU-ID")]
        pub g_nb_du_id: GNBDUID,
    }
    impl InterfaceIDF1 {
        pub fn new(global_gnb_id: GlobalGNBID, g_nb_du_id: GNBDUID) -> Self {
            Self {
                global_gnb_id,
                g_nb_du_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-NG")]
    #[non_exhaustive]
    pub struct InterfaceIDNG {
        pub guami: GUAMI,
    }
    impl InterfaceIDNG {
        pub fn new(guami: GUAMI) -> Self {
            Self { guami }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-S1")]
    #[non_exhaustive]
    pub struct InterfaceIDS1 {
        #[rasn(identifier = "gUMMEI")]
        pub g_ummei: GUMMEI,
    }
    impl InterfaceIDS1 {
        pub fn new(g_ummei: GUMMEI) -> Self {
            Self { g_ummei }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-W1")]
    #[non_exhaustive]
    pub struct InterfaceIDW1 {
        #[rasn(identifier = "global-ng-eNB-ID")]
        pub global_ng_e_nb_id: GlobalNgENBID,
        #[rasn(identifier = "ng-eNB-DU-ID")]
        pub ng_e_nb_du_id: NGENBDUID,
    }
    impl InterfaceIDW1 {
        pub fn new(global_ng_e_nb_id: GlobalNgENBID, ng_e_nb_du_id: NGENBDUID) -> Self {
            Self {
                global_ng_e_nb_id,
                ng_e_nb_du_id,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum InterfaceIDX2NodeType {
        #[rasn(identifier = "global-eNB-ID")]
        global_eNB_ID(GlobalENBID),
        #[rasn(identifier = "global-en-gNB-ID")]
        global_en_gNB_ID(GlobalenGNBID),
    }
    impl From<GlobalENBID> for InterfaceIDX2NodeType {
        fn from(value: GlobalENBID) -> Self {
            Self::global_eNB_ID(value)
        }
    }
    impl From<GlobalenGNBID> for InterfaceIDX2NodeType {
        fn from(value: GlobalenGNBID) -> Self {
            Self::global_en_gNB_ID(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-X2")]
    #[non_exhaustive]
    pub struct InterfaceIDX2 {
        #[rasn(identifier = "nodeType")]
        pub node_type: InterfaceIDX2NodeType,
    }
    impl InterfaceIDX2 {
        pub fn new(node_type: InterfaceIDX2NodeType) -> Self {
            Self { node_type }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InterfaceID-Xn")]
    #[non_exhaustive]
    pub struct InterfaceIDXn {
        #[rasn(identifier = "global-NG-RAN-ID")]
        pub global_ng_ran_id: GlobalNGRANNodeID,
    }
    impl InterfaceIDXn {
        pub fn new(global_ng_ran_id: GlobalNGRANNodeID) -> Self {
            Self { global_ng_ran_id }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum InterfaceIdentifier {
        nG(InterfaceIDNG),
        xN(InterfaceIDXn),
        f1(InterfaceIDF1),
        e1(InterfaceIDE1),
        s1(InterfaceIDS1),
        x2(InterfaceIDX2),
        w1(InterfaceIDW1),
    }
    impl From<InterfaceIDNG> for InterfaceIdentifier {
        fn from(value: InterfaceIDNG) -> Self {
            Self::nG(value)
        }
    }
    impl From<InterfaceIDXn> for InterfaceIdentifier {
        fn from(value: InterfaceIDXn) -> Self {
            Self::xN(value)
        }
    }
    impl From<InterfaceIDF1> for InterfaceIdentifier {
        fn from(value: InterfaceIDF1) -> Self {
            Self::f1(value)
        }
    }
    impl From<InterfaceIDE1> for InterfaceIdentifier {
        fn from(value: InterfaceIDE1) -> Self {
            Self::e1(value)
        }
    }
    impl From<InterfaceIDS1> for InterfaceIdentifier {
        fn from(value: InterfaceIDS1) -> Self {
            Self::s1(value)
        }
    }
    impl From<InterfaceIDX2> for InterfaceIdentifier {
        fn from(value: InterfaceIDX2) -> Self {
            Self::x2(value)
        }
    }
    impl From<InterfaceIDW1> for InterfaceIdentifier {
        fn from(value: InterfaceIDW1) -> Self {
            Self::w1(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum InterfaceType {
        nG = 0,
        xn = 1,
        f1 = 2,
        e1 = 3,
        s1 = 4,
        x2 = 5,
        w1 = 6,
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "MME-Code")]
    pub struct MMECode(pub FixedOctetString<1usize>);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "MME-Group-ID")]
    pub struct MMEGroupID(pub FixedOctetString<2usize>);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "MME-UE-S1AP-ID", value("0..=4294967295"))]
    pub struct MMEUES1APID(pub u32);
    #[doc = " **************************************************************"]
    #[doc = " IEs derived from 3GPP 38.423 (XnAP)"]
    #[doc = " **************************************************************"]
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "NG-RANnodeUEXnAPID", value("0..=4294967295"))]
    pub struct NGRANnodeUEXnAPID(pub u32);
    #[doc = " **************************************************************"]
    #[doc = " IEs derived from 3GPP 37.473 (W1AP)"]
    #[doc = " **************************************************************"]
    #[doc = " copied from v16.3.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "NGENB-CU-UE-W1AP-ID", value("0..=4294967295"))]
    pub struct NGENBCUUEW1APID(pub u32);
    #[doc = " copied from v16.3.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "NGENB-DU-ID", value("0..=68719476735"))]
    pub struct NGENBDUID(pub u64);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "NR-ARFCN")]
    #[non_exhaustive]
    pub struct NRARFCN {
        #[rasn(value("0..=3279165"), identifier = "nRARFCN")]
        pub n_rarfcn: u32,
    }
    impl NRARFCN {
        pub fn new(n_rarfcn: u32) -> Self {
            Self { n_rarfcn }
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "NR-CGI")]
    #[non_exhaustive]
    pub struct NRCGI {
        #[rasn(identifier = "pLMNIdentity")]
        pub p_lmnidentity: PLMNIdentity,
        #[rasn(identifier = "nRCellIdentity")]
        pub n_rcell_identity: NRCellIdentity,
    }
    impl NRCGI {
        pub fn new(p_lmnidentity: PLMNIdentity, n_rcell_identity: NRCellIdentity) -> Self {
            Self {
                p_lmnidentity,
                n_rcell_identity,
            }
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "NR-PCI", value("0..=1007"))]
    pub struct NRPCI(pub u16);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct NRCellIdentity(pub FixedBitString<36usize>);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=32"), identifier = "NRFrequencyBand-List")]
    pub struct NRFrequencyBandList(pub SequenceOf<NRFrequencyBandItem>);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct NRFrequencyBandItem {
        #[rasn(value("1..=1024", extensible), identifier = "freqBandIndicatorNr")]
        pub freq_band_indicator_nr: Integer,
        #[rasn(identifier = "supportedSULBandList")]
        pub supported_sulband_list: SupportedSULBandList,
    }
    impl NRFrequencyBandItem {
        pub fn new(
            freq_band_indicator_nr: Integer,
            supported_sulband_list: SupportedSULBandList,
        ) -> Self {
            Self {
                freq_band_indicator_nr,
                supported_sulband_list,
            }
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct NRFrequencyInfo {
        #[rasn(identifier = "nrARFCN")]
        pub nr_arfcn: NRARFCN,
        #[rasn(identifier = "frequencyBand-List")]
        pub frequency_band_list: NRFrequencyBandList,
        #[rasn(identifier = "frequencyShift7p5khz")]
        pub frequency_shift7p5khz: Option<NRFrequencyShift7p5khz>,
    }
    impl NRFrequencyInfo {
        pub fn new(
            nr_arfcn: NRARFCN,
            frequency_band_list: NRFrequencyBandList,
            frequency_shift7p5khz: Option<NRFrequencyShift7p5khz>,
        ) -> Self {
            Self {
                nr_arfcn,
                frequency_band_list,
                frequency_shift7p5khz,
            }
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum NRFrequencyShift7p5khz {
        #[rasn(identifier = "false")]
        R_false = 0,
        #[rasn(identifier = "true")]
        R_true = 1,
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "NgENB-ID")]
    #[non_exhaustive]
    pub enum NgENBID {
        #[rasn(size("20"), identifier = "macroNgENB-ID")]
        macroNgENB_ID(BitString),
        #[rasn(size("18"), identifier = "shortMacroNgENB-ID")]
        shortMacroNgENB_ID(BitString),
        #[rasn(size("21"), identifier = "longMacroNgENB-ID")]
        longMacroNgENB_ID(BitString),
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct PLMNIdentity(pub FixedOctetString<3usize>);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("0..=255"))]
    pub struct QCI(pub u8);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum QoSID {
        fiveGC(FiveQI),
        ePC(QCI),
    }
    impl From<FiveQI> for QoSID {
        fn from(value: FiveQI) -> Self {
            Self::fiveGC(value)
        }
    }
    impl From<QCI> for QoSID {
        fn from(value: QCI) -> Self {
            Self::ePC(value)
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("0..=63", extensible))]
    pub struct QosFlowIdentifier(pub Integer);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct RANUEID(pub FixedOctetString<8usize>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANfunction-Name")]
    #[non_exhaustive]
    pub struct RANfunctionName {
        #[rasn(size("1..=150", extensible), identifier = "ranFunction-ShortName")]
        pub ran_function_short_name: PrintableString,
        #[rasn(size("1..=1000", extensible), identifier = "ranFunction-E2SM-OID")]
        pub ran_function_e2_sm_oid: PrintableString,
        #[rasn(size("1..=150", extensible), identifier = "ranFunction-Description")]
        pub ran_function_description: PrintableString,
        #[rasn(identifier = "ranFunction-Instance")]
        pub ran_function_instance: Option<Integer>,
    }
    impl RANfunctionName {
        pub fn new(
            ran_function_short_name: PrintableString,
            ran_function_e2_sm_oid: PrintableString,
            ran_function_description: PrintableString,
            ran_function_instance: Option<Integer>,
        ) -> Self {
            Self {
                ran_function_short_name,
                ran_function_e2_sm_oid,
                ran_function_description,
                ran_function_instance,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "RIC-Format-Type")]
    pub struct RICFormatType(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "RIC-Style-Name", size("1..=150", extensible))]
    pub struct RICStyleName(pub PrintableString);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, identifier = "RIC-Style-Type")]
    pub struct RICStyleType(pub Integer);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum RRCMessageIDRrcType {
        lTE(RRCclassLTE),
        nR(RRCclassNR),
    }
    impl From<RRCclassLTE> for RRCMessageIDRrcType {
        fn from(value: RRCclassLTE) -> Self {
            Self::lTE(value)
        }
    }
    impl From<RRCclassNR> for RRCMessageIDRrcType {
        fn from(value: RRCclassNR) -> Self {
            Self::nR(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RRC-MessageID")]
    #[non_exhaustive]
    pub struct RRCMessageID {
        #[rasn(identifier = "rrcType")]
        pub rrc_type: RRCMessageIDRrcType,
        #[rasn(identifier = "messageID")]
        pub message_id: Integer,
    }
    impl RRCMessageID {
        pub fn new(rrc_type: RRCMessageIDRrcType, message_id: Integer) -> Self {
            Self {
                rrc_type,
                message_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated, identifier = "RRCclass-LTE")]
    #[non_exhaustive]
    pub enum RRCclassLTE {
        #[rasn(identifier = "bCCH-BCH")]
        bCCH_BCH = 0,
        #[rasn(identifier = "bCCH-BCH-MBMS")]
        bCCH_BCH_MBMS = 1,
        #[rasn(identifier = "bCCH-DL-SCH")]
        bCCH_DL_SCH = 2,
        #[rasn(identifier = "bCCH-DL-SCH-BR")]
        bCCH_DL_SCH_BR = 3,
        #[rasn(identifier = "bCCH-DL-SCH-MBMS")]
        bCCH_DL_SCH_MBMS = 4,
        mCCH = 5,
        pCCH = 6,
        #[rasn(identifier = "dL-CCCH")]
        dL_CCCH = 7,
        #[rasn(identifier = "dL-DCCH")]
        dL_DCCH = 8,
        #[rasn(identifier = "uL-CCCH")]
        uL_CCCH = 9,
        #[rasn(identifier = "uL-DCCH")]
        uL_DCCH = 10,
        #[rasn(identifier = "sC-MCCH")]
        sC_MCCH = 11,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated, identifier = "RRCclass-NR")]
    #[non_exhaustive]
    pub enum RRCclassNR {
        #[rasn(identifier = "bCCH-BCH")]
        bCCH_BCH = 0,
        #[rasn(identifier = "bCCH-DL-SCH")]
        bCCH_DL_SCH = 1,
        #[rasn(identifier = "dL-CCCH")]
        dL_CCCH = 2,
        #[rasn(identifier = "dL-DCCH")]
        dL_DCCH = 3,
        pCCH = 4,
        #[rasn(identifier = "uL-CCCH")]
        uL_CCCH = 5,
        #[rasn(identifier = "uL-CCCH1")]
        uL_CCCH1 = 6,
        #[rasn(identifier = "uL-DCCH")]
        uL_DCCH = 7,
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "S-NSSAI")]
    #[non_exhaustive]
    pub struct SNSSAI {
        #[rasn(identifier = "sST")]
        pub s_st: SST,
        #[rasn(identifier = "sD")]
        pub s_d: Option<SD>,
    }
    impl SNSSAI {
        pub fn new(s_st: SST, s_d: Option<SD>) -> Self {
            Self { s_st, s_d }
        }
    }
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct SD(pub FixedOctetString<3usize>);
    #[doc = " copied from v16.2.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct SST(pub FixedOctetString<1usize>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "ServingCell-ARFCN")]
    #[non_exhaustive]
    pub enum ServingCellARFCN {
        nR(NRARFCN),
        eUTRA(EUTRAARFCN),
    }
    impl From<NRARFCN> for ServingCellARFCN {
        fn from(value: NRARFCN) -> Self {
            Self::nR(value)
        }
    }
    impl From<EUTRAARFCN> for ServingCellARFCN {
        fn from(value: EUTRAARFCN) -> Self {
            Self::eUTRA(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "ServingCell-PCI")]
    #[non_exhaustive]
    pub enum ServingCellPCI {
        nR(NRPCI),
        eUTRA(EUTRAPCI),
    }
    impl From<NRPCI> for ServingCellPCI {
        fn from(value: NRPCI) -> Self {
            Self::nR(value)
        }
    }
    impl From<EUTRAPCI> for ServingCellPCI {
        fn from(value: EUTRAPCI) -> Self {
            Self::eUTRA(value)
        }
    }
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("1..=256"))]
    pub struct SubscriberProfileIDforRFP(pub u16);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("0..=32"))]
    pub struct SupportedSULBandList(pub SequenceOf<SupportedSULFreqBandItem>);
    #[doc = " copied from v16.5.0"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct SupportedSULFreqBandItem {
        #[rasn(value("1..=1024", extensible), identifier = "freqBandIndicatorNr")]
        pub freq_band_indicator_nr: Integer,
    }
    impl SupportedSULFreqBandItem {
        pub fn new(freq_band_indicator_nr: Integer) -> Self {
            Self {
                freq_band_indicator_nr,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum UEID {
        #[rasn(identifier = "gNB-UEID")]
        gNB_UEID(UEIDGNB),
        #[rasn(identifier = "gNB-DU-UEID")]
        gNB_DU_UEID(UEIDGNBDU),
        #[rasn(identifier = "gNB-CU-UP-UEID")]
        gNB_CU_UP_UEID(UEIDGNBCUUP),
        #[rasn(identifier = "ng-eNB-UEID")]
        ng_eNB_UEID(UEIDNGENB),
        #[rasn(identifier = "ng-eNB-DU-UEID")]
        ng_eNB_DU_UEID(UEIDNGENBDU),
        #[rasn(identifier = "en-gNB-UEID")]
        en_gNB_UEID(UEIDENGNB),
        #[rasn(identifier = "eNB-UEID")]
        eNB_UEID(UEIDENB),
    }
    impl From<UEIDGNB> for UEID {
        fn from(value: UEIDGNB) -> Self {
            Self::gNB_UEID(value)
        }
    }
    impl From<UEIDGNBDU> for UEID {
        fn from(value: UEIDGNBDU) -> Self {
            Self::gNB_DU_UEID(value)
        }
    }
    impl From<UEIDGNBCUUP> for UEID {
        fn from(value: UEIDGNBCUUP) -> Self {
            Self::gNB_CU_UP_UEID(value)
        }
    }
    impl From<UEIDNGENB> for UEID {
        fn from(value: UEIDNGENB) -> Self {
            Self::ng_eNB_UEID(value)
        }
    }
    impl From<UEIDNGENBDU> for UEID {
        fn from(value: UEIDNGENBDU) -> Self {
            Self::ng_eNB_DU_UEID(value)
        }
    }
    impl From<UEIDENGNB> for UEID {
        fn from(value: UEIDENGNB) -> Self {
            Self::en_gNB_UEID(value)
        }
    }
    impl From<UEIDENB> for UEID {
        fn from(value: UEIDENB) -> Self {
            Self::eNB_UEID(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-EN-GNB")]
    #[non_exhaustive]
    pub struct UEIDENGNB {
        #[rasn(identifier = "m-eNB-UE-X2AP-ID")]
        pub m_e_nb_ue_x2_ap_id: ENBUEX2APID,
        #[rasn(identifier = "m-eNB-UE-X2AP-ID-Extension")]
        pub m_e_nb_ue_x2_ap_id_extension: Option<ENBUEX2APIDExtension>,
        #[rasn(identifier = "globalENB-ID")]
        pub global_enb_id: GlobalENBID,
        #[rasn(identifier = "gNB-CU-UE-F1AP-ID")]
        pub g_nb_cu_ue_f1_ap_id: Option<GNBCUUEF1APID>,
        #[rasn(identifier = "gNB-CU-CP-UE-E1AP-ID-List")]
        pub g_nb_cu_cp_ue_e1_ap_id_list: Option<UEIDGNBCUCPE1APIDList>,
        #[rasn(identifier = "ran-UEID")]
        pub ran_ueid: Option<RANUEID>,
    }
    impl UEIDENGNB {
        pub fn new(
            m_e_nb_ue_x2_ap_id: ENBUEX2APID,
            m_e_nb_ue_x2_ap_id_extension: Option<ENBUEX2APIDExtension>,
            global_enb_id: GlobalENBID,
            g_nb_cu_ue_f1_ap_id: Option<GNBCUUEF1APID>,
            g_nb_cu_cp_ue_e1_ap_id_list: Option<UEIDGNBCUCPE1APIDList>,
            ran_ueid: Option<RANUEID>,
        ) -> Self {
            Self {
                m_e_nb_ue_x2_ap_id,
                m_e_nb_ue_x2_ap_id_extension,
                global_enb_id,
                g_nb_cu_ue_f1_ap_id,
                g_nb_cu_cp_ue_e1_ap_id_list,
                ran_ueid,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-ENB")]
    #[non_exhaustive]
    pub struct UEIDENB {
        #[rasn(identifier = "mME-UE-S1AP-ID")]
        pub m_me_ue_s1_ap_id: MMEUES1APID,
        #[rasn(identifier = "gUMMEI")]
        pub g_ummei: GUMMEI,
        #[rasn(identifier = "m-eNB-UE-X2AP-ID")]
        pub m_e_nb_ue_x2_ap_id: Option<ENBUEX2APID>,
        #[rasn(identifier = "m-eNB-UE-X2AP-ID-Extension")]
        pub m_e_nb_ue_x2_ap_id_extension: Option<ENBUEX2APIDExtension>,
        #[rasn(identifier = "globalENB-ID")]
        pub global_enb_id: Option<GlobalENBID>,
    }
    impl UEIDENB {
        pub fn new(
            m_me_ue_s1_ap_id: MMEUES1APID,
            g_ummei: GUMMEI,
            m_e_nb_ue_x2_ap_id: Option<ENBUEX2APID>,
            m_e_nb_ue_x2_ap_id_extension: Option<ENBUEX2APIDExtension>,
            global_enb_id: Option<GlobalENBID>,
        ) -> Self {
            Self {
                m_me_ue_s1_ap_id,
                g_ummei,
                m_e_nb_ue_x2_ap_id,
                m_e_nb_ue_x2_ap_id_extension,
                global_enb_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-GNB")]
    #[non_exhaustive]
    pub struct UEIDGNB {
        #[rasn(identifier = "amf-UE-NGAP-ID")]
        pub amf_ue_ngap_id: AMFUENGAPID,
        pub guami: GUAMI,
        #[rasn(identifier = "gNB-CU-UE-F1AP-ID-List")]
        pub g_nb_cu_ue_f1_ap_id_list: Option<UEIDGNBCUF1APIDList>,
        #[rasn(identifier = "gNB-CU-CP-UE-E1AP-ID-List")]
        pub g_nb_cu_cp_ue_e1_ap_id_list: Option<UEIDGNBCUCPE1APIDList>,
        #[rasn(identifier = "ran-UEID")]
        pub ran_ueid: Option<RANUEID>,
        #[rasn(identifier = "m-NG-RAN-UE-XnAP-ID")]
        pub m_ng_ran_ue_xn_ap_id: Option<NGRANnodeUEXnAPID>,
        #[rasn(identifier = "globalGNB-ID")]
        pub global_gnb_id: Option<GlobalGNBID>,
        #[rasn(extension_addition, identifier = "globalNG-RANNode-ID")]
        pub global_ng_rannode_id: Option<GlobalNGRANNodeID>,
    }
    impl UEIDGNB {
        pub fn new(
            amf_ue_ngap_id: AMFUENGAPID,
            guami: GUAMI,
            g_nb_cu_ue_f1_ap_id_list: Option<UEIDGNBCUF1APIDList>,
            g_nb_cu_cp_ue_e1_ap_id_list: Option<UEIDGNBCUCPE1APIDList>,
            ran_ueid: Option<RANUEID>,
            m_ng_ran_ue_xn_ap_id: Option<NGRANnodeUEXnAPID>,
            global_gnb_id: Option<GlobalGNBID>,
            global_ng_rannode_id: Option<GlobalNGRANNodeID>,
        ) -> Self {
            Self {
                amf_ue_ngap_id,
                guami,
                g_nb_cu_ue_f1_ap_id_list,
                g_nb_cu_cp_ue_e1_ap_id_list,
                ran_ueid,
                m_ng_ran_ue_xn_ap_id,
                global_gnb_id,
                global_ng_rannode_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-GNB-CU-CP-E1AP-ID-Item")]
    #[non_exhaustive]
    pub struct UEIDGNBCUCPE1APIDItem {
        #[rasn(identifier = "gNB-CU-CP-UE-E1AP-ID")]
        pub g_nb_cu_cp_ue_e1_ap_id: GNBCUCPUEE1APID,
    }
    impl UEIDGNBCUCPE1APIDItem {
        pub fn new(g_nb_cu_cp_ue_e1_ap_id: GNBCUCPUEE1APID) -> Self {
            Self {
                g_nb_cu_cp_ue_e1_ap_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        size("1..=65535"),
        identifier = "UEID-GNB-CU-CP-E1AP-ID-List"
    )]
    pub struct UEIDGNBCUCPE1APIDList(pub SequenceOf<UEIDGNBCUCPE1APIDItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-GNB-CU-CP-F1AP-ID-Item")]
    #[non_exhaustive]
    pub struct UEIDGNBCUCPF1APIDItem {
        #[rasn(identifier = "gNB-CU-UE-F1AP-ID")]
        pub g_nb_cu_ue_f1_ap_id: GNBCUUEF1APID,
    }
    impl UEIDGNBCUCPF1APIDItem {
        pub fn new(g_nb_cu_ue_f1_ap_id: GNBCUUEF1APID) -> Self {
            Self {
                g_nb_cu_ue_f1_ap_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=4"), identifier = "UEID-GNB-CU-F1AP-ID-List")]
    pub struct UEIDGNBCUF1APIDList(pub SequenceOf<UEIDGNBCUCPF1APIDItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-GNB-CU-UP")]
    #[non_exhaustive]
    pub struct UEIDGNBCUUP {
        #[rasn(identifier = "gNB-CU-CP-UE-E1AP-ID")]
        pub g_nb_cu_cp_ue_e1_ap_id: GNBCUCPUEE1APID,
        #[rasn(identifier = "ran-UEID")]
        pub ran_ueid: Option<RANUEID>,
    }
    impl UEIDGNBCUUP {
        pub fn new(g_nb_cu_cp_ue_e1_ap_id: GNBCUCPUEE1APID, ran_ueid: Option<RANUEID>) -> Self {
            Self {
                g_nb_cu_cp_ue_e1_ap_id,
                ran_ueid,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-GNB-DU")]
    #[non_exhaustive]
    pub struct UEIDGNBDU {
        #[rasn(identifier = "gNB-CU-UE-F1AP-ID")]
        pub g_nb_cu_ue_f1_ap_id: GNBCUUEF1APID,
        #[rasn(identifier = "ran-UEID")]
        pub ran_ueid: Option<RANUEID>,
    }
    impl UEIDGNBDU {
        pub fn new(g_nb_cu_ue_f1_ap_id: GNBCUUEF1APID, ran_ueid: Option<RANUEID>) -> Self {
            Self {
                g_nb_cu_ue_f1_ap_id,
                ran_ueid,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-NG-ENB")]
    #[non_exhaustive]
    pub struct UEIDNGENB {
        #[rasn(identifier = "amf-UE-NGAP-ID")]
        pub amf_ue_ngap_id: AMFUENGAPID,
        pub guami: GUAMI,
        #[rasn(identifier = "ng-eNB-CU-UE-W1AP-ID")]
        pub ng_e_nb_cu_ue_w1_ap_id: Option<NGENBCUUEW1APID>,
        #[rasn(identifier = "m-NG-RAN-UE-XnAP-ID")]
        pub m_ng_ran_ue_xn_ap_id: Option<NGRANnodeUEXnAPID>,
        #[rasn(identifier = "globalNgENB-ID")]
        pub global_ng_enb_id: Option<GlobalNgENBID>,
        #[rasn(extension_addition, identifier = "globalNG-RANNode-ID")]
        pub global_ng_rannode_id: Option<GlobalNGRANNodeID>,
    }
    impl UEIDNGENB {
        pub fn new(
            amf_ue_ngap_id: AMFUENGAPID,
            guami: GUAMI,
            ng_e_nb_cu_ue_w1_ap_id: Option<NGENBCUUEW1APID>,
            m_ng_ran_ue_xn_ap_id: Option<NGRANnodeUEXnAPID>,
            global_ng_enb_id: Option<GlobalNgENBID>,
            global_ng_rannode_id: Option<GlobalNGRANNodeID>,
        ) -> Self {
            Self {
                amf_ue_ngap_id,
                guami,
                ng_e_nb_cu_ue_w1_ap_id,
                m_ng_ran_ue_xn_ap_id,
                global_ng_enb_id,
                global_ng_rannode_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEID-NG-ENB-DU")]
    #[non_exhaustive]
    pub struct UEIDNGENBDU {
        #[rasn(identifier = "ng-eNB-CU-UE-W1AP-ID")]
        pub ng_e_nb_cu_ue_w1_ap_id: NGENBCUUEW1APID,
    }
    impl UEIDNGENBDU {
        pub fn new(ng_e_nb_cu_ue_w1_ap_id: NGENBCUUEW1APID) -> Self {
            Self {
                ng_e_nb_cu_ue_w1_ap_id,
            }
        }
    }
    #[doc = " "]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = " Constants"]
    #[doc = " "]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    pub static MAX_E1_APID: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    #[doc = " IEs derived from 3GPP 36.423 (X2AP)"]
    pub static MAX_EARFCN: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAX_F1_APID: LazyLock<Integer> = LazyLock::new(|| Integer::from(4i128));
    #[doc = " IEs derived from 3GPP 38.473 (F1AP)"]
    pub static MAX_NRARFCN: LazyLock<Integer> = LazyLock::new(|| Integer::from(3279165i128));
    pub static MAXNOOF_NR_CELL_BANDS: LazyLock<Integer> = LazyLock::new(|| Integer::from(32i128));
}
#[allow(
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    unused,
    clippy::too_many_arguments
)]
pub mod e2_sm_kpm_ies {
    extern crate alloc;
    use super::e2_sm_common_ies::*;
    use core::borrow::Borrow;
    use rasn::prelude::*;
    use std::sync::LazyLock;
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("1..=65535", extensible))]
    pub struct BinIndex(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct BinRangeDefinition {
        #[rasn(identifier = "binRangeListX")]
        pub bin_range_list_x: BinRangeList,
        #[rasn(identifier = "binRangeListY")]
        pub bin_range_list_y: Option<BinRangeList>,
        #[rasn(identifier = "binRangeListZ")]
        pub bin_range_list_z: Option<BinRangeList>,
    }
    impl BinRangeDefinition {
        pub fn new(
            bin_range_list_x: BinRangeList,
            bin_range_list_y: Option<BinRangeList>,
            bin_range_list_z: Option<BinRangeList>,
        ) -> Self {
            Self {
                bin_range_list_x,
                bin_range_list_y,
                bin_range_list_z,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct BinRangeItem {
        #[rasn(identifier = "binIndex")]
        pub bin_index: BinIndex,
        #[rasn(identifier = "startValue")]
        pub start_value: BinRangeValue,
        #[rasn(identifier = "endValue")]
        pub end_value: BinRangeValue,
    }
    impl BinRangeItem {
        pub fn new(
            bin_index: BinIndex,
            start_value: BinRangeValue,
            end_value: BinRangeValue,
        ) -> Self {
            Self {
                bin_index,
                start_value,
                end_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct BinRangeList(pub SequenceOf<BinRangeItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum BinRangeValue {
        valueInt(Integer),
        valueReal(crate::e2::sm::real::AperReal),
    }
    impl From<Integer> for BinRangeValue {
        fn from(value: Integer) -> Self {
            Self::valueInt(value)
        }
    }
    impl From<crate::e2::sm::real::AperReal> for BinRangeValue {
        fn from(value: crate::e2::sm::real::AperReal) -> Self {
            Self::valueReal(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct DistMeasurementBinRangeItem {
        #[rasn(identifier = "measType")]
        pub meas_type: MeasurementType,
        #[rasn(identifier = "binRangeDef")]
        pub bin_range_def: BinRangeDefinition,
    }
    impl DistMeasurementBinRangeItem {
        pub fn new(meas_type: MeasurementType, bin_range_def: BinRangeDefinition) -> Self {
            Self {
                meas_type,
                bin_range_def,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct DistMeasurementBinRangeList(pub SequenceOf<DistMeasurementBinRangeItem>);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMKPMActionDefinitionActionDefinitionFormats {
        #[rasn(identifier = "actionDefinition-Format1")]
        actionDefinition_Format1(E2SMKPMActionDefinitionFormat1),
        #[rasn(identifier = "actionDefinition-Format2")]
        actionDefinition_Format2(E2SMKPMActionDefinitionFormat2),
        #[rasn(identifier = "actionDefinition-Format3")]
        actionDefinition_Format3(E2SMKPMActionDefinitionFormat3),
        #[rasn(extension_addition, identifier = "actionDefinition-Format4")]
        actionDefinition_Format4(E2SMKPMActionDefinitionFormat4),
        #[rasn(extension_addition, identifier = "actionDefinition-Format5")]
        actionDefinition_Format5(E2SMKPMActionDefinitionFormat5),
    }
    impl From<E2SMKPMActionDefinitionFormat1> for E2SMKPMActionDefinitionActionDefinitionFormats {
        fn from(value: E2SMKPMActionDefinitionFormat1) -> Self {
            Self::actionDefinition_Format1(value)
        }
    }
    impl From<E2SMKPMActionDefinitionFormat2> for E2SMKPMActionDefinitionActionDefinitionFormats {
        fn from(value: E2SMKPMActionDefinitionFormat2) -> Self {
            Self::actionDefinition_Format2(value)
        }
    }
    impl From<E2SMKPMActionDefinitionFormat3> for E2SMKPMActionDefinitionActionDefinitionFormats {
        fn from(value: E2SMKPMActionDefinitionFormat3) -> Self {
            Self::actionDefinition_Format3(value)
        }
    }
    impl From<E2SMKPMActionDefinitionFormat4> for E2SMKPMActionDefinitionActionDefinitionFormats {
        fn from(value: E2SMKPMActionDefinitionFormat4) -> Self {
            Self::actionDefinition_Format4(value)
        }
    }
    impl From<E2SMKPMActionDefinitionFormat5> for E2SMKPMActionDefinitionActionDefinitionFormats {
        fn from(value: E2SMKPMActionDefinitionFormat5) -> Self {
            Self::actionDefinition_Format5(value)
        }
    }
    #[doc = " **************************************************************"]
    #[doc = "   Action Definition OCTET STRING contents"]
    #[doc = " **************************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-ActionDefinition")]
    #[non_exhaustive]
    pub struct E2SMKPMActionDefinition {
        #[rasn(identifier = "ric-Style-Type")]
        pub ric_style_type: RICStyleType,
        #[rasn(identifier = "actionDefinition-formats")]
        pub action_definition_formats: E2SMKPMActionDefinitionActionDefinitionFormats,
    }
    impl E2SMKPMActionDefinition {
        pub fn new(
            ric_style_type: RICStyleType,
            action_definition_formats: E2SMKPMActionDefinitionActionDefinitionFormats,
        ) -> Self {
            Self {
                ric_style_type,
                action_definition_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-ActionDefinition-Format1")]
    #[non_exhaustive]
    pub struct E2SMKPMActionDefinitionFormat1 {
        #[rasn(identifier = "measInfoList")]
        pub meas_info_list: MeasurementInfoList,
        #[rasn(identifier = "granulPeriod")]
        pub granul_period: GranularityPeriod,
        #[rasn(identifier = "cellGlobalID")]
        pub cell_global_id: Option<CGI>,
        #[rasn(extension_addition, identifier = "distMeasBinRangeInfo")]
        pub dist_meas_bin_range_info: Option<DistMeasurementBinRangeList>,
    }
    impl E2SMKPMActionDefinitionFormat1 {
        pub fn new(
            meas_info_list: MeasurementInfoList,
            granul_period: GranularityPeriod,
            cell_global_id: Option<CGI>,
            dist_meas_bin_range_info: Option<DistMeasurementBinRangeList>,
        ) -> Self {
            Self {
                meas_info_list,
                granul_period,
                cell_global_id,
                dist_meas_bin_range_info,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-ActionDefinition-Format2")]
    #[non_exhaustive]
    pub struct E2SMKPMActionDefinitionFormat2 {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(identifier = "subscriptInfo")]
        pub subscript_info: E2SMKPMActionDefinitionFormat1,
    }
    impl E2SMKPMActionDefinitionFormat2 {
        pub fn new(ue_id: UEID, subscript_info: E2SMKPMActionDefinitionFormat1) -> Self {
            Self {
                ue_id,
                subscript_info,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-ActionDefinition-Format3")]
    #[non_exhaustive]
    pub struct E2SMKPMActionDefinitionFormat3 {
        #[rasn(identifier = "measCondList")]
        pub meas_cond_list: MeasurementCondList,
        #[rasn(identifier = "granulPeriod")]
        pub granul_period: GranularityPeriod,
        #[rasn(identifier = "cellGlobalID")]
        pub cell_global_id: Option<CGI>,
    }
    impl E2SMKPMActionDefinitionFormat3 {
        pub fn new(
            meas_cond_list: MeasurementCondList,
            granul_period: GranularityPeriod,
            cell_global_id: Option<CGI>,
        ) -> Self {
            Self {
                meas_cond_list,
                granul_period,
                cell_global_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-ActionDefinition-Format4")]
    #[non_exhaustive]
    pub struct E2SMKPMActionDefinitionFormat4 {
        #[rasn(identifier = "matchingUeCondList")]
        pub matching_ue_cond_list: MatchingUeCondPerSubList,
        #[rasn(identifier = "subscriptionInfo")]
        pub subscription_info: E2SMKPMActionDefinitionFormat1,
    }
    impl E2SMKPMActionDefinitionFormat4 {
        pub fn new(
            matching_ue_cond_list: MatchingUeCondPerSubList,
            subscription_info: E2SMKPMActionDefinitionFormat1,
        ) -> Self {
            Self {
                matching_ue_cond_list,
                subscription_info,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-ActionDefinition-Format5")]
    #[non_exhaustive]
    pub struct E2SMKPMActionDefinitionFormat5 {
        #[rasn(identifier = "matchingUEidList")]
        pub matching_ueid_list: MatchingUEidPerSubList,
        #[rasn(identifier = "subscriptionInfo")]
        pub subscription_info: E2SMKPMActionDefinitionFormat1,
    }
    impl E2SMKPMActionDefinitionFormat5 {
        pub fn new(
            matching_ueid_list: MatchingUEidPerSubList,
            subscription_info: E2SMKPMActionDefinitionFormat1,
        ) -> Self {
            Self {
                matching_ueid_list,
                subscription_info,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMKPMEventTriggerDefinitionEventDefinitionFormats {
        #[rasn(identifier = "eventDefinition-Format1")]
        eventDefinition_Format1(E2SMKPMEventTriggerDefinitionFormat1),
    }
    impl From<E2SMKPMEventTriggerDefinitionFormat1>
        for E2SMKPMEventTriggerDefinitionEventDefinitionFormats
    {
        fn from(value: E2SMKPMEventTriggerDefinitionFormat1) -> Self {
            Self::eventDefinition_Format1(value)
        }
    }
    #[doc = " **************************************************************"]
    #[doc = " E2SM-KPM Service Model IEs"]
    #[doc = " **************************************************************"]
    #[doc = " **************************************************************"]
    #[doc = "   Event Trigger Definition OCTET STRING contents"]
    #[doc = " **************************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-EventTriggerDefinition")]
    #[non_exhaustive]
    pub struct E2SMKPMEventTriggerDefinition {
        #[rasn(identifier = "eventDefinition-formats")]
        pub event_definition_formats: E2SMKPMEventTriggerDefinitionEventDefinitionFormats,
    }
    impl E2SMKPMEventTriggerDefinition {
        pub fn new(
            event_definition_formats: E2SMKPMEventTriggerDefinitionEventDefinitionFormats,
        ) -> Self {
            Self {
                event_definition_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-EventTriggerDefinition-Format1")]
    #[non_exhaustive]
    pub struct E2SMKPMEventTriggerDefinitionFormat1 {
        #[rasn(value("1..=4294967295"), identifier = "reportingPeriod")]
        pub reporting_period: u32,
    }
    impl E2SMKPMEventTriggerDefinitionFormat1 {
        pub fn new(reporting_period: u32) -> Self {
            Self { reporting_period }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMKPMIndicationHeaderIndicationHeaderFormats {
        #[rasn(identifier = "indicationHeader-Format1")]
        indicationHeader_Format1(E2SMKPMIndicationHeaderFormat1),
    }
    impl From<E2SMKPMIndicationHeaderFormat1> for E2SMKPMIndicationHeaderIndicationHeaderFormats {
        fn from(value: E2SMKPMIndicationHeaderFormat1) -> Self {
            Self::indicationHeader_Format1(value)
        }
    }
    #[doc = " **************************************************************"]
    #[doc = "   Indication Header OCTET STRING contents"]
    #[doc = " **************************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-IndicationHeader")]
    #[non_exhaustive]
    pub struct E2SMKPMIndicationHeader {
        #[rasn(identifier = "indicationHeader-formats")]
        pub indication_header_formats: E2SMKPMIndicationHeaderIndicationHeaderFormats,
    }
    impl E2SMKPMIndicationHeader {
        pub fn new(
            indication_header_formats: E2SMKPMIndicationHeaderIndicationHeaderFormats,
        ) -> Self {
            Self {
                indication_header_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-IndicationHeader-Format1")]
    #[non_exhaustive]
    pub struct E2SMKPMIndicationHeaderFormat1 {
        #[rasn(identifier = "colletStartTime")]
        pub collet_start_time: TimeStamp,
        #[rasn(size("0..=15", extensible), identifier = "fileFormatversion")]
        pub file_formatversion: Option<PrintableString>,
        #[rasn(size("0..=400", extensible), identifier = "senderName")]
        pub sender_name: Option<PrintableString>,
        #[rasn(size("0..=8", extensible), identifier = "senderType")]
        pub sender_type: Option<PrintableString>,
        #[rasn(size("0..=32", extensible), identifier = "vendorName")]
        pub vendor_name: Option<PrintableString>,
    }
    impl E2SMKPMIndicationHeaderFormat1 {
        pub fn new(
            collet_start_time: TimeStamp,
            file_formatversion: Option<PrintableString>,
            sender_name: Option<PrintableString>,
            sender_type: Option<PrintableString>,
            vendor_name: Option<PrintableString>,
        ) -> Self {
            Self {
                collet_start_time,
                file_formatversion,
                sender_name,
                sender_type,
                vendor_name,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMKPMIndicationMessageIndicationMessageFormats {
        #[rasn(identifier = "indicationMessage-Format1")]
        indicationMessage_Format1(E2SMKPMIndicationMessageFormat1),
        #[rasn(identifier = "indicationMessage-Format2")]
        indicationMessage_Format2(E2SMKPMIndicationMessageFormat2),
        #[rasn(extension_addition, identifier = "indicationMessage-Format3")]
        indicationMessage_Format3(E2SMKPMIndicationMessageFormat3),
    }
    impl From<E2SMKPMIndicationMessageFormat1> for E2SMKPMIndicationMessageIndicationMessageFormats {
        fn from(value: E2SMKPMIndicationMessageFormat1) -> Self {
            Self::indicationMessage_Format1(value)
        }
    }
    impl From<E2SMKPMIndicationMessageFormat2> for E2SMKPMIndicationMessageIndicationMessageFormats {
        fn from(value: E2SMKPMIndicationMessageFormat2) -> Self {
            Self::indicationMessage_Format2(value)
        }
    }
    impl From<E2SMKPMIndicationMessageFormat3> for E2SMKPMIndicationMessageIndicationMessageFormats {
        fn from(value: E2SMKPMIndicationMessageFormat3) -> Self {
            Self::indicationMessage_Format3(value)
        }
    }
    #[doc = " **************************************************************"]
    #[doc = "   Indication Message OCTET STRING contents"]
    #[doc = " **************************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-IndicationMessage")]
    #[non_exhaustive]
    pub struct E2SMKPMIndicationMessage {
        #[rasn(identifier = "indicationMessage-formats")]
        pub indication_message_formats: E2SMKPMIndicationMessageIndicationMessageFormats,
    }
    impl E2SMKPMIndicationMessage {
        pub fn new(
            indication_message_formats: E2SMKPMIndicationMessageIndicationMessageFormats,
        ) -> Self {
            Self {
                indication_message_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-IndicationMessage-Format1")]
    #[non_exhaustive]
    pub struct E2SMKPMIndicationMessageFormat1 {
        #[rasn(identifier = "measData")]
        pub meas_data: MeasurementData,
        #[rasn(identifier = "measInfoList")]
        pub meas_info_list: Option<MeasurementInfoList>,
        #[rasn(identifier = "granulPeriod")]
        pub granul_period: Option<GranularityPeriod>,
    }
    impl E2SMKPMIndicationMessageFormat1 {
        pub fn new(
            meas_data: MeasurementData,
            meas_info_list: Option<MeasurementInfoList>,
            granul_period: Option<GranularityPeriod>,
        ) -> Self {
            Self {
                meas_data,
                meas_info_list,
                granul_period,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-IndicationMessage-Format2")]
    #[non_exhaustive]
    pub struct E2SMKPMIndicationMessageFormat2 {
        #[rasn(identifier = "measData")]
        pub meas_data: MeasurementData,
        #[rasn(identifier = "measCondUEidList")]
        pub meas_cond_ueid_list: MeasurementCondUEidList,
        #[rasn(identifier = "granulPeriod")]
        pub granul_period: Option<GranularityPeriod>,
    }
    impl E2SMKPMIndicationMessageFormat2 {
        pub fn new(
            meas_data: MeasurementData,
            meas_cond_ueid_list: MeasurementCondUEidList,
            granul_period: Option<GranularityPeriod>,
        ) -> Self {
            Self {
                meas_data,
                meas_cond_ueid_list,
                granul_period,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-IndicationMessage-Format3")]
    #[non_exhaustive]
    pub struct E2SMKPMIndicationMessageFormat3 {
        #[rasn(identifier = "ueMeasReportList")]
        pub ue_meas_report_list: UEMeasurementReportList,
    }
    impl E2SMKPMIndicationMessageFormat3 {
        pub fn new(ue_meas_report_list: UEMeasurementReportList) -> Self {
            Self {
                ue_meas_report_list,
            }
        }
    }
    #[doc = " ***************************************************************"]
    #[doc = "   RAN Function Definition OCTET STRING contents"]
    #[doc = " ***************************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-KPM-RANfunction-Description")]
    #[non_exhaustive]
    pub struct E2SMKPMRANfunctionDescription {
        #[rasn(identifier = "ranFunction-Name")]
        pub ran_function_name: RANfunctionName,
        #[rasn(size("1..=63"), identifier = "ric-EventTriggerStyle-List")]
        pub ric_event_trigger_style_list: Option<SequenceOf<RICEventTriggerStyleItem>>,
        #[rasn(size("1..=63"), identifier = "ric-ReportStyle-List")]
        pub ric_report_style_list: Option<SequenceOf<RICReportStyleItem>>,
    }
    impl E2SMKPMRANfunctionDescription {
        pub fn new(
            ran_function_name: RANfunctionName,
            ric_event_trigger_style_list: Option<SequenceOf<RICEventTriggerStyleItem>>,
            ric_report_style_list: Option<SequenceOf<RICReportStyleItem>>,
        ) -> Self {
            Self {
                ran_function_name,
                ric_event_trigger_style_list,
                ric_report_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("1..=4294967295"))]
    pub struct GranularityPeriod(pub u32);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct LabelInfoItem {
        #[rasn(identifier = "measLabel")]
        pub meas_label: MeasurementLabel,
    }
    impl LabelInfoItem {
        pub fn new(meas_label: MeasurementLabel) -> Self {
            Self { meas_label }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=2147483647"))]
    pub struct LabelInfoList(pub SequenceOf<LabelInfoItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum LogicalOR {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MatchingCondItem {
        #[rasn(identifier = "matchingCondChoice")]
        pub matching_cond_choice: MatchingCondItemChoice,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl MatchingCondItem {
        pub fn new(
            matching_cond_choice: MatchingCondItemChoice,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                matching_cond_choice,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "MatchingCondItem-Choice")]
    #[non_exhaustive]
    pub enum MatchingCondItemChoice {
        measLabel(MeasurementLabel),
        testCondInfo(TestCondInfo),
    }
    impl From<MeasurementLabel> for MatchingCondItemChoice {
        fn from(value: MeasurementLabel) -> Self {
            Self::measLabel(value)
        }
    }
    impl From<TestCondInfo> for MatchingCondItemChoice {
        fn from(value: TestCondInfo) -> Self {
            Self::testCondInfo(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=32768"))]
    pub struct MatchingCondList(pub SequenceOf<MatchingCondItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MatchingUEidItem {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
    }
    impl MatchingUEidItem {
        pub fn new(ue_id: UEID) -> Self {
            Self { ue_id }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "MatchingUEidItem-PerGP")]
    #[non_exhaustive]
    pub struct MatchingUEidItemPerGP {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
    }
    impl MatchingUEidItemPerGP {
        pub fn new(ue_id: UEID) -> Self {
            Self { ue_id }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct MatchingUEidList(pub SequenceOf<MatchingUEidItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"), identifier = "MatchingUEidList-PerGP")]
    pub struct MatchingUEidListPerGP(pub SequenceOf<MatchingUEidItemPerGP>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct MatchingUEidPerGP(pub SequenceOf<MatchingUEidPerGPItem>);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MatchingUEidPerGPItemMatchedPerGPNoUEmatched {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum MatchingUEidPerGPItemMatchedPerGP {
        noUEmatched(MatchingUEidPerGPItemMatchedPerGPNoUEmatched),
        oneOrMoreUEmatched(MatchingUEidListPerGP),
    }
    impl From<MatchingUEidPerGPItemMatchedPerGPNoUEmatched> for MatchingUEidPerGPItemMatchedPerGP {
        fn from(value: MatchingUEidPerGPItemMatchedPerGPNoUEmatched) -> Self {
            Self::noUEmatched(value)
        }
    }
    impl From<MatchingUEidListPerGP> for MatchingUEidPerGPItemMatchedPerGP {
        fn from(value: MatchingUEidListPerGP) -> Self {
            Self::oneOrMoreUEmatched(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "MatchingUEidPerGP-Item")]
    #[non_exhaustive]
    pub struct MatchingUEidPerGPItem {
        #[rasn(identifier = "matchedPerGP")]
        pub matched_per_gp: MatchingUEidPerGPItemMatchedPerGP,
    }
    impl MatchingUEidPerGPItem {
        pub fn new(matched_per_gp: MatchingUEidPerGPItemMatchedPerGP) -> Self {
            Self { matched_per_gp }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MatchingUEidPerSubItem {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
    }
    impl MatchingUEidPerSubItem {
        pub fn new(ue_id: UEID) -> Self {
            Self { ue_id }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("2..=65535"))]
    pub struct MatchingUEidPerSubList(pub SequenceOf<MatchingUEidPerSubItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MatchingUeCondPerSubItem {
        #[rasn(identifier = "testCondInfo")]
        pub test_cond_info: TestCondInfo,
        #[rasn(extension_addition, identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl MatchingUeCondPerSubItem {
        pub fn new(test_cond_info: TestCondInfo, logical_or: Option<LogicalOR>) -> Self {
            Self {
                test_cond_info,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=32768"))]
    pub struct MatchingUeCondPerSubList(pub SequenceOf<MatchingUeCondPerSubItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MeasurementCondItem {
        #[rasn(identifier = "measType")]
        pub meas_type: MeasurementType,
        #[rasn(identifier = "matchingCond")]
        pub matching_cond: MatchingCondList,
        #[rasn(extension_addition, identifier = "binRangeDef")]
        pub bin_range_def: Option<BinRangeDefinition>,
    }
    impl MeasurementCondItem {
        pub fn new(
            meas_type: MeasurementType,
            matching_cond: MatchingCondList,
            bin_range_def: Option<BinRangeDefinition>,
        ) -> Self {
            Self {
                meas_type,
                matching_cond,
                bin_range_def,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct MeasurementCondList(pub SequenceOf<MeasurementCondItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MeasurementCondUEidItem {
        #[rasn(identifier = "measType")]
        pub meas_type: MeasurementType,
        #[rasn(identifier = "matchingCond")]
        pub matching_cond: MatchingCondList,
        #[rasn(identifier = "matchingUEidList")]
        pub matching_ueid_list: Option<MatchingUEidList>,
        #[rasn(extension_addition, identifier = "matchingUEidPerGP")]
        pub matching_ueid_per_gp: Option<MatchingUEidPerGP>,
    }
    impl MeasurementCondUEidItem {
        pub fn new(
            meas_type: MeasurementType,
            matching_cond: MatchingCondList,
            matching_ueid_list: Option<MatchingUEidList>,
            matching_ueid_per_gp: Option<MatchingUEidPerGP>,
        ) -> Self {
            Self {
                meas_type,
                matching_cond,
                matching_ueid_list,
                matching_ueid_per_gp,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct MeasurementCondUEidList(pub SequenceOf<MeasurementCondUEidItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct MeasurementData(pub SequenceOf<MeasurementDataItem>);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementDataItemIncompleteFlag {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MeasurementDataItem {
        #[rasn(identifier = "measRecord")]
        pub meas_record: MeasurementRecord,
        #[rasn(identifier = "incompleteFlag")]
        pub incomplete_flag: Option<MeasurementDataItemIncompleteFlag>,
    }
    impl MeasurementDataItem {
        pub fn new(
            meas_record: MeasurementRecord,
            incomplete_flag: Option<MeasurementDataItemIncompleteFlag>,
        ) -> Self {
            Self {
                meas_record,
                incomplete_flag,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "MeasurementInfo-Action-Item")]
    #[non_exhaustive]
    pub struct MeasurementInfoActionItem {
        #[rasn(identifier = "measName")]
        pub meas_name: MeasurementTypeName,
        #[rasn(identifier = "measID")]
        pub meas_id: Option<MeasurementTypeID>,
        #[rasn(extension_addition, identifier = "binRangeDef")]
        pub bin_range_def: Option<BinRangeDefinition>,
    }
    impl MeasurementInfoActionItem {
        pub fn new(
            meas_name: MeasurementTypeName,
            meas_id: Option<MeasurementTypeID>,
            bin_range_def: Option<BinRangeDefinition>,
        ) -> Self {
            Self {
                meas_name,
                meas_id,
                bin_range_def,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        size("1..=65535"),
        identifier = "MeasurementInfo-Action-List"
    )]
    pub struct MeasurementInfoActionList(pub SequenceOf<MeasurementInfoActionItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MeasurementInfoItem {
        #[rasn(identifier = "measType")]
        pub meas_type: MeasurementType,
        #[rasn(identifier = "labelInfoList")]
        pub label_info_list: LabelInfoList,
    }
    impl MeasurementInfoItem {
        pub fn new(meas_type: MeasurementType, label_info_list: LabelInfoList) -> Self {
            Self {
                meas_type,
                label_info_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct MeasurementInfoList(pub SequenceOf<MeasurementInfoItem>);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelNoLabel {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelSUM {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelPreLabelOverride {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelStartEndInd {
        start = 0,
        end = 1,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelMin {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelMax {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum MeasurementLabelAvg {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct MeasurementLabel {
        #[rasn(identifier = "noLabel")]
        pub no_label: Option<MeasurementLabelNoLabel>,
        #[rasn(identifier = "plmnID")]
        pub plmn_id: Option<PLMNIdentity>,
        #[rasn(identifier = "sliceID")]
        pub slice_id: Option<SNSSAI>,
        #[rasn(identifier = "fiveQI")]
        pub five_qi: Option<FiveQI>,
        #[rasn(identifier = "qFI")]
        pub q_fi: Option<QosFlowIdentifier>,
        #[rasn(identifier = "qCI")]
        pub q_ci: Option<QCI>,
        #[rasn(identifier = "qCImax")]
        pub q_cimax: Option<QCI>,
        #[rasn(identifier = "qCImin")]
        pub q_cimin: Option<QCI>,
        #[rasn(value("1..=15", extensible), identifier = "aRPmax")]
        pub a_rpmax: Option<Integer>,
        #[rasn(value("1..=15", extensible), identifier = "aRPmin")]
        pub a_rpmin: Option<Integer>,
        #[rasn(value("1..=65535", extensible), identifier = "bitrateRange")]
        pub bitrate_range: Option<Integer>,
        #[rasn(value("1..=65535", extensible), identifier = "layerMU-MIMO")]
        pub layer_mu_mimo: Option<Integer>,
        #[rasn(identifier = "sUM")]
        pub s_um: Option<MeasurementLabelSUM>,
        #[rasn(value("1..=65535", extensible), identifier = "distBinX")]
        pub dist_bin_x: Option<Integer>,
        #[rasn(value("1..=65535", extensible), identifier = "distBinY")]
        pub dist_bin_y: Option<Integer>,
        #[rasn(value("1..=65535", extensible), identifier = "distBinZ")]
        pub dist_bin_z: Option<Integer>,
        #[rasn(identifier = "preLabelOverride")]
        pub pre_label_override: Option<MeasurementLabelPreLabelOverride>,
        #[rasn(identifier = "startEndInd")]
        pub start_end_ind: Option<MeasurementLabelStartEndInd>,
        pub min: Option<MeasurementLabelMin>,
        pub max: Option<MeasurementLabelMax>,
        pub avg: Option<MeasurementLabelAvg>,
        #[rasn(
            extension_addition,
            value("1..=65535", extensible),
            identifier = "ssbIndex"
        )]
        pub ssb_index: Option<Integer>,
        #[rasn(
            extension_addition,
            value("1..=65535", extensible),
            identifier = "nonGoB-BFmode-Index"
        )]
        pub non_go_b_bfmode_index: Option<Integer>,
        #[rasn(
            extension_addition,
            value("1..=2", extensible),
            identifier = "mIMO-mode-Index"
        )]
        pub m_imo_mode_index: Option<Integer>,
    }
    impl MeasurementLabel {
        pub fn new(
            no_label: Option<MeasurementLabelNoLabel>,
            plmn_id: Option<PLMNIdentity>,
            slice_id: Option<SNSSAI>,
            five_qi: Option<FiveQI>,
            q_fi: Option<QosFlowIdentifier>,
            q_ci: Option<QCI>,
            q_cimax: Option<QCI>,
            q_cimin: Option<QCI>,
            a_rpmax: Option<Integer>,
            a_rpmin: Option<Integer>,
            bitrate_range: Option<Integer>,
            layer_mu_mimo: Option<Integer>,
            s_um: Option<MeasurementLabelSUM>,
            dist_bin_x: Option<Integer>,
            dist_bin_y: Option<Integer>,
            dist_bin_z: Option<Integer>,
            pre_label_override: Option<MeasurementLabelPreLabelOverride>,
            start_end_ind: Option<MeasurementLabelStartEndInd>,
            min: Option<MeasurementLabelMin>,
            max: Option<MeasurementLabelMax>,
            avg: Option<MeasurementLabelAvg>,
            ssb_index: Option<Integer>,
            non_go_b_bfmode_index: Option<Integer>,
            m_imo_mode_index: Option<Integer>,
        ) -> Self {
            Self {
                no_label,
                plmn_id,
                slice_id,
                five_qi,
                q_fi,
                q_ci,
                q_cimax,
                q_cimin,
                a_rpmax,
                a_rpmin,
                bitrate_range,
                layer_mu_mimo,
                s_um,
                dist_bin_x,
                dist_bin_y,
                dist_bin_z,
                pre_label_override,
                start_end_ind,
                min,
                max,
                avg,
                ssb_index,
                non_go_b_bfmode_index,
                m_imo_mode_index,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=2147483647"))]
    pub struct MeasurementRecord(pub SequenceOf<MeasurementRecordItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum MeasurementRecordItem {
        #[rasn(value("0..=4294967295"))]
        integer(u32),
        real(crate::e2::sm::real::AperReal),
        noValue(()),
    }
    impl From<u32> for MeasurementRecordItem {
        fn from(value: u32) -> Self {
            Self::integer(value)
        }
    }
    impl From<crate::e2::sm::real::AperReal> for MeasurementRecordItem {
        fn from(value: crate::e2::sm::real::AperReal) -> Self {
            Self::real(value)
        }
    }
    impl From<()> for MeasurementRecordItem {
        fn from(value: ()) -> Self {
            Self::noValue(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum MeasurementType {
        measName(MeasurementTypeName),
        measID(MeasurementTypeID),
    }
    impl From<MeasurementTypeName> for MeasurementType {
        fn from(value: MeasurementTypeName) -> Self {
            Self::measName(value)
        }
    }
    impl From<MeasurementTypeID> for MeasurementType {
        fn from(value: MeasurementTypeID) -> Self {
            Self::measID(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, value("1..=65536", extensible))]
    pub struct MeasurementTypeID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=150", extensible))]
    pub struct MeasurementTypeName(pub PrintableString);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RIC-EventTriggerStyle-Item")]
    #[non_exhaustive]
    pub struct RICEventTriggerStyleItem {
        #[rasn(identifier = "ric-EventTriggerStyle-Type")]
        pub ric_event_trigger_style_type: RICStyleType,
        #[rasn(identifier = "ric-EventTriggerStyle-Name")]
        pub ric_event_trigger_style_name: RICStyleName,
        #[rasn(identifier = "ric-EventTriggerFormat-Type")]
        pub ric_event_trigger_format_type: RICFormatType,
    }
    impl RICEventTriggerStyleItem {
        pub fn new(
            ric_event_trigger_style_type: RICStyleType,
            ric_event_trigger_style_name: RICStyleName,
            ric_event_trigger_format_type: RICFormatType,
        ) -> Self {
            Self {
                ric_event_trigger_style_type,
                ric_event_trigger_style_name,
                ric_event_trigger_format_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RIC-ReportStyle-Item")]
    #[non_exhaustive]
    pub struct RICReportStyleItem {
        #[rasn(identifier = "ric-ReportStyle-Type")]
        pub ric_report_style_type: RICStyleType,
        #[rasn(identifier = "ric-ReportStyle-Name")]
        pub ric_report_style_name: RICStyleName,
        #[rasn(identifier = "ric-ActionFormat-Type")]
        pub ric_action_format_type: RICFormatType,
        #[rasn(identifier = "measInfo-Action-List")]
        pub meas_info_action_list: MeasurementInfoActionList,
        #[rasn(identifier = "ric-IndicationHeaderFormat-Type")]
        pub ric_indication_header_format_type: RICFormatType,
        #[rasn(identifier = "ric-IndicationMessageFormat-Type")]
        pub ric_indication_message_format_type: RICFormatType,
    }
    impl RICReportStyleItem {
        pub fn new(
            ric_report_style_type: RICStyleType,
            ric_report_style_name: RICStyleName,
            ric_action_format_type: RICFormatType,
            meas_info_action_list: MeasurementInfoActionList,
            ric_indication_header_format_type: RICFormatType,
            ric_indication_message_format_type: RICFormatType,
        ) -> Self {
            Self {
                ric_report_style_type,
                ric_report_style_name,
                ric_action_format_type,
                meas_info_action_list,
                ric_indication_header_format_type,
                ric_indication_message_format_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated, identifier = "TestCond-Expression")]
    #[non_exhaustive]
    pub enum TestCondExpression {
        equal = 0,
        greaterthan = 1,
        lessthan = 2,
        contains = 3,
        present = 4,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeGBR {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeAMBR {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeIsStat {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeIsCatM {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeRSRP {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeRSRQ {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeUlRSRP {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeCQI {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeFiveQI {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeQCI {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum TestCondTypeSNSSAI {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "TestCond-Type")]
    #[non_exhaustive]
    pub enum TestCondType {
        gBR(TestCondTypeGBR),
        aMBR(TestCondTypeAMBR),
        isStat(TestCondTypeIsStat),
        isCatM(TestCondTypeIsCatM),
        rSRP(TestCondTypeRSRP),
        rSRQ(TestCondTypeRSRQ),
        #[rasn(extension_addition, identifier = "ul-rSRP")]
        ul_rSRP(TestCondTypeUlRSRP),
        #[rasn(extension_addition)]
        cQI(TestCondTypeCQI),
        #[rasn(extension_addition)]
        fiveQI(TestCondTypeFiveQI),
        #[rasn(extension_addition)]
        qCI(TestCondTypeQCI),
        #[rasn(extension_addition)]
        sNSSAI(TestCondTypeSNSSAI),
    }
    impl From<TestCondTypeGBR> for TestCondType {
        fn from(value: TestCondTypeGBR) -> Self {
            Self::gBR(value)
        }
    }
    impl From<TestCondTypeAMBR> for TestCondType {
        fn from(value: TestCondTypeAMBR) -> Self {
            Self::aMBR(value)
        }
    }
    impl From<TestCondTypeIsStat> for TestCondType {
        fn from(value: TestCondTypeIsStat) -> Self {
            Self::isStat(value)
        }
    }
    impl From<TestCondTypeIsCatM> for TestCondType {
        fn from(value: TestCondTypeIsCatM) -> Self {
            Self::isCatM(value)
        }
    }
    impl From<TestCondTypeRSRP> for TestCondType {
        fn from(value: TestCondTypeRSRP) -> Self {
            Self::rSRP(value)
        }
    }
    impl From<TestCondTypeRSRQ> for TestCondType {
        fn from(value: TestCondTypeRSRQ) -> Self {
            Self::rSRQ(value)
        }
    }
    impl From<TestCondTypeUlRSRP> for TestCondType {
        fn from(value: TestCondTypeUlRSRP) -> Self {
            Self::ul_rSRP(value)
        }
    }
    impl From<TestCondTypeCQI> for TestCondType {
        fn from(value: TestCondTypeCQI) -> Self {
            Self::cQI(value)
        }
    }
    impl From<TestCondTypeFiveQI> for TestCondType {
        fn from(value: TestCondTypeFiveQI) -> Self {
            Self::fiveQI(value)
        }
    }
    impl From<TestCondTypeQCI> for TestCondType {
        fn from(value: TestCondTypeQCI) -> Self {
            Self::qCI(value)
        }
    }
    impl From<TestCondTypeSNSSAI> for TestCondType {
        fn from(value: TestCondTypeSNSSAI) -> Self {
            Self::sNSSAI(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "TestCond-Value")]
    #[non_exhaustive]
    pub enum TestCondValue {
        valueInt(Integer),
        valueEnum(Integer),
        valueBool(bool),
        valueBitS(BitString),
        valueOctS(OctetString),
        valuePrtS(PrintableString),
        #[rasn(extension_addition)]
        valueReal(crate::e2::sm::real::AperReal),
    }
    impl From<bool> for TestCondValue {
        fn from(value: bool) -> Self {
            Self::valueBool(value)
        }
    }
    impl From<BitString> for TestCondValue {
        fn from(value: BitString) -> Self {
            Self::valueBitS(value)
        }
    }
    impl From<OctetString> for TestCondValue {
        fn from(value: OctetString) -> Self {
            Self::valueOctS(value)
        }
    }
    impl From<PrintableString> for TestCondValue {
        fn from(value: PrintableString) -> Self {
            Self::valuePrtS(value)
        }
    }
    impl From<crate::e2::sm::real::AperReal> for TestCondValue {
        fn from(value: crate::e2::sm::real::AperReal) -> Self {
            Self::valueReal(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct TestCondInfo {
        #[rasn(identifier = "testType")]
        pub test_type: TestCondType,
        #[rasn(identifier = "testExpr")]
        pub test_expr: Option<TestCondExpression>,
        #[rasn(identifier = "testValue")]
        pub test_value: Option<TestCondValue>,
    }
    impl TestCondInfo {
        pub fn new(
            test_type: TestCondType,
            test_expr: Option<TestCondExpression>,
            test_value: Option<TestCondValue>,
        ) -> Self {
            Self {
                test_type,
                test_expr,
                test_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate)]
    pub struct TimeStamp(pub FixedOctetString<8usize>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags)]
    #[non_exhaustive]
    pub struct UEMeasurementReportItem {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(identifier = "measReport")]
        pub meas_report: E2SMKPMIndicationMessageFormat1,
    }
    impl UEMeasurementReportItem {
        pub fn new(ue_id: UEID, meas_report: E2SMKPMIndicationMessageFormat1) -> Self {
            Self { ue_id, meas_report }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"))]
    pub struct UEMeasurementReportList(pub SequenceOf<UEMeasurementReportItem>);
    pub static MAXNOOF_BIN: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    #[doc = " **************************************************************"]
    #[doc = "   Lists"]
    #[doc = " **************************************************************"]
    pub static MAXNOOF_CELLS: LazyLock<Integer> = LazyLock::new(|| Integer::from(16384i128));
    pub static MAXNOOF_CONDITION_INFO: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(32768i128));
    pub static MAXNOOF_CONDITION_INFO_PER_SUB: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(32768i128));
    pub static MAXNOOF_LABEL_INFO: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(2147483647i128));
    pub static MAXNOOF_MEASUREMENT_INFO: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_MEASUREMENT_RECORD: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_MEASUREMENT_VALUE: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(2147483647i128));
    pub static MAXNOOF_RICSTYLES: LazyLock<Integer> = LazyLock::new(|| Integer::from(63i128));
    pub static MAXNOOF_UEID: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_UEIDPER_SUB: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_UEMEAS_REPORT: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
}
