/*
 * ttb_paths.h: where the programs find each other and the building-block
 * library, relative to their own location, so that an installed tree works
 * wherever it is put (and the build tree, laid out the same way, too):
 *
 *   <prefix>/bin/ttb, <prefix>/bin/ttbgen
 *   <prefix>/share/ttb/models     the Lua library (ttb/<block>.lua) and the
 *                                 shipped models' sources
 *   <prefix>/include/ttb          the headers generated code includes
 *
 * The environment overrides each: TTB_GEN (the generator), TTB_LIB (the Lua
 * library folder).
 */
#ifndef TTB_PATHS_H
#define TTB_PATHS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TTB_PATH_MAX 4096

/* snprintf into a TTB_PATH_MAX buffer; -1 when the result does not fit. */
int ttb_pathf(char *buf, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* The folder of the running executable (from /proc/self/exe) into buf;
   -1 when it cannot be told. */
int ttb_program_dir(char *buf, size_t size);

/* The generator: $TTB_GEN, else ttbgen beside this program or in ../bin,
   else "ttbgen" (looked up on the PATH when run). */
void ttb_generator_path(char *buf, size_t size);

/* The Lua library: $TTB_LIB, else <program dir>/../share/ttb/models. */
void ttb_library_path(char *buf, size_t size);

/* The headers generated code includes: <program dir>/../include/ttb. */
void ttb_include_path(char *buf, size_t size);
/* The kernels the generator `program` (NULL: this program) links into the
   shared object of a model with substructures: lib/libttb_kernels.a of the
   tree of its bin/ (runtime/lib/CMakeLists.txt). 0, or -1 (buf the bare
   relative path) when program's folder is not known (found on PATH). */
int ttb_kernels_path(const char *program, char *buf, size_t size);

/* Whether prog (a path, or a name looked up on the PATH) is executable:
   1 with its path in found (TTB_PATH_MAX bytes), else 0. */
int ttb_find_program(const char *prog, char *found);

/* Whether prog (a path, or a name looked up on the PATH) is executable. */
int ttb_have_program(const char *prog);

#ifdef __cplusplus
}
#endif
#endif
