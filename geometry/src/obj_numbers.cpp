// Checks the numbers of an OBJ file's vertex data before tinyobjloader reads it: its parser
// turns what it cannot read ("nan", "inf", "1.0.0", "x") into 0 without a word, which would put
// a vertex silently at the origin. Here every coordinate of a `v`, `vn`, `vt` or `vp` line must
// be a finite decimal number, or the file is refused at that line. The same pass notes what the
// loader needs later: the `mtllib` lines and the faces of 256 corners or more.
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

// The file names of an `mtllib` line as tinyobjloader reads them: split at spaces (a backslash
// escapes the next character), empty names skipped except the last.
std::vector<std::string> materialLibraryNames(std::string_view rest) {
  std::vector<std::string> names;
  std::string name;
  bool escaped = false;
  for (const char c : rest) {
    if (!escaped && c == '\\') {
      escaped = true;
      continue;
    }
    if (!escaped && c == ' ') {
      if (!name.empty()) names.push_back(name);
      name.clear();
    } else {
      name += c;
    }
    escaped = false;
  }
  names.push_back(name);
  return names;
}

// Checks the numbers of one `v`, `vn`, `vt` or `vp` line (after its keyword, at `pos`).
void checkNumbers(const std::string& path, size_t lineNumber, std::string_view text, size_t pos,
                  const char* name) {
  for (std::string_view token = nextToken(text, pos); !token.empty();
       token = nextToken(text, pos)) {
    if (!finiteNumber(token)) {
      throw InputError(path + ":" + std::to_string(lineNumber) + ": non-finite or malformed " +
                       name + " '" + excerptForMessage(token) + "'");
    }
  }
}

}  // namespace

ObjLineFacts scanObjLines(const std::string& path) {
  ObjLineFacts facts;
  size_t faces = 0;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (size_t lineNumber = 1; std::getline(in, line); ++lineNumber) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    size_t pos = 0;
    const std::string_view text(line);
    const std::string_view keyword = nextToken(text, pos);
    if (const char* name = attributeName(keyword)) {
      checkNumbers(path, lineNumber, text, pos, name);
    } else if (keyword == "mtllib" && pos < text.size() && isSpace(text[pos])) {
      // tinyobjloader takes the rest of the line after one separator, comments included.
      facts.materialLibraries.push_back({lineNumber, materialLibraryNames(text.substr(pos + 1))});
    } else if (keyword == "f" && pos < text.size() && isSpace(text[pos])) {
      size_t corners = 0;
      while (!nextToken(text, pos).empty()) ++corners;
      if (corners >= 256) facts.largeFaces.push_back({faces, corners, lineNumber});
      faces += corners >= 3;  // tinyobjloader drops faces of fewer corners
    }
  }
  return facts;
}

}  // namespace tessera::geometry_detail
