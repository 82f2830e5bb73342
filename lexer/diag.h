/* diag.h — the one error printer: file:line:col, message, the source line and a caret, the trail. */
#ifndef PRT_DIAG_H
#define PRT_DIAG_H

#include <stdio.h>
#include <stdarg.h>
#include "lexer/source.h"

/* Message format (tested with exact text everywhere, do not change casually):
 *
 *   scene.pov:3:10: error: expected a vector
 *     sphere { <0,0,0>, }
 *                       ^
 *   scene.pov:7:1: note: in macro 'Foo' called from here
 *     Foo(1)
 *     ^~~~~~
 *
 * The source line is printed with a two-space indent, tabs kept; the caret line repeats the
 * tabs of the source line so it aligns, '^' under the first byte of the span, '~' under the rest
 * of the span on that line. A span with file == SRC_NONE prints "prt: error: message" alone.
 * After an error or warning the current trail (innermost first) is printed as notes. */

typedef struct Diag Diag;

Diag *diag_new(const SrcSet *s, FILE *out);
void diag_free(Diag *d);

void diag_error(Diag *d, Span at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void diag_warning(Diag *d, Span at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void diag_note(Diag *d, Span at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void diag_verror(Diag *d, Span at, const char *fmt, va_list ap);

/* The include/macro trail: pushed when entering an include file or a macro call. The text is
 * the note printed, e.g. "in macro 'Foo' called from here", "included from here". */
void diag_push_trail(Diag *d, Span at, const char *text);
void diag_pop_trail(Diag *d);
int diag_trail_depth(const Diag *d);
void diag_truncate_trail(Diag *d, int depth); /* after a longjmp out of nested frames */

int diag_errors(const Diag *d);
int diag_warnings(const Diag *d);
void diag_reset_counts(Diag *d);
/* Messages can be silenced (e.g. --quiet suppresses warnings, never errors). */
void diag_set_quiet_warnings(Diag *d, int quiet);

#endif
