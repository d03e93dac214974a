#include "envs/sensors/terrain_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "envs/env_config.h"

namespace hmloco {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 2-D DDA over unit cells along u(t) = u0 + t du, v(t) = v0 + t dv for t in [t0, t1], cells
// (i, j) clamped to [i_lo, i_hi] x [j_lo, j_hi]. Calls visit(i, j, t_enter, t_exit) in order of
// t; stops early when visit returns true (and returns true).
template <class Visit>
bool WalkCells(double u0, double v0, double du, double dv, double t0, double t1, int i_lo, int i_hi,
               int j_lo, int j_hi, Visit&& visit) {
  const double u = u0 + t0 * du, v = v0 + t0 * dv;
  int i = std::clamp(static_cast<int>(std::floor(u)), i_lo, i_hi);
  int j = std::clamp(static_cast<int>(std::floor(v)), j_lo, j_hi);
  const int si = du > 0 ? 1 : -1, sj = dv > 0 ? 1 : -1;
  const double dti = du != 0 ? std::abs(1.0 / du) : kInf;
  const double dtj = dv != 0 ? std::abs(1.0 / dv) : kInf;
  double ti = du > 0 ? (i + 1 - u0) / du : (du < 0 ? (i - u0) / du : kInf);
  double tj = dv > 0 ? (j + 1 - v0) / dv : (dv < 0 ? (j - v0) / dv : kInf);
  double t = t0;
  while (true) {
    const double te = std::max(t, std::min({ti, tj, t1}));
    if (visit(i, j, t, te)) return true;
    if (te >= t1) return false;
    if (ti <= tj) {
      i += si;
      ti += dti;
      if (i < i_lo || i > i_hi) return false;
    } else {
      j += sj;
      tj += dtj;
      if (j < j_lo || j > j_hi) return false;
    }
    t = te;
  }
}

// Clips [*t0, *t1] to the slab lo <= o + t d <= hi; false if empty.
bool ClipSlab(double o, double d, double lo, double hi, double* t0, double* t1) {
  if (d == 0.0) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

}  // namespace

TerrainGrid::TerrainGrid(const mjModel* m, int geom_id, const std::string& config_path) {
  if (geom_id < 0 || geom_id >= m->ngeom) {
    throw ConfigError(config_path, "terrain geom id " + std::to_string(geom_id) + " not in model");
  }
  if (m->geom_bodyid[geom_id] != 0) {
    throw ConfigError(config_path, "terrain geom must belong to the world body");
  }
  const mjtNum* pos = m->geom_pos + 3 * geom_id;
  const mjtNum* quat = m->geom_quat + 4 * geom_id;
  if (m->geom_type[geom_id] == mjGEOM_PLANE) {
    is_plane_ = true;
    mju_copy3(plane_pos_, pos);
    mju_quat2Mat(plane_mat_, quat);
    mju_copy3(plane_size_, m->geom_size + 3 * geom_id);
    return;
  }
  if (m->geom_type[geom_id] != mjGEOM_HFIELD) {
    throw ConfigError(config_path, "terrain geom must be a plane or a heightfield");
  }
  if (std::abs(quat[0] - 1.0) > 1e-9 || std::abs(quat[1]) > 1e-9 || std::abs(quat[2]) > 1e-9 ||
      std::abs(quat[3]) > 1e-9) {
    throw ConfigError(config_path, "heightfield terrain geom must not be rotated");
  }
  is_plane_ = false;
  const int h = m->geom_dataid[geom_id];
  nrow_ = m->hfield_nrow[h];
  ncol_ = m->hfield_ncol[h];
  if (nrow_ < 2 || ncol_ < 2) throw ConfigError(config_path, "heightfield needs >= 2x2 points");
  const mjtNum* size = m->hfield_size + 4 * h;
  const float* data = m->hfield_data + m->hfield_adr[h];
  x0_ = pos[0] - size[0];
  y0_ = pos[1] - size[1];
  dx_ = 2.0 * size[0] / (ncol_ - 1);
  dy_ = 2.0 * size[1] / (nrow_ - 1);
  heights_.resize(static_cast<size_t>(nrow_) * ncol_);
  for (size_t k = 0; k < heights_.size(); ++k) {
    heights_[k] = static_cast<float>(pos[2] + data[k] * size[2]);
  }
  Finish();
}

TerrainGrid::TerrainGrid(const TerrainMap& map) {
  if (map.is_plane()) {
    is_plane_ = true;
    return;
  }
  is_plane_ = false;
  nrow_ = map.nrow();
  ncol_ = map.ncol();
  if (nrow_ < 2 || ncol_ < 2) throw ConfigError("terrain", "heightfield needs >= 2x2 points");
  x0_ = -map.half_x();
  y0_ = -map.half_y();
  dx_ = 2.0 * map.half_x() / (ncol_ - 1);
  dy_ = 2.0 * map.half_y() / (nrow_ - 1);
  heights_.resize(static_cast<size_t>(nrow_) * ncol_);
  const Eigen::MatrixXf& src = map.heights();  // (nrow x ncol)
  for (int r = 0; r < nrow_; ++r) {
    for (int c = 0; c < ncol_; ++c) heights_[static_cast<size_t>(r) * ncol_ + c] = src(r, c);
  }
  Finish();
}

void TerrainGrid::Finish() {
  zmin_ = *std::min_element(heights_.begin(), heights_.end());
  zmax_ = *std::max_element(heights_.begin(), heights_.end());
  nbrow_ = (nrow_ - 1 + kBlock - 1) / kBlock;
  nbcol_ = (ncol_ - 1 + kBlock - 1) / kBlock;
  block_min_.assign(static_cast<size_t>(nbrow_) * nbcol_, std::numeric_limits<float>::max());
  block_max_.assign(static_cast<size_t>(nbrow_) * nbcol_, std::numeric_limits<float>::lowest());
  for (int br = 0; br < nbrow_; ++br) {
    for (int bc = 0; bc < nbcol_; ++bc) {
      float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
      const int r_end = std::min(br * kBlock + kBlock, nrow_ - 1);
      const int c_end = std::min(bc * kBlock + kBlock, ncol_ - 1);
      for (int r = br * kBlock; r <= r_end; ++r) {
        for (int c = bc * kBlock; c <= c_end; ++c) {
          lo = std::min(lo, H(r, c));
          hi = std::max(hi, H(r, c));
        }
      }
      block_min_[static_cast<size_t>(br) * nbcol_ + bc] = lo;
      block_max_[static_cast<size_t>(br) * nbcol_ + bc] = hi;
    }
  }
  nrrow_ = (nbrow_ + kRegion - 1) / kRegion;
  nrcol_ = (nbcol_ + kRegion - 1) / kRegion;
  region_min_.assign(static_cast<size_t>(nrrow_) * nrcol_, std::numeric_limits<float>::max());
  region_max_.assign(static_cast<size_t>(nrrow_) * nrcol_, std::numeric_limits<float>::lowest());
  for (int br = 0; br < nbrow_; ++br) {
    for (int bc = 0; bc < nbcol_; ++bc) {
      const size_t b = static_cast<size_t>(br) * nbcol_ + bc;
      const size_t g = static_cast<size_t>(br / kRegion) * nrcol_ + bc / kRegion;
      region_min_[g] = std::min(region_min_[g], block_min_[b]);
      region_max_[g] = std::max(region_max_[g], block_max_[b]);
    }
  }
}

double TerrainGrid::Intersect(const mjtNum origin[3], const mjtNum dir[3], double max_dist) const {
  if (is_plane_) {
    const mjtNum t = mju_rayGeom(plane_pos_, plane_mat_, plane_size_, origin, dir, mjGEOM_PLANE);
    return (t >= 0 && t <= max_dist) ? t : -1.0;
  }
  return IntersectGrid(origin, dir, max_dist);
}

bool TerrainGrid::SurelyHits(const mjtNum origin[3], const mjtNum dir[3], double max_dist) const {
  if (is_plane_) return Intersect(origin, dir, max_dist) >= 0.0;
  if (dir[2] >= 0.0) return false;
  const double ground = Height(origin[0], origin[1]);  // NaN outside the grid
  if (!(origin[2] > ground)) return false;
  // The ray starts above the surface; once it is below the lowest corner of a region at a point
  // inside it, it has crossed the surface. z is linear in t, so a segment's lowest point is one
  // of its ends; a region is 3.2 m, so a ray crosses the map in a few steps.
  const double u0 = (origin[0] - x0_) / dx_, v0 = (origin[1] - y0_) / dy_;
  const double du = dir[0] / dx_, dv = dir[1] / dy_;
  const double oz = origin[2], dz = dir[2];
  double t0 = 0.0, t1 = max_dist;
  if (!ClipSlab(u0, du, 0.0, ncol_ - 1, &t0, &t1)) return false;
  if (!ClipSlab(v0, dv, 0.0, nrow_ - 1, &t0, &t1)) return false;
  constexpr double kMargin = 1e-3;  // m: rounding never certifies a grazing ray
  const auto below = [&](float lowest, double t) { return oz + t * dz < lowest - kMargin; };
  if (below(zmin_, t1)) return true;  // below the whole grid's lowest point: no walk at all
  const auto visit_region = [&](int gc, int gr, double, double tb) {
    return below(region_min_[static_cast<size_t>(gr) * nrcol_ + gc], tb);
  };
  const double inv_g = 1.0 / (kBlock * kRegion);
  return WalkCells(u0 * inv_g, v0 * inv_g, du * inv_g, dv * inv_g, t0, t1, 0, nrcol_ - 1, 0,
                   nrrow_ - 1, visit_region);
}

double TerrainGrid::IntersectGrid(const mjtNum origin[3], const mjtNum dir[3],
                                  double max_dist) const {
  // Ray in grid units: u = column coordinate, v = row coordinate.
  const double u0 = (origin[0] - x0_) / dx_, v0 = (origin[1] - y0_) / dy_;
  const double du = dir[0] / dx_, dv = dir[1] / dy_;
  const double oz = origin[2], dz = dir[2];
  double t0 = 0.0, t1 = max_dist;
  if (!ClipSlab(u0, du, 0.0, ncol_ - 1, &t0, &t1)) return -1.0;
  if (!ClipSlab(v0, dv, 0.0, nrow_ - 1, &t0, &t1)) return -1.0;
  // A margin keeps a ray that meets the highest (or lowest) surface exactly at its height from
  // being clipped just before the crossing.
  constexpr double kMargin = 1e-6;
  if (!ClipSlab(oz, dz, zmin_ - kMargin, zmax_ + kMargin, &t0, &t1)) return -1.0;

  double hit = -1.0;
  const auto visit_cell = [&](int c, int r, double ta, double tb) {
    const double za = oz + ta * dz, zb = oz + tb * dz;
    const float h00 = H(r, c), h10 = H(r, c + 1), h01 = H(r + 1, c), h11 = H(r + 1, c + 1);
    const float cmin = std::min(std::min(h00, h10), std::min(h01, h11));
    const float cmax = std::max(std::max(h00, h10), std::max(h01, h11));
    if (std::min(za, zb) > cmax + kMargin || std::max(za, zb) < cmin - kMargin) return false;
    // Local cell coordinates fu(t) = fu0 + t du, fv(t) = fv0 + t dv; the diagonal fu = fv splits
    // the cell into triangle A (fu >= fv: corners 00, 11, 10) and B (corners 00, 11, 01).
    const double fu0 = u0 - c, fv0 = v0 - r;
    double split[3] = {ta, tb, tb};
    int npieces = 1;
    if (du != dv) {
      const double td = -(fu0 - fv0) / (du - dv);
      if (td > ta && td < tb) {
        split[1] = td;
        npieces = 2;
      }
    }
    for (int p = 0; p < npieces; ++p) {
      const double pa = split[p], pb = split[p + 1];
      const double mid = 0.5 * (pa + pb);
      const bool tri_a = (fu0 + mid * du) >= (fv0 + mid * dv);
      const auto f = [&](double t) {
        const double fu = fu0 + t * du, fv = fv0 + t * dv;
        const double h = tri_a ? h00 + fu * (h10 - h00) + fv * (h11 - h10)
                               : h00 + fv * (h01 - h00) + fu * (h11 - h01);
        return oz + t * dz - h;
      };
      const double fa = f(pa), fb = f(pb);
      if ((fa > 0.0) != (fb > 0.0) || fb == 0.0) {
        hit = fa == fb ? pa : pa + (pb - pa) * fa / (fa - fb);
        return true;
      }
    }
    return false;
  };
  const auto visit_block = [&](int bc, int br, double ta, double tb) {
    // Only the part of the ray inside the block's height range can meet its cells: a ray
    // descending onto flat ground walks the one or two cells where it is within the block's
    // heights, not all the cells it crosses above them.
    const size_t k = static_cast<size_t>(br) * nbcol_ + bc;
    if (!ClipSlab(oz, dz, block_min_[k] - kMargin, block_max_[k] + kMargin, &ta, &tb)) {
      return false;
    }
    const int c_lo = bc * kBlock, c_hi = std::min(c_lo + kBlock, ncol_ - 1) - 1;
    const int r_lo = br * kBlock, r_hi = std::min(r_lo + kBlock, nrow_ - 1) - 1;
    return WalkCells(u0, v0, du, dv, ta, tb, c_lo, c_hi, r_lo, r_hi, visit_cell);
  };
  const double inv_b = 1.0 / kBlock;
  const auto visit_region = [&](int gc, int gr, double ta, double tb) {
    const size_t k = static_cast<size_t>(gr) * nrcol_ + gc;
    if (!ClipSlab(oz, dz, region_min_[k] - kMargin, region_max_[k] + kMargin, &ta, &tb)) {
      return false;
    }
    const int bc_lo = gc * kRegion, bc_hi = std::min(bc_lo + kRegion, nbcol_) - 1;
    const int br_lo = gr * kRegion, br_hi = std::min(br_lo + kRegion, nbrow_) - 1;
    return WalkCells(u0 * inv_b, v0 * inv_b, du * inv_b, dv * inv_b, ta, tb, bc_lo, bc_hi, br_lo,
                     br_hi, visit_block);
  };
  const double inv_g = inv_b / kRegion;
  WalkCells(u0 * inv_g, v0 * inv_g, du * inv_g, dv * inv_g, t0, t1, 0, nrcol_ - 1, 0, nrrow_ - 1,
            visit_region);
  return hit;
}

double TerrainGrid::Height(double x, double y) const {
  if (is_plane_) {
    // Plane through plane_pos_ with normal = the geom's z axis.
    const double nx = plane_mat_[2], ny = plane_mat_[5], nz = plane_mat_[8];
    return plane_pos_[2] - (nx * (x - plane_pos_[0]) + ny * (y - plane_pos_[1])) / nz;
  }
  const double u = (x - x0_) / dx_, v = (y - y0_) / dy_;
  if (!(u >= 0.0 && u <= ncol_ - 1 && v >= 0.0 && v <= nrow_ - 1)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const int c = std::min(static_cast<int>(u), ncol_ - 2);
  const int r = std::min(static_cast<int>(v), nrow_ - 2);
  const double fu = u - c, fv = v - r;
  const double h00 = H(r, c), h10 = H(r, c + 1), h01 = H(r + 1, c), h11 = H(r + 1, c + 1);
  return fu >= fv ? h00 + fu * (h10 - h00) + fv * (h11 - h10)
                  : h00 + fv * (h01 - h00) + fu * (h11 - h01);
}

}  // namespace hmloco
