# Includes config_cycle_b.yaml, which includes this file: a cycle the loader must report.
defaults: [config_cycle_b.yaml]
env: {num_envs: 2}
