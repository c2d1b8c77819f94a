"""Numbers and tables as HTML for the report's sections."""
import html


def fmt(v, digits=2):
    if v is None or v == "":
        return "–"
    try:
        x = float(v)
    except (TypeError, ValueError):
        return html.escape(str(v))
    if x != x:
        return "–"
    return f"{x:.{digits}f}" if abs(x) < 1e5 else f"{x:.3g}"


def table(head, rows, left=1):
    """HTML table; the first ``left`` columns are left-aligned labels."""
    out = ["<table><tr>" + "".join(f"<th{' class=l' if k < left else ''}>{html.escape(h)}</th>"
                                   for k, h in enumerate(head)) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td{' class=l' if k < left else ''}>{c}</td>"
                                    for k, c in enumerate(r)) + "</tr>")
    return "\n".join(out) + "</table>"
