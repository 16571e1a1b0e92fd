"""tools/bench section 7 finds the pair loop under callgrind by its template's name, not by
its template arguments (tools/flops.py template_instance, hottest_instance), so that it keeps
working when the pair loop's template parameters change."""

import flops

CALLGRIND = """# callgrind format
version: 1
positions: instr line
events: Ir

ob=(1) /x/riemannsphplugin.so
fl=(1) ???
fn=(10) void LAMMPS_NS::PairSPHRiemann::eval_dispatch<3>()
cfn=(12) void LAMMPS_NS::PairSPHRiemann::eval<Kernel<3>, (Solver)1, true>()
calls=3 0x100 0
0x500 0 999
cfn=(13) void LAMMPS_NS::PairSPHRiemann::eval<Kernel<3>, (Solver)0, true>()
calls=1 0x300 0
0x504 0 5

fn=(12)
0x100 0 3
+4 0 30
cfn=(14) LAMMPS_NS::AtomVecSPHRiemann::instance(LAMMPS_NS::LAMMPS*)
calls=3 0x900 0
* 0 77000
+5 0 20

fn=(13)
0x300 0 40

fn=(15) void LAMMPS_NS::PairSPHRiemann::eval<Kernel<3>, (Solver)1, true>() [clone .cold]
0x700 0 2
"""

PREFIX = "PairSPHRiemann::eval<"


def test_template_instance_closes_nested_arguments():
    name = "void LAMMPS_NS::PairSPHRiemann::eval<Kernel<3>, (Solver)1, true>() [clone .cold]"
    assert flops.template_instance(name, PREFIX) == "PairSPHRiemann::eval<Kernel<3>, (Solver)1, true>"
    assert flops.template_instance("void LAMMPS_NS::PairSPHRiemann::eval_dispatch<3>()",
                                   PREFIX) is None


def test_hottest_instance_is_the_one_with_the_most_own_instructions():
    # eval<..., 1, ...>: 3 + 30 + 20 own, 2 in its clone (the 77000 after calls= are the
    # callee's); eval<..., 0, ...>: 40
    hottest = flops.hottest_instance(CALLGRIND, PREFIX)
    assert hottest == "PairSPHRiemann::eval<Kernel<3>, (Solver)1, true>"
    counts, calls = flops.parse_callgrind(CALLGRIND, hottest)
    assert calls == 3 and sum(counts.values()) == 55
    assert flops.hottest_instance("events: Ir\n", PREFIX) is None
