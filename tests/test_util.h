/*
 * test_util.h: assertion macros for the runtime tests. Each failed check
 * prints file:line and both values; a test program returns non-zero when any
 * check failed.
 */
#ifndef TEST_UTIL_H
#define TEST_UTIL_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int test_checks, test_failures;

#define TEST_FAIL_(...)                                                                     \
  do {                                                                                      \
    test_failures++;                                                                        \
    fprintf(stderr, "%s:%d: ", __FILE__, __LINE__);                                         \
    fprintf(stderr, __VA_ARGS__);                                                           \
    fputc('\n', stderr);                                                                    \
  } while (0)

#define CHECK(c)                                                                            \
  do {                                                                                      \
    test_checks++;                                                                          \
    if (!(c)) TEST_FAIL_("CHECK(%s) failed", #c);                                           \
  } while (0)

#define CHECK_INT(a, b)                                                                     \
  do {                                                                                      \
    long a_ = (long)(a), b_ = (long)(b);                                                    \
    test_checks++;                                                                          \
    if (a_ != b_) TEST_FAIL_("%s = %ld, expected %s = %ld", #a, a_, #b, b_);                \
  } while (0)

/* |a - b| <= tol */
#define CHECK_NEAR(a, b, tol)                                                               \
  do {                                                                                      \
    double a_ = (a), b_ = (b), t_ = (tol);                                                  \
    test_checks++;                                                                          \
    if (!(fabs(a_ - b_) <= t_))                                                             \
      TEST_FAIL_("%s = %.17g, %s = %.17g: |difference| %.3g > %.3g", #a, a_, #b, b_,        \
                 fabs(a_ - b_), t_);                                                        \
  } while (0)

/* lo <= x <= hi */
#define CHECK_BETWEEN(x, lo, hi)                                                            \
  do {                                                                                      \
    double x_ = (x), l_ = (lo), h_ = (hi);                                                  \
    test_checks++;                                                                          \
    if (!(x_ >= l_ && x_ <= h_))                                                            \
      TEST_FAIL_("%s = %.17g, expected in [%s, %s] = [%.17g, %.17g]", #x, x_, #lo, #hi, l_, \
                 h_);                                                                       \
  } while (0)

/* strstr(hay, needle) != NULL */
#define CHECK_CONTAINS(hay, needle)                                                         \
  do {                                                                                      \
    const char *h_ = (hay), *n_ = (needle);                                                 \
    test_checks++;                                                                          \
    if (!strstr(h_, n_)) TEST_FAIL_("%s = \"%s\"\n  does not contain \"%s\"", #hay, h_, n_); \
  } while (0)

static int test_report(const char *name) {
  fprintf(stderr, "%s: %d checks, %d failed\n", name, test_checks, test_failures);
  return test_failures != 0;
}

#endif
