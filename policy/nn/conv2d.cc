#include "policy/nn/conv2d.h"

#include <cmath>
#include <stdexcept>

#include "policy/nn/init.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

using MatrixMap = Eigen::Map<Matrix>;
using ConstMatrixMap = Eigen::Map<const Matrix>;

Conv2d::Conv2d(const Conv2dOptions& o, std::mt19937_64& rng) {
  geometry_ = {.channels = o.in_channels,
               .height = o.height,
               .width = o.width,
               .kernel = o.kernel,
               .stride = o.stride,
               .padding = o.padding,
               .circular_width = o.circular_width};
  geometry_.Validate("Conv2d");
  if (o.out_channels <= 0) {
    throw std::invalid_argument("Conv2d: out_channels must be positive, got " +
                                std::to_string(o.out_channels));
  }
  const int fan_in = geometry_.patch_size();
  const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
  weight_.resize(o.out_channels, fan_in);
  bias_.resize(o.out_channels, 1);
  FillUniform(weight_, bound, rng);
  FillUniform(bias_, bound, rng);
  weight_grad_.setZero(o.out_channels, fan_in);
  bias_grad_.setZero(o.out_channels, 1);
}

double Conv2d::MacsPerImage() const {
  return static_cast<double>(geometry_.out_pixels()) * geometry_.patch_size() * out_channels();
}

const Matrix& Conv2d::Forward(const Matrix& x) {
  if (x.rows() != geometry_.in_size()) {
    throw std::invalid_argument("Conv2d::Forward: input has " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(geometry_.in_size()) + " " +
                                geometry_.ToString());
  }
  const int batch = static_cast<int>(x.cols());
  const int pixels = geometry_.out_pixels();
  const int oc = out_channels();
  Im2Col(geometry_, x, &patches_);
  if (gemm_mode_ == ConvGemmMode::kBatched) {
    product_.resize(patches_.rows(), oc);
    product_.noalias() = patches_ * weight_.transpose();
    RowsToChannels(product_, oc, pixels, &bias_, &output_);
  } else {
    output_.resize(static_cast<Eigen::Index>(oc) * pixels, batch);
    for (int b = 0; b < batch; ++b) {
      MatrixMap out(output_.col(b).data(), pixels, oc);
      out.noalias() =
          patches_.middleRows(static_cast<Eigen::Index>(b) * pixels, pixels) * weight_.transpose();
      out.rowwise() += bias_.col(0).transpose();
    }
  }
  return output_;
}

const Matrix& Conv2d::Backward(const Matrix& grad_out) {
  const int batch = static_cast<int>(grad_out.cols());
  const int pixels = geometry_.out_pixels();
  const int oc = out_channels();
  AddChannelSums(grad_out, oc, pixels, &bias_grad_);
  if (gemm_mode_ == ConvGemmMode::kBatched) {
    ChannelsToRows(grad_out, oc, pixels, &grad_rows_);
    weight_grad_.noalias() += grad_rows_.transpose() * patches_;
    if (!input_grad_enabled_) {
      grad_input_.resize(0, 0);
      return grad_input_;
    }
    grad_patches_.resize(grad_rows_.rows(), weight_.cols());
    grad_patches_.noalias() = grad_rows_ * weight_;
  } else {
    for (int b = 0; b < batch; ++b) {
      ConstMatrixMap g(grad_out.col(b).data(), pixels, oc);
      weight_grad_.noalias() +=
          g.transpose() * patches_.middleRows(static_cast<Eigen::Index>(b) * pixels, pixels);
    }
    if (!input_grad_enabled_) {
      grad_input_.resize(0, 0);
      return grad_input_;
    }
    grad_patches_.resize(static_cast<Eigen::Index>(pixels) * batch, weight_.cols());
    for (int b = 0; b < batch; ++b) {
      ConstMatrixMap g(grad_out.col(b).data(), pixels, oc);
      grad_patches_.middleRows(static_cast<Eigen::Index>(b) * pixels, pixels).noalias() =
          g * weight_;
    }
  }
  Col2Im(geometry_, grad_patches_, batch, &grad_input_);
  return grad_input_;
}

std::vector<Param> Conv2d::Parameters() {
  const ConvGeometry& g = geometry_;
  return {{"weight", &weight_, &weight_grad_, {out_channels(), g.channels, g.kernel, g.kernel},
           ConvSettings(g)},
          {"bias", &bias_, &bias_grad_, {out_channels()}}};
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
