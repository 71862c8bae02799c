// Parsing of a closed set of kinds (lights, shape sources, texture sources, layer-mask
// sources), each a std::variant whose alternatives carry their JSON `type` name
// (`static constexpr kType`) and a `static parse(JsonObject&, const Context&)`. The table of valid
// names is built from the alternatives, so a kind is named in exactly one place.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tessera/renderer/scene/json_reader.h"

namespace tessera {

// What a kind's parser needs besides its JSON object: the scene file (for messages) and the
// directory relative paths resolve against.
struct ParseContext {
  std::string file;
  std::string baseDir;

  std::string resolve(const std::string& p) const {
    const std::filesystem::path path(p);
    if (path.is_absolute() || baseDir.empty()) return path.string();
    return (std::filesystem::path(baseDir) / path).lexically_normal().string();
  }
};

template <typename Variant>
struct KindTable;

template <typename... Kinds>
struct KindTable<std::variant<Kinds...>> {
  using Variant = std::variant<Kinds...>;

  // The valid `type` names, in the order of the alternatives.
  static std::vector<std::string> names() { return {std::string(Kinds::kType)...}; }

  // Reads "type" (`fallback` when absent; empty = required; unknown names are refused listing
  // the valid ones) and parses the named alternative from the rest of `o`; `context` is what
  // the alternatives' parse takes (a ParseContext, or a kind's own).
  template <typename Context = ParseContext>
  static Variant parse(JsonObject& o, const std::string& fallback, const Context& context) {
    const std::string type = o.getChoice("type", fallback, names());
    std::optional<Variant> result;
    ((type == Kinds::kType ? (void)result.emplace(Kinds::parse(o, context)) : void()), ...);
    if (!result) throw std::logic_error("kind table: '" + type + "' has no alternative");
    return std::move(*result);
  }
};

// The JSON `type` name of the alternative a kind holds.
template <typename... Kinds>
std::string_view typeName(const std::variant<Kinds...>& kind) {
  return std::visit([](const auto& k) { return std::string_view(k.kType); }, kind);
}

// Visitor from lambdas: std::visit(Overloaded{[](const A&) {...}, [](const B&) {...}}, v).
template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace tessera
