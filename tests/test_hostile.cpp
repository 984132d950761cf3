// The hostile-input table (issue 15): tests/hostile/cases.tsv lists malformed and absurd
// inputs to every subcommand (problem JSON, stock CSV, --design, --shard, --threads,
// results files for merge and report) and the valid inputs beside them. Each case is run
// as a separate process with a CPU-time limit of 60 s (RLIMIT_CPU) and must end as the table says:
//   exit 0: valid input; any JSON or CSV written holds no NaN or Inf (a report's gnuplot
//           .dat files write NaN for "undefined" on purpose: gnuplot skips it);
//   exit 2: one line "springopt CMD: error: MESSAGE" naming what the table lists (file,
//           JSON path or CSV row, value, rule), no output file and no temporary left;
// never a crash (signal), a hang (over 60 s of CPU) or an "internal error" (exit 1).
//
// The table's format is described in tests/hostile/README.md. Environment:
//   SPRINGOPT_HOSTILE_CLI=PATH      run another springopt binary (e.g. an older build);
//   SPRINGOPT_HOSTILE_SUMMARY=FILE  write one line per case (id, outcome) and do not fail,
//                                   for before/after counts (tools/hostile-sweep.sh);
//   SPRINGOPT_HOSTILE_SHARD=K/N     run only the cases K, K + N, K + 2N, ... of the table
//                                   (0 <= K < N), so that N processes share it
//                                   (tools/sanitize.sh --ci runs two).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSource = SPRINGOPT_SOURCE_DIR;
// The slowest case (csv-100k-rows-error-last) takes 0.7 s of CPU in Release and 4.4 s under
// the sanitizers (measured 25 December 2026 at a load average of 9 on 2 cores, where it took
// 8.5 s of wall time: the old 10 s wall-clock kill failed it): 60 s is over 10 times either.
constexpr int kCpuLimitS = 60;
constexpr int kWallGuardS = 600;
const std::string kTable = kSource + "/tests/hostile/cases.tsv";

std::string cli() {
  const char* e = std::getenv("SPRINGOPT_HOSTILE_CLI");
  return e && *e ? e : SPRINGOPT_CLI;
}

std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_file(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& f, const std::string& text) { std::ofstream(f, std::ios::binary) << text; }

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + sep.size();
  }
}

void replace_all(std::string* s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s->find(from, at)) != std::string::npos; at += to.size()) s->replace(at, from.size(), to);
}

// Escapes \n \r \t \\ \xHH, REP(COUNT,TEXT) and SEQ(COUNT,TEXT) (TEXT without ')'; in SEQ,
// '#' becomes 0, 1, ... COUNT-1).
std::string expand(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 4, "REP(") == 0 || s.compare(i, 4, "SEQ(") == 0) {
      const auto comma = s.find(',', i), close = s.find(')', comma);
      const long count = std::stol(s.substr(i + 4, comma - i - 4));
      const std::string unit = expand(s.substr(comma + 1, close - comma - 1));
      const bool seq = s[i] == 'S';
      for (long k = 0; k < count; ++k) {
        std::string u = unit;
        if (seq) replace_all(&u, "#", std::to_string(k));
        out += u;
      }
      i = close;
    } else if (s[i] == '\\' && i + 1 < s.size()) {
      const char c = s[++i];
      if (c == 'n') out += '\n';
      else if (c == 'r') out += '\r';
      else if (c == 't') out += '\t';
      else if (c == 'x') {
        out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else out += c;
    } else {
      out += s[i];
    }
  }
  return out;
}

struct Case {
  int line = 0;
  std::string id, expect, command, input, check;
};

std::vector<Case> load_table() {
  std::vector<Case> out;
  std::ifstream in(kTable);
  int line = 0;
  for (std::string s; std::getline(in, s);) {
    ++line;
    if (s.empty() || s[0] == '#') continue;
    const auto f = split(s, "\t");
    if (f.size() != 5) {
      ADD_FAILURE() << kTable << ":" << line << ": expected 5 tab-separated fields, got " << f.size();
      continue;
    }
    if (f[1] != "0" && f[1] != "2") {
      ADD_FAILURE() << kTable << ":" << line << ": exit must be 0 or 2, not \"" << f[1] << "\"";
      continue;
    }
    out.push_back({line, f[0], f[1], f[2], f[3], f[4]});
  }
  return out;
}

class Sweep {
 public:
  Sweep() : root_(fs::temp_directory_path() / ("springopt_hostile_" + std::to_string(::getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_ / "problems");
    fs::create_directories(root_ / "base");
    // Problems written to problems/ find the catalogues at ../catalogs, as the shipped ones.
    fs::create_directory_symlink(kSource + "/catalogs", root_ / "catalogs");
    const std::string stock = kSource + "/problems/example-stock.json";
    for (const auto& [name, extra] : std::vector<std::pair<std::string, std::string>>{
             {"results.json", ""}, {"shard0.json", " --shard 0/2"}, {"shard1.json", " --shard 1/2"}}) {
      const std::string cmd = q(cli()) + " optimise " + q(stock) + " --quiet --out " + q((root_ / "base" / name).string()) +
                              extra + " >/dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "could not make the base results: " << cmd;
    }
  }
  ~Sweep() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  // Runs one case; returns "" if it behaves as the table says, else what went wrong.
  std::string run(const Case& c) {
    const fs::path work = root_ / "problems";
    const fs::path out_dir = root_ / ("out-" + c.id);
    fs::remove_all(out_dir);
    fs::create_directories(out_dir);
    std::string input;
    try {
      input = make_input(c, work);
    } catch (const std::exception& e) {
      return std::string("bad table entry: ") + e.what();
    }
    std::string cmd = c.command;
    replace_all(&cmd, "{P}", q(input));
    replace_all(&cmd, "{OUT}", q((out_dir / "out.json").string()));
    replace_all(&cmd, "{OUTCSV}", q((out_dir / "out.csv").string()));
    replace_all(&cmd, "{OUTDIR}", q((out_dir / "report").string()));
    replace_all(&cmd, "{OUTFOLDER}", q(out_dir.string()));
    replace_all(&cmd, "{PROBLEMS}", q(kSource + "/problems"));
    replace_all(&cmd, "{BASE}", q((root_ / "base").string()));
    const fs::path so = root_ / "stdout", se = root_ / "stderr";
    // A hang is judged by CPU time (RLIMIT_CPU: the kernel sends SIGXCPU, then SIGKILL), not
    // by the wall clock, which a loaded machine stretches; the wall-clock guard only stops a
    // process blocked without using CPU (issue 30, item 11).
    const int status = std::system(("ulimit -t " + std::to_string(kCpuLimitS) + "; exec timeout -s KILL " +
                                    std::to_string(kWallGuardS) + " " + q(cli()) + " " + cmd + " >" + q(so.string()) +
                                    " 2>" + q(se.string()) + " </dev/null").c_str());
    const std::string err = read_file(se), outtext = read_file(so);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::string files;
    for (const auto& e : fs::recursive_directory_iterator(out_dir)) files += " " + e.path().filename().string();
    if (code == 128 + SIGXCPU || code == 137 || code == 124)
      return "hang (over " + std::to_string(kCpuLimitS) + " s of CPU or " + std::to_string(kWallGuardS) + " s blocked)";
    if (code > 128 || code < 0) return "crash (exit " + std::to_string(code) + "): " + first_line(err);
    if (code == 1) return "internal error (exit 1): " + first_line(err);
    if (c.expect == "0") {
      if (code != 0) return "valid input refused (exit " + std::to_string(code) + "): " + first_line(err);
      for (const auto& e : fs::recursive_directory_iterator(out_dir))
        if (e.is_regular_file() && (e.path().extension() == ".json" || e.path().extension() == ".csv") &&
            !finite_numbers(read_file(e.path())))
          return "NaN or Inf in the output " + e.path().filename().string();
      if (!finite_numbers(outtext)) return "NaN or Inf on stdout";
      return "";
    }
    if (code == 0) return "accepted silently (exit 0)";
    if (code != 2) return "exit " + std::to_string(code);
    if (!files.empty()) return "output left behind:" + files;
    const std::string cmd_name = c.command.substr(0, c.command.find(' '));
    if (err.rfind("springopt " + cmd_name + ": error: ", 0) != 0) return "not one clear error line: " + first_line(err);
    for (std::string frag : split(c.check, " | ")) {
      replace_all(&frag, "{P}", input);
      replace_all(&frag, "{BASE}", (root_ / "base").string());
      if (!frag.empty() && err.find(frag) == std::string::npos)
        return "message lacks \"" + frag + "\": " + first_line(err);
    }
    return "";
  }

 private:
  static std::string first_line(const std::string& s) {
    std::string l = s.substr(0, s.find('\n'));
    return l.size() > 300 ? l.substr(0, 300) + "..." : l;
  }

  // No "nan"/"inf" number token in JSON or CSV text (JSON writes NaN as null already).
  static bool finite_numbers(const std::string& text) {
    for (const char* bad : {",nan", ",-nan", ",inf", ",-inf", "NaN", "Infinity", ": nan", ": inf", "\nnan", "\ninf"})
      if (text.find(bad) != std::string::npos) return false;
    return true;
  }

  // Builds the case's input file in `work` and returns its path ("" if none).
  std::string make_input(const Case& c, const fs::path& work) {
    if (c.input == "-") return "";
    const fs::path file = work / (c.id + (c.input.rfind("csv ", 0) == 0 ? ".json" : ".json"));
    std::string base_text;
    bool have_base = false;
    json doc;
    std::vector<std::pair<std::string, std::string>> raw;  // placeholder → text
    json tolerances;                                         // the catalogue of `tolerances`, changed
    std::vector<std::pair<std::string, std::string>> tolerance_raw;
    std::string append;
    long sparse = -1;
    for (const std::string& op : split(c.input, " ;; ")) {
      const auto sp = op.find(' ');
      const std::string verb = op.substr(0, sp), arg = sp == std::string::npos ? "" : op.substr(sp + 1);
      if (verb == "problem") {
        base_text = read_file(kSource + "/problems/" + arg);
        have_base = true;
      } else if (verb == "results" || verb == "shard0" || verb == "shard1") {
        base_text = read_file(root_ / "base" / (verb + ".json"));
        have_base = true;
      } else if (verb == "text") {
        write_file(file, expand(arg));
        return file.string();
      } else if (verb == "sparse") {  // a file of that many bytes (a hole), for the size limit
        sparse = std::stol(arg);
      } else if (verb == "set" || verb == "del" || verb == "csv" || verb == "materials" || verb == "tensile" ||
                 verb == "tolerances") {
        if (doc.is_null()) doc = json::parse(base_text);
        if (verb == "tolerances") {  // the shipped catalogue with PTR set to TEXT, beside the problem
          const auto sp2 = arg.find(' ');
          if (tolerances.is_null()) tolerances = json::parse(read_file(kSource + "/catalogs/tolerances-en15800.json"));
          const std::string mark = "@@tolerance" + std::to_string(tolerance_raw.size()) + "@@";
          tolerances[json::json_pointer(arg.substr(0, sp2))] = mark;
          tolerance_raw.push_back({"\"" + mark + "\"", expand(arg.substr(sp2 + 1))});
          std::string text = tolerances.dump(1);  // every change so far (the verb may repeat)
          for (const auto& [m, value] : tolerance_raw) replace_all(&text, m, value);
          const fs::path f = work / (c.id + "-tolerances.json");
          write_file(f, text);
          doc["tolerances"] = json{{"catalog", f.filename().string()}};
        } else if (verb == "del") {
          const json::json_pointer ptr(arg);
          doc[ptr.parent_pointer()].erase(ptr.back());
        } else if (verb == "csv") {
          const fs::path csv = work / (c.id + ".csv");
          write_file(csv, expand(arg));
          doc["search"]["space"]["file"] = csv.filename().string();
        } else if (verb == "materials" || verb == "tensile") {  // a catalogue file beside the problem
          const fs::path cat = work / (c.id + "-" + verb + ".json");
          write_file(cat, expand(arg));
          if (verb == "materials") doc["materials"] = json{{"catalog", cat.filename().string()}};
          else doc["checks"]["tensile_catalog"] = cat.filename().string();
        } else {
          const auto sp2 = arg.find(' ');
          const std::string ptr = arg.substr(0, sp2), value = expand(arg.substr(sp2 + 1));
          const std::string mark = "@@hostile" + std::to_string(raw.size()) + "@@";
          doc[json::json_pointer(ptr)] = mark;
          raw.push_back({"\"" + mark + "\"", value});
        }
      } else if (verb == "append") {
        append += expand(arg);
      } else {
        throw std::runtime_error("unknown input verb \"" + verb + "\"");
      }
    }
    if (sparse >= 0) {
      write_file(file, "");
      fs::resize_file(file, static_cast<std::uintmax_t>(sparse));
      return file.string();
    }
    if (!have_base) throw std::runtime_error("no base document");
    std::string text = doc.is_null() ? base_text : doc.dump(1);
    for (const auto& [mark, value] : raw) replace_all(&text, mark, value);
    write_file(file, text + append);
    return file.string();
  }

  fs::path root_;
};

TEST(Hostile, EveryCaseOfTheTableEndsAsItSays) {
  const std::vector<Case> cases = load_table();
  ASSERT_GE(cases.size(), 150u) << kTable;
  Sweep sweep;
  const char* summary = std::getenv("SPRINGOPT_HOSTILE_SUMMARY");
  std::ofstream sum;
  if (summary && *summary) sum.open(summary);
  // SPRINGOPT_HOSTILE_ONLY=TEXT runs only the cases whose id contains TEXT (for iterating).
  const char* only = std::getenv("SPRINGOPT_HOSTILE_ONLY");
  std::size_t shard = 0, shards = 1;
  if (const char* sh = std::getenv("SPRINGOPT_HOSTILE_SHARD"); sh && *sh) {
    unsigned k = 0, n = 0;
    char tail = 0;
    ASSERT_TRUE(std::sscanf(sh, "%u/%u%c", &k, &n, &tail) == 2 && n >= 1 && k < n && n <= 64)
        << "SPRINGOPT_HOSTILE_SHARD=\"" << sh << "\": must be K/N with 0 <= K < N <= 64";
    shard = k, shards = n;
  }
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    EXPECT_EQ(seen[c.id]++, 0) << kTable << ":" << c.line << ": duplicate id " << c.id;
    if (only && *only && c.id.find(only) == std::string::npos) continue;
    if (i % shards != shard) continue;
    const std::string problem = sweep.run(c);
    if (sum.is_open()) {
      sum << c.id << '\t' << c.expect << '\t' << (problem.empty() ? "ok" : problem) << '\n';
      continue;
    }
    EXPECT_EQ(problem, "") << kTable << ":" << c.line << ": " << c.id << ": springopt " << c.command;
  }
}

}  // namespace
