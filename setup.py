"""The compiled parts: the controller's per-vehicle libsumo calls in a C++ loop
(sumo_mobility/simulation/_sumo_calls.cpp; see sumo_calls.py), and the fleet's arrivals
(_fleet_rows.cpp; see fleet.py).  They are optional: where they can't be built (no C++
compiler) the install goes on, and the same work is done in Python, with the same results."""

from setuptools import Extension, setup

setup(ext_modules=[Extension(
    "sumo_mobility.simulation._sumo_calls",
    sources=["sumo_mobility/simulation/_sumo_calls.cpp"],
    language="c++",
    # libsumo's wheels take the C++11 std::string (their functions' names say __cxx11); the
    # odometers' arithmetic must round as numba's does, so no fused multiply-adds
    extra_compile_args=["-O2", "-std=c++17", "-D_GLIBCXX_USE_CXX11_ABI=1", "-ffp-contract=off"],
    optional=True,
), Extension(
    "sumo_mobility.simulation._fleet_rows",
    sources=["sumo_mobility/simulation/_fleet_rows.cpp"],
    language="c++",
    extra_compile_args=["-O2", "-std=c++17"],
    optional=True,
)])
