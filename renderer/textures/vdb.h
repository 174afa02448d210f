// `type = "vdb"`: a float grid read from a .vdb file (textures/solid/vdb_texture.h), keys
// `file`, `grid`, `sampling`, `space`, `transform` and `colors`. Data, its own reference: it
// declares its grid's figures, with nothing to swap.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderer/textures/texture_desc.h"
#include "textures/solid/solid_placement.h"
#include "textures/solid/vdb_grid.h"

namespace mapray {

struct VdbTextureDesc final : TextureDesc {
  std::string file;  // resolved against the scene file's folder
  FileLoc file_loc;
  std::string grid;
  FileLoc grid_loc;
  VdbGrid::Sampling sampling = VdbGrid::Sampling::kTrilinear;
  SolidPlacement placement;
  std::vector<glm::vec3> colors;

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  // The grid's voxels, from the file's metadata.
  std::optional<uint64_t> file_bytes() const override;
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);

 private:
  // The file's error, pointing at `grid` when the file reads but the grid does not.
  SceneError file_error(const VdbFileError& e) const;
};

}  // namespace mapray
