// Checks the numbers of an OBJ file's vertex data before tinyobjloader reads it: its parser
// turns what it cannot read ("nan", "inf", "1.0.0", "x") into 0 without a word, which would put
// a vertex silently at the origin. Here every coordinate of a `v`, `vn`, `vt` or `vp` line must
// be a finite decimal number, or the file is refused at that line.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>

#include "obj_reader.h"
#include "tessera/core/error.h"

namespace tessera::geometry_detail {

namespace {

const char* attributeName(std::string_view keyword) {
  if (keyword == "v") return "vertex position";
  if (keyword == "vn") return "normal";
  if (keyword == "vt") return "texture coordinate";
  if (keyword == "vp") return "parameter-space vertex";
  return nullptr;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The next whitespace-separated token of `line` from `pos` (empty at the end or at a comment).
std::string_view nextToken(std::string_view line, size_t& pos) {
  while (pos < line.size() && isSpace(line[pos])) ++pos;
  if (pos >= line.size() || line[pos] == '#') return {};
  const size_t start = pos;
  while (pos < line.size() && !isSpace(line[pos]) && line[pos] != '#') ++pos;
  return line.substr(start, pos - start);
}

// The whole token is a decimal number (a leading '+' allowed, no hexadecimal: tinyobjloader
// reads neither "0x..." nor "nan"/"inf") that fits a float. Underflow to zero is fine.
bool finiteNumber(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const char* last = token.data() + token.size();
  const auto [end, error] = std::from_chars(token.data(), last, value, std::chars_format::general);
  if (end != last) return false;
  if (error == std::errc::result_out_of_range) {  // overflow (reject) or underflow (accept)
    value = std::strtod(std::string(token).c_str(), nullptr);
    return std::abs(value) < 1.0;
  }
  return error == std::errc() && std::isfinite(value) &&
         std::abs(value) <= double(std::numeric_limits<float>::max());
}

}  // namespace

void checkObjNumbers(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (size_t lineNumber = 1; std::getline(in, line); ++lineNumber) {
    size_t pos = 0;
    const std::string_view text(line);
    const char* name = attributeName(nextToken(text, pos));
    if (!name) continue;
    for (std::string_view token = nextToken(text, pos); !token.empty();
         token = nextToken(text, pos)) {
      if (!finiteNumber(token)) {
        throw InputError(path + ":" + std::to_string(lineNumber) + ": non-finite or malformed " +
                         name + " '" + std::string(token) + "'");
      }
    }
  }
}

}  // namespace tessera::geometry_detail
