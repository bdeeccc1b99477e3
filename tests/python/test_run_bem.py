"""The main job on the 3-D panel solver (the built-in case's provider): a coarse variant of the built-in
semi-submersible (60 m panels, 7 periods) so that the test takes seconds. The run covers the 24 headings and
the six dofs in results.nc, results.json has the natural periods in water from the computed added mass, which
satisfy their defining equation, and the import provider given the same coefficients as a capytaine NetCDF
file reproduces the 3-D provider's RAOs."""
import json
import math
import os
import re
import subprocess

import numpy as np
import pytest

import nami.structure as st

netCDF4 = pytest.importorskip("netCDF4")


def coarse_text():
    text = st.builtin_case_text()
    for old, new in (("panel_size_m = 26.0", "panel_size_m = 60.0"), ('periods_s = "6.0:36.0:1.25"', 'periods_s = "6:36:5"')):
        assert old in text, old
        text = text.replace(old, new)
    return text


@pytest.fixture(scope="module")
def coarse_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bem") / "out"
    report = st.run(st.parse_case(coarse_text(), "coarse.toml"), out, plots=False)
    return out, report


def test_run_covers_every_heading_and_six_dofs(coarse_run):
    out, report = coarse_run
    assert report["stages"] == ["hydrostatics", "hydrodynamics", "statistics"]
    hydro = report["results"]["hydrodynamics"]
    assert hydro["provider"] == "bem" and "3-D panel method" in hydro["method"] and "finite depth 216 m" in hydro["method"]
    assert [h["heading_deg"] for h in hydro["headings"]] == pytest.approx(list(range(0, 360, 15)))
    assert hydro["dofs"] == ["surge", "sway", "heave", "roll", "pitch", "yaw"]
    with netCDF4.Dataset(out / "results.nc") as nc:
        assert nc.dimensions["heading"].size == 24 and nc.dimensions["dof"].size == 6
        assert nc.variables["rao_amplitude"].dimensions == ("heading", "omega", "dof")
        amplitude = nc.variables["rao_amplitude"][:]
        assert np.all(np.isfinite(amplitude))
        # Port-starboard symmetry of the body: heading chi and 360 - chi give the same heave, to the mesh's own
        # asymmetry (the lid's grid cells are not mirrored exactly about y = 0: 5e-6 relative seen at 60 m panels).
        np.testing.assert_allclose(amplitude[1, :, 2], amplitude[23, :, 2], rtol=1e-4)
        # Head seas move no sway, roll or yaw (the body is symmetric about y = 0).
        # (to the same mesh asymmetry: 1e-5 of surge seen)
        assert np.max(amplitude[0, :, [1, 3, 5]]) < 1e-4 * np.max(amplitude[0, :, 0])
    # Short-crested statistics over all the headings, every dof.
    stats = report["results"]["statistics"]
    assert len(stats["responses"]) == 5 * 24 * 6
    # The strip beside the 3-D results, at 0, 90 and 180 deg.
    assert (out / "hydrodynamics_strip.csv").exists()
    assert "hydrodynamics_strip.csv" in (out / "summary.md").read_text()


def test_natural_periods_solve_their_equation(coarse_run):
    out, _ = coarse_run
    results = json.loads((out / "results.json").read_text())["stages"]["hydrodynamics"]
    summary = (out / "summary.md").read_text()
    hs = json.loads((out / "results.json").read_text())["stages"]["hydrostatics"]["values"]
    for mode in ("heave", "roll", "pitch"):
        assert math.isfinite(results[f"natural_period_{mode}"]), mode
    # Each period solves T = 2 pi sqrt((M + A(T)) / C) with the A(T) it reports.
    p = results["natural_periods"]
    for mode in ("heave", "roll", "pitch"):
        t = results[f"natural_period_{mode}"]
        assert t == pytest.approx(2 * math.pi * math.sqrt((p[f"mass_{mode}"] + p[f"added_mass_{mode}"]) / p[f"stiffness_{mode}"]),
                                  rel=1e-9), mode
    # M33 is the structure's mass; C33 = rho g A_wp of the mesh's waterplane: the eight 55 m columns as polygons
    # inscribed in the circles, of at least 8 sides at 60 m panels (area ratio (n / 2 pi) sin(2 pi / n) >= 0.9003).
    assert p["mass_heave"] == pytest.approx(hs["mass"], rel=1e-12)
    exact = 1000.0 * 9.8 * 8 * math.pi * 27.5 ** 2
    assert 0.9003 * exact <= p["stiffness_heave"] <= exact * (1 + 1e-12)
    # Next to Table 2's measured values with the difference.
    assert results["measured_natural_period_heave"] == 28.3 and results["measured_natural_period_pitch"] == 23.9
    assert re.search(r"\| heave \| [0-9.]+ \|.*\| 28\.3 \| ", summary)
    assert re.search(r"\| pitch \| [0-9.]+ \|.*\| 23\.9 \| ", summary)
    assert "in finite depth 216 m" in summary  # the case's depth (Table 1), not deep water


CLI = os.environ.get("NAMI_CLI")


@pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")
def test_wamit_provider_reproduces_the_panel_solvers_raos(coarse_run, tmp_path):
    """`nami hydro bem --format wamit` on the same case, mesh, frequencies and headings, read back by
    hydrodynamics.method = "wamit": the RAOs equal the 3-D provider's to the files' 7 significant digits.
    No --rotation-centre: with --case the CLI solves about the case's G, as the main job does."""
    out, _ = coarse_run
    bem = netCDF4.Dataset(out / "results.nc")
    omega = np.asarray(bem["omega"][:])
    hs = json.loads((out / "results.json").read_text())["stages"]["hydrostatics"]["values"]
    g_z = hs["kg"] - hs["draft"]  # G in the mesh frame (z = 0 at the free surface)
    case = tmp_path / "coarse.toml"
    case.write_text(coarse_text())
    prefix = tmp_path / "semi"
    betas = ",".join(str(15 * k) for k in range(24))  # the 24 relative headings' wave directions (180 - chi)
    subprocess.run([CLI, "hydro", "bem", "--case", str(case), "--panel-size", "60", "--omega", ",".join(repr(float(w)) for w in omega),
                    "--headings-deg", betas, "--format", "wamit", "-o", str(prefix)],
                   check=True, capture_output=True)
    text = coarse_text().replace('method = "bem"', f'method = "wamit"\nfile = "{prefix}"\nreference_point_m = [0.0, 0.0, {g_z!r}]')
    wamit_out = tmp_path / "out"
    st.run(st.parse_case(text, str(case)), wamit_out, plots=False)
    wamit = netCDF4.Dataset(wamit_out / "results.nc")
    summary = json.loads((wamit_out / "results.json").read_text())["stages"]["hydrodynamics"]
    assert summary["provider"] == "wamit" and "WAMIT files" in summary["method"]
    a, b = np.asarray(bem["rao_amplitude"][:]), np.asarray(wamit["rao_amplitude"][:])
    np.testing.assert_allclose(b, a, rtol=1e-5, atol=1e-6 * a.max())
    for mode in ("heave", "pitch"):
        assert summary[f"natural_period_{mode}"] == pytest.approx(
            json.loads((out / "results.json").read_text())["stages"]["hydrodynamics"][f"natural_period_{mode}"], rel=1e-5)


def test_wamit_case_keys_are_checked(tmp_path):
    import nami

    base = coarse_text()
    with pytest.raises(nami.InvalidArgument, match=r"hydrodynamics.file: file .*missing\.1 does not exist"):
        st.parse_case(base.replace('method = "bem"', 'method = "wamit"\nfile = "missing"'), str(tmp_path / "c.toml"))
    with pytest.raises(nami.InvalidArgument, match=r"needs hydrodynamics.file"):
        st.parse_case(base.replace('method = "bem"', 'method = "wamit"'), str(tmp_path / "c.toml"))
    (tmp_path / "semi.1").write_text("")
    with pytest.raises(nami.InvalidArgument, match=r"reference_point_m \[m\] must be 3 numbers"):
        st.parse_case(base.replace('method = "bem"', 'method = "wamit"\nfile = "semi"\nreference_point_m = [0.0, 1.0]'),
                      str(tmp_path / "c.toml"))
    with pytest.raises(nami.InvalidArgument, match=r"wamit_ulen_m"):
        st.parse_case(base.replace('method = "bem"', 'method = "wamit"\nfile = "semi"\nwamit_ulen_m = -2.0'), str(tmp_path / "c.toml"))
