// The per-instant outputs of `slosh run` streamed to their files (record_streams.hpp).
#include "record_streams.hpp"

#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/coupling/sensors.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iomanip>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace sloshkit::cli {

namespace fs = std::filesystem;

namespace {

std::string header_of(const std::function<void(std::ostream&)>& write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

/// FNV-1a of the first `bytes` bytes of `path`; false when the file holds fewer.
bool checksum_of_prefix(const fs::path& path, std::uintmax_t bytes, Fnv1a64& hash) {
  std::ifstream in(path, std::ios::binary);
  std::string chunk(1 << 20, '\0');
  while (bytes > 0 && in) {
    const std::uintmax_t wanted = std::min<std::uintmax_t>(bytes, chunk.size());
    in.read(chunk.data(), static_cast<std::streamsize>(wanted));
    const auto got = static_cast<std::size_t>(in.gcount());
    hash.add(chunk.substr(0, got));
    bytes -= got;
  }
  return bytes == 0;
}

/// Why the file `path` cannot continue from `mark` ("" when it can, `hash` then holding the
/// FNV-1a of its first mark.bytes bytes): shorter, or changed.
std::string prefix_problem(const fs::path& path, const StreamMark& mark, Fnv1a64& hash) {
  std::error_code error;
  hash = Fnv1a64{};
  if (!checksum_of_prefix(path, mark.bytes, hash)) {
    const std::uintmax_t size = fs::file_size(path, error);
    return path.string() + " holds " + std::to_string(error ? 0 : size) +
           " bytes, fewer than the " + std::to_string(mark.bytes) +
           " recorded up to the checkpoint (truncated)";
  }
  if (hash.hex() != mark.checksum) {
    return path.string() + ": its first " + std::to_string(mark.bytes) + " bytes have checksum " +
           hash.hex() + ", the checkpoint recorded " + mark.checksum + " (edited)";
  }
  return "";
}

} // namespace

RecordStreams::RecordStreams(fs::path directory, const CaseSimulation& built)
    : directory_(std::move(directory)), partial_(directory_ / ".partial") {
  const auto add = [&](std::string name, const std::function<void(std::ostream&)>& header,
                       std::function<void(std::ostream&, const coupling::RunRecords&)> rows,
                       std::function<long(const coupling::RunRecords&)> count) {
    auto stream = std::make_unique<Stream>();
    stream->name = std::move(name);
    stream->header = header_of(header);
    stream->rows = std::move(rows);
    stream->count = std::move(count);
    stream->path = partial_ / stream->name;
    streams_.push_back(std::move(stream));
  };
  add(
      kHistoryFile, [](std::ostream& out) { coupling::write_history_csv_header(out); },
      [](std::ostream& out, const coupling::RunRecords& r) {
        coupling::write_history_csv_rows(out, r.history);
      },
      [](const coupling::RunRecords& r) { return static_cast<long>(r.history.size()); });
  if (built.simulation->plant().independent_loads()) {
    add(
        kIndependentLoadsFile,
        [](std::ostream& out) { coupling::write_independent_loads_csv_header(out); },
        [](std::ostream& out, const coupling::RunRecords& r) {
          coupling::write_independent_loads_csv_rows(out, r.history);
        },
        [](const coupling::RunRecords& r) {
          return static_cast<long>(std::count_if(
              r.history.begin(), r.history.end(),
              [](const coupling::HistoryRow& row) { return row.independent_loads.has_value(); }));
        });
  }
  // The first gyro and accelerometer are the case's (case_simulation.cpp builds one of each).
  add(
      "sensors/gyro.csv",
      [](std::ostream& out) { coupling::write_sensor_csv_header(out, "omega", "rad/s"); },
      [](std::ostream& out, const coupling::RunRecords& r) {
        coupling::write_sensor_csv_rows(out, r.gyros.at(0));
      },
      [](const coupling::RunRecords& r) { return static_cast<long>(r.gyros.at(0).size()); });
  add(
      "sensors/accelerometer.csv",
      [](std::ostream& out) { coupling::write_sensor_csv_header(out, "specific_force", "m/s^2"); },
      [](std::ostream& out, const coupling::RunRecords& r) {
        coupling::write_sensor_csv_rows(out, r.accelerometers.at(0));
      },
      [](const coupling::RunRecords& r) {
        return static_cast<long>(r.accelerometers.at(0).size());
      });
  if (!built.pad_names.empty()) {
    const std::vector<std::string> names = built.pad_names;
    add(
        "pads.csv", [names](std::ostream& out) { coupling::write_pad_csv_header(out, names); },
        [pads = names.size()](std::ostream& out, const coupling::RunRecords& r) {
          coupling::write_pad_csv_rows(out, r.pad_history, pads);
        },
        [](const coupling::RunRecords& r) { return static_cast<long>(r.pad_history.size()); });
    add(
        "sensors/pads.csv",
        [names](std::ostream& out) { coupling::write_pad_csv_header(out, names); },
        [pads = names.size()](std::ostream& out, const coupling::RunRecords& r) {
          coupling::write_pad_csv_rows(out, r.pad_sensors.at(0), pads);
        },
        [](const coupling::RunRecords& r) {
          return static_cast<long>(r.pad_sensors.at(0).size());
        });
  }
  buffer_ << std::setprecision(17);
}

RecordStreams::~RecordStreams() {
  if (!referenced_) {
    for (const auto& stream : streams_) {
      stream->file.close();
    }
    std::error_code ignored;
    fs::remove_all(partial_, ignored);
  }
}

void RecordStreams::open(Stream& stream, std::ios::openmode mode) {
  std::error_code error;
  fs::create_directories(stream.path.parent_path(), error);
  stream.file.open(stream.path, std::ios::binary | mode);
  if (error || !stream.file) {
    throw std::runtime_error("cannot create " + stream.path.string() + ": " +
                             (error ? error.message() : std::string(std::strerror(errno))));
  }
}

void RecordStreams::start() {
  std::error_code ignored;
  fs::remove_all(partial_, ignored); // the files of an earlier run, maybe of another plant
  for (const auto& stream : streams_) {
    open(*stream, std::ios::trunc);
    stream->checksum = Fnv1a64{};
    stream->mark = {stream->name, 0, 0, {}};
    write(*stream, stream->header);
  }
}

void RecordStreams::resume(const std::vector<StreamMark>& marks) {
  referenced_ = true; // the checkpoint refers to the files, whatever happens to this run
  for (const auto& stream : streams_) {
    const StreamMark* mark = nullptr;
    for (const StreamMark& m : marks) {
      mark = m.name == stream->name ? &m : mark;
    }
    if (mark == nullptr) {
      throw InputError("--restart: the checkpoint has no mark for " + stream->name +
                       "; run without --restart to start over");
    }
    // The partial file, else (after a finished run, or when a later run cut the partial file
    // short) the published one, copied back: the first whose first bytes match the mark.
    const fs::path published = directory_ / stream->name;
    // Of the existing candidates that do not match, the first one's problem is reported.
    std::string problem = "neither " + stream->path.string() + " nor " + published.string() +
                          " exists (the records up to the checkpoint)";
    bool existing = false;
    Fnv1a64 hash;
    fs::path source;
    std::error_code error;
    for (const fs::path& candidate : {stream->path, published}) {
      if (!fs::exists(candidate, error)) {
        continue;
      }
      const std::string why = prefix_problem(candidate, *mark, hash);
      if (why.empty()) {
        source = candidate;
        break;
      }
      problem = existing ? problem : why;
      existing = true;
    }
    if (source.empty()) {
      throw InputError("--restart: " + problem + "; run without --restart to start over");
    }
    if (source != stream->path) {
      fs::create_directories(stream->path.parent_path(), error);
      fs::copy_file(published, stream->path, fs::copy_options::overwrite_existing, error);
      if (error) {
        throw std::runtime_error("cannot copy " + published.string() + " to " +
                                 stream->path.string() + ": " + error.message());
      }
    }
    // The rows appended after the checkpoint (by a run killed later) are recorded again.
    fs::resize_file(stream->path, mark->bytes, error);
    if (error) {
      throw std::runtime_error("cannot cut " + stream->path.string() +
                               " back to the checkpoint: " + error.message());
    }
    open(*stream, std::ios::app);
    stream->checksum = hash;
    stream->mark = *mark;
  }
}

void RecordStreams::write(Stream& stream, const std::string& bytes) {
  stream.file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!stream.file) {
    throw std::runtime_error("cannot write " + stream.path.string() + ": " + std::strerror(errno));
  }
  stream.checksum.add(bytes);
  stream.mark.bytes += bytes.size();
}

void RecordStreams::append(const coupling::RunRecords& records) {
  for (const auto& stream : streams_) {
    const long rows = stream->count(records);
    if (rows == 0) {
      continue;
    }
    buffer_.str({});
    stream->rows(buffer_, records);
    write(*stream, buffer_.str());
    stream->mark.rows += rows;
  }
}

std::vector<StreamMark> RecordStreams::flush() {
  std::vector<StreamMark> marks;
  for (const auto& stream : streams_) {
    stream->file.flush();
    if (!stream->file) {
      throw std::runtime_error("cannot write " + stream->path.string() + ": " +
                               std::strerror(errno));
    }
    stream->mark.checksum = stream->checksum.hex();
    marks.push_back(stream->mark);
  }
  referenced_ = true;
  return marks;
}

void RecordStreams::stage(OutputFiles& files) {
  for (const auto& stream : streams_) {
    stream->file.close();
    if (stream->file.fail()) {
      throw std::runtime_error("cannot write " + stream->path.string() + ": " +
                               std::strerror(errno));
    }
    files.stage_file(stream->name, stream->path);
  }
}

} // namespace sloshkit::cli
