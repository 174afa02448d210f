#include "textures/linear/texgen_texture.h"

#include <vector>

namespace mapray {

const NamedValues<TexgenTexture::Space>& TexgenTexture::space_names() {
  static const NamedValues<Space> names = {{"object", Space::kObject}, {"eye", Space::kEye}};
  return names;
}

TexgenTexture::TexgenTexture(std::shared_ptr<const Texture> fed, Space space,
                             const glm::vec4& plane_s, const glm::vec4& plane_t,
                             const glm::mat4& eye_from_world)
    : fed_(std::move(fed)),
      space_(space),
      plane_s_(plane_s),
      plane_t_(plane_t),
      eye_from_world_(eye_from_world) {}

TextureQuery TexgenTexture::mapped(const TextureQuery& query) const {
  glm::vec3 p = query.p_object, dp_dx = query.dp_object_dx, dp_dy = query.dp_object_dy;
  if (space_ == Space::kEye) {
    p = glm::vec3(eye_from_world_ * glm::vec4(query.p, 1.0f));
    const glm::mat3 turn(eye_from_world_);
    dp_dx = turn * query.dp_dx;
    dp_dy = turn * query.dp_dy;
  }
  auto along = [&](const glm::vec3& v) {
    return glm::vec2(glm::dot(glm::vec3(plane_s_), v), glm::dot(glm::vec3(plane_t_), v));
  };
  TextureQuery out = query;
  out.uv = along(p) + glm::vec2(plane_s_.w, plane_t_.w);
  out.duv_dx = along(dp_dx);
  out.duv_dy = along(dp_dy);
  return out;
}

template <typename Out, typename Eval>
void TexgenTexture::eval_mapped(std::span<const TextureQuery> queries, std::span<Out> out,
                                Eval eval) const {
  // Per thread: the fed texture is never a texgen (the loader refuses it), so no re-entry.
  thread_local std::vector<TextureQuery> fed;
  fed.resize(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) fed[i] = mapped(queries[i]);
  eval(std::span<const TextureQuery>(fed), out);
}

void TexgenTexture::eval_rgb(std::span<const TextureQuery> queries,
                             std::span<glm::vec3> out) const {
  eval_mapped(queries, out, [&](auto q, auto o) { fed_->eval_rgb(q, o); });
}

void TexgenTexture::eval_float(std::span<const TextureQuery> queries, std::span<float> out) const {
  eval_mapped(queries, out, [&](auto q, auto o) { fed_->eval_float(q, o); });
}

}  // namespace mapray
