#include "renderer/scene/approximation.h"

namespace mapray {

std::string light_shadow_name(const std::string& light) {
  return "lights." + light + ".shadow";
}

std::string light_slide_name(const std::string& light) {
  return "lights." + light + ".image";
}

std::string texture_name(const std::string& texture) {
  return "textures." + texture;
}

std::string object_textures_name(const std::string& object) {
  return "objects." + object;
}

std::string displacement_name(const std::string& object) {
  return "objects." + object + ".displacement";
}

std::string bump_name(const std::string& material) {
  return "materials." + material + ".bump";
}

std::string envmap_name(const std::string& envmap) {
  return "envmaps." + envmap;
}

std::string lightmap_name(const std::string& object) {
  return "objects." + object + ".lightmap";
}

}  // namespace mapray
