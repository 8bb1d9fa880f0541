"""Result objects of the jetpack package: columns as numpy arrays."""
import numpy as _np


def _as_values(v):
    a = _np.array(v, dtype=float, copy=True)
    return a.reshape(-1) if a.ndim else a.reshape(1)


def _pandas():
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError("to_pandas needs pandas (Debian: python3-pandas)") from e
    return pandas


class _Table:
    """Columns by name: attributes, item access, columns, to_pandas()."""

    columns = ()

    def __getitem__(self, name):
        if name not in self.columns:
            raise KeyError("no column '%s' (columns: %s)" % (name, ", ".join(self.columns)))
        return getattr(self, name) if name.isidentifier() else self._cols[name]

    def __contains__(self, name):
        return name in self.columns

    def keys(self):
        return list(self.columns)

    def __len__(self):
        return self._n

    def to_dict(self):
        return {c: self[c] for c in self.columns}

    def to_pandas(self):
        """The columns as a pandas.DataFrame."""
        return _pandas().DataFrame({c: self[c] for c in self.columns})


class TrimResult(_Table):
    """Trims along a curve, with jp-trim's columns as arrays (columns: their
    names in order): pitch_down_deg, airspeed_mps, the pitch and climb
    controls (eta_deg, throttle for the jetpack), thrust_per_duct_N,
    engine_power_kW, mass_flow_kgps, cp_height_m, residual, status, (general:
    phi_deg, xi_deg, zeta_deg), reason, warning.  A number is NaN where the
    point did not trim (its status and reason say why).  Also x, u, xdot
    (the trimmed or best states, controls and residual derivatives),
    iterations, fevals, lateral, saturated, converged."""

    def __init__(self, ac, d, spec):
        self.aircraft = ac
        self.spec = spec
        self.columns = list(d["columns"])
        self._cols = {}
        for c in self.columns:
            v = d[c]
            if isinstance(v, list):
                v = _np.array(v, dtype=object if not v else str)
            self._cols[c] = v
            if c.isidentifier():
                setattr(self, c, v)
        self._n = len(self._cols[self.columns[0]])
        self.x = d["x"]
        self.u = d["u"]
        self.xdot = d["xdot"]
        self.iterations = d["iterations"]
        self.fevals = d["fevals"]
        self.lateral = d["lateral"]
        self.saturated = d["saturated"]
        self.why = _np.array(d["reason_always"], dtype=str)
        self.converged = self._cols["status"] == "converged"

    def __repr__(self):
        return "<jetpack.TrimResult %d points, %d converged>" % (self._n, int(self.converged.sum()))


class Linear:
    """The linear model at one operating point (jp-lin -o's NAME.json):
    d/dt dx = A dx + B du, dy = C dx + D du; errA, errB, errC, errD the
    error bound of each entry, kindA ... how it was found (0 smooth, 1
    one-sided, 2 kink); states, inputs, outputs (names) and their units;
    x0, u0 the trim; airspeed_mps, pitch_down_deg; modes() and
    derivatives(); to_scipy()."""

    def __init__(self, ac, d, model):
        self.aircraft = ac
        self.model = model
        for k, v in d.items():
            if k not in ("modes", "derivatives"):
                setattr(self, k, v)
        self._modes = d["modes"]
        self._derivs = d["derivatives"]

    def __repr__(self):
        return "<jetpack.Linear %s at %.6g m/s, pitch-down %.6g deg: %d states, %d inputs>" % (
            self.aircraft.name, self.airspeed_mps, self.pitch_down_deg, len(self.states),
            len(self.inputs))

    def modes(self):
        """jp-lin's modal table of the point as a dict of arrays: airspeed_mps,
        pitch_down_deg, mode (names), kind, track, re_1ps, im_radps, damping,
        wn_radps, wd_radps, period_s, tau_s, t_half_s, t_double_s, err_1ps,
        dominant; also participation (modes x modal_states) and
        modal_states."""
        return {k: (list(v) if isinstance(v, list) else v.copy()) for k, v in self._modes.items()}

    def derivatives(self, all=False):
        """The stability and control derivatives (Padfield's convention, as
        jp-lin prints them): a dict name -> value (0 within its error bound)
        of the textbook set and every other beyond its bound; all=True gives
        the whole table as arrays (derivative, unit, value, raw, error,
        classic)."""
        d = self._derivs
        if all:
            return {k: (list(v) if isinstance(v, list) else v.copy()) for k, v in d.items()}
        return {n: float(v) for n, v, r, e, c in zip(d["derivative"], d["value"], d["raw"],
                                                   d["error"], d["classic"])
                if c or abs(r) > e}

    def derivative_units(self):
        d = self._derivs
        return dict(zip(d["derivative"], d["unit"]))

    def to_scipy(self):
        """scipy.signal.StateSpace(A, B, C, D); without outputs, C = I
        (the states) and D = 0."""
        from scipy import signal
        A, B = self.A, self.B
        if len(self.outputs):
            C, D = self.C, self.D
        else:
            C = _np.eye(A.shape[0])
            D = _np.zeros((A.shape[0], B.shape[1]))
        return signal.StateSpace(A, B, C, D)


class SimResult(_Table):
    """A simulation's history, jp-sim's columns as arrays (units in the
    names: t_s, u_mps, ..., phi_deg, ...)."""

    def __init__(self, columns, data, info):
        self.columns = list(columns)
        self._cols = {c: data[:, i] for i, c in enumerate(self.columns)}
        self._n = data.shape[0]
        self.data = data
        for k, v in info.items():
            setattr(self, k, v)

    def __getitem__(self, name):
        if name not in self._cols:
            raise KeyError("no column '%s' (columns: %s)" % (name, ", ".join(self.columns)))
        return self._cols[name]

    def __getattr__(self, name):
        cols = self.__dict__.get("_cols")
        if cols is not None and name in cols:
            return cols[name]
        raise AttributeError(name)

    def __repr__(self):
        return "<jetpack.SimResult %d rows, %d columns>" % (self._n, len(self.columns))


class SweepResult(_Table):
    """A design sweep: the summary columns as arrays of the grid's shape."""

    def __init__(self, columns, cols, shape, trims, info):
        self.columns = list(columns)
        self._cols = cols
        self.shape = shape
        self.trims = trims
        self._n = int(_np.prod(shape))
        for k, v in info.items():
            setattr(self, k, v)

    def __getitem__(self, name):
        if name not in self._cols:
            raise KeyError("no column '%s' (columns: %s)" % (name, ", ".join(self.columns)))
        return self._cols[name]

    def __getattr__(self, name):
        cols = self.__dict__.get("_cols")
        if cols is not None and name in cols:
            return cols[name]
        raise AttributeError(name)

    def to_pandas(self):
        return _pandas().DataFrame({c: _np.asarray(self._cols[c]).reshape(-1)
                                    for c in self.columns})


class FitResult:
    """A parameter identification (Aircraft.fit, jetpack.fit), as jp-fit
    reports it: per free parameter (in `names`' order) `estimate`,
    `std_error` (1 sigma, the Cramer-Rao bound; inf for a parameter with no
    effect, NaN for one held on a bound) and `status` ("identified",
    "not_identifiable", "combination", "at_lower_bound",
    "at_upper_bound"); `correlation` (NaN where a standard error is not
    finite); `chi2`, `dof`, `p_value` (NaN where a noise was estimated),
    `goodness_of_fit` ("untested", "consistent", "residuals_too_large",
    "residuals_too_small"); `warnings` (every warning, in words);
    `residuals` {column: {rows, rms, bias, theil_u, sigma, sigma_from,
    sigma_dof}} with columns named "trim:COL" and "flight:COL" as jp-fit's
    table names them; `reason`, `iterations`, `rejected_steps`.
    doc/outputs.md says when the standard errors hold."""

    def __init__(self, names, r, columns):
        self.names = list(names)
        self.estimate = r["estimate"]
        self.std_error = r["std_error"]
        self.correlation = r["correlation"]
        self.status = list(r["param_status"])
        for k in ("chi2", "dof", "p_value", "goodness_of_fit", "warnings", "warning",
                  "unidentifiable", "rejected_steps", "iterations", "fevals", "reason"):
            setattr(self, k, r[k])
        self.residuals = {}
        for q, col in enumerate(columns):
            if col is not None and r["n_used"][q]:
                self.residuals[col] = {"rows": r["n_used"][q], "rms": float(r["rms"][q]),
                                       "bias": float(r["bias"][q]),
                                       "theil_u": float(r["theil_u"][q]),
                                       "sigma": float(r["sigma"][q]),
                                       "sigma_from": r["sigma_from"][q],
                                       "sigma_dof": float(r["sigma_dof"][q])}

    @property
    def estimates(self):
        """{name: estimate}"""
        return dict(zip(self.names, (float(v) for v in self.estimate)))

    def to_pandas(self):
        """The estimates table (parameter, estimate, std_error, status)."""
        pd = _pandas()
        return pd.DataFrame({"parameter": self.names, "estimate": self.estimate,
                             "std_error": self.std_error, "status": self.status})

    def __repr__(self):
        return "FitResult(%s; chi2 %.4g on %d, %s)" % (
            ", ".join("%s = %.6g +- %.3g" % (n, e, s)
                      for n, e, s in zip(self.names, self.estimate, self.std_error)),
            self.chi2, self.dof, self.goodness_of_fit)
