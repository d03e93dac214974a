#include "perception/image_filters.h"

#include <algorithm>

namespace hmloco {

void FillRowGaps(int max_gap, bool wrap_columns, Eigen::MatrixXf* image, ByteImage* has_value) {
  const int rows = static_cast<int>(image->rows()), cols = static_cast<int>(image->cols());
  if (max_gap <= 0) return;
  for (int r = 0; r < rows; ++r) {
    int first = -1;  // first valued column of the row
    for (int c = 0; c < cols; ++c) {
      if ((*has_value)(r, c)) {
        first = c;
        break;
      }
    }
    if (first < 0) continue;
    // Walk valued pixels in order; bridge each gap to the next valued one (wrapping past the last
    // column back to `first` when wrap_columns).
    int prev = first;
    const int end = wrap_columns ? first + cols : cols;
    for (int k = first + 1; k <= end; ++k) {
      if (k == end && !wrap_columns) break;
      const int c = k % cols;
      if (!(*has_value)(r, c)) continue;
      const int gap = k - prev - 1;
      if (gap > 0 && gap <= max_gap) {
        const float a = (*image)(r, prev % cols), b = (*image)(r, c);
        for (int g = 1; g <= gap; ++g) {
          const int cc = (prev + g) % cols;
          (*image)(r, cc) = a + (b - a) * static_cast<float>(g) / static_cast<float>(gap + 1);
          (*has_value)(r, cc) = 1;
        }
      }
      prev = k;
    }
  }
}

void Median3x3(const Eigen::MatrixXf& in, const ByteImage& has_value, const ByteImage* keep,
               bool wrap_columns, Eigen::MatrixXf* out) {
  const int rows = static_cast<int>(in.rows()), cols = static_cast<int>(in.cols());
  if (out->rows() != rows || out->cols() != cols) out->resize(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      if (!has_value(r, c) || (keep && (*keep)(r, c))) {
        (*out)(r, c) = in(r, c);
        continue;
      }
      float v[9];
      int n = 0;
      for (int dc = -1; dc <= 1; ++dc) {
        int cc = c + dc;
        if (cc < 0 || cc >= cols) {
          if (!wrap_columns) continue;
          cc = (cc + cols) % cols;
        }
        for (int dr = -1; dr <= 1; ++dr) {
          const int rr = r + dr;
          if (rr < 0 || rr >= rows || !has_value(rr, cc)) continue;
          // Insertion keeps v[0..n) sorted.
          const float x = in(rr, cc);
          int i = n++;
          while (i > 0 && v[i - 1] > x) {
            v[i] = v[i - 1];
            --i;
          }
          v[i] = x;
        }
      }
      (*out)(r, c) = v[(n - 1) / 2];
    }
  }
}

void NearestFill::Resize(int rows, int cols) {
  queue_.assign(static_cast<size_t>(rows) * cols, 0);
  distance_.assign(static_cast<size_t>(rows) * cols, -1);
}

void NearestFill::Apply(int max_distance, bool wrap_columns, Eigen::MatrixXf* image,
                        ByteImage* has_value) {
  const int rows = static_cast<int>(image->rows()), cols = static_cast<int>(image->cols());
  const int size = rows * cols;
  if (static_cast<int>(queue_.size()) != size) Resize(rows, cols);
  if (max_distance <= 0) return;
  float* value = image->data();
  uint8_t* valued = has_value->data();
  int head = 0, tail = 0;
  for (int k = 0; k < size; ++k) {
    distance_[k] = valued[k] ? 0 : -1;
    if (valued[k]) queue_[tail++] = k;
  }
  while (head < tail) {
    const int k = queue_[head++];
    if (distance_[k] >= max_distance) continue;
    const int r = k % rows, c = k / rows;
    const int neighbours[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
    for (const auto& rc : neighbours) {
      const int rr = rc[0];
      int cc = rc[1];
      if (rr < 0 || rr >= rows) continue;
      if (cc < 0 || cc >= cols) {
        if (!wrap_columns) continue;
        cc = (cc + cols) % cols;
      }
      const int kk = cc * rows + rr;
      if (distance_[kk] >= 0) continue;
      distance_[kk] = distance_[k] + 1;
      value[kk] = value[k];
      valued[kk] = 1;
      queue_[tail++] = kk;
    }
  }
}

}  // namespace hmloco
