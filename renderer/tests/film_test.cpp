// The film's planes (render/film.h): zero from the start at any size, whether their storage is
// a block of huge pages of its own (kFilmHugeFrom bytes and more) or comes from operator new,
// and independent copies.
#include <gtest/gtest.h>

#include <cstdint>

#include "tessera/renderer/render/film.h"

namespace tessera {
namespace {

bool allZero(const Film& film) {
  for (const glm::vec3& v : film.beauty)
    if (v != glm::vec3(0.0f)) return false;
  for (const float f : film.aovs)
    if (f != 0.0f) return false;
  return true;
}

TEST(Film, PlanesStartZeroAtAnySize) {
  for (const int size : {1, 7, 64, 300}) {  // 300^2: several huge pages of AOV planes
    Film film(size, size);
    ASSERT_EQ(film.beauty.size(), static_cast<std::size_t>(size) * size);
    ASSERT_EQ(film.aovs.size(), static_cast<std::size_t>(kAovFloats) * size * size);
    EXPECT_TRUE(allZero(film)) << size;
    film.beauty.back() = glm::vec3(1.0f);
    film.plane(Aov::Depth).back() = 2.0f;
    EXPECT_EQ(film.plane(Aov::Depth)[film.index(size - 1, size - 1)], 2.0f);
  }
}

TEST(Film, CopiesAreIndependent) {
  Film a(300, 200);
  a.beauty[5] = glm::vec3(3.0f);
  Film b = a;
  b.beauty[5] = glm::vec3(4.0f);
  EXPECT_EQ(a.beauty[5], glm::vec3(3.0f));
  EXPECT_EQ(b.beauty[5], glm::vec3(4.0f));
  a = Film(2, 2);  // the large block released, a small one taken
  EXPECT_TRUE(allZero(a));
}

}  // namespace
}  // namespace tessera
