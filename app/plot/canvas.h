// An RGB raster to draw figures on: lines, shapes, bitmap text, colour-mapped images, colorbars,
// and an atomic PNG writer.
//
// Coordinates: x to the right, y down, in pixels; pixel (i, j) has its centre at (i, j), so a
// one-pixel line from (10, 20) to (90, 20) fills exactly row 20, columns 10..90. Drawing outside
// the canvas is clipped.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/plot/color.h"
#include "app/plot/colormap.h"

namespace hmloco::plot {

struct Point {
  double x = 0.0, y = 0.0;
};

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;  // top-left corner and size
  int right() const { return x + w; }
  int bottom() const { return y + h; }
};

struct Stroke {
  Color color = kBlack;
  double width = 1.0;     // pixels
  double alpha = 1.0;     // opacity in [0, 1]
  bool antialias = true;  // false: pixels within width / 2 of the line, fully opaque
};

enum class HAlign { kLeft, kCenter, kRight };
// kTop: top of the capitals at y; kMiddle: capitals centred on y; kBaseline: baseline at y
// (descenders hang below).
enum class VAlign { kTop, kMiddle, kBaseline };

enum class Marker { kCircle, kSquare, kPlus, kCross };

class Canvas {
 public:
  Canvas(int width, int height, Color background = kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  // (height x width x 3) RGB bytes, row 0 at the top.
  const std::vector<uint8_t>& pixels() const { return rgb_; }

  void Fill(Color c);
  void SetPixel(int x, int y, Color c);
  // Mixes c into pixel (x, y) with opacity alpha.
  void BlendPixel(int x, int y, Color c, double alpha);
  // The pixel at (x, y); throws std::out_of_range outside the canvas.
  Color GetPixel(int x, int y) const;

  void DrawLine(Point a, Point b, const Stroke& stroke);
  // Connected segments through points; a non-finite point breaks the line. Overlapping segments
  // blend once, so translucent polylines have no dark joints.
  void DrawPolyline(const std::vector<Point>& points, const Stroke& stroke);

  void FillRect(const Rect& r, Color c, double alpha = 1.0);
  // Outline drawn inside r.
  void DrawRect(const Rect& r, Color c, int thickness = 1);
  void FillCircle(Point centre, double radius, Color c, double alpha = 1.0);
  void DrawCircle(Point centre, double radius, const Stroke& stroke);
  // A marker of the given size (diameter, pixels) centred on p.
  void DrawMarker(Point p, Marker marker, double size, Color c);

  // Text in the built-in font at an integer scale; returns the inked bounding box (from the top
  // of the capitals to the bottom of the descenders). Characters outside 32..126 draw as '?'.
  Rect DrawText(int x, int y, std::string_view text, Color c, int scale = 1,
                HAlign h = HAlign::kLeft, VAlign v = VAlign::kTop);
  // Text rotated 90 degrees counter-clockwise (reads bottom to top), centred on (x, y).
  Rect DrawTextVertical(int x, int y, std::string_view text, Color c, int scale = 1);
  static int TextWidth(std::string_view text, int scale);
  static int TextHeight(int scale);  // capitals only
  // Longest prefix of text (with "..." appended when cut) that fits max_width pixels.
  static std::string FitText(std::string_view text, int scale, int max_width);

  // image(row, col) scaled into dest by nearest neighbour (row 0 at the top); values mapped
  // through colormap on [vmin, vmax]; non-finite values drawn kNanColor.
  void DrawImage(const Eigen::Ref<const Eigen::MatrixXf>& image, const Rect& dest,
                 const Colormap& colormap, double vmin, double vmax);
  // A vertical colorbar in bar (vmax at the top) with ticks and labels right of it.
  void DrawColorbar(const Rect& bar, const Colormap& colormap, double vmin, double vmax,
                    int text_scale = 1);
  // Width a colorbar of the given bar width takes with its labels.
  static int ColorbarWidth(int bar_width, double vmin, double vmax, int bar_height,
                           int text_scale = 1);

  // Writes the canvas as an 8-bit RGB PNG: to a temporary file beside path, then renamed over
  // path, so a failure never leaves a partial PNG. Throws std::runtime_error naming the file.
  void SavePng(const std::string& path) const;

 private:
  // Blends the coverage mask (w x h at origin ox, oy) in colour c with opacity alpha.
  void BlendCoverage(const std::vector<float>& coverage, int ox, int oy, int w, int h, Color c,
                     double alpha);

  int width_, height_;
  std::vector<uint8_t> rgb_;  // (height x width x 3)
};

}  // namespace hmloco::plot
