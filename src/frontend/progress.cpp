#include "progress.hpp"

#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>

#include <fmt/format.h>

namespace springopt::frontend {
namespace {

using Clock = std::chrono::steady_clock;

struct State {
  bool terminal;
  std::FILE* out;
  std::string task;
  std::size_t total = 0;
  Clock::time_point first{}, last_draw{};
  int last_decile = -1;
  std::size_t last_width = 0;  // of the bar line drawn last (terminal), to blank what is left
};

// Items per second from the first finished item to this one (the first item's own time is
// unknown: the callback comes after it); NaN-free: 0 until two items are done.
double rate(const State& s, std::size_t done, Clock::time_point now) {
  const double dt = std::chrono::duration<double>(now - s.first).count();
  return done > 1 && dt > 0.0 ? static_cast<double>(done - 1) / dt : 0.0;
}

std::string seconds(double s) { return s < 60.0 ? fmt::format("{:.1f} s", s) : fmt::format("{:.1f} min", s / 60.0); }

std::string rate_and_time(const State& s, std::size_t done, Clock::time_point now) {
  const double r = rate(s, done, now);
  std::string t = r > 0.0 ? fmt::format("{:.1f}/s", r) : "-/s";
  if (done == s.total) return t + ", " + seconds(std::chrono::duration<double>(now - s.first).count());
  return t + (r > 0.0 ? ", ETA " + seconds(static_cast<double>(s.total - done) / r) : "");
}

void draw(State& s, std::size_t done, Clock::time_point now) {
  if (s.terminal) {
    if (done < s.total && now - s.last_draw < std::chrono::milliseconds(100)) return;
    s.last_draw = now;
    const std::size_t width = 40, fill = s.total ? width * done / s.total : width;
    std::string line = fmt::format("\r{} [{}{}] {}/{}  {}", s.task, std::string(fill, '#'), std::string(width - fill, ' '),
                                   done, s.total, rate_and_time(s, done, now));
    const std::size_t w = line.size();
    if (w < s.last_width) line += std::string(s.last_width - w, ' ');
    s.last_width = w;
    std::fputs(line.c_str(), s.out);
    if (done == s.total) std::fputc('\n', s.out), s.last_width = 0;
  } else {
    const int decile = s.total ? static_cast<int>(10 * done / s.total) : 10;
    if (decile <= s.last_decile) return;
    s.last_decile = decile;
    std::fputs(fmt::format("springopt: {}: {} % ({}/{}), {}\n", s.task, 10 * decile, done, s.total,
                           rate_and_time(s, done, now)).c_str(), s.out);
  }
  std::fflush(s.out);
}

}  // namespace

ProgressFn progress_printer(bool terminal, std::FILE* out) {
  auto s = std::make_shared<State>();
  s->terminal = terminal;
  s->out = out;
  return [s](const std::string& task, std::size_t done, std::size_t total) {
    const Clock::time_point now = Clock::now();
    if (done <= 1 || task != s->task || total != s->total) {  // a new task
      s->task = task;
      s->total = total;
      s->first = now;
      s->last_draw = Clock::time_point{};
      s->last_decile = 0;  // 0 % is not worth a line
    }
    draw(*s, done, now);
  };
}

ProgressFn stderr_progress(bool quiet) {
  if (quiet) return {};
  return progress_printer(::isatty(STDERR_FILENO) != 0, stderr);
}

}  // namespace springopt::frontend
