// Reading the interface snapshots (see interface_snapshots.hpp). The reader knows exactly the
// layout vof::write_interface_vtp writes (ASCII DataArrays named connectivity, offsets, normal,
// the first DataArray after <Points> holding the coordinates); it is not a general VTK reader.
#include "report/interface_snapshots.hpp"

#include "batch/file_text.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace sloshkit::cli::report {
namespace fs = std::filesystem;

namespace {

// The value of attribute `name` in the element text `element` ("" when absent).
std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = element.find(key);
  if (at == std::string::npos) {
    return "";
  }
  const auto begin = at + key.size();
  return element.substr(begin, element.find('"', begin) - begin);
}

// The numbers of the DataArray whose opening tag starts at or after `from` and contains `marker`.
std::vector<double> data_array(const std::string& xml, const std::string& marker, std::size_t from,
                               const fs::path& file) {
  std::size_t tag = xml.find("<DataArray", from);
  while (tag != std::string::npos && marker.size() > 0 &&
         xml.substr(tag, xml.find('>', tag) - tag).find(marker) == std::string::npos) {
    tag = xml.find("<DataArray", tag + 1);
  }
  if (tag == std::string::npos) {
    throw std::invalid_argument(file.string() + ": no DataArray " + marker +
                                " (expected the interface PolyData of slosh run)");
  }
  const auto begin = xml.find('>', tag) + 1;
  const auto end = xml.find("</DataArray>", begin);
  std::istringstream text(xml.substr(begin, end - begin));
  std::vector<double> values;
  double value = 0.0;
  while (text >> value) {
    values.push_back(value);
  }
  if (!text.eof()) {
    throw std::invalid_argument(file.string() + ": DataArray " + marker + " holds a non-number");
  }
  return values;
}

std::size_t count_attribute(const std::string& xml, const char* name, const fs::path& file) {
  const auto piece = xml.find("<Piece");
  const std::string value = piece == std::string::npos
                                ? ""
                                : attribute(xml.substr(piece, xml.find('>', piece) - piece), name);
  if (value.empty()) {
    throw std::invalid_argument(file.string() + ": no <Piece " + name + "=...>");
  }
  return static_cast<std::size_t>(std::stoull(value));
}

} // namespace

std::vector<SnapshotFile> read_snapshot_index(const fs::path& pvd) {
  std::string xml;
  try {
    xml = batch::read_file(pvd);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  std::vector<SnapshotFile> files;
  for (std::size_t at = xml.find("<DataSet"); at != std::string::npos;
       at = xml.find("<DataSet", at + 1)) {
    const std::string element = xml.substr(at, xml.find('>', at) - at);
    const std::string time = attribute(element, "timestep");
    const std::string file = attribute(element, "file");
    if (time.empty() || file.empty()) {
      throw std::invalid_argument(pvd.string() + ": a DataSet without timestep or file");
    }
    files.push_back({std::stod(time), pvd.parent_path() / file});
  }
  if (files.empty()) {
    throw std::invalid_argument(pvd.string() + ": lists no snapshots");
  }
  std::stable_sort(files.begin(), files.end(),
                   [](const SnapshotFile& a, const SnapshotFile& b) { return a.time < b.time; });
  return files;
}

InterfaceSnapshot read_interface_snapshot(const SnapshotFile& file) {
  std::string xml;
  try {
    xml = batch::read_file(file.path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  const std::size_t point_count = count_attribute(xml, "NumberOfPoints", file.path);
  const std::size_t polygon_count = count_attribute(xml, "NumberOfPolys", file.path);
  const auto points_section = xml.find("<Points>");
  if (points_section == std::string::npos) {
    throw std::invalid_argument(file.path.string() + ": no <Points>");
  }
  const std::vector<double> points = data_array(xml, "", points_section, file.path);
  const std::vector<double> connectivity = data_array(xml, "Name=\"connectivity\"", 0, file.path);
  const std::vector<double> offsets = data_array(xml, "Name=\"offsets\"", 0, file.path);
  const std::vector<double> normals = data_array(xml, "Name=\"normal\"", 0, file.path);
  if (points.size() != 3 * point_count || offsets.size() != polygon_count ||
      normals.size() != 3 * polygon_count ||
      (polygon_count > 0 && offsets.back() != static_cast<double>(connectivity.size()))) {
    throw std::invalid_argument(file.path.string() + ": array sizes disagree with the " +
                                std::to_string(point_count) + " points and " +
                                std::to_string(polygon_count) + " polygons of its header");
  }
  InterfaceSnapshot snapshot;
  snapshot.time = file.time;
  std::size_t begin = 0;
  for (std::size_t p = 0; p < polygon_count; ++p) {
    const auto end = static_cast<std::size_t>(offsets[p]);
    std::vector<Eigen::Vector3d> polygon;
    for (std::size_t v = begin; v < end && v < connectivity.size(); ++v) {
      const auto index = static_cast<std::size_t>(connectivity[v]);
      if (index >= point_count) {
        throw std::invalid_argument(file.path.string() + ": connectivity names point " +
                                    std::to_string(index) + " of " + std::to_string(point_count));
      }
      polygon.emplace_back(points[3 * index], points[3 * index + 1], points[3 * index + 2]);
    }
    begin = end;
    snapshot.polygons.push_back(std::move(polygon));
    snapshot.normals.emplace_back(normals[3 * p], normals[3 * p + 1], normals[3 * p + 2]);
  }
  return snapshot;
}

} // namespace sloshkit::cli::report
