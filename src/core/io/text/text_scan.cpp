#include "core/io/text/text_scan.h"

#include "core/io/text/fast_decimal.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace mm {

bool isSeparator(unsigned char c) { return detail::kSeparator[c]; }

std::string printable(std::string_view token, size_t maxBytes) {
  std::string out;
  const size_t n = std::min(token.size(), maxBytes);
  out.reserve(n + 8);
  static constexpr char kHex[] = "0123456789abcdef";
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > maxBytes) out += "... (" + std::to_string(token.size()) + " bytes)";
  return out;
}

std::string quoted(std::string_view token, size_t maxBytes) {
  std::string out;
  out += '\'';
  out += printable(token, maxBytes);
  out += '\'';
  return out;
}

bool lowerEquals(std::string_view token, std::string_view lowerLiteral) {
  if (token.size() != lowerLiteral.size()) return false;
  for (size_t i = 0; i < token.size(); ++i) {
    char c = token[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lowerLiteral[i]) return false;
  }
  return true;
}

TextScanner::TextScanner(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

bool TextScanner::nextLine() {
  if (pos_ >= text_.size()) {
    // Past the end: keep the line number of the last line, with an empty line.
    line_ = {};
    lineBegin_ = lineEnd_ = cursor_ = text_.size();
    return false;
  }
  const char* base = text_.data();
  const void* nl = std::memchr(base + pos_, '\n', text_.size() - pos_);
  const size_t end = nl ? static_cast<size_t>(static_cast<const char*>(nl) - base) : text_.size();
  size_t lineEnd = end;
  if (lineEnd > pos_ && base[lineEnd - 1] == '\r') --lineEnd;
  lineBegin_ = pos_;
  lineEnd_ = lineEnd;
  cursor_ = pos_;
  line_ = std::string_view(base + pos_, lineEnd - pos_);
  pos_ = nl ? end + 1 : text_.size();
  ++lineNo_;
  tokenColumn_ = 1;
  return true;
}

bool TextScanner::atLineEnd() {
  const char* base = text_.data();
  while (cursor_ < lineEnd_ && detail::kSeparator[static_cast<unsigned char>(base[cursor_])]) ++cursor_;
  return cursor_ >= lineEnd_;
}

std::string_view TextScanner::peekToken() {
  const size_t saved = cursor_;
  const int savedCol = tokenColumn_;
  std::string_view t;
  nextToken(t);
  cursor_ = saved;
  tokenColumn_ = savedCol;
  return t;
}

void TextScanner::reset(const Mark& m) {
  pos_ = m.pos;
  lineBegin_ = m.lineBegin;
  lineEnd_ = m.lineEnd;
  cursor_ = m.cursor;
  lineNo_ = m.lineNo;
  line_ = std::string_view(text_.data() + lineBegin_, lineEnd_ - lineBegin_);
}

using detail::scanDecimal;

bool parseFiniteDouble(const char* first, const char* last, double& value) {
  bool exact = false;
  const char* stop = scanDecimal(first, last, value, exact);
  if (exact && stop == last) return true;
  if (first != last && *first == '+') {
    ++first;
    if (first != last && (*first == '-' || *first == '+')) return false;
  }
  auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last && std::isfinite(value);
}

bool TextScanner::parseDouble(std::string_view token, double& value, std::string_view what) {
  bool exact = false;
  const char* stop = scanDecimal(token.data(), token.data() + token.size(), value, exact);
  if (exact && stop == token.data() + token.size()) return true;
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') {
    ++first;  // from_chars refuses a leading '+'; a second sign is refused below
    if (first != last && (*first == '-' || *first == '+')) first = last;
  }
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc() && ptr == last && std::isfinite(value)) return true;
  std::string why;
  if (ec == std::errc::result_out_of_range) {
    why = "is out of the range of a double";
  } else if (ec == std::errc() && !std::isfinite(value)) {
    why = "is not a finite number (NaN and infinities are not allowed)";
  } else if (ec == std::errc()) {
    why = "has trailing characters after the number";
  } else {
    why = "is not a number";
  }
  lastError_ = error(quoted(token) + " " + why + "; expected " + std::string(what));
  return false;
}

int TextScanner::nextDouble(double& value, std::string_view what) {
  const char* base = text_.data();
  size_t i = cursor_;
  while (i < lineEnd_ && detail::kSeparator[static_cast<unsigned char>(base[i])]) ++i;
  if (i >= lineEnd_) {
    cursor_ = lineEnd_;
    tokenColumn_ = columnOf(lineEnd_ - lineBegin_);
    return 0;
  }
  tokenColumn_ = columnOf(i - lineBegin_);
  bool exact = false;
  const char* end = base + lineEnd_;
  const char* stop = scanDecimal(base + i, end, value, exact);
  if (exact && (stop == end || detail::kSeparator[static_cast<unsigned char>(*stop)])) {
    cursor_ = static_cast<size_t>(stop - base);
    return 1;
  }
  // Not a plain short decimal: find the whole token and let from_chars decide (or report the error).
  size_t j = std::max(static_cast<size_t>(stop - base), i + 1);
  while (j < lineEnd_ && !detail::kSeparator[static_cast<unsigned char>(base[j])]) ++j;
  cursor_ = j;
  return parseDouble(std::string_view(base + i, j - i), value, what) ? 1 : -1;
}

bool TextScanner::readDouble(double& value, std::string_view what) {
  std::string_view tok;
  if (!nextToken(tok)) {
    lastError_ = error("line ends early; expected " + std::string(what));
    return false;
  }
  return parseDouble(tok, value, what);
}

bool TextScanner::readInt(int& value, std::string_view what) {
  std::string_view tok;
  if (!nextToken(tok)) {
    lastError_ = error("line ends early; expected " + std::string(what));
    return false;
  }
  const char* first = tok.data();
  const char* last = first + tok.size();
  if (first != last && *first == '+') {
    ++first;
    if (first != last && (*first == '-' || *first == '+')) first = last;
  }
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc() && ptr == last) return true;
  lastError_ =
      error(quoted(tok) + " " + (ec == std::errc::result_out_of_range ? "is out of range" : "is not an integer") +
            "; expected " + std::string(what));
  return false;
}

Error TextScanner::error(std::string message) const {
  return makeError(file_, lineNo_, tokenColumn_, std::move(message));
}

Error TextScanner::errorAt(int line, int column, std::string message) const {
  return makeError(file_, line, column, std::move(message));
}

}  // namespace mm
