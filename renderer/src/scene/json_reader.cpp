#include "tessera/renderer/scene/json_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/scene_limits.h"

namespace tessera {

namespace {

// Converts a byte offset into a 1-based line and column.
std::pair<int, int> lineColumn(const std::string& text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// nlohmann's messages look like "[json.exception.parse_error.101] parse error at line 3,
// column 5: syntax error while parsing object key - ...": keep only the explanation.
std::string parseErrorReason(const std::string& what) {
  const auto pos = what.find("syntax error");
  if (pos != std::string::npos) return what.substr(pos);
  const auto bracket = what.find("] ");
  if (!what.empty() && what[0] == '[' && bracket != std::string::npos)
    return what.substr(bracket + 2);
  const auto colon = what.rfind(": ");
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

std::string typeName(const nlohmann::json& v) {
  return v.type_name();
}

std::string prefix(const std::string& file, const std::string& path) {
  return file + ": " + (path.empty() ? std::string("(root)") : pathForMessage(path)) + ": ";
}

}  // namespace

std::string pathForMessage(const std::string& path) {
  constexpr std::size_t kHead = 60, kTail = 100;
  if (path.size() <= kHead + kTail + 40) return path;
  return path.substr(0, kHead) + " ... (" + std::to_string(path.size()) + " bytes) ... " +
         path.substr(path.size() - kTail);
}

// nlohmann reports the position after the last character read; step back to the start of
// the offending token (a literal or a string) so the column points at what is wrong.
std::size_t tokenStart(const std::string& text, std::size_t last) {
  if (last >= text.size()) return last;
  auto literal = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
  };
  if (text[last] == '"') {
    std::size_t i = last;
    while (i > 0 && !(text[i - 1] == '"' && (i < 2 || text[i - 2] != '\\'))) --i;
    return i > 0 ? i - 1 : 0;
  }
  std::size_t i = last;
  while (i > 0 && literal(text[last]) && literal(text[i - 1])) --i;
  return i;
}

nlohmann::json parseJsonText(const std::string& text, const std::string& fileName) {
  // nlohmann reads a NUL byte as the end of the input and would ignore whatever follows it.
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto [line, column] = lineColumn(text, nul);
    throw InputError(fileName + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": a NUL byte, which JSON text cannot contain");
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t byte = tokenStart(text, e.byte > 0 ? e.byte - 1 : 0);
    const auto [line, column] = lineColumn(text, byte);
    // The reason quotes the last token read, which may be a 50 MB string: an excerpt.
    throw InputError(fileName + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                     excerptForMessage(parseErrorReason(e.what()), 200));
  } catch (const nlohmann::json::exception& e) {
    // Out-of-range numbers and similar: nlohmann gives no position, but names the literal.
    throw InputError(fileName + ": " + excerptForMessage(parseErrorReason(e.what()), 200));
  }
  rejectDuplicateKeys(text, fileName);
  return json;
}

nlohmann::json parseJsonFile(const std::string& path) {
  const std::string name = excerptForMessage(path);
  if (path.size() > kMaxPathBytes) {
    throw InputError(name + ": the path is longer than " + std::to_string(kMaxPathBytes) +
                     " bytes");
  }
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(name + ": cannot open scene file: " + ec.message());
  if (std::filesystem::is_directory(status))
    throw InputError(name + ": is a directory, expected a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(name + ": cannot read scene file");
  return parseJsonText(buffer.str(), path);
}

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitution});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int bestDistance = std::max<int>(2, static_cast<int>(word.size()) / 3) + 1;
  for (const auto& c : candidates) {
    // The distance is at least the difference in length: skip early (a 50 MB word is cheap).
    const auto lengthDifference =
        word.size() > c.size() ? word.size() - c.size() : c.size() - word.size();
    if (lengthDifference >= static_cast<std::size_t>(bestDistance)) continue;
    const int d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

double checkedNumber(const nlohmann::json& v, const std::string& path, const std::string& file) {
  if (!v.is_number()) {
    throw InputError(prefix(file, path) + "expected a number, got " + typeName(v));
  }
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(prefix(file, path) + "number is not finite");
  return d;
}

float checkedFloat(const nlohmann::json& v, const std::string& path, const std::string& file) {
  const double d = checkedNumber(v, path, file);
  // Checked as a double, before the conversion: 1e308 is finite, its float is not.
  if (std::abs(d) > static_cast<double>(std::numeric_limits<float>::max())) {
    throw InputError(prefix(file, path) + excerptForMessage(v.dump()) +
                     " is out of range for a 32-bit float (magnitude at most 3.4e38)");
  }
  return static_cast<float>(d);
}

glm::vec3 checkedVec3(const nlohmann::json& v, const std::string& path, const std::string& file) {
  if (v.is_number()) return glm::vec3(checkedFloat(v, path, file));  // a grey value / uniform

  if (!v.is_array() || v.size() != 3) {
    throw InputError(prefix(file, path) + "expected 3 numbers, got " +
                     (v.is_array() ? std::to_string(v.size()) + " elements" : typeName(v)));
  }
  glm::vec3 r;
  for (int i = 0; i < 3; ++i) {
    r[i] = checkedFloat(v[i], path + "[" + std::to_string(i) + "]", file);
  }
  return r;
}

JsonObject::JsonObject(const nlohmann::json& value, std::string path, std::string fileName)
    : value_(value), path_(std::move(path)), fileName_(std::move(fileName)) {
  if (!value_.is_object()) {
    throw InputError(prefix(fileName_, path_) + "expected an object, got " + typeName(value_));
  }
}

std::string JsonObject::childPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonObject::remember(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

const nlohmann::json* JsonObject::find(const std::string& key) {
  remember(key);
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

bool JsonObject::has(const std::string& key) {
  return find(key) != nullptr;
}

const nlohmann::json& JsonObject::raw(const std::string& key) {
  const auto* v = find(key);
  if (!v) fail(key, "required key is missing");
  return *v;
}

void JsonObject::fail(const std::string& key, const std::string& message) const {
  throw InputError(prefix(fileName_, key.empty() ? path_ : childPath(key)) + message);
}

std::string JsonObject::getString(const std::string& key, const std::string& fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "expected a string, got " + typeName(*v));
  return v->get<std::string>();
}

std::string JsonObject::requireString(const std::string& key) {
  const auto& v = raw(key);
  if (!v.is_string()) fail(key, "expected a string, got " + typeName(v));
  return v.get<std::string>();
}

double JsonObject::getNumber(const std::string& key, double fallback) {
  const auto* v = find(key);
  return v ? checkedNumber(*v, childPath(key), fileName_) : fallback;
}

float JsonObject::getFloat(const std::string& key, float fallback) {
  const auto* v = find(key);
  return v ? checkedFloat(*v, childPath(key), fileName_) : fallback;
}

int JsonObject::getInt(const std::string& key, int fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  const double d = checkedNumber(*v, childPath(key), fileName_);
  if (d != std::floor(d)) fail(key, "expected an integer, got " + excerptForMessage(v->dump()));
  // Range before the conversion (a double outside int's range has no int value).
  if (d < -2147483648.0 || d > 2147483647.0) {
    fail(key, excerptForMessage(v->dump()) + " is out of range for a 32-bit integer");
  }
  return static_cast<int>(d);
}

bool JsonObject::getBool(const std::string& key, bool fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "expected true or false, got " + typeName(*v));
  return v->get<bool>();
}

glm::vec3 JsonObject::getVec3(const std::string& key, const glm::vec3& fallback) {
  const auto* v = find(key);
  return v ? checkedVec3(*v, childPath(key), fileName_) : fallback;
}

glm::vec3 JsonObject::requireVec3(const std::string& key) {
  return checkedVec3(raw(key), childPath(key), fileName_);
}

std::vector<double> JsonObject::getNumbers(const std::string& key, std::size_t count) {
  const auto& v = raw(key);
  if (!v.is_array() || v.size() != count) {
    fail(key, "expected " + std::to_string(count) + " numbers, got " +
                  (v.is_array() ? std::to_string(v.size()) + " elements" : typeName(v)));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    out.push_back(checkedNumber(v[i], childPath(key) + "[" + std::to_string(i) + "]", fileName_));
  }
  return out;
}

JsonObject JsonObject::getObject(const std::string& key) {
  return JsonObject(raw(key), childPath(key), fileName_);
}

std::string JsonObject::getChoice(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& allowed) {
  const std::string v = getString(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  std::string message = "unknown value '" + excerptForMessage(v) + "'";
  const std::string suggestion = closestMatch(v, allowed);
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, message + "; expected one of: " + list);
}

void JsonObject::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    std::string message = "unknown key '" + excerptForMessage(it.key()) + "'";
    const std::string suggestion = closestMatch(it.key(), known_);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    throw InputError(prefix(fileName_, path_) + message);
  }
}

}  // namespace tessera
