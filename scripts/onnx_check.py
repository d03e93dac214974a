#!/usr/bin/python3
"""Checks an ONNX actor written by `hmloco export-policy --format onnx` against its policy file.

onnx.checker (full check, with shape inference) validates the model; then the graph is run by a
small numpy interpreter of the operators the export uses (Sub, Mul, Clip, Gemm, Elu, Relu, Tanh;
ONNX 1.12 in Debian 12 has no reference evaluator) on random observations, and the actions are
compared with scripts/policy_act.py's actor rebuilt from the .h5. Prints the largest difference;
exits 1 above --tolerance.
  Usage: scripts/onnx_check.py MODEL.onnx POLICY.h5 [--tolerance 1e-4]
Debian 12: apt install python3-onnx python3-h5py python3-numpy
"""
import argparse
import os
import sys

import numpy as np
import onnx
from onnx import numpy_helper

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from policy_act import load_actor  # noqa: E402


def attribute(node, name, default):
    for a in node.attribute:
        if a.name == name:
            return onnx.helper.get_attribute_value(a)
    return default


def run(model, obs):
    values = {t.name: numpy_helper.to_array(t).astype(np.float64) for t in model.graph.initializer}
    values[model.graph.input[0].name] = obs
    for node in model.graph.node:
        x = [values[i] for i in node.input]
        op = node.op_type
        if op == "Sub":
            y = x[0] - x[1]
        elif op == "Mul":
            y = x[0] * x[1]
        elif op == "Clip":
            y = np.clip(x[0], x[1], x[2])
        elif op == "Gemm":
            a = x[0].T if attribute(node, "transA", 0) else x[0]
            b = x[1].T if attribute(node, "transB", 0) else x[1]
            y = attribute(node, "alpha", 1.0) * a @ b + attribute(node, "beta", 1.0) * x[2]
        elif op == "Elu":
            alpha = attribute(node, "alpha", 1.0)
            y = np.where(x[0] > 0, x[0], alpha * np.expm1(np.minimum(x[0], 0)))
        elif op == "Relu":
            y = np.maximum(x[0], 0)
        elif op == "Tanh":
            y = np.tanh(x[0])
        else:
            raise SystemExit(f"operator {op} is not interpreted here")
        values[node.output[0]] = y
    return values[model.graph.output[0].name]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("onnx_file")
    p.add_argument("policy")
    p.add_argument("--tolerance", type=float, default=1e-4)
    args = p.parse_args()
    model = onnx.load(args.onnx_file)
    onnx.checker.check_model(model, full_check=True)
    inferred = onnx.shape_inference.infer_shapes(model, strict_mode=True)
    out_dims = [d.dim_value for d in inferred.graph.output[0].type.tensor_type.shape.dim]
    in_dim = model.graph.input[0].type.tensor_type.shape.dim[1].dim_value
    # Observations around the normalizer's statistics when the graph has one (some clipped).
    init = {t.name: numpy_helper.to_array(t).astype(np.float64) for t in model.graph.initializer}
    mean = init.get("normalizer.mean", np.zeros(in_dim))
    std = 1.0 / init["normalizer.inv_std"] if "normalizer.inv_std" in init else np.full(in_dim, 0.5)
    rng = np.random.default_rng(0)
    obs = mean + 2.0 * std * rng.normal(0.0, 1.0, size=(64, in_dim))
    got = run(model, obs)
    expected = load_actor(args.policy)(obs)
    diff = float(np.abs(got - expected).max())
    meta = {p.key: p.value for p in model.metadata_props}
    print(f"{args.onnx_file}: opset {model.opset_import[0].version}, {len(model.graph.node)} nodes, "
          f"obs {in_dim} -> actions {out_dims[1]}, {len(meta)} metadata entries; "
          f"max |onnx - policy_act| over 64 observations: {diff:.3g}")
    if diff > args.tolerance:
        sys.exit(1)


if __name__ == "__main__":
    main()
