/*
 * ttb_number.h: reading a decimal number from the text of a file or a
 * command line, the one parser behind every number ttb reads as text, and
 * writing one that reads back as itself.
 */
#ifndef TTB_NUMBER_H
#define TTB_NUMBER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* strtod(s, end) for the decimal notation only (digits, a point, an
   exponent, an optional sign and leading blanks): a hexadecimal number
   ("0x10", which strtod reads as 16), "inf" and "nan" are no number, *end =
   s and 0 is returned, so that a table or option holding one is refused
   rather than read in another notation than its reader meant. */
double ttb_strtod(const char *s, char **end);

/* The whole of s as a finite decimal number into *v: 0, or -1 when s is
   empty, holds more, is not decimal (ttb_strtod), overflows, or underflows
   to zero. A small number that rounds to a subnormal double (1e-308) is a
   number: strtod's ERANGE is no error then. */
int ttb_number(const char *s, double *v);

/* x in the fewest significant digits, 15 to 17, that read back as x, into
   buf (size bytes), which is returned. */
const char *ttb_number_text(double x, char *buf, size_t size);

#ifdef __cplusplus
}
#endif
#endif
