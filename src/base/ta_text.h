/*
 * ta_text.h - text from input files, made safe for a terminal.
 *
 * Names, ids and messages can carry anything a YAML string can: escape
 * sequences that set a terminal's title or clear its screen, newlines that
 * break a table, bytes that are not UTF-8.  Plain text output (the text
 * report, error messages on stderr) writes them through here:
 *   - control characters (C0, DEL, and the C1 range U+0080-U+009F) are shown
 *     escaped: \e for ESC, \n, \r, \t, else \xHH (\u0085 for C1);
 *   - a byte that does not start a valid UTF-8 sequence is shown as \xHH;
 *   - fields are cut at character boundaries, never inside a character.
 * The HTML, Markdown and JSON writers have their own escaping.
 *
 * Internal to the library (src/): not installed, not part of the API of
 * include/trackaudit.h.
 */
#ifndef TA_TEXT_H
#define TA_TEXT_H

#include <stddef.h>
#include <stdio.h>

/* Write s escaped; returns the number of columns written (one per character). */
size_t ta_text_write(FILE *out, const char *s);

/* Write s escaped, cut to at most width characters (whole characters and
 * whole escapes only), then padded with spaces to width when pad is non-zero. */
void ta_text_field(FILE *out, const char *s, size_t width, int pad);

#endif
