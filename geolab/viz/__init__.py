"""The presentation layer: everything that draws.

* :mod:`geolab.viz.plot`: matplotlib figures (white face, the notes' notation);
* :mod:`geolab.viz.scene`: pyvista 3D scenes, rendered off screen for the saved pictures;
* :mod:`geolab.viz.widgets`: ipywidgets controls (sliders and draggable points).
* :mod:`geolab.viz.view3d`: the live three.js view (anywidget): picking, dragging, labels.

They take the mathematics' arrays (:mod:`geolab.splines`, :mod:`geolab.meshes`) and draw
them; the mathematics never imports this package. Importing ``geolab.viz`` itself loads
nothing: each subpackage is imported on its own and says which extra it needs if missing.
"""
