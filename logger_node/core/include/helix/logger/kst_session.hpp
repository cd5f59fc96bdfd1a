// kst2 session files (.kst) beside the CSVs: one labelled panel per column (name and unit), in two columns,
// at most eight panels per view (kst's tabs), each over the last `frames` rows, so that `kst2 runs/latest/states.kst` opens the strip charts ready to
// read, and follows the file as it grows. The format is kst2 2.0.8's own session XML (<kst version="2.0">:
// data source, data vectors, curves, a view of plots), written with the ASCII source settings the CSV
// needs (whitespace columns, no header: csv.hpp).
#pragma once

#include <string>

#include "helix/logger/spec.hpp"

namespace helix::logger {

// kst2's label syntax made literal: '_' (subscript), '^' (superscript), '[' ']' (scalar references) and '\'
// are escaped with a backslash.
std::string kst_label_text(const std::string& text);

// The session XML for the CSV at `csv_path` (absolute, as kst2 reopens it from there) of `spec`.
// `frames`: rows shown (the sliding window; -1 = all rows).
std::string kst_session(const std::string& csv_path, const FileSpec& spec, long frames);

// "<dir>/<name without .csv>.kst" for a spec's file name.
std::string kst_session_path(const std::string& dir, const FileSpec& spec);

}  // namespace helix::logger
