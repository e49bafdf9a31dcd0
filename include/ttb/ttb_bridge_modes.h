/*
 * ttb_bridge_modes.h: a bridge given by its modes (models/ttb/modal_bridge.lua,
 * docs/bridges.md), its modal data read from two CSV files (ttb_table.h:
 * '#' lines and blank lines skipped, units in brackets):
 *
 *   MODES.csv, one row per mode, numbered 1, 2, ... in order:
 *     mode, f [Hz], m [kg], zeta [1]
 *     1, 3.1416, 15000, 0.02
 *     2, 12.566, 15000, 0.02
 *   natural frequency f > 0, modal mass m > 0 (in the normalisation of the
 *   shapes), damping ratio 0 <= zeta < 1;
 *
 *   SHAPES.csv, the mode shapes sampled along each rail line of the bridge,
 *   positions x along the track (the model's x: the bridge's entry at 0),
 *   strictly increasing, in any spacing; one column LINE_MODE per line and
 *   mode, in 1:
 *     x [m], R_1 [1], R_2 [1], L_1 [1], L_2 [1]
 *     0, 0, 0, 0, 0
 *     0.5, 0.0523, 0.1045, 0.0523, 0.1045
 *
 * Each shape is the natural cubic spline through its samples, zero beyond
 * them (a wheel off the bridge). Bridge NAME of a model has parameters
 * NAME_f<j>, NAME_m<j>, NAME_zeta<j> and inputs NAME_<LINE>_phi<j>; a file
 * of fewer modes than the model leaves the others without shape (they
 * carry nothing).
 */
#ifndef TTB_BRIDGE_MODES_H
#define TTB_BRIDGE_MODES_H

#include "ttb_instance.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Sets bridge `bridge`'s modal parameters and attaches its shapes from the
   two files. TTB_EIO when a file cannot be read; TTB_EINVAL, naming the file
   and line, for a model without that bridge, a missing or misnamed column,
   a wrong unit, modes out of order, more modes than the model has, a
   frequency or modal mass that is not positive, a damping ratio outside
   [0, 1), a shape column of no line or mode of the bridge (or of a mode the
   modes file does not list), a missing shape, unsorted positions and fields
   that are not finite numbers. */
int ttb_instance_attach_modes(ttb_instance *in, const char *bridge, const char *modes_path,
                              const char *shapes_path, ttb_error *err);

/* One "NAME=MODES.csv,SHAPES.csv" (as --modes takes it). */
int ttb_instance_modes_assign(ttb_instance *in, const char *assignment, ttb_error *err);

/* Whether parameter `param` is one that the mode files of bridge `bridge`
   provide: <bridge>_f<j>, <bridge>_m<j> or <bridge>_zeta<j>, j >= 1 (also a
   mode the files do not list: its shape is then zero). */
int ttb_bridge_modes_param(const char *bridge, const char *param);

/* A bridge's modes, for ttb_bridge_modes_write: n modes with f, m, zeta,
   the shape of mode j along line l at x by shape(ctx, l, j, x). */
typedef struct ttb_bridge_modal_data {
  int n;
  const double *f, *m, *zeta;
  int nlines;
  const char *const *lines;
  double (*shape)(const void *ctx, int line, int mode, double x);
  const void *ctx;
} ttb_bridge_modal_data;

/* Writes the two files ttb_instance_attach_modes reads, each atomically
   (ttb_fs.h): modes_path with the comment line `comment` (NULL: none) and
   shapes_path sampled at x[0..nx) (increasing); 17 significant digits.
   TTB_EINVAL, writing nothing, for data ttb_instance_attach_modes would
   refuse or misread: a frequency outside 1e-3 to 1e5 Hz, a modal mass
   outside 1e-3 to 1e12 kg, a damping ratio outside [0, 1), a shape value
   that is not finite, a line named twice. */
int ttb_bridge_modes_write(const char *modes_path, const char *shapes_path,
                           const ttb_bridge_modal_data *d, const double *x, long nx,
                           const char *comment, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
