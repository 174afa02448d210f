// Environment maps read or captured; see environment_capture.h.
#include "renderer/pipeline/environment_capture.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/errors.h"
#include "renderer/integrator/frame.h"
#include "renderer/materials/material_desc.h"
#include "renderer/pipeline/build.h"

namespace mapray {

namespace {

Image rgb_image(int width, int height) {
  return Image(width, height, {"R", "G", "B"});
}

// Every face of `layout` at `resolution`, read from the captured cube along each texel
// centre's direction.
std::vector<Image> resample_cube(const std::vector<Image>& cube_faces, int cube_resolution,
                                 EnvironmentLayout layout, int resolution) {
  const EnvironmentMap cube(EnvironmentLayout::kCube, cube_resolution, cube_faces,
                            EnvironmentMap::Filter::kBilinear);
  const glm::ivec2 size = face_size(layout, resolution);
  std::vector<Image> faces;
  for (int f = 0; f < face_count(layout); ++f) {
    Image face = rgb_image(size.x, size.y);
    for (int y = 0; y < size.y; ++y) {
      for (int x = 0; x < size.x; ++x) {
        const glm::vec2 uv((float(x) + 0.5f) / float(size.x), (float(y) + 0.5f) / float(size.y));
        const glm::vec3 c = cube.lookup(to_direction(layout, {f, uv}), 0.0f);
        for (int k = 0; k < 3; ++k) face.at(x, y, k) = c[k];
      }
    }
    faces.push_back(std::move(face));
  }
  return faces;
}

// Where each cube face sits in a horizontal cross, in cube_faces() order, in face sizes.
constexpr int kCrossCell[6][2] = {{1, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}, {1, 2}};

// An image file's faces (read_linear_rgb): the whole image (lat-long 2:1, sphere square) or a
// horizontal cross (4N x 3N) cut into the six cube faces.
std::vector<Image> read_faces(const EnvmapDesc& desc, int& resolution) {
  Image linear;
  try {
    linear = read_linear_rgb(desc.file);
  } catch (const IoError& e) {
    throw SceneError(desc.file_loc,
                     "cannot read environment map '" + desc.file + "': " + e.message());
  }
  const int w = linear.width(), h = linear.height();
  auto wrong = [&](const std::string& expected) {
    return SceneError(desc.file_loc,
                      "environment map '" + desc.file + "' is " + std::to_string(w) + "x" +
                          std::to_string(h) + "; a " +
                          std::string(name_of(environment_layout_names(), desc.layout)) +
                          " map must be " + expected);
  };
  switch (desc.layout) {
    case EnvironmentLayout::kLatLong:
      if (w != 2 * h) throw wrong("twice as wide as it is high");
      resolution = h;
      return {linear};
    case EnvironmentLayout::kSphere:
      if (w != h) throw wrong("square");
      resolution = h;
      return {linear};
    case EnvironmentLayout::kCube: {
      if (w % 4 != 0 || w / 4 * 3 != h) throw wrong("a horizontal cross, 4N wide and 3N high");
      resolution = w / 4;
      std::vector<Image> faces;
      for (const auto& cell : kCrossCell) {
        const int x0 = cell[0] * resolution, y0 = cell[1] * resolution;
        faces.push_back(linear.crop(x0, y0, x0 + resolution, y0 + resolution));
      }
      return faces;
    }
  }
  return {};
}

}  // namespace

std::vector<Image> capture_cube(const SceneDesc& scene, const std::vector<std::string>& hidden,
                                const glm::vec3& position, int resolution, int samples,
                                int threads) {
  SceneDesc view = scene;
  for (const std::string& name : hidden) view.objects.erase(name);
  for (auto& [name, material] : view.materials) {
    if (auto traced = material->with_traced_reflections()) material = traced;
  }
  // Captures do not nest; a file map the scene's surroundings are made of stays.
  for (auto it = view.envmaps.begin(); it != view.envmaps.end();)
    it = it->first == view.environment.map ? std::next(it) : view.envmaps.erase(it);
  // Built once, with the frame's camera and resolution: what depends on them (a bake's "auto"
  // voxel size, adaptive refinement) is what the frame has. Then each face is rendered from
  // the built scene through its own camera.
  const std::unique_ptr<BuiltScene> built = build_scene(view, threads);
  built->render.width = built->render.height = resolution;
  built->render.spp = samples;
  RenderOptions options;
  options.threads = threads;
  std::vector<Image> faces;
  for (const CubeFace& face : cube_faces()) {
    CameraDesc camera;
    camera.position = position;
    camera.look_at = position + face.forward;
    camera.up = -face.down;
    camera.fov_deg = 90.0f;
    built->camera = std::make_unique<Camera>(make_camera(camera, resolution, resolution));
    faces.push_back(render_frame(*built, options).film.select({"R", "G", "B"}));
  }
  return faces;
}

Image environment_file_image(const EnvironmentMap& map) {
  const int n = map.resolution();
  const glm::ivec2 face = face_size(map.layout(), n);
  const bool cross = map.layout() == EnvironmentLayout::kCube;
  Image image = rgb_image(cross ? 4 * n : face.x, cross ? 3 * n : face.y);  // zeros
  for (int f = 0; f < face_count(map.layout()); ++f) {
    const int x0 = cross ? kCrossCell[f][0] * n : 0, y0 = cross ? kCrossCell[f][1] * n : 0;
    for (int y = 0; y < face.y; ++y) {
      for (int x = 0; x < face.x; ++x) {
        const glm::vec3 c = map.tap(0, f, x, y);
        for (int k = 0; k < 3; ++k) image.at(x0 + x, y0 + y, k) = c[k];
      }
    }
  }
  return image;
}

std::shared_ptr<const EnvironmentMap> make_environment_map(const SceneDesc& scene,
                                                           const EnvmapDesc& desc,
                                                           const glm::vec3& centre, int threads) {
  if (!desc.file.empty()) {
    int resolution = 0;
    std::vector<Image> faces = read_faces(desc, resolution);
    return std::make_shared<EnvironmentMap>(desc.layout, resolution, faces, desc.filter);
  }
  std::vector<Image> cube =
      capture_cube(scene, envmap_users(scene, desc.name), desc.position.value_or(centre),
                   desc.resolution, desc.samples, threads);
  if (desc.layout != EnvironmentLayout::kCube)
    cube = resample_cube(cube, desc.resolution, desc.layout, desc.resolution);
  return std::make_shared<EnvironmentMap>(desc.layout, desc.resolution, cube, desc.filter);
}

}  // namespace mapray
