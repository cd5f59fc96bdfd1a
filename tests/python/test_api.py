"""The package as a user calls it: the state layout, derivatives at a trim, units as strings or SI floats,
the linear model as scipy sees it, simulations, threads, and bad input raising clear exceptions."""

import concurrent.futures
import math
import os

import numpy as np
import pytest

import helix
from conftest import PUMA, config, out_path

KT = 1852.0 / 3600.0


def test_state_layout_names_every_entry(puma, puma_trim_100):
    layout = puma.state_layout
    assert len(layout) == len(puma_trim_100.x) == layout.size
    assert len(set(layout.names)) == len(layout)
    assert layout.names[:13] == ("x_n", "y_e", "z_d", "q_w", "q_x", "q_y", "q_z", "u", "v", "w", "p", "q", "r")
    assert layout.index("u") == 7 and layout[7] == "u" and "beta_1c[main]" in layout
    assert layout.units[layout.index("q")] == "rad/s"
    assert "?" not in layout.units
    with pytest.raises(KeyError, match="no state 'elevator'"):
        layout.index("elevator")


def test_derivatives_vanish_at_the_trim(puma, puma_trim_100):
    t = puma_trim_100
    xdot = puma.derivatives(t.x, t.u)
    assert xdot.shape == t.x.shape
    layout = puma.state_layout
    # Body accelerations: the trim drives them below TrimOptions::tolerance (1e-6) with the rotor-body
    # acceleration terms removed (paper eq. 22); with them, at zero body acceleration they add nothing, so the
    # full derivative is as small (1e-5 allows for the rotor states' own 1e-10 residual fed through).
    for name in ("u", "v", "w", "p", "q", "r"):
        assert abs(xdot[layout.index(name)]) < 1e-5, name
    # Position rates are the NED velocity: straight and level, north at 100 kt.
    assert xdot[layout.index("x_n")] == pytest.approx(100 * KT, rel=1e-9)
    assert abs(xdot[layout.index("z_d")]) < 1e-9
    # Controls as a dict give the same derivative; wind changes it.
    u = dict(zip(("collective", "lateral_cyclic", "longitudinal_cyclic", "pedal"), t.u))
    np.testing.assert_array_equal(puma.derivatives(t.x, u), xdot)
    gust = puma.derivatives(t.x, t.u, wind_E_mps=(0.0, 0.0, -5.0))
    assert abs(gust[layout.index("w")]) > 1e-2


def test_units_strings_and_si_floats_give_the_same_trim(puma):
    a = puma.trim(airspeed="60kt", flight_path_angle="3deg", altitude="1000ft")
    b = puma.trim(airspeed=60 * KT, flight_path_angle=math.radians(3), altitude=304.8)
    assert a.condition == pytest.approx(b.condition, rel=1e-12)
    np.testing.assert_allclose(a.x, b.x, rtol=1e-9, atol=1e-12)
    assert a.condition["altitude_m"] == pytest.approx(304.8, rel=1e-15)


# scipy 1.10 takes a StateSpace's poles from its transfer function (SISO only): the roots of the
# characteristic polynomial, whose numerator coefficients it finds badly conditioned (irrelevant here).
@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
@pytest.mark.parametrize("full_order", [False, True])
def test_scipy_state_space_has_the_models_poles(puma, puma_trim_100, full_order):
    import scipy.signal
    lin = puma.linearize(trim=puma_trim_100, full_order=full_order)
    sys = scipy.signal.StateSpace(lin.A, lin.B[:, :1], lin.C[:1], lin.D[:1, :1])
    poles = np.sort_complex(np.asarray(sys.poles, dtype=complex))
    # LAPACK through the polynomial and Eigen's QR iteration on the same matrix: rounding only (measured
    # 1e-13 relative for the 9 states, 7e-12 with the rotor states; the heading's 0 within 1e-12).
    np.testing.assert_allclose(poles, np.sort_complex(lin.eigenvalues), rtol=1e-9, atol=1e-12)


def test_linear_model_names_and_mixing(puma):
    lin = puma.linearize(airspeed="100kt")
    assert lin.state_space().A.shape == (9, 9)
    assert lin.states == ["u", "w", "q", "theta", "v", "p", "phi", "r", "psi"]
    assert lin.inputs == ["theta_0", "theta_1s", "theta_1c", "theta_0T"]
    # B over the pilot controls is B G.
    pilot = puma.linearize(trim=lin.trim, pilot_inputs=True)
    np.testing.assert_allclose(lin.B @ lin.G, pilot.B, rtol=1e-9, atol=1e-12 * np.abs(pilot.B).max())
    np.testing.assert_array_equal(pilot.G, np.eye(4))


def test_operating_point_is_the_trim(puma, puma_trim_100):
    lin = puma.linearize(trim=puma_trim_100)
    t = puma_trim_100
    x0 = dict(zip(lin.states, lin.x0))
    assert x0["u"] == t.state["u_mps"] and x0["q"] == t.state["q_radps"]
    assert x0["theta"] == pytest.approx(math.radians(t.state["theta_deg"]), abs=1e-15)
    # u0 = G pilot + b: the blade pitch of the mixing (the Puma's swash-plate phase is 0, so the rotor's
    # theta after mixing and phase is the same).
    main, tail = t.rotors[0], t.tail_rotors[0]
    expected = [math.radians(main["theta_0_deg"]), math.radians(main["theta_1s_deg"]),
                math.radians(main["theta_1c_deg"]), math.radians(tail["theta_0_deg"])]
    np.testing.assert_allclose(lin.u0, expected, rtol=1e-12, atol=1e-15)


def test_full_order_states_are_the_layouts(puma, puma_trim_100):
    lin = puma.linearize(trim=puma_trim_100, full_order=True)
    # Rotor, inflow and drive-train states in the layout's order; a model about a trim in the air leaves the
    # landing gear's contact states (z1, z2 of each contact point) out.
    names, units = puma.state_layout.names[13:], puma.state_layout.units[13:]
    kept = [i for i, n in enumerate(names) if not n.startswith(("z1[", "z2["))]
    rotor_states = [names[i] for i in kept]
    assert len(kept) < len(names)
    assert lin.states[9:] == rotor_states
    assert lin.state_units[9:] == [units[i] for i in kept]
    assert lin.A.shape == (9 + len(rotor_states),) * 2


def test_simulate_returns_the_logger_columns(puma, puma_trim_100):
    run = puma.simulate("2s", inputs=["step:collective:amp=0.02:start=1s"], trim=puma_trim_100, output_every=2)
    assert len(run) == 101  # 200 steps of 10 ms, every second one, and t = 0
    assert run["sim_time_s"][-1] == pytest.approx(2.0)
    assert run["u_mps"][0] == pytest.approx(puma_trim_100.state["u_mps"], rel=1e-12)
    before, after = run["collective"][run["sim_time_s"] < 0.999], run["collective"][run["sim_time_s"] > 1.001]
    assert np.all(before == puma_trim_100.controls["collective"])
    np.testing.assert_allclose(after, puma_trim_100.controls["collective"] + 0.02, rtol=1e-12)
    # More collective: the helicopter starts to climb (w < 0 is up in body axes at small pitch).
    assert run["w_mps"][-1] < run["w_mps"][0] - 0.1
    assert [n for n, _ in helix.simulation_columns()] == list(run.dtype.names)


def test_threads_give_the_serial_results(puma):
    speeds = [f"{v}kt" for v in (20, 40, 60, 80, 100, 120)]
    serial = [puma.trim(airspeed=v).x for v in speeds]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        parallel = list(pool.map(lambda v: puma.trim(airspeed=v).x, speeds))
    for a, b in zip(serial, parallel):
        np.testing.assert_array_equal(a, b)
    # The threaded sweep: parts start cold, so points agree with the warm-started sweep to the trim tolerance.
    one = puma.sweep("0:100:20kt")
    two = puma.sweep("0:100:20kt", threads=2)
    assert [t.converged for t in two] == [True] * 6
    for a, b in zip(one, two):
        assert a.controls == pytest.approx(b.controls, abs=1e-6)


def test_results_outlive_their_aircraft():
    t = helix.Aircraft.load(PUMA).trim(airspeed="40kt")
    assert t.converged and t.x.shape[0] > 13


# Bad input: a Python exception with the library's message, never a crash.

def test_a_configuration_that_does_not_load(tmp_path):
    with pytest.raises(helix.ConfigError) as e:
        helix.Aircraft.load(tmp_path / "no_such.xml")
    assert "no_such.xml" in str(e.value) and e.value.errors
    broken = tmp_path / "broken.xml"
    text = open(PUMA).read().replace("<max> 1.0 </max>", "<max> 1.0 </max><bogus/>", 1)
    broken.write_text(text)
    with pytest.raises(helix.ConfigError) as e:
        helix.Aircraft.load(broken, inflow=config("inflow_models.xml"))
    first = e.value.errors[0]
    assert first.file.endswith("broken.xml") and first.line > 0
    assert str(first).startswith(f"{first.file}:{first.line}: ")


@pytest.mark.parametrize("kwargs,message", [
    ({"airspeed": "100"}, "airspeed: '100' has no unit"),
    ({"airspeed": "100furlong"}, "airspeed: '100furlong': unknown unit 'furlong'"),
    ({"airspeed": "3deg"}, "airspeed: '3deg': unit 'deg' is a angle"),
    ({"airspeed": "-10kt"}, "airspeed: '-10kt' = -5.14444 m/s is outside 0 m/s to 150 m/s"),
    ({"airspeed": "400kt"}, "airspeed: '400kt' = 205.778 m/s is outside 0 m/s to 150 m/s"),
    ({"airspeed": "60kt", "turn": "left"}, "turn: 'left' must be cw or ccw"),
    ({"airspeed": "60kt", "turn_radius": 0.0}, "turn_radius: '0.0 m' = 0 m is outside 1 m to 1e+07 m, or inf"),
    ({"airspeed": "60kt", "flight_path_angle": "95deg"},
     "flight_path_angle: '95deg' = 95 deg is outside above -90 deg and below 90 deg"),
    ({"airspeed": float("nan")}, "airspeed: NaN"),
])
def test_bad_flight_conditions_raise_value_error(puma, kwargs, message):
    with pytest.raises(ValueError) as e:
        puma.trim(**kwargs)
    assert message in str(e.value)


def test_bad_types_raise_type_error(puma):
    with pytest.raises(TypeError, match="airspeed: expected a number in m/s or a string"):
        puma.trim(airspeed=[60])
    with pytest.raises(TypeError):
        puma.linearize()  # neither a trim nor a flight condition
    with pytest.raises(TypeError, match="inputs"):
        puma.simulate("1s", inputs=[3], airspeed="60kt")


def test_a_trim_that_does_not_converge(puma):
    # 150 m/s, the top of the airspeed range: beyond the Puma's controls.
    with pytest.raises(helix.TrimError) as e:
        puma.trim(airspeed="150m/s")
    assert not e.value.result.converged and e.value.result.message
    t = puma.trim(airspeed="150m/s", check=False)
    assert not t.converged
    with pytest.raises(helix.TrimError):
        puma.linearize(trim=t)
    with pytest.raises(helix.TrimError):
        puma.simulate("1s", trim=t)


def test_a_trim_of_another_aircraft_is_refused(puma, puma_trim_100):
    bo105 = helix.Aircraft.load(config("bo105.xml"))
    with pytest.raises(ValueError, match="trim: a trim of another Aircraft"):
        bo105.linearize(trim=puma_trim_100)
    with pytest.raises(ValueError, match="trim: a trim of another Aircraft"):
        bo105.simulate("1s", trim=puma_trim_100)


def test_bad_simulation_input_raises(puma, puma_trim_100):
    with pytest.raises(ValueError, match="part 'elevator': unknown control"):
        puma.simulate("1s", inputs=["doublet:elevator:amp=0.1:start=1s:width=1s"], trim=puma_trim_100)
    with pytest.raises(ValueError, match="duration: "):
        puma.simulate("1kt", trim=puma_trim_100)
    with pytest.raises(ValueError, match="duration: must be finite and not negative"):
        puma.simulate(-1.0, trim=puma_trim_100)
    with pytest.raises(ValueError, match="step: RK4 step 200 ms is too large"):
        puma.simulate("1s", step="200ms", trim=puma_trim_100)
    with pytest.raises(ValueError, match="output_every: must be at least 1"):
        puma.simulate("1s", output_every=0, trim=puma_trim_100)


def test_bad_derivative_arguments_raise(puma, puma_trim_100):
    t = puma_trim_100
    with pytest.raises(ValueError, match=r"x: 5 entries, the state of this configuration has"):
        puma.derivatives(np.zeros(5), t.u)
    with pytest.raises(ValueError, match="u: expected 4 pilot controls"):
        puma.derivatives(t.x, [0.5, 0.0])
    with pytest.raises(ValueError, match=r"u: missing \['pedal'\]"):
        puma.derivatives(t.x, {"collective": 0.5, "lateral_cyclic": 0, "longitudinal_cyclic": 0})
    # A non-finite state is computed, not a crash: the derivative says so.
    x = t.x.copy()
    x[puma.state_layout.index("u")] = np.nan
    assert np.isnan(puma.derivatives(x, t.u)).any()


def test_bad_mfile_name_raises(puma, puma_trim_100):
    lin = puma.linearize(trim=puma_trim_100)
    with pytest.raises(ValueError, match="'puma-100' is not a function name"):
        lin.write_mfile(out_path("puma-100.m"))
    with pytest.raises(RuntimeError, match="cannot write"):
        lin.write_mfile(os.path.join(out_path("x"), "no_such_dir", "puma.m"))
