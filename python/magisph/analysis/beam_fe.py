"""First-mode frequency of the clamped elastic beam by finite elements.

The beam scene's continuum problem (examples/beam): linear elasticity of a
block 0 < x < L, |y| < T/2 (and |z| < T/2 in 3-D), displacement zero on the
face x = 0 (the held particles are a rigid clamp), every other face free;
plane strain in 2-D. Euler-Bernoulli and Timoshenko are beam theories of
it; their gap to the elastic solution at L/T = 10 (the clamp's root
compliance, the section warping) is a few tenths of a per cent, the size
of the SPH errors to be measured. This module solves the elastic problem
itself: triquadratic (biquadratic in 2-D) Lagrange elements on a uniform
box mesh, consistent mass, the lowest eigenvalue of K phi = omega^2 M phi
by shift-invert. All elements are equal boxes, so one element matrix
serves the whole mesh. Its eigenvalue converges as the element size to
the fourth power where the field is smooth (the free-free beam), here at
about 1.4 (2-D) and 1.6 (3-D): the clamp's corners are singular
(tests/test_beam_fe.py); `omega_extrapolated`
measures the power on three meshes and removes the leading term.

No LAMMPS dependency: numpy and scipy only.
"""

from __future__ import annotations

import functools
import itertools

import numpy as np

GAUSS3 = (np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)]), np.array([5.0, 8.0, 5.0]) / 9.0)


def _shape_1d(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Quadratic Lagrange shape functions on [-1, 1] (nodes -1, 0, 1) and
    their derivatives, at the points s: arrays (len(s), 3)."""
    s = np.asarray(s, float)
    n = np.stack([0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)], axis=1)
    dn = np.stack([s - 0.5, -2.0 * s, s + 0.5], axis=1)
    return n, dn


def element_matrices(size: tuple[float, ...], lam: float, mu: float, rho: float) -> tuple[np.ndarray, np.ndarray]:
    """Stiffness and consistent mass of one box element of edge lengths
    `size` (2 or 3 of them): 3^dim nodes, node index sum_k a_k 3^k over the
    local node coordinates a_k in {0, 1, 2}, dofs node*dim + component.
    Isotropic: sigma = lam tr(eps) I + 2 mu eps (plane strain in 2-D)."""
    dim = len(size)
    pts, wts = GAUSS3
    n1, dn1 = _shape_1d(pts)
    nn = 3 ** dim
    ke = np.zeros((nn * dim, nn * dim))
    me = np.zeros((nn, nn))
    jac = np.prod(size) / 2.0 ** dim
    nodes = list(itertools.product(range(3), repeat=dim))      # a = (a_0, ..., a_{dim-1}), a_0 fastest below
    order = [sum(a[k] * 3 ** k for k in range(dim)) for a in nodes]
    for q in itertools.product(range(3), repeat=dim):
        w = np.prod([wts[q[k]] for k in range(dim)]) * jac
        n = np.zeros(nn)
        g = np.zeros((nn, dim))
        for a, idx in zip(nodes, order):
            vals = [n1[q[k], a[k]] for k in range(dim)]
            n[idx] = np.prod(vals)
            for d in range(dim):
                gd = dn1[q[d], a[d]] * 2.0 / size[d]
                g[idx, d] = gd * np.prod([vals[k] for k in range(dim) if k != d])
        # B maps nodal displacements to the strain in Voigt form (eps_xx, eps_yy[, eps_zz],
        # gamma pairs); D = lam m m^T + mu diag(2..2, 1..1)
        nv = dim + dim * (dim - 1) // 2
        b = np.zeros((nv, nn * dim))
        for d in range(dim):
            b[d, d::dim] = g[:, d]
        pairs = list(itertools.combinations(range(dim), 2))
        for r, (i, j) in enumerate(pairs):
            b[dim + r, i::dim] = g[:, j]
            b[dim + r, j::dim] = g[:, i]
        dmat = np.zeros((nv, nv))
        dmat[:dim, :dim] = lam
        dmat[np.arange(dim), np.arange(dim)] += 2.0 * mu
        dmat[np.arange(dim, nv), np.arange(dim, nv)] = mu
        ke += w * b.T @ dmat @ b
        me += w * rho * np.outer(n, n)
    return ke, me


def beam_omegas(L: float, T: float, K: float, G: float, rho: float, dim: int = 2, nx: int = 40, ny: int = 4,
                modes: int = 1, clamped: bool = True) -> np.ndarray:
    """The lowest `modes` angular frequencies of the clamped-free block
    (clamp: all displacement components zero at x = 0), on nx elements
    along the length and ny across each transverse side; clamped False:
    the free block, its rigid-body modes (3 in 2-D, 6 in 3-D) left out."""
    from scipy.sparse import coo_matrix, identity, kron
    from scipy.sparse.linalg import eigsh

    if dim not in (2, 3):
        raise ValueError(f"beam_omegas: dim {dim} (2 or 3)")
    lam, mu = K - 2.0 * G / 3.0, G
    counts = (nx,) + (ny,) * (dim - 1)
    size = (L / nx,) + (T / ny,) * (dim - 1)
    ke, me = element_matrices(size, lam, mu, rho)
    nodes_per = [2 * c + 1 for c in counts]                    # nodes along each axis
    stride = np.cumprod([1] + nodes_per[:-1])
    nnode = int(np.prod(nodes_per))
    # global node of element e's local node a: sum_k (2 e_k + a_k) stride_k
    elems = np.array(list(itertools.product(*[range(c) for c in reversed(counts)])))[:, ::-1]
    local = np.array(list(itertools.product(range(3), repeat=dim)))[:, ::-1]   # a_0 fastest
    conn = ((2 * elems[:, None, :] + local[None, :, :]) * stride).sum(axis=2)  # (nel, 3^dim)
    dofs = (conn[:, :, None] * dim + np.arange(dim)).reshape(len(elems), -1)
    rows = np.repeat(dofs, dofs.shape[1], axis=1).ravel()
    cols = np.tile(dofs, (1, dofs.shape[1])).ravel()
    ndof = nnode * dim
    kg = coo_matrix((np.tile(ke.ravel(), len(elems)), (rows, cols)), shape=(ndof, ndof)).tocsc()
    mscal = coo_matrix((np.tile(me.ravel(), len(elems)),
                        (np.repeat(conn, conn.shape[1], axis=1).ravel(), np.tile(conn, (1, conn.shape[1])).ravel())),
                       shape=(nnode, nnode)).tocsc()
    mg = kron(mscal, identity(dim), format="csc")
    if not clamped:
        rigid = 3 if dim == 2 else 6
        vals = eigsh(kg, k=modes + rigid, M=mg, sigma=-1e-6, which="LM", return_eigenvectors=False)
        return np.sqrt(np.sort(vals)[rigid:])
    ix = np.arange(nnode) % nodes_per[0]                       # node's index along x
    free = np.nonzero(np.repeat(ix > 0, dim))[0]
    kf, mf = kg[free][:, free], mg[free][:, free]
    vals = eigsh(kf, k=modes, M=mf, sigma=0.0, which="LM", return_eigenvectors=False)
    return np.sqrt(np.sort(vals))


def omega_extrapolated(L: float, T: float, K: float, G: float, rho: float, dim: int = 2,
                       meshes: tuple[int, ...] | None = None, order: float = 1.5) -> dict:
    """First-mode omega on meshes of ny elements per transverse side (and
    ny L/T along), extrapolated to zero element size. The clamp's corners
    (a fixed face meeting a free one) make the elastic field singular there,
    so the eigenvalue converges as the element size to a power near 1.4
    (2-D) or 1.6 (3-D), not 4: with three meshes the power is measured from
    them, with two `order` is used. 'fe_error' is the size of the
    extrapolation step (the finest mesh against the extrapolated value)."""
    if meshes is None:
        meshes = (4, 8, 16) if dim == 2 else (2, 4)
    per = max(1, int(round(L / T)))
    ws = [float(beam_omegas(L, T, K, G, rho, dim, nx=per * n, ny=n)[0]) for n in meshes]
    if len(ws) >= 3:
        d1, d2 = ws[-3] - ws[-2], ws[-2] - ws[-1]
        if d1 * d2 > 0 and abs(d1) > abs(d2):
            order = float(np.log(d1 / d2) / np.log(meshes[-2] / meshes[-3]))
    r = (meshes[-1] / meshes[-2]) ** order
    w = ws[-1] + (ws[-1] - ws[-2]) / (r - 1.0)
    return dict(omega=w, period=2.0 * np.pi / w, omegas=ws, meshes=list(meshes), order=order,
                fe_error=abs(ws[-1] - w) / w)


@functools.lru_cache(maxsize=32)
def elastic_omega(L: float, T: float, K: float, G: float, rho: float, dim: int = 2) -> tuple[float, float]:
    """(omega, relative uncertainty) of the scene's first mode by
    :func:`omega_extrapolated` on its default meshes (2-D 0.9 s, 3-D 2.5 s;
    in 3-D with the power 1.58 measured on ny 2, 4, 8 at L/T 10)."""
    r = omega_extrapolated(L, T, K, G, rho, dim, order=1.58)
    return r["omega"], r["fe_error"]
