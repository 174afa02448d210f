#include "shadows/shadow_settings.h"

namespace mapray {

const NamedValues<ShadowFilter>& shadow_filter_names() {
  static const NamedValues<ShadowFilter> names = {
      {"pcf", ShadowFilter::kPcf}, {"none", ShadowFilter::kNone}, {"pcss", ShadowFilter::kPcss}};
  return names;
}

const NamedValues<VolumeCounting>& volume_counting_names() {
  static const NamedValues<VolumeCounting> names = {{"zpass", VolumeCounting::kZpass},
                                                    {"zfail", VolumeCounting::kZfail}};
  return names;
}

}  // namespace mapray
