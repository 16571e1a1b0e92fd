"""Markdown helpers of the generated documents (doc/validation.md, doc/performance.md)."""


def md_table(header, rows):
    """A markdown table: a header row, the separator, one row per list of cells."""
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)
