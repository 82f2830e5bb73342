/* scan.l — the SDL lexer (reentrant flex): tokens with byte spans, keywords, directives, vectors. */
%top{
#include <stdint.h>
#define YY_BUF_SIZE 65536
}

%{
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "lexer/keywords.h"
#include "parser/grammar.h"
#include "parser/numlist.h"

#define YYSTYPE PRT_YYSTYPE
#define YYLTYPE PRT_YYLTYPE

#define LS (yyextra)

/* input comes from the in-memory source text (LS->text, up to LS->len), copied a chunk at a
 * time into flex's buffer: no second copy of a big file. Token texts that outlive the token
 * (identifiers) point into LS->text, never into flex's buffer, which refills move. */
#define YY_INPUT(buf, result, max_size)                                         \
    do {                                                                        \
        size_t left_ = LS->inpos < LS->len ? (size_t)(LS->len - LS->inpos) : 0; \
        size_t n_ = left_ < (size_t)(max_size) ? left_ : (size_t)(max_size);    \
        memcpy((buf), LS->text + LS->inpos, n_);                                \
        LS->inpos += (uint32_t)n_;                                              \
        (result) = n_;                                                          \
        lex_release_behind(LS);                                                 \
    } while (0)

/* What the scanner has read of a big (mapped) file is dropped from memory as it goes: it comes
 * back from the file if a message or the evaluator (A_NUMLIST) reads it again. */
static void lex_release_behind(LexState *ls)
{
    enum { STEP = 4u << 20, KEEP = 1u << 16 };
    if (ls->inpos > ls->released + STEP + KEEP) {
        src_release(ls->src, ls->file, ls->released, ls->inpos - KEEP);
        ls->released = ls->inpos - KEEP;
    }
}

/* every rule: the token's span is [pos, pos + yyleng) */
#define YY_USER_ACTION                                  \
    yylloc->file = LS->file;                            \
    yylloc->beg = LS->pos;                              \
    LS->pos += (uint32_t)yyleng;                        \
    yylloc->end = LS->pos;

/* returns token t; `opnd` says whether it ends an operand (so a following '<' compares) */
#define TOK(t, opnd)                                    \
    do {                                                \
        LS->operand = (opnd);                           \
        LS->after_dot = 0;                              \
        LS->last_end = yylloc->end;                     \
        LS->last_tok = (t);                             \
        return (t);                                     \
    } while (0)

static void lex_push(LexState *ls, char kind, int dir, Span at);
static int lex_close(LexState *ls, char kind);
static int lex_relational(const LexState *ls);
static int lex_word(LexState *ls, const char *s, size_t n, YYSTYPE *lval);
static int lex_string(LexState *ls, const char *s, size_t n, Span at, YYSTYPE *lval);
static int lex_directive(LexState *ls, const char *s, size_t n, Span at, YYSTYPE *lval);
static void lex_skip_to(LexState *ls, uint32_t off, yyscan_t sc);
static void lex_macro(LexState *ls);
static int lex_list_kw(int kw);
%}

%option reentrant bison-bridge bison-locations nodefault noyywrap
%option prefix="prt_yy" extra-type="LexState *"
%option never-interactive nounistd noinput nounput batch 8bit full
%option noyyalloc noyyrealloc noyyfree

%x COMMENT

ID      [A-Za-z_][A-Za-z0-9_]*
DIG     [0-9]
EXP     [eE][+-]?{DIG}+
WS      [ \t\r\n\f\v]

%%
                        if (LS->body_ready) {
                            LS->body_ready = 0;
                            yylloc->file = LS->file;
                            yylloc->beg = LS->raw_beg;
                            yylloc->end = LS->raw_end;
                            yylval->node = LS->body;
                            TOK(MACRO_BODY, 0);
                        }
                        if (LS->list_ready) { /* a list block's literal items: one token */
                            uint32_t beg_, end_, n_;
                            LS->list_ready = 0;
                            n_ = prs_numlist_scan(LS->text, LS->len, LS->pos, &beg_, &end_);
                            if (n_) {
                                lex_skip_to(LS, end_, yyscanner);
                                yylloc->file = LS->file;
                                yylloc->beg = beg_;
                                yylloc->end = end_;
                                yylval->num = n_;
                                TOK(NUMLIST, 1);
                            }
                        }

{WS}+                   { /* skip */ }
"//"[^\n]*              { /* line comment */ }
"/*"                    { LS->com_start = *yylloc; LS->com_depth = 1; BEGIN(COMMENT); }
<COMMENT>{
"/*"                    { LS->com_depth++; }
"*/"                    { if (--LS->com_depth == 0) BEGIN(INITIAL); }
[^/*]+                  { }
"/"|"*"                 { }
<<EOF>>                 { LS->com_start.end = LS->com_start.beg + 2;
                          diag_error(LS->diag, LS->com_start, "unterminated comment");
                          LS->errors++; LS->eof_errors++;
                          BEGIN(INITIAL);
                          yylloc->file = LS->file; yylloc->beg = yylloc->end = LS->len;
                          return 0; }
}

{DIG}+("."{DIG}*)?{EXP}?  |
"."{DIG}+{EXP}?         { yylval->num = prs_number(yytext, (size_t)yyleng); TOK(NUMBER, 1); }

\"([^"\\]|\\(.|\n))*\"  { if (lex_string(LS, yytext + 1, (size_t)yyleng - 2, *yylloc, yylval)) {}
                          TOK(STRING, 1); }
\"([^"\\]|\\(.|\n))*\\? { Span at = *yylloc; at.end = at.beg + 1;
                          diag_error(LS->diag, at, "unterminated string");
                          LS->errors++; LS->eof_errors++;
                          lex_string(LS, yytext + 1, (size_t)yyleng - 1, *yylloc, yylval);
                          TOK(STRING, 1); }

{ID}                    { int t = lex_word(LS, LS->text + yylloc->beg, (size_t)yyleng, yylval);
                          if (t == KW_ITEM) LS->last_kw = yylval->kw;
                          TOK(t, t == IDENT || t == MEMBER || t == KW_CONST); }

"#"{WS}*{ID}            { int t = lex_directive(LS, yytext, (size_t)yyleng, *yylloc, yylval);
                          if (t < 0) { LS->operand = 0; LS->after_dot = 0; }
                          else TOK(t, 0); }
"#"                     { /* POV-Ray ignores a '#' that starts no directive */ }

"<="                    { TOK(LE, 0); }
">="                    { TOK(GE, 0); }
"=="                    { TOK(EQ, 0); }
"!="                    { TOK(NE, 0); }
"<"                     { if (LS->operand && lex_relational(LS)) TOK('<', 0);
                          lex_push(LS, '<', 0, *yylloc);
                          TOK(VEC_OPEN, 0); }
">"                     { if (LS->nopen && LS->open[LS->nopen - 1].kind == '<') {
                              LS->nopen--;
                              TOK(VEC_CLOSE, 1);
                          }
                          TOK('>', 0); }
"("                     { lex_push(LS, LS->last_tok == KW_FUNCTION ? 'p'
                                     : LS->last_tok == IDENT || LS->last_tok == KW_FUNC ? 'c' : '(',
                                   0, *yylloc);
                          TOK('(', 0); }
"["                     { lex_push(LS, '[', 0, *yylloc); TOK('[', 0); }
"{"                     { lex_push(LS, LS->fn_wait ? 'f' : '{', 0, *yylloc);
                          LS->fn_wait = 0;
                          if (LS->last_tok == KW_ITEM && lex_list_kw(LS->last_kw)) LS->list_ready = 1;
                          TOK('{', 0); }
")"                     { lex_close(LS, '(');
                          if (LS->raw_pending && LS->nopen == LS->raw_nopen) {
                              LS->raw_pending = 0;
                              LS->body_ready = 1;
                              lex_skip_to(LS, LS->raw_end, yyscanner);
                          }
                          TOK(')', 1); }
"]"                     { lex_close(LS, '['); TOK(']', 1); }
"}"                     { lex_close(LS, '{'); LS->fn_wait = 0; TOK('}', 0); }
"."                     { LS->operand = 0; LS->last_end = yylloc->end; LS->last_tok = '.';
                          LS->after_dot = 1;
                          return '.'; }
[-+*/?:!&|=,;]          { TOK(yytext[0], 0); }

[\x80-\xff]+            { diag_error(LS->diag, *yylloc, "unexpected non-ASCII text");
                          LS->errors++; }
.                       { if (yytext[0] >= 32 && yytext[0] < 127)
                              diag_error(LS->diag, *yylloc, "unexpected character '%c'", yytext[0]);
                          else
                              diag_error(LS->diag, *yylloc, "unexpected character 0x%02x",
                                         (unsigned char)yytext[0]);
                          LS->errors++; }

<<EOF>>                 { yylloc->file = LS->file; yylloc->beg = yylloc->end = LS->len; return 0; }

%%

void *prt_yyalloc(size_t n, yyscan_t sc) { (void)sc; return malloc(n); }
void *prt_yyrealloc(void *p, size_t n, yyscan_t sc) { (void)sc; return realloc(p, n); }
void prt_yyfree(void *p, yyscan_t sc) { (void)sc; free(p); }

int lex_start(LexState *ls, uint32_t from, void **scanner)
{
    yyscan_t sc;
    if (prt_yylex_init_extra(ls, &sc)) return -1;
    if (from == 0 && ls->len >= 3 && memcmp(ls->text, "\xEF\xBB\xBF", 3) == 0)
        from = 3; /* a UTF-8 byte order mark */
    ls->buf = NULL;
    ls->base = from;
    ls->inpos = from;
    ls->released = from;
    ls->pos = from;
    ls->last_end = from;
    ls->cur = prt_yy_create_buffer(NULL, YY_BUF_SIZE, sc);
    prt_yy_switch_to_buffer(ls->cur, sc);
    *scanner = sc;
    return 0;
}

void lex_finish(LexState *ls, void *scanner)
{
    prt_yy_delete_buffer(ls->cur, scanner);
    prt_yylex_destroy(scanner);
    free(ls->buf);
    free(ls->open);
    ls->buf = NULL;
    ls->open = NULL;
}

/* continues scanning at byte offset off (>= the current position) */
static void lex_skip_to(LexState *ls, uint32_t off, yyscan_t sc)
{
    ls->inpos = off;
    prt_yy_flush_buffer(ls->cur, sc);
    ls->pos = off;
}

/* the blocks whose leading items are literal lists: mesh2's lists, and the corners of the
 * (possibly millions of) triangles of a mesh */
static int lex_list_kw(int kw)
{
    return kw == K_vertex_vectors || kw == K_normal_vectors || kw == K_uv_vectors ||
           kw == K_face_indices || kw == K_normal_indices || kw == K_uv_indices ||
           kw == K_triangle || kw == K_smooth_triangle;
}

/* ---- macros whose body does not nest with the directives ----
 * POV-Ray expands directives token by token, so a macro may open a block in one #if branch
 * and close it in another. Such a body is parsed on its own (the grammar knows a few of
 * these idioms); when that fails the macro gets a NULL body, and only calling it is an error. */

static uint32_t skip_space(const char *t, uint32_t len, uint32_t i)
{
    for (;;) {
        while (i < len && (t[i] == ' ' || t[i] == '\t' || t[i] == '\r' || t[i] == '\n' ||
                           t[i] == '\f' || t[i] == '\v'))
            i++;
        if (i + 1 < len && t[i] == '/' && t[i + 1] == '/') {
            while (i < len && t[i] != '\n') i++;
        } else if (i + 1 < len && t[i] == '/' && t[i + 1] == '*') {
            int depth = 1;
            for (i += 2; i < len && depth; ) {
                if (i + 1 < len && t[i] == '/' && t[i + 1] == '*') { depth++; i += 2; }
                else if (i + 1 < len && t[i] == '*' && t[i + 1] == '/') { depth--; i += 2; }
                else i++;
            }
        } else {
            return i;
        }
    }
}

static uint32_t skip_string(const char *t, uint32_t len, uint32_t i)
{
    for (i++; i < len && t[i] != '"'; i++)
        if (t[i] == '\\') i++;
    return i < len ? i + 1 : len;
}

static int is_word(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

/* From just after "#macro": finds the body [*beg, *end) (end = its matching #end). Returns 1
 * when an #else/#elseif/#case/#range/#end of a directive inside the body falls at a different
 * bracket depth than that directive started at; 0 when the body nests (or is malformed in
 * some other way: then the parser reports it as usual). */
static int macro_unbalanced(const char *t, uint32_t len, uint32_t i, uint32_t *beg, uint32_t *end)
{
    int pd = 0, seen = 0;
    while (i < len) {
        i = skip_space(t, len, i);
        if (i >= len) return 0;
        char c = t[i];
        if (c == '(') { pd++; seen = 1; i++; }
        else if (c == ')') { pd--; i++; if (seen && pd <= 0) break; }
        else if (c == '"') i = skip_string(t, len, i);
        else if (c == '#' || c == '{' || c == '}') return 0;
        else i++;
    }
    if (!seen || pd != 0) return 0;
    *beg = i;
    enum { MAXN = 256 };
    int stack[MAXN], n = 1, depth = 0, bad = 0;
    stack[0] = 0;
    while (i < len) {
        i = skip_space(t, len, i);
        if (i >= len) return 0;
        char c = t[i];
        if (c == '"') { i = skip_string(t, len, i); continue; }
        if (c == '(' || c == '[' || c == '{') { depth++; i++; continue; }
        if (c == ')' || c == ']' || c == '}') { depth--; i++; continue; }
        if (c != '#') { i++; continue; }
        uint32_t at = i;
        for (i++; i < len && (t[i] == ' ' || t[i] == '\t' || t[i] == '\r' || t[i] == '\n'); i++) {}
        uint32_t w = i;
        while (i < len && is_word(t[i])) i++;
        int d = dir_lookup(t + w, i - w);
        switch (d) {
        case D_if: case D_ifdef: case D_ifndef: case D_while: case D_for: case D_switch:
        case D_macro:
            if (n == MAXN) return 0;
            stack[n++] = depth;
            break;
        case D_else: case D_elseif: case D_case: case D_range:
            if (n > 1 && depth != stack[n - 1]) bad = 1;
            break;
        case D_end:
            if (n > 1 && depth != stack[n - 1]) bad = 1;
            if (--n == 0) { *end = at; return bad; }
            break;
        default: break;
        }
    }
    return 0;
}

static void lex_macro(LexState *ls)
{
    uint32_t beg, end;
    if (!macro_unbalanced(ls->text, ls->len, ls->pos, &beg, &end)) return;
    /* a silent trial parse of the body on its own */
    LexState sub;
    memset(&sub, 0, sizeof sub);
    sub.arena = ls->arena;
    sub.src = ls->src;
    sub.file = ls->file;
    sub.text = ls->text;
    sub.len = end;
    char *mbuf = NULL;
    size_t mlen = 0;
    FILE *mem = open_memstream(&mbuf, &mlen);
    Diag *quiet = mem ? diag_new(ls->src, mem) : NULL;
    sub.diag = quiet;
    Ast *body = NULL;
    void *sc;
    if (quiet && lex_start(&sub, beg, &sc) == 0) {
        PrsCtx p = { .lx = &sub, .a = ls->arena, .d = quiet, .s = ls->src };
        int rc = prt_yyparse(sc, &p);
        if (rc == 0 && p.errors == 0 && sub.errors == 0 && p.result) body = p.result;
        lex_finish(&sub, sc);
    }
    if (quiet) diag_free(quiet);
    if (mem) fclose(mem);
    free(mbuf);
    if (body) { body->span.beg = beg; body->span.end = end; }
    ls->body = body;
    ls->raw_pending = 1;
    ls->raw_nopen = ls->nopen;
    ls->raw_beg = beg;
    ls->raw_end = end;
}

static void lex_push(LexState *ls, char kind, int dir, Span at)
{
    if (ls->nopen == ls->capopen) {
        ls->capopen = ls->capopen ? ls->capopen * 2 : 32;
        ls->open = realloc(ls->open, (size_t)ls->capopen * sizeof *ls->open);
        if (!ls->open) abort();
    }
    ls->open[ls->nopen].kind = kind;
    ls->open[ls->nopen].dir = dir;
    ls->open[ls->nopen].at = at;
    ls->nopen++;
}

/* Opener kinds: '(' expression parenthesis, 'c' call arguments, 'p' function parameters,
 * '{' brace, 'f' function body brace, '[' bracket, '<' vector, '#' block directive. */
static int same_kind(char open, char close)
{
    switch (close) {
    case '(': return open == '(' || open == 'c' || open == 'p';
    case '{': return open == '{' || open == 'f';
    default: return open == close;
    }
}

/* A closer pops the vectors left open inside its bracket, then the bracket if it matches.
 * Returns the kind popped or 0. */
static int lex_close(LexState *ls, char kind)
{
    int i = ls->nopen;
    while (i > 0 && ls->open[i - 1].kind == '<') i--;
    ls->broke_vec = i < ls->nopen; /* for the parser's message: this closer cut a vector short */
    if (ls->broke_vec) ls->broken_vec = ls->open[ls->nopen - 1].at;
    if (i > 0 && same_kind(ls->open[i - 1].kind, kind)) {
        ls->nopen = i - 1;
        return ls->open[i - 1].kind;
    }
    return 0;
}

/* POV-Ray accepts comparisons only inside expression parentheses, and anywhere in a function
 * body (where there are no vectors). Elsewhere a '<' after an operand opens a vector. */
static int lex_relational(const LexState *ls)
{
    if (ls->nopen == 0) return 0;
    char top = ls->open[ls->nopen - 1].kind;
    if (top == '(' || top == 'f') return 1;
    for (int i = ls->nopen - 1; i >= 0; i--) {
        char k = ls->open[i].kind;
        if (k == 'f') return 1;
        if (k != 'c' && k != '(') return 0;
    }
    return 0;
}

static int lex_word(LexState *ls, const char *s, size_t n, YYSTYPE *lval)
{
    lval->str.s = s;
    lval->str.n = (uint32_t)n;
    if (ls->after_dot) return MEMBER;
    int k = kw_lookup(s, n);
    if (k < 0) return IDENT;
    lval->kw = k;
    switch (k) {
    case K_function: ls->fn_wait = 1; return KW_FUNCTION; /* its next '{' opens a body */
    case K_array: return KW_ARRAY;
    case K_red: case K_green: case K_blue: case K_filter: case K_transmit: case K_gray:
        return KW_COMP;
    case K_texture: return KW_TEXTURE;
    default: break;
    }
    switch (kw_class((KwId)k)) {
    case KC_FUNC: return KW_FUNC;
    case KC_CONST: return KW_CONST;
    case KC_PREFIX: return KW_PREFIX;
    default: return KW_ITEM;
    }
}

static void put_utf8(char *o, size_t *k, unsigned c)
{
    if (c < 0x80) o[(*k)++] = (char)c;
    else if (c < 0x800) {
        o[(*k)++] = (char)(0xC0 | (c >> 6));
        o[(*k)++] = (char)(0x80 | (c & 0x3F));
    } else {
        o[(*k)++] = (char)(0xE0 | (c >> 12));
        o[(*k)++] = (char)(0x80 | ((c >> 6) & 0x3F));
        o[(*k)++] = (char)(0x80 | (c & 0x3F));
    }
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* Processes the escapes of the string body s[0..n) into the arena. Returns the error count. */
static int lex_string(LexState *ls, const char *s, size_t n, Span at, YYSTYPE *lval)
{
    char *o = arena_alloc(ls->arena, n + 1);
    size_t k = 0;
    int errs = 0;
    for (size_t i = 0; i < n; i++) {
        if (s[i] != '\\') { o[k++] = s[i]; continue; }
        Span e = { at.file, at.beg + 1 + (uint32_t)i, at.beg + 1 + (uint32_t)i + 2 };
        if (i + 1 >= n) break; /* unterminated: a trailing backslash */
        char c = s[++i];
        switch (c) {
        case '\\': o[k++] = '\\'; break;
        case '"': o[k++] = '"'; break;
        case '\'': o[k++] = '\''; break;
        case 'a': o[k++] = '\a'; break;
        case 'b': o[k++] = '\b'; break;
        case 'f': o[k++] = '\f'; break;
        case 'n': o[k++] = '\n'; break;
        case 'r': o[k++] = '\r'; break;
        case 't': o[k++] = '\t'; break;
        case 'v': o[k++] = '\v'; break;
        case 'u': {
            unsigned v = 0;
            int ok = i + 4 < n;
            for (int j = 1; ok && j <= 4; j++) {
                int h = hexval(s[i + j]);
                if (h < 0) ok = 0; else v = v * 16 + (unsigned)h;
            }
            if (!ok) {
                e.end = e.beg + 2;
                diag_error(ls->diag, e, "'\\u' must be followed by 4 hexadecimal digits");
                ls->errors++;
                errs++;
                break;
            }
            /* a \uXXXX escape takes at most 3 UTF-8 bytes: fewer than its 6 source bytes */
            put_utf8(o, &k, v);
            i += 4;
            break;
        }
        default:
            if ((unsigned char)c < 32 || (unsigned char)c >= 127)
                diag_error(ls->diag, e, "invalid escape sequence in string");
            else
                diag_error(ls->diag, e, "invalid escape sequence '\\%c' in string", c);
            ls->errors++;
            errs++;
            o[k++] = c;
            break;
        }
    }
    o[k] = '\0';
    lval->str.s = o;
    lval->str.n = (uint32_t)k;
    return errs;
}

static int lex_directive(LexState *ls, const char *s, size_t n, Span at, YYSTYPE *lval)
{
    size_t i = 1;
    while (i < n && !((s[i] >= 'a' && s[i] <= 'z') || (s[i] >= 'A' && s[i] <= 'Z') || s[i] == '_'))
        i++;
    int d = dir_lookup(s + i, n - i);
    if (d < 0) {
        const char *sug = dir_suggest(s + i, n - i);
        if (sug)
            diag_error(ls->diag, at, "unknown directive '#%.*s', did you mean '#%s'?",
                       (int)(n - i), s + i, sug);
        else
            diag_error(ls->diag, at, "unknown directive '#%.*s'", (int)(n - i), s + i);
        ls->errors++;
        return -1;
    }
    lval->kw = d;
    switch ((DirId)d) {
    case D_declare: return TD_DECLARE;
    case D_local: return TD_LOCAL;
    case D_undef: return TD_UNDEF;
    case D_if: lex_push(ls, '#', d, at); return TD_IF;
    case D_ifdef: lex_push(ls, '#', d, at); return TD_IFDEF;
    case D_ifndef: lex_push(ls, '#', d, at); return TD_IFNDEF;
    case D_else: return TD_ELSE;
    case D_elseif: return TD_ELSEIF;
    case D_end: {
        int j = ls->nopen;
        while (j > 0 && ls->open[j - 1].kind == '<') j--;
        if (j > 0 && ls->open[j - 1].kind == '#') ls->nopen = j - 1;
        return TD_END;
    }
    case D_while: lex_push(ls, '#', d, at); return TD_WHILE;
    case D_for: lex_push(ls, '#', d, at); return TD_FOR;
    case D_switch: lex_push(ls, '#', d, at); return TD_SWITCH;
    case D_case: return TD_CASE;
    case D_range: return TD_RANGE;
    case D_break: return TD_BREAK;
    case D_macro:
        lex_push(ls, '#', d, at);
        lex_macro(ls);
        return TD_MACRO;
    case D_include: return TD_INCLUDE;
    case D_version: return TD_VERSION;
    case D_debug: case D_warning: case D_error: return TD_MESSAGE;
    case D_default: return TD_DEFAULT;
    case D_fopen: return TD_FOPEN;
    case D_fclose: return TD_FCLOSE;
    case D_read: return TD_READ;
    case D_write: return TD_WRITE;
    case D_render: return TD_RENDER;
    case D_statistics: return TD_STATISTICS;
    default: return -1;
    }
}
