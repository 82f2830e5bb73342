/* ast.c — AST kind names and the stable text dump used by --dump-ast and the front-end tests. */
#include <stdio.h>
#include <string.h>
#include "parser/ast.h"
#include "parser/numlist.h"

static const char *const kind_names[A__COUNT] = {
    [A_NUM] = "NUM", [A_STR] = "STR", [A_IDENT] = "IDENT", [A_CONST] = "CONST", [A_VEC] = "VEC",
    [A_UNARY] = "UNARY", [A_BINARY] = "BINARY", [A_COND] = "COND", [A_CALL] = "CALL",
    [A_INDEX] = "INDEX", [A_DOT] = "DOT", [A_PREFIX] = "PREFIX", [A_ARRAY] = "ARRAY",
    [A_INIT] = "INIT", [A_FUNCTION] = "FUNCTION", [A_KW] = "KW", [A_BLOCK] = "BLOCK",
    [A_BRACKET] = "BRACKET", [A_LIST] = "LIST", [A_SEMI] = "SEMI", [A_DECLARE] = "DECLARE",
    [A_UNDEF] = "UNDEF", [A_IF] = "IF", [A_IFDEF] = "IFDEF", [A_WHILE] = "WHILE", [A_FOR] = "FOR",
    [A_SWITCH] = "SWITCH", [A_CASE] = "CASE", [A_BREAK] = "BREAK", [A_MACRO] = "MACRO",
    [A_INCLUDE] = "INCLUDE", [A_VERSION] = "VERSION", [A_MESSAGE] = "MESSAGE",
    [A_DEFAULT] = "DEFAULT", [A_DIRECTIVE] = "DIRECTIVE", [A_NUMLIST] = "NUMLIST",
};

const char *ast_kind_name(AstKind k)
{
    return (unsigned)k < A__COUNT && kind_names[k] ? kind_names[k] : "?";
}

static void put_op(FILE *out, int op)
{
    switch (op) {
    case AST_LE: fputs(" <=", out); break;
    case AST_GE: fputs(" >=", out); break;
    case AST_EQ: fputs(" ==", out); break;
    case AST_NE: fputs(" !=", out); break;
    default: fprintf(out, " %c", (char)op); break;
    }
}

/* shortest %g form that reads back exactly */
static void put_num(FILE *out, double v)
{
    char b[40];
    if (v == (double)(long long)v && v > -1e15 && v < 1e15) {
        fprintf(out, "%lld", (long long)v);
        return;
    }
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(b, sizeof b, "%.*g", prec, v);
        double w;
        if (sscanf(b, "%lf", &w) == 1 && w == v) break;
    }
    fputs(b, out);
}

static void put_str(FILE *out, const char *s, size_t n)
{
    fputc('"', out);
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        switch (c) {
        case '"': fputs("\\\"", out); break;
        case '\\': fputs("\\\\", out); break;
        case '\n': fputs("\\n", out); break;
        case '\t': fputs("\\t", out); break;
        case '\r': fputs("\\r", out); break;
        default:
            if (c < 32 || c == 127) fprintf(out, "\\x%02x", c);
            else fputc(c, out);
        }
    }
    fputc('"', out);
}

static void put_span(FILE *out, const SrcSet *s, Span sp)
{
    if (!s || sp.file == SRC_NONE) return;
    int l1, c1, l2, c2;
    src_linecol(s, sp.file, sp.beg, &l1, &c1);
    src_linecol(s, sp.file, sp.end > sp.beg ? sp.end - 1 : sp.beg, &l2, &c2);
    fprintf(out, " %d:%d-%d:%d", l1, c1, l2, c2);
}

static void indent(FILE *out, int depth)
{
    for (int i = 0; i < depth; i++) fputs("  ", out);
}

/* A_NUMLIST: its items as the NUM and VEC nodes they stand for, one level deeper */
static void dump_numlist(FILE *out, const Ast *n, const SrcSet *s, int depth)
{
    PrsNumCursor c = { n->str, n->span.beg, n->span.end };
    PrsNumItem it;
    while (n->str && prs_numlist_next(&c, &it)) {
        Span sp = { n->span.file, it.beg, it.end };
        indent(out, depth);
        if (it.n == 0) {
            fputs("NUM ", out);
            put_num(out, it.v[0]);
            put_span(out, s, sp);
            fputc('\n', out);
            continue;
        }
        fputs("VEC", out);
        put_span(out, s, sp);
        fputc('\n', out);
        for (int k = 0; k < it.n; k++) {
            Span cs = { n->span.file, it.cbeg[k], it.cend[k] };
            indent(out, depth + 1);
            fputs("NUM ", out);
            put_num(out, it.v[k]);
            put_span(out, s, cs);
            fputc('\n', out);
        }
    }
}

static void dump(FILE *out, const Ast *n, const SrcSet *s, int depth)
{
    for (int i = 0; i < depth; i++) fputs("  ", out);
    if (!n) { fputs("-\n", out); return; }
    fputs(ast_kind_name(n->kind), out);
    switch (n->kind) {
    case A_NUM: fputc(' ', out); put_num(out, n->num); break;
    case A_STR: fputc(' ', out); put_str(out, n->str ? n->str : "", (size_t)n->num); break;
    case A_IDENT: case A_DOT: case A_UNDEF: case A_FOR:
        fprintf(out, " %s", n->str ? n->str : "?");
        break;
    case A_CONST: case A_PREFIX: case A_KW: case A_BLOCK:
        fprintf(out, " %s", kw_name((KwId)n->op));
        break;
    case A_CALL:
        fprintf(out, " %s", n->str ? n->str : kw_name((KwId)n->op));
        break;
    case A_UNARY: case A_BINARY: put_op(out, n->op); break;
    case A_ARRAY: fprintf(out, " dims=%d", n->op); break;
    case A_FUNCTION: fprintf(out, " params=%d", n->op); break;
    case A_DECLARE: if (n->op) fputs(" local", out); break;
    case A_IFDEF: fputs(n->op ? " ifndef" : " ifdef", out); break;
    case A_CASE: fputs(n->op == 0 ? " case" : n->op == 1 ? " range" : " else", out); break;
    case A_MACRO: fprintf(out, " %s params=%d", n->str ? n->str : "?", n->op); break;
    case A_MESSAGE: case A_DIRECTIVE: fprintf(out, " %s", dir_name((DirId)n->op)); break;
    case A_NUMLIST: fprintf(out, " items=%d", n->op); break;
    default: break;
    }
    put_span(out, s, n->span);
    fputc('\n', out);
    if (n->kind == A_NUMLIST) dump_numlist(out, n, s, depth + 1);
    for (uint32_t i = 0; i < n->nkids; i++) dump(out, n->kids[i], s, depth + 1);
}

void ast_dump(FILE *out, const Ast *n, const SrcSet *s)
{
    dump(out, n, s, 0);
}
