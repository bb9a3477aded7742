// Output files and termination signals: SIGTERM or SIGINT while an output is
// staged removes its hidden temporary, and the process still dies of the signal.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include "seastrip/io/staged_files.hpp"
#include "seastrip/io/staged_signals.hpp"
#include "temp_dir.hpp"

namespace seastrip::io {
namespace {

using testing::TempDir;

int files_in(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(TerminationSignals, RemoveStagedTemporaries) {
  for (const int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(sig);
    TempDir dir;
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      remove_temporaries_on_termination_signals();
      StagedFiles files;
      files.stage(dir / "result.json", "{}");
      files.stage(dir / "result.csv", "a,b\n");
      if (files_in(dir.path()) != 2) _exit(3);  // both temporaries exist before the signal
      std::raise(sig);
      _exit(4);  // not reached: the signal's default action ends the process
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(files_in(dir.path()), 0) << "a temporary (or a target) was left behind";
  }
}

}  // namespace
}  // namespace seastrip::io
