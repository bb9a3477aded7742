#pragma once
// Output files are written to a temporary name beside the target and renamed
// into place, so a failure never leaves a half-written file (brief: "Bad input").

#include <filesystem>
#include <string_view>

namespace seastrip::io {

// Writes `content` to `path` atomically. Throws InputError naming the path when
// the directory does not exist or is not writable.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace seastrip::io
