/* parse.c — front-end entry points: run the scanner and parser over one file; token dump. */
#include <stdlib.h>
#include <string.h>
#include "parser/parse.h"
#include "parser/grammar.h"

static int lex_begin(LexState *ls, void **sc, Arena *a, const SrcSet *s, Diag *d, uint32_t file)
{
    const SrcFile *f = src_get(s, file);
    memset(ls, 0, sizeof *ls);
    if (!f) return -1;
    ls->arena = a;
    ls->src = s;
    ls->diag = d;
    ls->file = file;
    ls->text = f->text;
    ls->len = (uint32_t)f->len;
    return lex_start(ls, 0, sc);
}

PrsStatus prs_parse(Arena *a, const SrcSet *s, Diag *d, uint32_t file, Ast **out)
{
    LexState ls;
    void *sc;
    *out = NULL;
    if (lex_begin(&ls, &sc, a, s, d, file)) {
        Span none = { SRC_NONE, 0, 0 };
        diag_error(d, none, "cannot start the lexer");
        return PRS_ERROR;
    }
    PrsCtx p = { .lx = &ls, .a = a, .d = d, .s = s };
    int rc = prt_yyparse(sc, &p);
    if (p.result) {
        p.result->span.file = file;
        p.result->span.beg = 0;
        p.result->span.end = ls.len;
    }
    *out = p.result;
    int errors = p.errors + ls.errors;
    int incomplete = p.errors <= 1 && (p.errors == 0 || p.eof_error) &&
                     ls.errors == ls.eof_errors && (p.eof_error || ls.eof_errors);
    lex_finish(&ls, sc);
    if (rc != 0 && errors == 0) { /* parser stack exhaustion */
        Span none = { file, 0, 0 };
        diag_error(d, none, "the input is nested too deeply");
        return PRS_ERROR;
    }
    if (errors == 0) return PRS_OK;
    return incomplete ? PRS_INCOMPLETE : PRS_ERROR;
}

static const char *tok_kind(int t)
{
    switch (t) {
    case NUMBER: return "NUMBER";
    case NUMLIST: return "NUMLIST";
    case STRING: return "STRING";
    case IDENT: return "IDENT";
    case MEMBER: return "MEMBER";
    case KW_ITEM: case KW_COMP: case KW_TEXTURE: case KW_FUNCTION: case KW_ARRAY: return "ITEM";
    case KW_FUNC: return "FUNC";
    case KW_CONST: return "CONST";
    case KW_PREFIX: return "PREFIX";
    case VEC_OPEN: return "VEC_OPEN";
    case VEC_CLOSE: return "VEC_CLOSE";
    case MACRO_BODY: return "MACRO_BODY";
    case LE: case GE: case EQ: case NE: return "OP";
    default: return t >= TD_DECLARE && t <= TD_STATISTICS ? "DIRECTIVE" : NULL;
    }
}

int lex_dump_tokens(const SrcSet *s, Diag *d, uint32_t file, FILE *out)
{
    LexState ls;
    void *sc;
    Arena *a = arena_new();
    if (lex_begin(&ls, &sc, a, s, d, file)) { arena_free(a); return 1; }
    PRT_YYSTYPE v;
    Span at;
    int t;
    while ((t = prt_yylex(&v, &at, sc)) != 0) {
        int line, col;
        src_linecol(s, file, at.beg, &line, &col);
        const char *k = tok_kind(t);
        if (t == MACRO_BODY)
            fprintf(out, "%d:%d %s (%u bytes)\n", line, col, k, (unsigned)(at.end - at.beg));
        else if (t == NUMLIST)
            fprintf(out, "%d:%d %s (%u items, %u bytes)\n", line, col, k, (unsigned)v.num,
                    (unsigned)(at.end - at.beg));
        else if (k)
            fprintf(out, "%d:%d %s %.*s\n", line, col, k, (int)(at.end - at.beg), ls.text + at.beg);
        else
            fprintf(out, "%d:%d '%c'\n", line, col, t);
    }
    int errors = ls.errors;
    lex_finish(&ls, sc);
    arena_free(a);
    return errors;
}
