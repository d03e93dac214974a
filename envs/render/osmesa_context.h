// A headless OpenGL context from OSMesa (Mesa's software rasterizer, llvmpipe): no display, no
// GPU. MuJoCo renders into its own offscreen framebuffer, so the OSMesa buffer is only what makes
// the context current. A context is current on one thread at a time; each thread that renders
// needs its own context (and its own MuJoCo render context, see offscreen_renderer.h).
#pragma once

#include <vector>

struct osmesa_context;  // OSMesaContext from <GL/osmesa.h>, kept out of this header

namespace hmloco {

class OsMesaContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer and makes it current
  // on the calling thread. Throws std::runtime_error when OSMesa cannot create it.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes this context current on the calling thread (cheap when it already is).
  void MakeCurrent();

  // llvmpipe starts LP_NUM_THREADS rasterizer threads (default: one per core), which then fight
  // OpenMP's env workers. Sets LP_NUM_THREADS when the user has not; it takes effect only before
  // the first context of the process is created.
  static void LimitRasterizerThreads(int threads);

 private:
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> buffer_;  // (height x width x 4) RGBA, the context's window buffer
  int width_, height_;
};

}  // namespace hmloco
