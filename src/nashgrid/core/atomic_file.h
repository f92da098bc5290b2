// Outputs are written atomically: into a temporary file beside the target, flushed, then
// renamed over it, so a reader (or a killed run) never sees half a file. Under mpirun only rank 0
// of world() writes (core/distributed.h): the other ranks hold the same results.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string_view>

namespace nashgrid {

// Writes `content` to `path` atomically, creating parent folders. Throws IoError. A symlink is
// resolved first (the file it points to is replaced, the link kept); a device or a pipe
// (/dev/stdout, /dev/full, a FIFO) is written in place, since renaming over it would replace
// the node; a folder is refused.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The same for content made in pieces: `produce` hands each piece, in order, to the function
// it is given, which writes it out (so a file of many megabytes is never held whole). If
// `produce` throws, the target is left as it was and the exception goes on.
using PieceWriter = std::function<void(std::string_view)>;
void write_file_atomically_in_pieces(const std::filesystem::path& path,
                                     const std::function<void(const PieceWriter&)>& produce);

// Appends `content` to `path` (created if absent) and flushes it to disk (fsync) before
// returning: for journals whose readers tolerate a partial last record. Throws IoError.
void append_file_durably(const std::filesystem::path& path, std::string_view content);

// Removes the temporaries NAME.tmp.PID.N that a killed writer left in `dir` (those of live
// processes other than this one are kept). Returns how many were removed.
int remove_stale_temporaries(const std::filesystem::path& dir);

// Inputs larger than this are refused (a typo such as `solve /dev/zero` must not read forever).
inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;

// Reads a whole file: a regular file, or a pipe (`<(...)`, /dev/stdin) read up to the limit.
// Folders, devices (/dev/zero, /dev/urandom) and sockets are refused; so is anything longer
// than max_bytes. Throws IoError naming the path.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxInputBytes);

}  // namespace nashgrid
