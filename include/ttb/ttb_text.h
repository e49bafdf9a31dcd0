/*
 * ttb_text.h: text that came from a user's file (a name, a unit, a path)
 * on its way to a person: the terminal, a message, a report.
 *
 * A control byte (below 0x20, or 0x7f) in such text can move a terminal's
 * cursor, ring its bell, set its title or end a line of a script; these
 * functions find them and show them as \xHH. What turns user text into C
 * (ttbgen's c_string), into gnuplot (ttb_gnuplot_string), into Markdown
 * or HTML (the check report's md_*) and into a CSV field (ttb_text_csv) is
 * one function each, built on these.
 */
#ifndef TTB_TEXT_H
#define TTB_TEXT_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* 1 when s holds a control byte (below 0x20, or 0x7f), else 0; with
   newlines = 1, '\n' is not counted (the line breaks of a message). */
int ttb_text_has_control(const char *s, int newlines);

/* s into out (n bytes, n >= 8) with each control byte and each backslash
   written \xHH (a newline too unless newlines = 1), cut with "..." when it
   does not fit. Returns out. */
char *ttb_text_shown(char *out, size_t n, const char *s, int newlines);

/* s as one field of a CSV file (RFC 4180): in double quotes, a quote
   doubled, each control byte and backslash \xHH as ttb_text_shown writes
   them, so that a comma, quote or line break in a path or label can neither
   split the field nor start a row. */
void ttb_text_csv(FILE *fp, const char *s);

#ifdef __cplusplus
}
#endif
#endif
