// UTF-8 validity: well-formed text of every sequence length passes; each malformed form is found at the
// byte where it goes wrong, and described by line and column.
#include "rattle_core/utf8.h"

#include <gtest/gtest.h>

#include <string>

namespace rattle {
namespace {

// The offset FirstTextProblem reports for a text whose first problem is of `kind` (npos: none).
std::size_t ProblemAt(const std::string& text, TextProblem::Kind kind) {
  const TextProblem problem = FirstTextProblem(text);
  if (problem.kind == TextProblem::Kind::kNone) return std::string::npos;
  EXPECT_EQ(problem.kind, kind) << "at byte " << problem.offset;
  return problem.offset;
}
std::size_t InvalidAt(const std::string& text) { return ProblemAt(text, TextProblem::Kind::kInvalidUtf8); }
std::size_t NonPrintableAt(const std::string& text) { return ProblemAt(text, TextProblem::Kind::kNonPrintable); }

TEST(Utf8, WellFormedTextOfEveryLengthIsValid) {
  EXPECT_EQ(InvalidAt(""), std::string::npos);
  EXPECT_EQ(InvalidAt("name: iss_default\n"), std::string::npos);
  // 2, 3 and 4 byte sequences at their range limits: U+00E9, U+0800, U+D7FF, U+E000, U+FFFD (U+FFFF is a non-character,
  // refused), U+10000, U+10FFFF.
  EXPECT_EQ(InvalidAt("\xC3\xA9 \xE0\xA0\x80 \xED\x9F\xBF \xEE\x80\x80 \xEF\xBF\xBD \xF0\x90\x80\x80 \xF4\x8F\xBF\xBF"),
            std::string::npos);
}

TEST(Utf8, EachMalformedFormIsFoundWhereItGoesWrong) {
  EXPECT_EQ(InvalidAt("ab\xFF"), 2u);            // never a UTF-8 byte
  EXPECT_EQ(InvalidAt("a\x80"), 1u);             // continuation without a lead
  EXPECT_EQ(InvalidAt("\xC0\xAF"), 0u);          // overlong 2-byte lead
  EXPECT_EQ(InvalidAt("\xE0\x9F\xBF"), 1u);      // overlong 3-byte form
  EXPECT_EQ(InvalidAt("\xED\xA0\x80"), 1u);      // a UTF-16 surrogate
  EXPECT_EQ(InvalidAt("\xF0\x8F\xBF\xBF"), 1u);  // overlong 4-byte form
  EXPECT_EQ(InvalidAt("\xF4\x90\x80\x80"), 1u);  // above U+10FFFF
  EXPECT_EQ(InvalidAt("x\xE2\x82"), 3u);         // truncated at the end
  EXPECT_EQ(InvalidAt("\xC3(\n"), 1u);           // lead followed by ASCII
}

TEST(Utf8, ControlCharactersYamlForbidsAreFound) {
  EXPECT_EQ(NonPrintableAt("a: 1\tb\r\n\xC2\x85 \xC2\xA0 \xEF\xBB\xBF \xF0\x9F\x9A\x80"), std::string::npos);
  EXPECT_EQ(NonPrintableAt(std::string("ab\0c", 4)), 2u);  // NUL
  EXPECT_EQ(NonPrintableAt("a\x1B[0m"), 1u);               // ESC
  EXPECT_EQ(NonPrintableAt("ab\x7F"), 2u);                 // DEL
  EXPECT_EQ(NonPrintableAt("a\xC2\x80"), 1u);              // a C1 control
  EXPECT_EQ(NonPrintableAt("\xEF\xBF\xBE"), 0u);           // U+FFFE, a non-character
}

TEST(Utf8, TheOffendingByteIsDescribedByLineAndColumn) {
  const std::string text = "name: t\nrobot: {radius: 0.2\xFF}\n";
  const std::size_t at = InvalidAt(text);
  ASSERT_EQ(at, 27u);
  EXPECT_EQ(DescribeByteAt(text, at), "line 2, column 20 (byte 0xFF)");
  EXPECT_EQ(DescribeByteAt("ab", 2), "line 1, column 3 (byte end)");
}

}  // namespace
}  // namespace rattle
