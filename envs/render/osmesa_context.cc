#include "envs/render/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hmloco {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("OSMesa context size must be positive, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  }
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextExt failed: no software OpenGL context (is "
        "libosmesa6 installed?)");
  }
  buffer_.resize(static_cast<size_t>(width) * height * 4);
  MakeCurrent();
}

OsMesaContext::~OsMesaContext() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

void OsMesaContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

void OsMesaContext::LimitRasterizerThreads(int threads) {
  if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), /*overwrite=*/0);
}

}  // namespace hmloco
