#include "sideslip/formats/text_lines.hpp"

#include <fmt/format.h>

#include "sideslip/error.hpp"
#include "sideslip/formats/text_encoding.hpp"

namespace sideslip {

std::string_view without_utf8_bom(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

std::string_view utf8_text_of(std::string_view text, const std::string& source) {
  if (const std::string_view encoding = wide_unicode_encoding(text); !encoding.empty()) {
    throw InputError(fmt::format("{}: the file is {}; save it as UTF-8", source, encoding));
  }
  return without_utf8_bom(text);
}

bool LineReader::next(std::string_view& line) {
  if (done_) return false;
  std::size_t end = text_.find_first_of("\r\n", pos_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(pos_, end - pos_);
  ++number_;
  if (end == text_.size()) {
    done_ = true;
  } else {
    pos_ = end + (text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n' ? 2 : 1);
    done_ = pos_ == text_.size();
  }
  return true;
}

}  // namespace sideslip
