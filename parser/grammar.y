/* grammar.y — the SDL grammar (pure bison): builds the generic AST of parser/ast.h, nothing else. */
%code requires {
#include <stdint.h>
#include "parser/ast.h"
#include "parser/arena.h"
#include "lexer/diag.h"

/* A growable list of nodes living in the arena (grown by doubling; old arrays are abandoned). */
typedef struct AstVec { Ast **v; uint32_t n, cap; } AstVec;

/* An open bracket or block directive, for the vector '>' rule and end-of-file messages. */
/* kind: ( expression parenthesis, c call arguments, p function parameters, { brace,
 * f function body, [ bracket, < vector, # block directive (dir = its DirId) */
typedef struct LexOpen { char kind; int dir; Span at; } LexOpen;

/* Scanner state shared by lexer/scan.l, the grammar and parser/parse.c. */
typedef struct LexState {
    Arena *arena;
    const SrcSet *src;
    Diag *diag;
    uint32_t file;
    const char *text;
    uint32_t len;
    uint32_t pos;          /* byte offset of the next unread byte */
    uint32_t last_end;     /* end of the last real token (end-of-file messages point there) */
    int operand;           /* the previous token ends an operand: '<' may be less-than */
    int last_tok;          /* the previous token */
    int fn_wait;           /* after `function`: the next '{' opens a function body */
    int after_dot;         /* the previous token was '.': a word is a member name */
    LexOpen *open;
    int nopen, capopen;
    int errors;            /* lexical errors reported */
    int eof_errors;        /* of which: unterminated comment/string at end of input */
    Span com_start;        /* start of the outermost open comment */
    int com_depth;
    char *buf;             /* the scanner's writable copy of text[base, len) plus two NULs */
    uint32_t base;
    void *cur;             /* the current flex buffer */
    int raw_pending;       /* a #macro whose body does not nest with the directives: */
    int raw_nopen;         /*   the ')' closing its parameters brings nopen back to this */
    uint32_t raw_beg, raw_end;
    int body_ready;        /* the next token is MACRO_BODY */
    int broke_vec;         /* the last closer token ended vectors left open; innermost: */
    Span broken_vec;
    Ast *body;
    int last_kw;           /* the KwId of the last KW_ITEM token */
    int list_ready;        /* after `vertex_vectors {` etc.: try a NUMLIST token first */
    uint32_t inpos;        /* the next byte of text flex's buffer is filled from */
    uint32_t released;     /* text before this was handed to src_release (big mapped files) */
} LexState;

typedef struct PrsCtx {
    LexState *lx;
    Arena *a;
    Diag *d;
    const SrcSet *s;
    int errors;            /* syntax errors reported by the parser */
    int eof_error;         /* a syntax error was found at end of input */
    Ast *result;
    Ast *pool;             /* nodes are carved from arena blocks without 16-byte padding */
    int pool_left;
} PrsCtx;

/* the parser's view of a word token: text as written (not NUL-terminated) */
typedef struct TokStr { const char *s; uint32_t n; } TokStr;
}

%code provides {
int prt_yyparse(void *scanner, PrsCtx *p);
/* lexer/scan.l: scanner over text[from, ls->len) (ls->arena/src/diag/file/text/len set) */
int lex_start(LexState *ls, uint32_t from, void **scanner);
void lex_finish(LexState *ls, void *scanner);
int prt_yylex(PRT_YYSTYPE *lval, Span *lloc, void *scanner);
}

%define api.pure full
%define api.prefix {prt_yy}
%define api.location.type {Span}
%define parse.error custom
%locations
%expect 0
%lex-param {void *scanner}
%parse-param {void *scanner} {PrsCtx *p}

%union {
    double num;
    TokStr str;
    int kw;
    Ast *node;
    AstVec vec;
}

%code {
#include <stdio.h>
#include <string.h>
#include "lexer/keywords.h"


#define YYLLOC_DEFAULT(Cur, Rhs, N)                                   \
    do {                                                              \
        if (N) {                                                      \
            (Cur).file = YYRHSLOC(Rhs, 1).file;                       \
            (Cur).beg = YYRHSLOC(Rhs, 1).beg;                         \
            (Cur).end = YYRHSLOC(Rhs, N).end;                         \
        } else {                                                      \
            (Cur).file = YYRHSLOC(Rhs, 0).file;                       \
            (Cur).beg = (Cur).end = YYRHSLOC(Rhs, 0).end;             \
        }                                                             \
    } while (0)

static void prt_yyerror(Span *at, void *scanner, PrsCtx *p, const char *msg)
{
    (void)scanner;
    p->errors++;
    if (strcmp(msg, "memory exhausted") == 0) /* the only message bison passes here */
        diag_error(p->d, *at, "the input is nested too deeply");
    else
        diag_error(p->d, *at, "%s", msg);
}

static Ast *mk(PrsCtx *p, AstKind k, Span at)
{
    if (p->pool_left == 0) {
        enum { POOL = 256 };
        p->pool = arena_alloc(p->a, POOL * sizeof(Ast));
        p->pool_left = POOL;
    }
    Ast *n = p->pool++;
    p->pool_left--;
    n->kind = k;
    n->span = at;
    return n;
}

static void vpush(PrsCtx *p, AstVec *v, Ast *n)
{
    if (v->n == v->cap) {
        uint32_t cap = v->cap ? v->cap * 2 : 4;
        Ast **nv = arena_alloc(p->a, cap * sizeof *nv);
        if (v->n) memcpy(nv, v->v, v->n * sizeof *nv);
        v->v = nv;
        v->cap = cap;
    }
    v->v[v->n++] = n;
}

static AstVec vone(PrsCtx *p, Ast *n)
{
    AstVec v = { 0, 0, 0 };
    vpush(p, &v, n);
    return v;
}

static Ast *mkv(PrsCtx *p, AstKind k, Span at, AstVec v)
{
    Ast *n = mk(p, k, at);
    n->kids = v.v;
    n->nkids = v.n;
    return n;
}

static Ast *mkn(PrsCtx *p, AstKind k, Span at, int nk, Ast *a, Ast *b, Ast *c, Ast *d)
{
    Ast *n = mk(p, k, at);
    Ast *all[4] = { a, b, c, d };
    n->kids = arena_alloc(p->a, (size_t)nk * sizeof *n->kids);
    for (int i = 0; i < nk; i++) n->kids[i] = all[i];
    n->nkids = (uint32_t)nk;
    return n;
}

static Ast *bin(PrsCtx *p, int op, Span at, Ast *l, Ast *r)
{
    Ast *n = mkn(p, A_BINARY, at, 2, l, r, NULL, NULL);
    n->op = op;
    return n;
}

static Ast *un(PrsCtx *p, int op, Span at, Ast *e)
{
    Ast *n = mkn(p, A_UNARY, at, 1, e, NULL, NULL, NULL);
    n->op = op;
    return n;
}

static Ast *kwnode(PrsCtx *p, AstKind k, int kw, Span at)
{
    Ast *n = mk(p, k, at);
    n->op = kw;
    return n;
}

static const char *tokstr(PrsCtx *p, TokStr t) { return arena_strndup(p->a, t.s, t.n); }

static Ast *ident(PrsCtx *p, TokStr t, Span at)
{
    Ast *n = mk(p, A_IDENT, at);
    n->str = tokstr(p, t);
    return n;
}

/* A_LIST from a vector, spanning `at` */
static Ast *list(PrsCtx *p, AstVec v, Span at) { return mkv(p, A_LIST, at, v); }

/* prepends the fixed kids to a vector's kids */
static Ast *mkpre(PrsCtx *p, AstKind k, Span at, Ast *first, AstVec rest)
{
    Ast *n = mk(p, k, at);
    n->nkids = rest.n + 1;
    n->kids = arena_alloc(p->a, n->nkids * sizeof *n->kids);
    n->kids[0] = first;
    if (rest.n) memcpy(n->kids + 1, rest.v, rest.n * sizeof *n->kids);
    return n;
}

static Ast *mkvec(PrsCtx *p, Span at, AstVec v)
{
    if (v.n < 2) {
        p->errors++;
        diag_error(p->d, at, "a vector needs at least 2 components");
    }
    return mkv(p, A_VEC, at, v);
}

static void unknown_block(PrsCtx *p, TokStr t, Span at)
{
    const char *s = kw_suggest(t.s, t.n);
    p->errors++;
    if (s)
        diag_error(p->d, at, "unknown block '%.*s', did you mean '%s'?", (int)t.n, t.s, s);
    else
        diag_error(p->d, at, "unknown block '%.*s'", (int)t.n, t.s);
}

}

%token <num> NUMBER NUMLIST
%token <str> STRING IDENT MEMBER
%token <kw> KW_ITEM KW_COMP KW_TEXTURE KW_FUNC KW_CONST KW_PREFIX KW_FUNCTION KW_ARRAY
%token VEC_OPEN VEC_CLOSE LE GE EQ NE
%token <node> MACRO_BODY
%token <kw> TD_DECLARE TD_LOCAL TD_UNDEF TD_IF TD_IFDEF TD_IFNDEF TD_ELSE TD_ELSEIF TD_END
%token <kw> TD_WHILE TD_FOR TD_SWITCH TD_CASE TD_RANGE TD_BREAK TD_MACRO TD_INCLUDE TD_VERSION
%token <kw> TD_MESSAGE TD_DEFAULT TD_FOPEN TD_FCLOSE TD_READ TD_WRITE TD_RENDER TD_STATISTICS

%type <node> item expr postfix primary ixref directive dvalue dval1 ifrest cond ifhead declhead velem
%type <node> fsize array function texblock arg init case block
%type <vec> items items1 dflags layers args arglist vecelems dims inits comps params mparams cases wargs
%type <node> warg

/* Conflicts between "this expression (or item) continues" and "a new item starts" are resolved
 * towards continuing, as POV-Ray does: LOWEST marks the rules that end a construct. */
%precedence LOWEST
%precedence ';' KW_COMP KW_TEXTURE NUMBER STRING IDENT KW_CONST KW_FUNC KW_PREFIX KW_FUNCTION KW_ARRAY VEC_OPEN '!' '{'
%right '?' ':'
%left '|'
%left '&'
%left '<' '>' LE GE '=' EQ NE
%left '+' '-'
%left '*' '/'
%precedence UNARY
%precedence '(' '['

%start file

%%

file:
    items                       { p->result = list(p, $1, @$); }
    ;

items:
    %empty %prec LOWEST         { $$ = (AstVec){ 0, 0, 0 }; }
  | items item                  { $$ = $1; if ($2) vpush(p, &$$, $2); if ($1.n == 0) @$.beg = @2.beg; }
  | items ','                   { $$ = $1; }
  | items error                 { $$ = $1; }
    ;

/* a non-empty item list (so an #if body needs no empty reduction before its first token) */
items1:
    item                        { $$ = (AstVec){ 0, 0, 0 }; if ($1) vpush(p, &$$, $1); }
  | ','                         { $$ = (AstVec){ 0, 0, 0 }; }
  | error                       { $$ = (AstVec){ 0, 0, 0 }; }
  | items1 item                 { $$ = $1; if ($2) vpush(p, &$$, $2); if ($1.n == 0) @$.beg = @2.beg; }
  | items1 ','                  { $$ = $1; }
  | items1 error                { $$ = $1; }
    ;

item:
    expr %prec LOWEST           { $$ = $1; }
  | KW_FUNC %prec LOWEST        { $$ = kwnode(p, A_KW, $1, @$); }
  | KW_ITEM %prec LOWEST        { $$ = kwnode(p, A_KW, $1, @$); }
  | KW_COMP %prec LOWEST        { $$ = kwnode(p, A_KW, $1, @$); }
  | KW_TEXTURE %prec LOWEST     { $$ = kwnode(p, A_KW, $1, @$); }
  | KW_PREFIX %prec LOWEST      { $$ = kwnode(p, A_KW, $1, @$); }
  | block                       { $$ = $1; }
  | '[' items ']'               { $$ = mkv(p, A_BRACKET, @$, $2); }
  | NUMLIST                     { $$ = mk(p, A_NUMLIST, @$); $$->op = (int)$1; $$->str = p->lx->text; }
  | ';'                         { $$ = mk(p, A_SEMI, @$); }
  | IDENT '{' items '}'         { unknown_block(p, $1, @1); $$ = NULL; }
  | directive                   { $$ = $1; }
    ;

block:
    KW_ITEM '{' items '}'       { $$ = mkv(p, A_BLOCK, @$, $3); $$->op = $1; }
  | KW_COMP '{' items '}'       { $$ = mkv(p, A_BLOCK, @$, $3); $$->op = $1; }
  | texblock                    { $$ = $1; }
    ;

texblock:
    KW_TEXTURE '{' items '}'    { $$ = mkv(p, A_BLOCK, @$, $3); $$->op = $1; }
    ;

/* ---- expressions ---- */

expr:
    expr '?' expr ':' expr      { $$ = mkn(p, A_COND, @$, 3, $1, $3, $5, NULL); }
  | expr '|' expr               { $$ = bin(p, '|', @$, $1, $3); }
  | expr '&' expr               { $$ = bin(p, '&', @$, $1, $3); }
  | expr '<' expr               { $$ = bin(p, '<', @$, $1, $3); }
  | expr '>' expr               { $$ = bin(p, '>', @$, $1, $3); }
  | expr LE expr                { $$ = bin(p, AST_LE, @$, $1, $3); }
  | expr GE expr                { $$ = bin(p, AST_GE, @$, $1, $3); }
  | expr '=' expr               { $$ = bin(p, AST_EQ, @$, $1, $3); }
  | expr EQ expr                { $$ = bin(p, AST_EQ, @$, $1, $3); }
  | expr NE expr                { $$ = bin(p, AST_NE, @$, $1, $3); }
  | expr '+' expr               { $$ = bin(p, '+', @$, $1, $3); }
  | expr '-' expr               { $$ = bin(p, '-', @$, $1, $3); }
  | expr '*' expr               { $$ = bin(p, '*', @$, $1, $3); }
  | expr '/' expr               { $$ = bin(p, '/', @$, $1, $3); }
  | '-' expr %prec UNARY        { if ($2->kind == A_NUM) { /* a negative literal: one node */
                                      $$ = $2; $$->num = -$$->num; $$->span = @$;
                                  } else {
                                      $$ = un(p, '-', @$, $2);
                                  } }
  | '+' expr %prec UNARY        { $$ = un(p, '+', @$, $2); }
  | '!' expr %prec UNARY        { $$ = un(p, '!', @$, $2); }
  | KW_PREFIX expr %prec LOWEST { $$ = mkn(p, A_PREFIX, @$, 1, $2, NULL, NULL, NULL); $$->op = $1; }
  | postfix                     { $$ = $1; }
    ;

postfix:
    primary                     { $$ = $1; }
  | postfix '.' MEMBER          { $$ = mkn(p, A_DOT, @$, 1, $1, NULL, NULL, NULL); $$->str = tokstr(p, $3); }
    ;

/* an identifier with optional indices: the only thing POV-Ray indexes (arrays) */
ixref:
    IDENT %prec LOWEST          { $$ = ident(p, $1, @$); }
  | ixref '[' expr ']'          { $$ = mkn(p, A_INDEX, @$, 2, $1, $3, NULL, NULL); }
    ;

primary:
    NUMBER                      { $$ = mk(p, A_NUM, @$); $$->num = $1; }
  | STRING                      { $$ = mk(p, A_STR, @$); $$->str = $1.s; $$->num = $1.n; }
  | ixref %prec LOWEST          { $$ = $1; }
  | KW_CONST                    { $$ = kwnode(p, A_CONST, $1, @$); }
  | '(' expr ')'                { $$ = $2; $$->span = @$; }
  | '(' cond ')'                { $$ = $2; $$->span = @$; }
  | VEC_OPEN vecelems VEC_CLOSE { $$ = mkvec(p, @$, $2); }
  | VEC_OPEN vecelems ',' VEC_CLOSE { $$ = mkvec(p, @$, $2); }
  | KW_FUNC '(' args ')'        { $$ = mkv(p, A_CALL, @$, $3); $$->op = $1; }
  | IDENT '(' args ')'          { $$ = mkv(p, A_CALL, @$, $3); $$->str = tokstr(p, $1); }
  | array                       { $$ = $1; }
  | function                    { $$ = $1; }
    ;

/* POV-Ray's commas are optional between components and arguments: <1 2 3>, F(a b) */
vecelems:
    velem                       { $$ = vone(p, $1); }
  | vecelems velem              { $$ = $1; vpush(p, &$$, $2); }
  | vecelems ',' velem          { $$ = $1; vpush(p, &$$, $3); }
    ;

velem:
    expr %prec LOWEST           { $$ = $1; }
    ;

args:
    %empty                      { $$ = (AstVec){ 0, 0, 0 }; }
  | arglist                     { $$ = $1; }
    ;

arglist:
    arg                         { $$ = vone(p, $1); }
  | arglist arg                 { $$ = $1; vpush(p, &$$, $2); }
  | arglist ',' arg             { $$ = $1; vpush(p, &$$, $3); }
    ;

arg:
    expr %prec LOWEST           { $$ = $1; }
  | block                       { $$ = $1; }
    ;

array:
    KW_ARRAY dims %prec LOWEST  { $$ = mkv(p, A_ARRAY, @$, $2); $$->op = (int)$2.n;
                                  vpush(p, &$2, NULL); $$->kids = $2.v; $$->nkids = $2.n; }
  | KW_ARRAY dims '{' inits '}' { Ast *in = mkv(p, A_INIT, @3, $4); in->span.end = @5.end;
                                  $$ = mkv(p, A_ARRAY, @$, $2); $$->op = (int)$2.n;
                                  vpush(p, &$2, in); $$->kids = $2.v; $$->nkids = $2.n; }
    ;

dims:
    '[' expr ']'                { $$ = vone(p, $2); }
  | dims '[' expr ']'           { $$ = $1; vpush(p, &$$, $3); }
    ;

inits:
    %empty                      { $$ = (AstVec){ 0, 0, 0 }; }
  | inits init                  { $$ = $1; vpush(p, &$$, $2); }
  | inits ','                   { $$ = $1; }
    ;

init:
    expr %prec LOWEST           { $$ = $1; }
  | block                       { $$ = $1; }
  | '{' inits '}'               { $$ = mkv(p, A_INIT, @$, $2); }
    ;

function:
    KW_FUNCTION '{' items '}'   { Ast *body = list(p, $3, @3); body->span.beg = @2.beg; body->span.end = @4.end;
                                  $$ = mkn(p, A_FUNCTION, @$, 1, body, NULL, NULL, NULL); $$->op = -1; }
  | KW_FUNCTION fsize ',' fsize '{' items '}'
                                { /* height_field { function W, H { ... } } */
                                  Ast *body = list(p, $6, @6); body->span.beg = @5.beg; body->span.end = @7.end;
                                  $$ = mkn(p, A_FUNCTION, @$, 3, $2, $4, body, NULL); $$->op = -2; }
  | KW_FUNCTION '(' params ')' '{' items '}'
                                { Ast *body = list(p, $6, @6); body->span.beg = @5.beg; body->span.end = @7.end;
                                  $$ = mkv(p, A_FUNCTION, @$, $3); $$->op = (int)$3.n;
                                  vpush(p, &$3, body); $$->kids = $3.v; $$->nkids = $3.n; }
    ;

fsize:
    NUMBER                      { $$ = mk(p, A_NUM, @$); $$->num = $1; }
  | ixref %prec LOWEST          { $$ = $1; }
    ;

params:
    %empty                      { $$ = (AstVec){ 0, 0, 0 }; }
  | IDENT                       { $$ = vone(p, ident(p, $1, @1)); }
  | KW_CONST                    { Ast *n = mk(p, A_IDENT, @1); n->str = kw_name($1); $$ = vone(p, n); }
  | params ',' IDENT            { $$ = $1; vpush(p, &$$, ident(p, $3, @3)); }
  | params ',' KW_CONST         { $$ = $1; Ast *n = mk(p, A_IDENT, @3); n->str = kw_name($3); vpush(p, &$$, n); }
    ;

/* ---- directives ---- */

directive:
    declhead dvalue %prec LOWEST { $$ = $1; $$->kids[1] = $2; $$->span = @$; }
  | declhead dvalue ';'         { $$ = $1; $$->kids[1] = $2; $$->span = @$; }
  | TD_UNDEF IDENT              { $$ = mk(p, A_UNDEF, @$); $$->str = tokstr(p, $2); }
  | cond                        { $$ = $1; }
  | ifhead KW_ITEM '{' TD_ELSE KW_ITEM '{' TD_END items '}'
                                { /* #if (C) merge { #else union { #end ... }: one block, two heads */
                                  Ast *b1 = mkv(p, A_BLOCK, @$, $8), *b2 = mkv(p, A_BLOCK, @$, $8);
                                  b1->op = $2; b2->op = $5;
                                  b1->span.beg = @2.beg; b2->span.beg = @5.beg;
                                  $$ = mkn(p, A_IF, @$, 3, $1, list(p, vone(p, b1), @2), list(p, vone(p, b2), @5), NULL); }
  | ifhead KW_ITEM '{' TD_END items ifhead '}' TD_END
                                { /* #if (C) merge { #end ... #if (C) } #end: an optional wrapper */
                                  Ast *b = mkv(p, A_BLOCK, @$, $5);
                                  b->op = $2; b->span.beg = @2.beg;
                                  $$ = mkn(p, A_IF, @$, 3, $1, list(p, vone(p, b), @2), list(p, $5, @5), NULL); }
  | TD_WHILE '(' expr ')' items TD_END
                                { $$ = mkn(p, A_WHILE, @$, 2, $3, list(p, $5, @5), NULL, NULL); }
  | TD_FOR '(' IDENT ',' expr ',' expr ')' items TD_END
                                { $$ = mkn(p, A_FOR, @$, 4, $5, $7, NULL, list(p, $9, @9)); $$->str = tokstr(p, $3); }
  | TD_FOR '(' IDENT ',' expr ',' expr ',' expr ')' items TD_END
                                { $$ = mkn(p, A_FOR, @$, 4, $5, $7, $9, list(p, $11, @11)); $$->str = tokstr(p, $3); }
  | TD_SWITCH expr cases TD_END { $$ = mkpre(p, A_SWITCH, @$, $2, $3); }
  | TD_BREAK                    { $$ = mk(p, A_BREAK, @$); }
  | TD_MACRO IDENT '(' mparams ',' ')' MACRO_BODY TD_END
                                { $$ = mkv(p, A_MACRO, @$, $4); $$->op = (int)$4.n; $$->str = tokstr(p, $2);
                                  vpush(p, &$4, $7); $$->kids = $4.v; $$->nkids = $4.n; }
  | TD_MACRO IDENT '(' mparams ',' ')' items TD_END
                                { $$ = mkv(p, A_MACRO, @$, $4); $$->op = (int)$4.n; $$->str = tokstr(p, $2);
                                  vpush(p, &$4, list(p, $7, @7)); $$->kids = $4.v; $$->nkids = $4.n; }
  | TD_MACRO IDENT '(' mparams ')' MACRO_BODY TD_END
                                { /* a body parsed on its own (it opens or closes blocks inside
                                     #if branches); NULL when prt cannot represent it */
                                  $$ = mkv(p, A_MACRO, @$, $4); $$->op = (int)$4.n; $$->str = tokstr(p, $2);
                                  vpush(p, &$4, $6); $$->kids = $4.v; $$->nkids = $4.n; }
  | TD_MACRO IDENT '(' mparams ')' items TD_END
                                { $$ = mkv(p, A_MACRO, @$, $4); $$->op = (int)$4.n; $$->str = tokstr(p, $2);
                                  vpush(p, &$4, list(p, $6, @6)); $$->kids = $4.v; $$->nkids = $4.n; }
  | TD_INCLUDE expr %prec LOWEST
                                           { $$ = mkn(p, A_INCLUDE, @$, 1, $2, NULL, NULL, NULL); }
  | TD_VERSION expr %prec LOWEST
                                { $$ = mkn(p, A_VERSION, @$, 1, $2, NULL, NULL, NULL); }
  | TD_VERSION expr ';'         { $$ = mkn(p, A_VERSION, @$, 1, $2, NULL, NULL, NULL); }
  | TD_MESSAGE expr %prec LOWEST
                                           { $$ = mkn(p, A_MESSAGE, @$, 1, $2, NULL, NULL, NULL); $$->op = $1; }
  | TD_DEFAULT '{' items '}'    { $$ = mkv(p, A_DEFAULT, @$, $3); }
  | TD_FOPEN IDENT expr KW_ITEM { $$ = mkn(p, A_DIRECTIVE, @$, 3, ident(p, $2, @2), $3,
                                           kwnode(p, A_KW, $4, @4), NULL); $$->op = D_fopen; }
  | TD_FCLOSE IDENT             { $$ = mkn(p, A_DIRECTIVE, @$, 1, ident(p, $2, @2), NULL, NULL, NULL); $$->op = D_fclose; }
  | TD_READ '(' wargs ')'       { $$ = mkv(p, A_DIRECTIVE, @$, $3); $$->op = D_read; }
  | TD_READ '(' wargs ',' ')'   { $$ = mkv(p, A_DIRECTIVE, @$, $3); $$->op = D_read; }
  | TD_WRITE '(' wargs ')'      { $$ = mkv(p, A_DIRECTIVE, @$, $3); $$->op = D_write; }
  | TD_WRITE '(' wargs ',' ')'  { $$ = mkv(p, A_DIRECTIVE, @$, $3); $$->op = D_write; }
  | TD_RENDER expr %prec LOWEST
                                            { $$ = mkn(p, A_DIRECTIVE, @$, 1, $2, NULL, NULL, NULL); $$->op = D_render; }
  | TD_STATISTICS expr %prec LOWEST
                                        { $$ = mkn(p, A_DIRECTIVE, @$, 1, $2, NULL, NULL, NULL); $$->op = D_statistics; }
    ;

declhead:
    TD_DECLARE dflags ixref '=' { $$ = mkn(p, A_DECLARE, @$, $2.n ? 3 : 2, $3, NULL, $2.n ? list(p, $2, @2) : NULL, NULL); $$->op = 0; }
  | TD_LOCAL dflags ixref '='   { $$ = mkn(p, A_DECLARE, @$, $2.n ? 3 : 2, $3, NULL, $2.n ? list(p, $2, @2) : NULL, NULL); $$->op = 1; }
    ;

/* `#declare deprecated once "message" Name = ...` */
dflags:
    %empty                      { $$ = (AstVec){ 0, 0, 0 }; }
  | dflags KW_ITEM              { $$ = $1; vpush(p, &$$, kwnode(p, A_KW, $2, @2)); }
  | dflags STRING               { $$ = $1; Ast *s = mk(p, A_STR, @2); s->str = $2.s; s->num = $2.n; vpush(p, &$$, s); }
    ;

/* the value of #declare/#local: one expression or block, then colour component items */
dvalue:
    dval1 %prec LOWEST          { $$ = $1; }
  | dval1 comps %prec LOWEST    { $$ = mkpre(p, A_LIST, @$, $1, $2); }
  | dval1 layers %prec LOWEST   { $$ = mkpre(p, A_LIST, @$, $1, $2); }
    ;

/* `#declare T = texture {...} texture {...}`: a layered texture */
layers:
    texblock                    { $$ = vone(p, $1); }
  | layers texblock             { $$ = $1; vpush(p, &$$, $2); }
    ;

dval1:
    expr %prec LOWEST           { $$ = $1; }
  | KW_PREFIX %prec LOWEST      { $$ = kwnode(p, A_KW, $1, @$); }
  | block                       { $$ = $1; }
  | cond                        { $$ = $1; }
  | TD_INCLUDE expr %prec LOWEST { $$ = mkn(p, A_INCLUDE, @$, 1, $2, NULL, NULL, NULL); }
    ;

comps:
    KW_COMP expr %prec LOWEST   { $$ = vone(p, kwnode(p, A_KW, $1, @1)); vpush(p, &$$, $2); }
  | comps KW_COMP expr %prec LOWEST
                                { $$ = $1; vpush(p, &$$, kwnode(p, A_KW, $2, @2)); vpush(p, &$$, $3); }
    ;

/* #if/#ifdef/#ifndef ... #end: also usable as a #declare value and inside parentheses */
cond:
    ifhead ifrest               { $$ = mkn(p, A_IF, @$, 3, $1, list(p, (AstVec){ 0, 0, 0 }, @2), $2, NULL);
                                  $$->kids[1]->span.end = $$->kids[1]->span.beg = @2.beg; }
  | ifhead items1 ifrest        { $$ = mkn(p, A_IF, @$, 3, $1, list(p, $2, @2), $3, NULL); }
  | TD_IFDEF '(' ixref ')' items ifrest
                                { $$ = mkn(p, A_IFDEF, @$, 3, $3, list(p, $5, @5), $6, NULL); $$->op = 0; }
  | TD_IFNDEF '(' ixref ')' items ifrest
                                { $$ = mkn(p, A_IFDEF, @$, 3, $3, list(p, $5, @5), $6, NULL); $$->op = 1; }
    ;

ifhead:
    TD_IF '(' expr ')'          { $$ = $3; }
    ;

ifrest:
    TD_END                      { $$ = NULL; }
  | TD_ELSE items TD_END        { $$ = list(p, $2, @2); }
  | TD_ELSEIF '(' expr ')' items ifrest
                                { $$ = mkn(p, A_IF, @$, 3, $3, list(p, $5, @5), $6, NULL); }
    ;

cases:
    %empty                      { $$ = (AstVec){ 0, 0, 0 }; }
  | cases case                  { $$ = $1; vpush(p, &$$, $2); }
    ;

case:
    TD_CASE expr items          { $$ = mkn(p, A_CASE, @$, 2, $2, list(p, $3, @3), NULL, NULL); $$->op = 0; }
  | TD_RANGE '(' expr ',' expr ')' items
                                { $$ = mkn(p, A_CASE, @$, 3, $3, $5, list(p, $7, @7), NULL); $$->op = 1; }
  | TD_ELSE items               { $$ = mkn(p, A_CASE, @$, 1, list(p, $2, @2), NULL, NULL, NULL); $$->op = 2; }
    ;

/* #read/#write arguments: expressions, each optionally typed (uint8 X, sint16be Y, ...) */
wargs:
    warg                        { $$ = vone(p, $1); }
  | wargs warg                  { $$ = $1; vpush(p, &$$, $2); }
  | wargs ',' warg              { $$ = $1; vpush(p, &$$, $3); }
    ;

warg:
    expr %prec LOWEST           { $$ = $1; }
  | KW_ITEM expr %prec LOWEST   { $$ = mkn(p, A_LIST, @$, 2, kwnode(p, A_KW, $1, @1), $2, NULL, NULL); }
    ;

mparams:
    %empty                      { $$ = (AstVec){ 0, 0, 0 }; }
  | mparams ',' IDENT           { $$ = $1; vpush(p, &$$, ident(p, $3, @3)); }
  | mparams IDENT               { $$ = $1; vpush(p, &$$, ident(p, $2, @2)); }
    ;

%%

/* ---- syntax error messages ---- */

static const char *sym_desc(yysymbol_kind_t k)
{
    switch (k) {
    case YYSYMBOL_YYEOF: return "end of file";
    case YYSYMBOL_NUMBER: return "number";
    case YYSYMBOL_NUMLIST: return "list of numbers";
    case YYSYMBOL_STRING: return "string";
    case YYSYMBOL_IDENT: return "identifier";
    case YYSYMBOL_MEMBER: return "member name";
    case YYSYMBOL_KW_ITEM: case YYSYMBOL_KW_COMP: case YYSYMBOL_KW_TEXTURE: return "keyword";
    case YYSYMBOL_KW_FUNC: return "function name";
    case YYSYMBOL_KW_CONST: return "constant";
    case YYSYMBOL_KW_PREFIX: return "colour keyword";
    case YYSYMBOL_KW_FUNCTION: return "'function'";
    case YYSYMBOL_KW_ARRAY: return "'array'";
    case YYSYMBOL_VEC_OPEN: return "'<'";
    case YYSYMBOL_MACRO_BODY: return "macro body";
    case YYSYMBOL_VEC_CLOSE: return "'>'";
    case YYSYMBOL_LE: return "'<='";
    case YYSYMBOL_GE: return "'>='";
    case YYSYMBOL_EQ: return "'=='";
    case YYSYMBOL_NE: return "'!='";
    case YYSYMBOL_TD_DECLARE: return "'#declare'";
    case YYSYMBOL_TD_LOCAL: return "'#local'";
    case YYSYMBOL_TD_UNDEF: return "'#undef'";
    case YYSYMBOL_TD_IF: return "'#if'";
    case YYSYMBOL_TD_IFDEF: return "'#ifdef'";
    case YYSYMBOL_TD_IFNDEF: return "'#ifndef'";
    case YYSYMBOL_TD_ELSE: return "'#else'";
    case YYSYMBOL_TD_ELSEIF: return "'#elseif'";
    case YYSYMBOL_TD_END: return "'#end'";
    case YYSYMBOL_TD_WHILE: return "'#while'";
    case YYSYMBOL_TD_FOR: return "'#for'";
    case YYSYMBOL_TD_SWITCH: return "'#switch'";
    case YYSYMBOL_TD_CASE: return "'#case'";
    case YYSYMBOL_TD_RANGE: return "'#range'";
    case YYSYMBOL_TD_BREAK: return "'#break'";
    case YYSYMBOL_TD_MACRO: return "'#macro'";
    case YYSYMBOL_TD_INCLUDE: return "'#include'";
    case YYSYMBOL_TD_VERSION: return "'#version'";
    case YYSYMBOL_TD_MESSAGE: return "'#debug'";
    case YYSYMBOL_TD_DEFAULT: return "'#default'";
    case YYSYMBOL_TD_FOPEN: return "'#fopen'";
    case YYSYMBOL_TD_FCLOSE: return "'#fclose'";
    case YYSYMBOL_TD_READ: return "'#read'";
    case YYSYMBOL_TD_WRITE: return "'#write'";
    case YYSYMBOL_TD_RENDER: return "'#render'";
    case YYSYMBOL_TD_STATISTICS: return "'#statistics'";
    default: return yysymbol_name(k);
    }
}

/* tokens that only continue an expression: left out of "expected ..." lists */
static int continuation(const char *d)
{
    static const char *const cont[] = {
        "'?'", "'|'", "'&'", "'<'", "'>'", "'<='", "'>='", "'=='", "'!='", "'+'", "'-'", "'*'",
        "'/'", "'['", "'.'", "'('", "keyword",
    };
    for (size_t i = 0; i < sizeof cont / sizeof *cont; i++)
        if (strcmp(d, cont[i]) == 0) return 1;
    return 0;
}

/* Describes the unexpected token from its text: 'text' (directives as '#word'), or a string. */
static void tok_text(PrsCtx *p, Span at, char *buf, size_t size)
{
    const LexState *lx = p->lx;
    uint32_t b = at.beg, e = at.end;
    if (e > lx->len) e = lx->len;
    if (b >= e) { snprintf(buf, size, "end of file"); return; }
    const char *s = lx->text + b;
    size_t n = e - b;
    if (s[0] == '"') { snprintf(buf, size, "string %.*s", n > 40 ? 40 : (int)n, s); return; }
    if (s[0] == '#') { /* "#  end" -> '#end' */
        size_t i = 1;
        while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) i++;
        snprintf(buf, size, "'#%.*s'", (int)(n - i), s + i);
        return;
    }
    snprintf(buf, size, "'%.*s'", n > 40 ? 40 : (int)n, s);
}

static int yyreport_syntax_error(const yypcontext_t *ctx, void *scanner, PrsCtx *p)
{
    (void)scanner;
    yysymbol_kind_t la = yypcontext_token(ctx);
    Span at = *yypcontext_location(ctx);
    yysymbol_kind_t exp[YYNTOKENS];
    int n = yypcontext_expected_tokens(ctx, exp, YYNTOKENS);
    if (n < 0) n = 0;
    /* the tokens worth naming: those that continue an expression are left out unless nothing
     * else is possible ('=' only when it must be an assignment) */
    const char *want[YYNTOKENS], *all[YYNTOKENS];
    int nw = 0, na = 0, has_eq = 0, has_ident = 0;
    for (int i = 0; i < n; i++) {
        const char *d = sym_desc(exp[i]);
        int dup = 0;
        for (int j = 0; j < na; j++) dup |= strcmp(all[j], d) == 0;
        if (dup) continue;
        all[na++] = d;
        if (strcmp(d, "identifier") == 0) has_ident = 1;
        if (continuation(d)) continue;
        if (strcmp(d, "'='") == 0) { has_eq = 1; continue; }
        want[nw++] = d;
    }
    if (has_eq && nw == 0) want[nw++] = "'='";
    if (nw == 0 && na <= 3) { memcpy(want, all, sizeof *all * (size_t)na); nw = na; }
    if (has_ident) { /* "string" is only the message of #declare deprecated */
        int k = 0;
        for (int j = 0; j < nw; j++)
            if (strcmp(want[j], "string") != 0) want[k++] = want[j];
        nw = k;
    }
    p->errors++;
    char what[128];
    if (la == YYSYMBOL_YYEOF) {
        p->eof_error = 1;
        at.beg = at.end = p->lx->last_end;
        const LexOpen *o = p->lx->nopen ? &p->lx->open[p->lx->nopen - 1] : NULL;
        const char *closer = NULL;
        char ok = o ? o->kind : 0;
        if (ok == 'c' || ok == 'p') ok = '(';
        if (ok == 'f') ok = '{';
        if (o) closer = ok == '(' ? "')'" : ok == '[' ? "']'" : ok == '{' ? "'}'"
                      : ok == '<' ? "'>'" : "'#end'";
        int listed = 0;
        for (int j = 0; closer && j < nw; j++) listed |= strcmp(want[j], closer) == 0;
        if (o && (listed || nw > 3 || nw == 0)) {
            diag_error(p->d, at, "expected %s before end of file", closer);
            if (o->kind == '#')
                diag_note(p->d, o->at, "to match this '#%s'", dir_name((DirId)o->dir));
            else
                diag_note(p->d, o->at, "to match this '%c'", ok);
            return 0;
        }
        snprintf(what, sizeof what, "end of file");
    } else {
        tok_text(p, at, what, sizeof what);
        /* inside a vector, a terminator most likely means a missing '>' */
        const LexOpen *o = p->lx->nopen ? &p->lx->open[p->lx->nopen - 1] : NULL;
        const char *ld = sym_desc(la);
        int closes = strcmp(ld, "';'") == 0 || strcmp(ld, "'}'") == 0 || strcmp(ld, "')'") == 0 ||
                     strcmp(ld, "']'") == 0 || strncmp(ld, "'#", 2) == 0;
        int listed = 0;
        for (int j = 0; j < na; j++) listed |= strcmp(all[j], "'>'") == 0;
        int cut = p->lx->broke_vec && strncmp(ld, "'#", 2) != 0 && strcmp(ld, "';'") != 0;
        if (closes && ((o && o->kind == '<' && listed) || cut)) {
            diag_error(p->d, at, "expected '>' before %s", what);
            diag_note(p->d, cut ? p->lx->broken_vec : o->at, "to match this '<'");
            return 0;
        }
        if (o && o->kind == '#' && (strcmp(ld, "'}'") == 0 || strcmp(ld, "')'") == 0 ||
                                    strcmp(ld, "']'") == 0)) {
            diag_error(p->d, at, "expected '#end' before %s", what);
            diag_note(p->d, o->at, "to match this '#%s'", dir_name((DirId)o->dir));
            return 0;
        }
    }
    if (nw >= 1 && nw <= 3) {
        char list[200] = "";
        for (int j = 0; j < nw; j++) {
            if (j) strcat(list, j == nw - 1 ? " or " : ", ");
            strcat(list, want[j]);
        }
        diag_error(p->d, at, "expected %s before %s", list, what);
    } else {
        diag_error(p->d, at, "unexpected %s", what);
    }
    return 0;
}
