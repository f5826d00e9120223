// The controller's per-vehicle calls into libsumo, made in one loop per step.
//
// Called from Python, each libsumo call pays its SWIG wrapper: the argument's conversion to
// a std::string, the call's frame and the result's boxing.  That is about half of a
// getSpeed's 0.23 us at 1,000 vehicles, more than the controller's own arithmetic.  Here
// the loop is C++, and each call goes straight to libsumo's C++ function, with the same
// arguments as the calls from Python make (so the same results, bit for bit; commands in
// the same order).  The getters of a step are one pass over the vehicles (sense), which
// also does the little arithmetic and the lookups between them that four compiled loops
// and Python's lookups did (step_kernels.odometers, past_edge_end, moved_on, enter_edges;
// the calls from Python still use those): right after SUMO's step, every distinct piece
// of work pays again for the caches SUMO emptied, and one pass pays once.  Its arithmetic is theirs, operation for
// operation, with no fused multiply-adds (-ffp-contract=off), so the odometers round as
// numba's do.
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
#include <vector>

#if !defined(_GLIBCXX_USE_CXX11_ABI) || !_GLIBCXX_USE_CXX11_ABI
#error "libsumo's functions take the C++11 std::string: build with -D_GLIBCXX_USE_CXX11_ABI=1"
#endif

namespace {

using Strings = std::vector<std::string>;

// libsumo's functions, as bind() was given them (libsumo::Vehicle's static members), in
// bind()'s order
struct Functions {
    double (*getSpeed)(const std::string&);
    int (*getRouteIndex)(const std::string&);
    std::string (*getLaneID)(const std::string&);
    double (*getLanePosition)(const std::string&);
    void (*setSpeed)(const std::string&, double);
    void (*setSpeedFactor)(const std::string&, double);
    std::string (*getTypeID)(const std::string&);
    Strings (*getRoute)(const std::string&);
    double (*getSpeedFactor)(const std::string&);
};
constexpr int N_FUNCTIONS = 9;
Functions sumo{};
bool bound = false;

bool check_bound() {
    if (!bound) PyErr_SetString(PyExc_RuntimeError, "_sumo_calls: bind() libsumo's functions first");
    return bound;
}

// A buffer argument of the given item format ('d' double, 'q' int64, '?' bool), 1-d.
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
        bool same;
        const char* dtype;
        if (kind == 'd') {
            same = f[0] == 'd' && f[1] == '\0';
            dtype = "float64";
        } else if (kind == '?') {
            same = f[0] == '?' && f[1] == '\0' && view_.itemsize == 1;
            dtype = "bool";
        } else {
            same = (f[0] == 'q' || f[0] == 'l') && f[1] == '\0' && view_.itemsize == 8;
            dtype = "int64";
        }
        if (!same || view_.ndim != 1) {
            PyErr_Format(PyExc_TypeError, "%s: a 1-d contiguous array of %s", name, dtype);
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

// The vehicle table sense() reads and writes: a value per running vehicle in each column
struct Fleet {
    static constexpr int N = 8;
    Buffer v_prev, odo, end_odo, polling, corridors, route_index, edge, entry_odo;
    Py_ssize_t n = 0;

    bool take(PyObject* columns, Py_ssize_t n_ids) {
        Buffer* all[N] = {&v_prev, &odo, &end_odo, &polling, &corridors, &route_index, &edge,
                          &entry_odo};
        const char* names[N] = {"v_prev", "odo", "end_odo", "polling", "corridors",
                                "route_index", "edge", "entry_odo"};
        const char kinds[N] = {'d', 'd', 'd', '?', '?', 'q', 'q', 'd'};
        const bool writes[N] = {false, true, true, true, false, true, true, true};
        if (!PyTuple_Check(columns) || PyTuple_GET_SIZE(columns) != N) {
            PyErr_SetString(PyExc_TypeError, "columns: a tuple of the fleet's 8 columns");
            return false;
        }
        for (int k = 0; k < N; ++k) {
            if (!all[k]->take(PyTuple_GET_ITEM(columns, k), names[k], kinds[k], writes[k]))
                return false;
            if (all[k]->size() != n_ids) {
                PyErr_Format(PyExc_ValueError, "%s: %zd values for %zd ids", names[k],
                             all[k]->size(), n_ids);
                return false;
            }
        }
        n = n_ids;
        return true;
    }
};

// What sense() looks up to move a vehicle onto its next route edge (sumo_calls.Tracks):
// each vehicle's route as edge indices, each lane's edge and length, each edge's length
struct Tracks {
    PyObject *routes, *lane_edge, *lane_length, *edge_length;

    bool take(PyObject* obj) {
        if (!PyTuple_Check(obj) || PyTuple_GET_SIZE(obj) != 4) {
            PyErr_SetString(PyExc_TypeError, "tracks: (routes, lane_edge, lane_length, "
                                             "edge_length)");
            return false;
        }
        routes = PyTuple_GET_ITEM(obj, 0);
        lane_edge = PyTuple_GET_ITEM(obj, 1);
        lane_length = PyTuple_GET_ITEM(obj, 2);
        edge_length = PyTuple_GET_ITEM(obj, 3);
        if (!PyDict_Check(routes) || !PyDict_Check(lane_edge) || !PyDict_Check(lane_length) ||
            !PyList_Check(edge_length)) {
            PyErr_SetString(PyExc_TypeError, "tracks: three dicts and a list");
            return false;
        }
        return true;
    }
    // the edge index at route index r of vehicle ``id``'s route (-1 past its end)
    bool edge_at(PyObject* id, int64_t r, int64_t& edge) const {
        PyObject* route = PyDict_GetItemWithError(routes, id);
        if (route == nullptr) {
            if (!PyErr_Occurred()) PyErr_Format(PyExc_KeyError, "routes: no route for %R", id);
            return false;
        }
        if (!PyTuple_Check(route)) {
            PyErr_Format(PyExc_TypeError, "routes: %R's route is not a tuple", id);
            return false;
        }
        if (r >= PyTuple_GET_SIZE(route)) {
            edge = -1;
            return true;
        }
        edge = PyLong_AsLongLong(PyTuple_GET_ITEM(route, static_cast<Py_ssize_t>(r)));
        return !(edge == -1 && PyErr_Occurred());
    }
    // the lane's edge (-2 for a lane not in the network's table: an internal one, say)
    bool lane_edge_of(PyObject* lane, int64_t& edge) const {
        PyObject* e = PyDict_GetItemWithError(lane_edge, lane);
        if (e == nullptr) {
            edge = -2;
            return !PyErr_Occurred();
        }
        edge = PyLong_AsLongLong(e);
        return !(edge == -1 && PyErr_Occurred());
    }
    // the lane's length, or its edge's for a lane unknown [m]
    bool length_of(PyObject* lane, int64_t edge, double& length) const {
        PyObject* x = PyDict_GetItemWithError(lane_length, lane);
        if (x == nullptr) {
            if (PyErr_Occurred()) return false;
            if (edge < 0 || edge >= PyList_GET_SIZE(edge_length)) {
                PyErr_Format(PyExc_IndexError, "edge_length: no edge %lld",
                             static_cast<long long>(edge));
                return false;
            }
            x = PyList_GET_ITEM(edge_length, static_cast<Py_ssize_t>(edge));
        }
        length = PyFloat_AsDouble(x);
        return !(length == -1.0 && PyErr_Occurred());
    }
};

// sense's outputs: a value per vehicle (speeds, moved, odo0), and three lists of tuples
struct Sensed {
    Buffer speeds, moved, odo0;
    PyObject *crossed = nullptr, *entered = nullptr, *stale = nullptr;

    Sensed() = default;
    Sensed(const Sensed&) = delete;
    Sensed& operator=(const Sensed&) = delete;
    ~Sensed() {
        Py_XDECREF(crossed);
        Py_XDECREF(entered);
        Py_XDECREF(stale);
    }
    bool take(PyObject* const obj[3], Py_ssize_t n) {
        Buffer* all[3] = {&speeds, &moved, &odo0};
        const char* names[3] = {"speeds", "moved", "odo0"};
        for (int k = 0; k < 3; ++k) {
            if (!all[k]->take(obj[k], names[k], 'd', true)) return false;
            if (all[k]->size() < n) {
                PyErr_Format(PyExc_ValueError, "%s: room for %zd values, %zd vehicles",
                             names[k], all[k]->size(), n);
                return false;
            }
        }
        crossed = PyList_New(0);
        entered = PyList_New(0);
        stale = PyList_New(0);
        return crossed != nullptr && entered != nullptr && stale != nullptr;
    }
    // a tuple built by Py_BuildValue(format, ...) appended to ``list``
    template <typename... A>
    static bool add(PyObject* list, const char* format, A... values) {
        PyObject* t = Py_BuildValue(format, values...);
        if (t == nullptr) return false;
        const int r = PyList_Append(list, t);
        Py_DECREF(t);
        return r == 0;
    }
    PyObject* result() {  // (crossed, entered, stale), handed over
        PyObject* out = PyTuple_Pack(3, crossed, entered, stale);
        return out;
    }
};

// sense(ids, columns, dt, ballistic, tracks, speeds, moved, odo0) -> (crossed, entered, stale)
//
// Stages 2 and 3 up to the corridors' events, a vehicle at a time (the arithmetic of
// step_kernels.odometers, past_edge_end, moved_on and enter_edges, in their order);
// ``columns`` are the fleet's (v_prev, odo, end_odo, polling, corridors, route_index, edge,
// entry_odo), ``tracks`` the lookups of sumo_calls.Tracks:
// - speeds[i] = getSpeed; moved[i], the distance of SUMO's position update; odo0[i] the
//   odometer before; odo[i] advances by it;
// - past its edge's end, polling marks it, and on getting there a vehicle whose route runs a
//   corridor is listed in crossed as (row, route index, its edge's end) of the edge left;
// - then getRouteIndex; a vehicle that moved on to a next route index has its getLaneID and
//   getLanePosition.  Where its lane is on the edge its route known has there, it enters the
//   edge: its route_index, edge, entry_odo and end_odo (by the lane's length) are the new
//   edge's, polling ends, and one whose route runs a corridor is listed in entered as (row,
//   route index left, route index entered, entry odometer).  Where it is not, SUMO replaced
//   its route: stale lists it as (row, route index, lane, position), for the controller.
// Only getters are called, so the interleaving leaves every value as the Python calls,
// each kind in its own pass, give it.
PyObject* sense(PyObject*, PyObject* args) {
    PyObject *ids_obj, *columns, *tracks_obj, *out[3];
    double dt;
    int ballistic;
    if (!check_bound() || !PyArg_ParseTuple(args, "OOdpOOOO", &ids_obj, &columns, &dt,
                                            &ballistic, &tracks_obj, &out[0], &out[1], &out[2]))
        return nullptr;
    Ids ids(ids_obj);
    Fleet f;
    Tracks tracks;
    Sensed o;
    if (!ids.check() || !f.take(columns, ids.size()) || !tracks.take(tracks_obj) ||
        !o.take(out, ids.size()))
        return nullptr;
    const double* v_prev = static_cast<const double*>(f.v_prev.data());
    double* odo = static_cast<double*>(f.odo.data());
    double* end_odo = static_cast<double*>(f.end_odo.data());
    bool* polling = static_cast<bool*>(f.polling.data());
    const bool* corridors = static_cast<const bool*>(f.corridors.data());
    int64_t* route_index = static_cast<int64_t*>(f.route_index.data());
    int64_t* edge_col = static_cast<int64_t*>(f.edge.data());
    double* entry_odo = static_cast<double*>(f.entry_odo.data());
    double* speeds = static_cast<double*>(o.speeds.data());
    double* moved = static_cast<double*>(o.moved.data());
    double* odo0 = static_cast<double*>(o.odo0.data());
    std::string id;
    try {
        for (Py_ssize_t i = 0; i < f.n; ++i) {
            if (!ids.get(i, id)) return nullptr;
            const double v = sumo.getSpeed(id);
            const double d = (ballistic ? 0.5 * (v + v_prev[i]) : v) * dt;
            speeds[i] = v;
            moved[i] = d;
            odo0[i] = odo[i];
            odo[i] = odo[i] + d;
            if (!(odo[i] >= end_odo[i])) continue;
            if (!polling[i]) {
                polling[i] = true;
                if (corridors[i] && !Sensed::add(o.crossed, "(nLd)", i,
                                                 static_cast<long long>(route_index[i]),
                                                 end_odo[i]))
                    return nullptr;
            }
            const int64_t r = sumo.getRouteIndex(id);
            if (r == route_index[i] || r < 0) continue;
            const std::string lane_id = sumo.getLaneID(id);
            const double pos = sumo.getLanePosition(id);
            PyObject* lane = PyUnicode_FromStringAndSize(
                lane_id.data(), static_cast<Py_ssize_t>(lane_id.size()));
            if (lane == nullptr) return nullptr;
            PyObject* vid = PyList_GET_ITEM(ids_obj, i);
            int64_t edge, on_lane;
            double length = 0.0;
            bool ok = tracks.edge_at(vid, r, edge) && tracks.lane_edge_of(lane, on_lane);
            if (ok && on_lane == edge) {
                ok = tracks.length_of(lane, edge, length);
                if (ok) {
                    const double entry = odo[i] - pos;
                    const int64_t r0 = route_index[i];
                    route_index[i] = r;
                    edge_col[i] = edge;
                    entry_odo[i] = entry;
                    end_odo[i] = entry + length;
                    polling[i] = false;
                    if (corridors[i])
                        ok = Sensed::add(o.entered, "(nLLd)", i, static_cast<long long>(r0),
                                         static_cast<long long>(r), entry);
                }
            } else if (ok) {
                ok = Sensed::add(o.stale, "(nLOd)", i, static_cast<long long>(r), lane, pos);
            }
            Py_DECREF(lane);
            if (!ok) return nullptr;
        }
    } catch (const std::exception& e) {
        return fail(e);
    }
    return o.result();
}

// send(ids, rows, values, sent): setter(ids[rows[k]], values[k]) in the order of rows, each
// value noted in sent[rows[k]] once SUMO has taken it
template <void (*Functions::*setter)(const std::string&, double)>
PyObject* send(PyObject*, PyObject* args) {
    PyObject *ids_obj, *rows_obj, *values_obj, *sent_obj;
    if (!check_bound() ||
        !PyArg_ParseTuple(args, "OOOO", &ids_obj, &rows_obj, &values_obj, &sent_obj))
        return nullptr;
    Ids ids(ids_obj);
    Buffer rows, values, sent;
    if (!ids.check() || !rows.take(rows_obj, "rows", 'q', false) ||
        !values.take(values_obj, "values", 'd', false) || !sent.take(sent_obj, "sent", 'd', true))
        return nullptr;
    const Py_ssize_t m = rows.size();
    if (values.size() != m || sent.size() != ids.size()) {
        PyErr_Format(PyExc_ValueError, "values: %zd for %zd rows; sent: %zd for %zd ids",
                     values.size(), m, sent.size(), ids.size());
        return nullptr;
    }
    const int64_t* r = static_cast<const int64_t*>(rows.data());
    if (!rows_in_range(r, m, ids.size())) return nullptr;
    const double* v = static_cast<const double*>(values.data());
    double* noted = static_cast<double*>(sent.data());
    std::string id;
    try {
        for (Py_ssize_t k = 0; k < m; ++k) {
            if (!ids.get(r[k], id)) return nullptr;
            (sumo.*setter)(id, v[k]);
            noted[r[k]] = v[k];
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

// bind(getSpeed, getRouteIndex, getLaneID, getLanePosition, setSpeed, setSpeedFactor,
//      getTypeID, getRoute, getSpeedFactor): the addresses of libsumo::Vehicle's functions
// in the libsumo loaded
PyObject* bind(PyObject*, PyObject* args) {
    if (!PyTuple_Check(args) || PyTuple_GET_SIZE(args) != N_FUNCTIONS) {
        PyErr_Format(PyExc_TypeError, "bind: %d addresses", N_FUNCTIONS);
        return nullptr;
    }
    PyObject* a[N_FUNCTIONS];
    for (int k = 0; k < N_FUNCTIONS; ++k) a[k] = PyTuple_GET_ITEM(args, k);
    Functions f{};
    if (!address(a[0], "getSpeed", f.getSpeed) ||
        !address(a[1], "getRouteIndex", f.getRouteIndex) ||
        !address(a[2], "getLaneID", f.getLaneID) ||
        !address(a[3], "getLanePosition", f.getLanePosition) ||
        !address(a[4], "setSpeed", f.setSpeed) ||
        !address(a[5], "setSpeedFactor", f.setSpeedFactor) ||
        !address(a[6], "getTypeID", f.getTypeID) || !address(a[7], "getRoute", f.getRoute) ||
        !address(a[8], "getSpeedFactor", f.getSpeedFactor))
        return nullptr;
    sumo = f;
    bound = true;
    Py_RETURN_NONE;
}

PyObject* str_of(const std::string& s) {
    return PyUnicode_FromStringAndSize(s.data(), static_cast<Py_ssize_t>(s.size()));
}

// a tuple of str, as SWIG's bindings return a std::vector<std::string>
PyObject* tuple_of(const Strings& v) {
    PyObject* t = PyTuple_New(static_cast<Py_ssize_t>(v.size()));
    if (t == nullptr) return nullptr;
    for (size_t k = 0; k < v.size(); ++k) {
        PyObject* s = str_of(v[k]);
        if (s == nullptr) {
            Py_DECREF(t);
            return nullptr;
        }
        PyTuple_SET_ITEM(t, static_cast<Py_ssize_t>(k), s);
    }
    return t;
}

// departing(ids) -> a list of (getTypeID, getRoute, getRouteIndex, getLanePosition,
// getSpeed, getLaneID, getSpeedFactor) for each id: a departure's getters
PyObject* departing(PyObject*, PyObject* args) {
    PyObject* ids_obj;
    if (!check_bound() || !PyArg_ParseTuple(args, "O", &ids_obj)) return nullptr;
    PyObject* ids = PySequence_Fast(ids_obj, "ids: a sequence of str");
    if (ids == nullptr) return nullptr;
    const Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    PyObject* out = PyList_New(n);
    if (out == nullptr) {
        Py_DECREF(ids);
        return nullptr;
    }
    std::string id;
    bool ok = true;
    try {
        for (Py_ssize_t i = 0; ok && i < n; ++i) {
            Py_ssize_t len;
            const char* c = PyUnicode_AsUTF8AndSize(PySequence_Fast_GET_ITEM(ids, i), &len);
            if (c == nullptr) {
                ok = false;
                break;
            }
            id.assign(c, static_cast<size_t>(len));
            const std::string type = sumo.getTypeID(id);
            const Strings route = sumo.getRoute(id);
            const int ri = sumo.getRouteIndex(id);
            const double pos = sumo.getLanePosition(id);
            const double speed = sumo.getSpeed(id);
            const std::string lane = sumo.getLaneID(id);
            const double factor = sumo.getSpeedFactor(id);
            PyObject* edges = tuple_of(route);
            PyObject* row = edges == nullptr ? nullptr : Py_BuildValue(
                "(s#Nidds#d)", type.data(), static_cast<Py_ssize_t>(type.size()), edges, ri,
                pos, speed, lane.data(), static_cast<Py_ssize_t>(lane.size()), factor);
            ok = row != nullptr;
            if (ok) PyList_SET_ITEM(out, i, row);
        }
    } catch (const std::exception& e) {
        Py_DECREF(ids);
        Py_DECREF(out);
        return fail(e);
    }
    if (!ok) {
        Py_DECREF(ids);
        Py_DECREF(out);
        return nullptr;
    }
    Py_DECREF(ids);
    return out;
}

PyMethodDef methods[] = {
    {"bind", bind, METH_VARARGS,
     "bind(getSpeed, getRouteIndex, getLaneID, getLanePosition, setSpeed, setSpeedFactor, "
     "getTypeID, getRoute, getSpeedFactor): the addresses of libsumo::Vehicle's functions"},
    {"departing", departing, METH_VARARGS,
     "departing(ids) -> [(typeID, route, routeIndex, lanePosition, speed, laneID, "
     "speedFactor) of each id]"},
    {"get_speeds", get_speeds, METH_VARARGS,
     "get_speeds(ids, out): out[i] = vehicle.getSpeed(ids[i])"},
    {"sense", sense, METH_VARARGS,
     "sense(ids, columns, dt, ballistic, tracks, speeds, moved, odo0) -> (crossed, entered, "
     "stale): getSpeed of every vehicle, its odometer, and the next edge of those past their "
     "edge's end"},
    {"send_speeds", send<&Functions::setSpeed>, METH_VARARGS,
     "send_speeds(ids, rows, values, sent): vehicle.setSpeed(ids[rows[k]], values[k]), "
     "noted in sent[rows[k]]"},
    {"send_speed_factors", send<&Functions::setSpeedFactor>, METH_VARARGS,
     "send_speed_factors(ids, rows, values, sent): vehicle.setSpeedFactor(ids[rows[k]], "
     "values[k]), noted in sent[rows[k]]"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sumo_calls",
                      "The controller's per-vehicle libsumo calls, one C++ loop a step.", -1,
                      methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__sumo_calls() { return PyModule_Create(&module); }
