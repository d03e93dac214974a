#include "envs/mdp/termination_terms.h"

#include <cmath>

namespace hmloco {

std::vector<TerminationTerm> TerminationTerms(const TerminationConfig& config) {
  const double min_base_height = config.min_base_height;
  const double cos_max_tilt = std::cos(config.max_tilt);
  return {
      // The state after a MuJoCo warning is meaningless (MuJoCo may have reset it).
      {"unstable", false, [](const TerminationInput& in) { return in.unstable; }},
      // A configured body (terminations.illegal_contact_bodies) touches anything.
      {"illegal_contact", false,
       [](const TerminationInput& in) { return in.state->illegal_contact; }},
      {"base_height", false,
       [min_base_height](const TerminationInput& in) {
         return in.state->base_height < min_base_height;
       }},
      // The base z axis more than max_tilt from the world's: -g_z in the base frame = cos(tilt).
      {"tilt", false,
       [cos_max_tilt](const TerminationInput& in) {
         return -in.state->projected_gravity_b.z() < cos_max_tilt;
       }},
      {"time_out", true,
       [](const TerminationInput& in) {
         return in.state->episode_step >= in.max_episode_steps;
       }},
      // Off the tile grid: the terrain under the robot is no longer the one it was tested on.
      {"off_terrain", true,
       [](const TerminationInput& in) {
         int level = 0, column = 0;
         const Eigen::Vector3d& p = in.state->base_pos_w;
         return !in.terrain->TileAt(p.x(), p.y(), &level, &column);
       }},
  };
}

}  // namespace hmloco
