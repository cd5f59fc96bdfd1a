// The two descriptions of a CSV file's columns that the logger and helix-analyze simulate write, from the
// columns as "name [unit]" (time first):
//  - csv_header_line: "# sim_time_s [s], u_mps [m/s], ...\n", the optional header line (kst2 2.0.8 plots
//    any header line as a row of zeros, so files carry their names in a side file instead);
//  - csv_columns_text: "1 sim_time_s [s]\n2 u_mps [m/s]\n...", the FILE.columns side file (kst column numbers).
#pragma once

#include <string>
#include <vector>

namespace helix::csv {

std::string csv_header_line(const std::vector<std::string>& columns);
std::string csv_columns_text(const std::vector<std::string>& columns);

}  // namespace helix::csv
