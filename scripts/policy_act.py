#!/usr/bin/python3
"""Runs a hmloco policy's actor from its HDF5 file with h5py and numpy alone.

The reference for docs/policy-format.md: what a deployer needs to rebuild the actor outside
hmloco (e.g. in PyTorch: the same layers, nn.Linear weights copied as they are). Reads
observations as CSV rows (one observation of obs.policy per row, after scaling, before the
normalizer: what the env hands the policy) and prints one action row per observation, the raw
network output (hmloco applies no clip or squash: the PD target is default_pos + action_scale *
action).
  Usage: scripts/policy_act.py POLICY.h5 OBS.csv > ACTIONS.csv
Debian 12: apt install python3-h5py python3-numpy
"""
import sys

import h5py
import numpy as np

ACTIVATIONS = {
    "elu": lambda x: np.where(x > 0, x, np.expm1(np.minimum(x, 0))),
    "relu": lambda x: np.maximum(x, 0),
    "tanh": np.tanh,
}


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def load_actor(path):
    """The actor as a function of a (batch, actor_obs_dim) array."""
    with h5py.File(path, "r") as f:
        spec = f["policy"].attrs
        activation = ACTIVATIONS[text(spec["activation"])]
        group = f["actor"]
        # Datasets "<index>.weight" (out, in) and "<index>.bias" (out,) (format_version 1: (out, 1)).
        indices = sorted({int(name.split(".")[0]) for name in group.keys()})
        layers = [(group[f"{i}.weight"][()].astype(np.float64),
                   group[f"{i}.bias"][()].reshape(-1).astype(np.float64)) for i in indices]
        normalizer = None
        if int(spec["actor_obs_normalization"]):
            g = f["normalizer/actor_obs"]
            normalizer = (g["mean"][()], g["var"][()], float(g.attrs["epsilon"]),
                          float(g.attrs["clip"]))

    def actor(obs):
        x = np.asarray(obs, dtype=np.float64)
        if normalizer:
            mean, var, eps, clip = normalizer
            x = np.clip((x - mean) / np.sqrt(var + eps), -clip, clip)
        for k, (w, b) in enumerate(layers):
            x = x @ w.T + b
            if k + 1 < len(layers):
                x = activation(x)
        return x

    return actor


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    actor = load_actor(sys.argv[1])
    obs = np.loadtxt(sys.argv[2], delimiter=",", ndmin=2)
    np.savetxt(sys.stdout, actor(obs), delimiter=",", fmt="%.9g")


if __name__ == "__main__":
    main()
