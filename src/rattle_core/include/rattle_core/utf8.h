#pragma once
// UTF-8 validity of a text read from a file (scenario and settings files are UTF-8; YAML parsers pass
// invalid bytes through into names, which then break JSON output and Python readers downstream).
#include <cstddef>
#include <string>

namespace rattle {

// The first problem a scanner finds in a text, in one pass over it.
struct TextProblem {
  enum class Kind { kNone, kInvalidUtf8, kNonPrintable };
  Kind kind = Kind::kNone;
  std::size_t offset = std::string::npos;  // byte offset of the offending byte or character
};

// kInvalidUtf8: a byte that does not start or continue a well-formed UTF-8 sequence (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF, no truncated sequence). kNonPrintable: a
// character YAML does not allow in a stream (its c-printable set: tab, LF, CR, U+0020-U+007E, U+0085,
// U+00A0-U+D7FF, U+E000-U+FFFD, U+10000-U+10FFFF; so no NUL, no other C0 or C1 control, no DEL).
TextProblem FirstTextProblem(const std::string& text);

// "line L, column C (byte 0xXX)" for the byte at `offset` of `text` (1-based line and column, in bytes).
std::string DescribeByteAt(const std::string& text, std::size_t offset);

}  // namespace rattle
