/*
 * ttb_sweep_file.h: a sweep's result file (internal to ttb_sweep_run.c).
 *
 *   # ttb sweep: model ttbi, hash c13d758f8b81e83d
 *   # vary v=0.05:3:0.01*vcr_R2 (296 values; vcr_R2 = 72.3136 m/s at the base parameters)
 *   # vary H_m=0,5,10,20,30 (5 values)
 *   # set (the defaults)
 *   # integrate dopri5 rtol=0.0001 atol=1e-07
 *   v/vcr_R2 [1],v [m/s],H_m [1],car_disp:max_abs [m],...
 *   0.05,3.6156812,0,0.01534591...
 *
 * The '#' lines name the sweep; the header line gives each column with its
 * unit: per axis its factor (when the axis multiplies a report) and the
 * parameter's value, then the statistics. One row per point, grid values in
 * their shortest exact form, statistics in %.10g. While the sweep runs, rows
 * are appended in the order points finish, each with one write(2), so a
 * killed run leaves whole rows (and at most a partial last line, which a
 * resume drops); at the end the file is rewritten in grid order, atomically.
 */
#ifndef TTB_SWEEP_FILE_H
#define TTB_SWEEP_FILE_H

#include <stdio.h>

#include "ttb_sweep.h"

/* The '#' lines and the header line, malloc'd (NULL when out of memory). */
char *ttb_sweep_file_header(const ttb_sweep *s);

/* The row of point i with statistics stats, '\n'-terminated, malloc'd. */
char *ttb_sweep_file_row(const ttb_sweep *s, long i, const double *stats);

/*
 * Opens path for appending rows: with resume and a file there, checks that it
 * holds this sweep (TTB_EINVAL naming the first line that differs), keeps its
 * rows (rows[i] = the text, results[i nstats ..] = the values; *nkept of them)
 * and cuts a partial last line; otherwise writes a new file with the header.
 * *fd is the open file. TTB_EIO names a folder or file that cannot be written.
 */
int ttb_sweep_file_open(const ttb_sweep *s, const char *path, int resume, char **rows,
                        double *results, long *nkept, int *fd, FILE *log, ttb_error *err);

/* Appends row to the open file (one write). */
int ttb_sweep_file_append(int fd, const char *path, const char *row, ttb_error *err);

/* Replaces path by the header and rows[0..npoints) in grid order, atomically. */
int ttb_sweep_file_finish(const ttb_sweep *s, const char *path, char *const *rows,
                          ttb_error *err);

#endif
