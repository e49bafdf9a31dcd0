/*
 * ttb_main.c: the ttb program: finds the subcommand and hands it the rest of
 * the command line (ttb_commands.h). Bad usage exits 2, a failure 1.
 */
#include <stdio.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_interrupt.h"

typedef struct command {
  const char *name, *args, *what;
  int (*main)(int argc, char **argv);
} command;

static const command commands[] = {
    {"run", "MODEL [options]", "integrate MODEL, write OUT/MODEL.csv, _summary.csv, .png",
     ttb_cmd_run},
    {"sweep", "MODEL --vary N=...", "run MODEL over a grid of parameters, statistics to CSV",
     ttb_cmd_sweep},
    {"check", "BRIDGE.lua [options]", "EN 1991-2 dynamic check of a bridge against HSLM-A",
     ttb_cmd_check},
    {"fit", "FIT.lua [options]", "calibrate parameters against data", ttb_cmd_fit},
    {"list", "", "list the shipped models", ttb_cmd_list},
    {"info", "MODEL [--set N=V]", "coordinates, parameters, outputs and reports of MODEL",
     ttb_cmd_info},
    {"modes", "MODEL [options]", "natural frequencies about the static equilibrium",
     ttb_cmd_modes},
    {"irregularity", "[options]", "seeded random rail profiles of a track spectrum",
     ttb_cmd_irregularity},
    {"bridge-modes", "--spans L,...", "modes of a continuous beam as mode files (--modes)",
     ttb_cmd_bridge_modes},
};
#define NCOMMANDS ((int)(sizeof commands / sizeof commands[0]))

static void usage(FILE *fp) {
  int i;
  fputs("usage: ttb COMMAND [arguments]   (ttb COMMAND --help for its options)\n", fp);
  for (i = 0; i < NCOMMANDS; i++) {
    char call[64];
    snprintf(call, sizeof call, "ttb %s %s", commands[i].name, commands[i].args);
    fprintf(fp, "  %-29s %s\n", call, commands[i].what);
  }
  fputs("MODEL is a shipped model's name (ttb list) or a model file NAME.lua, generated\n"
        "with ttbgen and cached in $XDG_CACHE_HOME/ttb (default ~/.cache/ttb), made\n"
        "again when the file, a block it loads (or which file a block is), ttbgen, the\n"
        "library or the C compiler change; a generation that takes longer than 2 s\n"
        "reports its stages on stderr (TTB_PROGRESS_SECONDS sets the 2 s, 0 always).\n"
        "Environment: TTB_GEN (the generator), TTB_LIB (the Lua block library),\n"
        "TTB_PATH (folders of your own blocks), TTB_GNUPLOT (gnuplot).\n",
        fp);
}

int main(int argc, char **argv) {
  const char *name = argc > 1 ? argv[1] : NULL;
  int i;
  if (!name) return ttb_cli_usage("%s", "missing command");
  ttb_interrupt_install();
  if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0 || strcmp(name, "help") == 0) {
    usage(stdout);
    return 0;
  }
  for (i = 0; i < NCOMMANDS; i++)
    if (strcmp(name, commands[i].name) == 0) return commands[i].main(argc - 2, argv + 2);
  return ttb_cli_usage("unknown command '%s'", name);
}
