// The scene's tables of records, one per family, by name. The records (texture_desc.h,
// material_desc.h, light_desc.h, shape_desc.h in their families' folders) are declared here
// only: they read and edit the description (scene_desc.h), so the description holds them by
// pointer and does not include them.
#pragma once

#include <map>
#include <memory>
#include <string>

namespace mapray {

class LightDesc;
class MaterialDesc;
class ShapeDesc;
class TextureDesc;
struct ShapeType;

using TextureTable = std::map<std::string, std::shared_ptr<const TextureDesc>>;
using MaterialTable = std::map<std::string, std::shared_ptr<const MaterialDesc>>;
using LightTable = std::map<std::string, std::shared_ptr<const LightDesc>>;

}  // namespace mapray
