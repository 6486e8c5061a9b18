#pragma once
// The PLIC interface snapshots of a CFD run: out/vtk/interface.pvd indexes interface_<n>.vtp, VTK
// XML PolyData in ASCII as vof::write_interface_vtp writes it (Points, Polys connectivity and
// offsets, CellData "normal"): one polygon per interfacial cell, body-frame metres, with the unit
// normal of the cell's plane pointing out of the liquid.

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace sloshkit::cli::report {

struct SnapshotFile {
  double time = 0.0; ///< s
  std::filesystem::path path;
};

struct InterfaceSnapshot {
  double time = 0.0; ///< s
  std::vector<std::vector<Eigen::Vector3d>> polygons;
  std::vector<Eigen::Vector3d> normals; ///< one per polygon, unit, out of the liquid
};

/// The snapshots listed in a .pvd collection, in time order, paths resolved against its directory.
/// Throws std::invalid_argument naming the file when it cannot be read or lists nothing.
std::vector<SnapshotFile> read_snapshot_index(const std::filesystem::path& pvd);

/// One interface .vtp. Throws std::invalid_argument naming the file for a missing array, a count
/// that disagrees with the header or a non-number.
InterfaceSnapshot read_interface_snapshot(const SnapshotFile& file);

} // namespace sloshkit::cli::report
