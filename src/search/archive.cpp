// The archive of evaluations (docs/SEARCH.md): designs are evaluated once each, in
// parallel, in input order; every strategy adds to it through add_designs.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "internal.hpp"

namespace springopt {

std::string design_key(const Design& d) {
  std::ostringstream s;
  s.precision(17);
  s << d.n << '|' << d.material << '|' << d.R << '|' << d.r << '|' << (d.H0 ? *d.H0 : -1.0) << '|' << d.part;
  return s.str();
}

namespace search_detail {
namespace {

class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on && ::isatty(STDERR_FILENO)), total_(total) {}
  void tick(std::size_t done) {
    if (!on_) return;
    std::lock_guard<std::mutex> lock(m_);
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 40;
    const int fill = total_ ? static_cast<int>(width * done / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu designs %.1f s", std::string(fill, '#').c_str(),
                 std::string(width - fill, ' ').c_str(), done, total_,
                 std::chrono::duration<double>(now - start_).count());
    if (done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool on_;
  std::size_t total_;
  std::mutex m_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

}  // namespace

int thread_count(int requested, std::size_t work) {
  int t = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  t = std::max(1, t);
  return static_cast<int>(std::min<std::size_t>(t, std::max<std::size_t>(work, 1)));
}

// Adds the designs not yet evaluated; returns the indices of all of `designs` in out.
std::vector<std::size_t> add_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                     bool progress, SearchOutcome* out, std::map<std::string, std::size_t>* seen,
                                     const std::function<bool()>& cancel) {
  std::vector<Design> fresh;
  std::set<std::string> fresh_keys;
  for (const Design& d : designs) {
    const std::string key = design_key(d);
    if (!seen->count(key) && fresh_keys.insert(key).second) fresh.push_back(d);
  }
  std::vector<Evaluation> evs = evaluate_designs(p, fresh, threads, progress, cancel);
  for (Evaluation& e : evs) {
    (*seen)[design_key(e.design)] = out->evaluations.size();
    out->evaluations.push_back(std::move(e));
  }
  std::vector<std::size_t> idx;
  for (const Design& d : designs) idx.push_back(seen->at(design_key(d)));
  return idx;
}

}  // namespace search_detail

using namespace search_detail;

std::vector<Evaluation> evaluate_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                         bool progress) {
  return evaluate_designs(p, designs, threads, progress, {});
}

std::vector<Evaluation> evaluate_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                         bool progress, const std::function<bool()>& cancel) {
  for (std::size_t i = 0; i < designs.size(); ++i)  // validate all before any work
    make_spring(p, designs[i], "design " + std::to_string(i) + (designs[i].part.empty() ? "" : " (part " + designs[i].part + ")"));
  std::vector<Evaluation> out(designs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  Progress bar(progress, designs.size());
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= designs.size() || failed) return;
      try {
        if (cancel && cancel()) throw Cancelled();
        out[i] = evaluate_design(p, designs[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      bar.tick(++done);
    }
  };
  const int n = thread_count(threads, designs.size());
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace springopt
