// Reading numbers from text and echoing text in messages, shared by the configuration reader, the launch
// files and every command line: a number is finite and normal (no NaN, infinity or denormal slips in
// from a file), and a message never carries a whole huge value or a second line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace helix::text {

// Longest piece of user text a message quotes: longer text keeps its start and end around an ellipsis.
inline constexpr std::size_t kMaxQuoted = 80;

// `text` without leading and trailing white space.
std::string_view trim(std::string_view text);

// `text` for a message: at most about `max` characters (its start, " ... [N characters omitted] ... ",
// its end), and control characters (newlines, tabs, NUL) shown as spaces so that the message stays on one
// line.
std::string abbreviate(std::string_view text, std::size_t max = kMaxQuoted);

// A message of several lines as one line ("first; second"), at most `max` characters (middle elided).
std::string one_line(std::string_view message, std::size_t max = 400);

// A decimal number (C locale, as std::from_chars reads it) or the reason it is not one.
struct Number {
  double value = 0.0;
  std::string error;  // empty on success: "'1e-320' is a denormal number ..."
  bool ok() const { return error.empty(); }
};

// The whole of `text` (surrounding spaces ignored) as a finite, normal double: NaN, infinities, values
// beyond the double range, values that underflow to zero and denormals (0 < |x| < 2.2e-308, which
// lose precision and make divisions overflow) are errors. Zero is a normal value here.
Number parse_real(std::string_view text);

// Whether v is finite and either zero or normal (what parse_real accepts).
bool is_regular(double v);

}  // namespace helix::text
