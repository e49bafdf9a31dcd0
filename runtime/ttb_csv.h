/*
 * ttb_csv.h: the time-history CSV file.
 *
 * Header `t [s],<name> [<unit>],...`, one row per output time, values in
 * %.10g; written atomically (ttb_fs.h).
 */
#ifndef TTB_CSV_H
#define TTB_CSV_H

#include "ttb_record.h"
#include "ttb_status.h"

int ttb_csv_write(const char *path, const ttb_record *r, ttb_error *err);

#endif
