// The PLIC interface as VTK XML PolyData (VTK file formats, "PolyData" XML: Points, Polys with
// connectivity and offsets, CellData), ASCII, one polygon per interfacial cell, coordinates in
// metres: x = origin + h ((i, j, k) + xi) for the polygon's cell-local vertices xi.

#include "sloshkit/vof_solver/plic.hpp"

#include <ios>
#include <ostream>

namespace sloshkit::vof {

void write_interface_vtp(std::ostream& out, const mesher::CutCellGrid& grid,
                         const std::vector<double>& c) {
  const std::vector<InterfacePlane> planes = reconstruct_interface(grid, c);
  std::vector<std::vector<Eigen::Vector3d>> polygons;
  std::vector<double> fraction;
  std::vector<Eigen::Vector3d> normal;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        std::vector<Eigen::Vector3d> polygon = plane_polygon(planes[n]);
        if (polygon.empty()) {
          continue;
        }
        const Eigen::Vector3d corner = grid.origin + grid.spacing * Eigen::Vector3d(i, j, k);
        for (Eigen::Vector3d& p : polygon) {
          p = corner + grid.spacing * p;
        }
        polygons.push_back(std::move(polygon));
        fraction.push_back(c[n]);
        normal.push_back(planes[n].normal.normalized());
      }
    }
  }
  std::size_t point_count = 0;
  for (const auto& polygon : polygons) {
    point_count += polygon.size();
  }
  const std::streamsize old_precision = out.precision(12);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n"
      << "<Piece NumberOfPoints=\"" << point_count << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      << "NumberOfStrips=\"0\" NumberOfPolys=\"" << polygons.size() << "\">\n"
      << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& polygon : polygons) {
    for (const Eigen::Vector3d& p : polygon) {
      out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  }
  out << "</DataArray>\n</Points>\n<Polys>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t next = 0;
  for (const auto& polygon : polygons) {
    for (std::size_t v = 0; v < polygon.size(); ++v) {
      out << next++ << (v + 1 < polygon.size() ? ' ' : '\n');
    }
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const auto& polygon : polygons) {
    offset += polygon.size();
    out << offset << '\n';
  }
  out << "</DataArray>\n</Polys>\n<CellData Scalars=\"volume_fraction\" Normals=\"normal\">\n"
      << "<DataArray type=\"Float64\" Name=\"volume_fraction\" format=\"ascii\">\n";
  for (const double value : fraction) {
    out << value << '\n';
  }
  out << "</DataArray>\n"
      << "<DataArray type=\"Float64\" Name=\"normal\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Eigen::Vector3d& m : normal) {
    out << m.x() << ' ' << m.y() << ' ' << m.z() << '\n';
  }
  out << "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  out.precision(old_precision);
}

} // namespace sloshkit::vof
