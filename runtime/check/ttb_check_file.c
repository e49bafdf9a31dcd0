/* ttb_check_file.c: bridge files and the HSLM-A table, read in the sandbox. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_check_file.h"

#include <lauxlib.h>
#include <lua.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_sandbox.h"
#include "ttb_text.h"

#define MAX_FILE_BYTES (1L << 20)


/* ---- bridge files ---- */

static const char *const bridge_fields[] = {"name", "span", "EI", "mass", "structure",
                                            "ballasted", "line_speed", "lowest_speed",
                                            "speed_step", "track", "vehicles", "deck",
                                            "elements", NULL};

/* Field key of the table at 1 as a number: missing (required) or not finite
   is an error naming the field and its meaning. */
static double number(lua_State *L, const char *key, const char *meaning, int required,
                     double def) {
  int t = lua_getfield(L, 1, key);
  double v = def;
  if (t == LUA_TNIL && required)
    ttb_sandbox_raise(L, "bridge: %s is missing (%s)", key, meaning);
  else if (t != LUA_TNIL && t != LUA_TNUMBER)
    ttb_sandbox_raise(L, "bridge: %s must be a number (%s), not a %s", key, meaning, lua_typename(L, t));
  if (t == LUA_TNUMBER) v = lua_tonumber(L, -1);
  if (isnan(v)) ttb_sandbox_raise(L, "bridge: %s is not a number (%s)", key, meaning);
  if (!isfinite(v)) ttb_sandbox_raise(L, "bridge: %s = %g is not a finite number (%s)", key, v, meaning);
  lua_pop(L, 1);
  return v;
}

static void positive(lua_State *L, const char *key, double v, const char *meaning) {
  if (!(v > 0.0)) ttb_sandbox_raise(L, "bridge: %s = %g must be positive (%s)", key, v, meaning);
}

/* The bridges the check's method is for (the HSLM-A model of a simply
   supported span, EN 1991-2 6.4.6): outside them the modes are not a
   railway bridge's, and the crossings' steps (set by the top mode, 9 n_0
   or more) would run without end. */
#define SPAN_MIN 2.0     /* m */
#define SPAN_MAX 1000.0  /* m */
#define EI_MIN 1e6       /* N m^2 */
#define EI_MAX 1e14      /* N m^2 */
#define MASS_MIN 100.0   /* kg/m */
#define MASS_MAX 1e6     /* kg/m */
#define N0_MAX 100.0     /* Hz: Figure 6.10's upper limit is 33 Hz at 4 m */
#define CROSSINGS_MAX 20000 /* speeds times trains */

static void within(lua_State *L, const char *key, double v, double lo, double hi,
                   const char *meaning) {
  if (!(v >= lo && v <= hi))
    ttb_sandbox_raise(L, "bridge: %s = %g is beyond the bridges the check is for: give %g to %g "
                      "(%s)", key, v, lo, hi, meaning);
}

/* The first frequency and the number of crossings, of the bridge read. */
static void bound_work(lua_State *L, const ttb_bridge *b) {
  double n0 = ttb_en_frequency(1, b->span, b->EI, b->mass);
  double speeds = floor((1.2 * b->line_speed - b->lowest_speed) / b->speed_step) + 1;
  double crossings = speeds * (b->coupled ? 1 : TTB_HSLM_TRAINS);
  if (!(n0 <= N0_MAX))
    ttb_sandbox_raise(L, "bridge: span = %g m, EI = %g N m^2 and mass = %g kg/m give n_0 = %.4g "
                      "Hz, beyond the %g Hz of any railway span (Figure 6.10 of EN 1991-2 ends "
                      "at 33 Hz): is EI in N m^2 and mass in kg/m?", b->span, b->EI, b->mass, n0,
                      N0_MAX);
  if (crossings > CROSSINGS_MAX)
    ttb_sandbox_raise(L, "bridge: speed_step = %g km/h gives %.0f speeds, %.0f crossings with %d "
                      "train%s, more than %d: a larger speed_step", b->speed_step, speeds,
                      crossings, b->coupled ? 1 : TTB_HSLM_TRAINS, b->coupled ? "" : "s",
                      CROSSINGS_MAX);
}

static const char *text(lua_State *L, const char *key, const char *def) {
  int t = lua_getfield(L, 1, key);
  const char *s = def;
  if (t == LUA_TSTRING) s = lua_tostring(L, -1);
  else if (t != LUA_TNIL) ttb_sandbox_raise(L, "bridge: %s must be a string, not a %s", key, lua_typename(L, t));
  lua_pop(L, 1); /* the string stays alive in the table */
  return s;
}

static int l_bridge(lua_State *L) {
  ttb_bridge *b = lua_touserdata(L, lua_upvalueindex(1));
  const char *s;
  int t;
  luaL_where(L, 1);
  snprintf(b->where, sizeof b->where, "%s", lua_tostring(L, -1));
  lua_pop(L, 1);
  while (b->where[0] && strchr(": ", b->where[strlen(b->where) - 1]))
    b->where[strlen(b->where) - 1] = '\0'; /* "file:line" */
  if (b->span > 0.0) luaL_error(L, "bridge: given twice (one bridge a file)");
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    const char *const *k;
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) luaL_error(L, "bridge: fields are named: bridge { span = 20, ... }");
    for (k = bridge_fields; *k && strcmp(*k, lua_tostring(L, -1)) != 0; k++) {}
    if (!*k)
      ttb_sandbox_raise(L, "bridge: unknown field '%.64s' (known: name, span, EI, mass, structure, ballasted, "
            "line_speed, lowest_speed, speed_step, track, vehicles, deck, elements)", lua_tostring(L, -1));
  }
  snprintf(b->name, sizeof b->name, "%s", text(L, "name", ""));
  if (ttb_text_has_control(b->name, 0))
    luaL_error(L, "bridge: name must be one line of text (it holds a control character)");
  b->span = number(L, "span", "the span L [m]", 1, 0.0);
  positive(L, "span", b->span, "the span L [m]");
  b->EI = number(L, "EI", "the bending stiffness [N m^2]", 1, 0.0);
  positive(L, "EI", b->EI, "the bending stiffness [N m^2]");
  b->mass = number(L, "mass", "the mass per length [kg/m]", 1, 0.0);
  positive(L, "mass", b->mass, "the mass per length [kg/m]");
  b->line_speed = number(L, "line_speed", "the maximum line speed [km/h]", 1, 0.0);
  positive(L, "line_speed", b->line_speed, "the maximum line speed [km/h]");
  b->lowest_speed = number(L, "lowest_speed", "the lowest speed checked [km/h]", 0, 144.0);
  positive(L, "lowest_speed", b->lowest_speed, "the lowest speed checked [km/h]");
  b->speed_step = number(L, "speed_step", "the speed step [km/h]", 0, 1.8);
  positive(L, "speed_step", b->speed_step, "the speed step [km/h]");
  within(L, "span", b->span, SPAN_MIN, SPAN_MAX, "the span L [m]");
  within(L, "EI", b->EI, EI_MIN, EI_MAX, "the bending stiffness [N m^2]");
  within(L, "mass", b->mass, MASS_MIN, MASS_MAX, "the mass per length [kg/m]");
  if (b->line_speed > 1000.0) ttb_sandbox_raise(L, "bridge: line_speed = %g km/h is beyond any train", b->line_speed);
  if (!(b->lowest_speed < 1.2 * b->line_speed))
    ttb_sandbox_raise(L, "bridge: lowest_speed = %g km/h must lie below 1.2 x line_speed = %g km/h",
          b->lowest_speed, 1.2 * b->line_speed);
  if ((1.2 * b->line_speed - b->lowest_speed) / b->speed_step > 10000.0)
    ttb_sandbox_raise(L, "bridge: speed_step = %g km/h gives more than 10000 speeds", b->speed_step);
  s = text(L, "structure", NULL);
  if (!s) luaL_error(L, "bridge: structure is missing (steel_composite, prestressed_concrete or "
                        "reinforced_concrete: EN 1991-2 Table 6.6)");
  if ((t = ttb_en_structure_of(s)) < 0)
    ttb_sandbox_raise(L, "bridge: structure '%.64s' is not one of steel_composite, prestressed_concrete, "
          "reinforced_concrete (filler beams count as reinforced concrete)", s);
  b->structure = (ttb_en_structure)t;
  t = lua_getfield(L, 1, "ballasted");
  if (t != LUA_TBOOLEAN)
    luaL_error(L, t == LUA_TNIL ? "bridge: ballasted is missing (true: ballasted track, false: "
                                  "direct fastening)"
                                : "bridge: ballasted must be true or false");
  b->ballasted = lua_toboolean(L, -1);
  lua_pop(L, 1);
  s = text(L, "track", "standard");
  if (strcmp(s, "standard") != 0 && strcmp(s, "careful") != 0)
    ttb_sandbox_raise(L, "bridge: track '%.64s' is \"standard\" (Phi_3) or \"careful\" (Phi_2)", s);
  b->careful_track = strcmp(s, "careful") == 0;
  s = text(L, "vehicles", "moving_forces");
  if (strcmp(s, "moving_forces") != 0 && strcmp(s, "coupled") != 0)
    ttb_sandbox_raise(L, "bridge: vehicles '%.64s' is \"moving_forces\" (axle loads) or \"coupled\" "
                      "(vehicle models of the trains)", s);
  b->coupled = strcmp(s, "coupled") == 0;
  s = text(L, "deck", "modal");
  if (strcmp(s, "modal") != 0 && strcmp(s, "fe") != 0)
    ttb_sandbox_raise(L, "bridge: deck '%.64s' is \"modal\" (sine modes) or \"fe\" (a beam of "
                      "finite elements)", s);
  b->fe_deck = strcmp(s, "fe") == 0;
  {
    double n = number(L, "elements", "elements of the finite-element deck", 0, 0.0);
    const char *bad = n != 0.0 ? ttb_check_elements_invalid(n) : NULL;
    if (bad) ttb_sandbox_raise(L, "bridge: elements = %g: %s", n, bad);
    if (n != 0.0 && !b->fe_deck)
      ttb_sandbox_raise(L, "bridge: elements = %g belongs to deck = \"fe\"", n);
    b->elements = (int)n;
  }
  bound_work(L, b);
  return 0;
}

static int bridge_protected(lua_State *L) {
  ttb_bridge *b = lua_touserdata(L, 1);
  ttb_sandbox_push_env(L);
  lua_pushlightuserdata(L, b);
  lua_pushcclosure(L, l_bridge, 1);
  lua_setfield(L, -2, "bridge");
  ttb_sandbox_seal(L, -1);
  if (ttb_sandbox_load(L, b->file, -1) != LUA_OK) return lua_error(L);
  lua_call(L, 0, 0);
  return 0;
}

int ttb_bridge_load(const char *path, ttb_bridge *b, ttb_error *err) {
  ttb_sandbox_limits limits = ttb_sandbox_reading_limits();
  lua_State *L;
  int rc;
  memset(b, 0, sizeof *b);
  if ((rc = ttb_input_file(path, MAX_FILE_BYTES, "bridge file", err))) return rc;
  if (strlen(path) >= sizeof b->file)
    return ttb_fail(err, TTB_EINVAL, "bridge file path too long");
  snprintf(b->file, sizeof b->file, "%s", path);
  if (!(L = ttb_sandbox_open(&limits))) return ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
  lua_pushcfunction(L, bridge_protected);
  lua_pushlightuserdata(L, b);
  rc = lua_pcall(L, 1, 0, 0);
  if (rc != LUA_OK) rc = ttb_fail(err, TTB_EINVAL, "%s", ttb_sandbox_message(L, rc));
  else if (!(b->span > 0.0))
    rc = ttb_fail(err, TTB_EINVAL, "%s: describes no bridge: add bridge { span = ..., EI = ..., "
                  "mass = ..., structure = ..., ballasted = ..., line_speed = ... }", path);
  ttb_sandbox_close(L);
  return rc;
}

const char *ttb_check_elements_invalid(double n) {
  if (n >= 4 && n <= TTB_CHECK_ELEMENTS_MAX && n == floor(n) && fmod(n, 4) == 0) return NULL;
  return "a multiple of 4 from 4 to 2000 (midspan and the quarter points are nodes)";
}

/* ---- the HSLM-A table ---- */

static double train_number(lua_State *L, int idx, const char *key, const char *train) {
  double v;
  if (lua_getfield(L, idx, key) != LUA_TNUMBER) ttb_sandbox_raise(L, "hslm: train %s has no number %s", train, key);
  v = lua_tonumber(L, -1);
  if (!(v > 0.0) || !isfinite(v)) ttb_sandbox_raise(L, "hslm: train %s: %s = %g must be positive", train, key, v);
  lua_pop(L, 1);
  return v;
}

static int hslm_protected(lua_State *L) {
  const char *path = lua_touserdata(L, 1);
  ttb_hslm_train *trains = lua_touserdata(L, 2);
  int j, k, top;
  ttb_sandbox_push_env(L);
  ttb_sandbox_seal(L, -1);
  if (ttb_sandbox_load(L, path, -1) != LUA_OK) return lua_error(L);
  lua_call(L, 0, 1);
  top = lua_gettop(L);
  if (!lua_istable(L, top) || lua_getfield(L, top, "trains") != LUA_TTABLE ||
      lua_rawlen(L, -1) != TTB_HSLM_TRAINS)
    ttb_sandbox_raise(L, "%s: expected a table with trains = { %d trains }", path, TTB_HSLM_TRAINS);
  for (j = 0; j < TTB_HSLM_TRAINS; j++) {
    ttb_hslm_train *tr = &trains[j];
    int t = top + 1, n;
    lua_geti(L, t, j + 1);
    if (lua_getfield(L, -1, "name") != LUA_TSTRING) ttb_sandbox_raise(L, "%s: train %d has no name", path, j + 1);
    snprintf(tr->name, sizeof tr->name, "%s", lua_tostring(L, -1));
    lua_pop(L, 1);
    tr->N = (int)train_number(L, t + 1, "N", tr->name);
    tr->D = train_number(L, t + 1, "D", tr->name);
    tr->d = train_number(L, t + 1, "d", tr->name);
    tr->P = train_number(L, t + 1, "P", tr->name);
    if (lua_getfield(L, top, "positions") != LUA_TFUNCTION) ttb_sandbox_raise(L, "%s: no function positions", path);
    lua_pushvalue(L, t + 1);
    lua_call(L, 1, 1);
    n = (int)lua_rawlen(L, -1);
    if (n < 1 || n > TTB_HSLM_MAX_AXLES) ttb_sandbox_raise(L, "hslm: train %s has %d axles", tr->name, n);
    for (k = 0; k < n; k++) {
      lua_geti(L, -1, k + 1);
      tr->x[k] = lua_tonumber(L, -1);
      lua_pop(L, 1);
      if (!isfinite(tr->x[k]) || (k > 0 && !(tr->x[k] >= tr->x[k - 1])))
        ttb_sandbox_raise(L, "hslm: train %s: axle %d is not behind the one before", tr->name, k + 1);
    }
    tr->naxles = n;
    lua_pop(L, 2);
  }
  return 0;
}

int ttb_hslm_load(const char *libdir, ttb_hslm_train *trains, ttb_error *err) {
  char path[4096];
  ttb_sandbox_limits limits = ttb_sandbox_reading_limits();
  lua_State *L;
  int rc;
  snprintf(path, sizeof path, "%s/ttb/en1991/hslm.lua", libdir);
  if ((rc = ttb_input_file(path, MAX_FILE_BYTES, "HSLM table", err))) return rc;
  if (!(L = ttb_sandbox_open(&limits))) return ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
  lua_pushcfunction(L, hslm_protected);
  lua_pushlightuserdata(L, path);
  lua_pushlightuserdata(L, trains);
  rc = lua_pcall(L, 2, 0, 0);
  if (rc != LUA_OK) rc = ttb_fail(err, TTB_EINVAL, "%s", ttb_sandbox_message(L, rc));
  ttb_sandbox_close(L);
  return rc;
}
