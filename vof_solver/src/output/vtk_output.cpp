// VTK XML ImageData and collection writers (VTK file formats, "XML File Formats", vtk.org).

#include "sloshkit/vof_solver/vtk_output.hpp"

#include <ostream>
#include <stdexcept>

namespace sloshkit::vof {

void write_fields_vti(std::ostream& out, const mesher::CutCellGrid& grid, const FluidState& state) {
  if (state.volume_fraction.size() != grid.cell_count() ||
      state.pressure.size() != grid.cell_count()) {
    throw std::invalid_argument("write_fields_vti: the state does not match the grid");
  }
  const Eigen::Vector3i& n = grid.cells;
  const std::streamsize precision = out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <ImageData WholeExtent=\"0 " << n.x() << " 0 " << n.y() << " 0 " << n.z()
      << "\" Origin=\"" << grid.origin.x() << " " << grid.origin.y() << " " << grid.origin.z()
      << "\" Spacing=\"" << grid.spacing << " " << grid.spacing << " " << grid.spacing << "\">\n"
      << "    <Piece Extent=\"0 " << n.x() << " 0 " << n.y() << " 0 " << n.z() << "\">\n"
      << "      <CellData Scalars=\"volume_fraction\" Vectors=\"velocity\">\n";
  auto scalar = [&](const char* name, const std::vector<double>& values) {
    out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (double v : values) {
      out << v << '\n';
    }
    out << "        </DataArray>\n";
  };
  scalar("volume_fraction", state.volume_fraction);
  scalar("pressure", state.pressure);
  scalar("open_volume_fraction", grid.open_volume_fraction);
  out << "        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      for (int i = 0; i < n.x(); ++i) {
        for (int d = 0; d < 3; ++d) {
          const Eigen::Vector3i up = Eigen::Vector3i(i, j, k) + Eigen::Vector3i::Unit(d);
          const std::vector<double>& u = state.face_velocity[static_cast<std::size_t>(d)];
          out << 0.5 * (u[grid.face_index(d, i, j, k)] +
                        u[grid.face_index(d, up.x(), up.y(), up.z())])
              << (d < 2 ? ' ' : '\n');
        }
      }
    }
  }
  out << "        </DataArray>\n      </CellData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
  out.precision(precision);
  if (!out) {
    throw std::runtime_error("write_fields_vti: the output stream failed");
  }
}

void write_pvd(std::ostream& out, const std::vector<PvdEntry>& entries) {
  const std::streamsize precision = out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const PvdEntry& entry : entries) {
    out << "    <DataSet timestep=\"" << entry.time << "\" part=\"0\" file=\"" << entry.file
        << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  out.precision(precision);
  if (!out) {
    throw std::runtime_error("write_pvd: the output stream failed");
  }
}

} // namespace sloshkit::vof
