#!/usr/bin/env python3
"""Generates the bad-input corpus of tests/bad_inputs/ (issue 7).

Every case is a small edit of a good file (worlds/aircraft/navion.yaml,
worlds/aircraft/f4c.yaml, a short Navion scenario, worlds/systems/*.yaml), so
each file is wrong in exactly one place. expected.yaml lists, per file, the
command that reads it, the field the error must name ('' when no field is
concerned: empty file, YAML syntax) and a substring of the reason.
tests/tools/bad_inputs_test.cpp runs each file through the CLI and checks the
message names the file, the field and the reason, the exit status is non-zero,
and no output file is left behind.

    python3 tests/bad_inputs/generate.py      # rewrites the corpus in place

The generated files are checked in; rerun after changing a base file and
review the diff.
"""
import os
import random
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def read(rel):
    with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
        return f.read()


def strip_comments(text):
    """The base file without its comment lines (shorter corpus files)."""
    out = []
    for line in text.splitlines():
        s = line.lstrip()
        if s.startswith("#"):
            continue
        if " # " in line:
            line = line[: line.index(" # ")].rstrip()
        out.append(line)
    return "\n".join(out) + "\n"


NAVION = strip_comments(read("worlds/aircraft/navion.yaml"))
F4C = strip_comments(read("worlds/aircraft/f4c.yaml"))

# A short scenario of the Navion: the loader, trim and chain are exercised, the run is 0.1 s.
SCENARIO = """name: navion_short
description: one second of trimmed Navion flight (bad-input corpus base)
aircraft:
  - name: navion
    file: ../../../worlds/aircraft/navion.yaml
    initial:
      trim: {mode: level, speed_m_s: 53.6, altitude_m: 1000, heading_deg: 0}
    inputs:
      - {channel: delta_e, type: step, amplitude_deg: -1, t_start_s: 0.05}
    actuators:
      lag_s: 0.05
    controllers:
      - {type: pitch_damper, gain: 0.1}
simulation:
  duration_s: 0.1
  dt_s: 0.01
  engine: native
  world:
    ground: {enabled: true, altitude_m: 0}
output:
  log_every: 1
"""

RIGID = """name: box_short
rigid_bodies:
  - name: box
    mass_kg: 100
    Ixx_kg_m2: 10
    Iyy_kg_m2: 20
    Izz_kg_m2: 25
    initial: {state: {altitude_m: 100, p_rad_s: 0.5}}
simulation:
  duration_s: 0.1
  dt_s: 0.01
  engine: native
"""

SYS_MATRIX = strip_comments(read("worlds/systems/double_integrator.yaml"))
SYS_AIRCRAFT = strip_comments(read("worlds/systems/f4c_longitudinal_lqr.yaml")).replace(
    "aircraft: ../aircraft/f4c.yaml", "aircraft: ../../../worlds/aircraft/f4c.yaml")

cases = []  # (relative path, command, bytes, field, reason)


def sub(base, old, new, count=1):
    n = base.count(old)
    if n != count:
        raise SystemExit(f"generate.py: '{old}' occurs {n} times in the base, expected {count}")
    return base.replace(old, new)


def add(kind, name, text, field, reason):
    folder, command = {"aircraft": ("aircraft", "trim"), "scenario": ("scenarios", "simulate"),
                       "system": ("systems", "lqr")}[kind]
    data = text.encode("utf-8") if isinstance(text, str) else text
    cases.append((f"{folder}/{name}.yaml", command, data, field, reason))


def drop_line(base, startswith):
    lines = base.splitlines(keepends=True)
    hits = [i for i, l in enumerate(lines) if l.lstrip().startswith(startswith)]
    if len(hits) != 1:
        raise SystemExit(f"generate.py: line '{startswith}' occurs {len(hits)} times")
    del lines[hits[0]]
    return "".join(lines)


def drop_section(base, header):
    """Removes 'header:' and its indented block."""
    lines = base.splitlines(keepends=True)
    out, skipping, indent = [], False, 0
    for l in lines:
        stripped = l.lstrip()
        ind = len(l) - len(stripped)
        if skipping:
            if stripped.strip() and ind <= indent:
                skipping = False
            else:
                continue
        if stripped.startswith(header + ":") and not skipping:
            skipping, indent = True, ind
            continue
        out.append(l)
    if len(out) == len(lines):
        raise SystemExit(f"generate.py: section '{header}' not found")
    return "".join(out)


# ============================ aircraft files (aerobullet trim FILE) ============================
A = "aircraft"
N = NAVION

# ---- empty, junk, not YAML ----
add(A, "empty", "", "", "the file is empty")
add(A, "only_whitespace", "   \n\n\t\n", "", "the file is empty")
add(A, "only_comments", "# an aircraft\n# to be written\n", "", "the file is empty")
add(A, "only_document_marker", "---\n", "", "the file is empty")
rng = random.Random(7)
# Random bytes: yaml-cpp either fails to scan them or reads one odd scalar (not a mapping).
JUNK_REASONS = ["must be a mapping of aircraft sections", "malformed YAML", "malformed YAML", "malformed YAML",
                "malformed YAML", "must be a mapping of aircraft sections"]
for i in range(6):
    junk = bytes(rng.randrange(256) for _ in range(64 + 40 * i))
    add(A, f"binary_junk_{i}", junk, "", JUNK_REASONS[i])
add(A, "nul_bytes", b"\x00" * 32, "", "malformed YAML")
add(A, "png_header", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x10", "", "malformed YAML")
add(A, "elf_header", b"\x7fELF\x02\x01\x01\x00" + b"\x00" * 8 + b"\x02\x00>\x00", "", "malformed YAML")
# yaml-cpp reads UTF-16 with a BOM: a valid file with only a name.
add(A, "utf16_text", "name: Navion\n".encode("utf-16"), "mass", "missing (required section")
add(A, "root_is_a_list", "- mass\n- geometry\n", "", "must be a mapping of aircraft sections")
add(A, "root_is_a_scalar", "just some text\n", "", "must be a mapping of aircraft sections")
add(A, "root_is_a_number", "42\n", "", "must be a mapping of aircraft sections")
add(A, "two_documents", N + "---\n" + N, "", "more than one YAML document")
# With a comment between, yaml-cpp reads the text as a document of its own (without, "illegal map value").
add(A, "stray_text_line", "oops\n# the Navion\n" + N, "", "stray text 'oops' before the first key")
add(A, "json_array", '["Navion", 2750]\n', "", "must be a mapping of aircraft sections")

# ---- YAML syntax ----
add(A, "truncated_flow_mapping", N[: N.index("elevator: {") + len("elevator: {min_deg: -25, max_d")], "",
    "malformed YAML")
# The open quote swallows the rest of the file into the name (a YAML multi-line scalar).
add(A, "unterminated_quote", sub(N, "name: Ryan Navion", 'name: "Ryan Navion'), "mass", "missing (required section")
add(A, "tab_indentation", sub(N, "  Ixx_slug_ft2: 1048", "\tIxx_slug_ft2: 1048"), "", "malformed YAML")
add(A, "bad_indentation", sub(N, "  Iyy_slug_ft2: 3000", "     Iyy_slug_ft2: 3000"), "", "malformed YAML")
add(A, "unclosed_list", sub(N, "elevator: {min_deg: -25, max_deg: 25, rate_deg_s: 60}",
                            "elevator: [min_deg: -25, max_deg: 25"), "", "malformed YAML")
add(A, "missing_colon_space", sub(N, "mass:\n", "mass\n"), "", "malformed YAML")

# ---- truncated at a line boundary: the sections that follow are missing ----
for cut, field, reason in [("geometry:", "geometry", "missing (required section"),
                           ("reference:", "reference", "missing (required section"),
                           ("thrust:", "aerodynamics", "missing (required section"),
                           ("aerodynamics:", "aerodynamics", "missing (required section")]:
    add(A, f"truncated_before_{field}_{cut[:-1]}", N[: N.index("\n" + cut) + 1], field, reason)
add(A, "truncated_after_mass_header", N[: N.index("mass:\n") + len("mass:\n")], "mass", "must be a mapping")
add(A, "truncated_mid_coefficients", N[: N.index("    Cma_per_rad")], "aerodynamics.coefficients.Cma_per_rad",
    "missing (required)")
add(A, "truncated_mid_key", N[: N.index("  Izz_slug_ft2") + len("  Izz_sl")], "mass.Izz_sl", "unknown field")
add(A, "truncated_mid_value", N[: N.index("weight_lb: 2750") + len("weight_lb: ")] + "\n", "mass.weight_lb",
    "has no value")

# ---- wrong types ----
add(A, "mass_is_text", sub(N, "weight_lb: 2750", "weight_lb: heavy"), "mass.weight_lb", "must be a number")
add(A, "mass_is_quoted", sub(N, "weight_lb: 2750", 'weight_lb: "2750"'), "mass.weight_lb", "quoted text")
add(A, "mass_is_str_tagged", sub(N, "weight_lb: 2750", "weight_lb: !!str 2750"), "mass.weight_lb",
    "tagged !!str")
add(A, "mass_is_custom_tagged", sub(N, "weight_lb: 2750", "weight_lb: !lb 2750"), "mass.weight_lb", "tagged !lb")
add(A, "mass_is_list", sub(N, "weight_lb: 2750", "weight_lb: [2750]"), "mass.weight_lb", "must be a number, got a list")
add(A, "mass_is_mapping", sub(N, "weight_lb: 2750", "weight_lb: {value: 2750}"), "mass.weight_lb",
    "must be a number, got a mapping")
add(A, "mass_section_is_number", sub(N, "mass:\n  weight_lb: 2750\n  Ixx_slug_ft2: 1048\n  Iyy_slug_ft2: 3000\n"
                                        "  Izz_slug_ft2: 3530\n  Ixz_slug_ft2: 0\n", "mass: 1247\n"),
    "mass", "must be a mapping")
add(A, "geometry_is_list", sub(N, "geometry:\n  S_ft2: 184\n  cbar_ft: 5.7\n  b_ft: 33.4\n",
                               "geometry: [184, 5.7, 33.4]\n"), "geometry", "must be a mapping")
add(A, "name_is_list", sub(N, "name: Ryan Navion", "name: [Ryan, Navion]"), "name", "must be a text")
add(A, "name_is_empty", sub(N, "name: Ryan Navion", "name:"), "name", "must be a text")
add(A, "span_is_bool", sub(N, "b_ft: 33.4", "b_ft: true"), "geometry.b_ft", "must be a number")
add(A, "speed_has_unit_text", sub(N, "V_ft_s: 176", "V_ft_s: 176 ft/s"), "reference.V_ft_s", "must be a number")
add(A, "comma_decimal", sub(N, "cbar_ft: 5.7", "cbar_ft: 5,7"), "geometry.cbar_ft", "must be a number")
add(A, "coefficient_is_text", sub(N, "CLa_per_rad: 4.44", "CLa_per_rad: four"), "aerodynamics.coefficients.CLa_per_rad",
    "must be a number")
add(A, "coefficient_empty", sub(N, "Cmq: -9.96", "Cmq:"), "aerodynamics.coefficients.Cmq", "has no value")
add(A, "form_is_number", sub(N, "form: coefficients", "form: 3"), "aerodynamics.form", "unknown form")
add(A, "form_unknown", sub(N, "form: coefficients", "form: coefficent"), "aerodynamics.form", "unknown form")
add(A, "limits_surface_is_number", sub(N, "rudder:   {min_deg: -30, max_deg: 30, rate_deg_s: 60}", "rudder: 30"),
    "limits.rudder", "must be a mapping")
add(A, "thrust_is_list", sub(N, "thrust:\n  reference_lb: 339\n  min_lb: 0\n  max_lb: 460\n  X_per_N: 1\n"
                                "  Z_per_N: 0\n  M_ft: 0\n", "thrust: [0, 460]\n"), "thrust", "must be a mapping")
add(A, "key_is_a_list", sub(N, "  S_ft2: 184", "  [S_ft2]: 184"), "geometry", "key that is not a plain name")
add(A, "description_is_mapping", sub(N, "description: >", "description:\n  text: >"), "", "malformed YAML")

# ---- unknown fields ----
for name, old, new, field, reason in [
        ("unknown_top_level", "geometry:", "geometrie:", "geometrie", "did you mean 'geometry'"),
        ("unknown_top_level_extra", "name: Ryan Navion", "name: Ryan Navion\nengine: Lycoming", "engine",
         "unknown field"),
        ("unknown_mass_key", "  Ixz_slug_ft2: 0", "  Ixy_slug_ft2: 0", "mass.Ixy_slug_ft2", "did you mean 'Ixx_slug_ft2'"),
        ("unknown_geometry_key", "  b_ft: 33.4", "  span_ft: 33.4", "geometry.span_ft", "unknown field"),
        ("unknown_reference_key", "  gamma_deg: 0", "  flight_path_deg: 0", "reference.flight_path_deg",
         "unknown field"),
        ("unknown_coefficient", "    Clp: -0.410", "    Clp: -0.410\n    Clpp: 0.1", "aerodynamics.coefficients.Clpp",
         "unknown field"),
        ("unknown_coefficient_typo", "    Cnr: -0.125", "    Cnrr: -0.125", "aerodynamics.coefficients.Cnrr",
         "did you mean 'Cnr'"),
        ("unknown_surface", "  rudder:", "  flaps:", "limits.flaps", "unknown field"),
        ("unknown_surface_key", "{min_deg: -20, max_deg: 20, rate_deg_s: 60}",
         "{min_deg: -20, max_deg: 20, rate_deg_s: 60, lag_s: 0.1}", "limits.aileron.lag_s", "unknown field"),
        ("unknown_thrust_key", "  M_ft: 0", "  M_ft: 0\n  idle_lb: 20", "thrust.idle_lb", "unknown field"),
        ("unknown_aero_key", "  form: coefficients", "  form: coefficients\n  reynolds: 3e6",
         "aerodynamics.reynolds", "unknown field"),
        ("case_wrong", "    CL0: 0.41", "    cl0: 0.41", "aerodynamics.coefficients.cl0", "did you mean 'CL0'"),
]:
    add(A, name, sub(N, old, new), field, reason)

# ---- missing fields ----
for line, field in [("name:", "name"), ("weight_lb:", "mass.mass_kg"), ("Ixx_slug_ft2:", "mass.Ixx_kg_m2"),
                    ("Iyy_slug_ft2:", "mass.Iyy_kg_m2"), ("Izz_slug_ft2:", "mass.Izz_kg_m2"),
                    ("S_ft2:", "geometry.S_m2"), ("cbar_ft:", "geometry.cbar_m"), ("b_ft:", "geometry.b_m"),
                    ("altitude_ft:", "reference.altitude_m"), ("V_ft_s:", "reference.V_m_s"),
                    ("alpha_deg:", "reference.alpha_rad"), ("min_lb:", "thrust.min_N"), ("max_lb:", "thrust.max_N"),
                    ("form:", "aerodynamics.form"), ("CL0:", "aerodynamics.coefficients.CL0"),
                    ("CLa_per_rad:", "aerodynamics.coefficients.CLa_per_rad"), ("CD0:", "aerodynamics.coefficients.CD0"),
                    ("Cma_per_rad:", "aerodynamics.coefficients.Cma_per_rad"),
                    ("CYb_per_rad:", "aerodynamics.coefficients.CYb_per_rad"),
                    ("Clb_per_rad:", "aerodynamics.coefficients.Clb_per_rad"),
                    ("Cnb_per_rad:", "aerodynamics.coefficients.Cnb_per_rad"),
                    ("Cnp:", "aerodynamics.coefficients.Cnp"), ("Clr:", "aerodynamics.coefficients.Clr")]:
    reason = "missing (required" if field != "aerodynamics.form" else "missing (required)"
    add(A, "missing_" + field.replace(".", "_"), drop_line(N, line), field, reason)
for section in ["mass", "geometry", "reference", "aerodynamics"]:
    add(A, "missing_section_" + section, drop_section(N, section), section, "missing (required section")
add(A, "missing_coefficients_section", sub(drop_section(N, "coefficients"), "form: coefficients\n",
                                           "form: coefficients\n"), "aerodynamics.coefficients",
    "missing (required section")
add(A, "missing_limits_rate", sub(N, "{min_deg: -25, max_deg: 25, rate_deg_s: 60}", "{min_deg: -25, max_deg: 25}"),
    "limits.elevator.rate_rad_s", "missing (required)")
add(A, "f4c_missing_cook_derivative", drop_line(F4C, "M_q:"), "aerodynamics.derivatives.M_q", "missing (required)")
add(A, "f4c_missing_derivatives_section", drop_section(F4C, "derivatives"), "aerodynamics.derivatives",
    "missing (required section")

# ---- wrong or missing units ----
for name, old, new, field, reason in [
        ("unit_missing_mass", "weight_lb: 2750", "weight: 2750", "mass.weight", "did you mean 'weight_N'"),
        ("unit_lb_for_mass", "weight_lb: 2750", "mass_lb: 2750", "mass.mass_lb", "did you mean 'mass_lbm'"),
        ("unit_unknown_inertia", "Ixx_slug_ft2: 1048", "Ixx_lb_in2: 1048", "mass.Ixx_lb_in2", "unknown field"),
        ("unit_missing_speed", "V_ft_s: 176", "V: 176", "reference.V", "unknown field"),
        ("unit_mph_speed", "V_ft_s: 176", "V_mph: 120", "reference.V_mph", "unknown field"),
        ("unit_km_altitude", "altitude_ft: 0", "altitude_km: 0", "reference.altitude_km", "did you mean"),
        ("unit_missing_alpha", "alpha_deg: 0", "alpha: 0", "reference.alpha", "unknown field"),
        ("unit_in2_area", "S_ft2: 184", "S_in2: 26496", "geometry.S_in2", "did you mean"),
        ("unit_missing_chord", "cbar_ft: 5.7", "cbar: 5.7", "geometry.cbar", "unknown field"),
        ("unit_missing_limit", "{min_deg: -25, max_deg: 25, rate_deg_s: 60}", "{min: -25, max: 25, rate_deg_s: 60}",
         "limits.elevator.min", "unknown field"),
        ("unit_kN_thrust", "max_lb: 460", "max_kN: 2", "thrust.max_kN", "unknown field"),
        ("unit_deg_for_per_rad", "CLa_per_rad: 4.44", "CLa_deg: 0.0775", "aerodynamics.coefficients.CLa_deg",
         "unknown field"),
        ("unit_two_spellings_mass", "weight_lb: 2750", "weight_lb: 2750\n  mass_kg: 1247",
         "mass.mass_kg", "gives the same quantity as 'mass.weight_lb'"),
        ("unit_two_spellings_speed", "V_ft_s: 176", "V_ft_s: 176\n  V_kt: 104", "reference.V_kt",
         "gives the same quantity as"),
        ("unit_degrees_as_radians", "alpha_deg: 0", "alpha_rad: 10", "reference.alpha_rad",
         "must lie strictly between -90 and 90 deg"),
        ("unit_limit_radians_as_degrees", "{min_deg: -20, max_deg: 20, rate_deg_s: 60}",
         "{min_rad: -20, max_rad: 20, rate_deg_s: 60}", "limits.aileron.min_rad", "must lie between -90 and 90 deg"),
        ("unit_inertia_typo_factor_10", "Izz_slug_ft2: 3530", "Izz_slug_ft2: 35300", "mass.Izz_slug_ft2",
         "exceeds Ixx_slug_ft2 + Iyy_slug_ft2"),
]:
    add(A, name, sub(N, old, new), field, reason)

# ---- mass ----
for name, old, new, field in [("mass_negative", "weight_lb: 2750", "weight_lb: -2750", "mass.weight_lb"),
                              ("mass_zero", "weight_lb: 2750", "weight_lb: 0", "mass.weight_lb"),
                              ("mass_negative_zero", "weight_lb: 2750", "weight_lb: -0.0", "mass.weight_lb"),
                              ("mass_kg_negative", "weight_lb: 2750", "mass_kg: -1247", "mass.mass_kg"),
                              ("mass_slug_zero", "weight_lb: 2750", "mass_slug: 0", "mass.mass_slug"),
                              ("mass_tiny_negative", "weight_lb: 2750", "weight_N: -1e-300", "mass.weight_N")]:
    add(A, name, sub(N, old, new), field, "must be > 0")
add(A, "f4c_mass_negative", sub(F4C, "mass_kg: 17642", "mass_kg: -17642"), "mass.mass_kg", "must be > 0")

# ---- inertia ----
for name, old, new, field, reason in [
        ("inertia_Ixx_zero", "Ixx_slug_ft2: 1048", "Ixx_slug_ft2: 0", "mass.Ixx_slug_ft2", "must be > 0"),
        ("inertia_Iyy_negative", "Iyy_slug_ft2: 3000", "Iyy_slug_ft2: -3000", "mass.Iyy_slug_ft2", "must be > 0"),
        ("inertia_Izz_negative", "Izz_slug_ft2: 3530", "Izz_slug_ft2: -3530", "mass.Izz_slug_ft2", "must be > 0"),
        ("inertia_triangle_Izz", "Izz_slug_ft2: 3530", "Izz_slug_ft2: 4100", "mass.Izz_slug_ft2",
         "no rigid body has one moment of inertia larger than the sum"),
        ("inertia_triangle_Iyy", "Iyy_slug_ft2: 3000", "Iyy_slug_ft2: 4600", "mass.Iyy_slug_ft2",
         "no rigid body has one moment of inertia larger than the sum"),
        ("inertia_triangle_Ixx", "Ixx_slug_ft2: 1048", "Ixx_slug_ft2: 7000", "mass.Ixx_slug_ft2",
         "no rigid body has one moment of inertia larger than the sum"),
        ("inertia_Ixz_too_large", "Ixz_slug_ft2: 0", "Ixz_slug_ft2: 2000", "mass.Ixz_slug_ft2",
         "positive definite"),
        ("inertia_Ixz_too_negative", "Ixz_slug_ft2: 0", "Ixz_slug_ft2: -1924", "mass.Ixz_slug_ft2",
         "positive definite"),
]:
    add(A, name, sub(N, old, new), field, reason)
add(A, "f4c_inertia_triangle", sub(F4C, "Izz_kg_m2: 189496", "Izz_kg_m2: 250000"), "mass.Izz_kg_m2",
    "larger than the sum")
add(A, "f4c_inertia_Ixz", sub(F4C, "Ixz_kg_m2: 2952", "Ixz_kg_m2: 90000"), "mass.Ixz_kg_m2", "positive definite")
# Positive definite (78000 < sqrt(Ixx Izz) = 80147) but the principal moments
# 1530, 165669, 221864 break the triangle inequality (221864 > 1530 + 165669).
add(A, "f4c_inertia_Ixz_principal", sub(F4C, "Ixz_kg_m2: 2952", "Ixz_kg_m2: 78000"), "mass.Ixz_kg_m2",
    "break the triangle inequality")

# ---- NaN and infinities ----
for i, (old, new, field) in enumerate([
        ("weight_lb: 2750", "weight_lb: .nan", "mass.weight_lb"),
        ("weight_lb: 2750", "weight_lb: .inf", "mass.weight_lb"),
        ("Ixx_slug_ft2: 1048", "Ixx_slug_ft2: .NaN", "mass.Ixx_slug_ft2"),
        ("Iyy_slug_ft2: 3000", "Iyy_slug_ft2: .Inf", "mass.Iyy_slug_ft2"),
        ("Ixz_slug_ft2: 0", "Ixz_slug_ft2: -.inf", "mass.Ixz_slug_ft2"),
        ("S_ft2: 184", "S_ft2: .nan", "geometry.S_ft2"),
        ("b_ft: 33.4", "b_ft: .INF", "geometry.b_ft"),
        ("V_ft_s: 176", "V_ft_s: .inf", "reference.V_ft_s"),
        ("altitude_ft: 0", "altitude_ft: .nan", "reference.altitude_ft"),
        ("alpha_deg: 0", "alpha_deg: .NAN", "reference.alpha_deg"),
        ("max_lb: 460", "max_lb: .inf", "thrust.max_lb"),
        ("min_lb: 0", "min_lb: -.Inf", "thrust.min_lb"),
        ("CL0: 0.41", "CL0: .nan", "aerodynamics.coefficients.CL0"),
        ("Cma_per_rad: -0.683", "Cma_per_rad: -.inf", "aerodynamics.coefficients.Cma_per_rad"),
        ("Cnr: -0.125", "Cnr: .nan", "aerodynamics.coefficients.Cnr"),
        ("alpha_max_deg: 15", "alpha_max_deg: .inf", "aerodynamics.coefficients.alpha_max_deg"),
        ("rate_deg_s: 60}\n  rudder", "rate_deg_s: .inf}\n  rudder", "limits.aileron.rate_deg_s"),
]):
    add(A, f"nonfinite_{i:02d}_{field.split('.')[-1]}", sub(N, old, new), field, "must be a finite number")
add(A, "f4c_nonfinite_derivative", sub(F4C, "M_w: -0.2169", "M_w: .nan"), "aerodynamics.derivatives.M_w",
    "must be a finite number")
add(A, "f4c_nonfinite_density", sub(F4C, "density_kg_m3: 0.3809", "density_kg_m3: .inf"),
    "reference.density_kg_m3", "must be a finite number")

# ---- huge values ----
for name, old, new, field, reason in [
        ("huge_mass_overflow", "weight_lb: 2750", "weight_lb: 1e400", "mass.weight_lb", "out of the range"),
        ("huge_negative_overflow", "Cmq: -9.96", "Cmq: -1e999", "aerodynamics.coefficients.Cmq", "out of the range"),
        ("huge_mass", "weight_lb: 2750", "weight_lb: 1e300", "mass.weight_lb", "implausibly large"),
        ("huge_inertia", "Iyy_slug_ft2: 3000", "Iyy_slug_ft2: 1e20", "mass.Iyy_slug_ft2", "implausibly large"),
        ("huge_area", "S_ft2: 184", "S_ft2: 1e250", "geometry.S_ft2", "implausibly large"),
        ("huge_altitude", "altitude_ft: 0", "altitude_ft: 1e9", "reference.altitude_ft", "outside the ISA 1976"),
        # below the 1e16 bound: refused by the trim at the reference (no equilibrium), naming the field
        ("huge_speed", "V_ft_s: 176", "V_ft_s: 1e12", "reference", "u_dot = 0 (x-force balance"),
        ("huge_mach", "V_ft_s: 176", "mach: 1e6", "reference", "trim infeasible at V = 3.403e+08 m/s"),
        ("huge_alpha", "alpha_deg: 0", "alpha_deg: 1e20", "reference.alpha_deg", "implausibly large"),
        ("large_alpha", "alpha_deg: 0", "alpha_deg: 1e5", "reference.alpha_deg", "must lie strictly between"),
        ("huge_thrust", "max_lb: 460", "max_lb: 1e300", "thrust.max_lb", "implausibly large"),
        ("huge_coefficient", "CD0: 0.05", "CD0: 1e300", "aerodynamics.coefficients.CD0", "implausibly large"),
        ("huge_rate_limit", "rate_deg_s: 60}\n  aileron", "rate_deg_s: 1e300}\n  aileron", "limits.elevator.rate_deg_s",
         "implausibly large"),
]:
    add(A, name, sub(N, old, new), field, reason)

# ---- other physical and consistency checks ----
for name, old, new, field, reason in [
        ("area_zero", "S_ft2: 184", "S_ft2: 0", "geometry.S_ft2", "must be > 0"),
        ("chord_negative", "cbar_ft: 5.7", "cbar_ft: -5.7", "geometry.cbar_ft", "must be > 0"),
        ("speed_zero", "V_ft_s: 176", "V_ft_s: 0", "reference.V_ft_s", "must be > 0"),
        ("speed_negative", "V_ft_s: 176", "V_ft_s: -176", "reference.V_ft_s", "must be > 0"),
        ("altitude_below_isa", "altitude_ft: 0", "altitude_ft: -20000", "reference.altitude_ft", "outside the ISA 1976"),
        ("alpha_90", "alpha_deg: 0", "alpha_deg: 90", "reference.alpha_deg", "must lie strictly between"),
        ("gamma_100", "gamma_deg: 0", "gamma_deg: 100", "reference.gamma_deg", "must lie between -90 and 90"),
        ("density_negative", "gamma_deg: 0", "gamma_deg: 0\n  density_kg_m3: -1.2", "reference.density_kg_m3",
         "must be > 0"),
        ("thrust_min_above_max", "min_lb: 0", "min_lb: 500", "thrust.min_lb", "must not exceed"),
        ("thrust_reference_outside", "reference_lb: 339", "reference_lb: 600", "thrust.reference_lb", "lies outside"),
        ("limit_min_above_max", "{min_deg: -30, max_deg: 30, rate_deg_s: 60}", "{min_deg: 30, max_deg: -30, rate_deg_s: 60}",
         "limits.rudder.min_deg", "must not exceed"),
        ("limit_rate_zero", "{min_deg: -30, max_deg: 30, rate_deg_s: 60}", "{min_deg: -30, max_deg: 30, rate_deg_s: 0}",
         "limits.rudder.rate_deg_s", "must be > 0"),
        ("limit_deflection_100deg", "{min_deg: -25, max_deg: 25, rate_deg_s: 60}",
         "{min_deg: -25, max_deg: 100, rate_deg_s: 60}", "limits.elevator.max_deg", "must lie between -90 and 90"),
        ("alpha_range_inverted", "alpha_min_deg: -10", "alpha_min_deg: 20", "aerodynamics.coefficients.alpha_min_deg",
         "alpha_min must be below alpha_max"),
        ("alpha_range_excludes_reference", "alpha_deg: 0", "alpha_deg: 20", "reference.alpha_deg",
         "outside the coefficient model's validity"),
        ("beta_max_zero", "beta_max_deg: 20", "beta_max_deg: 0", "aerodynamics.coefficients.beta_max_deg", "must be > 0"),
        ("alpha_max_90", "alpha_max_deg: 15", "alpha_max_deg: 95", "aerodynamics.coefficients.alpha_max_deg",
         "must lie strictly between -90 and 90"),
        ("form_mixed_sections", "  form: coefficients", "  form: cook_dimensionless", "aerodynamics.coefficients",
         "belongs to 'form: coefficients'"),
]:
    add(A, name, sub(N, old, new), field, reason)

# ---- duplicate keys ----
for name, old, new, field in [("duplicate_mass_key", "weight_lb: 2750", "weight_lb: 2750\n  weight_lb: 2750", "mass.weight_lb"),
                              ("duplicate_section", "geometry:", "mass:\n  weight_lb: 2750\ngeometry:", "mass"),
                              ("duplicate_name", "name: Ryan Navion", "name: Ryan Navion\nname: Navion", "name"),
                              ("duplicate_coefficient", "CL0: 0.41", "CL0: 0.41\n    CL0: 0.40", "aerodynamics.coefficients.CL0"),
                              ("duplicate_in_flow_map", "{min_deg: -20, max_deg: 20, rate_deg_s: 60}",
                               "{min_deg: -20, max_deg: 20, min_deg: -10, rate_deg_s: 60}", "limits.aileron.min_deg")]:
    add(A, name, sub(N, old, new), field, "appears twice")

# ---- impossible trims at the file's reference condition ----
add(A, "trim_too_fast_for_thrust", sub(sub(N, "V_ft_s: 176", "V_ft_s: 400"), "reference_lb: 339", "reference_lb: 400"),
    "reference", "trim infeasible")
add(A, "trim_too_slow_for_alpha", sub(N, "V_ft_s: 176", "V_ft_s: 60"), "reference", "trim infeasible")
add(A, "trim_thrust_too_small", sub(sub(N, "max_lb: 460", "max_lb: 100"), "reference_lb: 339", "reference_lb: 100"),
    "reference", "trim infeasible")
add(A, "trim_no_elevator_authority", sub(sub(N, "Cm0: 0", "Cm0: 0.5"), "CLde_per_rad: 0.355", "CLde_per_rad: 0"),
    "reference", "trim infeasible")

# ============================ scenario files (aerobullet simulate FILE --out ...) ============================
S = "scenario"
B = SCENARIO

add(S, "empty", "", "", "the file is empty")
add(S, "only_comments", "# a scenario\n", "", "the file is empty")
add(S, "binary_junk", bytes(random.Random(11).randrange(256) for _ in range(300)), "", "must be a mapping")
add(S, "nul_bytes", b"\x00\x01\x02" * 20, "", "must be a mapping")
add(S, "root_is_a_list", "- aircraft\n- simulation\n", "", "must be a mapping")
add(S, "two_documents", B + "---\n" + B, "", "more than one YAML document")
add(S, "gravity_zero_with_trim", sub(B, "  duration_s: 0.1\n", "  duration_s: 0.1\n  gravity_m_s2: 0\n"),
    "simulation.gravity_m_s2", "starts from a trim, which balances its weight")
add(S, "bool_is_str_tagged", sub(B, "ground: {enabled: true,", "ground: {enabled: !!str true,"),
    "simulation.world.ground.enabled", "must be true or false")
add(S, "truncated_mid_flow", B[: B.index("{mode: level,") + len("{mode: level, spe")], "", "malformed YAML")
add(S, "truncated_before_simulation", B[: B.index("simulation:")], "simulation", "missing (required section")
add(S, "truncated_mid_simulation", B[: B.index("  dt_s:")], "simulation.dt_s", "missing (required)")
add(S, "truncated_in_aircraft", B[: B.index("    initial:")], "simulation", "missing (required section")
add(S, "tab_indentation", sub(B, "  duration_s: 0.1", "\tduration_s: 0.1"), "", "malformed YAML")

# ---- simulation settings ----
for name, old, new, field, reason in [
        ("duration_zero", "duration_s: 0.1", "duration_s: 0", "simulation.duration_s", "must be > 0"),
        ("duration_negative", "duration_s: 0.1", "duration_s: -5", "simulation.duration_s", "must be > 0"),
        ("duration_inf", "duration_s: 0.1", "duration_s: .inf", "simulation.duration_s", "must be a finite number"),
        ("duration_text", "duration_s: 0.1", "duration_s: ten", "simulation.duration_s", "must be a number"),
        ("duration_unit_missing", "duration_s: 0.1", "duration: 0.1", "simulation.duration", "did you mean 'duration_s'"),
        ("duration_minutes", "duration_s: 0.1", "duration_min: 0.1", "simulation.duration_min", "unknown field"),
        ("dt_zero", "dt_s: 0.01", "dt_s: 0", "simulation.dt_s", "must be > 0"),
        ("dt_negative", "dt_s: 0.01", "dt_s: -0.01", "simulation.dt_s", "must be > 0"),
        ("dt_nan", "dt_s: 0.01", "dt_s: .nan", "simulation.dt_s", "must be a finite number"),
        ("dt_longer_than_run", "dt_s: 0.01", "dt_s: 1", "simulation.dt_s", "is longer than duration_s"),
        ("dt_too_many_steps", "dt_s: 0.01", "dt_s: 1e-12", "simulation.dt_s", "more than the limit 1e8"),
        ("dt_ms", "dt_s: 0.01", "dt_ms: 10", "simulation.dt_ms", "did you mean 'dt_s'"),
        ("substeps_zero", "engine: native", "engine: native\n  substeps: 0", "simulation.substeps", "must lie between 1"),
        ("substeps_negative", "engine: native", "engine: native\n  substeps: -2", "simulation.substeps", "must lie between 1"),
        ("substeps_fraction", "engine: native", "engine: native\n  substeps: 1.5", "simulation.substeps",
         "must be a whole number"),
        ("substeps_huge", "engine: native", "engine: native\n  substeps: 1e12", "simulation.substeps", "must lie between 1"),
        ("engine_unknown", "engine: native", "engine: bulet", "simulation.engine", "did you mean 'bullet'"),
        ("engine_list", "engine: native", "engine: [native, bullet]", "simulation.engine", "must be one name"),
        ("engine_empty", "engine: native", "engine:", "simulation.engine", "has no value"),
        ("integrator_unknown", "engine: native", "engine: native\n  integrator: euler", "simulation.integrator",
         "unknown integrator"),
        ("gravity_negative", "engine: native", "engine: native\n  gravity_m_s2: -9.81", "simulation.gravity_m_s2",
         "must be >= 0"),
        ("gravity_unit", "engine: native", "engine: native\n  gravity: 9.81", "simulation.gravity", "unknown field"),
        ("up_axis_unknown", "  world:\n", "  world:\n    up_axis: x\n", "simulation.world.up_axis", "unknown up axis"),
        ("ground_contact_unknown", "  world:\n", "  world:\n    on_ground_contact: bounce\n",
         "simulation.world.on_ground_contact", "unknown ground-contact rule"),
        ("ground_enabled_text", "enabled: true", "enabled: maybe", "simulation.world.ground.enabled",
         "must be true or false"),
        ("ground_altitude_outside_isa", "enabled: true, altitude_m: 0", "enabled: true, altitude_m: 1e6",
         "simulation.world.ground.altitude_m", "ISA"),
        ("ground_above_aircraft", "enabled: true, altitude_m: 0", "enabled: true, altitude_m: 2000",
         "aircraft[0].initial.trim", "below the ground"),
        ("log_every_zero", "log_every: 1", "log_every: 0", "output.log_every", "must lie between 1"),
        ("log_every_fraction", "log_every: 1", "log_every: 2.5", "output.log_every", "must be a whole number"),
        ("columns_duplicate", "log_every: 1", "log_every: 1\n  columns: [alpha_deg, alpha_deg]", "output.columns[1]",
         "is listed twice"),
        ("columns_bad_name", "log_every: 1", "log_every: 1\n  columns: [alpha deg]", "output.columns[0]",
         "must be a column name"),
        ("columns_unknown", "log_every: 1", "log_every: 1\n  columns: [mach, alpha_degs]", "output.columns[1]",
         "unknown column"),
        ("output_unknown", "log_every: 1", "log_every: 1\n  format: parquet", "output.format", "unknown field"),
        ("missing_duration", "  duration_s: 0.1\n", "", "simulation.duration_s", "missing (required)"),
        ("missing_dt", "  dt_s: 0.01\n", "", "simulation.dt_s", "missing (required)"),
        ("duplicate_dt", "  dt_s: 0.01\n", "  dt_s: 0.01\n  dt_s: 0.02\n", "simulation.dt_s", "appears twice"),
        ("duplicate_simulation", "output:", "simulation:\n  duration_s: 1\n  dt_s: 0.1\noutput:", "simulation",
         "appears twice"),
        ("unknown_top_level", "output:", "outputs:", "outputs", "did you mean 'output'"),
        ("unknown_simulation_key", "  engine: native", "  engine: native\n  threads: 4", "simulation.threads",
         "unknown field"),
        # runtime guard settings (simulation.guards)
        ("guards_min_airspeed_negative", "  engine: native", "  engine: native\n  guards: {min_airspeed_m_s: -1}",
         "simulation.guards.min_airspeed_m_s", "must be >= 0"),
        ("guards_min_airspeed_nan", "  engine: native", "  engine: native\n  guards: {min_airspeed_m_s: .nan}",
         "simulation.guards.min_airspeed_m_s", "must be a finite number"),
        ("guards_on_validity_unknown", "  engine: native", "  engine: native\n  guards: {on_validity: ignore}",
         "simulation.guards.on_validity", "unknown validity action"),
        ("guards_saturation_negative", "  engine: native", "  engine: native\n  guards: {max_saturation_s: -2}",
         "simulation.guards.max_saturation_s", "must be > 0"),
        ("guards_unknown_key", "  engine: native", "  engine: native\n  guards: {max_alpha_deg: 20}",
         "simulation.guards.max_alpha_deg", "unknown field"),
        ("guards_is_number", "  engine: native", "  engine: native\n  guards: 5",
         "simulation.guards", "must be a mapping"),
]:
    add(S, name, sub(B, old, new), field, reason)
add(S, "missing_simulation", drop_section(B, "simulation"), "simulation", "missing (required section")

# ---- aircraft entries and references ----
for name, old, new, field, reason in [
        ("aircraft_file_missing", "file: ../../../worlds/aircraft/navion.yaml", "file: ../../../worlds/aircraft/nope.yaml",
         "aircraft[0].file", "file not found"),
        ("aircraft_file_is_directory", "file: ../../../worlds/aircraft/navion.yaml", "file: ../../../worlds/aircraft",
         "aircraft[0].file", "is a directory"),
        ("aircraft_file_bad_mass", "file: ../../../worlds/aircraft/navion.yaml", "file: ../aircraft/mass_negative.yaml",
         "aircraft[0].file", "must be > 0"),
        ("aircraft_file_empty", "file: ../../../worlds/aircraft/navion.yaml", "file: ../aircraft/empty.yaml",
         "aircraft[0].file", "the file is empty"),
        ("aircraft_file_junk", "file: ../../../worlds/aircraft/navion.yaml", "file: ../aircraft/png_header.yaml",
         "aircraft[0].file", "malformed YAML"),
        ("aircraft_file_is_scenario", "file: ../../../worlds/aircraft/navion.yaml",
         "file: ../../../worlds/f4c_pitch_sas.yaml", "aircraft[0].file", "unknown field"),
        ("aircraft_file_key_missing", "    file: ../../../worlds/aircraft/navion.yaml\n", "", "aircraft[0].file",
         "missing (required)"),
        ("aircraft_file_is_list", "file: ../../../worlds/aircraft/navion.yaml", "file: [navion.yaml]",
         "aircraft[0].file", "must be a text"),
        ("aircraft_name_missing", "  - name: navion\n    file:", "  - file:", "aircraft[0].name", "missing (required)"),
        ("aircraft_name_spaces", "- name: navion", "- name: my navion", "aircraft[0].name", "is not a valid id"),
        ("aircraft_name_duplicate", "simulation:", "  - {name: navion, file: ../../../worlds/aircraft/navion.yaml}\n"
                                                   "simulation:", "aircraft[1].name", "is used twice"),
        ("aircraft_list_empty", "aircraft:\n", "aircraft: []\nx_unused:\n", "x_unused", "unknown field"),
        ("aircraft_is_mapping", "aircraft:\n  name: navion\n  file: ../../../worlds/aircraft/navion.yaml\n"
                                "simulation: {duration_s: 0.1, dt_s: 0.01}\n", None, "aircraft", "must be a list"),
        ("aircraft_entry_is_text", "simulation:", "  - navion\nsimulation:", "aircraft[1]", "must be a mapping"),
        ("aircraft_unknown_key", "    actuators:", "    autopilot: on\n    actuators:", "aircraft[0].autopilot",
         "unknown field"),
        ("model_unknown", "    initial:", "    model: linear\n    initial:", "aircraft[0].model", "unknown"),
        ("model_coefficient_for_cook", "file: ../../../worlds/aircraft/navion.yaml",
         "file: ../../../worlds/aircraft/f4c.yaml\n    model: coefficient", "aircraft[0].model", "coefficient"),
        ("no_bodies", drop_section(B, "aircraft"), None, "aircraft", "has no bodies"),
]:
    if new is None:
        add(S, name, old, field, reason)
    else:
        add(S, name, sub(B, old, new), field, reason)

# ---- initial condition and impossible trims ----
T0 = "trim: {mode: level, speed_m_s: 53.6, altitude_m: 1000, heading_deg: 0}"
for name, new, field, reason in [
        ("trim_too_fast", "trim: {mode: level, speed_m_s: 150, altitude_m: 1000}", "aircraft[0].initial.trim",
         "trim infeasible"),
        ("trim_too_slow", "trim: {mode: level, speed_m_s: 15, altitude_m: 1000}", "aircraft[0].initial.trim",
         "trim infeasible"),
        ("trim_climb_too_steep", "trim: {mode: climb, speed_m_s: 53.6, gamma_deg: 40}", "aircraft[0].initial.trim",
         "trim infeasible"),
        ("trim_turn_too_tight", "trim: {mode: turn, speed_m_s: 53.6, bank_deg: 80}", "aircraft[0].initial.trim",
         "trim infeasible"),
        ("trim_speed_negative", "trim: {mode: level, speed_m_s: -50}", "aircraft[0].initial.trim.speed_m_s", "must be > 0"),
        ("trim_speed_zero", "trim: {mode: level, speed_kt: 0}", "aircraft[0].initial.trim.speed_kt", "must be > 0"),
        ("trim_speed_nan", "trim: {mode: level, speed_m_s: .nan}", "aircraft[0].initial.trim.speed_m_s",
         "must be a finite number"),
        ("trim_speed_unit_missing", "trim: {mode: level, speed: 53.6}", "aircraft[0].initial.trim.speed",
         "unknown field"),
        ("trim_altitude_outside_isa", "trim: {mode: level, altitude_m: 100000}", "aircraft[0].initial.trim.altitude_m",
         "ISA"),
        ("trim_mode_unknown", "trim: {mode: cruise}", "aircraft[0].initial.trim.mode", "unknown"),
        ("trim_level_with_bank", "trim: {mode: level, bank_deg: 30}", "aircraft[0].initial.trim.bank_deg", "does not apply to mode level"),
        ("trim_level_with_gamma", "trim: {mode: level, gamma_deg: 5}", "aircraft[0].initial.trim.gamma_deg", "does not apply to mode level"),
        ("trim_turn_two_specs", "trim: {mode: turn, bank_deg: 30, turn_rate_deg_s: 3}",
         "aircraft[0].initial.trim.turn_rate_deg_s", "not both"),
        ("trim_two_speeds", "trim: {speed_m_s: 53.6, speed_kt: 104}", "aircraft[0].initial.trim.speed_kt",
         "gives the same quantity as"),
        ("trim_is_text", "trim: level", "aircraft[0].initial.trim", "must be a mapping"),
        ("trim_and_state", "trim: {mode: level}\n      state: {altitude_m: 1000, u_m_s: 50}", "aircraft[0].initial.state",
         "cannot be given together with 'trim'"),
        ("state_missing_altitude", "state: {u_m_s: 50}", "aircraft[0].initial.state.altitude_m", "missing (required)"),
        ("state_missing_speed", "state: {altitude_m: 1000}", "aircraft[0].initial.state.u_m_s", "missing (required)"),
        ("state_negative_u", "state: {altitude_m: 1000, u_m_s: -50}", "aircraft[0].initial.state.u_m_s", "must be > 0"),
        ("state_inf_rate", "state: {altitude_m: 1000, u_m_s: 50, q_rad_s: .inf}", "aircraft[0].initial.state.q_rad_s",
         "must be a finite number"),
        ("state_thrust_beyond_limit", "state: {altitude_m: 1000, u_m_s: 50, controls: {thrust_N: 1e5}}",
         "aircraft[0].initial.state.controls.thrust_N", "lies outside the aircraft file's thrust range"),
        ("state_elevator_beyond_limit", "state: {altitude_m: 1000, u_m_s: 50, controls: {delta_e_deg: 40}}",
         "aircraft[0].initial.state.controls.delta_e_deg", "lies outside the aircraft file's limits"),
        ("state_unknown_key", "state: {altitude_m: 1000, u_m_s: 50, alpha_deg: 5}", "aircraft[0].initial.state.alpha_deg",
         "unknown field"),
        ("perturbation_nan", T0 + "\n      perturbation: {phi_deg: .nan}", "aircraft[0].initial.perturbation.phi_deg",
         "must be a finite number"),
        ("perturbation_unknown", T0 + "\n      perturbation: {roll_deg: 20}", "aircraft[0].initial.perturbation.roll_deg",
         "unknown field"),
]:
    add(S, name, sub(B, T0, new), field, reason)

# ---- inputs ----
I0 = "{channel: delta_e, type: step, amplitude_deg: -1, t_start_s: 0.05}"
for name, new, field, reason in [
        ("input_channel_unknown", "{channel: elevator, type: step, amplitude_deg: -1}", "aircraft[0].inputs[0].channel",
         "unknown"),
        ("input_type_unknown", "{channel: delta_e, type: ramp, amplitude_deg: -1}", "aircraft[0].inputs[0].type",
         "unknown"),
        ("input_amplitude_missing", "{channel: delta_e, type: step, t_start_s: 0.05}",
         "aircraft[0].inputs[0].amplitude_rad", "missing (required)"),
        ("input_amplitude_unit_missing", "{channel: delta_e, type: step, amplitude: -1}",
         "aircraft[0].inputs[0].amplitude", "did you mean 'amplitude_rad'"),
        ("input_amplitude_thrust_unit", "{channel: delta_e, type: step, amplitude_N: 100}",
         "aircraft[0].inputs[0].amplitude_N", "does not apply to type step on channel delta_e"),
        ("input_amplitude_nan", "{channel: delta_e, type: step, amplitude_deg: .nan}",
         "aircraft[0].inputs[0].amplitude_deg", "must be a finite number"),
        ("input_t_start_negative", "{channel: delta_e, type: step, amplitude_deg: -1, t_start_s: -1}",
         "aircraft[0].inputs[0].t_start_s", ">= 0"),
        ("input_doublet_width_zero", "{channel: delta_e, type: doublet, amplitude_deg: 1, width_s: 0}",
         "aircraft[0].inputs[0].width_s", "must be > 0"),
        ("input_doublet_width_missing", "{channel: delta_e, type: doublet, amplitude_deg: 1}",
         "aircraft[0].inputs[0].width_s", "missing (required)"),
        ("input_triangle_zero_length", "{channel: delta_e, type: triangle, amplitude_deg: 1, rise_s: 0, fall_s: 0}",
         "aircraft[0].inputs[0].fall_s", "rise_s + fall_s must be > 0"),
        ("input_table_not_increasing", "{channel: delta_e, type: table, points_deg: [[0, 0], [1, 1], [0.5, 0]]}",
         "aircraft[0].inputs[0].points_deg[2]", "increasing"),
        ("input_table_ragged", "{channel: delta_e, type: table, points_deg: [[0, 0], [1]]}",
         "aircraft[0].inputs[0].points_deg[1]", "must be a pair [t_s, value]"),
        ("input_table_empty", "{channel: delta_e, type: table, points_deg: []}", "aircraft[0].inputs[0].points_deg", "has no points"),
        ("input_width_on_step", "{channel: delta_e, type: step, amplitude_deg: -1, width_s: 1}",
         "aircraft[0].inputs[0].width_s", "does not apply to"),
        ("input_is_text", "delta_e step", "aircraft[0].inputs[0]", "must be a mapping"),
]:
    add(S, name, sub(B, I0, new), field, reason)

# ---- controllers (bad references: unknown controller; inconsistent sample rate) ----
C0 = "{type: pitch_damper, gain: 0.1}"
for name, new, field, reason in [
        ("controller_unknown_type", "{type: autopilot, gain: 0.1}", "aircraft[0].controllers[0].type",
         "unknown controller type"),
        ("controller_typo_type", "{type: pitch_dampr, gain: 0.1}", "aircraft[0].controllers[0].type",
         "did you mean 'pitch_damper'"),
        ("controller_type_missing", "{gain: 0.1}", "aircraft[0].controllers[0].type", "missing"),
        ("controller_gain_nan", "{type: pitch_damper, gain: .nan}", "aircraft[0].controllers[0].gain",
         "must be a finite number"),
        ("controller_gain_text", "{type: pitch_damper, gain: high}", "aircraft[0].controllers[0].gain",
         "must be a number"),
        ("controller_gain_missing", "{type: pitch_damper}", "aircraft[0].controllers[0].gain", "missing (required)"),
        ("controller_unknown_key", "{type: pitch_damper, gain: 0.1, limit_deg: 5}",
         "aircraft[0].controllers[0].limit_deg", "unknown field"),
        ("controller_rate_zero", "{type: pitch_damper, gain: 0.1, sample_rate_hz: 0}",
         "aircraft[0].controllers[0].sample_rate_hz", "must be > 0"),
        ("controller_rate_not_multiple", "{type: pitch_damper, gain: 0.1, sample_rate_hz: 30}",
         "aircraft[0].controllers[0]", "whole multiple of the simulation step"),
        ("controller_rate_faster_than_step", "{type: pitch_damper, gain: 0.1, sample_rate_hz: 1000}",
         "aircraft[0].controllers[0]", "whole multiple of the simulation step"),
        ("controller_offset_on_rate", "{type: pitch_damper, gain: 0.1, offset_deg: 2}", "aircraft[0].controllers[0]",
         "takes no offset"),
        ("controller_is_text", "pitch_damper", "aircraft[0].controllers[0]", "must be a mapping"),
        ("controller_lqr_unknown_state", "{type: lqr, subsystem: longitudinal, Q_diag: {speed: 1}, R_diag: {delta_e: 1, thrust: 1e-8}}",
         "aircraft[0].controllers[0].Q_diag.speed", "unknown field"),
        ("controller_lqr_unknown_subsystem", "{type: lqr, subsystem: vertical, Q_diag: {u: 1}, R_diag: {delta_e: 1}}",
         "aircraft[0].controllers[0].subsystem", "unknown"),
]:
    add(S, name, sub(B, C0, new), field, reason)

# ---- actuators and wind ----
for name, old, new, field, reason in [
        ("lag_negative", "lag_s: 0.05", "lag_s: -0.05", "aircraft[0].actuators.lag_s", ">= 0"),
        ("lag_unknown_channel", "lag_s: 0.05", "lag_s: {delta_e: 0.05, flaps: 0.1}", "aircraft[0].actuators.lag_s.flaps",
         "unknown field"),
        ("rate_limits_text", "lag_s: 0.05", "lag_s: 0.05\n      use_rate_limits: sometimes",
         "aircraft[0].actuators.use_rate_limits", "must be true or false"),
        ("wind_speed_negative", "simulation:", "wind: {speed_m_s: -5, from_deg: 0}\nsimulation:", "wind.speed_m_s",
         ">= 0"),
        ("wind_vector_two", "simulation:", "wind: {steady_N_m_s: [1, 2]}\nsimulation:", "wind.steady_N_m_s",
         "must have 3 entries"),
        ("wind_vector_nan", "simulation:", "wind: {steady_N_m_s: [1, .nan, 0]}\nsimulation:", "wind.steady_N_m_s[1]",
         "must be a finite number"),
        ("wind_both_forms", "simulation:", "wind: {steady_N_m_s: [1, 0, 0], speed_m_s: 5}\nsimulation:",
         "wind.speed_m_s", "cannot be combined"),
        ("turbulence_model_unknown", "simulation:", "wind: {turbulence: {model: von_karman}}\nsimulation:",
         "wind.turbulence.model", "unknown turbulence model"),
        ("turbulence_intensity_unknown", "simulation:", "wind: {turbulence: {model: dryden, intensity: extreme}}\nsimulation:",
         "wind.turbulence.intensity", "unknown turbulence intensity"),
        ("turbulence_no_strength", "simulation:", "wind: {turbulence: {model: dryden}}\nsimulation:",
         "wind.turbulence.intensity", "needs a strength"),
        ("turbulence_two_strengths", "simulation:", "wind: {turbulence: {model: dryden, intensity: light, W20_m_s: 5}}\nsimulation:",
         "wind.turbulence.W20_m_s", "a second time"),
        ("turbulence_seed_negative", "simulation:", "wind: {turbulence: {model: dryden, intensity: light, seed: -1}}\nsimulation:",
         "wind.turbulence.seed", "must lie between 0"),
]:
    add(S, name, sub(B, old, new), field, reason)

# ---- rigid bodies ----
R = RIGID
for name, old, new, field, reason in [
        ("rigid_mass_negative", "mass_kg: 100", "mass_kg: -100", "rigid_bodies[0].mass_kg", "must be > 0"),
        ("rigid_triangle", "Izz_kg_m2: 25", "Izz_kg_m2: 40", "rigid_bodies[0].Izz_kg_m2", "larger than the sum"),
        ("rigid_inertia_missing", "    Iyy_kg_m2: 20\n", "", "rigid_bodies[0].Iyy_kg_m2", "missing (required)"),
        ("rigid_inertia_nan", "Ixx_kg_m2: 10", "Ixx_kg_m2: .nan", "rigid_bodies[0].Ixx_kg_m2", "must be a finite number"),
        ("rigid_on_linear_engine", "engine: native", "engine: linear", "rigid_bodies[0]", "linear engine"),
        ("rigid_name_clash", "simulation:", "  - {name: box, mass_kg: 1, Ixx_kg_m2: 1, Iyy_kg_m2: 1, Izz_kg_m2: 1}\nsimulation:",
         "rigid_bodies[1].name", "is used twice"),
        ("rigid_controls", "p_rad_s: 0.5", "p_rad_s: 0.5, controls: {delta_e_deg: 1}",
         "rigid_bodies[0].initial.state.controls", "unknown field"),
]:
    add(S, name, sub(R, old, new), field, reason)

# ============================ system files (aerobullet lqr FILE) ============================
Y = "system"
M = SYS_MATRIX
add(Y, "empty", "", "", "the file is empty")
add(Y, "binary_junk", bytes(random.Random(3).randrange(256) for _ in range(120)), "", "must be a mapping")
add(Y, "root_is_list", "- A\n- B\n", "", "must be a mapping")
for name, old, new, field, reason in [
        ("A_not_square", "A: [[0, 1],\n    [0, 0]]", "A: [[0, 1, 0],\n    [0, 0, 1]]", "A", "square"),
        ("A_ragged", "A: [[0, 1],\n    [0, 0]]", "A: [[0, 1],\n    [0]]", "A[1]", "has 1 entries but row 0 has 2"),
        ("A_nan", "A: [[0, 1],\n    [0, 0]]", "A: [[0, 1],\n    [.nan, 0]]", "A[1][0]", "must be a finite number"),
        ("A_text", "A: [[0, 1],\n    [0, 0]]", "A: [[0, one],\n    [0, 0]]", "A[0][1]", "must be a number"),
        ("A_missing", "A: [[0, 1],\n    [0, 0]]\n", "", "A", "missing"),
        ("B_wrong_rows", "B: [[0],\n    [1]]", "B: [[0],\n    [1],\n    [2]]", "B", "must be"),
        ("B_inf", "B: [[0],\n    [1]]", "B: [[0],\n    [.inf]]", "B[1][0]", "must be a finite number"),
        ("Q_not_symmetric", "Q: [[1, 0],\n    [0, 1]]", "Q: [[1, 2],\n    [0, 1]]", "Q", "symmetric"),
        ("Q_indefinite", "Q: [[1, 0],\n    [0, 1]]", "Q: [[1, 0],\n    [0, -1]]", "Q", "must be positive semidefinite"),
        ("Q_wrong_size", "Q: [[1, 0],\n    [0, 1]]", "Q: [[1]]", "Q", "must be"),
        ("R_zero", "R: [[1]]", "R: [[0]]", "R", "must be positive definite"),
        ("R_negative", "R: [[1]]", "R: [[-1]]", "R", "must be positive definite"),
        ("R_nan", "R: [[1]]", "R: [[.nan]]", "R[0][0]", "must be a finite number"),
        ("states_wrong_count", "states: [x, v]", "states: [x, v, a]", "states", "has 3 names but there are 2 states"),
        ("states_duplicate", "states: [x, v]", "states: [x, x]", "states[1]", "appears twice"),
        ("unknown_key", "inputs: [f]", "inputs: [f]\nP: [[1]]", "P", "unknown field"),
        ("duplicate_A", "B: [[0],", "A: [[0]]\nB: [[0],", "A", "appears twice"),
]:
    add(Y, name, sub(M, old, new), field, reason)
AC = SYS_AIRCRAFT
for name, old, new, field, reason in [
        ("aircraft_missing_file", "../../../worlds/aircraft/f4c.yaml", "../../../worlds/aircraft/f5.yaml", "aircraft",
         "file not found"),
        ("aircraft_bad_file", "../../../worlds/aircraft/f4c.yaml", "../aircraft/inertia_triangle_Izz.yaml", "aircraft",
         "larger than the sum"),
        ("aircraft_trim_impossible", "trim: {mode: level}", "trim: {mode: level, speed_m_s: 40}", "trim",
         "trim does not converge"),
        ("aircraft_subsystem_unknown", "subsystem: longitudinal", "subsystem: vertical", "subsystem", "unknown"),
        ("aircraft_Q_unknown_state", "Q_diag: {u: 0.04,", "Q_diag: {speed: 0.04,", "Q_diag.speed", "unknown field"),
        ("aircraft_R_missing_input", "R_diag: {delta_e: 100, thrust: 1.0e-8}", "R_diag: {delta_e: 100}", "R_diag", "gives no weight > 0 to input 'thrust'"),
        ("aircraft_R_negative", "R_diag: {delta_e: 100, thrust: 1.0e-8}", "R_diag: {delta_e: -100, thrust: 1.0e-8}",
         "R_diag.delta_e", "must be >= 0"),
        ("aircraft_with_A", "subsystem: longitudinal", "subsystem: longitudinal\nA: [[1]]", "A", "does not apply to a system given by 'aircraft:'"),
        ("aircraft_model_unknown", "model: auto", "model: exact", "model", "unknown aero model 'exact'"),
]:
    add(Y, name, sub(AC, old, new), field, reason)

# ============================ write ============================


def main():
    for folder in ("aircraft", "scenarios", "systems"):
        shutil.rmtree(os.path.join(HERE, folder), ignore_errors=True)
        os.makedirs(os.path.join(HERE, folder))
    seen = set()
    for rel, _, data, _, _ in cases:
        if rel in seen:
            raise SystemExit(f"generate.py: {rel} generated twice")
        seen.add(rel)
        with open(os.path.join(HERE, rel), "wb") as f:
            f.write(data)
    with open(os.path.join(HERE, "expected.yaml"), "w", encoding="utf-8") as f:
        f.write("# Generated by tests/bad_inputs/generate.py; one entry per corpus file.\n"
                "# command: the aerobullet subcommand that reads the file; field: the field the\n"
                "# message must name ('' = none); reason: a substring the message must contain.\n")
        for rel, command, _, field, reason in cases:
            f.write(f"- {{file: {rel}, command: {command}, field: {quote(field)}, reason: {quote(reason)}}}\n")
    print(f"{len(cases)} files")


def quote(s):
    return "'" + s.replace("'", "''") + "'"


if __name__ == "__main__":
    main()
