"""The syllabus's own worked examples, through the engine's functions (CONVENTIONS.md)."""
import numpy as np
import sympy as sp

from viewcalc import pipeline as pl

R = sp.Rational


def exact_equal(a, b) -> bool:
    a, b = np.asarray(a, dtype=object), np.asarray(b, dtype=object)
    return a.shape == b.shape and all(sp.simplify(x - y) == 0 for x, y in zip(a.flat, b.flat))


def test_section_3_3_ortho2d_and_viewport():
    # glViewport(0, 0, 600, 400); gluOrtho2D(-2.5, 2.5, -1.0, 3.0)
    wc_nc = pl.ortho2d(R(-5, 2), R(5, 2), R(-1), R(3))
    nc_dc = pl.viewport2d(0, 0, 600, 400)
    assert exact_equal(wc_nc, [[R(2, 5), 0, 0], [0, R(1, 2), R(-1, 2)], [0, 0, 1]])
    assert exact_equal(nc_dc, [[300, 0, 300], [0, 200, 200], [0, 0, 1]])
    assert exact_equal(pl.product(nc_dc, wc_nc), [[120, 0, 300], [0, 100, 100], [0, 0, 1]])
    nc = pl.transform(wc_nc, pl.vec([1, 1, 1]))
    assert exact_equal(nc, [R(2, 5), 0, 1])
    assert exact_equal(pl.transform(nc_dc, nc), [420, 200, 1])


def test_section_5_5_2_depth_equations_hold_symbolically():
    near, far = sp.symbols("near far", positive=True)
    s_z, t_z = pl.depth_cursus(near, far)
    assert sp.simplify(s_z - (near + far) / (near - far)) == 0
    assert sp.simplify(t_z + 2 * near * far / (near - far)) == 0
    # "interval [near, far] normaliseren naar [-1, +1]" with z = -near, -far and h = -z
    assert sp.simplify((s_z * near + t_z) / (-near) - (-1)) == 0
    assert sp.simplify((s_z * far + t_z) / (-far) - 1) == 0


def test_section_5_5_2_translation_scaling_product():
    near, far = sp.symbols("near far", positive=True)
    xmin, xmax, ymin, ymax = sp.symbols("xw_min xw_max yw_min yw_max", real=True)
    m_p = pl.perspective(-near, *pl.depth_cursus(near, far))
    t_n = pl.normalisation_translation(xmin, xmax, ymin, ymax)
    s_n = pl.normalisation_scaling(xmin, xmax, ymin, ymax)
    # the intermediate product printed in §5.5.2 ("eerst een translatie")
    assert exact_equal(pl.product(t_n, m_p), [
        [-near, 0, (xmax + xmin) / 2, 0], [0, -near, (ymax + ymin) / 2, 0],
        [0, 0, (near + far) / (near - far), -2 * near * far / (near - far)], [0, 0, -1, 0]])
    # and the final matrix ("en dan een schaling")
    assert exact_equal(pl.product(s_n, t_n, m_p), [
        [-2 * near / (xmax - xmin), 0, (xmax + xmin) / (xmax - xmin), 0],
        [0, -2 * near / (ymax - ymin), (ymax + ymin) / (ymax - ymin), 0],
        [0, 0, (near + far) / (near - far), -2 * near * far / (near - far)],
        [0, 0, -1, 0]])


def test_opengl_normalised_perspective_is_glfrustum_symbolically():
    near, far = sp.symbols("near far", positive=True)
    xmin, xmax, ymin, ymax = sp.symbols("xw_min xw_max yw_min yw_max", real=True)
    m = pl.product(pl.normalisation_scaling(xmin, xmax, ymin, ymax),
                   pl.normalisation_translation(xmin, xmax, ymin, ymax),
                   pl.perspective(near, *pl.depth_opengl(near, far)))
    assert exact_equal(m, pl.frustum(xmin, xmax, ymin, ymax, near, far))


def test_section_2_5_clip_plane():
    assert pl.clip_plane((0, 1, 0), (1, 0, 0), (0, 0, 1)) == (-1, -1, -1, 1)


def test_section_5_5_1_ortho_maps_the_box_onto_the_cube():
    near, far = sp.symbols("near far", positive=True)
    xmin, xmax, ymin, ymax = sp.symbols("xw_min xw_max yw_min yw_max", real=True)
    m = pl.ortho(xmin, xmax, ymin, ymax, near, far)
    for x, y, z, expected in ((xmin, ymin, -near, (-1, -1, -1)), (xmax, ymax, -far, (1, 1, 1))):
        out = pl.transform(m, pl.vec([x, y, z, 1]))
        assert exact_equal(out[:3], expected)
