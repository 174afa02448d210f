#include "renderer/textures/bump_grid.h"
#include "renderer/textures/checkerboard.h"
#include "renderer/textures/constant.h"
#include "renderer/textures/distance.h"
#include "renderer/textures/image.h"
#include "renderer/textures/procedural_solid.h"
#include "renderer/textures/ramp.h"
#include "renderer/textures/sine.h"
#include "renderer/textures/texgen.h"
#include "renderer/textures/texture_desc.h"
#include "renderer/textures/vdb.h"

namespace mapray {

// One line per scene name; the solid patterns share a reader, which reads `type` again.
const NamedValues<const TextureType*>& texture_types() {
  static const TextureType types[] = {
      {"image", &ImageTextureDesc::read},
      {"checkerboard", &CheckerboardTextureDesc::read},
      {"constant", &ConstantTextureDesc::read},
      {"sine", &SineTextureDesc::read},
      {"bump_grid", &BumpGridTextureDesc::read},
      {"fbm", &ProceduralSolidTextureDesc::read},
      {"turbulence", &ProceduralSolidTextureDesc::read},
      {"marble", &ProceduralSolidTextureDesc::read},
      {"wood", &ProceduralSolidTextureDesc::read},
      {"vdb", &VdbTextureDesc::read},
      {"texgen", &TexgenTextureDesc::read},
      {"distance", &DistanceTextureDesc::read},
      {"ramp", &RampTextureDesc::read},
  };
  static const NamedValues<const TextureType*> named = named_types(types);
  return named;
}

}  // namespace mapray
