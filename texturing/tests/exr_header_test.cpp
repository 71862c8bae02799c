// Corrupt OpenEXR attribute sizes (found by fuzzing the image loader): an attribute of a header
// that claims more bytes than the file has is refused with a TextureError naming the file and the
// attribute, at once, instead of OpenEXR allocating what the attribute claims (a 349-byte file
// whose string attribute claimed 2 GB took 17-22 s and 2 GB per open). Valid files, also with
// many attributes, long attribute names and several parts, still load; files cut off anywhere
// are refused without a crash.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using Bytes = std::vector<unsigned char>;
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

// Expects `load` to throw a TextureError naming `name` and containing `expected`, within 2 s.
void expectRefused(const std::function<void()>& load, const std::string& name,
                   const std::string& expected) {
  const auto start = std::chrono::steady_clock::now();
  try {
    load();
    ADD_FAILURE() << "expected a TextureError";
  } catch (const TextureError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(name + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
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
