// Result files (DESIGN.md §5): metrics.csv and VTK frames for ParaView.
//
// A run that dies half way must not leave a file that looks complete (DESIGN.md §4), so every
// file is written under a temporary name, synced, and renamed into place; rename() within one
// directory is atomic on POSIX, so a reader sees either the old file or the whole new one.

#include "shizuku/io/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace shizuku::io {
namespace {

[[noreturn]] void fail_io(const std::string& what, const std::string& path, int error) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(error));
}

/// Makes a closed file's data durable before it is renamed: without it a crash soon after the
/// rename can leave the final name pointing at an empty file on some file systems.
void fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail_io("cannot open", path, errno);
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0) fail_io("cannot sync", path, error);
}

void rename_into_place(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    fail_io("cannot rename " + from + " to", to, errno);
}

std::string formatted(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string join_path(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  // The pid keeps two processes writing the same result (e.g. parallel test runs) apart.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) fail_io("cannot create", tmp, errno);
  bool ok = std::fwrite(content.data(), 1, content.size(), file) == content.size() &&
            std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  int error = ok ? 0 : errno;
  if (std::fclose(file) != 0 && ok) {  // close can report a deferred write error
    ok = false;
    error = errno;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    fail_io("cannot write", path, error);
  }
  try {
    rename_into_place(tmp, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

// ---------------------------------------------------------------------------------------------
// metrics.csv
// ---------------------------------------------------------------------------------------------

namespace {
constexpr const char* kMetricsHeader =
    "time,step,particles,height,footprint_radius,volume,contact_angle,advancing_angle,"
    "receding_angle,centroid_x,centroid_y,centroid_z,velocity_x,velocity_y,velocity_z,"
    "ift_particles,max_density_error,kinetic_energy,young_laplace_angle\n";
}  // namespace

MetricsCsv::MetricsCsv(const std::string& path) : MetricsCsv(path, kMetricsHeader) {}

MetricsCsv::MetricsCsv(const std::string& path, const std::string& text) : path_(path) {
  // Rows go to path.part as they come, so a crashed run still leaves its history for
  // inspection, under a name that does not pass for a finished result.
  const std::string part = path_ + ".part";
  out_.open(part, std::ios::out | std::ios::trunc);
  if (!out_) fail_io("cannot create", part, errno);
  write(text);
}

void MetricsCsv::write(const std::string& s) {
  out_ << s;
  text_ += s;
  out_.flush();  // one row per output frame: cheap, and lets a watcher follow the run
  if (!out_) fail_io("cannot write", path_ + ".part", errno);
}

void MetricsCsv::append(double time, std::int64_t step, const DropMetrics& m, int ift_particles,
                        float max_density_error, float kinetic_energy) {
  if (!out_.is_open()) throw std::logic_error("MetricsCsv::append after finish(): " + path_);
  // %.9g round-trips a float exactly; time is a double but 9 digits resolve any output interval.
  auto g = [](double v) { return formatted("%.9g", v); };
  std::ostringstream row;
  row << g(time) << ',' << step << ',' << m.particles << ',' << g(m.height) << ','
      << g(m.footprint_radius) << ',' << g(m.volume) << ',' << g(m.contact_angle) << ','
      << g(m.advancing_angle) << ',' << g(m.receding_angle) << ',' << g(m.centroid.x) << ','
      << g(m.centroid.y) << ',' << g(m.centroid.z) << ',' << g(m.centroid_velocity.x) << ','
      << g(m.centroid_velocity.y) << ',' << g(m.centroid_velocity.z) << ',' << ift_particles << ','
      << g(max_density_error) << ',' << g(kinetic_energy) << ',' << g(m.young_laplace_angle)
      << '\n';
  write(row.str());
}

void MetricsCsv::finish() {
  if (!out_.is_open()) return;
  const std::string part = path_ + ".part";
  out_.close();
  if (!out_) fail_io("cannot write", part, errno);
  fsync_path(part);
  rename_into_place(part, path_);
}

// ---------------------------------------------------------------------------------------------
// VTK XML unstructured grid (.vtu) with raw appended binary data
// ---------------------------------------------------------------------------------------------

// The appended block is raw memory and the header declares LittleEndian.
static_assert(std::endian::native == std::endian::little,
              "write_vtu_points writes native byte order and declares it LittleEndian");

void write_vtu_points(const std::string& path, const std::vector<float>& xyz,
                      const std::vector<VtkArray>& arrays) {
  if (xyz.size() % 3 != 0) {
    throw std::invalid_argument(path + ": point coordinates are not a multiple of 3");
  }
  const std::size_t n = xyz.size() / 3;
  for (const VtkArray& a : arrays) {
    if (a.components != 1 && a.components != 3) {
      throw std::invalid_argument(path + ": array " + a.name + " must have 1 or 3 components");
    }
    if (a.data.size() != n * static_cast<std::size_t>(a.components)) {
      throw std::invalid_argument(path + ": array " + a.name + " has " +
                                  std::to_string(a.data.size()) + " values for " +
                                  std::to_string(n) + " points");
    }
  }

  // Every particle is a VTK_VERTEX cell so that ParaView shows the points without a filter.
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  const std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX

  // Appended data: for each array a UInt64 byte count (header_type) followed by the bytes.
  // The XML refers to each block by its offset from the first byte after the '_' marker.
  std::string appended;
  auto data_array = [&](const char* type, const std::string& name, int components, const void* data,
                        std::size_t bytes) {
    const std::string offset = std::to_string(appended.size());
    const std::uint64_t count = bytes;
    appended.append(reinterpret_cast<const char*>(&count), sizeof count);
    appended.append(static_cast<const char*>(data), bytes);
    return "        <DataArray type=\"" + std::string(type) + "\" Name=\"" + name +
           "\" NumberOfComponents=\"" + std::to_string(components) +
           "\" format=\"appended\" offset=\"" + offset + "\"/>\n";
  };
  std::string xml_point_data;
  for (const VtkArray& a : arrays) {
    xml_point_data +=
        data_array("Float32", a.name, a.components, a.data.data(), a.data.size() * sizeof(float));
  }
  const std::string xml_points =
      data_array("Float32", "Points", 3, xyz.data(), xyz.size() * sizeof(float));
  // Separate statements: data_array appends, and the operands of + are unsequenced.
  std::string xml_cells =
      data_array("Int64", "connectivity", 1, connectivity.data(), n * sizeof(std::int64_t));
  xml_cells += data_array("Int64", "offsets", 1, offsets.data(), n * sizeof(std::int64_t));
  xml_cells += data_array("UInt8", "types", 1, types.data(), n);

  const std::string count = std::to_string(n);
  // The XML is laid out like the file it writes.
  // clang-format off
  std::string file =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n"
      "    <Piece NumberOfPoints=\"" + count + "\" NumberOfCells=\"" + count + "\">\n"
      "      <PointData>\n" + xml_point_data + "      </PointData>\n"
      "      <Points>\n" + xml_points + "      </Points>\n"
      "      <Cells>\n" + xml_cells + "      </Cells>\n"
      "    </Piece>\n"
      "  </UnstructuredGrid>\n"
      "  <AppendedData encoding=\"raw\">\n   _";
  // clang-format on
  file += appended;
  file += "\n  </AppendedData>\n</VTKFile>\n";
  write_file_atomic(path, file);
}

namespace {

void check_size(std::size_t size, std::size_t n, const char* name) {
  // A field the core has not sized would otherwise be read out of bounds or silently padded.
  if (size != n) {
    throw std::invalid_argument(std::string("VTK export: particle field ") + name + " has " +
                                std::to_string(size) + " values for " + std::to_string(n) +
                                " particles");
  }
}

/// Interleaves three component arrays into xyz triples.
std::vector<float> interleave(const std::vector<float>& a, const std::vector<float>& b,
                              const std::vector<float>& c, std::size_t n, const char* name) {
  check_size(a.size(), n, name);
  check_size(b.size(), n, name);
  check_size(c.size(), n, name);
  std::vector<float> out(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out[3 * i] = a[i];
    out[3 * i + 1] = b[i];
    out[3 * i + 2] = c[i];
  }
  return out;
}

/// One float per particle from any arithmetic field (VTK arrays here are all Float32).
template <typename T>
std::vector<float> scalar(const std::vector<T>& values, std::size_t n, const char* name) {
  check_size(values.size(), n, name);
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(values[i]);
  return out;
}

/// 0/1 per particle from one ParticleFlag bit.
std::vector<float> flag(const std::vector<std::uint8_t>& flags, std::uint8_t bit, std::size_t n,
                        const char* name) {
  check_size(flags.size(), n, name);
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = (flags[i] & bit) ? 1.0f : 0.0f;
  return out;
}

}  // namespace

VtkSeries::VtkSeries(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir_ + ": " + ec.message());
}

void VtkSeries::write_boundary(const BoundaryParticles& b) {
  const std::size_t n = b.size();
  write_vtu_points(join_path(dir_, "boundary.vtu"), interleave(b.x, b.y, b.z, n, "position"),
                   {{"normal", 3, interleave(b.nx, b.ny, b.nz, n, "normal")},
                    {"psi", 1, scalar(b.psi, n, "psi")},
                    {"solid", 1, scalar(b.solid, n, "solid")}});
}

std::string frame_file_name(std::size_t index, const char* extension) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%06zu", index);
  return std::string("fluid_") + digits + "." + extension;
}

bool is_frame_file_name(const std::string& name, const char* extension) {
  const std::size_t dot = name.rfind('.');  // fluid_NNNNNN.ext, six digits or more
  if (!name.starts_with("fluid_") || dot == std::string::npos || dot < 12) return false;
  if (!std::all_of(name.begin() + 6, name.begin() + std::ptrdiff_t(dot),
                   [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  const std::string ext = name.substr(dot + 1);
  if (extension) return ext == extension;
  return ext == "vtu" || ext == "pov" || ext == "obj" || ext == "ply";
}

void VtkSeries::write_frame(const FluidParticles& f, double time) {
  const std::size_t n = f.size();
  const std::string name = frame_file_name(times_.size(), "vtu");
  // Float32 holds ids and neighbour counts exactly up to 2^24 (16.7 million particles).
  write_vtu_points(join_path(dir_, name), interleave(f.x, f.y, f.z, n, "position"),
                   {{"velocity", 3, interleave(f.vx, f.vy, f.vz, n, "velocity")},
                    {"density", 1, scalar(f.density, n, "density")},
                    {"pressure", 1, scalar(f.pressure, n, "pressure")},
                    {"ift", 1, flag(f.flags, kReceivesIft, n, "flags")},
                    {"near_solid", 1, flag(f.flags, kNearSolid, n, "flags")},
                    {"neighbours", 1, scalar(f.neighbours, n, "neighbours")},
                    {"ift_force", 3, interleave(f.fift_x, f.fift_y, f.fift_z, n, "ift_force")},
                    {"kinetic_force", 3, interleave(f.fca_x, f.fca_y, f.fca_z, n, "kinetic_force")},
                    {"id", 1, scalar(f.id, n, "id")}});
  times_.push_back(time);

  // The collection is rewritten whole after each frame, so it always lists exactly the frames
  // that exist and ParaView can open a run that is still going (or died).
  std::string pvd =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <Collection>\n";
  for (std::size_t i = 0; i < times_.size(); ++i) {
    pvd += "    <DataSet timestep=\"" + formatted("%.9g", times_[i]) +
           "\" group=\"\" part=\"0\" file=\"" + frame_file_name(i, "vtu") + "\"/>\n";
  }
  pvd += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(join_path(dir_, "fluid.pvd"), pvd);
}

}  // namespace shizuku::io
