// The design space (design_space.hpp) and what every strategy sees of it: the designs of a
// series with a list of free heights, through each method; the design identity key over
// every variable the space has. Oracles: expand() (catalogue.cpp, its own nested loops) for
// the order of a product; the series' own lists for what each method must see.
#include <gtest/gtest.h>

#include <set>

#include "search_support.hpp"
#include "springopt/design_space.hpp"

using namespace springopt;
using namespace springopt::search_testing;

namespace {

const std::vector<double> kHeights = {0.1, 0.105};

// 1 n x 1 material x 2 R x 1 r x 2 H0 = 4 designs.
json series_with_heights() {
  return {{"n", {10}}, {"material", {4}}, {"R", {0.015, 0.02}}, {"r", {0.0015}}, {"H0", kHeights}};
}

json with_method(const std::string& method) {
  json doc = coarse_doc();
  doc["constraints"] = json::array();
  doc.erase("reference");
  doc["search"] = {{"space", {{"kind", "product"}, {"series", series_with_heights()}}}, {"method", method}};
  return doc;
}

std::set<double> heights_of(const SearchOutcome& out, const std::vector<std::size_t>& ids) {
  std::set<double> h;
  for (std::size_t i : ids) h.insert(out.evaluations[i].design.H0.value_or(-1.0));
  return h;
}

std::vector<std::size_t> all_ids(const SearchOutcome& out) {
  std::vector<std::size_t> ids(out.evaluations.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  return ids;
}

const std::set<double> kAllHeights(kHeights.begin(), kHeights.end());

// Two values in every list, H0 included: 2^5 = 32 designs.
Series two_of_each() {
  Series s;
  s.n = {5, 10};
  s.material = {1, 4};
  s.R = {0.015, 0.02};
  s.r = {0.001, 0.0015};
  s.H0 = kHeights;
  return s;
}

}  // namespace

TEST(DesignSpace, AProductIsExpandInItsOrderWithTheHeights) {
  Series s = two_of_each();
  const DesignSpace sp = DesignSpace::product(s);
  const std::vector<Design> want = expand(s);
  ASSERT_EQ(sp.size(), want.size());
  ASSERT_EQ(sp.size(), 32u);  // 2^5
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(design_key(sp.design(i)), design_key(want[i])) << i;
  EXPECT_TRUE(sp.has("H0"));
  s.H0.clear();
  EXPECT_FALSE(DesignSpace::product(s).has("H0"));
  EXPECT_THROW(sp.design(32), std::out_of_range);
}

TEST(DesignSpace, DecodeRoundsAndClampsIndices) {
  Series s;
  s.n = {5, 10, 15};
  s.material = {4};
  s.R = {0.02};
  s.r = {0.0015};
  s.H0 = kHeights;
  const DesignSpace sp = DesignSpace::product(s);
  const Design d = sp.decode({1.4, 0.0, 0.0, 0.0, 0.6});
  EXPECT_EQ(d.n, 10);
  EXPECT_EQ(*d.H0, 0.105);
  EXPECT_EQ(sp.decode({7.0, 0.0, 0.0, 0.0, -3.0}).n, 15);  // clamped to the list
  EXPECT_EQ(*sp.decode({7.0, 0.0, 0.0, 0.0, -3.0}).H0, 0.1);
  EXPECT_THROW(sp.decode({1.0, 0.0, 0.0, 0.0}), std::invalid_argument);  // one coordinate short
  EXPECT_THROW(sp.decode({std::nan(""), 0.0, 0.0, 0.0, 0.0}), std::invalid_argument);
}

// The bug of issue 25: NSGA-II evaluated only the problem's free height. Each method must
// see both heights of the series.
TEST(DesignSpace, EveryMethodSeesEveryHeightOfTheSeries) {
  {
    const Problem p = problem_of(with_method("enumerate"));
    const SearchOutcome out = run_search(p, parse_search(p), quiet());
    EXPECT_EQ(out.evaluations.size(), 4u);
    EXPECT_EQ(heights_of(out, all_ids(out)), kAllHeights) << "enumerate";
  }
  {
    json doc = with_method("nsga2");
    doc["search"]["nsga2"] = {{"population", 8}, {"max_evaluations", 40}, {"max_generations", 1000}, {"seed", 1}};
    const Problem p = problem_of(doc);
    const SearchOutcome out = run_search(p, parse_search(p), quiet());
    EXPECT_EQ(heights_of(out, all_ids(out)), kAllHeights) << "nsga2";
    ASSERT_TRUE(out.stop);  // four designs, a budget of 40: it stops when the catalogue is exhausted
    EXPECT_EQ(out.stop->reason, StopReason::exhausted) << out.stop->detail;
    EXPECT_EQ(out.evaluations.size(), 4u);
  }
  {
    json doc = with_method("staged");
    doc["search"]["stages"] = {{{"name", "heights"}, {"vary", {"R", "H0"}}, {"fixed", {{"n", 10}, {"material", 4}, {"r", 0.0015}}}},
                               {{"name", "coils"}, {"vary", {"n"}}}};
    const Problem p = problem_of(doc);
    const SearchOutcome out = run_search(p, parse_search(p), quiet());
    ASSERT_EQ(out.stages.size(), 2u);
    EXPECT_EQ(heights_of(out, out.stages[0].members), kAllHeights) << "staged";
    // The second stage takes H0 from the first's selected design.
    const double chosen = *out.evaluations[out.stages[0].selection.selected].design.H0;
    EXPECT_EQ(heights_of(out, out.stages[1].members), std::set<double>{chosen});
  }
  {
    json doc = continuous_doc();
    doc["constraints"] = json::array();
    doc.erase("reference");
    json snap = series_with_heights();
    snap["n"] = {5, 10, 15, 20, 25};
    snap["R"] = {0.015, 0.02, 0.025, 0.03, 0.0325};
    snap["r"] = {0.00075, 0.001, 0.0015, 0.002};
    doc["search"]["space"]["snap_series"] = snap;
    const Problem p = problem_of(doc);
    const SearchOutcome out = run_search(p, parse_search(p), quiet());
    EXPECT_EQ(heights_of(out, out.stages.back().members), kAllHeights) << "nlopt";
  }
}

TEST(DesignSpace, AStageMayNotNameAHeightTheSeriesDoesNotList) {
  json doc = with_method("staged");
  doc["search"]["space"]["series"].erase("H0");
  doc["search"]["stages"] = {{{"name", "a"}, {"vary", {"H0"}}}};
  EXPECT_THROW_MSG(spec_of(doc), kWhere + ": /search/stages/0/vary: value [\"H0\"]: each entry must be one of \"n\", "
                                          "\"material\", \"R\", \"r\"");
}

// Two designs that differ in one variable of the space only are two designs: a key that
// ignored one variable (two free heights becoming one design) fails here.
TEST(DesignKey, DistinguishesDesignsOverEveryVariableOfTheSpace) {
  Series s = two_of_each();
  const DesignSpace sp = DesignSpace::product(s);
  std::size_t stride = 1;  // design(stride) differs from design(0) in variable k only (the last varies fastest)
  for (std::size_t k = sp.variables().size(); k-- > 0;) {
    const std::string& name = sp.variables()[k].name;
    const Design a = sp.design(0), b = sp.design(stride);
    for (const DesignVariable& v : sp.variables())
      EXPECT_EQ(DesignSpace::value_of(a, v.name) == DesignSpace::value_of(b, v.name), v.name != name) << name << " / " << v.name;
    EXPECT_NE(design_key(a), design_key(b)) << "the key ignores " << name;
    stride *= sp.variables()[k].values.size();
  }
  ContinuousSpace c;
  c.materials = {1, 4};
  c.n_lo = 5, c.n_hi = 25, c.R_lo = 0.015, c.R_hi = 0.03, c.r_lo = 0.001, c.r_hi = 0.002;
  const DesignSpace box = DesignSpace::box(c);
  const std::vector<double> x0 = {0.0, 10.0, 0.02, 0.0015};
  for (std::size_t k = 0; k < box.variables().size(); ++k) {
    std::vector<double> x1 = x0;
    x1[k] = box.variables()[k].continuous ? x0[k] * 1.1 : 1.0;
    EXPECT_NE(design_key(box.decode(x0)), design_key(box.decode(x1))) << "the key ignores " << box.variables()[k].name;
  }
  // A stock list's rows: two parts of the same geometry are two designs (the part id).
  StockItem one, two;
  one.design = sp.design(0);
  one.design.part = "A-1";
  two = one;
  two.design.part = "A-2";
  const DesignSpace stock = DesignSpace::stock({one, two});
  EXPECT_NE(design_key(stock.design(0)), design_key(stock.design(1)));
}
