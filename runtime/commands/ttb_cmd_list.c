/* ttb_cmd_list.c: `ttb list`, the models compiled into the program. */
#include <stdio.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_shipped.h"

static const char usage[] =
    "usage: ttb list\n"
    "  lists the shipped models: name, coordinates, parameters, outputs, model file\n";

int ttb_cmd_list(int argc, char **argv) {
  const ttb_model *const *s;
  if (ttb_options_help(argc, argv, usage, NULL, 0, NULL)) return 0;
  if (argc != 0) return ttb_cli_usage("%s", "list takes no arguments");
  if (!ttb_shipped_models[0]) puts("no shipped models (ttb run FILE.lua generates one)");
  for (s = ttb_shipped_models; *s; s++)
    printf("%-20s %3d coordinates %3d parameters %3d outputs  %s\n", (*s)->name, (*s)->nq,
           (*s)->np, (*s)->ny, (*s)->source);
  return 0;
}
