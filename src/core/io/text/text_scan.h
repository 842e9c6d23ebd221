// A fast scanner over a whole text file held in memory, shared by the ASF and AMC readers.
//
// Lines end in LF or CRLF (a lone CR is kept as a byte of the line). Within a line, tokens are separated by
// blanks, tabs, commas and parentheses (the ASF rule; AMC uses the same). Every other byte, including Latin-1
// bytes >= 0x80, belongs to a token. Numbers are read with std::from_chars (no allocation); NaN, infinities,
// out-of-range values and trailing garbage are refused with an Error naming file:line:column.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

#include "core/base/error.h"

namespace mm {

namespace detail {
constexpr std::array<bool, 256> makeSeparatorTable() {
  std::array<bool, 256> t{};
  for (unsigned char c : {' ', '\t', '\v', '\f', '\r', ',', '(', ')'}) t[c] = true;
  return t;
}
inline constexpr std::array<bool, 256> kSeparator = makeSeparatorTable();
}  // namespace detail

class TextScanner {
 public:
  // `text` must outlive the scanner; `file` names the input in errors.
  TextScanner(std::string_view text, std::string file);

  // Moves to the next line; false at the end of the text. The first call moves to line 1.
  bool nextLine();
  std::string_view line() const { return line_; }
  int lineNumber() const { return lineNo_; }
  // Total lines seen so far (for "at end of file" errors).
  const std::string& file() const { return file_; }

  // Next token of the current line (empty view and false when the line has no more).
  bool nextToken(std::string_view& token) {  // inline: the AMC hot loop calls it for every value
    const char* base = text_.data();
    size_t i = cursor_;
    while (i < lineEnd_ && detail::kSeparator[static_cast<unsigned char>(base[i])]) ++i;
    if (i >= lineEnd_) {
      cursor_ = lineEnd_;
      tokenColumn_ = columnOf(lineEnd_ - lineBegin_);
      token = {};
      return false;
    }
    size_t j = i + 1;
    while (j < lineEnd_ && !detail::kSeparator[static_cast<unsigned char>(base[j])]) ++j;
    token = std::string_view(base + i, j - i);
    tokenColumn_ = columnOf(i - lineBegin_);
    cursor_ = j;
    return true;
  }
  // True when only separators remain on the current line.
  bool atLineEnd();
  // The first token of the current line without consuming it (empty when the line is blank).
  std::string_view peekToken();
  // 1-based column of the last token returned (or of the line end when none).
  int tokenColumn() const { return tokenColumn_; }

  // Reads the next token as a finite double / an int. On failure records an Error (see error()).
  // `what` says what was expected, e.g. "the length of bone 'lfemur'".
  bool readDouble(double& value, std::string_view what);
  // The AMC hot path: the next token read as a double in one pass. 1 = a value, 0 = end of line, -1 = error
  // (see lastError()).
  int nextDouble(double& value, std::string_view what);
  bool readInt(int& value, std::string_view what);
  // Parses `token` (found at tokenColumn()) as a finite double; records an error on failure.
  bool parseDouble(std::string_view token, double& value, std::string_view what);

  // Position save/restore, for looking ahead a line.
  struct Mark {
    size_t pos, lineBegin, lineEnd, cursor;
    int lineNo;
  };
  Mark mark() const { return {pos_, lineBegin_, lineEnd_, cursor_, lineNo_}; }
  void reset(const Mark& m);

  // Errors at the last token, at a given column of the current line, or at a given line and column.
  Error error(std::string message) const;
  Error errorAt(int line, int column, std::string message) const;
  // The error recorded by a failed readDouble/readInt.
  const Error& lastError() const { return lastError_; }

 private:
  static int columnOf(size_t offsetInLine) {
    constexpr size_t kMax = static_cast<size_t>(std::numeric_limits<int>::max());
    return static_cast<int>(offsetInLine + 1 < kMax ? offsetInLine + 1 : kMax);
  }

  std::string_view text_;
  std::string file_;
  std::string_view line_;
  size_t pos_ = 0;        // start of the next line
  size_t lineBegin_ = 0;  // offset of the current line
  size_t lineEnd_ = 0;
  size_t cursor_ = 0;  // offset inside the current line
  int lineNo_ = 0;
  int tokenColumn_ = 1;
  Error lastError_;
};

// True for the separator bytes: ' ', '\t', '\v', '\f', '\r', ',', '(', ')'.
bool isSeparator(unsigned char c);

// [first, last) read as a finite double, accepting exactly what TextScanner::parseDouble accepts (a leading '+',
// no NaN or infinities, the whole range consumed), with the same round-to-nearest result; false otherwise.
bool parseFiniteDouble(const char* first, const char* last, double& value);

// A token made safe to print in a message: non-printable bytes as \xNN, cut after `maxBytes` bytes.
std::string printable(std::string_view token, size_t maxBytes = 40);

// printable(token) in single quotes.
std::string quoted(std::string_view token, size_t maxBytes = 40);

// Case-insensitive ASCII comparison with a lower-case literal, e.g. lowerEquals(tok, "begin").
bool lowerEquals(std::string_view token, std::string_view lowerLiteral);

}  // namespace mm
