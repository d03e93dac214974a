# Stage 2 of the terrain walker: continues assets/policies/terrain_walk_stage1.h5 (stage 1,
# configs/train/terrain.yaml) where stage 1 stalled, on stairs and boxes (levels 0-1 of 10
# after 17.5M steps while slopes and rough reached 6); its result is kept as terrain_walk_stage2.h5:
#   hmloco train --config configs/train/terrain_stage2.yaml --init-from assets/policies/terrain_walk_stage1.h5
# Three changes against stage 1, each a lever named in docs/benchmarks.md:
#   - twice the envs on stairs up, stairs down and boxes (terrain.type_shares);
#   - the heightmap at scale 5 (legged_gym's height_measurements scale; the warm start divides its
#     columns by 5, so iteration 0 still acts as stage 1 did): a 5 cm riser reads 0.25, so the
#     first layer needs smaller weight changes to respond to it;
#   - closed-form foot-sphere contacts on the heightfield (sim.analytic_sphere_hfield, 1.6x
#     cheaper physics), so the same wall-clock buys more env steps.
defaults: [terrain.yaml]

sim:
  analytic_sphere_hfield: true

terrain:
  type_shares: [1, 1, 1, 1, 2, 2, 2]   # flat, slope_up, slope_down, rough, stairs_up, stairs_down, boxes

observations:
  policy:
    terms:
      - {name: base_lin_vel, noise: 0.1}
      - {name: base_ang_vel, scale: 0.25, noise: 0.2}
      - {name: projected_gravity, noise: 0.05}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel, noise: 0.01}
      - {name: joint_vel, scale: 0.05, noise: 1.5}
      - {name: last_action}
      - {name: heightmap, scale: 5.0}
  critic:
    terms:
      - {name: base_lin_vel}
      - {name: base_ang_vel, scale: 0.25}
      - {name: projected_gravity}
      - {name: velocity_commands}
      - {name: gait_phase}
      - {name: joint_pos_rel}
      - {name: joint_vel, scale: 0.05}
      - {name: last_action}
      - {name: heightmap_gt, scale: 5.0}

ppo:
  learning_rate: 1.0e-4
  max_iterations: 6000

runner:
  name: terrain_stage2
  save_interval: 100
  seed: 2
  max_wall_clock_s: 6300
