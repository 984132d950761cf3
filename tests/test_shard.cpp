// Sharding (issue "Performance", Beyond one machine): the shards of an enumeration run
// as separate processes by GNU parallel, merged, equal the one-process result.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "springopt/io/json_util.hpp"

namespace {

const std::string kCli = SPRINGOPT_CLI;
const std::string kRoot = SPRINGOPT_SOURCE_DIR;

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

std::string bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Shard, GnuParallelShardsMergeToTheOneProcessResult) {
  if (sh("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel not installed";
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("springopt_test_shard_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  nlohmann::json doc = springopt::read_json_file(kRoot + "/problems/zhang2020-full.json");
  doc["materials"] = {{"catalog", kRoot + "/catalogs/materials.json"}};
  doc["checks"]["tensile_catalog"] = kRoot + "/catalogs/tensile-strength.json";
  doc["search"]["space"]["series"] = {{"n", {5, 10}}, {"material", {1, 4, 6}}, {"R", {0.015, 0.02}}, {"r", {0.001, 0.0015}}};
  const std::string problem = (dir / "p.json").string();
  std::ofstream(problem) << doc.dump(2);

  const std::string one = (dir / "one.json").string();
  ASSERT_EQ(sh(kCli + " optimise " + problem + " --out " + one + " --quiet --threads 2 >/dev/null"), 0);
  const std::string parts = (dir / "part").string();
  ASSERT_EQ(sh("parallel --will-cite -j 2 " + kCli + " optimise " + problem + " --shard {}/3 --threads 1 --quiet --out " +
               parts + "{}.json ::: 0 1 2 >/dev/null"),
            0);
  const std::string merged = (dir / "merged.json").string();
  ASSERT_EQ(sh(kCli + " merge " + parts + "2.json " + parts + "0.json " + parts + "1.json --out " + merged + " >/dev/null"), 0);

  // Byte-identical: threads, timings and the list of parts are in the run records beside
  // the files (RESULTS.json.run), never in the results (docs/RESULTS-FORMAT.md).
  const std::string a = bytes(one), b = bytes(merged);
  EXPECT_EQ(springopt::read_json_file(one)["designs"].size(), 24u);
  EXPECT_TRUE(a == b) << "the merge of 3 shards differs from the one-process run (" << a.size() << " against " << b.size()
                      << " bytes)";
  EXPECT_EQ(springopt::read_json_file(dir / "merged.json.run").at("merged_from").size(), 3u);
  // Compact rows (docs/RESULTS-FORMAT.md): in the parts and the merge alike, for the designs
  // the results do not refer to; check reads them (a figure of a compact design, exactly).
  const nlohmann::json m = springopt::read_json_file(merged);
  const nlohmann::json* compact = nullptr;
  for (const auto& d : m["designs"])
    if (d.value("compact", false) && !compact) compact = &d;
  ASSERT_NE(compact, nullptr) << "24 designs, a front of a few: most rows are compact";
  const nlohmann::json& cd = (*compact)["design"];
  const std::string design = "n=" + cd["n"].dump() + ",material=" + cd["material"].dump() + ",R=" + cd["R"].dump() +
                             ",r=" + cd["r"].dump();
  const std::string aw = (*compact)["A_w"].dump(), mass = (*compact)["figures"]["mass"].dump();
  EXPECT_EQ(sh(kCli + " check " + merged + " --no-file-expectations --expect 'figure_range " + design + " A_w " + aw + " " +
               aw + "' --expect 'figure_range " + design + " mass " + mass + " " + mass + "' >/dev/null"),
            0);
  // A shard really holds a part only.
  const nlohmann::json p0 = springopt::read_json_file(parts + "0.json");
  EXPECT_EQ(p0["stages"][0]["members"].size(), 8u);
  EXPECT_EQ(p0["search"]["shard"]["count"], 3);

  // Bad merges: a shard twice, a missing shard.
  EXPECT_NE(sh(kCli + " merge " + parts + "0.json " + parts + "0.json " + parts + "1.json --out " + (dir / "x.json").string() +
               " 2>/dev/null"),
            0);
  EXPECT_NE(sh(kCli + " merge " + parts + "0.json " + parts + "1.json --out " + (dir / "x.json").string() + " 2>/dev/null"), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
  std::filesystem::remove_all(dir);
}

// The same with relative paths as a user types them (the problem, its stock list resolved
// against the problem's folder, the parts): the merge writes every path as the parts
// recorded it, so the bytes are those of the one-process run.
TEST(Shard, MergeOfRelativePathsIsByteIdentical) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("springopt_test_shard_rel_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string in_root = "cd " + kRoot + " && " + kCli;
  const std::string d = dir.string();
  ASSERT_EQ(sh(in_root + " optimise problems/example-stock.json --threads 2 --quiet --out " + d + "/one.json >/dev/null"), 0);
  for (const char* k : {"0", "1"})
    ASSERT_EQ(sh(in_root + " optimise problems/example-stock.json --shard " + k + "/2 --threads 1 --quiet --out " + d +
                 "/part" + k + ".json >/dev/null"),
              0);
  ASSERT_EQ(sh("cd " + d + " && " + kCli + " merge part1.json part0.json --out merged.json >/dev/null"), 0);
  EXPECT_TRUE(bytes(d + "/one.json") == bytes(d + "/merged.json"));
  std::filesystem::remove_all(dir);
}
