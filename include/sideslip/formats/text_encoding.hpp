#pragma once
// Text of a data logger's file as UTF-8: VBOX units come as Latin-1 (the degree sign is byte 0xB0)
// from VBOX Tools, as UTF-8 from newer loggers; both must read as "°/s".
#include <string>
#include <string_view>

namespace sideslip {

// Whether `text` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool is_valid_utf8(std::string_view text);

// The wide Unicode encoding a file's bytes are in, or "" when they are not (UTF-8, ASCII, Latin-1):
// "UTF-16 (little-endian)", "UTF-16 (big-endian)", "UTF-32 (little-endian)", "UTF-32 (big-endian)".
// Read from the byte-order mark, or without one from the NUL bytes among the first four (text starts
// with an ASCII character, which these encodings write with one, two or three NULs): the autodetection
// table of XML 1.0 (Fifth Edition), Appendix F.1. Windows tools (PowerShell's `>`, Excel's "Unicode
// text", Notepad's "Unicode") write UTF-16 little-endian with a mark.
std::string_view wide_unicode_encoding(std::string_view text);

// `text` itself when it is valid UTF-8 (ASCII included), else every byte read as Latin-1 (ISO 8859-1,
// byte = code point) and encoded as UTF-8.
std::string utf8_from_utf8_or_latin1(std::string_view text);

}  // namespace sideslip
