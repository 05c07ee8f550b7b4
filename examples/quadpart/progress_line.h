// One updating progress line on stderr, shown only when stderr is a terminal (isatty):
// redirected output gets no progress text at all (doc/command_line.md, "Progress").
// The environment variable QUADPART_PROGRESS=always shows it anyway (tests, logs),
// QUADPART_PROGRESS=never never.
#ifndef QUADPART_CLI_PROGRESS_LINE_H
#define QUADPART_CLI_PROGRESS_LINE_H

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace cli {

class Progress_line {
public:
  Progress_line() {
    const char* env = std::getenv("QUADPART_PROGRESS");
    const std::string mode = env ? env : "";
    enabled_ = mode == "always" ? true : mode == "never" ? false : isatty(STDERR_FILENO) == 1;
  }
  ~Progress_line() { clear(); }
  Progress_line(const Progress_line&) = delete;
  Progress_line& operator=(const Progress_line&) = delete;

  bool enabled() const { return enabled_; }

  //! Replaces the line with `text` (at most ten updates a second unless `force`).
  void show(const std::string& text, bool force = true) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && shown_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    std::string t = text.size() > 100 ? text.substr(0, 100) : text;
    std::fprintf(stderr, "\r\033[K%s", t.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  //! Removes the line (before other output).
  void clear() {
    if (!enabled_ || !shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

private:
  bool enabled_ = false;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

//! A pipeline visitor (pipeline/pipeline.h) that shows the running stage and its
//! progress events (progress.h) on a `Progress_line`.
template <typename Event, typename State, typename Record>
struct Progress_visitor_t {
  Progress_line* line;
  bool stage_started(const char* name, const State&) {
    line->show(std::string("quadpart: ") + name + " ...");
    return true;
  }
  void stage_finished(const Record&, const State&) {}
  void progress(const Event& e) { line->show("quadpart: " + e.stage + ": " + e.detail, false); }
};

} // namespace cli

#endif
