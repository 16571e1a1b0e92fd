"""A standing sound wave in a liquid (examples/liquid-wave: water-c20 on a periodic strip one
wavelength long, u = U sin(2 pi x / L) at the start, U / C0 = 1e-5) against linear acoustics,
u = U sin(2 pi x / L) cos(2 pi C0 t / L), at t = 2 L / C0:
- the default (method muscl: the paper's pair terms on limited reconstructed states) is a
  second-order scheme in smooth flow, so its L1 falls at an order of at least 1.5 from 32 to
  64 particles per wavelength (1.5: second order less room for the pre-asymptotic range;
  measured 3.0, validation section 17);
- the paper's first-order contact damps the wave: its L1 is at least 10x the default's at
  n = 64 (measured 0.235 against 0.0019, 120x) and still falls with n (order > 0).
"""

import json
import math

from conftest import run_example


def wave_l1(tmp_path, n, method):
    out = tmp_path / f"{method}_{n}"
    done = run_example("liquid-wave/in.wave", out, "n", str(n), "method", method)
    assert done.returncode == 0, done.stdout[-3000:]
    return json.loads((out / f"wave_n{n}_{method}.json").read_text())["l1"]


def test_default_sound_wave_converges_at_second_order(tmp_path):
    coarse, fine = wave_l1(tmp_path, 32, "default"), wave_l1(tmp_path, 64, "default")
    assert math.log2(coarse / fine) >= 1.5, (coarse, fine)


def test_paper_scheme_damps_the_sound_wave(tmp_path):
    default = wave_l1(tmp_path, 64, "default")
    coarse, fine = wave_l1(tmp_path, 32, "paper"), wave_l1(tmp_path, 64, "paper")
    assert fine >= 10.0 * default, (fine, default)
    assert fine < coarse, (coarse, fine)
