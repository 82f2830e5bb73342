/* signature.h — prt --signature FILE scene.pov: the scene signature (first object per pixel). */
#ifndef PRT_CLI_SIGNATURE_H
#define PRT_CLI_SIGNATURE_H

#include <stddef.h>
#include <stdio.h>
#include "render/scene.h"

/* Whether argv asks for --signature: 1 (main dispatches to cli_signature_main), or for
 * prt compare --signature: 2 (cli_signature_compare_main); else 0. */
int cli_signature_requested(int argc, char **argv);
/* prt [render options] --signature FILE [--signature-format=png|exr] scene.pov: writes the
 * image whose pixel is the colour (or, for exr, the raw 1-based id) of the first top-level
 * object along its camera ray, and prints the legend (colour, id, object, location, pixels). */
int cli_signature_main(int argc, char **argv);
/* prt compare --signature [options] scene.pov: renders the flat-colour variant of the scene
 * with POV-Ray (each object its signature colour, emissive, no lights), computes prt's
 * signature and reports the pixels whose object differs (status 0 when at most 0.1 % of the
 * pixels away from object edges differ, 1 otherwise). `self` is unused (prt's side runs in
 * process). */
int cli_signature_compare_main(int argc, char **argv);

/* The signature colour of top-level object k (1-based; 0, the background, is black). */
void cli_sig_colour(int k, unsigned char rgb[3]);
/* sig_export.c: writes the scene as POV-Ray SDL with object k in colour k, no lights.
 * Returns 0, or -1 with the reason in why (mesh objects cannot be written yet). */
int cli_sig_export(FILE *f, const RgScene *s, char *why, size_t whylen);

#endif
