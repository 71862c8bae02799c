#include "tessera/geometry/load_util.h"

#include "tessera/core/error.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace tessera::geometry_detail {

void requireReadableFile(const std::string& path, const std::string& kind) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw InputError(path + ": " + kind + " file not found");
  }
  if (!fs::is_regular_file(status)) {
    throw InputError(path + ": " + kind + " path is not a regular file");
  }
  std::ifstream probe(path, std::ios::binary);
  if (!probe) {
    throw InputError(path + ": " + kind + " file cannot be opened for reading");
  }
}

std::string resolveAssetPath(const std::string& baseFile, const std::string& uri) {
  // Texture names exported on Windows often use backslashes.
  std::string cleaned = uri;
  std::replace(cleaned.begin(), cleaned.end(), '\\', '/');
  const fs::path asset(cleaned);
  if (asset.is_absolute()) {
    return asset.lexically_normal().string();
  }
  return (fs::path(baseFile).parent_path() / asset).lexically_normal().string();
}

std::string percentDecode(const std::string& uri) {
  // Hex digit value, or -1 for a non-hex character.
  auto hexValue = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  out.reserve(uri.size());
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      const int hi = hexValue(uri[i + 1]);
      const int lo = hexValue(uri[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out.push_back(static_cast<char>(hi * 16 + lo));
        i += 2;
        continue;
      }
    }
    out.push_back(uri[i]);
  }
  return out;
}

bool isDataUri(const std::string& uri) {
  return uri.rfind("data:", 0) == 0;
}

void reportWarnings(const std::string& path, const std::string& text,
                    std::vector<std::string>* sink) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    // Trim surrounding whitespace; skip blank lines.
    const auto first = line.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r\n");
    std::string message = path + ": " + line.substr(first, last - first + 1);
    if (sink) {
      sink->push_back(std::move(message));
    } else {
      std::cerr << "warning: " << message << '\n';
    }
  }
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace tessera::geometry_detail
