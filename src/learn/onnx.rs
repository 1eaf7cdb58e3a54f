//! ONNX export of a [`QNet`], written as the prost types `tract-onnx` exposes (`tract_onnx::pb`).
//!
//! The graph: `state [batch, 13]` (19 with the predicted observation) -> (`Gemm(transB = 1)`
//! -> `Relu`) x 3 -> `Gemm(transB = 1)` -> `q_values [batch, 3]`, weights stored `[out, in]`
//! as float initialisers, IR version 8, opset 17, a symbolic batch dimension. `metadata_props`
//! carry what a loader must check (the observation layout and normalisation, the network hash)
//! and how the model was made.

use prost::Message;
use tract_onnx::pb;

use super::qnet::QNet;

/// ONNX IR version written.
pub const IR_VERSION: i64 = 8;
/// Default-domain opset written.
pub const OPSET: i64 = 17;
/// Name of the input tensor.
pub const INPUT: &str = "state";
/// Name of the output tensor.
pub const OUTPUT: &str = "q_values";

fn tensor_type(dims: &[Option<i64>]) -> pb::TypeProto {
    use pb::tensor_shape_proto::{Dimension, dimension::Value};
    pb::TypeProto {
        denotation: String::new(),
        value: Some(pb::type_proto::Value::TensorType(pb::type_proto::Tensor {
            elem_type: pb::tensor_proto::DataType::Float as i32,
            shape: Some(pb::TensorShapeProto {
                dim: dims
                    .iter()
                    .map(|d| Dimension {
                        denotation: String::new(),
                        value: Some(match d {
                            Some(v) => Value::DimValue(*v),
                            None => Value::DimParam("batch".into()),
                        }),
                    })
                    .collect(),
            }),
        })),
    }
}

fn initializer(name: String, dims: Vec<i64>, data: &[f32]) -> pb::TensorProto {
    pb::TensorProto {
        dims,
        data_type: pb::tensor_proto::DataType::Float as i32,
        float_data: data.to_vec(),
        name,
        ..Default::default()
    }
}

/// The ModelProto of `net` with `metadata` as `metadata_props`.
pub fn model_proto(net: &QNet, metadata: &[(String, String)]) -> pb::ModelProto {
    let mut nodes = Vec::new();
    let mut inits = Vec::new();
    let mut prev = INPUT.to_string();
    let n = net.layers.len();
    for (l, layer) in net.layers.iter().enumerate() {
        let (w, b) = (format!("W{l}"), format!("b{l}"));
        inits.push(initializer(
            w.clone(),
            vec![layer.out_dim as i64, layer.in_dim as i64],
            &layer.w,
        ));
        inits.push(initializer(b.clone(), vec![layer.out_dim as i64], &layer.b));
        let gemm_out = if l + 1 == n {
            OUTPUT.to_string()
        } else {
            format!("z{l}")
        };
        nodes.push(pb::NodeProto {
            input: vec![prev.clone(), w, b],
            output: vec![gemm_out.clone()],
            name: format!("gemm{l}"),
            op_type: "Gemm".into(),
            attribute: vec![pb::AttributeProto {
                name: "transB".into(),
                r#type: pb::attribute_proto::AttributeType::Int as i32,
                i: 1,
                ..Default::default()
            }],
            ..Default::default()
        });
        if l + 1 < n {
            let relu_out = format!("h{l}");
            nodes.push(pb::NodeProto {
                input: vec![gemm_out],
                output: vec![relu_out.clone()],
                name: format!("relu{l}"),
                op_type: "Relu".into(),
                ..Default::default()
            });
            prev = relu_out;
        }
    }
    pb::ModelProto {
        ir_version: IR_VERSION,
        opset_import: vec![pb::OperatorSetIdProto {
            domain: String::new(),
            version: OPSET,
        }],
        producer_name: "uav-handover".into(),
        producer_version: env!("CARGO_PKG_VERSION").into(),
        doc_string: format!(
            "Q-network for UAV handover: state [batch, {}] -> q_values [batch, {}]",
            net.in_dim(),
            net.out_dim()
        ),
        graph: Some(pb::GraphProto {
            node: nodes,
            name: "qnet".into(),
            initializer: inits,
            input: vec![pb::ValueInfoProto {
                name: INPUT.into(),
                r#type: Some(tensor_type(&[None, Some(net.in_dim() as i64)])),
                doc_string: "normalised observation (see policy::observation)".into(),
            }],
            output: vec![pb::ValueInfoProto {
                name: OUTPUT.into(),
                r#type: Some(tensor_type(&[None, Some(net.out_dim() as i64)])),
                doc_string: "Q-value of stay, hand over to strongest other, to second strongest"
                    .into(),
            }],
            ..Default::default()
        }),
        metadata_props: metadata
            .iter()
            .map(|(k, v)| pb::StringStringEntryProto {
                key: k.clone(),
                value: v.clone(),
            })
            .collect(),
        ..Default::default()
    }
}

/// The encoded ONNX file of `net`.
pub fn to_onnx_bytes(net: &QNet, metadata: &[(String, String)]) -> Vec<u8> {
    model_proto(net, metadata).encode_to_vec()
}

/// Reads the weights back from an ONNX file written by [`to_onnx_bytes`] (for fine-tuning a
/// shipped model), with its metadata.
pub fn from_onnx_bytes(bytes: &[u8]) -> Result<(QNet, Vec<(String, String)>), String> {
    let m = pb::ModelProto::decode(bytes).map_err(|e| format!("not an ONNX model: {e}"))?;
    let g = m.graph.ok_or("ONNX model has no graph")?;
    let get = |name: &str| -> Result<&pb::TensorProto, String> {
        g.initializer
            .iter()
            .find(|t| t.name == name)
            .ok_or_else(|| format!("initializer {name} missing"))
    };
    let mut layers = Vec::new();
    for l in 0.. {
        let Ok(w) = get(&format!("W{l}")) else { break };
        let b = get(&format!("b{l}"))?;
        if w.dims.len() != 2
            || w.float_data.len() != (w.dims[0] * w.dims[1]) as usize
            || b.float_data.len() != w.dims[0] as usize
        {
            return Err(format!(
                "layer {l}: weights are not a float [out, in] matrix with [out] biases"
            ));
        }
        layers.push(super::qnet::Dense {
            in_dim: w.dims[1] as usize,
            out_dim: w.dims[0] as usize,
            w: w.float_data.clone(),
            b: b.float_data.clone(),
        });
    }
    if layers.is_empty() {
        return Err("no W0/b0 initialisers: not a uav-handover Q-network".into());
    }
    let md = m
        .metadata_props
        .into_iter()
        .map(|e| (e.key, e.value))
        .collect();
    Ok((QNet { layers }, md))
}

/// The metadata every exported model carries: observation layout and normalisation, network
/// hash, preset, algorithm, which model it is (`global`, `finetuned`, `path-3`), the
/// hyperparameters, the training command and the git commit.
pub fn metadata(
    scenario: &crate::scenario::Scenario,
    algo: super::trainer::Algo,
    kind: &str,
    hyper: &super::trainer::Hyper,
    command: &str,
    commit: &str,
) -> Vec<(String, String)> {
    use crate::policy::ddqn::{KEY_ALGO, KEY_NETWORK_HASH};
    let mut md = hyper.normalisation(scenario).to_metadata();
    md.push((KEY_NETWORK_HASH.into(), scenario.network_hash()));
    md.push((KEY_ALGO.into(), algo.as_str().into()));
    md.push((
        "uav_handover.preset".into(),
        scenario.radio.preset.to_string(),
    ));
    md.push(("uav_handover.model".into(), kind.into()));
    md.push((
        "uav_handover.hyperparameters".into(),
        serde_json::to_string(hyper).unwrap_or_default(),
    ));
    md.push(("uav_handover.training_command".into(), command.into()));
    md.push(("uav_handover.git_commit".into(), commit.into()));
    md
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::learn::qnet::Workspace;
    use crate::learn::trainer::{Algo, Hyper};
    use crate::policy::ddqn::{ModelError, QModel};
    use crate::rng::{Purpose, stream};
    use crate::scenario::{Preset, Scenario};
    use rand::Rng;

    fn net() -> QNet {
        QNet::new(
            &Hyper::defaults(Algo::Ddqn).sizes(),
            &mut stream(Purpose::Other, &[11]),
        )
    }

    #[test]
    fn tract_q_values_equal_the_rust_forward_pass() {
        let s = Scenario::default_scenario();
        let n = net();
        let md = metadata(
            &s,
            Algo::Ddqn,
            "test",
            &Hyper::defaults(Algo::Ddqn),
            "test",
            "none",
        );
        let model = Arc::new(QModel::from_bytes(&to_onnx_bytes(&n, &md), &s, "test").unwrap());
        let mut session = model.session().unwrap();
        let mut rng = stream(Purpose::Other, &[12]);
        for batch in [1usize, 7, 64] {
            let x: Vec<f32> = (0..batch * 13)
                .map(|_| rng.random_range(-1.5..1.5))
                .collect();
            let mut ws = Workspace::default();
            let rust = n.forward(&x, batch, &mut ws).to_vec();
            let mut out = Vec::new();
            session.q_values(&x, batch, &mut out).unwrap();
            let diff = rust
                .iter()
                .zip(&out)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max);
            assert!(diff <= 1e-5, "batch {batch}: max abs diff {diff}");
        }
    }

    #[test]
    fn export_round_trips_weights_and_metadata() {
        let s = Scenario::default_scenario();
        let n = net();
        let md = metadata(
            &s,
            Algo::Dqn,
            "global",
            &Hyper::defaults(Algo::Dqn),
            "cmd",
            "abc",
        );
        let (back, md2) = from_onnx_bytes(&to_onnx_bytes(&n, &md)).unwrap();
        assert_eq!(back, n);
        assert_eq!(md2, md);
    }

    #[test]
    fn a_model_for_another_network_is_refused_with_both_hashes() {
        let s = Scenario::default_scenario();
        let mut other = s.clone();
        other.radio.preset = Preset::Paper;
        let md = metadata(
            &other,
            Algo::Ddqn,
            "global",
            &Hyper::defaults(Algo::Ddqn),
            "cmd",
            "abc",
        );
        let err = QModel::from_bytes(&to_onnx_bytes(&net(), &md), &s, "m.onnx").unwrap_err();
        assert!(matches!(err, ModelError::WrongNetwork { .. }), "{err}");
        let text = err.to_string();
        assert!(
            text.contains(&s.network_hash()) && text.contains(&other.network_hash()),
            "{text}"
        );
    }

    #[test]
    fn a_predicted_model_is_refused_under_another_outage_threshold() {
        let s = Scenario::default_scenario();
        let mut h = Hyper::defaults(Algo::Ddqn);
        h.observation = crate::policy::observation::Layout::Predicted;
        let n = QNet::new(&h.sizes(), &mut stream(Purpose::Other, &[13]));
        let bytes = to_onnx_bytes(&n, &metadata(&s, Algo::Ddqn, "global", &h, "cmd", "abc"));
        let model = QModel::from_bytes(&bytes, &s, "m.onnx").unwrap();
        assert_eq!(model.normalisation().dim(), 19);
        let mut other = s.clone();
        other.handover.sinr_threshold_db -= 2.0;
        let err = QModel::from_bytes(&bytes, &other, "m.onnx").unwrap_err();
        assert!(err.to_string().contains("obs.threshold_db"), "{err}");
    }
}
