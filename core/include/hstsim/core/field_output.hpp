#pragma once
// Deformed-shape snapshots of a component for visualisation (ParaView, issue 19): a component
// that can draw itself is also a FieldSource. It describes its meshes once — points in their
// reference position and cells joining them — and, at each snapshot, the displacement of every
// point. The app records the displacements as ordinary result series (so restarts and crash
// consistency are those of every series) and io/ turns them into XDMF + HDF5 at the end of the
// run (io/xdmf_writer.hpp).
//
// Coordinates: the developed line — x the chainage, y to the left, z up (m). Curved lines are
// drawn straightened; every subsystem uses the same axes, so the meshes fit together.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace hstsim {

struct FieldMesh {
  enum class CellType { kLine, kQuad, kHexahedron };  // 2, 4, 8 points (VTK/XDMF node order)
  std::string name;            // "catenary": becomes fields/<name>/... in the results
  std::string description;
  CellType cell_type = CellType::kLine;
  std::vector<double> points;  // 3 per point, reference position (m)
  std::vector<int> cells;      // pointsPerCell() per cell, indices into the points

  std::size_t pointCount() const { return points.size() / 3; }
  int pointsPerCell() const { return cell_type == CellType::kLine ? 2 : cell_type == CellType::kQuad ? 4 : 8; }
  std::size_t cellCount() const { return cells.size() / static_cast<std::size_t>(pointsPerCell()); }
};

class FieldSource {
 public:
  virtual ~FieldSource() = default;
  // The meshes, in their reference position (called once, before the run).
  virtual std::vector<FieldMesh> fieldMeshes() const = 0;
  // Displacement of every point of mesh `mesh` at the current state, 3 per point (m), into
  // `out` (size 3 × pointCount()). Must not allocate.
  virtual void fieldDisplacement(std::size_t mesh, std::span<double> out) const = 0;
};

}  // namespace hstsim
