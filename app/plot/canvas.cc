#include "app/plot/canvas.h"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "app/plot/font.h"
#include "app/plot/ticks.h"

namespace hmloco::plot {
namespace {

// Distance from p to the segment ab.
double SegmentDistance(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

// Coverage of a pixel whose centre lies at distance d from the centre line (or the circle's
// centre for discs): a one-pixel-wide linear ramp at the edge, or a hard edge without
// antialiasing. Strokes thinner than a pixel fade instead of thinning.
float Coverage(double d, double half_width, double width, bool antialias) {
  if (!antialias) return d <= half_width + 1e-9 ? 1.0f : 0.0f;
  const double c = std::clamp(half_width + 0.5 - d, 0.0, 1.0) * std::min(width, 1.0);
  return static_cast<float>(c);
}

bool Finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

struct PngErrorState {
  char message[256] = "";
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// Encodes rgb (height x width x 3) into file; no C++ objects live across setjmp.
bool EncodePng(std::FILE* file, int width, int height, const uint8_t* rgb, PngErrorState* state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state, OnPngError, OnPngWarning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof state->message, "libpng: cannot create write struct");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof state->message, "libpng: cannot create info struct");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rgb + static_cast<size_t>(y) * width * 3));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Canvas::Canvas(int width, int height, Color background) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Canvas: size must be positive, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  }
  rgb_.resize(static_cast<size_t>(width) * height * 3);
  Fill(background);
}

void Canvas::Fill(Color c) {
  for (size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = c.r;
    rgb_[i + 1] = c.g;
    rgb_[i + 2] = c.b;
  }
}

void Canvas::SetPixel(int x, int y, Color c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  uint8_t* p = &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void Canvas::BlendPixel(int x, int y, Color c, double alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0.0) return;
  uint8_t* p = &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
  const Color mixed = Lerp({p[0], p[1], p[2]}, c, alpha);
  p[0] = mixed.r;
  p[1] = mixed.g;
  p[2] = mixed.b;
}

Color Canvas::GetPixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("Canvas::GetPixel(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width_) + " x " +
                            std::to_string(height_));
  }
  const uint8_t* p = &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void Canvas::BlendCoverage(const std::vector<float>& coverage, int ox, int oy, int w, int h,
                           Color c, double alpha) {
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const float cov = coverage[static_cast<size_t>(j) * w + i];
      if (cov > 0.0f) BlendPixel(ox + i, oy + j, c, cov * alpha);
    }
  }
}

void Canvas::DrawLine(Point a, Point b, const Stroke& stroke) { DrawPolyline({a, b}, stroke); }

void Canvas::DrawPolyline(const std::vector<Point>& points, const Stroke& stroke) {
  if (stroke.width <= 0.0 || stroke.alpha <= 0.0) return;
  const double half = 0.5 * std::max(stroke.width, stroke.antialias ? 0.0 : 1.0);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Point& p : points) {
    if (!Finite(p)) continue;
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  if (!(x0 <= x1)) return;
  // The pixels any segment can touch, clipped to the canvas.
  const int bx0 = std::max(0, static_cast<int>(std::floor(x0 - half - 1.0)));
  const int by0 = std::max(0, static_cast<int>(std::floor(y0 - half - 1.0)));
  const int bx1 = std::min(width_ - 1, static_cast<int>(std::ceil(x1 + half + 1.0)));
  const int by1 = std::min(height_ - 1, static_cast<int>(std::ceil(y1 + half + 1.0)));
  if (bx0 > bx1 || by0 > by1) return;
  const int w = bx1 - bx0 + 1, h = by1 - by0 + 1;
  std::vector<float> coverage(static_cast<size_t>(w) * h, 0.0f);  // (h x w), max over segments
  auto raster = [&](Point a, Point b) {
    const int sx0 = std::max(bx0, static_cast<int>(std::floor(std::min(a.x, b.x) - half - 1.0)));
    const int sy0 = std::max(by0, static_cast<int>(std::floor(std::min(a.y, b.y) - half - 1.0)));
    const int sx1 = std::min(bx1, static_cast<int>(std::ceil(std::max(a.x, b.x) + half + 1.0)));
    const int sy1 = std::min(by1, static_cast<int>(std::ceil(std::max(a.y, b.y) + half + 1.0)));
    for (int y = sy0; y <= sy1; ++y) {
      for (int x = sx0; x <= sx1; ++x) {
        const float c = Coverage(SegmentDistance({double(x), double(y)}, a, b), half, stroke.width,
                                 stroke.antialias);
        float& cell = coverage[static_cast<size_t>(y - by0) * w + (x - bx0)];
        cell = std::max(cell, c);
      }
    }
  };
  const Point* previous = nullptr;
  for (const Point& p : points) {
    if (!Finite(p)) {
      previous = nullptr;
      continue;
    }
    if (previous != nullptr) {
      raster(*previous, p);
    } else if (points.size() == 1) {
      raster(p, p);
    }
    previous = &p;
  }
  BlendCoverage(coverage, bx0, by0, w, h, stroke.color, stroke.alpha);
}

void Canvas::FillRect(const Rect& r, Color c, double alpha) {
  const int x0 = std::max(0, r.x), y0 = std::max(0, r.y);
  const int x1 = std::min(width_, r.right()), y1 = std::min(height_, r.bottom());
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (alpha >= 1.0) {
        SetPixel(x, y, c);
      } else {
        BlendPixel(x, y, c, alpha);
      }
    }
  }
}

void Canvas::DrawRect(const Rect& r, Color c, int thickness) {
  const int t = std::min({thickness, r.w, r.h});
  if (t <= 0) return;
  FillRect({r.x, r.y, r.w, t}, c);
  FillRect({r.x, r.bottom() - t, r.w, t}, c);
  FillRect({r.x, r.y + t, t, r.h - 2 * t}, c);
  FillRect({r.right() - t, r.y + t, t, r.h - 2 * t}, c);
}

void Canvas::FillCircle(Point centre, double radius, Color c, double alpha) {
  if (radius <= 0.0) return;
  const int x0 = static_cast<int>(std::floor(centre.x - radius - 1.0));
  const int x1 = static_cast<int>(std::ceil(centre.x + radius + 1.0));
  const int y0 = static_cast<int>(std::floor(centre.y - radius - 1.0));
  const int y1 = static_cast<int>(std::ceil(centre.y + radius + 1.0));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x - centre.x, y - centre.y);
      BlendPixel(x, y, c, alpha * std::clamp(radius + 0.5 - d, 0.0, 1.0));
    }
  }
}

void Canvas::DrawCircle(Point centre, double radius, const Stroke& stroke) {
  const double half = 0.5 * stroke.width;
  const int x0 = static_cast<int>(std::floor(centre.x - radius - half - 1.0));
  const int x1 = static_cast<int>(std::ceil(centre.x + radius + half + 1.0));
  const int y0 = static_cast<int>(std::floor(centre.y - radius - half - 1.0));
  const int y1 = static_cast<int>(std::ceil(centre.y + radius + half + 1.0));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = std::abs(std::hypot(x - centre.x, y - centre.y) - radius);
      BlendPixel(x, y, stroke.color,
                 stroke.alpha * Coverage(d, half, stroke.width, stroke.antialias));
    }
  }
}

void Canvas::DrawMarker(Point p, Marker marker, double size, Color c) {
  const double r = 0.5 * size;
  switch (marker) {
    case Marker::kCircle:
      FillCircle(p, r, c);
      break;
    case Marker::kSquare:
      FillRect({static_cast<int>(std::lround(p.x - r)), static_cast<int>(std::lround(p.y - r)),
                static_cast<int>(std::lround(size)), static_cast<int>(std::lround(size))},
               c);
      break;
    case Marker::kPlus:
      DrawLine({p.x - r, p.y}, {p.x + r, p.y}, {c, std::max(1.0, size / 5.0)});
      DrawLine({p.x, p.y - r}, {p.x, p.y + r}, {c, std::max(1.0, size / 5.0)});
      break;
    case Marker::kCross:
      DrawLine({p.x - r, p.y - r}, {p.x + r, p.y + r}, {c, std::max(1.0, size / 5.0)});
      DrawLine({p.x - r, p.y + r}, {p.x + r, p.y - r}, {c, std::max(1.0, size / 5.0)});
      break;
  }
}

int Canvas::TextWidth(std::string_view text, int scale) { return plot::TextWidth(text, scale); }

int Canvas::TextHeight(int scale) { return kCapHeight * scale; }

std::string Canvas::FitText(std::string_view text, int scale, int max_width) {
  if (TextWidth(text, scale) <= max_width) return std::string(text);
  std::string cut(text);
  while (!cut.empty() && TextWidth(cut + "...", scale) > max_width) cut.pop_back();
  return cut.empty() ? std::string() : cut + "...";
}

Rect Canvas::DrawText(int x, int y, std::string_view text, Color c, int scale, HAlign h, VAlign v) {
  scale = std::max(scale, 1);
  const int width = TextWidth(text, scale);
  int x0 = x;
  if (h == HAlign::kCenter) x0 = x - width / 2;
  if (h == HAlign::kRight) x0 = x - width;
  int y0 = y;
  if (v == VAlign::kMiddle) y0 = y - (kCapHeight * scale) / 2;
  if (v == VAlign::kBaseline) y0 = y - kCapHeight * scale;
  int cx = x0;
  for (char ch : text) {
    const int left = GlyphLeft(ch), glyph_width = GlyphWidth(ch);
    for (int row = 0; row < kGlyphRows; ++row) {
      for (int col = 0; col < glyph_width; ++col) {
        if (GlyphPixel(ch, row, left + col)) {
          FillRect({cx + col * scale, y0 + row * scale, scale, scale}, c);
        }
      }
    }
    cx += GlyphAdvance(ch) * scale;
  }
  return {x0, y0, width, kGlyphRows * scale};
}

Rect Canvas::DrawTextVertical(int x, int y, std::string_view text, Color c, int scale) {
  scale = std::max(scale, 1);
  const int length = TextWidth(text, scale);
  const int x0 = x - (kCapHeight * scale) / 2;  // top of the capitals, after rotation: left
  const int bottom = y + length / 2;            // start of the text
  int u = 0;                                    // position along the text
  for (char ch : text) {
    const int left = GlyphLeft(ch), glyph_width = GlyphWidth(ch);
    for (int row = 0; row < kGlyphRows; ++row) {
      for (int col = 0; col < glyph_width; ++col) {
        if (!GlyphPixel(ch, row, left + col)) continue;
        const int u0 = u + col * scale;
        FillRect({x0 + row * scale, bottom - u0 - scale + 1, scale, scale}, c);
      }
    }
    u += GlyphAdvance(ch) * scale;
  }
  return {x0, bottom - length + 1, kGlyphRows * scale, length};
}

void Canvas::DrawImage(const Eigen::Ref<const Eigen::MatrixXf>& image, const Rect& dest,
                       const Colormap& colormap, double vmin, double vmax) {
  const int rows = static_cast<int>(image.rows()), cols = static_cast<int>(image.cols());
  if (rows == 0 || cols == 0 || dest.w <= 0 || dest.h <= 0) return;
  for (int py = std::max(0, dest.y); py < std::min(height_, dest.bottom()); ++py) {
    const int row = std::min(rows - 1, static_cast<int>((py - dest.y + 0.5) * rows / dest.h));
    for (int px = std::max(0, dest.x); px < std::min(width_, dest.right()); ++px) {
      const int col = std::min(cols - 1, static_cast<int>((px - dest.x + 0.5) * cols / dest.w));
      SetPixel(px, py, colormap.Map(image(row, col), vmin, vmax));
    }
  }
}

namespace {

// Ticks of a colorbar: about one per three text lines of bar height.
Ticks ColorbarTicks(double vmin, double vmax, int bar_height, int text_scale) {
  const int max_ticks = std::clamp(bar_height / (kLineHeight * text_scale * 2), 2, 8);
  return NiceTicks(vmin, vmax, max_ticks);
}

}  // namespace

int Canvas::ColorbarWidth(int bar_width, double vmin, double vmax, int bar_height, int text_scale) {
  int label_width = 0;
  const Ticks ticks = ColorbarTicks(vmin, vmax, bar_height, text_scale);
  if (!(vmax > vmin) || ticks.values.size() < 2) {
    label_width = std::max(TextWidth(FormatValue(vmin), text_scale),
                           vmax > vmin ? TextWidth(FormatValue(vmax), text_scale) : 0);
  } else {
    for (const std::string& s : FormatTicks(ticks)) {
      label_width = std::max(label_width, TextWidth(s, text_scale));
    }
  }
  return bar_width + 4 + 3 * text_scale + label_width;
}

void Canvas::DrawColorbar(const Rect& bar, const Colormap& colormap, double vmin, double vmax,
                          int text_scale) {
  if (bar.h <= 0 || bar.w <= 0) return;
  for (int j = 0; j < bar.h; ++j) {
    const double t = 1.0 - (j + 0.5) / bar.h;
    FillRect({bar.x, bar.y + j, bar.w, 1}, colormap.At(t));
  }
  DrawRect(bar, kAxisColor);
  const int label_x = bar.right() + 4 + 3 * text_scale;
  if (!(vmax > vmin)) {
    DrawText(label_x, bar.y + bar.h / 2, FormatValue(vmin), kTextColor, text_scale, HAlign::kLeft,
             VAlign::kMiddle);
    return;
  }
  const Ticks ticks = ColorbarTicks(vmin, vmax, bar.h, text_scale);
  if (ticks.values.size() < 2) {
    // Too short for two nice ticks: label the ends.
    DrawText(label_x, bar.y, FormatValue(vmax), kTextColor, text_scale, HAlign::kLeft,
             VAlign::kMiddle);
    DrawText(label_x, bar.bottom() - 1, FormatValue(vmin), kTextColor, text_scale, HAlign::kLeft,
             VAlign::kMiddle);
    return;
  }
  const std::vector<std::string> labels = FormatTicks(ticks);
  for (size_t i = 0; i < ticks.values.size(); ++i) {
    const double t = (ticks.values[i] - vmin) / (vmax - vmin);
    const int y = bar.y + static_cast<int>(std::lround((1.0 - t) * (bar.h - 1)));
    FillRect({bar.right(), y, 4, 1}, kAxisColor);
    DrawText(label_x, y, labels[i], kTextColor, text_scale, HAlign::kLeft, VAlign::kMiddle);
  }
}

void Canvas::SavePng(const std::string& path) const {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temp =
      target.parent_path() / (target.filename().string() + ".tmp" + std::to_string(getpid()));
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error(path + ": cannot write PNG (" + std::strerror(errno) + ")");
  }
  PngErrorState state;
  const bool encoded = EncodePng(file, width_, height_, rgb_.data(), &state);
  const bool flushed = std::fflush(file) == 0 && fsync(fileno(file)) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !flushed || !closed) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    const std::string why = !encoded ? std::string(state.message) : std::strerror(saved_errno);
    throw std::runtime_error(path + ": cannot write PNG (" + why + ")");
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error(path + ": cannot write PNG (rename: " + ec.message() + ")");
  }
}

}  // namespace hmloco::plot
