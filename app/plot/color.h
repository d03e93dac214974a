// 8-bit RGB colours and the palette the figures draw series with.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hmloco::plot {

struct Color {
  uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Color&, const Color&) = default;
};

// a + t (b - a) per channel, t clamped to [0, 1].
inline Color Lerp(Color a, Color b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto mix = [t](uint8_t x, uint8_t y) {
    return static_cast<uint8_t>(std::lround(x + t * (static_cast<double>(y) - x)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

inline constexpr Color kWhite{255, 255, 255};
inline constexpr Color kBlack{0, 0, 0};
inline constexpr Color kTextColor{34, 34, 34};
inline constexpr Color kAxisColor{90, 90, 90};
inline constexpr Color kGridColor{228, 228, 228};
inline constexpr Color kNanColor{190, 190, 190};

// The i-th series colour (a colour-blind-friendly ten-colour cycle, as matplotlib's tab10).
inline Color SeriesColor(int i) {
  static constexpr Color kPalette[] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  return kPalette[((i % 10) + 10) % 10];
}

}  // namespace hmloco::plot
