#include "envs/render/offscreen_renderer.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace hmloco {

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const RenderConfig& config)
    : model_(model), config_(config) {
  if (config.width <= 0 || config.height <= 0 || config.width > model->vis.global.offwidth ||
      config.height > model->vis.global.offheight) {
    throw std::invalid_argument(
        "render size " + std::to_string(config.width) + " x " + std::to_string(config.height) +
        " must be positive and fit the model's offscreen buffer " +
        std::to_string(model->vis.global.offwidth) + " x " +
        std::to_string(model->vis.global.offheight) + " (<visual><global offwidth offheight>)");
  }
  if (config.max_geoms < model->ngeom) {
    throw std::invalid_argument("render max_geoms " + std::to_string(config.max_geoms) +
                                " is below the model's " + std::to_string(model->ngeom) + " geoms");
  }
  OsMesaContext::LimitRasterizerThreads(config.rasterizer_threads);
  gl_ = std::make_unique<OsMesaContext>(config.width, config.height);

  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, config.max_geoms);
  mjv_defaultOption(&option_);
  for (int g = 0; g < mjNGROUP; ++g) {
    option_.geomgroup[g] = (config.geom_groups >> g) & 1u;
    option_.sitegroup[g] = (config.site_groups >> g) & 1u;
  }
  scene_.flags[mjRND_SHADOW] = config.shadows;
  scene_.flags[mjRND_REFLECTION] = config.reflections;
  scene_.flags[mjRND_SKYBOX] = config.skybox;

  mjr_defaultContext(&context_);
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("MuJoCo has no offscreen framebuffer in this GL context");
  }
  rgb_rows_.resize(static_cast<size_t>(config.width) * config.height * 3);
  depth_rows_.resize(static_cast<size_t>(config.width) * config.height);
}

OffscreenRenderer::~OffscreenRenderer() {
  gl_->MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::UpdateScene(const mjData* data, mjvCamera* camera) {
  // mjv_updateScene takes mjData* but only uses its stack as scratch.
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, camera, mjCAT_ALL, &scene_);
}

void OffscreenRenderer::Render() {
  gl_->MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport = {0, 0, config_.width, config_.height};
  mjr_render(viewport, &scene_, &context_);
}

void OffscreenRenderer::UploadHeightfield(int hfield_id) {
  gl_->MakeCurrent();
  mjr_uploadHField(model_, &context_, hfield_id);
}

void OffscreenRenderer::ReadPixels(unsigned char* rgb, float* depth) {
  if (rgb == nullptr && depth == nullptr) return;
  gl_->MakeCurrent();
  const mjrRect viewport = {0, 0, config_.width, config_.height};
  mjr_readPixels(rgb ? rgb_rows_.data() : nullptr, depth ? depth_rows_.data() : nullptr, viewport,
                 &context_);
  const int w = config_.width, h = config_.height;
  if (rgb != nullptr) {
    const size_t row = static_cast<size_t>(w) * 3;
    for (int r = 0; r < h; ++r) {
      std::memcpy(rgb + r * row, rgb_rows_.data() + (h - 1 - r) * row, row);
    }
  }
  if (depth != nullptr) {
    // Buffer z -> distance along the optical axis (perspective projection inverse).
    const float n = static_cast<float>(near_plane()), f = static_cast<float>(far_plane());
    for (int r = 0; r < h; ++r) {
      const float* src = depth_rows_.data() + static_cast<size_t>(h - 1 - r) * w;
      float* dst = depth + static_cast<size_t>(r) * w;
      for (int c = 0; c < w; ++c) dst[c] = n * f / (f - src[c] * (f - n));
    }
  }
}

}  // namespace hmloco
