// Result files (DESIGN.md §5): summary.json, metrics.csv, VTK frames with a .pvd series.
// Every file is written to a temporary name and renamed into place, so a reader never sees a
// half-written file under its final name.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "shizuku/measure.hpp"
#include "shizuku/world.hpp"

namespace shizuku::io {

/// Writes `content` to `path` atomically (temporary file in the same directory + rename).
void write_file_atomic(const std::string& path, const std::string& content);

/// metrics.csv: one row per output frame, header first.
class MetricsCsv {
 public:
  explicit MetricsCsv(const std::string& path);  ///< opens path + ".part"
  /// Continues a run: path + ".part" is rewritten with `text` (header and rows so far, as
  /// text() returned it when the checkpoint was taken) and rows are appended after it.
  MetricsCsv(const std::string& path, const std::string& text);
  void append(double time, std::int64_t step, const DropMetrics& m, int ift_particles,
              float max_density_error, float kinetic_energy);
  void finish();  ///< flushes and renames to the final name
  /// Everything written so far (header and rows), for checkpoints.
  const std::string& text() const { return text_; }

 private:
  void write(const std::string& s);
  std::string path_;
  std::ofstream out_;
  std::string text_;
};

/// The name of output frame `index` in frames/: fluid_NNNNNN.EXT, six digits or more
/// (`extension` without the dot: vtu, pov, obj, ply), so names sort in time order.
std::string frame_file_name(std::size_t index, const char* extension);
/// Whether `name` is one frame_file_name writes with `extension` (any of the four if null).
bool is_frame_file_name(const std::string& name, const char* extension = nullptr);

/// VTK XML (.vtu, binary appended raw data) frames plus a .pvd time series, for ParaView.
class VtkSeries {
 public:
  /// `dir` is the frames directory; `boundary.vtu` is written once by write_boundary().
  explicit VtkSeries(const std::string& dir);
  void write_boundary(const BoundaryParticles& b);
  /// Writes fluid_NNNNNN.vtu with position, velocity, density, pressure, ift flag,
  /// ift force, kinetic force and id, and updates fluid.pvd.
  void write_frame(const FluidParticles& f, double time);
  int frames() const { return static_cast<int>(times_.size()); }
  /// Frame times so far, and how a resumed run continues the series after them.
  const std::vector<double>& times() const { return times_; }
  void resume(std::vector<double> times) { times_ = std::move(times); }

 private:
  std::string dir_;
  std::vector<double> times_;
};

/// Writes one .vtu of points with named float/vector arrays (used by VtkSeries).
struct VtkArray {
  std::string name;
  int components = 1;       ///< 1 or 3
  std::vector<float> data;  ///< size = points * components
};
void write_vtu_points(const std::string& path, const std::vector<float>& xyz,
                      const std::vector<VtkArray>& arrays);

}  // namespace shizuku::io
