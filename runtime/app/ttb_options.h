/*
 * ttb_options.h: the one parser of the ttb commands' options. A command
 * describes its options in a table, a row each: the name, the kind of value,
 * where it goes and its lines of the usage text. ttb_options_parse walks the
 * command line once against the table:
 *
 *   --name VALUE        a value option (the next argument is its value, even
 *                       when it begins with '-': a negative number)
 *   --name              a flag
 *   WORD                a positional argument (a model, a bridge file), as
 *                       many as the command takes
 *
 * and reports every mistake as a usage error (exit 2, TTB_EXIT_USAGE) naming
 * the option: an unknown one with the closest name ("unknown option --dtt;
 * did you mean '--dt'?", ttb_did_you_mean), a value missing ("option --dt
 * needs a value"), a number that is not one ("--dt expects a number, got
 * 'x'", ttb_number: decimal only), a whole number out of its range ("--threads
 * 0: a whole number from 1 to 256"). ttb_options_help prints the usage text
 * from the same table, so that --help lists exactly the options parsed.
 */
#ifndef TTB_OPTIONS_H
#define TTB_OPTIONS_H

typedef enum ttb_option_kind {
  TTB_OPT_FLAG,   /* no value: *(int *)dest = 1 */
  TTB_OPT_STRING, /* *(const char **)dest = the value (the last one given) */
  TTB_OPT_NUMBER, /* *(double *)dest = the value, a finite decimal number */
  TTB_OPT_WHOLE,  /* *(int *)dest = the value, a whole number from lo to hi */
  TTB_OPT_LIST,   /* repeatable: the value added to the ttb_setlist *dest (ttb_cli.h) */
  TTB_OPT_CALL,   /* call(dest, name, value): 0, or the exit status with its message printed */
  TTB_OPT_TEXT    /* no option: help is a line of the usage text between options */
} ttb_option_kind;

typedef struct ttb_option {
  const char *name; /* "--out"; NULL for TTB_OPT_TEXT */
  ttb_option_kind kind;
  void *dest;
  const char *help; /* its lines of the usage text; NULL when the row before covers it */
  int (*call)(void *dest, const char *name, const char *value); /* TTB_OPT_CALL */
  double lo, hi;    /* TTB_OPT_WHOLE */
  int *seen;        /* when not NULL, set to 1 when the option is given */
} ttb_option;

/* The rows, one macro a kind (help last: its lines of the usage text). */
#define TTB_OPTION_FLAG(name, dest, help) {name, TTB_OPT_FLAG, dest, help, NULL, 0, 0, NULL}
#define TTB_OPTION_STRING(name, dest, help) {name, TTB_OPT_STRING, dest, help, NULL, 0, 0, NULL}
#define TTB_OPTION_NUMBER(name, dest, help) {name, TTB_OPT_NUMBER, dest, help, NULL, 0, 0, NULL}
#define TTB_OPTION_WHOLE(name, dest, lo, hi, help) \
  {name, TTB_OPT_WHOLE, dest, help, NULL, lo, hi, NULL}
#define TTB_OPTION_LIST(name, dest, help) {name, TTB_OPT_LIST, dest, help, NULL, 0, 0, NULL}
#define TTB_OPTION_CALL(name, dest, call, help) {name, TTB_OPT_CALL, dest, help, call, 0, 0, NULL}
#define TTB_OPTION_CALL_SEEN(name, dest, call, seen, help) \
  {name, TTB_OPT_CALL, dest, help, call, 0, 0, seen}
#define TTB_OPTION_TEXT(help) {NULL, TTB_OPT_TEXT, NULL, help, NULL, 0, 0, NULL}

/* Parses argv[0..argc) against the rows t[0..n): the options into their
   destinations, the positional arguments into pos[0..npos) (left as they are
   when fewer are given; one more is "unexpected argument 'W'"). 0, or the
   exit status with the message printed (TTB_EXIT_USAGE for a usage error,
   what a TTB_OPT_CALL row returned). */
int ttb_options_parse(const ttb_option *t, int n, int argc, char **argv, const char **pos,
                      int npos);

/* When argv[0..argc) holds --help or -h: prints head, every row's help and
   tail (either may be NULL) to stdout and returns 1; else 0. */
int ttb_options_help(int argc, char **argv, const char *head, const ttb_option *t, int n,
                     const char *tail);

/* The rows of a table t: ttb_options_parse(t, TTB_OPTIONS(t), ...). */
#define TTB_OPTIONS(t) ((int)(sizeof(t) / sizeof((t)[0])))

#endif
