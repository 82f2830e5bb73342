/* signature.h — prt --signature FILE scene.pov: the scene signature (first object per pixel). */
#ifndef PRT_CLI_SIGNATURE_H
#define PRT_CLI_SIGNATURE_H

/* Whether argv asks for --signature (main dispatches to cli_signature_main then). */
int cli_signature_requested(int argc, char **argv);
/* prt [render options] --signature FILE [--signature-format=png|exr] scene.pov: writes the
 * image whose pixel is the colour (or, for exr, the raw 1-based id) of the first top-level
 * object along its camera ray, and prints the legend (colour, id, object, location, pixels). */
int cli_signature_main(int argc, char **argv);

#endif
