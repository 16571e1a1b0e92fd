"""The sections of tools/validate (doc/validation.md), one module each: `section(...)` runs the
section's cases, analyses and plots them and returns its lines of the document. The order of
the document and its header are tools/validate.py's (see its docstring for the list)."""
