"""The layer's floe as a linear elastic structure: the stiffness matrix of its bonds, assembled
here from the data file and the bond law, for the rigidities and modes (in vacuum and on the
water) of a floe that the engine's damped and free runs take long to settle, with no time step
and no solve of the engine's (scripts/free-wave-check; issue #16's check 2).

Each sphere of the layer moves in x-y and spins about z (u_x, u_y, theta). A bond of
docs/styles/bond_ice.md between spheres i and j (rest length d along n, t = e_z x n, R the smaller
radius, A = pi R^2, I = pi R^4 / 4) stores, for small displacements from its unloaded start,
  F^n = -k^n A du_n,   du_n = n . (u_j - u_i)                          (Eq. 4)
  F^s = -k^s A du_s,   du_s = t . (u_j - u_i) - c_i theta_i - c_j theta_j   (Eqs. 5-6)
  M^s = -k_b I (theta_j - theta_i)                                       (Eq. 7)
with c_i = d r_i / (r_i + r_j) the contact point's distance from i (k_b = k^s for `moments seed`,
k^n for `potyondy`), so its energy is (k^n A du_n^2 + k^s A du_s^2 + k_b I dtheta^2) / 2 and the
floe's stiffness K is the sum of these quadratic forms. The bonds are the pairs create_ice_bonds
makes (a gap of at most 1 % of the smaller radius, periodic in x). The contacts (Eqs. 1-3) are
left out: the package's packings are scaled to touching, so no pair overlaps at rest (Floe
stops if one does), and what this models is the bonded floe of the linear theory, as the
engine's static test sees it (tests/test_free_bending.py compares the two).

  static_compliance()  the answer to the static loads p cos(k x - phase) of
                       input/wave/free_bending.in (on the bonded piece, shared by mass, no net
                       force; the piece's sum of u held at 0 as that deck's uniform damping does;
                       measured on cos and sin less their means): the 2 x 2 compliance on cos k x
                       and sin k x, from a sparse direct solve; none for a floe cut across;
  vacuum_modes()       the lowest flexural modes in vacuum, K phi = omega^2 M phi (M: the
                       spheres' masses and moments of inertia 2/5 m r^2): each mode's omega, its
                       angle from cos k x and the share of its vertical motion on cos and sin k x;
  water_modes()        the modes of the floe on fix ice/water's water (its columns, buoyancy and
                       added mass, docs/styles/fix_ice_water.md) nearest a frequency:
                       (K + G P^T P) phi = omega^2 (M + rho_w S P^T C P) phi, P the columns'
                       mass-weighted means of u_y, C the circulant of symbol 1/(k tanh kH) (0 for
                       the mean), G = rho_w g S, S the column's bottom area;
  closes(), wraps()    whether the bonds close a ring around the periodic x: a floe that a line
                       of gaps cuts across has two free ends and a rigid tilt without stiffness.

A module, not a command: `import floe_linear` from a script in scripts/."""
import math
import os
import re

import icecli as ic
import wavecases as wc

import numpy as np

PI = math.pi


def bond_constants(material, D):
    """k^n, k^s, k_b [Pa/m] of the decks' bonds (Eq. 12, `moments seed`: k_b = k^s) for a material
    file of scripts/calibrate (None: the seed's, input/common/seed_ice.in) and the mean diameter D:
    k^n = stiffness E / D, k^s = shear_ratio k^n (the seed's 1 / 2(1 + nu_dem)), E and nu_dem as
    seed_ice.in sets them (a material file of scripts/calibrate leaves them; a deck's -var E is
    not seen here)."""
    def value(text, name):
        m = re.search(r"^variable\s+%s\s+(?:index|equal)\s+([-+0-9.eE]+)\s" % name, text, re.M)
        return float(m.group(1)) if m else None
    seed = open(os.path.join(wc.ROOT, "input", "common", "seed_ice.in")).read()
    text = open(material).read() if material else ""
    shear = value(text, "shear_ratio") or 1 / (2 * (1 + value(seed, "nu_dem")))
    kn = wc.material_stiffness(material) * value(seed, "E") / D
    return kn, shear * kn, shear * kn


def layer(path):
    """A data file's box: its lower x and its length in x; and its spheres: x, y, radius, mass
    (arrays, in file order; wavecases' reading of the file). Raises ic.BadFile, naming the file,
    for one that is missing, empty, truncated or holds fewer spheres than its header says."""
    try:
        (lo, hi), _, _ = wc.box_bounds(path)
        _, a = wc.data_spheres(path)
        told = int(re.search(r"^\s*(\d+)\s+atoms\s*$", open(path).read(), re.M).group(1))
    except OSError as e:
        raise ic.BadFile("cannot read %s: %s" % (path, e.strerror or e))
    except (StopIteration, IndexError, ValueError, AttributeError):
        raise ic.BadFile("%s: not a complete data file (no box, no 'N atoms' line or an unreadable Atoms section)"
                         % path)
    if a.ndim != 2 or len(a) != told:
        raise ic.BadFile("%s: %d spheres in its Atoms section, its header says %d: truncated?"
                         % (path, len(a) if a.ndim == 2 else 0, told))
    r = a[:, 3] / 2
    return lo, hi - lo, a[:, 1], a[:, 2], r, a[:, 4] * 4 / 3 * PI * r ** 3


def smooth_size(n):
    """The 2^a 3^b 5^c number nearest n (>= 2), the lower of two at equal distance: fix ice/water's
    auto columns."""
    def smooth(m):
        for p in (2, 3, 5):
            while m % p == 0:
                m //= p
        return m == 1
    d = 0
    while True:
        if n - d >= 2 and smooth(n - d):
            return n - d
        if smooth(n + d):
            return n + d
        d += 1


def pairs(x, y, r, length, tol=0.01):
    """The pairs (i < j) whose gap is at most tol times the smaller radius, the nearest image in x;
    returns i, j and the vector from i to j (dx, dy)."""
    from scipy.spatial import cKDTree
    height = y.max() - y.min() + 4 * r.max() + 1.0
    tree = cKDTree(np.c_[np.mod(x, length), y - y.min()], boxsize=[length, 2 * height])
    p = tree.query_pairs(2 * r.max() * (1 + tol), output_type="ndarray")
    i, j = p.min(axis=1), p.max(axis=1)
    dx = x[j] - x[i]
    dx -= length * np.round(dx / length)
    dy = y[j] - y[i]
    gap = np.hypot(dx, dy) - r[i] - r[j]
    keep = gap <= tol * np.minimum(r[i], r[j])
    order = np.lexsort((j[keep], i[keep]))
    return i[keep][order], j[keep][order], dx[keep][order], dy[keep][order]


def pieces(n, i, j):
    """Each sphere's connected piece (label) through the pairs i, j."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    return connected_components(coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n)), directed=False)[1]


def unwrap(n, i, j, dx, length, start):
    """The piece of sphere `start` through the bonds i-j (x vectors dx, nearest image) laid out
    along a spanning tree of its bonds: each sphere's x from start's (NaN outside the piece), and
    whether the bonds close a ring around the periodic x (some bond then spans a period more or
    less than its dx; a cycle's mismatch is a whole number of periods). A piece that does not
    wrap is a floe cut across, free at both ends, whatever its bonds per section."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import breadth_first_order
    g = coo_matrix((np.r_[dx, -dx] + 0.0, (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    order, parent = breadth_first_order(g, start, directed=True, return_predecessors=True)
    X = np.full(n, np.nan)
    X[order[0]] = 0.0
    for a in order[1:]:
        X[a] = X[parent[a]] + g[parent[a], a]
    seen = ~np.isnan(X[i])
    return X, bool((np.abs(X[j[seen]] - X[i[seen]] - dx[seen]) > 0.5 * length).any())


def closes(path, tol=0.01):
    """Whether the bonds of a layer's data file (create_ice_bonds' pairs) close its largest piece
    around the periodic x: False for a floe that a line of gaps cuts across."""
    _, length, x, y, r, _ = layer(path)
    i, j, dx, _ = pairs(x, y, r, length, tol)
    label = pieces(len(x), i, j)
    start = int(np.argmax(label == np.bincount(label).argmax()))
    return unwrap(len(x), i, j, dx, length, start)[1]


def stiffness(n, i, j, dx, dy, r, kn, ks, kb):
    """The sparse 3n x 3n stiffness (u_x, u_y, theta per sphere) of bonds i-j (the bond law above,
    k^n, k^s, k_b per area)."""
    from scipy.sparse import coo_matrix
    d = np.hypot(dx, dy)
    nx, ny = dx / d, dy / d
    ci, cj = d * r[i] / (r[i] + r[j]), d * r[j] / (r[i] + r[j])
    R = np.minimum(r[i], r[j])
    z = np.zeros_like(d)
    # rows: du_n, du_s, dtheta as functions of (u_xi, u_yi, theta_i, u_xj, u_yj, theta_j)
    B = np.stack([np.stack([-nx, -ny, z, nx, ny, z], axis=1),
                  np.stack([ny, -nx, -ci, -ny, nx, -cj], axis=1),
                  np.stack([z, z, -1 + z, z, z, 1 + z], axis=1)], axis=1)
    w = np.stack([kn * PI * R ** 2, ks * PI * R ** 2, kb * PI * R ** 4 / 4], axis=1)
    Ke = np.einsum("bra,br,brc->bac", B, w, B)
    dof = np.concatenate([3 * i[:, None] + np.arange(3), 3 * j[:, None] + np.arange(3)], axis=1)
    rows = np.repeat(dof, 6, axis=1)
    cols = np.tile(dof, (1, 6))
    return coo_matrix((Ke.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * n, 3 * n)).tocsc()


class Floe:
    """The bonded piece of a layer's data file (the piece of most spheres, as free_bending.in loads;
    carried: every sphere with a bond, as wave.in's fix ice/water carries them) with the material's
    k^n, k^s, k_b [Pa/m] and the width the layer stands for [m]."""

    def __init__(self, path, kn, ks, kb, width, tol=0.01, carried=False):
        self.xlo, self.length, x, y, r, m = layer(path)
        i, j, dx, dy = pairs(x, y, r, self.length, tol)
        self.atoms, self.bonds = len(x), len(i)
        overlapping = int((np.hypot(dx, dy) < r[i] + r[j]).sum())
        if overlapping:
            raise ValueError("%s: %d bonded pairs overlap at rest: their contacts would act, which the linear floe "
                             "leaves out" % (path, overlapping))
        label = pieces(len(x), i, j)
        biggest = label == np.bincount(label).argmax()
        keep = np.bincount(np.r_[i, j], minlength=len(x)) > 0 if carried else biggest
        index = np.cumsum(keep) - 1
        inside = keep[i] & keep[j]
        self.x, self.y, self.r, self.m = x[keep], y[keep], r[keep], m[keep]
        self.n = len(self.x)
        self.i, self.j, self.dx = index[i[inside]], index[j[inside]], dx[inside]
        self.K = stiffness(self.n, self.i, self.j, self.dx, dy[inside], self.r, kn, ks, kb)
        self.width, self.carried = width, carried
        # the kinetic form's diagonal: per sphere m, m and its moment of inertia 2/5 m r^2
        self.inertia = np.repeat(self.m, 3)
        self.inertia[2::3] = 0.4 * self.m * self.r ** 2
        largest = biggest[keep]
        X, self.ring = unwrap(self.n, self.i, self.j, self.dx, self.length, int(np.argmax(largest)))
        # a cut piece's rigid rotation about its centre (unit spin), a motion without strain
        self.rotation = np.zeros(3 * self.n)
        if not self.ring:
            X = X[largest] - (self.m[largest] * X[largest]).sum() / self.m[largest].sum()
            Y = self.y[largest] - (self.m[largest] * self.y[largest]).sum() / self.m[largest].sum()
            at = np.flatnonzero(largest)
            self.rotation[3 * at], self.rotation[3 * at + 1], self.rotation[3 * at + 2] = -Y, X, 1.0

    def wraps(self):
        """Whether the largest piece's bonds close around the periodic x (False: a floe cut across)."""
        return self.ring

    def _rigid(self):
        """The piece's rigid motions as columns: the two translations, and for a cut piece its
        rotation too (the null space of K)."""
        T = np.zeros((3 * self.n, 2 if self.ring else 3))
        T[0::3, 0] = T[1::3, 1] = 1.0
        if not self.ring:
            T[:, 2] = self.rotation
        return T

    def _singular_solve(self, T, C):
        """x -> the solution of K x = b - C mu with T^T C mu = T^T b (b less what K cannot take) and
        C^T x = 0 (no rigid motion in x), T the rigid motions: a sparse LU of K with the unknowns
        that fix those motions removed (one sphere's u_x and u_y; for a cut piece also u_y of the
        sphere farthest along it), not a saddle-point system, whose dense constraint rows would
        fill the factors (8 minutes at the seed's 10,000 spheres, against a second)."""
        from scipy.sparse.linalg import splu
        pinned = [0, 1] if self.ring else [0, 1, 3 * int(np.argmax(np.abs(self.rotation[1::3] - self.rotation[1]))) + 1]
        free = np.setdiff1d(np.arange(3 * self.n), pinned)
        lu = splu(self.K[free][:, free].tocsc())
        TC, CT = np.linalg.inv(T.T @ C), np.linalg.inv(C.T @ T)
        def solve(b):
            b = np.ravel(b) - C @ (TC @ (T.T @ np.ravel(b)))
            x = np.zeros(3 * self.n)
            x[free] = lu.solve(b[free])
            return x - T @ (CT @ (C.T @ x))
        return solve

    def mass_per_area(self):
        return self.m.sum() / (self.length * self.width)

    def static_compliance(self, p=10.0):
        """The responses W_cos, W_sin (free_bending.in's mass-weighted amplitudes on cos and sin
        less their means over the piece) to the loads p cos(k x - phase), phase 0 and pi/2,
        k = 2 pi / L of the floe's box, as the 2 x 2 compliance on cos k x, sin k x per Pa (the
        layout of free-wave-check's static_bending); None for a piece cut across, which such a
        load (it has a moment) turns without end."""
        if self.carried:
            raise ValueError("Floe(carried=True) holds every bonded piece: this is the largest piece's (carried=False)")
        if not self.ring:
            return None
        n, M, k = self.n, self.m.sum(), 2 * PI / self.length
        T = self._rigid()
        solve = self._singular_solve(T, T)   # the piece's sums of u_x and u_y held at 0 (the deck's uniform damping)
        mean_free = lambda f: f - (self.m * f).sum() / M
        w = {}
        for phase in (0.0, PI / 2):
            c, s = mean_free(np.cos(k * self.x - phase)), mean_free(np.sin(k * self.x - phase))
            f = np.zeros(3 * n)
            f[1::3] = self.m * p * c / self.mass_per_area()
            uy = solve(f)[1::3]
            w[phase] = (2 * (self.m * uy * c).sum() / M, 2 * (self.m * uy * s).sum() / M)
        (c0, s0), (c1, s1) = w[0.0], w[PI / 2]
        return np.array([[c0, -s1], [s0, c1]]) / p

    def vacuum_modes(self, count=2):
        """The `count` lowest modes of the piece in vacuum but its two translations: per mode
        omega [rad/s], its angle from cos k x (mod pi, k = 2 pi / L) and the share of its vertical
        motion sum m u_y^2 on cos k x and sin k x. A piece cut across has a third motion without
        strain, its rigid rotation (the tilt): it is the first mode, omega 0 exactly. Shift-invert
        at 0 with the inverse taken on the motions M-orthogonal to the rigid ones
        (_singular_solve), so that K's null space is not among the modes it finds."""
        if self.carried:
            raise ValueError("Floe(carried=True) holds every bonded piece: this is the largest piece's (carried=False)")
        from scipy.sparse import diags
        from scipy.sparse.linalg import LinearOperator, eigsh
        n = self.n
        T = self._rigid()
        inverse = LinearOperator((3 * n, 3 * n), matvec=self._singular_solve(T, T * self.inertia[:, None]))
        tilt = [self._share(self.rotation, 0.0)] if not self.ring else []
        lam, vec = eigsh(self.K, k=count - len(tilt), M=diags(self.inertia), sigma=0.0, which="LM", OPinv=inverse)
        return tilt + self._summaries(lam, vec)

    def _share(self, v, lam):
        """A mode (vector v, eigenvalue lam = omega^2) summarized: omega, its angle from cos k x, the
        share of its vertical motion on cos k x and sin k x (k = 2 pi / L), and how vertical it is
        (sum m u_y^2 over its kinetic form: 0 for a sliding in x, whose share is then the noise's)."""
        k, uy, M = 2 * PI / self.length, v[1::3], self.m.sum()
        ac = 2 * (self.m * uy * np.cos(k * self.x)).sum() / M
        as_ = 2 * (self.m * uy * np.sin(k * self.x)).sum() / M
        return {"omega": math.sqrt(max(lam, 0.0)), "angle": math.remainder(math.atan2(as_, ac), PI),
                "share": float(0.5 * M * (ac ** 2 + as_ ** 2) / (self.m * uy ** 2).sum()),
                "vertical": float((self.m * uy ** 2).sum() / (self.inertia * v * v).sum())}

    def _summaries(self, lam, vec):
        """The modes of an eigensolve, summarized (_share), in order of omega."""
        return sorted((self._share(v, l) for l, v in zip(lam, vec.T)), key=lambda md: md["omega"])

    def water_modes(self, near, depth, rho_w, gravity=9.81, columns=None, count=6):
        """The `count` modes of the floe on water nearest omega = near [rad/s], per mode omega and
        _share()'s angle and share, in order of omega. columns: fix ice/water's N (None: its auto,
        the 5-smooth number nearest L over 2 mean diameters of the carried spheres); each sphere in
        the column of its x at rest, as the fix's. Shift-invert at near^2: the added mass is a
        dense N x N term, so (K_s - sigma rho_w S P^T C P) x = b is solved through the columns
        (K_s = K + G P^T P - sigma M, sparse, factored once)."""
        from scipy.linalg import circulant, lu_factor, lu_solve
        from scipy.sparse import coo_matrix, diags
        from scipy.sparse.linalg import LinearOperator, eigsh, splu
        n = self.n
        N = columns or smooth_size(int(self.length / (2 * 2 * self.r.mean())))
        S = self.length / N * self.width
        col = np.mod(np.floor((self.x - self.xlo) / (self.length / N)).astype(int), N)
        mass = np.bincount(col, weights=self.m, minlength=N)
        P = coo_matrix((self.m / mass[col], (col, 3 * np.arange(n) + 1)), shape=(N, 3 * n)).tocsc()
        kk = 2 * PI * np.minimum(np.arange(N), N - np.arange(N)) / self.length
        symbol = np.r_[0.0, 1 / (kk[1:] * np.tanh(kk[1:] * depth))]
        C = circulant(np.real(np.fft.ifft(symbol)))
        sigma = near ** 2
        A = (self.K + rho_w * gravity * S * (P.T @ P)).tocsc()
        lu = splu((A - sigma * diags(self.inertia)).tocsc())
        U = P.T.toarray()
        Cw = sigma * rho_w * S * C
        schur = lu_factor(np.eye(N) - Cw @ (U.T @ lu.solve(U)))   # I - C_w U^T K_s^-1 U, the columns' system
        def inverse(b):
            x = lu.solve(np.ravel(b))
            return x + lu.solve(U @ lu_solve(schur, Cw @ (U.T @ x)))
        mass_op = LinearOperator((3 * n, 3 * n), matvec=lambda v: self.inertia * np.ravel(v)
                                 + rho_w * S * (P.T @ (C @ (P @ np.ravel(v)))))
        lam, vec = eigsh(A, k=count, M=mass_op, sigma=sigma, which="LM",
                         OPinv=LinearOperator((3 * n, 3 * n), matvec=inverse))
        return self._summaries(lam, vec)
