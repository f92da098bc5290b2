// For the command tests: runs the built `nashgrid` (NASHGRID_BINARY) through the shell, so
// that the arguments may quote, redirect and pipe, under a time limit, and returns its exit
// code and output. Not part of the library.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace nashgrid::test {

struct CommandRun {
  int code = -1;    // the exit code; 124 when the time limit ended the run, -1 when it could not start
  std::string out;  // stdout (with Streams::kMerged: stdout and stderr interleaved)
  std::string err;  // stderr, with Streams::kSeparate only
};

enum class Streams {
  kMerged,      // stderr into stdout
  kSeparate,    // stdout and stderr apart
  kStdoutOnly,  // stderr discarded
  kAsGiven,     // the arguments redirect the streams themselves
};

inline std::string read_whole(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `nashgrid ARGS`, from the directory `cwd` (empty: this one).
inline CommandRun run_nashgrid(const std::string& args, Streams streams = Streams::kMerged, int seconds = 600,
                               const std::string& cwd = "") {
  static int counter = 0;
  const auto err_file =
      std::filesystem::temp_directory_path() /
      ("nashgrid_command_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + "timeout " + std::to_string(seconds) +
                    " '" + NASHGRID_BINARY + "' " + args;
  switch (streams) {
    case Streams::kMerged:
      cmd += " 2>&1";
      break;
    case Streams::kSeparate:
      cmd += " 2>'" + err_file.string() + "'";
      break;
    case Streams::kStdoutOnly:
      cmd += " 2>/dev/null";
      break;
    case Streams::kAsGiven:
      break;
  }
  CommandRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::size_t k = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), k);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (streams == Streams::kSeparate) {
    r.err = read_whole(err_file);
    std::filesystem::remove(err_file);
  }
  return r;
}

}  // namespace nashgrid::test
