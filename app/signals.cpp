#include "app/signals.hpp"

#include <unistd.h>

#include <csignal>

namespace vp::cli {

namespace {
std::atomic<int> g_stop{0};
extern "C" void on_signal(int signo) {
  if (g_stop.exchange(signo) != 0) _exit(128 + signo);
}
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

const std::atomic<int>* stop_flag() {
  return &g_stop;
}

}  // namespace vp::cli
