// progress.h: what ttbgen tells a user while a long generation runs.
//
// Every line goes to stderr (stdout carries the final report), one write per
// line, as "ttbgen: [T s] WHAT", T the seconds since progress_start. Nothing
// is printed while the generation has run for less than the threshold (2 s,
// or $TTB_PROGRESS_SECONDS), so a quick generation stays quiet; once it has
// run longer, the lines held so far come out and every later one as it
// comes: each stage says when it ends, with its time and size ("derived 112
// equations in 0.02 s", "compiling 118 KB of C"), and the emit stage tells
// its size as it grows, at most once a second ("emitting: 1.2 MB of C so
// far"; with the threshold 0, every time). After 10 s without a line it
// says which stage is running ("still in the verify stage"). ttb passes
// these lines on from the log of a generation into its cache
// (runtime/app/ttb_registry.c).
#pragma once
#include <cstddef>
#include <string>

namespace ttb {

// Starts the clock and reads the threshold.
void progress_start();

// A stage begins or has ended: "WHAT".
void progress_line(const std::string &what);

// A stage has ended after `seconds`: "WHAT in S s".
void progress_done(const std::string &what, double seconds);

// A stage is under way: "WHAT" (rate-limited as above).
void progress_note(const std::string &what);

// "1.2 MB", "118 KB", "950 bytes".
std::string progress_size(size_t bytes);

}  // namespace ttb
