// EXR round trip (label: unit): the requested layers, channel names, resolution and pixel type
// read back with OpenEXR; pixel values survive exactly (float) or to half precision; a film of a
// render region is the data window inside a display window of the whole frame.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <set>

#include "tessera/renderer/io/image_output.h"
#include "test_support.h"

namespace tessera::test {
namespace {

Film makeFilm(int w, int h) {
  Film f(w, h);
  for (std::size_t i = 0; i < f.beauty.size(); ++i) {
    f.beauty[i] = glm::vec3(0.25f * i, 0.5f, 1.5f);
    f.setVec3(Aov::Albedo, i, glm::vec3(0.1f, 0.2f, 0.3f));
    f.setVec3(Aov::Normal, i, glm::vec3(0.0f, 1.0f, 0.0f));
    f.plane(Aov::Depth)[i] = 3.0f + i;
  }
  return f;
}

std::set<std::string> channelsOf(const Imf::InputFile& file, Imf::PixelType expectedType) {
  std::set<std::string> names;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
    names.insert(it.name());
    EXPECT_EQ(it.channel().type, expectedType) << it.name();
  }
  return names;
}

TEST(ExrOutput, FloatLayersRoundTrip) {
  TempDir dir;
  const Film film = makeFilm(5, 3);
  const std::string path = dir.file("out.exr");
  writeExr(path, film, {"beauty", "albedo", "normal", "depth"}, false);
  Imf::InputFile file(path.c_str());
  const auto dw = file.header().dataWindow();
  EXPECT_EQ(dw.max.x - dw.min.x + 1, 5);
  EXPECT_EQ(dw.max.y - dw.min.y + 1, 3);
  const std::set<std::string> expected{"R",        "G",        "B",        "albedo.R", "albedo.G",
                                       "albedo.B", "normal.X", "normal.Y", "normal.Z", "depth.Z"};
  EXPECT_EQ(channelsOf(file, Imf::FLOAT), expected);
  std::vector<float> r(15), depth(15);
  Imf::FrameBuffer fb;
  fb.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(r.data()), sizeof(float),
                            5 * sizeof(float)));
  fb.insert("depth.Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depth.data()), sizeof(float),
                                  5 * sizeof(float)));
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  for (int i = 0; i < 15; ++i) {
    EXPECT_EQ(r[i], film.beauty[i].x);
    EXPECT_EQ(depth[i], film.plane(Aov::Depth)[i]);
  }
}

TEST(ExrOutput, HalfAndSubsetOfLayers) {
  TempDir dir;
  const Film film = makeFilm(4, 4);
  const std::string path = dir.file("half.exr");
  writeExr(path, film, {"albedo", "depth"}, true);
  Imf::InputFile file(path.c_str());
  const std::set<std::string> expected{"albedo.R", "albedo.G", "albedo.B", "depth.Z"};
  EXPECT_EQ(channelsOf(file, Imf::HALF), expected);
  std::vector<float> g(16);
  Imf::FrameBuffer fb;
  fb.insert("albedo.G", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(g.data()), sizeof(float),
                                   4 * sizeof(float)));
  file.setFrameBuffer(fb);
  file.readPixels(0, 3);
  for (float v : g) EXPECT_NEAR(v, 0.2f, 1e-3f);
}

TEST(ExrOutput, ReplacesAnExistingFileAtomically) {
  TempDir dir;
  const std::string path = dir.write("out.exr", "old");
  writeExr(path, makeFilm(2, 2), {"beauty"}, false);
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().dataWindow().max.x, 1);
}

TEST(ExrOutput, RegionIsTheDataWindowOfTheFrame) {
  TempDir dir;
  for (const bool half : {false, true}) {
    Film film(PixelRect{3, 2, 8, 5}, 10, 7);  // 5 x 3 pixels of a 10 x 7 frame
    for (std::size_t i = 0; i < film.beauty.size(); ++i) {
      film.beauty[i] = glm::vec3(0.25f * i, 0.5f, 1.5f);
      film.plane(Aov::Depth)[i] = 3.0f + i;
    }
    const std::string path = dir.file(half ? "half.exr" : "float.exr");
    writeExr(path, film, {"beauty", "depth"}, half);
    Imf::InputFile file(path.c_str());
    const auto dw = file.header().dataWindow(), display = file.header().displayWindow();
    EXPECT_EQ(display.min, Imath::V2i(0, 0));
    EXPECT_EQ(display.max, Imath::V2i(9, 6));
    EXPECT_EQ(dw.min, Imath::V2i(3, 2));
    EXPECT_EQ(dw.max, Imath::V2i(7, 4));
    // Read into a buffer of the whole frame: the region's pixels land where they lie in it.
    std::vector<float> r(70, -1.0f), depth(70, -1.0f);
    Imf::FrameBuffer fb;
    fb.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(r.data()), sizeof(float),
                              10 * sizeof(float)));
    fb.insert("depth.Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depth.data()),
                                    sizeof(float), 10 * sizeof(float)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    for (int y = 0; y < 7; ++y) {
      for (int x = 0; x < 10; ++x) {
        const bool inside = x >= 3 && x < 8 && y >= 2 && y < 5;
        const std::size_t i = film.index(x - 3, y - 2);
        const float expectedR = inside ? film.beauty[i].x : -1.0f;
        const float expectedDepth = inside ? film.plane(Aov::Depth)[i] : -1.0f;
        EXPECT_NEAR(r[y * 10 + x], expectedR, half ? 1e-2f : 0.0f) << x << "," << y;
        EXPECT_NEAR(depth[y * 10 + x], expectedDepth, half ? 1e-2f : 0.0f) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace tessera::test
