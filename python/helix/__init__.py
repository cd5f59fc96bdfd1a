"""Helix from Python: the flight model, trim, linearization and simulation of helix-analyze as objects.

    import helix
    ac = helix.Aircraft.load("config/puma.xml")
    t = ac.trim(airspeed="100kt")                 # or airspeed=51.44 (SI floats: m/s, rad, m)
    lin = ac.linearize(trim=t)                    # lin.A, lin.B, lin.states, lin.eigenvalues, ...
    xdot = ac.derivatives(t.x, t.u)               # names of the entries: ac.state_layout
    run = ac.simulate("10s", inputs=["doublet:longitudinal_cyclic:amp=0.05:start=1s:width=1s"], trim=t)

The package holds no physics: every call goes to the library functions the helix-analyze commands call,
and every JSON document (Aircraft.check, TrimResult.json, LinearModel.json) is the commands' own. The long
calls (trim, sweep, linearize, simulate) release the GIL, so a thread pool runs them on several cores.
docs/python.md describes every call.
"""

import concurrent.futures
import math
import numbers
import os
import re

import numpy as np

from . import _helix

__all__ = [
    "Aircraft", "TrimResult", "LinearModel", "StateLayout", "Error", "ConfigError", "LoadError", "TrimError",
    "SimulationError", "simulation_columns", "DEFAULT_STEP_S",
]

# The RK4 step of fdm_node and helix-analyze simulate (s).
DEFAULT_STEP_S = _helix.DEFAULT_STEP_S


def _use_bundled_schemas():
    """An installed package without the source tree reads the schemas installed beside it."""
    if os.environ.get("HELIX_SCHEMA_DIR"):
        return
    if os.path.isfile(os.path.join(_helix.schema_dir(), "hfdm_config.xsd")):
        return
    bundled = os.path.join(os.path.dirname(os.path.abspath(__file__)), "schema")
    if os.path.isfile(os.path.join(bundled, "hfdm_config.xsd")):
        os.environ["HELIX_SCHEMA_DIR"] = bundled


_use_bundled_schemas()


class Error(Exception):
    """Base class of the errors of this package."""


class LoadError:
    """One problem of a configuration file: file, line, path (element), message; str() is file:line: path: message."""

    def __init__(self, file, line, path, message, text):
        self.file, self.line, self.path, self.message, self._text = file, line, path, message, text

    def __str__(self):
        return self._text

    def __repr__(self):
        return f"LoadError({self._text!r})"


class ConfigError(Error, ValueError):
    """A configuration that does not load; .errors lists every problem (LoadError), str() has one per line."""

    def __init__(self, errors):
        self.errors = [LoadError(*e) for e in errors]
        super().__init__("\n".join(str(e) for e in self.errors) or "the configuration did not load")


class TrimError(Error):
    """A trim that did not converge; .result is the TrimResult (converged False) with the solver's message."""

    def __init__(self, result):
        self.result = result
        super().__init__(f"trim at {result.condition['airspeed_mps']:.6g} m/s did not converge: {result.message}")


class SimulationError(Error):
    """A simulation whose state became non-finite; .result holds the samples up to that point."""

    def __init__(self, message, result):
        self.result = result
        super().__init__(message)


# Option names of the command line (in the library's messages) -> keyword names of this package.
_OPTION_NAMES = {"airspeed": "airspeed", "flight-path-angle": "flight_path_angle", "altitude": "altitude",
                 "turn-radius": "turn_radius", "turn": "turn", "track-angle": "track_angle"}


def _keyword_message(text):
    text = text.replace("--input '", "inputs: '")  # the input-spec parser's "--input 'SPEC': part ..."
    return re.sub(r"--([a-z][a-z-]*)", lambda m: _OPTION_NAMES.get(m.group(1), m.group(0)), text)


def _call(function, *args):
    """Calls into _helix; a ValueError's command-line option names become this package's keyword names."""
    try:
        return function(*args)
    except ValueError as e:
        raise ValueError(_keyword_message(str(e))) from None


# SI unit of a plain float given for each quantity keyword.
_SI_UNITS = {"airspeed": "m/s", "flight_path_angle": "rad", "altitude": "m", "turn_radius": "m",
             "track_angle": "rad", "duration": "s", "step": "s", "ground_elevation": "m"}


def _quantity_text(name, value):
    """A keyword's value as the command line's text: strings as given ("60kt"), numbers in SI ("30.9 m/s")."""
    if isinstance(value, str):
        return value
    unit = _SI_UNITS[name]
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a number in {unit} or a string with a unit, got {type(value).__name__}")
    v = float(value)
    if math.isnan(v):
        raise ValueError(f"{name}: NaN is not a value")
    return f"{v!r} {unit}" if math.isfinite(v) else f"{'inf' if v > 0 else '-inf'} {unit}"


def _condition(airspeed=None, flight_path_angle=0.0, altitude=0.0, turn_radius=math.inf, turn="cw", track_angle=0.0):
    if not isinstance(turn, str):
        raise TypeError(f"turn: expected 'cw' or 'ccw', got {type(turn).__name__}")
    c = {"flight_path_angle": _quantity_text("flight_path_angle", flight_path_angle),
         "altitude": _quantity_text("altitude", altitude),
         "turn_radius": _quantity_text("turn_radius", turn_radius), "turn": turn,
         "track_angle": _quantity_text("track_angle", track_angle)}
    if airspeed is not None:
        c["airspeed"] = _quantity_text("airspeed", airspeed)
    return c


def _set_fields(obj, document):
    """The document's keys as attributes (a key that names a method or property stays in the document only)."""
    for key, value in document.items():
        if not hasattr(type(obj), key):
            setattr(obj, key, value)


def _seconds(name, value):
    return _call(_helix.quantity, name, _quantity_text(name, value), "time")


def _ground_elevation(value):
    """None: no ground (no gear contact, no ground effect), as -inf for the model; else a length."""
    if value is None:
        return -math.inf
    return _call(_helix.quantity, "ground_elevation", _quantity_text("ground_elevation", value), "length")


def simulation_columns():
    """[(name, unit), ...] of Aircraft.simulate's fields: the logger's states.csv, then its pilot_ctrls.csv."""
    def split(column):
        name, unit = column.rsplit(" [", 1)
        return name, unit[:-1]
    return [split(c) for c in _helix.state_csv_columns()] + [split(c) for c in _helix.controls_csv_columns()[1:]]


class StateLayout:
    """Names and units of every entry of the model's state vector (the x of derivatives and TrimResult.x)."""

    def __init__(self, entries):
        self.names = tuple(n for n, _ in entries)
        self.units = tuple(u for _, u in entries)
        self._index = {n: i for i, n in enumerate(self.names)}

    @property
    def size(self):
        return len(self.names)

    def index(self, name):
        """Position of a state by name ("u", "beta_1c[main]", "lambda_0T[tail]")."""
        try:
            return self._index[name]
        except KeyError:
            raise KeyError(f"no state '{name}' (states: {', '.join(self.names)})") from None

    def __len__(self):
        return len(self.names)

    def __iter__(self):
        return iter(self.names)

    def __getitem__(self, i):
        return self.names[i]

    def __contains__(self, name):
        return name in self._index

    def items(self):
        """(name, unit) pairs in state order."""
        return zip(self.names, self.units)

    def __repr__(self):
        return f"StateLayout({len(self)} states: {', '.join(self.names)})"


class TrimResult:
    """A trim (helix-analyze trim --json): attributes named as the JSON's keys, plus x and u.

    converged, iterations, residual_norm, rotor_residual, message, free_variables, condition, state,
    controls, rotors, tail_rotors, power_kW, shaft_power_kW: the JSON's fields (json holds the whole document);
    x: the full trimmed state (Aircraft.state_layout names it); u: the pilot controls (collective,
    lateral_cyclic, longitudinal_cyclic, pedal) in the configuration's units.
    """

    def __init__(self, core):
        self._core = core
        self.json = core.json()
        _set_fields(self, self.json)
        self.x = core.x
        self.u = core.u

    def __repr__(self):
        c = self.json["condition"]
        return (f"TrimResult({'converged' if self.converged else 'NOT converged'} at {c['airspeed_mps']:.6g} m/s, "
                f"theta {self.state['theta_deg']:.4g} deg, phi {self.state['phi_deg']:.4g} deg, "
                f"power {self.power_kW:.5g} kW)")


class LinearModel:
    """x_dot = A x + B u, y = C x + D u (C = I, D = 0) about a trim (helix-analyze linearize --json).

    A, B, C, D, G (inputs = G pilot + const, so B @ G is B over the pilot controls), x0, u0 (the operating
    point), states, inputs, state_units, input_units, eigenvalues (complex, sorted by decreasing real part),
    eigenvalues_longitudinal (u w q theta block), eigenvalues_lateral (v p phi r block), derivatives (named
    entries of A and B), derivatives_definition, note, trim (TrimResult); json is the whole document.
    """

    def __init__(self, core, trim):
        self._core = core
        self.json = core.json()
        self.trim = trim
        self.A, self.B, self.G = core.A, core.B, core.G
        self.C = np.eye(self.A.shape[0])
        self.D = np.zeros(self.B.shape)
        self.x0, self.u0 = core.x0, core.u0
        self.eigenvalues = core.eigenvalues
        self.eigenvalues_longitudinal = core.eigenvalues_longitudinal
        self.eigenvalues_lateral = core.eigenvalues_lateral
        for key in ("states", "inputs", "state_units", "input_units", "derivatives", "derivatives_definition", "note"):
            setattr(self, key, self.json[key])

    def state_space(self):
        """scipy.signal.StateSpace(A, B, C, D) (needs scipy)."""
        import scipy.signal
        return scipy.signal.StateSpace(self.A, self.B, self.C, self.D)

    def write_mfile(self, path):
        """Writes the Octave/MATLAB function file of helix-analyze linearize --mfile; returns its function name."""
        return _call(self._core.write_mfile, os.fspath(path))

    def __repr__(self):
        return f"LinearModel({len(self.states)} states, inputs {', '.join(self.inputs)})"


class Aircraft:
    """An immutable model loaded from a configuration, with the numbers of helix-analyze check as attributes.

    check: the whole document of `helix-analyze check --json`; its keys as attributes: file, inflow_file,
    header, mass_kg, cg_m, inertia_kgm2, rotors, tail_rotors, stabilizers, fuselages,
    lock_number_density_kg_m3, notes. state_layout names the state vector.
    """

    def __init__(self, core):
        self._core = core
        self.check = core.summary()
        _set_fields(self, self.check)
        self.state_layout = StateLayout(core.state_entries())

    @classmethod
    def load(cls, config, inflow=None):
        """Loads a configuration (and its inflow models; None: inflow_models.xml beside it).

        Raises ConfigError with every file:line: path: message of the reader when it does not load.
        """
        core, errors = _helix.load(os.fspath(config), "" if inflow is None else os.fspath(inflow))
        if core is None:
            raise ConfigError(errors)
        return cls(core)

    def trim(self, airspeed, flight_path_angle=0.0, altitude=0.0, turn_radius=math.inf, turn="cw",
             track_angle=0.0, *, check=True):
        """Trims in a steady helical turn (paper §IV.A). Quantities as strings with units ("100kt", "3deg",
        "500m") or SI floats (m/s, rad, m); turn "cw" or "ccw". Raises TrimError when the trim does not
        converge, unless check is False (then the result has converged False)."""
        c = _condition(airspeed, flight_path_angle, altitude, turn_radius, turn, track_angle)
        result = TrimResult(_call(self._core.trim, c))
        if check and not result.converged:
            raise TrimError(result)
        return result

    def sweep(self, airspeeds, *, threads=1, **condition):
        """Trims over airspeeds ("0:160:10kt" as helix-analyze sweep reads it, or a list of quantities), each
        point warm-started from the last converged one (helix-analyze sweep). threads > 1 splits the list
        into that many contiguous parts trimmed in parallel threads (the first point of each part starts
        cold). Returns every point, converged or not (see TrimResult.converged)."""
        if isinstance(airspeeds, str):
            speeds = _call(_helix.airspeed_range, "airspeeds", airspeeds)
        else:
            speeds = [_call(_helix.quantity, "airspeeds", _quantity_text("airspeed", v), "velocity") for v in airspeeds]
        c = _condition(None, **condition)
        if not isinstance(threads, int) or threads < 1:
            raise ValueError(f"threads: {threads!r} must be a positive integer")
        parts = [p for p in np.array_split(np.asarray(speeds, dtype=float), min(threads, max(1, len(speeds)))) if len(p)]
        if len(parts) <= 1:
            return [TrimResult(r) for r in _call(self._core.sweep, c, list(speeds))]
        with concurrent.futures.ThreadPoolExecutor(len(parts)) as pool:
            chunks = list(pool.map(lambda p: _call(self._core.sweep, c, list(p)), parts))
        return [TrimResult(r) for chunk in chunks for r in chunk]

    def _trim_of(self, trim, condition):
        if trim is None:
            if condition.get("airspeed") is None:
                raise TypeError("give trim=TrimResult or the flight condition (airspeed=..., ...)")
            return self.trim(**condition)
        if condition:
            raise TypeError(f"trim= given: no flight condition keywords ({', '.join(condition)}) with it")
        if not isinstance(trim, TrimResult):
            raise TypeError(f"trim: expected a TrimResult, got {type(trim).__name__}")
        if not trim.converged:
            raise TrimError(trim)
        return trim

    def linearize(self, airspeed=None, *, trim=None, full_order=False, pilot_inputs=False, **condition):
        """Linear model about a trim (paper §IV.B): give trim=TrimResult or the flight condition of trim().
        full_order keeps the flap and inflow states; pilot_inputs makes the inputs the pilot controls
        instead of the blade controls theta_0 theta_1s theta_1c theta_0T."""
        if airspeed is not None:
            condition["airspeed"] = airspeed
        t = self._trim_of(trim, condition)
        return LinearModel(_call(self._core.linearize, t._core, bool(full_order), bool(pilot_inputs)), t)

    def derivatives(self, x, u, t=0.0, wind_E_mps=(0.0, 0.0, 0.0), ground_elevation=None):
        """x_dot = f(model, x, u, t), the model's one derivative function. x: the state (state_layout); u: the
        pilot controls as 4 numbers (collective, lateral_cyclic, longitudinal_cyclic, pedal) or a dict with
        those keys; wind_E_mps: wind velocity in NED axes; ground_elevation: the flat terrain's altitude ("0m"
        or metres), None for no ground (no gear contact, no ground effect). Returns a numpy array like x."""
        if isinstance(u, dict):
            keys = ("collective", "lateral_cyclic", "longitudinal_cyclic", "pedal")
            missing = [k for k in keys if k not in u]
            extra = [k for k in u if k not in keys]
            if missing or extra:
                raise ValueError(f"u: missing {missing}, unknown {extra} (keys: {', '.join(keys)})")
            u = [u[k] for k in keys]
        x = np.asarray(x, dtype=float)
        u = np.asarray(u, dtype=float)
        wind = np.asarray(wind_E_mps, dtype=float)
        if x.ndim != 1:
            raise ValueError(f"x: expected a 1-D array of {self.state_layout.size} states, got shape {x.shape}")
        if u.shape != (4,):
            raise ValueError(f"u: expected 4 pilot controls, got shape {u.shape}")
        if wind.shape != (3,):
            raise ValueError(f"wind_E_mps: expected 3 components, got shape {wind.shape}")
        return self._core.derivatives(x, u, wind, float(t), _ground_elevation(ground_elevation))

    def simulate(self, duration, inputs=(), step=None, output_every=1, *, trim=None, ground_elevation=None,
                 **condition):
        """Nonlinear simulation from a trim (helix-analyze simulate): fixed-step RK4 with scripted inputs
        around the trim, specs as for --input ("step:collective:amp=0.02:start=1s", "doublet:...:width=1s",
        "3211:...", "sweep:...:f0=0.1Hz:f1=2Hz:start=1s:duration=20s"; docs/input_scripts.md), parsed by the
        same parser. Give trim=TrimResult or the flight condition of trim(). duration and step as "20s",
        "10ms" or seconds; step defaults to DEFAULT_STEP_S and is refused above RK4's stability limit.
        ground_elevation: the flat terrain's altitude ("0m" or metres); None (the default, as helix-analyze
        simulate in the air) for no ground: no gear contact and no ground effect, height_agl_m is inf.

        Returns a numpy structured array, one record per written sample, with the fields of the logger's
        states.csv and pilot_ctrls.csv (simulation_columns() gives names and units): sim_time_s, u_mps, ...,
        power_w, collective, lateral_cyclic, longitudinal_cyclic, pedal."""
        if isinstance(inputs, str):
            inputs = [inputs]
        inputs = list(inputs)
        if not all(isinstance(s, str) for s in inputs):
            raise TypeError("inputs: expected input spec strings such as 'step:collective:amp=0.02:start=1s'")
        duration_s = _seconds("duration", duration)
        step_s = DEFAULT_STEP_S if step is None else _seconds("step", step)
        if isinstance(output_every, bool) or not isinstance(output_every, numbers.Integral):
            raise TypeError("output_every: expected an integer")
        for spec in inputs:
            _call(_helix.parse_input_spec, spec)
        t = self._trim_of(trim, condition)
        ok, message, states, controls = _call(self._core.simulate, t._core, inputs, duration_s, step_s,
                                              int(output_every), _ground_elevation(ground_elevation))
        columns = simulation_columns()
        data = np.hstack([states, controls[:, 1:]])
        result = np.zeros(data.shape[0], dtype=[(name, "f8") for name, _ in columns])
        for i, (name, _) in enumerate(columns):
            result[name] = data[:, i]
        if not ok:
            raise SimulationError(message, result)
        return result

    def __repr__(self):
        return f"Aircraft({self.file!r}, {self.mass_kg:.6g} kg, {len(self.state_layout)} states)"
