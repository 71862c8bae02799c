// The path samplers a render can use (render setting "sampler", CLI --sampler): their names
// and one help line each. Header-only, no allocation; the table is constant.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace tessera {

enum class SamplerKind {
  PaddedSobol,  // Owen-scrambled (0,2)-sequence per dimension pair, shuffled (render/sobol.h)
  Independent,  // independent PCG32 uniforms (plain Monte Carlo)
};

struct SamplerKindInfo {
  SamplerKind kind;
  const char* name;  // the JSON / command-line spelling
  const char* help;  // one line for --help and error messages
};

inline constexpr std::array<SamplerKindInfo, 2> kSamplerKinds{{
    {SamplerKind::PaddedSobol, "padded-sobol",
     "stratified: Owen-scrambled Sobol (0,2)-sequences (default)"},
    {SamplerKind::Independent, "independent", "independent uniform random numbers (PCG32)"},
}};

inline constexpr SamplerKind kDefaultSamplerKind = SamplerKind::PaddedSobol;

inline const char* samplerKindName(SamplerKind kind) {
  for (const SamplerKindInfo& s : kSamplerKinds)
    if (s.kind == kind) return s.name;
  return "unknown";
}

// Sets `kind` and returns true when `name` is one of the table's names; false otherwise.
inline bool parseSamplerKind(std::string_view name, SamplerKind& kind) {
  for (const SamplerKindInfo& s : kSamplerKinds) {
    if (name == s.name) {
      kind = s.kind;
      return true;
    }
  }
  return false;
}

// "padded-sobol, independent": the valid names, for error messages.
inline std::string samplerKindNames() {
  std::string names;
  for (const SamplerKindInfo& s : kSamplerKinds) {
    if (!names.empty()) names += ", ";
    names += s.name;
  }
  return names;
}

}  // namespace tessera
