// `repose audit`: re-hash every artefact of a results tree and check its manifest
// (docs/workflow.md, "Manifests and the audit"). Each artefact X has X.manifest.json beside it
// with its SHA-256 and the SHA-256 of every input it was made from; a manifest of schema
// repose.manifest/2 also records its own digest and the SHA-256 of each input's manifest, a
// hash chain (docs/workflow.md, "The hash chain").
#pragma once
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace repose::audit {

// SHA-256 of a file's bytes as 64 lowercase hex digits (OpenSSL EVP). Throws InputError naming the
// file when it cannot be read.
std::string sha256_file(const std::filesystem::path& path);
// SHA-256 of bytes as 64 lowercase hex digits.
std::string sha256_bytes(std::string_view bytes);

// The canonical serialisation the chain's digests are taken over, byte for byte what
// workflow/scripts/repose_workflow/provenance.py's canonical_json writes for the same value: keys
// sorted by code point, no whitespace, UTF-8 unescaped but for '"', '\\' and control characters, floats
// as Python's repr (shortest round trip; exponent form below 1e-4 and from 1e16).
std::string canonical_json(const nlohmann::json& value);

// A manifest's digest as provenance.manifest_digest makes it: {"sha256": SHA-256 of the
// canonical serialisation of every key but "digest", "fields": {key: first 16 hex digits of the
// SHA-256 of that key's canonical value}}.
nlohmann::json manifest_digest(const nlohmann::json& manifest);

enum class Kind {
  missing,    // an artefact named by a manifest, or an input of one, does not exist
  changed,    // an artefact's bytes differ from its manifest's hash
  stale,      // an input's bytes differ from the hash recorded when the artefact was made
  untracked,  // a file in the tree that no manifest describes (e.g. left by a killed job)
  invalid,    // a manifest that cannot be read, or lacks a field the audit needs
  tampered,   // a manifest whose content differs from its own digest (edited after writing)
  // Every artefact made, directly or through others, from one that changed, was tampered with,
  // is missing or invalid: the blast radius, one finding per cause (causes with the same
  // radius share one).
  downstream,
  // Manifests of schema repose.manifest/1, written before the hash chain: their own records
  // cannot be checked. One note for the tree; not a failure.
  unchained,
  // A writer's temporary file (".X.tmp.PID", ".X.PID.XXXXXXXX.tmp", ".STEM.PID.tmp.EXT"): of a
  // live process, or left by a killed job, which the job that remakes X removes. Reported, but
  // not a failure: the artefacts are still what their manifests say.
  temporary,
};
const char* kind_name(Kind k);

struct Finding {
  Kind kind;
  std::string path;    // the artefact (or file) concerned
  std::string detail;  // what is wrong, naming the input when there is one
};

struct Report {
  std::size_t manifests = 0;
  std::size_t inputs_checked = 0;
  std::vector<Finding> findings;
  // No finding other than temporaries and the note on manifests older than the chain.
  bool clean() const {
    for (const auto& f : findings)
      if (f.kind != Kind::temporary && f.kind != Kind::unchained) return false;
    return true;
  }
};

// Audits every *.manifest.json below `dir`. Input paths recorded relative are resolved against
// `root` (the directory the workflow ran in). Folders named logs, benchmarks and .snakemake hold
// no artefacts and are not searched for untracked files.
Report audit_tree(const std::filesystem::path& dir, const std::filesystem::path& root);

}  // namespace repose::audit
