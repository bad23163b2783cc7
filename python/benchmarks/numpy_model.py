"""The paper's 8-DOF full car in plain numpy, as a notebook would write it: the matrices of
SPEC §1 assembled per design (vectorised over designs), an exact zero-order-hold
discretisation (eigen-decomposition), and the six metrics as maxima of the sampled outputs
on the step road. It is the baseline of `compare.py`, not part of suspopt: sampled maxima
at 1 ms (suspopt's are continuous-time) and the step shifted to the nearest sample."""

import numpy as np

# SPEC §1, Table 1.
D, A_, B_ = 1.45, 1.524, 1.156
MS, IX, IY, MP, MF, MR, KT = 2160.0, 4140.0, 946.0, 100.0, 85.0, 60.0, 200000.0
E, F = 0.375, 0.234
POINTS = [(A_, D / 2), (A_, -D / 2), (-B_, D / 2), (-B_, -D / 2)]


def matrices(X):
    """M (8,), K and C (n, 8, 8) of designs X (n, 6)."""
    n = len(X)
    K = np.zeros((n, 8, 8))
    C = np.zeros((n, 8, 8))
    ks = [X[:, 0], X[:, 0], X[:, 1], X[:, 1]]
    cs = [X[:, 2], X[:, 2], X[:, 3], X[:, 3]]
    for i, (l, s) in enumerate(POINTS):
        g = np.zeros(8)
        g[0], g[1], g[2], g[3 + i] = 1.0, l, s, -1.0
        G = np.outer(g, g)
        K += ks[i][:, None, None] * G
        C += cs[i][:, None, None] * G
        K[:, 3 + i, 3 + i] += KT
    g = np.zeros(8)
    g[0], g[1], g[2], g[7] = 1.0, F, E, -1.0
    G = np.outer(g, g)
    K += X[:, 4][:, None, None] * G
    C += X[:, 5][:, None, None] * G
    M = np.array([MS, IX, IY, MF, MF, MR, MR, MP])
    return M, K, C


def metrics(X, dt=1e-3, t_end=3.0, h=0.05, v=20.0):
    """SA PA RA TF TV SD of designs X on the step road, maxima of 1 ms samples (wheel
    metrics summed over the wheels of each wheel's maximum, SPEC §3)."""
    X = np.asarray(X, dtype=float)
    n = len(X)
    M, K, C = matrices(X)
    A = np.zeros((n, 16, 16))
    A[:, :8, 8:] = np.eye(8)
    A[:, 8:, :8] = -K / M[None, :, None]
    A[:, 8:, 8:] = -C / M[None, :, None]
    B = np.zeros((16, 4))
    for i in range(4):
        B[8 + 3 + i, i] = KT / M[3 + i]
    # Φ = e^{A dt}, Γ = ∫ e^{As} ds B = A⁻¹(Φ − I)B, from the eigen-decomposition of A.
    lam, V = np.linalg.eig(A)
    Vi = np.linalg.inv(V)
    Phi = np.real(np.einsum("nij,nj,njk->nik", V, np.exp(lam * dt), Vi))
    Gam = np.real(np.einsum("nij,nj,njk->nik", V, (np.exp(lam * dt) - 1) / lam, Vi)) @ B
    delays = np.array([0.0, D / v, (A_ + B_) / v, (A_ + B_ + D) / v])
    steps = int(round(t_end / dt))
    x = np.zeros((n, 16))
    peaks = np.zeros((n, 6))
    wheel = np.zeros((n, 3, 4))  # per wheel: max |TF_i|, |TV_i|, |SD_i| (SPEC §3 sums them)
    for k in range(steps):
        t = k * dt
        r = h * (t >= delays - 1e-12)
        x = np.einsum("nij,nj->ni", Phi, x) + np.einsum("nij,j->ni", Gam, r)
        q, qd = x[:, :8], x[:, 8:]
        acc = np.einsum("nij,nj->ni", A[:, 8:, :], x) + (B[8:] @ r)[None, :]
        u = np.stack([q[:, 0] + l * q[:, 1] + s * q[:, 2] for l, s in POINTS], axis=1)
        now = np.stack([np.abs(KT * (r[None, :] - q[:, 3:7])), np.abs(qd[:, 3:7]), np.abs(u - q[:, 3:7])], axis=1)
        wheel = np.maximum(wheel, now)
        peaks[:, :3] = np.maximum(peaks[:, :3], np.abs(np.column_stack([acc[:, 7], acc[:, 1], acc[:, 2]])))
    peaks[:, 3:] = wheel.sum(axis=2)
    return peaks
