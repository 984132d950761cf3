// springopt check, run as a program: exit codes (0 all hold, 1 one fails, 2 bad input),
// one verdict per expectation, known disagreements, JUnit XML, and the same verdicts from
// a problem and from its results file. The truth each test is anchored to is the
// results file `optimise` writes (its "selected", "runner_up" and figures), read here
// with plain JSON, not through the check code.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "springopt/io/json_util.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using springopt::read_json_file;

const std::string kCli = SPRINGOPT_CLI;
const std::string kSource = SPRINGOPT_SOURCE_DIR;

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The small stock-list problem (14 designs, well under a second) in a folder of its own,
// with the catalogues linked beside it as in the repository.
class Check : public ::testing::Test {
 protected:
  Check() {
    fs::create_directories(fs::path(dir_.path()) / "problems");
    fs::create_directory_symlink(kSource + "/catalogs", fs::path(dir_.path()) / "catalogs");
    base_ = read_json_file(kSource + "/problems/example-stock.json");
    // The check mechanics need admissible designs: the default maker's constraints are
    // switched off here (they are tested in test_reasons.cpp).
    base_["checks"]["default_constraints"] = false;
    // The truth: what optimise selects, written by optimise.
    const std::string p = problem("plain.json", base_);
    const Outcome o = run("optimise " + p + " --quiet --out " + dir_.path() + "/truth.json");
    EXPECT_EQ(o.code, 0) << o.err;
    truth_ = read_json_file(dir_.path() + "/truth.json");
  }

  std::string problem(const std::string& name, const json& doc) const {
    return dir_.write("problems/" + name, doc.dump(2));
  }
  std::string with_expect(const std::string& name, const json& expect) const {
    json doc = base_;
    doc["expect"] = expect;
    return problem(name, doc);
  }
  Outcome run(const std::string& args) const {
    const std::string out = dir_.path() + "/stdout.txt", err = dir_.path() + "/stderr.txt";
    const int status = std::system((kCli + " " + args + " >" + out + " 2>" + err).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  json part_of(const char* which) const { return {{"part", truth_.at(which).at("design").at("part")}}; }

  springopt::testing::TempDir dir_{"check"};
  json base_, truth_;
};

TEST_F(Check, ExitsZeroWhenEveryExpectationHoldsAndPrintsOneVerdictEach) {
  const double aw = truth_.at("selected").at("A_w"), err = truth_.at("selected").at("A_w_error");
  const std::string p = with_expect("ok.json", json::array({
      {{"id", "sel"}, {"kind", "selected"}, {"design", part_of("selected")}},
      {{"id", "opt"}, {"kind", "in_optimal_set"}, {"design", part_of("selected")}},
      {{"id", "not-sel"}, {"kind", "selected"}, {"design", part_of("runner_up")}, {"is", false}},
      {{"id", "ru"}, {"kind", "runner_up"}, {"design", part_of("runner_up")}},
      {{"id", "range"}, {"kind", "figure_range"}, {"figure", "A_w"}, {"min", aw - err}, {"max", aw + err}},
      // One stage here, so the pooled designs ("all") give the same optimal set.
      {{"id", "pool"}, {"kind", "in_optimal_set"}, {"stage", "all"}, {"design", part_of("selected")}},
      {{"id", "not-all-tie"}, {"kind", "all_tie"}, {"figure", "A_w"}, {"tie", {{"kind", "error_estimate"}}}, {"is", false}}}));
  const Outcome o = run("check " + p + " --quiet");
  EXPECT_EQ(o.code, 0) << o.out << o.err;
  EXPECT_EQ(count(o.out, "[pass] "), 7u) << o.out;
  for (const char* field : {"    expected: ", "    found:    ", "    margin:   ", "    rule:     "})
    EXPECT_EQ(count(o.out, field), 7u) << field;
  EXPECT_NE(o.out.find("7 expectations: 7 pass, 0 fail"), std::string::npos) << o.out;
}

// The deliberately wrong expectation of the issue: CI must fail on it.
TEST_F(Check, ADeliberatelyWrongExpectationExitsOne) {
  const std::string p = with_expect("wrong.json", json::array({
      {{"id", "right"}, {"kind", "selected"}, {"design", part_of("selected")}},
      {{"id", "wrong"}, {"kind", "selected"}, {"design", part_of("runner_up")}}}));
  const std::string junit = dir_.path() + "/out/junit.xml";
  const Outcome o = run("check " + p + " --quiet --junit " + junit);
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("[FAIL] wrong"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("[pass] right"), std::string::npos) << o.out;
  const std::string x = slurp(junit);
  EXPECT_NE(x.find("tests=\"2\" failures=\"1\""), std::string::npos) << x;
  EXPECT_EQ(count(x, "<testcase "), 2u);
  EXPECT_EQ(count(x, "<failure "), 1u);
}

TEST_F(Check, KnownDisagreementIsReportedButFailsOnlyWhenItUnexpectedlyHolds) {
  const std::string fails = with_expect("kd.json", json::array({
      {{"id", "claim"}, {"kind", "selected"}, {"design", part_of("runner_up")},
       {"known_disagreement", "documented: the model selects another part"}}}));
  Outcome o = run("check " + fails + " --quiet --junit " + dir_.path() + "/kd.xml");
  EXPECT_EQ(o.code, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("[known disagreement (fails)] claim"), std::string::npos) << o.out;
  EXPECT_EQ(count(slurp(dir_.path() + "/kd.xml"), "<skipped "), 1u);
  const std::string holds = with_expect("xpass.json", json::array({
      {{"id", "claim"}, {"kind", "selected"}, {"design", part_of("selected")},
       {"known_disagreement", "documented as failing, but it holds"}}}));
  o = run("check " + holds + " --quiet");
  EXPECT_EQ(o.code, 1) << o.out;
  EXPECT_NE(o.out.find("[UNEXPECTED PASS] claim"), std::string::npos) << o.out;
}

// within_margin against the hand-computed gap of the runner-up behind the selected design:
// a relative margin 1 % above the gap holds, 1 % below it fails.
TEST_F(Check, WithinMarginMatchesTheHandComputedGap) {
  const double best = truth_.at("selected").at("A_w"), ru = truth_.at("runner_up").at("A_w");
  const double rel = (best - ru) / best;
  ASSERT_GT(rel, 0.0);
  auto expect = [&](double value) {
    return json::array({{{"id", "m"}, {"kind", "within_margin"}, {"design", part_of("runner_up")}, {"figure", "A_w"},
                         {"tie", {{"kind", "relative"}, {"value", value}}}}});
  };
  EXPECT_EQ(run("check " + with_expect("m1.json", expect(rel * 1.01)) + " --quiet").code, 0);
  const Outcome o = run("check " + with_expect("m2.json", expect(rel * 0.99)) + " --quiet");
  EXPECT_EQ(o.code, 1) << o.out;
  EXPECT_NE(o.out.find("behind the best"), std::string::npos) << o.out;
}

TEST_F(Check, AResultsFileGivesTheSameVerdictsAsTheProblem) {
  const std::string p = with_expect("same.json", json::array({
      {{"id", "sel"}, {"kind", "selected"}, {"design", part_of("selected")}},
      {{"id", "wrong"}, {"kind", "in_optimal_set"}, {"design", part_of("runner_up")}}}));
  const std::string results = dir_.path() + "/same-results.json";
  const Outcome a = run("check " + p + " --quiet --out " + results);
  const Outcome b = run("check " + results);
  EXPECT_EQ(a.code, 1);
  EXPECT_EQ(b.code, 1);
  EXPECT_EQ(a.out, b.out);
  // Command-line expectations, with the file's block switched off.
  const Outcome c = run("check " + results + " --no-file-expectations --expect 'selected selected' --expect 'passes_checks n=1,material=1,R=0.02,r=0.001'");
  EXPECT_EQ(c.code, 2) << c.out << c.err;  // that design was not evaluated
  EXPECT_NE(c.err.find("--expect 2"), std::string::npos) << c.err;
}

TEST_F(Check, BadInputExitsTwoNamingThePathAndWritesNothing) {
  const std::string junit = dir_.path() + "/bad.xml";
  const std::string p = with_expect("bad.json", json::array({{{"id", "x"}, {"kind", "chosen"}, {"design", "selected"}}}));
  Outcome o = run("check " + p + " --quiet --junit " + junit);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("bad.json: /expect/0/kind: value \"chosen\": must be one of"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(junit));
  const std::string dup = with_expect("dup.json", json::array({{{"id", "x"}, {"kind", "selected"}, {"design", "selected"}},
                                                               {{"id", "x"}, {"kind", "selected"}, {"design", "selected"}}}));
  o = run("check " + dup + " --quiet");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("/expect/1/id"), std::string::npos) << o.err;
  const std::string range = with_expect("range.json", json::array({{{"id", "r"}, {"kind", "figure_range"}, {"figure", "A_w"}}}));
  o = run("check " + range + " --quiet");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("needs \"min\", \"max\" or both"), std::string::npos) << o.err;
  o = run("check " + problem("none.json", base_) + " --quiet");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("nothing to check"), std::string::npos) << o.err;
}

}  // namespace

// Issue 30 item 10 (before: an id with U+FFFE or U+FFFF made the JUnit file not
// well-formed). The oracle is Python's XML parser, which shares no code with the writer.
TEST_F(Check, TheJUnitFileIsWellFormedWhateverTheIds) {
  const std::string p = with_expect("odd.json", json::array({
      {{"id", "a\xEF\xBF\xBE" "b"}, {"kind", "selected"}, {"design", part_of("selected")}},
      {{"id", "c\xEF\xBF\xBF" "d<&>\"'"}, {"kind", "selected"}, {"design", part_of("selected")}}}));
  const std::string junit = dir_.path() + "/j.xml";
  const Outcome o = run("check " + p + " --quiet --junit " + junit);
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string xml = slurp(junit);
  EXPECT_EQ(xml.find("\xEF\xBF\xBE"), std::string::npos);
  EXPECT_EQ(xml.find("\xEF\xBF\xBF"), std::string::npos);
  EXPECT_NE(xml.find("a\xEF\xBF\xBD" "b"), std::string::npos) << "replaced by U+FFFD";
  const std::string parse = "python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' " + junit;
  EXPECT_EQ(std::system(parse.c_str()), 0) << xml;
}
