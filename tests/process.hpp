// Running the vibropiston program from tests: with a captured stderr and exit code, or in
// the background (to be killed or signalled).
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace vp::test {

struct Result {
  int code;         // exit code, -1 if it did not exit normally
  std::string err;  // its stderr
};

// `vibropiston ARGS` through the shell, stdout discarded (kept too, before stderr's lines,
// with keep_stdout).
inline Result vibropiston(const std::string& args, bool keep_stdout = false) {
  const std::string cmd = std::string(VIBROPISTON_BINARY) + " " + args + (keep_stdout ? " 2>&1" : " 2>&1 >/dev/null");
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// `vibropiston ARGS...` in the background, output discarded.
inline pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(VIBROPISTON_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(VIBROPISTON_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Its exit code, or 128 + the signal that ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

inline int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace vp::test
