#pragma once
// ParaView output (issue 19): the deformed-shape snapshots a run recorded (output.fields; core
// field_output.hpp) turned into XDMF + HDF5. For every mesh <m> the results file holds the tables
// fields/<m>/points (reference positions, N × 3) and fields/<m>/cells (point indices per cell)
// and the series fields/<m>/displacement (time, then 3 N displacements per row). writeXdmf writes
//   <dir>/fields.h5          /<m>/cells (int), /<m>/step_<i>/points (deformed, N × 3) and
//                            /<m>/step_<i>/displacement (N × 3), with the time as an attribute,
//   <dir>/fields_<m>.xdmf    one temporal collection of uniform grids per mesh (XDMF 3), one grid
//                            per snapshot: its geometry the deformed points, the displacement a
//                            node vector attribute.
// Each step is its own dataset (no hyperslabs) so that every XDMF reader takes it (ParaView's,
// VTK's and meshio's). Both files are written under temporary names and renamed, so an existing
// pair is replaced whole or not at all. Returns the XDMF files written (none when the run
// recorded no fields). IoError naming the file on failure.
#include <filesystem>
#include <vector>

namespace hstsim::io {

std::vector<std::filesystem::path> writeXdmf(const std::filesystem::path& results, const std::filesystem::path& dir);

}  // namespace hstsim::io
