// The environment maps a scene's mirrors read: from an image file, or captured from the scene
// itself before the frame (the lecture: "how to get an environment map of a real
// environment?" — photograph it; here, render it).
//
// Method (capture): six square renders from the capture point, one per cube face (a 90-degree
// perspective camera along the face's forward axis, its pixels on the face's texels), of the
// scene without the objects whose mirrors read the map, shaded as the frame is (its lights,
// their shadow techniques, other mirrors traced: a mirror reading a map in the frame traces
// in the capture, so captures do not nest), `samples` samples a texel. The scene is built once
// for the six, with the frame's camera (what a build decides from the camera, such as a bake's
// "auto" voxel size, is the frame's). A lat-long or sphere map is then resampled from a
// captured cube of `resolution` texels a face (bilinear, level 0): one filter more than a cube
// map's, and coarser than the lat-long's texels near its poles and the sphere map's
// tangentially near its rim, where those layouts squeeze their texels.
// The capture point is `position`, or the centre of the bounds of the objects that read it.
// Known failure modes: the map holds what the point sees, so it is right only there
// (parallax), and a capture costs six renders of the scene before the frame.
#pragma once

#include <memory>
#include <vector>

#include "renderer/core/image.h"
#include "renderer/scene/scene_desc.h"
#include "textures/environment/environment_map.h"

namespace mapray {

// The map, read or captured (around `centre` when the description gives no position).
// Throws SceneError for a file that cannot be read or has the wrong shape for its layout.
std::shared_ptr<const EnvironmentMap> make_environment_map(const SceneDesc& scene,
                                                           const EnvmapDesc& desc,
                                                           const glm::vec3& centre, int threads);

// The map's level 0 as the image file `file = ...` reads back for its layout: the lat-long or
// sphere image itself, or the cube's faces in a horizontal cross (4N x 3N, the six cells off
// the cross black).
Image environment_file_image(const EnvironmentMap& map);

// The six faces of a cube captured at `position`, `resolution` texels a side, linear RGB.
std::vector<Image> capture_cube(const SceneDesc& scene, const std::vector<std::string>& hidden,
                                const glm::vec3& position, int resolution, int samples,
                                int threads);

}  // namespace mapray
