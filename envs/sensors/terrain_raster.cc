#include "envs/sensors/terrain_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hmloco {
namespace {

constexpr double kNear = 1e-4;  // m: the near plane the triangles are clipped to
constexpr float kNone = std::numeric_limits<float>::infinity();

struct Vec3 {
  double x, y, z;
};
Vec3 Sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// One frame's camera: pixel-centre ray components and the image.
struct Frame {
  const PinholeIntrinsics& cam;
  const std::vector<double>& xn;  // (width) x_n of each column
  const std::vector<double>& yn;  // (height) y_n of each row
  double max_depth;
  float* depth;
};

// Pixel coordinates of a camera-frame point in front of the near plane (col, row of a centre).
void Project(const PinholeIntrinsics& c, const Vec3& p, double* sx, double* sy) {
  const double z = -p.z;
  *sx = c.fx * p.x / z + 0.5 * c.width - 0.5;
  *sy = -c.fy * p.y / z + 0.5 * c.height - 0.5;
}

// Writes the plane of (n, d: n . p = d, camera frame) into the pixel centres inside the convex
// polygon of the projected points (sx, sy) (n of them, either orientation; edges inclusive).
void FillPolygon(const Frame& f, const Vec3& n, double d, const double* sx, const double* sy,
                 int count) {
  double area = 0.0;
  for (int i = 0; i < count; ++i) {
    const int j = (i + 1) % count;
    area += sx[i] * sy[j] - sx[j] * sy[i];
  }
  if (std::abs(area) < 1e-12) return;  // seen edge-on: no pixel centre inside
  const double sign = area > 0 ? 1.0 : -1.0;
  const double xmin = *std::min_element(sx, sx + count), xmax = *std::max_element(sx, sx + count);
  const double ymin = *std::min_element(sy, sy + count), ymax = *std::max_element(sy, sy + count);
  const int c0 = std::max(0, static_cast<int>(std::ceil(xmin)));
  const int c1 = std::min(f.cam.width - 1, static_cast<int>(std::floor(xmax)));
  const int r0 = std::max(0, static_cast<int>(std::ceil(ymin)));
  const int r1 = std::min(f.cam.height - 1, static_cast<int>(std::floor(ymax)));
  if (c0 > c1 || r0 > r1) return;
  // Edge i: sign * ((x_j - x_i) (py - y_i) - (y_j - y_i) (px - x_i)) >= 0 inside; a tolerance
  // of 1e-9 pixels keeps centres on a shared edge in both triangles (no cracks).
  std::array<double, 4> ex{}, ey{}, e0{};
  for (int i = 0; i < count; ++i) {
    const int j = (i + 1) % count;
    ex[i] = -sign * (sy[j] - sy[i]);
    ey[i] = sign * (sx[j] - sx[i]);
    e0[i] = -(ex[i] * sx[i] + ey[i] * sy[i]);
  }
  for (int col = c0; col <= c1; ++col) {
    float* column = f.depth + static_cast<size_t>(col) * f.cam.height;
    const double nx = n.x * f.xn[col] - n.z;
    for (int row = r0; row <= r1; ++row) {
      bool inside = true;
      for (int i = 0; i < count && inside; ++i) {
        inside = ex[i] * col + ey[i] * row + e0[i] >= -1e-9;
      }
      if (!inside) continue;
      const double s = nx + n.y * f.yn[row];  // n . (x_n, y_n, -1)
      if (s == 0.0) continue;
      const double t = d / s;  // axial depth: the ray's z component is -1
      if (t > 0.0 && t <= f.max_depth && t < column[row]) column[row] = static_cast<float>(t);
    }
  }
}

// One triangle (camera frame, with its pixel coordinates where in front of the near plane).
void DrawTriangle(const Frame& f, const Vec3 (&p)[3], const double (&sx)[3],
                  const double (&sy)[3]) {
  const double z0 = -p[0].z, z1 = -p[1].z, z2 = -p[2].z;
  if (z0 > f.max_depth && z1 > f.max_depth && z2 > f.max_depth) return;  // beyond the range
  if (z0 < kNear && z1 < kNear && z2 < kNear) return;                       // behind the camera
  const Vec3 n = Cross(Sub(p[1], p[0]), Sub(p[2], p[0]));
  const double d = Dot(n, p[0]);
  if (z0 >= kNear && z1 >= kNear && z2 >= kNear) {
    const double max_x = std::max({sx[0], sx[1], sx[2]}), min_x = std::min({sx[0], sx[1], sx[2]});
    const double max_y = std::max({sy[0], sy[1], sy[2]}), min_y = std::min({sy[0], sy[1], sy[2]});
    if (max_x < 0 || min_x > f.cam.width - 1 || max_y < 0 || min_y > f.cam.height - 1) return;
    FillPolygon(f, n, d, sx, sy, 3);
    return;
  }
  // Crossing the near plane: clip to z >= kNear (Sutherland-Hodgman; at most 4 vertices), same
  // plane.
  double cx[4], cy[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % 3];
    const double za = -a.z, zb = -b.z;
    if (za >= kNear) {
      Project(f.cam, a, &cx[count], &cy[count]);
      ++count;
    }
    if ((za >= kNear) != (zb >= kNear)) {
      const double s = (kNear - za) / (zb - za);
      const Vec3 q{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), -kNear};
      Project(f.cam, q, &cx[count], &cy[count]);
      ++count;
    }
  }
  if (count >= 3) FillPolygon(f, n, d, cx, cy, count);
}

}  // namespace

void RenderTerrainDepth(const TerrainGrid& terrain, const mjtNum pos[3], const mjtNum mat[9],
                        const PinholeIntrinsics& cam, double max_depth,
                        TerrainRasterScratch* scratch, float* depth) {
  const int w = cam.width, h = cam.height;
  std::fill(depth, depth + static_cast<size_t>(w) * h, kNone);
  // Camera-frame ray of pixel (col, row) = (xn[col], yn[row], -1); world = mat * camera.
  std::vector<double>& xn = scratch->xn;
  std::vector<double>& yn = scratch->yn;
  xn.resize(w);
  yn.resize(h);
  for (int c = 0; c < w; ++c) xn[c] = (c + 0.5 - 0.5 * w) / cam.fx;
  for (int r = 0; r < h; ++r) yn[r] = -(r + 0.5 - 0.5 * h) / cam.fy;
  if (terrain.is_plane()) {
    for (int c = 0; c < w; ++c) {
      for (int r = 0; r < h; ++r) {
        const mjtNum dir[3] = {mat[0] * xn[c] + mat[1] * yn[r] - mat[2],
                               mat[3] * xn[c] + mat[4] * yn[r] - mat[5],
                               mat[6] * xn[c] + mat[7] * yn[r] - mat[8]};
        const double t = terrain.Intersect(pos, dir, max_depth);  // in units of |dir|: axial
        if (t >= 0) depth[static_cast<size_t>(c) * h + r] = static_cast<float>(t);
      }
    }
    return;
  }
  // The cells that can be in view: the world xy bounds of the view pyramid cut at max_depth
  // (the camera and its four far corners), grown by a cell.
  const double ex = 0.5 * w / cam.fx, ey = 0.5 * h / cam.fy;
  double xlo = pos[0], xhi = pos[0], ylo = pos[1], yhi = pos[1];
  for (const double sxn : {-ex, ex}) {
    for (const double syn : {-ey, ey}) {
      const double x = pos[0] + max_depth * (mat[0] * sxn + mat[1] * syn - mat[2]);
      const double y = pos[1] + max_depth * (mat[3] * sxn + mat[4] * syn - mat[5]);
      xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
    }
  }
  const int c0 = std::clamp(static_cast<int>(std::floor((xlo - terrain.x0()) / terrain.dx())) - 1,
                            0, terrain.ncol() - 1);
  const int c1 = std::clamp(static_cast<int>(std::ceil((xhi - terrain.x0()) / terrain.dx())) + 1,
                            0, terrain.ncol() - 1);
  const int r0 = std::clamp(static_cast<int>(std::floor((ylo - terrain.y0()) / terrain.dy())) - 1,
                            0, terrain.nrow() - 1);
  const int r1 = std::clamp(static_cast<int>(std::ceil((yhi - terrain.y0()) / terrain.dy())) + 1,
                            0, terrain.nrow() - 1);
  if (c0 >= c1 || r0 >= r1) return;
  // Every vertex of the window once: camera frame (p_c = mat^T (p - pos)) and pixel coordinates.
  const int nvc = c1 - c0 + 1, nvr = r1 - r0 + 1;
  const size_t nv = static_cast<size_t>(nvc) * nvr;
  scratch->cam.resize(3 * nv);
  scratch->sx.resize(nv);
  scratch->sy.resize(nv);
  for (int r = r0; r <= r1; ++r) {
    const double wy = terrain.y0() + r * terrain.dy() - pos[1];
    for (int c = c0; c <= c1; ++c) {
      const double wx = terrain.x0() + c * terrain.dx() - pos[0];
      const double wz = terrain.height(r, c) - pos[2];
      const size_t v = static_cast<size_t>(r - r0) * nvc + (c - c0);
      double* pc = &scratch->cam[3 * v];
      for (int j = 0; j < 3; ++j) pc[j] = mat[j] * wx + mat[3 + j] * wy + mat[6 + j] * wz;
      if (-pc[2] >= kNear) {
        Project(cam, {pc[0], pc[1], pc[2]}, &scratch->sx[v], &scratch->sy[v]);
      }
    }
  }
  const Frame f{cam, xn, yn, max_depth, depth};
  auto vertex = [&](int r, int c, Vec3* p, double* sx, double* sy) {
    const size_t v = static_cast<size_t>(r - r0) * nvc + (c - c0);
    const double* pc = &scratch->cam[3 * v];
    *p = {pc[0], pc[1], pc[2]};
    *sx = scratch->sx[v];
    *sy = scratch->sy[v];
  };
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) {
      // MuJoCo's split of cell (r, c): triangles (00, 11, 10) and (00, 11, 01), as TerrainGrid.
      Vec3 p[3];
      double sx[3], sy[3];
      vertex(r, c, &p[0], &sx[0], &sy[0]);
      vertex(r + 1, c + 1, &p[1], &sx[1], &sy[1]);
      vertex(r, c + 1, &p[2], &sx[2], &sy[2]);
      DrawTriangle(f, p, sx, sy);
      vertex(r + 1, c, &p[2], &sx[2], &sy[2]);
      DrawTriangle(f, p, sx, sy);
    }
  }
}

}  // namespace hmloco
