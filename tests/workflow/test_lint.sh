#!/usr/bin/env bash
# `snakemake --lint` on a fresh copy of the checkout (the committed files, no build, so no engine
# binary): it must parse, since nothing runs the engine while the workflow is parsed, and its only
# findings must be the explained one, "Specify a conda environment or container for each rule",
# once for every rule that runs something (the environment is Debian's packages: docs/workflow.md, "Layout of the
# workflow and snakemake --lint"). Any other finding, or a rule without a lint section, fails.
source "$(dirname "$0")/lib.sh"
L=$(mktemp -d)
trap 'rm -rf "$L"' EXIT
git -C "$REPO" archive HEAD | tar -x -C "$L"
(cd "$L" && "$SNAKEMAKE" --lint -s workflow/Snakefile) > "$L/lint.log" 2>&1
found=$(/usr/bin/python3 - "$L" 2>&1 <<'PY'
import glob, re, sys
root = sys.argv[1]
out = open(f"{root}/lint.log").read()
# The rules that run something (script, shell, run): the ones the conda finding is about;
# a target rule of inputs alone (all, synthetic_data) has none.
rules = []
for path in [f"{root}/workflow/Snakefile"] + sorted(glob.glob(f"{root}/workflow/rules/*.smk")):
    for m in re.finditer(r"^(?:rule|checkpoint) (\w+):\n((?:[ \t]+.*\n|\n)*)", open(path).read(),
                         flags=re.M):
        if re.search(r"^\s+(script|shell|run|notebook|wrapper):", m.group(2), flags=re.M):
            rules.append(m.group(1))
rules.sort()
sections = re.split(r"^Lints for ", out, flags=re.M)[1:]
linted, other = [], []
for sec in sections:
    header, *body = sec.splitlines()
    m = re.match(r"rule (\w+) \(line \d+, .*\):$", header)
    findings = [line.strip() for line in body if line.startswith("    * ")]
    if not m:
        other.append(header)
        continue
    linted.append(m.group(1))
    other += [f"{m.group(1)}: {f}" for f in findings
              if f != "* Specify a conda environment or container for each rule.:"]
    if not findings:
        other.append(f"{m.group(1)}: a section with no finding")
missing = sorted(set(rules) - set(linted))
if not sections:
    print("no lint sections: " + " | ".join(out.strip().splitlines()[-3:]))
elif other or missing or sorted(linted) != rules:
    print(f"other findings {other}; rules without the conda finding {missing}; "
          f"linted {len(linted)} of {len(rules)}")
else:
    print(f"ok {len(linted)}")
PY
)
if [ -e "$L/build/repose" ]; then
  fail "lint" "the copy has an engine binary, so it does not test a fresh clone"
elif [ "${found%% *}" = ok ]; then
  pass "snakemake --lint on a fresh clone: only the conda/container finding, once for each of ${found#ok } rules"
else
  fail "snakemake --lint on a fresh clone: only the conda/container finding" "$found"
fi
finish
