"""The Ferris wheel of the assignment's "Deel 2: complexe geometrie" (``viewcalc wheel``).

A model answer in the fixed-function style the course teaches: GLU quadrics
(§2.4.3), a clipping plane (§2.5), GLUT callbacks and a right-button menu
(§2.6), timer animation with double buffering (§2.7), lights and materials
(ch. 6), blending (§7.1), fog (§7.2), textures (§7.3), a Bézier tub with
``glMap2f``/``glEvalMesh2`` (§8.5.2) and a B-spline roof with
``gluNurbsSurface`` (§8.5.3).

Pure modules (no GL): :mod:`.state` (the scene as a dataclass), :mod:`.actions`
and :mod:`.keymap` (what the keys do, as data), :mod:`.animation` (when to redraw,
by how much time), :mod:`.materials`, :mod:`.lights`, :mod:`.geometry` (control
points, dimensions, layout), :mod:`.bezier` (the tub's surface evaluated once),
:mod:`.transforms` (the model matrices), :mod:`.camera` (projection and view
matrices, the fit of the window), :mod:`.textures` (procedural texels).  GL lives in
:mod:`.scene` (``Kermis.draw_kermis``: the scene into the current context),
:mod:`.nurbs` (GLU's NURBS tessellator, so display lists hold the roof's vertices),
:mod:`.still` (the frame's still part, kept in a framebuffer object), :mod:`.app`
(the callbacks), :mod:`.window` (GLUT) and :mod:`.offscreen` (OSMesa frames, PNG
files, a frame-serving process).
"""
