/* ttb_options.c: the one parser of the commands' options (ttb_options.h). */
#include "ttb_options.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_names.h"

#define MAX_ROWS 64 /* the options of a command, for the suggestion */

static const ttb_option *find(const ttb_option *t, int n, const char *name) {
  int i;
  for (i = 0; i < n; i++)
    if (t[i].name && strcmp(t[i].name, name) == 0) return &t[i];
  return NULL;
}

/* "unknown option --x; did you mean '--y'?", a usage error. */
static int unknown(const ttb_option *t, int n, const char *name) {
  const char *names[MAX_ROWS];
  char tail[TTB_DID_YOU_MEAN_MAX], msg[2 * TTB_DID_YOU_MEAN_MAX];
  int i, k = 0;
  for (i = 0; i < n && k < MAX_ROWS; i++)
    if (t[i].name) names[k++] = t[i].name;
  snprintf(msg, sizeof msg, "unknown option %.200s%s", name,
           ttb_did_you_mean(name, names, k, NULL, tail, sizeof tail));
  return ttb_cli_usage("%s", msg);
}

/* The value of row r given as name. */
static int set(const ttb_option *r, const char *name, const char *value) {
  double v;
  switch (r->kind) {
  case TTB_OPT_STRING:
    *(const char **)r->dest = value;
    return 0;
  case TTB_OPT_NUMBER:
    return ttb_cli_number(name, value, (double *)r->dest) ? TTB_EXIT_USAGE : 0;
  case TTB_OPT_WHOLE:
    if (ttb_cli_number(name, value, &v)) return TTB_EXIT_USAGE;
    if (!(v >= r->lo && v <= r->hi && v == floor(v))) {
      fprintf(stderr, "ttb: %s %s: a whole number from %.15g to %.15g\n(ttb --help for usage)\n",
              name, value, r->lo, r->hi);
      return TTB_EXIT_USAGE;
    }
    *(int *)r->dest = (int)v;
    return 0;
  case TTB_OPT_LIST:
    return ttb_setlist_add((ttb_setlist *)r->dest, value) ? ttb_cli_usage("%s", "out of memory")
                                                          : 0;
  case TTB_OPT_CALL:
    return r->call(r->dest, name, value);
  default: /* flags and text rows take no value */
    return 0;
  }
}

int ttb_options_parse(const ttb_option *t, int n, int argc, char **argv, const char **pos,
                      int npos) {
  int i, given = 0, rc;
  for (i = 0; i < argc; i++) {
    const char *a = argv[i];
    const ttb_option *r;
    if (strncmp(a, "--", 2) != 0) {
      if (given == npos) return ttb_cli_usage("unexpected argument '%s'", a);
      pos[given++] = a;
      continue;
    }
    if (!(r = find(t, n, a))) return unknown(t, n, a);
    if (r->seen) *r->seen = 1;
    if (r->kind == TTB_OPT_FLAG) {
      *(int *)r->dest = 1;
      continue;
    }
    if (i + 1 >= argc) return ttb_cli_usage("option %s needs a value", a);
    if ((rc = set(r, a, argv[++i]))) return rc;
  }
  return 0;
}

int ttb_options_help(int argc, char **argv, const char *head, const ttb_option *t, int n,
                     const char *tail) {
  int i;
  for (i = 0; i < argc; i++)
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) break;
  if (i == argc) return 0;
  if (head) fputs(head, stdout);
  for (i = 0; i < n; i++)
    if (t[i].help) fputs(t[i].help, stdout);
  if (tail) fputs(tail, stdout);
  return 1;
}
