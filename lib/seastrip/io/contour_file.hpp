#pragma once
// A section contour file for `seastrip section --contour`: lines "y z" [m]
// ('#' starts a comment), either the port half from the keel on the
// centreplane (y = 0) up to the waterline (z = 0), or the whole wetted
// contour from the starboard to the port waterline.

#include <filesystem>
#include <string>

#include "seastrip/geometry/section.hpp"

namespace seastrip::io {

// Throws InputError naming `source` and the line (or the contour as a whole).
Section parse_contour(const std::string& text, const std::string& source);
Section read_contour_file(const std::filesystem::path& path);

}  // namespace seastrip::io
