# The shipped terrain walker fine-tuned in the closed loop (issue 12, docs/results.md "Closed
# loop"): the policy's heightmap is the EDS's prediction from the simulated depth camera and LiDAR
# (10 Hz frames, the prediction held between them); the critic keeps the exact heightmap_gt. The
# EDS is the DAgger round-2 reconstructor (trained on what the stage-6 walker saw while walking
# on round 1's EDS; assets/perception/eds_terrain_walk_dagger2.h5 is runs/closed-loop/eds-dagger2's
# model, copied), rebuilt bit-exactly by
#   TERRAIN_COLUMNS=5 DAGGER_SAMPLES="8000 16000" EDS_MODELS=policy SUITES=gt \
#     scripts/closed_loop_results.sh assets/policies/terrain_walk_stage6.h5 runs/closed-loop 20
# and the run is
#   hmloco train --config configs/train/terrain_eds_dagger.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
# Same rewards and curriculum as the shipped walker's recipe (stage 7's stumble arm). An EDS-source
# env step costs ~6x a ground-truth step, so the wall-clock cap, not max_iterations, ends the run.
defaults: [terrain_stage7_stumble10.yaml]

heightmap:
  source: eds
  eds_model: assets/perception/eds_terrain_walk_dagger2.h5

runner:
  name: terrain_eds_dagger
  seed: 10
  max_wall_clock_s: 4800
