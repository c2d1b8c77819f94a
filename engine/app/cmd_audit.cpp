// repose audit DIR [--root DIR]: re-hash a results tree against its manifests.
#include <fmt/core.h>

#include <map>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/audit/audit.hpp"

namespace {

constexpr const char* kAbout =
    "Re-hashes every artefact below DIR (e.g. results/longdan5) and checks each manifest\n"
    "(X.manifest.json beside artefact X) against the artefact and against every input it records.\n"
    "Relative input paths are resolved against ROOT (default: the current directory, where the\n"
    "workflow ran). One line per problem:\n"
    "  MISSING    an artefact a manifest names, or an input of one, does not exist\n"
    "  CHANGED    an artefact's bytes differ from its manifest\n"
    "  STALE      an input changed since the artefact was made from it\n"
    "  UNTRACKED  a file no manifest describes\n"
    "  INVALID    a manifest that cannot be read or lacks a field (named); the rest goes on\n"
    "  TAMPERED   a manifest whose content differs from its own digest, naming the field\n"
    "  DOWNSTREAM every artefact made, directly or not, from one of the above (the blast radius)\n"
    "  TEMPORARY  a writer's temporary file: of a running job, or left by a killed one (the job\n"
    "             that remakes its artefact removes it); reported, not a failure\n"
    "  UNCHAINED  manifests older than the hash chain (schema repose.manifest/1), whose own\n"
    "             records cannot be checked; a note, not a failure\n"
    "A manifest's record of an input's manifest (the hash chain) makes an input rewritten\n"
    "together with its manifest STALE at what was made from it.\n"
    "logs/, benchmarks/ and .snakemake/ are not artefacts and are skipped, as are the experiment\n"
    "registry (experiments.sqlite) and its snapshots of earlier experiments (experiments/):\n"
    "audit a snapshot on its own with repose audit DIR/experiments/ID.\n"
    "Exit 0 when everything matches (temporaries and the note aside), 1 when anything does not,\n"
    "2 on bad arguments.\n";

int audit(const std::vector<std::string>& args) {
  repose::app::CommandLine opt("repose audit", kAbout);
  opt.positional("DIR", "the results tree to check (e.g. results/longdan5)");
  opt.option("root", "ROOT", "folder relative input paths are resolved against (default .)");
  if (const auto rc = opt.parse(args)) return *rc;
  const std::string dir = opt.required("DIR");
  const auto report = repose::audit::audit_tree(dir, opt.get_or("root", "."));
  std::map<std::string, int> counts;
  for (const auto& f : report.findings) {
    fmt::print("{:<10} {}: {}\n", repose::audit::kind_name(f.kind), f.path, f.detail);
    ++counts[repose::audit::kind_name(f.kind)];
  }
  std::string summary;
  for (const auto& [k, n] : counts)
    summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", n, k);
  const bool only_temporaries = report.clean() && !report.findings.empty();
  fmt::print("audit {}: {} manifests, {} inputs checked: {}\n", dir, report.manifests,
             report.inputs_checked,
             !report.clean()    ? summary
             : only_temporaries ? "all artefacts match (" + summary + ")"
                                : std::string("all artefacts match"));
  return report.clean() ? 0 : 1;
}

const repose::app::CommandRegistration reg{"audit", "check a results tree against its manifests",
                                           &audit};

}  // namespace
