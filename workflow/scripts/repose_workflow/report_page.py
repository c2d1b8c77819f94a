"""The report page from its jinja2 template (report/template.html), autoescape on: every value
given as text is escaped; HTML made by the report's section modules comes as markupsafe.Markup.
A name the template uses and the caller did not give is an error, not an empty string."""
import os

import jinja2

from .html_tables import worst


def environment(folder):
    return jinja2.Environment(loader=jinja2.FileSystemLoader(folder), autoescape=True,
                              undefined=jinja2.StrictUndefined, keep_trailing_newline=True)


def render_page(template_path, **context):
    folder, name = os.path.split(os.path.abspath(template_path))
    return environment(folder).get_template(name).render(**context)


def table(head, rows, left=1):
    """A table for the template's table macro: ``head`` and ``rows`` of cells, text or Markup;
    the first ``left`` columns are left-aligned labels."""
    return {"head": list(head), "rows": [list(r) for r in rows], "left": left}


def verdict_line(section, anchor, findings):
    """One line of the page's verdict list from a section's findings, (severity, what) with the
    headline first: the line's colour is the worst of them (html_tables.worst), the rest are
    named after the headline as its cautions."""
    if not findings:
        raise ValueError(f"section {section!r} has no finding to state")
    return {"section": section, "anchor": anchor, "severity": worst(lv for lv, _ in findings),
            "headline": findings[0][1], "cautions": [what for _, what in findings[1:]]}
