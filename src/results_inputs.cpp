// The inputs a results file was computed from, with their SHA-256 digests, and the checks
// `merge` makes with them: every part must come from the same problem document and the
// same catalogue bytes, and the catalogues are re-read from the absolute folder the
// parts recorded (never resolved against the current folder) and must still match.
#include <filesystem>

#include "springopt/digest.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/io/problem.hpp"
#include "springopt/results.hpp"
#include "springopt/paths.hpp"

namespace springopt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string absolute(const std::string& file) {
  std::error_code ec;
  const fs::path a = fs::absolute(file, ec);
  return ec ? file : a.lexically_normal().string();
}

}  // namespace

json input_digests(const Problem& p, const SearchSpec& s) {
  json inputs = json::array();
  inputs.push_back({{"role", "problem"}, {"file", p.file}, {"sha256", sha256_hex(problem_document(p).dump())},
                    {"digest_of", "the problem document as parsed (compact JSON)"}});
  auto add = [&](const char* role, const std::string& file) {
    if (file.empty() || file == "inline") return;
    inputs.push_back({{"role", role}, {"file", absolute(file)}, {"sha256", sha256_file(file)}, {"digest_of", "file bytes"}});
  };
  add("materials", p.materials_source);
  if (!p.checks.tensile_catalog.empty()) {
    add("tensile_strength", resolve_path(folder_of(p.file), p.checks.tensile_catalog));
  }
  add(s.kind == SpaceKind::stock ? "stock_list" : "series", s.space_source);
  return inputs;
}

std::string problem_folder(const Problem& p) { return absolute(folder_of(p.file)); }

Problem merge_problem(const std::vector<json>& parts, const std::vector<std::string>& files, SearchSpec* spec) {
  const json& first = parts.front();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].contains("inputs") || !parts[i].at("problem").contains("folder"))
      throw InputError(input_error_message(files[i], "/inputs", json(json::value_t::discarded),
                                           "required to merge: the part records no input digests (written by an "
                                           "older springopt; run the shards again)"));
    if (!parts[i].at("inputs").is_array() || !parts[i].at("problem").at("folder").is_string())
      throw InputError(input_error_message(files[i], "/inputs", parts[i].at("inputs"),
                                           "must be an array of {role, file, sha256}, with /problem/folder a string"));
    if (parts[i].at("inputs") != first.at("inputs"))
      throw InputError(input_error_message(files[i], "/inputs", parts[i].at("inputs"),
                                           "differs from " + files[0] +
                                               "'s: the parts were computed from different problems or catalogue contents"));
  }
  // Resolve catalogues against the problem's folder as the parts recorded it (absolute).
  const std::string pfile = first.at("problem").at("file");
  const std::string folder = first.at("problem").at("folder");
  Problem p = parse_problem(first.at("problem").at("document"), pfile, folder);
  p.file = (fs::path(folder) / fs::path(pfile).filename()).string();
  *spec = parse_study(first.at("problem").at("document"), p);
  const json now = input_digests(p, *spec);
  const json& then = first.at("inputs");
  for (std::size_t k = 1; k < now.size(); ++k) {  // [0] is the document, compared above
    bool same = false;
    for (const json& t : then) same = same || (t.value("file", "") == now[k].at("file") && t.value("sha256", "") == now[k].at("sha256"));
    if (!same)
      throw InputError(now[k].at("file").get<std::string>() + ": sha256 " + now[k].at("sha256").get<std::string>() +
                       ": differs from the digest the parts recorded (" + files[0] +
                       ": /inputs): the catalogue changed since the shards were computed; run them again");
  }
  return p;  // p.file: the absolute path (the caller records the original name)
}

}  // namespace springopt
