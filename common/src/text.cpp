// Numbers from text and text in messages (text.hpp).
#include "helix/common/text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace helix::text {
namespace {

// 'text', abbreviated (built by append: GCC 12 warns -Wrestrict on literal + std::string).
std::string quoted(std::string_view text) {
  std::string out;
  out.append("'").append(abbreviate(text)).append("'");
  return out;
}

}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string abbreviate(std::string_view text, std::size_t max) {
  std::string out;
  if (text.size() <= max) {
    out.assign(text);
  } else {
    // Head and tail around a marker that says how much was left out.
    const std::size_t keep = max > 40 ? max - 30 : 10;
    const std::size_t head = keep - keep / 3, tail = keep / 3;
    out.assign(text.substr(0, head))
        .append(" ... [")
        .append(std::to_string(text.size() - head - tail))
        .append(" characters omitted] ... ")
        .append(text.substr(text.size() - tail));
  }
  for (char& c : out) {
    if (std::iscntrl(static_cast<unsigned char>(c))) c = ' ';
  }
  return out;
}

std::string one_line(std::string_view message, std::size_t max) {
  std::string joined;
  std::size_t start = 0;
  while (start <= message.size()) {
    std::size_t end = message.find('\n', start);
    if (end == std::string_view::npos) end = message.size();
    const std::string_view line = trim(message.substr(start, end - start));
    if (!line.empty()) joined.append(joined.empty() ? "" : "; ").append(line);
    start = end + 1;
  }
  return abbreviate(joined, max);
}

bool is_regular(double v) { return std::isfinite(v) && (v == 0.0 || std::isnormal(v)); }

Number parse_real(std::string_view text) {
  const std::string_view s = trim(text);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty()) return {0.0, "empty text is not a number"};
  if (ec == std::errc::invalid_argument || end != s.data() + s.size()) return {0.0, quoted(s) + " is not a number"};
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves the value alone on overflow and underflow; the exponent says which.
    const std::size_t e = s.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && s.find('-', e) == e + 1;
    return {0.0, quoted(s) + (tiny ? " is too small for a double (it underflows to zero): write 0 or a larger value"
                                    : " is beyond the range of a double (1.8e308)")};
  }
  if (std::isnan(value)) return {0.0, quoted(s) + " is not a number (NaN)"};
  if (std::isinf(value)) return {0.0, quoted(s) + " is not finite"};
  if (!is_regular(value)) {
    return {0.0, quoted(s) + " is a denormal number (0 < |x| < 2.2e-308, the smallest normal double): write 0 or a "
                             "normal value"};
  }
  return {value, ""};
}

}  // namespace helix::text
