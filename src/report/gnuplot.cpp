// The report's gnuplot driver and process launcher (gnuplot.hpp).
#include "gnuplot.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace springopt::report_detail {
namespace {

const char* kFont = "DejaVu Sans,12";

}  // namespace

/// A gnuplot double-quoted string literal.
std::string gq(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}



/// A gnuplot tic format with enough significant digits to tell the tics of [lo, hi] apart
/// (a tic step is about an eighth of the span).
std::string tic_format(double lo, double hi) {
  const double m = std::max(std::abs(lo), std::abs(hi)), span = hi - lo;
  int digits = 4;
  if (std::isfinite(m) && std::isfinite(span) && m > 0 && span > 0)
    digits = std::clamp(static_cast<int>(std::ceil(std::log10(m / (span / 8)))) + 1, 3, 10);
  return "'%." + std::to_string(digits) + "g'";
}

/// A power of ten that brings `v` to [1, 10), for axis labels of large numbers.
int decade(double v) { return std::isfinite(v) && v > 0 ? static_cast<int>(std::floor(std::log10(v))) : 0; }

/// Explicit colour-box tics of a log scale over [lo, hi]: 1-2-5 steps over up to 3 decades,
/// powers of ten beyond.
std::string log_cbtics(double lo, double hi) {
  if (!(lo > 0) || !(hi > lo)) return "";
  const int k0 = static_cast<int>(std::floor(std::log10(lo))), k1 = static_cast<int>(std::ceil(std::log10(hi)));
  const bool fine = k1 - k0 <= 3;
  std::ostringstream s;
  s << "set cbtics (";
  bool first = true;
  for (int k = k0; k <= k1; ++k)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, k);
      if (v < lo * 0.999 || v > hi * 1.001) continue;
      s << (first ? "" : ", ") << gq(fmt(v, 3)) << " " << dat(v);
      first = false;
    }
  s << ")\n";
  return first ? "" : s.str();
}

std::string script_of(const Fig& f) {
  std::ostringstream s;
  s << "# springopt report: " << f.meta.title << "\n"
    << "# Re-plot from this folder: gnuplot " << f.meta.stem << ".gp  (writes " << f.meta.stem << ".png and "
    << f.meta.stem << ".svg)\n"
    << "set encoding utf8\n"
    << "set terminal pngcairo size " << f.width << "," << f.height << " enhanced font " << gq(kFont)
    << " background rgb 'white'\n"
    << "set output " << gq(f.meta.stem + ".png") << "\n";
  const double top = 1.6 + 1.25 * static_cast<double>(f.subtitles.size());
  s << "set tmargin " << fmt(top + 1.2 + f.extra_top, 3) << "\n";
  s << "set label 901 " << gq(f.title) << " at screen 0.5, screen 1 center offset 0,-1.3 font ',15'\n";
  for (std::size_t i = 0; i < f.subtitles.size(); ++i)
    s << "set label " << 902 + i << " " << gq(f.subtitles[i]) << " at screen 0.5, screen 1 center offset 0,"
      << fmt(-2.6 - 1.25 * static_cast<double>(i), 3) << " noenhanced font ',10'\n";
  s << f.body;
  s << "set output\n"
    << "set terminal svg size " << f.width << "," << f.height << " dynamic enhanced font " << gq(kFont)
    << " background rgb 'white'\n"
    << "set output " << gq(f.meta.stem + ".svg") << "\n"
    << "replot\nset output\n";
  return s.str();
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

static bool valid_png(const fs::path& file) {
  const std::string s = read_text(file);
  static const char sig[] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  return s.size() > 33 && std::equal(sig, sig + 8, s.begin()) && s.compare(12, 4, "IHDR") == 0;
}

static bool valid_svg(const fs::path& file) {
  const std::string s = read_text(file);
  return (s.rfind("<?xml", 0) == 0 || s.rfind("<svg", 0) == 0) && s.find("</svg>") != std::string::npos;
}

namespace {

// Runs `args` (args[0] looked up on PATH unless it has a '/') in the folder `cwd`, with its
// stdout and stderr written to the file `output`, and waits for it: posix_spawn, no shell,
// so no quoting of paths. Returns the exit status, or -1 when it cannot be started or did
// not exit (a signal).
int run_program(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& output) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  pid_t pid = 0;
  const int e = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (e != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) == -1)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

/// Runs gnuplot on STEM.gp in `dir`; returns its warnings (empty if none).
std::string run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& stem) {
  const fs::path log = fs::absolute(dir / (stem + ".log"));
  const int rc = run_program({gnuplot, stem + ".gp"}, dir, log);
  std::string messages = read_text(log);
  fs::remove(log);
  if (rc != 0)
    throw std::runtime_error("gnuplot failed on " + stem + ".gp (exit status " + std::to_string(rc) + "): " + messages);
  if (!valid_png(dir / (stem + ".png")))
    throw std::runtime_error("gnuplot did not write a valid " + stem + ".png: " + messages);
  if (!valid_svg(dir / (stem + ".svg")))
    throw std::runtime_error("gnuplot did not write a valid " + stem + ".svg: " + messages);
  while (!messages.empty() && (messages.back() == '\n' || messages.back() == ' ')) messages.pop_back();
  return messages;
}

std::string gnuplot_version(const std::string& gnuplot, const fs::path& dir) {
  const fs::path out = fs::absolute(dir / ".gnuplot-version");
  std::string v = run_program({gnuplot, "--version"}, "", out) == 0 ? read_text(out) : "unknown";
  fs::remove(out);
  while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.pop_back();
  return v;
}

}  // namespace springopt::report_detail

namespace springopt {

using namespace report_detail;

std::string find_program(const std::string& program) {
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / program;
    if (executable(p)) return p.string();
  }
  return "";
}

}  // namespace springopt
