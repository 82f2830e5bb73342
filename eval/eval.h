/* eval.h — the evaluator's public face: run SDL files or fragments into a live scene. */
#ifndef PRT_EVAL_H
#define PRT_EVAL_H

#include "lexer/source.h"
#include "lexer/diag.h"
#include "parser/ast.h"
#include "render/scene.h"

typedef struct EvOptions {
    double clock;               /* `clock` (0) */
    int image_width, image_height; /* image_width / image_height (320 x 240) */
    const char *const *declares; /* "Name=value" pairs from Declare= / +Dname... (may be NULL) */
    int ndeclares;
    int quiet;                  /* #debug output suppressed */
    FILE *debug_out;            /* #debug / #warning text (stderr) */
} EvOptions;

typedef struct Ev Ev;

Ev *ev_new(SrcSet *src, Diag *diag, const EvOptions *opt);
void ev_free(Ev *ev);

/* Parses (through the include cache) and evaluates a whole scene file into the scene.
 * Returns 0, or -1 when errors were reported (the scene must not be rendered). */
int ev_run_file(Ev *ev, const char *path);
/* Evaluates already-parsed top-level items (REPL fragments) into the live scene. */
int ev_run_ast(Ev *ev, const Ast *list);
/* Completes the scene for rendering (default camera, textures pushed down to CSG leaves,
 * defaults filled) and returns it. The Ev still owns it; valid until the next ev_run_* call. */
const RgScene *ev_scene(Ev *ev);

/* Stable text dump of a render graph (--dump-graph, tests); written by eval/bld_dump.c. */
void bld_dump_scene(FILE *out, const RgScene *s);

#endif
