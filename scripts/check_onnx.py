#!/usr/bin/env python3
"""Independent check of the shipped ONNX models (CI only; never a product dependency).

For each model: onnx.checker.check_model(full_check=True) (which includes strict shape
inference), then onnxruntime on the random states that `uav-handover inspect --qvalues`
evaluated with tract; the Q-values must agree to 1e-5.

usage: check_onnx.py MODEL.onnx INSPECT.json [MODEL.onnx INSPECT.json ...]
"""
import json
import sys

import numpy as np
import onnx
import onnxruntime as ort


def check(model_path: str, inspect_path: str) -> float:
    model = onnx.load(model_path)
    onnx.checker.check_model(model, full_check=True)
    meta = {p.key: p.value for p in model.metadata_props}
    for key in ("obs.layout", "uav_handover.network_hash", "uav_handover.algo"):
        assert key in meta, f"{model_path}: metadata {key} missing"
    ref = json.load(open(inspect_path))
    states = np.asarray(ref["states"], dtype=np.float32)
    tract_q = np.asarray(ref["q_values"], dtype=np.float32)
    sess = ort.InferenceSession(model_path, providers=["CPUExecutionProvider"])
    (q,) = sess.run(["q_values"], {"state": states})
    diff = float(np.max(np.abs(q - tract_q)))
    assert q.shape == tract_q.shape, f"{model_path}: shape {q.shape} vs {tract_q.shape}"
    assert diff <= 1e-5, f"{model_path}: onnxruntime and tract differ by {diff}"
    return diff


def main() -> int:
    args = sys.argv[1:]
    if not args or len(args) % 2:
        print(__doc__)
        return 2
    for m, j in zip(args[::2], args[1::2]):
        d = check(m, j)
        print(f"ok {m}: onnx.checker full_check passed, onnxruntime vs tract max |diff| = {d:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
