#include "renderer/materials/diffuse_material.h"

#include "renderer/core/math_constants.h"
#include "renderer/scene/approximation.h"
#include "renderer/scene/value_checks.h"

namespace mapray {

namespace {

void read_bump(TableReader& r, const std::vector<std::string>& texture_names, BumpDesc& bump) {
  bump.loc = r.loc();
  bump.texture = r.required_string("texture");
  check_reference(r, "texture", bump.texture, texture_names, "texture");
  bump.scale = static_cast<float>(r.number("scale", bump.scale, Range::closed(-1e6, 1e6)));
  bump.terminator = r.choice("terminator", bump.terminator, bump_terminator_names());
  r.finish();
}

}  // namespace

std::shared_ptr<MaterialDesc> DiffuseMaterialDesc::read(MaterialReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<DiffuseMaterialDesc>();
  ColorParam& albedo = desc->albedo;
  albedo.loc = r.loc_of("albedo");
  const toml::node* node = r.get("albedo");
  if (node && node->is_string()) {
    albedo.texture = node->as_string()->get();
    check_reference(r, "albedo", albedo.texture, reading.texture_names, "texture");
  } else if (node && !node->is_array()) {
    r.fail(*node, "expected [r, g, b] or a texture name for 'albedo', got " + type_name(*node));
  } else {
    albedo.value = r.vec3("albedo", albedo.value, Range::closed(0, 1));
  }
  if (std::optional<TableReader> bump = r.table("bump"))
    read_bump(*bump, reading.texture_names, desc->bump);
  return desc;
}

void DiffuseMaterialDesc::check_textures(const TextureTable& textures) const {
  if (albedo.texture.empty()) return;
  const std::string_view height = textures.at(albedo.texture)->height_field();
  if (height.empty()) return;
  throw SceneError(albedo.loc, "texture '" + albedo.texture + "' is a " + std::string(height) +
                                   " height field (values in amplitude's units), not a colour for "
                                   "'albedo'; use it as a bump or displacement height");
}

std::shared_ptr<const Material> DiffuseMaterialDesc::make(const MaterialContext& context) const {
  BumpMap bump_map;
  if (!bump.texture.empty())
    bump_map = {context.texture(bump.texture), bump.scale, bump.terminator};
  // A texture's colour is the albedo itself (the constant stands in for a missing one).
  if (albedo.texture.empty())
    return std::make_shared<DiffuseMaterial>(albedo.value, nullptr, bump_map);
  return std::make_shared<DiffuseMaterial>(glm::vec3(1.0f), context.texture(albedo.texture),
                                           bump_map);
}

std::vector<std::string> DiffuseMaterialDesc::textures() const {
  std::vector<std::string> names;
  for (const std::string& name : {albedo.texture, bump.texture})
    if (!name.empty()) names.push_back(name);
  return names;
}

// Bump mapping imitates displacement: its reference displaces every object of the material
// by the same height and scale, refined below the pixels, and shades it without the bump.
void DiffuseMaterialDesc::declare_approximation(const SceneDesc& scene,
                                                std::vector<Approximation>& out) const {
  if (bump.texture.empty()) return;
  bool in_use = false;
  for (const auto& [object_name, object] : scene.objects) in_use |= object.material == name;
  out.push_back({bump_name(name), "bump (Blinn 1978)",
                 std::string("displacement, ") + kSubPixelSetting, false, in_use, false,
                 [name = name, bump = bump](SceneDesc& s) {
                   for (auto& [object_name, object] : s.objects) {
                     if (object.material != name) continue;
                     DisplacementDesc& d = object.displacement;
                     if (d.texture.empty()) {
                       d.texture = bump.texture;
                       d.scale = bump.scale;
                       d.loc = bump.loc;
                       d.from_bump = true;
                     } else {  // displaced and bumped: both heights
                       d.bump_texture = bump.texture;
                       d.bump_scale = bump.scale;
                     }
                     d.sub_pixel = true;
                   }
                   auto unbumped = std::make_shared<DiffuseMaterialDesc>(
                       dynamic_cast<const DiffuseMaterialDesc&>(*s.materials.at(name)));
                   unbumped->bump = BumpDesc{};
                   s.materials.at(name) = unbumped;
                 }});
}

DiffuseMaterial::DiffuseMaterial(const glm::vec3& albedo, std::shared_ptr<const Texture> texture,
                                 BumpMap bump, NormalMap normal_map)
    : albedo_(albedo),
      texture_(std::move(texture)),
      bump_(std::move(bump)),
      normal_map_(std::move(normal_map)) {}

HitFields DiffuseMaterial::hit_fields() const {
  HitFields fields = texture_ ? kHitUv : 0u;
  if (bump_.height || normal_map_.texture) fields |= kHitUv | kHitTangents;
  for (const Texture* t : {texture_.get(), bump_.height.get(), normal_map_.texture.get()})
    if (t && t->uses_object_point()) fields |= kHitObjectPoint;
  return fields;
}

bool DiffuseMaterial::uses_footprint() const {
  return (texture_ && texture_->uses_footprint()) ||
         (bump_.height && bump_.height->uses_footprint()) ||
         (normal_map_.texture && normal_map_.texture->uses_footprint());
}

void DiffuseMaterial::shade(std::span<SurfaceHit> hits, std::span<const TextureQuery> queries,
                            bool levels, std::span<Shading> shading) const {
  for (size_t i = 0; i < hits.size(); ++i) {
    Shading& s = shading[i];
    s.scattering = Scattering::kDiffuse;
    s.brdf = albedo_ * kInvPi;  // Lambertian
    if (normal_map_.texture || bump_.height) s.smooth_normal = hits[i].shading_normal;
    if (normal_map_.texture) {
      hits[i].shading_normal = mapped_normal(normal_map_, hits[i], queries[i]);
      s.bump_shadowing = true;
    }
    if (bump_.height) {
      hits[i].shading_normal = bumped_normal(bump_, hits[i], queries[i]);
      s.bump_shadowing = bump_.terminator == BumpTerminator::kChiang;
    }
    if (!texture_) continue;
    s.textured = true;
    if (levels) s.level = texture_->level(queries[i]);
    s.brdf = albedo_ * texture_->eval(queries[i]) * kInvPi;
  }
}

}  // namespace mapray
