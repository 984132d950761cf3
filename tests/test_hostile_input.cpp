// Hostile input at the library level (issue 15): the strict JSON reader (depth, duplicate
// keys, overflow, size), the hard bounds on physical quantities, SHA-256 digests against
// FIPS 180-4's published vectors, and results-file validation. Each test names the bug it
// would catch.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "springopt/io/problem.hpp"
#include "springopt/bounds.hpp"
#include "springopt/digest.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/problem.hpp"
#include "springopt/results.hpp"
#include "test_support.hpp"

using namespace springopt;
using nlohmann::json;
using springopt::testing::error_of;
using springopt::testing::TempDir;

namespace {

const std::string kProblems = SPRINGOPT_SOURCE_DIR "/problems";

std::string nested(int depth, const std::string& open, const std::string& close) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += open;
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}

}  // namespace

// ---- JSON ----------------------------------------------------------------------------------

// Bug caught: the recursive DOM copy/dump overflowing the stack on 100,000 nested arrays.
TEST(StrictJson, DepthIsLimitedWithThePathOfTheDeepValue) {
  EXPECT_NO_THROW(parse_json_text(nested(kMaxJsonDepth, "[", "]"), "t.json"));
  const std::string msg = error_of([] { parse_json_text(nested(100000, "[", "]"), "t.json"); });
  EXPECT_EQ(msg.rfind("t.json: /0/0/0/", 0), 0u) << msg;
  EXPECT_NE(msg.find(": value [...]: nested deeper than 64 levels of arrays and objects"), std::string::npos) << msg;
  const std::string obj = error_of([] {
    std::string s = "{\"description\": ";
    for (int i = 0; i < 70; ++i) s += "{\"a\": ";
    s += "1";
    for (int i = 0; i < 71; ++i) s += "}";
    parse_json_text(s, "p.json");
  });
  EXPECT_EQ(obj.rfind("p.json: /description/a/a/", 0), 0u) << obj;
}

// Bug caught: the last of two equal keys silently winning.
TEST(StrictJson, DuplicateKeysAreErrors) {
  EXPECT_THROW_MSG(parse_json_text(R"({"joint": {"a": 0.08, "a": 0.02}})", "p.json"),
                   "p.json: /joint/a: value 0.02: duplicate key \"a\" (each key at most once in an object: a later "
                   "value would silently replace the earlier)");
  EXPECT_THROW_MSG(parse_json_text(R"([{"x": 1}, {"y": 1, "y": [1]}])", "p.json"),
                   "p.json: /1/y: value [...]: duplicate key \"y\" (each key at most once in an object: a later "
                   "value would silently replace the earlier)");
  // The same key in different objects is fine.
  EXPECT_NO_THROW(parse_json_text(R"({"a": {"a": 1}, "b": {"a": 2}})", "p.json"));
}

// Bug caught: nlohmann's out_of_range 406 escaping as "internal error" (exit 1).
TEST(StrictJson, NumberOverflowIsAnInputErrorWithItsPath) {
  EXPECT_THROW_MSG(parse_json_text(R"({"limits": {"T_max": 1e999}})", "p.json"),
                   "p.json: /limits/T_max: value 1e999: number out of the range of a double (magnitude above 1.8e308)");
  EXPECT_THROW_MSG(parse_json_text(R"({"r": [1, 2, -1e400]})", "p.json"),
                   "p.json: /r/2: value -1e400: number out of the range of a double (magnitude above 1.8e308)");
  // Underflow to zero or a subnormal is a finite number, as strtod reads it.
  EXPECT_EQ(parse_json_text("[1e-400]", "p.json")[0].get<double>(), 0.0);
}

TEST(StrictJson, SyntaxErrorsKeepLineAndColumnAndNameTheFile) {
  const std::string msg = error_of([] { parse_json_text("{\n \"a\": [1, }", "p.json"); });
  EXPECT_EQ(msg.rfind("p.json: malformed JSON: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("line 2, column"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(inside /a"), std::string::npos) << msg;
}

// Bug caught: a huge file read whole before any check (bad_alloc as "internal error").
TEST(StrictJson, SizeLimitIsCheckedBeforeReading) {
  TempDir dir("json");
  const std::string f = dir.write("big.json", "[" + std::string(2000, ' ') + "1]");
  EXPECT_NO_THROW(read_json_file(f));
  EXPECT_THROW_MSG(read_json_file(f, 1000),
                   f + ": file of 2003 bytes: exceeds the limit of 1000 bytes for a JSON input (docs/PROBLEM-FORMAT.md, Limits)");
  EXPECT_THROW_MSG(read_json_file(dir.path()), dir.path() + ": is a folder, not a JSON file");
}

// ---- Bounds --------------------------------------------------------------------------------

// Bug caught: n = 1e8 accepted (a 10-minute evaluation), r = 1e-300 giving NaN tensions.
TEST(Bounds, SpringBoundsRejectAbsurdValuesAndAcceptThePapersSeries) {
  using bounds::spring_violation;
  // Every design of the paper's series (n 5..25, R 15..32.5 mm, r 0.75..2 mm, H0 0.105 m).
  for (double n : {5.0, 25.0})
    for (double R : {0.015, 0.0325})
      for (double r : {0.00075, 0.002}) EXPECT_FALSE(spring_violation(n, R, r, 0.105)) << n << " " << R << " " << r;
  EXPECT_EQ(spring_violation(1e8, 0.015, 0.0015, 0.105).key, "n");
  EXPECT_EQ(spring_violation(10, 0.015, 1e-300, 0.105).key, "r");
  EXPECT_EQ(spring_violation(10, 1e300, 0.0015, 0.105).key, "R");
  EXPECT_EQ(spring_violation(10, 0.015, 0.0015, 1e300).key, "H0");
  EXPECT_EQ(spring_violation(std::nan(""), 0.015, 0.0015, 0.105).key, "n");
  EXPECT_EQ(spring_violation(10, std::nan(""), 0.0015, 0.105).key, "R");
  // Index R/r above 200 (EN 15800's 20, ten-fold).
  EXPECT_EQ(spring_violation(2, 0.5, 0.002, 0.105).key, "R");
  // n·2r < H0: 40 coils of 3 mm wire are 0.12 m solid, taller than 0.105 m.
  const auto v = spring_violation(40, 0.015, 0.0015, 0.105);
  EXPECT_EQ(v.key, "n");
  EXPECT_EQ(v.rule, "n·2r = 0.12 m must be < H0 = 0.105 m (the active coils pressed solid must be shorter than the free height)");
}

TEST(Bounds, ProblemQuantitiesAreBoundedWithReasons) {
  json doc = read_json_file(kProblems + "/zhang2020.json");
  auto error_with = [&](const std::string& ptr, const json& v) {
    json d = doc;
    d[json::json_pointer(ptr)] = v;
    return error_of([&] { parse_problem(d, "p.json", kProblems); });
  };
  EXPECT_EQ(error_with("/joint/a", 1e300),
            "p.json: /joint/a: value 1e+300: must be in [0, 10] m (ten times EN 15800's longest spring bounds the joint "
            "around it; docs/PROBLEM-FORMAT.md, Bounds)");
  EXPECT_EQ(error_with("/joint/external_wrench/F_x", -2e6),
            "p.json: /joint/external_wrench/F_x: value -2000000.0: must be in [-1e+06, 1e+06] N (1 MN breaks a 40 mm "
            "steel wire rope; docs/PROBLEM-FORMAT.md, Bounds)");
  EXPECT_NE(error_with("/joint/external_wrench/M_z", 1e7).find("/joint/external_wrench/M_z: value 10000000.0: must be in"),
            std::string::npos);
  EXPECT_NE(error_with("/limits/T_max", 1e9).find("/limits/T_max: value 1000000000.0: must be in [0, 1e+06] N"), std::string::npos);
  EXPECT_NE(error_with("/limits/y_max", 95.0).find("/limits/y_max: value 95.0: must be in [0, 10] m"), std::string::npos);
  EXPECT_NE(error_with("/spring/free_height", 105.0).find("/spring/free_height: value 105.0: must be in [0, 6.3] m"),
            std::string::npos);
  EXPECT_NE(error_with("/cable/E_c", 1e15).find("/cable/E_c: value 1e+15: must be in [0, 1.2e+12] Pa"), std::string::npos);
  EXPECT_NE(error_with("/design/n", 1e8).find("/design/n: value 100000000"), std::string::npos);
  EXPECT_NE(error_with("/design/r", 1e-300).find("/design/r: value 1e-300: must be in [3.5e-06, 0.08] m"), std::string::npos);
  // The --design text goes through the same rule.
  const Problem p = parse_problem(doc, "p.json", kProblems);
  EXPECT_THROW_MSG(make_spring(p, parse_design("n=1e8,material=4,R=0.015,r=0.0015")),
                   "--design: n=100000000: must be in [1, 10000] active coils (EN 15800: L0 <= 630 mm holds at most "
                   "9000 coils of its thinnest wire)");
}

// Bugs caught: a bound written with < where <= is meant (a material at the bound refused),
// a bound that lets NaN through, G checked against a constant instead of E, the MPa/Pa
// conversion of Rm applied twice or not at all.
TEST(Bounds, MaterialBoundsIncludeTheirEndsAndRefuseUnitSlipsAndNaN) {
  const double nan = std::nan("");
  EXPECT_EQ(bounds::modulus_rule(1e9), "");
  EXPECT_EQ(bounds::modulus_rule(1.2e12), "");
  EXPECT_NE(bounds::modulus_rule(std::nextafter(1e9, 0.0)), "");
  EXPECT_NE(bounds::modulus_rule(206.0), "");  // GPa written as Pa
  EXPECT_NE(bounds::modulus_rule(nan), "");
  // G in [E/4, E]: every material of the paper's Table 2 (beryllium bronze: G/E = 0.325).
  for (const auto& [E, G] : std::vector<std::pair<double, double>>{
           {206e9, 78.5e9}, {185e9, 70e9}, {195e9, 73e9}, {93.1e9, 40.2e9}, {129.4e9, 42.1e9}, {195e9, 81.5e9}})
    EXPECT_EQ(bounds::shear_modulus_rule(G, E), "") << E << " " << G;
  EXPECT_EQ(bounds::shear_modulus_rule(50e9, 200e9), "");
  EXPECT_EQ(bounds::shear_modulus_rule(200e9, 200e9), "");
  EXPECT_NE(bounds::shear_modulus_rule(std::nextafter(50e9, 0.0), 200e9), "");
  EXPECT_NE(bounds::shear_modulus_rule(78.5e6, 206e9), "");  // G in kPa beside E in Pa
  EXPECT_NE(bounds::shear_modulus_rule(nan, 206e9), "");
  EXPECT_EQ(bounds::shear_modulus_rule(20e9, 93.1e9),
            "must be in [E/4, E] = [2.3275e+10, 9.31e+10] Pa for E = 9.31e+10 Pa (Poisson's ratio E/(2G) - 1 = 1.3275 "
            "must be in [-0.5, 1]; a G in another unit than E is outside)");
  EXPECT_EQ(bounds::density_rule(500.0), "");
  EXPECT_EQ(bounds::density_rule(25000.0), "");
  EXPECT_NE(bounds::density_rule(7.85), "");  // g/cm^3
  EXPECT_NE(bounds::density_rule(nan), "");
  // Rm in Pa; the rule quotes MPa.
  EXPECT_EQ(bounds::tensile_strength_rule(50e6), "");
  EXPECT_EQ(bounds::tensile_strength_rule(10e9), "");
  EXPECT_EQ(bounds::tensile_strength_rule(2000e6), "");
  EXPECT_NE(bounds::tensile_strength_rule(2000.0), "");   // MPa taken as Pa
  EXPECT_NE(bounds::tensile_strength_rule(2000e12), "");  // Pa in an MPa column
  EXPECT_NE(bounds::tensile_strength_rule(nan), "");
  EXPECT_NE(bounds::tensile_strength_rule(2.0).find("must be in [50, 10000] MPa"), std::string::npos);
}

// ---- Digests -------------------------------------------------------------------------------

// FIPS 180-4 / NIST CSRC example vectors: "abc", the empty string, the 448-bit message
// (padding into a second block) and one million 'a' (many blocks).
TEST(Digest, Sha256MatchesThePublishedVectors) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
