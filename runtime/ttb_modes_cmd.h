/* ttb_modes_cmd.h: `ttb modes MODEL [options]`, natural frequencies. */
#ifndef TTB_MODES_CMD_H
#define TTB_MODES_CMD_H
/* argv[0] is the model; returns the process exit code. */
int ttb_cmd_modes(int argc, char **argv);
#endif
