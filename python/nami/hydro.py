"""nami.hydro: linear hydrodynamics of a 2-D floating rectangle in finite depth by region matching
(Nagasaki 1982, section 6). See help(nami.hydro.RectangleSolver).

Frame: x along the waves, y up, origin on the still water line at the centre of the section; every
quantity per unit length. Complex amplitudes follow capytaine: x(t) = Re{X exp(-i omega t)}. Degrees
of freedom Surge, Heave, Pitch (rotation about the solver's reference point, positive +x side down);
wave direction beta = 0 travels towards +x, pi towards -x.

    solver = nami.hydro.RectangleSolver(half_beam=0.65, draft=0.2235, depth=1.08, g=9.8, rho=1000.0)
    r = solver.solve(3.0)                 # one frequency: r.added_mass, r.excitation_force, r.reflection ...
    ds = solver.sweep(numpy.linspace(0.5, 8, 76), kg=0.1)   # dict of numpy arrays, capytaine layout
    xr = nami.hydro.to_xarray(ds)         # an xarray.Dataset with capytaine's names and dimensions

3-D bodies by the panel method (docs/theory/panel_method.md):

    ds = nami.hydro.bem(body="hemisphere:1.0", panel_size=0.2, omega=[0.0, float("inf")])
"""
from ._core.hydro import *  # noqa: F401,F403
from ._core import hydro as _compiled


def to_xarray(sweep):
    """The dict of RectangleSolver.sweep as an xarray.Dataset in capytaine's layout: coordinates omega [rad/s],
    radiating_dof, influenced_dof, wave_direction [rad] (and point); variables added_mass, radiation_damping,
    excitation_force, diffraction_force, Froude_Krylov_force, reflection, transmission, raos, drift_force, ...
    (complex values as complex dtype)."""
    import xarray as xr

    dofs = list(sweep["dofs"])
    coords = {"omega": sweep["omega"], "radiating_dof": dofs, "influenced_dof": dofs,
              "wave_direction": sweep["wave_direction"]}
    radiation = ("omega", "radiating_dof", "influenced_dof")
    excitation = ("omega", "wave_direction", "influenced_dof")
    wave = ("omega", "wave_direction")
    variables = {
        "wavenumber": (("omega",), sweep["wavenumber"], "rad/m"),
        # nami's added_mass[omega, j, i] is the force on influenced dof i from radiating dof j
        "added_mass": (radiation, sweep["added_mass"], "kg/m, kg m/m, kg m^2/m"),
        "radiation_damping": (radiation, sweep["radiation_damping"], "kg/s/m, kg m/s/m, kg m^2/s/m"),
        "excitation_force": (excitation, sweep["excitation_force"], "N/m per m, N m/m per m"),
        "Haskind_excitation_force": (excitation, sweep["Haskind_excitation_force"], "N/m per m, N m/m per m"),
        "diffraction_force": (excitation, sweep["diffraction_force"], "N/m per m, N m/m per m"),
        "Froude_Krylov_force": (excitation, sweep["Froude_Krylov_force"], "N/m per m, N m/m per m"),
        "reflection": (wave, sweep["reflection"], "-"),
        "transmission": (wave, sweep["transmission"], "-"),
        "raos": (("omega", "wave_direction", "radiating_dof"), sweep["raos"], "m/m, rad/m"),
        "total_reflection": (wave, sweep["total_reflection"], "-"),
        "total_transmission": (wave, sweep["total_transmission"], "-"),
        "drift_force": (wave, sweep["drift_force"], "N/m per m^2"),
        "drift_force_fixed": (wave, sweep["drift_force_fixed"], "N/m per m^2"),
        "drift_coefficient_CT": (("omega",), sweep["drift_coefficient_CT"], "-"),
    }
    if "drift_force_near_field" in sweep:
        variables["drift_force_near_field"] = (wave, sweep["drift_force_near_field"], "N/m per m^2")
    if "pressure" in sweep:
        coords["point_x"] = ("point", sweep["points"][:, 0])
        coords["point_y"] = ("point", sweep["points"][:, 1])
        at = ("omega", "wave_direction", "point")
        variables["pressure"] = (at, sweep["pressure"], "Pa per m")
        variables["pressure_fixed"] = (at, sweep["pressure_fixed"], "Pa per m")
        variables["free_surface_elevation"] = (at, sweep["free_surface_elevation"], "m/m")
    data = {name: xr.Variable(dims, values, {"units": units}) for name, (dims, values, units) in variables.items()}
    attrs = {k: (list(v) if isinstance(v, (list, tuple)) else v) for k, v in sweep["attrs"].items()}
    attrs["convention"] = "Re{X exp(-i omega t)} (capytaine)"
    attrs["rotation_center"] = str(tuple(attrs["rotation_center"]))
    attrs["center_of_mass"] = str(tuple(attrs["center_of_mass"]))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def bem(omega, wave_direction=(0.0,), *, mesh=None, body=None, panel_size=0.0, edge_grading=1.0, depth=float("inf"), rho=1025.0,
        g=9.80665, rotation_centre=(0.0, 0.0, 0.0), threads=0, lid="auto", lid_depth=0.0, symmetry="auto",
        self_term="auto", mass=None, cog=(0.0, 0.0, 0.0), gyradius=None, near_field=False, hull_velocity="auto"):
    """3-D radiation and diffraction by the constant-panel source method, as an xarray.Dataset in capytaine's
    layout: coordinates omega [rad/s], wave_direction [rad] (going-to, counter-clockwise from +x),
    radiating_dof and influenced_dof (Surge, Sway, Heave, Roll, Pitch, Yaw); variables added_mass
    [kg, kg m, kg m^2], radiation_damping [kg/s, ...], excitation_force, diffraction_force,
    Froude_Krylov_force and Haskind_excitation_force [N/m, N m/m per m of wave amplitude, complex], and raos
    [m/m, rad/m, complex] when mass is given. Complex amplitudes of Re{X exp(-i omega t)}.
    Far-field mean drift (Kochin functions; Maruo 1960, Newman 1967) on the coordinate drift_dof (Surge, Sway,
    Yaw): drift_force_fixed[omega, wave_direction, drift_dof] of the body held fixed and, when mass is given,
    drift_force of the freely floating body, both real, per unit wave amplitude squared [N/m^2 (Surge, Sway),
    N m/m^2 (Yaw about the rotation centre's vertical axis)]; NaN at omega = 0 and inf (not computed there).
    With near_field=True also the near-field mean drift (pressure integration with the waterline term, Pinkster
    1980) in all six dofs: drift_force_near_field_fixed[omega, wave_direction, influenced_dof] of the fixed body and,
    when mass is given, drift_force_near_field of the freely floating body (its rotation completed to second order
    about rotation_centre), per unit wave amplitude squared [N/m^2 (Surge, Sway, Heave), N m/m^2 (Roll, Pitch, Yaw
    about the rotation centre)]; NaN at omega = 0 and inf. hull_velocity, the fluid velocity on the hull it uses:
    "auto" (the default: "gradient" on a hull without sharp edges solved with the flux self term, "sources"
    otherwise; the attribute hull_velocity says which) | "gradient" (the boundary condition's normal part and the
    least-squares tangential gradient of the panels' potentials; the near field within 0.14 % of the far field
    from 256 hemisphere panels; docs/theory/panel_method.md "The velocity on the hull") | "sources" (the source
    distribution's velocity, first order on curved hulls; gradient uses it next to sharp edges too).

    mesh: a WAMIT .gdf or Nemoh .dat file [m]; or body: "hemisphere:R", "sphere:R,z_centre",
    "cylinder:R,draft" or "box:L,B,draft" [m] meshed with panels of about panel_size [m]; edge_grading [-] in [0, 1]
    grades a body's panels toward its sharp edges at the same panel count (0 equal panels, 1 cosine spacing, the default: the box's
    faces toward their edges, the cylinder's side toward the bottom edge and the waterline, its bottom toward the rim;
    the sphere and hemisphere ignore it). Frame: z up,
    z = 0 the free surface. omega = 0 and inf are the exact deep-water limits. depth [m] (inf: deep water),
    rho [kg/m^3], g [m/s^2], rotation_centre [m], threads (0: all cores), lid "auto" | "on" | "off";
    lid_depth [m] >= 0: the lid's plane at z = -lid_depth (0: automatic, a quarter of the lid panel size, the square root of the mean
    hull panel area; docs/verification.md "Issue 10: the lid's depth" for why);
    symmetry "auto" (solve on the planes x = 0 / y = 0 that hull and lid have: the same coefficients to round-off,
    2-16x less work) | "off" (the whole mesh);
    self_term "auto" (the default: "flux" unless the hull has a sharp concave edge, such as a column standing on a
    pontoon, then "flat"; the attribute self_term says which) | "flux" (each panel's self term corrected so that the
    discrete operator keeps the flux identity of its source through the closed double body, which removes the
    flat-panel method's first-order error on curved hulls and at convex edges; docs/theory/panel_method.md "The self
    term") | "flat" (1/2 alone, the classical constant-panel method, as capytaine);
    mass [kg] with cog [m] and gyradius (kx, ky, kz) [m] about the centre of gravity for the RAOs.
    Bad input raises nami.InvalidArgument naming the parameter."""
    import json

    import numpy as np
    import xarray as xr

    text = _compiled._bem_json(mesh, body, float(panel_size), float(edge_grading), np.atleast_1d(np.asarray(omega, dtype=float)),
                               np.atleast_1d(np.asarray(wave_direction, dtype=float)), float(depth), float(rho), float(g),
                               [float(x) for x in rotation_centre], int(threads), str(lid), float(lid_depth), str(symmetry), str(self_term),
                               None if mass is None else float(mass), [float(x) for x in cog],
                               [] if gyradius is None else [float(x) for x in gyradius], bool(near_field), str(hull_velocity))
    raw = json.loads(text)
    omega_values = [float("inf") if w is None else w for w in raw["coords"]["omega"]["data"]]
    raw["coords"]["omega"]["data"] = omega_values

    def nan_for_null(x):  # JSON null (no value at omega = 0 or inf: raos, drift) -> NaN
        return [nan_for_null(y) for y in x] if isinstance(x, list) else (float("nan") if x is None else x)

    for var in raw["data_vars"].values():
        var["data"] = nan_for_null(var["data"])
    ds = xr.Dataset.from_dict(raw)
    for name in list(ds.data_vars):
        if "complex" in ds[name].dims:
            attrs = ds[name].attrs
            ds[name] = ds[name].sel(complex="re") + 1j * ds[name].sel(complex="im")
            ds[name].attrs = attrs
    return ds.drop_vars("complex")


def _bem_share(omega, wave_direction, options):
    """One share of a distributed frequency sweep (runs on a dask worker)."""
    from nami import hydro

    return hydro.bem(omega, wave_direction, **options)


def bem_on_cluster(client, omega, wave_direction=(0.0,), *, shares=None, **options):
    """nami.hydro.bem's frequency sweep spread over a dask.distributed Client: the frequencies omega [rad/s] are
    cut into `shares` contiguous parts (default: one per worker thread), each solved by nami.hydro.bem on a worker
    with the same wave_direction [rad] and keyword options (mesh, body, panel_size [m], depth [m], rho, g, lid,
    mass, ...; a mesh file must be readable by the workers), and the parts are joined along omega in the order
    given. Every frequency is an independent solve, so the Dataset equals the local nami.hydro.bem(omega, ...)
    value for value. threads defaults to 1 per share (the cluster supplies the parallelism)."""
    import numpy as np
    import xarray as xr

    from .errors import InvalidArgument

    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.size == 0:
        raise InvalidArgument("omega [rad/s] must hold at least one frequency, got none")
    if shares is not None and not (isinstance(shares, int) and shares >= 1):
        raise InvalidArgument(f"shares [-] must be an integer >= 1, got {shares!r}")
    n = min(shares or max(1, sum(client.nthreads().values())), omega.size)
    options.setdefault("threads", 1)
    edges = [round(k * omega.size / n) for k in range(n + 1)]
    parts = [omega[a:b] for a, b in zip(edges[:-1], edges[1:]) if b > a]
    futures = [client.submit(_bem_share, part, wave_direction, options, pure=False) for part in parts]
    return xr.concat(client.gather(futures), dim="omega", data_vars="minimal", coords="minimal", compat="override")




class TruncatedCylinderSolver:
    """Floating truncated vertical circular cylinder in water of finite depth by eigenfunction matching
    (Yeung 1981 radiation, Garrett 1971 diffraction; docs/theory/truncated_cylinder.md).

    radius a [m] > 0, draft T [m] in (0, depth), depth h [m] (finite), g [m/s^2], rho [kg/m^3],
    reference_z [m]: z of the rotation centre on the axis (z up, 0 at the still water line),
    modes: gap modes N [-] (the exterior uses round(N h / (h - T)) + 1), 1..4000 with matching="galerkin",
    1..400 with matching="classical".
    matching: "galerkin" (default; the radial velocity under the body's bottom edge in edge functions
    (1 - t^2)^(-1/3) C_2p^(1/6)(t) that carry its rho^(-1/3) singularity: changes below 2e-4 from N = 40 to 80)
    or "classical" (Yeung 1981 / Garrett 1971 mode matching, which converges slowly and not monotonically).
    edge_functions: P [-] in [1, 16], the Galerkin unknowns per angular order (8 by default).
    Dofs Surge, Heave, Pitch; complex amplitudes Re{X exp(-i omega t)} (capytaine); waves towards +x.
    Bad input raises nami.InvalidArgument (a ValueError).

        solver = nami.hydro.TruncatedCylinderSolver(radius=1.0, draft=0.5, depth=2.0)
        r = solver.solve(2.0)           # r.added_mass [kg, kg m, kg m^2], r.excitation_force [N/m, N m/m]
        ds = solver.sweep([0.5, 1.0])   # dict of numpy arrays in capytaine's layout
    """

    def __init__(self, radius, draft, depth, g=None, rho=None, reference_z=0.0, modes=40, matching="galerkin", edge_functions=8):
        kwargs = {"reference_z": reference_z, "modes": modes, "matching": matching, "edge_functions": edge_functions}
        if g is not None:
            kwargs["g"] = g
        if rho is not None:
            kwargs["rho"] = rho
        self._solver = _compiled.TruncatedCylinderSolver(radius, draft, depth, **kwargs)

    radius = property(lambda self: self._solver.radius, doc="a [m]")
    draft = property(lambda self: self._solver.draft, doc="T [m]")
    depth = property(lambda self: self._solver.depth, doc="h [m]")

    def solve(self, omega):
        """The CylinderResult at omega [rad/s] > 0: added_mass[i, j] [kg, kg m, kg m^2], radiation_damping[i, j]
        [kg/s, ...], excitation_force[i], Froude_Krylov_force[i], diffraction_force[i] per unit wave amplitude
        [N/m, N m/m] (complex), i, j = Surge, Heave, Pitch."""
        return self._solver.solve(float(omega))

    def sweep(self, omega):
        """Solve on the angular frequencies omega [rad/s] and return a dict of numpy arrays in capytaine's
        layout: omega [rad/s], wavenumber [rad/m], dof names, added_mass[omega, radiating_dof, influenced_dof]
        [kg, kg m, kg m^2], radiation_damping (same dims) [kg/s, ...], excitation_force, Froude_Krylov_force,
        diffraction_force[omega, influenced_dof] (complex, per unit wave amplitude, wave direction 0) [N/m, N m/m]."""
        import numpy as np

        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        results = [self.solve(w) for w in omega]
        return {
            "omega": omega,
            "wavenumber": np.array([r.wavenumber for r in results]),
            "dof": ["Surge", "Heave", "Pitch"],
            # capytaine: added_mass[omega, radiating_dof, influenced_dof] = A[influenced, radiating]
            "added_mass": np.array([np.asarray(r.added_mass).T for r in results]),
            "radiation_damping": np.array([np.asarray(r.radiation_damping).T for r in results]),
            "excitation_force": np.array([r.excitation_force for r in results]),
            "Froude_Krylov_force": np.array([r.Froude_Krylov_force for r in results]),
            "diffraction_force": np.array([r.diffraction_force for r in results]),
        }


__all__ = [name for name in dir(_compiled) if not name.startswith("_")] + ["to_xarray", "bem", "bem_on_cluster", "TruncatedCylinderSolver"]
