// Writing and reading partial-render EXRs (io/partial_exr.h).
#include "tessera/renderer/io/partial_exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>

#include <algorithm>
#include <charconv>
#include <cstring>

#include "exr_output_stream.h"
#include "output_file.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/render/aov.h"

namespace tessera {

namespace {

static_assert(sizeof(FixedSum) == 4 * sizeof(uint32_t), "a sum is four UINT words");
static_assert(std::endian::native == std::endian::little, "words least significant first");

// The EXR names of the sum channels, in PixelSums order.
std::vector<std::string> sumChannelNames() {
  std::vector<std::string> names{"R", "G", "B"};
  for (const AovInfo& a : kAovs)
    for (int c = 0; c < a.floats; ++c) names.push_back(exrChannel(a, c));
  return names;
}

std::string wordChannel(const std::string& name, int word) {
  return "partial." + name + ".w" + std::to_string(word);
}

constexpr const char* kCountChannel = "partial.count";

std::string rangeText(const SampleRange& r) {
  return std::to_string(r.first) + ":" + std::to_string(r.end);
}

Imath::Box2i exrBox(const PixelRect& r) {
  return Imath::Box2i(Imath::V2i(r.x0, r.y0), Imath::V2i(r.x1 - 1, r.y1 - 1));
}

void addAttributes(Imf::Header& h, const PartialInfo& info) {
  h.insert("tessera:partial", Imf::IntAttribute(kPartialFormat));
  h.insert("tessera:version", Imf::StringAttribute(info.version));
  h.insert("tessera:scene_hash", Imf::StringAttribute(info.sceneHash));
  h.insert("tessera:settings", Imf::StringAttribute(info.settings));
  h.insert("tessera:spp", Imf::IntAttribute(info.spp));
  h.insert("tessera:seed", Imf::StringAttribute(std::to_string(info.seed)));
  h.insert("tessera:sample_range", Imf::StringAttribute(rangeText(info.held)));
  h.insert("tessera:sample_range_requested", Imf::StringAttribute(rangeText(info.requested)));
  h.insert("tessera:region", Imf::StringAttribute(rectText(info.region)));
  h.insert("tessera:aovs", Imf::StringVectorAttribute(info.aovs));
  h.insert("tessera:half", Imf::IntAttribute(info.half ? 1 : 0));
  h.insert("tessera:args", Imf::StringVectorAttribute(info.args));
  h.insert("tessera:cwd", Imf::StringAttribute(info.cwd));
}

// The UINT slices of every sum word and the count, into `sums` / `count` of `window`'s pixels.
Imf::FrameBuffer sumSlices(const Imath::Box2i& window, int width, PixelSums* sums,
                           uint32_t* count) {
  Imf::FrameBuffer fb;
  const std::vector<std::string> names = sumChannelNames();
  const std::size_t xStride = sizeof(PixelSums);
  for (std::size_t c = 0; c < names.size(); ++c) {
    for (int w = 0; w < 4; ++w) {
      char* base = reinterpret_cast<char*>(sums[0].sums.data() + c) + w * sizeof(uint32_t);
      fb.insert(wordChannel(names[c], w),
                Imf::Slice::Make(Imf::UINT, base, window, xStride, xStride * width));
    }
  }
  fb.insert(kCountChannel,
            Imf::Slice::Make(Imf::UINT, count, window, sizeof(uint32_t), sizeof(uint32_t) * width));
  return fb;
}

[[noreturn]] void notPartial(const std::string& path, const std::string& why) {
  throw InputError(excerptForMessage(path) + ": not a Tessera partial render (" + why + ")");
}

template <class A>
const A& attribute(const Imf::Header& h, const char* name, const std::string& path) {
  const A* a = h.findTypedAttribute<A>(name);
  if (!a) notPartial(path, std::string("no ") + name + " attribute");
  return *a;
}

SampleRange parseRange(const std::string& text, const std::string& path) {
  SampleRange r;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, r.first);
  if (ec != std::errc() || p == end || *p != ':') notPartial(path, "bad sample range");
  auto [q, ec2] = std::from_chars(p + 1, end, r.end);
  if (ec2 != std::errc() || q != end) notPartial(path, "bad sample range");
  return r;
}

PartialInfo infoOf(const Imf::Header& h, const std::string& path) {
  if (attribute<Imf::IntAttribute>(h, "tessera:partial", path).value() != kPartialFormat)
    notPartial(path, "another version of the partial format");
  PartialInfo info;
  info.version = attribute<Imf::StringAttribute>(h, "tessera:version", path).value();
  info.sceneHash = attribute<Imf::StringAttribute>(h, "tessera:scene_hash", path).value();
  info.settings = attribute<Imf::StringAttribute>(h, "tessera:settings", path).value();
  info.spp = attribute<Imf::IntAttribute>(h, "tessera:spp", path).value();
  const std::string seed = attribute<Imf::StringAttribute>(h, "tessera:seed", path).value();
  std::from_chars(seed.data(), seed.data() + seed.size(), info.seed);
  info.held =
      parseRange(attribute<Imf::StringAttribute>(h, "tessera:sample_range", path).value(), path);
  info.requested = parseRange(
      attribute<Imf::StringAttribute>(h, "tessera:sample_range_requested", path).value(), path);
  info.aovs = attribute<Imf::StringVectorAttribute>(h, "tessera:aovs", path).value();
  info.half = attribute<Imf::IntAttribute>(h, "tessera:half", path).value() != 0;
  info.args = attribute<Imf::StringVectorAttribute>(h, "tessera:args", path).value();
  info.cwd = attribute<Imf::StringAttribute>(h, "tessera:cwd", path).value();
  const Imath::Box2i d = h.dataWindow(), f = h.displayWindow();
  info.region = {d.min.x, d.min.y, d.max.x + 1, d.max.y + 1};
  info.frameWidth = f.max.x + 1;
  info.frameHeight = f.max.y + 1;
  if (f.min.x != 0 || f.min.y != 0 ||
      !PixelRect::frame(info.frameWidth, info.frameHeight).contains(info.region))
    notPartial(path, "bad display or data window");
  if (info.spp <= 0 || info.held.first < 0 || info.held.end < info.held.first ||
      info.requested.first != info.held.first || info.requested.end > info.spp ||
      info.held.end > info.requested.end)
    notPartial(path, "inconsistent sample ranges");
  return info;
}

}  // namespace

void writePartialExr(const std::string& path, const FilmSums& sums, const PartialInfo& info) {
  const PixelRect& r = info.region;
  if (sums.pixels.size() != r.pixelCount())
    throw InputError(excerptForMessage(path) + ": the sums do not fit the region");
  const Imath::Box2i window = exrBox(r);
  Imf::Header header(exrBox(PixelRect::frame(info.frameWidth, info.frameHeight)), window);
  header.compression() = Imf::ZIP_COMPRESSION;
  addAttributes(header, info);
  for (const std::string& name : sumChannelNames())
    for (int w = 0; w < 4; ++w) header.channels().insert(wordChannel(name, w), Imf::UINT);
  header.channels().insert(kCountChannel, Imf::UINT);
  std::vector<uint32_t> count(sums.pixels.size(), static_cast<uint32_t>(sums.held.count()));
  if (!sums.ends.empty()) {
    if (sums.ends.size() != count.size())
      throw InputError(excerptForMessage(path) + ": the sample ends do not fit the region");
    for (std::size_t i = 0; i < count.size(); ++i)
      count[i] = static_cast<uint32_t>(sums.ends[i] - sums.held.first);
  }
  // The slices only read through these pointers (OpenEXR's Slice takes them as char*).
  PixelSums* pixels = const_cast<PixelSums*>(sums.pixels.data());
  const Imf::FrameBuffer fb = sumSlices(window, r.width(), pixels, count.data());
  writeAtomically(path, [&](const std::string& temp) {
    OutputFile out(temp, path);
    try {
      ExrOutputStream stream(out, temp);
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(fb);
      file.writePixels(r.height());
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(excerptForMessage(path) + ": cannot write EXR: " + e.what());
    }
    out.close();
  });
}

PartialInfo readPartialInfo(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    return infoOf(file.header(), path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(excerptForMessage(path) + ": cannot read EXR: " + e.what());
  }
}

std::vector<uint32_t> readPartialCounts(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const PartialInfo info = infoOf(file.header(), path);
    if (!file.header().channels().findChannel(kCountChannel))
      notPartial(path, std::string("no channel ") + kCountChannel);
    std::vector<uint32_t> count(info.region.pixelCount());
    Imf::FrameBuffer fb;
    const std::size_t stride = sizeof(uint32_t);
    fb.insert(kCountChannel, Imf::Slice::Make(Imf::UINT, count.data(), file.header().dataWindow(),
                                              stride, stride * info.region.width()));
    file.setFrameBuffer(fb);
    file.readPixels(file.header().dataWindow().min.y, file.header().dataWindow().max.y);
    return count;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(excerptForMessage(path) + ": cannot read EXR: " + e.what());
  }
}

PartialInfo readPartialExr(const std::string& path, FilmSums& sums) {
  try {
    Imf::InputFile file(path.c_str());
    PartialInfo info = infoOf(file.header(), path);
    for (const std::string& name : sumChannelNames())
      for (int w = 0; w < 4; ++w)
        if (!file.header().channels().findChannel(wordChannel(name, w)))
          notPartial(path, "no channel " + wordChannel(name, w));
    if (!file.header().channels().findChannel(kCountChannel))
      notPartial(path, std::string("no channel ") + kCountChannel);
    sums.pixels.assign(info.region.pixelCount(), PixelSums{});
    std::vector<uint32_t> count(sums.pixels.size());
    file.setFrameBuffer(sumSlices(file.header().dataWindow(), info.region.width(),
                                  sums.pixels.data(), count.data()));
    file.readPixels(file.header().dataWindow().min.y, file.header().dataWindow().max.y);
    sums.held = info.held;
    sums.ends.clear();
    const auto held = static_cast<uint32_t>(info.held.count());
    const auto most = static_cast<uint32_t>(info.requested.count());
    if (std::any_of(count.begin(), count.end(), [&](uint32_t c) { return c < held || c > most; }))
      notPartial(path, "sample counts outside the ranges");
    if (std::any_of(count.begin(), count.end(), [&](uint32_t c) { return c != held; })) {
      sums.ends.resize(count.size());
      for (std::size_t i = 0; i < count.size(); ++i)
        sums.ends[i] = info.held.first + static_cast<int>(count[i]);
    }
    return info;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(excerptForMessage(path) + ": cannot read EXR: " + e.what());
  }
}

}  // namespace tessera
