// Outputs are written atomically: into a temporary file beside the target, flushed, then
// renamed over it, so a reader (or a killed run) never sees half a file.
#pragma once

#include <filesystem>
#include <string_view>

namespace nashgrid {

// Writes `content` to `path` atomically, creating parent folders. Throws IoError.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file. Throws IoError naming the path.
std::string read_file(const std::filesystem::path& path);

}  // namespace nashgrid
