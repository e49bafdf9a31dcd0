/* ttb_sandbox.c: the restricted Lua environment with its memory, instruction
   and CPU-time limits, and the library functions that loop in C charged to
   the instruction budget before they run. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sandbox.h"

#include <lauxlib.h>
#include <limits.h>
#include <lualib.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ttb_fs.h"

#define HOOK_EVERY 10000 /* instructions between budget checks */
#define BYTES_PER_INSTRUCTION 1 /* an allocated byte costs one instruction of the budget */
#define ELEMENT_COST 20          /* a table element handled in C (a comparison of a sort) */
#define CALL_COST 100            /* a call, as this hook sees each (its own time, mostly) */
#define LIBS_KEY "ttb.sandbox.libs"

typedef struct budget {
  lua_State *L;    /* the state, once made */
  size_t used, cap;
  long long left;
  timer_t timer;   /* the CPU-time limit's timer, when there is one */
  char where[256]; /* the line running at the last hook, for a failed allocation */
  char msg[400];
} budget;

static void count_hook(lua_State *L, lua_Debug *ar);

static void *limited_alloc(void *ud, void *ptr, size_t osize, size_t nsize) {
  budget *b = ud;
  if (!ptr) osize = 0;
  if (nsize == 0) {
    free(ptr);
    b->used -= osize;
    return NULL;
  }
  if (nsize > osize && b->used + (nsize - osize) > b->cap) return NULL; /* a memory error */
  ptr = realloc(ptr, nsize);
  if (ptr) b->used += nsize - osize;
  if (ptr && nsize > osize && (b->left -= (long long)((nsize - osize) / BYTES_PER_INSTRUCTION)) <= 0 &&
      b->L)
    lua_sethook(b->L, count_hook, LUA_MASKCOUNT, 1); /* spent: stop at the next instruction */
  return ptr;
}

static budget *budget_of(lua_State *L) {
  void *ud;
  lua_getallocf(L, &ud);
  return ud;
}

/* Raises msg at the line running now (level 0 is the Lua function a hook
   interrupts). */
static void hook_error(lua_State *L, const char *msg) {
  luaL_where(L, 0);
  lua_pushstring(L, msg);
  lua_concat(L, 2);
  lua_error(L);
}

/* Remembers in b->where the line of the Lua function at stack level `level`. */
static void note_line(lua_State *L, budget *b, int level) {
  lua_Debug ar;
  if (lua_getstack(L, level, &ar) && lua_getinfo(L, "Sl", &ar) && ar.currentline > 0)
    snprintf(b->where, sizeof b->where, "%s:%d", ar.short_src, ar.currentline);
}

/* Spends the budget; once it is gone, every later instruction fails too. A
   heap close to its cap is stopped here, where the line is known (the cap
   itself fails an allocation with Lua's bare "not enough memory"). */
static void count_hook(lua_State *L, lua_Debug *ar) {
  budget *b = budget_of(L);
  char msg[160];
  if (ar->event == LUA_HOOKCALL || ar->event == LUA_HOOKTAILCALL) {
    note_line(L, b, 1); /* a function called from a Lua line: remember the line */
    if ((b->left -= CALL_COST) <= 0) lua_sethook(L, count_hook, LUA_MASKCOUNT, 1); /* stop next */
    return;
  }
  if (lua_getinfo(L, "Sl", ar) && ar->currentline > 0)
    snprintf(b->where, sizeof b->where, "%s:%d", ar->short_src, ar->currentline);
  if ((b->left -= HOOK_EVERY) <= 0) {
    lua_sethook(L, count_hook, LUA_MASKCOUNT, 1);
    hook_error(L, "the file ran out of its instruction budget (an endless loop?)");
  }
  if (b->used > b->cap / 10 * 9) {
    b->cap = b->used + b->cap / 10; /* room to raise the error and unwind */
    snprintf(msg, sizeof msg, "the file uses more than %zu MiB of memory (a table without bound?)",
             b->used >> 20);
    hook_error(L, msg);
  }
}

/* ---- the CPU-time limit: a timer on the reading thread's CPU clock ---- */

static budget *volatile timed;  /* the one state under a CPU-time limit */
static char timed_tail[160];    /* the message after the line */
static struct sigaction old_xcpu;

static void append(char *buf, size_t *n, size_t size, const char *s) {
  while (*s && *n + 1 < size) buf[(*n)++] = *s++;
}

/* Async-signal-safe: writes "ttb: FILE:LINE: ..." and ends the process (a
   C function may be running, which no Lua error can interrupt). */
static void on_cpu_limit(int sig) {
  char msg[512];
  size_t n = 0;
  (void)sig;
  append(msg, &n, sizeof msg, "ttb: ");
  append(msg, &n, sizeof msg, timed ? timed->where : "");
  append(msg, &n, sizeof msg, timed_tail);
  (void)!write(2, msg, n);
  _exit(1);
}

static void start_timer(budget *b, double seconds) {
  struct sigevent ev;
  struct itimerspec when;
  struct sigaction sa;
  if (timed) return; /* a state opened while another is read counts in that one's time */
  memset(&ev, 0, sizeof ev);
  ev.sigev_notify = SIGEV_SIGNAL;
  ev.sigev_signo = SIGXCPU;
  if (timer_create(CLOCK_THREAD_CPUTIME_ID, &ev, &b->timer) != 0) return;
  snprintf(timed_tail, sizeof timed_tail,
           ": reading the file took more than %g s of CPU time (TTB_READ_MAX_SECONDS)\n", seconds);
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_cpu_limit;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGXCPU, &sa, &old_xcpu);
  memset(&when, 0, sizeof when);
  when.it_value.tv_sec = (time_t)seconds;
  when.it_value.tv_nsec = (long)((seconds - floor(seconds)) * 1e9);
  timed = b;
  timer_settime(b->timer, 0, &when, NULL);
}

static void stop_timer(budget *b) {
  if (timed != b) return;
  timer_delete(b->timer);
  sigaction(SIGXCPU, &old_xcpu, NULL);
  timed = NULL;
}

ttb_sandbox_limits ttb_sandbox_reading_limits(void) {
  ttb_sandbox_limits l = {0, 0, TTB_SANDBOX_SECONDS};
  const char *v = getenv("TTB_READ_MAX_SECONDS");
  char *end;
  double d = v && *v ? strtod(v, &end) : 0;
  if (v && *v && !*end && d > 0 && d < 1e9) l.seconds = d;
  return l;
}

lua_State *ttb_sandbox_open(const ttb_sandbox_limits *limits) {
  budget *b = calloc(1, sizeof *b);
  lua_State *L;
  if (!b) return NULL;
  b->cap = limits && limits->memory ? limits->memory : TTB_SANDBOX_MEMORY;
  b->left = limits && limits->instructions ? limits->instructions : TTB_SANDBOX_INSTRUCTIONS;
  if (!(L = lua_newstate(limited_alloc, b))) {
    free(b);
    return NULL;
  }
  b->L = L;
  lua_sethook(L, count_hook, LUA_MASKCOUNT | LUA_MASKCALL, HOOK_EVERY);
  if (limits && limits->seconds > 0) start_timer(b, limits->seconds);
  return L;
}

void ttb_sandbox_close(lua_State *L) {
  budget *b;
  if (!L) return;
  b = budget_of(L);
  lua_close(L);
  stop_timer(b);
  free(b);
}

static int l_print(lua_State *L) {
  int n = lua_gettop(L), i;
  for (i = 1; i <= n; ++i) {
    fputs(luaL_tolstring(L, i, NULL), stderr);
    lua_pop(L, 1);
    fputc(i < n ? '\t' : '\n', stderr);
  }
  return 0;
}

static int env_index(lua_State *L) {
  return luaL_error(L, "unknown name '%s'", luaL_checkstring(L, 2));
}

static int env_newindex(lua_State *L) {
  return luaL_error(L, "assignment to undeclared global '%s': declare it local",
                    luaL_checkstring(L, 2));
}

/* ---- the library functions that loop in C, charged before they run ---- */

enum charge_kind {
  CHARGE_STRINGS, /* the bytes of its string arguments */
  CHARGE_BYTES,   /* string.byte: one byte, or the string for a range */
  CHARGE_REP,     /* string.rep: its copies (even of an empty string) */
  CHARGE_FIND,    /* string.find, match, gsub: the pattern's worst case */
  CHARGE_GMATCH,  /* string.gmatch: the same over the whole iteration ('^' is no anchor) */
  CHARGE_RANGE,   /* table.concat, table.unpack: elements i..j (j default #t) */
  CHARGE_MOVE,    /* table.move: elements f..e */
  CHARGE_LENGTH,  /* table.insert, table.remove: #t shifted */
  CHARGE_SORT,    /* table.sort: n log2 n comparisons */
  CHECK_METATABLE /* setmetatable: nothing to charge, a metatable to check */
};

/* Raises msg at the calling line of the description file (stack level 1,
   the Lua function that called the charged one). */
static void raise_at_caller(lua_State *L, const char *msg) {
  luaL_where(L, 1);
  lua_pushstring(L, msg);
  lua_concat(L, 2);
  lua_error(L);
}

/* Takes cost from the budget, or raises an error at the calling line. */
static void spend(lua_State *L, double cost, const char *name) {
  budget *b = budget_of(L);
  char msg[300];
  if (b->left <= 0) raise_at_caller(L, "the file ran out of its instruction budget (an endless loop?)");
  if (cost < 0) cost = 0; /* e.g. a __len below zero: the function refuses or does nothing */
  if (!(cost <= (double)b->left)) { /* (what is left exactly is spent: the next step runs out) */
    b->left = 0;
    snprintf(msg, sizeof msg, "%s would take up to %.3g steps, beyond what is left of the file's "
             "instruction budget (a pattern with many repetitions, a range without bound?)", name, cost);
    raise_at_caller(L, msg);
  }
  b->left -= (long long)cost;
}

/* setmetatable's check: no finalizer (__gc runs with the hooks off, out of
   the budget's reach) and no __close. */
static void check_metatable(lua_State *L) {
  static const char *const refused[] = {"__gc", "__close", NULL};
  const char *const *k;
  char msg[120];
  if (lua_type(L, 2) != LUA_TTABLE) return;
  for (k = refused; *k; k++) {
    lua_pushstring(L, *k);
    if (lua_rawget(L, 2) != LUA_TNIL) {
      snprintf(msg, sizeof msg, "setmetatable: %s is not available to description files", *k);
      raise_at_caller(L, msg);
    }
    lua_pop(L, 1);
  }
}

static double string_bytes(lua_State *L) {
  double n = 0;
  int i, top = lua_gettop(L);
  for (i = 1; i <= top; ++i)
    if (lua_type(L, i) == LUA_TSTRING) n += (double)lua_rawlen(L, i);
  return n;
}

/* Argument i as a number, or fallback when it is absent (nil). */
static double number_arg(lua_State *L, int i, double fallback) {
  int is_number;
  double v = lua_tonumberx(L, i, &is_number);
  return is_number ? v : fallback;
}

/* The length #t of argument i (its __len, as the function itself takes it),
   0 when it is not a table. */
static double length_arg(lua_State *L, int i) {
  return lua_type(L, i) == LUA_TTABLE ? (double)luaL_len(L, i) : 0;
}

/* The end of the set that starts at p[i] == '[' (after Lua's rules: a ']'
   right after "[" or "[^" belongs to the set, "%]" too). */
static size_t set_end(const char *p, size_t m, size_t i) {
  size_t j = i + 1;
  if (j < m && p[j] == '^') j++;
  do {
    if (j >= m) return m;
    if (p[j++] == '%' && j < m) j++;
  } while (j < m && p[j] != ']');
  return j < m ? j + 1 : m;
}

/* An upper bound on the steps of matching pattern p (m bytes) over a subject
   of n bytes: at every start (or the first, when anchored), each repeated
   item (*, +, -) tries up to n + 1 lengths, each optional one (?) two, and
   the leaves cost the pattern's length plus n for each %b or back reference. */
static double pattern_cost(const char *p, size_t m, double n, int anchors) {
  double choices = 1, heavy = 0;
  size_t i = 0, end;
  int anchored = anchors && m > 0 && p[0] == '^';
  if (anchored) i = 1;
  while (i < m) {
    if (p[i] == '(' || p[i] == ')' || (p[i] == '$' && i + 1 == m)) {
      i++;
      continue;
    }
    if (p[i] == '%' && i + 1 < m && p[i + 1] == 'b') {
      heavy++;
      i += 4;
      continue;
    }
    if (p[i] == '%' && i + 1 < m && p[i + 1] == 'f') {
      i = i + 2 < m && p[i + 2] == '[' ? set_end(p, m, i + 2) : i + 2;
      continue;
    }
    if (p[i] == '%' && i + 1 < m && p[i + 1] >= '0' && p[i + 1] <= '9') {
      heavy++;
      i += 2;
      continue;
    }
    end = p[i] == '[' ? set_end(p, m, i) : p[i] == '%' ? i + 2 : i + 1;
    if (end < m && (p[end] == '*' || p[end] == '+' || p[end] == '-'))
      choices *= n + 1, end++;
    else if (end < m && p[end] == '?')
      choices *= 2, end++;
    i = end;
  }
  return (anchored ? 1 : n + 1) * 2 * choices * ((double)m + 1 + heavy * (n + 1));
}

/* A charged library function: upvalue 1 the function (a C function without
   upvalues), 2 the kind of charge, 3 its name for messages. Spends what the
   function is about to do with these arguments, then runs it in this same
   call, so that its own errors name the calling line of the description file. */
static int charged(lua_State *L) {
  lua_CFunction f = lua_tocfunction(L, lua_upvalueindex(1));
  int kind = (int)lua_tointeger(L, lua_upvalueindex(2));
  const char *name = lua_tostring(L, lua_upvalueindex(3));
  double cost = string_bytes(L), a, z;
  size_t n, m;
  const char *p;
  switch (kind) {
    case CHARGE_REP: /* n copies of s and sep; beyond INT_MAX bytes Lua refuses at once */
      a = number_arg(L, 2, 0);
      z = a * ((lua_type(L, 1) == LUA_TSTRING ? (double)lua_rawlen(L, 1) : 0) +
               (lua_type(L, 3) == LUA_TSTRING ? (double)lua_rawlen(L, 3) : 0));
      if (a > 0) cost += z > INT_MAX ? 0 : z + a;
      break;
    case CHARGE_BYTES:
      cost = lua_isnoneornil(L, 3) ? 1 : cost;
      break;
    case CHARGE_FIND:
    case CHARGE_GMATCH:
      if (lua_type(L, 1) != LUA_TSTRING || lua_type(L, 2) != LUA_TSTRING) break;
      n = lua_rawlen(L, 1);
      p = lua_tolstring(L, 2, &m);
      cost += lua_toboolean(L, 4) && strcmp(name, "string.find") == 0
                  ? ((double)n + 1) * ((double)m + 1) /* plain */
                  : pattern_cost(p, m, (double)n, kind == CHARGE_FIND);
      break;
    case CHARGE_RANGE:
      m = strcmp(name, "table.concat") == 0 ? 3 : 2; /* the argument i */
      a = number_arg(L, (int)m, 1);
      z = lua_isnoneornil(L, (int)m + 1) ? length_arg(L, 1) : number_arg(L, (int)m + 1, 0);
      cost += z >= a ? (z - a + 1) * ELEMENT_COST : 0;
      break;
    case CHARGE_MOVE:
      a = number_arg(L, 2, 1), z = number_arg(L, 3, 0);
      cost += z >= a ? (z - a + 1) * ELEMENT_COST : 0;
      break;
    case CHARGE_LENGTH:
      cost += length_arg(L, 1) * ELEMENT_COST;
      break;
    case CHARGE_SORT:
      z = length_arg(L, 1);
      cost += z > 1 ? z * log2(z) * 2 * ELEMENT_COST : 0;
      break;
    case CHECK_METATABLE:
      check_metatable(L);
      break;
  }
  spend(L, cost, name);
  return f(L);
}

/* Replaces field `field` of the table at index lib by its charged version
   (name is how messages call it). */
static void wrap(lua_State *L, int lib, const char *field, const char *name, int kind) {
  lib = lua_absindex(L, lib);
  lua_getfield(L, lib, field);
  lua_pushinteger(L, kind);
  lua_pushstring(L, name);
  lua_pushcclosure(L, charged, 3);
  lua_setfield(L, lib, field);
}

/* A copy of the library table at index lib without the names in drop, into
   field name of the table at index into. */
static void copy_library(lua_State *L, int lib, int into, const char *name,
                         const char *const *drop) {
  lua_newtable(L);
  lua_pushnil(L);
  while (lua_next(L, lib)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_settable(L, -4);
  }
  for (; *drop; drop++) {
    lua_pushnil(L);
    lua_setfield(L, -2, *drop);
  }
  lua_setfield(L, into, name);
}

/* The charged functions of the safe libraries (the rest run in bounded time:
   a fixed amount of work, work a Lua callback pays for, or work in
   proportion to what they allocate, e.g. string.sub, which is charged). */
static void charge_libraries(lua_State *L, int safe) {
  static const struct {
    const char *lib, *field, *name;
    int kind;
  } list[] = {
      {NULL, "print", "print", CHARGE_STRINGS},
      {NULL, "tonumber", "tonumber", CHARGE_STRINGS},
      {NULL, "unpack", "unpack", CHARGE_RANGE},
      {NULL, "setmetatable", "setmetatable", CHECK_METATABLE},
      {LUA_STRLIBNAME, "byte", "string.byte", CHARGE_BYTES},
      {LUA_STRLIBNAME, "format", "string.format", CHARGE_STRINGS},
      {LUA_STRLIBNAME, "lower", "string.lower", CHARGE_STRINGS},
      {LUA_STRLIBNAME, "upper", "string.upper", CHARGE_STRINGS},
      {LUA_STRLIBNAME, "reverse", "string.reverse", CHARGE_STRINGS},
      {LUA_STRLIBNAME, "rep", "string.rep", CHARGE_REP},
      {LUA_STRLIBNAME, "find", "string.find", CHARGE_FIND},
      {LUA_STRLIBNAME, "match", "string.match", CHARGE_FIND},
      {LUA_STRLIBNAME, "gsub", "string.gsub", CHARGE_FIND},
      {LUA_STRLIBNAME, "gmatch", "string.gmatch", CHARGE_GMATCH},
      {LUA_TABLIBNAME, "concat", "table.concat", CHARGE_RANGE},
      {LUA_TABLIBNAME, "unpack", "table.unpack", CHARGE_RANGE},
      {LUA_TABLIBNAME, "move", "table.move", CHARGE_MOVE},
      {LUA_TABLIBNAME, "insert", "table.insert", CHARGE_LENGTH},
      {LUA_TABLIBNAME, "remove", "table.remove", CHARGE_LENGTH},
      {LUA_TABLIBNAME, "sort", "table.sort", CHARGE_SORT},
  };
  size_t i;
  for (i = 0; i < sizeof list / sizeof list[0]; ++i) {
    if (list[i].lib) lua_getfield(L, safe, list[i].lib);
    else lua_pushvalue(L, safe);
    wrap(L, -1, list[i].field, list[i].name, list[i].kind);
    lua_pop(L, 1);
  }
}

/* Once per state: the real libraries (base, math, string, table only) and
   the safe subset of them in the registry; strings' methods are the safe
   string table. */
static void build_libs(lua_State *L) {
  static const char *const base_names[] = {"assert", "error", "ipairs", "pairs", "next",
                                           "select", "tonumber", "tostring", "type",
                                           "rawequal", "rawget", "rawlen", "setmetatable",
                                           "getmetatable", "pcall", NULL};
  static const char *const no_math[] = {"random", "randomseed", NULL};
  static const char *const no_string[] = {"dump", "pack", "packsize", "unpack", NULL};
  static const char *const none[] = {NULL};
  const char *const *n;
  int top = lua_gettop(L), base = top + 1, safe = top + 5;
  luaL_requiref(L, LUA_GNAME, luaopen_base, 0);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 0);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 0);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 0);
  lua_newtable(L);
  for (n = base_names; *n; n++) {
    lua_getfield(L, base, *n);
    lua_setfield(L, safe, *n);
  }
  lua_pushcfunction(L, l_print);
  lua_setfield(L, safe, "print");
  copy_library(L, top + 2, safe, LUA_MATHLIBNAME, no_math);
  copy_library(L, top + 3, safe, LUA_STRLIBNAME, no_string);
  copy_library(L, top + 4, safe, LUA_TABLIBNAME, none);
  lua_getfield(L, top + 4, "unpack");
  lua_setfield(L, safe, "unpack");
  charge_libraries(L, safe);
  lua_pushliteral(L, "");
  lua_getmetatable(L, -1);
  lua_getfield(L, safe, LUA_STRLIBNAME);
  lua_setfield(L, -2, "__index");
  ttb_sandbox_lock(L, -1);
  lua_pop(L, 2);
  lua_setfield(L, LUA_REGISTRYINDEX, LIBS_KEY);
  lua_settop(L, top);
}

void ttb_sandbox_push_env(lua_State *L) {
  int env;
  if (lua_getfield(L, LUA_REGISTRYINDEX, LIBS_KEY) != LUA_TTABLE) {
    lua_pop(L, 1);
    build_libs(L);
    lua_getfield(L, LUA_REGISTRYINDEX, LIBS_KEY);
  }
  lua_newtable(L);
  env = lua_gettop(L);
  lua_pushnil(L);
  while (lua_next(L, env - 1)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_rawset(L, env);
  }
  lua_remove(L, env - 1);
}

void ttb_sandbox_seal(lua_State *L, int env) {
  env = lua_absindex(L, env);
  lua_newtable(L);
  lua_pushcfunction(L, env_index);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, env_newindex);
  lua_setfield(L, -2, "__newindex");
  ttb_sandbox_lock(L, -1);
  lua_setmetatable(L, env);
}

int ttb_sandbox_load(lua_State *L, const char *path, int env) {
  budget *b = budget_of(L);
  ttb_error err;
  size_t len;
  char *text, *chunk;
  int rc;
  env = lua_absindex(L, env);
  snprintf(b->where, sizeof b->where, "%s", path); /* until a line is seen */
  if (!(text = ttb_read_regular(path, TTB_SANDBOX_FILE_MAX, "description file", &len, &err))) {
    lua_pushstring(L, err.msg);
    return LUA_ERRFILE;
  }
  chunk = text;
  if (len >= 3 && memcmp(chunk, "\xEF\xBB\xBF", 3) == 0) chunk += 3; /* a UTF-8 byte-order mark */
  if (*chunk == '#')                                                 /* a first line "#!..." */
    while (*chunk && *chunk != '\n') chunk++;
  lua_pushfstring(L, "@%s", path);
  rc = luaL_loadbufferx(L, chunk, len - (size_t)(chunk - text), lua_tostring(L, -1), "t");
  free(text);
  lua_remove(L, -2);
  if (rc != LUA_OK) {
    const char *m = lua_tostring(L, -1);
    if (m && strncmp(m, path, strlen(path)) != 0) { /* e.g. a binary chunk: name the file */
      lua_pushfstring(L, "%s: %s", path, m);
      lua_remove(L, -2);
    }
    return rc;
  }
  lua_pushvalue(L, env);
  lua_setupvalue(L, -2, 1);
  return LUA_OK;
}

const char *ttb_sandbox_last_line(lua_State *L) { return budget_of(L)->where; }

const char *ttb_sandbox_message(lua_State *L, int status) {
  budget *b = budget_of(L);
  const char *m = lua_tostring(L, -1);
  size_t len = m ? strlen(m) : 0;
  if (status == LUA_ERRMEM)
    snprintf(b->msg, sizeof b->msg, "%s%sthe file needs more than %zu MiB of memory (a table without bound?)",
             b->where, b->where[0] ? ": " : "", b->cap >> 20);
  else if (!m)
    snprintf(b->msg, sizeof b->msg, "%s%sthe file raised an error that is not a message (a %s)",
             b->where, b->where[0] ? ": " : "", luaL_typename(L, -1));
  else
    snprintf(b->msg, sizeof b->msg, "%.*s%s", (int)(len > 300 ? 300 : len), m, len > 300 ? "..." : "");
  return b->msg;
}

int ttb_sandbox_raise(lua_State *L, const char *fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return luaL_error(L, "%s", msg);
}

void ttb_sandbox_lock(lua_State *L, int mt) {
  mt = lua_absindex(L, mt);
  lua_pushliteral(L, "locked");
  lua_setfield(L, mt, "__metatable");
}
