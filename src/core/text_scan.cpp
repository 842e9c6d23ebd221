#include "core/text_scan.h"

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

namespace {
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline bool isDigit(char c) { return static_cast<unsigned>(c - '0') < 10u; }

// Clinger's fast path: a decimal with at most 19 digits, a mantissa below 2^53 and a power of ten within 1e+-22 is
// an exact integer times or over an exact power of ten, so one IEEE operation rounds it correctly (the same double
// as from_chars). Scans from p and returns where it stopped; `exact` is false when the fast path does not apply
// (then from_chars decides).
// Up to 8 leading digits of p[0..8) at once (SWAR, as in fast_float): returns how many there are and their value.
inline int eightDigits(const char* p, std::uint64_t& value) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if constexpr (std::endian::native != std::endian::little) return -1;
  const std::uint64_t nonDigit = ((v & 0xF0F0F0F0F0F0F0F0u) ^ 0x3030303030303030u) |
                                 (((v + 0x0606060606060606u) & 0xF0F0F0F0F0F0F0F0u) ^ 0x3030303030303030u);
  const int n = nonDigit == 0 ? 8 : std::countr_zero(nonDigit) / 8;
  if (n == 0) {
    value = 0;
    return 0;
  }
  v -= 0x3030303030303030u;  // borrows only move towards later (higher) bytes, which are shifted out
  v <<= 8 * (8 - n);         // the n digits at the top, zeros (leading zero digits) below
  v = (v * 10) + (v >> 8);
  v = (((v & 0x000000FF000000FFu) * (100 + (1000000ULL << 32))) +
       (((v >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >> 32;
  value = v;
  return n;
}

// Digits from p: 8 at a time while 8 bytes are readable, then one by one. Adds them to m and counts them.
inline const char* digitRun(const char* p, const char* end, std::uint64_t& m, int& count) {
  static constexpr std::uint64_t kScale[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  while (end - p >= 8) {
    std::uint64_t v = 0;
    const int n = eightDigits(p, v);
    if (n < 0) break;
    m = m * kScale[n] + v;  // may wrap when count > 19: the caller then falls back to from_chars
    count += n;
    p += n;
    if (n < 8) return p;
  }
  for (; p != end && isDigit(*p); ++p, ++count) m = m * 10 + static_cast<std::uint64_t>(*p - '0');
  return p;
}

inline const char* scanDecimal(const char* p, const char* end, double& out, bool& exact) {
  exact = false;
  bool negative = false;
  if (p != end) {
    negative = *p == '-';
    p += negative;
    if (!negative && *p == '+') ++p;
  }
  std::uint64_t m = 0;
  int digits = 0, exp10 = 0;
  p = digitRun(p, end, m, digits);
  if (p != end && *p == '.') {
    int frac = 0;
    p = digitRun(p + 1, end, m, frac);
    exp10 = -frac;
    digits += frac;
  }
  if (digits == 0) return p;
  if (p != end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool eNegative = false;
    if (p != end && (*p == '-' || *p == '+')) eNegative = *p++ == '-';
    int e = 0;
    const char* e0 = p;
    for (; p != end && isDigit(*p); ++p)
      if (e < 100000) e = e * 10 + (*p - '0');
    if (p == e0) return p;
    exp10 += eNegative ? -e : e;
  }
  if (digits > 19 || m > (std::uint64_t{1} << 53)) return p;  // the mantissa may have wrapped: from_chars
  if (m == 0) {
    out = negative ? -0.0 : 0.0;
  } else {
    if (exp10 < -22 || exp10 > 22) return p;
    double v = static_cast<double>(m);
    v = exp10 < 0 ? v / kPow10[-exp10] : v * kPow10[exp10];
    out = negative ? -v : v;
  }
  exact = true;
  return p;
}
}  // namespace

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
  lastError_ = error(quoted(tok) + " " +
                     (ec == std::errc::result_out_of_range ? "is out of range" : "is not an integer") +
                     "; expected " + std::string(what));
  return false;
}

Error TextScanner::error(std::string message) const { return makeError(file_, lineNo_, tokenColumn_, std::move(message)); }

Error TextScanner::errorAt(int line, int column, std::string message) const {
  return makeError(file_, line, column, std::move(message));
}

}  // namespace mm
