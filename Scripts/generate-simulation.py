#!/usr/bin/env python3
"""Generates an unstructured-grid simulation time series with a real finite-element solver.

A cantilever beam of two materials (a stiff core between softer skins), clamped at x = 0 and
struck near the corner of its free end, rings down: linear elastodynamics on tetrahedra (or
hexahedra) with scikit-fem, Newmark time stepping (average acceleration, Rayleigh damping).
Deterministic: the same arguments write the same bytes.

The .npz holds what the codec's tools read (Docs/FORMAT.md describes none of it; the CLI's npz
reader does):
  positions              float32 [F, V, 3]   rest position + displacement
  offsets                int64   [C + 1]     VTK 9 cell layout
  connectivity           int64   [offsets[-1]]
  types                  uint8   [C]         VTK cell types (10 tetra, 12 hexahedron)
  times                  float64 [F]
  point_displacement     float32 [F, V, 3]
  point_velocity         float32 [F, V, 3]
  point_von_mises        float32 [F, V]      element stresses averaged to the points by volume
  cell_von_mises         float32 [F, C]
  cell_material_id       int32   [F, C]      the same every frame

  Scripts/generate-simulation.py OUTPUT.npz                 the small instance (Data/)
  Scripts/generate-simulation.py --size large OUTPUT.npz    about 60k points, for the benchmark
  ... --element hex, --frames N, --pvd FOLDER (also a .pvd of .vtu, needs VTK's Python)
Needs scikit-fem and PyAMG (pip install scikit-fem pyamg) and SciPy.
"""

import argparse
import inspect
import os
import sys

import numpy as np

VTK_TETRA = 10
VTK_HEXAHEDRON = 12
# skfem's hexahedron corner order -> VTK's (as skfem.io.meshio converts them).
SKFEM_TO_VTK_HEXAHEDRON = [0, 3, 6, 2, 1, 5, 7, 4]

# Lattice points along x, y, z (and the beam's size in metres).
DIVISIONS = {"small": (24, 5, 4), "large": (160, 20, 14)}
LENGTH, WIDTH, HEIGHT = 1.0, 0.2, 0.12
# Steel-like core, softer skins (Pa, kg/m^3).
MATERIALS = {0: (70e9, 2700.0), 1: (210e9, 7850.0)}
POISSON = 0.3


def build_mesh(element, divisions):
    import skfem

    nx, ny, nz = divisions
    axes = (np.linspace(0, LENGTH, nx + 1), np.linspace(0, WIDTH, ny + 1), np.linspace(0, HEIGHT, nz + 1))
    if element == "tet":
        return skfem.MeshTet.init_tensor(*axes), skfem.ElementTetP1(), VTK_TETRA
    return skfem.MeshHex.init_tensor(*axes), skfem.ElementHex1(), VTK_HEXAHEDRON


def material_of_cells(mesh):
    """1 for cells whose centre lies in the middle third of the height (the core), else 0."""
    centres = mesh.p[:, mesh.t].mean(axis=1)
    return np.where(np.abs(centres[2] - HEIGHT / 2) < HEIGHT / 6, 1, 0).astype(np.int32)


def assemble(mesh, element, material):
    import skfem
    from skfem.helpers import ddot, dot, eye, sym_grad, trace

    basis = skfem.Basis(mesh, skfem.ElementVector(element))
    constant = skfem.ElementTetP0() if isinstance(element, skfem.ElementTetP1) else skfem.ElementHex0()
    cell_basis = basis.with_element(constant)
    young = np.array([MATERIALS[m][0] for m in material])
    density = np.array([MATERIALS[m][1] for m in material])
    lame_mu = young / (2 * (1 + POISSON))
    lame_lambda = young * POISSON / ((1 + POISSON) * (1 - 2 * POISSON))
    fields = {
        "mu": cell_basis.interpolate(lame_mu),
        "lam": cell_basis.interpolate(lame_lambda),
        "rho": cell_basis.interpolate(density),
    }

    @skfem.BilinearForm
    def stiffness(u, v, w):
        strain_u, strain_v = sym_grad(u), sym_grad(v)
        stress = 2 * w["mu"] * strain_u + eye(w["lam"] * trace(strain_u), 3)
        return ddot(stress, strain_v)

    @skfem.BilinearForm
    def mass(u, v, w):
        return w["rho"] * dot(u, v)

    return basis, stiffness.assemble(basis, **fields), mass.assemble(basis, **fields), lame_mu, lame_lambda


def von_mises(basis, displacement, lame_mu, lame_lambda):
    """Per cell: the von Mises stress of the displacement, averaged over the cell's quadrature points."""
    gradient = basis.interpolate(displacement).grad  # [3, 3, cells, points]
    strain = 0.5 * (gradient + np.transpose(gradient, (1, 0, 2, 3)))
    volumetric = strain[0, 0] + strain[1, 1] + strain[2, 2]
    stress = 2 * lame_mu[:, None] * strain
    for axis in range(3):
        stress[axis, axis] += lame_lambda[:, None] * volumetric
    s = stress
    value = np.sqrt(0.5 * ((s[0, 0] - s[1, 1]) ** 2 + (s[1, 1] - s[2, 2]) ** 2 + (s[2, 2] - s[0, 0]) ** 2)
                    + 3 * (s[0, 1] ** 2 + s[1, 2] ** 2 + s[2, 0] ** 2))
    return value.mean(axis=1)


def rigid_body_modes(basis, dofs):
    """The three translations and three rotations of the body, at `dofs`, as columns."""
    component = np.empty(basis.N, dtype=int)
    for axis in range(3):
        component[basis.nodal_dofs[axis]] = axis
    component = component[dofs]
    x, y, z = basis.doflocs[:, dofs]
    modes = np.zeros((len(dofs), 6))
    for axis in range(3):
        modes[component == axis, axis] = 1.0
    # Rotations about z, x and y: (-y, x, 0), (0, -z, y), (z, 0, -x).
    for mode, (first, second, first_coordinate, second_coordinate) in enumerate(
            ((0, 1, -y, x), (1, 2, -z, y), (2, 0, -x, z)), start=3):
        modes[component == first, mode] = first_coordinate[component == first]
        modes[component == second, mode] = second_coordinate[component == second]
    return modes


def simulate(element_name, divisions, frames, steps_per_frame):
    import pyamg
    import scipy.sparse.linalg

    mesh, element, vtk_type = build_mesh(element_name, divisions)
    material = material_of_cells(mesh)
    basis, stiffness, mass, lame_mu, lame_lambda = assemble(mesh, element, material)
    points = mesh.p.shape[1]
    clamped = basis.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
    free = np.setdiff1d(np.arange(basis.N), clamped)

    # The strike: a half-sine force pulse in -z on the points near the free end's top corner.
    corner = np.array([LENGTH, WIDTH, HEIGHT])
    struck = np.flatnonzero(np.linalg.norm(mesh.p.T - corner, axis=1) < 0.35 * WIDTH)
    struck_dofs = basis.nodal_dofs[2, struck]
    first_mode = 1.875 ** 2 * np.sqrt(MATERIALS[1][0] / MATERIALS[1][1] * HEIGHT ** 2 / 12) / LENGTH ** 2
    period = 2 * np.pi / first_mode
    dt = period / 40
    pulse_steps = 3
    peak = 7e5 / len(struck)

    # Rayleigh damping of about 1% at the first mode.
    damping = 0.02 / first_mode * stiffness
    beta, gamma = 0.25, 0.5
    effective = (mass + gamma * dt * damping + beta * dt * dt * stiffness)[free][:, free].tocsr()
    # Conjugate gradients preconditioned by smoothed-aggregation multigrid with the rigid-body
    # modes as near null space: a few tens of iterations at any mesh size, where a direct
    # factorization of a large 3D mesh fills in gigabytes and a diagonal preconditioner stalls.
    cg = scipy.sparse.linalg.cg
    preconditioner = pyamg.smoothed_aggregation_solver(
        effective, B=rigid_body_modes(basis, free), max_coarse=500).aspreconditioner(cycle="V")
    # SciPy 1.12 renamed cg's tol to rtol (Debian 12 has 1.10).
    tolerance = {"rtol" if "rtol" in inspect.signature(cg).parameters else "tol": 1e-10}

    def solve(rhs, start):
        solution, info = cg(effective, rhs, x0=start, atol=0.0, maxiter=2000, M=preconditioner,
                            **tolerance)
        if info != 0:
            sys.exit(f"generate-simulation: the solver did not converge (cg info {info})")
        return solution
    u = np.zeros(basis.N)
    v = np.zeros(basis.N)
    a = np.zeros(basis.N)

    displacement, velocity, point_stress, cell_stress, times = [], [], [], [], []
    volumes = basis.dx.sum(axis=1)
    cells_per_point = np.zeros(points)
    np.add.at(cells_per_point, mesh.t, volumes[None, :])

    def record(step):
        nodal = u[basis.nodal_dofs].T
        displacement.append(nodal.astype(np.float32))
        velocity.append(v[basis.nodal_dofs].T.astype(np.float32))
        per_cell = von_mises(basis, u, lame_mu, lame_lambda)
        cell_stress.append(per_cell.astype(np.float32))
        summed = np.zeros(points)
        np.add.at(summed, mesh.t, (per_cell * volumes)[None, :])
        point_stress.append((summed / cells_per_point).astype(np.float32))
        times.append(step * dt)

    record(0)
    for step in range(1, (frames - 1) * steps_per_frame + 1):
        force = np.zeros(basis.N)
        if step <= pulse_steps:
            force[struck_dofs] = -peak * np.sin(np.pi * step / (pulse_steps + 1))
        predicted_u = u + dt * v + (0.5 - beta) * dt * dt * a
        predicted_v = v + (1 - gamma) * dt * a
        rhs = force - stiffness @ predicted_u - damping @ predicted_v
        start = a[free]
        a = np.zeros(basis.N)
        a[free] = solve(rhs[free], start)
        u = predicted_u + beta * dt * dt * a
        v = predicted_v + gamma * dt * a
        if step % steps_per_frame == 0:
            record(step)

    connectivity = mesh.t.T
    if vtk_type == VTK_HEXAHEDRON:
        connectivity = connectivity[:, SKFEM_TO_VTK_HEXAHEDRON]
    cells, corners = connectivity.shape
    rest = mesh.p.T.astype(np.float32)
    displacement = np.stack(displacement)
    return {
        "positions": (rest[None] + displacement).astype(np.float32),
        "offsets": np.arange(cells + 1, dtype=np.int64) * corners,
        "connectivity": np.ascontiguousarray(connectivity, dtype=np.int64).ravel(),
        "types": np.full(cells, vtk_type, np.uint8),
        "times": np.array(times, np.float64),
        "point_displacement": displacement,
        "point_velocity": np.stack(velocity),
        "point_von_mises": np.stack(point_stress),
        "cell_von_mises": np.stack(cell_stress),
        "cell_material_id": np.repeat(material[None], len(times), axis=0),
    }


def write_pvd(arrays, folder):
    """The same series as a .pvd of .vtu files, every array kept."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

    os.makedirs(folder, exist_ok=True)
    name = os.path.basename(os.path.normpath(folder))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(arrays["offsets"], deep=True),
                  numpy_to_vtkIdTypeArray(arrays["connectivity"], deep=True))
    entries = []
    for f, time in enumerate(arrays["times"]):
        grid = vtkUnstructuredGrid()
        points = vtkPoints()
        points.SetData(numpy_to_vtk(arrays["positions"][f], deep=True))
        grid.SetPoints(points)
        grid.SetCells(numpy_to_vtk(arrays["types"], deep=True), cells)
        for key, values in arrays.items():
            for prefix, data in (("point_", grid.GetPointData()), ("cell_", grid.GetCellData())):
                if key.startswith(prefix):
                    array = numpy_to_vtk(np.ascontiguousarray(values[f]), deep=True)
                    array.SetName(key[len(prefix):])
                    data.AddArray(array)
        writer = vtkXMLUnstructuredGridWriter()
        file_name = f"{name}_{f:04d}.vtu"
        writer.SetFileName(os.path.join(folder, file_name))
        writer.SetInputData(grid)
        if not writer.Write():
            sys.exit(f"generate-simulation: cannot write {file_name} in {folder}")
        entries.append(f'    <DataSet timestep="{time!r}" part="0" file="{file_name}"/>')
    with open(os.path.join(folder, name + ".pvd"), "w") as pvd:
        pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        pvd.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output", help="the .npz to write")
    parser.add_argument("--element", choices=["tet", "hex"], default="tet")
    parser.add_argument("--size", choices=sorted(DIVISIONS), default="small")
    parser.add_argument("--frames", type=int, default=26)
    parser.add_argument("--steps-per-frame", type=int, default=3)
    parser.add_argument("--pvd", metavar="FOLDER", help="also write FOLDER/<FOLDER>.pvd and its .vtu files")
    options = parser.parse_args()
    if options.frames < 1 or options.steps_per_frame < 1:
        sys.exit("generate-simulation: --frames and --steps-per-frame must be at least 1")
    try:
        import pyamg  # noqa: F401
        import skfem  # noqa: F401
    except ImportError as missing:
        sys.exit(f"generate-simulation: needs scikit-fem and pyamg (pip install scikit-fem pyamg): {missing}")
    arrays = simulate(options.element, DIVISIONS[options.size], options.frames, options.steps_per_frame)
    np.savez_compressed(options.output, **arrays)
    points, cells = arrays["positions"].shape[1], len(arrays["types"])
    print(f"{options.output}: {len(arrays['times'])} frames, {points} points, {cells} cells, "
          f"{os.path.getsize(options.output)} bytes")
    if options.pvd:
        write_pvd(arrays, options.pvd)


if __name__ == "__main__":
    main()
