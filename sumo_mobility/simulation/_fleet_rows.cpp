// The fleet's arrivals, in C++: the rows of the vehicles that arrived, and the fleet's rows
// dropped (its Python lists and dict, and its numpy blocks compacted in place).
//
// A step's arrivals are a handful of vehicles, so what these cost is not their work but how
// many pieces they take: right after SUMO's step every distinct piece of Python or numpy
// pays again for the caches SUMO emptied (bench/cold_after_step.py), and the Python way
// (fleet.py: a bisection per vehicle, numpy's array, a compiled loop for the blocks, the
// lists' deletions, each a piece) takes several.  These are one call each, with the
// Python way's results: the same rows, the same order, the same bytes in every block.
//
// Nothing here calls SUMO; the fleet uses it wherever it is built (setup.py, optional).

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace {

// bisect_left of the int x in the ascending list of ints ``serials``
bool bisect(PyObject* serials, long long x, Py_ssize_t& at) {
    Py_ssize_t lo = 0, hi = PyList_GET_SIZE(serials);
    while (lo < hi) {
        const Py_ssize_t mid = lo + (hi - lo) / 2;
        const long long s = PyLong_AsLongLong(PyList_GET_ITEM(serials, mid));
        if (s == -1 && PyErr_Occurred()) return false;
        if (s < x) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    at = lo;
    return true;
}

PyObject* list_of(const std::vector<Py_ssize_t>& rows) {
    PyObject* out = PyList_New(static_cast<Py_ssize_t>(rows.size()));
    if (out == nullptr) return nullptr;
    for (size_t k = 0; k < rows.size(); ++k) {
        PyObject* r = PyLong_FromSsize_t(rows[k]);
        if (r == nullptr) {
            Py_DECREF(out);
            return nullptr;
        }
        PyList_SET_ITEM(out, static_cast<Py_ssize_t>(k), r);
    }
    return out;
}

// rows_of(serial_of, serials, ids) -> the rows of ``ids`` (a sequence of str), sorted: the
// row of an id is where its serial (serial_of[id]) is in the ascending list ``serials``; an
// id not in serial_of is skipped
PyObject* rows_of(PyObject*, PyObject* args) {
    PyObject *serial_of, *serials, *ids_obj;
    if (!PyArg_ParseTuple(args, "O!O!O", &PyDict_Type, &serial_of, &PyList_Type, &serials,
                          &ids_obj))
        return nullptr;
    PyObject* ids = PySequence_Fast(ids_obj, "ids: a sequence of vehicle ids");
    if (ids == nullptr) return nullptr;
    const Py_ssize_t m = PySequence_Fast_GET_SIZE(ids);
    std::vector<Py_ssize_t> rows;
    rows.reserve(static_cast<size_t>(m));
    for (Py_ssize_t k = 0; k < m; ++k) {
        PyObject* serial = PyDict_GetItemWithError(serial_of, PySequence_Fast_GET_ITEM(ids, k));
        if (serial == nullptr) {
            if (PyErr_Occurred()) {
                Py_DECREF(ids);
                return nullptr;
            }
            continue;  // not in the fleet
        }
        const long long x = PyLong_AsLongLong(serial);
        Py_ssize_t at;
        if ((x == -1 && PyErr_Occurred()) || !bisect(serials, x, at)) {
            Py_DECREF(ids);
            return nullptr;
        }
        rows.push_back(at);
    }
    Py_DECREF(ids);
    std::sort(rows.begin(), rows.end());
    return list_of(rows);
}

// ``gone``, a list of rows, sorted and distinct, each one of the first n
bool read_gone(PyObject* obj, Py_ssize_t n, std::vector<Py_ssize_t>& gone) {
    const Py_ssize_t m = PyList_GET_SIZE(obj);
    gone.resize(static_cast<size_t>(m));
    for (Py_ssize_t k = 0; k < m; ++k) {
        const Py_ssize_t r = PyLong_AsSsize_t(PyList_GET_ITEM(obj, k));
        if (r == -1 && PyErr_Occurred()) return false;
        if (r < 0 || r >= n || (k > 0 && r <= gone[static_cast<size_t>(k) - 1])) {
            PyErr_Format(PyExc_ValueError,
                         "gone: rows sorted, distinct and below %zd, not %zd at position %zd",
                         n, r, k);
            return false;
        }
        gone[static_cast<size_t>(k)] = r;
    }
    return true;
}

// A 2-d block of the fleet, C-contiguous and writable, its vehicle axis (0 or 1) at least n
class Block {
public:
    Block() : ok_(false) {}
    Block(const Block&) = delete;
    Block& operator=(const Block&) = delete;
    ~Block() {
        if (ok_) PyBuffer_Release(&view_);
    }
    bool take(PyObject* obj, const char* name, int axis, Py_ssize_t n) {
        if (PyObject_GetBuffer(obj, &view_, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) != 0)
            return false;
        ok_ = true;
        if (view_.ndim != 2 || view_.shape[axis] < n) {
            PyErr_Format(PyExc_ValueError, "%s: a 2-d block with room for %zd vehicles", name,
                         n);
            return false;
        }
        axis_ = axis;
        return true;
    }
    // the rows between the gone ones slide down, in their order (at <= a: overlaps are safe)
    void slide(const std::vector<Py_ssize_t>& gone, Py_ssize_t n) {
        char* base = static_cast<char*>(view_.buf);
        const Py_ssize_t item = view_.itemsize;
        if (axis_ == 0) {  // a row per vehicle (the model states)
            slide_one(base, gone, n, item * view_.shape[1]);
        } else {  // a column per vehicle: each of the block's rows is a column of the fleet
            for (Py_ssize_t c = 0; c < view_.shape[0]; ++c)
                slide_one(base + c * view_.shape[1] * item, gone, n, item);
        }
    }

private:
    static void slide_one(char* base, const std::vector<Py_ssize_t>& gone, Py_ssize_t n,
                          Py_ssize_t width) {
        Py_ssize_t at = gone[0];
        for (size_t g = 0; g < gone.size(); ++g) {
            const Py_ssize_t a = gone[g] + 1;
            const Py_ssize_t b = g + 1 < gone.size() ? gone[g + 1] : n;
            if (b > a) {
                std::memmove(base + at * width, base + a * width,
                             static_cast<size_t>((b - a) * width));
                at += b - a;
            }
        }
    }

    Py_buffer view_;
    bool ok_;
    int axis_ = 0;
};

// the items of ``list`` at ``gone`` removed, the others keeping their order (one pass)
bool remove_items(PyObject* list, const std::vector<Py_ssize_t>& gone) {
    const Py_ssize_t n = PyList_GET_SIZE(list);
    Py_ssize_t at = gone[0];
    size_t g = 0;
    for (Py_ssize_t i = gone[0]; i < n; ++i) {
        PyObject* item = PyList_GET_ITEM(list, i);
        if (g < gone.size() && gone[g] == i) {
            ++g;
            Py_DECREF(item);
            continue;
        }
        PyList_SET_ITEM(list, at++, item);
    }
    for (Py_ssize_t i = at; i < n; ++i) {  // the tail's slots own nothing now: None, then cut
        Py_INCREF(Py_None);
        PyList_SET_ITEM(list, i, Py_None);
    }
    return PyList_SetSlice(list, at, n, nullptr) == 0;
}

// drop(ids, serials, serial_of, gone, n, z, columns): rows ``gone`` (a sorted list of
// distinct rows of the first n) leave the fleet: their ids leave serial_of, their items the
// lists ids and serials, and their rows the blocks, z (a row per vehicle) and each block of
// ``columns`` (a sequence of blocks of a column per vehicle); the others keep their order
PyObject* drop(PyObject*, PyObject* args) {
    PyObject *ids, *serials, *serial_of, *gone_obj, *z_obj, *columns_obj;
    Py_ssize_t n;
    if (!PyArg_ParseTuple(args, "O!O!O!O!nOO", &PyList_Type, &ids, &PyList_Type, &serials,
                          &PyDict_Type, &serial_of, &PyList_Type, &gone_obj, &n, &z_obj,
                          &columns_obj))
        return nullptr;
    if (PyList_GET_SIZE(ids) != n || PyList_GET_SIZE(serials) != n) {
        PyErr_Format(PyExc_ValueError, "ids and serials: %zd each, not %zd and %zd", n,
                     PyList_GET_SIZE(ids), PyList_GET_SIZE(serials));
        return nullptr;
    }
    std::vector<Py_ssize_t> gone;
    if (!read_gone(gone_obj, n, gone)) return nullptr;
    if (gone.empty()) Py_RETURN_NONE;
    PyObject* columns = PySequence_Fast(columns_obj, "columns: a sequence of blocks");
    if (columns == nullptr) return nullptr;
    const Py_ssize_t nb = PySequence_Fast_GET_SIZE(columns);
    std::vector<Block> blocks(static_cast<size_t>(nb) + 1);
    bool ok = blocks[0].take(z_obj, "z", 0, n);
    for (Py_ssize_t k = 0; ok && k < nb; ++k)
        ok = blocks[static_cast<size_t>(k) + 1].take(PySequence_Fast_GET_ITEM(columns, k),
                                                     "columns", 1, n);
    Py_DECREF(columns);
    if (!ok) return nullptr;
    for (Py_ssize_t r : gone) {  // every check passed: from here on, nothing is half done
        if (PyDict_DelItem(serial_of, PyList_GET_ITEM(ids, r)) != 0) return nullptr;
    }
    if (!remove_items(ids, gone) || !remove_items(serials, gone)) return nullptr;
    for (Block& b : blocks) b.slide(gone, n);
    Py_RETURN_NONE;
}

PyMethodDef methods[] = {
    {"rows_of", rows_of, METH_VARARGS,
     "rows_of(serial_of, serials, ids) -> the sorted rows of the ids in the fleet"},
    {"drop", drop, METH_VARARGS,
     "drop(ids, serials, serial_of, gone, n, z, columns): rows gone leave the fleet's lists, "
     "dict and blocks, the others keeping their order"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_fleet_rows",
                      "The fleet's arrivals: their rows, and the rows dropped, in C++.", -1,
                      methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__fleet_rows() { return PyModule_Create(&module); }
