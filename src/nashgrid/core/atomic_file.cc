#include "nashgrid/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include "nashgrid/core/distributed.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

// Writes all of `content` to fd; false with errno set on failure.
bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Runs `produce`, writing its pieces to fd; after a failed write the remaining pieces are
// skipped (produce still runs to its end). Returns 0, or the errno of the failed write.
// An exception of `produce` goes on (the caller closes fd).
int write_pieces(int fd, const std::function<void(const PieceWriter&)>& produce) {
  int err = 0;
  produce([&](std::string_view piece) {
    if (err == 0 && !write_all(fd, piece)) err = errno != 0 ? errno : EIO;
  });
  return err;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  write_file_atomically_in_pieces(path, [content](const PieceWriter& write) { write(content); });
}

void write_file_atomically_in_pieces(const std::filesystem::path& path,
                                     const std::function<void(const PieceWriter&)>& produce) {
  if (world().rank() != 0) return;  // under mpirun every rank holds the result; rank 0 writes it
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // through links
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (fs::is_directory(st)) throw IoError("cannot write '" + path.string() + "': it is a folder");
    // A device or a pipe (/dev/stdout, /dev/full, a FIFO): written in place, never renamed over
    // (which would replace the device node by a regular file).
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw IoError("cannot write '" + path.string() + "': " + std::strerror(errno));
    int err = 0;
    try {
      err = write_pieces(fd, produce);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0 || err != 0)
      throw IoError("cannot write '" + path.string() + "': " + std::strerror(err != 0 ? err : errno));
    return;
  }
  // A symlink is written through (the file it points to replaced, the link kept).
  fs::path target = path;
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    const fs::path to = fs::read_symlink(target, ec);
    if (ec || hops == 40) throw IoError("cannot resolve the link '" + path.string() + "'");
    target = to.is_absolute() ? to : target.parent_path() / to;
  }
  ec.clear();  // symlink_status of a file not there yet leaves ENOENT in it
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw IoError("cannot create folder '" + target.parent_path().string() + "': " + ec.message());
  static std::atomic<unsigned> counter{0};
  fs::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot write '" + path.string() + "': " + std::strerror(errno));
  int err = 0;
  try {
    err = write_pieces(fd, produce);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (err != 0) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + path.string() + "': " + std::strerror(err));
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + path.string() + "': " + std::strerror(errno));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int rename_err = errno;
    ::unlink(tmp.c_str());
    throw IoError("cannot rename into '" + path.string() + "': " + std::strerror(rename_err));
  }
}

void append_file_durably(const std::filesystem::path& path, std::string_view content) {
  if (world().rank() != 0) return;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | O_APPEND, 0644);
  if (fd < 0) throw IoError("cannot append to '" + path.string() + "': " + std::strerror(errno));
  if (!write_all(fd, content)) {
    const int err = errno;
    ::close(fd);
    throw IoError("cannot append to '" + path.string() + "': " + std::strerror(err));
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw IoError("cannot flush '" + path.string() + "': " + std::strerror(errno));
}

int remove_stale_temporaries(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    // NAME.tmp.PID.N, as write_file_atomically names its temporaries.
    const auto t = name.rfind(".tmp.");
    if (t == std::string::npos) continue;
    const std::string rest = name.substr(t + 5);
    const auto dot = rest.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == rest.size()) continue;
    const std::string pid_text = rest.substr(0, dot), n_text = rest.substr(dot + 1);
    if (pid_text.find_first_not_of("0123456789") != std::string::npos ||
        n_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9)
      continue;
    const long pid = std::stol(pid_text);
    // A live writer's temporary is left alone (kill(pid, 0) fails with ESRCH for a dead one).
    if (pid == ::getpid() || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      if (it->is_regular_file(ec) && fs::remove(it->path(), ec)) ++removed;
    }
  }
  return removed;
}

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot read '" + path.string() + "': " + std::strerror(errno));
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw IoError("cannot read '" + path.string() + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw IoError("cannot read '" + path.string() + "': it is a folder");
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    throw IoError("cannot read '" + path.string() + "': not a regular file or a pipe");
  const std::string too_large = "cannot read '" + path.string() + "': larger than " +
                                std::to_string(max_bytes >> 20) + " MiB (the limit of an input)";
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw IoError(too_large);
  std::string out;
  if (S_ISREG(st.st_mode)) out.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot read '" + path.string() + "': " + std::strerror(errno));
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > max_bytes) throw IoError(too_large);
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace nashgrid
