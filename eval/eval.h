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
    volatile int *cancel;       /* REPL Ctrl-C: when set non-zero the evaluator should stop
                                 * with an error at the next loop step (may be NULL) */
    /* added (H23): the animation words. POV-Ray's values without an animation are all 0 (a +K
     * clock sets clock_on 1); with Initial_Frame=1 Final_Frame=3 (clock 0..1) frame 2 has
     * frame_number 2, initial_frame 1, final_frame 3, initial_clock 0, final_clock 1,
     * clock_delta 0.5, clock_on 1 and clock 0.5. */
    int frame_number, initial_frame, final_frame, clock_on;
    double initial_clock, final_clock, clock_delta;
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

/* ---- REPL support (eval/ev_repl.c, added by the REPL) -------------------------------------
 * A snapshot holds everything a top-level fragment can change: the global symbols (arrays
 * copied deep), the scene's object and light lists, camera, background, globals, the
 * builders' state (#default, camera in progress) and the random streams. Take one between
 * fragments only (no macro or include open). ev_restore puts the Ev back exactly as it was
 * (also after an evaluation was abandoned half-way by a longjmp) and frees the snapshot. */
typedef struct EvSnapshot EvSnapshot;
EvSnapshot *ev_snapshot(Ev *ev);
void ev_restore(Ev *ev, EvSnapshot *snap);
void ev_snapshot_free(EvSnapshot *snap);
/* Like ev_run_ast, but an expression standing as a top-level item prints its value on `out`
 * (one line each) instead of being an error. *nvalues (may be NULL) counts the values printed
 * and *nother the other items evaluated. Returns 0, or -1 after errors were reported. */
int ev_run_fragment(Ev *ev, const Ast *list, FILE *out, int *nvalues, int *nother);
/* `.show NAME`: prints "NAME = value" (with the kind and where an object/macro was made)
 * and returns 0, or returns -1 when NAME is not defined. */
int ev_show(Ev *ev, const char *name, FILE *out);
/* Whether an AST item is an expression (ev_is_expr, for callers outside eval/). */
int ev_item_is_expr(const Ast *item);
/* Whether name is currently defined as a macro. */
int ev_is_macro_name(Ev *ev, const char *name);

#endif
