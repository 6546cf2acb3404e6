# The DOM's boundary solvers (radiation.boundary_solver: GMRES, the default, and the plain
# fixed point; reference/radiation/dom_sweep.hpp): the reflecting slab against its exact
# discrete-angle solution, symmetry against the mirrored domain, black walls, the iteration
# limit and the scene key; and the OpenMP kernel against the reference with either solver.
granrad_add_test(test_dom_boundary_solver radiation/boundary_solver_test.cpp LABELS exact)
granrad_add_test(test_dom_gmres_equivalence equivalence/dom_gmres_equivalence_test.cpp LABELS equivalence)
