// Binary checkpoint of the fluid state; the layout is documented in checkpoint.hpp.

#include "sloshkit/vof_solver/checkpoint.hpp"

#include <array>
#include <cstring>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

constexpr std::array<char, 8> magic{'S', 'K', 'V', 'O', 'F', 'C', 'K', '\0'};

template <typename T> void put(std::ostream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <typename T> T get(std::istream& in, const char* what) {
  T value{};
  in.read(reinterpret_cast<char*>(&value), sizeof(T));
  if (!in) {
    throw std::runtime_error(std::string("read_checkpoint: truncated data while reading ") + what);
  }
  return value;
}

void put_array(std::ostream& out, const std::vector<double>& values) {
  put<std::uint64_t>(out, values.size());
  out.write(reinterpret_cast<const char*>(values.data()),
            static_cast<std::streamsize>(values.size() * sizeof(double)));
}
std::vector<double> get_array(std::istream& in, std::size_t expected, const char* what) {
  const auto count = get<std::uint64_t>(in, what);
  if (count != expected) {
    std::ostringstream message;
    message << "read_checkpoint: " << what << " has " << count << " entries, the grid needs "
            << expected;
    throw std::runtime_error(message.str());
  }
  std::vector<double> values(expected);
  in.read(reinterpret_cast<char*>(values.data()),
          static_cast<std::streamsize>(expected * sizeof(double)));
  if (!in) {
    throw std::runtime_error(std::string("read_checkpoint: truncated data in ") + what);
  }
  return values;
}

} // namespace

void write_checkpoint(std::ostream& out, const mesher::CutCellGrid& grid, const FluidState& state) {
  out.write(magic.data(), magic.size());
  put(out, checkpoint_version);
  for (int d = 0; d < 3; ++d) {
    put<std::int32_t>(out, grid.cells[d]);
  }
  put(out, grid.spacing);
  for (int d = 0; d < 3; ++d) {
    put(out, grid.origin[d]);
  }
  put(out, state.time);
  put<std::int64_t>(out, state.step_index);
  put_array(out, state.volume_fraction);
  put_array(out, state.pressure);
  for (const std::vector<double>& u : state.face_velocity) {
    put_array(out, u);
  }
  if (!out) {
    throw std::runtime_error("write_checkpoint: the output stream failed");
  }
}

FluidState read_checkpoint(std::istream& in, const mesher::CutCellGrid& grid) {
  std::array<char, 8> head{};
  in.read(head.data(), head.size());
  if (!in || head != magic) {
    throw std::runtime_error("read_checkpoint: not a sloshkit VOF checkpoint (bad magic)");
  }
  const auto version = get<std::uint32_t>(in, "version");
  if (version != checkpoint_version) {
    std::ostringstream message;
    message << "read_checkpoint: version " << version << ", this build reads version "
            << checkpoint_version;
    throw std::runtime_error(message.str());
  }
  bool same = true;
  for (int d = 0; d < 3; ++d) {
    same = same && get<std::int32_t>(in, "cells") == grid.cells[d];
  }
  same = same && get<double>(in, "spacing") == grid.spacing;
  for (int d = 0; d < 3; ++d) {
    same = same && get<double>(in, "origin") == grid.origin[d];
  }
  if (!same) {
    throw std::runtime_error("read_checkpoint: the checkpoint was written for a different grid "
                             "(cells, spacing or origin differ)");
  }
  FluidState state;
  state.time = get<double>(in, "time");
  state.step_index = get<std::int64_t>(in, "step index");
  state.volume_fraction = get_array(in, grid.cell_count(), "volume fraction");
  state.pressure = get_array(in, grid.cell_count(), "pressure");
  for (int d = 0; d < 3; ++d) {
    state.face_velocity[static_cast<std::size_t>(d)] =
        get_array(in, grid.face_count(d), "face velocity");
  }
  return state;
}

} // namespace sloshkit::vof
