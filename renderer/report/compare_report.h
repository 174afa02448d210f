// compare's two reports, report.json (numbers) and report.html (a person's view), made from
// the same inputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/analysis/comparison.h"
#include "renderer/analysis/worst_regions.h"
#include "renderer/scene/approximation.h"
#include "renderer/scene/overrides.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

struct ReportInputs {
  const std::string& scene_path;
  const std::vector<Override>& overrides;
  const SceneDesc& approx_scene;
  const SceneDesc& reference_scene;
  const RenderResult& approx;
  const RenderResult& reference;
  const Comparison& comparison;
  float error_scale;
  const std::optional<std::string>& only;
  const std::vector<ErrorRegion>& worst;  // crops written as crop_K_{approx,reference,error}.png
};

nlohmann::json make_report_json(const ReportInputs& in);
std::string make_report_html(const ReportInputs& in);

// The shadow method of `light` in `scene`, by name ("" when the scene has no such light).
std::string shadow_method(const SceneDesc& scene, const std::string& light);
// Whether `a` was swapped for its reference in this comparison.
bool swapped(const Approximation& a, const std::optional<std::string>& only);

}  // namespace mapray
