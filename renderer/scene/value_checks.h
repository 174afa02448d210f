// Checks and messages that readers of several scene tables share: the coordinate cap,
// normalisable directions, lengths times a transform's scale, asset files.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// [-kMaxCoordinate, kMaxCoordinate] and (0, kMaxCoordinate].
Range coordinate_range();
Range length_range();

// The keys of a `transform = { translate, rotate, scale }` table (an object's, a solid
// texture's), checked; the caller finishes the table.
TransformDesc read_transform_keys(TableReader& t);

// `v` normalised as the renderer does it (in float), or nullopt when that is not a finite unit
// vector: `v` is zero, or its squared length overflows or underflows.
std::optional<glm::vec3> normalized(const glm::vec3& v);

// Shortest decimal that reads back as the float `x` ("0.1", not "0.10000000149011612").
std::string format_float(float x);
std::string format_vec3(const glm::vec3& v);

// `key` must hold a direction the renderer can normalise.
glm::vec3 require_direction(const TableReader& r, std::string_view key, const glm::vec3& v);

// The direction from `position` to `look_at`; they must differ by a normalisable vector. Errors
// point at look_at if it was written, else at position.
glm::vec3 require_look_direction(TableReader& r, const glm::vec3& position,
                                 const glm::vec3& look_at);

// A length (element `index` of the array at `key`, or the number at `key` when index < 0)
// times the transform's scale along it must stay within kMaxCoordinate.
void check_scaled_length(TableReader& r, std::string_view key, int index, float length,
                         float scale);

// `name` (written at `key`) must be one of `entries`, the names of the scene's `kind`s
// ("material" for [materials]); the error has a did-you-mean, or, for a file's name where a
// texture or environment map is expected, the table that would read the file.
void check_reference(const TableReader& table, std::string_view key, const std::string& name,
                     const std::vector<std::string>& entries, std::string_view kind);

// The file named by `key`, resolved against the scene folder; it must exist and be readable.
// `kind` names it in messages ("texture", "mesh"); loc receives where the key was written.
std::string read_asset_file(TableReader& table, std::string_view key, std::string_view kind,
                            const std::string& scene_dir, FileLoc& loc);

}  // namespace mapray
