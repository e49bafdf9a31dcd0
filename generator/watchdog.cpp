#include "watchdog.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstring>

#include "lua_frontend.h"

namespace ttb {
using namespace GiNaC;

namespace {

char model_file[1024];
const char *volatile stage = "load";
char suspect[1024];
double cpu_seconds = 0;

const size_t SIZE_CUTOFF = 1000000;  // terms counted before "more than"

// Nodes of e written out as a tree (shared subexpressions counted each time),
// stopping at SIZE_CUTOFF; and the deepest nesting of functions.
void measure(const ex &e, size_t &size, int depth, int &deepest) {
  if (size >= SIZE_CUTOFF) return;
  ++size;
  if (is_a<function>(e)) deepest = std::max(deepest, ++depth);
  for (size_t i = 0; i < e.nops() && size < SIZE_CUTOFF; ++i) measure(e.op(i), size, depth, deepest);
}

void say(const char *reason) {
  char msg[4096];
  const char *line = std::strcmp(stage, "load") == 0 ? loading_line() : "";
  int n = line[0] ? std::snprintf(msg, sizeof msg, "ttbgen: %s: %s while loading, at %s\n",
                                  model_file, reason, line)
                  : std::snprintf(msg, sizeof msg, "ttbgen: %s: %s in the %s stage; %s\n",
                                  model_file, reason, stage, suspect);
  if (n > 0) (void)!write(2, msg, size_t(std::min(n, int(sizeof msg) - 1)));
}

void on_cpu_limit(int) {
  char reason[128];
  std::snprintf(reason, sizeof reason, "generation exceeded %g s of CPU time (--max-seconds)",
                cpu_seconds);
  say(reason);
  _exit(1);
}

// The resident memory of this process [MiB] (/proc/self/statm), 0 when unknown.
size_t resident_mib() {
  FILE *f = std::fopen("/proc/self/statm", "r");
  unsigned long size = 0, resident = 0;
  if (f) {
    if (std::fscanf(f, "%lu %lu", &size, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return size_t(resident) * size_t(sysconf(_SC_PAGESIZE)) >> 20;
}

// Checks the resident memory ten times a second (an address-space limit would
// also catch the sanitizers' shadow memory); beyond mib, stops the process.
void watch_memory(size_t mib) {
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (resident_mib() <= mib) continue;
    char reason[128];
    std::snprintf(reason, sizeof reason, "generation needs more than %zu MiB of memory (--max-memory)", mib);
    say(reason);
    _exit(1);
  }
}

}  // namespace

void set_limits(const std::string &file, double seconds, size_t mib) {
  std::snprintf(model_file, sizeof model_file, "%s", file.c_str());
  std::snprintf(suspect, sizeof suspect, "the model may be too large for the limit");
  cpu_seconds = seconds;
  if (seconds > 0) {
    rlim_t s = rlim_t(seconds + 0.999);
    struct rlimit r = {s, s + 5};
    signal(SIGXCPU, on_cpu_limit);
    setrlimit(RLIMIT_CPU, &r);
  }
  if (mib > 0) std::thread(watch_memory, mib).detach();
}

void set_stage(const char *s) { stage = s; }
const char *current_stage() { return stage; }

void suspect_largest(const Model &m) {
  const Contribution *worst = nullptr;
  size_t worst_size = 0;
  int worst_depth = 0;
  for (const Contribution &c : m.contributions) {
    size_t size = 0;
    int depth = 0;
    measure(c.value, size, 0, depth);
    if (!worst || size > worst_size || (size == worst_size && depth > worst_depth))
      worst = &c, worst_size = size, worst_depth = depth;
  }
  if (!worst) return;
  std::snprintf(suspect, sizeof suspect,
                "its largest expression is %s: %s (%s%zu terms written out, functions nested %d deep)",
                worst->where.c_str(), worst->what.c_str(), worst_size >= SIZE_CUTOFF ? "more than " : "",
                worst_size, worst_depth);
}

std::string out_of_memory(size_t mib) {
  return std::string("generation needs more than ") + std::to_string(mib) +
         " MiB of memory (--max-memory) in the " + stage + " stage; " + suspect;
}

}  // namespace ttb
