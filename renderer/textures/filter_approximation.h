// The approximation of a texture whose `filter` key is what approximates: the filter as
// configured against the type's reference filter, which to_reference swaps in.
#pragma once

#include <memory>
#include <string>

#include "renderer/scene/approximation.h"

namespace mapray {

// `field` of `desc` (a record of type Desc) holds the filter, `names` its scene names.
template <typename Desc, typename Filter>
Approximation filter_approximation(const Desc& desc, bool in_use, Filter Desc::*field,
                                   const NamedValues<Filter>& names, Filter reference) {
  const std::string name = desc.name;
  return {texture_name(name),
          setting("filter", names, desc.*field),
          setting("filter", names, reference),
          desc.*field == reference,
          in_use,
          false,
          [name, field, reference](SceneDesc& s) {
            // A copy of the scene's own record, whatever other swaps made of it.
            auto swapped = std::make_shared<Desc>(dynamic_cast<const Desc&>(*s.textures.at(name)));
            (*swapped).*field = reference;
            s.textures.at(name) = swapped;
          }};
}

}  // namespace mapray
