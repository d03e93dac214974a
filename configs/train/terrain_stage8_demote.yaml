# The demotion arm of stage 8: configs/train/terrain_stage8.yaml with terrain.demote_fraction
# 0.25 instead of Isaac Lab's 0.5. On 15 cm stairs up the stage-7 walker falls in 27 % of
# episodes and the robots that last 20 s end 2.2 m from their spawn point (5.6 m on flat tiles),
# so a survivor with a command over 0.22 m/s is demoted and the stairs-up column settles at
# ~11 cm (docs/terrain.md, "Where the walker falls on stairs"); at 0.25 only a robot under a
# quarter of the asked distance is demoted, so slow climbers keep practising their riser. Same
# policy, seed and iteration count as the control:
#   hmloco train --config configs/train/terrain_stage8_demote.yaml --init-from assets/policies/terrain_walk_stage7_stumble10.h5
# Its curriculum levels are not comparable with the control's (a looser demotion raises them
# by itself): the arms are compared on the evaluation suite.
defaults: [terrain_stage8.yaml]

terrain:
  demote_fraction: 0.25

runner:
  name: terrain_stage8_demote
