/* ttb_status.c: status descriptions and the error-message buffer. */
#include "ttb_status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "ttb_text.h"

const char *ttb_strerror(int status) {
  switch ((ttb_status)status) {
  case TTB_OK: return "success";
  case TTB_EINVAL: return "invalid argument";
  case TTB_ENOMEM: return "out of memory";
  case TTB_EIO: return "input/output error";
  case TTB_EPARAM: return "bad parameter";
  case TTB_EMODEL: return "model function failed";
  case TTB_EBLOWUP: return "solution diverged";
  case TTB_ESTEP: return "step size below minimum";
  case TTB_EMAXSTEP: return "maximum number of steps reached";
  case TTB_ESINGULAR: return "singular matrix";
  case TTB_ENOCONV: return "Newton iteration did not converge";
  case TTB_ENOTFOUND: return "unknown model";
  case TTB_EGEN: return "model generation failed";
  case TTB_EDLOPEN: return "cannot load generated model";
  case TTB_EABI: return "model ABI mismatch";
  case TTB_ENOGNUPLOT: return "gnuplot not found";
  case TTB_EPLOT: return "gnuplot failed";
  }
  return "unknown status";
}

/* Every message a user reads is made here, and what it quotes of a user's
   file (a name, a path, a value) may hold any byte: a control byte in it is
   shown as \xHH, never sent to the terminal (ttb_text.h). */
int ttb_fail(ttb_error *err, int status, const char *fmt, ...) {
  if (err) {
    char raw[TTB_ERROR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(raw, sizeof raw, fmt, ap);
    va_end(ap);
    if (ttb_text_has_control(raw, 1)) ttb_text_shown(err->msg, sizeof err->msg, raw, 1);
    else memcpy(err->msg, raw, sizeof raw);
    err->status = status;
  }
  return status;
}

void ttb_error_clear(ttb_error *err) {
  if (err) {
    err->status = TTB_OK;
    err->msg[0] = '\0';
  }
}
