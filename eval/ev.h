/* ev.h — the evaluator's internal API, shared by the core (values, scopes, directives, macros,
 * built-ins) and the builders (blocks -> render graph). Not used outside eval/. */
#ifndef PRT_EV_H
#define PRT_EV_H

#include <setjmp.h>
#include <stdint.h>
#include "eval/eval.h"
#include "parser/arena.h"
#include "render/scene.h"

/* ---- values -------------------------------------------------------------------------- */

typedef enum VKind {
    V_NONE,
    V_FLOAT,
    V_VECTOR,       /* n = 2..5 components in v[] */
    V_COLOR,        /* v[0..4] = r g b f t */
    V_STRING,
    V_ARRAY,
    V_OBJECT,       /* u.obj (a template: placing or copying it copies it) */
    V_PIGMENT, V_NORMAL, V_FINISH, V_TEXTURE, V_INTERIOR, V_MATERIAL,
    V_TRANSFORM,    /* u.xf */
    V_CAMERA,       /* u.p: builder-private camera description */
    V_LIGHT,        /* u.p: builder-private light (lights are objects in POV: object { L }) */
    V_FUNCTION,     /* u.fn */
    V_MACRO,        /* u.macro: the A_MACRO node (a closure over its AST) */
    V_BUILDER,      /* u.p: any other builder-private block value (color_map, ...); sub = KwId */
    V__COUNT
} VKind;

typedef struct EvString { uint32_t len; char s[]; } EvString;   /* immutable, arena */
typedef struct EvArray EvArray;                                  /* core-private */
typedef struct EvFunc EvFunc;                                    /* core-private */

typedef struct Value {
    VKind kind;
    int n;          /* V_VECTOR: number of components; V_BUILDER: KwId of the block */
    union {
        double f;
        double v[5];
        EvString *s;
        EvArray *a;
        RgObject *obj;
        RgPigment *pig;
        RgNormal *nrm;
        RgFinish *fin;
        RgTexture *tex;
        RgInterior *inter;
        Xform *xf;
        EvFunc *fn;
        const Ast *macro;
        void *p;
    } u;
} Value;

const char *ev_kind_name(VKind k);   /* "float", "vector", "color", "object", ... for messages */

/* ---- the context --------------------------------------------------------------------- */

typedef struct EvCore EvCore;     /* owned by the core files (symbols, frames, include cache) */
typedef struct BldState BldState; /* owned by the builder files (defaults, camera in progress) */

struct Ev {
    SrcSet *src;
    Diag *diag;
    Arena *arena;        /* everything the scene and values point at */
    EvOptions opt;
    RgScene *scene;      /* the scene being built */
    EvCore *core;
    BldState *bld;
    jmp_buf *on_error;   /* where ev_error jumps; set by ev_run_* */
};

/* Reports an error at `at` (with the include/macro trail) and longjmps out of evaluation. */
_Noreturn void ev_error(Ev *ev, Span at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void ev_warning(Ev *ev, Span at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* ---- expressions (core) ---------------------------------------------------------------- */

void ev_eval(Ev *ev, const Ast *e, Value *out);
double ev_float(Ev *ev, const Ast *e);         /* error unless a float (or 1-vector-like) */
V3 ev_vector(Ev *ev, const Ast *e);            /* float f -> <f,f,f>; 2-vector -> <x,y,0> */
RgColor ev_color(Ev *ev, const Ast *e);        /* float f -> all five components f (POV-Ray: see-through); vectors by count */
int ev_bool(Ev *ev, const Ast *e);
const char *ev_string(Ev *ev, const Ast *e);   /* NUL-terminated, arena */
/* Whether an item is an expression (as opposed to A_KW, A_BLOCK, A_BRACKET, A_SEMI or a
 * directive). */
int ev_is_expr(const Ast *item);

/* ---- item cursors (core) --------------------------------------------------------------- */

/* A cursor walks the items of a block: it runs directives as it meets them (#declare, #if,
 * #while, ... including inside the block), steps into the chosen branch or loop body, and
 * expands a macro call standing as an item into the macro's body (with its frame) in place.
 * It yields only A_KW, A_BLOCK, A_BRACKET and expression items, NULL at the end.
 * Rule: evaluate an expression item you got from ev_next before calling ev_next/ev_peek
 * again (the macro frame it belongs to may be left on the next step). */
#define EV_CURSOR_DEPTH 64
typedef struct EvCursor {
    int depth;
    struct {
        const Ast *const *items;
        uint32_t n, i;
        int kind;          /* core-private: plain list, loop body, macro body, ... */
        const Ast *node;   /* the directive or call that opened this level */
        int aux;           /* core-private */
    } lv[EV_CURSOR_DEPTH];
    Span last;             /* span of the last item returned (for "expected ..." errors) */
    Span block;            /* the whole block, for errors at its end */
    void *spill;           /* core-private: outer levels moved out when lv[] is full (deep
                            * recursion); set by ev_cursor_init */
} EvCursor;

void ev_cursor_init(Ev *ev, EvCursor *c, const Ast *block_or_list);  /* iterates its kids */
const Ast *ev_next(Ev *ev, EvCursor *c);
const Ast *ev_peek(Ev *ev, EvCursor *c);
/* Convenience: the next item must be an expression of that type (else a located error
 * "expected a float" etc.). */
double ev_next_float(Ev *ev, EvCursor *c);
V3 ev_next_vector(Ev *ev, EvCursor *c);
RgColor ev_next_color(Ev *ev, EvCursor *c);   /* also takes `color ... filter 0.5` tails */
/* Reads one value from the cursor: an expression (with a colour component tail: red, green,
 * blue, filter, transmit, gray followed by a float), or a block through bld_block_value. */
void ev_next_value(Ev *ev, EvCursor *c, Value *out);

/* ---- symbols (core) -------------------------------------------------------------------- */

Value *ev_lookup(Ev *ev, const char *name);   /* innermost frame first; NULL if undefined */
void ev_declare(Ev *ev, const char *name, const Value *v, int local);

/* ---- builders (eval/bld_*.c), called by the core ---------------------------------------- */

void bld_init(Ev *ev);                        /* allocate ev->bld, scene defaults */
/* A block at top level: camera, light_source, global_settings, background, sky_sphere, fog,
 * any object. Unknown or misplaced blocks are located errors. */
void bld_toplevel(Ev *ev, const Ast *block);
/* A block used as a value (#declare X = sphere {...}, macro results, array elements). */
void bld_block_value(Ev *ev, const Ast *block, Value *out);
void bld_default(Ev *ev, const Ast *blocks);  /* #default { texture/pigment/finish/normal } */
void bld_finish(Ev *ev);                      /* complete ev->scene before rendering */
/* Placing a declared object at top level (`object { S }` goes through bld_toplevel). */

/* Layered texture values (`#declare T = texture {...} texture {...}`, as POV-Ray allows): puts
 * the V_TEXTURE `top` over the V_TEXTURE *acc (later layers are on top). Added by the builders. */
void bld_texture_layer(Ev *ev, Value *acc, const Value *top);

#endif
