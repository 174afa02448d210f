// Part files whose description is forged, for the fuzz driver: one field of the JSON that
// describes a part (part_file.h) set to an edge value, the wrong type, or removed, while its
// pixels stay as written, so that their digest still holds and the merge must judge the
// description itself.
#pragma once

#include <string>

#include "tests/fuzz/fuzz_random.h"

namespace mapray::fuzz {

// The part `bytes` with its description (its JSON) edited one to three times, its pixels as
// they were: a number made huge, negative, zero or fractional; a string emptied or lengthened
// to 100,000 characters; an array emptied or grown; a value of another type; a key removed; or
// the format or version of another release. `label` receives what was done; `scratch` is a
// path the copies may use.
std::string forged_part(const std::string& bytes, Random& random, std::string& label,
                        const std::string& scratch);

}  // namespace mapray::fuzz
