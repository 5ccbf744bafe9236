#pragma once
// The line's sections from a plain CSV table (`line.sections_table`), so users can bring their
// own line. One header row naming the columns (any order; from, to, structure required), then
// one row per section; '#' starts a comment line; empty cells take the defaults.
//   from, to        m
//   structure       embankment | viaduct | tunnel
//   spans           viaduct: "N*L" and/or lengths separated by spaces, e.g. "24*32 2*24"
//   girder          viaduct: girder type file (relative to the table)
//   spectrum, seed, scale   the section's own irregularity (any of them given: it has one)
//   irregularity_file       a measured irregularity instead (relative to the table; with scale)
//   friction_scale  adhesion factor (default 1)
// Every error is file:line:column of the cell, with what was expected (InputError).
#include <filesystem>
#include <vector>

#include "subsystems/line/line_sections.hpp"

namespace hstsim::app {

std::vector<line::LineSection> readSectionsTable(const std::filesystem::path& file);

// A measured irregularity file (io/irregularity_reader.hpp: rows s z_left z_right y_left y_right)
// as the line's components; InputError file:line:column for a bad file.
line::TrackIrregularity readMeasuredIrregularity(const std::string& file);
// Every distinct measured file the sections name, read (for line::composeIrregularity).
std::vector<line::MeasuredField> readMeasuredFields(const std::vector<line::LineSection>& sections);

}  // namespace hstsim::app
