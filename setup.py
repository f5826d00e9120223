"""The one compiled part: the controller's per-vehicle libsumo calls in a C++ loop
(sumo_mobility/simulation/_sumo_calls.cpp; see sumo_calls.py).  It is optional: where it
can't be built (no C++ compiler) the install goes on, and the calls are made from Python,
with the same results."""

from setuptools import Extension, setup

setup(ext_modules=[Extension(
    "sumo_mobility.simulation._sumo_calls",
    sources=["sumo_mobility/simulation/_sumo_calls.cpp"],
    language="c++",
    # libsumo's wheels take the C++11 std::string (their functions' names say __cxx11); the
    # odometers' arithmetic must round as numba's does, so no fused multiply-adds
    extra_compile_args=["-O2", "-std=c++17", "-D_GLIBCXX_USE_CXX11_ABI=1", "-ffp-contract=off"],
    optional=True,
)])
