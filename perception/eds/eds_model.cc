#include "perception/eds/eds_model.h"

#include <random>
#include <stdexcept>

#include "envs/config_error.h"
#include "perception/eds/conv_autoencoder.h"
#include "perception/eds/eds_io.h"
#include "perception/eds/image_preprocess.h"
#include "perception/grid_shape_io.h"
#include "policy/nn/hdf5_error.h"
#include "policy/nn/hdf5_file_image.h"
#include "policy/nn/hdf5_io.h"

namespace hmloco::eds {
namespace {

using nn::Scalar;

std::string Shape(const Matrix& m) {
  return "(" + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + ")";
}

void CheckShape(const char* what, const Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) {
    throw std::invalid_argument(std::string("EdsModel: ") + what + " is " + Shape(m) +
                                ", expected (" + std::to_string(rows) + " x " +
                                std::to_string(cols) + ")");
  }
}

void Prefix(const std::string& prefix, std::vector<nn::Param> params, std::vector<nn::Param>* out) {
  for (nn::Param& p : params) {
    p.name = prefix + p.name;
    out->push_back(p);
  }
}

}  // namespace

EdsModel::EdsModel(const EdsConfig& config, uint64_t seed) : config_(config) {
  config.Validate();
  std::mt19937_64 rng(seed);
  if (config.use_depth) depth_encoder_ = std::make_unique<ConvEncoder>(config.depth, rng);
  if (config.use_lidar) lidar_encoder_ = std::make_unique<ConvEncoder>(config.lidar, rng);
  fusion_linear_ = std::make_unique<nn::Linear>(config.fusion_input_dim(), config.reconstructor.fusion_dim, rng);
  fusion_norm_ = std::make_unique<nn::LayerNorm>(config.reconstructor.fusion_dim);
  gru_ = std::make_unique<nn::Gru>(config.reconstructor.fusion_dim, config.reconstructor.gru_hidden, config.reconstructor.gru_layers, rng);
  head_ = std::make_unique<nn::Mlp>(config.reconstructor.gru_hidden, std::vector<int>{config.reconstructor.head_hidden},
                                    config.num_points(), config.reconstructor.head_activation, rng);
  state_mean_.setZero(config.state_dim);
  state_inv_std_.setOnes(config.state_dim);
  for (int i = 0; i < config.state_dim; ++i) {
    if (!config.state_mean.empty()) state_mean_(i) = static_cast<Scalar>(config.state_mean[i]);
    if (!config.state_std.empty())
      state_inv_std_(i) = static_cast<Scalar>(1.0 / config.state_std[i]);
  }
}

const Matrix& EdsModel::Encode(const Matrix* depth, const Matrix* lidar) {
  Eigen::Index n = -1;
  int row = 0;
  auto encode = [&](ConvEncoder* encoder, const Matrix* frames, Matrix* net, const char* what) {
    if (encoder == nullptr) return;
    if (frames == nullptr) {
      throw std::invalid_argument(std::string("EdsModel::Encode: the model uses ") + what +
                                  " but no frames were given");
    }
    if (n >= 0 && frames->cols() != n) {
      throw std::invalid_argument("EdsModel::Encode: depth and lidar frame counts differ");
    }
    n = frames->cols();
    PreprocessImages(encoder->config(), *frames, net);
    const Matrix& latent = encoder->Forward(*net);
    latents_.resize(config_.latent_total(), n);
    latents_.middleRows(row, encoder->latent_dim()) = latent;
    row += encoder->latent_dim();
  };
  encode(depth_encoder_.get(), depth, &depth_net_, "depth");
  encode(lidar_encoder_.get(), lidar, &lidar_net_, "lidar");
  return latents_;
}

void EdsModel::EncoderBackward(const Matrix& grad_latents) {
  CheckShape("grad_latents", grad_latents, config_.latent_total(), latents_.cols());
  int row = 0;
  for (ConvEncoder* encoder : {depth_encoder_.get(), lidar_encoder_.get()}) {
    if (encoder == nullptr) continue;
    grad_part_ = grad_latents.middleRows(row, encoder->latent_dim());
    encoder->Backward(grad_part_);
    row += encoder->latent_dim();
  }
}

const Matrix& EdsModel::ForwardSequence(const Matrix& latents, const Matrix& state, int steps,
                                        const Matrix& h0, const Matrix& prev0) {
  const int lat = config_.latent_total(), sd = config_.state_dim, np = num_points();
  if (steps <= 0 || h0.cols() == 0 || latents.cols() != steps * h0.cols()) {
    throw std::invalid_argument("EdsModel::ForwardSequence: latents " + Shape(latents) +
                                " do not hold " + std::to_string(steps) + " steps of " +
                                std::to_string(h0.cols()) + " sequences");
  }
  steps_ = steps;
  batch_ = static_cast<int>(h0.cols());
  const Eigen::Index cols = latents.cols();
  CheckShape("latents", latents, lat, cols);
  CheckShape("state", state, sd, cols);
  CheckShape("h0", h0, state_dim(), batch_);
  CheckShape("prev0", prev0, np, batch_);
  const Scalar offset = static_cast<Scalar>(config_.height_offset);
  const Scalar inv_scale = static_cast<Scalar>(1.0 / config_.height_scale);

  fusion_in_.resize(config_.fusion_input_dim(), cols);
  fusion_in_.topRows(lat) = latents;
  auto state_rows = fusion_in_.middleRows(lat, sd);
  state_rows.array() = (state.colwise() - state_mean_).array().colwise() * state_inv_std_.array();
  pred_norm_.resize(np, cols);
  gru_->Begin(steps, h0);
  for (int t = 0; t < steps; ++t) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(t) * batch_;
    auto prev_rows = fusion_in_.block(lat + sd, c0, np, batch_);
    if (t == 0) {
      prev_rows.array() = (prev0.array() - offset) * inv_scale;
    } else {
      prev_rows = pred_norm_.middleCols(c0 - batch_, batch_);
    }
    step_in_ = fusion_in_.middleCols(c0, batch_);
    const Matrix& fused = fusion_norm_->Forward(fusion_linear_->Forward(step_in_));
    step_hidden_ = gru_->ForwardStep(t, fused);
    pred_norm_.middleCols(c0, batch_) = head_->Forward(step_hidden_);
  }
  pred_.resize(np, cols);
  pred_.array() = pred_norm_.array() * static_cast<Scalar>(config_.height_scale) + offset;
  return pred_;
}

const Matrix& EdsModel::BackwardSequence(const Matrix& grad_pred) {
  CheckShape("grad_pred", grad_pred, num_points(), pred_.cols());
  grad_norm_ = grad_pred * static_cast<Scalar>(config_.height_scale);
  // The step-wise forward left only the last step in the layers' caches: run the fusion and
  // head layers once over all steps (same inputs, same values) to cache every step.
  gru_out_ = gru_->outputs();
  head_->Forward(gru_out_);
  const Matrix& grad_hidden = head_->Backward(grad_norm_);
  const Matrix& grad_fused = gru_->Backward(grad_hidden);
  fusion_norm_->Forward(fusion_linear_->Forward(fusion_in_));
  const Matrix& grad_in = fusion_linear_->Backward(fusion_norm_->Backward(grad_fused));
  grad_latents_ = grad_in.topRows(config_.latent_total());
  return grad_latents_;
}

const Matrix& EdsModel::Step(const Matrix* depth, const Matrix* lidar, const Matrix& state,
                             Matrix* gru_state, Matrix* prev) {
  const int lat = config_.latent_total(), sd = config_.state_dim, np = num_points();
  const Eigen::Index e = state.cols();
  CheckShape("state", state, sd, e);
  CheckShape("gru_state", *gru_state, state_dim(), e);
  CheckShape("prev", *prev, np, e);
  const Matrix& latents = Encode(depth, lidar);
  CheckShape("frames", latents, lat, e);
  const Scalar offset = static_cast<Scalar>(config_.height_offset);
  const Scalar inv_scale = static_cast<Scalar>(1.0 / config_.height_scale);
  step_in_.resize(config_.fusion_input_dim(), e);
  step_in_.topRows(lat) = latents;
  step_in_.middleRows(lat, sd).array() =
      (state.colwise() - state_mean_).array().colwise() * state_inv_std_.array();
  step_in_.bottomRows(np).array() = (prev->array() - offset) * inv_scale;
  const Matrix& fused = fusion_norm_->Forward(fusion_linear_->Forward(step_in_));
  step_hidden_ = gru_->Step(fused, gru_state);
  prev->array() =
      head_->Forward(step_hidden_).array() * static_cast<Scalar>(config_.height_scale) + offset;
  return *prev;
}

std::vector<nn::Param> EdsModel::Parameters() {
  std::vector<nn::Param> params;
  if (encoders_trainable_) {
    if (depth_encoder_) Prefix("depth_encoder.", depth_encoder_->Parameters(), &params);
    if (lidar_encoder_) Prefix("lidar_encoder.", lidar_encoder_->Parameters(), &params);
  }
  Prefix("fusion_linear.", fusion_linear_->Parameters(), &params);
  Prefix("fusion_norm.", fusion_norm_->Parameters(), &params);
  Prefix("gru.", gru_->Parameters(), &params);
  Prefix("head.", head_->Parameters(), &params);
  return params;
}

void EdsModel::ZeroGrad() {
  if (depth_encoder_) depth_encoder_->ZeroGrad();
  if (lidar_encoder_) lidar_encoder_->ZeroGrad();
  fusion_linear_->ZeroGrad();
  fusion_norm_->ZeroGrad();
  gru_->ZeroGrad();
  head_->ZeroGrad();
}

double EdsModel::EncoderMacsPerFrame() const {
  return (depth_encoder_ ? depth_encoder_->MacsPerImage() : 0.0) +
         (lidar_encoder_ ? lidar_encoder_->MacsPerImage() : 0.0);
}

double EdsModel::ReconstructorMacsPerFrame() const {
  const double h = config_.reconstructor.gru_hidden;
  double macs = static_cast<double>(config_.fusion_input_dim()) * config_.reconstructor.fusion_dim;
  for (int l = 0; l < config_.reconstructor.gru_layers; ++l) {
    macs += 3 * h * ((l == 0 ? config_.reconstructor.fusion_dim : h) + h);
  }
  macs += h * config_.reconstructor.head_hidden + static_cast<double>(config_.reconstructor.head_hidden) * num_points();
  return macs;
}

void EdsModel::LoadEncoderFromAutoencoder(const std::string& autoencoder_file) {
  const std::unique_ptr<ConvAutoencoder> ae = LoadAutoencoder(autoencoder_file);
  const ModalityConfig& found = ae->config();
  ConvEncoder* encoder = found.name == "depth" ? depth_encoder_.get() : lidar_encoder_.get();
  if (encoder == nullptr) {
    throw std::runtime_error(autoencoder_file + ": holds a " + found.name +
                             " encoder, which this model does not use");
  }
  if (!(encoder->config() == found)) {
    throw std::runtime_error(autoencoder_file + ": the " + found.name +
                             " encoder's architecture or normalization differs from the model "
                             "config");
  }
  std::vector<nn::Param> dst = encoder->Parameters();
  std::vector<nn::Param> src = ae->encoder().Parameters();
  for (size_t i = 0; i < dst.size(); ++i) *dst[i].value = *src[i].value;
}

void EdsModel::Save(const std::string& file) {
  nn::WriteHdf5FileAtomically(file, "EDS model", [&](H5::H5File& h5) {
    WriteFormat(h5, kEdsModelFormat);
    nn::WriteIntAttribute(h5, "use_depth", config_.use_depth ? 1 : 0);
    nn::WriteIntAttribute(h5, "use_lidar", config_.use_lidar ? 1 : 0);
    nn::WriteIntAttribute(h5, "state_dim", config_.state_dim);
    WriteGridShape(h5, config_.grid);
    nn::WriteDoubleAttribute(h5, "height_offset", config_.height_offset);
    nn::WriteDoubleAttribute(h5, "height_scale", config_.height_scale);
    nn::WriteIntAttribute(h5, "fusion_dim", config_.reconstructor.fusion_dim);
    nn::WriteIntAttribute(h5, "gru_hidden", config_.reconstructor.gru_hidden);
    nn::WriteIntAttribute(h5, "gru_layers", config_.reconstructor.gru_layers);
    nn::WriteIntAttribute(h5, "head_hidden", config_.reconstructor.head_hidden);
    nn::WriteStringAttribute(h5, "head_activation", config_.reconstructor.head_activation);
    H5::Group root = h5.openGroup("/");
    nn::WriteVector(root, "state_mean", state_mean_);
    nn::WriteVector(root, "state_std", state_inv_std_.cwiseInverse());
    if (depth_encoder_) {
      H5::Group g = h5.createGroup("depth_encoder");
      WriteModalityAttributes(g, config_.depth);
      nn::SaveParameters(g, *depth_encoder_);
    }
    if (lidar_encoder_) {
      H5::Group g = h5.createGroup("lidar_encoder");
      WriteModalityAttributes(g, config_.lidar);
      nn::SaveParameters(g, *lidar_encoder_);
    }
    H5::Group fl = h5.createGroup("fusion_linear");
    nn::SaveParameters(fl, *fusion_linear_);
    H5::Group fn = h5.createGroup("fusion_norm");
    nn::SaveParameters(fn, *fusion_norm_);
    H5::Group gru = h5.createGroup("gru");
    nn::SaveParameterTensors(gru, gru_->Parameters());
    H5::Group head = h5.createGroup("head");
    nn::SaveParameters(head, *head_);
  });
}

std::unique_ptr<EdsModel> EdsModel::Load(const std::string& file) {
  H5::H5File h5 = OpenForRead(file);
  try {
    CheckFormat(h5, kEdsModelFormat, file);
    EdsConfig c;
    c.use_depth = nn::ReadIntAttribute(h5, "use_depth", file) != 0;
    c.use_lidar = nn::ReadIntAttribute(h5, "use_lidar", file) != 0;
    c.state_dim = static_cast<int>(nn::ReadIntAttribute(h5, "state_dim", file));
    c.grid = ReadGridShape(h5, file);
    c.height_offset = nn::ReadDoubleAttribute(h5, "height_offset", file);
    c.height_scale = nn::ReadDoubleAttribute(h5, "height_scale", file);
    c.reconstructor.fusion_dim = static_cast<int>(nn::ReadIntAttribute(h5, "fusion_dim", file));
    c.reconstructor.gru_hidden = static_cast<int>(nn::ReadIntAttribute(h5, "gru_hidden", file));
    c.reconstructor.gru_layers = static_cast<int>(nn::ReadIntAttribute(h5, "gru_layers", file));
    c.reconstructor.head_hidden = static_cast<int>(nn::ReadIntAttribute(h5, "head_hidden", file));
    c.reconstructor.head_activation = nn::ReadStringAttribute(h5, "head_activation", file);
    const H5::Group root = h5.openGroup("/");
    for (const char* name :
         {"state_mean", "state_std", "fusion_linear", "fusion_norm", "gru", "head"}) {
      if (!h5.nameExists(name)) throw std::runtime_error(file + ": missing '" + name + "'");
    }
    if (c.use_depth && !h5.nameExists("depth_encoder")) {
      throw std::runtime_error(file + ": missing group 'depth_encoder'");
    }
    if (c.use_lidar && !h5.nameExists("lidar_encoder")) {
      throw std::runtime_error(file + ": missing group 'lidar_encoder'");
    }
    const Eigen::VectorXd mean = nn::ReadVector<double>(root, "state_mean", file);
    const Eigen::VectorXd std = nn::ReadVector<double>(root, "state_std", file);
    c.state_mean.assign(mean.data(), mean.data() + mean.size());
    c.state_std.assign(std.data(), std.data() + std.size());
    if (c.use_depth) c.depth = ReadModalityAttributes(h5.openGroup("depth_encoder"), file);
    if (c.use_lidar) c.lidar = ReadModalityAttributes(h5.openGroup("lidar_encoder"), file);
    std::unique_ptr<EdsModel> model;
    try {
      model = std::make_unique<EdsModel>(c, 0);
    } catch (const ConfigError& e) {
      throw std::runtime_error(file + ": invalid architecture attributes: " + e.what());
    }
    if (model->depth_encoder_) {
      nn::LoadParameters(h5.openGroup("depth_encoder"), *model->depth_encoder_, file);
    }
    if (model->lidar_encoder_) {
      nn::LoadParameters(h5.openGroup("lidar_encoder"), *model->lidar_encoder_, file);
    }
    nn::LoadParameters(h5.openGroup("fusion_linear"), *model->fusion_linear_, file);
    nn::LoadParameters(h5.openGroup("fusion_norm"), *model->fusion_norm_, file);
    nn::LoadParameterTensors(h5.openGroup("gru"), model->gru_->Parameters(), file);
    nn::LoadParameters(h5.openGroup("head"), *model->head_, file);
    return model;
  } catch (const H5::Exception& e) {
    throw std::runtime_error(file + ": " + nn::Hdf5FailureText(e));
  }
}

}  // namespace hmloco::eds
