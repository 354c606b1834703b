#include "tools.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "shizuku/io/results.hpp"

namespace shizuku::cli {

namespace fs = std::filesystem;

ToolRun run_tool(const std::vector<std::string>& argv, const std::string& cwd) {
  ToolRun r;
  if (argv.empty()) return r;
  int fds[2];
  if (::pipe(fds) != 0) return r;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return r;
  }
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    r.output.append(buffer, std::size_t(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void require_tool(const std::string& name, const std::string& package) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return;
    start = end + 1;
  }
  throw std::runtime_error(name + " not found in PATH: install it with scripts/install_deps.sh " +
                           "(Debian package " + package + ")");
}

std::string unwritable_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a directory";
  const fs::path dir = fs::absolute(path).parent_path();
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return "its directory " + dir.string() + " is a file, not a directory";
  if (!fs::is_directory(dir, ec)) return "its directory does not exist";
  return {};
}

std::string tail_line(const std::string& output, int lines) {
  std::vector<std::string> all;
  std::size_t start = 0;
  while (start < output.size()) {
    std::size_t end = output.find('\n', start);
    if (end == std::string::npos) end = output.size();
    std::string line = output.substr(start, end - start);
    if (line.find_first_not_of(" \t\r") != std::string::npos) all.push_back(line);
    start = end + 1;
  }
  std::string out;
  for (std::size_t i = all.size() > std::size_t(lines) ? all.size() - std::size_t(lines) : 0;
       i < all.size(); ++i)
    out += (out.empty() ? "" : " | ") + all[i];
  return out.empty() ? "(no output)" : out;
}

ScratchDir::ScratchDir(const std::string& parent, const std::string& tag) {
  static std::atomic<int> counter{0};
  const fs::path base = parent.empty() ? fs::path(".") : fs::path(parent);
  const fs::path p = base / (".shizuku-" + tag + "-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++));
  std::error_code ec;
  fs::remove_all(p, ec);
  fs::create_directories(p, ec);
  if (ec) throw std::runtime_error("cannot create directory " + p.string() + ": " + ec.message());
  path_ = fs::absolute(p).string();
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string ScratchDir::file(const std::string& name) const {
  return (fs::path(path_) / name).string();
}

namespace {

std::string pov_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string pov_render_problem(const PovRender& st) {
  if (st.width < 8 || st.height < 8 || st.width > 16384 || st.height > 16384)
    return "--width/--height " + std::to_string(st.width) + "x" + std::to_string(st.height) +
           ": expected 8 to 16384 pixels a side";
  if (st.quality < 0 || st.quality > 11)
    return "--quality " + std::to_string(st.quality) + ": expected 0 to 11";
  return {};
}

void render_pov(const std::string& pov_file, const std::string& png, const PovRender& st) {
  require_tool("povray", "povray");
  if (const std::string problem = pov_render_problem(st); !problem.empty())
    throw std::invalid_argument(problem);
  const fs::path out = fs::absolute(png);
  ScratchDir scratch(out.parent_path().string(), "render");
  std::error_code ec;
  fs::copy_file(pov_file, scratch.file("frame.pov"), fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error("cannot read " + pov_file + ": " + ec.message());
  std::string wrapper = "// written by shizuku render\n";
  wrapper += "#declare Shizuku_Show_Ift = " + std::string(st.show_ift ? "1" : "0") + ";\n";
  if (!st.label.empty()) wrapper += "#declare Shizuku_Label = " + pov_string(st.label) + ";\n";
  wrapper += "#include \"frame.pov\"\n";
  io::write_file_atomic(scratch.file("wrapper.pov"), wrapper);
  std::vector<std::string> argv = {"povray",
                                   "-D",  // no display window
                                   "+Iwrapper.pov",
                                   "+Oimage.png",
                                   "+FN8",
                                   "+W" + std::to_string(st.width),
                                   "+H" + std::to_string(st.height),
                                   "+Q" + std::to_string(st.quality)};
  if (st.antialias > 0) {
    char a[32];
    std::snprintf(a, sizeof a, "+A%.3g", st.antialias);
    argv.push_back(a);
  } else {
    argv.push_back("-A");
  }
  const ToolRun r = run_tool(argv, scratch.path());
  if (r.status != 0 || !fs::exists(scratch.file("image.png")))
    throw std::runtime_error("povray failed on " + pov_file + " (status " +
                             std::to_string(r.status) + "): " + tail_line(r.output));
  fs::rename(scratch.file("image.png"), out, ec);
  if (ec) throw std::runtime_error("cannot write " + png + ": " + ec.message());
}

}  // namespace shizuku::cli
