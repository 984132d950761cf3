// The input side of the io layer: a problem file is parsed once and its document kept as
// the compact text nlohmann writes; load_study reads the same study parse_search reads; and
// the value types the problem file and the results share (Design, ModelOptions) read back
// what their writers wrote. A loader that drops or re-orders a section, a document kept in
// another spelling, or a writer and reader that disagree on a key fail here.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "springopt/io/values.hpp"
#include "test_support.hpp"

namespace springopt {
namespace {

using nlohmann::json;
const std::string kSource = SPRINGOPT_SOURCE_DIR;
const std::string kZhang = kSource + "/problems/zhang2020.json";

TEST(IoLoad, TheDocumentIsTheCompactTextOfTheFileAndParsesBackToIt) {
  const Problem p = load_problem(kZhang);
  const json file = read_json_file(kZhang);
  EXPECT_EQ(p.document, file.dump());  // compact: no spaces, keys in nlohmann's order
  EXPECT_EQ(p.document.find('\n'), std::string::npos);
  EXPECT_EQ(problem_document(p), file);
  EXPECT_TRUE(problem_document(Problem{}).is_null());  // a Problem not read from a document
}

TEST(IoLoad, LoadStudyReadsTheStudyParseSearchReads) {
  for (const char* name : {"zhang2020.json", "example-stock.json", "example-continuous.json"}) {
    SCOPED_TRACE(name);
    const std::string file = kSource + "/problems/" + name;
    const LoadedStudy s = load_study(file);
    ASSERT_TRUE(s.study.has_value());
    const Problem p = load_problem(file);
    const SearchSpec again = parse_search(p);
    EXPECT_EQ(s.problem.document, p.document);
    EXPECT_EQ(s.problem.file, file);
    EXPECT_EQ(s.study->kind, again.kind);
    EXPECT_EQ(s.study->method(), again.method());
    EXPECT_EQ(s.study->space_source, again.space_source);
    EXPECT_EQ(expand(s.study->series).size(), expand(again.series).size());
    EXPECT_EQ(s.study->stock.size(), again.stock.size());
    EXPECT_EQ(s.study->strategy.index(), again.strategy.index());
    EXPECT_EQ(s.study->objectives.size(), again.objectives.size());
    EXPECT_EQ(s.study->constraints.size(), again.constraints.size());
    EXPECT_EQ(to_json(s.study->selection), to_json(again.selection));
    EXPECT_EQ(s.study->reference.has_value(), again.reference.has_value());
  }
}

TEST(IoLoad, AProblemWithoutSearchHasNoStudy) {
  json doc = read_json_file(kZhang);
  for (const char* k : {"search", "objectives", "selection", "reference"}) doc.erase(k);
  doc["materials"]["catalog"] = kSource + "/catalogs/materials.json";  // absolute: the file is elsewhere
  doc["checks"]["tensile_catalog"] = kSource + "/catalogs/tensile-strength.json";
  const std::string file = ::testing::TempDir() + "io_load_no_search.json";
  std::ofstream(file) << doc.dump(1);
  const LoadedStudy s = load_study(file);
  EXPECT_FALSE(s.study.has_value());
  EXPECT_EQ(s.problem.name, "zhang2020");
  EXPECT_EQ(problem_document(s.problem), doc);
  std::remove(file.c_str());
}

TEST(IoLoad, AStudyErrorNamesTheFileAndPathAsParseSearchDoes) {
  json doc = read_json_file(kZhang);
  doc["search"]["method"] = "newton";
  Problem p = parse_problem(doc, "p.json", kSource + "/problems");
  p.file = kSource + "/problems/p.json";  // parse_problem names it "<memory>"; the study resolves against it
  EXPECT_THROW_MSG(parse_study(doc, p),
                   p.file + ": /search/method: value \"newton\": must be one of \"enumerate\", \"staged\", \"nlopt\", \"nsga2\"");
}

// The shipped catalogues read, written and read again: every field of every item comes back
// (a key the writer leaves out, or spells differently from the reader, fails), and the
// second writing is the same document.
TEST(IoRoundTrip, TheShippedMaterialsCatalogue) {
  const std::vector<Material> mats = load_materials(kSource + "/catalogs/materials.json");
  ASSERT_GE(mats.size(), 5u);
  const json written = to_json(mats);
  const std::vector<Material> back = parse_materials(written, "written", "/materials");
  ASSERT_EQ(back.size(), mats.size());
  for (std::size_t i = 0; i < mats.size(); ++i) {
    const Material &a = mats[i], &b = back[i];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.aliases, a.aliases);
    EXPECT_EQ(b.standard, a.standard);
    EXPECT_EQ(b.E, a.E);
    EXPECT_EQ(b.G, a.G);
    EXPECT_EQ(b.density, a.density);
    EXPECT_EQ(b.source, a.source);
  }
  EXPECT_EQ(to_json(back), written);
  // The catalogue has items with and without the optional fields: both forms are exercised.
  EXPECT_TRUE(std::any_of(mats.begin(), mats.end(), [](const Material& m) { return !m.aliases.empty(); }));
  EXPECT_TRUE(std::any_of(mats.begin(), mats.end(), [](const Material& m) { return m.density.has_value(); }));
}

TEST(IoRoundTrip, SeriesWithAndWithoutFreeHeights) {
  const Series paper = load_series(kSource + "/catalogs/zhang2020-series.json");
  Series with_h0 = paper;
  with_h0.H0 = {0.1, 0.105};
  with_h0.description.clear();
  for (const Series& s : {paper, with_h0}) {
    const json written = to_json(s);
    const Series back = parse_series(written, "written", "");
    EXPECT_EQ(back.description, s.description);
    EXPECT_EQ(back.source, s.source);
    EXPECT_EQ(back.n, s.n);
    EXPECT_EQ(back.material, s.material);
    EXPECT_EQ(back.R, s.R);
    EXPECT_EQ(back.r, s.r);
    EXPECT_EQ(back.H0, s.H0);
    EXPECT_EQ(to_json(back), written);
  }
  // The paper's search space: 7 n x 6 materials x 7 R x 6 r = 1764 designs (its Section 5).
  EXPECT_EQ(paper.n.size() * paper.material.size() * paper.R.size() * paper.r.size(), 1764u);
}

TEST(IoRoundTrip, DesignWithEveryOptionalField) {
  Design d;
  d.n = 10.5;
  d.material = 4;
  d.R = 0.015;
  d.r = 0.0015;
  d.H0 = 0.105;
  d.part = "LC 030 / \"B\"";
  d.Rm = 1.75e9;
  auto v = std::make_shared<VendorData>();
  v->source = "stock.csv";
  v->row = 7;
  v->headers = std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"Part", "Rate (N/mm)"});
  v->cells = {"LC 030", "1.25"};
  v->rate = 1250.0;
  v->price = 3.5;
  v->currency = "EUR";
  v->rate_tolerance = 0.05;
  d.vendor = v;
  const Design back = design_from_json(to_json(d), "results");
  EXPECT_EQ(to_json(back), to_json(d));
  EXPECT_EQ(back.n, d.n);
  EXPECT_EQ(back.material, d.material);
  EXPECT_EQ(back.R, d.R);
  EXPECT_EQ(back.r, d.r);
  EXPECT_EQ(back.H0, d.H0);
  EXPECT_EQ(back.part, d.part);
  EXPECT_EQ(back.Rm, d.Rm);
  ASSERT_TRUE(back.vendor);
  EXPECT_EQ(*back.vendor->headers, *v->headers);
  EXPECT_EQ(back.vendor->cells, v->cells);
  EXPECT_EQ(back.vendor->rate, v->rate);
  EXPECT_FALSE(back.vendor->stock.has_value());  // null in the file, absent again
  EXPECT_EQ(back.vendor->rate_tolerance, 0.05);
}

TEST(IoRoundTrip, DesignWithoutOptionalFieldsStaysWithout) {
  Design d;
  d.n = 10;  // whole: written as the integer 10
  d.material = 1;
  d.R = 0.02;
  d.r = 0.002;
  const json j = to_json(d);
  EXPECT_EQ(j.dump(), "{\"R\":0.02,\"material\":1,\"n\":10,\"r\":0.002}");
  const Design back = design_from_json(j, "results");
  EXPECT_FALSE(back.H0.has_value());
  EXPECT_FALSE(back.Rm.has_value());
  EXPECT_FALSE(back.vendor);
  EXPECT_EQ(to_json(back), j);
  EXPECT_THROW_MSG(design_from_json(json{{"n", 10}, {"material", 1}, {"R", 0.02}, {"r", 0.002}, {"colour", "red"}}, "f.json"),
                   "f.json: /colour: value \"red\": unknown key \"colour\" (allowed: n, material, R, r, H0, part, Rm, vendor)");
}

TEST(IoRoundTrip, ModelOptionsWithABudget) {
  // to_json writes every field (test_problem.cpp: Problem.ModelOptionsRoundTrip), so equal
  // JSON is equal options; the section budget is written only when set.
  ModelOptions m;
  EXPECT_EQ(to_json(model_from_json(to_json(m), "m")), to_json(m));
  m.spring.dx_form = DxForm::exact;
  m.workspace.max_sections = 1000;
  const ModelOptions back = model_from_json(to_json(m), "m");
  EXPECT_EQ(back.workspace.max_sections, 1000);
  EXPECT_EQ(back.spring.dx_form, DxForm::exact);
  EXPECT_EQ(to_json(back), to_json(m));
}

}  // namespace
}  // namespace springopt
