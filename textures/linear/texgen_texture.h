// Linear mapping (the lecture's texgen; OpenGL's GL_OBJECT_LINEAR and GL_EYE_LINEAR): texture
// coordinates computed from the point itself, s = plane_s . (x, y, z, 1) and
// t = plane_t . (x, y, z, 1), then any uv texture looked up at (s, t).
//
// Method: (x, y, z) is the hit in object space (the hit object's own coordinates, so the
// pattern follows the object when it moves: "independent of transforms") or in eye space (the
// camera's: x right, y up, z towards the viewer, so the pattern stays put on the screen while
// objects move through it, and moves with the camera). The footprint goes through the same
// planes: duv = (plane_s.xyz . dp, plane_t.xyz . dp), with dp in that space, so the texture
// fed filters what the pixel covers. The texture fed keeps its own filter, wrap and uv_scale.
// Known failure modes: the mapping is linear, so on a curved surface the pattern stretches
// where the surface turns away from the planes (a stripe of constant width in s lies at a
// grazing angle there), and eye-linear coordinates swim over objects as the camera moves.
#pragma once

#include <memory>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "textures/texture.h"

namespace mapray {

class TexgenTexture final : public Texture {
 public:
  enum class Space { kObject, kEye };
  static const NamedValues<Space>& space_names();  // the default (object) first

  // eye_from_world: the camera's view matrix (used in eye space only).
  TexgenTexture(std::shared_ptr<const Texture> fed, Space space, const glm::vec4& plane_s,
                const glm::vec4& plane_t, const glm::mat4& eye_from_world);

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override;
  void eval_float(std::span<const TextureQuery> queries, std::span<float> out) const override;
  bool uses_footprint() const override { return fed_->uses_footprint(); }
  bool uses_object_point() const override { return space_ == Space::kObject; }
  float level(const TextureQuery& query) const override { return fed_->level(mapped(query)); }
  // difference_step stays the base one: bump mapping steps in the hit's uv, not in (s, t).
  // The texture fed is counted on its own.
  size_t memory_bytes() const override { return 0; }

  // The query the fed texture sees: uv = (s, t) and the footprint through the planes.
  TextureQuery mapped(const TextureQuery& query) const;

 private:
  // The fed texture's eval over the mapped queries.
  template <typename Out, typename Eval>
  void eval_mapped(std::span<const TextureQuery> queries, std::span<Out> out, Eval eval) const;

  std::shared_ptr<const Texture> fed_;
  Space space_;
  glm::vec4 plane_s_, plane_t_;
  glm::mat4 eye_from_world_;
};

}  // namespace mapray
