/*
 * ttb_registry.h: finding a model by name, or generating, compiling and
 * loading one from a Lua model file.
 *
 * For FILE.lua the runtime hashes (ttb_hash.h) into the file's key: its name
 * and content, its real folder, every .lua file under the building-block
 * library (ttb_paths.h: $TTB_LIB, else share/ttb/models beside the program),
 * TTB_MODEL_ABI and the library's version, $TTB_PATH, the ttbgen executable
 * and the C compiler ($CC, else cc: name, real path, program). The generated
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

typedef struct ttb_model_handle {
  const ttb_model *model;
  void *dl;      /* dlopen handle for a generated model, NULL for a shipped one */
  int fd;        /* with dl: the descriptor it was loaded through (ttb_cache_load) */
  int generated; /* 1 when ttbgen ran for this open (cache miss) */
  char so_path[4096];
} ttb_model_handle;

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

/* Releases h (dlclose for a generated model). */
void ttb_model_close(ttb_model_handle *h);

/* The key of model file `file` as 16 hex digits (see above). */
int ttb_model_hash(const char *file, const char *libdir, const char *gen, char hex[17],
                   ttb_error *err);

#endif
