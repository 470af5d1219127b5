"""Modes of the linearised total-Lagrangian SPH solid (the beam scene).

`pair_style magi formulation total` (src/physics/total_lagrangian.h, TL.1-
TL.7) is, for small displacements u from an unstressed reference, a linear
map u -> f: the corrected gradient (TL.1-TL.2) grad u_a = sum_b V_b (u_b -
u_a) (x) L0_a g_ab, the stress sigma = lambda tr(eps) I + 2 mu eps (the
linear EOS's pressure -K tr eps and the deviator 2 G dev eps of the
Jaumann rate, plane strain in 2-D; P = sigma at first order), the forces
TL.5 f_a = sum_b V_a V_b (sigma_a L0_a + sigma_b L0_b) g_ab and the
hourglass term TL.7 with delta_a + delta_b = [(grad u_a + grad u_b) X_ab -
2 (u_b - u_a)] . X^_ab. Built as sparse matrices on the particles of
examples/beam (the same lattice, clamp block and kernel), the eigenvalues
of K u = omega^2 m u are the discrete solid's vibration frequencies: what
the dynamic run measures at small amplitude without viscosity, obtained in
seconds at any resolution. It is an independent transcription of the
equations (numpy, no LAMMPS) and the tests check it against the solver.

Options as the solver's: `fit` "linear" (the corrected gradient, TL.1-
TL.2) or "quadratic" (src/physics/tl_quadratic.h: F from the quadratic
least-squares fit, the forces its energy's derivative, K = G^T (V C) G);
`root` "held" (the clamp a block of particles at rest, as in.beam's root
held) or "mirror" (fix magi/mirror clamp: the images of the particles near
x = 0 carry the negated displacement; their forces reach the real
particles as the solver's one-sided views do, src/pair_magi_tl_image.cpp);
`hgform` "projected" (TL.7) or "potential" (src/physics/tl_hourglass.h,
the symmetric K of its energy).
"""

from __future__ import annotations

import itertools
import math

import numpy as np

SIGMA = {2: 10.0 / (7.0 * math.pi), 3: 1.0 / math.pi}     # cubic B-spline, support 2h


def cubic_w(r: np.ndarray, h: float, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """W(r, h) and dW/dr of the cubic B-spline (src/physics/kernel.h)."""
    q = r / h
    f = np.where(q < 1.0, 1.0 - 1.5 * q * q + 0.75 * q ** 3, 0.25 * np.clip(2.0 - q, 0.0, None) ** 3)
    fp = np.where(q < 1.0, -3.0 * q + 2.25 * q * q, -0.75 * np.clip(2.0 - q, 0.0, None) ** 2)
    s = SIGMA[dim] / h ** dim
    return s * f, s * fp / h


def beam_particles(N: int, LT: float = 10.0, hfac: float = 1.5, clamp: float = 3.0, dim: int = 2):
    """Reference positions of examples/beam (in.beam, in.beam3d): T = 1,
    dx = 1/N, columns at x = (i + 1/2) dx in (0, L) (beam) and in
    (-dclamp, 0) (held), rows at (j + 1/2) dx - T/2. Returns X (n, dim),
    the held mask, dx, h."""
    dx = 1.0 / N
    L = LT
    ncl = math.ceil(clamp * hfac - 1e-9)
    xs = np.concatenate([-(np.arange(ncl) + 0.5)[::-1] * dx, (np.arange(int(round(L / dx))) + 0.5) * dx])
    ys = (np.arange(N) + 0.5) * dx - 0.5
    grids = np.meshgrid(xs, *([ys] * (dim - 1)), indexing="ij")
    X = np.stack([g.ravel() for g in grids], axis=1)
    return X, X[:, 0] < 0.0, dx, hfac * dx


def operators(X: np.ndarray, vol: float, h: float, dim: int):
    """The reference pairs and the corrected-gradient operator: returns
    (pairs a<b, D = X_b - X_a, W, L0 per atom, G: sparse (n d d, n d) with
    grad u_a (row major, i-th component along j) = G u)."""
    from scipy.spatial import cKDTree

    n = len(X)
    pr = np.array(sorted(cKDTree(X).query_pairs(2.0 * h * (1.0 - 1e-12))), dtype=int)
    D = X[pr[:, 1]] - X[pr[:, 0]]
    R = np.linalg.norm(D, axis=1)
    W, Wp = cubic_w(R, h, dim)
    fw = Wp / R
    # M_a = sum_b V (X_b - X_a) (x) g_ab, g_ab = -D fw: the same for both ends
    outer = -vol * fw[:, None, None] * D[:, :, None] * D[:, None, :]
    M = np.zeros((n, dim, dim))
    np.add.at(M, pr[:, 0], outer)
    np.add.at(M, pr[:, 1], outer)
    L0 = np.linalg.inv(M)
    # directed pairs a -> b with g_ab = grad_a W = (X_a - X_b) fw
    a = np.concatenate([pr[:, 0], pr[:, 1]])
    b = np.concatenate([pr[:, 1], pr[:, 0]])
    g = np.concatenate([-D * fw[:, None], D * fw[:, None]])
    c = vol * np.einsum("pjk,pk->pj", L0[a], g)       # V_b L0_a g_ab (L0 symmetric)
    return pr, D, W, L0, (a, b, g), _gradient_operator(a, b, c, n, dim)


def _gradient_operator(a: np.ndarray, b: np.ndarray, c: np.ndarray, n: int, dim: int):
    """grad u_a = sum_b (u_b - u_a) (x) c_ab over the directed pairs a -> b,
    as a sparse (n d d, n d) matrix (row major: component i along j)."""
    from scipy.sparse import coo_matrix

    rows, cols, vals = [], [], []
    for i in range(dim):
        for j in range(dim):
            r = a * dim * dim + i * dim + j
            rows += [r, r]
            cols += [b * dim + i, a * dim + i]
            vals += [c[:, j], -c[:, j]]
    return coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n * dim * dim, n * dim)).tocsr()


def quadratic_gradient(X: np.ndarray, pr: np.ndarray, D: np.ndarray, W: np.ndarray, vol: float, dim: int):
    """A gradient operator exact for quadratic fields: per atom the
    weighted least squares fit of u_b - u_a = A (X_b - X_a) + B : (X_b -
    X_a)^2 / 2 over its reference pairs (weights V W); grad u_a = A. The
    operator's shape is that of `operators`' G."""
    n = len(X)
    quad = list(itertools.combinations_with_replacement(range(dim), 2))

    def basis(d):
        return np.concatenate([d, np.stack([d[:, i] * d[:, j] for i, j in quad], axis=1)], axis=1)

    a = np.concatenate([pr[:, 0], pr[:, 1]])
    b = np.concatenate([pr[:, 1], pr[:, 0]])
    dd = np.concatenate([D, -D])
    w = vol * np.concatenate([W, W])
    P = basis(dd)                                              # (p, nb)
    nb = P.shape[1]
    Mq = np.zeros((n, nb, nb))
    np.add.at(Mq, a, w[:, None, None] * P[:, :, None] * P[:, None, :])
    Minv = np.linalg.inv(Mq)
    c = np.einsum("pjk,pk->pj", Minv[a][:, :dim, :], P) * w[:, None]   # (p, dim): weight of u_b - u_a
    return _gradient_operator(a, b, c, n, dim)


def _elastic_matrix(dim: int, K: float, G: float) -> np.ndarray:
    """sigma = C grad u (row major): lambda tr(eps) I + 2 mu eps."""
    lam, mu = K - 2.0 * G / 3.0, G
    C = np.zeros((dim * dim, dim * dim))
    for i in range(dim):
        for j in range(dim):
            C[i * dim + j, j * dim + i] += mu
            C[i * dim + j, i * dim + j] += mu
            if i == j:
                for k in range(dim):
                    C[i * dim + j, k * dim + k] += lam
    return C


def _mirror_partners(X: np.ndarray, held: np.ndarray, dx: float) -> np.ndarray:
    """For every particle the real particle it is (itself) or images (the
    held sites x < 0 are the images of the sites at -x)."""
    key = {tuple(np.round(X[i] / dx * 2).astype(int)): i for i in np.nonzero(~held)[0]}
    partner = np.arange(len(X))
    for h in np.nonzero(held)[0]:
        k = np.round(X[h] / dx * 2).astype(int)
        k[0] = -k[0]
        partner[h] = key[tuple(k)]
    return partner


def beam_stiffness(N: int, LT: float = 10.0, hfac: float = 1.5, dim: int = 2, hourglass: float = 10.0,
                   fit: str = "linear", root: str = "held", K: float = 1.0, G: float = 0.5,
                   hgform: str = "projected"):
    """K (sparse, on the real particles' dofs) with f = -K u, and the
    particles' mass m (rho V, rho = 1)."""
    from scipy.sparse import block_diag, coo_matrix

    X, held, dx, h = beam_particles(N, LT, hfac, dim=dim)
    n, d, vol = len(X), dim, dx ** dim
    pr, D, W, L0, (a, b, g), Gop = operators(X, vol, h, d)
    if fit == "quadratic":
        Gop = quadratic_gradient(X, pr, D, W, vol, d)
    real = np.nonzero(~held)[0]
    col = np.full(n, -1)
    col[real] = np.arange(len(real))
    # u of every particle from the real ones: held at rest, or the odd image
    if root == "held":
        partner, sgn = np.arange(n), np.where(held, 0.0, 1.0)
    else:
        partner, sgn = _mirror_partners(X, held, dx), np.where(held, -1.0, 1.0)
    rows = (np.arange(n)[:, None] * d + np.arange(d)).ravel()
    cols = (col[partner][:, None] * d + np.arange(d)).ravel()
    ok = np.repeat(sgn != 0.0, d)
    T = coo_matrix((np.repeat(sgn, d)[ok], (rows[ok], cols[ok])), shape=(n * d, len(real) * d)).tocsr()
    C = _elastic_matrix(d, K, G)
    Cop = block_diag([C] * n, format="csr")
    rsel = (real[:, None] * d + np.arange(d)).ravel()
    if root == "mirror":
        # the energy of the real particles (their gradients include the images)
        rg = (real[:, None] * d * d + np.arange(d * d)).ravel()
        Gr = (Gop[rg] @ T).tocsr()
        Kel = Gr.T @ (vol * block_diag([C] * len(real), format="csr")) @ Gr
    elif fit == "quadratic":
        # every particle's energy (the held ones' too: they keep their
        # stress), the forces on the real ones
        Kel = (Gop.T @ (vol * Cop) @ Gop)[rsel] @ T
    else:
        # TL.5 on every particle, then the real rows
        Qop = block_diag([np.kron(np.eye(d), L0[k].T) for k in range(n)], format="csr")
        rr, cc, vv = [], [], []
        for i in range(d):
            for j in range(d):
                rr += [a * d + i, a * d + i]
                cc += [a * d * d + i * d + j, b * d * d + i * d + j]
                vv += [vol * vol * g[:, j]] * 2
        Fop = coo_matrix((np.concatenate(vv), (np.concatenate(rr), np.concatenate(cc))),
                         shape=(n * d, n * d * d)).tocsr()
        Kel = -(Fop @ Qop @ Cop @ Gop)[rsel] @ T
    Ktot = Kel
    if hourglass > 0.0 and hgform == "potential":
        Ktot = Ktot + _hourglass_potential(held, pr, D, W, vol, d, hourglass, K, G, (Gop @ T).tocsr(), T, root)
    elif hourglass > 0.0:
        Ktot = Ktot - _hourglass_forces(X, held, pr, D, W, vol, d, hourglass, K, G, Gop @ T, T, real, col,
                                        partner, root)
    return Ktot.tocsc(), vol


def _hourglass_potential(held, pr, D, W, vol, d, hourglass, K, G, Gu, T, root):
    """The stiffness of TLH (src/physics/tl_hourglass.h): U = 1/2 sum k
    |eps|^2 over the pairs of two real particles and, at half weight, the
    pairs with an image (root mirror) or over every pair with the held
    particles at rest (root held); eps = u_b - u_a - (grad u_a + grad u_b)
    D / 2 from the real particles' u. K = E^T diag(w k) E."""
    from scipy.sparse import diags

    a, b = pr[:, 0], pr[:, 1]
    R = np.linalg.norm(D, axis=1)
    kap = hourglass * vol * vol * W * (K + 4.0 * G / 3.0) / (R * R)
    if root == "held":
        w = np.ones(len(pr))
    else:
        ra, rb = ~held[a], ~held[b]
        w = np.where(ra & rb, 1.0, np.where(ra | rb, 0.5, 0.0))
    out = None
    for i in range(d):
        e = T[b * d + i] - T[a * d + i]
        for j in range(d):
            e = e - 0.5 * diags(D[:, j]) @ (Gu[a * d * d + i * d + j] + Gu[b * d * d + i * d + j])
        term = e.T @ diags(w * kap) @ e
        out = term if out is None else out + term
    return out


def _hourglass_forces(X, held, pr, D, W, vol, d, hourglass, K, G, Gu, T, real, col, partner, root):
    """TL.7 as a map of the real particles' u to their forces: pairs of two
    real particles whole; a pair with an image (root mirror) as the
    solver's one-sided views at half weight, the image's share sent back
    to its real particle by J = -I; with root held the held particles'
    shares are dropped (setforce)."""
    from scipy.sparse import coo_matrix, diags

    n = len(X)
    R = np.linalg.norm(D, axis=1)
    Xh = D / R[:, None]
    a, b = pr[:, 0], pr[:, 1]
    coef = hourglass * vol * vol * W * (K + 4.0 * G / 3.0) / (R * R)
    # delta_a + delta_b = [(grad u_a + grad u_b) D - 2 (u_b - u_a)] . X^
    dl = None
    for i in range(d):
        part = -2.0 * diags(Xh[:, i]) @ (T[b * d + i] - T[a * d + i])
        for j in range(d):
            part = part + diags(D[:, j] * Xh[:, i]) @ (Gu[a * d * d + i * d + j] + Gu[b * d * d + i * d + j])
        dl = part if dl is None else dl + part
    ra, rb = ~held[a], ~held[b]
    idx = np.arange(len(pr))
    rows, cols, vals = [], [], []
    for c in range(d):
        fa = -0.5 * coef * Xh[:, c]            # the pair's force on a per unit delta; on b: -fa
        m = ra & rb
        rows += [col[a[m]] * d + c, col[b[m]] * d + c]
        cols += [idx[m], idx[m]]
        vals += [fa[m], -fa[m]]
        if root == "mirror":
            # owner a, image b: half weight on a and, mapped by J = -I, on b's real particle
            m = ra & ~rb
            rows += [col[a[m]] * d + c, col[partner[b[m]]] * d + c]
            cols += [idx[m], idx[m]]
            vals += [0.5 * fa[m], 0.5 * fa[m]]
            m = ~ra & rb
            rows += [col[b[m]] * d + c, col[partner[a[m]]] * d + c]
            cols += [idx[m], idx[m]]
            vals += [-0.5 * fa[m], -0.5 * fa[m]]
        else:
            m = ra & ~rb
            rows.append(col[a[m]] * d + c), cols.append(idx[m]), vals.append(fa[m])
            m = ~ra & rb
            rows.append(col[b[m]] * d + c), cols.append(idx[m]), vals.append(-fa[m])
    F = coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                   shape=(len(real) * d, len(pr))).tocsr()
    return F @ dl


def beam_periods(N: int, LT: float = 10.0, hfac: float = 1.5, dim: int = 2, hourglass: float = 10.0,
                 fit: str = "linear", root: str = "held", modes: int = 1, G: float = 0.5,
                 hgform: str = "projected") -> np.ndarray:
    """The lowest `modes` vibration periods of the linearised TL beam (the
    real particles' K u = omega^2 m u)."""
    from scipy.sparse.linalg import eigs

    K, m = beam_stiffness(N, LT, hfac, dim, hourglass, fit, root, G=G, hgform=hgform)
    vals = eigs(K / m, k=modes, sigma=0.0, which="LM", return_eigenvectors=False)
    return 2.0 * np.pi / np.sqrt(np.sort(vals.real))
