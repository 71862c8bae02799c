// Corrupt OpenEXR attribute sizes (found by fuzzing the image loader): an attribute of a header
// that claims more bytes than the file has is refused with a TextureError naming the file and the
// attribute, at once, instead of OpenEXR allocating what the attribute claims (a 349-byte file
// whose string attribute claimed 2 GB took 17-22 s and 2 GB per open). Valid files, also with
// many attributes, long attribute names and several parts, still load; files cut off anywhere
// are refused without a crash. So are values that OpenEXR would read past their claimed size (a
// fixed-size type claiming another size, a channel list or string vector not ending with it, a
// preview image whose pixels do not fill it).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "refusal_checks.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using Bytes = std::vector<unsigned char>;
using testing::expectRefused;
using testing::TempDir;

constexpr std::size_t kHeaderStart = 8;  // magic number, version and flags

Bytes readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const Bytes& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// A 2x2 float RGB image with metadata of many types, one attribute name longer than 31 bytes.
OIIO::ImageSpec specWithAttributes(const std::string& partName) {
  OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("Software", "tessera exr_header_test");
  spec.attribute("ImageDescription", std::string(3000, 'd'));
  spec.attribute("DateTime", "2026:12:16 12:00:00");
  spec.attribute("Exif:ImageHistory", "written by a test");
  spec.attribute("PixelAspectRatio", 1.0f);
  spec.attribute("tessera:count", 42);
  spec.attribute("tessera:an attribute name longer than thirty-one bytes", "long");
  const float matrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  spec.attribute("worldtocamera", OIIO::TypeMatrix, matrix);
  spec.attribute("compression", "zip");
  spec.attribute("oiio:subimagename", partName);
  return spec;
}

// An EXR file of `parts` images (more than one: a multi-part file) written by OpenImageIO.
Bytes exrWrittenByOiio(const TempDir& dir, int parts) {
  const std::string path = dir.file("written.exr");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out) << OIIO::geterror();
  std::vector<OIIO::ImageSpec> specs;
  for (int p = 0; p < parts; ++p) specs.push_back(specWithAttributes("part" + std::to_string(p)));
  const std::vector<float> pixels(2 * 2 * 3, 0.5f);
  EXPECT_TRUE(out->open(path, parts, specs.data())) << out->geterror();
  for (int p = 0; p < parts; ++p) {
    if (p > 0) {
      EXPECT_TRUE(out->open(path, specs[p], OIIO::ImageOutput::AppendSubimage));
    }
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
  }
  out->close();
  return readBytes(path);
}

void appendText(Bytes& bytes, const std::string& text) {
  bytes.insert(bytes.end(), text.begin(), text.end());
  bytes.push_back(0);
}

void appendInt32(Bytes& bytes, std::int32_t value) {
  const auto u = static_cast<std::uint32_t>(value);
  for (int shift = 0; shift < 32; shift += 8)
    bytes.push_back(static_cast<unsigned char>(u >> shift));
}

// One attribute: name, type name, size and the first bytes of the value it claims.
Bytes attribute(const std::string& name, const std::string& type, std::int32_t size,
                const std::string& value) {
  Bytes bytes;
  appendText(bytes, name);
  appendText(bytes, type);
  appendInt32(bytes, size);
  bytes.insert(bytes.end(), value.begin(), value.end());
  return bytes;
}

// `exr` with `inserted` put at the start of its (first) header.
Bytes withAttributeFirst(Bytes exr, const Bytes& inserted) {
  exr.insert(exr.begin() + kHeaderStart, inserted.begin(), inserted.end());
  return exr;
}

// Expects both the bytes and a file of them to be refused with `expected`.
void expectBytesAndFileRefused(const TempDir& dir, const Bytes& bad, const std::string& expected) {
  expectRefused(
      [&] { loadTextureFromMemory(bad.data(), bad.size(), "model.glb#image0", TextureDesc{}); },
      "model.glb#image0", expected);
  const std::string path = dir.file("bad.exr");
  writeBytes(path, bad);
  expectRefused([&] { loadTexture(path, TextureDesc{}); }, path, expected);
}

TEST(ExrHeader, AStringAttributeClaimingTwoGigabytesIsRefusedAtOnce) {
  TempDir dir("tessera-exr-header");
  const Bytes exr = exrWrittenByOiio(dir, 1);
  const Bytes bad =
      withAttributeFirst(exr, attribute("Exif:ImageHistory", "string", 2113929302, "oiiotool"));
  const std::size_t left = exr.size();  // after the size field: 8 value bytes, exr's header on
  expectBytesAndFileRefused(dir, bad,
                            "corrupt EXR header: attribute 'Exif:ImageHistory' claims 2113929302 "
                            "bytes, only " +
                                std::to_string(left) + " left in the file");
}

TEST(ExrHeader, ANegativeSizeIsRefused) {
  TempDir dir("tessera-exr-header");
  const Bytes bad =
      withAttributeFirst(exrWrittenByOiio(dir, 1), attribute("comment", "string", -5, ""));
  expectBytesAndFileRefused(dir, bad, "attribute 'comment' claims -5 bytes");
}

TEST(ExrHeader, AClaimInALaterPartOfAMultiPartFileIsRefused) {
  TempDir dir("tessera-exr-header");
  Bytes bad = {0x76, 0x2f, 0x31, 0x01, 0x02, 0x10, 0x00, 0x00};  // version 2, multi-part
  const Bytes part0 = attribute("name", "string", 5, "left0");
  const Bytes part1 = attribute("comments", "string", 0x7e000056, "abc");
  bad.insert(bad.end(), part0.begin(), part0.end());
  bad.push_back(0);  // end of part 0's header
  bad.insert(bad.end(), part1.begin(), part1.end());
  expectBytesAndFileRefused(dir, bad, "attribute 'comments' claims 2113929302 bytes, only 3 left");
}

TEST(ExrHeader, ANameRunningToTheEndOfTheFileIsRefused) {
  TempDir dir("tessera-exr-header");
  // Version 2, single part; then "channels", its NUL and a type name cut off.
  const Bytes bad = {0x76, 0x2f, 0x31, 0x01, 0x02, 0x00, 0x00, 0x00, 'c', 'h',
                     'a',  'n',  'n',  'e',  'l',  's',  0,    'c',  'h', 'l'};
  expectBytesAndFileRefused(dir, bad,
                            "corrupt EXR header: the type name of attribute 'channels' at byte 17 "
                            "runs to the end of the file");
}

// A second channel list cut short (the fuzzer's file): OpenEXR reads channels up to an empty name
// whatever the size, so it read the following bytes as channels and then as attributes, one of
// which claimed 1.7 GB.
TEST(ExrHeader, AChannelListNotEndingWithItsSizeIsRefused) {
  TempDir dir("tessera-exr-header");
  const std::string channelB =
      std::string("B\0", 2) + std::string("\1\0\0\0\0\0\0\0\1\0\0\0\1\0\0\0", 16);
  const Bytes cut = attribute("channels", "chlist", 20, channelB + "G");
  expectBytesAndFileRefused(dir, withAttributeFirst(exrWrittenByOiio(dir, 1), cut),
                            "channel list 'channels' does not end with its 20 bytes");
  const Bytes tooLong = attribute("channels", "chlist", 21, channelB + std::string("\0\0", 2));
  expectBytesAndFileRefused(dir, withAttributeFirst(exrWrittenByOiio(dir, 1), tooLong),
                            "channel list 'channels' does not end with its 21 bytes");
}

TEST(ExrHeader, AFixedSizeValueClaimingAnotherSizeIsRefused) {
  TempDir dir("tessera-exr-header");
  const Bytes bad = withAttributeFirst(exrWrittenByOiio(dir, 1),
                                       attribute("dataWindow", "box2i", 4, std::string(4, '\0')));
  expectBytesAndFileRefused(dir, bad,
                            "attribute 'dataWindow' of type box2i claims 4 bytes, not 16");
}

TEST(ExrHeader, AStringVectorWithAStringPastItsSizeIsRefused) {
  TempDir dir("tessera-exr-header");
  Bytes value;
  appendInt32(value, 2);
  value.push_back('a');
  value.push_back('b');
  appendInt32(value, 0x7e000000);  // a second string of 2 GB in an attribute of 14 bytes
  value.insert(value.end(), {'c', 'd'});
  Bytes bad = attribute("multiView", "stringvector", static_cast<std::int32_t>(value.size()), "");
  bad.insert(bad.end(), value.begin(), value.end());
  expectBytesAndFileRefused(dir, withAttributeFirst(exrWrittenByOiio(dir, 1), bad),
                            "string vector 'multiView' has a string running past its 12 bytes");
}

TEST(ExrHeader, APreviewImageNotFillingItsSizeIsRefused) {
  TempDir dir("tessera-exr-header");
  Bytes value;
  appendInt32(value, 65536);  // 65536 x 65536 RGBA preview pixels claimed in 12 bytes
  appendInt32(value, 65536);
  appendInt32(value, 0);
  Bytes bad = attribute("preview", "preview", static_cast<std::int32_t>(value.size()), "");
  bad.insert(bad.end(), value.begin(), value.end());
  expectBytesAndFileRefused(dir, withAttributeFirst(exrWrittenByOiio(dir, 1), bad),
                            "preview image 'preview' does not fill its 12 bytes");
}

// A 4 x 4 image whose tiles claim 4 x 83,912,558 pixels (a fuzz input: OpenImageIO's tile reader
// allocated 2 GB for one tile and took 8 s): refused from the header, as is a tile of more
// pixels than an image may have. (Valid tiled files: the fuzz corpus' mip.exr and mip.tx.)
TEST(ExrHeader, ATileLargerThanAnImageMayBeIsRefused) {
  TempDir dir("tessera-exr-header");
  const auto tiles = [](std::int32_t x, std::int32_t y) {
    Bytes value;
    appendInt32(value, x);
    appendInt32(value, y);
    value.push_back(0);  // one level
    Bytes a = attribute("tiles", "tiledesc", static_cast<std::int32_t>(value.size()), "");
    a.insert(a.end(), value.begin(), value.end());
    return a;
  };
  expectBytesAndFileRefused(dir, withAttributeFirst(exrWrittenByOiio(dir, 1), tiles(4, 83912558)),
                            "tile description 'tiles' claims tiles of 4 x 83912558 pixels");
  expectBytesAndFileRefused(dir, withAttributeFirst(exrWrittenByOiio(dir, 1), tiles(32768, 32768)),
                            "claims tiles of 32768 x 32768 pixels");
}

TEST(ExrHeader, ValuesOfEveryCheckedTypeWrittenByOpenImageIoStillLoad) {
  TempDir dir("tessera-exr-header");
  OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::FLOAT);
  const float v2[2] = {1, 2};
  const int v2i[2] = {3, 4};
  const float v3[3] = {1, 2, 3};
  const int rational[2] = {1, 3};
  spec.attribute("v2", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::VEC2), v2);
  spec.attribute("v2i", OIIO::TypeDesc(OIIO::TypeDesc::INT, OIIO::TypeDesc::VEC2), v2i);
  spec.attribute("v3", OIIO::TypeVector, v3);
  spec.attribute("ratio", OIIO::TypeRational, rational);
  spec.attribute("distance", OIIO::TypeDesc::DOUBLE, std::vector<double>{2.5}.data());
  const unsigned int timeCode[2] = {0x01020304u, 0u};
  spec.attribute("smpte:TimeCode", OIIO::TypeTimeCode, timeCode);
  const char* names[2] = {"left", "right"};
  spec.attribute("views", OIIO::TypeDesc(OIIO::TypeDesc::STRING, 2), names);
  spec.tile_width = spec.tile_height = 16;
  const std::string path = dir.file("types.exr");
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  const std::vector<float> pixels(2 * 2 * 3, 0.5f);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
  out->close();
  EXPECT_EQ(loadTexture(path, TextureDesc{})->width(), 2);
  const Bytes exr = readBytes(path);
  const std::string text(exr.begin(), exr.end());
  for (const char* type : {"v2f", "v2i", "v3f", "rational", "double", "timecode", "stringvector",
                           "tiledesc", "chlist", "box2i"}) {
    EXPECT_NE(text.find(std::string(type) + '\0'), std::string::npos) << type;
  }
  EXPECT_EQ(loadTextureFromMemory(exr.data(), exr.size(), "types", TextureDesc{})->width(), 2);
}

TEST(ExrHeader, ValidFilesWrittenByOpenImageIoStillLoad) {
  TempDir dir("tessera-exr-header");
  for (const int parts : {1, 3}) {
    const Bytes exr = exrWrittenByOiio(dir, parts);
    if (parts > 1) {
      EXPECT_NE(exr[5] & 0x10, 0) << "expected a multi-part file";
    }
    EXPECT_EQ(loadTextureFromMemory(exr.data(), exr.size(), "ok", TextureDesc{})->width(), 2);
    const std::string path = dir.file("ok.exr");
    writeBytes(path, exr);
    EXPECT_EQ(loadTexture(path, TextureDesc{})->width(), 2);
  }
}

TEST(ExrHeader, TheExrFilesOfTheRepositoryStillLoad) {
  // The tests run in the source directory.
  int files = 0;
  for (const char* folder : {"scenes", "fuzz/corpus/image"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
      if (entry.path().extension() != ".exr") continue;
      ++files;
      const std::string path = entry.path().string();
      EXPECT_NO_THROW(loadTexture(path, TextureDesc{})) << path;
      const Bytes exr = readBytes(path);
      EXPECT_NO_THROW(loadTextureFromMemory(exr.data(), exr.size(), path, TextureDesc{})) << path;
    }
  }
  EXPECT_GE(files, 2);
}

TEST(ExrHeader, FilesCutOffAnywhereAreRefusedWithoutACrash) {
  TempDir dir("tessera-exr-header");
  // A single part cut anywhere lacks some of its header or pixels.
  const Bytes single = exrWrittenByOiio(dir, 1);
  for (std::size_t size = 1; size < single.size(); size += 7) {
    EXPECT_THROW(loadTextureFromMemory(single.data(), size, "cut", TextureDesc{}), TextureError)
        << size;
  }
  // A multi-part file cut in a later part's pixels still has all of the first part's.
  const Bytes multi = exrWrittenByOiio(dir, 2);
  for (std::size_t size = 1; size < multi.size(); size += 7) {
    try {
      EXPECT_EQ(loadTextureFromMemory(multi.data(), size, "cut", TextureDesc{})->width(), 2);
    } catch (const TextureError&) {
    }
  }
}

}  // namespace
}  // namespace tessera::tex
