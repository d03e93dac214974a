#include "policy/nn/im2col.h"

#include <algorithm>
#include <stdexcept>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {
namespace {

// Output columns [lo, hi) read input columns ox*s - p + kx inside the image; the columns
// before lo and from hi on read the padding (zeros, or the wrapped columns with circular_width).
struct ColumnRange {
  int lo, hi;
};

inline ColumnRange InteriorColumns(const ConvGeometry& g, int kx) {
  const int wo = g.out_width();
  const int first = g.padding - kx;  // need ox * s >= first
  int lo = first <= 0 ? 0 : (first + g.stride - 1) / g.stride;
  const int last = g.width - 1 + g.padding - kx;  // need ox * s <= last
  int hi = last < 0 ? 0 : last / g.stride + 1;
  lo = std::min(lo, wo);
  hi = std::max(std::min(hi, wo), lo);
  return {lo, hi};
}

// Input column of a padding read (ox outside the interior range): wrapped, or -1 for zero.
inline int PaddingColumn(const ConvGeometry& g, int ox, int kx) {
  if (!g.circular_width) return -1;
  const int ix = ox * g.stride - g.padding + kx;
  return ix < 0 ? ix + g.width : ix - g.width;
}

// Batches below this run the per-image loops on the calling thread.
constexpr int kParallelBatch = 8;

}  // namespace

void ConvGeometry::Validate(const std::string& who) const {
  if (channels <= 0 || height <= 0 || width <= 0 || kernel <= 0 || stride <= 0 || padding < 0 ||
      padding >= kernel || out_height() <= 0 || out_width() <= 0 ||
      (height + 2 * padding < kernel) || (width + 2 * padding < kernel)) {
    throw std::invalid_argument(who + ": invalid convolution geometry " + ToString());
  }
  if (circular_width && padding > width) {
    throw std::invalid_argument(who + ": circular padding wider than the image " + ToString());
  }
}

std::string ConvGeometry::ToString() const {
  return "(channels=" + std::to_string(channels) + ", height=" + std::to_string(height) +
         ", width=" + std::to_string(width) + ", kernel=" + std::to_string(kernel) +
         ", stride=" + std::to_string(stride) + ", padding=" + std::to_string(padding) +
         (circular_width ? ", circular width)" : ")");
}

std::vector<std::pair<std::string, int>> ConvSettings(const ConvGeometry& g) {
  return {{"kernel_size", g.kernel},
          {"stride", g.stride},
          {"padding", g.padding},
          {"circular_width", g.circular_width ? 1 : 0}};
}

void Im2Col(const ConvGeometry& g, const Matrix& images, Matrix* patches) {
  const int batch = static_cast<int>(images.cols());
  const int ho = g.out_height(), wo = g.out_width(), k = g.kernel;
  const int pixels = ho * wo;
  const Eigen::Index ld = static_cast<Eigen::Index>(pixels) * batch;
  patches->resize(ld, g.patch_size());
  Scalar* out = patches->data();
#pragma omp parallel for schedule(static) if (batch >= kParallelBatch)
  for (int b = 0; b < batch; ++b) {
    const Scalar* image = images.data() + static_cast<Eigen::Index>(b) * images.rows();
    for (int c = 0; c < g.channels; ++c) {
      const Scalar* plane = image + static_cast<Eigen::Index>(c) * g.height * g.width;
      for (int ky = 0; ky < k; ++ky) {
        for (int kx = 0; kx < k; ++kx) {
          const Eigen::Index j = (static_cast<Eigen::Index>(c) * k + ky) * k + kx;
          const ColumnRange cols = InteriorColumns(g, kx);
          Scalar* dst = out + j * ld + static_cast<Eigen::Index>(b) * pixels;
          for (int oy = 0; oy < ho; ++oy, dst += wo) {
            const int iy = oy * g.stride - g.padding + ky;
            if (iy < 0 || iy >= g.height) {
              for (int ox = 0; ox < wo; ++ox) dst[ox] = Scalar(0);
              continue;
            }
            const Scalar* row = plane + static_cast<Eigen::Index>(iy) * g.width;
            for (int ox = 0; ox < cols.lo; ++ox) {
              const int ix = PaddingColumn(g, ox, kx);
              dst[ox] = ix >= 0 ? row[ix] : Scalar(0);
            }
            const Scalar* src = row + (kx - g.padding);
            if (g.stride == 1) {
              std::copy(src + cols.lo, src + cols.hi, dst + cols.lo);
            } else {
              for (int ox = cols.lo; ox < cols.hi; ++ox) dst[ox] = src[ox * g.stride];
            }
            for (int ox = cols.hi; ox < wo; ++ox) {
              const int ix = PaddingColumn(g, ox, kx);
              dst[ox] = ix >= 0 ? row[ix] : Scalar(0);
            }
          }
        }
      }
    }
  }
}

void Col2Im(const ConvGeometry& g, const Matrix& patches, int batch, Matrix* images) {
  const int ho = g.out_height(), wo = g.out_width(), k = g.kernel;
  const int pixels = ho * wo;
  const Eigen::Index ld = static_cast<Eigen::Index>(pixels) * batch;
  images->setZero(g.in_size(), batch);
  const Scalar* in = patches.data();
#pragma omp parallel for schedule(static) if (batch >= kParallelBatch)
  for (int b = 0; b < batch; ++b) {
    Scalar* image = images->data() + static_cast<Eigen::Index>(b) * g.in_size();
    for (int c = 0; c < g.channels; ++c) {
      Scalar* plane = image + static_cast<Eigen::Index>(c) * g.height * g.width;
      for (int ky = 0; ky < k; ++ky) {
        for (int kx = 0; kx < k; ++kx) {
          const Eigen::Index j = (static_cast<Eigen::Index>(c) * k + ky) * k + kx;
          const ColumnRange cols = InteriorColumns(g, kx);
          const Scalar* src = in + j * ld + static_cast<Eigen::Index>(b) * pixels;
          for (int oy = 0; oy < ho; ++oy, src += wo) {
            const int iy = oy * g.stride - g.padding + ky;
            if (iy < 0 || iy >= g.height) continue;
            Scalar* row = plane + static_cast<Eigen::Index>(iy) * g.width;
            for (int ox = 0; ox < cols.lo; ++ox) {
              const int ix = PaddingColumn(g, ox, kx);
              if (ix >= 0) row[ix] += src[ox];
            }
            Scalar* dst = row + (kx - g.padding);
            for (int ox = cols.lo; ox < cols.hi; ++ox) dst[ox * g.stride] += src[ox];
            for (int ox = cols.hi; ox < wo; ++ox) {
              const int ix = PaddingColumn(g, ox, kx);
              if (ix >= 0) row[ix] += src[ox];
            }
          }
        }
      }
    }
  }
}

void ChannelsToRows(const Matrix& x, int channels, int pixels, Matrix* rows) {
  const int batch = static_cast<int>(x.cols());
  rows->resize(static_cast<Eigen::Index>(pixels) * batch, channels);
  for (int c = 0; c < channels; ++c) {
    for (int b = 0; b < batch; ++b) {
      rows->col(c).segment(static_cast<Eigen::Index>(b) * pixels, pixels) =
          x.col(b).segment(static_cast<Eigen::Index>(c) * pixels, pixels);
    }
  }
}

void RowsToChannels(const Matrix& rows, int channels, int pixels, const Matrix* bias, Matrix* x) {
  const int batch = static_cast<int>(rows.rows() / pixels);
  x->resize(static_cast<Eigen::Index>(channels) * pixels, batch);
  for (int b = 0; b < batch; ++b) {
    for (int c = 0; c < channels; ++c) {
      auto dst = x->col(b).segment(static_cast<Eigen::Index>(c) * pixels, pixels);
      dst = rows.col(c).segment(static_cast<Eigen::Index>(b) * pixels, pixels);
      if (bias != nullptr) dst.array() += (*bias)(c, 0);
    }
  }
}

void AddChannelSums(const Matrix& x, int channels, int pixels, Matrix* sums) {
  for (int c = 0; c < channels; ++c) {
    (*sums)(c, 0) += x.middleRows(static_cast<Eigen::Index>(c) * pixels, pixels).sum();
  }
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
