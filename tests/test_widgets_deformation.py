"""The deformation sliders of lesson 10, driven from code as a drag would drive them.

The mesh the widget holds is compared with the deformation functions called directly, and the
figure is checked to change (and to come back) with the sliders.
"""

import numpy as np
import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

from geolab import bar, bend, signed_volume, stretch, taper, twist
from geolab.viz import widgets


@pytest.fixture(scope="module")
def mesh():
    return bar(size=(1.0, 1.0, 4.0), n=(2, 2, 8))


def test_each_slider_applies_its_deformation(mesh):
    V, F = mesh
    d = widgets.deformation_sliders(V, F)
    first = d.image_bytes()
    for name, f, value in [
        ("twist", twist, 0.7),
        ("bend", bend, 0.4),
        ("taper", taper, 0.3),
        ("stretch", stretch, 0.5),
    ]:
        d.set_amounts(**dict.fromkeys(d.sliders, 0.0))
        d.sliders[name].value = value
        np.testing.assert_allclose(
            d.V, f(V, value, "z", d.center), rtol=0, atol=1e-14, err_msg=name
        )
        assert d.image_bytes() != first, f"the figure did not change with {name}"
    d.reset.click()
    np.testing.assert_array_equal(d.V, V)


def test_composition_order_region_and_volume(mesh):
    V, F = mesh
    d = widgets.deformation_sliders(V, F)
    d.region.value = (0.0, 2.0)
    d.preserve_volume.value = True
    d.set_amounts(stretch=0.3, taper=0.1, twist=0.5, bend=0.6)
    c = d.center
    expected = bend(
        twist(taper(stretch(V, 0.3, "z", c, True), 0.1, "z", c), 0.5, "z", c),
        0.6,
        "z",
        c,
        region=(0.0, 2.0),
    )
    np.testing.assert_allclose(d.V, expected, rtol=0, atol=1e-14)
    # the region slider at its full range bends the whole, stretched, mesh
    d.region.value = (d.region.min, d.region.max)
    expected = bend(
        twist(taper(stretch(V, 0.3, "z", c, True), 0.1, "z", c), 0.5, "z", c), 0.6, "z", c
    )
    np.testing.assert_allclose(d.V, expected, rtol=0, atol=1e-14)
    d.set_amounts(taper=0.0, twist=0.0, bend=0.0)
    assert signed_volume(d.V, F) == pytest.approx(signed_volume(V, F), rel=1e-13)
    assert "stretch = 0.300" in d.status.value
    assert repr(d).startswith("DeformationSliders(")


def test_bad_arguments(mesh):
    V, F = mesh
    with pytest.raises(ValueError, match="^axis"):
        widgets.deformation_sliders(V, F, axis="w")
    with pytest.raises(ValueError, match="^ranges"):
        widgets.deformation_sliders(V, F, ranges={"squash": (0, 1)})
    with pytest.raises(ValueError, match="^F"):
        widgets.deformation_sliders(V, F + len(V))
    d = widgets.deformation_sliders(V, F)
    with pytest.raises(ValueError, match="unknown deformations"):
        d.set_amounts(squash=1.0)
