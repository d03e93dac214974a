#include "envs/sphere_heightfield_collision.h"

#include <algorithm>
#include <cmath>

namespace hmloco {
namespace {

struct Vec3 {
  double x, y, z;
};
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5);
// `interior` is true when it lies inside the face (not on an edge or a vertex).
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                       bool* interior) {
  *interior = false;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  *interior = true;
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

struct Candidate {
  double dist;
  Vec3 normal;  // unit, from the terrain towards the sphere centre
  Vec3 point;   // on the terrain surface
};

constexpr int kMaxContacts = 4;
// Face contacts whose normals are closer than this (cos) are one contact (coplanar triangles).
constexpr double kSameNormalCos = 0.985;

}  // namespace

int SphereHeightfieldCollision(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2,
                               mjtNum margin) {
  const int hid = m->geom_dataid[g1];
  const int nrow = m->hfield_nrow[hid], ncol = m->hfield_ncol[hid];
  const mjtNum* size = m->hfield_size + 4 * hid;  // x half, y half, top, bottom depth
  const float* data = m->hfield_data + m->hfield_adr[hid];
  const mjtNum* pos1 = d->geom_xpos + 3 * g1;
  const mjtNum* mat1 = d->geom_xmat + 9 * g1;
  const mjtNum* pos2 = d->geom_xpos + 3 * g2;
  const double radius = m->geom_size[3 * g2];
  const double reach = radius + margin;

  // The sphere centre in the heightfield frame.
  const double w[3] = {pos2[0] - pos1[0], pos2[1] - pos1[1], pos2[2] - pos1[2]};
  const Vec3 p{mat1[0] * w[0] + mat1[3] * w[1] + mat1[6] * w[2],
               mat1[1] * w[0] + mat1[4] * w[1] + mat1[7] * w[2],
               mat1[2] * w[0] + mat1[5] * w[1] + mat1[8] * w[2]};
  if (p.z - reach > size[2] || p.z + reach < -size[3]) return 0;
  if (p.x - reach > size[0] || p.x + reach < -size[0]) return 0;
  if (p.y - reach > size[1] || p.y + reach < -size[1]) return 0;

  const double dx = 2.0 * size[0] / (ncol - 1), dy = 2.0 * size[1] / (nrow - 1);
  const int c0 = std::clamp(static_cast<int>(std::floor((p.x - reach + size[0]) / dx)), 0, ncol - 2);
  const int c1 = std::clamp(static_cast<int>(std::floor((p.x + reach + size[0]) / dx)), 0, ncol - 2);
  const int r0 = std::clamp(static_cast<int>(std::floor((p.y - reach + size[1]) / dy)), 0, nrow - 2);
  const int r1 = std::clamp(static_cast<int>(std::floor((p.y + reach + size[1]) / dy)), 0, nrow - 2);
  auto node = [&](int r, int c) {
    return Vec3{dx * c - size[0], dy * r - size[1], data[r * ncol + c] * size[2]};
  };

  Candidate faces[2 * kMaxContacts];
  int num_faces = 0;
  Candidate nearest{INFINITY, {0, 0, 1}, {0, 0, 0}};  // over edges and vertices
  bool nearest_is_face = false;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Vec3 a = node(r, c), b = node(r, c + 1), cc = node(r + 1, c + 1), dd = node(r + 1, c);
      // MuJoCo's split: (r, c), (r, c + 1), (r + 1, c + 1) and (r, c), (r + 1, c + 1), (r + 1, c).
      const Vec3 tri[2][3] = {{a, b, cc}, {a, cc, dd}};
      for (const auto& t : tri) {
        Vec3 n = Cross(t[1] - t[0], t[2] - t[0]);  // counter-clockwise seen from above: up
        n = (1.0 / std::sqrt(Dot(n, n))) * n;
        bool interior = false;
        const Vec3 q = ClosestOnTriangle(p, t[0], t[1], t[2], &interior);
        const double signed_height = Dot(p - t[0], n);
        if (interior) {
          // The centre is above (or below) the face itself: the face's plane is the contact.
          const double dist = signed_height - radius;
          if (dist > margin || signed_height < -radius) continue;  // too far, or through it
          if (dist < nearest.dist) nearest = {dist, n, p - signed_height * n}, nearest_is_face = true;
          bool duplicate = false;
          for (int k = 0; k < num_faces; ++k) {
            if (Dot(faces[k].normal, n) > kSameNormalCos) {
              if (dist < faces[k].dist) faces[k] = {dist, n, p - signed_height * n};
              duplicate = true;
            }
          }
          if (!duplicate && num_faces < 2 * kMaxContacts) {
            faces[num_faces++] = {dist, n, p - signed_height * n};
          }
          continue;
        }
        // An edge or a vertex: the contact of a convex ridge, if it is the nearest feature.
        const Vec3 gap = p - q;
        const double length = std::sqrt(Dot(gap, gap));
        if (length < 1e-12 || signed_height < 0) continue;
        const double dist = length - radius;
        if (dist < nearest.dist) nearest = {dist, (1.0 / length) * gap, q}, nearest_is_face = false;
      }
    }
  }

  Candidate found[2 * kMaxContacts + 1];
  int count = 0;
  for (int k = 0; k < num_faces; ++k) found[count++] = faces[k];
  // A ridge contact only when an edge or vertex is clearly nearer than every face: heights are
  // floats, so on coplanar triangles an edge can come out nearer by a rounding error.
  double best_face = INFINITY;
  for (int k = 0; k < num_faces; ++k) best_face = std::min(best_face, faces[k].dist);
  if (!nearest_is_face && nearest.dist <= margin && nearest.dist < best_face - 1e-6) {
    found[count++] = nearest;
  }
  std::sort(found, found + count,
            [](const Candidate& x, const Candidate& y) { return x.dist < y.dist; });
  count = std::min(count, kMaxContacts);
  for (int k = 0; k < count; ++k) {
    const Candidate& f = found[k];
    // Midway between the surfaces, in the world frame.
    const Vec3 mid = f.point + (0.5 * f.dist) * f.normal;
    mjContact& out = con[k];
    for (int i = 0; i < 3; ++i) {
      out.frame[i] = mat1[3 * i] * f.normal.x + mat1[3 * i + 1] * f.normal.y +
                     mat1[3 * i + 2] * f.normal.z;
      out.pos[i] = pos1[i] + mat1[3 * i] * mid.x + mat1[3 * i + 1] * mid.y +
                   mat1[3 * i + 2] * mid.z;
      out.frame[3 + i] = 0;
    }
    out.dist = f.dist;
  }
  return count;
}

void InstallSphereHeightfieldCollision(bool analytic) {
  static const mjfCollision mujoco_default = mjCOLLISIONFUNC[mjGEOM_HFIELD][mjGEOM_SPHERE];
  mjCOLLISIONFUNC[mjGEOM_HFIELD][mjGEOM_SPHERE] =
      analytic ? SphereHeightfieldCollision : mujoco_default;
}

}  // namespace hmloco
