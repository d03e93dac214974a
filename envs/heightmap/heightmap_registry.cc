#include <memory>
#include <string>

#include "envs/heightmap/ground_truth_heightmap_source.h"
#include "envs/heightmap/heightmap_source.h"
#include "envs/heightmap/noisy_heightmap_source.h"

namespace hmloco {

// The built-in sources are inserted here, on first use, rather than by static registrars in
// their own files, which a static-library link may drop.
std::map<std::string, HeightmapSourceFactory>& HeightmapSourceRegistry() {
  static std::map<std::string, HeightmapSourceFactory> registry = [] {
    std::map<std::string, HeightmapSourceFactory> r;
    r["ground_truth"] = [](const HeightmapContext& context) -> std::unique_ptr<HeightmapSource> {
      return std::make_unique<GroundTruthHeightmapSource>(context);
    };
    r["noisy"] = [](const HeightmapContext& context) -> std::unique_ptr<HeightmapSource> {
      return std::make_unique<NoisyHeightmapSource>(context);
    };
    return r;
  }();
  return registry;
}

void RegisterHeightmapSource(const std::string& name, HeightmapSourceFactory factory) {
  HeightmapSourceRegistry()[name] = std::move(factory);
}

std::unique_ptr<HeightmapSource> MakeHeightmapSource(const std::string& name,
                                                     const HeightmapContext& context) {
  const auto& registry = HeightmapSourceRegistry();
  const auto it = registry.find(name);
  if (it == registry.end()) {
    std::string known;
    for (const auto& [key, factory] : registry) known += (known.empty() ? "" : ", ") + key;
    throw ConfigError("heightmap.source", "unknown '" + name + "'; known: " + known);
  }
  return it->second(context);
}

}  // namespace hmloco
