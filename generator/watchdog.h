// watchdog.h: the generator's overall limits, so that no model file can keep it
// running or exhaust the machine: CPU time (setrlimit) and resident memory (a
// thread that watches it). When one
// is reached, ttbgen stops with a message naming the model file, the stage it
// was in and the line most likely to blame: while loading, the line running;
// later, the largest contribution of the model file (an expression that grows
// without bound, e.g. functions nested inside functions, shows there).
#pragma once
#include <cstddef>
#include <string>

#include "model.h"

namespace ttb {

// Caps CPU time at seconds and resident memory at mib MiB (0: no cap).
void set_limits(const std::string &model_file, double seconds, size_t mib);

// The stage running now ("load", "derive", "emit", "verify").
void set_stage(const char *stage);
const char *current_stage();

// After loading: remembers the largest contribution of m as the suspect.
void suspect_largest(const Model &m);

// The message for memory running out in the current stage.
std::string out_of_memory(size_t mib);

}  // namespace ttb
