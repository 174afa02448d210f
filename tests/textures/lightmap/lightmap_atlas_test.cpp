// Light-map atlases: a box's faces become six rectangle charts, a subdivided plane one; charts
// and their gutters never overlap in the atlas; a lookup anywhere on a chart (its borders and
// corners too) reads only that chart's luxels, bilinear or bicubic.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "renderer/core/mesh.h"
#include "textures/lightmap/light_map.h"
#include "textures/lightmap/lightmap_atlas.h"

namespace mapray {
namespace {

// An axis-aligned box of size `size`, each face its own quad (as scenes build boxes).
std::shared_ptr<TriangleMesh> box(const glm::vec3& size) {
  auto mesh = std::make_shared<TriangleMesh>();
  const glm::vec3 h = 0.5f * size;
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = side * h[axis];
      u[a] = h[a], v[b] = side * h[b];  // u x v along +side * axis: wound outwards
      const uint32_t base = static_cast<uint32_t>(mesh->positions.size());
      for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
        mesh->positions.push_back(n + c.x * u + c.y * v);
      mesh->triangles.push_back({base, base + 1, base + 2});
      mesh->triangles.push_back({base, base + 2, base + 3});
    }
  }
  return mesh;
}

// A size x size square in the xz plane facing +y, cut into cells x cells quads.
std::shared_ptr<TriangleMesh> grid(float size, int cells) {
  auto mesh = std::make_shared<TriangleMesh>();
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j)
      mesh->positions.push_back(
          {size * (float(j) / cells - 0.5f), 0.0f, size * (float(i) / cells - 0.5f)});
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      const uint32_t a = i * (cells + 1) + j, b = a + 1, c = a + cells + 1, d = c + 1;
      mesh->triangles.push_back({a, c, b});
      mesh->triangles.push_back({b, c, d});
    }
  }
  return mesh;
}

TEST(LightMapAtlas, ABoxHasSixRectangleChartsFittedToItsFaces) {
  const LightMapAtlas atlas(box({2.0f, 1.0f, 0.5f}), 0.1f, 1e7);
  ASSERT_EQ(atlas.charts().size(), 6u);
  int faces_2x1 = 0;
  for (const LightMapChart& chart : atlas.charts()) {
    EXPECT_TRUE(chart.rectangle);
    EXPECT_EQ(chart.triangles.size(), 2u);
    EXPECT_NEAR(glm::length(chart.normal), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(chart.axis_u, chart.normal), 0.0f, 1e-6f);
    // Its rectangle is its face's (two of the box's sides), cut into luxels of 0.1.
    const glm::vec2 e = chart.extent;
    const float area = e.x * e.y;
    EXPECT_TRUE(std::abs(area - 2.0f) < 1e-4f || std::abs(area - 1.0f) < 1e-4f ||
                std::abs(area - 0.5f) < 1e-4f)
        << area;
    EXPECT_EQ(chart.luxels.x, static_cast<int>(std::round(e.x * 10)));
    EXPECT_EQ(chart.luxels.y, static_cast<int>(std::round(e.y * 10)));
    faces_2x1 += std::abs(area - 2.0f) < 1e-4f;
  }
  EXPECT_EQ(faces_2x1, 2);
}

TEST(LightMapAtlas, ACoplanarGridIsOneChartASaddleOnePerTriangle) {
  const LightMapAtlas plane(grid(4.0f, 8), 0.25f, 1e7);
  ASSERT_EQ(plane.charts().size(), 1u);
  EXPECT_TRUE(plane.charts()[0].rectangle);
  EXPECT_EQ(plane.charts()[0].luxels, glm::ivec2(16, 16));
  auto saddle = grid(4.0f, 4);
  for (glm::vec3& p : saddle->positions) p.y = 0.3f * p.x * p.z;  // no two triangles coplanar
  const LightMapAtlas curved(saddle, 0.25f, 1e7);
  EXPECT_EQ(curved.charts().size(), saddle->triangles.size());
  for (const LightMapChart& chart : curved.charts()) EXPECT_FALSE(chart.rectangle);
}

TEST(LightMapAtlas, ChartsAndTheirGuttersNeverOverlap) {
  const LightMapAtlas atlas(box({3.0f, 0.7f, 1.3f}), 0.05f, 1e7);
  constexpr int g = LightMapAtlas::kGutter;
  std::vector<int> owner(atlas.luxel_count(), -1);
  for (size_t c = 0; c < atlas.charts().size(); ++c) {
    const LightMapChart& chart = atlas.charts()[c];
    for (int y = -g; y < chart.luxels.y + g; ++y) {
      for (int x = -g; x < chart.luxels.x + g; ++x) {
        const glm::ivec2 at = chart.corner + glm::ivec2(x, y);
        ASSERT_TRUE(at.x >= 0 && at.y >= 0 && at.x < atlas.width() && at.y < atlas.height());
        int& o = owner[size_t(at.y) * atlas.width() + at.x];
        EXPECT_EQ(o, -1) << "charts " << o << " and " << c << " share a luxel";
        o = int(c);
      }
    }
  }
}

TEST(LightMapAtlas, ALookupReadsOnlyItsOwnChartAtBordersAndCorners) {
  const LightMapAtlas atlas(box({1.0f, 1.0f, 1.0f}), 0.3f, 1e7);  // 1 / 0.3: uneven luxels
  LightMap map(atlas, {"only"});
  constexpr int g = LightMapAtlas::kGutter;
  for (size_t c = 0; c < atlas.charts().size(); ++c) {
    const LightMapChart& chart = atlas.charts()[c];
    for (int y = -g; y < chart.luxels.y + g; ++y)
      for (int x = -g; x < chart.luxels.x + g; ++x)
        map.at(map.index(chart, x, y), 0) = glm::vec3(float(c + 1));
  }
  const TriangleMesh& mesh = atlas.mesh();
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const float expected = float(atlas.chart_of(t) + 1);
    const glm::uvec3& tri = mesh.triangles[t];
    const glm::vec3 a = mesh.positions[tri.x], b = mesh.positions[tri.y], c = mesh.positions[tri.z];
    // Its corners, edge midpoints and centre: every border of the face and the box's corners.
    for (const glm::vec3& p :
         {a, b, c, 0.5f * (a + b), 0.5f * (b + c), 0.5f * (c + a), (a + b + c) / 3.0f}) {
      EXPECT_EQ(map.lookup(t, p, LightMap::Filter::kBilinear).x, expected);
      EXPECT_NEAR(map.lookup(t, p, LightMap::Filter::kBicubic).x, expected, 1e-5f * expected);
    }
  }
}

TEST(LightMapAtlas, BothFiltersReproduceALinearRampOfLuxels) {
  // Bilinear and Catmull-Rom weights reproduce linear data exactly: a luxel holding its own
  // column index reads back the point's continuous luxel coordinate, a - 1/2 luxel.
  const LightMapAtlas atlas(grid(4.0f, 1), 0.25f, 1e7);
  LightMap map(atlas, {"only"});
  const LightMapChart& chart = atlas.charts()[0];
  constexpr int g = LightMapAtlas::kGutter;
  for (int y = -g; y < chart.luxels.y + g; ++y)
    for (int x = -g; x < chart.luxels.x + g; ++x)
      map.at(map.index(chart, x, y), 0) = glm::vec3(float(x));
  for (float a : {1.6f, 2.0f, 2.31f, 3.05f}) {  // two luxels and more inside: no clamped tap
    for (float b : {0.9f, 2.5f}) {
      const glm::vec3 p = chart.origin + a * chart.axis_u + b * chart.axis_v;
      const float expected = a / chart.luxel_size.x - 0.5f;
      EXPECT_NEAR(map.lookup(0, p, LightMap::Filter::kBilinear).x, expected, 1e-4f);
      EXPECT_NEAR(map.lookup(0, p, LightMap::Filter::kBicubic).x, expected, 1e-4f);
    }
  }
}

// A 4 x 4 square facing +y whose TEXCOORD_1 covers [0.25, 0.75]^2.
std::shared_ptr<TriangleMesh> square_with_lightmap_uvs() {
  auto mesh = grid(4.0f, 1);
  for (const glm::vec3& p : mesh->positions)
    mesh->lightmap_uvs.push_back(glm::vec2(0.5f) + p.x / 8.0f * glm::vec2(1, 0) +
                                 p.z / 8.0f * glm::vec2(0, 1));
  return mesh;
}

TEST(LightMapAtlas, AFileLayoutOwnsTheTexelsItCoversAndAGutterRing) {
  const LightMapAtlas atlas = LightMapAtlas::from_lightmap_uvs(square_with_lightmap_uvs(), 16, 1e7);
  ASSERT_TRUE(atlas.file_layout());
  EXPECT_EQ(atlas.charts().size(), 2u);  // a chart per triangle
  constexpr uint32_t none = LightMapAtlas::kNoChart;
  // Texels 4..11 lie inside [4, 12); centres up to 2 sqrt(2) texels outside (what a bicubic
  // tap 2 texels away along each axis reaches) are its gutter.
  EXPECT_NE(atlas.owner(7, 7), none);
  EXPECT_NE(atlas.owner(4, 11), none);
  EXPECT_NE(atlas.owner(1, 7), none);   // centre 2.5 texels out
  EXPECT_NE(atlas.owner(14, 7), none);  // centre 2.5 texels out
  EXPECT_EQ(atlas.owner(0, 7), none);   // 3.5 out
  EXPECT_EQ(atlas.owner(15, 7), none);
  EXPECT_NE(atlas.owner(2, 2), none);  // 2.1 from the corner
  EXPECT_NE(atlas.owner(1, 3), none);  // 2.55 from it
  EXPECT_EQ(atlas.owner(1, 2), none);  // 2.9 from it
  EXPECT_EQ(atlas.baked_luxel_count(), 14u * 14u - 4u * 3u);
}

// The square's uv1 sheared and mirrored (a negative determinant), around the atlas's middle.
glm::vec2 sheared_uv(const glm::vec3& p) {
  return glm::vec2(0.5f) + glm::vec2(0.08f * p.x + 0.03f * p.z, -0.02f * p.x - 0.09f * p.z);
}

TEST(LightMapAtlas, AShearedMirroredFileLayoutMapsBackAndForth) {
  auto mesh = grid(4.0f, 1);
  for (const glm::vec3& p : mesh->positions) mesh->lightmap_uvs.push_back(sheared_uv(p));
  const LightMapAtlas atlas = LightMapAtlas::from_lightmap_uvs(mesh, 32, 1e7);
  LightMap map(atlas, {"only"});
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      map.at(size_t(y) * 32 + x, 0) = glm::vec3(float(x), float(y), 0.0f);
  for (uint32_t t = 0; t < 2; ++t) {
    const glm::uvec3& tri = mesh->triangles[t];
    const glm::vec3 p = 0.5f * mesh->positions[tri.x] + 0.3f * mesh->positions[tri.y] +
                        0.2f * mesh->positions[tri.z];
    const LightMapChart& chart = atlas.charts()[atlas.chart_of(t)];
    const glm::vec2 texel = 32.0f * sheared_uv(p);
    EXPECT_NEAR(glm::length(chart.coordinates(p) - texel), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(atlas.surface_point(chart, texel) - p), 0.0f, 1e-4f);
    EXPECT_NE(atlas.owner(int(texel.x), int(texel.y)), LightMapAtlas::kNoChart);
    for (LightMap::Filter filter : {LightMap::Filter::kBilinear, LightMap::Filter::kBicubic}) {
      const glm::vec3 v = map.lookup(t, p, filter);
      EXPECT_NEAR(v.x, texel.x - 0.5f, 1e-3f);
      EXPECT_NEAR(v.y, texel.y - 0.5f, 1e-3f);
    }
  }
}

TEST(LightMapAtlas, OverlappingUvIsRefused) {
  // 64 separate triangles, each laid over the whole uv square, as a tiling TEXCOORD_0 would.
  auto mesh = std::make_shared<TriangleMesh>();
  for (uint32_t t = 0; t < 64; ++t) {
    const glm::vec3 base(float(t), 0.0f, 0.0f);
    for (glm::vec2 c : {glm::vec2(0, 0), glm::vec2(0, 1), glm::vec2(1, 0)}) {
      mesh->positions.push_back(base + 0.9f * glm::vec3(c.x, 0.0f, c.y));
      mesh->lightmap_uvs.push_back(glm::vec2(c.x, c.y));
    }
    mesh->triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  EXPECT_THROW(LightMapAtlas::from_lightmap_uvs(mesh, 256, 1e7), LightMapUvOverlap);
}

TEST(LightMapAtlas, AFileLayoutsLookupsFollowItsTexcoords) {
  const auto mesh = square_with_lightmap_uvs();
  const LightMapAtlas atlas = LightMapAtlas::from_lightmap_uvs(mesh, 16, 1e7);
  LightMap map(atlas, {"only"});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      map.at(size_t(y) * 16 + x, 0) = glm::vec3(float(x), float(y), 0.0f);
  for (uint32_t t = 0; t < 2; ++t) {
    const glm::uvec3& tri = mesh->triangles[t];
    const glm::vec3 p =
        (mesh->positions[tri.x] + mesh->positions[tri.y] * 2.0f + mesh->positions[tri.z]) / 4.0f;
    const glm::vec2 texel = 16.0f * (glm::vec2(0.5f) + glm::vec2(p.x, p.z) / 8.0f);
    for (LightMap::Filter filter : {LightMap::Filter::kBilinear, LightMap::Filter::kBicubic}) {
      const glm::vec3 v = map.lookup(t, p, filter);
      EXPECT_NEAR(v.x, texel.x - 0.5f, 1e-4f);
      EXPECT_NEAR(v.y, texel.y - 0.5f, 1e-4f);
    }
    // A luxel's points map back onto the square.
    const LightMapChart& chart = atlas.charts()[atlas.chart_of(t)];
    const glm::vec3 back = atlas.surface_point(chart, chart.coordinates(p));
    EXPECT_NEAR(glm::length(back - p), 0.0f, 1e-5f);
  }
}

TEST(LightMapAtlas, TooManyLuxelsIsRefused) {
  EXPECT_THROW(LightMapAtlas(box({1000.0f, 1000.0f, 1000.0f}), 1e-3f, 1e7), LightMapTooLarge);
}

}  // namespace
}  // namespace mapray
