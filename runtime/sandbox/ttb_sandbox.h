/*
 * ttb_sandbox.h: the one Lua sandbox of the project, for every description
 * file a user may be handed: model files (ttbgen), fit files (ttb fit) and
 * the description files of later commands.
 *
 * A file runs as a text chunk (never bytecode) read from a regular file
 * (opened without blocking and checked on its descriptor, so a FIFO neither
 * hangs the reader nor is read), whose _ENV is a fresh environment holding
 * only the safe part of Lua's library: assert, error, ipairs, pairs, next,
 * select, tonumber, tostring, type, rawequal, rawget, rawlen, setmetatable
 * (refusing a metatable with __gc or __close: a finalizer runs with the
 * hooks off), getmetatable, pcall, unpack, print (to stderr), and copies of
 * math (without random, randomseed), string (without dump, pack, packsize,
 * unpack) and table. There is no io, os, package, debug, utf8, load or
 * require of Lua's own; the caller adds its language on top
 * (ttb_sandbox_push_env leaves the environment on the stack), then seals it
 * (ttb_sandbox_seal): reading an unknown name or assigning to an undeclared
 * global is then an error naming the line.
 *
 * Limits, so that a file cannot exhaust memory or spin: the state's memory is
 * capped (an error naming the file and line); an instruction budget is spent
 * by the VM's instructions, by every byte allocated, and by the library
 * functions that loop in C before they run (a string.rep's copies, a
 * table.move's or table.concat's elements, a sort's n log n comparisons, a
 * pattern's worst case: its subject length to the power of its repetitions),
 * so that none runs long inside one call; once spent it stays spent (a pcall
 * cannot swallow it). A CPU-time limit (seconds, for the commands' readers;
 * ttbgen has its own over the whole generation) stops the process with the
 * file and line should anything still run too long.
 */
#ifndef TTB_SANDBOX_H
#define TTB_SANDBOX_H

#include <lua.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_sandbox_limits {
  long long instructions; /* Lua VM instructions; 0: TTB_SANDBOX_INSTRUCTIONS */
  size_t memory;          /* bytes the Lua heap may hold; 0: TTB_SANDBOX_MEMORY */
  double seconds;         /* CPU seconds until the process stops; 0: no limit */
} ttb_sandbox_limits;

#define TTB_SANDBOX_INSTRUCTIONS 2000000000LL /* some seconds of Lua */
#define TTB_SANDBOX_MEMORY ((size_t)1 << 30)  /* 1 GiB */
#define TTB_SANDBOX_SECONDS 120.0             /* as ttbgen's default --max-seconds */
#define TTB_SANDBOX_FILE_MAX (16L << 20)      /* a description file of 16 MiB is not one */

/* The limits, as a command's --help states them. */
#define TTB_SANDBOX_HELP                                                                      \
  "  The description file is untrusted: it runs in a Lua sandbox (no os, io or loading of\n" \
  "  code), must be a regular file, may hold 1 GiB and run some seconds of Lua (the library\n" \
  "  functions that loop in C charged before they run), and its reading stops after 120 s\n" \
  "  of CPU time ($TTB_READ_MAX_SECONDS), naming the line.\n"

/* The limits of a command reading a description file (ttb fit, ttb check):
   the default budget and memory, and TTB_SANDBOX_SECONDS of CPU time, or
   $TTB_READ_MAX_SECONDS when it holds a positive number. */
ttb_sandbox_limits ttb_sandbox_reading_limits(void);

/* A new state with the limits (NULL: the defaults), or NULL without memory. */
lua_State *ttb_sandbox_open(const ttb_sandbox_limits *limits);
void ttb_sandbox_close(lua_State *L);

/* Pushes a fresh environment (see above). */
void ttb_sandbox_push_env(lua_State *L);

/* Makes the environment at index env strict: unknown names and assignments
   to undeclared globals are errors (fields are added with rawset after). */
void ttb_sandbox_seal(lua_State *L, int env);

/* Loads the text file path (a regular file of at most TTB_SANDBOX_FILE_MAX
   bytes) as a chunk whose _ENV is the table at index env: LUA_OK with the
   function pushed, or a Lua status with the message pushed. */
int ttb_sandbox_load(lua_State *L, const char *path, int env);

/* The message of a failed protected call of status on L (its error value on
   top of the stack): the error itself, or for a memory error, the line last
   seen running and the cap. Valid until the next call. */
const char *ttb_sandbox_message(lua_State *L, int status);

/* "file:line" of the Lua line last seen running (at most HOOK_EVERY
   instructions ago), "" before any; safe to read from a signal handler. */
const char *ttb_sandbox_last_line(lua_State *L);

/* luaL_error with the whole of printf's formats (Lua's own lack %g): raises
   "file:line: message" for the calling line of the description file. */
int ttb_sandbox_raise(lua_State *L, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Locks the metatable at index mt: getmetatable returns a placeholder and
   setmetatable refuses, so a file cannot reach or replace the metamethods
   (e.g. call a __gc twice). */
void ttb_sandbox_lock(lua_State *L, int mt);

#ifdef __cplusplus
}
#endif
#endif
