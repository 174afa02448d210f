// mapray's filtered texture lookups against OpenImageIO's TextureSystem, fed the same texture
// coordinates and derivatives: lookups per second and error against one reference.
//
// The footprints are a mip scene's own: every second pixel's primary hit on
// scenes/mip/checker-plane.toml's ground (a checker receding to the horizon: from magnified
// near the camera to thousands of texels per pixel, at every anisotropy), its uv and
// ray-differential footprint times the texture's uv_scale. The texture is the scene's checker
// decoded to linear RGB, handed to mapray as an image and to OpenImageIO as a float EXR
// (mip-mapped by OIIO itself, automip). The reference is the box filter over each footprint's
// parallelogram: bilinear lookups of level 0 on a grid fine enough for the footprint (2 per
// texel along each axis, 4 to 64 per axis). Compared: mapray trilinear and EWA (8:1, its
// default) against OIIO trilinear and anisotropic (MipModeAniso, bilinear within levels,
// periodic wrap, its default 32:1), each timed single-threaded over all queries (median of 5).
//
// Run by hand: make bench-textures (build/mapray_texture_peers [--scene S] [-o out.json]).
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/core/image.h"
#include "renderer/integrator/integrator.h"
#include "renderer/materials/diffuse_material.h"
#include "renderer/pipeline/build.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/textures/image.h"
#include "textures/image_texture.h"

namespace mapray {
namespace {

struct Footprint {
  glm::vec2 st, dst_dx, dst_dy;  // texture coordinates (uv times uv_scale) and derivatives
};

// Every second pixel's primary hit on `object`, as coordinates of its texture.
std::vector<Footprint> scene_footprints(const SceneDesc& desc, const std::string& object,
                                        glm::vec2 uv_scale) {
  const auto scene = build_scene(desc, 2);
  Integrator integrator(*scene);
  std::vector<Footprint> out;
  for (int y = 0; y < desc.render.height; y += 2) {
    for (int x = 0; x < desc.render.width; x += 2) {
      const float fx = x + 0.5f, fy = y + 0.5f;
      SurfaceHit hit;
      if (!integrator.intersect(scene->camera->generate(fx, fy),
                                scene->camera->differential(fx, fy), RayCone{}, hit) ||
          hit.shape->object() != object)
        continue;
      out.push_back({hit.uv * uv_scale, hit.duv_dx * uv_scale, hit.duv_dy * uv_scale});
    }
  }
  return out;
}

Image linear_image(const std::string& path) {
  Image image = read_image(path);
  for (float& v : image.data()) v = srgb_to_linear(v);
  return image;
}

// The box filter over the footprint's parallelogram, from bilinear lookups of level 0.
std::vector<glm::vec3> reference(const ImageTexture& bilinear, const std::vector<Footprint>& fps,
                                 int texels) {
  std::vector<glm::vec3> out;
  out.reserve(fps.size());
  for (const Footprint& f : fps) {
    auto count = [&](glm::vec2 d) {
      return std::clamp(static_cast<int>(std::ceil(2.0f * glm::length(d) * texels)), 4, 64);
    };
    const int nx = count(f.dst_dx), ny = count(f.dst_dy);
    glm::dvec3 sum(0.0);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const float a = (i + 0.5f) / nx - 0.5f, b = (j + 0.5f) / ny - 0.5f;
        sum += glm::dvec3(bilinear.lookup(f.st + a * f.dst_dx + b * f.dst_dy));
      }
    }
    out.push_back(glm::vec3(sum / double(nx * ny)));
  }
  return out;
}

struct Result {
  std::string name;
  double lookups_per_s = 0.0;
  double rmse = 0.0;
};

// Times lookup over every footprint (median of 5 passes) and measures its error.
Result measure(const std::string& name, const std::vector<Footprint>& fps,
               const std::vector<glm::vec3>& truth,
               const std::function<glm::vec3(const Footprint&)>& lookup) {
  std::vector<glm::vec3> values(fps.size());
  std::vector<double> times;
  for (int pass = 0; pass < 5; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < fps.size(); ++i) values[i] = lookup(fps[i]);
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  double squared = 0.0;
  for (size_t i = 0; i < fps.size(); ++i) {
    const glm::dvec3 d = glm::dvec3(values[i]) - glm::dvec3(truth[i]);
    squared += glm::dot(d, d) / 3.0;
  }
  return {name, double(fps.size()) / times[2], std::sqrt(squared / double(fps.size()))};
}

int run(int argc, char** argv) {
  std::string scene_path = std::string(MAPRAY_SOURCE_DIR) + "/scenes/mip/checker-plane.toml";
  std::string out_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--scene")
      scene_path = argv[i + 1];
    else if (flag == "-o")
      out_path = argv[i + 1];
  }
  const SceneDesc desc = load_scene(scene_path);
  // The texture of the first object's material (checker-plane has one object, the ground).
  const ObjectDesc& ground = desc.objects.begin()->second;
  const auto& texture = dynamic_cast<const ImageTextureDesc&>(
      *desc.textures.at(dynamic_cast<const DiffuseMaterialDesc&>(*desc.materials.at(ground.material))
                            .albedo.texture));
  const Image image = linear_image(texture.file);
  const std::vector<Footprint> fps = scene_footprints(desc, ground.name, texture.uv_scale);

  ImageSampling sampling;
  sampling.filter = TextureFilter::kBilinear;
  const ImageTexture bilinear(image, sampling);
  const std::vector<glm::vec3> truth = reference(bilinear, fps, image.width());
  sampling.filter = TextureFilter::kTrilinear;
  const ImageTexture trilinear(image, sampling);
  sampling.filter = TextureFilter::kEwa;
  const ImageTexture ewa(image, sampling);
  auto mapray_lookup = [](const ImageTexture& t) {
    return [&t](const Footprint& f) {
      TextureQuery q;
      q.uv = f.st;
      q.duv_dx = f.dst_dx;
      q.duv_dy = f.dst_dy;
      return t.eval(q);
    };
  };

  const std::string exr =
      (std::filesystem::temp_directory_path() / "mapray-texture-peers.exr").string();
  write_image(image, exr);
  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
  ts->attribute("automip", 1);
  OIIO::TextureSystem::Perthread* thread = ts->get_perthread_info();
  OIIO::TextureSystem::TextureHandle* handle = ts->get_texture_handle(OIIO::ustring(exr));
  auto oiio_lookup = [&](OIIO::TextureOpt::MipMode mode) {
    return [=](const Footprint& f) {
      OIIO::TextureOpt opt;
      opt.mipmode = mode;
      opt.interpmode = OIIO::TextureOpt::InterpBilinear;
      opt.swrap = opt.twrap = OIIO::TextureOpt::WrapPeriodic;
      float rgb[3] = {0, 0, 0};
      ts->texture(handle, thread, opt, f.st.x, f.st.y, f.dst_dx.x, f.dst_dx.y, f.dst_dy.x,
                  f.dst_dy.y, 3, rgb);
      return glm::vec3(rgb[0], rgb[1], rgb[2]);
    };
  };

  std::vector<Result> results = {
      measure("mapray trilinear", fps, truth, mapray_lookup(trilinear)),
      measure("OIIO trilinear", fps, truth, oiio_lookup(OIIO::TextureOpt::MipModeTrilinear)),
      measure("mapray EWA 8:1", fps, truth, mapray_lookup(ewa)),
      measure("OIIO anisotropic 32:1", fps, truth, oiio_lookup(OIIO::TextureOpt::MipModeAniso)),
      measure("mapray bilinear (no filter)", fps, truth, mapray_lookup(bilinear)),
  };
  OIIO::TextureSystem::destroy(ts);
  std::filesystem::remove(exr);

  std::printf("%zu footprints from %s (texture %s, uv_scale %g), one thread\n", fps.size(),
              scene_path.c_str(), texture.file.c_str(), texture.uv_scale.x);
  std::printf("%-28s %14s %10s\n", "lookup", "lookups/s", "RMSE");
  nlohmann::json json;
  json["scene"] = scene_path;
  json["footprints"] = fps.size();
  for (const Result& r : results) {
    std::printf("%-28s %13.2fM %10.5f\n", r.name.c_str(), r.lookups_per_s * 1e-6, r.rmse);
    json["lookups"][r.name] = {{"lookups_per_s", r.lookups_per_s}, {"rmse", r.rmse}};
  }
  if (!out_path.empty()) std::ofstream(out_path) << json.dump(2) << "\n";
  return 0;
}

}  // namespace
}  // namespace mapray

int main(int argc, char** argv) {
  try {
    return mapray::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapray_texture_peers: %s\n", e.what());
    return 1;
  }
}
