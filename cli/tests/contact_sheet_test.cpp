// Unit tests of the compare-filters contact sheet: crop choice, colour ramp, layout.
#include <gtest/gtest.h>

#include "tessera/cli/contact_sheet.h"

namespace tessera {
namespace {

TEST(ContactSheet, CropFindsTheHotSpot) {
  Plane score(40, 20, 0.0f);
  for (int y = 12; y < 17; ++y)
    for (int x = 25; x < 35; ++x) score.at(x, y) = 1.0f;
  const CropRect c = chooseCrop(score, 4);
  EXPECT_EQ(c.width, 10);
  EXPECT_EQ(c.height, 5);
  EXPECT_EQ(c.x, 25);
  EXPECT_EQ(c.y, 12);
}

TEST(ContactSheet, HeatRampEndpoints) {
  EXPECT_EQ(heatColor(0.0f), glm::vec3(0.0f));
  EXPECT_EQ(heatColor(1.0f), glm::vec3(1.0f));
  EXPECT_EQ(heatColor(7.0f), glm::vec3(1.0f));  // clamped
  const glm::vec3 mid = heatColor(0.5f);
  EXPECT_GT(mid.r, mid.b);  // red in the middle
}

TEST(ContactSheet, LayoutHasThreeTilesPerRow) {
  Film a(32, 20), b(32, 20);
  for (auto& p : a.beauty) p = glm::vec3(0.5f);
  Plane err(32, 20, 0.1f);
  ContactSheet sheet;
  sheet.title = "test";
  sheet.rows = {{"reference", &a, nullptr}, {"point", &b, &err}};
  sheet.crop = chooseCrop(err, sheet.zoom);
  int w = 0, h = 0;
  const std::vector<unsigned char> px = drawContactSheet(sheet, w, h);
  // Margins 6, gaps 4, font scale 1 below 560 px: label strips 13 px, title 26 px.
  EXPECT_EQ(w, 2 * 6 + 3 * 32 + 2 * 4);
  EXPECT_EQ(h, 6 + 26 + 2 * (13 + 20 + 4) + 6);
  ASSERT_EQ(px.size(), static_cast<std::size_t>(w) * h * 3);
  // Centre of the first row's render tile shows the reference's grey (sRGB of 0.5 = 188).
  const int x = 6 + 16, y = 6 + 26 + 13 + 10;
  EXPECT_NEAR(px[(static_cast<std::size_t>(y) * w + x) * 3], 188, 1);
  Film other(16, 20);
  sheet.rows.push_back({"bad", &other, &err});
  EXPECT_THROW(drawContactSheet(sheet, w, h), std::invalid_argument);
}

}  // namespace
}  // namespace tessera
