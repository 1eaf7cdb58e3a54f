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
pub mod e2_sm_rc_ies {
    extern crate alloc;
    use super::e2_sm_common_ies::*;
    use core::borrow::Borrow;
    use rasn::prelude::*;
    use std::sync::LazyLock;
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "CallProcessBreakpoint-RANParameter-Item")]
    #[non_exhaustive]
    pub struct CallProcessBreakpointRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl CallProcessBreakpointRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "CellIdentification-RANParameter-Item")]
    #[non_exhaustive]
    pub struct CellIdentificationRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl CellIdentificationRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "ControlAction-RANParameter-Item")]
    #[non_exhaustive]
    pub struct ControlActionRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl ControlActionRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "ControlOutcome-RANParameter-Item")]
    #[non_exhaustive]
    pub struct ControlOutcomeRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl ControlOutcomeRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCActionDefinitionRicActionDefinitionFormats {
        #[rasn(identifier = "actionDefinition-Format1")]
        actionDefinition_Format1(E2SMRCActionDefinitionFormat1),
        #[rasn(identifier = "actionDefinition-Format2")]
        actionDefinition_Format2(E2SMRCActionDefinitionFormat2),
        #[rasn(identifier = "actionDefinition-Format3")]
        actionDefinition_Format3(E2SMRCActionDefinitionFormat3),
        #[rasn(extension_addition, identifier = "actionDefinition-Format4")]
        actionDefinition_Format4(E2SMRCActionDefinitionFormat4),
    }
    impl From<E2SMRCActionDefinitionFormat1> for E2SMRCActionDefinitionRicActionDefinitionFormats {
        fn from(value: E2SMRCActionDefinitionFormat1) -> Self {
            Self::actionDefinition_Format1(value)
        }
    }
    impl From<E2SMRCActionDefinitionFormat2> for E2SMRCActionDefinitionRicActionDefinitionFormats {
        fn from(value: E2SMRCActionDefinitionFormat2) -> Self {
            Self::actionDefinition_Format2(value)
        }
    }
    impl From<E2SMRCActionDefinitionFormat3> for E2SMRCActionDefinitionRicActionDefinitionFormats {
        fn from(value: E2SMRCActionDefinitionFormat3) -> Self {
            Self::actionDefinition_Format3(value)
        }
    }
    impl From<E2SMRCActionDefinitionFormat4> for E2SMRCActionDefinitionRicActionDefinitionFormats {
        fn from(value: E2SMRCActionDefinitionFormat4) -> Self {
            Self::actionDefinition_Format4(value)
        }
    }
    #[doc = " ***************************************************"]
    #[doc = " Action Definition OCTET STRING contents"]
    #[doc = " ***************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinition {
        #[rasn(identifier = "ric-Style-Type")]
        pub ric_style_type: RICStyleType,
        #[rasn(identifier = "ric-actionDefinition-formats")]
        pub ric_action_definition_formats: E2SMRCActionDefinitionRicActionDefinitionFormats,
    }
    impl E2SMRCActionDefinition {
        pub fn new(
            ric_style_type: RICStyleType,
            ric_action_definition_formats: E2SMRCActionDefinitionRicActionDefinitionFormats,
        ) -> Self {
            Self {
                ric_style_type,
                ric_action_definition_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat1 {
        #[rasn(size("1..=65535"), identifier = "ranP-ToBeReported-List")]
        pub ran_p_to_be_reported_list: SequenceOf<E2SMRCActionDefinitionFormat1Item>,
    }
    impl E2SMRCActionDefinitionFormat1 {
        pub fn new(
            ran_p_to_be_reported_list: SequenceOf<E2SMRCActionDefinitionFormat1Item>,
        ) -> Self {
            Self {
                ran_p_to_be_reported_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format1-Item")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat1Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl E2SMRCActionDefinitionFormat1Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat2 {
        #[rasn(size("1..=65535"), identifier = "ric-PolicyConditions-List")]
        pub ric_policy_conditions_list: SequenceOf<E2SMRCActionDefinitionFormat2Item>,
    }
    impl E2SMRCActionDefinitionFormat2 {
        pub fn new(
            ric_policy_conditions_list: SequenceOf<E2SMRCActionDefinitionFormat2Item>,
        ) -> Self {
            Self {
                ric_policy_conditions_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format2-Item")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat2Item {
        #[rasn(identifier = "ric-PolicyAction")]
        pub ric_policy_action: RICPolicyAction,
        #[rasn(identifier = "ric-PolicyConditionDefinition")]
        pub ric_policy_condition_definition: Option<RANParameterTesting>,
    }
    impl E2SMRCActionDefinitionFormat2Item {
        pub fn new(
            ric_policy_action: RICPolicyAction,
            ric_policy_condition_definition: Option<RANParameterTesting>,
        ) -> Self {
            Self {
                ric_policy_action,
                ric_policy_condition_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format3")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat3 {
        #[rasn(identifier = "ric-InsertIndication-ID")]
        pub ric_insert_indication_id: RICInsertIndicationID,
        #[rasn(size("1..=65535"), identifier = "ranP-InsertIndication-List")]
        pub ran_p_insert_indication_list: SequenceOf<E2SMRCActionDefinitionFormat3Item>,
        #[rasn(identifier = "ueID")]
        pub ue_id: Option<UEID>,
    }
    impl E2SMRCActionDefinitionFormat3 {
        pub fn new(
            ric_insert_indication_id: RICInsertIndicationID,
            ran_p_insert_indication_list: SequenceOf<E2SMRCActionDefinitionFormat3Item>,
            ue_id: Option<UEID>,
        ) -> Self {
            Self {
                ric_insert_indication_id,
                ran_p_insert_indication_list,
                ue_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format3-Item")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat3Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl E2SMRCActionDefinitionFormat3Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ActionDefinition-Format4")]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat4 {
        #[rasn(size("1..=63"), identifier = "ric-InsertStyle-List")]
        pub ric_insert_style_list: SequenceOf<E2SMRCActionDefinitionFormat4StyleItem>,
        #[rasn(identifier = "ueID")]
        pub ue_id: Option<UEID>,
    }
    impl E2SMRCActionDefinitionFormat4 {
        pub fn new(
            ric_insert_style_list: SequenceOf<E2SMRCActionDefinitionFormat4StyleItem>,
            ue_id: Option<UEID>,
        ) -> Self {
            Self {
                ric_insert_style_list,
                ue_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ActionDefinition-Format4-Indication-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat4IndicationItem {
        #[rasn(identifier = "ric-InsertIndication-ID")]
        pub ric_insert_indication_id: RICInsertIndicationID,
        #[rasn(size("1..=65535"), identifier = "ranP-InsertIndication-List")]
        pub ran_p_insert_indication_list: SequenceOf<E2SMRCActionDefinitionFormat4RANPItem>,
    }
    impl E2SMRCActionDefinitionFormat4IndicationItem {
        pub fn new(
            ric_insert_indication_id: RICInsertIndicationID,
            ran_p_insert_indication_list: SequenceOf<E2SMRCActionDefinitionFormat4RANPItem>,
        ) -> Self {
            Self {
                ric_insert_indication_id,
                ran_p_insert_indication_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ActionDefinition-Format4-RANP-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat4RANPItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl E2SMRCActionDefinitionFormat4RANPItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ActionDefinition-Format4-Style-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCActionDefinitionFormat4StyleItem {
        #[rasn(identifier = "requested-Insert-Style-Type")]
        pub requested_insert_style_type: RICStyleType,
        #[rasn(size("1..=63"), identifier = "ric-InsertIndication-List")]
        pub ric_insert_indication_list: SequenceOf<E2SMRCActionDefinitionFormat4IndicationItem>,
    }
    impl E2SMRCActionDefinitionFormat4StyleItem {
        pub fn new(
            requested_insert_style_type: RICStyleType,
            ric_insert_indication_list: SequenceOf<E2SMRCActionDefinitionFormat4IndicationItem>,
        ) -> Self {
            Self {
                requested_insert_style_type,
                ric_insert_indication_list,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCCallProcessIDRicCallProcessIDFormats {
        #[rasn(identifier = "callProcessID-Format1")]
        callProcessID_Format1(E2SMRCCallProcessIDFormat1),
    }
    impl From<E2SMRCCallProcessIDFormat1> for E2SMRCCallProcessIDRicCallProcessIDFormats {
        fn from(value: E2SMRCCallProcessIDFormat1) -> Self {
            Self::callProcessID_Format1(value)
        }
    }
    #[doc = " **************************************************"]
    #[doc = " Call Process ID OCTET STRING contents"]
    #[doc = " **************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-CallProcessID")]
    #[non_exhaustive]
    pub struct E2SMRCCallProcessID {
        #[rasn(identifier = "ric-callProcessID-formats")]
        pub ric_call_process_id_formats: E2SMRCCallProcessIDRicCallProcessIDFormats,
    }
    impl E2SMRCCallProcessID {
        pub fn new(
            ric_call_process_id_formats: E2SMRCCallProcessIDRicCallProcessIDFormats,
        ) -> Self {
            Self {
                ric_call_process_id_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-CallProcessID-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCCallProcessIDFormat1 {
        #[rasn(identifier = "ric-callProcess-ID")]
        pub ric_call_process_id: RANCallProcessID,
    }
    impl E2SMRCCallProcessIDFormat1 {
        pub fn new(ric_call_process_id: RANCallProcessID) -> Self {
            Self {
                ric_call_process_id,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCControlHeaderRicControlHeaderFormats {
        #[rasn(identifier = "controlHeader-Format1")]
        controlHeader_Format1(E2SMRCControlHeaderFormat1),
        #[rasn(extension_addition, identifier = "controlHeader-Format2")]
        controlHeader_Format2(E2SMRCControlHeaderFormat2),
    }
    impl From<E2SMRCControlHeaderFormat1> for E2SMRCControlHeaderRicControlHeaderFormats {
        fn from(value: E2SMRCControlHeaderFormat1) -> Self {
            Self::controlHeader_Format1(value)
        }
    }
    impl From<E2SMRCControlHeaderFormat2> for E2SMRCControlHeaderRicControlHeaderFormats {
        fn from(value: E2SMRCControlHeaderFormat2) -> Self {
            Self::controlHeader_Format2(value)
        }
    }
    #[doc = " ***************************************************"]
    #[doc = " Control Header OCTET STRING contents"]
    #[doc = " ***************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlHeader")]
    #[non_exhaustive]
    pub struct E2SMRCControlHeader {
        #[rasn(identifier = "ric-controlHeader-formats")]
        pub ric_control_header_formats: E2SMRCControlHeaderRicControlHeaderFormats,
    }
    impl E2SMRCControlHeader {
        pub fn new(ric_control_header_formats: E2SMRCControlHeaderRicControlHeaderFormats) -> Self {
            Self {
                ric_control_header_formats,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum E2SMRCControlHeaderFormat1RicControlDecision {
        accept = 0,
        reject = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlHeader-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCControlHeaderFormat1 {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(identifier = "ric-Style-Type")]
        pub ric_style_type: RICStyleType,
        #[rasn(identifier = "ric-ControlAction-ID")]
        pub ric_control_action_id: RICControlActionID,
        #[rasn(identifier = "ric-ControlDecision")]
        pub ric_control_decision: Option<E2SMRCControlHeaderFormat1RicControlDecision>,
    }
    impl E2SMRCControlHeaderFormat1 {
        pub fn new(
            ue_id: UEID,
            ric_style_type: RICStyleType,
            ric_control_action_id: RICControlActionID,
            ric_control_decision: Option<E2SMRCControlHeaderFormat1RicControlDecision>,
        ) -> Self {
            Self {
                ue_id,
                ric_style_type,
                ric_control_action_id,
                ric_control_decision,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum E2SMRCControlHeaderFormat2RicControlDecision {
        accept = 0,
        reject = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlHeader-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCControlHeaderFormat2 {
        #[rasn(identifier = "ueID")]
        pub ue_id: Option<UEID>,
        #[rasn(identifier = "ric-ControlDecision")]
        pub ric_control_decision: Option<E2SMRCControlHeaderFormat2RicControlDecision>,
    }
    impl E2SMRCControlHeaderFormat2 {
        pub fn new(
            ue_id: Option<UEID>,
            ric_control_decision: Option<E2SMRCControlHeaderFormat2RicControlDecision>,
        ) -> Self {
            Self {
                ue_id,
                ric_control_decision,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCControlMessageRicControlMessageFormats {
        #[rasn(identifier = "controlMessage-Format1")]
        controlMessage_Format1(E2SMRCControlMessageFormat1),
        #[rasn(extension_addition, identifier = "controlMessage-Format2")]
        controlMessage_Format2(E2SMRCControlMessageFormat2),
    }
    impl From<E2SMRCControlMessageFormat1> for E2SMRCControlMessageRicControlMessageFormats {
        fn from(value: E2SMRCControlMessageFormat1) -> Self {
            Self::controlMessage_Format1(value)
        }
    }
    impl From<E2SMRCControlMessageFormat2> for E2SMRCControlMessageRicControlMessageFormats {
        fn from(value: E2SMRCControlMessageFormat2) -> Self {
            Self::controlMessage_Format2(value)
        }
    }
    #[doc = " ***************************************************"]
    #[doc = " Control Message OCTET STRING contents"]
    #[doc = " ***************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlMessage")]
    #[non_exhaustive]
    pub struct E2SMRCControlMessage {
        #[rasn(identifier = "ric-controlMessage-formats")]
        pub ric_control_message_formats: E2SMRCControlMessageRicControlMessageFormats,
    }
    impl E2SMRCControlMessage {
        pub fn new(
            ric_control_message_formats: E2SMRCControlMessageRicControlMessageFormats,
        ) -> Self {
            Self {
                ric_control_message_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlMessage-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCControlMessageFormat1 {
        #[rasn(size("0..=65535"), identifier = "ranP-List")]
        pub ran_p_list: SequenceOf<E2SMRCControlMessageFormat1Item>,
    }
    impl E2SMRCControlMessageFormat1 {
        pub fn new(ran_p_list: SequenceOf<E2SMRCControlMessageFormat1Item>) -> Self {
            Self { ran_p_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlMessage-Format1-Item")]
    #[non_exhaustive]
    pub struct E2SMRCControlMessageFormat1Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl E2SMRCControlMessageFormat1Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlMessage-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCControlMessageFormat2 {
        #[rasn(size("1..=63"), identifier = "ric-ControlStyle-List")]
        pub ric_control_style_list: SequenceOf<E2SMRCControlMessageFormat2StyleItem>,
    }
    impl E2SMRCControlMessageFormat2 {
        pub fn new(
            ric_control_style_list: SequenceOf<E2SMRCControlMessageFormat2StyleItem>,
        ) -> Self {
            Self {
                ric_control_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ControlMessage-Format2-ControlAction-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCControlMessageFormat2ControlActionItem {
        #[rasn(identifier = "ric-ControlAction-ID")]
        pub ric_control_action_id: RICControlActionID,
        #[rasn(identifier = "ranP-List")]
        pub ran_p_list: E2SMRCControlMessageFormat1,
    }
    impl E2SMRCControlMessageFormat2ControlActionItem {
        pub fn new(
            ric_control_action_id: RICControlActionID,
            ran_p_list: E2SMRCControlMessageFormat1,
        ) -> Self {
            Self {
                ric_control_action_id,
                ran_p_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ControlMessage-Format2-Style-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCControlMessageFormat2StyleItem {
        #[rasn(identifier = "indicated-Control-Style-Type")]
        pub indicated_control_style_type: RICStyleType,
        #[rasn(size("1..=63"), identifier = "ric-ControlAction-List")]
        pub ric_control_action_list: SequenceOf<E2SMRCControlMessageFormat2ControlActionItem>,
    }
    impl E2SMRCControlMessageFormat2StyleItem {
        pub fn new(
            indicated_control_style_type: RICStyleType,
            ric_control_action_list: SequenceOf<E2SMRCControlMessageFormat2ControlActionItem>,
        ) -> Self {
            Self {
                indicated_control_style_type,
                ric_control_action_list,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCControlOutcomeRicControlOutcomeFormats {
        #[rasn(identifier = "controlOutcome-Format1")]
        controlOutcome_Format1(E2SMRCControlOutcomeFormat1),
        #[rasn(extension_addition, identifier = "controlOutcome-Format2")]
        controlOutcome_Format2(E2SMRCControlOutcomeFormat2),
        #[rasn(extension_addition, identifier = "controlOutcome-Format3")]
        controlOutcome_Format3(E2SMRCControlOutcomeFormat3),
    }
    impl From<E2SMRCControlOutcomeFormat1> for E2SMRCControlOutcomeRicControlOutcomeFormats {
        fn from(value: E2SMRCControlOutcomeFormat1) -> Self {
            Self::controlOutcome_Format1(value)
        }
    }
    impl From<E2SMRCControlOutcomeFormat2> for E2SMRCControlOutcomeRicControlOutcomeFormats {
        fn from(value: E2SMRCControlOutcomeFormat2) -> Self {
            Self::controlOutcome_Format2(value)
        }
    }
    impl From<E2SMRCControlOutcomeFormat3> for E2SMRCControlOutcomeRicControlOutcomeFormats {
        fn from(value: E2SMRCControlOutcomeFormat3) -> Self {
            Self::controlOutcome_Format3(value)
        }
    }
    #[doc = " ****************************************************"]
    #[doc = " Control Outcome OCTET STRING contents"]
    #[doc = " ****************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlOutcome")]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcome {
        #[rasn(identifier = "ric-controlOutcome-formats")]
        pub ric_control_outcome_formats: E2SMRCControlOutcomeRicControlOutcomeFormats,
    }
    impl E2SMRCControlOutcome {
        pub fn new(
            ric_control_outcome_formats: E2SMRCControlOutcomeRicControlOutcomeFormats,
        ) -> Self {
            Self {
                ric_control_outcome_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlOutcome-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat1 {
        #[rasn(size("0..=255"), identifier = "ranP-List")]
        pub ran_p_list: SequenceOf<E2SMRCControlOutcomeFormat1Item>,
    }
    impl E2SMRCControlOutcomeFormat1 {
        pub fn new(ran_p_list: SequenceOf<E2SMRCControlOutcomeFormat1Item>) -> Self {
            Self { ran_p_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlOutcome-Format1-Item")]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat1Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-value")]
        pub ran_parameter_value: RANParameterValue,
    }
    impl E2SMRCControlOutcomeFormat1Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value: RANParameterValue,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlOutcome-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat2 {
        #[rasn(size("1..=63"), identifier = "ric-ControlStyle-List")]
        pub ric_control_style_list: SequenceOf<E2SMRCControlOutcomeFormat2StyleItem>,
    }
    impl E2SMRCControlOutcomeFormat2 {
        pub fn new(
            ric_control_style_list: SequenceOf<E2SMRCControlOutcomeFormat2StyleItem>,
        ) -> Self {
            Self {
                ric_control_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ControlOutcome-Format2-ControlOutcome-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat2ControlOutcomeItem {
        #[rasn(identifier = "ric-ControlAction-ID")]
        pub ric_control_action_id: RICControlActionID,
        #[rasn(size("1..=65535"), identifier = "ranP-List")]
        pub ran_p_list: SequenceOf<E2SMRCControlOutcomeFormat2RANPItem>,
    }
    impl E2SMRCControlOutcomeFormat2ControlOutcomeItem {
        pub fn new(
            ric_control_action_id: RICControlActionID,
            ran_p_list: SequenceOf<E2SMRCControlOutcomeFormat2RANPItem>,
        ) -> Self {
            Self {
                ric_control_action_id,
                ran_p_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ControlOutcome-Format2-RANP-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat2RANPItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-value")]
        pub ran_parameter_value: RANParameterValue,
    }
    impl E2SMRCControlOutcomeFormat2RANPItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value: RANParameterValue,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-ControlOutcome-Format2-Style-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat2StyleItem {
        #[rasn(identifier = "indicated-Control-Style-Type")]
        pub indicated_control_style_type: RICStyleType,
        #[rasn(size("1..=63"), identifier = "ric-ControlOutcome-List")]
        pub ric_control_outcome_list: SequenceOf<E2SMRCControlOutcomeFormat2ControlOutcomeItem>,
    }
    impl E2SMRCControlOutcomeFormat2StyleItem {
        pub fn new(
            indicated_control_style_type: RICStyleType,
            ric_control_outcome_list: SequenceOf<E2SMRCControlOutcomeFormat2ControlOutcomeItem>,
        ) -> Self {
            Self {
                indicated_control_style_type,
                ric_control_outcome_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlOutcome-Format3")]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat3 {
        #[rasn(size("0..=255"), identifier = "ranP-List")]
        pub ran_p_list: SequenceOf<E2SMRCControlOutcomeFormat3Item>,
    }
    impl E2SMRCControlOutcomeFormat3 {
        pub fn new(ran_p_list: SequenceOf<E2SMRCControlOutcomeFormat3Item>) -> Self {
            Self { ran_p_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-ControlOutcome-Format3-Item")]
    #[non_exhaustive]
    pub struct E2SMRCControlOutcomeFormat3Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl E2SMRCControlOutcomeFormat3Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCEventTriggerRicEventTriggerFormats {
        #[rasn(identifier = "eventTrigger-Format1")]
        eventTrigger_Format1(E2SMRCEventTriggerFormat1),
        #[rasn(identifier = "eventTrigger-Format2")]
        eventTrigger_Format2(E2SMRCEventTriggerFormat2),
        #[rasn(identifier = "eventTrigger-Format3")]
        eventTrigger_Format3(E2SMRCEventTriggerFormat3),
        #[rasn(identifier = "eventTrigger-Format4")]
        eventTrigger_Format4(E2SMRCEventTriggerFormat4),
        #[rasn(identifier = "eventTrigger-Format5")]
        eventTrigger_Format5(E2SMRCEventTriggerFormat5),
    }
    impl From<E2SMRCEventTriggerFormat1> for E2SMRCEventTriggerRicEventTriggerFormats {
        fn from(value: E2SMRCEventTriggerFormat1) -> Self {
            Self::eventTrigger_Format1(value)
        }
    }
    impl From<E2SMRCEventTriggerFormat2> for E2SMRCEventTriggerRicEventTriggerFormats {
        fn from(value: E2SMRCEventTriggerFormat2) -> Self {
            Self::eventTrigger_Format2(value)
        }
    }
    impl From<E2SMRCEventTriggerFormat3> for E2SMRCEventTriggerRicEventTriggerFormats {
        fn from(value: E2SMRCEventTriggerFormat3) -> Self {
            Self::eventTrigger_Format3(value)
        }
    }
    impl From<E2SMRCEventTriggerFormat4> for E2SMRCEventTriggerRicEventTriggerFormats {
        fn from(value: E2SMRCEventTriggerFormat4) -> Self {
            Self::eventTrigger_Format4(value)
        }
    }
    impl From<E2SMRCEventTriggerFormat5> for E2SMRCEventTriggerRicEventTriggerFormats {
        fn from(value: E2SMRCEventTriggerFormat5) -> Self {
            Self::eventTrigger_Format5(value)
        }
    }
    #[doc = " **************************************************************"]
    #[doc = " E2SM-RC Service Model IEs"]
    #[doc = " **************************************************************"]
    #[doc = " ***************************************************"]
    #[doc = " Event Trigger OCTET STRING contents"]
    #[doc = " ***************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger")]
    #[non_exhaustive]
    pub struct E2SMRCEventTrigger {
        #[rasn(identifier = "ric-eventTrigger-formats")]
        pub ric_event_trigger_formats: E2SMRCEventTriggerRicEventTriggerFormats,
    }
    impl E2SMRCEventTrigger {
        pub fn new(ric_event_trigger_formats: E2SMRCEventTriggerRicEventTriggerFormats) -> Self {
            Self {
                ric_event_trigger_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat1 {
        #[rasn(size("1..=65535"), identifier = "message-List")]
        pub message_list: SequenceOf<E2SMRCEventTriggerFormat1Item>,
        #[rasn(identifier = "globalAssociatedUEInfo")]
        pub global_associated_ueinfo: Option<EventTriggerUEInfo>,
    }
    impl E2SMRCEventTriggerFormat1 {
        pub fn new(
            message_list: SequenceOf<E2SMRCEventTriggerFormat1Item>,
            global_associated_ueinfo: Option<EventTriggerUEInfo>,
        ) -> Self {
            Self {
                message_list,
                global_associated_ueinfo,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum E2SMRCEventTriggerFormat1ItemMessageDirection {
        incoming = 0,
        outgoing = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format1-Item")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat1Item {
        #[rasn(identifier = "ric-eventTriggerCondition-ID")]
        pub ric_event_trigger_condition_id: RICEventTriggerConditionID,
        #[rasn(identifier = "messageType")]
        pub message_type: MessageTypeChoice,
        #[rasn(identifier = "messageDirection")]
        pub message_direction: Option<E2SMRCEventTriggerFormat1ItemMessageDirection>,
        #[rasn(identifier = "associatedUEInfo")]
        pub associated_ueinfo: Option<EventTriggerUEInfo>,
        #[rasn(identifier = "associatedUEEvent")]
        pub associated_ueevent: Option<EventTriggerUEeventInfo>,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl E2SMRCEventTriggerFormat1Item {
        pub fn new(
            ric_event_trigger_condition_id: RICEventTriggerConditionID,
            message_type: MessageTypeChoice,
            message_direction: Option<E2SMRCEventTriggerFormat1ItemMessageDirection>,
            associated_ueinfo: Option<EventTriggerUEInfo>,
            associated_ueevent: Option<EventTriggerUEeventInfo>,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                ric_event_trigger_condition_id,
                message_type,
                message_direction,
                associated_ueinfo,
                associated_ueevent,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat2 {
        #[rasn(identifier = "ric-callProcessType-ID")]
        pub ric_call_process_type_id: RICCallProcessTypeID,
        #[rasn(identifier = "ric-callProcessBreakpoint-ID")]
        pub ric_call_process_breakpoint_id: RICCallProcessBreakpointID,
        #[rasn(identifier = "associatedE2NodeInfo")]
        pub associated_e2_node_info: Option<RANParameterTesting>,
        #[rasn(identifier = "associatedUEInfo")]
        pub associated_ueinfo: Option<EventTriggerUEInfo>,
    }
    impl E2SMRCEventTriggerFormat2 {
        pub fn new(
            ric_call_process_type_id: RICCallProcessTypeID,
            ric_call_process_breakpoint_id: RICCallProcessBreakpointID,
            associated_e2_node_info: Option<RANParameterTesting>,
            associated_ueinfo: Option<EventTriggerUEInfo>,
        ) -> Self {
            Self {
                ric_call_process_type_id,
                ric_call_process_breakpoint_id,
                associated_e2_node_info,
                associated_ueinfo,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format3")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat3 {
        #[rasn(size("1..=65535"), identifier = "e2NodeInfoChange-List")]
        pub e2_node_info_change_list: SequenceOf<E2SMRCEventTriggerFormat3Item>,
    }
    impl E2SMRCEventTriggerFormat3 {
        pub fn new(e2_node_info_change_list: SequenceOf<E2SMRCEventTriggerFormat3Item>) -> Self {
            Self {
                e2_node_info_change_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format3-Item")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat3Item {
        #[rasn(identifier = "ric-eventTriggerCondition-ID")]
        pub ric_event_trigger_condition_id: RICEventTriggerConditionID,
        #[rasn(value("1..=512", extensible), identifier = "e2NodeInfoChange-ID")]
        pub e2_node_info_change_id: Integer,
        #[rasn(identifier = "associatedCellInfo")]
        pub associated_cell_info: Option<EventTriggerCellInfo>,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl E2SMRCEventTriggerFormat3Item {
        pub fn new(
            ric_event_trigger_condition_id: RICEventTriggerConditionID,
            e2_node_info_change_id: Integer,
            associated_cell_info: Option<EventTriggerCellInfo>,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                ric_event_trigger_condition_id,
                e2_node_info_change_id,
                associated_cell_info,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format4")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat4 {
        #[rasn(size("1..=65535"), identifier = "uEInfoChange-List")]
        pub u_einfo_change_list: SequenceOf<E2SMRCEventTriggerFormat4Item>,
    }
    impl E2SMRCEventTriggerFormat4 {
        pub fn new(u_einfo_change_list: SequenceOf<E2SMRCEventTriggerFormat4Item>) -> Self {
            Self {
                u_einfo_change_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format4-Item")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat4Item {
        #[rasn(identifier = "ric-eventTriggerCondition-ID")]
        pub ric_event_trigger_condition_id: RICEventTriggerConditionID,
        #[rasn(identifier = "triggerType")]
        pub trigger_type: TriggerTypeChoice,
        #[rasn(identifier = "associatedUEInfo")]
        pub associated_ueinfo: Option<EventTriggerUEInfo>,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl E2SMRCEventTriggerFormat4Item {
        pub fn new(
            ric_event_trigger_condition_id: RICEventTriggerConditionID,
            trigger_type: TriggerTypeChoice,
            associated_ueinfo: Option<EventTriggerUEInfo>,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                ric_event_trigger_condition_id,
                trigger_type,
                associated_ueinfo,
                logical_or,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum E2SMRCEventTriggerFormat5OnDemand {
        #[rasn(identifier = "true")]
        R_true = 0,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-EventTrigger-Format5")]
    #[non_exhaustive]
    pub struct E2SMRCEventTriggerFormat5 {
        #[rasn(identifier = "onDemand")]
        pub on_demand: E2SMRCEventTriggerFormat5OnDemand,
        #[rasn(identifier = "associatedUEInfo")]
        pub associated_ueinfo: Option<EventTriggerUEInfo>,
        #[rasn(identifier = "associatedCellInfo")]
        pub associated_cell_info: Option<EventTriggerCellInfo>,
    }
    impl E2SMRCEventTriggerFormat5 {
        pub fn new(
            on_demand: E2SMRCEventTriggerFormat5OnDemand,
            associated_ueinfo: Option<EventTriggerUEInfo>,
            associated_cell_info: Option<EventTriggerCellInfo>,
        ) -> Self {
            Self {
                on_demand,
                associated_ueinfo,
                associated_cell_info,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCIndicationHeaderRicIndicationHeaderFormats {
        #[rasn(identifier = "indicationHeader-Format1")]
        indicationHeader_Format1(E2SMRCIndicationHeaderFormat1),
        #[rasn(identifier = "indicationHeader-Format2")]
        indicationHeader_Format2(E2SMRCIndicationHeaderFormat2),
        #[rasn(extension_addition, identifier = "indicationHeader-Format3")]
        indicationHeader_Format3(E2SMRCIndicationHeaderFormat3),
    }
    impl From<E2SMRCIndicationHeaderFormat1> for E2SMRCIndicationHeaderRicIndicationHeaderFormats {
        fn from(value: E2SMRCIndicationHeaderFormat1) -> Self {
            Self::indicationHeader_Format1(value)
        }
    }
    impl From<E2SMRCIndicationHeaderFormat2> for E2SMRCIndicationHeaderRicIndicationHeaderFormats {
        fn from(value: E2SMRCIndicationHeaderFormat2) -> Self {
            Self::indicationHeader_Format2(value)
        }
    }
    impl From<E2SMRCIndicationHeaderFormat3> for E2SMRCIndicationHeaderRicIndicationHeaderFormats {
        fn from(value: E2SMRCIndicationHeaderFormat3) -> Self {
            Self::indicationHeader_Format3(value)
        }
    }
    #[doc = " ***************************************************"]
    #[doc = " Indication Header OCTET STRING contents"]
    #[doc = " ***************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationHeader")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationHeader {
        #[rasn(identifier = "ric-indicationHeader-formats")]
        pub ric_indication_header_formats: E2SMRCIndicationHeaderRicIndicationHeaderFormats,
    }
    impl E2SMRCIndicationHeader {
        pub fn new(
            ric_indication_header_formats: E2SMRCIndicationHeaderRicIndicationHeaderFormats,
        ) -> Self {
            Self {
                ric_indication_header_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationHeader-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationHeaderFormat1 {
        #[rasn(identifier = "ric-eventTriggerCondition-ID")]
        pub ric_event_trigger_condition_id: Option<RICEventTriggerConditionID>,
    }
    impl E2SMRCIndicationHeaderFormat1 {
        pub fn new(ric_event_trigger_condition_id: Option<RICEventTriggerConditionID>) -> Self {
            Self {
                ric_event_trigger_condition_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationHeader-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationHeaderFormat2 {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(identifier = "ric-InsertStyle-Type")]
        pub ric_insert_style_type: RICStyleType,
        #[rasn(identifier = "ric-InsertIndication-ID")]
        pub ric_insert_indication_id: RICInsertIndicationID,
    }
    impl E2SMRCIndicationHeaderFormat2 {
        pub fn new(
            ue_id: UEID,
            ric_insert_style_type: RICStyleType,
            ric_insert_indication_id: RICInsertIndicationID,
        ) -> Self {
            Self {
                ue_id,
                ric_insert_style_type,
                ric_insert_indication_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationHeader-Format3")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationHeaderFormat3 {
        #[rasn(identifier = "ric-eventTriggerCondition-ID")]
        pub ric_event_trigger_condition_id: Option<RICEventTriggerConditionID>,
        #[rasn(identifier = "ueID")]
        pub ue_id: Option<UEID>,
    }
    impl E2SMRCIndicationHeaderFormat3 {
        pub fn new(
            ric_event_trigger_condition_id: Option<RICEventTriggerConditionID>,
            ue_id: Option<UEID>,
        ) -> Self {
            Self {
                ric_event_trigger_condition_id,
                ue_id,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum E2SMRCIndicationMessageRicIndicationMessageFormats {
        #[rasn(identifier = "indicationMessage-Format1")]
        indicationMessage_Format1(E2SMRCIndicationMessageFormat1),
        #[rasn(identifier = "indicationMessage-Format2")]
        indicationMessage_Format2(E2SMRCIndicationMessageFormat2),
        #[rasn(identifier = "indicationMessage-Format3")]
        indicationMessage_Format3(E2SMRCIndicationMessageFormat3),
        #[rasn(identifier = "indicationMessage-Format4")]
        indicationMessage_Format4(E2SMRCIndicationMessageFormat4),
        #[rasn(identifier = "indicationMessage-Format5")]
        indicationMessage_Format5(E2SMRCIndicationMessageFormat5),
        #[rasn(extension_addition, identifier = "indicationMessage-Format6")]
        indicationMessage_Format6(E2SMRCIndicationMessageFormat6),
    }
    impl From<E2SMRCIndicationMessageFormat1> for E2SMRCIndicationMessageRicIndicationMessageFormats {
        fn from(value: E2SMRCIndicationMessageFormat1) -> Self {
            Self::indicationMessage_Format1(value)
        }
    }
    impl From<E2SMRCIndicationMessageFormat2> for E2SMRCIndicationMessageRicIndicationMessageFormats {
        fn from(value: E2SMRCIndicationMessageFormat2) -> Self {
            Self::indicationMessage_Format2(value)
        }
    }
    impl From<E2SMRCIndicationMessageFormat3> for E2SMRCIndicationMessageRicIndicationMessageFormats {
        fn from(value: E2SMRCIndicationMessageFormat3) -> Self {
            Self::indicationMessage_Format3(value)
        }
    }
    impl From<E2SMRCIndicationMessageFormat4> for E2SMRCIndicationMessageRicIndicationMessageFormats {
        fn from(value: E2SMRCIndicationMessageFormat4) -> Self {
            Self::indicationMessage_Format4(value)
        }
    }
    impl From<E2SMRCIndicationMessageFormat5> for E2SMRCIndicationMessageRicIndicationMessageFormats {
        fn from(value: E2SMRCIndicationMessageFormat5) -> Self {
            Self::indicationMessage_Format5(value)
        }
    }
    impl From<E2SMRCIndicationMessageFormat6> for E2SMRCIndicationMessageRicIndicationMessageFormats {
        fn from(value: E2SMRCIndicationMessageFormat6) -> Self {
            Self::indicationMessage_Format6(value)
        }
    }
    #[doc = " ***************************************************"]
    #[doc = " Indication Message OCTET STRING contents"]
    #[doc = " ***************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessage {
        #[rasn(identifier = "ric-indicationMessage-formats")]
        pub ric_indication_message_formats: E2SMRCIndicationMessageRicIndicationMessageFormats,
    }
    impl E2SMRCIndicationMessage {
        pub fn new(
            ric_indication_message_formats: E2SMRCIndicationMessageRicIndicationMessageFormats,
        ) -> Self {
            Self {
                ric_indication_message_formats,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format1")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat1 {
        #[rasn(size("1..=65535"), identifier = "ranP-Reported-List")]
        pub ran_p_reported_list: SequenceOf<E2SMRCIndicationMessageFormat1Item>,
    }
    impl E2SMRCIndicationMessageFormat1 {
        pub fn new(ran_p_reported_list: SequenceOf<E2SMRCIndicationMessageFormat1Item>) -> Self {
            Self {
                ran_p_reported_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format1-Item")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat1Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl E2SMRCIndicationMessageFormat1Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format2")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat2 {
        #[rasn(size("1..=65535"), identifier = "ueParameter-List")]
        pub ue_parameter_list: SequenceOf<E2SMRCIndicationMessageFormat2Item>,
    }
    impl E2SMRCIndicationMessageFormat2 {
        pub fn new(ue_parameter_list: SequenceOf<E2SMRCIndicationMessageFormat2Item>) -> Self {
            Self { ue_parameter_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format2-Item")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat2Item {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(size("1..=65535"), identifier = "ranP-List")]
        pub ran_p_list: SequenceOf<E2SMRCIndicationMessageFormat2RANParameterItem>,
    }
    impl E2SMRCIndicationMessageFormat2Item {
        pub fn new(
            ue_id: UEID,
            ran_p_list: SequenceOf<E2SMRCIndicationMessageFormat2RANParameterItem>,
        ) -> Self {
            Self { ue_id, ran_p_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-IndicationMessage-Format2-RANParameter-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat2RANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl E2SMRCIndicationMessageFormat2RANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format3")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat3 {
        #[rasn(size("1..=65535"), identifier = "cellInfo-List")]
        pub cell_info_list: SequenceOf<E2SMRCIndicationMessageFormat3Item>,
    }
    impl E2SMRCIndicationMessageFormat3 {
        pub fn new(cell_info_list: SequenceOf<E2SMRCIndicationMessageFormat3Item>) -> Self {
            Self { cell_info_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format3-Item")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat3Item {
        #[rasn(identifier = "cellGlobal-ID")]
        pub cell_global_id: CGI,
        #[rasn(identifier = "cellContextInfo")]
        pub cell_context_info: Option<OctetString>,
        #[rasn(identifier = "cellDeleted")]
        pub cell_deleted: Option<bool>,
        #[rasn(identifier = "neighborRelation-Table")]
        pub neighbor_relation_table: Option<NeighborRelationInfo>,
    }
    impl E2SMRCIndicationMessageFormat3Item {
        pub fn new(
            cell_global_id: CGI,
            cell_context_info: Option<OctetString>,
            cell_deleted: Option<bool>,
            neighbor_relation_table: Option<NeighborRelationInfo>,
        ) -> Self {
            Self {
                cell_global_id,
                cell_context_info,
                cell_deleted,
                neighbor_relation_table,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format4")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat4 {
        #[rasn(size("0..=65535"), identifier = "ueInfo-List")]
        pub ue_info_list: SequenceOf<E2SMRCIndicationMessageFormat4ItemUE>,
        #[rasn(size("0..=65535"), identifier = "cellInfo-List")]
        pub cell_info_list: SequenceOf<E2SMRCIndicationMessageFormat4ItemCell>,
    }
    impl E2SMRCIndicationMessageFormat4 {
        pub fn new(
            ue_info_list: SequenceOf<E2SMRCIndicationMessageFormat4ItemUE>,
            cell_info_list: SequenceOf<E2SMRCIndicationMessageFormat4ItemCell>,
        ) -> Self {
            Self {
                ue_info_list,
                cell_info_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-IndicationMessage-Format4-ItemCell"
    )]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat4ItemCell {
        #[rasn(identifier = "cellGlobal-ID")]
        pub cell_global_id: CGI,
        #[rasn(identifier = "cellContextInfo")]
        pub cell_context_info: Option<OctetString>,
        #[rasn(identifier = "neighborRelation-Table")]
        pub neighbor_relation_table: Option<NeighborRelationInfo>,
    }
    impl E2SMRCIndicationMessageFormat4ItemCell {
        pub fn new(
            cell_global_id: CGI,
            cell_context_info: Option<OctetString>,
            neighbor_relation_table: Option<NeighborRelationInfo>,
        ) -> Self {
            Self {
                cell_global_id,
                cell_context_info,
                neighbor_relation_table,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-IndicationMessage-Format4-ItemUE"
    )]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat4ItemUE {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(identifier = "ueContextInfo")]
        pub ue_context_info: Option<OctetString>,
        #[rasn(identifier = "cellGlobal-ID")]
        pub cell_global_id: CGI,
    }
    impl E2SMRCIndicationMessageFormat4ItemUE {
        pub fn new(ue_id: UEID, ue_context_info: Option<OctetString>, cell_global_id: CGI) -> Self {
            Self {
                ue_id,
                ue_context_info,
                cell_global_id,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format5")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat5 {
        #[rasn(size("0..=65535"), identifier = "ranP-Requested-List")]
        pub ran_p_requested_list: SequenceOf<E2SMRCIndicationMessageFormat5Item>,
    }
    impl E2SMRCIndicationMessageFormat5 {
        pub fn new(ran_p_requested_list: SequenceOf<E2SMRCIndicationMessageFormat5Item>) -> Self {
            Self {
                ran_p_requested_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format5-Item")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat5Item {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl E2SMRCIndicationMessageFormat5Item {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-IndicationMessage-Format6")]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat6 {
        #[rasn(size("1..=63"), identifier = "ric-InsertStyle-List")]
        pub ric_insert_style_list: SequenceOf<E2SMRCIndicationMessageFormat6StyleItem>,
    }
    impl E2SMRCIndicationMessageFormat6 {
        pub fn new(
            ric_insert_style_list: SequenceOf<E2SMRCIndicationMessageFormat6StyleItem>,
        ) -> Self {
            Self {
                ric_insert_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-IndicationMessage-Format6-Indication-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat6IndicationItem {
        #[rasn(identifier = "ric-InsertIndication-ID")]
        pub ric_insert_indication_id: RICInsertIndicationID,
        #[rasn(size("0..=65535"), identifier = "ranP-InsertIndication-List")]
        pub ran_p_insert_indication_list: SequenceOf<E2SMRCIndicationMessageFormat6RANPItem>,
    }
    impl E2SMRCIndicationMessageFormat6IndicationItem {
        pub fn new(
            ric_insert_indication_id: RICInsertIndicationID,
            ran_p_insert_indication_list: SequenceOf<E2SMRCIndicationMessageFormat6RANPItem>,
        ) -> Self {
            Self {
                ric_insert_indication_id,
                ran_p_insert_indication_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-IndicationMessage-Format6-RANP-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat6RANPItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl E2SMRCIndicationMessageFormat6RANPItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "E2SM-RC-IndicationMessage-Format6-Style-Item"
    )]
    #[non_exhaustive]
    pub struct E2SMRCIndicationMessageFormat6StyleItem {
        #[rasn(identifier = "indicated-Insert-Style-Type")]
        pub indicated_insert_style_type: RICStyleType,
        #[rasn(size("1..=63"), identifier = "ric-InsertIndication-List")]
        pub ric_insert_indication_list: SequenceOf<E2SMRCIndicationMessageFormat6IndicationItem>,
    }
    impl E2SMRCIndicationMessageFormat6StyleItem {
        pub fn new(
            indicated_insert_style_type: RICStyleType,
            ric_insert_indication_list: SequenceOf<E2SMRCIndicationMessageFormat6IndicationItem>,
        ) -> Self {
            Self {
                indicated_insert_style_type,
                ric_insert_indication_list,
            }
        }
    }
    #[doc = " **************************************************************"]
    #[doc = " RAN Function Definition IEs"]
    #[doc = " **************************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "E2SM-RC-RANFunctionDefinition")]
    #[non_exhaustive]
    pub struct E2SMRCRANFunctionDefinition {
        #[rasn(identifier = "ranFunction-Name")]
        pub ran_function_name: RANfunctionName,
        #[rasn(identifier = "ranFunctionDefinition-EventTrigger")]
        pub ran_function_definition_event_trigger: Option<RANFunctionDefinitionEventTrigger>,
        #[rasn(identifier = "ranFunctionDefinition-Report")]
        pub ran_function_definition_report: Option<RANFunctionDefinitionReport>,
        #[rasn(identifier = "ranFunctionDefinition-Insert")]
        pub ran_function_definition_insert: Option<RANFunctionDefinitionInsert>,
        #[rasn(identifier = "ranFunctionDefinition-Control")]
        pub ran_function_definition_control: Option<RANFunctionDefinitionControl>,
        #[rasn(identifier = "ranFunctionDefinition-Policy")]
        pub ran_function_definition_policy: Option<RANFunctionDefinitionPolicy>,
    }
    impl E2SMRCRANFunctionDefinition {
        pub fn new(
            ran_function_name: RANfunctionName,
            ran_function_definition_event_trigger: Option<RANFunctionDefinitionEventTrigger>,
            ran_function_definition_report: Option<RANFunctionDefinitionReport>,
            ran_function_definition_insert: Option<RANFunctionDefinitionInsert>,
            ran_function_definition_control: Option<RANFunctionDefinitionControl>,
            ran_function_definition_policy: Option<RANFunctionDefinitionPolicy>,
        ) -> Self {
            Self {
                ran_function_name,
                ran_function_definition_event_trigger,
                ran_function_definition_report,
                ran_function_definition_insert,
                ran_function_definition_control,
                ran_function_definition_policy,
            }
        }
    }
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " Event Trigger related IEs"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-Cell-Info")]
    #[non_exhaustive]
    pub struct EventTriggerCellInfo {
        #[rasn(size("1..=65535"), identifier = "cellInfo-List")]
        pub cell_info_list: SequenceOf<EventTriggerCellInfoItem>,
    }
    impl EventTriggerCellInfo {
        pub fn new(cell_info_list: SequenceOf<EventTriggerCellInfoItem>) -> Self {
            Self { cell_info_list }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum EventTriggerCellInfoItemCellType {
        #[rasn(identifier = "cellType-Choice-Individual")]
        cellType_Choice_Individual(EventTriggerCellInfoItemChoiceIndividual),
        #[rasn(identifier = "cellType-Choice-Group")]
        cellType_Choice_Group(EventTriggerCellInfoItemChoiceGroup),
    }
    impl From<EventTriggerCellInfoItemChoiceIndividual> for EventTriggerCellInfoItemCellType {
        fn from(value: EventTriggerCellInfoItemChoiceIndividual) -> Self {
            Self::cellType_Choice_Individual(value)
        }
    }
    impl From<EventTriggerCellInfoItemChoiceGroup> for EventTriggerCellInfoItemCellType {
        fn from(value: EventTriggerCellInfoItemChoiceGroup) -> Self {
            Self::cellType_Choice_Group(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-Cell-Info-Item")]
    #[non_exhaustive]
    pub struct EventTriggerCellInfoItem {
        #[rasn(identifier = "eventTriggerCellID")]
        pub event_trigger_cell_id: RICEventTriggerCellID,
        #[rasn(identifier = "cellType")]
        pub cell_type: EventTriggerCellInfoItemCellType,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl EventTriggerCellInfoItem {
        pub fn new(
            event_trigger_cell_id: RICEventTriggerCellID,
            cell_type: EventTriggerCellInfoItemCellType,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                event_trigger_cell_id,
                cell_type,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "EventTrigger-Cell-Info-Item-Choice-Group"
    )]
    #[non_exhaustive]
    pub struct EventTriggerCellInfoItemChoiceGroup {
        #[rasn(identifier = "ranParameterTesting")]
        pub ran_parameter_testing: RANParameterTesting,
    }
    impl EventTriggerCellInfoItemChoiceGroup {
        pub fn new(ran_parameter_testing: RANParameterTesting) -> Self {
            Self {
                ran_parameter_testing,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "EventTrigger-Cell-Info-Item-Choice-Individual"
    )]
    #[non_exhaustive]
    pub struct EventTriggerCellInfoItemChoiceIndividual {
        #[rasn(identifier = "cellGlobalID")]
        pub cell_global_id: CGI,
    }
    impl EventTriggerCellInfoItemChoiceIndividual {
        pub fn new(cell_global_id: CGI) -> Self {
            Self { cell_global_id }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-UE-Info")]
    #[non_exhaustive]
    pub struct EventTriggerUEInfo {
        #[rasn(size("1..=65535"), identifier = "ueInfo-List")]
        pub ue_info_list: SequenceOf<EventTriggerUEInfoItem>,
    }
    impl EventTriggerUEInfo {
        pub fn new(ue_info_list: SequenceOf<EventTriggerUEInfoItem>) -> Self {
            Self { ue_info_list }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum EventTriggerUEInfoItemUeType {
        #[rasn(identifier = "ueType-Choice-Individual")]
        ueType_Choice_Individual(EventTriggerUEInfoItemChoiceIndividual),
        #[rasn(identifier = "ueType-Choice-Group")]
        ueType_Choice_Group(EventTriggerUEInfoItemChoiceGroup),
    }
    impl From<EventTriggerUEInfoItemChoiceIndividual> for EventTriggerUEInfoItemUeType {
        fn from(value: EventTriggerUEInfoItemChoiceIndividual) -> Self {
            Self::ueType_Choice_Individual(value)
        }
    }
    impl From<EventTriggerUEInfoItemChoiceGroup> for EventTriggerUEInfoItemUeType {
        fn from(value: EventTriggerUEInfoItemChoiceGroup) -> Self {
            Self::ueType_Choice_Group(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-UE-Info-Item")]
    #[non_exhaustive]
    pub struct EventTriggerUEInfoItem {
        #[rasn(identifier = "eventTriggerUEID")]
        pub event_trigger_ueid: RICEventTriggerUEID,
        #[rasn(identifier = "ueType")]
        pub ue_type: EventTriggerUEInfoItemUeType,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl EventTriggerUEInfoItem {
        pub fn new(
            event_trigger_ueid: RICEventTriggerUEID,
            ue_type: EventTriggerUEInfoItemUeType,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                event_trigger_ueid,
                ue_type,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-UE-Info-Item-Choice-Group")]
    #[non_exhaustive]
    pub struct EventTriggerUEInfoItemChoiceGroup {
        #[rasn(identifier = "ranParameterTesting")]
        pub ran_parameter_testing: RANParameterTesting,
    }
    impl EventTriggerUEInfoItemChoiceGroup {
        pub fn new(ran_parameter_testing: RANParameterTesting) -> Self {
            Self {
                ran_parameter_testing,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "EventTrigger-UE-Info-Item-Choice-Individual"
    )]
    #[non_exhaustive]
    pub struct EventTriggerUEInfoItemChoiceIndividual {
        #[rasn(identifier = "ueID")]
        pub ue_id: UEID,
        #[rasn(identifier = "ranParameterTesting")]
        pub ran_parameter_testing: Option<RANParameterTesting>,
    }
    impl EventTriggerUEInfoItemChoiceIndividual {
        pub fn new(ue_id: UEID, ran_parameter_testing: Option<RANParameterTesting>) -> Self {
            Self {
                ue_id,
                ran_parameter_testing,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-UEevent-Info")]
    #[non_exhaustive]
    pub struct EventTriggerUEeventInfo {
        #[rasn(size("1..=65535"), identifier = "ueEvent-List")]
        pub ue_event_list: SequenceOf<EventTriggerUEeventInfoItem>,
    }
    impl EventTriggerUEeventInfo {
        pub fn new(ue_event_list: SequenceOf<EventTriggerUEeventInfoItem>) -> Self {
            Self { ue_event_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "EventTrigger-UEevent-Info-Item")]
    #[non_exhaustive]
    pub struct EventTriggerUEeventInfoItem {
        #[rasn(identifier = "ueEventID")]
        pub ue_event_id: RICEventTriggerUEeventID,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl EventTriggerUEeventInfoItem {
        pub fn new(ue_event_id: RICEventTriggerUEeventID, logical_or: Option<LogicalOR>) -> Self {
            Self {
                ue_event_id,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "InsertIndication-RANParameter-Item")]
    #[non_exhaustive]
    pub struct InsertIndicationRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl InsertIndicationRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "L2Parameters-RANParameter-Item")]
    #[non_exhaustive]
    pub struct L2ParametersRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl L2ParametersRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[doc = " *****************************************************"]
    #[doc = " IEs"]
    #[doc = " *****************************************************"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum LogicalOR {
        #[rasn(identifier = "true")]
        R_true = 0,
        #[rasn(identifier = "false")]
        R_false = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "MessageType-Choice")]
    #[non_exhaustive]
    pub enum MessageTypeChoice {
        #[rasn(identifier = "messageType-Choice-NI")]
        messageType_Choice_NI(MessageTypeChoiceNI),
        #[rasn(identifier = "messageType-Choice-RRC")]
        messageType_Choice_RRC(MessageTypeChoiceRRC),
    }
    impl From<MessageTypeChoiceNI> for MessageTypeChoice {
        fn from(value: MessageTypeChoiceNI) -> Self {
            Self::messageType_Choice_NI(value)
        }
    }
    impl From<MessageTypeChoiceRRC> for MessageTypeChoice {
        fn from(value: MessageTypeChoiceRRC) -> Self {
            Self::messageType_Choice_RRC(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "MessageType-Choice-NI")]
    #[non_exhaustive]
    pub struct MessageTypeChoiceNI {
        #[rasn(identifier = "nI-Type")]
        pub n_i_type: InterfaceType,
        #[rasn(identifier = "nI-Identifier")]
        pub n_i_identifier: Option<InterfaceIdentifier>,
        #[rasn(identifier = "nI-Message")]
        pub n_i_message: Option<InterfaceMessageID>,
    }
    impl MessageTypeChoiceNI {
        pub fn new(
            n_i_type: InterfaceType,
            n_i_identifier: Option<InterfaceIdentifier>,
            n_i_message: Option<InterfaceMessageID>,
        ) -> Self {
            Self {
                n_i_type,
                n_i_identifier,
                n_i_message,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "MessageType-Choice-RRC")]
    #[non_exhaustive]
    pub struct MessageTypeChoiceRRC {
        #[rasn(identifier = "rRC-Message")]
        pub r_rc_message: RRCMessageID,
    }
    impl MessageTypeChoiceRRC {
        pub fn new(r_rc_message: RRCMessageID) -> Self {
            Self { r_rc_message }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "NeighborCell-Item")]
    #[non_exhaustive]
    pub enum NeighborCellItem {
        #[rasn(identifier = "ranType-Choice-NR")]
        ranType_Choice_NR(NeighborCellItemChoiceNR),
        #[rasn(identifier = "ranType-Choice-EUTRA")]
        ranType_Choice_EUTRA(NeighborCellItemChoiceEUTRA),
    }
    impl From<NeighborCellItemChoiceNR> for NeighborCellItem {
        fn from(value: NeighborCellItemChoiceNR) -> Self {
            Self::ranType_Choice_NR(value)
        }
    }
    impl From<NeighborCellItemChoiceEUTRA> for NeighborCellItem {
        fn from(value: NeighborCellItemChoiceEUTRA) -> Self {
            Self::ranType_Choice_EUTRA(value)
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum NeighborCellItemChoiceEUTRAX2XnEstablished {
        #[rasn(identifier = "true")]
        R_true = 0,
        #[rasn(identifier = "false")]
        R_false = 1,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum NeighborCellItemChoiceEUTRAHOValidated {
        #[rasn(identifier = "true")]
        R_true = 0,
        #[rasn(identifier = "false")]
        R_false = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "NeighborCell-Item-Choice-E-UTRA")]
    #[non_exhaustive]
    pub struct NeighborCellItemChoiceEUTRA {
        #[rasn(identifier = "eUTRA-CGI")]
        pub e_utra_cgi: EUTRACGI,
        #[rasn(identifier = "eUTRA-PCI")]
        pub e_utra_pci: EUTRAPCI,
        #[rasn(identifier = "eUTRA-ARFCN")]
        pub e_utra_arfcn: EUTRAARFCN,
        #[rasn(identifier = "eUTRA-TAC")]
        pub e_utra_tac: EUTRATAC,
        #[rasn(identifier = "x2-Xn-established")]
        pub x2_xn_established: NeighborCellItemChoiceEUTRAX2XnEstablished,
        #[rasn(identifier = "hO-validated")]
        pub h_o_validated: NeighborCellItemChoiceEUTRAHOValidated,
        #[rasn(value("1..=65535", extensible))]
        pub version: Integer,
    }
    impl NeighborCellItemChoiceEUTRA {
        pub fn new(
            e_utra_cgi: EUTRACGI,
            e_utra_pci: EUTRAPCI,
            e_utra_arfcn: EUTRAARFCN,
            e_utra_tac: EUTRATAC,
            x2_xn_established: NeighborCellItemChoiceEUTRAX2XnEstablished,
            h_o_validated: NeighborCellItemChoiceEUTRAHOValidated,
            version: Integer,
        ) -> Self {
            Self {
                e_utra_cgi,
                e_utra_pci,
                e_utra_arfcn,
                e_utra_tac,
                x2_xn_established,
                h_o_validated,
                version,
            }
        }
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum NeighborCellItemChoiceNRNRModeInfo {
        fdd = 0,
        tdd = 1,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum NeighborCellItemChoiceNRX2XnEstablished {
        #[rasn(identifier = "true")]
        R_true = 0,
        #[rasn(identifier = "false")]
        R_false = 1,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum NeighborCellItemChoiceNRHOValidated {
        #[rasn(identifier = "true")]
        R_true = 0,
        #[rasn(identifier = "false")]
        R_false = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "NeighborCell-Item-Choice-NR")]
    #[non_exhaustive]
    pub struct NeighborCellItemChoiceNR {
        #[rasn(identifier = "nR-CGI")]
        pub n_r_cgi: NRCGI,
        #[rasn(identifier = "nR-PCI")]
        pub n_r_pci: NRPCI,
        #[rasn(identifier = "fiveGS-TAC")]
        pub five_gs_tac: FiveGSTAC,
        #[rasn(identifier = "nR-mode-info")]
        pub n_r_mode_info: NeighborCellItemChoiceNRNRModeInfo,
        #[rasn(identifier = "nR-FreqInfo")]
        pub n_r_freq_info: NRFrequencyInfo,
        #[rasn(identifier = "x2-Xn-established")]
        pub x2_xn_established: NeighborCellItemChoiceNRX2XnEstablished,
        #[rasn(identifier = "hO-validated")]
        pub h_o_validated: NeighborCellItemChoiceNRHOValidated,
        #[rasn(value("1..=65535", extensible))]
        pub version: Integer,
    }
    impl NeighborCellItemChoiceNR {
        pub fn new(
            n_r_cgi: NRCGI,
            n_r_pci: NRPCI,
            five_gs_tac: FiveGSTAC,
            n_r_mode_info: NeighborCellItemChoiceNRNRModeInfo,
            n_r_freq_info: NRFrequencyInfo,
            x2_xn_established: NeighborCellItemChoiceNRX2XnEstablished,
            h_o_validated: NeighborCellItemChoiceNRHOValidated,
            version: Integer,
        ) -> Self {
            Self {
                n_r_cgi,
                n_r_pci,
                five_gs_tac,
                n_r_mode_info,
                n_r_freq_info,
                x2_xn_established,
                h_o_validated,
                version,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"), identifier = "NeighborCell-List")]
    pub struct NeighborCellList(pub SequenceOf<NeighborCellItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "NeighborRelation-Info")]
    #[non_exhaustive]
    pub struct NeighborRelationInfo {
        #[rasn(identifier = "servingCellPCI")]
        pub serving_cell_pci: ServingCellPCI,
        #[rasn(identifier = "servingCellARFCN")]
        pub serving_cell_arfcn: ServingCellARFCN,
        #[rasn(identifier = "neighborCell-List")]
        pub neighbor_cell_list: NeighborCellList,
    }
    impl NeighborRelationInfo {
        pub fn new(
            serving_cell_pci: ServingCellPCI,
            serving_cell_arfcn: ServingCellARFCN,
            neighbor_cell_list: NeighborCellList,
        ) -> Self {
            Self {
                serving_cell_pci,
                serving_cell_arfcn,
                neighbor_cell_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "PolicyAction-RANParameter-Item")]
    #[non_exhaustive]
    pub struct PolicyActionRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl PolicyActionRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "PolicyCondition-RANParameter-Item")]
    #[non_exhaustive]
    pub struct PolicyConditionRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl PolicyConditionRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = " RIC Service related IEs"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RAN-CallProcess-ID",
        value("1..=4294967295", extensible)
    )]
    pub struct RANCallProcessID(pub Integer);
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " Control"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Control")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionControl {
        #[rasn(size("1..=63"), identifier = "ric-ControlStyle-List")]
        pub ric_control_style_list: SequenceOf<RANFunctionDefinitionControlItem>,
    }
    impl RANFunctionDefinitionControl {
        pub fn new(ric_control_style_list: SequenceOf<RANFunctionDefinitionControlItem>) -> Self {
            Self {
                ric_control_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANFunctionDefinition-Control-Action-Item"
    )]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionControlActionItem {
        #[rasn(identifier = "ric-ControlAction-ID")]
        pub ric_control_action_id: RICControlActionID,
        #[rasn(identifier = "ric-ControlAction-Name")]
        pub ric_control_action_name: RICControlActionName,
        #[rasn(size("1..=65535"), identifier = "ran-ControlActionParameters-List")]
        pub ran_control_action_parameters_list: Option<SequenceOf<ControlActionRANParameterItem>>,
    }
    impl RANFunctionDefinitionControlActionItem {
        pub fn new(
            ric_control_action_id: RICControlActionID,
            ric_control_action_name: RICControlActionName,
            ran_control_action_parameters_list: Option<SequenceOf<ControlActionRANParameterItem>>,
        ) -> Self {
            Self {
                ric_control_action_id,
                ric_control_action_name,
                ran_control_action_parameters_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Control-Item")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionControlItem {
        #[rasn(identifier = "ric-ControlStyle-Type")]
        pub ric_control_style_type: RICStyleType,
        #[rasn(identifier = "ric-ControlStyle-Name")]
        pub ric_control_style_name: RICStyleName,
        #[rasn(size("1..=65535"), identifier = "ric-ControlAction-List")]
        pub ric_control_action_list: Option<SequenceOf<RANFunctionDefinitionControlActionItem>>,
        #[rasn(identifier = "ric-ControlHeaderFormat-Type")]
        pub ric_control_header_format_type: RICFormatType,
        #[rasn(identifier = "ric-ControlMessageFormat-Type")]
        pub ric_control_message_format_type: RICFormatType,
        #[rasn(identifier = "ric-CallProcessIDFormat-Type")]
        pub ric_call_process_idformat_type: Option<RICFormatType>,
        #[rasn(identifier = "ric-ControlOutcomeFormat-Type")]
        pub ric_control_outcome_format_type: RICFormatType,
        #[rasn(size("1..=255"), identifier = "ran-ControlOutcomeParameters-List")]
        pub ran_control_outcome_parameters_list: Option<SequenceOf<ControlOutcomeRANParameterItem>>,
    }
    impl RANFunctionDefinitionControlItem {
        pub fn new(
            ric_control_style_type: RICStyleType,
            ric_control_style_name: RICStyleName,
            ric_control_action_list: Option<SequenceOf<RANFunctionDefinitionControlActionItem>>,
            ric_control_header_format_type: RICFormatType,
            ric_control_message_format_type: RICFormatType,
            ric_call_process_idformat_type: Option<RICFormatType>,
            ric_control_outcome_format_type: RICFormatType,
            ran_control_outcome_parameters_list: Option<SequenceOf<ControlOutcomeRANParameterItem>>,
        ) -> Self {
            Self {
                ric_control_style_type,
                ric_control_style_name,
                ric_control_action_list,
                ric_control_header_format_type,
                ric_control_message_format_type,
                ric_call_process_idformat_type,
                ric_control_outcome_format_type,
                ran_control_outcome_parameters_list,
            }
        }
    }
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " Event Trigger"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-EventTrigger")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionEventTrigger {
        #[rasn(size("1..=63"), identifier = "ric-EventTriggerStyle-List")]
        pub ric_event_trigger_style_list: SequenceOf<RANFunctionDefinitionEventTriggerStyleItem>,
        #[rasn(size("1..=65535"), identifier = "ran-L2Parameters-List")]
        pub ran_l2_parameters_list: Option<SequenceOf<L2ParametersRANParameterItem>>,
        #[rasn(size("1..=65535"), identifier = "ran-CallProcessTypes-List")]
        pub ran_call_process_types_list:
            Option<SequenceOf<RANFunctionDefinitionEventTriggerCallProcessItem>>,
        #[rasn(size("1..=65535"), identifier = "ran-UEIdentificationParameters-List")]
        pub ran_ueidentification_parameters_list:
            Option<SequenceOf<UEIdentificationRANParameterItem>>,
        #[rasn(
            size("1..=65535"),
            identifier = "ran-CellIdentificationParameters-List"
        )]
        pub ran_cell_identification_parameters_list:
            Option<SequenceOf<CellIdentificationRANParameterItem>>,
    }
    impl RANFunctionDefinitionEventTrigger {
        pub fn new(
            ric_event_trigger_style_list: SequenceOf<RANFunctionDefinitionEventTriggerStyleItem>,
            ran_l2_parameters_list: Option<SequenceOf<L2ParametersRANParameterItem>>,
            ran_call_process_types_list: Option<
                SequenceOf<RANFunctionDefinitionEventTriggerCallProcessItem>,
            >,
            ran_ueidentification_parameters_list: Option<
                SequenceOf<UEIdentificationRANParameterItem>,
            >,
            ran_cell_identification_parameters_list: Option<
                SequenceOf<CellIdentificationRANParameterItem>,
            >,
        ) -> Self {
            Self {
                ric_event_trigger_style_list,
                ran_l2_parameters_list,
                ran_call_process_types_list,
                ran_ueidentification_parameters_list,
                ran_cell_identification_parameters_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANFunctionDefinition-EventTrigger-Breakpoint-Item"
    )]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionEventTriggerBreakpointItem {
        #[rasn(identifier = "callProcessBreakpoint-ID")]
        pub call_process_breakpoint_id: RICCallProcessBreakpointID,
        #[rasn(identifier = "callProcessBreakpoint-Name")]
        pub call_process_breakpoint_name: RICCallProcessBreakpointName,
        #[rasn(
            size("1..=65535"),
            identifier = "ran-CallProcessBreakpointParameters-List"
        )]
        pub ran_call_process_breakpoint_parameters_list:
            Option<SequenceOf<CallProcessBreakpointRANParameterItem>>,
    }
    impl RANFunctionDefinitionEventTriggerBreakpointItem {
        pub fn new(
            call_process_breakpoint_id: RICCallProcessBreakpointID,
            call_process_breakpoint_name: RICCallProcessBreakpointName,
            ran_call_process_breakpoint_parameters_list: Option<
                SequenceOf<CallProcessBreakpointRANParameterItem>,
            >,
        ) -> Self {
            Self {
                call_process_breakpoint_id,
                call_process_breakpoint_name,
                ran_call_process_breakpoint_parameters_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANFunctionDefinition-EventTrigger-CallProcess-Item"
    )]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionEventTriggerCallProcessItem {
        #[rasn(identifier = "callProcessType-ID")]
        pub call_process_type_id: RICCallProcessTypeID,
        #[rasn(identifier = "callProcessType-Name")]
        pub call_process_type_name: RICCallProcessTypeName,
        #[rasn(size("1..=65535"), identifier = "callProcessBreakpoints-List")]
        pub call_process_breakpoints_list:
            SequenceOf<RANFunctionDefinitionEventTriggerBreakpointItem>,
    }
    impl RANFunctionDefinitionEventTriggerCallProcessItem {
        pub fn new(
            call_process_type_id: RICCallProcessTypeID,
            call_process_type_name: RICCallProcessTypeName,
            call_process_breakpoints_list: SequenceOf<
                RANFunctionDefinitionEventTriggerBreakpointItem,
            >,
        ) -> Self {
            Self {
                call_process_type_id,
                call_process_type_name,
                call_process_breakpoints_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANFunctionDefinition-EventTrigger-Style-Item"
    )]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionEventTriggerStyleItem {
        #[rasn(identifier = "ric-EventTriggerStyle-Type")]
        pub ric_event_trigger_style_type: RICStyleType,
        #[rasn(identifier = "ric-EventTriggerStyle-Name")]
        pub ric_event_trigger_style_name: RICStyleName,
        #[rasn(identifier = "ric-EventTriggerFormat-Type")]
        pub ric_event_trigger_format_type: RICFormatType,
    }
    impl RANFunctionDefinitionEventTriggerStyleItem {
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
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " Insert"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Insert")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionInsert {
        #[rasn(size("1..=63"), identifier = "ric-InsertStyle-List")]
        pub ric_insert_style_list: SequenceOf<RANFunctionDefinitionInsertItem>,
    }
    impl RANFunctionDefinitionInsert {
        pub fn new(ric_insert_style_list: SequenceOf<RANFunctionDefinitionInsertItem>) -> Self {
            Self {
                ric_insert_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANFunctionDefinition-Insert-Indication-Item"
    )]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionInsertIndicationItem {
        #[rasn(identifier = "ric-InsertIndication-ID")]
        pub ric_insert_indication_id: RICInsertIndicationID,
        #[rasn(identifier = "ric-InsertIndication-Name")]
        pub ric_insert_indication_name: RICInsertIndicationName,
        #[rasn(size("1..=65535"), identifier = "ran-InsertIndicationParameters-List")]
        pub ran_insert_indication_parameters_list:
            Option<SequenceOf<InsertIndicationRANParameterItem>>,
    }
    impl RANFunctionDefinitionInsertIndicationItem {
        pub fn new(
            ric_insert_indication_id: RICInsertIndicationID,
            ric_insert_indication_name: RICInsertIndicationName,
            ran_insert_indication_parameters_list: Option<
                SequenceOf<InsertIndicationRANParameterItem>,
            >,
        ) -> Self {
            Self {
                ric_insert_indication_id,
                ric_insert_indication_name,
                ran_insert_indication_parameters_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Insert-Item")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionInsertItem {
        #[rasn(identifier = "ric-InsertStyle-Type")]
        pub ric_insert_style_type: RICStyleType,
        #[rasn(identifier = "ric-InsertStyle-Name")]
        pub ric_insert_style_name: RICStyleName,
        #[rasn(identifier = "ric-SupportedEventTriggerStyle-Type")]
        pub ric_supported_event_trigger_style_type: RICStyleType,
        #[rasn(identifier = "ric-ActionDefinitionFormat-Type")]
        pub ric_action_definition_format_type: RICFormatType,
        #[rasn(size("1..=65535"), identifier = "ric-InsertIndication-List")]
        pub ric_insert_indication_list:
            Option<SequenceOf<RANFunctionDefinitionInsertIndicationItem>>,
        #[rasn(identifier = "ric-IndicationHeaderFormat-Type")]
        pub ric_indication_header_format_type: RICFormatType,
        #[rasn(identifier = "ric-IndicationMessageFormat-Type")]
        pub ric_indication_message_format_type: RICFormatType,
        #[rasn(identifier = "ric-CallProcessIDFormat-Type")]
        pub ric_call_process_idformat_type: RICFormatType,
    }
    impl RANFunctionDefinitionInsertItem {
        pub fn new(
            ric_insert_style_type: RICStyleType,
            ric_insert_style_name: RICStyleName,
            ric_supported_event_trigger_style_type: RICStyleType,
            ric_action_definition_format_type: RICFormatType,
            ric_insert_indication_list: Option<
                SequenceOf<RANFunctionDefinitionInsertIndicationItem>,
            >,
            ric_indication_header_format_type: RICFormatType,
            ric_indication_message_format_type: RICFormatType,
            ric_call_process_idformat_type: RICFormatType,
        ) -> Self {
            Self {
                ric_insert_style_type,
                ric_insert_style_name,
                ric_supported_event_trigger_style_type,
                ric_action_definition_format_type,
                ric_insert_indication_list,
                ric_indication_header_format_type,
                ric_indication_message_format_type,
                ric_call_process_idformat_type,
            }
        }
    }
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " Policy"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Policy")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionPolicy {
        #[rasn(size("1..=63"), identifier = "ric-PolicyStyle-List")]
        pub ric_policy_style_list: SequenceOf<RANFunctionDefinitionPolicyItem>,
    }
    impl RANFunctionDefinitionPolicy {
        pub fn new(ric_policy_style_list: SequenceOf<RANFunctionDefinitionPolicyItem>) -> Self {
            Self {
                ric_policy_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANFunctionDefinition-Policy-Action-Item"
    )]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionPolicyActionItem {
        #[rasn(identifier = "ric-PolicyAction-ID")]
        pub ric_policy_action_id: RICControlActionID,
        #[rasn(identifier = "ric-PolicyAction-Name")]
        pub ric_policy_action_name: RICControlActionName,
        #[rasn(identifier = "ric-ActionDefinitionFormat-Type")]
        pub ric_action_definition_format_type: RICFormatType,
        #[rasn(size("1..=65535"), identifier = "ran-PolicyActionParameters-List")]
        pub ran_policy_action_parameters_list: Option<SequenceOf<PolicyActionRANParameterItem>>,
        #[rasn(size("1..=65535"), identifier = "ran-PolicyConditionParameters-List")]
        pub ran_policy_condition_parameters_list:
            Option<SequenceOf<PolicyConditionRANParameterItem>>,
    }
    impl RANFunctionDefinitionPolicyActionItem {
        pub fn new(
            ric_policy_action_id: RICControlActionID,
            ric_policy_action_name: RICControlActionName,
            ric_action_definition_format_type: RICFormatType,
            ran_policy_action_parameters_list: Option<SequenceOf<PolicyActionRANParameterItem>>,
            ran_policy_condition_parameters_list: Option<
                SequenceOf<PolicyConditionRANParameterItem>,
            >,
        ) -> Self {
            Self {
                ric_policy_action_id,
                ric_policy_action_name,
                ric_action_definition_format_type,
                ran_policy_action_parameters_list,
                ran_policy_condition_parameters_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Policy-Item")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionPolicyItem {
        #[rasn(identifier = "ric-PolicyStyle-Type")]
        pub ric_policy_style_type: RICStyleType,
        #[rasn(identifier = "ric-PolicyStyle-Name")]
        pub ric_policy_style_name: RICStyleName,
        #[rasn(identifier = "ric-SupportedEventTriggerStyle-Type")]
        pub ric_supported_event_trigger_style_type: RICStyleType,
        #[rasn(size("1..=65535"), identifier = "ric-PolicyAction-List")]
        pub ric_policy_action_list: Option<SequenceOf<RANFunctionDefinitionPolicyActionItem>>,
    }
    impl RANFunctionDefinitionPolicyItem {
        pub fn new(
            ric_policy_style_type: RICStyleType,
            ric_policy_style_name: RICStyleName,
            ric_supported_event_trigger_style_type: RICStyleType,
            ric_policy_action_list: Option<SequenceOf<RANFunctionDefinitionPolicyActionItem>>,
        ) -> Self {
            Self {
                ric_policy_style_type,
                ric_policy_style_name,
                ric_supported_event_trigger_style_type,
                ric_policy_action_list,
            }
        }
    }
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " Report"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Report")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionReport {
        #[rasn(size("1..=63"), identifier = "ric-ReportStyle-List")]
        pub ric_report_style_list: SequenceOf<RANFunctionDefinitionReportItem>,
    }
    impl RANFunctionDefinitionReport {
        pub fn new(ric_report_style_list: SequenceOf<RANFunctionDefinitionReportItem>) -> Self {
            Self {
                ric_report_style_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANFunctionDefinition-Report-Item")]
    #[non_exhaustive]
    pub struct RANFunctionDefinitionReportItem {
        #[rasn(identifier = "ric-ReportStyle-Type")]
        pub ric_report_style_type: RICStyleType,
        #[rasn(identifier = "ric-ReportStyle-Name")]
        pub ric_report_style_name: RICStyleName,
        #[rasn(identifier = "ric-SupportedEventTriggerStyle-Type")]
        pub ric_supported_event_trigger_style_type: RICStyleType,
        #[rasn(identifier = "ric-ReportActionFormat-Type")]
        pub ric_report_action_format_type: RICFormatType,
        #[rasn(identifier = "ric-IndicationHeaderFormat-Type")]
        pub ric_indication_header_format_type: RICFormatType,
        #[rasn(identifier = "ric-IndicationMessageFormat-Type")]
        pub ric_indication_message_format_type: RICFormatType,
        #[rasn(size("1..=65535"), identifier = "ran-ReportParameters-List")]
        pub ran_report_parameters_list: Option<SequenceOf<ReportRANParameterItem>>,
    }
    impl RANFunctionDefinitionReportItem {
        pub fn new(
            ric_report_style_type: RICStyleType,
            ric_report_style_name: RICStyleName,
            ric_supported_event_trigger_style_type: RICStyleType,
            ric_report_action_format_type: RICFormatType,
            ric_indication_header_format_type: RICFormatType,
            ric_indication_message_format_type: RICFormatType,
            ran_report_parameters_list: Option<SequenceOf<ReportRANParameterItem>>,
        ) -> Self {
            Self {
                ric_report_style_type,
                ric_report_style_name,
                ric_supported_event_trigger_style_type,
                ric_report_action_format_type,
                ric_indication_header_format_type,
                ric_indication_message_format_type,
                ran_report_parameters_list,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-Definition")]
    #[non_exhaustive]
    pub struct RANParameterDefinition {
        #[rasn(identifier = "ranParameter-Definition-Choice")]
        pub ran_parameter_definition_choice: RANParameterDefinitionChoice,
    }
    impl RANParameterDefinition {
        pub fn new(ran_parameter_definition_choice: RANParameterDefinitionChoice) -> Self {
            Self {
                ran_parameter_definition_choice,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "RANParameter-Definition-Choice")]
    #[non_exhaustive]
    pub enum RANParameterDefinitionChoice {
        choiceLIST(RANParameterDefinitionChoiceLIST),
        choiceSTRUCTURE(RANParameterDefinitionChoiceSTRUCTURE),
    }
    impl From<RANParameterDefinitionChoiceLIST> for RANParameterDefinitionChoice {
        fn from(value: RANParameterDefinitionChoiceLIST) -> Self {
            Self::choiceLIST(value)
        }
    }
    impl From<RANParameterDefinitionChoiceSTRUCTURE> for RANParameterDefinitionChoice {
        fn from(value: RANParameterDefinitionChoiceSTRUCTURE) -> Self {
            Self::choiceSTRUCTURE(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-Definition-Choice-LIST")]
    #[non_exhaustive]
    pub struct RANParameterDefinitionChoiceLIST {
        #[rasn(size("1..=65535"), identifier = "ranParameter-List")]
        pub ran_parameter_list: SequenceOf<RANParameterDefinitionChoiceLISTItem>,
    }
    impl RANParameterDefinitionChoiceLIST {
        pub fn new(ran_parameter_list: SequenceOf<RANParameterDefinitionChoiceLISTItem>) -> Self {
            Self { ran_parameter_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-Definition-Choice-LIST-Item"
    )]
    #[non_exhaustive]
    pub struct RANParameterDefinitionChoiceLISTItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl RANParameterDefinitionChoiceLISTItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-Definition-Choice-STRUCTURE"
    )]
    #[non_exhaustive]
    pub struct RANParameterDefinitionChoiceSTRUCTURE {
        #[rasn(size("1..=65535"), identifier = "ranParameter-STRUCTURE")]
        pub ran_parameter_structure: SequenceOf<RANParameterDefinitionChoiceSTRUCTUREItem>,
    }
    impl RANParameterDefinitionChoiceSTRUCTURE {
        pub fn new(
            ran_parameter_structure: SequenceOf<RANParameterDefinitionChoiceSTRUCTUREItem>,
        ) -> Self {
            Self {
                ran_parameter_structure,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-Definition-Choice-STRUCTURE-Item"
    )]
    #[non_exhaustive]
    pub struct RANParameterDefinitionChoiceSTRUCTUREItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl RANParameterDefinitionChoiceSTRUCTUREItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[doc = " RAN Parameter related IEs"]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = ""]
    #[doc = "-"]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RANParameter-ID",
        value("1..=4294967295", extensible)
    )]
    pub struct RANParameterID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-LIST")]
    #[non_exhaustive]
    pub struct RANParameterLIST {
        #[rasn(size("1..=65535"), identifier = "list-of-ranParameter")]
        pub list_of_ran_parameter: SequenceOf<RANParameterSTRUCTURE>,
    }
    impl RANParameterLIST {
        pub fn new(list_of_ran_parameter: SequenceOf<RANParameterSTRUCTURE>) -> Self {
            Self {
                list_of_ran_parameter,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RANParameter-Name",
        size("1..=150", extensible)
    )]
    pub struct RANParameterName(pub PrintableString);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-STRUCTURE")]
    #[non_exhaustive]
    pub struct RANParameterSTRUCTURE {
        #[rasn(size("1..=65535"), identifier = "sequence-of-ranParameters")]
        pub sequence_of_ran_parameters: Option<SequenceOf<RANParameterSTRUCTUREItem>>,
    }
    impl RANParameterSTRUCTURE {
        pub fn new(
            sequence_of_ran_parameters: Option<SequenceOf<RANParameterSTRUCTUREItem>>,
        ) -> Self {
            Self {
                sequence_of_ran_parameters,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-STRUCTURE-Item")]
    #[non_exhaustive]
    pub struct RANParameterSTRUCTUREItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl RANParameterSTRUCTUREItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=255"), identifier = "RANParameter-Testing")]
    pub struct RANParameterTesting(pub SequenceOf<RANParameterTestingItem>);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags)]
    #[non_exhaustive]
    pub enum RANParameterTestingItemRanParameterType {
        #[rasn(identifier = "ranP-Choice-List")]
        ranP_Choice_List(RANParameterTestingItemChoiceList),
        #[rasn(identifier = "ranP-Choice-Structure")]
        ranP_Choice_Structure(RANParameterTestingItemChoiceStructure),
        #[rasn(identifier = "ranP-Choice-ElementTrue")]
        ranP_Choice_ElementTrue(RANParameterTestingItemChoiceElementTrue),
        #[rasn(identifier = "ranP-Choice-ElementFalse")]
        ranP_Choice_ElementFalse(RANParameterTestingItemChoiceElementFalse),
    }
    impl From<RANParameterTestingItemChoiceList> for RANParameterTestingItemRanParameterType {
        fn from(value: RANParameterTestingItemChoiceList) -> Self {
            Self::ranP_Choice_List(value)
        }
    }
    impl From<RANParameterTestingItemChoiceStructure> for RANParameterTestingItemRanParameterType {
        fn from(value: RANParameterTestingItemChoiceStructure) -> Self {
            Self::ranP_Choice_Structure(value)
        }
    }
    impl From<RANParameterTestingItemChoiceElementTrue> for RANParameterTestingItemRanParameterType {
        fn from(value: RANParameterTestingItemChoiceElementTrue) -> Self {
            Self::ranP_Choice_ElementTrue(value)
        }
    }
    impl From<RANParameterTestingItemChoiceElementFalse> for RANParameterTestingItemRanParameterType {
        fn from(value: RANParameterTestingItemChoiceElementFalse) -> Self {
            Self::ranP_Choice_ElementFalse(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-Testing-Item")]
    #[non_exhaustive]
    pub struct RANParameterTestingItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-Type")]
        pub ran_parameter_type: RANParameterTestingItemRanParameterType,
    }
    impl RANParameterTestingItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_type: RANParameterTestingItemRanParameterType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-Testing-Item-Choice-ElementFalse"
    )]
    #[non_exhaustive]
    pub struct RANParameterTestingItemChoiceElementFalse {
        #[rasn(identifier = "ranParameter-TestCondition")]
        pub ran_parameter_test_condition: RANParameterTestingCondition,
        #[rasn(identifier = "ranParameter-Value")]
        pub ran_parameter_value: Option<RANParameterValue>,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl RANParameterTestingItemChoiceElementFalse {
        pub fn new(
            ran_parameter_test_condition: RANParameterTestingCondition,
            ran_parameter_value: Option<RANParameterValue>,
            logical_or: Option<LogicalOR>,
        ) -> Self {
            Self {
                ran_parameter_test_condition,
                ran_parameter_value,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-Testing-Item-Choice-ElementTrue"
    )]
    #[non_exhaustive]
    pub struct RANParameterTestingItemChoiceElementTrue {
        #[rasn(identifier = "ranParameter-value")]
        pub ran_parameter_value: RANParameterValue,
    }
    impl RANParameterTestingItemChoiceElementTrue {
        pub fn new(ran_parameter_value: RANParameterValue) -> Self {
            Self {
                ran_parameter_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-Testing-Item-Choice-List")]
    #[non_exhaustive]
    pub struct RANParameterTestingItemChoiceList {
        #[rasn(identifier = "ranParameter-List")]
        pub ran_parameter_list: RANParameterTestingLIST,
    }
    impl RANParameterTestingItemChoiceList {
        pub fn new(ran_parameter_list: RANParameterTestingLIST) -> Self {
            Self { ran_parameter_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-Testing-Item-Choice-Structure"
    )]
    #[non_exhaustive]
    pub struct RANParameterTestingItemChoiceStructure {
        #[rasn(identifier = "ranParameter-Structure")]
        pub ran_parameter_structure: RANParameterTestingSTRUCTURE,
    }
    impl RANParameterTestingItemChoiceStructure {
        pub fn new(ran_parameter_structure: RANParameterTestingSTRUCTURE) -> Self {
            Self {
                ran_parameter_structure,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(delegate, size("1..=65535"), identifier = "RANParameter-Testing-LIST")]
    pub struct RANParameterTestingLIST(pub SequenceOf<RANParameterTestingItem>);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        size("1..=65535"),
        identifier = "RANParameter-Testing-STRUCTURE"
    )]
    pub struct RANParameterTestingSTRUCTURE(pub SequenceOf<RANParameterTestingItem>);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum RANParameterTestingConditionRanPChoiceComparison {
        equal = 0,
        difference = 1,
        greaterthan = 2,
        lessthan = 3,
        contains = 4,
        #[rasn(identifier = "starts-with")]
        starts_with = 5,
    }
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum RANParameterTestingConditionRanPChoicePresence {
        present = 0,
        configured = 1,
        rollover = 2,
        #[rasn(identifier = "non-zero")]
        non_zero = 3,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "RANParameter-TestingCondition")]
    #[non_exhaustive]
    pub enum RANParameterTestingCondition {
        #[rasn(identifier = "ranP-Choice-comparison")]
        ranP_Choice_comparison(RANParameterTestingConditionRanPChoiceComparison),
        #[rasn(identifier = "ranP-Choice-presence")]
        ranP_Choice_presence(RANParameterTestingConditionRanPChoicePresence),
    }
    impl From<RANParameterTestingConditionRanPChoiceComparison> for RANParameterTestingCondition {
        fn from(value: RANParameterTestingConditionRanPChoiceComparison) -> Self {
            Self::ranP_Choice_comparison(value)
        }
    }
    impl From<RANParameterTestingConditionRanPChoicePresence> for RANParameterTestingCondition {
        fn from(value: RANParameterTestingConditionRanPChoicePresence) -> Self {
            Self::ranP_Choice_presence(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "RANParameter-Value")]
    #[non_exhaustive]
    pub enum RANParameterValue {
        valueBoolean(bool),
        valueInt(Integer),
        valueReal(crate::e2::sm::real::AperReal),
        valueBitS(BitString),
        valueOctS(OctetString),
        valuePrintableString(PrintableString),
    }
    impl From<bool> for RANParameterValue {
        fn from(value: bool) -> Self {
            Self::valueBoolean(value)
        }
    }
    impl From<Integer> for RANParameterValue {
        fn from(value: Integer) -> Self {
            Self::valueInt(value)
        }
    }
    impl From<crate::e2::sm::real::AperReal> for RANParameterValue {
        fn from(value: crate::e2::sm::real::AperReal) -> Self {
            Self::valueReal(value)
        }
    }
    impl From<BitString> for RANParameterValue {
        fn from(value: BitString) -> Self {
            Self::valueBitS(value)
        }
    }
    impl From<OctetString> for RANParameterValue {
        fn from(value: OctetString) -> Self {
            Self::valueOctS(value)
        }
    }
    impl From<PrintableString> for RANParameterValue {
        fn from(value: PrintableString) -> Self {
            Self::valuePrintableString(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "RANParameter-ValueType")]
    #[non_exhaustive]
    pub enum RANParameterValueType {
        #[rasn(identifier = "ranP-Choice-ElementTrue")]
        ranP_Choice_ElementTrue(RANParameterValueTypeChoiceElementTrue),
        #[rasn(identifier = "ranP-Choice-ElementFalse")]
        ranP_Choice_ElementFalse(RANParameterValueTypeChoiceElementFalse),
        #[rasn(identifier = "ranP-Choice-Structure")]
        ranP_Choice_Structure(RANParameterValueTypeChoiceStructure),
        #[rasn(identifier = "ranP-Choice-List")]
        ranP_Choice_List(RANParameterValueTypeChoiceList),
    }
    impl From<RANParameterValueTypeChoiceElementTrue> for RANParameterValueType {
        fn from(value: RANParameterValueTypeChoiceElementTrue) -> Self {
            Self::ranP_Choice_ElementTrue(value)
        }
    }
    impl From<RANParameterValueTypeChoiceElementFalse> for RANParameterValueType {
        fn from(value: RANParameterValueTypeChoiceElementFalse) -> Self {
            Self::ranP_Choice_ElementFalse(value)
        }
    }
    impl From<RANParameterValueTypeChoiceStructure> for RANParameterValueType {
        fn from(value: RANParameterValueTypeChoiceStructure) -> Self {
            Self::ranP_Choice_Structure(value)
        }
    }
    impl From<RANParameterValueTypeChoiceList> for RANParameterValueType {
        fn from(value: RANParameterValueTypeChoiceList) -> Self {
            Self::ranP_Choice_List(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-ValueType-Choice-ElementFalse"
    )]
    #[non_exhaustive]
    pub struct RANParameterValueTypeChoiceElementFalse {
        #[rasn(identifier = "ranParameter-value")]
        pub ran_parameter_value: Option<RANParameterValue>,
    }
    impl RANParameterValueTypeChoiceElementFalse {
        pub fn new(ran_parameter_value: Option<RANParameterValue>) -> Self {
            Self {
                ran_parameter_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        automatic_tags,
        identifier = "RANParameter-ValueType-Choice-ElementTrue"
    )]
    #[non_exhaustive]
    pub struct RANParameterValueTypeChoiceElementTrue {
        #[rasn(identifier = "ranParameter-value")]
        pub ran_parameter_value: RANParameterValue,
    }
    impl RANParameterValueTypeChoiceElementTrue {
        pub fn new(ran_parameter_value: RANParameterValue) -> Self {
            Self {
                ran_parameter_value,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-ValueType-Choice-List")]
    #[non_exhaustive]
    pub struct RANParameterValueTypeChoiceList {
        #[rasn(identifier = "ranParameter-List")]
        pub ran_parameter_list: RANParameterLIST,
    }
    impl RANParameterValueTypeChoiceList {
        pub fn new(ran_parameter_list: RANParameterLIST) -> Self {
            Self { ran_parameter_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RANParameter-ValueType-Choice-Structure")]
    #[non_exhaustive]
    pub struct RANParameterValueTypeChoiceStructure {
        #[rasn(identifier = "ranParameter-Structure")]
        pub ran_parameter_structure: RANParameterSTRUCTURE,
    }
    impl RANParameterValueTypeChoiceStructure {
        pub fn new(ran_parameter_structure: RANParameterSTRUCTURE) -> Self {
            Self {
                ran_parameter_structure,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-CallProcessBreakpoint-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICCallProcessBreakpointID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-CallProcessBreakpoint-Name",
        size("1..=150", extensible)
    )]
    pub struct RICCallProcessBreakpointName(pub PrintableString);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-CallProcessType-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICCallProcessTypeID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-CallProcessType-Name",
        size("1..=150", extensible)
    )]
    pub struct RICCallProcessTypeName(pub PrintableString);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-ControlAction-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICControlActionID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-ControlAction-Name",
        size("1..=150", extensible)
    )]
    pub struct RICControlActionName(pub PrintableString);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-EventTrigger-Cell-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICEventTriggerCellID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-EventTrigger-UE-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICEventTriggerUEID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-EventTrigger-UEevent-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICEventTriggerUEeventID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-EventTriggerCondition-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICEventTriggerConditionID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-InsertIndication-ID",
        value("1..=65535", extensible)
    )]
    pub struct RICInsertIndicationID(pub Integer);
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(
        delegate,
        identifier = "RIC-InsertIndication-Name",
        size("1..=150", extensible)
    )]
    pub struct RICInsertIndicationName(pub PrintableString);
    #[doc = " Inner type "]
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated)]
    #[non_exhaustive]
    pub enum RICPolicyActionRicPolicyDecision {
        accept = 0,
        reject = 1,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RIC-PolicyAction")]
    #[non_exhaustive]
    pub struct RICPolicyAction {
        #[rasn(identifier = "ric-PolicyAction-ID")]
        pub ric_policy_action_id: RICControlActionID,
        #[rasn(size("1..=65535"), identifier = "ranParameters-List")]
        pub ran_parameters_list: Option<SequenceOf<RICPolicyActionRANParameterItem>>,
        #[rasn(extension_addition, identifier = "ric-PolicyDecision")]
        pub ric_policy_decision: Option<RICPolicyActionRicPolicyDecision>,
    }
    impl RICPolicyAction {
        pub fn new(
            ric_policy_action_id: RICControlActionID,
            ran_parameters_list: Option<SequenceOf<RICPolicyActionRANParameterItem>>,
            ric_policy_decision: Option<RICPolicyActionRicPolicyDecision>,
        ) -> Self {
            Self {
                ric_policy_action_id,
                ran_parameters_list,
                ric_policy_decision,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "RIC-PolicyAction-RANParameter-Item")]
    #[non_exhaustive]
    pub struct RICPolicyActionRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-valueType")]
        pub ran_parameter_value_type: RANParameterValueType,
    }
    impl RICPolicyActionRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_value_type: RANParameterValueType,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_value_type,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq, Copy)]
    #[rasn(enumerated, identifier = "RRC-State")]
    #[non_exhaustive]
    pub enum RRCState {
        #[rasn(identifier = "rrc-connected")]
        rrc_connected = 0,
        #[rasn(identifier = "rrc-inactive")]
        rrc_inactive = 1,
        #[rasn(identifier = "rrc-idle")]
        rrc_idle = 2,
        any = 3,
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "Report-RANParameter-Item")]
    #[non_exhaustive]
    pub struct ReportRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl ReportRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(choice, automatic_tags, identifier = "TriggerType-Choice")]
    #[non_exhaustive]
    pub enum TriggerTypeChoice {
        #[rasn(identifier = "triggerType-Choice-RRCstate")]
        triggerType_Choice_RRCstate(TriggerTypeChoiceRRCstate),
        #[rasn(identifier = "triggerType-Choice-UEID")]
        triggerType_Choice_UEID(TriggerTypeChoiceUEID),
        #[rasn(identifier = "triggerType-Choice-L2state")]
        triggerType_Choice_L2state(TriggerTypeChoiceL2state),
    }
    impl From<TriggerTypeChoiceRRCstate> for TriggerTypeChoice {
        fn from(value: TriggerTypeChoiceRRCstate) -> Self {
            Self::triggerType_Choice_RRCstate(value)
        }
    }
    impl From<TriggerTypeChoiceUEID> for TriggerTypeChoice {
        fn from(value: TriggerTypeChoiceUEID) -> Self {
            Self::triggerType_Choice_UEID(value)
        }
    }
    impl From<TriggerTypeChoiceL2state> for TriggerTypeChoice {
        fn from(value: TriggerTypeChoiceL2state) -> Self {
            Self::triggerType_Choice_L2state(value)
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "TriggerType-Choice-L2state")]
    #[non_exhaustive]
    pub struct TriggerTypeChoiceL2state {
        #[rasn(identifier = "associatedL2variables")]
        pub associated_l2variables: RANParameterTesting,
    }
    impl TriggerTypeChoiceL2state {
        pub fn new(associated_l2variables: RANParameterTesting) -> Self {
            Self {
                associated_l2variables,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "TriggerType-Choice-RRCstate")]
    #[non_exhaustive]
    pub struct TriggerTypeChoiceRRCstate {
        #[rasn(size("1..=8"), identifier = "rrcState-List")]
        pub rrc_state_list: SequenceOf<TriggerTypeChoiceRRCstateItem>,
    }
    impl TriggerTypeChoiceRRCstate {
        pub fn new(rrc_state_list: SequenceOf<TriggerTypeChoiceRRCstateItem>) -> Self {
            Self { rrc_state_list }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "TriggerType-Choice-RRCstate-Item")]
    #[non_exhaustive]
    pub struct TriggerTypeChoiceRRCstateItem {
        #[rasn(identifier = "stateChangedTo")]
        pub state_changed_to: RRCState,
        #[rasn(identifier = "logicalOR")]
        pub logical_or: Option<LogicalOR>,
    }
    impl TriggerTypeChoiceRRCstateItem {
        pub fn new(state_changed_to: RRCState, logical_or: Option<LogicalOR>) -> Self {
            Self {
                state_changed_to,
                logical_or,
            }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "TriggerType-Choice-UEID")]
    #[non_exhaustive]
    pub struct TriggerTypeChoiceUEID {
        #[rasn(value("1..=512", extensible), identifier = "ueIDchange-ID")]
        pub ue_idchange_id: Integer,
    }
    impl TriggerTypeChoiceUEID {
        pub fn new(ue_idchange_id: Integer) -> Self {
            Self { ue_idchange_id }
        }
    }
    #[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]
    #[rasn(automatic_tags, identifier = "UEIdentification-RANParameter-Item")]
    #[non_exhaustive]
    pub struct UEIdentificationRANParameterItem {
        #[rasn(identifier = "ranParameter-ID")]
        pub ran_parameter_id: RANParameterID,
        #[rasn(identifier = "ranParameter-name")]
        pub ran_parameter_name: RANParameterName,
        #[rasn(extension_addition, identifier = "ranParameter-Definition")]
        pub ran_parameter_definition: Option<RANParameterDefinition>,
    }
    impl UEIdentificationRANParameterItem {
        pub fn new(
            ran_parameter_id: RANParameterID,
            ran_parameter_name: RANParameterName,
            ran_parameter_definition: Option<RANParameterDefinition>,
        ) -> Self {
            Self {
                ran_parameter_id,
                ran_parameter_name,
                ran_parameter_definition,
            }
        }
    }
    pub static MAXNOOF_ASSOCIATED_RANPARAMETERS: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_CALL_PROCESS_BREAKPOINTS: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_CALL_PROCESS_TYPES: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_CELL_ID: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_CELL_INFO: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_CONTROL_ACTION: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_E2_INFO_CHANGES: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_INSERT_INDICATION: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_INSERT_INDICATION_ACTIONS: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(63i128));
    pub static MAXNOOF_ITEMSIN_LIST: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    #[doc = " *****************************************************"]
    #[doc = " CONSTANTS"]
    #[doc = " *****************************************************"]
    pub static MAXNOOF_MESSAGES: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_MUL_CTRL_ACTIONS: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(63i128));
    pub static MAXNOOF_NEIGHBOUR_CELL: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_PARAMETERS_TO_REPORT: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_PARAMETERSIN_STRUCTURE: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_POLICY_ACTION: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_POLICY_CONDITIONS: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_RANOUTCOME_PARAMETERS: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(255i128));
    pub static MAXNOOF_RANPARAM_TEST: LazyLock<Integer> = LazyLock::new(|| Integer::from(255i128));
    pub static MAXNOOF_RICSTYLES: LazyLock<Integer> = LazyLock::new(|| Integer::from(63i128));
    pub static MAXNOOF_RRCSTATE: LazyLock<Integer> = LazyLock::new(|| Integer::from(8i128));
    pub static MAXNOOF_UEID: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_UEINFO: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_UEINFO_CHANGES: LazyLock<Integer> =
        LazyLock::new(|| Integer::from(65535i128));
    pub static MAXNOOF_UEEVENT_INFO: LazyLock<Integer> = LazyLock::new(|| Integer::from(65535i128));
}
