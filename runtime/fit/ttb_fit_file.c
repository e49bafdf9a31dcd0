/* ttb_fit_file.c: reading a fit file in a Lua sandbox. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_fit_file.h"

#include <lauxlib.h>
#include <lua.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_integrate.h"
#include "ttb_sandbox.h"
#include "ttb_text.h"

void ttb_fit_spec_init(ttb_fit_spec *s) {
  memset(s, 0, sizeof *s);
  s->rtol = 1e-8;
  s->atol = 1e-12;
  s->tolerance = 1e-10;
  s->hht_alpha = TTB_HHT_ALPHA;
  s->max_iterations = 100;
  s->feature_outputs = 1000;
}

static void free_assigns(ttb_fit_assign *a, int n) {
  int i;
  for (i = 0; i < n; i++) free(a[i].name);
  free(a);
}

void ttb_fit_spec_free(ttb_fit_spec *s) {
  int i, j;
  for (i = 0; i < s->nparams; i++) free(s->params[i].name);
  free(s->params);
  free_assigns(s->fixed, s->nfixed);
  for (i = 0; i < s->ninputs; i++) free(s->inputs[i].name), free(s->inputs[i].file);
  free(s->inputs);
  for (i = 0; i < s->ndata; i++) {
    ttb_fit_spec_data *d = &s->data[i];
    free(d->file), free(d->output), free(d->column), free(d->weights);
    free(d->length), free(d->speed);
    free_assigns(d->sets, d->nsets);
    free_assigns(d->select, d->nselect);
    for (j = 0; j < d->nquantities; j++)
      free(d->quantities[j].quantity), free(d->quantities[j].output), free(d->quantities[j].stat);
    free(d->quantities);
    for (j = 0; j < d->ncolumns; j++) free(d->columns[j].column), free(d->columns[j].param);
    free(d->columns);
    for (j = 0; j < d->nignore; j++) free(d->ignore[j]);
    free(d->ignore);
    free(d->rails);
  }
  free(s->data);
  free(s->file), free(s->model), free(s->method), free(s->linear_solver);
  memset(s, 0, sizeof *s);
}


static ttb_fit_spec *spec_of(lua_State *L) {
  return (ttb_fit_spec *)lua_touserdata(L, lua_upvalueindex(1));
}

static char *dup_or_die(lua_State *L, const char *str) {
  char *c = strdup(str);
  if (!c) luaL_error(L, "out of memory");
  return c;
}

/* Grows *arr (of *n elements of size sz) by one zeroed element; returns it. */
static void *grow(lua_State *L, void *arrp, int *n, size_t sz) {
  void **arr = (void **)arrp;
  char *a = realloc(*arr, sz * (size_t)(*n + 1));
  if (!a) luaL_error(L, "out of memory");
  memset(a + sz * (size_t)*n, 0, sz);
  *arr = a;
  return a + sz * (size_t)(*n)++;
}

/* Path relative to the fit file's directory unless absolute. A path with a
   control character is refused here, at its line: it would reach the
   plots' scripts and titles (ttb_gnuplot_string refuses it there too, but
   only after the fit). */
static char *resolve(lua_State *L, const char *fitfile, const char *path) {
  const char *slash = strrchr(fitfile, '/');
  size_t dl = slash ? (size_t)(slash - fitfile) + 1 : 0;
  char *r;
  if (ttb_text_has_control(path, 0)) {
    char shown[256];
    luaL_error(L, "the file name \"%s\" holds a control character; rename the file",
               ttb_text_shown(shown, sizeof shown, path, 0));
  }
  if (path[0] == '/' || dl == 0) return dup_or_die(L, path);
  r = malloc(dl + strlen(path) + 1);
  if (!r) luaL_error(L, "out of memory");
  memcpy(r, fitfile, dl);
  strcpy(r + dl, path);
  return r;
}

/* Raises "file:line: <call>: unknown field 'f'" for a key of table idx that is
   not in the NULL-terminated list; integer keys 1..npos are allowed. */
static void check_fields(lua_State *L, int idx, const char *call, const char *const *known,
                         int npos) {
  luaL_checktype(L, idx, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TNUMBER && lua_isinteger(L, -1)) {
      lua_Integer k = lua_tointeger(L, -1);
      if (k < 1 || k > npos) luaL_error(L, "%s: unexpected positional value %d", call, (int)k);
    } else if (lua_type(L, -1) == LUA_TSTRING) {
      const char *key = lua_tostring(L, -1);
      const char *const *k;
      for (k = known; *k && strcmp(*k, key) != 0; k++) {}
      if (!*k) {
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        for (k = known; *k; k++) {
          luaL_addstring(&b, k == known ? "" : ", ");
          luaL_addstring(&b, *k);
        }
        luaL_pushresult(&b);
        luaL_error(L, "%s: unknown field '%s' (known: %s)", call, key, lua_tostring(L, -1));
      }
    } else {
      luaL_error(L, "%s: unexpected key of type %s", call, luaL_typename(L, -1));
    }
  }
}

/* Field key (a string, or integer index when key is NULL) of table idx. */
static int get(lua_State *L, int idx, const char *key, int pos) {
  return key ? lua_getfield(L, idx, key) : lua_geti(L, idx, pos);
}

static char *opt_string(lua_State *L, int idx, const char *call, const char *key, int pos,
                        const char *def) {
  int t = get(L, idx, key, pos);
  char *r = NULL;
  if (t == LUA_TSTRING) r = dup_or_die(L, lua_tostring(L, -1));
  else if (t != LUA_TNIL) luaL_error(L, "%s: %s must be a string", call, key ? key : "name");
  else if (def) r = dup_or_die(L, def);
  lua_pop(L, 1);
  return r;
}

static double opt_number(lua_State *L, int idx, const char *call, const char *key, double def) {
  int t = lua_getfield(L, idx, key);
  double v = def;
  if (t == LUA_TNUMBER) v = lua_tonumber(L, -1);
  else if (t != LUA_TNIL) luaL_error(L, "%s: %s must be a number", call, key);
  if (t == LUA_TNUMBER && !isfinite(v) && !(isinf(v) && (strcmp(key, "lower") == 0 ||
                                                          strcmp(key, "upper") == 0)))
    luaL_error(L, "%s: %s must be finite", call, key);
  lua_pop(L, 1);
  return v;
}

static int opt_bool(lua_State *L, int idx, const char *call, const char *key) {
  int t = lua_getfield(L, idx, key), v = 0;
  if (t == LUA_TBOOLEAN) v = lua_toboolean(L, -1);
  else if (t != LUA_TNIL) luaL_error(L, "%s: %s must be true or false", call, key);
  lua_pop(L, 1);
  return v;
}

/* The name = number pairs of table idx (sorted by name, for stable messages). */
static void assigns(lua_State *L, int idx, const char *call, ttb_fit_assign **a, int *n) {
  int i, j;
  luaL_checktype(L, idx, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    ttb_fit_assign *x;
    if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TNUMBER ||
        !isfinite(lua_tonumber(L, -1)))
      luaL_error(L, "%s: expected name = finite number pairs", call);
    x = grow(L, a, n, sizeof **a);
    x->name = dup_or_die(L, lua_tostring(L, -2));
    x->value = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  for (i = 1; i < *n; i++)
    for (j = i; j > 0 && strcmp((*a)[j - 1].name, (*a)[j].name) > 0; j--) {
      ttb_fit_assign t = (*a)[j];
      (*a)[j] = (*a)[j - 1], (*a)[j - 1] = t;
    }
}

static void where(lua_State *L, char *buf) {
  luaL_where(L, 1);
  snprintf(buf, TTB_WHERE_MAX, "%s", lua_tostring(L, -1));
  lua_pop(L, 1);
  if (buf[0] && buf[strlen(buf) - 1] == ' ') buf[strlen(buf) - 1] = '\0'; /* "file:line:" */
}

static int l_model(lua_State *L) {
  ttb_fit_spec *s = spec_of(L);
  const char *name = luaL_checkstring(L, 1);
  size_t n = strlen(name);
  if (s->model) luaL_error(L, "model: given twice");
  s->model = n > 4 && strcmp(name + n - 4, ".lua") == 0 ? resolve(L, s->file, name)
                                                         : dup_or_die(L, name);
  where(L, s->model_where);
  return 0;
}

static int l_fit(lua_State *L) {
  static const char *const known[] = {"start", "lower", "upper", "log", NULL};
  ttb_fit_spec *s = spec_of(L);
  ttb_fit_spec_param *p;
  check_fields(L, 1, "fit", known, 1);
  p = grow(L, &s->params, &s->nparams, sizeof *p);
  where(L, p->where);
  if (!(p->name = opt_string(L, 1, "fit", NULL, 1, NULL)))
    luaL_error(L, "fit: the parameter's name comes first: fit { \"c\", start = ... }");
  if (lua_getfield(L, 1, "start") != LUA_TNUMBER) luaL_error(L, "fit: %s needs a start value", p->name);
  lua_pop(L, 1);
  p->start = opt_number(L, 1, "fit", "start", 0.0);
  p->lower = opt_number(L, 1, "fit", "lower", -HUGE_VAL);
  p->upper = opt_number(L, 1, "fit", "upper", HUGE_VAL);
  p->log = opt_bool(L, 1, "fit", "log");
  if (!(p->lower < p->upper) || p->start < p->lower || p->start > p->upper)
    ttb_sandbox_raise(L, "fit: %s: start %g must lie in [lower, upper] = [%g, %g] with lower < upper",
          p->name, p->start, p->lower, p->upper);
  if (p->log && !(p->start > 0.0 && p->lower >= 0.0))
    luaL_error(L, "fit: %s: log = true needs a positive start and lower >= 0", p->name);
  return 0;
}

static int l_fix(lua_State *L) {
  ttb_fit_spec *s = spec_of(L);
  assigns(L, 1, "fix", &s->fixed, &s->nfixed);
  return 0;
}

/* input { NAME = "file.csv", ... }: the profiles of model inputs. */
static int l_input(lua_State *L) {
  ttb_fit_spec *s = spec_of(L);
  luaL_checktype(L, 1, LUA_TTABLE);
  if (s->ninputs) luaL_error(L, "input: given twice");
  where(L, s->inputs_where);
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    ttb_fit_input *in;
    if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TSTRING)
      luaL_error(L, "input: expected NAME = \"file.csv\" pairs, e.g. zeta_R = \"rails.csv\"");
    in = grow(L, &s->inputs, &s->ninputs, sizeof *in);
    in->name = dup_or_die(L, lua_tostring(L, -2));
    in->file = resolve(L, s->file, lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  return 0;
}

static void quantities(lua_State *L, int idx, ttb_fit_spec_data *d) {
  static const char *const known[] = {"time", NULL};
  luaL_checktype(L, idx, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    ttb_fit_quantity *q;
    int v = lua_gettop(L);
    if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TTABLE)
      luaL_error(L, "features: quantities: expected quantity = { output, stat } pairs");
    check_fields(L, v, "features: quantity", known, 2);
    q = grow(L, &d->quantities, &d->nquantities, sizeof *q);
    q->quantity = dup_or_die(L, lua_tostring(L, -2));
    q->output = opt_string(L, v, "features: quantity", NULL, 1, NULL);
    q->stat = opt_string(L, v, "features: quantity", NULL, 2, "max_abs");
    q->time = opt_number(L, v, "features: quantity", "time", NAN);
    if (!q->output) luaL_error(L, "features: quantity %s names no output", q->quantity);
    lua_pop(L, 1);
  }
}

static void colmaps(lua_State *L, int idx, ttb_fit_spec_data *d) {
  luaL_checktype(L, idx, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    ttb_fit_colmap *c;
    if (lua_type(L, -2) != LUA_TSTRING) luaL_error(L, "features: columns: keys are column names");
    c = grow(L, &d->columns, &d->ncolumns, sizeof *c);
    c->column = dup_or_die(L, lua_tostring(L, -2));
    c->scale = 1.0;
    if (lua_type(L, -1) == LUA_TSTRING) {
      c->param = dup_or_die(L, lua_tostring(L, -1));
    } else if (lua_type(L, -1) == LUA_TTABLE) {
      c->param = opt_string(L, lua_gettop(L), "features: columns", NULL, 1, NULL);
      if (lua_geti(L, -1, 2) == LUA_TNUMBER) c->scale = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
    if (!c->param) luaL_error(L, "features: columns: %s = \"param\" or { \"param\", scale }", c->column);
    lua_pop(L, 1);
  }
}

static void strings(lua_State *L, int idx, char ***a, int *n) {
  lua_Integer i, len;
  luaL_checktype(L, idx, LUA_TTABLE);
  len = (lua_Integer)lua_rawlen(L, idx);
  for (i = 1; i <= len; i++) {
    char **x;
    if (lua_geti(L, idx, i) != LUA_TSTRING) luaL_error(L, "features: ignore: a list of column names");
    x = grow(L, a, n, sizeof *x);
    *x = dup_or_die(L, lua_tostring(L, -1));
    lua_pop(L, 1);
  }
}

/* irregularity = "SPEC" of a data set: its rails (ttb_rails.h), read now. */
static void rails(lua_State *L, const char *call, ttb_fit_spec_data *d) {
  char *spec = opt_string(L, 1, call, "irregularity", 0, NULL);
  ttb_error err;
  int rc;
  if (!spec) return;
  if (!(d->rails = malloc(sizeof *d->rails))) {
    free(spec);
    luaL_error(L, "%s: out of memory", call);
  }
  rc = ttb_rails_parse(d->rails, spec, &err);
  free(spec);
  if (rc) ttb_sandbox_raise(L, "%s: irregularity: %s", call, err.msg);
}

/* data { ... } and features { ... }. */
static int data_call(lua_State *L, int features) {
  static const char *const kd[] = {"output", "column", "weights", "weight", "set",
                                   "length", "speed", "irregularity", NULL};
  static const char *const kf[] = {"quantities", "columns", "select", "ignore", "weight",
                                   "set", "relative", "irregularity", NULL};
  const char *call = features ? "features" : "data";
  ttb_fit_spec *s = spec_of(L);
  ttb_fit_spec_data *d;
  char *file;
  check_fields(L, 1, call, features ? kf : kd, 1);
  d = grow(L, &s->data, &s->ndata, sizeof *d);
  d->features = features;
  where(L, d->where);
  if (!(file = opt_string(L, 1, call, NULL, 1, NULL)))
    luaL_error(L, "%s: the CSV file comes first: %s { \"file.csv\", ... }", call, call);
  d->file = resolve(L, s->file, file);
  free(file);
  d->weight = opt_number(L, 1, call, "weight", 1.0);
  if (!(d->weight > 0.0)) ttb_sandbox_raise(L, "%s: weight %g must be positive", call, d->weight);
  if (features) d->relative = opt_bool(L, 1, call, "relative");
  if (lua_getfield(L, 1, "set") != LUA_TNIL) assigns(L, lua_gettop(L), call, &d->sets, &d->nsets);
  lua_pop(L, 1);
  rails(L, call, d);
  if (!features) {
    d->output = opt_string(L, 1, call, "output", 0, NULL);
    d->column = opt_string(L, 1, call, "column", 0, NULL);
    d->weights = opt_string(L, 1, call, "weights", 0, NULL);
    d->length = opt_string(L, 1, call, "length", 0, "L");
    d->speed = opt_string(L, 1, call, "speed", 0, "v");
    if (!d->output) luaL_error(L, "data: name the output the record matches: output = \"...\"");
    return 0;
  }
  if (lua_getfield(L, 1, "quantities") != LUA_TNIL) quantities(L, lua_gettop(L), d);
  lua_pop(L, 1);
  if (lua_getfield(L, 1, "columns") != LUA_TNIL) colmaps(L, lua_gettop(L), d);
  lua_pop(L, 1);
  if (lua_getfield(L, 1, "select") != LUA_TNIL)
    assigns(L, lua_gettop(L), "features: select", &d->select, &d->nselect);
  lua_pop(L, 1);
  if (lua_getfield(L, 1, "ignore") != LUA_TNIL) strings(L, lua_gettop(L), &d->ignore, &d->nignore);
  lua_pop(L, 1);
  return 0;
}

static int l_data(lua_State *L) { return data_call(L, 0); }
static int l_features(lua_State *L) { return data_call(L, 1); }

/* curve { file, x =, y =, ... }: a features table with one quantity (ttb_fit_file.h). */
static int l_curve(lua_State *L) {
  static const char *const known[] = {"x", "y", "param", "scale", "output", "stat", "select",
                                       "weight", "set", "relative", "irregularity", NULL};
  ttb_fit_spec *s = spec_of(L);
  ttb_fit_spec_data *d;
  ttb_fit_quantity *q;
  ttb_fit_colmap *c;
  char *file;
  check_fields(L, 1, "curve", known, 1);
  d = grow(L, &s->data, &s->ndata, sizeof *d);
  d->features = d->curve = 1;
  where(L, d->where);
  if (!(file = opt_string(L, 1, "curve", NULL, 1, NULL)))
    luaL_error(L, "curve: the CSV file comes first: curve { \"file.csv\", x = ..., y = ... }");
  d->file = resolve(L, s->file, file);
  free(file);
  d->weight = opt_number(L, 1, "curve", "weight", 1.0);
  d->relative = opt_bool(L, 1, "curve", "relative");
  if (lua_getfield(L, 1, "set") != LUA_TNIL)
    assigns(L, lua_gettop(L), "curve", &d->sets, &d->nsets);
  lua_pop(L, 1);
  rails(L, "curve", d);
  if (lua_getfield(L, 1, "select") != LUA_TNIL)
    assigns(L, lua_gettop(L), "curve: select", &d->select, &d->nselect);
  lua_pop(L, 1);
  c = grow(L, &d->columns, &d->ncolumns, sizeof *c);
  if (!(c->column = opt_string(L, 1, "curve", "x", 0, NULL)) ||
      !(d->column = opt_string(L, 1, "curve", "y", 0, NULL)))
    luaL_error(L, "curve: name the grid's column x and the statistic's column y");
  c->param = opt_string(L, 1, "curve", "param", 0, c->column);
  c->scale = opt_number(L, 1, "curve", "scale", 1.0);
  q = grow(L, &d->quantities, &d->nquantities, sizeof *q);
  q->quantity = dup_or_die(L, d->column);
  q->output = opt_string(L, 1, "curve", "output", 0, NULL);
  q->stat = opt_string(L, 1, "curve", "stat", 0, NULL);
  q->time = NAN;
  if (!q->output || !q->stat) { /* from y = "OUTPUT:STAT" */
    const char *colon = strchr(d->column, ':');
    if (!colon)
      luaL_error(L, "curve: y = '%s' is not OUTPUT:STAT: give output = and stat =", d->column);
    if (!q->output) {
      q->output = dup_or_die(L, d->column);
      q->output[colon - d->column] = '\0';
    }
    if (!q->stat) q->stat = dup_or_die(L, colon + 1);
  }
  return 0;
}

static int l_loss(lua_State *L) {
  static const char *const known[] = {"scale", NULL};
  ttb_fit_spec *s = spec_of(L);
  char *kind;
  check_fields(L, 1, "loss", known, 1);
  kind = opt_string(L, 1, "loss", NULL, 1, "none");
  s->loss_scale = opt_number(L, 1, "loss", "scale", 1.0);
  if (strcmp(kind, "none") == 0) s->loss = TTB_LOSS_NONE;
  else if (strcmp(kind, "huber") == 0) s->loss = TTB_LOSS_HUBER;
  else if (strcmp(kind, "cauchy") == 0) s->loss = TTB_LOSS_CAUCHY;
  else {
    lua_pushstring(L, kind);
    free(kind);
    return luaL_error(L, "loss: unknown loss '%s' (none, huber, cauchy)", lua_tostring(L, -1));
  }
  free(kind);
  if (!(s->loss_scale > 0.0)) luaL_error(L, "loss: scale must be positive");
  return 0;
}

/* solver's whole-number field key, in [lo, hi]. */
static int opt_count(lua_State *L, const char *key, int lo, int hi, int def) {
  double v = opt_number(L, 1, "solver", key, def);
  if (!(v >= lo && v <= hi) || v != floor(v))
    ttb_sandbox_raise(L, "solver: %s = %g must be a whole number from %d to %d", key, v, lo, hi);
  return (int)v;
}

static int l_solver(lua_State *L) {
  static const char *const known[] = {"method", "linear_solver", "max_order", "hht_alpha",
                                      "dt", "rtol", "atol", "max_iterations", "threads",
                                      "from_rest", "t_end", "feature_outputs", "tolerance",
                                      NULL};
  ttb_fit_spec *s = spec_of(L);
  check_fields(L, 1, "solver", known, 0);
  where(L, s->solver_where);
  free(s->method);
  s->method = opt_string(L, 1, "solver", "method", 0, NULL);
  free(s->linear_solver);
  s->linear_solver = opt_string(L, 1, "solver", "linear_solver", 0, NULL);
  s->dt = opt_number(L, 1, "solver", "dt", s->dt);
  s->rtol = opt_number(L, 1, "solver", "rtol", s->rtol);
  s->atol = opt_number(L, 1, "solver", "atol", s->atol);
  s->t_end = opt_number(L, 1, "solver", "t_end", s->t_end);
  s->tolerance = opt_number(L, 1, "solver", "tolerance", s->tolerance);
  s->hht_alpha = opt_number(L, 1, "solver", "hht_alpha", s->hht_alpha);
  s->max_order = opt_count(L, "max_order", 0, 5, s->max_order);
  s->max_iterations = opt_count(L, "max_iterations", 0, 100000, s->max_iterations);
  s->threads = opt_count(L, "threads", 0, 1024, s->threads);
  s->feature_outputs = opt_count(L, "feature_outputs", 1, 10000000, s->feature_outputs);
  s->from_rest = opt_bool(L, 1, "solver", "from_rest");
  if (s->dt < 0.0) ttb_sandbox_raise(L, "solver: dt %g must not be negative", s->dt);
  return 0;
}

/* The fit language over the sandbox's environment (ttb_sandbox.h). */
static int load_protected(lua_State *L) {
  static const luaL_Reg calls[] = {{"model", l_model}, {"fit", l_fit}, {"fix", l_fix},
                                   {"input", l_input},
                                   {"data", l_data}, {"features", l_features},
                                   {"curve", l_curve},
                                   {"loss", l_loss}, {"solver", l_solver}, {NULL, NULL}};
  ttb_fit_spec *s = lua_touserdata(L, 1);
  ttb_sandbox_push_env(L);
  lua_pushlightuserdata(L, s);
  luaL_setfuncs(L, calls, 1);
  ttb_sandbox_seal(L, -1);
  if (ttb_sandbox_load(L, s->file, -1) != LUA_OK) return lua_error(L);
  lua_call(L, 0, 0);
  return 0;
}

int ttb_fit_spec_load(const char *path, ttb_fit_spec *s, ttb_error *err) {
  ttb_sandbox_limits limits = ttb_sandbox_reading_limits();
  lua_State *L = ttb_sandbox_open(&limits);
  int rc;
  ttb_fit_spec_init(s);
  if (!L || !(s->file = strdup(path))) {
    ttb_sandbox_close(L);
    return ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
  }
  lua_pushcfunction(L, load_protected);
  lua_pushlightuserdata(L, s);
  rc = lua_pcall(L, 1, 0, 0);
  if (rc != LUA_OK) {
    rc = ttb_fail(err, TTB_EINVAL, "%s", ttb_sandbox_message(L, rc));
  } else if (!s->model) {
    rc = ttb_fail(err, TTB_EINVAL, "%s: names no model: add model \"<name or file.lua>\"", path);
  } else if (s->nparams == 0) {
    rc = ttb_fail(err, TTB_EINVAL, "%s: fits no parameter: add fit { \"name\", start = ... }",
                  path);
  } else if (s->ndata == 0) {
    rc = ttb_fail(err, TTB_EINVAL, "%s: has no data: add data { \"file.csv\", output = ... }",
                  path);
  }
  ttb_sandbox_close(L);
  return rc;
}
