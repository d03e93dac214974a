#include "app/checkpoint_config.h"

#include "rl/checkpoint.h"

namespace hmloco::app {

AppConfig LoadCheckpointConfig(const std::string& checkpoint, const std::string& config_file,
                               const std::vector<std::string>& overrides) {
  YamlDocument doc = config_file.empty()
                         ? YamlDocument::FromString(rl::ReadCheckpointInfo(checkpoint).config_text,
                                                    checkpoint + ":/config")
                         : YamlDocument::Load(config_file);
  for (const std::string& o : overrides) doc.ApplyOverride(o);
  return ReadAppConfig(std::move(doc));
}

}  // namespace hmloco::app
