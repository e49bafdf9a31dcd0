/* ttb_number.c: decimal numbers from text and into text (ttb_number.h). */
#include "ttb_number.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

double ttb_strtod(const char *s, char **end) {
  const char *p = s;
  while (isspace((unsigned char)*p)) p++;
  if (*p == '+' || *p == '-') p++;
  if (*p == '.') p++;
  if (!isdigit((unsigned char)*p) || (p[0] == '0' && (p[1] == 'x' || p[1] == 'X'))) {
    *end = (char *)s;
    return 0.0;
  }
  return strtod(s, end);
}

int ttb_number(const char *s, double *v) {
  char *end;
  errno = 0;
  *v = ttb_strtod(s, &end);
  if (end == s || *end != '\0' || !isfinite(*v)) return -1;
  return errno == ERANGE && *v == 0.0 ? -1 : 0; /* a nonzero number underflowed */
}

const char *ttb_number_text(double x, char *buf, size_t size) {
  int digits;
  for (digits = 15; digits < 17; digits++) {
    snprintf(buf, size, "%.*g", digits, x);
    if (strtod(buf, NULL) == x) return buf;
  }
  snprintf(buf, size, "%.17g", x);
  return buf;
}
