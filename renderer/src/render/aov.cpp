// The AOV table's look-ups by name (render/aov.h).
#include "tessera/renderer/render/aov.h"

namespace tessera {

const AovInfo* findAov(std::string_view name) {
  for (const AovInfo& a : kAovs) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::string exrChannel(const AovInfo& aov, int channel) {
  std::string name(aov.name);
  name += '.';
  if (aov.letters.empty()) return name + std::string(aov.numbered) + std::to_string(channel);
  return name + aov.letters[static_cast<std::size_t>(channel)];
}

std::vector<std::string> outputLayerNames() {
  std::vector<std::string> names{std::string(kBeautyName)};
  for (const AovInfo& a : kAovs) names.emplace_back(a.name);
  return names;
}

}  // namespace tessera
