// The streamed results writer (write_results, write_results_file; io/documents.hpp) against
// the document writer it replaces in the CLI: the text must be to_json(r).dump(1) + "\n"
// byte for byte, and the digest it returns the SHA-256 of the file's bytes.
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "springopt/digest.hpp"
#include "springopt/io/problem.hpp"
#include "springopt/io/results.hpp"
#include "springopt/output_file.hpp"
#include "test_support.hpp"

namespace springopt {
namespace {

using json = nlohmann::json;

// A shipped problem with its own search, on a coarse workspace grid (the layout of the
// text does not depend on the accuracy; the coarse grid keeps the 1764-design products fast).
Results coarse_run(const std::string& name, bool full_detail) {
  const std::string file = std::string(SPRINGOPT_SOURCE_DIR) + "/problems/" + name;
  json doc = problem_document(load_problem(file));
  doc["model"]["workspace"] = {{"ny", 8}, {"ntheta", 4}, {"area_rel_tol", 0.01}, {"max_depth", 3}};
  Problem p = parse_problem(doc, file, std::string(SPRINGOPT_SOURCE_DIR) + "/problems");
  p.file = file;
  RunOptions o;
  o.threads = 2;
  o.full_detail = full_detail;
  return run_study(p, parse_search(p), o);
}

std::string streamed(const Results& r) {
  std::ostringstream s;
  write_results(r, s);
  return s.str();
}

std::string file_bytes(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Bugs caught: a key of the document written out of nlohmann's order (designs is spliced
// in among the sorted keys), an indent wrong at some depth of a row or of the head, a
// missing or extra comma between rows, a compact row written in full or the reverse, a
// trailing newline lost.
class ShippedEnumeration : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedEnumeration, TheStreamedTextIsTheDumpOfTheDocument) {
  for (bool full : {false, true}) {
    const Results r = coarse_run(GetParam(), full);
    const std::string expected = to_json(r).dump(1) + "\n";
    const std::string text = streamed(r);
    ASSERT_EQ(text.size(), expected.size()) << (full ? "full detail" : "compact rows");
    EXPECT_TRUE(text == expected) << (full ? "full detail" : "compact rows");
  }
}

INSTANTIATE_TEST_SUITE_P(ResultsStream, ShippedEnumeration,
                         ::testing::Values("zhang2020.json", "zhang2020-as-published.json", "zhang2020-full.json",
                                           "zhang2020-tradeoff3.json", "example-stock.json", "vendor-example.json"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// Bugs caught: the digest of a piece lost or counted twice, a file that differs from the
// text, a run record naming the digest of another text.
TEST(ResultsStream, TheFileHoldsTheTextAndTheDigestIsTheFilesSha256) {
  const Results r = coarse_run("zhang2020.json", false);
  testing::TempDir dir;
  const std::string f = dir.path() + "/r.json";
  const std::string digest = write_results_file(r, f).hex;
  const std::string bytes = file_bytes(f);
  EXPECT_EQ(bytes, to_json(r).dump(1) + "\n");
  EXPECT_EQ(digest, sha256_hex(bytes));
  EXPECT_EQ(digest, sha256_file(f));
}

// FIPS 180-4's two-block example, given in every split into two pieces and one byte at a
// time: the incremental digest must be the one of the whole (bugs: a pending partial block
// dropped, the length counted per piece, the padding of a block filled exactly).
TEST(ResultsStream, TheIncrementalSha256IsTheDigestOfTheWholeInAnySplit) {
  const std::string msg = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  const std::string want = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";  // FIPS 180-4, B.2
  ASSERT_EQ(sha256_hex(msg), want);
  for (std::size_t cut = 0; cut <= msg.size(); ++cut) {
    Sha256 h;
    h.update(std::string_view(msg).substr(0, cut));
    h.update(std::string_view(msg).substr(cut));
    EXPECT_EQ(h.hex(), want) << "cut at " << cut;
  }
  const std::string big(1000, 'a');
  Sha256 h;
  for (char c : big) h.update(std::string_view(&c, 1));
  EXPECT_EQ(h.hex(), sha256_hex(big));
  EXPECT_THROW(h.hex(), std::logic_error);
}

// Bugs caught: a half-written file left when the writer throws (the issue's "never a
// partial output file"), the previous file replaced anyway, the temporary left behind.
TEST(ResultsStream, AStreamedFileIsNotReplacedWhenItsWriterThrows) {
  testing::TempDir dir;
  const std::string f = dir.path() + "/r.json";
  write_file_atomically(f, "previous");
  EXPECT_THROW(write_file_atomically_streamed(f,
                                              [](const TextSink& put) {
                                                put(std::string(1u << 20, 'x'));  // more than one block: on disk already
                                                throw std::runtime_error("the writer failed");
                                              }),
               std::runtime_error);
  EXPECT_EQ(file_bytes(f), "previous");
  EXPECT_FALSE(std::filesystem::exists(temporary_for(f)));
  write_file_atomically_streamed(f, [](const TextSink& put) {
    put("one ");
    put(std::string(300000, 'y'));
    put(" two");
  });
  EXPECT_EQ(file_bytes(f), "one " + std::string(300000, 'y') + " two");
}

}  // namespace
}  // namespace springopt
