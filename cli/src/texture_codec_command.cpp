// `tessera texture encode` / `decode` (texture_codec_command.h): argument handling over the
// texturing library's map codecs, and the report of one encoding: bytes on disk and in memory
// (the textures a render loads) against the source maps, and the decoded maps' errors.
#include "tessera/cli/texture_codec_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "tessera/cli/cli_args.h"
#include "tessera/core/error.h"
#include "tessera/texturing/map_codec.h"
#include "tessera/texturing/map_quality.h"

namespace tessera {

namespace {

constexpr const char* kEncodeUsage =
    "usage: tessera texture encode --codec NAME [options] IN... -o OUT.png [--report] [--json]\n"
    "  --codec NAME        %s\n"
    "  --bits 8|16         bits of each stored channel (default 8; pack44: 8)\n"
    "  --matrix bt601|bt709, --range full|limited   ycbcr420 (default bt709, full)\n"
    "  --luma-levels N, --chroma-levels N           ycbcr420 quantisation levels (default: all)\n"
    "  --report            print sizes and errors of the decoded maps against the inputs\n"
    "  --json              the report as one JSON object\n"
    "inputs: normal-xy an RGB normal map; ycbcr420 an RGB colour map; pack44 two scalar maps\n"
    "(high nibble, low nibble); orm occlusion, roughness, metal (each map's first channel)\n";

constexpr const char* kDecodeUsage =
    "usage: tessera texture decode [--codec NAME] IN.png -o OUT.png [-o OUT2.png ...]\n"
    "  one -o per decoded map: normal-xy (RGB normal map), ycbcr420 (RGB) one, pack44 two,\n"
    "  orm three; the codec and its parameters come from the file's TesseraCodec text\n";

[[noreturn]] void fail(const std::string& message) {
  throw InputError(message);
}

struct CodecArgs {
  std::optional<tex::MapCodec> codec;
  tex::MapCodecParams params;
  std::vector<std::string> inputs, outputs;
  bool report = false, json = false, help = false;
};

int intValue(const std::string& option, const std::string& value, int lo, int hi) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || v < lo || v > hi)
    fail(option + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
         ", got '" + excerptForMessage(value) + "'");
  return v;
}

CodecArgs parseArgs(const std::vector<std::string>& args, bool encode) {
  CodecArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) fail(arg + ": missing value");
      return args[++i];
    };
    if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (arg == "--codec") {
      const std::string& name = value();
      a.codec = tex::parseMapCodec(name);
      if (!a.codec)
        fail("--codec: unknown codec '" + excerptForMessage(name) +
             "' (codecs: " + tex::mapCodecNames() + ")");
    } else if (arg == "-o" || arg == "--output") {
      a.outputs.push_back(value());
    } else if (encode && arg == "--bits") {
      a.params.bits = intValue(arg, value(), 8, 16);
      if (a.params.bits != 8 && a.params.bits != 16) fail("--bits: expected 8 or 16");
    } else if (encode && arg == "--matrix") {
      const std::string& m = value();
      if (m != "bt601" && m != "bt709")
        fail("--matrix: expected bt601 or bt709, got '" + excerptForMessage(m) + "'");
      a.params.matrix = m == "bt601" ? tex::YCbCrMatrix::Bt601 : tex::YCbCrMatrix::Bt709;
    } else if (encode && arg == "--range") {
      const std::string& r = value();
      if (r != "full" && r != "limited")
        fail("--range: expected full or limited, got '" + excerptForMessage(r) + "'");
      a.params.range = r == "full" ? tex::YCbCrRange::Full : tex::YCbCrRange::Limited;
    } else if (encode && arg == "--luma-levels") {
      a.params.lumaLevels = intValue(arg, value(), 2, 65536);
    } else if (encode && arg == "--chroma-levels") {
      a.params.chromaLevels = intValue(arg, value(), 2, 65536);
    } else if (encode && arg == "--report") {
      a.report = true;
    } else if (encode && arg == "--json") {
      a.json = a.report = true;
    } else if (arg.size() > 1 && arg[0] == '-') {
      fail("unknown option '" + excerptForMessage(arg) + "'");
    } else {
      a.inputs.push_back(arg);
    }
  }
  return a;
}

void checkOutputs(const std::vector<std::string>& outputs, std::size_t expected,
                  const std::string& what) {
  if (outputs.size() != expected)
    fail("-o: " + what + " writes " + std::to_string(expected) + " file" +
         (expected > 1 ? "s" : "") + ", got " + std::to_string(outputs.size()) + " -o");
  for (const std::string& out : outputs) {
    if (extensionOf(out) != ".png")
      fail("-o " + excerptForMessage(out) + ": maps are written as PNG (8 or 16 bit): use .png");
  }
}

std::uintmax_t fileBytes(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t n = std::filesystem::file_size(path, ec);
  return ec ? 0 : n;
}

// Bytes on disk and in memory of the inputs and of the encoded file, and the errors of its
// decoded maps (read back from the file, as a render would) against the inputs.
nlohmann::json report(const CodecArgs& a, const std::vector<tex::MapImage>& sources) {
  const tex::MapCodec codec = *a.codec;
  const std::string& out = a.outputs[0];
  const tex::EncodedMap e = tex::readEncodedMap(out, codec);
  const tex::MapQuality q = tex::compareDecodedMaps(codec, sources, tex::decodeMaps(e));
  std::uintmax_t srcDisk = 0, srcMemory = 0, memory = 0;
  tex::TextureDesc linear;
  for (const std::string& in : a.inputs) {
    srcDisk += fileBytes(in);
    srcMemory += tex::loadTexture(in, linear)->texelBytes();
  }
  const tex::MapCodecInfo& info = tex::mapCodecInfo(codec);
  // The textures a scene loads: pack44 one per nibble, orm the RGB texture, others one.
  const int textures = codec == tex::MapCodec::Pack44 ? 2 : 1;
  for (int m = 0; m < textures; ++m)
    memory += tex::loadEncodedTexture(out, {codec, textures > 1 ? m : -1}, linear)->texelBytes();
  const std::uintmax_t disk = fileBytes(out);
  nlohmann::json j = {{"codec", info.name},
                      {"inputs", a.inputs},
                      {"output", out},
                      {"width", e.width},
                      {"height", e.height},
                      {"parameters", tex::codecDescription(e)},
                      {"source_bytes_on_disk", srcDisk},
                      {"bytes_on_disk", disk},
                      {"disk_ratio", srcDisk ? static_cast<double>(disk) / srcDisk : 0.0},
                      {"source_bytes_in_memory", srcMemory},
                      {"bytes_in_memory", memory},
                      {"memory_ratio", srcMemory ? static_cast<double>(memory) / srcMemory : 0.0},
                      {"rmse", q.rmse},
                      {"max_error", q.maxError}};
  j["psnr_db"] = std::isfinite(q.psnrDb) ? nlohmann::json(q.psnrDb) : nlohmann::json();
  j["exact"] = q.maxError == 0.0;
  if (q.meanAngleDeg) {
    j["mean_angular_error_deg"] = *q.meanAngleDeg;
    j["max_angular_error_deg"] = *q.maxAngleDeg;
  }
  if (q.meanDeltaE) {
    j["mean_delta_e76"] = *q.meanDeltaE;
    j["max_delta_e76"] = *q.maxDeltaE;
  }
  return j;
}

void printReport(const nlohmann::json& j) {
  std::printf("%s -> %s (%s)\n", j["codec"].get<std::string>().c_str(),
              j["output"].get<std::string>().c_str(), j["parameters"].get<std::string>().c_str());
  std::printf("  on disk:   %ju bytes (inputs %ju, ratio %.3f)\n",
              j["bytes_on_disk"].get<std::uintmax_t>(),
              j["source_bytes_on_disk"].get<std::uintmax_t>(), j["disk_ratio"].get<double>());
  std::printf("  in memory: %ju bytes (inputs %ju, ratio %.3f)\n",
              j["bytes_in_memory"].get<std::uintmax_t>(),
              j["source_bytes_in_memory"].get<std::uintmax_t>(), j["memory_ratio"].get<double>());
  if (j["psnr_db"].is_null())
    std::printf("  exact (PSNR inf)\n");
  else
    std::printf("  PSNR %.2f dB, max error %.5f\n", j["psnr_db"].get<double>(),
                j["max_error"].get<double>());
  if (j.contains("mean_angular_error_deg"))
    std::printf("  angular error: mean %.4f, max %.4f degrees\n",
                j["mean_angular_error_deg"].get<double>(),
                j["max_angular_error_deg"].get<double>());
  if (j.contains("mean_delta_e76"))
    std::printf("  CIE76 delta E: mean %.3f, max %.3f\n", j["mean_delta_e76"].get<double>(),
                j["max_delta_e76"].get<double>());
}

}  // namespace

int runTextureEncodeCommand(const std::vector<std::string>& args) {
  const CodecArgs a = parseArgs(args, true);
  if (a.help) {
    std::printf(kEncodeUsage, tex::mapCodecNames().c_str());
    return 0;
  }
  if (!a.codec) fail("--codec: missing (codecs: " + tex::mapCodecNames() + ")");
  const tex::MapCodecInfo& info = tex::mapCodecInfo(*a.codec);
  if (static_cast<int>(a.inputs.size()) != info.sources)
    fail(std::string("--codec ") + info.name + " takes " + std::to_string(info.sources) +
         " input map" + (info.sources > 1 ? "s" : "") + ", got " + std::to_string(a.inputs.size()));
  checkOutputs(a.outputs, 1, info.name);
  try {
    std::vector<tex::MapImage> sources;
    for (const std::string& in : a.inputs) {
      sources.push_back(tex::readMapImage(in));
      const tex::MapImage& s = sources.back();
      if (s.width != sources[0].width || s.height != sources[0].height)
        fail(in + ": " + std::to_string(s.width) + " x " + std::to_string(s.height) + ", but " +
             a.inputs[0] + " is " + std::to_string(sources[0].width) + " x " +
             std::to_string(sources[0].height) + ": the maps must be one size");
    }
    if (*a.codec == tex::MapCodec::YCbCr420 && sources[0].channels > 3)
      std::fprintf(stderr, "tessera: warning: %s: ycbcr420 keeps R, G, B; its alpha is dropped\n",
                   a.inputs[0].c_str());
    tex::writeEncodedMap(a.outputs[0], tex::encodeMaps(*a.codec, a.params, sources));
    if (a.report) {
      const nlohmann::json j = report(a, sources);
      if (a.json)
        std::printf("%s\n", j.dump(2).c_str());
      else
        printReport(j);
    }
  } catch (const tex::TextureError& e) {
    fail(e.what());
  }
  return 0;
}

int runTextureDecodeCommand(const std::vector<std::string>& args) {
  const CodecArgs a = parseArgs(args, false);
  if (a.help) {
    std::printf("%s", kDecodeUsage);
    return 0;
  }
  if (a.inputs.size() != 1)
    fail("decode takes one encoded file, got " + std::to_string(a.inputs.size()));
  try {
    const tex::EncodedMap e = tex::readEncodedMap(a.inputs[0], a.codec);
    const tex::MapCodecInfo& info = tex::mapCodecInfo(e.codec);
    checkOutputs(a.outputs, static_cast<std::size_t>(info.decodedMaps), info.name);
    std::vector<tex::MapImage> maps;
    try {
      maps = tex::decodeMaps(e);
    } catch (const tex::TextureError& error) {
      fail(a.inputs[0] + ": " + error.what());
    }
    for (std::size_t i = 0; i < maps.size(); ++i)
      tex::writeMapImage(a.outputs[i], maps[i], e.params.bits);
  } catch (const tex::TextureError& e) {
    fail(e.what());
  }
  return 0;
}

}  // namespace tessera
