/*
 * ttb_check_file.h: the description files of `ttb check`, read through the
 * one sandbox (ttb_sandbox.h): a bridge file, and the HSLM-A trains of the
 * block library (models/ttb/en1991/hslm.lua, the same file the models load).
 *
 * A bridge file is Lua with one call (docs/check.md):
 *   bridge {
 *     name = "Viaduct at km 12.3",         -- optional, for the report
 *     span = 20,                           -- L [m], simply supported
 *     EI = 1.4e10,                         -- bending stiffness [N m^2]
 *     mass = 15000,                        -- mass per length [kg/m]
 *     structure = "prestressed_concrete",  -- steel_composite, prestressed_concrete,
 *                                          -- reinforced_concrete (EN 1991-2 Table 6.6)
 *     ballasted = true,                    -- ballasted track (else direct fastening)
 *     line_speed = 300,                    -- maximum line speed [km/h]
 *     lowest_speed = 144,                  -- optional, first speed [km/h] (40 m/s)
 *     speed_step = 1.8,                    -- optional, [km/h] (0.5 m/s)
 *     track = "standard",                  -- optional: "standard" (Phi_3) or "careful" (Phi_2)
 *     vehicles = "moving_forces",          -- optional: "moving_forces" (the trains as axle
 *                                          -- loads) or "coupled" (as vehicles, ttb.en1991.hslm_train)
 *     deck = "modal",                      -- optional: "modal" (sine modes) or "fe" (a beam
 *                                          -- of finite elements, models/hslm_fe_bridge.lua)
 *     elements = 16,                       -- optional with deck = "fe": a multiple of 4
 *   }
 * A missing, unknown, non-finite or non-physical value stops the reading with
 * the file and the line of the bridge call.
 */
#ifndef TTB_CHECK_FILE_H
#define TTB_CHECK_FILE_H

#include "ttb_en1991.h"
#include "ttb_status.h"

#define TTB_CHECK_TEXT 256
#define TTB_HSLM_TRAINS 10
#define TTB_HSLM_MAX_AXLES 64

typedef struct ttb_bridge {
  char file[4096];
  char where[TTB_CHECK_TEXT];   /* "file:line" of the bridge call */
  char name[TTB_CHECK_TEXT];
  double span, EI, mass;        /* m, N m^2, kg/m */
  ttb_en_structure structure;
  int ballasted;
  double line_speed, lowest_speed, speed_step; /* km/h */
  int careful_track;            /* Phi_2 (carefully maintained) instead of Phi_3 */
  int coupled;                  /* the trains as coupled vehicles instead of moving forces */
  int fe_deck;                  /* the span as a beam of finite elements, not sine modes */
  int elements;                 /* its elements; 0: 4 per half-wave of the top mode (ttb_check.h) */
} ttb_bridge;

/* The most elements of a finite-element deck. */
#define TTB_CHECK_ELEMENTS_MAX 2000

/* NULL when n is an element count of a finite-element deck, else what it
   must be (for a message). */
const char *ttb_check_elements_invalid(double n);

/* Reads the bridge file path into b. TTB_EINVAL with "file:line: ..." for a
   bad value, TTB_EIO for a file that cannot be read. */
int ttb_bridge_load(const char *path, ttb_bridge *b, ttb_error *err);

typedef struct ttb_hslm_train {
  char name[16];    /* "A1" */
  int N;            /* intermediate coaches */
  double D, d, P;   /* coach length [m], bogie axle spacing [m], axle force [N] */
  int naxles;
  double x[TTB_HSLM_MAX_AXLES]; /* positions behind the first axle [m] */
} ttb_hslm_train;

/* The trains of <libdir>/ttb/en1991/hslm.lua: exactly TTB_HSLM_TRAINS of them. */
int ttb_hslm_load(const char *libdir, ttb_hslm_train *trains, ttb_error *err);

#endif
