/* repl.h — prt's interactive session (prt -i / prt repl) and its terminal preview. */
#ifndef PRT_CLI_REPL_H
#define PRT_CLI_REPL_H

#include <stdio.h>

/* prt -i [options] [scene.pov] / prt repl ...: argv[0] is "-i" or "repl". Returns the exit
 * status (0, or 2 after a usage error). */
int repl_main(int argc, char **argv);

/* Writes a 24-bit ANSI half-block preview of an RGBA float image (values in [0,1], top row
 * first) to out, scaled to fit cols x rows character cells (each cell shows two pixels). */
void cli_preview(FILE *out, const float *rgba, int w, int h, int cols, int rows);
/* Size of the terminal on fd (80x24 when it cannot be asked). */
void cli_term_size(int fd, int *cols, int *rows);

#endif
