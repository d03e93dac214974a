#include "app/config/eds_train_config_loader.h"

#include "app/config/perception_config_fields.h"
#include "envs/scene.h"

namespace hmloco::app {

void ReadAutoencoderTrainConfig(ConfigReader r, eds::AutoencoderTrainConfig* c) {
  ReadFields fields(r);
  Fields(fields, *c);
  r.Finish();
  Validated(r, [&] { c->Validate("autoencoder"); });
}

void ReadEdsTrainConfig(ConfigReader r, eds::EdsTrainConfig* c) {
  ReadFields fields(r);
  Fields(fields, *c);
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
