#define _POSIX_C_SOURCE 200809L
#include "ttb_cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_number.h"
#include "ttb_text.h"
#include "ttb_shipped.h"

int ttb_cli_usage(const char *fmt, const char *arg) {
  fputs("ttb: ", stderr);
  fprintf(stderr, fmt, arg);
  fputs("\n(ttb --help for usage)\n", stderr);
  return TTB_EXIT_USAGE;
}

int ttb_cli_number(const char *opt, const char *s, double *v) {
  if (ttb_number(s, v)) {
    fprintf(stderr, "ttb: %s expects a number, got '%s'\n", opt, s);
    return -1;
  }
  return 0;
}

int ttb_cli_integrate_option(void *integ, const char *opt, const char *value) {
  ttb_integrate_opts *o = integ;
  double *num = NULL;
  if (strcmp(opt, "--method") == 0) {
    if (!(o->method = ttb_stepper_find(value))) {
      char msg[256];
      snprintf(msg, sizeof msg, "unknown method '%.100s' (%s)", value, ttb_stepper_names());
      return ttb_cli_usage("%s", msg);
    }
    return 0;
  }
  if (strcmp(opt, "--linear-solver") == 0) {
    int ls = ttb_linear_solver_find(value);
    if (ls < 0) return ttb_cli_usage("unknown linear solver '%s' (auto, dense or sparse)", value);
    o->linear_solver = (ttb_linear_solver)ls;
    return 0;
  }
  if (strcmp(opt, "--max-order") == 0) {
    double q;
    if (ttb_cli_number(opt, value, &q)) return TTB_EXIT_USAGE;
    if (q != floor(q) || q < 1 || q > 5)
      return ttb_cli_usage("--max-order takes an order 1 to 5, got '%s'", value);
    o->max_order = (int)q;
    return 0;
  }
  if (strcmp(opt, "--max-steps") == 0) {
    double n;
    if (ttb_cli_number(opt, value, &n)) return TTB_EXIT_USAGE;
    if (n != floor(n) || n < 1 || n > 1e15)
      return ttb_cli_usage("--max-steps takes a whole number of steps 1 to 1e15, got '%s'", value);
    o->max_steps = (long)n;
    return 0;
  }
  if (strcmp(opt, "--hht-alpha") == 0) {
    double a;
    if (ttb_cli_number(opt, value, &a)) return TTB_EXIT_USAGE;
    if (!(a >= TTB_HHT_ALPHA_MIN && a <= 0.0))
      return ttb_cli_usage("--hht-alpha takes an alpha from -1/3 to 0, got '%s'", value);
    o->hht_alpha = a;
    return 0;
  }
  if (strcmp(opt, "--dt") == 0) num = &o->dt;
  else if (strcmp(opt, "--rtol") == 0) num = &o->rtol;
  else if (strcmp(opt, "--atol") == 0) num = &o->atol;
  else if (strcmp(opt, "--out-dt") == 0) num = &o->out_dt;
  else return ttb_cli_usage("unknown option %s", opt); /* a table's row of another option */
  return ttb_cli_number(opt, value, num) ? TTB_EXIT_USAGE : 0;
}

int ttb_cli_plain_path(const char *what, const char *path) {
  char shown[512];
  if (!ttb_text_has_control(path, 0)) return 0;
  fprintf(stderr, "ttb: %s \"%s\" holds a control character, which would end a command in the "
          "plots' scripts; rename it\n(ttb --help for usage)\n", what,
          ttb_text_shown(shown, sizeof shown, path, 0));
  return -1;
}

const char *ttb_cli_folder(const char *opt, const char *value) {
  if (!*value) {
    fprintf(stderr, "ttb: %s takes a folder, got an empty name ('')\n(ttb --help for usage)\n",
            opt);
    return NULL;
  }
  return ttb_cli_plain_path(opt, value) ? NULL : value;
}

int ttb_cli_folder_option(void *out, const char *opt, const char *value) {
  const char *dir = ttb_cli_folder(opt, value);
  if (!dir) return TTB_EXIT_USAGE;
  *(const char **)out = dir;
  return 0;
}

int ttb_cli_input_option(void *list, const char *opt, const char *value) {
  const char *eq = strchr(value, '='), *comma = eq ? strchr(eq, ',') : NULL;
  int is_modes = strcmp(opt, "--modes") == 0;
  if (!eq || eq == value || !eq[1])
    return ttb_cli_usage(is_modes ? "--modes takes NAME=MODES.csv,SHAPES.csv (e.g. "
                                    "bridge=modes.csv,shapes.csv), got '%s'"
                                  : "--input takes NAME=FILE (e.g. zeta_R=rails.csv), got '%s'",
                         value);
  if (is_modes && (!comma || comma == eq + 1 || !comma[1] || strchr(comma + 1, ',')))
    return ttb_cli_usage("--modes takes NAME=MODES.csv,SHAPES.csv: two files, got '%s'", value);
  if (ttb_setlist_add(list, value)) return ttb_cli_usage("%s", "out of memory");
  return 0;
}

int ttb_cli_arg_option(void *args, const char *opt, const char *value) {
  ttb_cli_args *a = args;
  ttb_error err;
  int i;
  (void)opt; /* its one row: --arg */
  if (a->n == TTB_MODEL_MAX_ARGS) return ttb_cli_usage("%s", "too many --arg (at most 64)");
  if (ttb_model_arg_parse(value, &a->v[a->n], &err)) return ttb_cli_usage("%s", err.msg);
  for (i = 0; i < a->n; i++)
    if (strcmp(a->v[i].name, a->v[a->n].name) == 0)
      return ttb_cli_usage("--arg %s: given twice", a->v[i].name);
  a->n++;
  return 0;
}

void ttb_cli_stem(const char *path, char *buf, size_t size) {
  const char *base = strrchr(path, '/');
  size_t n;
  base = base ? base + 1 : path;
  n = strlen(base);
  if (n > 4 && strcmp(base + n - 4, ".lua") == 0) n -= 4;
  snprintf(buf, size, "%.*s", (int)(n < size ? n : size - 1), base);
}

int ttb_cli_open(const char *arg, ttb_model_handle *h) { return ttb_cli_open_args(arg, NULL, h); }

int ttb_cli_open_args(const char *arg, const ttb_cli_args *a, ttb_model_handle *h) {
  ttb_error err;
  if (ttb_model_open_args(arg, a ? a->v : NULL, a ? a->n : 0, ttb_shipped_models, h, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return -1;
  }
  if (h->generated) fprintf(stderr, "ttb: generated %s\n", h->so_path);
  return 0;
}

int ttb_setlist_add(ttb_setlist *l, const char *item) {
  if (l->n == l->cap) {
    int cap = l->cap ? 2 * l->cap : 16;
    const char **items = realloc(l->items, sizeof *items * (size_t)cap);
    if (!items) return -1;
    l->items = items;
    l->cap = cap;
  }
  l->items[l->n++] = item;
  return 0;
}

int ttb_setlist_read(ttb_setlist *l, const char *path) {
  ttb_error err;
  char **files = realloc(l->files, sizeof *files * (size_t)(l->nfiles + 1));
  char *text = files ? ttb_read_regular(path, 1L << 20, "the overrides file", NULL, &err) : NULL, *line;
  int lineno = 0;
  if (files) l->files = files;
  if (!text) {
    fprintf(stderr, "ttb: %s\n", files ? err.msg : "out of memory");
    return -1;
  }
  l->files[l->nfiles++] = text;
  for (line = text; line; ) {
    char *next = strchr(line, '\n'), *from, *to;
    if (next) *next++ = '\0';
    lineno++;
    for (from = to = line; *from; from++) /* names and numbers hold no blanks */
      if (*from != ' ' && *from != '\t' && *from != '\r') *to++ = *from;
    *to = '\0';
    if (*line != '\0' && *line != '#') {
      if (!strchr(line, '=')) {
        fprintf(stderr, "ttb: %s:%d: expected name=value, got '%.60s'\n", path, lineno, line);
        return -1;
      }
      if (ttb_setlist_add(l, line)) return -1;
    }
    line = next;
  }
  return 0;
}

int ttb_cli_set_file_option(void *sets, const char *opt, const char *value) {
  (void)opt; /* its one row: --set-file */
  return ttb_setlist_read(sets, value) ? EXIT_FAILURE : 0;
}

void ttb_setlist_free(ttb_setlist *l) {
  int i;
  for (i = 0; i < l->nfiles; i++) free(l->files[i]);
  free(l->files);
  free(l->items);
  memset(l, 0, sizeof *l);
}
