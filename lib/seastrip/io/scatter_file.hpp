#pragma once
// Wave scatter diagrams as CSV:
//
//   # North Sea, all directions      <- comments: '#' to the end of a line
//   Hs\Tp, 4.5, 5.5, 6.5             <- first row: a label cell, then the periods [s]
//   0.5,   120, 340, 210             <- each row: Hs [m], then one cell per period
//   1.5,    30, 410,                 <- an empty cell is 0
//
// The label cell names the period of the columns: "Tp" (peak periods) or "Tz"
// (zero-crossing periods, as most published diagrams are; ScatterDiagram::tz).
// Cells are probabilities or counts (occurrences per 100 000, hours...),
// normalised here to sum 1. Hs and the periods must be positive and increasing.
// Any fault is an InputError naming the file, the line and the column
// (1-based, counting the label column) and what was expected there.

#include <filesystem>
#include <string>

#include "seastrip/operability/operability.hpp"

namespace seastrip::io {

ScatterDiagram read_scatter_file(const std::filesystem::path& path);
// The same from text; `source` names it in messages.
ScatterDiagram parse_scatter(const std::string& text, const std::string& source);

}  // namespace seastrip::io
