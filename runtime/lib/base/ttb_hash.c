/* ttb_hash.c: FNV-1a 64. */
#include "ttb_hash.h"

#include <stdio.h>

#define FNV_PRIME 1099511628211ULL

uint64_t ttb_hash_bytes(uint64_t h, const void *data, size_t n) {
  const unsigned char *b = data;
  size_t i;
  for (i = 0; i < n; i++) h = (h ^ b[i]) * FNV_PRIME;
  return h;
}

uint64_t ttb_hash_u64(uint64_t h, uint64_t v) {
  int i;
  for (i = 0; i < 8; i++, v >>= 8) h = (h ^ (v & 0xff)) * FNV_PRIME;
  return h;
}

int ttb_hash_file(uint64_t *h, const char *path) {
  unsigned char buf[65536];
  size_t n;
  int bad;
  FILE *fp = fopen(path, "rb");
  if (!fp) return -1;
  while ((n = fread(buf, 1, sizeof buf, fp)) > 0) *h = ttb_hash_bytes(*h, buf, n);
  bad = ferror(fp);
  fclose(fp);
  return bad ? -1 : 0;
}

void ttb_hash_hex(uint64_t h, char hex[17]) {
  snprintf(hex, 17, "%016llx", (unsigned long long)h);
}
