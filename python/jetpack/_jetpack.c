/* _jetpack: the library on numpy arrays (the Python package jetpack,
 * doc/python.md).  The calls and their options are the apps' (jp-eval,
 * jp-trim via apps/common/trimcli.c, jp-lin, jp-sweep, jp-sim, jp-fit), so that
 * the numbers are theirs bit for bit; the loops over points run in C with
 * the GIL released.  A Model is immutable once made (the library's model
 * is pure), so one may be shared by threads; a call that needs a changed
 * model (a wind) works on its own clone. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <numpy/arrayobject.h>

#include <gsl/gsl_errno.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "jetpack/jetpack.h"
#include "cli.h"
#include "numfmt.h"
#include "simcmd.h"
#include "trimcli.h"

#define DEG (M_PI / 180.0)

static PyObject *ModelError;

typedef struct {
    PyObject_HEAD
    struct jp_model *m;
    int nx, nu;
} ModelObject;

/* ---------------------------------------------------------------- helpers */

/* PyErr_Format with printf's conversions (%g), which Python's lacks */
__attribute__((format(printf, 2, 3))) static void err_printf(PyObject *exc, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    PyErr_SetString(exc, buf);
}

static PyObject *str_list(const char *const *s, int n)
{
    PyObject *l = PyList_New(n);
    if (!l)
        return NULL;
    for (int i = 0; i < n; i++) {
        PyObject *o = PyUnicode_DecodeUTF8(s[i], (Py_ssize_t)strlen(s[i]), "replace");
        if (!o) {
            Py_DECREF(l);
            return NULL;
        }
        PyList_SET_ITEM(l, i, o);
    }
    return l;
}

static PyObject *ustr(const char *s)
{
    return PyUnicode_DecodeUTF8(s, (Py_ssize_t)strlen(s), "replace");
}

/* a new C-contiguous double array of the given shape */
static PyArrayObject *new_array(int nd, const npy_intp *dims)
{
    return (PyArrayObject *)PyArray_SimpleNew(nd, (npy_intp *)dims, NPY_DOUBLE);
}

static PyObject *matrix(int rows, int cols, const double (*M)[JP_LIN_MAXN])
{
    const npy_intp d[2] = {rows, cols};
    PyArrayObject *a = new_array(2, d);
    if (!a)
        return NULL;
    double *p = PyArray_DATA(a);
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++)
            p[i * cols + j] = M[i][j];
    return (PyObject *)a;
}

static PyObject *kinds(int rows, int cols, const unsigned char (*K)[JP_LIN_MAXN])
{
    const npy_intp d[2] = {rows, cols};
    PyArrayObject *a = (PyArrayObject *)PyArray_SimpleNew(2, (npy_intp *)d, NPY_INT8);
    if (!a)
        return NULL;
    signed char *p = PyArray_DATA(a);
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++)
            p[i * cols + j] = (signed char)K[i][j];
    return (PyObject *)a;
}

static PyObject *vector(const double *v, int n)
{
    const npy_intp d[1] = {n};
    PyArrayObject *a = new_array(1, d);
    if (!a)
        return NULL;
    if (n)
        memcpy(PyArray_DATA(a), v, sizeof(double) * (size_t)n);
    return (PyObject *)a;
}

/* dict[key] = value, stealing value; -1 on error */
static int put(PyObject *d, const char *key, PyObject *v)
{
    if (!v)
        return -1;
    const int r = PyDict_SetItemString(d, key, v);
    Py_DECREF(v);
    return r;
}

static const char *shape_text(const npy_intp *dims, int nd, char *buf, size_t n)
{
    size_t k = (size_t)snprintf(buf, n, "(");
    for (int i = 0; i < nd && k < n; i++)
        k += (size_t)snprintf(buf + k, n - k, "%s%ld", i ? ", " : "", (long)dims[i]);
    if (k < n)
        snprintf(buf + k, n - k, nd == 1 ? ",)" : ")");
    return buf;
}

/* An argument as an aligned array of doubles (any strides): numbers of any
 * real kind are converted, anything else is a TypeError naming it. */
static PyArrayObject *as_doubles(PyObject *o, const char *name)
{
    if (PyArray_Check(o)) {
        PyArrayObject *a = (PyArrayObject *)o;
        if (PyArray_TYPE(a) == NPY_DOUBLE && PyArray_ISALIGNED(a)
            && PyArray_ISNOTSWAPPED(a)) {
            Py_INCREF(o);
            return a;
        }
    }
    PyArrayObject *a = (PyArrayObject *)PyArray_FromAny(o, NULL, 0, 0, 0, NULL);
    if (!a) {
        if (PyErr_ExceptionMatches(PyExc_ValueError) || PyErr_ExceptionMatches(PyExc_TypeError)) {
            PyErr_Clear();
            PyErr_Format(PyExc_TypeError, "%s: expected an array of numbers, got %.200s", name,
                         Py_TYPE(o)->tp_name);
        }
        return NULL;
    }
    const char k = PyArray_DESCR(a)->kind;
    if (k != 'b' && k != 'i' && k != 'u' && k != 'f') {
        PyErr_Format(PyExc_TypeError, "%s: expected an array of real numbers, got dtype %S",
                     name, (PyObject *)PyArray_DESCR(a));
        Py_DECREF(a);
        return NULL;
    }
    PyArrayObject *d = (PyArrayObject *)PyArray_FromAny(
        (PyObject *)a, PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
        NPY_ARRAY_ALIGNED | NPY_ARRAY_NOTSWAPPED | NPY_ARRAY_FORCECAST, NULL);
    Py_DECREF(a);
    return d;
}

/* A vector of n finite numbers (wind: 3), or None. */
static int small_vector(PyObject *o, const char *name, double *v, int n, int finite)
{
    PyArrayObject *a = as_doubles(o, name);
    if (!a)
        return -1;
    if (PyArray_NDIM(a) != 1 || PyArray_DIM(a, 0) != n) {
        char s[96];
        PyErr_Format(PyExc_ValueError, "%s: expected %d numbers, got an array of shape %s", name,
                     n, shape_text(PyArray_DIMS(a), PyArray_NDIM(a), s, sizeof s));
        Py_DECREF(a);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        v[i] = *(double *)PyArray_GETPTR1(a, i);
        if (finite && !isfinite(v[i])) {
            PyErr_Format(PyExc_ValueError, "%s: expected finite numbers, got %R at %d", name,
                         PyFloat_FromDouble(v[i]), i);
            Py_DECREF(a);
            return -1;
        }
    }
    Py_DECREF(a);
    return 0;
}

/* A 1-D array of finite numbers (a list of values), new reference to a
 * contiguous double array. */
static PyArrayObject *value_list(PyObject *o, const char *name)
{
    PyArrayObject *a = as_doubles(o, name);
    if (!a)
        return NULL;
    if (PyArray_NDIM(a) > 1) {
        char s[96];
        PyErr_Format(PyExc_ValueError, "%s: expected a number or a 1-D array, got shape %s", name,
                     shape_text(PyArray_DIMS(a), PyArray_NDIM(a), s, sizeof s));
        Py_DECREF(a);
        return NULL;
    }
    PyArrayObject *c = (PyArrayObject *)PyArray_FromAny(
        (PyObject *)a, PyArray_DescrFromType(NPY_DOUBLE), 0, 1,
        NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED | NPY_ARRAY_ENSURECOPY, NULL);
    Py_DECREF(a);
    if (!c)
        return NULL;
    if (PyArray_NDIM(c) == 0) {
        PyArrayObject *r = (PyArrayObject *)PyArray_Reshape(c, Py_BuildValue("(i)", 1));
        Py_DECREF(c);
        c = r;
        if (!c)
            return NULL;
    }
    const npy_intp n = PyArray_DIM(c, 0);
    const double *v = PyArray_DATA(c);
    if (n == 0) {
        PyErr_Format(PyExc_ValueError, "%s: expected at least one value, got none", name);
        Py_DECREF(c);
        return NULL;
    }
    for (npy_intp i = 0; i < n; i++)
        if (!isfinite(v[i])) {
            PyObject *f = PyFloat_FromDouble(v[i]);
            PyErr_Format(PyExc_ValueError, "%s: expected finite numbers, got %R at index %zd",
                         name, f, (Py_ssize_t)i);
            Py_XDECREF(f);
            Py_DECREF(c);
            return NULL;
        }
    return c;
}

/* ------------------------------------------------- broadcasting over points */

#define MAXOP 3
struct bcast {
    int nop;
    PyArrayObject *a[MAXOP];
    int last[MAXOP];        /* the length of the last axis */
    npy_intp lstride[MAXOP]; /* its stride */
    int nb;                 /* batch dimensions */
    npy_intp shape[NPY_MAXDIMS];
    npy_intp stride[MAXOP][NPY_MAXDIMS];
    npy_intp n;             /* points */
};

static void bcast_free(struct bcast *b)
{
    for (int k = 0; k < b->nop; k++)
        Py_XDECREF(b->a[k]);
    b->nop = 0;
}

/* Operands obj[k] of shape (..., last[k]) broadcast over their batch axes;
 * what[k] says what the last axis holds, for the messages. */
static int bcast_init(struct bcast *b, int nop, PyObject **obj, const char **name,
                      const int *last, const char **what)
{
    memset(b, 0, sizeof *b);
    for (int k = 0; k < nop; k++) {
        b->a[k] = as_doubles(obj[k], name[k]);
        b->nop = k + 1;
        if (!b->a[k])
            goto fail;
        PyArrayObject *a = b->a[k];
        const int nd = PyArray_NDIM(a);
        if (nd < 1 || PyArray_DIM(a, nd - 1) != last[k]) {
            char s[128];
            PyErr_Format(PyExc_ValueError, "%s: expected an array of shape (..., %d) (%s), got "
                         "shape %s", name[k], last[k], what[k],
                         shape_text(PyArray_DIMS(a), nd, s, sizeof s));
            goto fail;
        }
        b->last[k] = last[k];
        b->lstride[k] = PyArray_STRIDE(a, nd - 1);
        if (nd - 1 > b->nb)
            b->nb = nd - 1;
    }
    for (int i = 0; i < b->nb; i++)
        b->shape[i] = 1;
    for (int k = 0; k < nop; k++) {
        PyArrayObject *a = b->a[k];
        const int nd = PyArray_NDIM(a) - 1, off = b->nb - nd;
        for (int i = 0; i < nd; i++) {
            const npy_intp d = PyArray_DIM(a, i);
            if (d == b->shape[off + i] || d == 1)
                continue;
            if (b->shape[off + i] == 1) {
                b->shape[off + i] = d;
                continue;
            }
            char s1[128], s2[128];
            PyErr_Format(PyExc_ValueError, "%s and %s: the point shapes %s and %s do not "
                         "broadcast", name[0], name[k],
                         shape_text(PyArray_DIMS(b->a[0]), PyArray_NDIM(b->a[0]) - 1, s1, sizeof s1),
                         shape_text(PyArray_DIMS(a), nd, s2, sizeof s2));
            goto fail;
        }
    }
    for (int k = 0; k < nop; k++) {
        PyArrayObject *a = b->a[k];
        const int nd = PyArray_NDIM(a) - 1, off = b->nb - nd;
        for (int i = 0; i < b->nb; i++) {
            const int j = i - off;
            b->stride[k][i] = j >= 0 && PyArray_DIM(a, j) != 1 ? PyArray_STRIDE(a, j) : 0;
        }
    }
    b->n = 1;
    for (int i = 0; i < b->nb; i++)
        b->n *= b->shape[i];
    return 0;
fail:
    bcast_free(b);
    return -1;
}

/* iterates the points in C order: ptr[k] at the current point */
struct bcast_it {
    npy_intp idx[NPY_MAXDIMS];
    char *ptr[MAXOP];
};

static void it_begin(const struct bcast *b, struct bcast_it *it)
{
    memset(it->idx, 0, sizeof it->idx);
    for (int k = 0; k < b->nop; k++)
        it->ptr[k] = PyArray_BYTES(b->a[k]);
}

static void it_next(const struct bcast *b, struct bcast_it *it)
{
    for (int i = b->nb - 1; i >= 0; i--) {
        for (int k = 0; k < b->nop; k++)
            it->ptr[k] += b->stride[k][i];
        if (++it->idx[i] < b->shape[i])
            return;
        for (int k = 0; k < b->nop; k++)
            it->ptr[k] -= b->stride[k][i] * b->shape[i];
        it->idx[i] = 0;
    }
}

/* the values of operand k at the point: a pointer into the array where it
 * is contiguous, else gathered into buf */
static const double *it_get(const struct bcast *b, const struct bcast_it *it, int k,
                            double *buf)
{
    if (b->lstride[k] == (npy_intp)sizeof(double))
        return (const double *)it->ptr[k];
    for (int i = 0; i < b->last[k]; i++)
        buf[i] = *(const double *)(it->ptr[k] + i * b->lstride[k]);
    return buf;
}

/* the index of point p (C order) as a tuple */
static PyObject *index_tuple(const struct bcast *b, npy_intp p)
{
    PyObject *t = PyTuple_New(b->nb);
    if (!t)
        return NULL;
    for (int i = b->nb - 1; i >= 0; i--) {
        PyTuple_SET_ITEM(t, i, PyLong_FromSsize_t((Py_ssize_t)(p % b->shape[i])));
        p /= b->shape[i];
    }
    return t;
}

/* raises ModelError for the point p where f returned status st */
static void model_error(const ModelObject *self, const struct bcast *b, npy_intp p, int st,
                        const double *x, const double *u, const double *wind)
{
    char msg[512];
    jp_f_explain(self->m, x, u, wind, msg, sizeof msg);
    PyObject *idx = index_tuple(b, p);
    if (!idx)
        return;
    PyObject *text;
    if (b->nb == 0) {
        text = PyUnicode_FromFormat("cannot evaluate: %s", msg);
    } else {
        PyObject *r = PyObject_Repr(idx);
        text = r ? PyUnicode_FromFormat("point %U: %s", r, msg) : NULL;
        Py_XDECREF(r);
    }
    if (!text) {
        Py_DECREF(idx);
        return;
    }
    PyObject *e = PyObject_CallFunctionObjArgs(ModelError, text, NULL);
    if (e) {
        PyObject *st_o = PyLong_FromLong(st), *m_o = ustr(msg);
        PyObject_SetAttrString(e, "index", idx);
        PyObject_SetAttrString(e, "status", st_o);
        PyObject_SetAttrString(e, "reason", m_o);
        Py_XDECREF(st_o);
        Py_XDECREF(m_o);
        PyErr_SetObject(ModelError, e);
        Py_DECREF(e);
    }
    Py_DECREF(text);
    Py_DECREF(idx);
}

/* ------------------------------------------------------------ the model */

static void Model_dealloc(ModelObject *self)
{
    jp_model_free(self->m);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

/* Model(path, sets): the aircraft file at path with the overrides sets
 * ("section.key=value", as --set takes them) */
static int Model_init(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {"path", "sets", NULL};
    PyObject *path_o, *sets_o = Py_None;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|O", kwl, &path_o, &sets_o))
        return -1;
    PyObject *path_b = NULL;
    if (!PyUnicode_FSConverter(path_o, &path_b))
        return -1;
    const char *path = PyBytes_AS_STRING(path_b);
    PyObject *seq = NULL;
    const char **sets = NULL;
    Py_ssize_t ns = 0;
    int rc = -1;
    if (sets_o != Py_None) {
        seq = PySequence_Fast(sets_o, "sets: expected a sequence of 'section.key=value' strings");
        if (!seq)
            goto done;
        ns = PySequence_Fast_GET_SIZE(seq);
        sets = calloc((size_t)ns + 1, sizeof *sets);
        if (!sets) {
            PyErr_NoMemory();
            goto done;
        }
        for (Py_ssize_t i = 0; i < ns; i++) {
            PyObject *s = PySequence_Fast_GET_ITEM(seq, i);
            if (!PyUnicode_Check(s)) {
                PyErr_Format(PyExc_TypeError, "sets: expected strings, got %.100s",
                             Py_TYPE(s)->tp_name);
                goto done;
            }
            Py_ssize_t len;
            sets[i] = PyUnicode_AsUTF8AndSize(s, &len);
            if (!sets[i])
                goto done;
            if ((size_t)len != strlen(sets[i])) {
                PyErr_SetString(PyExc_ValueError, "set: a NUL character in a value");
                goto done;
            }
        }
    }
    char err[8192];
    struct jp_params p;
    int st;
    Py_BEGIN_ALLOW_THREADS
    st = jp_aircraft_load(path, sets, (int)ns, &p, err, sizeof err);
    Py_END_ALLOW_THREADS
    if (st != JP_OK) {
        /* every problem a line, as the apps print them */
        size_t l = strlen(err);
        while (l && err[l - 1] == '\n')
            err[--l] = '\0';
        PyErr_SetString(st == JP_ENOTFOUND ? PyExc_FileNotFoundError : PyExc_ValueError, err);
        goto done;
    }
    struct jp_model *m = jp_model_new(&p, err, sizeof err);
    if (!m) {
        PyErr_Format(PyExc_ValueError, "%s: %s", path, err);
        goto done;
    }
    jp_model_free(self->m);
    self->m = m;
    self->nx = jp_model_nx(m);
    self->nu = jp_model_nu(m);
    rc = 0;
done:
    free(sets);
    Py_XDECREF(seq);
    Py_DECREF(path_b);
    return rc;
}

static int ready(const ModelObject *self)
{
    if (self->m)
        return 1;
    PyErr_SetString(PyExc_RuntimeError, "the aircraft is not loaded (use jetpack.load)");
    return 0;
}

/* (states, state_units, controls, control_units, control_columns, name) */
static PyObject *Model_names(ModelObject *self, PyObject *unused)
{
    (void)unused;
    if (!ready(self))
        return NULL;
    const char *sn[JP_MAX_NX], *su[JP_MAX_NX], *cn[JP_MAX_NU], *cu[JP_MAX_NU], *cc[JP_MAX_NU];
    char cbuf[JP_MAX_NU][JP_NAME_LEN + 16];
    for (int i = 0; i < self->nx; i++) {
        sn[i] = jp_model_state_name(self->m, i);
        su[i] = jp_model_state_unit(self->m, i);
    }
    for (int i = 0; i < self->nu; i++) {
        cn[i] = jp_model_control_name(self->m, i);
        cu[i] = jp_model_control_unit(self->m, i);
        cc[i] = jp_model_control_column(self->m, i, cbuf[i], sizeof cbuf[i]);
    }
    PyObject *name = ustr(jp_model_params(self->m)->name);
    return Py_BuildValue("(NNNNNN)", str_list(sn, self->nx), str_list(su, self->nx),
                         str_list(cn, self->nu), str_list(cu, self->nu), str_list(cc, self->nu),
                         name);
}

/* the controls' ranges (in the units of u: rad, -) and axes */
static PyObject *Model_control_info(ModelObject *self, PyObject *unused)
{
    (void)unused;
    if (!ready(self))
        return NULL;
    const struct jp_layout *L = jp_model_layout(self->m);
    PyObject *l = PyList_New(self->nu);
    if (!l)
        return NULL;
    for (int i = 0; i < self->nu; i++) {
        const struct jp_control_def *C = &L->control[i];
        PyList_SET_ITEM(l, i, Py_BuildValue("(ddsi)", C->lo, C->hi,
                                            jp_control_axis_name(C->axis), C->is_angle));
    }
    return l;
}

static PyObject *Model_param(ModelObject *self, PyObject *arg)
{
    if (!ready(self))
        return NULL;
    const char *name = PyUnicode_AsUTF8(arg);
    if (!name)
        return NULL;
    double v;
    if (jp_param_get(self->m, name, &v) != JP_OK) {
        char sug[512] = "";
        jp_params_suggest(jp_model_params(self->m), name, sug, sizeof sug);
        PyObject *k = PyUnicode_FromFormat("unknown parameter '%s'%s%s", name,
                                           sug[0] ? " (did you mean: " : "", sug[0] ? sug : "");
        if (k && sug[0]) {
            PyObject *k2 = PyUnicode_FromFormat("%U)", k);
            Py_DECREF(k);
            k = k2;
        }
        if (k) {
            PyErr_SetObject(PyExc_KeyError, k);
            Py_DECREF(k);
        }
        return NULL;
    }
    return PyFloat_FromDouble(v);
}

static PyObject *Model_param_names(ModelObject *self, PyObject *unused)
{
    (void)unused;
    if (!ready(self))
        return NULL;
    enum { CAP = 4096 };
    const char **names = malloc(sizeof *names * CAP);
    char *buf = malloc(1 << 18);
    if (!names || !buf) {
        free(names);
        free(buf);
        return PyErr_NoMemory();
    }
    int n = jp_params_names(jp_model_params(self->m), names, CAP, buf, 1 << 18);
    if (n > CAP)
        n = CAP;
    PyObject *l = str_list(names, n);
    free(names);
    free(buf);
    return l;
}

static PyObject *mod_param_unit(PyObject *mod, PyObject *arg)
{
    (void)mod;
    const char *name = PyUnicode_AsUTF8(arg);
    if (!name)
        return NULL;
    const char *u = jp_params_unit(name);
    if (!u) {
        PyErr_Format(PyExc_KeyError, "unknown parameter '%s'", name);
        return NULL;
    }
    return ustr(u);
}

static PyObject *mod_param_range(PyObject *mod, PyObject *arg)
{
    (void)mod;
    const char *name = PyUnicode_AsUTF8(arg);
    if (!name)
        return NULL;
    double lo, hi;
    if (jp_params_range(name, &lo, &hi) != JP_OK)
        Py_RETURN_NONE;
    return Py_BuildValue("(dd)", lo, hi);
}

/* f(x, u, wind=None) */
static PyObject *Model_f(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {"x", "u", "wind", NULL};
    PyObject *xo, *uo, *wo = Py_None;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OO|O:f", kwl, &xo, &uo, &wo))
        return NULL;
    if (!ready(self))
        return NULL;
    PyObject *obj[3] = {xo, uo, wo};
    const char *name[3] = {"x", "u", "wind"};
    const int last[3] = {self->nx, self->nu, 3};
    char sw[64], cw[64];
    snprintf(sw, sizeof sw, "%d states", self->nx);
    snprintf(cw, sizeof cw, "%d controls", self->nu);
    const char *what[3] = {sw, cw, "north, east, down in m/s"};
    struct bcast b;
    if (bcast_init(&b, wo == Py_None ? 2 : 3, obj, name, last, what) < 0)
        return NULL;
    npy_intp dims[NPY_MAXDIMS + 1];
    memcpy(dims, b.shape, sizeof(npy_intp) * (size_t)b.nb);
    dims[b.nb] = self->nx;
    PyArrayObject *out = new_array(b.nb + 1, dims);
    if (!out) {
        bcast_free(&b);
        return NULL;
    }
    double *o = PyArray_DATA(out);
    const int nx = self->nx, wind = b.nop == 3;
    npy_intp bad = -1;
    int st = JP_OK;
    double xb[JP_MAX_NX], ub[JP_MAX_NU], wb[3];
    const double *x = NULL, *u = NULL, *w = NULL;
    struct bcast_it it;
    Py_BEGIN_ALLOW_THREADS
    it_begin(&b, &it);
    for (npy_intp p = 0; p < b.n; p++) {
        x = it_get(&b, &it, 0, xb);
        u = it_get(&b, &it, 1, ub);
        if (wind) {
            w = it_get(&b, &it, 2, wb);
            st = jp_f_wind(self->m, x, u, w, o + p * nx, NULL);
        } else {
            st = jp_f(self->m, x, u, o + p * nx, NULL);
        }
        if (st != JP_OK) {
            bad = p;
            break;
        }
        it_next(&b, &it);
    }
    Py_END_ALLOW_THREADS
    if (bad >= 0) {
        /* x, u may point into buffers: copy them before the message */
        double xc[JP_MAX_NX], uc[JP_MAX_NU], wc[3];
        memcpy(xc, x, sizeof(double) * (size_t)nx);
        memcpy(uc, u, sizeof(double) * (size_t)self->nu);
        if (wind)
            memcpy(wc, w, sizeof wc);
        model_error(self, &b, bad, st, xc, uc, wind ? wc : NULL);
        Py_DECREF(out);
        bcast_free(&b);
        return NULL;
    }
    bcast_free(&b);
    return (PyObject *)out;
}

/* jp-eval's breakdown items: each duct's thrust, momentum drag, CP moment
 * (rotor torque) and vanes, the body, each gear point, the gyro, the total */
enum { MAX_ITEMS = 5 * JP_MAX_DUCTS + JP_MAX_VANES + JP_MAX_GEAR + 3 };
static int breakdown_items(const struct jp_model *m, const struct jp_breakdown *b,
                           char (*names)[JP_NAME_LEN + 32], const struct jp_load **loads)
{
    const struct jp_layout *L = jp_model_layout(m);
    const size_t nl = JP_NAME_LEN + 32;
    int k = 0;
    for (int d = 0; d < b->n_ducts; d++) {
        const char *dn = L->duct[d].name;
        snprintf(names[k], nl, "duct_%s_thrust", dn);
        loads[k++] = &b->thrust[d];
        snprintf(names[k], nl, "duct_%s_momentum_drag", dn);
        loads[k++] = &b->momentum_drag[d];
        snprintf(names[k], nl, "duct_%s_cp_moment", dn);
        loads[k++] = &b->cp[d];
        if (L->duct[d].reaction_torque) {
            snprintf(names[k], nl, "duct_%s_rotor_torque", dn);
            loads[k++] = &b->torque[d];
        }
        for (int v = 0; v < b->n_vanes; v++) {
            if (L->vane[v].duct != d)
                continue;
            snprintf(names[k], nl, "vane_%s", L->vane[v].name);
            loads[k++] = &b->vane[v];
        }
    }
    snprintf(names[k], nl, "body_drag");
    loads[k++] = &b->body;
    for (int i = 0; i < b->n_gear; i++) {
        snprintf(names[k], nl, "gear_%d", i + 1);
        loads[k++] = &b->gear[i];
    }
    snprintf(names[k], nl, "gyro");
    loads[k++] = &b->gyro;
    snprintf(names[k], nl, "total");
    loads[k++] = &b->total;
    return k;
}

static const char *const load_q[6] = {"Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"};
static const char *const duct_q[7] = {"V1_mps", "thrust_N", "Vr_mps", "V4_mps",
                                      "mass_flow_kgps", "cp_height_x_m", "cp_height_y_m"};

/* the values of one breakdown in the order of breakdown_names */
static int breakdown_values(const struct jp_model *m, const struct jp_breakdown *b, double *v)
{
    char names[MAX_ITEMS][JP_NAME_LEN + 32];
    const struct jp_load *loads[MAX_ITEMS];
    const int n = breakdown_items(m, b, names, loads);
    int k = 0;
    for (int i = 0; i < n; i++)
        for (int q = 0; q < 3; q++) {
            v[k++] = loads[i]->F[q];
            v[k++] = loads[i]->M[q];
        }
    for (int d = 0; d < b->n_ducts; d++) {
        const struct jp_duct_info *di = &b->duct[d];
        const double dv[7] = {di->flow.V1, di->flow.Td, di->flow.Vr, di->flow.V4,
                              di->flow.mdot, di->cp_height[0], di->cp_height[1]};
        for (int q = 0; q < 7; q++)
            v[k++] = dv[q];
    }
    v[k++] = b->airspeed;
    for (int i = 0; i < 3; i++)
        v[k++] = b->V0b[i];
    const struct jp_layout *L = jp_model_layout(m);
    for (int i = 0; i < b->n_vanes; i++)
        v[k++] = b->deflection[i];
    for (int i = 0; i < L->n_engines; i++)
        v[k++] = b->throttle[i];
    return k;
}

/* breakdown(x, u, wind=None) -> (names, values (N, k), xdot (N, nx), shape) */
static PyObject *Model_breakdown(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {"x", "u", "wind", NULL};
    PyObject *xo, *uo, *wo = Py_None;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OO|O:breakdown", kwl, &xo, &uo, &wo))
        return NULL;
    if (!ready(self))
        return NULL;
    /* the names, from the hover point's breakdown (the items depend on the
     * layout and gear only) */
    struct jp_breakdown b0;
    double hx[JP_MAX_NX], hu[JP_MAX_NU], hd[JP_MAX_NX];
    jp_hover_point(self->m, 10.0, hx, hu);
    jp_f(self->m, hx, hu, hd, &b0);
    char names[MAX_ITEMS][JP_NAME_LEN + 32];
    const struct jp_load *loads[MAX_ITEMS];
    const int ni = breakdown_items(self->m, &b0, names, loads);
    const struct jp_layout *L = jp_model_layout(self->m);
    PyObject *nl = PyList_New(0);
    if (!nl)
        return NULL;
    for (int i = 0; i < ni; i++)
        for (int q = 0; q < 3; q++) {
            PyObject *s1 = PyUnicode_FromFormat("%s.%s", names[i], load_q[q]);
            PyObject *s2 = PyUnicode_FromFormat("%s.%s", names[i], load_q[3 + q]);
            PyList_Append(nl, s1);
            PyList_Append(nl, s2);
            Py_XDECREF(s1);
            Py_XDECREF(s2);
        }
    for (int d = 0; d < b0.n_ducts; d++)
        for (int q = 0; q < 7; q++) {
            PyObject *s = PyUnicode_FromFormat("duct_%s.%s", L->duct[d].name, duct_q[q]);
            PyList_Append(nl, s);
            Py_XDECREF(s);
        }
    static const char *const air[4] = {"airspeed_mps", "V0b_x_mps", "V0b_y_mps", "V0b_z_mps"};
    for (int i = 0; i < 4; i++) {
        PyObject *s = PyUnicode_FromFormat("airspeed.%s", air[i]);
        PyList_Append(nl, s);
        Py_XDECREF(s);
    }
    for (int i = 0; i < b0.n_vanes; i++) {
        PyObject *s = PyUnicode_FromFormat("vane_%s.deflection_rad", L->vane[i].name);
        PyList_Append(nl, s);
        Py_XDECREF(s);
    }
    for (int i = 0; i < L->n_engines; i++) {
        PyObject *s = PyUnicode_FromFormat("engine_%s.throttle", L->engine[i].name);
        PyList_Append(nl, s);
        Py_XDECREF(s);
    }
    if (PyErr_Occurred()) {
        Py_DECREF(nl);
        return NULL;
    }
    const int nq = (int)PyList_GET_SIZE(nl);

    PyObject *obj[3] = {xo, uo, wo};
    const char *name[3] = {"x", "u", "wind"};
    const int last[3] = {self->nx, self->nu, 3};
    char sw[64], cw[64];
    snprintf(sw, sizeof sw, "%d states", self->nx);
    snprintf(cw, sizeof cw, "%d controls", self->nu);
    const char *what[3] = {sw, cw, "north, east, down in m/s"};
    struct bcast b;
    if (bcast_init(&b, wo == Py_None ? 2 : 3, obj, name, last, what) < 0) {
        Py_DECREF(nl);
        return NULL;
    }
    const npy_intp dv[2] = {b.n, nq}, dx[2] = {b.n, self->nx};
    PyArrayObject *vals = new_array(2, dv), *xd = new_array(2, dx);
    PyObject *shape = PyTuple_New(b.nb);
    if (!vals || !xd || !shape) {
        Py_XDECREF(vals);
        Py_XDECREF(xd);
        Py_XDECREF(shape);
        Py_DECREF(nl);
        bcast_free(&b);
        return NULL;
    }
    for (int i = 0; i < b.nb; i++)
        PyTuple_SET_ITEM(shape, i, PyLong_FromSsize_t((Py_ssize_t)b.shape[i]));
    double *v = PyArray_DATA(vals), *o = PyArray_DATA(xd);
    const int nx = self->nx, wind = b.nop == 3;
    npy_intp bad = -1;
    int st = JP_OK;
    double xb[JP_MAX_NX], ub[JP_MAX_NU], wb[3];
    const double *x = NULL, *u = NULL, *w = NULL;
    struct bcast_it it;
    Py_BEGIN_ALLOW_THREADS
    struct jp_breakdown bd;
    it_begin(&b, &it);
    for (npy_intp p = 0; p < b.n; p++) {
        x = it_get(&b, &it, 0, xb);
        u = it_get(&b, &it, 1, ub);
        if (wind) {
            w = it_get(&b, &it, 2, wb);
            st = jp_f_wind(self->m, x, u, w, o + p * nx, &bd);
        } else {
            st = jp_f(self->m, x, u, o + p * nx, &bd);
        }
        if (st != JP_OK) {
            bad = p;
            break;
        }
        breakdown_values(self->m, &bd, v + p * nq);
        it_next(&b, &it);
    }
    Py_END_ALLOW_THREADS
    if (bad >= 0) {
        double xc[JP_MAX_NX], uc[JP_MAX_NU], wc[3];
        memcpy(xc, x, sizeof(double) * (size_t)nx);
        memcpy(uc, u, sizeof(double) * (size_t)self->nu);
        if (wind)
            memcpy(wc, w, sizeof wc);
        model_error(self, &b, bad, st, xc, uc, wind ? wc : NULL);
        Py_DECREF(vals);
        Py_DECREF(xd);
        Py_DECREF(shape);
        Py_DECREF(nl);
        bcast_free(&b);
        return NULL;
    }
    bcast_free(&b);
    return Py_BuildValue("(NNNN)", nl, vals, xd, shape);
}

/* hover_point(alt=10) -> (x, u, ok) */
static PyObject *Model_hover_point(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {"altitude", NULL};
    double alt = 10.0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|d:hover_point", kwl, &alt))
        return NULL;
    if (!ready(self))
        return NULL;
    if (!isfinite(alt)) {
        PyErr_SetString(PyExc_ValueError, "altitude: expected a finite height in m");
        return NULL;
    }
    double x[JP_MAX_NX] = {0}, u[JP_MAX_NU] = {0};
    const int st = jp_hover_point(self->m, alt, x, u);
    return Py_BuildValue("(NNO)", vector(x, self->nx), vector(u, self->nu),
                         st == JP_OK ? Py_True : Py_False);
}

/* ------------------------------------------------------------- trims */

/* the trim options of jp-trim (trimcli.h) from keyword arguments */
struct trim_args {
    struct trimcli t;
    PyArrayObject *values;
    struct jp_model *m;   /* the model to trim: self's, or a clone with the wind */
    int own;              /* m is a clone */
};

static void trim_args_free(struct trim_args *a)
{
    Py_XDECREF(a->values);
    if (a->own)
        jp_model_free(a->m);
    a->values = NULL;
    a->own = 0;
}

/* by_pitch: values are pitch-down attitudes (deg), else speeds (m/s) */
static int trim_args_init(struct trim_args *a, ModelObject *self, PyObject *values, int by_pitch,
                          int general, double climb, double turn_rate, double heading,
                          double sideslip, double altitude, PyObject *wind, int cold,
                          const char *vname)
{
    memset(a, 0, sizeof *a);
    trimcli_init(&a->t);
    a->m = self->m;
    a->values = value_list(values, vname);
    if (!a->values)
        return -1;
    a->t.values = PyArray_DATA(a->values);
    a->t.n = (int)PyArray_DIM(a->values, 0);
    a->t.have_pitch = by_pitch;
    a->t.have_speed = !by_pitch;
    a->t.general = general;
    a->t.climb = climb;
    a->t.turn_rate = turn_rate;
    a->t.heading = heading;
    a->t.sideslip = sideslip;
    a->t.altitude = altitude;
    a->t.cold = cold;
    const double o[5] = {climb, turn_rate, heading, sideslip, altitude};
    static const char *const on[5] = {"climb", "turn_rate", "heading", "sideslip", "altitude"};
    for (int k = 0; k < 5; k++)
        if (!isfinite(o[k])) {
            PyErr_Format(PyExc_ValueError, "%s: expected a finite number", on[k]);
            goto fail;
        }
    if (!(altitude >= 0.0)) {
        err_printf(PyExc_ValueError, "altitude %g: expected a height >= 0 m", altitude);
        goto fail;
    }
    char why[256];
    int ctl[4];
    if (!jp_model_axis_controls(self->m, ctl, why, sizeof why)) {
        PyErr_Format(PyExc_ValueError, "cannot trim this aircraft: %s", why);
        goto fail;
    }
    if (wind && wind != Py_None) {
        if (small_vector(wind, "wind", a->t.wind, 3, 1) < 0)
            goto fail;
        a->t.have_wind = 1;
        a->m = jp_model_clone(self->m);
        if (!a->m) {
            PyErr_NoMemory();
            goto fail;
        }
        a->own = 1;
        static const char *const names[3] = {"environment.wind.x", "environment.wind.y",
                                             "environment.wind.z"};
        char err[512];
        for (int k = 0; k < 3; k++)
            if (jp_param_set(a->m, names[k], a->t.wind[k], err, sizeof err) != JP_OK) {
                PyErr_Format(PyExc_ValueError, "wind: %s", err);
                goto fail;
            }
    }
    return 0;
fail:
    trim_args_free(a);
    return -1;
}

/* jp-trim's loop: each point warm-started from the last that can start
 * (unless cold); results into r[0..n-1].  Runs without the GIL. */
static void trim_loop(const struct trim_args *a, struct jp_trim_result *r)
{
    struct jp_trim_result last;
    int have_last = 0;
    for (int k = 0; k < a->t.n; k++) {
        struct jp_opspec s;
        trimcli_spec(&a->t, a->m, k, &s);
        jp_trim(a->m, &s, have_last && !a->t.cold ? &last : NULL, &r[k]);
        if (jp_trim_can_start(&r[k])) {
            last = r[k];
            have_last = 1;
        }
    }
}

/* The table of a trim run as jp-trim writes it: {"columns": [...], name:
 * array or list of str, ...} plus x, u, xdot, iterations, fevals, lateral,
 * saturated. */
static PyObject *trim_table(const struct trim_args *a, const struct jp_trim_result *r)
{
    const struct jp_model *m = a->m;
    const int n = a->t.n, nx = jp_model_nx(m), nu = jp_model_nu(m);
    const char *names[16];
    int is_text[16];
    const int ncol = trimcli_columns(m, a->t.general, names, is_text);
    PyObject *d = PyDict_New();
    if (!d)
        return NULL;
    if (put(d, "columns", str_list(names, ncol)) < 0)
        goto fail;
    PyObject *col[16] = {0};
    double *cv[16] = {0};
    for (int j = 0; j < ncol; j++) {
        const npy_intp dim[1] = {n};
        col[j] = is_text[j] ? PyList_New(n) : (PyObject *)new_array(1, dim);
        if (!col[j] || PyDict_SetItemString(d, names[j], col[j]) < 0) {
            for (int q = 0; q <= j; q++)
                Py_XDECREF(col[q]);
            goto fail;
        }
        if (!is_text[j])
            cv[j] = PyArray_DATA((PyArrayObject *)col[j]);
    }
    const npy_intp dx[2] = {n, nx}, du[2] = {n, nu}, d1[1] = {n};
    PyArrayObject *X = new_array(2, dx), *U = new_array(2, du), *XD = new_array(2, dx);
    PyArrayObject *IT = (PyArrayObject *)PyArray_SimpleNew(1, (npy_intp *)d1, NPY_INT64);
    PyArrayObject *FE = (PyArrayObject *)PyArray_SimpleNew(1, (npy_intp *)d1, NPY_INT64);
    PyArrayObject *LA = (PyArrayObject *)PyArray_SimpleNew(1, (npy_intp *)d1, NPY_BOOL);
    PyObject *SAT = PyList_New(n), *RS = PyList_New(n);
    int bad = !X || !U || !XD || !IT || !FE || !LA || !SAT || !RS;
    for (int k = 0; k < n && !bad; k++) {
        double v[16];
        const char *tx[16] = {0};
        trimcli_row(m, a->t.general, a->t.values[k], &a->t, &r[k], v, tx);
        for (int j = 0; j < ncol; j++) {
            if (is_text[j]) {
                PyObject *s = ustr(tx[j] ? tx[j] : "");
                if (!s) {
                    bad = 1;
                    break;
                }
                PyList_SET_ITEM(col[j], k, s);
            } else {
                cv[j][k] = v[j];
            }
        }
        memcpy((double *)PyArray_DATA(X) + k * nx, r[k].x, sizeof(double) * (size_t)nx);
        memcpy((double *)PyArray_DATA(U) + k * nu, r[k].u, sizeof(double) * (size_t)nu);
        memcpy((double *)PyArray_DATA(XD) + k * nx, r[k].xdot, sizeof(double) * (size_t)nx);
        ((npy_int64 *)PyArray_DATA(IT))[k] = r[k].iterations;
        ((npy_int64 *)PyArray_DATA(FE))[k] = r[k].fevals;
        ((npy_bool *)PyArray_DATA(LA))[k] = (npy_bool)(r[k].lateral != 0);
        PyObject *sv = r[k].saturated_var >= 0 && r[k].saturated_var < JP_TV_N
            ? Py_BuildValue("(si)", jp_trim_var_name(r[k].saturated_var), r[k].saturated_side)
            : (Py_INCREF(Py_None), Py_None);
        PyList_SET_ITEM(SAT, k, sv);
        PyList_SET_ITEM(RS, k, ustr(r[k].reason));
    }
    for (int j = 0; j < ncol; j++)
        Py_DECREF(col[j]);
    if (bad) {
        Py_XDECREF(X);
        Py_XDECREF(U);
        Py_XDECREF(XD);
        Py_XDECREF(IT);
        Py_XDECREF(FE);
        Py_XDECREF(LA);
        Py_XDECREF(SAT);
        Py_XDECREF(RS);
        goto fail;
    }
    if (put(d, "x", (PyObject *)X) < 0 || put(d, "u", (PyObject *)U) < 0
        || put(d, "xdot", (PyObject *)XD) < 0 || put(d, "iterations", (PyObject *)IT) < 0
        || put(d, "fevals", (PyObject *)FE) < 0 || put(d, "lateral", (PyObject *)LA) < 0
        || put(d, "saturated", SAT) < 0 || put(d, "reason_always", RS) < 0)
        goto fail;
    return d;
fail:
    Py_DECREF(d);
    return NULL;
}

#define TRIM_KW "values", "by_pitch", "general", "climb", "turn_rate", "heading", "sideslip", \
    "altitude", "wind", "cold"

/* _trim(values, by_pitch, general, climb, turn_rate, heading, sideslip,
 * altitude, wind, cold): jp-trim's rows */
static PyObject *Model_trim(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {TRIM_KW, "name", NULL};
    PyObject *values, *wind = Py_None;
    int by_pitch = 1, general = 0, cold = 0;
    double climb = 0, turn = 0, heading = 0, sideslip = 0, alt = 100.0;
    const char *vname = "values";
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|ppdddddOps:_trim", kwl, &values, &by_pitch,
                                     &general, &climb, &turn, &heading, &sideslip, &alt, &wind,
                                     &cold, &vname))
        return NULL;
    if (!ready(self))
        return NULL;
    struct trim_args a;
    if (trim_args_init(&a, self, values, by_pitch, general, climb, turn, heading, sideslip, alt,
                       wind, cold, vname) < 0)
        return NULL;
    struct jp_trim_result *r = malloc(sizeof *r * (size_t)a.t.n);
    if (!r) {
        trim_args_free(&a);
        return PyErr_NoMemory();
    }
    Py_BEGIN_ALLOW_THREADS
    trim_loop(&a, r);
    Py_END_ALLOW_THREADS
    PyObject *d = trim_table(&a, r);
    free(r);
    trim_args_free(&a);
    return d;
}

/* ------------------------------------------------------ linearisation */

/* jp-lin's modal table rows of one point (mode_rows): V, pd as given */
static PyObject *mode_table(const struct jp_envelope_point *P, double V, double pd)
{
    const int n = P->modes.n_modes;
    static const char *const num_cols[] = {"track", "re_1ps", "im_radps", "damping",
                                           "wn_radps", "wd_radps", "period_s", "tau_s",
                                           "t_half_s", "t_double_s", "err_1ps"};
    PyObject *d = PyDict_New();
    if (!d)
        return NULL;
    const npy_intp dim[1] = {n}, dp[2] = {n, P->modes.n};
    PyArrayObject *c[13];
    for (int j = 0; j < 13; j++)
        c[j] = new_array(1, dim);
    PyArrayObject *part = new_array(2, dp);
    PyObject *mode = PyList_New(n), *kind = PyList_New(n), *dom = PyList_New(n);
    const char *lab[JP_LIN_MAXN];
    for (int q = 0; q < P->modes.n; q++)
        lab[q] = P->modes.label[q];
    int bad = !part || !mode || !kind || !dom;
    for (int j = 0; j < 13; j++)
        bad |= !c[j];
    for (int k = 0; k < n && !bad; k++) {
        const struct jp_mode *md = &P->modes.mode[k];
        char dm[96] = "";
        size_t used = 0;
        for (int q = 0; q < md->n_dominant && used < sizeof dm; q++) {
            const double pt = md->participation[md->dominant[q]];
            char num[NUMFMT_MAX];
            if (numfmt_f(num, pt, 2) < 0)
                snprintf(num, sizeof num, "%.2f", pt);
            used += (size_t)cli_join(dm + used, sizeof dm - used, q ? " " : "",
                                     P->modes.label[md->dominant[q]], "(");
            if (used < sizeof dm)
                used += (size_t)cli_join(dm + used, sizeof dm - used, num, ")", "");
        }
        const double v[13] = {V, pd, md->id, md->re, md->im, md->d.damping, md->d.wn,
                              md->d.wd, md->d.period, md->d.tau, md->d.t_half, md->d.t_double,
                              md->err};
        for (int j = 0; j < 13; j++)
            ((double *)PyArray_DATA(c[j]))[k] = v[j];
        for (int q = 0; q < P->modes.n; q++)
            ((double *)PyArray_DATA(part))[k * P->modes.n + q] = md->participation[q];
        PyList_SET_ITEM(mode, k, ustr(md->name));
        PyList_SET_ITEM(kind, k, ustr(jp_mode_kind(md->re, md->im)));
        PyList_SET_ITEM(dom, k, ustr(dm));
    }
    if (bad) {
        for (int j = 0; j < 13; j++)
            Py_XDECREF(c[j]);
        Py_XDECREF(part);
        Py_XDECREF(mode);
        Py_XDECREF(kind);
        Py_XDECREF(dom);
        Py_DECREF(d);
        return NULL;
    }
    put(d, "airspeed_mps", (PyObject *)c[0]);
    put(d, "pitch_down_deg", (PyObject *)c[1]);
    put(d, "mode", mode);
    put(d, "kind", kind);
    for (int j = 0; j < 11; j++)
        put(d, num_cols[j], (PyObject *)c[2 + j]);
    put(d, "dominant", dom);
    put(d, "participation", (PyObject *)part);
    put(d, "modal_states", str_list(lab, P->modes.n));
    return d;
}

/* jp-lin's derivative column of one point: every derivative of the table
 * with its value (0 within its error bound, as jp-lin prints it), the raw
 * value, its bound, unit and whether it is of the textbook set */
static PyObject *derivative_table(const struct jp_model *m, const struct jp_linear *lin)
{
    static struct jp_derivative_table dt0;
    struct jp_derivative_table *dt = malloc(sizeof *dt);
    if (!dt)
        return PyErr_NoMemory();
    (void)dt0;
    jp_derivative_table(m, dt);
    const int n = dt->n;
    const npy_intp dim[1] = {n};
    PyArrayObject *val = new_array(1, dim), *raw = new_array(1, dim), *err = new_array(1, dim);
    PyArrayObject *cls = (PyArrayObject *)PyArray_SimpleNew(1, (npy_intp *)dim, NPY_BOOL);
    PyObject *names = PyList_New(n), *units = PyList_New(n);
    PyObject *d = PyDict_New();
    if (!val || !raw || !err || !cls || !names || !units || !d) {
        Py_XDECREF(val);
        Py_XDECREF(raw);
        Py_XDECREF(err);
        Py_XDECREF(cls);
        Py_XDECREF(names);
        Py_XDECREF(units);
        Py_XDECREF(d);
        free(dt);
        return NULL;
    }
    for (int k = 0; k < n; k++) {
        double e;
        const double v = jp_derivative_value(m, lin, &dt->d[k], &e);
        ((double *)PyArray_DATA(val))[k] = fabs(v) > e ? v : 0.0;
        ((double *)PyArray_DATA(raw))[k] = v;
        ((double *)PyArray_DATA(err))[k] = e;
        ((npy_bool *)PyArray_DATA(cls))[k] = (npy_bool)(dt->d[k].classic != 0);
        PyList_SET_ITEM(names, k, ustr(dt->d[k].name));
        PyList_SET_ITEM(units, k, ustr(dt->d[k].unit));
    }
    free(dt);
    put(d, "derivative", names);
    put(d, "unit", units);
    put(d, "value", (PyObject *)val);
    put(d, "raw", (PyObject *)raw);
    put(d, "error", (PyObject *)err);
    put(d, "classic", (PyObject *)cls);
    return d;
}

/* one point of an envelope as a dict (what jp-lin -o writes of it) */
static PyObject *lin_point(const struct jp_model *m, const struct trim_args *a,
                           const struct jp_envelope_point *P, double given, int closed,
                           const char *const *outputs, int ny, int stencil)
{
    PyObject *d = PyDict_New();
    if (!d)
        return NULL;
    const struct jp_linear *L = &P->lin;
    const int nx = L->nx, nu = L->nu;
    const char *sn[JP_LIN_MAXN], *su[JP_LIN_MAXN], *un[JP_LIN_MAXN], *uu[JP_LIN_MAXN],
        *yu[JP_LIN_MAXY];
    char sb[JP_LIN_MAXN][JP_NAME_LEN + 8];
    for (int i = 0; i < nx; i++)
        sn[i] = jp_sim_state_label(m, i, sb[i], sizeof sb[i], &su[i]);
    static const char *const cmd_names[4] = {"cmd_roll", "cmd_pitch", "cmd_yaw_rate",
                                             "cmd_climb_rate"};
    static const char *const cmd_units_att[4] = {"rad", "rad", "rad/s", "m/s"};
    static const char *const cmd_units_rate[4] = {"rad/s", "rad/s", "rad/s", "m/s"};
    for (int i = 0; i < nu; i++) {
        un[i] = closed ? cmd_names[i] : jp_model_control_name(m, i);
        uu[i] = closed ? (closed == JP_CTL_ATTITUDE ? cmd_units_att[i] : cmd_units_rate[i])
                       : jp_model_control_unit(m, i);
    }
    for (int k = 0; k < ny; k++)
        yu[k] = jp_output_unit(outputs[k]);
    struct jp_trim_extras e;
    jp_trim_extras(m, &P->trim, &e);
    /* the point as given, the other as trimmed (jp-lin's point_values) */
    const double V = a->t.have_speed && !a->t.general ? given : e.airspeed;
    const double pd = a->t.have_pitch ? given : -P->trim.x[JP_THETA] / DEG;
    int bad = 0;
    bad |= put(d, "ok", PyBool_FromLong(P->ok)) < 0;
    bad |= put(d, "reason", ustr(P->reason)) < 0;
    bad |= put(d, "value", PyFloat_FromDouble(given)) < 0;
    bad |= put(d, "airspeed_mps", PyFloat_FromDouble(e.airspeed)) < 0;
    bad |= put(d, "pitch_down_deg", PyFloat_FromDouble(-P->trim.x[JP_THETA] / DEG + 0.0)) < 0;
    bad |= put(d, "trim_status", ustr(jp_trim_status_string(P->trim.status))) < 0;
    bad |= put(d, "trim_warning", ustr(P->trim.warning)) < 0;
    bad |= put(d, "trim_residual", PyFloat_FromDouble(P->trim.residual)) < 0;
    bad |= put(d, "closed_loop", ustr(jp_ctl_mode_name(closed))) < 0;
    if (!P->ok || bad)
        return bad ? (Py_DECREF(d), NULL) : d;
    bad |= put(d, "states", str_list(sn, nx)) < 0;
    bad |= put(d, "state_units", str_list(su, nx)) < 0;
    bad |= put(d, "inputs", str_list(un, nu)) < 0;
    bad |= put(d, "input_units", str_list(uu, nu)) < 0;
    bad |= put(d, "outputs", str_list(outputs, ny)) < 0;
    bad |= put(d, "output_units", str_list(yu, ny)) < 0;
    bad |= put(d, "A", matrix(nx, nx, (const double(*)[JP_LIN_MAXN])L->A)) < 0;
    bad |= put(d, "B", matrix(nx, nu, (const double(*)[JP_LIN_MAXN])L->B)) < 0;
    bad |= put(d, "C", matrix(ny, nx, (const double(*)[JP_LIN_MAXN])L->C)) < 0;
    bad |= put(d, "D", matrix(ny, nu, (const double(*)[JP_LIN_MAXN])L->D)) < 0;
    bad |= put(d, "errA", matrix(nx, nx, (const double(*)[JP_LIN_MAXN])L->errA)) < 0;
    bad |= put(d, "errB", matrix(nx, nu, (const double(*)[JP_LIN_MAXN])L->errB)) < 0;
    bad |= put(d, "errC", matrix(ny, nx, (const double(*)[JP_LIN_MAXN])L->errC)) < 0;
    bad |= put(d, "errD", matrix(ny, nu, (const double(*)[JP_LIN_MAXN])L->errD)) < 0;
    bad |= put(d, "kindA", kinds(nx, nx, (const unsigned char(*)[JP_LIN_MAXN])L->kindA)) < 0;
    bad |= put(d, "kindB", kinds(nx, nu, (const unsigned char(*)[JP_LIN_MAXN])L->kindB)) < 0;
    bad |= put(d, "kindC", kinds(ny, nx, (const unsigned char(*)[JP_LIN_MAXN])L->kindC)) < 0;
    bad |= put(d, "kindD", kinds(ny, nu, (const unsigned char(*)[JP_LIN_MAXN])L->kindD)) < 0;
    bad |= put(d, "x0", vector(L->x0, nx)) < 0;
    bad |= put(d, "u0", vector(L->u0, nu)) < 0;
    bad |= put(d, "xdot0", vector(L->xdot0, nx)) < 0;
    bad |= put(d, "steps_x", vector(L->hx, nx)) < 0;
    bad |= put(d, "steps_u", vector(L->hu, nu)) < 0;
    bad |= put(d, "stencil", PyLong_FromLong(stencil)) < 0;
    bad |= put(d, "trimmed", PyBool_FromLong(L->trimmed)) < 0;
    bad |= put(d, "max_residual", PyFloat_FromDouble(L->max_residual)) < 0;
    bad |= put(d, "max_residual_state", ustr(jp_state_name(L->max_residual_state))) < 0;
    bad |= put(d, "modes", mode_table(P, V, pd)) < 0;
    if (bad) {
        Py_DECREF(d);
        return NULL;
    }
    return d;
}

/* _linearise(values, by_pitch, general, ..., model, closed_loop, stencil,
 * outputs, track_step): jp-lin's envelope run, a dict per point */
static PyObject *Model_linearise(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {TRIM_KW, "name", "model", "closed_loop", "stencil", "outputs",
                          "track_step", "local_velocity", NULL};
    PyObject *values, *wind = Py_None, *outputs_o = Py_None;
    int by_pitch = 0, general = 0, cold = 0, stencil = 4, local = 0;
    double climb = 0, turn = 0, heading = 0, sideslip = 0, alt = 100.0, track_step = 0.1;
    const char *vname = "speed", *model = "rigid", *closed_s = "none";
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|ppdddddOpsssiOdp:_linearise", kwl, &values,
                                     &by_pitch, &general, &climb, &turn, &heading, &sideslip,
                                     &alt, &wind, &cold, &vname, &model, &closed_s, &stencil,
                                     &outputs_o, &track_step, &local))
        return NULL;
    if (!ready(self))
        return NULL;
    enum jp_reduced which;
    if (!strcmp(model, "rigid"))
        which = JP_RED_RIGID9;
    else if (!strcmp(model, "long"))
        which = JP_RED_LONG;
    else if (!strcmp(model, "lat"))
        which = JP_RED_LAT;
    else {
        PyErr_Format(PyExc_ValueError, "model '%s': expected rigid, long or lat", model);
        return NULL;
    }
    if (stencil != 2 && stencil != 4) {
        PyErr_Format(PyExc_ValueError, "stencil %d: expected 2 or 4", stencil);
        return NULL;
    }
    const int closed = jp_ctl_mode_parse(closed_s);
    if (closed != JP_CTL_NONE && closed != JP_CTL_RATE && closed != JP_CTL_ATTITUDE) {
        PyErr_Format(PyExc_ValueError, "closed_loop '%s': expected None, 'rate' or 'attitude'",
                     closed_s);
        return NULL;
    }
    if (!(track_step >= 0) || !isfinite(track_step)) {
        err_printf(PyExc_ValueError, "track_step %g: expected a step >= 0", track_step);
        return NULL;
    }
    const char *outputs[JP_LIN_MAXY];
    int ny = 0;
    PyObject *oseq = NULL;
    if (outputs_o != Py_None) {
        oseq = PySequence_Fast(outputs_o, "outputs: expected a list of output names");
        if (!oseq)
            return NULL;
        const Py_ssize_t n = PySequence_Fast_GET_SIZE(oseq);
        if (n > JP_LIN_MAXY) {
            PyErr_Format(PyExc_ValueError, "outputs: at most %d outputs", JP_LIN_MAXY);
            Py_DECREF(oseq);
            return NULL;
        }
        for (Py_ssize_t i = 0; i < n; i++) {
            PyObject *s = PySequence_Fast_GET_ITEM(oseq, i);
            const char *t = PyUnicode_Check(s) ? PyUnicode_AsUTF8(s) : NULL;
            if (!t) {
                if (!PyErr_Occurred())
                    PyErr_Format(PyExc_TypeError, "outputs: expected names (str), got %.100s",
                                 Py_TYPE(s)->tp_name);
                Py_DECREF(oseq);
                return NULL;
            }
            if (!jp_output_valid(t)) {
                PyErr_Format(PyExc_ValueError, "outputs: unknown output '%s' (expected a state "
                             "name: u v w p q r phi theta psi xg yg zg Pe, or airspeed, "
                             "altitude, climb_rate, thrust, nz)", t);
                Py_DECREF(oseq);
                return NULL;
            }
            outputs[ny++] = t;
        }
    }
    struct trim_args a;
    if (trim_args_init(&a, self, values, by_pitch, general, climb, turn, heading, sideslip, alt,
                       wind, cold, vname) < 0) {
        Py_XDECREF(oseq);
        return NULL;
    }
    if (local) {
        char err[512];
        if (!a.own) {
            a.m = jp_model_clone(self->m);
            a.own = a.m != NULL;
        }
        if (!a.m || jp_param_set(a.m, "duct.local_velocity", 1.0, err, sizeof err) != JP_OK) {
            PyErr_Format(PyExc_ValueError, "local_velocity: %s", a.m ? err : "out of memory");
            trim_args_free(&a);
            Py_XDECREF(oseq);
            return NULL;
        }
    }
    const int n = a.t.n;
    double *vals = malloc(sizeof(double) * (size_t)n);
    struct jp_envelope_point *P = jp_envelope_points_new(n);
    struct jp_linear *open = closed ? calloc((size_t)n, sizeof *open) : NULL;
    if (!vals || !P || (closed && !open)) {
        free(vals);
        jp_envelope_points_free(P);
        free(open);
        trim_args_free(&a);
        Py_XDECREF(oseq);
        return PyErr_NoMemory();
    }
    struct jp_opspec base;
    trimcli_spec(&a.t, a.m, 0, &base);
    for (int k = 0; k < n; k++)
        vals[k] = a.t.have_pitch ? -a.t.values[k] * DEG : a.t.values[k];
    struct jp_envelope_options eo;
    jp_envelope_options_init(&eo);
    eo.max_step = a.t.have_pitch ? track_step * DEG : track_step;
    eo.which = which;
    eo.mode = closed;
    eo.stencil = (enum jp_stencil)stencil;
    eo.outputs = outputs;
    eo.ny = ny;
    int open_bad = -1;
    Py_BEGIN_ALLOW_THREADS
    jp_envelope_run(a.m, &base, vals, n, &eo, P);
    /* the derivatives are the aircraft's: in a closed loop, from the open
     * loop at the same trim (as jp-lin) */
    for (int k = 0; k < n && open; k++)
        if (P[k].ok && jp_linearise(a.m, P[k].trim.x, P[k].trim.u, (enum jp_stencil)stencil,
                                    NULL, 0, &open[k]) != JP_OK && open_bad < 0)
            open_bad = k;
    Py_END_ALLOW_THREADS
    PyObject *list = NULL;
    if (open_bad >= 0) {
        err_printf(ModelError, "%s %g: the open-loop linearisation failed: %s", vname,
                     a.t.values[open_bad], open[open_bad].fail_reason);
        goto done;
    }
    list = PyList_New(n);
    if (!list)
        goto done;
    for (int k = 0; k < n; k++) {
        PyObject *d = lin_point(a.m, &a, &P[k], a.t.values[k], closed, outputs, ny, stencil);
        if (d && P[k].ok) {
            const int bad = put(d, "derivatives",
                                derivative_table(a.m, open ? &open[k] : &P[k].lin)) < 0;
            if (bad)
                Py_CLEAR(d);
        }
        if (!d) {
            Py_CLEAR(list);
            goto done;
        }
        PyList_SET_ITEM(list, k, d);
    }
done:
    free(vals);
    free(open);
    jp_envelope_points_free(P);
    trim_args_free(&a);
    Py_XDECREF(oseq);
    return list;
}

/* ------------------------------------------------------------ simulation */

/* jp-sim's history columns (the jetpack's; another layout's from
 * layout_columns) */
static const char *const hist_cols[] = {
    "t_s", "u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps", "phi_deg", "theta_deg",
    "psi_deg", "xg_m", "yg_m", "zg_m", "Pe_W", "altitude_m", "airspeed_mps", "climb_rate_mps",
    "xi_deg", "eta_deg", "zeta_deg", "throttle", "thrust_rh_N", "thrust_lh_N", "vane_roll_Fy_N",
    "vane_pitch_Fx_N", "vane_yaw_Fx_rh_N", "gear_up_N", "cmd_roll", "cmd_pitch", "cmd_yaw_rate_degps",
    "cmd_climb_rate_mps"};
#define NHIST ((int)(sizeof hist_cols / sizeof hist_cols[0]))
#define MAXCOLS (JP_MAX_NX + 8 + JP_MAX_CONTROLS + JP_MAX_DUCTS + JP_MAX_VANES + 5 + JP_MAX_GEAR)

static int layout_columns(const struct jp_model *m, char (*buf)[JP_NAME_LEN + 16],
                          const char **cols)
{
    const struct jp_layout *L = jp_model_layout(m);
    int n = 0;
    cols[n++] = "t_s";
    for (int i = 0; i < jp_model_nx(m); i++) {
        cols[n] = trimcli_state_column(m, i, buf[n], sizeof buf[n], NULL);
        n++;
    }
    cols[n++] = "altitude_m";
    cols[n++] = "airspeed_mps";
    cols[n++] = "climb_rate_mps";
    for (int c = 0; c < L->n_controls; c++) {
        jp_model_control_column(m, c, buf[n], sizeof buf[n]);
        cols[n] = buf[n];
        n++;
    }
    for (int d = 0; d < L->n_ducts; d++) {
        snprintf(buf[n], sizeof buf[n], "thrust_%s_N", L->duct[d].name);
        cols[n] = buf[n];
        n++;
    }
    for (int v = 0; v < L->n_vanes; v++) {
        snprintf(buf[n], sizeof buf[n], "vane_%s_N", L->vane[v].name);
        cols[n] = buf[n];
        n++;
    }
    cols[n++] = "gear_up_N";
    cols[n++] = "cmd_roll";
    cols[n++] = "cmd_pitch";
    cols[n++] = "cmd_yaw_rate_degps";
    cols[n++] = "cmd_climb_rate_mps";
    return n;
}

struct hist {
    const struct jp_model *m;
    int jetpack, ncols;
    double *v;
    long n, cap;
    int oom;
};

static double *hist_row(struct hist *h)
{
    if (h->n == h->cap) {
        const long cap = h->cap ? 2 * h->cap : 1024;
        double *v = realloc(h->v, sizeof(double) * (size_t)cap * (size_t)h->ncols);
        if (!v) {
            h->oom = 1;
            return NULL;
        }
        h->v = v;
        h->cap = cap;
    }
    return h->v + h->n++ * h->ncols;
}

/* jp-sim's output: a history row from the sample */
static int hist_output(void *vctx, double t, const double *x, const double u[JP_NU],
                       const struct jp_command *cmd, const double *xd,
                       const struct jp_breakdown *b)
{
    struct hist *o = vctx;
    double *row = hist_row(o);
    if (!row)
        return 1;
    double C[3][3], gear[JP_MAX_GEAR], gear_up = 0.0;
    int contact = 0;
    for (int i = 0; i < b->n_gear; i++)
        contact |= b->gear[i].F[0] != 0.0 || b->gear[i].F[1] != 0.0 || b->gear[i].F[2] != 0.0;
    if (contact)
        jp_dcm(x[JP_PHI], x[JP_THETA], x[JP_PSI], C);
    for (int i = 0; i < b->n_gear; i++) {
        gear[i] = contact ? -(C[0][2] * b->gear[i].F[0] + C[1][2] * b->gear[i].F[1]
                              + C[2][2] * b->gear[i].F[2]) : 0.0;
        gear_up += gear[i];
    }
    if (!o->jetpack) {
        const struct jp_layout *L = jp_model_layout(o->m);
        double *v = row;
        int n = 0;
        v[n++] = t;
        for (int i = 0; i < JP_NRIGID; i++)
            v[n++] = i >= JP_PHI && i <= JP_PSI ? x[i] / DEG : x[i];
        for (int e = 0; e < L->n_engines; e++)
            v[n++] = x[JP_PE + e];
        v[n++] = jp_model_params(o->m)->ground - x[JP_ZG];
        v[n++] = b->airspeed;
        v[n++] = -xd[JP_ZG];
        for (int c = 0; c < L->n_controls; c++)
            v[n++] = L->control[c].is_angle ? u[c] / DEG : u[c];
        for (int d = 0; d < L->n_ducts; d++)
            v[n++] = b->duct[d].flow.Td;
        for (int q = 0; q < L->n_vanes; q++)
            v[n++] = b->vane[q].F[0] * L->vane[q].lift[0] + b->vane[q].F[1] * L->vane[q].lift[1]
                + b->vane[q].F[2] * L->vane[q].lift[2];
        v[n++] = gear_up;
        v[n++] = cmd->roll / DEG;
        v[n++] = cmd->pitch / DEG;
        v[n++] = cmd->yaw_rate / DEG;
        v[n++] = cmd->climb_rate;
        for (int i = 0; i < b->n_gear; i++)
            v[n++] = gear[i];
        return 0;
    }
    const double v[NHIST] = {
        t, x[JP_U], x[JP_V], x[JP_W], x[JP_P], x[JP_Q], x[JP_R], x[JP_PHI] / DEG,
        x[JP_THETA] / DEG, x[JP_PSI] / DEG, x[JP_XG], x[JP_YG], x[JP_ZG], x[JP_PE],
        jp_model_params(o->m)->ground - x[JP_ZG], b->airspeed, -xd[JP_ZG], u[JP_XI] / DEG,
        u[JP_ETA] / DEG, u[JP_ZETA] / DEG, u[JP_THR], b->duct[0].flow.Td, b->duct[1].flow.Td,
        b->vane[JP_VANE_INDEX(0, JP_VANE_ROLL)].F[1] + b->vane[JP_VANE_INDEX(1, JP_VANE_ROLL)].F[1],
        b->vane[JP_VANE_INDEX(0, JP_VANE_PITCH)].F[0] + b->vane[JP_VANE_INDEX(1, JP_VANE_PITCH)].F[0],
        b->vane[JP_VANE_INDEX(0, JP_VANE_YAW)].F[0], gear_up,
        cmd->roll / DEG, cmd->pitch / DEG, cmd->yaw_rate / DEG, cmd->climb_rate};
    memcpy(row, v, sizeof v);
    for (int i = 0; i < b->n_gear; i++)
        row[NHIST + i] = gear[i];
    return 0;
}

struct gust {
    int on;
    double peak[3], t0, dur;
    const double *base;
};

static void wind_at(void *ctx, double t, double w[3])
{
    const struct gust *g = ctx;
    const double f = g->on && t >= g->t0 && t <= g->t0 + g->dur
        ? 0.5 * (1.0 - cos(2.0 * M_PI * (t - g->t0) / g->dur))
        : 0.0;
    for (int k = 0; k < 3; k++)
        w[k] = g->base[k] + f * g->peak[k];
}

static const char *const axis_names[AX_N] = {"roll", "pitch", "yaw_rate", "climb_rate"};

static double axis_limit(int ax, double scale)
{
    if (ax == AX_CLIMB)
        return 100.0;
    if (ax == AX_YAW)
        return 1000.0;
    return scale == DEG && ax <= AX_PITCH ? 90.0 : 1000.0;
}

/* simcmd_shape's checks, raising ValueError (opt: step, doublet, ramp) */
static int parse_shape(const char *opt, const char *v, int kind, struct shape *sh)
{
    char ax[32];
    double a, t0, t1 = 0.0;
    char tail;
    const int need = kind == 0 ? 3 : 4;
    int got;
    if (kind == 0)
        got = sscanf(v, "%31[a-z_]:%lf:%lf%c", ax, &a, &t0, &tail);
    else
        got = sscanf(v, "%31[a-z_]:%lf:%lf:%lf%c", ax, &a, &t0, &t1, &tail);
    if (got != need) {
        PyErr_Format(PyExc_ValueError, "%s %s: expected %s", opt, v,
                     kind == 0 ? "AXIS:AMP:T0" : (kind == 1 ? "AXIS:AMP:T0:WIDTH" : "AXIS:AMP:T0:T1"));
        return -1;
    }
    sh->kind = kind;
    sh->axis = -1;
    for (int k = 0; k < AX_N; k++)
        if (!strcmp(ax, axis_names[k]))
            sh->axis = k;
    if (sh->axis < 0) {
        PyErr_Format(PyExc_ValueError, "%s %s: unknown axis '%s' (expected roll, pitch, yaw_rate "
                     "or climb_rate)", opt, v, ax);
        return -1;
    }
    if (!isfinite(a) || !isfinite(t0) || !isfinite(t1) || fabs(t0) > 1e6 || fabs(t1) > 1e6) {
        PyErr_Format(PyExc_ValueError, "%s %s: expected finite numbers (times within 1e6 s)", opt,
                     v);
        return -1;
    }
    const double lim = axis_limit(sh->axis, sh->axis == AX_CLIMB ? 1.0 : DEG);
    if (!(fabs(a) <= lim)) {
        err_printf(PyExc_ValueError, "%s %s: the amplitude %g is beyond +-%g %s", opt, v, a, lim,
                   sh->axis == AX_CLIMB ? "m/s" : (sh->axis == AX_YAW ? "deg/s" : "deg or deg/s"));
        return -1;
    }
    sh->amp = sh->axis == AX_CLIMB ? a : a * DEG;
    sh->t0 = t0;
    sh->t1 = t1;
    if (kind == 1 && !(t1 > 0)) {
        PyErr_Format(PyExc_ValueError, "%s %s: the width must be > 0", opt, v);
        return -1;
    }
    if (kind == 2 && !(t1 > t0)) {
        PyErr_Format(PyExc_ValueError, "%s %s: expected T1 > T0", opt, v);
        return -1;
    }
    return 0;
}

/* _simulate(values, by_pitch, general, ..., controller, command_path,
 * command_text, shapes, gust, on_ground, schedule, stop_on_touchdown,
 * duration, output_step, tolerance): jp-sim's run ->
 * (columns, rows, info) */
static PyObject *Model_simulate(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {TRIM_KW, "name", "controller", "command_path", "command_text",
                          "shapes", "gust", "on_ground", "schedule", "stop_on_touchdown",
                          "duration", "output_step", "tolerance", NULL};
    PyObject *values, *wind = Py_None, *cpath = Py_None, *ctext = Py_None, *shapes_o = Py_None,
                      *gust_o = Py_None;
    int by_pitch = 0, general = 0, cold = 0, on_ground = 0, schedule = 1, stop_td = 0;
    double climb = 0, turn = 0, heading = 0, sideslip = 0, alt = 100.0;
    double duration = 10.0, dt = 0.01, tol = 1e-7;
    const char *vname = "speed", *ctl = "attitude";
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|ppdddddOpssOOOOpppddd:_simulate", kwl, &values,
                                     &by_pitch, &general, &climb, &turn, &heading, &sideslip,
                                     &alt, &wind, &cold, &vname, &ctl, &cpath, &ctext, &shapes_o,
                                     &gust_o, &on_ground, &schedule, &stop_td, &duration, &dt,
                                     &tol))
        return NULL;
    if (!ready(self))
        return NULL;
    const int mode = jp_ctl_mode_parse(ctl);
    if (mode < 0) {
        PyErr_Format(PyExc_ValueError, "controller '%s': expected none, rate or attitude", ctl);
        return NULL;
    }
    if (!(duration > 0 && duration <= 1e6)) {
        err_printf(PyExc_ValueError, "duration %g: expected a time in (0, 1e6] s", duration);
        return NULL;
    }
    if (!(dt > 0) || !isfinite(dt)) {
        err_printf(PyExc_ValueError, "output_step %g: expected a step > 0 s", dt);
        return NULL;
    }
    if (!(tol > 0 && tol < 1)) {
        err_printf(PyExc_ValueError, "tolerance %g: expected a number in (0, 1)", tol);
        return NULL;
    }
    if (duration / dt > 1e8) {
        err_printf(PyExc_ValueError, "duration %g with output_step %g: %.3g samples, at most 1e8",
                   duration, dt, duration / dt);
        return NULL;
    }
    struct cmdctx cc;
    memset(&cc, 0, sizeof cc);
    struct gust g;
    memset(&g, 0, sizeof g);
    if (gust_o != Py_None) {
        double gv[5];
        if (small_vector(gust_o, "gust", gv, 5, 0) < 0)
            return NULL;
        memcpy(g.peak, gv, sizeof g.peak);
        g.t0 = gv[3];
        g.dur = gv[4];
        if (!(g.dur > 0) || !isfinite(g.dur) || !isfinite(g.t0)
            || !(fabs(g.peak[0]) <= 200.0 && fabs(g.peak[1]) <= 200.0 && fabs(g.peak[2]) <= 200.0)) {
            PyErr_SetString(PyExc_ValueError, "gust: expected (x, y, z, t0, duration): m/s within "
                            "+-200, s, s > 0, all finite");
            return NULL;
        }
        g.on = 1;
    }
    if (shapes_o != Py_None) {
        PyObject *seq = PySequence_Fast(shapes_o, "shapes");
        if (!seq)
            return NULL;
        const Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
        if (n > MAXSHAPES) {
            PyErr_Format(PyExc_ValueError, "at most %d command shapes (step, doublet, ramp)",
                         MAXSHAPES);
            Py_DECREF(seq);
            return NULL;
        }
        for (Py_ssize_t k = 0; k < n; k++) {
            int kind;
            const char *s;
            if (!PyArg_ParseTuple(PySequence_Fast_GET_ITEM(seq, k), "is", &kind, &s)
                || parse_shape(kind == 0 ? "step" : (kind == 1 ? "doublet" : "ramp"), s, kind,
                               &cc.sh[k]) < 0) {
                Py_DECREF(seq);
                return NULL;
            }
        }
        cc.nsh = (int)n;
        Py_DECREF(seq);
    }
    /* the command file (a path, or the text of one made from arrays) */
    if (cpath != Py_None || ctext != Py_None) {
        PyObject *pb = NULL;
        const char *name = "command";
        FILE *fp = NULL;
        char err[512];
        if (cpath != Py_None) {
            if (!PyUnicode_FSConverter(cpath, &pb))
                return NULL;
            name = PyBytes_AS_STRING(pb);
            struct stat st;
            if (stat(name, &st) == 0 && S_ISDIR(st.st_mode)) {
                PyErr_Format(PyExc_ValueError, "command %s: is a directory (expected a CSV file)",
                             name);
                Py_DECREF(pb);
                return NULL;
            }
            fp = fopen(name, "r");
            if (!fp) {
                PyErr_Format(PyExc_FileNotFoundError, "command %s: %s", name, strerror(errno));
                Py_DECREF(pb);
                return NULL;
            }
        } else {
            char *buf;
            Py_ssize_t len;
            if (PyBytes_AsStringAndSize(ctext, &buf, &len) < 0)
                return NULL;
            fp = fmemopen(buf, (size_t)len, "r");
            if (!fp)
                return PyErr_NoMemory();
        }
        int st2;
        Py_BEGIN_ALLOW_THREADS
        st2 = simcmd_parse(fp, name, mode, &cc.s, err, sizeof err);
        fclose(fp);
        Py_END_ALLOW_THREADS
        Py_XDECREF(pb);
        if (st2 != 0) {
            simcmd_free(&cc.s);
            PyErr_SetString(PyExc_ValueError, err);
            return NULL;
        }
    }
    struct trim_args a;
    if (trim_args_init(&a, self, values, by_pitch, general, climb, turn, heading, sideslip, alt,
                       wind, cold, vname) < 0) {
        simcmd_free(&cc.s);
        return NULL;
    }
    PyObject *ret = NULL;
    if (a.t.n != 1) {
        PyErr_SetString(PyExc_ValueError, "the start is one operating point: give one value "
                        "of speed or pitch_down_deg");
        goto done;
    }
    const struct jp_model *m = a.m;
    const int jetpack = jp_model_jetpack_shaped(m, NULL, 0);
    const struct jp_params *p = jp_model_params(m);
    struct jp_opspec spec;
    trimcli_spec(&a.t, m, 0, &spec);
    struct jp_trim_result tr;
    int tst;
    Py_BEGIN_ALLOW_THREADS
    tst = jp_trim(m, &spec, NULL, &tr);
    Py_END_ALLOW_THREADS
    if (tst != JP_TRIM_CONVERGED) {
        PyErr_Format(ModelError, "no trim at the start point: %s", tr.reason);
        goto done;
    }
    double x0[JP_MAX_NX];
    memcpy(x0, tr.x, sizeof x0);
    struct jp_sim_config cfg;
    jp_sim_config_init(&cfg);
    cfg.mode = mode;
    memcpy(cfg.u_trim, tr.u, sizeof cfg.u_trim);
    jp_command_of_trim(mode, tr.x, &cc.base);
    if (on_ground) {
        memset(x0, 0, sizeof x0);
        double hmax = -INFINITY;
        for (int i = 0; i < p->n_gear; i++)
            hmax = fmax(hmax, p->gear_point[i][2]);
        int nlow = 0;
        for (int i = 0; i < p->n_gear; i++)
            nlow += p->gear_point[i][2] == hmax;
        x0[JP_ZG] = p->ground - hmax + p->mass * p->gravity / (nlow * p->gear_stiffness);
        x0[JP_PSI] = a.t.heading * DEG;
        cc.base.roll = cc.base.pitch = cc.base.yaw_rate = cc.base.climb_rate = 0.0;
    }
    cfg.command = simcmd_command;
    cfg.command_ctx = &cc;
    g.base = p->wind;
    if (g.on) {
        cfg.wind = wind_at;
        cfg.wind_ctx = &g;
    }
    cfg.duration = duration;
    cfg.output_step = dt;
    cfg.stop_on_touchdown = stop_td;
    cfg.eps_abs = cfg.eps_rel = tol;
    double ff_theta[46], ff_u[46 * JP_NU];
    int no_schedule = 0;
    const char *cols[MAXCOLS];
    char gearcol[JP_MAX_GEAR][24], lcol[MAXCOLS][JP_NAME_LEN + 16];
    int nbase = NHIST;
    if (jetpack)
        for (int k = 0; k < NHIST; k++)
            cols[k] = hist_cols[k];
    else
        nbase = layout_columns(m, lcol, cols);
    for (int i = 0; i < p->n_gear; i++) {
        snprintf(gearcol[i], sizeof gearcol[i], "gear_%d_up_N", i + 1);
        cols[nbase + i] = gearcol[i];
    }
    const int ncols = nbase + p->n_gear;
    cols[nbase - 4] = mode == JP_CTL_RATE ? "cmd_roll_rate_degps" : "cmd_roll_deg";
    cols[nbase - 3] = mode == JP_CTL_RATE ? "cmd_pitch_rate_degps" : "cmd_pitch_deg";
    struct hist h = {m, jetpack, ncols, NULL, 0, 0, 0};
    cfg.output_f = hist_output;
    cfg.output_ctx = &h;
    struct jp_sim_result R;
    struct timespec t0, t1;
    Py_BEGIN_ALLOW_THREADS
    if (mode == JP_CTL_ATTITUDE && schedule) {
        const int ok = jp_sim_schedule(m, -35.0 * DEG, 10.0 * DEG, 46, ff_theta, ff_u);
        if (ok == 0) {
            no_schedule = 1;
        } else {
            cfg.n_ff = 46;
            cfg.ff_theta = ff_theta;
            cfg.ff_u = ff_u;
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &t0);
    jp_sim_run(m, &cfg, x0, &R);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    Py_END_ALLOW_THREADS
    if (h.oom) {
        free(h.v);
        PyErr_NoMemory();
        goto done;
    }
    const npy_intp dims[2] = {h.n, ncols};
    PyArrayObject *data = new_array(2, dims);
    if (!data) {
        free(h.v);
        goto done;
    }
    if (h.n)
        memcpy(PyArray_DATA(data), h.v, sizeof(double) * (size_t)h.n * (size_t)ncols);
    free(h.v);
    const char *sl[JP_SIM_MAXN];
    char sb[JP_SIM_MAXN][JP_NAME_LEN + 8];
    for (int i = 0; i < R.nx; i++)
        sl[i] = jp_sim_state_label(m, i, sb[i], sizeof sb[i], NULL);
    PyObject *info = Py_BuildValue(
        "{s:s,s:s,s:s,s:d,s:N,s:N,s:l,s:l,s:d,s:N,s:N,s:N,s:O}", "status",
        jp_sim_status_string(R.status), "reason", R.reason, "controller", jp_ctl_mode_name(mode),
        "t_end", R.t_end, "x_end", vector(R.x, R.nx), "end_states", str_list(sl, R.nx), "steps",
        R.steps, "evaluations", R.fevals,
        "wall_s", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec),
        "x_start", vector(x0, jp_model_nx(m)), "u_trim", vector(tr.u, jp_model_nu(m)),
        "schedule_warning",
        ustr(no_schedule ? "no level-flight trim at any pitch attitude from -35 to 10 deg for "
                           "the feed-forward schedule; feeding forward the start trim only, as "
                           "schedule=False" : ""),
        "schedule", (mode == JP_CTL_ATTITUDE && schedule && !no_schedule) ? Py_True : Py_False);
    if (!info) {
        Py_DECREF(data);
        goto done;
    }
    ret = Py_BuildValue("(NNN)", str_list(cols, ncols), data, info);
done:
    simcmd_free(&cc.s);
    trim_args_free(&a);
    return ret;
}

/* ---------------------------------------------------------------- sweep */

/* _sweep(values, by_pitch, ..., names, axes, modes_at, threads):
 * jp_sweep_run as jp-sweep sets it up -> dict of per-design arrays (the
 * summary row's numbers in jp-sweep's units) and the trims */
static PyObject *Model_sweep(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *kwl[] = {TRIM_KW, "name", "names", "axes", "modes_at", "threads", NULL};
    PyObject *values, *wind = Py_None, *names_o, *axes_o, *modes_o = Py_None;
    int by_pitch = 1, general = 0, cold = 0, threads = 0;
    double climb = 0, turn = 0, heading = 0, sideslip = 0, alt = 100.0;
    const char *vname = "pitch_down_deg";
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|ppdddddOpsOOOi:_sweep", kwl, &values, &by_pitch,
                                     &general, &climb, &turn, &heading, &sideslip, &alt, &wind,
                                     &cold, &vname, &names_o, &axes_o, &modes_o, &threads))
        return NULL;
    if (!ready(self))
        return NULL;
    if (threads < 0 || threads > 1024) {
        PyErr_Format(PyExc_ValueError, "threads %d: expected a whole number from 1 to 1024",
                     threads);
        return NULL;
    }
    struct trim_args a;
    if (trim_args_init(&a, self, values, by_pitch, general, climb, turn, heading, sideslip, alt,
                       wind, cold, vname) < 0)
        return NULL;
    PyObject *ret = NULL, *nseq = NULL, *aseq = NULL;
    PyArrayObject *ax[JP_SWEEP_MAXAXES] = {0}, *ma = NULL;
    struct jp_sweep_point *pts = NULL;
    double *tv = NULL;
    int n = 0;
    nseq = PySequence_Fast(names_o, "params");
    aseq = nseq ? PySequence_Fast(axes_o, "params") : NULL;
    if (!aseq)
        goto done;
    const int nax = (int)PySequence_Fast_GET_SIZE(nseq);
    if (nax < 1 || nax > JP_SWEEP_MAXAXES || PySequence_Fast_GET_SIZE(aseq) != nax) {
        PyErr_SetString(PyExc_ValueError, "params: expected one or two parameters to sweep");
        goto done;
    }
    struct jp_sweep_spec s;
    memset(&s, 0, sizeof s);
    s.n_axes = nax;
    for (int k = 0; k < nax; k++) {
        const char *nm = PyUnicode_AsUTF8(PySequence_Fast_GET_ITEM(nseq, k));
        if (!nm)
            goto done;
        char what[160];
        snprintf(what, sizeof what, "params['%s']", nm);
        ax[k] = value_list(PySequence_Fast_GET_ITEM(aseq, k), what);
        if (!ax[k])
            goto done;
        s.axis[k].name = nm;
        s.axis[k].n = (int)PyArray_DIM(ax[k], 0);
        s.axis[k].values = PyArray_DATA(ax[k]);
    }
    if (modes_o != Py_None) {
        ma = value_list(modes_o, "modes_at");
        if (!ma)
            goto done;
        if (PyArray_DIM(ma, 0) > JP_SWEEP_MAXMODES) {
            PyErr_Format(PyExc_ValueError, "modes_at: at most %d speeds", JP_SWEEP_MAXMODES);
            goto done;
        }
        s.n_modes_at = (int)PyArray_DIM(ma, 0);
        s.modes_at = PyArray_DATA(ma);
    }
    trimcli_spec(&a.t, a.m, 0, &s.trim);
    tv = malloc(sizeof(double) * (size_t)a.t.n);
    if (!tv) {
        PyErr_NoMemory();
        goto done;
    }
    for (int k = 0; k < a.t.n; k++)
        tv[k] = a.t.have_pitch ? -a.t.values[k] * DEG : a.t.values[k];
    s.n_trim = a.t.n;
    s.trim_values = tv;
    s.threads = threads;
    s.cold = a.t.cold;
    s.summary_only = 0;
    char err[1024];
    if (jp_sweep_check(a.m, &s, err, sizeof err) != JP_OK) {
        PyErr_SetString(PyExc_ValueError, err);
        goto done;
    }
    int st;
    Py_BEGIN_ALLOW_THREADS
    st = jp_sweep_run(a.m, &s, &pts, &n, err, sizeof err);
    Py_END_ALLOW_THREADS
    if (st != JP_OK) {
        PyErr_SetString(st == JP_ENOMEM ? PyExc_MemoryError : PyExc_ValueError, err);
        pts = NULL;
        goto done;
    }
    int ctl[4];
    jp_model_axis_controls(a.m, ctl, NULL, 0);
    const struct jp_layout *L = jp_model_layout(a.m);
    const int pitch_angle = L->control[ctl[JP_AXIS_PITCH]].is_angle;
    const double cs = pitch_angle ? DEG : 1.0;
    const int nt = a.t.n, nm = s.n_modes_at, nx = jp_model_nx(a.m), nu = jp_model_nu(a.m);
    const npy_intp d1[1] = {n}, d2[2] = {n, nax}, dm[2] = {n, nm}, dt[2] = {n, nt},
                   dx[3] = {n, nt, nx}, du[3] = {n, nt, nu};
    enum { NS = 10 };
    static const char *const sn[NS] = {"n_trimmed", "hover_throttle", "pitch_max_abs",
                                       "pitch_max_at_pitch_down_deg",
                                       "pitch_zero_cross_pitch_down_deg",
                                       "max_trimmable_pitch_down_deg", "control_margin",
                                       "airspeed_at_max_trimmable_mps", "design", "valid"};
    PyArrayObject *c[NS];
    for (int j = 0; j < NS; j++)
        c[j] = new_array(1, d1);
    PyArrayObject *vals = new_array(2, d2), *mr = new_array(2, dm), *td = new_array(2, dm);
    PyArrayObject *X = new_array(3, dx), *U = new_array(3, du), *RES = new_array(2, dt);
    PyObject *reason = PyList_New(n), *unst = PyList_New(n), *tstat = PyList_New(n);
    PyObject *d = PyDict_New();
    int bad = !vals || !mr || !td || !X || !U || !RES || !reason || !unst || !tstat || !d;
    for (int j = 0; j < NS; j++)
        bad |= !c[j];
    for (int i = 0; i < n && !bad; i++) {
        const struct jp_sweep_point *p = &pts[i];
        const double v[NS] = {
            p->n_trimmed, p->hover_throttle, p->eta_max_abs / cs,
            a.t.have_pitch && p->eta_max_index >= 0 ? a.t.values[p->eta_max_index]
                                                    : p->eta_max_at / DEG,
            p->eta_zero_cross / DEG,
            a.t.have_pitch && p->max_trimmable_index >= 0 ? a.t.values[p->max_trimmable_index]
                                                          : p->max_trimmable / DEG,
            p->margin / cs, p->airspeed_at_max, p->design, p->valid};
        for (int j = 0; j < NS; j++)
            ((double *)PyArray_DATA(c[j]))[i] = v[j];
        for (int k = 0; k < nax; k++)
            ((double *)PyArray_DATA(vals))[i * nax + k] = p->value[k];
        PyObject *ul = PyList_New(nm), *sl = PyList_New(nt);
        if (!ul || !sl) {
            Py_XDECREF(ul);
            Py_XDECREF(sl);
            bad = 1;
            break;
        }
        for (int k = 0; k < nm; k++) {
            ((double *)PyArray_DATA(mr))[i * nm + k] = p->max_real[k];
            ((double *)PyArray_DATA(td))[i * nm + k] = p->t_double[k];
            PyList_SET_ITEM(ul, k, ustr(p->unstable[k]));
        }
        for (int q = 0; q < nt; q++) {
            const struct jp_trim_result *r = p->trims ? &p->trims[q].r : NULL;
            double *xr = (double *)PyArray_DATA(X) + ((size_t)i * nt + q) * nx;
            double *ur = (double *)PyArray_DATA(U) + ((size_t)i * nt + q) * nu;
            for (int z = 0; z < nx; z++)
                xr[z] = r ? r->x[z] : NAN;
            for (int z = 0; z < nu; z++)
                ur[z] = r ? r->u[z] : NAN;
            ((double *)PyArray_DATA(RES))[i * nt + q] = r ? r->residual : NAN;
            PyList_SET_ITEM(sl, q, ustr(r ? jp_trim_status_string(r->status) : "invalid"));
        }
        PyList_SET_ITEM(unst, i, ul);
        PyList_SET_ITEM(tstat, i, sl);
        PyList_SET_ITEM(reason, i, ustr(p->reason));
    }
    if (bad) {
        for (int j = 0; j < NS; j++)
            Py_XDECREF(c[j]);
        Py_XDECREF(vals);
        Py_XDECREF(mr);
        Py_XDECREF(td);
        Py_XDECREF(X);
        Py_XDECREF(U);
        Py_XDECREF(RES);
        Py_XDECREF(reason);
        Py_XDECREF(unst);
        Py_XDECREF(tstat);
        Py_XDECREF(d);
        goto done;
    }
    for (int j = 0; j < NS; j++)
        put(d, sn[j], (PyObject *)c[j]);
    put(d, "values", (PyObject *)vals);
    put(d, "max_real", (PyObject *)mr);
    put(d, "t_double", (PyObject *)td);
    put(d, "unstable", unst);
    put(d, "reason", reason);
    put(d, "trim_x", (PyObject *)X);
    put(d, "trim_u", (PyObject *)U);
    put(d, "trim_residual", (PyObject *)RES);
    put(d, "trim_status", tstat);
    put(d, "pitch_control", ustr(L->control[ctl[JP_AXIS_PITCH]].name));
    put(d, "pitch_angle", PyBool_FromLong(pitch_angle));
    ret = d;
done:
    if (pts)
        jp_sweep_free(pts, n);
    free(tv);
    for (int k = 0; k < JP_SWEEP_MAXAXES; k++)
        Py_XDECREF(ax[k]);
    Py_XDECREF(ma);
    Py_XDECREF(nseq);
    Py_XDECREF(aseq);
    trim_args_free(&a);
    return ret;
}

/* ---------------------------------------------------------------- fit */

/* The data columns' names for this aircraft, as jp-trim and jp-sim write
 * them: (trim labels, flight labels) in identify.h's column order. */
static PyObject *Model_fit_columns(ModelObject *self, PyObject *noargs)
{
    (void)noargs;
    if (!ready(self))
        return NULL;
    char b[JP_FIT_NCOL + JP_FF_NCOL][64];
    const char *t[JP_FIT_NCOL], *f[JP_FF_NCOL];
    for (int q = 0; q < JP_FIT_NCOL; q++)
        t[q] = jp_fit_column_label(self->m, q, b[q], sizeof b[q]);
    for (int q = 0; q < JP_FF_NCOL; q++)
        f[q] = jp_fit_flight_column_label(self->m, q, b[JP_FIT_NCOL + q], sizeof b[0]);
    PyObject *a = str_list(t, JP_FIT_NCOL), *c = str_list(f, JP_FF_NCOL);
    if (!a || !c) {
        Py_XDECREF(a);
        Py_XDECREF(c);
        return NULL;
    }
    return Py_BuildValue("(NN)", a, c);
}

/* jp-fit's columns of a history's every state and control (jp-sim's
 * names), each with its factor to SI: [(name, to_si, is_control,
 * required)] */
static PyObject *Model_state_columns(ModelObject *self, PyObject *noargs)
{
    (void)noargs;
    if (!ready(self))
        return NULL;
    PyObject *l = PyList_New(self->nx + self->nu);
    if (!l)
        return NULL;
    for (int q = 0; q < self->nx + self->nu; q++) {
        const int ctl = q >= self->nx, i = ctl ? q - self->nx : q;
        char name[64];
        double to_si = 1.0;
        if (ctl) {
            jp_model_control_column(self->m, i, name, sizeof name);
            to_si = jp_model_layout(self->m)->control[i].is_angle ? DEG : 1.0;
        } else {
            trimcli_state_column(self->m, i, name, sizeof name, &to_si);
        }
        PyList_SET_ITEM(l, q, Py_BuildValue("(sdOO)", name, to_si, ctl ? Py_True : Py_False,
                                            ctl || (i != JP_XG && i != JP_YG) ? Py_True
                                                                              : Py_False));
    }
    return l;
}

/* a 1-D double array of n values from o (None: NULL, kept in *keep) */
static const double *fit_vector(PyObject *o, npy_intp n, PyObject **keep, const char *what)
{
    *keep = NULL;
    if (o == Py_None)
        return NULL;
    PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(o, NPY_DOUBLE, 1, 1, NPY_ARRAY_CARRAY_RO);
    if (!a) {
        PyErr_Clear();
        err_printf(PyExc_TypeError, "%s: expected a 1-D array of numbers", what);
        return NULL;
    }
    if (PyArray_DIM(a, 0) != n) {
        err_printf(PyExc_ValueError, "%s: %ld values, expected %ld", what, (long)PyArray_DIM(a, 0),
                   (long)n);
        Py_DECREF(a);
        return NULL;
    }
    *keep = (PyObject *)a;
    return PyArray_DATA(a);
}

/* _fit(free, op, by, meas, sigma, dt, mode, hold, cmd, fmeas, fsigma, x0, ctl)
 * -> dict: jp-fit's call of jp_fit_all on trims (op: the operating points
 * or None; meas: 4 arrays or None in identify.h's order; sigma: 4 floats)
 * and a flight (dt > 0; mode, hold as jp_flight_data; cmd: 4 arrays or
 * None in SI; fmeas: 6 arrays or None; fsigma: 6 floats), free a list of
 * (name, lo, hi) with lo, hi None for an unbounded parameter. */
static PyObject *Model_fit(ModelObject *self, PyObject *args)
{
    PyObject *free_l, *op, *meas, *sigma, *cmd, *fmeas, *fsigma, *x0 = Py_None, *ctl = Py_None;
    int by, mode, hold;
    double dt;
    if (!ready(self)
        || !PyArg_ParseTuple(args, "OOiOOdiiOOO|OO", &free_l, &op, &by, &meas, &sigma, &dt, &mode,
                             &hold, &cmd, &fmeas, &fsigma, &x0, &ctl))
        return NULL;
    struct jp_fit_param fp[JP_FIT_MAXP];
    const Py_ssize_t np = PySequence_Length(free_l);
    if (np < 1 || np > JP_FIT_MAXP) {
        err_printf(PyExc_ValueError, "free: expected 1 to %d parameters", JP_FIT_MAXP);
        return NULL;
    }
    for (Py_ssize_t k = 0; k < np; k++) {
        PyObject *it = PySequence_GetItem(free_l, k);
        const char *name;
        PyObject *lo, *hi;
        if (!it || !PyArg_ParseTuple(it, "sOO", &name, &lo, &hi)) {
            Py_XDECREF(it);
            return NULL;
        }
        memset(&fp[k], 0, sizeof fp[k]);
        snprintf(fp[k].name, sizeof fp[k].name, "%s", name);
        if (lo != Py_None || hi != Py_None) {
            fp[k].bounded = 1;
            fp[k].lo = PyFloat_AsDouble(lo);
            fp[k].hi = PyFloat_AsDouble(hi);
        }
        Py_DECREF(it);
        if (PyErr_Occurred())
            return NULL;
    }
    PyObject *keep[JP_FIT_NCOL + 4 + JP_FF_NCOL + 2 + JP_MAX_NU] = {0};
    int nk = 0, rc = -1;
    PyObject *ret = NULL;
    struct jp_trim_data d;
    struct jp_flight_data f;
    memset(&d, 0, sizeof d);
    memset(&f, 0, sizeof f);
    const int have_t = op != Py_None, have_f = dt > 0.0;
    if (have_t) {
        PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(op, NPY_DOUBLE, 1, 1,
                                                            NPY_ARRAY_CARRAY_RO);
        if (!a)
            return NULL;
        keep[nk++] = (PyObject *)a;
        d.n = (int)PyArray_DIM(a, 0);
        d.op = PyArray_DATA(a);
        d.by = by;
        for (int q = 0; q < JP_FIT_NCOL; q++) {
            PyObject *o = PySequence_GetItem(meas, q);
            d.meas[q] = o ? fit_vector(o, d.n, &keep[nk], "trims") : NULL;
            Py_XDECREF(o);
            nk += keep[nk] != NULL;
            if (PyErr_Occurred())
                goto out;
            PyObject *sg = PySequence_GetItem(sigma, q);
            d.sigma[q] = sg ? PyFloat_AsDouble(sg) : 0.0;
            Py_XDECREF(sg);
        }
    }
    if (have_f) {
        f.dt = dt;
        f.mode = mode;
        f.hold = hold;
        Py_ssize_t n = -1;
        for (int q = 0; q < JP_FF_NCOL && n < 0; q++) {
            PyObject *o = PySequence_GetItem(fmeas, q);
            if (o && o != Py_None)
                n = PySequence_Length(o);
            Py_XDECREF(o);
        }
        f.n = (int)n;
        for (int a = 0; a < 4; a++) {
            PyObject *o = PySequence_GetItem(cmd, a);
            f.cmd[a] = o ? fit_vector(o, n, &keep[nk], "flight commands") : NULL;
            Py_XDECREF(o);
            nk += keep[nk] != NULL;
            if (PyErr_Occurred())
                goto out;
        }
        if (mode == JP_CTL_NONE) {
            /* the open-loop replay: the recorded initial state and controls */
            f.x0 = fit_vector(x0, self->nx, &keep[nk], "flight initial state");
            nk += keep[nk] != NULL;
            for (int a = 0; a < self->nu && !PyErr_Occurred(); a++) {
                PyObject *o = PySequence_GetItem(ctl, a);
                f.ctl[a] = o ? fit_vector(o, n, &keep[nk], "flight controls") : NULL;
                Py_XDECREF(o);
                nk += keep[nk] != NULL;
            }
            if (PyErr_Occurred())
                goto out;
        }
        for (int q = 0; q < JP_FF_NCOL; q++) {
            PyObject *o = PySequence_GetItem(fmeas, q);
            f.meas[q] = o ? fit_vector(o, n, &keep[nk], "flight") : NULL;
            Py_XDECREF(o);
            nk += keep[nk] != NULL;
            if (PyErr_Occurred())
                goto out;
            PyObject *sg = PySequence_GetItem(fsigma, q);
            f.sigma[q] = sg ? PyFloat_AsDouble(sg) : 0.0;
            Py_XDECREF(sg);
        }
    }
    if (PyErr_Occurred())
        goto out;
    struct jp_fit_result *R = malloc(sizeof *R);
    if (!R) {
        PyErr_NoMemory();
        goto out;
    }
    const struct jp_params *base = jp_model_params(self->m);
    Py_BEGIN_ALLOW_THREADS
    jp_fit_all(base, fp, (int)np, have_t ? &d : NULL, have_f ? &f : NULL, NULL, R);
    Py_END_ALLOW_THREADS
    const npy_intp dn[1] = {np}, dc[2] = {np, np}, da[1] = {JP_FIT_NALL};
    PyArrayObject *est = new_array(1, dn), *se = new_array(1, dn), *cor = new_array(2, dc);
    PyArrayObject *rms = new_array(1, da), *bias = new_array(1, da), *theil = new_array(1, da);
    PyArrayObject *sig = new_array(1, da), *sdof = new_array(1, da);
    PyObject *st = PyList_New(np), *wl = PyList_New(R->nwarnings), *nu = PyList_New(JP_FIT_NALL),
             *se_from = PyList_New(JP_FIT_NALL);
    if (!est || !se || !cor || !rms || !bias || !theil || !sig || !sdof || !st || !wl || !nu
        || !se_from) {
        Py_XDECREF(est), Py_XDECREF(se), Py_XDECREF(cor), Py_XDECREF(rms), Py_XDECREF(bias);
        Py_XDECREF(theil), Py_XDECREF(sig), Py_XDECREF(sdof), Py_XDECREF(st), Py_XDECREF(wl);
        Py_XDECREF(nu), Py_XDECREF(se_from);
        free(R);
        goto out;
    }
    for (Py_ssize_t k = 0; k < np; k++) {
        ((double *)PyArray_DATA(est))[k] = R->estimate[k];
        ((double *)PyArray_DATA(se))[k] = R->std_error[k];
        for (Py_ssize_t l = 0; l < np; l++)
            ((double *)PyArray_DATA(cor))[k * np + l] = R->correlation[k][l];
        PyList_SET_ITEM(st, k, ustr(jp_fit_param_status_name(R->param_status[k])));
    }
    for (int q = 0; q < JP_FIT_NALL; q++) {
        ((double *)PyArray_DATA(rms))[q] = R->n_used[q] ? R->rms[q] : NAN;
        ((double *)PyArray_DATA(bias))[q] = R->n_used[q] ? R->bias[q] : NAN;
        ((double *)PyArray_DATA(theil))[q] = R->n_used[q] ? R->theil[q] : NAN;
        ((double *)PyArray_DATA(sig))[q] = R->n_used[q] ? R->sigma[q] : NAN;
        ((double *)PyArray_DATA(sdof))[q] = R->n_used[q] ? R->sigma_dof[q] : NAN;
        PyList_SET_ITEM(nu, q, PyLong_FromLong(R->n_used[q]));
        PyList_SET_ITEM(se_from, q, ustr(R->sigma_estimated[q] ? "estimated" : "given"));
    }
    for (int k = 0; k < R->nwarnings; k++)
        PyList_SET_ITEM(wl, k, ustr(R->warnings[k]));
    ret = Py_BuildValue("{s:i,s:s,s:N,s:N,s:N,s:N,s:d,s:i,s:d,s:s,s:N,s:s,s:O,s:i,s:i,s:i,"
                        "s:N,s:N,s:N,s:N,s:N,s:N,s:N}",
                        "status", R->status, "reason", R->reason, "estimate", est, "std_error", se,
                        "correlation", cor, "param_status", st, "chi2", R->chi2, "dof", R->dof,
                        "p_value", R->p_value, "goodness_of_fit", jp_fit_gof_name(R->gof),
                        "warnings", wl, "warning", R->warning,
                        "unidentifiable", R->unidentifiable ? Py_True : Py_False,
                        "rejected_steps", R->rejected, "iterations", R->iterations,
                        "fevals", R->fevals, "rms", rms, "bias", bias, "theil_u", theil,
                        "sigma", sig, "sigma_dof", sdof, "n_used", nu, "sigma_from", se_from);
    free(R);
    rc = 0;
out:
    for (int k = 0; k < nk; k++)
        Py_XDECREF(keep[k]);
    return rc == 0 ? ret : NULL;
}

/* @@MORE@@ */

/* ------------------------------------------------------------- module */

static PyMethodDef Model_methods[] = {
    {"_names", (PyCFunction)Model_names, METH_NOARGS, "state and control names and units"},
    {"_control_info", (PyCFunction)Model_control_info, METH_NOARGS, "control ranges, axes"},
    {"_param", (PyCFunction)Model_param, METH_O, "a parameter's value (file units)"},
    {"_param_names", (PyCFunction)Model_param_names, METH_NOARGS, "the parameter names"},
    {"f", (PyCFunction)(void (*)(void))Model_f, METH_VARARGS | METH_KEYWORDS,
     "f(x, u, wind=None) -> xdot: the model's state derivatives, broadcast over points"},
    {"_breakdown", (PyCFunction)(void (*)(void))Model_breakdown, METH_VARARGS | METH_KEYWORDS,
     "the breakdown's values"},
    {"_hover_point", (PyCFunction)(void (*)(void))Model_hover_point,
     METH_VARARGS | METH_KEYWORDS, "the closed-form hover point"},
    {"_trim", (PyCFunction)(void (*)(void))Model_trim, METH_VARARGS | METH_KEYWORDS,
     "jp-trim's rows"},
    {"_linearise", (PyCFunction)(void (*)(void))Model_linearise, METH_VARARGS | METH_KEYWORDS,
     "jp-lin's points"},
    {"_simulate", (PyCFunction)(void (*)(void))Model_simulate, METH_VARARGS | METH_KEYWORDS,
     "jp-sim's run"},
    {"_sweep", (PyCFunction)(void (*)(void))Model_sweep, METH_VARARGS | METH_KEYWORDS,
     "jp-sweep's run"},
    {"_fit_columns", (PyCFunction)Model_fit_columns, METH_NOARGS,
     "the data columns' names: (trim, flight)"},
    {"_fit", (PyCFunction)Model_fit, METH_VARARGS, "jp-fit's fit"},
    {"_state_columns", (PyCFunction)Model_state_columns, METH_NOARGS,
     "a history's state and control columns, with their factors to SI"},
    /* @@METHODS@@ */
    {NULL, NULL, 0, NULL}};

static PyObject *Model_get_nx(ModelObject *self, void *c)
{
    (void)c;
    if (!ready(self))
        return NULL;
    return PyLong_FromLong(self->nx);
}

static PyObject *Model_get_nu(ModelObject *self, void *c)
{
    (void)c;
    if (!ready(self))
        return NULL;
    return PyLong_FromLong(self->nu);
}

static PyGetSetDef Model_getset[] = {
    {"nx", (getter)Model_get_nx, NULL, "number of states", NULL},
    {"nu", (getter)Model_get_nu, NULL, "number of controls", NULL},
    {NULL, NULL, NULL, NULL, NULL}};

static PyTypeObject ModelType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "jetpack._jetpack.Model",
    .tp_basicsize = sizeof(ModelObject),
    .tp_dealloc = (destructor)Model_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_doc = "The library's model of one aircraft (jetpack.Aircraft)",
    .tp_methods = Model_methods,
    .tp_getset = Model_getset,
    .tp_init = (initproc)Model_init,
    .tp_new = PyType_GenericNew,
};

static PyMethodDef module_methods[] = {
    {"param_unit", mod_param_unit, METH_O, "param_unit(name) -> the unit in aircraft files"},
    {"param_range", mod_param_range, METH_O,
     "param_range(name) -> (lo, hi) the library accepts, or None"},
    /* @@MODMETHODS@@ */
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_jetpack",
                                    "The jetpack library on numpy arrays (see jetpack)", -1,
                                    module_methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__jetpack(void)
{
    import_array();
    /* GSL's default handler aborts the process; the library checks every
     * return code (as the apps, cli_init) */
    gsl_set_error_handler_off();
    if (PyType_Ready(&ModelType) < 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (!m)
        return NULL;
    ModelError = PyErr_NewExceptionWithDoc(
        "jetpack.ModelError",
        "The model cannot be evaluated at a point (the library's message: jp_f_explain); "
        "attributes index (the point's index), status, reason.",
        PyExc_ValueError, NULL);
    Py_INCREF(&ModelType);
    if (!ModelError || PyModule_AddObject(m, "Model", (PyObject *)&ModelType) < 0
        || PyModule_AddObject(m, "ModelError", ModelError) < 0
        || PyModule_AddStringConstant(m, "version", JP_VERSION) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(ModelError);
    return m;
}
