// rejectDuplicateKeys (json_reader.h): one linear pass over JSON text that is already known to
// be valid, finding an object key given twice. nlohmann keeps the last of them silently and
// reports no positions, so the scan tracks lines and columns itself. The nesting is an explicit
// stack on the heap: a 100 000-deep array costs 100 000 bytes, not 100 000 stack frames.
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/json_reader.h"

namespace tessera {

namespace {

struct Position {
  std::size_t line = 1, column = 1;
};

std::string positionText(const Position& p) {
  return std::to_string(p.line) + ":" + std::to_string(p.column);
}

// The keys of one open object and whether the next string in it is a key.
struct OpenObject {
  std::unordered_map<std::string, Position> keys;
  bool expectKey = true;
};

// The decoded value of a string token (escapes as "\u0041" name the same key as "A").
std::string decodedKey(const std::string& text, std::size_t begin, std::size_t end) {
  const std::string_view raw(text.data() + begin, end - begin);
  if (raw.find('\\') == std::string_view::npos) return std::string(raw.substr(1, raw.size() - 2));
  // The text parsed already, so this cannot fail; if it did, compare the raw spelling.
  const nlohmann::json decoded = nlohmann::json::parse(raw, nullptr, false);
  return decoded.is_string() ? decoded.get<std::string>() : std::string(raw);
}

}  // namespace

void rejectDuplicateKeys(const std::string& text, const std::string& fileName) {
  std::vector<char> containers;  // '{' or '[' for every open container, innermost last
  std::vector<OpenObject> objects;
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      lineStart = i + 1;
    } else if (c == '{') {
      containers.push_back('{');
      objects.emplace_back();
    } else if (c == '[') {
      containers.push_back('[');
    } else if (c == '}' || c == ']') {
      if (!containers.empty() && containers.back() == '{') objects.pop_back();
      if (!containers.empty()) containers.pop_back();
    } else if (c == ',') {
      if (!containers.empty() && containers.back() == '{') objects.back().expectKey = true;
    } else if (c == '"') {
      const Position at{line, i - lineStart + 1};
      const std::size_t begin = i;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;  // the escaped character cannot end the string
      }
      if (containers.empty() || containers.back() != '{' || !objects.back().expectKey) continue;
      objects.back().expectKey = false;
      std::string key = decodedKey(text, begin, i + 1);
      const auto [it, inserted] = objects.back().keys.try_emplace(std::move(key), at);
      if (!inserted) {
        throw InputError(fileName + ":" + positionText(at) + ": duplicate key '" +
                         excerptForMessage(it->first) + "' (first at " + positionText(it->second) +
                         ")");
      }
    }
  }
}

}  // namespace tessera
