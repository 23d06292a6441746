/*
 * text.c - terminal-safe text (ta_text.h).
 */
#include <string.h>

#include "ta_text.h"

/* Length of the valid UTF-8 sequence at s (1-4), 0 if s[0] starts none.
 * Overlong forms, surrogates and values above U+10FFFF are invalid. */
static size_t utf8_len(const unsigned char *s)
{
    unsigned c = s[0];
    if (c < 0x80)
        return 1;
    size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (n == 0)
        return 0;
    for (size_t i = 1; i < n; i++)
        if ((s[i] & 0xC0) != 0x80)
            return 0;
    if (c == 0xE0 && s[1] < 0xA0)
        return 0; /* overlong */
    if (c == 0xED && s[1] >= 0xA0)
        return 0; /* surrogate */
    if (c == 0xF0 && s[1] < 0x90)
        return 0; /* overlong */
    if (c == 0xF4 && s[1] >= 0x90)
        return 0; /* above U+10FFFF */
    return n;
}

/* The next character of s as shown: into out (at most 8 bytes + NUL); returns
 * the bytes of s it consumed (0 at the end). */
static size_t next_shown(const char *s, char out[16])
{
    const unsigned char *u = (const unsigned char *)s;
    if (!*u) {
        out[0] = '\0';
        return 0;
    }
    static const char hex[] = "0123456789abcdef";
    unsigned c = u[0];
    if (c < 0x20 || c == 0x7F) {
        const char *esc = c == 0x1B ? "\\e" : c == '\n' ? "\\n" : c == '\r' ? "\\r" : c == '\t' ? "\\t" : NULL;
        if (esc)
            strcpy(out, esc);
        else {
            out[0] = '\\', out[1] = 'x', out[2] = hex[c >> 4], out[3] = hex[c & 15], out[4] = '\0';
        }
        return 1;
    }
    size_t n = utf8_len(u);
    if (n == 0) {
        out[0] = '\\', out[1] = 'x', out[2] = hex[c >> 4], out[3] = hex[c & 15], out[4] = '\0';
        return 1;
    }
    if (n == 2 && c == 0xC2 && u[1] < 0xA0) { /* C1 control, U+0080-U+009F */
        unsigned v = u[1];
        out[0] = '\\', out[1] = 'u', out[2] = '0', out[3] = '0', out[4] = hex[v >> 4], out[5] = hex[v & 15];
        out[6] = '\0';
        return 2;
    }
    memcpy(out, s, n);
    out[n] = '\0';
    return n;
}

size_t ta_text_write(FILE *out, const char *s)
{
    char shown[16];
    size_t cols = 0, n;
    while (s && (n = next_shown(s, shown)) > 0) {
        fputs(shown, out);
        s += n;
        cols++;
    }
    return cols;
}

void ta_text_field(FILE *out, const char *s, size_t width, int pad)
{
    char shown[16];
    size_t cols = 0, n;
    while (s && cols < width && (n = next_shown(s, shown)) > 0) {
        size_t w = shown[0] == '\\' ? strlen(shown) : 1; /* an escape takes its width */
        if (cols + w > width)
            break;
        fputs(shown, out);
        s += n;
        cols += w;
    }
    for (; pad && cols < width; cols++)
        fputc(' ', out);
}
