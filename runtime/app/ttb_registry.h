/*
 * ttb_registry.h: finding a model by name, or generating, compiling and
 * loading one from a Lua model file.
 *
 * For FILE.lua the runtime hashes (ttb_hash.h) into the file's key: its name
 * and content, its real folder, every .lua file under the building-block
 * library (ttb_paths.h: $TTB_LIB, else share/ttb/models beside the program),
 * TTB_MODEL_ABI and the library's version, $TTB_PATH, the ttbgen executable,
 * the C compiler ($CC, else cc: name, real path, program) and the structural
 * arguments given (NAME=VALUE, also given to ttbgen as --arg). The generated
 * code is kept in $XDG_CACHE_HOME/ttb/<key>/ (default ~/.cache/ttb/<key>/,
 * ttb_cache.h), made by `ttbgen FILE --out DIR --so --lib LIB --deps DEPS
 * --key KEY` ($TTB_GEN, else the ttbgen installed beside the program). The
 * entry is sealed with the whole key (ttb_blocks.h): the file's key extended
 * by every block of the user's it loaded (relative path, file found, content),
 * found again at every open; the entry is used only when its sum holds for
 * that seal and its descriptor's hash is the seal, else made again. <name> is
 * the file's basename without .lua; the shared object exports <name>_model.
 */
#ifndef TTB_REGISTRY_H
#define TTB_REGISTRY_H

#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_model_handle {
  const ttb_model *model;
  void *dl;      /* dlopen handle for a generated model, NULL for a shipped one */
  int fd;        /* with dl: the descriptor it was loaded through (ttb_cache_load) */
  int generated; /* 1 when ttbgen ran for this open (cache miss) */
  char so_path[4096];
} ttb_model_handle;

/* A structural argument of a model file, arg("NAME", ...) in it: given as
   NAME=VALUE (ttbgen --arg, ttb COMMAND --arg), VALUE kept in its shortest
   decimal text (ttb_number_text), so 4 and 4.0 are one argument. */
#define TTB_MODEL_MAX_ARGS 64 /* structural arguments given to one model */
typedef struct ttb_model_arg {
  char name[129];
  char value[32];
} ttb_model_arg;

/* Reads text "NAME=VALUE" into *a: NAME an identifier (at most 128
   characters), VALUE a decimal number (ttb_number). TTB_EINVAL naming the
   text otherwise. */
int ttb_model_arg_parse(const char *text, ttb_model_arg *a, ttb_error *err);

/* The model called name in the NULL-terminated list, or NULL. */
const ttb_model *ttb_model_find(const ttb_model *const *list, const char *name);

/*
 * Resolves arg: a path ending in ".lua" is generated and loaded as above,
 * anything else is looked up by name in `shipped`. Checks the model's ABI.
 * Errors: TTB_ENOTFOUND (the message lists the shipped models), TTB_EIO,
 * TTB_EGEN (with ttbgen's output), TTB_EDLOPEN, TTB_EABI.
 */
int ttb_model_open(const char *arg, const ttb_model *const *shipped, ttb_model_handle *h,
                   ttb_error *err);

/*
 * ttb_model_open with the nargs (at most TTB_MODEL_MAX_ARGS) structural
 * arguments args of the model file:
 * part of the cache key and given to ttbgen as --arg NAME=VALUE. A shipped
 * model's name with arguments is generated from its file in the block
 * library's folder (models/<name>.lua, ttb_library_path) instead of the
 * compiled-in copy. nargs = 0 is ttb_model_open.
 */
int ttb_model_open_args(const char *arg, const ttb_model_arg *args, int nargs,
                        const ttb_model *const *shipped, ttb_model_handle *h, ttb_error *err);

/* Releases h (dlclose for a generated model). */
void ttb_model_close(ttb_model_handle *h);

/* The key of model file `file` as 16 hex digits (see above). */
int ttb_model_hash(const char *file, const char *libdir, const char *gen, char hex[17],
                   ttb_error *err);
/* The key of file generated with the nargs arguments args (none: its key). */
int ttb_model_hash_args(const char *file, const char *libdir, const char *gen,
                        const ttb_model_arg *args, int nargs, char hex[17], ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
