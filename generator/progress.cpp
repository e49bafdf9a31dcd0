#include "progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include "watchdog.h"

namespace ttb {

namespace {

using Clock = std::chrono::steady_clock;

const double QUIET = 10;  // s without a line before "still in the ... stage"

struct Held {
  std::string line;
  bool note;
};

// Guards all below: the main thread and the heartbeat write. The heartbeat
// runs on while the program exits, so what it reads is never destroyed.
std::mutex &mu = *new std::mutex;
Clock::time_point t0 = Clock::now();
double threshold = 2, last_note = -1, last_line = 0;
bool open = false;                            // the threshold has passed: lines are written
std::vector<Held> &held = *new std::vector<Held>;  // the lines before it (of the notes only the latest)

double elapsed() { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void write_line(const std::string &line) { (void)!write(2, line.data(), line.size()); }

// Writes "ttbgen: [T s] WHAT" past the threshold, else holds it; passing the
// threshold writes what was held first. With mu held.
void say(const std::string &what, double now, bool note) {
  char stamp[64];
  std::snprintf(stamp, sizeof stamp, "ttbgen: [%.1f s] ", now);
  std::string line = stamp + what.substr(0, 900) + "\n";
  if (!open && now < threshold) {
    if (note && !held.empty() && held.back().note) held.back().line = line;
    else held.push_back({line, note});
    return;
  }
  if (!open)
    for (const Held &h : held) write_line(h.line);
  open = true, held.clear();
  write_line(line);
  last_line = now;
}

// Once a second: the held lines when the threshold passes in a silent stage,
// and which stage runs after QUIET seconds without a line.
void heartbeat() {
  for (;;) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    std::lock_guard<std::mutex> lock(mu);
    double now = elapsed();
    if (!open && now >= threshold && !held.empty()) {
      for (const Held &h : held) write_line(h.line);
      open = true, held.clear(), last_line = now;
    } else if (open && now - last_line >= QUIET) {
      say(std::string("still in the ") + current_stage() + " stage", now, false);
    }
  }
}

}  // namespace

void progress_start() {
  std::lock_guard<std::mutex> lock(mu);
  t0 = Clock::now();
  const char *v = std::getenv("TTB_PROGRESS_SECONDS");
  char *end;
  double d = v && *v ? std::strtod(v, &end) : 2;
  threshold = v && *v && !*end && d >= 0 && d <= 1e9 ? d : 2;
  std::thread(heartbeat).detach();
}

void progress_line(const std::string &what) {
  std::lock_guard<std::mutex> lock(mu);
  say(what, elapsed(), false);
}

void progress_done(const std::string &what, double seconds) {
  char s[64];
  std::snprintf(s, sizeof s, " in %.2f s", seconds);
  progress_line(what + s);
}

void progress_note(const std::string &what) {
  std::lock_guard<std::mutex> lock(mu);
  double now = elapsed();
  if (open && threshold > 0 && last_note >= 0 && now - last_note < 1) return;
  last_note = now;
  say(what, now, true);
}

std::string progress_size(size_t bytes) {
  char s[64];
  if (bytes >= 1000000) std::snprintf(s, sizeof s, "%.1f MB", bytes / 1e6);
  else if (bytes >= 1000) std::snprintf(s, sizeof s, "%zu KB", (bytes + 500) / 1000);
  else std::snprintf(s, sizeof s, "%zu bytes", bytes);
  return s;
}

}  // namespace ttb
