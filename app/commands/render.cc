// hmloco render: a headless (OSMesa) H.264 MP4 of one env running the deterministic policy, seen
// by a camera that follows the robot, with the commanded (green) and actual (blue) base velocity
// as arrows and the heightmap points as spheres (orange: what the policy sees, or the ground
// truth for a blind policy; cyan: the ground truth when the policy's source is not). Optionally
// a PNG strip of evenly spaced frames.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/checkpoint_config.h"
#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/output_guard.h"
#include "app/policy_contract.h"
#include "app/video/frame_strip.h"
#include "app/video/video_writer.h"
#include "envs/heightmap/heightmap_source.h"
#include "envs/render/rollout_renderer.h"
#include "policy/nn/random.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RenderOptions {
  std::string checkpoint;
  bool random_policy = false;
  std::string config;
  std::vector<std::string> overrides;
  std::string out;
  double seconds = 10.0;
  int fps = 25;  // every other control step at 50 Hz
  int width = 640, height = 480;
  std::string strip;
  int strip_frames = 6;
  int strip_downscale = 2;
  bool no_heightmap = false;
  std::string ffmpeg = "ffmpeg";
  uint64_t seed = 1;
  double window_m = 16.0;  // side of the terrain window drawn around the robot; 0: the whole map
};

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void CreateParent(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
}

void RunRender(const RenderOptions& o) {
  if (o.checkpoint.empty() == !o.random_policy) {
    throw std::invalid_argument("render: give --checkpoint FILE or --random-policy");
  }
  if (!(o.seconds > 0.0)) throw std::invalid_argument("render: --seconds must be > 0");
  const std::vector<NamedPath> inputs = {{"--checkpoint", o.checkpoint}, {"--config", o.config}};
  RequireDistinctFiles({"--out", o.out}, inputs);
  RequireDistinctFiles({"--strip", o.strip}, inputs);
  if (!o.strip.empty() && o.strip == o.out) {
    throw std::invalid_argument(o.strip + ": --strip and --out name the same file");
  }
  VideoWriter::RequireFfmpeg(o.ffmpeg);  // before the minutes of work a video may take
  AppConfig config =
      o.random_policy
          ? LoadAppConfig(o.config.empty() ? DefaultEnvConfigPath() : o.config, o.overrides)
          : LoadCheckpointConfig(o.checkpoint, o.config, o.overrides);
  config.env.num_envs = 1;

  std::unique_ptr<ActorCritic> policy;
  rl::CheckpointInfo info;
  if (!o.random_policy) policy = rl::LoadPolicy(o.checkpoint, &info);
  auto env = MakeVecEnv(config);
  if (policy) RequirePolicyFitsEnv(*policy, info.contract, o.checkpoint, *env);

  // One frame every `stride` control steps.
  const double control_hz = 1.0 / env->step_dt();
  const int stride = static_cast<int>(std::lround(control_hz / o.fps));
  if (o.fps <= 0 || stride < 1 || std::abs(stride * o.fps - control_hz) > 1e-6 * control_hz) {
    std::ostringstream s;
    s << "render: --fps " << o.fps << " must divide the control rate " << control_hz << " Hz";
    throw std::invalid_argument(s.str());
  }
  const int frames = static_cast<int>(std::ceil(o.seconds * o.fps - 1e-9));

  RolloutRenderConfig render_config;
  render_config.render.width = o.width;
  render_config.render.height = o.height;
  const EnvSpec& spec = env->spec();
  const HeightmapGrid& grid = spec.heightmap_grid;
  // A window of the terrain around the robot, so a frame costs the same on any map.
  std::unique_ptr<TerrainWindow> window;
  if (o.window_m > 0 && !env->terrain().is_plane()) {
    window = std::make_unique<TerrainWindow>(env->config().robot, env->config().sim, env->terrain(),
                                             TerrainWindowConfig{o.window_m, o.window_m / 4});
  }
  RolloutRenderer renderer(window ? window->model() : env->model(), grid,
                           config.env.heightmap.base_offset, render_config);
  renderer.set_terrain_window(window.get());

  CreateParent(o.out);
  VideoOptions video_options;
  video_options.ffmpeg = o.ffmpeg;
  VideoWriter video(o.out, o.width, o.height, o.fps, video_options);
  std::unique_ptr<FrameStrip> strip;
  if (!o.strip.empty()) {
    strip = std::make_unique<FrameStrip>(o.width, o.height, std::min(o.strip_frames, frames),
                                         frames, o.strip_downscale);
  }

  // The policy's heightmap (when it has one) and the ground truth under the robot.
  const bool policy_heightmap = spec.heightmap_enabled;
  const bool draw_truth =
      !o.no_heightmap && !(policy_heightmap && spec.heightmap_source == "ground_truth");
  std::vector<double> truth(grid.num_points());  // (num_points)
  std::vector<HeightmapLayer> layers;
  Eigen::MatrixXf random_actions(env->action_dim(), 1);  // (action_dim x 1)
  std::mt19937_64 rng(o.seed);  // drawn through nn::Uniform: the same actions with any std library

  double step_s = 0, render_s = 0, encode_s = 0;
  int episodes_started = 0;
  env->Reset();
  renderer.ResetCamera(env->state(0));
  for (int f = 0; f < frames; ++f) {
    auto t0 = Clock::now();
    bool reset = false;
    for (int k = 0; f > 0 && k < stride; ++k) {
      if (policy) {
        env->Step(policy->ActInference(env->policy_obs()));
      } else {
        for (int i = 0; i < random_actions.rows(); ++i) {
          random_actions(i, 0) = static_cast<float>(nn::Uniform(-1.0, 1.0, rng));
        }
        env->Step(random_actions);
      }
      reset |= env->dones()[0] > 0;
    }
    if (reset) {
      renderer.ResetCamera(env->state(0));
      ++episodes_started;
    }
    const RobotState& state = env->state(0);
    layers.clear();
    if (!o.no_heightmap && policy_heightmap) layers.push_back({env->heightmap().col(0).data(), 0});
    if (draw_truth) {
      SampleGroundTruthHeightmap(env->terrain(), grid, config.env.heightmap, state.base_pos_w,
                                 state.base_yaw, truth.data());
      layers.push_back({truth.data(), policy_heightmap ? 1 : 0});
    }
    auto t1 = Clock::now();
    const std::vector<unsigned char>& rgb =
        renderer.RenderFrame(env->data(0), state, layers, stride * env->step_dt());
    auto t2 = Clock::now();
    video.Write(rgb.data());
    if (strip) strip->Offer(f, rgb.data());
    auto t3 = Clock::now();
    step_s += Seconds(t0, t1);
    render_s += Seconds(t1, t2);
    encode_s += Seconds(t2, t3);
    // Progress of long renders, every 10 % (and at least every 250 frames).
    const int every = std::max(1, std::min(250, frames / 10));
    if (frames >= 50 && (f + 1) % every == 0 && f + 1 < frames) {
      spdlog::info("render: frame {}/{} ({:.0f} ms per frame so far)", f + 1, frames,
                   1e3 * (step_s + render_s + encode_s) / (f + 1));
    }
  }
  video.Close();
  spdlog::info(
      "{} frames of {} x {} at {} fps ({:.1f} s{}): per frame {:.1f} ms render + "
      "readback, {:.1f} ms simulation + policy, {:.1f} ms encoding",
      frames, o.width, o.height, o.fps, frames / static_cast<double>(o.fps),
      episodes_started > 0 ? ", " + std::to_string(episodes_started) + " episode restart(s)"
                           : std::string(),
      1e3 * render_s / frames, 1e3 * step_s / frames, 1e3 * encode_s / frames);
  std::cout << "video: " << fs::absolute(o.out).string() << std::endl;
  if (strip) {
    CreateParent(o.strip);
    strip->Save(o.strip);
    std::cout << "frame strip: " << fs::absolute(o.strip).string() << std::endl;
  }
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "headless MP4 of a policy rollout (follow camera, velocity arrows, heightmap)");
  auto o = std::make_shared<RenderOptions>();
  cmd->add_option("--checkpoint", o->checkpoint, "policy checkpoint (.h5)");
  cmd->add_flag("--random-policy", o->random_policy,
                "uniform random actions in [-1, 1] instead of a checkpoint (for testing)");
  cmd->add_option("--config", o->config,
                  "config file (default: the checkpoint's own; with --random-policy the env "
                  "default)");
  cmd->add_option("--set", o->overrides, "override a config value: dotted.key=value")->take_all();
  cmd->add_option("--out", o->out, "output video (.mp4)")->required();
  cmd->add_option("--seconds", o->seconds, "rollout length (s)")
      ->capture_default_str()
      ->check(InRange(0.02, 3600));
  cmd->add_option("--fps", o->fps, "frame rate; must divide the control rate (50 Hz: 50, 25, ...)")
      ->capture_default_str();
  cmd->add_option("--width", o->width, "frame width (at most the scene's offscreen 1280)")
      ->capture_default_str()
      ->check(InRange(16, 1280));
  cmd->add_option("--height", o->height, "frame height (at most 960)")
      ->capture_default_str()
      ->check(InRange(16, 960));
  cmd->add_option("--strip", o->strip, "also write a PNG strip of evenly spaced frames");
  cmd->add_option("--strip-frames", o->strip_frames, "frames in the strip")
      ->capture_default_str()
      ->check(InRange(1, 1000));
  cmd->add_option("--strip-downscale", o->strip_downscale, "shrink strip frames by this factor")
      ->capture_default_str()
      ->check(InRange(1, 64));
  cmd->add_flag("--no-heightmap", o->no_heightmap, "do not draw the heightmap points");
  cmd->add_option("--ffmpeg", o->ffmpeg, "ffmpeg binary (name on PATH or path)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of --random-policy")->capture_default_str();
  cmd->add_option("--window", o->window_m,
                  "side (m) of the terrain window drawn around the robot (0: the whole map)")
      ->capture_default_str()
      ->check(InRange(0, 10000));
  cmd->callback([o]() { RunRender(*o); });
}

}  // namespace hmloco::app
