/* ttb_text.c: control bytes of user text found and shown as \xHH, CSV fields (ttb_text.h). */
#include "ttb_text.h"

#include <stdio.h>
#include <string.h>

static int is_control(unsigned char c, int newlines) {
  return (c < 0x20 && !(newlines && c == '\n')) || c == 0x7f;
}

int ttb_text_has_control(const char *s, int newlines) {
  for (; *s; s++)
    if (is_control((unsigned char)*s, newlines)) return 1;
  return 0;
}

char *ttb_text_shown(char *out, size_t n, const char *s, int newlines) {
  size_t k = 0;
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    int wide = is_control(c, newlines) || c == '\\';
    if (k + (wide ? 4 : 1) + 4 > n) { /* room for "..." and the NUL */
      memcpy(out + k, "...", 4);
      return out;
    }
    if (wide) k += (size_t)snprintf(out + k, 5, "\\x%02x", c);
    else out[k++] = (char)c;
  }
  out[k] = '\0';
  return out;
}

void ttb_text_csv(FILE *fp, const char *s) {
  fputc('"', fp);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"') fputs("\"\"", fp);
    else if (is_control(c, 0) || c == '\\') fprintf(fp, "\\x%02x", c);
    else fputc(c, fp);
  }
  fputc('"', fp);
}
