// Filter-mode names and help texts, all derived from kFilterModeTable (filter_modes.h).
#include <algorithm>

#include "tessera/texturing/texture.h"

namespace tessera::tex {

const char* filterModeName(FilterMode mode) {
  const auto index = static_cast<std::size_t>(mode);
  return index < kFilterModeTable.size() ? kFilterModeTable[index].name : "unknown";
}

bool parseFilterMode(std::string_view name, FilterMode& mode) {
  for (const FilterModeInfo& m : allFilterModes()) {
    if (name == m.name) {
      mode = m.mode;
      return true;
    }
  }
  return false;
}

std::string filterModeNames(std::string_view separator) {
  std::string out;
  for (const FilterModeInfo& m : allFilterModes()) {
    if (!out.empty()) out += separator;
    out += m.name;
  }
  return out;
}

std::string filterModeHelp(std::string_view indent, bool markDefault) {
  std::size_t width = 0;
  for (const FilterModeInfo& m : allFilterModes())
    width = std::max(width, std::string_view(m.name).size());
  const FilterMode defaultMode = FilterOptions{}.mode;
  std::string out;
  for (const FilterModeInfo& m : allFilterModes()) {
    const std::string_view name = m.name;
    out += indent;
    out += name;
    out.append(width + 2 - name.size(), ' ');
    out += m.help;
    if (markDefault && m.mode == defaultMode) out += " (default)";
    out += '\n';
  }
  return out;
}

}  // namespace tessera::tex
