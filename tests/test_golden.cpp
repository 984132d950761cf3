// REGRESSION SNAPSHOT, not an independent truth: the CLI's outputs on the shipped problems
// compared byte for byte with the files in tests/golden/, which the springopt binary of
// main at commit eea7631 wrote (before the io/ layer and the typed Results of issue 9).
// It catches any change of an output while the code beneath is reorganised: a key
// renamed, reordered or dropped, a number printed with other digits, a design dropped
// from a file, a summary line changed. It says nothing about whether the outputs are right
// (the other tests do). Only what varies from run to run is taken out before comparing:
// the checkout and temporary folders (written @SRC@, @OUT@), timings (`timing`,
// `evaluation_s` and `threads` of the .run records, the seconds in the summary line) and
// gnuplot's version in the report. PNG and SVG (gnuplot's drawing) are not compared; the
// scripts and data gnuplot draws from are.
//
// To write the snapshots again after an intended change of an output:
//   SPRINGOPT_GOLDEN_UPDATE=1 build/test_golden
// and say in the commit which output changed and why.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace springopt {
namespace {

namespace fs = std::filesystem;

const std::string kCli = SPRINGOPT_CLI;
const std::string kSource = SPRINGOPT_SOURCE_DIR;
const std::string kGolden = kSource + "/tests/golden";

struct Case {
  std::string name;
  std::vector<std::string> steps;    // CLI argument strings; @OUT@ is the case's folder
  std::vector<std::string> compare;  // files in @OUT@ compared (stdout.txt: the last step's stdout)
  int code = 0;                      // exit code of the last step
};

// Cheap runs of every command on the shipped problems (each under ~3 s on the shared
// 2-core machine): the 1764-design enumerations as one shard each.
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"optimise_zhang2020", {"optimise problems/zhang2020.json --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "r.json.run", "stdout.txt"}},
      {"optimise_as_published_full_detail",
       {"optimise problems/zhang2020-as-published.json --full-detail --threads 2 --quiet"},
       {"stdout.txt"}},
      {"optimise_example_continuous",
       {"optimise problems/example-continuous.json --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "r.json.run", "stdout.txt"}},
      {"optimise_vendor_example", {"optimise problems/vendor-example.json --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "r.json.run", "stdout.txt"}},
      {"merge_example_stock",
       {"optimise problems/example-stock.json --shard 0/2 --out @OUT@/p0.json --threads 2 --quiet",
        "optimise problems/example-stock.json --shard 1/2 --out @OUT@/p1.json --threads 2 --quiet",
        "merge @OUT@/p1.json @OUT@/p0.json --out @OUT@/r.json"},
       {"p0.json", "p1.json", "r.json", "r.json.run", "stdout.txt"}},
      {"shard_zhang2020_full",
       {"optimise problems/zhang2020-full.json --shard 0/50 --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "r.json.run", "stdout.txt"}},
      {"shard_tolerances",
       {"optimise problems/zhang2020-full-tolerances.json --shard 0/100 --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "stdout.txt"}},
      {"shard_tradeoff3",
       {"optimise problems/zhang2020-tradeoff3.json --shard 0/40 --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "stdout.txt"}},
      {"shard_manufacturable",
       {"optimise problems/zhang2020-manufacturable.json --shard 0/40 --out @OUT@/r.json --threads 2 --quiet"},
       {"r.json", "stdout.txt"}},
      {"evaluate_zhang2020", {"evaluate problems/zhang2020.json"}, {"stdout.txt"}},
      {"evaluate_design_units",
       {"evaluate problems/zhang2020.json --design n=10,material=CuSn6,D=30mm,d=3mm,L0=105mm --out @OUT@/e.json"},
       {"e.json", "stdout.txt"}},
      {"evaluate_part",
       {"evaluate problems/example-stock.json --part EX-C1-150-300-10"}, {"stdout.txt"}},
      {"pose_zhang2020", {"pose problems/zhang2020.json --y 0.01 --theta 0.2"}, {"stdout.txt"}},
      {"map_zhang2020", {"map problems/zhang2020.json --ny 10 --ntheta 12 --out @OUT@/m.csv"}, {"m.csv", "stdout.txt"}},
      {"check_results",
       {"optimise problems/zhang2020.json --out @OUT@/r.json --threads 2 --quiet",
        "check @OUT@/r.json --expect 'selected n=5,material=5,R=0.015,r=0.001' "
        "--expect 'not_selected reference' --expect 'figure_range A_w 0.03 0.05' "
        "--expect 'passes_checks selected' --junit @OUT@/j.xml"},
       {"j.xml", "stdout.txt"}, 1},
      {"report_zhang2020",
       {"optimise problems/zhang2020.json --out @OUT@/r.json --threads 2 --quiet",
        "report @OUT@/r.json --out @OUT@/rep --map-grid 20x24 --threads 2 --quiet"},
       {"stdout.txt", "rep/index.html", "rep/pareto.gp", "rep/pareto.dat", "rep/pareto-zoom.gp", "rep/checks.dat",
        "rep/checks.gp", "rep/selected-map.dat", "rep/selected-tensions.dat", "rep/selected-workspace.gp",
        "rep/selected-joint-index.gp", "rep/selected-spring-index.gp", "rep/selected-tensions.gp",
        "rep/reference-map.dat", "rep/reference-tensions.dat", "rep/stage1-n-material.dat",
        "rep/stage1-n-material-Aw.gp", "rep/stage2-R-r.dat", "rep/stage2-R-r-minfJ.gp"}},
  };
  return c;
}

std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

/// A run record without its timings and thread count, at every depth (a merge's record
/// holds its parts' records). Also without results_sha256: the digest of the results text,
/// which holds the checkout's absolute paths (input digests), so it differs from checkout
/// to checkout; the results text itself is compared, normalised.
void erase_timings(nlohmann::json& j) {
  if (j.is_object()) {
    for (const char* key : {"timing", "evaluation_s", "threads", "results_sha256"}) j.erase(key);
    for (auto& [key, value] : j.items()) erase_timings(value);
  } else if (j.is_array()) {
    for (auto& value : j) erase_timings(value);
  }
}

/// The text with what varies between runs taken out (see the head of this file).
std::string normalised(const std::string& file, std::string text, const std::string& out_dir) {
  text = replace_all(replace_all(text, out_dir, "@OUT@"), kSource, "@SRC@");
  if (file.size() > 4 && file.compare(file.size() - 4, 4, ".run") == 0) {
    nlohmann::json run = nlohmann::json::parse(text);
    erase_timings(run);
    return run.dump(1) + "\n";
  }
  // Seconds in texts ("…, 0.78 s)", "<td>0.37 s</td>") and an evaluation's "timing_s".
  text = std::regex_replace(text, std::regex(R"(\b[0-9][0-9.e+-]* s\b)"), "@SECONDS@ s");
  text = std::regex_replace(text, std::regex(R"("timing_s": [0-9.e+-]+)"), "\"timing_s\": @SECONDS@");
  return std::regex_replace(text, std::regex(R"(gnuplot [0-9.]+ patchlevel [0-9]+)"), "gnuplot @VERSION@");
}

std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, OutputIsTheSnapshotOfMain) {
  const Case& c = GetParam();
  testing::TempDir dir("golden_" + c.name);
  const std::string out = dir.path();
  int code = -1;
  for (const std::string& step : c.steps) {
    const std::string cmd = "cd " + q(kSource) + " && " + q(kCli) + " " + replace_all(step, "@OUT@", out) +
                            " >" + q(out + "/stdout.txt") + " 2>" + q(out + "/stderr.txt");
    const int status = std::system(cmd.c_str());
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  EXPECT_EQ(code, c.code) << slurp(out + "/stderr.txt");
  const bool update = std::getenv("SPRINGOPT_GOLDEN_UPDATE") != nullptr;
  for (const std::string& f : c.compare) {
    const std::string got = normalised(f, slurp(out + "/" + f), out);
    const fs::path want_file = fs::path(kGolden) / c.name / f;
    if (update) {
      fs::create_directories(want_file.parent_path());
      std::ofstream(want_file, std::ios::binary) << got;
      continue;
    }
    ASSERT_TRUE(fs::exists(want_file)) << want_file;
    // The snapshot normalised again, so that a key taken out later (results_sha256) is out of both.
    const std::string want = normalised(f, slurp(want_file.string()), "@OUT@");
    if (got == want) continue;
    // The first differing line, to say where.
    std::istringstream a(got), b(want);
    std::string la, lb;
    int line = 1;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
    ADD_FAILURE() << c.name << "/" << f << " differs from the snapshot at line " << line << ":\n  now:      "
                  << la.substr(0, 300) << "\n  snapshot: " << lb.substr(0, 300);
  }
}

INSTANTIATE_TEST_SUITE_P(Cli, Golden, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

}  // namespace
}  // namespace springopt
