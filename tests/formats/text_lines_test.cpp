// Lines and byte-order marks (formats/text_lines.hpp): every line end gives the same lines, numbered
// from 1, and the text is all there.
#include "sideslip/formats/text_lines.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/formats/text_encoding.hpp"

namespace sideslip {
namespace {

std::vector<std::string> lines_of(std::string_view text, std::vector<std::size_t>* numbers = nullptr) {
  std::vector<std::string> out;
  LineReader reader(text);
  std::string_view line;
  while (reader.next(line)) {
    out.emplace_back(line);
    if (numbers) numbers->push_back(reader.number());
  }
  return out;
}

TEST(TextLines, LfCrLfAndLoneCrGiveTheSameLines) {
  const std::vector<std::string> expected = {"Time, Vx", "", "0, 80", "0.04, 81"};
  for (const std::string end : {"\n", "\r\n", "\r"}) {
    const std::string text = "Time, Vx" + end + end + "0, 80" + end + "0.04, 81";
    std::vector<std::size_t> numbers;
    EXPECT_EQ(lines_of(text, &numbers), expected);
    EXPECT_EQ(numbers, (std::vector<std::size_t>{1, 2, 3, 4}));
    EXPECT_EQ(lines_of(text + end), expected) << "a final line end adds no line";
  }
  EXPECT_EQ(lines_of("a\r\n\nb\r\rc"), (std::vector<std::string>{"a", "", "b", "", "c"}));
  EXPECT_EQ(lines_of(""), (std::vector<std::string>{""}));
}

// Every printable ASCII first character in every wide encoding, with and without its byte-order mark,
// is named (XML 1.0 Appendix F.1); UTF-8 (with or without its mark), Latin-1 and ASCII are not.
TEST(TextEncoding, WideUnicodeIsNamedFromTheMarkOrTheNuls) {
  struct Encoding {
    int unit_bytes;
    bool little_endian;
    const char* name;
  };
  const Encoding encodings[] = {{2, true, "UTF-16 (little-endian)"},
                                {2, false, "UTF-16 (big-endian)"},
                                {4, true, "UTF-32 (little-endian)"},
                                {4, false, "UTF-32 (big-endian)"}};
  for (const Encoding& e : encodings) {
    for (const bool mark : {true, false}) {
      for (char first = ' ' + 1; first < 127; ++first) {
        std::string wide;
        const auto put = [&](unsigned code) {
          for (int k = 0; k < e.unit_bytes; ++k)
            wide += static_cast<char>((code >> (8 * (e.little_endian ? k : e.unit_bytes - 1 - k))) & 0xffu);
        };
        if (mark) put(0xFEFF);
        for (const char c : std::string(1, first) + "ime, Vx\n") put(static_cast<unsigned char>(c));
        EXPECT_EQ(wide_unicode_encoding(wide), e.name) << first << " mark " << mark;
        try {
          utf8_text_of(wide, "w.csv");
          ADD_FAILURE() << "accepted " << e.name;
        } catch (const InputError& error) {
          EXPECT_EQ(std::string(error.what()),
                    std::string("w.csv: the file is ") + e.name + "; save it as UTF-8");
        }
      }
    }
  }
  for (const std::string text :
       {"Time, Vx\n", "\xEF\xBB\xBFTime, Vx\n", "\xB0/s\n", "", "T", "Ti", "\xFF\xFF\xFF\xFF"})
    EXPECT_EQ(wide_unicode_encoding(text), "") << text;
  EXPECT_EQ(utf8_text_of("\xEF\xBB\xBFTime", "a.csv"), "Time");
}

TEST(TextLines, RestIsWhatFollowsTheLastLineRead) {
  LineReader reader("[data]\r\n1 2\r\n3 4\r\n");
  std::string_view line;
  ASSERT_TRUE(reader.next(line));
  EXPECT_EQ(line, "[data]");
  EXPECT_EQ(reader.rest(), "1 2\r\n3 4\r\n");
  while (reader.next(line)) {
  }
  EXPECT_EQ(reader.rest(), "");
  EXPECT_EQ(reader.number(), 3u);
}

TEST(TextLines, DropsOnlyALeadingUtf8Bom) {
  EXPECT_EQ(without_utf8_bom("\xEF\xBB\xBFTime"), "Time");
  EXPECT_EQ(without_utf8_bom("Time\xEF\xBB\xBF"), "Time\xEF\xBB\xBF");
  EXPECT_EQ(without_utf8_bom("\xEF\xBB"), "\xEF\xBB");
  EXPECT_EQ(without_utf8_bom("\xEF\xBB\xBF\xEF\xBB\xBF"), "\xEF\xBB\xBF");  // one mark, not two
}

}  // namespace
}  // namespace sideslip
