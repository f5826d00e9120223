// The controller's per-vehicle calls into libsumo, made in one loop per step.
//
// Called from Python, each libsumo call pays its SWIG wrapper: the argument's conversion to
// a std::string, the call's frame and the result's boxing.  That is about half of a
// getSpeed's 0.23 us at 1,000 vehicles, more than the controller's own arithmetic.  Here
// the loop is C++, and each call goes straight to libsumo's C++ function, with the same
// arguments in the same order as the Python loop would make (so the same results, bit for
// bit).
//
// The functions are not linked: sumo_calls.py looks them up in the _libsumo.so Python has
// loaded (by their C++ names, those of the libsumo version pyproject.toml pins) and hands
// their addresses to bind().  Making that library's symbols global instead would let them
// stand in for other libraries' (shapely's GEOS crashed so).  A name not found there means
// no bind(), and the controller makes the calls from Python.

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <cstdint>
#include <exception>
#include <string>

#if !defined(_GLIBCXX_USE_CXX11_ABI) || !_GLIBCXX_USE_CXX11_ABI
#error "libsumo's functions take the C++11 std::string: build with -D_GLIBCXX_USE_CXX11_ABI=1"
#endif

namespace {

// libsumo's functions, as bind() was given them (libsumo::Vehicle's static members)
struct Functions {
    double (*getSpeed)(const std::string&);
    int (*getRouteIndex)(const std::string&);
    std::string (*getLaneID)(const std::string&);
    double (*getLanePosition)(const std::string&);
    void (*setSpeed)(const std::string&, double);
    void (*setSpeedFactor)(const std::string&, double);
};
Functions sumo{};
bool bound = false;

bool check_bound() {
    if (!bound) PyErr_SetString(PyExc_RuntimeError, "_sumo_calls: bind() libsumo's functions first");
    return bound;
}

// A buffer argument of the given item format ('d' double, 'q' int64) and size.
class Buffer {
public:
    Buffer() : ok_(false) {}
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer() {
        if (ok_) PyBuffer_Release(&view_);
    }
    bool take(PyObject* obj, const char* name, char kind, bool writable) {
        int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
        if (PyObject_GetBuffer(obj, &view_, flags) != 0) return false;
        ok_ = true;
        const char* f = view_.format ? view_.format : "B";
        if (*f == '<' || *f == '=' || *f == '@') ++f;
        bool same = (kind == 'd') ? (f[0] == 'd' && f[1] == '\0')
                                  : ((f[0] == 'q' || f[0] == 'l') && f[1] == '\0' &&
                                     view_.itemsize == 8);
        if (!same || view_.ndim != 1) {
            PyErr_Format(PyExc_TypeError, "%s: a 1-d contiguous array of %s", name,
                         kind == 'd' ? "float64" : "int64");
            return false;
        }
        return true;
    }
    Py_ssize_t size() const { return view_.shape ? view_.shape[0] : 0; }
    void* data() const { return view_.buf; }

private:
    Py_buffer view_;
    bool ok_;
};

// The vehicle ids: a list of str, each read as UTF-8 (for an ASCII str, its own bytes).
class Ids {
public:
    explicit Ids(PyObject* list) : list_(list) {}
    bool check() const {
        if (!PyList_Check(list_)) {
            PyErr_SetString(PyExc_TypeError, "ids: a list of str");
            return false;
        }
        return true;
    }
    Py_ssize_t size() const { return PyList_GET_SIZE(list_); }
    // id ``i`` into ``out`` (its capacity is reused from one vehicle to the next)
    bool get(Py_ssize_t i, std::string& out) const {
        Py_ssize_t len;
        const char* c = PyUnicode_AsUTF8AndSize(PyList_GET_ITEM(list_, i), &len);
        if (c == nullptr) return false;
        out.assign(c, static_cast<size_t>(len));
        return true;
    }

private:
    PyObject* list_;
};

PyObject* fail(const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
    return nullptr;
}

bool rows_in_range(const int64_t* rows, Py_ssize_t m, Py_ssize_t n) {
    for (Py_ssize_t k = 0; k < m; ++k) {
        if (rows[k] < 0 || rows[k] >= n) {
            PyErr_Format(PyExc_IndexError, "rows: %lld is not a row of %zd ids",
                         static_cast<long long>(rows[k]), n);
            return false;
        }
    }
    return true;
}

// get_speeds(ids, out): out[i] = getSpeed(ids[i]) for every id
PyObject* get_speeds(PyObject*, PyObject* args) {
    if (!check_bound()) return nullptr;
    PyObject *ids_obj, *out_obj;
    if (!PyArg_ParseTuple(args, "OO", &ids_obj, &out_obj)) return nullptr;
    Ids ids(ids_obj);
    Buffer out;
    if (!ids.check() || !out.take(out_obj, "out", 'd', true)) return nullptr;
    const Py_ssize_t n = ids.size();
    if (out.size() != n) {
        PyErr_Format(PyExc_ValueError, "out: %zd values for %zd ids", out.size(), n);
        return nullptr;
    }
    double* o = static_cast<double*>(out.data());
    std::string id;
    try {
        for (Py_ssize_t i = 0; i < n; ++i) {
            if (!ids.get(i, id)) return nullptr;
            o[i] = sumo.getSpeed(id);
        }
    } catch (const std::exception& e) {
        return fail(e);
    }
    Py_RETURN_NONE;
}

// The arguments (ids, rows, array) of a call on the vehicles ids[rows[k]]: array holds a
// value per row (of kind 'd' or 'q'; the call writes it where writable)
struct RowArgs {
    Ids ids{nullptr};
    Buffer rows, array;
    Py_ssize_t m = 0;
    const int64_t* r = nullptr;

    bool parse(PyObject* args, const char* name, char kind, bool writable) {
        PyObject *ids_obj, *rows_obj, *array_obj;
        if (!check_bound() || !PyArg_ParseTuple(args, "OOO", &ids_obj, &rows_obj, &array_obj))
            return false;
        ids = Ids(ids_obj);
        if (!ids.check() || !rows.take(rows_obj, "rows", 'q', false) ||
            !array.take(array_obj, name, kind, writable))
            return false;
        m = rows.size();
        if (array.size() != m) {
            PyErr_Format(PyExc_ValueError, "%s: %zd values for %zd rows", name, array.size(), m);
            return false;
        }
        r = static_cast<const int64_t*>(rows.data());
        return rows_in_range(r, m, ids.size());
    }
};

// get_route_indices(ids, rows, out): out[k] = getRouteIndex(ids[rows[k]])
PyObject* get_route_indices(PyObject*, PyObject* args) {
    RowArgs a;
    if (!a.parse(args, "out", 'q', true)) return nullptr;
    int64_t* o = static_cast<int64_t*>(a.array.data());
    std::string id;
    try {
        for (Py_ssize_t k = 0; k < a.m; ++k) {
            if (!a.ids.get(a.r[k], id)) return nullptr;
            o[k] = sumo.getRouteIndex(id);
        }
    } catch (const std::exception& e) {
        return fail(e);
    }
    Py_RETURN_NONE;
}

// get_lanes(ids, rows, pos_out): [getLaneID(ids[rows[k]]) for k], pos_out[k] =
// getLanePosition(ids[rows[k]]), the two calls of a vehicle one after the other
PyObject* get_lanes(PyObject*, PyObject* args) {
    RowArgs a;
    if (!a.parse(args, "pos_out", 'd', true)) return nullptr;
    double* pos = static_cast<double*>(a.array.data());
    PyObject* lanes = PyList_New(a.m);
    if (lanes == nullptr) return nullptr;
    std::string id;
    try {
        for (Py_ssize_t k = 0; k < a.m; ++k) {
            if (!a.ids.get(a.r[k], id)) {
                Py_DECREF(lanes);
                return nullptr;
            }
            const std::string lane = sumo.getLaneID(id);
            PyObject* s = PyUnicode_FromStringAndSize(lane.data(),
                                                      static_cast<Py_ssize_t>(lane.size()));
            if (s == nullptr) {
                Py_DECREF(lanes);
                return nullptr;
            }
            PyList_SET_ITEM(lanes, k, s);
            pos[k] = sumo.getLanePosition(id);
        }
    } catch (const std::exception& e) {
        Py_DECREF(lanes);
        return fail(e);
    }
    return lanes;
}

// set(ids, rows, values): setter(ids[rows[k]], values[k]), in the order of rows
template <void (*Functions::*setter)(const std::string&, double)>
PyObject* set_each(PyObject*, PyObject* args) {
    RowArgs a;
    if (!a.parse(args, "values", 'd', false)) return nullptr;
    const double* v = static_cast<const double*>(a.array.data());
    std::string id;
    try {
        for (Py_ssize_t k = 0; k < a.m; ++k) {
            if (!a.ids.get(a.r[k], id)) return nullptr;
            (sumo.*setter)(id, v[k]);
        }
    } catch (const std::exception& e) {
        return fail(e);
    }
    Py_RETURN_NONE;
}

template <typename F>
bool address(PyObject* obj, const char* name, F& out) {
    const unsigned long long a = PyLong_AsUnsignedLongLong(obj);
    if (PyErr_Occurred()) return false;
    if (a == 0) {
        PyErr_Format(PyExc_ValueError, "bind: no address for %s", name);
        return false;
    }
    out = reinterpret_cast<F>(static_cast<uintptr_t>(a));
    return true;
}

// bind(getSpeed, getRouteIndex, getLaneID, getLanePosition, setSpeed, setSpeedFactor): the
// addresses of libsumo::Vehicle's functions in the libsumo loaded
PyObject* bind(PyObject*, PyObject* args) {
    PyObject* a[6];
    if (!PyArg_ParseTuple(args, "OOOOOO", &a[0], &a[1], &a[2], &a[3], &a[4], &a[5]))
        return nullptr;
    Functions f{};
    if (!address(a[0], "getSpeed", f.getSpeed) ||
        !address(a[1], "getRouteIndex", f.getRouteIndex) ||
        !address(a[2], "getLaneID", f.getLaneID) ||
        !address(a[3], "getLanePosition", f.getLanePosition) ||
        !address(a[4], "setSpeed", f.setSpeed) ||
        !address(a[5], "setSpeedFactor", f.setSpeedFactor))
        return nullptr;
    sumo = f;
    bound = true;
    Py_RETURN_NONE;
}

PyMethodDef methods[] = {
    {"bind", bind, METH_VARARGS,
     "bind(getSpeed, getRouteIndex, getLaneID, getLanePosition, setSpeed, setSpeedFactor): "
     "the addresses of libsumo::Vehicle's functions"},
    {"get_speeds", get_speeds, METH_VARARGS,
     "get_speeds(ids, out): out[i] = vehicle.getSpeed(ids[i])"},
    {"get_route_indices", get_route_indices, METH_VARARGS,
     "get_route_indices(ids, rows, out): out[k] = vehicle.getRouteIndex(ids[rows[k]])"},
    {"get_lanes", get_lanes, METH_VARARGS,
     "get_lanes(ids, rows, pos_out): the lane of each vehicle ids[rows[k]] (a list), and "
     "pos_out[k] its position on it"},
    {"set_speeds", set_each<&Functions::setSpeed>, METH_VARARGS,
     "set_speeds(ids, rows, values): vehicle.setSpeed(ids[rows[k]], values[k])"},
    {"set_speed_factors", set_each<&Functions::setSpeedFactor>, METH_VARARGS,
     "set_speed_factors(ids, rows, values): vehicle.setSpeedFactor(ids[rows[k]], values[k])"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sumo_calls",
                      "The controller's per-vehicle libsumo calls, one C++ loop a step.", -1,
                      methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__sumo_calls() { return PyModule_Create(&module); }
