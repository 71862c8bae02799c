// Texture-set recognition (texture_set.h): file names split into tokens and matched against the
// phrases of kTextureMapKinds; a folder's candidates ranked per kind.
#include "tessera/renderer/scene/texture_set.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tessera/core/error.h"

namespace tessera {

namespace {

struct Token {
  std::string text;        // lower case
  std::size_t begin, end;  // in the stem
};

bool isSeparator(char c) {
  return c == '_' || c == '-' || c == '.' || c == ' ';
}
bool isUpper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool isLower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Splits at separators and camelCase boundaries: "aB" -> a|B, "ABc" -> A|Bc ("GLNormal" ->
// GL|Normal). Digits stay with what precedes them ("2K", "Normal2").
std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> tokens;
  std::size_t start = 0;
  const auto flush = [&](std::size_t end) {
    if (end > start) tokens.push_back({lower(s.substr(start, end - start)), start, end});
    start = end;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (isSeparator(s[i]) || !std::isprint(static_cast<unsigned char>(s[i]))) {
      flush(i);
      start = i + 1;
      continue;
    }
    if (i > start && isLower(s[i - 1]) && isUpper(s[i])) flush(i);
    if (i > start + 1 && isUpper(s[i - 1]) && isUpper(s[i - 2]) && isLower(s[i])) flush(i - 1);
  }
  flush(s.size());
  // camelCase splits "OpenGL" and "DirectX"; join them back.
  std::vector<Token> joined;
  for (const Token& t : tokens) {
    if (!joined.empty() && ((joined.back().text == "open" && t.text == "gl") ||
                            (joined.back().text == "direct" && t.text == "x"))) {
      joined.back().text += t.text;
      joined.back().end = t.end;
    } else {
      joined.push_back(t);
    }
  }
  return joined;
}

std::vector<std::vector<std::string>> phrasesOf(std::string_view list) {
  std::vector<std::vector<std::string>> out;
  std::stringstream alternatives{std::string(list)};
  for (std::string phrase; std::getline(alternatives, phrase, '|');) {
    std::stringstream words(phrase);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    out.push_back(tokens);
  }
  return out;
}

// "2k" -> 2048, "2048" -> 2048; 0 if the token is not a resolution.
int resolutionOf(const std::string& t) {
  if (t.size() >= 2 && t.size() <= 3 && t.back() == 'k' &&
      std::all_of(t.begin(), t.end() - 1, [](char c) { return std::isdigit(c) != 0; })) {
    const int k = std::stoi(t.substr(0, t.size() - 1));
    return k >= 1 && k <= 16 ? k * 1024 : 0;
  }
  if (t.size() >= 3 && t.size() <= 5 &&
      std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(c) != 0; })) {
    const int n = std::stoi(t);
    return n >= 256 && n <= 16384 ? n : 0;
  }
  return 0;
}

NormalConvention conventionOf(const std::string& t) {
  if (t == "gl" || t == "opengl" || t == "ogl" || t == "normalgl") return NormalConvention::OpenGl;
  if (t == "dx" || t == "directx" || t == "normaldx") return NormalConvention::DirectX;
  return NormalConvention::Unnamed;
}

// Lower is preferred: EXR, TIFF, PNG, other lossless, lossy.
int formatRank(const std::string& ext) {
  if (ext == "exr") return 0;
  if (ext == "tif" || ext == "tiff" || ext == "tx") return 1;
  if (ext == "png") return 2;
  if (ext == "jpg" || ext == "jpeg" || ext == "webp" || ext == "avif" || ext == "heic" ||
      ext == "jp2")
    return 4;
  return 3;
}

std::string extensionOf(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string_view::npos ? "" : lower(name.substr(dot + 1));
}

std::string trimSeparators(std::string s) {
  while (!s.empty() && isSeparator(s.back())) s.pop_back();
  return s;
}

// The kind one of whose phrases is tokens[begin, end), or -1.
int kindSpelled(const std::vector<Token>& tokens, std::size_t begin, std::size_t end) {
  static const auto kPhrases = [] {
    std::array<std::vector<std::vector<std::string>>, kTextureMapKindCount> p;
    for (const auto& info : kTextureMapKinds)
      p[static_cast<int>(info.kind)] = phrasesOf(info.phrases);
    return p;
  }();
  for (int k = 0; k < kTextureMapKindCount; ++k) {
    for (const auto& phrase : kPhrases[k]) {
      if (phrase.size() != end - begin) continue;
      bool same = true;
      for (std::size_t i = 0; i < phrase.size() && same; ++i)
        same = tokens[begin + i].text == phrase[i];
      if (same) return k;
    }
  }
  return -1;
}

// The reading of a name whose map phrase is tokens[begin, end): the prefix before it, the
// normal convention after it, a resolution anywhere else.
TextureFileName nameWith(std::string_view stem, const std::vector<Token>& tokens,
                         TextureMapKind kind, std::size_t begin, std::size_t end) {
  TextureFileName id;
  id.kind = kind;
  id.prefix = trimSeparators(std::string(stem.substr(0, tokens[begin].begin)));
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const NormalConvention c = conventionOf(tokens[i].text);
    if (kind == TextureMapKind::Normal && i >= begin && c != NormalConvention::Unnamed)
      id.convention = c;
    if ((i < begin || i >= end) && resolutionOf(tokens[i].text) > 0)
      id.resolution = resolutionOf(tokens[i].text);
  }
  return id;
}

}  // namespace

const char* normalConventionName(NormalConvention c) {
  return c == NormalConvention::OpenGl ? "opengl" : c == NormalConvention::DirectX ? "directx" : "";
}

const TextureMapKindInfo& textureMapKindInfo(TextureMapKind kind) {
  return kTextureMapKinds[static_cast<std::size_t>(kind)];
}

bool isTextureSetImageExtension(std::string_view extension) {
  if (!extension.empty() && extension.front() == '.') extension.remove_prefix(1);
  static const char* const kExtensions[] = {
      "exr", "hdr", "png", "jpg", "jpeg", "tif", "tiff", "tga", "tx",  "bmp", "webp", "psd",
      "dpx", "jp2", "ppm", "pgm", "pnm",  "gif", "sgi",  "rgb", "iff", "dds", "avif", "heic"};
  const std::string e = lower(extension);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                     [&](const char* x) { return e == x; });
}

std::optional<TextureFileName> classifyTextureFileName(std::string_view fileName) {
  const std::size_t dot = fileName.rfind('.');
  if (dot == std::string_view::npos || !isTextureSetImageExtension(fileName.substr(dot)))
    return std::nullopt;
  const std::string_view stem = fileName.substr(0, dot);
  const std::vector<Token> tokens = tokenize(stem);
  // The rightmost phrase end, the longest phrase ending there.
  for (std::size_t end = tokens.size(); end > 0; --end) {
    for (std::size_t length = std::min<std::size_t>(end, 3); length > 0; --length) {
      const int kind = kindSpelled(tokens, end - length, end);
      if (kind >= 0)
        return nameWith(stem, tokens, static_cast<TextureMapKind>(kind), end - length, end);
    }
  }
  return std::nullopt;
}

namespace {

namespace fs = std::filesystem;

// The folder and the lower-case name prefix `path` stands for.
void folderAndPrefix(const std::string& path, fs::path& folder, std::string& prefix) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    folder = path;
    return;
  }
  const fs::path p(path);
  folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  prefix = lower(p.filename().string());
  if (!fs::is_directory(folder, ec) || prefix.empty())
    throw InputError("texture set '" + excerptForMessage(path) +
                     "': no such folder (nor a folder and a file-name prefix)");
}

// Preference within one kind (texture_set.h); true when a is preferred to b.
bool preferred(const TextureSetFile& a, const TextureSetFile& b, NormalConvention wanted) {
  if (a.id.kind == TextureMapKind::Normal) {
    const auto rank = [&](NormalConvention c) {
      return c == wanted ? 0 : c == NormalConvention::Unnamed ? 1 : 2;
    };
    if (rank(a.id.convention) != rank(b.id.convention))
      return rank(a.id.convention) < rank(b.id.convention);
  }
  const int fa = formatRank(extensionOf(a.name)), fb = formatRank(extensionOf(b.name));
  if (fa != fb) return fa < fb;
  if (a.id.resolution != b.id.resolution) return a.id.resolution > b.id.resolution;
  return a.name < b.name;
}

// Marks the chosen file of each kind, warns about competitors, notes how each is used.
void choose(TextureSet& set, NormalConvention wanted) {
  std::stable_sort(set.files.begin(), set.files.end(), [&](const auto& a, const auto& b) {
    if (a.id.kind != b.id.kind) return a.id.kind < b.id.kind;
    return preferred(a, b, wanted);
  });
  set.chosen.fill(-1);
  for (std::size_t i = 0; i < set.files.size(); ++i) {
    TextureSetFile& f = set.files[i];
    int& chosen = set.chosen[static_cast<int>(f.id.kind)];
    if (chosen < 0) {
      chosen = static_cast<int>(i);
      continue;
    }
    const TextureSetFile& best = set.files[chosen];
    const bool otherConvention = f.id.kind == TextureMapKind::Normal &&
                                 f.id.convention != best.id.convention &&
                                 f.id.convention != NormalConvention::Unnamed &&
                                 best.id.convention != NormalConvention::Unnamed;
    if (otherConvention) {
      f.note = std::string("unused: the ") + normalConventionName(best.id.convention) +
               " variant is taken";
      continue;
    }
    f.note = "unused: " + best.name + " is preferred";
    set.warnings.push_back("texture set '" + excerptForMessage(set.path) + "': several " +
                           std::string(textureMapKindInfo(f.id.kind).name) + " maps: " + best.name +
                           " is used, " + f.name + " is not");
  }
}

void noteUses(TextureSet& set) {
  const auto has = [&](TextureMapKind k) { return set.chosen[static_cast<int>(k)] >= 0; };
  for (int k = 0; k < kTextureMapKindCount; ++k) {
    if (set.chosen[k] < 0) continue;
    TextureSetFile& f = set.files[set.chosen[k]];
    f.used = true;
    const auto kind = static_cast<TextureMapKind>(k);
    if (kind == TextureMapKind::Gloss && has(TextureMapKind::Roughness)) {
      f.used = false;
      f.note = "unused: the roughness map is taken";
    } else if (kind == TextureMapKind::Gloss) {
      f.note = "inverted: roughness = 1 - gloss";
    } else if (kind == TextureMapKind::Normal) {
      f.note = f.id.convention == NormalConvention::Unnamed
                   ? "convention not in the name: opengl unless the material says"
                   : std::string(normalConventionName(f.id.convention)) + " (from the name)";
    } else if (kind == TextureMapKind::Height) {
      f.used = !has(TextureMapKind::Normal);
      f.note = f.used ? "bump_map unless \"height\" says otherwise"
                      : "unused unless \"height\": \"bump\" or \"parallax\" (the normal map "
                        "is taken)";
    } else if (kind == TextureMapKind::Orm) {
      std::string parts;
      const auto part = [&](TextureMapKind own, const char* what) {
        if (!has(own) && !(own == TextureMapKind::Roughness && has(TextureMapKind::Gloss)))
          parts += std::string(parts.empty() ? "" : ", ") + what;
      };
      part(TextureMapKind::Occlusion, "occlusion R");
      part(TextureMapKind::Roughness, "roughness G");
      part(TextureMapKind::Metallic, "metallic B");
      f.used = !parts.empty();
      f.note = parts.empty() ? "unused: every channel has its own map" : parts;
    }
  }
}

// The most frequent prefix of the recognised files; a warning if they name several sets.
void commonName(TextureSet& set) {
  std::map<std::string, int> counts;
  for (const auto& f : set.files) ++counts[f.id.prefix];
  int best = 0;
  for (const auto& [name, n] : counts) {
    if (n > best) {
      best = n;
      set.prefix = name;
    }
  }
  if (counts.size() < 2) return;
  std::string names;
  for (const auto& [name, n] : counts) names += (names.empty() ? "'" : ", '") + name + "'";
  set.warnings.push_back("texture set '" + excerptForMessage(set.path) +
                         "': files of several sets (" + names +
                         "); a prefix (folder/name) selects one");
}

}  // namespace

const TextureSetFile* TextureSet::map(TextureMapKind kind) const {
  const int i = chosen[static_cast<int>(kind)];
  return i < 0 ? nullptr : &files[i];
}

std::string TextureSet::colorSpace(const TextureSetFile& f) const {
  const std::string ext = extensionOf(f.name);
  const bool floatFormat = ext == "exr" || ext == "hdr";
  return textureMapKindInfo(f.id.kind).srgb && !floatFormat ? "srgb" : "linear";
}

TextureSet scanTextureSet(const std::string& path, NormalConvention convention) {
  TextureSet set;
  set.path = path;
  fs::path folder;
  std::string prefix;
  folderAndPrefix(path, folder, prefix);
  std::error_code ec;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) entries.push_back(it->path());
  }
  if (ec)
    throw InputError("texture set '" + excerptForMessage(path) + "': cannot list the folder (" +
                     ec.message() + ")");
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    const std::string name = p.filename().string();
    if (name.empty() || name[0] == '.' || lower(name).rfind(prefix, 0) != 0) continue;
    if (auto id = classifyTextureFileName(name))
      set.files.push_back({p.string(), name, *id, false, ""});
    else
      set.unrecognised.push_back(name);
  }
  if (set.files.empty() && set.unrecognised.empty() && !prefix.empty())
    throw InputError("texture set '" + excerptForMessage(path) + "': no such folder, nor files '" +
                     excerptForMessage(prefix) + "*' in '" + excerptForMessage(folder.string()) +
                     "'");
  if (set.files.empty())
    throw InputError("texture set '" + excerptForMessage(path) +
                     "': no texture map recognised by its file name (" +
                     std::to_string(set.unrecognised.size()) +
                     " other files; `tessera texture-set` lists them)");
  choose(set, convention);
  noteUses(set);
  commonName(set);
  return set;
}

std::string textureSetTable(const TextureSet& set) {
  std::size_t width = 4;
  for (const auto& f : set.files) width = std::max(width, f.name.size());
  for (const auto& n : set.unrecognised) width = std::max(width, n.size());
  std::ostringstream out;
  out << "texture set '" << set.path << "' (name '" << set.prefix << "')\n";
  const auto row = [&](const std::string& a, const std::string& b, const std::string& c,
                       const std::string& d) {
    out << a << std::string(12 - std::min<std::size_t>(a.size(), 11), ' ') << b
        << std::string(width + 2 - b.size(), ' ') << c << std::string(8 - c.size(), ' ') << d
        << "\n";
  };
  row("map", "file", "space", "notes");
  for (const auto& f : set.files) {
    const std::string fills(textureMapKindInfo(f.id.kind).fills);
    row(std::string(textureMapKindInfo(f.id.kind).name), f.name, set.colorSpace(f),
        !f.used ? f.note
        : f.id.kind == TextureMapKind::Orm || f.id.kind == TextureMapKind::Height
            ? "-> " + f.note
            : "-> " + fills + (f.note.empty() ? "" : "; " + f.note));
  }
  for (const auto& n : set.unrecognised) row("-", n, "", "unrecognised");
  return out.str();
}

std::string textureSetJson(const TextureSet& set) {
  nlohmann::json j;
  j["path"] = set.path;
  j["name"] = set.prefix;
  j["maps"] = nlohmann::json::array();
  for (const auto& f : set.files) {
    nlohmann::json m{{"map", textureMapKindInfo(f.id.kind).name},
                     {"file", f.name},
                     {"color_space", set.colorSpace(f)},
                     {"used", f.used},
                     {"fills", f.used ? std::string(textureMapKindInfo(f.id.kind).fills) : ""},
                     {"notes", f.note}};
    if (f.id.kind == TextureMapKind::Normal)
      m["convention"] = normalConventionName(f.id.convention);
    j["maps"].push_back(m);
  }
  j["unrecognised"] = set.unrecognised;
  j["warnings"] = set.warnings;
  return j.dump(2) + "\n";
}

}  // namespace tessera
