#pragma once
// Text as lines, for every reader of text files (CSV, VBO, JSON): the UTF-8 byte-order mark that
// Windows editors write is dropped, and lines end at LF, CR-LF or a lone CR (old Mac exports).
#include <cstddef>
#include <string>
#include <string_view>

namespace sideslip {

// `text` without a leading UTF-8 byte-order mark (EF BB BF).
std::string_view without_utf8_bom(std::string_view text);

// The text a reader of `source` reads: `text` without its UTF-8 byte-order mark. A file in UTF-16 or
// UTF-32 (formats/text_encoding.hpp) is an InputError naming the encoding ("SOURCE: the file is UTF-16
// (little-endian); save it as UTF-8"), not a ragged row or an invalid literal of the NULs.
std::string_view utf8_text_of(std::string_view text, const std::string& source);

// Cuts text into lines one at a time: each line without its line end, with its 1-based number. A text
// that ends with a line end has no empty line after it; an empty text has one empty line.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  // The next line, or false after the last one.
  bool next(std::string_view& line);
  std::size_t number() const { return number_; }  // of the line `next` gave last
  std::string_view rest() const { return text_.substr(pos_ < text_.size() ? pos_ : text_.size()); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
  bool done_ = false;
};

}  // namespace sideslip
