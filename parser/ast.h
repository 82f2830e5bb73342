/* ast.h — the abstract syntax tree the parser builds and the evaluator walks. */
#ifndef PRT_AST_H
#define PRT_AST_H

#include <stdio.h>
#include <stdint.h>
#include "lexer/source.h"
#include "lexer/keywords.h"

/* One node type for everything; the meaning of op/num/str/kids depends on kind, as listed.
 * Nodes are allocated in an Arena and never freed individually. The grammar is generic: a
 * block is a keyword and a flat list of items, and the evaluator decides what the items mean
 * (as POV-Ray's parser does), so `phong 0.5` is two items: A_KW(phong) then A_NUM(0.5).
 *
 * Expressions
 *   A_NUM      num
 *   A_STR      str = the string's bytes after escape processing (NUL-terminated), num = length
 *   A_IDENT    str = identifier name
 *   A_CONST    op = KwId of a CONST keyword (pi, x, true, clock, ...)
 *   A_VEC      kids = components, nkids >= 2 (the evaluator checks the count it needs)
 *   A_UNARY    op = '-', '+' or '!'; kids[0]
 *   A_BINARY   op = '+','-','*','/','<','>','&','|' or AST_LE, AST_GE, AST_EQ, AST_NE; kids[0..1]
 *   A_COND     kids[0] ? kids[1] : kids[2]
 *   A_CALL     a call word(args): str = identifier (macro, user function, array-less call)
 *              or str == NULL and op = KwId of a FUNC keyword; kids = arguments
 *   A_INDEX    kids[0][kids[1]]
 *   A_DOT      kids[0].str   (str = member name as written: "x", "red", "u", "hf", ...)
 *   A_PREFIX   op = KwId (rgb, rgbf, rgbt, rgbft, srgb..., color, colour); kids[0] = operand
 *   A_ARRAY    `array[d1][d2]... { init }`: op = number of dimensions, kids[0..op-1] = dims,
 *              kids[op] = A_INIT or NULL
 *   A_INIT     `{ e1, e2, ... }` (array initialiser): kids = elements (exprs or A_INIT)
 *   A_FUNCTION `function (p1, p2) { body }` or `function { body }`: op = number of declared
 *              parameters (-1 when none were declared: the parameters are x, y, z),
 *              kids[0..op-1] = A_IDENT parameters, kids[max(op,0)] = body: an A_LIST of
 *              items (an expression, or a pigment/pattern block for pattern functions)
 * Items (inside blocks, brackets, bodies and at top level; expressions are items too)
 *   A_KW       op = KwId: a bare keyword item (phong, translate, hollow, checker, ...)
 *   A_BLOCK    op = KwId: `word { items }`; kids = items
 *   A_BRACKET  `[ items ]` (colour_map, pigment_map entries); kids = items
 *   A_LIST     a sequence of items (file, directive bodies); kids = items
 *   A_SEMI     a ';' standing as an item (some blocks accept them; the evaluator skips them)
 * Directives (each is an item wherever it stands)
 *   A_DECLARE  op = 0 for #declare, 1 for #local; kids[0] = target (A_IDENT, or A_INDEX
 *              chain over an A_IDENT for element assignment); kids[1] = value: one item
 *              (expression or A_BLOCK), or an A_LIST when more items follow it (`color Red
 *              filter 0.5`)
 *   A_UNDEF    str = name
 *   A_IF       kids[0] = condition, kids[1] = then (A_LIST), kids[2] = else (A_LIST, or an
 *              A_IF for #elseif, or NULL)
 *   A_IFDEF    op = 0 #ifdef / 1 #ifndef; kids[0] = A_IDENT (or A_INDEX); kids[1] = then;
 *              kids[2] = else or NULL
 *   A_WHILE    kids[0] = condition, kids[1] = body
 *   A_FOR      str = loop variable; kids[0] = from, kids[1] = to, kids[2] = step or NULL,
 *              kids[3] = body
 *   A_SWITCH   kids[0] = value, kids[1..] = A_CASE nodes in order
 *   A_CASE     op = 0 #case: kids[0] = value, kids[1] = body;
 *              op = 1 #range: kids[0] = low, kids[1] = high, kids[2] = body;
 *              op = 2 #else: kids[0] = body
 *   A_BREAK
 *   A_MACRO    str = name; op = number of parameters; kids[0..op-1] = A_IDENT parameters;
 *              kids[op] = body (A_LIST)
 *   A_INCLUDE  kids[0] = file name expression
 *   A_VERSION  kids[0] = expression
 *   A_MESSAGE  op = D_debug, D_warning or D_error; kids[0] = expression
 *   A_DEFAULT  kids = items (`#default { finish { ... } }`)
 *   A_DIRECTIVE any other directive prt parses but does not run yet (#fopen, #read, #write,
 *              #render, #statistics, #fclose): op = DirId, kids = its arguments
 */
typedef enum AstKind {
    A_NUM, A_STR, A_IDENT, A_CONST, A_VEC, A_UNARY, A_BINARY, A_COND, A_CALL, A_INDEX,
    A_DOT, A_PREFIX, A_ARRAY, A_INIT, A_FUNCTION,
    A_KW, A_BLOCK, A_BRACKET, A_LIST, A_SEMI,
    A_DECLARE, A_UNDEF, A_IF, A_IFDEF, A_WHILE, A_FOR, A_SWITCH, A_CASE, A_BREAK, A_MACRO,
    A_INCLUDE, A_VERSION, A_MESSAGE, A_DEFAULT, A_DIRECTIVE,
    A_NUMLIST,
    A__COUNT
} AstKind;

enum { AST_LE = 256, AST_GE, AST_EQ, AST_NE };

/* Additional forms the parser produces (added with the front end; the list above still holds):
 *   A_DECLARE  nkids == 3 when `#declare deprecated [once] ["message"] Name = ...`: kids[2] =
 *              A_LIST of those A_KW/A_STR items. kids[1] may also be an A_IF/A_IFDEF (value
 *              chosen by a conditional: `#declare S = #ifdef (A) sphere {...} #else ... #end`)
 *              or an A_INCLUDE (`#declare M = #include "mesh.inc"`).
 *   A_IF       may stand where an expression does when written in parentheses (math.inc:
 *              `(#if (C) (A) #else #local X = 1; (X) #end)`): its branch lists hold directives
 *              and one value. Two idioms that open a block inside #if branches come out as a
 *              plain A_IF whose branches share the block's item list:
 *                #if (C) merge { #else union { #end ITEMS }  -> A_IF(C, [merge{ITEMS}], [union{ITEMS}])
 *                #if (C) merge { #end ITEMS #if (C) } #end   -> A_IF(C, [merge{ITEMS}], [ITEMS])
 *   A_MACRO    kids[op] (the body) is NULL when the body opens or closes blocks across #if
 *              branches in a way the AST cannot represent (shapes.inc HFCreate_, makegrass.inc):
 *              the file still parses; calling such a macro must be reported as an error.
 *   A_FUNCTION op == -2: `function W, H { body }` (height_field/image resolution form):
 *              kids[0] = W, kids[1] = H, kids[2] = body (A_LIST).
 *   A_DIRECTIVE #write/#read arguments may be A_LIST [A_KW type, expr] for `uint8 X`, `sint16be Y`.
 *   A_KW       a FUNC keyword standing alone is an item (`text { internal 1 ... }`, julia's `sqr`).
 *   A_NUM      a minus sign before a number literal is folded into it (`-1` is A_NUM -1).
 *   A_VEC      commas between components are optional (`<1 2 3>`); a trailing comma is allowed.
 *   A_CALL     commas between arguments are optional too; arguments may be blocks (`Foo(sphere{})`).
 *   A_NUMLIST  (added 2026-12-14, meshes) a run of literal items at the start of a list block
 *              (vertex_vectors, normal_vectors, uv_vectors, face_indices, normal_indices,
 *              uv_indices, triangle, smooth_triangle): numbers and vectors of 2..5 numbers, each what an A_NUM or an A_VEC
 *              of A_NUMs would be. Packed: op = the number of items, str = the source text of
 *              span.file (the run is str[span.beg .. span.end)), no kids; read it with
 *              parser/numlist.h (prs_numlist_next gives each item's values and span). The
 *              items after the run (if any) are ordinary kids of the block. */

typedef struct Ast Ast;
struct Ast {
    AstKind kind;
    int op;
    Span span;          /* the whole construct */
    double num;
    const char *str;
    Ast **kids;
    uint32_t nkids;
};

const char *ast_kind_name(AstKind k);
/* Stable, indented text dump for --dump-ast and the front-end tests (one node per line:
 * kind, then op/num/str as applicable, then the span as line:col-line:col when s != NULL). */
void ast_dump(FILE *out, const Ast *n, const SrcSet *s);

#endif
