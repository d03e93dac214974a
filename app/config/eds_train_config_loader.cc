#include "app/config/eds_train_config_loader.h"

#include "envs/env_config.h"
#include "envs/scene.h"

namespace hmloco::app {
namespace {

void ReadOptim(ConfigReader& r, eds::OptimConfig* c) {
  r.Get("epochs", &c->epochs, 1, 1000000);
  r.Get("batch_size", &c->batch_size, 1, 1000000);
  r.Get("lr", &c->lr, 0.0, 10.0);
  r.Get("weight_decay", &c->weight_decay, 0.0, 10.0);
  r.Get("grad_clip", &c->grad_clip, 0.0, 1e6);
  r.Get("plateau_patience", &c->plateau_patience, 0, 1000000);
  r.Get("plateau_factor", &c->plateau_factor, 0.0, 1.0);
  r.Get("min_lr", &c->min_lr, 0.0, 10.0);
  r.Get("seed", &c->seed);
  r.Get("threads", &c->threads, 0, 4096);
}

void ReadModality(ConfigReader r, eds::ModalityConfig* m, bool* mask_channel) {
  r.Get("downsample", &m->downsample, 1, 64);
  r.Get("input_offset", &m->input_offset);
  r.Get("input_scale", &m->input_scale);
  r.Get("conv_channels", &m->conv_channels);
  r.Get("latent_dim", &m->latent_dim, 1, 1 << 20);
  r.Get("activation", &m->activation);
  if (mask_channel != nullptr) r.Get("mask_channel", mask_channel);
  r.Finish();
}

}  // namespace

void ReadAutoencoderTrainConfig(ConfigReader r, eds::AutoencoderTrainConfig* c) {
  ReadOptim(r, &c->optim);
  ConfigReader corruption = r.Child("corruption");
  corruption.Get("noise_std", &c->corruption.noise_std, 0.0, 10.0);
  corruption.Get("occlusion_max_share", &c->corruption.occlusion_max_share, 0.0, 1.0);
  corruption.Get("occlusion_max_rects", &c->corruption.occlusion_max_rects, 1, 1000);
  corruption.Finish();
  ReadModality(r.Child("depth"), &c->depth, nullptr);
  ReadModality(r.Child("lidar"), &c->lidar, &c->lidar_mask_channel);
  r.Get("max_train_frames", &c->max_train_frames, 0);
  r.Get("max_val_frames", &c->max_val_frames, 1);
  r.Get("preview_frames", &c->preview_frames, 0, 64);
  r.Finish();
  Validated(r, [&] { c->Validate("autoencoder"); });
}

void ReadEdsTrainConfig(ConfigReader r, eds::EdsTrainConfig* c) {
  ReadOptim(r, &c->optim);
  r.Get("seq_len", &c->seq_len, 1, 100000);
  r.Get("samples_per_epoch", &c->samples_per_epoch, 0);
  r.Get("finetune_encoders", &c->finetune_encoders);
  r.Get("encode_chunk", &c->encode_chunk, 1, 1000000);
  ConfigReader loss = r.Child("loss");
  loss.Get("edge_weight", &c->loss.edge_weight, 0.0, 1e6);
  loss.Finish();
  ConfigReader model = r.Child("model");
  model.Get("fusion_dim", &c->reconstructor.fusion_dim, 1, 1 << 16);
  model.Get("gru_hidden", &c->reconstructor.gru_hidden, 1, 1 << 16);
  model.Get("gru_layers", &c->reconstructor.gru_layers, 1, 64);
  model.Get("head_hidden", &c->reconstructor.head_hidden, 1, 1 << 16);
  model.Get("head_activation", &c->reconstructor.head_activation);
  model.Finish();
  r.Finish();
  Validated(r, [&] { c->Validate("eds"); });
}

EdsTrainSettings LoadEdsTrainSettings(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  EdsTrainSettings s{YamlDocument::Load(path), {}, {}};
  for (const std::string& o : overrides) s.doc.ApplyOverride(o);
  ConfigReader root(s.doc, s.doc.root(), "");
  ReadAutoencoderTrainConfig(root.Child("autoencoder"), &s.autoencoder);
  ReadEdsTrainConfig(root.Child("eds"), &s.eds);
  root.Finish();
  return s;
}

std::string DefaultEdsTrainConfigPath() {
  return ResolveRepoPath("configs/perception/eds_train.yaml");
}

}  // namespace hmloco::app
