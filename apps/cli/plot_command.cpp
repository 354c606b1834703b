// `shizuku plot RUN_DIR`: gnuplot PNGs of metrics.csv — angles.png (advancing, receding and
// static contact angle over time) and shape.png (height and footprint radius over time).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "commands.hpp"
#include "shizuku/io/results.hpp"
#include "tools.hpp"

namespace shizuku::cli {

namespace fs = std::filesystem;

namespace {

/// A gnuplot single-quoted string ('' stands for a quote).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

int plot_command(const PlotOptions& opt) {
  const fs::path csv = fs::path(opt.run) / "metrics.csv";
  std::ifstream in(csv);
  std::string header;
  if (!in || !std::getline(in, header)) {
    std::fprintf(stderr, "shizuku: %s: cannot read (expected the metrics.csv of a finished run)\n",
                 csv.string().c_str());
    return kExitBadInput;
  }
  // Column names as ",name," needles in ",header,".
  std::string columns = ",";
  columns += header;
  columns += ',';
  for (const char* column : {"time", "contact_angle", "advancing_angle", "receding_angle", "height",
                             "footprint_radius"}) {
    std::string needle = ",";
    needle += column;
    needle += ',';
    if (columns.find(needle) == std::string::npos) {
      std::fprintf(stderr, "shizuku: %s: header has no column %s\n", csv.string().c_str(), column);
      return kExitBadInput;
    }
  }
  std::string row;
  if (!std::getline(in, row)) {
    std::fprintf(stderr, "shizuku: %s: no rows to plot\n", csv.string().c_str());
    return kExitBadInput;
  }
  if (opt.width < 64 || opt.height < 64 || opt.width > 8192 || opt.height > 8192) {
    std::fprintf(stderr, "shizuku: --width/--height %dx%d: expected 64 to 8192 pixels a side\n",
                 opt.width, opt.height);
    return kExitBadInput;
  }
  const fs::path out_dir = opt.out.empty() ? fs::path(opt.run) / "plots" : fs::path(opt.out);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) {
    std::fprintf(stderr, "shizuku: --out %s: cannot create directory\n", out_dir.string().c_str());
    return kExitBadInput;
  }
  const std::string title =
      opt.title.empty() ? fs::absolute(opt.run).lexically_normal().filename().string() : opt.title;
  try {
    require_tool("gnuplot", "gnuplot-nox");
    ScratchDir scratch(out_dir.string(), "plot");
    const std::string data = quoted(fs::absolute(csv).string());
    std::string gp = "set terminal pngcairo size " + std::to_string(opt.width) + "," +
                     std::to_string(opt.height) +
                     " enhanced font 'sans,11' linewidth 1.5\n"
                     "set datafile separator ','\n"
                     "set grid\nset key outside right top\nset xlabel 'time [s]'\n";
    gp += "set output 'angles.png'\nset title " + quoted(title + ": contact angles") +
          " noenhanced" +
          "\nset ylabel 'angle [deg]'\n"
          "plot " +
          data +
          " using 'time':'advancing_angle' with lines lw 2 title 'advancing', \\\n"
          "     '' using 'time':'receding_angle' with lines lw 2 title 'receding', \\\n"
          "     '' using 'time':'contact_angle' with lines lw 1 dt 2 title 'static (cap fit)'" +
          // runs from before the Young–Laplace fit have no such column
          std::string(columns.find(",young_laplace_angle,") == std::string::npos
                          ? "\n"
                          : ", \\\n     '' using 'time':'young_laplace_angle' with lines lw 1 "
                            "title 'static (Young-Laplace fit)'\n");
    gp += "set output 'shape.png'\nset title " + quoted(title + ": drop shape") + " noenhanced" +
          "\nset ylabel 'length [mm]'\n"
          "plot " +
          data +
          " using 'time':(1000*column('height')) with lines lw 2 title 'height', "
          "\\\n     '' using 'time':(1000*column('footprint_radius')) with lines lw 2 "
          "title 'footprint radius'\n"
          "unset output\n";
    io::write_file_atomic(scratch.file("plot.gp"), gp);
    const ToolRun r = run_tool({"gnuplot", "plot.gp"}, scratch.path());
    if (r.status != 0 || !fs::exists(scratch.file("angles.png")) ||
        !fs::exists(scratch.file("shape.png")))
      throw std::runtime_error("gnuplot failed (status " + std::to_string(r.status) +
                               "): " + tail_line(r.output));
    for (const char* name : {"angles.png", "shape.png"}) {
      fs::rename(scratch.file(name), out_dir / name, ec);
      if (ec) throw std::runtime_error("cannot write " + (out_dir / name).string());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shizuku: plot failed: %s\n", e.what());
    return 1;
  }
  if (!opt.quiet)
    std::fprintf(stderr, "shizuku: wrote %s and %s\n", (out_dir / "angles.png").string().c_str(),
                 (out_dir / "shape.png").string().c_str());
  return 0;
}

}  // namespace shizuku::cli
