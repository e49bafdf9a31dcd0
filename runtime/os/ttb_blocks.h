/*
 * ttb_blocks.h: where a model file's own building blocks are found, and the
 * part of the model cache's key they make. ttbgen finds a block through
 * ttb_block_find when the model requires it, and ttb finds it again through
 * the same function when it checks a cache entry, so that the two can never
 * disagree on which file a block is.
 *
 * A block "my.block" (relative path "my/block") of model file FILE is
 * my/block.lua in FILE's folder (its real path), else in the first folder of
 * $TTB_PATH (colon-separated) that has it.
 *
 * The key of a cached model is the hash, started from the key of its model
 * file (ttb_model_hash, registry), of every block it loaded in the order it
 * loaded them: the relative path, the file found and the file's content.
 */
#ifndef TTB_BLOCKS_H
#define TTB_BLOCKS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The real path of the folder of model_file into dir (TTB_PATH_MAX bytes):
   its blocks are found from it. -1 when it cannot be told. */
int ttb_model_folder(const char *model_file, char *dir);

/* The file of block rel (identifiers joined by '/') of model file model_file
   into path (TTB_PATH_MAX bytes): 0 when found, -1 when no folder has it or
   rel is not such a path. */
int ttb_block_find(const char *model_file, const char *rel, char *path);

/* The start of the key: the model file's key (16 hex digits) itself, so
   that the key of a model that loads no block of the user's is its file's. */
uint64_t ttb_block_key_start(const char *file_key);

/* The key h extended by block rel, found at path, whose content hashes to
   content (ttb_hash_file). */
uint64_t ttb_block_key(uint64_t h, const char *rel, const char *path, uint64_t content);

#ifdef __cplusplus
}
#endif
#endif
