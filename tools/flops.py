#!/usr/bin/python3
"""Floating-point operations of the pair interaction, and the machine's peak.

Used by tools/bench (section 'Flops per pair'). Three parts:

1. HAND_COUNTS: the operations of one pair interaction of pair sph/riemann's
   eval<> (3D, newton on, continuity contact, no heat), counted by hand from the
   source (src/pair_sph_riemann_eval.cpp and the inline functions of src/core/) with
   the rule: an add, subtract, multiply, divide or square root is 1 flop; a
   negation, comparison, abs, min/max, copy or conversion is 0; constants the
   compiler folds (2.0 / 3.0) count 0. 'listed' rows are done for every pair of
   the neighbour list, 'inside' rows only for the pairs inside the kernel support.

2. The same count made by the machine: callgrind (valgrind) counts how often
   each instruction of the compiled eval<> instantiation ran (--dump-instr=yes,
   collection toggled on that function only), objdump names the instructions,
   and MACHINE_RULE gives each its flops (scalar add/sub/mul/div/sqrt 1; packed
   ones 1 per 64-bit lane; FMA 2 per lane; everything else 0). That counts what
   the compiler made of the source: common subexpressions, hoisted loop
   invariants, no FMA unless the target has it.

3. The peak: cores x clock x double-precision flops per cycle and core for the
   CPU model (lscpu / /proc/cpuinfo), from a small table of assumptions
   (peak_flops_per_cycle), given for the widest SIMD the CPU has and for the
   scalar code the plugin is compiled to.
"""

import re
import subprocess
from pathlib import Path

# (what, adds/subs, muls, divs, sqrts, where) with where 'listed' or 'inside'
_PREFIX = [
    ("dx, dy, dz = x_j - x_i", 3, 0, 0, 0, "listed"),
    ("rsq = dx^2 + dy^2 + dz^2", 2, 3, 0, 0, "listed"),
    ("h = smoothing (D_i + D_j) / 2", 1, 2, 0, 0, "listed"),
    ("(2 h)^2, the support test", 0, 2, 0, 0, "listed"),
    ("same-position test 1e-20 h^2", 0, 2, 0, 0, "inside"),
    ("r = sqrt(rsq)", 0, 0, 0, 1, "inside"),
    ("W'(r, h): r/h, cubic-spline branch, 1/(pi h^3), product", 1, 6, 2, 0, "inside"),
]

HAND_COUNTS = {
    "acoustic": _PREFIX + [
        ("1/r and e_R = dr/r", 0, 3, 1, 0, "inside"),
        ("U_i^R, U_j^R (two dot products)", 4, 6, 0, 0, "inside"),
        ("acoustic contact U*, P*, (10)-(11)", 7, 7, 1, 0, "inside"),
        ("gas_pair_terms: dW/h, 1/rho_i, 1/rho_j, U - U*, force (15), "
         "drho (14), dE (16) of i and j", 2, 18, 5, 0, "inside"),
        ("force vector F e_R", 0, 3, 0, 0, "inside"),
        ("sums of i (F, drho, dE)", 5, 0, 0, 0, "inside"),
        ("updates of j (f, fsph, drho, desph)", 8, 0, 0, 0, "inside"),
    ],
    "elastic": _PREFIX + [
        ("1/r and e_R = dr/r", 0, 3, 1, 0, "inside"),
        ("stress vectors -P e + S e of i and j (22)", 18, 24, 0, 0, "inside"),
        ("contact normal parts (23)-(24): 4 dot products, U*^R, sigma*^RR", 15, 18, 2, 0,
         "inside"),
        ("contact tangential parts (25)-(28), as vectors", 31, 34, 2, 0, "inside"),
        ("U*, sigma* = tangential + normal parts", 6, 6, 0, 0, "inside"),
        ("k = 2 m_i m_j W' / (rho_i rho_j h)", 0, 5, 1, 0, "inside"),
        ("U_i - U*, U_j - U*", 6, 0, 0, 0, "inside"),
        ("force -k sigma*, sum of i", 3, 3, 0, 0, "inside"),
        ("energy rate of i", 3, 4, 1, 0, "inside"),
        ("U*.e_R", 2, 3, 0, 0, "inside"),
        ("continuity (14) of i", 4, 8, 1, 0, "inside"),
        ("coefficients m W' / (rho h) of i and j", 0, 4, 2, 0, "inside"),
        ("stress rate (A.4) and rotation rate (A.6) of i, added", 20, 38, 2, 0, "inside"),
        ("updates of j: f, fsph, energy, continuity, (A.4), (A.6)", 33, 53, 4, 0, "inside"),
    ],
}


def hand_totals(kind):
    """(flops of a listed pair outside the support, flops of a pair inside it)."""
    rows = HAND_COUNTS[kind]
    listed = sum(a + m + d + s for _, a, m, d, s, where in rows if where == "listed")
    inside = sum(a + m + d + s for _, a, m, d, s, _w in rows)
    return listed, inside


def hand_by_kind(kind):
    """(adds, muls, divs, sqrts) of a pair inside the support."""
    rows = HAND_COUNTS[kind]
    return tuple(sum(r[k] for r in rows) for k in (1, 2, 3, 4))


# ----------------------------------------------------------------------------
# the machine's count

_ARITH = re.compile(r"^v?(add|sub|mul|div|sqrt)(s|p)(d|s)$")
_HADD = re.compile(r"^v?h(add|sub)p(d|s)$")
_FMA = re.compile(r"^vf(n?m)(add|sub)(132|213|231)?(s|p)(d|s)$")
CLASSES = ("add", "mul", "div", "sqrt", "fma")


def _lanes(packed, precision, operands):
    if not packed:
        return 1
    width = 512 if "zmm" in operands else 256 if "ymm" in operands else 128
    return width // (64 if precision == "d" else 32)


def instruction_flops(mnemonic, operands=""):
    """(class, flops) of one x86 instruction by MACHINE_RULE; (None, 0) if no flop."""
    m = _ARITH.match(mnemonic)
    if m:
        op, kind, prec = m.groups()
        cls = {"add": "add", "sub": "add", "mul": "mul", "div": "div", "sqrt": "sqrt"}[op]
        return cls, _lanes(kind == "p", prec, operands)
    m = _HADD.match(mnemonic)
    if m:
        return "add", _lanes(True, m.group(2), operands) // 2
    m = _FMA.match(mnemonic)
    if m:
        return "fma", 2 * _lanes(m.group(4) == "p", m.group(5), operands)
    return None, 0


MACHINE_RULE = ("scalar addsd/subsd/mulsd/divsd/sqrtsd (and their AVX forms) 1 flop; packed "
                "forms 1 per 64-bit lane; fused multiply-adds 2 per lane; moves, shuffles, "
                "and/xor (abs, negation), min/max, compares and conversions 0")


def function_symbol(library, pattern):
    """(address, size, demangled name) of the one defined function matching pattern."""
    out = subprocess.run(["nm", "-C", "-S", "--defined-only", str(library)],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                         check=True).stdout
    found = []
    for line in out.splitlines():
        parts = line.split(None, 3)
        if (len(parts) == 4 and parts[2] in "TtWw" and "[clone" not in parts[3]
                and re.search(pattern, parts[3])):
            found.append((int(parts[0], 16), int(parts[1], 16), parts[3]))
    if len(found) != 1:
        raise ValueError("%d functions match %r in %s" % (len(found), pattern, library))
    return found[0]


def count_symbols(library, pattern):
    """How many defined functions of the library match pattern (instantiations; the
    compiler's split-off parts, '[clone .cold]', are not counted)."""
    out = subprocess.run(["nm", "-C", "--defined-only", str(library)], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True, check=True).stdout
    return len({line.split(None, 2)[-1] for line in out.splitlines()
                if re.search(pattern, line) and "[clone" not in line})


def disassemble(library, start, size):
    """address -> (mnemonic, operands) of the instructions in [start, start + size)."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-w",
                          "--start-address=%#x" % start, "--stop-address=%#x" % (start + size),
                          str(library)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         text=True, check=True).stdout
    return parse_objdump(out)


def parse_objdump(text):
    instructions = {}
    for line in text.splitlines():
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if not m:
            continue
        mnemonic = m.group(2)
        operands = m.group(3)
        if mnemonic in ("rep", "repz", "repnz", "lock", "notrack", "bnd", "ds", "cs") and operands:
            mnemonic, _, operands = operands.partition(" ")
        instructions[int(m.group(1), 16)] = (mnemonic, operands)
    return instructions


def callgrind_records(text):
    """The records of a callgrind output file made with --dump-instr=yes, in order:
    ('fn', name) where the costs of a function start, ('cfn', name) for the callee of the next
    calls= line, ('calls', count), and ('cost', fields, inclusive) for each cost line, with
    inclusive True for the line after a calls= line (the inclusive cost of that call, not the
    function's own). Compressed names ('fn=(12)') are expanded."""
    names = {}
    after_calls = False
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        head = line.split("=", 1)[0]
        if head in ("fn", "cfn", "cfni"):
            m = re.match(r"^c?fni?=\((\d+)\)(?: (.*))?$", line)
            if m:
                if m.group(2):
                    names[m.group(1)] = m.group(2)
                yield ("fn" if head == "fn" else "cfn", names.get(m.group(1), ""))
            continue
        if head == "calls":
            after_calls = True
            yield ("calls", int(line.split("=", 1)[1].split()[0]))
            continue
        if "=" in head or not (line[0] in "+-*0123456789"):
            continue
        yield ("cost", line.split(), after_calls)
        after_calls = False


def parse_callgrind(text, function):
    """Self cost (Ir: executions) per instruction address of the function whose name
    contains `function`, and how often it was called, from a callgrind output file made
    with --dump-instr=yes (callgrind_records)."""
    current = None
    callee = None
    address = 0
    counts = {}
    calls = 0
    for record in callgrind_records(text):
        kind = record[0]
        if kind == "fn":
            current = record[1]
        elif kind == "cfn":
            callee = record[1]
        elif kind == "calls":
            if callee is not None and function in callee:
                calls += record[1]
        else:
            fields, inclusive = record[1], record[2]
            pos = fields[0]
            if pos.startswith("0x"):
                address = int(pos, 16)
            elif pos.startswith("+"):
                address += int(pos[1:], 16) if pos[1:].startswith("0x") else int(pos[1:])
            elif pos.startswith("-"):
                address -= int(pos[1:], 16) if pos[1:].startswith("0x") else int(pos[1:])
            elif pos != "*":
                address = int(pos, 0)
            if not inclusive and current is not None and function in current and len(fields) >= 3:
                counts[address] = counts.get(address, 0) + int(fields[2])
    return counts, calls


def template_instance(name, prefix):
    """The part of a demangled NAME from PREFIX (which ends with the template's '<') to the
    '>' that closes its argument list, or None: 'PairSPHRiemann::eval<3, 1, 0, 0, 0>' of
    'void LAMMPS_NS::PairSPHRiemann::eval<3, 1, 0, 0, 0>() [clone .cold]'."""
    start = name.find(prefix)
    if start < 0:
        return None
    depth = 0
    for k in range(start + len(prefix) - 1, len(name)):
        depth += {"<": 1, ">": -1}.get(name[k], 0)
        if depth == 0:
            return name[start:k + 1]
    return None


def hottest_instance(text, prefix):
    """The instantiation of a function template (PREFIX: its qualified name and '<', e.g.
    'PairSPHRiemann::eval<') that executed the most instructions of its own in a callgrind
    output file, as template_instance() names it; None if none ran. Its clones (the
    compiler's split-off '.cold' parts) count with it."""
    cost = {}
    current = None
    for record in callgrind_records(text):
        if record[0] == "fn":
            current = template_instance(record[1], prefix)
        elif record[0] == "cost":
            fields, inclusive = record[1], record[2]
            if not inclusive and current is not None and len(fields) >= 3:
                cost[current] = cost.get(current, 0) + int(fields[2])
    return max(cost, key=cost.get) if cost else None


def machine_count(counts, instructions):
    """Executed flops by class, executed instructions, executed square roots."""
    flops = {c: 0 for c in CLASSES}
    executed = 0
    sqrts = 0
    unknown = 0
    for address, n in counts.items():
        executed += n
        if address not in instructions:
            unknown += n
            continue
        mnemonic, operands = instructions[address]
        cls, f = instruction_flops(mnemonic, operands)
        if cls is not None:
            flops[cls] += n * f
        if cls == "sqrt":
            sqrts += n
    return flops, executed, sqrts, unknown


def static_mix(instructions):
    """The SIMD forms present in a function: 'scalar SSE2', 'packed SSE2', 'AVX', 'FMA'..."""
    kinds = set()
    for mnemonic, operands in instructions.values():
        cls, f = instruction_flops(mnemonic, operands)
        if cls is None:
            continue
        if mnemonic.startswith("v"):
            kinds.add("AVX-512" if "zmm" in operands else "AVX")
        if cls == "fma":
            kinds.add("FMA")
        elif f > 1:
            kinds.add("packed")
        else:
            kinds.add("scalar")
    return kinds


# ----------------------------------------------------------------------------
# the machine's peak

def cpu_facts():
    """Model name, vendor, family, flags, cores and clock (GHz) from lscpu and
    /proc/cpuinfo; the clock is lscpu's 'CPU max MHz' or, where the machine (a virtual
    one) gives none, /proc/cpuinfo's 'cpu MHz'."""
    facts = {"model": "unknown", "vendor": "", "family": None, "flags": set(), "cores": None,
             "ghz": None, "clock_source": "none"}
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             text=True, env={"LC_ALL": "C", "PATH": "/usr/bin:/bin"}).stdout
    except OSError:
        out = ""
    lscpu = {}
    for line in out.splitlines():
        key, _, value = line.partition(":")
        lscpu[key.strip()] = value.strip()
    info = {}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            info.setdefault(key.strip(), value.strip())
    except OSError:
        pass
    facts["model"] = lscpu.get("Model name") or info.get("model name", "unknown")
    facts["vendor"] = lscpu.get("Vendor ID") or info.get("vendor_id", "")
    family = lscpu.get("CPU family") or info.get("cpu family")
    facts["family"] = int(family) if family and family.isdigit() else None
    facts["flags"] = set((lscpu.get("Flags") or info.get("flags", "")).split())
    try:
        facts["cores"] = (int(lscpu["Core(s) per socket"]) * int(lscpu.get("Socket(s)", "1")))
    except (KeyError, ValueError):
        facts["cores"] = None
    for key, source in (("CPU max MHz", "lscpu 'CPU max MHz'"),
                        ("CPU MHz", "lscpu 'CPU MHz'")):
        if lscpu.get(key):
            facts["ghz"] = float(lscpu[key]) / 1000.0
            facts["clock_source"] = source
            break
    if facts["ghz"] is None and info.get("cpu MHz"):
        facts["ghz"] = float(info["cpu MHz"]) / 1000.0
        facts["clock_source"] = "/proc/cpuinfo 'cpu MHz' (lscpu gives no clock)"
    return facts


def peak_flops_per_cycle(facts):
    """(vector DP flops/cycle/core, scalar non-FMA DP flops/cycle/core, assumption text)."""
    flags = facts["flags"]
    amd = facts["vendor"] == "AuthenticAMD"
    family = facts["family"]
    if amd and family is not None and family >= 26 and "avx512f" in flags:
        vector, why = 32, ("AMD family %d (Zen 5): two 512-bit FMA pipes, 2 x 8 lanes x 2"
                           % family)
    elif amd and family == 25 and "avx512f" in flags:
        vector, why = 16, ("AMD family 25 with AVX-512 (Zen 4): 512-bit operations on two "
                           "256-bit FMA pipes, 2 x 4 lanes x 2")
    elif "avx512f" in flags and "fma" in flags:
        vector, why = 32, "AVX-512 with two FMA units: 2 x 8 lanes x 2"
    elif "avx2" in flags and "fma" in flags:
        vector, why = 16, "AVX2 with two FMA units: 2 x 4 lanes x 2"
    elif "avx" in flags:
        vector, why = 8, "AVX without FMA: one 4-lane add and one 4-lane multiply"
    else:
        vector, why = 4, "SSE2: one 2-lane add and one 2-lane multiply"
    if amd and family is not None and family >= 23:
        scalar, why_s = 4, ("AMD Zen: scalar adds and multiplies issue to four FP pipes "
                            "(two FMA/multiply, two add)")
    else:
        scalar, why_s = 2, "two FP ports that take scalar adds or multiplies"
    return vector, scalar, why + "; scalar code: " + why_s
