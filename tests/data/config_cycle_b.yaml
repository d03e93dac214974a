# See config_cycle_a.yaml.
defaults: [config_cycle_a.yaml]
env: {seed: 1}
