"""jetpack: the Jetpack flight-dynamics library on numpy arrays.

The model, trims, linear models, modes, sweeps and simulations of the
library, with the apps' numbers bit for bit (the same calls with the same
options) and the library's messages as exceptions.  See doc/python.md.

    >>> import jetpack, numpy as np
    >>> ac = jetpack.load("p11")
    >>> t = ac.trim_level(pitch_down_deg=np.arange(31))
    >>> t.airspeed_mps[10], t.eta_deg[10]
"""
import os as _os
from collections.abc import Mapping as _Mapping

import numpy as _np

from . import _jetpack
from . import _paths
from ._jetpack import ModelError, param_range, param_unit
from ._results import FitResult, Linear, SimResult, SweepResult, TrimResult, _as_values

__all__ = ["load", "Aircraft", "ModelError", "param_unit", "param_range",
           "find_aircraft", "aircraft_dirs", "TrimResult", "Linear",
           "SimResult", "SweepResult", "FitResult", "FitError", "fit", "version"]

version = _jetpack.version
__version__ = version


def aircraft_dirs():
    """The directories an aircraft name is looked up in, in order:
    $JETPACK_AIRCRAFT_PATH (colon-separated), then the source tree's
    studies/aircraft (package in a build tree) or the installed data
    directory (installed package)."""
    env = _os.environ.get("JETPACK_AIRCRAFT_PATH")
    dirs = [d for d in env.split(":") if d] if env else []
    return dirs + _paths.aircraft_dirs()


def find_aircraft(spec):
    """The path of the aircraft file spec: a path if it has a '/' or ends in
    .ini, else NAME.ini in aircraft_dirs(); FileNotFoundError says where it
    looked (the apps' rule and message)."""
    spec = _os.fsdecode(spec) if isinstance(spec, (bytes, _os.PathLike)) else spec
    if not isinstance(spec, str):
        raise TypeError("aircraft: expected a name or a path (str), got %s"
                        % type(spec).__name__)
    if not spec:
        raise ValueError("aircraft: expected a name or a path, got ''")
    if "/" in spec or (len(spec) > 4 and spec.endswith(".ini")):
        if _os.path.isfile(spec):
            return spec
        if _os.path.isdir(spec):
            raise FileNotFoundError("%s: is a directory (expected an aircraft file)" % spec)
        raise FileNotFoundError("%s: no such aircraft file" % spec)
    tried = []
    for d in aircraft_dirs():
        cand = _os.path.join(d, spec + ".ini")
        if _os.path.isfile(cand):
            return cand
        tried.append(cand)
    raise FileNotFoundError(
        "aircraft '%s' not found (looked for %s); give a path to an .ini file or set "
        "JETPACK_AIRCRAFT_PATH" % (spec, ", ".join(tried)))


def _set_value(key, v):
    if isinstance(v, str):
        return v
    if isinstance(v, (bool, _np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (int, _np.integer)):
        return str(int(v))
    if isinstance(v, (float, _np.floating)):
        return repr(float(v))
    if isinstance(v, (list, tuple, _np.ndarray)):
        return ",".join(_set_value(key, x) for x in _np.asarray(v, dtype=float).ravel())
    raise TypeError("set: the value of '%s': expected a number, a list of numbers or a string, "
                    "got %s" % (key, type(v).__name__))


def _sets(d, what="set"):
    if d is None:
        return []
    if not isinstance(d, _Mapping):
        raise TypeError("%s: expected a dict of parameter names to values, got %s"
                        % (what, type(d).__name__))
    out = []
    for k, v in d.items():
        if not isinstance(k, str):
            raise TypeError("%s: parameter names are strings, got %r" % (what, k))
        if "=" in k or "\n" in k or "\0" in k:
            raise ValueError("%s: '%s' is not a parameter name" % (what, k))
        out.append("%s=%s" % (k, _set_value(k, v)))
    return out


def load(aircraft="p11", set=None):
    """The Aircraft of an aircraft file: a name (p11, p11-original,
    single-duct, tandem, quad: studies/aircraft) or a path; set a dict of
    overrides as --set takes them ({"duct.position.z": 0.1,
    "duct.position": [0, 0.55, 0.1]}).  FileNotFoundError for a missing
    file, ValueError with the file's problems (FILE:LINE: ...)."""
    path = find_aircraft(aircraft)
    return Aircraft(path, _sets(set))


class _Params(_Mapping):
    """The aircraft's parameters by their aircraft-file names (params.h):
    SI units, angles in degrees; read only (Aircraft.with_params)."""

    def __init__(self, ac):
        self._ac = ac
        self._names = None

    def __getitem__(self, name):
        if not isinstance(name, str):
            raise KeyError(name)
        return self._ac._param(name)

    def _keys(self):
        if self._names is None:
            self._names = self._ac._param_names()
        return self._names

    def __iter__(self):
        return iter(self._keys())

    def __len__(self):
        return len(self._keys())

    def __contains__(self, name):
        try:
            self[name]
            return True
        except KeyError:
            return False

    def __repr__(self):
        return "<parameters of %s: %d>" % (self._ac.name, len(self))


def _opt_float(name, v):
    if isinstance(v, (bool, _np.bool_)) or not isinstance(v, (int, float, _np.integer, _np.floating)):
        raise TypeError("%s: expected a number, got %s" % (name, type(v).__name__))
    return float(v)


class Aircraft(_jetpack.Model):
    """One aircraft (jetpack.load): the model and every analysis of it.
    Immutable (with_params makes a changed copy), and safe to share between
    threads."""

    def __init__(self, path, sets=()):
        sets = list(sets)
        super().__init__(path, sets)
        self.path = path
        self._sets = sets
        (self.states, self.state_units, self.controls, self.control_units,
         self.control_columns, self.name) = self._names()
        self.params = _Params(self)

    def __repr__(self):
        return "<jetpack.Aircraft %s (%s): %d states, %d controls>" % (
            self.name, self.path, self.nx, self.nu)

    def __reduce__(self):
        return (Aircraft, (self.path, self._sets))

    def param_unit(self, name):
        """The unit of a parameter in aircraft files ("m", "deg", ...)."""
        return param_unit(name)

    def param_range(self, name):
        """The range (lo, hi) the library accepts for a parameter, or None."""
        return param_range(name)

    def control_info(self):
        """Per control: (lo, hi) in u's units (rad, -), the axis it commands
        and whether it is an angle."""
        return [dict(name=n, lo=lo, hi=hi, axis=ax, angle=bool(a))
                for n, (lo, hi, ax, a) in zip(self.controls, self._control_info())]

    def with_params(self, params):
        """A copy with parameters changed ({name: value}, as set in load)."""
        return Aircraft(self.path, self._sets + _sets(params, "params"))

    def hover_point(self, altitude=10.0):
        """The closed-form hover point (x, u) at altitude m above ground
        (jp-eval --hover)."""
        x, u, _ok = self._hover_point(_opt_float("altitude", altitude))
        return x, u

    def breakdown(self, x, u, wind=None):
        """Every component's force and moment at the points (x, u): a dict of
        arrays of the points' shape, keyed "part.quantity" as jp-eval
        --breakdown --format csv names them ("total.Fz_N",
        "duct_RH_thrust.Fx_N", "duct_RH.V1_mps"), plus "xdot.NAME" and
        airspeed, vane deflections and engine throttles."""
        names, vals, xd, shape = self._breakdown(x, u, wind)
        shape = tuple(shape)
        out = {}
        xn = ["%s_dot" % s for s in self.states]
        for i, n in enumerate(xn):
            out["xdot." + n] = xd[:, i].reshape(shape)
        for i, n in enumerate(names):
            out[n] = vals[:, i].reshape(shape)
        return out

    # ------------------------------------------------------------ trims
    def _trim_run(self, values, name, by_pitch, general, **kw):
        d = self._trim(values, by_pitch=by_pitch, general=general, name=name, **kw)
        spec = dict(by_pitch=by_pitch, general=general, values=_as_values(values), **kw)
        return TrimResult(self, d, spec)

    def trim_level(self, pitch_down_deg=None, speed=None, altitude=100.0, cold=False):
        """Level trims along pitch-down attitudes (deg; Figure 12: unknowns
        airspeed, eta, throttle) or airspeeds (m/s: unknowns pitch, eta,
        throttle), each warm-started from the last, as jp-trim --pitch or
        --speed.  Default: pitch_down_deg 0..30 by 1.  Returns a TrimResult
        with jp-trim's columns; a point that does not trim is data (status,
        reason)."""
        if pitch_down_deg is not None and speed is not None:
            raise ValueError("trim_level: give one of pitch_down_deg and speed")
        if speed is None:
            v = _np.arange(31.0) if pitch_down_deg is None else pitch_down_deg
            return self._trim_run(v, "pitch_down_deg", True, False,
                                  altitude=_opt_float("altitude", altitude), cold=bool(cold))
        return self._trim_run(speed, "speed", False, False,
                              altitude=_opt_float("altitude", altitude), cold=bool(cold))

    def trim(self, speed=None, climb=0.0, turn_rate=0.0, sideslip=0.0, wind=None, heading=0.0,
             altitude=100.0, pitch_down_deg=None, cold=False):
        """General steady flight (6-DOF), as jp-trim with --climb, --wind,
        --turn-rate, --heading, --sideslip: speed the horizontal speed over
        the ground (m/s, default 0) or pitch_down_deg given (deg), climb
        (m/s, up), turn_rate (deg/s, right), sideslip (deg, track relative
        to the nose), heading (deg), wind (north, east, down, m/s; the way
        the air moves), altitude (m above ground).  Returns a TrimResult
        with the general columns (phi_deg, xi_deg, zeta_deg too)."""
        kw = dict(climb=_opt_float("climb", climb), turn_rate=_opt_float("turn_rate", turn_rate),
                  heading=_opt_float("heading", heading),
                  sideslip=_opt_float("sideslip", sideslip),
                  altitude=_opt_float("altitude", altitude), wind=wind, cold=bool(cold))
        if pitch_down_deg is not None and speed is not None:
            raise ValueError("trim: give one of speed and pitch_down_deg")
        if pitch_down_deg is not None:
            return self._trim_run(pitch_down_deg, "pitch_down_deg", True, True, **kw)
        return self._trim_run(0.0 if speed is None else speed, "speed", False, True, **kw)

    # --------------------------------------------------- linearisation
    def linearise(self, point=None, outputs=None, stencil=4, model="rigid", closed_loop=None,
                  pitch_down_deg=None, track_step=0.1, local_velocity=False, keep_going=False,
                  **trim_options):
        """The linear model at an operating point, as jp-lin: the point
        trimmed (point: an airspeed in m/s for a level trim, or a
        TrimResult whose operating points are used; pitch_down_deg instead:
        level trims at those attitudes; trim_options: climb, turn_rate,
        sideslip, heading, wind, altitude make them general as in trim),
        then A = df/dx, B = df/du by central differences (stencil 2 or 4)
        with error bounds, C and D of the outputs (linear.h's names), the
        modes of the reduced model (rigid, long, lat), closed_loop None,
        "rate" or "attitude".  A number gives one Linear, an array a list
        (modes tracked along it as jp-lin tracks them, every track_step m/s
        or deg).  A point that does not trim or linearise raises
        ModelError (with keep_going, it is None in the list)."""
        if isinstance(point, TrimResult):
            spec = dict(point.spec)
            if pitch_down_deg is not None or trim_options:
                raise ValueError("linearise: a TrimResult carries its operating points; give "
                                 "no pitch_down_deg or trim options with it")
            values = spec.pop("values")
            by_pitch = spec.pop("by_pitch")
            general = spec.pop("general")
            name = "pitch_down_deg" if by_pitch else "speed"
            scalar = False
        else:
            if point is not None and pitch_down_deg is not None:
                raise ValueError("linearise: give one of point (a speed) and pitch_down_deg")
            by_pitch = pitch_down_deg is not None
            values = pitch_down_deg if by_pitch else (0.0 if point is None else point)
            name = "pitch_down_deg" if by_pitch else "speed"
            scalar = _np.ndim(values) == 0
            unknown = set(trim_options) - {"climb", "turn_rate", "sideslip", "heading", "wind",
                                           "altitude", "cold"}
            if unknown:
                raise TypeError("linearise: unknown option %s" % ", ".join(sorted(unknown)))
            general = any(k in trim_options for k in ("climb", "turn_rate", "sideslip",
                                                      "heading", "wind"))
            spec = {}
            for k in ("climb", "turn_rate", "sideslip", "heading", "altitude"):
                if k in trim_options:
                    spec[k] = _opt_float(k, trim_options[k])
            if "wind" in trim_options:
                spec["wind"] = trim_options["wind"]
            if "cold" in trim_options:
                spec["cold"] = bool(trim_options["cold"])
        if closed_loop is None:
            closed_loop = "none"
        if not isinstance(closed_loop, str):
            raise TypeError("closed_loop: expected None, 'rate' or 'attitude'")
        if not isinstance(model, str):
            raise TypeError("model: expected 'rigid', 'long' or 'lat'")
        if isinstance(stencil, bool) or not isinstance(stencil, (int, _np.integer)):
            raise TypeError("stencil: expected 2 or 4")
        if isinstance(outputs, str):
            outputs = [s for s in outputs.split(",") if s]
        pts = self._linearise(values, by_pitch=by_pitch, general=general, name=name,
                              model=model, closed_loop=closed_loop, stencil=int(stencil),
                              outputs=outputs, track_step=_opt_float("track_step", track_step),
                              local_velocity=bool(local_velocity), **spec)
        out = []
        for d in pts:
            if not d["ok"]:
                if not keep_going:
                    raise ModelError("%s %s: no linearisation: %s"
                                     % (name, _num(d["value"]), d["reason"]))
                out.append(None)
            else:
                out.append(Linear(self, d, model))
        return out[0] if scalar else out

    # ------------------------------------------------------ simulation
    def simulate(self, controller="attitude", command=None, duration=60.0, output_step=0.01,
                 speed=None, pitch_down_deg=None, step=(), doublet=(), ramp=(), gust=None,
                 on_ground=False, schedule=True, stop_on_touchdown=False, tolerance=1e-7,
                 **trim_options):
        """A simulation as jp-sim runs it: from the trim at speed (m/s)
        or pitch_down_deg (default: the level trim at pitch 0, hover) (trim_options: climb, turn_rate,
        sideslip, heading, wind, altitude as in trim), or at rest on the
        gear (on_ground), flown by controller ("none", "rate",
        "attitude"), with pilot commands (command: a CSV file's path, or
        columns as jp-sim's file has them: {"time_s": t, "pitch_deg": ...}
        or a pandas DataFrame; step, doublet, ramp: "AXIS:AMP:T0[:T1]"
        strings or lists of them as jp-sim's options), a 1-cosine gust
        (x, y, z, t0, duration), for duration s (default 60, jp-sim's is
        10), a row every output_step s.  Returns a SimResult: the history
        as jp-sim -o writes it, by its column names (units in the names),
        and status, reason, t_end, steps, evaluations, wall_s."""
        if not isinstance(controller, str):
            raise TypeError("controller: expected 'none', 'rate' or 'attitude'")
        if speed is not None and pitch_down_deg is not None:
            raise ValueError("simulate: give one of speed and pitch_down_deg")
        unknown = set(trim_options) - {"climb", "turn_rate", "sideslip", "heading", "wind",
                                       "altitude"}
        if unknown:
            raise TypeError("simulate: unknown option %s" % ", ".join(sorted(unknown)))
        general = any(k in trim_options for k in ("climb", "turn_rate", "sideslip", "heading",
                                                  "wind"))
        kw = {k: (_opt_float(k, v) if k != "wind" else v) for k, v in trim_options.items()}
        # jp-sim's default start: the level trim at pitch 0 (the general
        # trim at speed 0 with a general option), trimcli_finish
        if speed is None and pitch_down_deg is None:
            if general:
                speed = 0.0
            else:
                pitch_down_deg = 0.0
        by_pitch = pitch_down_deg is not None
        value = pitch_down_deg if by_pitch else speed
        if _np.ndim(value) != 0:
            raise ValueError("the start is one operating point: give one value of speed or "
                             "pitch_down_deg")
        shapes = []
        for kind, arg, opt in ((0, step, "step"), (1, doublet, "doublet"), (2, ramp, "ramp")):
            for s in ([arg] if isinstance(arg, str) else list(arg)):
                if not isinstance(s, str):
                    raise TypeError("%s: expected 'AXIS:AMP:T0...' strings" % opt)
                shapes.append((kind, s))
        cpath = ctext = None
        if command is not None:
            if isinstance(command, (str, bytes, _os.PathLike)):
                cpath = command
            elif hasattr(command, "items"):
                ctext = _command_csv(command)
            else:
                raise TypeError("command: expected a path or columns (a dict or a DataFrame of "
                                "time_s and the axes' columns), got %s" % type(command).__name__)
        if gust is not None:
            gust = _np.asarray(gust, dtype=float).reshape(-1) if not isinstance(gust, str) else gust
        cols, data, info = self._simulate(
            value, by_pitch=by_pitch, general=general, name="pitch_down_deg" if by_pitch
            else "speed", controller=controller, command_path=cpath, command_text=ctext,
            shapes=shapes, gust=gust, on_ground=bool(on_ground), schedule=bool(schedule),
            stop_on_touchdown=bool(stop_on_touchdown),
            duration=_opt_float("duration", duration),
            output_step=_opt_float("output_step", output_step),
            tolerance=_opt_float("tolerance", tolerance), **kw)
        if info.get("schedule_warning"):
            import warnings
            warnings.warn(info["schedule_warning"], RuntimeWarning, stacklevel=2)
        return SimResult(cols, data, info)

    # ------------------------------------------------------------ sweep
    def sweep(self, params, pitch_down_deg=None, speed=None, modes_at=None, threads=None,
              cold=False, **trim_options):
        """A design sweep as jp-sweep runs it (jp_sweep_run): params one or
        two parameters {name: values} (the first the outer loop), each
        design trimmed along pitch_down_deg (deg, default 0..30 by 1) or
        speed (m/s), with the stability summary at the modes_at speeds;
        threads None: all cores; the numbers are the same for any number.
        Returns a SweepResult: arrays of the grid's shape (the params'
        lengths) for n_trimmed, hover_throttle, pitch_max_abs (the pitch
        control, deg for an angle), pitch_max_at_pitch_down_deg,
        pitch_zero_cross_pitch_down_deg, max_trimmable_pitch_down_deg,
        control_margin, airspeed_at_max_trimmable_mps, valid, design,
        reason, and per modes_at speed max_real (1/s), t_double (s),
        unstable (names); trims: trim_x, trim_u, trim_status,
        trim_residual per design and trim point."""
        if not isinstance(params, _Mapping) or not 1 <= len(params) <= 2:
            raise TypeError("params: expected a dict of one or two parameter names to arrays "
                            "of values")
        names = list(params.keys())
        for n in names:
            if not isinstance(n, str):
                raise TypeError("params: parameter names are strings, got %r" % (n,))
        if pitch_down_deg is not None and speed is not None:
            raise ValueError("sweep: give one of pitch_down_deg and speed")
        unknown = set(trim_options) - {"climb", "turn_rate", "sideslip", "heading", "wind",
                                       "altitude"}
        if unknown:
            raise TypeError("sweep: unknown option %s" % ", ".join(sorted(unknown)))
        general = any(k in trim_options for k in ("climb", "turn_rate", "sideslip", "heading",
                                                  "wind"))
        kw = {k: (_opt_float(k, v) if k != "wind" else v) for k, v in trim_options.items()}
        if speed is None and pitch_down_deg is None:
            if general:
                speed = 0.0
            else:
                pitch_down_deg = _np.arange(31.0)
        by_pitch = pitch_down_deg is not None
        values = pitch_down_deg if by_pitch else speed
        if threads is None:
            threads = 0
        elif isinstance(threads, bool) or not isinstance(threads, (int, _np.integer)) \
                or threads < 1:
            raise ValueError("threads %r: expected a whole number from 1 to 1024" % (threads,))
        d = self._sweep(values, by_pitch=by_pitch, general=general,
                        name="pitch_down_deg" if by_pitch else "speed", names=names,
                        axes=[params[n] for n in names], modes_at=modes_at,
                        threads=int(threads), cold=bool(cold), **kw)
        shape = tuple(len(_as_values(params[n])) for n in names)
        # jp-sweep's summary columns, the pitch control's by its name
        pc, du = d["pitch_control"], "_deg" if d["pitch_angle"] else ""
        src = [("n_trimmed", "n_trimmed"), ("hover_throttle", "hover_throttle"),
               ("%s_max_abs%s" % (pc, du), "pitch_max_abs"),
               ("%s_max_at_pitch_down_deg" % pc, "pitch_max_at_pitch_down_deg"),
               ("%s_zero_cross_pitch_down_deg" % pc, "pitch_zero_cross_pitch_down_deg"),
               ("max_trimmable_pitch_down_deg", "max_trimmable_pitch_down_deg"),
               ("control_margin%s" % du, "control_margin"),
               ("airspeed_at_max_trimmable_mps", "airspeed_at_max_trimmable_mps")]
        grid = {"design": d["design"].astype(int).reshape(shape)}
        cols = ["design"] + names + ["status"]
        for k, n in enumerate(names):
            grid[n] = d["values"][:, k].reshape(shape)
        grid["valid"] = d["valid"].astype(bool).reshape(shape)
        grid["status"] = _np.where(grid["valid"], "ok", "invalid")
        for c, k in src:
            grid[c] = d[k].reshape(shape)
            cols.append(c)
        grid["reason"] = _np.array(d["reason"], dtype=object).reshape(shape)
        ma = [] if modes_at is None else list(_as_values(modes_at))
        for k, v in enumerate(ma):
            tag = ("%g" % v)
            grid["max_real_%smps_1ps" % tag] = d["max_real"][:, k].reshape(shape)
            grid["t_double_%smps_s" % tag] = d["t_double"][:, k].reshape(shape)
            cols += ["max_real_%smps_1ps" % tag, "unstable_modes_%smps" % tag,
                     "t_double_%smps_s" % tag]
            c = "unstable_modes_%smps" % tag
            grid[c] = _np.array([u[k] for u in d["unstable"]], dtype=object).reshape(shape)
        cols.append("reason")
        nt = d["trim_x"].shape[1]
        trims = dict(x=d["trim_x"].reshape(shape + (nt, self.nx)),
                     u=d["trim_u"].reshape(shape + (nt, self.nu)),
                     residual=d["trim_residual"].reshape(shape + (nt,)),
                     status=_np.array(d["trim_status"], dtype=object).reshape(shape + (nt,)),
                     values=_as_values(values))
        return SweepResult(cols, grid, shape, trims,
                           dict(params=names, pitch_control=d["pitch_control"],
                                pitch_angle=d["pitch_angle"], modes_at=ma))

    def fit(self, free, trims=None, flight=None, sigma=None, operating_point="pitch_down_deg",
            controller="none", commands="linear", columns=None):
        """Identifies the free parameters from measured trims and/or a
        recorded flight, as jp-fit does (the same call, the same numbers):
        see jetpack.fit."""
        return _fit(self, free, trims, flight, sigma, operating_point, controller, commands,
                    columns)

    def linearize(self, *a, **kw):
        """The same as linearise."""
        return self.linearise(*a, **kw)


def _command_csv(cols):
    """Columns of a command file (time_s, pitch_deg, ...) as the CSV text
    jp-sim reads (numbers in their shortest round-trip form)."""
    names = list(cols.keys())
    for n in names:
        if not isinstance(n, str) or not n or any(c in n for c in ",\n\r\"\0"):
            raise ValueError("command: %r is not a column name" % (n,))
    arrs = [_np.asarray(cols[n], dtype=float).reshape(-1) for n in names]
    if not arrs or len({len(a) for a in arrs}) != 1:
        raise ValueError("command: expected columns of one length")
    lines = [",".join(names)]
    for row in zip(*arrs):
        lines.append(",".join(repr(float(v)) for v in row))
    return ("\n".join(lines) + "\n").encode()


def _num(v):
    return ("%.15g" % v) if v != int(v) else str(int(v))



class FitError(RuntimeError):
    """A fit that did not converge (the library's reason)."""


def _columns_of(data, what):
    """A mapping of columns (a dict, a pandas DataFrame) or a CSV path as
    jp-trim and jp-sim write them -> {name: float array}."""
    if isinstance(data, (str, bytes, _os.PathLike)):
        import csv
        with open(data, newline="", encoding="utf-8-sig") as fh:
            rows = list(csv.reader(fh))
        if len(rows) < 2:
            raise ValueError("%s %s: no rows" % (what, data))
        head = rows[0]
        out = {}
        for k, name in enumerate(head):
            try:
                out[name] = _np.array([float(r[k]) for r in rows[1:]])
            except (ValueError, IndexError):
                pass  # a text column (status, reason): not data
        return out
    try:
        return {k: _np.asarray(data[k], dtype=float).reshape(-1) for k in data.keys()}
    except (TypeError, ValueError) as e:
        raise TypeError("%s: expected columns of numbers (a dict or DataFrame) or a CSV "
                        "path: %s" % (what, e))


def _fit(ac, free, trims, flight, sigma, operating_point, controller, commands, columns=None):
    tcols, fcols = ac._fit_columns()
    use = None
    if columns is not None:
        use = set()
        for col in ([columns] if isinstance(columns, str) else columns):
            which, _, name = col.rpartition(":")
            if which not in ("", "trim", "flight") or (name not in tcols and name not in fcols):
                raise ValueError("columns: %r is not a measured column" % (col,))
            if which in ("", "trim") and name in tcols:
                use.add("trim:" + name)
            if which in ("", "flight") and name in fcols:
                use.add("flight:" + name)

    def wanted(which, col):
        return use is None or "%s:%s" % (which, col) in use
    fp = []
    for f in ([free] if isinstance(free, str) else free):
        if isinstance(f, str):
            fp.append((f, None, None))
        else:
            name, lo, hi = f
            fp.append((str(name), float(lo), float(hi)))
    if not fp:
        raise ValueError("free: expected at least one parameter name")
    for name, _lo, _hi in fp:
        if name not in ac.params:
            raise ValueError("free: %s: unknown parameter" % name)
    if trims is None and flight is None:
        raise ValueError("give trims, flight or both")
    sigma = dict(sigma or {})

    def noise(which, col):
        for key in ("%s:%s" % (which, col), col):
            if key in sigma:
                v = float(sigma[key])
                if not v > 0:
                    raise ValueError("sigma %s: expected a noise > 0, got %r" % (key, v))
                return v
        return 0.0

    known = {"%s:%s" % (w, c) for w, cs in (("trim", tcols), ("flight", fcols)) for c in cs}
    for key in sigma:
        if key not in known and key not in tcols and key not in fcols:
            raise ValueError("sigma: %r is not a measured column (%s)" % (key, ", ".join(sorted(known))))
    by = {"pitch_down_deg": 0, "airspeed_mps": 1}.get(operating_point)
    if by is None:
        raise ValueError("operating_point: expected 'pitch_down_deg' or 'airspeed_mps', got %r"
                         % (operating_point,))
    op, meas, sig = None, [None] * 4, [0.0] * 4
    if trims is not None:
        t = _columns_of(trims, "trims")
        opcol = tcols[1] if by == 1 else tcols[3]
        if opcol not in t:
            raise ValueError("trims: no %s column (the operating point of each row)" % opcol)
        op = t[opcol]
        for q, c in enumerate(tcols):
            if c in t and c != opcol and wanted("trim", c):
                meas[q] = t[c]
                sig[q] = noise("trim", c)
        if all(m is None for m in meas):
            raise ValueError("trims: no measured column: expected any of %s" % ", ".join(tcols))
    dt, mode, hold, cmd, fmeas, fsig = 0.0, 0, 0, [None] * 4, [None] * 6, [0.0] * 6
    x0, ctl = None, None
    if flight is not None:
        mode = {"none": 0, "rate": 1, "attitude": 2}.get(controller)
        if mode is None:
            raise ValueError("controller: expected 'none', 'rate' or 'attitude', got %r"
                             % (controller,))
        hold = {"linear": 0, "hold": 1}.get(commands)
        if hold is None:
            raise ValueError("commands: expected 'linear' or 'hold', got %r" % (commands,))
        fl = _columns_of(flight, "flight")
        tc = fl.get("time_s", fl.get("t_s"))
        if tc is None or len(tc) < 2:
            raise ValueError("flight: expected a time_s (or t_s) column of at least 2 samples")
        dt = float(tc[1] - tc[0])
        if not (tc[0] == 0 and dt > 0
                and _np.all(_np.abs(tc - dt * _np.arange(len(tc))) <= 1e-6 * dt + 1e-9 * _np.abs(tc))):
            raise ValueError("flight: time_s must start at 0 and step uniformly")
        names = (("roll_deg", "pitch_deg", "yaw_rate_degps", "climb_rate_mps") if mode == 2 else
                 ("roll_rate_degps", "pitch_rate_degps", "yaw_rate_degps", "climb_rate_mps"))
        for a, n in enumerate(names):
            c = fl.get("cmd_" + n, fl.get(n))
            if c is not None:
                cmd[a] = c if a == 3 else c * (_np.pi / 180.0)
        if mode == 0:
            # the recorded controls replayed from the recorded initial state
            x0, ctl = _np.zeros(ac.nx), []
            for k, (name, to_si, is_ctl, required) in enumerate(ac._state_columns()):
                if name not in fl:
                    if required:
                        raise ValueError("flight: no %s column: the open-loop replay needs every "
                                         "state and control as jp-sim's history has them" % name)
                    continue
                if is_ctl:
                    ctl.append(fl[name] * to_si)
                else:
                    x0[k] = fl[name][0] * to_si
        elif all(c is None for c in cmd):
            raise ValueError("flight: no command column for controller %r: expected any of %s "
                             "(or their cmd_ names)" % (controller, ", ".join(names)))
        for q, c in enumerate(fcols):
            if c in fl and not (mode == 0 and q == 4) and wanted("flight", c):  # (eta: an input)
                fmeas[q] = fl[c]
                fsig[q] = noise("flight", c)
        if all(m is None for m in fmeas):
            raise ValueError("flight: no measured column: expected any of %s" % ", ".join(fcols))
    r = ac._fit(fp, op, by, meas, sig, dt, mode, hold, cmd, fmeas, fsig, x0, ctl)
    if r["status"] == 2:
        raise ValueError(r["reason"])
    if r["status"] != 0:
        raise FitError(r["reason"])
    cols = (["trim:" + c for c in tcols] + ["flight:" + c for c in fcols]
            + [None] * (len(r["n_used"]) - len(tcols) - len(fcols)))
    return FitResult([f[0] for f in fp], r, cols)


def fit(free, trims=None, flight=None, sigma=None, aircraft="p11", set=None,
        operating_point="pitch_down_deg", controller="none", commands="linear", columns=None):
    """Identifies aircraft parameters as jp-fit does, with its numbers bit
    for bit: free a name or a list of names or (name, lo, hi) bounds (in the
    aircraft file's units); trims and flight a dict or DataFrame of columns
    or a CSV path, named as jp-trim and jp-sim write them (trims: the
    operating point pitch_down_deg, or airspeed_mps with
    operating_point="airspeed_mps", and any of eta_deg, airspeed_mps,
    throttle, pitch_down_deg; flight: time_s, the commands roll_deg,
    pitch_deg, yaw_rate_degps, climb_rate_mps (or cmd_...; the rate
    controller's roll_rate_degps, pitch_rate_degps) and any of theta_deg,
    q_radps, u_mps, w_mps, eta_deg, altitude_m) flown through `controller`
    ("none": the recorded controls replayed open loop from the recorded
    initial state, every state and control column of a jp-sim history
    needed, as jp-fit's default);
    sigma {column: noise} ("trim:COL"/"flight:COL" where a name is in both;
    a column without one gets its noise estimated from its own residuals);
    columns: only these measured columns, as jp-fit's --columns ("COL",
    "trim:COL", "flight:COL"; default every measured column the data have).
    Returns a FitResult; ValueError for bad data or parameters (the
    library's words), FitError if it does not converge."""
    return load(aircraft, set).fit(free, trims, flight, sigma, operating_point, controller,
                                   commands, columns)
