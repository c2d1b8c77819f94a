"""The history page of a variety's results folder: ``<results>/<variety>/experiments/history.html``.

It lists every experiment of the registry (experiments.py) with what changed against the one
before, its chosen point, verification errors and the loop's verdict, and gives the full diff of
the last experiment against the one before it. The Snakefile rewrites it at the end of every
invocation (onsuccess and onerror), after the registry is updated, and the report links to it.

The page is made from the registry, not by a rule: every invocation adds an experiment, so a rule
that read the registry would run, and remake the report, on every invocation. Like the registry
and the snapshots it lives under ``experiments/``, which ``repose audit`` does not check.
"""
import os

import jinja2

from . import experiments

PAGE = "history.html"

TEMPLATE = jinja2.Template("""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>repose: experiments of {{ variety }}</title>
<style>
body { font-family: sans-serif; margin: 2em; max-width: 80em; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }
th { background: #eee; }
td.error { color: #a00; }
pre { background: #f6f6f6; padding: 1em; overflow-x: auto; }
</style></head><body>
<h1>Experiments of {{ variety }}</h1>
<p>Every invocation of the workflow on <code>{{ results }}</code>, oldest first, from the
registry <code>{{ registry }}</code>. Each successful one has a snapshot of its tables, figures
and report; <code>scripts/experiments.py show ID</code> and <code>diff A B</code> give the whole
record.</p>
{% if rows %}
<table>
<tr><th>experiment</th><th>start (UTC)</th><th>status</th><th>changed against the previous</th>
<th>chosen (μs, μr)</th><th>verification error ± u (°)</th><th>loop</th><th>snapshot</th></tr>
{% for r in rows %}
<tr><td><code>{{ r.id }}</code></td><td>{{ r.start }}</td>
<td{% if r.status != "success" %} class="error"{% endif %}>{{ r.status }}</td>
<td>{{ r.changed }}</td><td>{{ r.chosen }}</td><td>{{ r.verification }}</td><td>{{ r.loop }}</td>
<td>{% if r.snapshot %}<a href="{{ r.snapshot }}/report/index.html">{{ r.snapshot }}/</a>{% else %}-{% endif %}</td></tr>
{% endfor %}
</table>
{% else %}
<p>No experiment is recorded yet.</p>
{% endif %}
<h2>The last experiment against the one before</h2>
{% if diff %}<pre>{{ diff }}</pre>{% else %}<p>Only one experiment is recorded: nothing to compare.</p>{% endif %}
</body></html>
""", autoescape=True)


def rows(exps):
    out, prev = [], None
    for e in exps:
        o = e["outcomes"]
        snap = os.path.basename(e["snapshot"]) if e.get("snapshot") else None
        out.append({"id": e["id"], "start": e["start_utc"][:19].replace("T", " "),
                    "status": e["status"],
                    "changed": "; ".join(experiments.changes(prev, e, short=True)) or "nothing",
                    "chosen": experiments.chosen_text(o),
                    "verification": experiments.verification_text(o),
                    "loop": experiments.loop_text(o), "snapshot": snap})
        prev = e
    return out


def render(exps, variety, results, registry):
    diff = "\n".join(experiments.diff_lines(exps[-2], exps[-1])) if len(exps) >= 2 else ""
    return TEMPLATE.render(rows=rows(exps), diff=diff, variety=variety, results=results,
                           registry=registry)


def write(results, variety):
    """Rewrite experiments/history.html from the registry (a temporary name, then a rename);
    returns its path."""
    path = experiments.db_path(results)
    con = experiments.connect(path)
    try:
        exps = experiments.all_experiments(con, path)
    finally:
        con.close()
    folder = os.path.join(results, experiments.SNAPSHOT_DIR)
    os.makedirs(folder, exist_ok=True)
    out = os.path.join(folder, PAGE)
    tmp = os.path.join(folder, f".{PAGE}.{os.getpid()}.tmp")
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(render(exps, variety, results, path))
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    return out

