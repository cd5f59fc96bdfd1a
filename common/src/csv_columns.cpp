// Column descriptions of CSV files (csv_columns.hpp).
#include "helix/common/csv_columns.hpp"

#include <cstddef>

namespace helix::csv {

std::string csv_header_line(const std::vector<std::string>& columns) {
  std::string out = "# ";
  for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? ", " : "") + columns[i];
  return out + "\n";
}

std::string csv_columns_text(const std::vector<std::string>& columns) {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) out += std::to_string(i + 1) + " " + columns[i] + "\n";
  return out;
}

}  // namespace helix::csv
