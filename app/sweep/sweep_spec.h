// A sweep file (configs/sweeps/*.yaml): a base train config, the keys to vary (a `grid` of
// value lists, expanded as their Cartesian product, and/or an explicit `variants` list of
// override maps), fixed `set` overrides, seeds per variant, a training budget, an optional warm
// start, and the evaluation suite. Paths are relative to the sweep file.
//
//   base: ../train/terrain.yaml
//   init_from: ../../assets/policies/terrain_walk.h5     # optional (hmloco train --init-from)
//   init_zero: [heightmap, heightmap_gt]                  # optional (hmloco train --init-zero)
//   budget: {iterations: 300}                             # and/or wall_clock_s: 1800
//   seeds: [1, 2]
//   grid:
//     heightmap.resolution: [0.04, 0.05, 0.06, 0.07, 0.08, 0.10]
//   set: {env.num_envs: 256}                              # optional, every variant
//   eval:
//     episodes: 20
//     suite:
//       stairs_up_15cm: {terrain.types: [stairs_up], terrain.step_min: 0.15, ...}
//
// Every variant's config is loaded (base + set + its overrides) before anything trains, so a key
// that does not exist, a value of the wrong type or an empty list is an error naming the sweep
// file and the key.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hmloco::app {

// One dotted key and its value as YAML text ("0.07", "[stairs_up]").
using Override = std::pair<std::string, std::string>;

struct SweepRun {
  std::string name;                // directory name: "heightmap.resolution=0.07-seed1"
  std::string variant;             // the same without the seed (runs of one variant share it)
  std::vector<Override> overrides;  // the variant's keys (not the fixed `set`)
  int seed = 1;
};

struct SuiteEntry {
  std::string name;
  std::vector<Override> overrides;
};

struct SweepSpec {
  std::string file;  // the sweep file
  std::string base;  // resolved path of the base train config
  std::string init_from;  // resolved path or empty
  std::vector<std::string> init_zero;  // terms that start at zero in every variant
  int iterations = 0;      // ppo.max_iterations of every variant (0: the base config's)
  double wall_clock_s = 0;  // runner.max_wall_clock_s of every variant (0: none)
  std::vector<int> seeds = {1};
  std::vector<std::string> grid_keys;  // in file order
  std::vector<Override> fixed;         // `set`
  std::vector<SweepRun> runs;          // expanded: variants x seeds
  int eval_episodes = 20;
  std::vector<SuiteEntry> suite;
};

// Parses and expands `path`; throws ConfigFileError naming the file and the key.
SweepSpec LoadSweepSpec(const std::string& path);

// Loads every run's config (base + fixed + overrides + seed + budget) and every suite entry on
// top of it; throws ConfigFileError naming the sweep file, the run and the key.
void ValidateSweep(const SweepSpec& spec);

// The `--set KEY=VALUE` arguments of a run's training, in order: fixed, variant, seed, budget.
std::vector<std::string> TrainOverrides(const SweepSpec& spec, const SweepRun& run);

}  // namespace hmloco::app
