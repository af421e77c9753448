"""Independent reference planners used to cross-check :mod:`rpnn.oracle` and the collision kernel.

Nothing here imports rpnn's geometry code, so agreement between these references and rpnn
is evidence, not a tautology.

* :mod:`.visgraph_slow` — exact, deliberately simple and slow (pure Python, exact rational
  arithmetic): full visibility graph over convex obstacle corners + Dijkstra. Small maps only.
* :mod:`.lattice` — approximate any-angle lattice search (numba) with a *conservative*
  collision test, so every path it returns is valid and its length is an upper bound of the
  exact optimum.
* :mod:`.rrt_star_slow` — a brute-force RRT* the compiled kernel must match sample for sample.
* :mod:`.grid_path_slow` — plain Dijkstra over grid cells, the least cost the compiled A* of
  the connectivity repair must reach.
* :mod:`.steering_slow` — Dubins and Reeds–Shepp lengths from another formulation (tangent
  lines and touching circles), plain Python.
* :mod:`.footprint_slow` — a footprint against the occupied cells by polygon separating axes,
  plain Python; the car benchmarks re-validate every returned path with it.
* :mod:`.car_rrt_slow` — a brute-force SE(2) RRT* the compiled car kernel must match sample
  for sample (it takes the compiled steering, checked on its own by ``steering_slow``).
"""
