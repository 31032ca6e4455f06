"""Exact solutions for the validation plots (docs/numerics.md "Exact solutions"): Stoker's wet dam
break and Ritter's dry one. The C++ versions the tests use are tests/support/exact_solutions.*."""
import numpy as np

G = 9.81


def stoker_middle_state(hl, hr, g=G):
    """(h_m, u_m, c_m, s): the middle state and the shock speed, by bisection on c_m."""
    cl = np.sqrt(g * hl)
    low, high = np.sqrt(g * hr), cl
    for _ in range(200):
        cm = 0.5 * (low + high)
        hm = cm * cm / g
        residual = 2 * (cl - cm) - (hm - hr) * np.sqrt(g * (hm + hr) / (2 * hm * hr))
        if residual > 0:
            low = cm
        else:
            high = cm
    hm = cm * cm / g
    um = 2 * (cl - cm)
    return hm, um, cm, hm * um / (hm - hr)


def stoker(x, t, hl=1.0, hr=0.5, x0=1.0, g=G):
    """(depth, velocity) at positions x, time t > 0."""
    cl = np.sqrt(g * hl)
    hm, um, cm, s = stoker_middle_state(hl, hr, g)
    xi = (np.asarray(x) - x0) / t
    fan = (xi >= -cl) & (xi < um - cm)
    h = np.where(xi < -cl, hl, np.where(fan, (2 * cl - xi) ** 2 / (9 * g), np.where(xi < s, hm, hr)))
    u = np.where(xi < -cl, 0.0, np.where(fan, 2 * (cl + xi) / 3, np.where(xi < s, um, 0.0)))
    return h, u


def ritter(x, t, hl=1.0, x0=5.0, g=G):
    """(depth, velocity) of the dam break onto a dry bed."""
    cl = np.sqrt(g * hl)
    xi = (np.asarray(x) - x0) / t
    fan = (xi >= -cl) & (xi < 2 * cl)
    h = np.where(xi < -cl, hl, np.where(fan, (2 * cl - xi) ** 2 / (9 * g), 0.0))
    u = np.where(fan, 2 * (cl + xi) / 3, 0.0)
    return h, u
