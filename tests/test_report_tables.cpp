// The report's front table and data sheet (src/report/front_table.cpp) on hand-made typed
// values (Results, a FrontSummary, data sheets): which rows, in which order, with which
// marks and values.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../src/report/front_table.hpp"
#include "../src/markup.hpp"
#include "springopt/report.hpp"

namespace {

using namespace springopt;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Evaluation design(double a_w, double mass) {
  Evaluation e;
  e.design.n = 5;
  e.design.material = 4;
  e.design.R = 0.02;
  e.design.r = 0.001;
  e.workspace.A_w = a_w;
  e.mass = mass;
  return e;
}

Datasheet sheet(double od) {
  Datasheet s;
  s.OD_mm = od;
  s.ID_mm = od - 2.0;
  s.d_mm = 1.0;
  s.n_total = 7;
  s.ends = "closed_ground";
  return s;
}

// #1 dominated (not on the front); #0, #2, #3 on it; #3 selected, #2 the runner-up.
Results results() {
  Results r;
  r.study.objectives = {{"A_w", true, std::nullopt}, {"mass", false, std::nullopt}};
  r.outcome.evaluations = {design(0.010, 0.2), design(0.011, 0.9), design(0.030, 0.6), design(0.020, 0.3)};
  r.outcome.admissible = {true, true, true, true};
  r.outcome.selected = 3;
  r.outcome.runner_up = 2;
  return r;
}

// Its front, as front_summary would give it (the knee and compromise named by hand).
FrontSummary front() {
  FrontSummary f;
  f.of = "the 4 admissible designs";
  f.members = {0, 2, 3};
  f.knee = 3;
  f.compromise = 3;
  return f;
}

std::vector<std::optional<Datasheet>> sheets() { return {sheet(41.0), sheet(42.0), sheet(43.0), sheet(44.0)}; }

std::size_t pos(const std::string& s, const std::string& what) {
  const std::size_t p = s.find(what);
  EXPECT_NE(p, std::string::npos) << what;
  return p;
}

}  // namespace

TEST(ReportTables, FrontTableListsTheMembersBestFirstWithTheirMarksAndDataSheetColumns) {
  const std::string t = report_html::front_table(results(), front(), sheets());
  // Order by the first objective, A_w (max): #2 (0.03), #3 (0.02), #0 (0.01); #1 is not a member.
  const std::size_t p2 = pos(t, "<td>2</td><td>runner-up</td>"), p3 = pos(t, "<td>3</td><td>selected, knee, compromise</td>"),
                    p0 = pos(t, "<td>0</td><td></td>");
  EXPECT_LT(p2, p3);
  EXPECT_LT(p3, p0);
  EXPECT_EQ(t.find("<tr><td>1</td>"), std::string::npos);
  EXPECT_NE(t.find("<td>44</td><td>42</td><td>1</td><td>7</td>"), std::string::npos);  // #3: OD, ID, d, n_t
  EXPECT_NE(t.find("<td>0.02</td><td>0.3</td></tr>"), std::string::npos);                // #3: A_w, mass
  EXPECT_NE(t.find("mass (min)"), std::string::npos);
  EXPECT_NE(t.find("The 3 designs of the Pareto front (the 4 admissible designs)"), std::string::npos);
  // A row limit says that rows were left out.
  EXPECT_NE(report_html::front_table(results(), front(), sheets(), 2).find("the first 2 are shown"), std::string::npos);
  // A member without a data sheet (no problem to compute it in) shows dashes in its columns.
  std::vector<std::optional<Datasheet>> some = sheets();
  some[3].reset();
  EXPECT_NE(report_html::front_table(results(), front(), some).find("<td>3</td><td>selected, knee, compromise</td><td>5</td><td>4</td><td>—</td>"),
            std::string::npos);
}

TEST(ReportTables, NoFrontNoTableAndMissingDataSheetValuesShowAsADash) {
  FrontSummary none = front();
  none.members.clear();
  EXPECT_EQ(report_html::front_table(results(), none, sheets()), "");
  FrontSummary outside = front();
  outside.members = {7};  // not an evaluation of the results
  EXPECT_EQ(report_html::front_table(results(), outside, sheets()), "");
  Datasheet s = sheet(41.0);
  s.L0_mm = 105.0;
  s.rate_N_per_mm = 2.0;
  const std::string t = report_html::datasheet_table(s);
  EXPECT_NE(t.find("41 / 39 / — mm"), std::string::npos);  // D_mm undefined
  EXPECT_NE(t.find("<td>ends</td><td>closed_ground</td>"), std::string::npos);
  // The force–deflection line has the points whose length is defined: L0 only here.
  EXPECT_NE(t.find("<tr><td>L0</td><td>105</td><td>0</td></tr>"), std::string::npos);
  EXPECT_EQ(t.find("<td>Lc</td>"), std::string::npos);
}

// The one escape of the report's HTML and the JUnit XML (src/markup.cpp), against the
// entities HTML and XML 1.0 predefine: HTML keeps ' and control characters as they are (the
// report's pages have always done so); XML writes ' as &apos; and blanks the control
// characters XML 1.0 does not allow (all below 0x20 but tab, LF, CR).
TEST(Markup, HtmlEscapesAmpersandAnglesAndQuoteAndKeepsTheRest) {
  EXPECT_EQ(springopt::escape_markup("a&b<c>d\"e'f\tg\x01h", springopt::Markup::html),
            "a&amp;b&lt;c&gt;d&quot;e'f\tg\x01h");
}

TEST(Markup, XmlAlsoEscapesTheApostropheAndBlanksTheControlCharactersXmlForbids) {
  EXPECT_EQ(springopt::escape_markup("<a href='x'>&\x01\t\n\r\x1f</a>", springopt::Markup::xml),
            "&lt;a href=&apos;x&apos;&gt;&amp; \t\n\r &lt;/a&gt;");
}

// A stock list's front: each member's part id and the vendor's price with its currency come
// after the material; a member without a price shows a dash. A series (no part) has neither
// column: the first test's row "#3: OD, ID, d, n_t" follows the material directly.
TEST(ReportTables, FrontTableOfAStockListShowsEachPartAndItsPrice) {
  Results r = results();
  auto vendor = [](std::optional<double> price) {
    auto v = std::make_shared<VendorData>();
    v->price = price;
    v->currency = "EUR";
    return v;
  };
  const char* ids[] = {"LC-010", "LC-011", "LC-030 <B>", "LC-020"};
  for (std::size_t i = 0; i < 4; ++i) {
    r.outcome.evaluations[i].design.part = ids[i];
    r.outcome.evaluations[i].design.vendor = vendor(i == 0 ? std::nullopt : std::optional<double>(1.5 + i));
  }
  const std::string t = report_html::front_table(r, front(), sheets());
  EXPECT_NE(t.find("<th>material</th><th>part</th><th>price</th><th>OD mm</th>"), std::string::npos);
  EXPECT_NE(t.find("<td>LC-020</td><td>4.5 EUR</td><td>44</td>"), std::string::npos);           // #3
  EXPECT_NE(t.find("<td>LC-030 &lt;B&gt;</td><td>3.5 EUR</td><td>43</td>"), std::string::npos);  // #2, escaped
  EXPECT_NE(t.find("<td>LC-010</td><td>—</td><td>41</td>"), std::string::npos);                 // #0, no price
}

// Issue 25: ReportOptions has valid(), and write_report refuses an invalid one with its reason
// before it writes anything.
TEST(ReportTables, ReportOptionsWithoutAGnuplotProgramAreRefused) {
  springopt::ReportOptions o;
  EXPECT_TRUE(o.valid());
  o.gnuplot.clear();
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why, "gnuplot: must name a program (value \"\")");
  try {
    springopt::write_report(springopt::Results{}, {}, o, "/nonexistent/never-written");
    ADD_FAILURE() << "write_report accepted an empty gnuplot";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "write_report: report options: gnuplot: must name a program (value \"\")");
  }
}
