#include "app/policy_evaluation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "app/env_factory.h"
#include "app/policy_contract.h"

namespace hmloco::app {

void CellErrorSums::Add(const Eigen::VectorXd& diff) {
  if (samples == 0) {
    abs_sum = Eigen::VectorXd::Zero(diff.size());
    sum = Eigen::VectorXd::Zero(diff.size());
    large = Eigen::VectorXd::Zero(diff.size());
  }
  abs_sum += diff.cwiseAbs();
  sum += diff;
  large += (diff.array().abs() > kLargeHeightmapErrorM).cast<double>().matrix();
  ++samples;
}

GroundHistory::GroundHistory(int capacity, const Eigen::VectorXd& spawn_heights)
    : ring_(capacity, spawn_heights.size()), written_(spawn_heights.size(), 1) {
  ring_.row(0) = spawn_heights.transpose();
}

void GroundHistory::Push(int env, double height) {
  ring_(written_[env] % ring_.rows(), env) = height;
  ++written_[env];
}

double GroundHistory::Back(int env, int back) const {
  if (back < 0 || back >= ring_.rows()) {
    throw std::out_of_range("GroundHistory::Back: " + std::to_string(back) + " outside [0, " +
                            std::to_string(ring_.rows()) + ")");
  }
  return ring_(std::max(0, written_[env] - 1 - back) % ring_.rows(), env);
}

PolicyEvaluation EvaluatePolicy(const AppConfig& config_in, ActorCritic& policy,
                                const rl::CheckpointContract& contract, int episodes,
                                const std::string& checkpoint) {
  AppConfig config = config_in;
  config.env.num_envs = episodes;
  auto env = MakeVecEnv(config);
  RequirePolicyFitsEnv(policy, contract, checkpoint, *env);
  PolicyEvaluation result;
  result.heightmap_source = env->spec().heightmap_source;
  result.grid_nx = env->spec().heightmap_grid.nx;
  result.grid_ny = env->spec().heightmap_grid.ny;
  const int n = env->num_envs();
  env->Reset();
  std::vector<EpisodeRow> rows(n);
  for (int i = 0; i < n; ++i) {
    rows[i].env = i;
    const int column = env->curriculum().column(i);
    rows[i].terrain = env->terrain().is_plane() ? "flat" : env->spec().terrain.types[column];
    rows[i].level = env->curriculum().level(i);
  }
  std::vector<char> finished(n, 0);
  // The terrain under each base over the last two seconds. The last second holds the fall
  // itself (a robot that tumbles back down the steps it was climbing reads as descending); the
  // second before it says what the robot was doing.
  const int window = std::max(1, static_cast<int>(std::lround(1.0 / env->step_dt())));
  auto ground_under = [&](int i) {
    const Eigen::Vector3d& p = env->state(i).base_pos_w;
    return env->terrain().Height(p.x(), p.y());
  };
  std::vector<Eigen::Vector2d> spawn(n), last_xy(n);
  Eigen::VectorXd spawn_ground(n);
  for (int i = 0; i < n; ++i) {
    spawn[i] = last_xy[i] = env->state(i).base_pos_w.head<2>();
    spawn_ground(i) = ground_under(i);
  }
  GroundHistory ground(2 * window, spawn_ground);
  // The policy's heightmap against the ground truth, cell by cell, on every live step: what a
  // noisy or EDS source costs in the closed loop (0 for the ground-truth source).
  const bool has_heightmap = env->spec().heightmap_enabled;
  const double max_length_s = env->max_episode_steps() * env->step_dt();
  // Each env's accumulator, resolved once: no name lookup per step.
  std::vector<CellErrorSums*> terrain_cells(n);
  for (int i = 0; i < n; ++i) terrain_cells[i] = &result.cells_by_terrain[rows[i].terrain];
  Eigen::VectorXd diff(env->spec().heightmap_grid.num_points());  // (num_points)
  int remaining = n;
  for (int step = 0; remaining > 0 && step <= env->max_episode_steps() + 1; ++step) {
    // Errors of the step about to be taken are measured on the state it produces; the terminal
    // step's state is replaced by the reset, so it is measured on the step before.
    env->Step(policy.ActInference(env->policy_obs()));
    for (int i = 0; i < n; ++i) {
      if (finished[i]) continue;
      EpisodeRow& r = rows[i];
      r.return_sum += env->rewards()[i];
      r.length_s += env->step_dt();
      if (env->dones()[i] > 0) {
        finished[i] = 1;
        --remaining;
        r.fell = env->time_outs()[i] == 0;
        r.off_terrain = !r.fell && r.length_s < max_length_s - 0.5 * env->step_dt();
        r.ended_by = env->EndedBy(i);
        r.level_after = env->curriculum().level(i);
        r.distance_m = (last_xy[i] - spawn[i]).norm();
        r.rise_last_s_m = ground.Back(i, 0) - ground.Back(i, window - 1);
        r.rise_second_before_m = ground.Back(i, window - 1) - ground.Back(i, 2 * window - 1);
        continue;
      }
      last_xy[i] = env->state(i).base_pos_w.head<2>();
      ground.Push(i, ground_under(i));
      if (has_heightmap) {
        diff.noalias() = env->heightmap().col(i) - env->heightmap_ground_truth().col(i);
        result.cells.Add(diff);
        terrain_cells[i]->Add(diff);
      }
      const RobotState& s = env->state(i);
      r.lin_err += env->step_dt() * std::hypot(s.command.vx - s.base_lin_vel_b.x(),
                                               s.command.vy - s.base_lin_vel_b.y());
      r.ang_err += env->step_dt() * std::abs(s.command.wz - s.base_ang_vel_b.z());
      r.command_speed += env->step_dt() * std::hypot(s.command.vx, s.command.vy);
    }
  }
  // Time averages over the measured steps (all but the terminal one).
  for (EpisodeRow& r : rows) {
    const double measured = std::max(r.length_s - env->step_dt(), env->step_dt());
    r.lin_err /= measured;
    r.ang_err /= measured;
    r.command_speed /= measured;
  }

  result.episodes = std::move(rows);
  result.max_length_s = max_length_s;
  return result;
}

double Round(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}

std::pair<double, double> Wilson95(double successes, double n) {
  const double z = 1.96, p = successes / n, z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n) / (1.0 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

nlohmann::json MeanWithInterval(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  double mean = 0.0, m2 = 0.0;
  for (double x : v) mean += x / n;
  for (double x : v) m2 += (x - mean) * (x - mean);
  const double half = v.size() > 1 ? 1.96 * std::sqrt(m2 / (n - 1) / n) : 0.0;
  return {{"mean", Round(mean)}, {"ci95", {Round(mean - half), Round(mean + half)}}};
}

nlohmann::json Summarize(const std::vector<const EpisodeRow*>& rows) {
  std::vector<double> lin, ang, length, ret;
  double falls = 0, off = 0, level = 0;
  for (const EpisodeRow* r : rows) {
    lin.push_back(r->lin_err);
    ang.push_back(r->ang_err);
    length.push_back(r->length_s);
    ret.push_back(r->return_sum);
    falls += r->fell;
    off += r->off_terrain;
    level += r->level;
  }
  const double n = static_cast<double>(rows.size());
  const auto [lo, hi] = Wilson95(falls, n);
  return {{"episodes", rows.size()},
          {"fall_rate", Round(falls / n)},
          {"fall_rate_ci95", {Round(lo), Round(hi)}},
          {"off_terrain", static_cast<int>(off)},
          {"lin_vel_error", MeanWithInterval(lin)},
          {"ang_vel_error", MeanWithInterval(ang)},
          {"episode_length_s", MeanWithInterval(length)},
          {"return", MeanWithInterval(ret)},
          {"level", Round(level / n)}};
}

nlohmann::json TerrainJson(const TerrainConfig& t) {
  nlohmann::json j = {{"mode", t.mode}};
  if (t.mode == "plane") return j;
  j.update({{"types", t.types},
            {"num_levels", t.num_levels},
            {"curriculum", t.curriculum},
            {"max_init_level", t.max_init_level},
            {"demote_fraction", t.demote_fraction},
            {"seed", t.seed},
            {"slope_rise", {t.slope_rise_min, t.slope_rise_max}},
            {"rough", {t.rough_min, t.rough_max}},
            {"step", {t.step_min, t.step_max}},
            {"tread", t.tread},
            {"box", {t.box_min, t.box_max}},
            {"tile_size", t.tile_size},
            {"platform", t.platform}});
  return j;
}

nlohmann::json SummarizeByTerrain(const std::vector<EpisodeRow>& rows) {
  std::vector<const EpisodeRow*> all;
  std::map<std::string, std::vector<const EpisodeRow*>> by_terrain;
  for (const EpisodeRow& r : rows) {
    all.push_back(&r);
    by_terrain[r.terrain].push_back(&r);
  }
  nlohmann::json per_terrain = nlohmann::json::object();
  for (const auto& [terrain, subset] : by_terrain) per_terrain[terrain] = Summarize(subset);
  return {{"all", Summarize(all)}, {"by_terrain", per_terrain}};
}

}  // namespace hmloco::app
