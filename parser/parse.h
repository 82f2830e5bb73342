/* parse.h — front-end entry points: parse one source file (or fragment) into an AST. */
#ifndef PRT_PARSE_H
#define PRT_PARSE_H

#include <stdio.h>
#include "parser/ast.h"
#include "parser/arena.h"
#include "lexer/diag.h"

typedef enum PrsStatus {
    PRS_OK = 0,
    PRS_ERROR,        /* syntax errors were reported through Diag */
    PRS_INCOMPLETE    /* input ended inside a block, bracket or #... #end (REPL: read more) */
} PrsStatus;

/* Parses the whole of source file `file` into an A_LIST of items allocated in `a`. Reports
 * every syntax error it can recover from through `d` (so more than one per run). On error
 * *out may still hold a partial tree; callers must not evaluate it. */
PrsStatus prs_parse(Arena *a, const SrcSet *s, Diag *d, uint32_t file, Ast **out);

/* --dump-tokens: one token per line: line:col kind text. Returns the number of lex errors. */
int lex_dump_tokens(const SrcSet *s, Diag *d, uint32_t file, FILE *out);

#endif
