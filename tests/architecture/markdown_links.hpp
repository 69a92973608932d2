#pragma once
// Relative links of Markdown files and the anchors GitHub gives to headings, for the link test.
//
// What counts as a link: inline links and images `[text](target)`, `[text](target "title")` and
// reference definitions `[label]: target`, outside fenced code blocks (``` or ~~~), indented code blocks
// and inline code spans. Targets with a scheme (https:, mailto:) are external and not checked.
// Anchors follow GitHub's slug rules (github-slugger): the rendered heading text in lower case, every
// character that is not a letter, a digit, a combining mark, '_', '-' or a space removed, every space
// turned into '-'; the second heading with the same slug gets "-1", the third "-2". Explicit HTML
// anchors (id="x", name="x") count too. The Unicode classes are approximated by code-point ranges
// (Latin, Greek, Cyrillic and CJK letters kept; punctuation, arrows and math symbols dropped), and upper
// case is folded for ASCII, Latin-1, Greek and Cyrillic: enough for headings written in those scripts.
#include <cctype>
#include <cstdint>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace sideslip::architecture {

struct MarkdownLink {
  int line = 0;        // 1-based
  std::string target;  // as written, e.g. "docs/simulator.md#usage"
};

namespace detail {

inline bool is_fence(const std::string& line, std::string& fence) {
  std::size_t i = 0;
  while (i < line.size() && i < 3 && line[i] == ' ') ++i;
  if (i >= line.size() || (line[i] != '`' && line[i] != '~')) return false;
  const char c = line[i];
  std::size_t n = 0;
  while (i + n < line.size() && line[i + n] == c) ++n;
  if (n < 3) return false;
  fence = std::string(n, c);
  return true;
}

inline bool is_blank(const std::string& line) { return line.find_first_not_of(" \t") == std::string::npos; }

inline bool is_indented_code(const std::string& line) {
  return !is_blank(line) && (line.starts_with("    ") || line.starts_with("\t"));
}

// The lines that Markdown renders as text (not code), with their 1-based numbers: fenced blocks and
// indented code blocks (4 spaces after a blank line or another code line) are dropped.
inline std::vector<std::pair<int, std::string>> prose_lines(const std::vector<std::string>& lines) {
  std::vector<std::pair<int, std::string>> prose;
  std::string open_fence;
  bool previous_blank = true, previous_code = false;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    std::string fence;
    if (!open_fence.empty()) {
      if (is_fence(line, fence) && fence[0] == open_fence[0] && fence.size() >= open_fence.size() &&
          is_blank(line.substr(line.find(fence) + fence.size()))) {
        open_fence.clear();
      }
      continue;
    }
    if (is_fence(line, fence)) {
      open_fence = fence;
      continue;
    }
    const bool code = is_indented_code(line) && (previous_blank || previous_code);
    previous_code = code || (previous_code && is_blank(line));
    previous_blank = is_blank(line);
    if (!code) prose.emplace_back(static_cast<int>(k + 1), line);
  }
  return prose;
}

// `line` with every inline code span (`...`, ``...``) replaced by spaces.
inline std::string without_code_spans(const std::string& line) {
  std::string out = line;
  std::size_t i = 0;
  while (i < out.size()) {
    if (out[i] != '`') {
      ++i;
      continue;
    }
    std::size_t n = 0;
    while (i + n < out.size() && out[i + n] == '`') ++n;
    // The closing run has exactly n backticks.
    std::size_t j = i + n;
    std::size_t close = std::string::npos;
    while (j < out.size()) {
      if (out[j] != '`') {
        ++j;
        continue;
      }
      std::size_t m = 0;
      while (j + m < out.size() && out[j + m] == '`') ++m;
      if (m == n) {
        close = j;
        break;
      }
      j += m;
    }
    if (close == std::string::npos) {
      i += n;
      continue;
    }
    for (std::size_t p = i; p < close + n; ++p) out[p] = ' ';
    i = close + n;
  }
  return out;
}

// Decodes one UTF-8 code point at s[i], advancing i (an invalid byte is returned as itself).
inline std::uint32_t next_code_point(const std::string& s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  int extra = b0 < 0x80 ? 0 : (b0 >> 5) == 0x6 ? 1 : (b0 >> 4) == 0xE ? 2 : (b0 >> 3) == 0x1E ? 3 : -1;
  if (extra < 0 || (extra > 0 && i + static_cast<std::size_t>(extra) >= s.size())) {
    ++i;
    return b0;
  }
  std::uint32_t cp = extra == 0 ? b0 : extra == 1 ? (b0 & 0x1F) : extra == 2 ? (b0 & 0x0F) : (b0 & 0x07);
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + static_cast<std::size_t>(k)) & 0x3F);
  i += static_cast<std::size_t>(extra) + 1;
  return cp;
}

inline void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Letters, digits and marks outside ASCII that a slug keeps (see the header comment).
inline bool is_kept_non_ascii(std::uint32_t cp) {
  if (cp == 0xAA || cp == 0xB2 || cp == 0xB3 || cp == 0xB5 || cp == 0xB9 || cp == 0xBA) return true;
  if (cp >= 0xBC && cp <= 0xBE) return true;                          // vulgar fractions (numbers)
  if (cp >= 0xC0 && cp <= 0x24F) return cp != 0xD7 && cp != 0xF7;     // Latin-1 letters, Latin Extended
  if (cp >= 0x250 && cp <= 0x36F) return true;                        // IPA, modifier letters, marks
  if (cp >= 0x370 && cp <= 0x52F) return cp != 0x37E && cp != 0x387;  // Greek, Cyrillic
  if (cp >= 0x1E00 && cp <= 0x1FFF) return true;                      // Latin and Greek extended
  if (cp == 0x2070 || cp == 0x2071 || (cp >= 0x2074 && cp <= 0x2079)) return true;  // superscripts
  if (cp >= 0x207F && cp <= 0x2089) return true;                                    // subscripts
  if (cp >= 0x2090 && cp <= 0x209C) return true;
  if (cp >= 0x2150 && cp <= 0x2189) return true;  // number forms
  if (cp >= 0x3040 && !(cp >= 0xFE00 && cp <= 0xFE6F) && !(cp >= 0xFF00 && cp <= 0xFF20)) return true;
  return false;  // punctuation, symbols, arrows, math operators, spaces other than ' '
}

inline std::uint32_t to_lower(std::uint32_t cp) {
  if (cp >= 'A' && cp <= 'Z') return cp + 0x20;
  if (cp >= 0xC0 && cp <= 0xDE && cp != 0xD7) return cp + 0x20;
  if (cp >= 0x391 && cp <= 0x3A9 && cp != 0x3A2) return cp + 0x20;
  if (cp >= 0x410 && cp <= 0x42F) return cp + 0x20;
  if (cp >= 0x400 && cp <= 0x40F) return cp + 0x50;
  return cp;
}

// The text a heading renders: links reduced to their text, emphasis markers and code ticks dropped
// (they are punctuation for the slug anyway, except '_', which GitHub keeps only when it is literal).
inline std::string rendered_heading_text(std::string text) {
  static const std::regex link(R"(!?\[([^\]]*)\]\([^)]*\))");
  text = std::regex_replace(text, link, "$1");
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '`' || c == '*') continue;
    // "_word_" emphasis: an underscore at a word boundary.
    if (c == '_') {
      const bool left_boundary = i == 0 || text[i - 1] == ' ';
      const bool right_boundary = i + 1 == text.size() || text[i + 1] == ' ';
      if (left_boundary || right_boundary) continue;
    }
    out += c;
  }
  return out;
}

}  // namespace detail

// GitHub's anchor for a heading text, e.g. "`sideslip run`" → "sideslip-run",
// "Aoki observer (eqs 1-5)" → "aoki-observer-eqs-1-5".
inline std::string github_slug(const std::string& heading_text) {
  const std::string text = detail::rendered_heading_text(heading_text);
  std::string slug;
  for (std::size_t i = 0; i < text.size();) {
    const std::uint32_t cp = detail::to_lower(detail::next_code_point(text, i));
    if (cp == ' ') {
      slug += '-';
    } else if (cp < 0x80) {
      const char c = static_cast<char>(cp);
      if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_') slug += c;
    } else if (detail::is_kept_non_ascii(cp)) {
      detail::append_utf8(slug, cp);
    }
  }
  return slug;
}

// Every anchor of a Markdown text: heading slugs (ATX "## x" and setext "x\n===") numbered for
// duplicates as GitHub does, and explicit HTML id / name attributes.
inline std::set<std::string> markdown_anchors(const std::vector<std::string>& lines) {
  static const std::regex atx(R"(^ {0,3}#{1,6}(?:[ \t]+(.*?))?[ \t]*$)");
  static const std::regex closing_hashes(R"([ \t]+#+$)");
  static const std::regex setext(R"(^ {0,3}(=+|-+)[ \t]*$)");
  static const std::regex html_anchor(R"re(\b(?:id|name)\s*=\s*"([^"]+)")re");
  std::set<std::string> anchors;
  std::map<std::string, int> seen;
  const auto add_heading = [&](const std::string& text) {
    const std::string base = github_slug(text);
    const int count = seen[base]++;
    anchors.insert(count == 0 ? base : base + "-" + std::to_string(count));
  };
  const auto prose = detail::prose_lines(lines);
  for (std::size_t k = 0; k < prose.size(); ++k) {
    const std::string& line = prose[k].second;
    std::smatch m;
    if (std::regex_match(line, m, atx)) {
      add_heading(std::regex_replace(m[1].str(), closing_hashes, ""));
    } else if (k > 0 && prose[k - 1].first == prose[k].first - 1 && !detail::is_blank(prose[k - 1].second) &&
               std::regex_match(line, m, setext) && !prose[k - 1].second.starts_with("|") &&
               !std::regex_match(prose[k - 1].second, atx)) {
      // A setext underline below a paragraph line (not below a table row or another heading).
      add_heading(prose[k - 1].second);
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), html_anchor); it != std::sregex_iterator();
         ++it) {
      anchors.insert((*it)[1].str());
    }
  }
  return anchors;
}

// Every link target of a Markdown text outside code, external ones included.
inline std::vector<MarkdownLink> markdown_links(const std::vector<std::string>& lines) {
  static const std::regex inline_link(R"re(!?\[[^\]]*\]\(\s*(<[^>]*>|[^)\s]*)(?:\s+"[^"]*")?\s*\))re");
  // A definition is the whole line: label, target, optional title ("[C]: the paper says" is prose).
  static const std::regex definition(
      R"re(^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)(?:\s+(?:"[^"]*"|'[^']*'|\([^)]*\)))?\s*$)re");
  std::vector<MarkdownLink> links;
  for (const auto& [number, raw] : detail::prose_lines(lines)) {
    const std::string line = detail::without_code_spans(raw);
    const int line_number = number;  // a copy: clang 14 cannot capture a structured binding
    const auto add = [&](std::string target) {
      if (target.size() >= 2 && target.front() == '<' && target.back() == '>') {
        target = target.substr(1, target.size() - 2);
      }
      links.push_back({line_number, target});
    };
    std::smatch m;
    if (std::regex_search(line, m, definition)) add(m[1].str());
    for (auto it = std::sregex_iterator(line.begin(), line.end(), inline_link); it != std::sregex_iterator();
         ++it) {
      add((*it)[1].str());
    }
  }
  return links;
}

// True for a target with a URL scheme ("https://...", "mailto:..."): not a file of the repository.
inline bool is_external(const std::string& target) {
  static const std::regex scheme(R"(^[A-Za-z][A-Za-z0-9+.-]*:)");
  return std::regex_search(target, scheme);
}

// "%20" and friends decoded (GitHub links encode spaces and non-ASCII that way).
inline std::string percent_decoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace sideslip::architecture
