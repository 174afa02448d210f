// Temporaries go away on every path out: committed, destroyed by an exception, or the process
// ended by a signal while one is being written.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "renderer/core/errors.h"
#include "renderer/core/temporary_file.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

namespace fs = std::filesystem;

void touch(const std::string& path) {
  std::ofstream(path) << "partial";
}

TEST(TemporaryFile, CommitRenamesAndDestructionRemoves) {
  const fs::path dir = test::temp_dir("temporary");
  {
    TemporaryFile kept((dir / "a.tmp").string());
    touch(kept.path());
    kept.commit((dir / "a").string());
  }
  EXPECT_TRUE(fs::exists(dir / "a"));
  EXPECT_FALSE(fs::exists(dir / "a.tmp"));
  {
    TemporaryFile dropped((dir / "b.tmp").string());
    touch(dropped.path());
  }
  EXPECT_FALSE(fs::exists(dir / "b.tmp"));
  // A commit that cannot rename throws and still removes the temporary.
  test::write_file(dir / "file", "");
  {
    TemporaryFile failed((dir / "c.tmp").string());
    touch(failed.path());
    EXPECT_THROW(failed.commit((dir / "file/c").string()), IoError);
  }
  EXPECT_FALSE(fs::exists(dir / "c.tmp"));
}

TEST(TemporaryFile, ASignalRemovesItAndStillEndsTheProcess) {
  const fs::path dir = test::temp_dir("temporary-signal");
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    const std::string path = (dir / ("t" + std::to_string(signal_number))).string();
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      install_interrupt_cleanup();
      TemporaryFile temporary(path);
      touch(path);
      std::raise(signal_number);
      _exit(0);  // not reached: the signal ends the process
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << signal_number;
    EXPECT_FALSE(fs::exists(path)) << signal_number;
  }
}

// `nohup` and scripts' background jobs ignore SIGHUP or SIGINT: that stays so.
TEST(TemporaryFile, AnIgnoredSignalStaysIgnored) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGHUP, SIG_IGN);
    install_interrupt_cleanup();
    std::raise(SIGHUP);
    _exit(7);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 7);
}

TEST(OutputGroup, NothingAppearsUntilEveryFileIsWritten) {
  const fs::path dir = test::temp_dir("output-group");
  {
    OutputGroup group;
    touch(group.add((dir / "image.exr").string()));
    const fs::path lod = group.add((dir / "lod.png").string());
    EXPECT_EQ(lod.extension(), ".png");
    EXPECT_EQ(lod.filename().string().rfind("lod.", 0), 0u);
    EXPECT_NE(lod.filename(), "lod.png");
    // The second is never written: the group is dropped, and neither file appears.
  }
  EXPECT_TRUE(fs::is_empty(dir));
  OutputGroup group;
  touch(group.add((dir / "image.exr").string()));
  touch(group.add((dir / "lod.png").string()));
  group.commit();
  EXPECT_TRUE(fs::exists(dir / "image.exr"));
  EXPECT_TRUE(fs::exists(dir / "lod.png"));
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2u);  // no temporary left
}

}  // namespace
}  // namespace mapray
