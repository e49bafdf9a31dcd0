/*
 * test_options.c: the one parser of the commands' options (ttb_options.h)
 * against a table of every kind of row and command lines whose results are
 * written out by hand: each value in its destination, a flag set, a list in
 * order, a value that begins with '-' taken as a value, the positional
 * arguments; and each mistake's exit status and message as the user reads it
 * (stderr captured): an unknown option with the closest name, a missing
 * value, a number that is not decimal, a whole number out of range or not
 * whole, one positional argument too many. --help prints the head, the rows'
 * lines in table order and the tail, byte for byte.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"
#include "ttb_cli.h"
#include "ttb_options.h"

typedef struct dest {
  int flag, whole, called, seen;
  const char *string, *called_with;
  double number;
  ttb_setlist list;
} dest;

/* The row of --call: its value kept; "refuse" answered with status 7. */
static int call(void *d, const char *name, const char *value) {
  dest *o = d;
  (void)name;
  o->called++;
  o->called_with = value;
  return strcmp(value, "refuse") == 0 ? 7 : 0;
}

/* Runs the parser over argv with stream fd (1 or 2) captured into out. */
static int captured(int fd, const ttb_option *t, int n, int argc, char **argv, const char **pos,
                    int npos, int help, char *out, size_t size) {
  FILE *tmp = tmpfile(), *stream = fd == 1 ? stdout : stderr;
  int saved, rc;
  size_t got;
  fflush(stream);
  saved = dup(fd);
  dup2(fileno(tmp), fd);
  rc = help ? ttb_options_help(argc, argv, "HEAD\n", t, n, "TAIL\n")
            : ttb_options_parse(t, n, argc, argv, pos, npos);
  fflush(stream);
  dup2(saved, fd);
  close(saved);
  rewind(tmp);
  got = fread(out, 1, size - 1, tmp);
  out[got] = '\0';
  fclose(tmp);
  return rc;
}

#define PARSE(...)                                                                          \
  do {                                                                                      \
    char *argv_[] = {__VA_ARGS__};                                                          \
    rc = captured(2, t, TTB_OPTIONS(t), (int)(sizeof argv_ / sizeof *argv_), argv_, pos, 1,  \
                  0, msg, sizeof msg);                                                      \
  } while (0)

int main(void) {
  dest o;
  const char *pos[1];
  char msg[1024];
  int rc;
  const ttb_option t[] = {
      TTB_OPTION_FLAG("--flag", &o.flag, "  --flag\n"),
      TTB_OPTION_STRING("--string", &o.string, "  --string S\n"),
      TTB_OPTION_NUMBER("--number", &o.number, "  --number X\n"),
      TTB_OPTION_TEXT("                (a line between)\n"),
      TTB_OPTION_WHOLE("--whole", &o.whole, 1, 10, "  --whole N\n"),
      TTB_OPTION_LIST("--list", &o.list, "  --list A (repeatable)\n"),
      TTB_OPTION_CALL_SEEN("--call", &o, call, &o.seen, NULL),
  };

  memset(&o, 0, sizeof o);
  pos[0] = NULL;
  PARSE("model", "--flag", "--string", "s", "--number", "-2.5", "--whole", "7", "--list", "a",
        "--list", "b", "--call", "v");
  CHECK_INT(rc, 0);
  CHECK(strcmp(msg, "") == 0);
  CHECK(pos[0] && strcmp(pos[0], "model") == 0);
  CHECK_INT(o.flag, 1);
  CHECK(o.string && strcmp(o.string, "s") == 0);
  CHECK(o.number == -2.5);
  CHECK_INT(o.whole, 7);
  CHECK_INT(o.list.n, 2);
  CHECK(o.list.n == 2 && strcmp(o.list.items[0], "a") == 0 && strcmp(o.list.items[1], "b") == 0);
  CHECK_INT(o.called, 1);
  CHECK_INT(o.seen, 1);
  CHECK(o.called_with && strcmp(o.called_with, "v") == 0);
  ttb_setlist_free(&o.list);

  /* a call's status is the parser's, printed by the call */
  PARSE("--call", "refuse");
  CHECK_INT(rc, 7);

  PARSE("model", "--numbr", "1");
  CHECK_INT(rc, TTB_EXIT_USAGE);
  CHECK(strcmp(msg, "ttb: unknown option --numbr; did you mean '--number'?\n"
                    "(ttb --help for usage)\n") == 0);

  PARSE("model", "--string");
  CHECK_INT(rc, TTB_EXIT_USAGE);
  CHECK(strcmp(msg, "ttb: option --string needs a value\n(ttb --help for usage)\n") == 0);

  PARSE("--number", "0x10");
  CHECK_INT(rc, TTB_EXIT_USAGE);
  CHECK(strcmp(msg, "ttb: --number expects a number, got '0x10'\n") == 0);

  PARSE("--whole", "11");
  CHECK_INT(rc, TTB_EXIT_USAGE);
  CHECK(strcmp(msg, "ttb: --whole 11: a whole number from 1 to 10\n(ttb --help for usage)\n") ==
        0);
  PARSE("--whole", "2.5");
  CHECK_INT(rc, TTB_EXIT_USAGE);
  CHECK(strstr(msg, "--whole 2.5: a whole number from 1 to 10") != NULL);

  PARSE("model", "extra");
  CHECK_INT(rc, TTB_EXIT_USAGE);
  CHECK(strcmp(msg, "ttb: unexpected argument 'extra'\n(ttb --help for usage)\n") == 0);

  /* --help: head, the rows' lines in order (NULL: none), tail */
  {
    char *argv_[] = {"model", "--whole", "x", "--help"}, *none[] = {"model"};
    rc = captured(1, t, TTB_OPTIONS(t), 4, argv_, NULL, 0, 1, msg, sizeof msg);
    CHECK_INT(rc, 1);
    CHECK(strcmp(msg, "HEAD\n  --flag\n  --string S\n  --number X\n                (a line "
                      "between)\n  --whole N\n  --list A (repeatable)\nTAIL\n") == 0);
    rc = captured(1, t, TTB_OPTIONS(t), 1, none, NULL, 0, 1, msg, sizeof msg);
    CHECK_INT(rc, 0);
    CHECK(strcmp(msg, "") == 0);
  }
  return test_report("options");
}
