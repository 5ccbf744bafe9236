#include "hstsim/io/xdmf_writer.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "hstsim/core/error.hpp"
#include "hstsim/io/hdf5_util.hpp"
#include "hstsim/io/results_file.hpp"

namespace hstsim::io {

namespace fs = std::filesystem;
using h5::check;
using h5::Handle;
using h5::Where;

namespace {

struct Mesh {
  std::string name;
  Eigen::MatrixXd points, cells, displacement;  // N × 3, M × k, rows × (1 + 3N)
};

Handle createGroup(hid_t loc, const std::string& name, const Where& w) {
  return Handle(check(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "cannot create group", Where{w.file, name}), H5Gclose);
}

template <class T>
void writeMatrix(hid_t loc, const std::string& name, hid_t type, const T* data, std::size_t rows, std::size_t cols, const Where& w) {
  const std::array<hsize_t, 2> d{rows, cols};
  const Handle space = h5::dataspace(d, w);
  const Handle ds(check(H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "cannot create dataset", Where{w.file, name}),
                  H5Dclose);
  check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "cannot write dataset", Where{w.file, name});
}

const char* topology(int per_cell) {
  switch (per_cell) {
    case 2: return "Polyline";
    case 4: return "Quadrilateral";
    case 8: return "Hexahedron";
  }
  return nullptr;
}

}  // namespace

std::vector<fs::path> writeXdmf(const fs::path& results, const fs::path& dir) {
  std::vector<Mesh> meshes;
  {
    const ResultsReader r(results);
    // Meshes: the series fields/<m>/displacement_0 (further blocks _1, _2, … hold the next points).
    const std::string prefix = "fields/", suffix = "/displacement_0";
    const std::vector<std::string> paths = r.seriesPaths();
    for (const std::string& p : paths) {
      if (p.rfind(prefix, 0) != 0 || p.size() <= prefix.size() + suffix.size() || p.compare(p.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      Mesh m;
      m.name = p.substr(prefix.size(), p.size() - prefix.size() - suffix.size());
      m.points = r.read(prefix + m.name + "/points");
      m.cells = r.read(prefix + m.name + "/cells");
      m.displacement = r.read(p);
      for (int b = 1;; ++b) {
        const std::string block = prefix + m.name + "/displacement_" + std::to_string(b);
        if (std::find(paths.begin(), paths.end(), block) == paths.end()) break;
        const Eigen::MatrixXd more = r.read(block);
        if (more.rows() != m.displacement.rows()) throw IoError(results.string() + ": " + block + " has another row count than " + p);
        Eigen::MatrixXd joined(m.displacement.rows(), m.displacement.cols() + more.cols() - 1);
        joined << m.displacement, more.rightCols(more.cols() - 1);
        m.displacement = std::move(joined);
      }
      if (m.points.cols() != 3 || m.displacement.cols() != 1 + 3 * m.points.rows() || !topology(static_cast<int>(m.cells.cols())))
        throw IoError(results.string() + ": fields/" + m.name + ": points, cells and displacement do not fit together");
      meshes.push_back(std::move(m));
    }
  }
  std::vector<fs::path> written;
  if (meshes.empty()) return written;

  h5::init();
  const fs::path h5_final = dir / "fields.h5", h5_tmp = dir / "fields.h5.tmp";
  {
    const Where w{h5_tmp};
    const Handle file(check(H5Fcreate(h5_tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "cannot create file", w), H5Fclose);
    for (const Mesh& m : meshes) {
      const Handle g = createGroup(file, m.name, w);
      const auto nc = static_cast<std::size_t>(m.cells.rows()), k = static_cast<std::size_t>(m.cells.cols());
      std::vector<int> cells(nc * k);
      for (std::size_t i = 0; i < nc; ++i)
        for (std::size_t j = 0; j < k; ++j) cells[i * k + j] = static_cast<int>(m.cells(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      writeMatrix(g, "cells", H5T_NATIVE_INT, cells.data(), nc, k, w);
      const auto n = static_cast<std::size_t>(m.points.rows());
      std::vector<double> pts(3 * n), disp(3 * n);
      for (Eigen::Index s = 0; s < m.displacement.rows(); ++s) {
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t c = 0; c < 3; ++c) {
            disp[3 * i + c] = m.displacement(s, static_cast<Eigen::Index>(1 + 3 * i + c));
            pts[3 * i + c] = m.points(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) + disp[3 * i + c];
          }
        const Handle step = createGroup(g, "step_" + std::to_string(s), w);
        h5::writeAttribute(step, "time", m.displacement(s, 0), w);
        writeMatrix(step, "points", H5T_NATIVE_DOUBLE, pts.data(), n, 3, w);
        writeMatrix(step, "displacement", H5T_NATIVE_DOUBLE, disp.data(), n, 3, w);
      }
    }
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "cannot flush file", w);
  }
  fs::rename(h5_tmp, h5_final);

  for (const Mesh& m : meshes) {
    const auto n = m.points.rows(), nc = m.cells.rows(), k = m.cells.cols();
    std::ostringstream x;
    x.precision(17);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      << "    <Grid Name=\"" << m.name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (Eigen::Index s = 0; s < m.displacement.rows(); ++s) {
      const std::string step = "fields.h5:/" + m.name + "/step_" + std::to_string(s);
      x << "      <Grid Name=\"" << m.name << "_" << s << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << m.displacement(s, 0) << "\" />\n"
        << "        <Topology TopologyType=\"" << topology(static_cast<int>(k)) << "\" NumberOfElements=\"" << nc << "\""
        << (k == 2 ? " NodesPerElement=\"2\"" : "") << ">\n"
        << "          <DataItem Dimensions=\"" << nc << " " << k << "\" NumberType=\"Int\" Format=\"HDF\">fields.h5:/" << m.name << "/cells</DataItem>\n"
        << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n"
        << "          <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << step << "/points</DataItem>\n"
        << "        </Geometry>\n"
        << "        <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << "          <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << step << "/displacement</DataItem>\n"
        << "        </Attribute>\n"
        << "      </Grid>\n";
    }
    x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    const fs::path final_path = dir / ("fields_" + m.name + ".xdmf"), tmp = dir / ("fields_" + m.name + ".xdmf.tmp");
    {
      std::ofstream f(tmp, std::ios::binary);
      f << x.str();
      if (!f) throw IoError(tmp.string() + ": cannot write");
    }
    fs::rename(tmp, final_path);
    written.push_back(final_path);
  }
  return written;
}

}  // namespace hstsim::io
