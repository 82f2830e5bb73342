/* evcore.h — private to the evaluator core files: symbol frames, arrays, functions, EvCore. */
#ifndef PRT_EVCORE_H
#define PRT_EVCORE_H

#include <stdio.h>
#include "eval/ev.h"

/* ---- symbols --------------------------------------------------------------------------- */

typedef struct Sym Sym;
struct Sym {
    const char *name;
    uint32_t hash;
    Value v;
    Value *ref;         /* macro parameter passed by reference: the caller's variable or
                         * array element (already resolved, never another parameter) */
    const char *deprecated;   /* `#declare deprecated ["msg"] X`: warning text, or NULL */
    int depr_once, depr_warned;
};

enum { FR_GLOBAL, FR_INCLUDE, FR_MACRO, FR_FUNC };

typedef struct Frame {
    int kind;
    Sym **tab;          /* open addressing, cap a power of two; NULL = empty */
    uint32_t cap, n;
    /* FR_FUNC: parameters in slots (no hashing) */
    const char *const *pnames;
    Value *pvals;
    int np;
} Frame;

struct EvArray {
    int ndims;
    int dims[5];
    uint32_t total;
    Value *el;          /* el[i].kind == V_NONE: not initialised */
};

struct EvFunc {
    int nparams;                /* -1 in the AST becomes 3 (x, y, z) */
    const char **params;
    const Ast *node;            /* the A_FUNCTION node */
    const Ast *expr;            /* the single body expression, or NULL (pattern function) */
    int internal;               /* N of `internal(N)`, or -1 */
    /* identifiers the body uses that were defined when the function was made: their values
     * then (POV-Ray compiles functions at declaration); names[] = params, then captures */
    const char **names;
    Value *captured;
    int ncaptured;
    Xform *xf;                  /* `function { transform { ... } }`: a vector function */
    /* added with the function compiler (H16): the compiled program (render/fnvm.h), made at
     * declaration by ev_fn_compile; NULL when the body cannot be compiled, with the reason */
    const struct RtFn *prog;
    const char *cerr;
    Span cerr_at;
};

typedef struct EvInc { uint32_t file; Ast *ast; } EvInc;   /* parsed include file */

#define EV_MAX_FRAMES 1100
#define EV_MACRO_DEPTH_MAX 1000

struct EvCore {
    Frame *frames;
    int nframes, capframes;
    EvInc *inc;                 /* include cache: each file parsed once */
    int ninc, capinc;
    int macro_depth;
    int fn_depth;
    uint32_t *rng;
    int nrng, caprng;
    int breaking;               /* #break met, unwinding to the innermost switch/loop/macro */
    EvCursor **vcur;            /* heap cursors for values produced by sub-cursors (macro calls
                                 * and directives inside expressions), by nesting depth, so deep
                                 * recursion does not eat the C stack */
    int nvcur, vdepth;
    struct EvSpill *spill_free; /* spilled cursor level blocks for reuse */
    struct EvSpill *spill_all;  /* every block made (freed by ev_free) */
    int any_deprecated;         /* some symbol was declared deprecated */
    int trail_base;             /* diag trail depth when the current ev_run_* started */
    Sym **graveyard;            /* #undef'd symbols (a reference may still point into one) */
    int ngrave, capgrave;
    struct EvFile *files;       /* added (H23): user files opened by #fopen (fileio.c) */
};

/* core.c */
_Noreturn void ev_abort(Ev *ev);   /* longjmp out after errors already reported */
/* The include cache: the AST of file id, parsing it on first use (NULL after parse errors,
 * which prs_parse has reported). */
Ast *ev_parsed_file(Ev *ev, uint32_t id, int *incomplete);
void ev_trim_trail(Ev *ev);        /* before a "too deep" error: keep only the outer notes */

/* EvOptions.cancel (REPL Ctrl-C): checked at every loop step and macro call. */
static inline void ev_check_cancel(Ev *ev, Span at)
{
    if (ev->opt.cancel && *ev->opt.cancel) ev_error(ev, at, "interrupted");
}

/* fileio.c (added, H23): #fopen/#fclose/#read/#write; a file identifier is a V_BUILDER value
 * with n = EV_FILE_TAG and u.p = its EvFile. ev_files_close closes them all (ev_free). */
#define EV_FILE_TAG (-2)
typedef struct EvFile EvFile;
void ev_fileio(Ev *ev, const Ast *n);
void ev_files_close(Ev *ev);

/* symtab.c */
void evs_init(Ev *ev);
void evs_free(Ev *ev);
void evs_push(Ev *ev, int kind);
void evs_pop(Ev *ev);
void evs_truncate(Ev *ev, int nframes);
Sym *evs_find(Ev *ev, const char *name);            /* innermost first, refs not followed */
Sym *evs_find_in(Frame *f, const char *name);
Sym *evs_define(Ev *ev, Frame *f, const char *name); /* create or reuse */
int evs_undef(Ev *ev, const char *name);
const char *evs_suggest(Ev *ev, const char *name);   /* "did you mean" or NULL */
_Noreturn void ev_undeclared(Ev *ev, Span at, const char *name);   /* the error, with it */
static inline Value *evs_value(Sym *s) { return s ? (s->ref ? s->ref : &s->v) : NULL; }

/* value.c */
EvString *ev_str_new(Ev *ev, const char *s, size_t n);
const char *ev_value_desc(const Value *v);       /* "a float", "a vector", ... */
void ev_value_copy(Ev *ev, Value *dst, const Value *src);  /* arrays copied deep */
void ev_value_print(FILE *out, const Value *v);
/* core.c: runs top-level items; out != NULL prints bare expressions' values (REPL). */
int ev_run_items(Ev *ev, const Ast *list, FILE *out, int *nvalues, int *nother);
int ev_value_ncomp(const Value *v);              /* float 1, vector n, colour 5, else 0 */
void ev_set_float(Value *v, double f);
RgColor ev_value_to_color(Ev *ev, Span at, const Value *v);
V3 ev_value_to_vector(Ev *ev, Span at, const Value *v);
double ev_value_to_float(Ev *ev, Span at, const Value *v);

/* expr.c */
int ev_const_value(Ev *ev, int kw, Value *out);   /* 0 if not a CONST keyword prt knows */
EvArray *ev_array_new(Ev *ev, int ndims, const int *dims, Span at);
Value *ev_index_slot(Ev *ev, const Ast *e, Value *tmp);  /* A_INDEX chain -> element slot */

/* builtin.c */
void ev_builtin(Ev *ev, const Ast *call, Value *out);
double ev_rand_next(Ev *ev, int stream, Span at);

/* func.c */
void ev_make_function(Ev *ev, const Ast *node, Value *out);
void ev_call_function(Ev *ev, const Ast *call, EvFunc *fn, Value *out);

/* fn_compile.c: compiles fn (called by ev_make_function) into fn->prog, or sets fn->cerr and
 * fn->cerr_at; identifiers are resolved now, in the current scope. */
void ev_fn_compile(Ev *ev, EvFunc *fn);

/* macro.c */
void ev_macro_enter(Ev *ev, const Ast *call, const Ast *macro);  /* binds args, pushes frame */
void ev_macro_leave(Ev *ev);
void ev_macro_value(Ev *ev, const Ast *call, const Ast *macro, Value *out);

/* directive.c: runs a directive item met by a cursor (may push cursor levels) */
int ev_is_directive(const Ast *n);
void ev_directive(Ev *ev, EvCursor *c, const Ast *n);
void ev_do_declare(Ev *ev, const Ast *n);
Ast *ev_include_ast(Ev *ev, const Ast *n, uint32_t *file_out);

/* cursor.c */
/* Reads the items a sub-cursor yields as one value (macro calls and directives used as
 * values): a second value is an error naming `what` ("macro 'M'", "#if"); returns the number
 * of values read (0 or 1; the caller reports 0 once it has left its frame). */
int ev_cursor_one_value(Ev *ev, EvCursor *c, Span at, const char *what, Value *out);
EvCursor *ev_vcursor_get(Ev *ev);   /* a cursor for the next value depth (vdepth++) */
void ev_vcursor_put(Ev *ev);        /* vdepth-- */
enum { LV_LIST, LV_WHILE, LV_FOR, LV_SWITCH, LV_MACRO, LV_INCLUDE };
void ev_cursor_push(Ev *ev, EvCursor *c, const Ast *const *items, uint32_t n, int kind,
                    const Ast *node, int aux);
void ev_cursor_start(EvCursor *c, Span block);       /* an empty cursor (no levels) */
int ev_cursor_has_level(const EvCursor *c, int kind_mask);   /* 1 << LV_* bits, innermost
                                                              * first, up to an LV_INCLUDE */
void ev_spill_free_all(Ev *ev);

#endif
