// Part files whose description is forged, for the fuzz driver: one field of the JSON that
// describes a part (part_file.h) set to an edge value, the wrong type, or removed, while its
// pixels stay as written, so that their digest still holds and the merge must judge the
// description itself.
#pragma once

#include <string>

#include "tests/fuzz/fuzz_random.h"

namespace mapray::fuzz {

// `description` (a part's JSON) with one to three edits: a number made huge, negative, zero or
// fractional; a string emptied or lengthened to 100,000 characters; an array emptied or grown;
// a value of another type; a key removed; the format or version of another release. `label`
// receives what was done.
std::string forged_description(const std::string& description, Random& random,
                               std::string& label);

// The part `bytes` rewritten with `description` in place of its own, its pixels as they were;
// `scratch` is a path the copies may use.
std::string with_description(const std::string& bytes, const std::string& description,
                             const std::string& scratch);

// The description of the part `bytes` (written to `scratch` to be read).
std::string part_description(const std::string& bytes, const std::string& scratch);

}  // namespace mapray::fuzz
