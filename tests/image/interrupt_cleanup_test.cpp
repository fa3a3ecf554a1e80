// SIGINT or SIGTERM in the middle of writeFileAtomically: the child process
// below is interrupted while its writer holds a half-written temporary; the
// handler must delete the temporary, say so, and end the process by that signal.
#include "engine/image/interrupt_cleanup.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/image/atomic_file.h"
#include "tests/image/temp_folder.h"

namespace spec::image {
namespace {

using test::TempFolder;

struct ChildEnd {
  int status = 0;
  std::string err;
};

// Forks a child that installs the handlers and writes `target`, raising
// `signal` once half the content is in the temporary; returns how it ended.
ChildEnd interruptedWrite(const std::string& target, int signal) {
  int errPipe[2];
  if (::pipe(errPipe) != 0) ADD_FAILURE() << "pipe";
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(errPipe[1], STDERR_FILENO);
    try {
      installInterruptCleanup("writer");
      writeFileAtomically(target, [&](const std::string& temporary) {
        std::ofstream(temporary) << "half writ";
        ::kill(::getpid(), signal);
      });
    } catch (...) {
      ::_exit(3);  // never back into the test runner from the child
    }
    ::_exit(0);  // the signal must end the child before this
  }
  ::close(errPipe[1]);
  ChildEnd end;
  ::waitpid(child, &end.status, 0);
  char buffer[512];
  ssize_t n = 0;
  while ((n = ::read(errPipe[0], buffer, sizeof(buffer))) > 0) end.err.append(buffer, size_t(n));
  ::close(errPipe[0]);
  return end;
}

TEST(InterruptCleanup, SigtermMidWriteRemovesTheTemporaryAndEndsBySigterm) {
  TempFolder folder;
  const ChildEnd end = interruptedWrite(folder.file("picture.exr"), SIGTERM);
  ASSERT_TRUE(WIFSIGNALED(end.status)) << "exited normally with " << WEXITSTATUS(end.status);
  EXPECT_EQ(WTERMSIG(end.status), SIGTERM);
  EXPECT_EQ(end.err, "writer: interrupted by SIGTERM (no partial output is left)\n");
  EXPECT_TRUE(folder.entries().empty());
}

TEST(InterruptCleanup, SigintMidWriteKeepsThePreviousFile) {
  TempFolder folder;
  const std::string target = folder.file("rows.csv");
  std::ofstream(target) << "old";
  const ChildEnd end = interruptedWrite(target, SIGINT);
  ASSERT_TRUE(WIFSIGNALED(end.status)) << "exited normally with " << WEXITSTATUS(end.status);
  EXPECT_EQ(WTERMSIG(end.status), SIGINT);
  EXPECT_NE(end.err.find("interrupted by SIGINT"), std::string::npos) << end.err;
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"rows.csv"});
  std::ifstream in(target);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "old");
}

}  // namespace
}  // namespace spec::image
