/* keywords.h — keyword ids and classes generated from the single table keywords.def. */
#ifndef PRT_KEYWORDS_H
#define PRT_KEYWORDS_H

#include <stddef.h>

/* keywords.def holds one line per POV-Ray 3.7 reserved word:
 *     KW(word, CLASS)
 * and one line per directive word (after '#'):
 *     DIR(word)
 * CLASS is one of:
 *   ITEM   an ordinary keyword: a bare item in a block, or a block head when '{' follows
 *          (sphere, pigment, phong, translate, hollow, spotlight, filter, ...)
 *   FUNC   a built-in function called as word(args): sin, vlength, concat, str, ...
 *   CONST  a keyword that is a value by itself: pi, x, y, z, t, u, v, true, false, yes, no,
 *          on, off, clock, image_width, image_height, clock_delta, ...
 *   PREFIX a colour prefix that takes an expression: rgb, rgbf, rgbt, rgbft, srgb, srgbf,
 *          srgbt, srgbft, color, colour (color/colour may also stand alone as an item)
 * The ids are K_<word> (K_sphere, K_rgb, ...) and D_<word> for directives (D_declare, ...). */

typedef enum KwClass { KC_ITEM, KC_FUNC, KC_CONST, KC_PREFIX } KwClass;

typedef enum KwId {
#define KW(w, c) K_##w,
#define DIR(w)
#include "lexer/keywords.def"
#undef KW
#undef DIR
    K__COUNT
} KwId;

typedef enum DirId {
#define KW(w, c)
#define DIR(w) D_##w,
#include "lexer/keywords.def"
#undef KW
#undef DIR
    D__COUNT
} DirId;

const char *kw_name(KwId k);
KwClass kw_class(KwId k);
int kw_lookup(const char *s, size_t n);   /* KwId or -1 */
const char *dir_name(DirId d);
int dir_lookup(const char *s, size_t n);  /* DirId or -1 */
/* "did you mean": the closest keyword to a misspelt word (edit distance <= 2), or NULL */
const char *kw_suggest(const char *s, size_t n);
/* the same for a misspelt directive word (without the '#'), or NULL */
const char *dir_suggest(const char *s, size_t n);

#endif
