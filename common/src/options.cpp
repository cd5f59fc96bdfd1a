// Range-checked command-line values (options.hpp).
#include "helix/common/options.hpp"

#include "helix/common/text.hpp"

#include <cmath>
#include <stdexcept>

namespace helix::options {

std::string option_name(std::string_view option) {
  while (option.starts_with('-')) option.remove_prefix(1);
  return "--" + std::string(option);
}

void fail(std::string_view option, const std::string& message) {
  throw std::invalid_argument(option_name(option) + ": " + message);
}

std::string describe(const Range& r) {
  std::string out;
  if (r.zero_means_off) out.append(units::format(0.0, r.kind)).append(" (off) or ");
  out.append(r.min_excluded ? "above " : "").append(units::format(r.min, r.kind));
  out.append(r.min_excluded || r.max_excluded ? " and " : " to ");
  out.append(r.max_excluded ? "below " : "").append(units::format(r.max, r.kind));
  if (r.infinity_allowed) out.append(", or inf");
  return out;
}

bool contains(const Range& r, double v) {
  if (r.zero_means_off && v == 0.0) return true;
  if (r.infinity_allowed && v == INFINITY) return true;
  const bool above = r.min_excluded ? v > r.min : v >= r.min;
  const bool below = r.max_excluded ? v < r.max : v <= r.max;
  return above && below;  // false for NaN
}

double quantity(std::string_view option, std::string_view text, const Range& range, std::vector<Kind> other_kinds) {
  if (range.infinity_allowed && text::trim(text) == "inf") return INFINITY;  // "inf" needs no unit
  other_kinds.insert(other_kinds.begin(), range.kind);
  const units::Parsed p = units::parse_quantity(text, other_kinds);
  if (!p.ok()) fail(option, p.error);
  if (!contains(range, p.si)) {
    // (built by append: GCC 12 warns -Wrestrict on literal + std::string)
    std::string message;
    message.append("'").append(text::abbreviate(text)).append("' = ").append(units::format(p.si, range.kind));
    fail(option, message.append(" is outside ").append(describe(range)));
  }
  return p.si;
}

double number(std::string_view option, double value, const Range& range) {
  if (!contains(range, value)) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%g", value);
    fail(option, std::string(shown) + " is outside " + describe(range));
  }
  return value;
}

std::int64_t integer(std::string_view option, std::int64_t value, const IntRange& range) {
  if (value < range.min || value > range.max) {
    fail(option, std::to_string(value) + " is outside " + std::to_string(range.min) + " to " + std::to_string(range.max));
  }
  return value;
}

}  // namespace helix::options
