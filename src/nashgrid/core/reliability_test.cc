// Issue 10 in the core layer: atomic writes onto links, pipes and devices; stale temporaries;
// bounded reads; UTF-8 checks and escaping.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/text.h"

namespace nashgrid {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("nashgrid_core_rel_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
};

// Item 6: a symlink as target was replaced by a regular file; it is written through.
TEST(AtomicFileTargets, SymlinkIsWrittenThrough) {
  TempDir t;
  write_file_atomically(t.dir / "real.txt", "old");
  fs::create_symlink("real.txt", t.dir / "link.txt");
  write_file_atomically(t.dir / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(t.dir / "link.txt"));
  EXPECT_EQ(read_file(t.dir / "real.txt"), "new");
  // A dangling link creates its target.
  fs::create_symlink("later.txt", t.dir / "dangling.txt");
  write_file_atomically(t.dir / "dangling.txt", "made");
  EXPECT_TRUE(fs::is_symlink(t.dir / "dangling.txt"));
  EXPECT_EQ(read_file(t.dir / "later.txt"), "made");
}

// A new file named without a folder (`analyze -o out.json`) in the current directory: the
// link check's "no such file" was taken for a failure to create the folder ''.
TEST(AtomicFileTargets, NewFileWithoutAFolderIsWritten) {
  TempDir t;
  const fs::path before = fs::current_path();
  fs::current_path(t.dir);
  EXPECT_NO_THROW(write_file_atomically("plain.json", "{}\n"));
  EXPECT_NO_THROW(write_file_atomically("plain.json", "[]\n"));  // and replaced
  fs::current_path(before);
  EXPECT_EQ(read_file(t.dir / "plain.json"), "[]\n");
}

// Item 6: `analyze -o /dev/full` replaced the device node by a regular file (rename onto it).
// A FIFO stands in for a device here: it must still be a FIFO afterwards, with the text read
// from it, and /dev/full must give an error and stay a device.
TEST(AtomicFileTargets, PipesAndDevicesAreWrittenInPlace) {
  TempDir t;
  const fs::path fifo = t.dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = read_file(fifo); });
  write_file_atomically(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  int others = 0;
  for (const auto& e : fs::directory_iterator(t.dir)) others += e.path() != fifo;
  EXPECT_EQ(others, 0) << "no temporary left";
  if (fs::exists("/dev/full")) {
    EXPECT_THROW(write_file_atomically("/dev/full", "x"), IoError);
    EXPECT_EQ(fs::status("/dev/full").type(), fs::file_type::character);
  }
  EXPECT_THROW(write_file_atomically(t.dir, "x"), IoError);  // a folder
}

// Item 9: a kill during a checkpoint write left checkpoint.ckpt.tmp.PID.N (14 MB) for good.
TEST(AtomicFileTargets, StaleTemporariesOfDeadWritersAreRemoved) {
  TempDir t;
  // A process id that is certainly dead: a child that has exited and been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::string dead = std::to_string(child), live = std::to_string(::getppid());
  std::ofstream(t.dir / ("checkpoint.ckpt.tmp." + dead + ".0")) << "stale";
  std::ofstream(t.dir / ("summary.json.tmp." + dead + ".12")) << "stale";
  std::ofstream(t.dir / ("q.json.tmp." + live + ".3")) << "a live writer's";
  std::ofstream(t.dir / "notes.tmp.txt") << "not ours";
  std::ofstream(t.dir / "checkpoint.ckpt") << "kept";
  EXPECT_EQ(remove_stale_temporaries(t.dir), 2);
  EXPECT_FALSE(fs::exists(t.dir / ("checkpoint.ckpt.tmp." + dead + ".0")));
  EXPECT_TRUE(fs::exists(t.dir / ("q.json.tmp." + live + ".3")));
  EXPECT_TRUE(fs::exists(t.dir / "notes.tmp.txt"));
  EXPECT_TRUE(fs::exists(t.dir / "checkpoint.ckpt"));
}

// Item 4: reading /dev/zero grew without bound; devices and folders are refused, pipes and
// files are read up to a limit.
TEST(ReadFile, RefusesDevicesFoldersAndOversizedInputs) {
  TempDir t;
  EXPECT_THROW(read_file("/dev/zero"), IoError);
  EXPECT_THROW(read_file(t.dir), IoError);
  write_file_atomically(t.dir / "f.txt", std::string(1000, 'x'));
  EXPECT_EQ(read_file(t.dir / "f.txt").size(), 1000u);
  EXPECT_THROW(read_file(t.dir / "f.txt", 999), IoError);
  const fs::path fifo = t.dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    const std::string chunk(4096, 'z');
    for (int k = 0; k < 64; ++k)
      if (::write(fd, chunk.data(), chunk.size()) < 0) break;  // the reader stops early: EPIPE
    ::close(fd);
  });
  ::signal(SIGPIPE, SIG_IGN);
  try {
    read_file(fifo, 10000);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  writer.join();
}

TEST(Text, Utf8ValidityAndPositions) {
  EXPECT_FALSE(first_invalid_utf8("plain ascii, caf\xc3\xa9, \xe2\x86\x92, \xf0\x9f\xa4\x96"));
  EXPECT_EQ(first_invalid_utf8("ab\xff"), 2u);
  EXPECT_EQ(first_invalid_utf8("\xc3"), 0u);              // truncated
  EXPECT_EQ(first_invalid_utf8("x\xc0\xaf"), 1u);         // overlong
  EXPECT_EQ(first_invalid_utf8("\xed\xa0\x80"), 0u);      // surrogate
  EXPECT_EQ(first_invalid_utf8("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  const auto lc = line_column("one\ntw\xc3\xa9 x", 8);
  EXPECT_EQ(lc.line, 2);
  EXPECT_EQ(lc.column, 4);
  EXPECT_EQ(escape_control(std::string("a\x1b[31mb\0c\n", 10)), "a\\x1b[31mb\\x00c\\n");
}

}  // namespace
}  // namespace nashgrid
