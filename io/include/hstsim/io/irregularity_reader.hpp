#pragma once
// Measured track irregularities: a text file with one row per chainage,
//     s  z_left  z_right  y_left  y_right
// (m; fields separated by blanks, tabs or commas; '#' starts a comment; a comment "# unit: mm"
// switches the four irregularity columns to mm), at a constant spacing. Rails as in
// subsystems/line: z up, y positive to the left (vertical profile and alignment of each rail).
#include <string>
#include <vector>

namespace hstsim::io {

struct MeasuredIrregularity {
  std::string source;
  double start = 0, spacing = 0;                       // m
  std::vector<double> z_left, z_right, y_left, y_right;  // m
};

// Throws InputError "file:line:column: what" for an unreadable file, a row without five numbers,
// fewer than 4 rows, chainages not increasing at a constant spacing (to 1e-6 of it), an unknown unit.
MeasuredIrregularity readIrregularityFile(const std::string& path);

}  // namespace hstsim::io
