/*
 * ttb_cli.h: what the ttb subcommands share: usage errors (exit 2), numbers
 * from arguments, the options they have in common as rows of their option
 * tables (ttb_options.h), opening a model by name or file, parameters from
 * --set.
 */
#ifndef TTB_CLI_H
#define TTB_CLI_H
#include "ttb_integrate.h"
#include "ttb_options.h"
#include "ttb_registry.h"

#define TTB_EXIT_USAGE 2

/* Prints "ttb: <fmt with arg>" and the --help hint; returns TTB_EXIT_USAGE. */
int ttb_cli_usage(const char *fmt, const char *arg);
/* Parses a finite number for option opt; prints and returns -1 on failure. */
int ttb_cli_number(const char *opt, const char *s, double *v);

/* The options the commands share, as TTB_OPT_CALL rows of their tables
   (ttb_options.h): each sets option opt from value into dest and returns 0,
   or TTB_EXIT_USAGE (printed) for a bad value. */

/* The integration options every command takes (--method, --dt, --rtol,
   --atol, --out-dt, --linear-solver, --max-order, --hht-alpha, --max-steps)
   into the ttb_integrate_opts *integ. */
int ttb_cli_integrate_option(void *integ, const char *opt, const char *value);
/* Their rows of a command's table, with their lines of its usage text;
   atol_seen and method_seen (int *, or NULL) are set when --atol and --method are given. */
#define TTB_CLI_INTEGRATE_OPTIONS(integ, atol_seen, method_seen)                                  \
  TTB_OPTION_CALL_SEEN("--method", integ, \
   ttb_cli_integrate_option, method_seen, \
   "  --method M         rk4 (fixed step, needs --dt), dopri5 (adaptive explicit, the\n"   \
   "                     default), bdf (adaptive implicit, for stiff models: fast\n"       \
   "                     modes a crossing barely excites, e.g. stiff contact springs),\n"  \
   "                     newmark or hht (fixed step, implicit, unconditionally stable:\n"  \
   "                     average acceleration; Hilber-Hughes-Taylor alpha, which damps\n"  \
   "                     modes far above 1/dt)\n"),                                                    \
  TTB_OPTION_CALL("--dt", integ, \
   ttb_cli_integrate_option, \
   "  --dt H             rk4, newmark and hht step; dopri5 and bdf first trial step [s].\n" \
   "                     rk4 is refused beyond its stability limit 2 sqrt(2)/omega_max,\n" \
   "                     omega_max the fastest mode about the initial state (ttb modes)\n"),                                                    \
  TTB_OPTION_CALL("--rtol", integ, \
   ttb_cli_integrate_option, \
   "  --rtol R --atol A  dopri5 and bdf tolerances; how exactly newmark and hht solve\n"   \
   "                     each step (default 1e-6, 1e-9)\n"),                                                    \
  TTB_OPTION_CALL_SEEN("--atol", integ, ttb_cli_integrate_option, atol_seen, NULL),         \
  TTB_OPTION_CALL("--linear-solver", integ, \
   ttb_cli_integrate_option, \
   "  --linear-solver S  the Newton solves: bdf's auto (default), dense or sparse (KLU);\n" \
   "                     newmark's and hht's auto (default: from 200 coordinates one kept\n" \
   "                     KLU factorisation and the Jacobian's low-rank change, Woodbury)\n" \
   "                     or sparse (KLU refactorised when the iteration slows)\n"),                                                    \
  TTB_OPTION_CALL("--max-order", integ, \
   ttb_cli_integrate_option, \
   "  --max-order Q      bdf's highest order, 1 to 5 (default 2, A-stable)\n"),                                                    \
  TTB_OPTION_CALL("--hht-alpha", integ, \
   ttb_cli_integrate_option, \
   "  --hht-alpha A      hht's alpha, -1/3 (most damping) to 0 (newmark; default -0.05)\n"),                                                    \
  TTB_OPTION_CALL("--max-steps", integ, \
   ttb_cli_integrate_option, \
   "  --max-steps N      the step limit (default 1e6 for dopri5 and bdf, whose steps a\n"  \
   "                     stiff mode holds down; 1e8 for rk4)\n"),                                                    \
  TTB_OPTION_CALL("--out-dt", integ, \
   ttb_cli_integrate_option, \
   "  --out-dt D         output interval [s] (rk4: a multiple of --dt)\n")

/* 0 when path holds no control character; else -1, printed (a usage
   error) naming it as `what`: the files' paths reach gnuplot's scripts and
   the reports, where a newline would end a command (ttb_text.h). */
int ttb_cli_plain_path(const char *what, const char *path);

/* The folder of option opt (--out): value, or NULL (printed, a usage error)
   when it is empty, which would name the current folder's parent or the
   root once a file name is joined to it, or holds a control character
   (ttb_cli_plain_path). */
const char *ttb_cli_folder(const char *opt, const char *value);
/* The row of --out DIR into the const char * *out (ttb_cli_folder). */
int ttb_cli_folder_option(void *out, const char *opt, const char *value);
#define TTB_CLI_OUT_OPTION(out, help) \
  TTB_OPTION_CALL("--out", out, ttb_cli_folder_option, help)

/* A description file's name without its folder and .lua into buf (size
   bytes): the stem of the files a command writes for it. */
void ttb_cli_stem(const char *path, char *buf, size_t size);

/* Opens a shipped model or a model file; prints and returns -1 on failure. */
int ttb_cli_open(const char *arg, ttb_model_handle *h);

/* --arg NAME=VALUE, the structural arguments of a model (arg() in its file). */
typedef struct ttb_cli_args {
  ttb_model_arg v[TTB_MODEL_MAX_ARGS];
  int n;
} ttb_cli_args;
/* --arg: adds value to the ttb_cli_args *a and returns 0; TTB_EXIT_USAGE
   (printed) when value is not NAME=VALUE with a decimal VALUE
   (ttb_model_arg_parse), NAME is given twice or too many are. */
int ttb_cli_arg_option(void *a, const char *opt, const char *value);
#define TTB_CLI_ARG_OPTION(a)                                                                \
  TTB_OPTION_CALL("--arg", a, \
   ttb_cli_arg_option, \
   "  --arg NAME=VALUE   structural argument NAME of the model, arg(\"NAME\", ...) in its\n" \
   "                     file (cars, modes; ttb info lists them), a decimal number\n"      \
   "                     (repeatable); a shipped MODEL is then generated from\n"          \
   "                     models/MODEL.lua (cached per value), not its compiled-in copy\n")
/* ttb_cli_open with the arguments a (NULL: none), ttb_model_open_args. */
int ttb_cli_open_args(const char *arg, const ttb_cli_args *a, ttb_model_handle *h);
/* Parameter overrides "name=value", from --set arguments and --set-file
   files (one per line, # comments; the result file of `ttb fit`). */
typedef struct ttb_setlist {
  const char **items;
  int n, cap;
  char **files; /* file contents the items point into */
  int nfiles;
} ttb_setlist;
int ttb_setlist_add(ttb_setlist *l, const char *item);
/* Adds every line of path; prints and returns -1 when it cannot be read or a
   line is not name=value (naming the file and line). */
int ttb_setlist_read(ttb_setlist *l, const char *path);
/* The row of --set-file FILE into the ttb_setlist *sets (ttb_setlist_read;
   EXIT_FAILURE when the file is bad). */
int ttb_cli_set_file_option(void *sets, const char *opt, const char *value);
#define TTB_CLI_SET_FILE_OPTION(sets)                                                      \
  TTB_OPTION_CALL("--set-file", sets, \
   ttb_cli_set_file_option, \
   "  --set-file FILE    overrides from FILE (a regular file), one name=value a line\n"  \
   "                     (e.g. ttb fit's result)\n")
void ttb_setlist_free(ttb_setlist *l);

/* --input NAME=FILE, a model input's profile (ttb_profile.h), and --modes
   NAME=MODES.csv,SHAPES.csv, a bridge given by its modes
   (ttb_bridge_modes.h), for the commands that run a model: checks the form
   of value and adds it to the ttb_setlist *list (attached later with
   ttb_instance_input_assign or ttb_instance_modes_assign); TTB_EXIT_USAGE
   (printed) when value is not of that form. */
int ttb_cli_input_option(void *list, const char *opt, const char *value);
#define TTB_CLI_INPUT_OPTION(inputs)                                                          \
  TTB_OPTION_CALL("--input", inputs, \
   ttb_cli_input_option, \
   "  --input NAME=FILE  input NAME of the model (ttb info lists them, e.g. zeta_R) from\n"  \
   "                     FILE.csv: header 'x [m], NAME [unit]', rows of position and value\n" \
   "                     in any spacing (repeatable, once per NAME; an input not given\n"      \
   "                     is zero)\n")
#define TTB_CLI_MODES_OPTION(modes)                                                           \
  TTB_OPTION_CALL("--modes", modes, \
   ttb_cli_input_option, \
   "  --modes NAME=MODES.csv,SHAPES.csv\n"                                                    \
   "                     bridge NAME given by its modes (models/ttb/modal_bridge.lua):\n"     \
   "                     MODES.csv 'mode, f [Hz], m [kg], zeta [1]', one row per mode;\n"     \
   "                     SHAPES.csv 'x [m], R_1 [1], ...', column LINE_MODE the shape of\n"   \
   "                     MODE along rail line LINE, zero beyond the samples\n"                \
   "                     (docs/bridges.md; repeatable, once per NAME; its parameters\n"       \
   "                     NAME_f1, NAME_m1, NAME_zeta1, ... cannot also be --set)\n")

#endif
