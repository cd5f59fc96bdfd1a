#!/usr/bin/python3
"""An independent calculation of a rotor in forward flight: the reference of
tests/model/rotor_forward_flight_test.cpp (RotorForwardFlight.*), written without Helix's code.

    forward_flight_rotor.py --write FILE   compute and write the reference (JSON)
    forward_flight_rotor.py --check FILE   compute and compare with FILE (relative 1e-6), exit 1 on a difference
    forward_flight_rotor.py --print U [thin|unwrapped|wrapped|classical] [first]
                                           the same case at hub speed U m/s, printed; with a reverse-flow
                                           treatment (below; thin is the reference's); first: the flapping
                                           held to its first harmonic, as a multiblade rotor's

The rotor: Helisim's SA330 Puma (Padfield, "Helicopter Flight Dynamics", 2nd ed., Table 4A.1; as
config/validation/puma_helisim.xml): 4 rigid blades on a centre-spring flap hinge, rigid in lag and pitch,
clockwise seen from above. The hub translates at (u, 0, w) in hub axes with no gravity; a uniform
induced velocity is held fixed (it does not respond to thrust). The hub axes may also turn at a yaw rate r
about the shaft, the hub's velocity fixed in them and its acceleration held at zero: the partial derivative
in r of a linear model, whose body acceleration v_dot cancels the r z x (u, 0, w) of a steady turn
(docs/validation.md). The blades then spin at Omega + r relative to the air and to inertial space, while
their azimuth, and so the period of the flapping, advances at Omega relative to the hub. Every element sees
its exact 3-D velocity; strip theory with the radial component dropped; a symmetric thin aerofoil in
reverse flow (alpha = theta - atan(U_P / U_T), "thin"). The alternatives for the reverse-flow elements (U_T < 0), to
see how much a result depends on them: "unwrapped", alpha = theta - atan2(U_P, U_T) with the linear lift
law (|alpha| near pi); "wrapped", the same angle wrapped to [-pi, pi); "classical", the linear theory's
integrands over the whole disc with reverse flow left uncorrected: the normal force a (theta U_T^2 -
U_P U_T) - cd U_P U_T and the force against the rotation a (theta U_T U_P - U_P^2) + cd U_T^2, times
rho/2 c ds (the analytic rotor models' form, e.g. Padfield 2nd ed. §3.2.1), cd the thin section's.

Hub axes x forward, y starboard, z down, up = -z. Clockwise from above: the rotor's angular velocity is
+Omega z, +(Omega + r) z with the yaw rate. Azimuth psi from the tail in the direction of rotation: span
direction e_r = (-cos psi, -sin psi, 0) (at psi = 90 deg the blade points to port, the advancing side).
Flap beta up:
    e_b = cos b e_r + sin b up,  hinge axis e_h = e_r x up,  blade normal n = -sin b e_r + cos b up,
    chordwise e_t = unit(z x e_b);  w = (Omega + r) z + b' e_h,  alpha_w = b'' e_h + b' (Omega + r) z x e_h,
    with b' = Omega d b / d psi.
Element at s e_b: v = V_hub + s w x e_b; air relative to it U = v_i z - v; U_T = -U.e_t, U_P = -U.n;
lift along (U_T n - U_P e_t)/|U|, drag along -(U_T e_t + U_P n)/|U|, dF = rho/2 c |U|^2 (cl l + cd d) ds.
Flap (Euler's equation of a slender rod about the hub centre, an inertial point; I_O = I (1 - e_b e_b^T)):
    I b'' = e_h.M_aero - K b - I (w.e_b) e_h.(e_b x w)
Loads on the hub (Newton-Euler reaction of the hinge, all blades, mean over a revolution):
    F = F_aero - S (alpha_w x e_b + w x (w x e_b)),  M = M_aero - (I_O alpha_w + I (w.e_b) e_b x w).
The periodic flapping by harmonic balance (spectral collocation over one revolution). Outputs in hub axes:
flap harmonics beta = b0 + b1c cos psi + b1s sin psi, mean force (X, Y, Z) and moment (L, M, N) about the
hub centre, and their central-difference derivatives in theta_0 (per rad), in w (per m/s) and in the yaw
rate r (per rad/s); the file's "first_harmonic" holds the same with the flapping held to its first harmonic
(a multiblade rotor's), and "first_harmonic_wrapped" that with the "wrapped" section angle (the linear lift law at every angle).
"""
import json
import sys

import numpy as np
from scipy.optimize import root

DEG = np.pi / 180.0
ROTOR = dict(R=7.5, Omega=27.0, N=4, chord=0.5401, twist=-0.14, a=5.73, cd0=0.008, cd2=0.0729,
             I=1280.0, S=256.0, K=48149.0, rho=1.225, v_i=2.102)
CASE = dict(u=30.0, w=0.0, theta_0_deg=13.915, theta_1c_deg=1.309, theta_1s_deg=-1.876,
            d_theta_0_deg=0.25, d_w=0.5, d_r=0.05, elements=80, collocation=128)
UP = np.array([0.0, 0.0, -1.0])
Z = np.array([0.0, 0.0, 1.0])


def dot(a, b):
    return np.einsum('...i,...i->...', a, b)


def rotor_loads(u, w, th0, th1c, th1s, elements, psi, beta, beta_rate, full=False, reverse='thin',
                beta_acc=None, yaw=0.0):
    """Flap acceleration at each psi (beta, beta_rate: one blade's flap angle and d beta / dt there) with the
    hub axes yawing at the rate yaw; with full, also the hub force and moment of that blade, with the flap
    acceleration beta_acc when given (a prescribed motion) or else the flap equation's."""
    p = ROTOR
    Om = (p['Omega'] + yaw) * Z
    cp, sp = np.cos(psi), np.sin(psi)
    e_r = np.stack([-cp, -sp, np.zeros_like(psi)], -1)
    e_h = np.cross(e_r, UP)
    sb, cb = np.sin(beta), np.cos(beta)
    e_b = cb[:, None] * e_r + sb[:, None] * UP
    n = -sb[:, None] * e_r + cb[:, None] * UP
    e_t = np.cross(Om, e_b)
    e_t /= np.linalg.norm(e_t, axis=-1)[:, None]
    omega = Om + beta_rate[:, None] * e_h
    ds = p['R'] / elements
    s = (np.arange(elements) + 0.5) * ds
    v = np.array([u, 0.0, w]) + s[None, :, None] * np.cross(omega, e_b)[:, None, :]
    U = p['v_i'] * Z - v
    UT = -dot(U, e_t[:, None, :])
    UP_ = -dot(U, n[:, None, :])
    theta = (th0 + th1c * cp + th1s * sp)[:, None] + p['twist'] * s[None, :] / p['R']
    if reverse in ('thin', 'classical'):
        alpha = theta - np.arctan(UP_ / UT)
    elif reverse == 'unwrapped':
        alpha = theta - np.arctan2(UP_, UT)
    else:
        alpha = (theta - np.arctan2(UP_, UT) + np.pi) % (2.0 * np.pi) - np.pi
    W2 = UT ** 2 + UP_ ** 2
    W = np.sqrt(W2)
    q = 0.5 * p['rho'] * p['chord'] * W2 * ds
    cl, cd = p['a'] * alpha, p['cd0'] + p['cd2'] * alpha ** 2
    if reverse == 'classical':
        k = 0.5 * p['rho'] * p['chord'] * ds
        fn = k * (p['a'] * (theta * UT ** 2 - UP_ * UT) - cd * UP_ * UT)
        ft = -k * (p['a'] * (theta * UT * UP_ - UP_ ** 2) + cd * UT ** 2)
    else:
        fn = q * (cl * UT - cd * UP_) / W
        ft = q * (-cl * UP_ - cd * UT) / W
    F_aero = fn.sum(1)[:, None] * n + ft.sum(1)[:, None] * e_t
    M_aero = np.cross(e_b, (fn * s).sum(1)[:, None] * n + (ft * s).sum(1)[:, None] * e_t)
    I, S, K = p['I'], p['S'], p['K']
    wb = dot(omega, e_b)
    bdd = (dot(M_aero, e_h) - K * beta - I * wb * dot(e_h, np.cross(e_b, omega))) / I
    if not full:
        return bdd
    acc = bdd if beta_acc is None else beta_acc
    alpha_w = acc[:, None] * e_h + beta_rate[:, None] * np.cross(Om, e_h)
    F = F_aero - S * (np.cross(alpha_w, e_b) + np.cross(omega, np.cross(omega, e_b)))
    M_inertia = -I * (alpha_w - dot(alpha_w, e_b)[:, None] * e_b + wb[:, None] * np.cross(e_b, omega))
    M = M_aero + M_inertia
    # The hub moment is the spring's (K b e_h) plus the lag moment (along n: the blade is rigid in lag),
    # whose inertial part is the Coriolis moment of the flapping blade.
    parts = dict(spring=(K * beta)[:, None] * e_h, lag_inertia=dot(M_inertia, n)[:, None] * n)
    return F, M, parts


def periodic_state(u, w, th0, th1c, th1s, elements, nc, reverse='thin', first_harmonic=False, yaw=0.0):
    """Flap harmonics and mean hub loads of the periodic state, the hub axes yawing at the rate yaw. With
    first_harmonic the flapping is held to b0 + b1c cos psi + b1s sin psi (the multiblade rotor's) and only
    the flap equation's mean and first harmonics are balanced."""
    Om = ROTOR['Omega']
    psi = np.arange(nc) * 2.0 * np.pi / nc
    k = np.fft.fftfreq(nc, 1.0 / nc)
    k[nc // 2] = 0.0
    d1 = lambda x: np.real(np.fft.ifft(1j * k * np.fft.fft(x)))
    d2 = lambda x: np.real(np.fft.ifft(-(k ** 2) * np.fft.fft(x)))
    c, s = np.cos(psi), np.sin(psi)
    if first_harmonic:
        motion = lambda x: x[0] + x[1] * c + x[2] * s
        def residual(x):
            b = motion(x)
            r = d2(b) - rotor_loads(u, w, th0, th1c, th1s, elements, psi, b, Om * d1(b), reverse=reverse,
                                    yaw=yaw) / Om ** 2
            return np.array([r.mean(), 2.0 * np.mean(r * c), 2.0 * np.mean(r * s)])
        x0 = np.array([0.07, 0.0, 0.0])
    else:
        motion = lambda x: x
        residual = lambda b: d2(b) - rotor_loads(u, w, th0, th1c, th1s, elements, psi, b, Om * d1(b),
                                                 reverse=reverse, yaw=yaw) / Om ** 2
        x0 = np.full(nc, 0.07)
    sol = root(residual, x0, method='hybr', tol=1e-14)
    if np.abs(residual(sol.x)).max() > 1e-10:
        sys.exit('forward_flight_rotor.py: harmonic balance did not converge (residual %g)' % np.abs(residual(sol.x)).max())
    b = motion(sol.x)
    F, M, parts = rotor_loads(u, w, th0, th1c, th1s, elements, psi, b, Om * d1(b), full=True, reverse=reverse,
                              beta_acc=Om ** 2 * d2(b), yaw=yaw)
    N = ROTOR['N']
    split = dict(L_spring=N * parts['spring'][:, 0].mean(), L_lag_inertia=N * parts['lag_inertia'][:, 0].mean())
    return dict(beta_0=b.mean(), beta_1c=2.0 * np.mean(b * np.cos(psi)), beta_1s=2.0 * np.mean(b * np.sin(psi)),
                X=N * F[:, 0].mean(), Y=N * F[:, 1].mean(), Z=N * F[:, 2].mean(),
                L=N * M[:, 0].mean(), M=N * M[:, 1].mean(), N=N * M[:, 2].mean()), split


def reference(u=CASE['u'], reverse='thin', first_harmonic=False):
    c = CASE
    th = lambda d0: (c['theta_0_deg'] * DEG + d0, c['theta_1c_deg'] * DEG, c['theta_1s_deg'] * DEG)
    run = lambda d0=0.0, dw=0.0, dr=0.0: periodic_state(u, c['w'] + dw, *th(d0), c['elements'], c['collocation'],
                                                        reverse, first_harmonic, dr)
    (base, base_split) = run()
    h0, hw, hr = c['d_theta_0_deg'] * DEG, c['d_w'], c['d_r']
    (p0, p0s), (m0, m0s), (pw, pws), (mw, mws) = run(d0=h0), run(d0=-h0), run(dw=hw), run(dw=-hw)
    (pr, prs), (mr, mrs) = run(dr=hr), run(dr=-hr)
    ref = dict(source='tests/model/independent/forward_flight_rotor.py', rotor=ROTOR, case=CASE, base=base,
               per_theta_0={k: (p0[k] - m0[k]) / (2 * h0) for k in base},
               per_w={k: (pw[k] - mw[k]) / (2 * hw) for k in base},
               per_r={k: (pr[k] - mr[k]) / (2 * hr) for k in base})
    split = dict(per_theta_0={k: (p0s[k] - m0s[k]) / (2 * h0) for k in base_split},
                 per_w={k: (pws[k] - mws[k]) / (2 * hw) for k in base_split},
                 per_r={k: (prs[k] - mrs[k]) / (2 * hr) for k in base_split})
    return ref, split


def main():
    if len(sys.argv) in (3, 4, 5) and sys.argv[1] == '--print':
        reverse = sys.argv[3] if len(sys.argv) >= 4 else 'thin'
        first = len(sys.argv) == 5 and sys.argv[4] == 'first'
        if reverse not in ('thin', 'unwrapped', 'wrapped', 'classical') or (len(sys.argv) == 5 and not first):
            sys.exit(__doc__)
        ref, split = reference(float(sys.argv[2]), reverse, first)
        print('hub speed %s m/s, reverse flow %s (flap in rad; forces N, moments N m; per rad, per m/s, per rad/s)'
              % (sys.argv[2], reverse))
        for part in ('base', 'per_theta_0', 'per_w', 'per_r'):
            print('%-12s' % part + ' '.join('%s %.6g' % kv for kv in ref[part].items()))
        for part in ('per_theta_0', 'per_w', 'per_r'):
            sp = split[part]
            print('%s of the hub roll moment L: the spring %.6g, the lag moment %.6g (its Coriolis part %.6g)'
                  % (part, sp['L_spring'], ref[part]['L'] - sp['L_spring'], sp['L_lag_inertia']))
        return 0
    if len(sys.argv) != 3 or sys.argv[1] not in ('--write', '--check'):
        sys.exit(__doc__)
    ref, _ = reference()
    for key, reverse in (('first_harmonic', 'thin'), ('first_harmonic_wrapped', 'wrapped')):
        first, _ = reference(reverse=reverse, first_harmonic=True)
        ref[key] = {part: first[part] for part in ('base', 'per_theta_0', 'per_w', 'per_r')}
    if sys.argv[1] == '--write':
        with open(sys.argv[2], 'w', encoding='utf-8') as f:
            json.dump(ref, f, indent=1)
            f.write('\n')
        return 0
    with open(sys.argv[2], encoding='utf-8') as f:
        kept = json.load(f)
    bad = []
    for where, now, then in [('', ref, kept)] + [(key + '.', ref[key], kept.get(key, {}))
                                                 for key in ('first_harmonic', 'first_harmonic_wrapped')]:
        for part in ('base', 'per_theta_0', 'per_w', 'per_r'):
            if part not in then:
                bad.append('%s%s: missing from the file' % (where, part))
                continue
            for k, v in now[part].items():
                was = then[part][k]
                if abs(v - was) > 1e-6 * max(abs(was), 1e-3):
                    bad.append('%s%s.%s: computed %.9g, file %.9g' % (where, part, k, v, was))
    if kept['rotor'] != ref['rotor'] or kept['case'] != ref['case']:
        bad.append('the rotor or the case differ from the file')
    for line in bad:
        print('%s: %s' % (sys.argv[2], line))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
