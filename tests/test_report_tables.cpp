// The report's front table and data sheet (src/report/front_table.cpp) on a hand-made
// results object: which rows, in which order, with which marks and values.
#include <gtest/gtest.h>

#include <string>

#include "../src/report/front_table.hpp"
#include "../src/markup.hpp"

namespace {

using nlohmann::json;

json design(std::size_t id, double a_w, double util, double od) {
  return {{"id", id},
          {"design", {{"n", 5}, {"material", 4}, {"R", 0.02}, {"r", 0.001}}},
          {"figures", {{"A_w", a_w}, {"stress_utilisation", util}}},
          {"datasheet", {{"OD_mm", od}, {"ID_mm", od - 2.0}, {"d_mm", 1.0}, {"n_total", 7}}}};
}

json results() {
  // #1 dominated (not on the front); #0, #2, #3 on it; #3 selected and the knee.
  return {{"designs", {design(0, 0.010, 0.2, 41.0), design(1, 0.011, 0.9, 42.0), design(2, 0.030, 0.6, 43.0),
                       design(3, 0.020, 0.3, 44.0)}},
          {"objectives", {{{"figure", "A_w"}, {"sense", "max"}}, {{"figure", "stress_utilisation"}, {"sense", "min"}}}},
          {"front", {{"members", {0, 2, 3}}, {"knee", 3}, {"compromise", 3}, {"of", "the 4 admissible designs"}}},
          {"selected", {{"id", 3}}},
          {"runner_up", {{"id", 2}}}};
}

std::size_t pos(const std::string& s, const std::string& what) {
  const std::size_t p = s.find(what);
  EXPECT_NE(p, std::string::npos) << what;
  return p;
}

}  // namespace

TEST(ReportTables, FrontTableListsTheMembersBestFirstWithTheirMarksAndDataSheetColumns) {
  const std::string t = springopt::report_html::front_table(results());
  // Order by the first objective, A_w (max): #2 (0.03), #3 (0.02), #0 (0.01); #1 is not a member.
  const std::size_t p2 = pos(t, "<td>2</td><td>runner-up</td>"), p3 = pos(t, "<td>3</td><td>selected, knee, compromise</td>"),
                    p0 = pos(t, "<td>0</td><td></td>");
  EXPECT_LT(p2, p3);
  EXPECT_LT(p3, p0);
  EXPECT_EQ(t.find("<tr><td>1</td>"), std::string::npos);
  EXPECT_NE(t.find("<td>44</td><td>42</td><td>1</td><td>7</td>"), std::string::npos);  // #3: OD, ID, d, n_t
  EXPECT_NE(t.find("stress_utilisation (min)"), std::string::npos);
  EXPECT_NE(t.find("The 3 designs of the Pareto front (the 4 admissible designs)"), std::string::npos);
  // A row limit says that rows were left out.
  EXPECT_NE(springopt::report_html::front_table(results(), 2).find("the first 2 are shown"), std::string::npos);
}

TEST(ReportTables, NoFrontNoTableAndMissingDataSheetValuesShowAsADash) {
  json r = results();
  r["front"]["members"] = json::array();
  EXPECT_EQ(springopt::report_html::front_table(r), "");
  const std::string sheet = springopt::report_html::datasheet_table(design(0, 0.01, 0.2, 41.0));
  EXPECT_NE(sheet.find("41 / 39 / — mm"), std::string::npos);  // D_mm absent
  EXPECT_EQ(springopt::report_html::datasheet_table(json::object()), "");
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
