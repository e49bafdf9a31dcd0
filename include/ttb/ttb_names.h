/*
 * ttb_names.h: naming the quantities of a model in messages.
 */
#ifndef TTB_NAMES_H
#define TTB_NAMES_H

#include <stddef.h>

#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The name of state component i of m: coord_names[i] for a displacement,
   "<coord> d/dt" for a velocity (i >= nq). Written into buf, which is returned. */
const char *ttb_state_name(const ttb_model *m, int i, char *buf, size_t size);

/* Index of the entry of names[0..n) with the smallest edit distance to name
   (the first of equals), or -1 when n == 0. */
int ttb_closest_name(const char *name, const char *const *names, int n);

/* The tail of a message on an unknown name, the one wording of the
   suggestion: "; did you mean 'x'?" with x the closest of names[0..n)
   (ttb_closest_name), written into buf (size bytes) and returned; `none`
   (NULL: "") when n == 0. */
#define TTB_DID_YOU_MEAN_MAX 300 /* a buf that holds any name */
const char *ttb_did_you_mean(const char *name, const char *const *names, int n,
                             const char *none, char *buf, size_t size);

/* Index of name in names[0..n), or -1; of output / report `name` of m. */
int ttb_name_index(const char *name, const char *const *names, int n);
int ttb_output_index(const ttb_model *m, const char *name);
int ttb_report_index(const ttb_model *m, const char *name);
/* Index of input `name` of m; TTB_EINVAL when it has none such, suggesting
   the closest ("model m has no input 'zeta_R'; did you mean 'zeta'?"). */
int ttb_input_index(const ttb_model *m, const char *name, ttb_error *err);

/* The wording of a mass-matrix kind ("constant", "time-dependent", ...). */
const char *ttb_mass_kind_name(ttb_mass_kind k);

/* Reports that model function fn (precompute, rhs) returned rc != 0, in the
   words of the model contract: rc = 1 + k means the mass matrix is not positive
   definite at coordinate k. `context` says where ("at step 12, t = 0.3 s").
   Returns TTB_EMODEL. */
int ttb_model_fail(ttb_error *err, const ttb_model *m, const char *fn, int rc,
                   const char *context);

#ifdef __cplusplus
}
#endif
#endif
