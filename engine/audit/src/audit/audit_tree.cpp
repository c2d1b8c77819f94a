// The audit of a results tree: every manifest against its artefact and its inputs.
#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include <signal.h>

#include <cerrno>

#include "repose/audit/audit.hpp"
#include "repose/error.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace repose::audit {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::missing:
      return "MISSING";
    case Kind::changed:
      return "CHANGED";
    case Kind::stale:
      return "STALE";
    case Kind::untracked:
      return "UNTRACKED";
    case Kind::invalid:
      return "INVALID";
    case Kind::temporary:
      return "TEMPORARY";
    case Kind::tampered:
      return "TAMPERED";
    case Kind::downstream:
      return "DOWNSTREAM";
    case Kind::unchained:
      return "UNCHAINED";
  }
  return "?";
}

namespace {

constexpr std::string_view kSuffix = ".manifest.json";
// experiments/ holds the experiment registry's snapshots (docs/workflow.md, "Experiments"):
// copies of earlier artefacts whose inputs are, by design, the live tree's older versions.
const std::set<std::string> kSkipDirs = {"logs", "benchmarks", ".snakemake", "experiments"};
// The experiment registry (workflow/scripts/repose_workflow/experiments.py) and SQLite's journal
// beside it: a record of invocations, not an artefact of any rule.
const std::set<std::string> kSkipFiles = {"experiments.sqlite", "experiments.sqlite-journal",
                                          "experiments.sqlite-wal", "experiments.sqlite-shm"};

bool is_manifest(const fs::path& p) {
  const std::string s = p.filename().string();
  return s.size() > kSuffix.size() &&
         s.compare(s.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0;
}

std::string key_of(const fs::path& p) {
  return fs::weakly_canonical(p).string();
}

class Hasher {
 public:
  // Hashes each file once however many manifests name it.
  const std::string& operator()(const fs::path& p) {
    auto k = key_of(p);
    auto it = cache_.find(k);
    if (it == cache_.end()) it = cache_.emplace(k, sha256_file(p)).first;
    return it->second;
  }

 private:
  std::map<std::string, std::string> cache_;
};

std::string short_hash(const std::string& h) {
  return h.substr(0, 12);
}

// A writer's temporary: the engine's ".X.tmp.PID" (engine/common/src/io/atomic_file.cpp), the
// workflow's ".X.PID.XXXXXXXX.tmp" (atomic_output; ".X.XXXXXXXX.tmp" before it had the PID) and
// ".STEM.PID.tmp.EXT" (a figure). Sets the file it stands for and the PID (0 if none).
bool is_temporary(const std::string& name, std::string& target, long& pid) {
  static const std::regex engine(R"(\.(.+)\.tmp\.([0-9]{1,9}))");
  static const std::regex script(R"(\.(.+)\.([0-9]{1,9})\.[A-Za-z0-9_]+\.tmp)");
  static const std::regex legacy(R"(\.(.+)\.[a-z0-9_]{8}\.tmp)");
  static const std::regex figure(R"(\.(.+)\.([0-9]{1,9})\.tmp(\.[A-Za-z0-9]+))");
  std::smatch m;
  if (std::regex_match(name, m, engine) || std::regex_match(name, m, script)) {
    target = m[1];
    pid = std::stol(m[2]);
    return true;
  }
  if (std::regex_match(name, m, figure)) {
    target = std::string(m[1]) + std::string(m[3]);
    pid = std::stol(m[2]);
    return true;
  }
  if (std::regex_match(name, m, legacy)) {
    target = m[1];
    pid = 0;
    return true;
  }
  return false;
}

bool process_alive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH);
}

constexpr std::string_view kChainSchema1 = "repose.manifest/1";

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::binary: return "binary";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

// "" when manifest m has every field the audit reads, with its type; else "field 'NAME': WHY"
// for the first that has not.
std::string invalid_field(const json& m) {
  if (!m.is_object()) return fmt::format("not a JSON object but {}", type_name(m));
  auto check = [](const json& obj, const std::string& key, const std::string& name,
                  json::value_t want, const char* want_name, bool required) -> std::string {
    if (!obj.contains(key))
      return required ? fmt::format("field '{}': missing", name) : std::string();
    const json& v = obj.at(key);
    if (v.type() != want)
      return fmt::format("field '{}': {}, not {}", name, type_name(v), want_name);
    return "";
  };
  using vt = json::value_t;
  for (const char* k : {"artefact", "sha256"})
    if (auto why = check(m, k, k, vt::string, "a string", true); !why.empty()) return why;
  if (auto why = check(m, "schema", "schema", vt::string, "a string", false); !why.empty())
    return why;
  if (auto why = check(m, "inputs", "inputs", vt::array, "an array", true); !why.empty())
    return why;
  const json& inputs = m.at("inputs");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string at = fmt::format("inputs[{}]", i);
    if (!inputs[i].is_object())
      return fmt::format("field '{}': {}, not an object", at, type_name(inputs[i]));
    if (auto why = check(inputs[i], "path", at + ".path", vt::string, "a string", true);
        !why.empty())
      return why;
    if (auto why = check(inputs[i], "sha256", at + ".sha256", vt::string, "a string", true);
        !why.empty())
      return why;
    if (auto why = check(inputs[i], "manifest_sha256", at + ".manifest_sha256", vt::string,
                         "a string", false);
        !why.empty())
      return why;
  }
  if (m.contains("digest")) {
    const json& d = m.at("digest");
    if (!d.is_object()) return fmt::format("field 'digest': {}, not an object", type_name(d));
    if (auto why = check(d, "sha256", "digest.sha256", vt::string, "a string", true);
        !why.empty())
      return why;
    if (auto why = check(d, "fields", "digest.fields", vt::object, "an object", false);
        !why.empty())
      return why;
  }
  return "";
}

std::string field_digest(const json& v) {
  return sha256_bytes(canonical_json(v)).substr(0, 16);
}

std::string join(const std::vector<std::string>& v, std::size_t at_most = 0) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (at_most && i == at_most) {
      out += fmt::format(", ... ({} more)", v.size() - at_most);
      break;
    }
    out += (i ? ", " : "") + v[i];
  }
  return out;
}

std::string quoted(const std::vector<std::string>& v) {
  std::vector<std::string> q;
  for (const auto& x : v) q.push_back("'" + x + "'");
  return join(q);
}


}  // namespace

Report audit_tree(const fs::path& dir, const fs::path& root) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "not a directory");
  Report report;
  Hasher hash;
  std::vector<fs::path> manifests, files;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->is_directory() && kSkipDirs.count(it->path().filename().string())) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    if (kSkipFiles.count(it->path().filename().string())) continue;
    (is_manifest(it->path()) ? manifests : files).push_back(it->path());
  }
  std::sort(manifests.begin(), manifests.end());
  std::sort(files.begin(), files.end());

  std::set<std::string> described;  // artefacts that have a manifest
  // The dependency graph, for the blast radius: artefact or input (by key_of) -> the artefacts
  // whose manifests name it as an input; and what to call each node.
  std::map<std::string, std::set<std::string>> consumers;
  std::map<std::string, std::string> name_of;
  // The causes of findings, by key: what changed, went missing, was tampered with or cannot be
  // read, or an input whose bytes or manifest differ from what a consumer recorded.
  // A finding about the node itself names it over a consumer's record of it.
  std::map<std::string, std::string> causes;
  auto cause = [&](const std::string& key, const std::string& name) { causes[key] = name; };
  auto cause_at_consumer = [&](const std::string& key, const std::string& name) {
    causes.emplace(key, name);
  };
  std::vector<std::string> unchained;

  for (const auto& mpath : manifests) {
    ++report.manifests;
    const std::string ms = mpath.string();
    // The artefact a manifest stands beside, also when the manifest cannot be read: it is
    // described (not UNTRACKED), and what was made from it is in the blast radius.
    const std::string mname = mpath.filename().string();
    const fs::path beside = mpath.parent_path() / mname.substr(0, mname.size() - kSuffix.size());
    described.insert(key_of(beside));
    json m;
    try {
      std::ifstream in(mpath);
      m = json::parse(in);
    } catch (const std::exception& e) {
      report.findings.push_back({Kind::invalid, ms, fmt::format("not JSON: {}", e.what())});
      cause(key_of(beside), ms);
      continue;
    }
    if (const std::string why = invalid_field(m); !why.empty()) {
      report.findings.push_back({Kind::invalid, ms, why});
      cause(key_of(beside), ms);
      continue;
    }
    const fs::path artefact = mpath.parent_path() / m["artefact"].get<std::string>();
    const std::string akey = key_of(artefact);
    described.insert(akey);
    // Relative to the audited folder, so that a radius of dozens stays readable.
    name_of[akey] = artefact.lexically_relative(dir).string();

    // The manifest against its own digest.
    bool tampered = false;
    std::vector<std::string> edited;
    std::string tamper_detail;
    const std::string schema = m.value("schema", std::string(kChainSchema1));
    if (m.contains("digest")) {
      const json& d = m["digest"];
      const json want = manifest_digest(m);
      if (want["sha256"] != d["sha256"]) {
        tampered = true;
        std::vector<std::string> added, removed;
        if (d.contains("fields")) {
          const json& had = d["fields"];
          for (auto it = want["fields"].begin(); it != want["fields"].end(); ++it) {
            if (!had.contains(it.key()))
              added.push_back(it.key());
            else if (had[it.key()] != it.value())
              edited.push_back(it.key());
          }
          for (auto it = had.begin(); it != had.end(); ++it)
            if (!want["fields"].contains(it.key())) removed.push_back(it.key());
        }
        std::vector<std::string> parts;
        if (!edited.empty()) parts.push_back(quoted(edited) + " edited");
        if (!added.empty()) parts.push_back(quoted(added) + " added");
        if (!removed.empty()) parts.push_back(quoted(removed) + " removed");
        tamper_detail =
            "its content differs from its own digest (sha256 " +
            short_hash(want["sha256"].get<std::string>()) + ", recorded " +
            short_hash(d["sha256"].get<std::string>()) + "): " +
            (parts.empty() ? std::string("which field cannot be told (its field digests were "
                                         "edited too)")
                           : "field " + join(parts)) +
            "; changed after the job wrote it";
      }
    } else if (schema == kChainSchema1) {
      unchained.push_back(ms);
    } else {
      tampered = true;
      tamper_detail = fmt::format(
          "it has no digest, which its schema {} requires (removed after the job wrote it)",
          schema);
    }

    if (!fs::exists(artefact)) {
      if (tampered) report.findings.push_back({Kind::tampered, ms, tamper_detail});
      report.findings.push_back({Kind::missing, artefact.string(),
                                 fmt::format("described by {} but absent", ms)});
      cause(akey, artefact.string());
      continue;
    }
    const std::string recorded = m["sha256"].get<std::string>();
    const std::string now = hash(artefact);
    bool changed = now != recorded;
    // An edited "sha256" record: when the field digest still matches the artefact's bytes, the
    // record is what changed, not the artefact.
    if (changed && tampered &&
        std::find(edited.begin(), edited.end(), "sha256") != edited.end() &&
        m["digest"]["fields"].value("sha256", "") == field_digest(json(now))) {
      changed = false;
      tamper_detail += "; the artefact still has the sha256 it was made with (the record was "
                       "edited, not the artefact)";
    }
    if (tampered) {
      report.findings.push_back({Kind::tampered, ms, tamper_detail});
      cause(akey, ms);
    }
    if (changed) {
      report.findings.push_back(
          {Kind::changed, artefact.string(),
           fmt::format(
               "sha256 is {}, its manifest records {} (edited or rewritten after it was made)",
               short_hash(now), short_hash(recorded))});
      cause(akey, artefact.string());
    }
    for (const auto& in : m["inputs"]) {
      ++report.inputs_checked;
      const fs::path given = in["path"].get<std::string>();
      const fs::path ip = given.is_absolute() ? given : root / given;
      const std::string ikey = key_of(ip);
      consumers[ikey].insert(akey);
      name_of.emplace(ikey, given.string());
      if (!fs::exists(ip)) {
        report.findings.push_back({Kind::missing, artefact.string(),
                                   fmt::format("its input {} is absent", given.string())});
        cause_at_consumer(ikey, given.string());
        continue;
      }
      const std::string was = in["sha256"].get<std::string>();
      const std::string is = hash(ip);
      std::string manifest_then, manifest_now;
      if (in.contains("manifest_sha256")) {
        const fs::path imp = ip.string() + std::string(kSuffix);
        manifest_then = in["manifest_sha256"].get<std::string>();
        manifest_now = fs::exists(imp) ? hash(imp) : std::string("absent");
      }
      const bool bytes_differ = is != was;
      const bool manifest_differs = manifest_then != manifest_now;
      if (!bytes_differ && !manifest_differs) continue;
      cause_at_consumer(ikey, given.string());
      const std::string manifest_was =
          manifest_now == "absent"
              ? fmt::format("sha256 {} then, absent now", short_hash(manifest_then))
              : fmt::format("sha256 {} then, {} now", short_hash(manifest_then),
                            short_hash(manifest_now));
      report.findings.push_back(
          {Kind::stale, artefact.string(),
           bytes_differ
               ? fmt::format("its input {} changed since it was made (sha256 {} then, {} now{})",
                             given.string(), short_hash(was), short_hash(is),
                             manifest_differs ? "; and so did its manifest, " + manifest_was : "")
               : fmt::format("its input {} has the bytes it was made from, but not the manifest "
                             "({}): remade, or its manifest edited",
                             given.string(), manifest_was)});
    }
  }
  for (const auto& f : files) {
    if (described.count(key_of(f))) continue;
    std::string target;
    long pid = 0;
    if (is_temporary(f.filename().string(), target, pid)) {
      report.findings.push_back(
          {Kind::temporary, f.string(),
           process_alive(pid)
               ? fmt::format("a temporary of {}, being written by process {}", target, pid)
               : fmt::format("a temporary of {} left by a job that was killed{}; the job that "
                             "remakes {} removes it (or delete it)",
                             target,
                             pid > 0 ? fmt::format(" (process {} is no longer running)", pid) : "",
                             target)});
      continue;
    }
    report.findings.push_back({Kind::untracked, f.string(),
                               f.filename().string().front() == '.'
                                   ? "no manifest (a hidden file no job writes)"
                                   : "no manifest describes it"});
  }

  // The blast radius of each cause: every artefact made from it, directly or through others.
  // Causes with the same radius (e.g. the run files a kept evidence folder leaves out) share
  // one finding.
  std::map<std::set<std::string>, std::vector<std::string>> radius;
  for (const auto& [key, name] : causes) {
    std::set<std::string> seen;
    std::vector<std::string> todo{key};
    while (!todo.empty()) {
      const std::string k = todo.back();
      todo.pop_back();
      auto it = consumers.find(k);
      if (it == consumers.end()) continue;
      for (const auto& c : it->second)
        if (c != key && seen.insert(c).second) todo.push_back(c);
    }
    if (seen.empty()) continue;
    std::set<std::string> names;
    for (const auto& k : seen) names.insert(name_of.count(k) ? name_of[k] : k);
    radius[names].push_back(name);
  }
  for (const auto& [names, from] : radius) {
    const std::vector<std::string> list(names.begin(), names.end());
    const std::string what =
        fmt::format("{} artefact{} below {} made from {}, directly or through others: {}",
                    list.size(), list.size() == 1 ? "" : "s", dir.string(),
                    from.size() == 1 ? "it" : "them", join(list));
    report.findings.push_back(
        {Kind::downstream, from.front(),
         from.size() == 1 ? what
                          : fmt::format("and {} more ({}): {}", from.size() - 1,
                                        join(std::vector<std::string>(from.begin() + 1, from.end()), 5), what)});
  }
  if (!unchained.empty())
    report.findings.push_back(
        {Kind::unchained, dir.string(),
         fmt::format("{} of {} manifests predate the hash chain (schema repose.manifest/1: no "
                     "digest of their own, none of their inputs' manifests): their artefacts and "
                     "inputs are checked against the hashes they record, but an edit to their "
                     "other records (params, seed, engine, ...) cannot be told; {}",
                     unchained.size(), report.manifests, join(unchained, 3))});
  return report;
}

}  // namespace repose::audit
