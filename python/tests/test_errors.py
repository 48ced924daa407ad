"""Bad pairs and options raise with the field or option named, as the CLI says it."""

import subprocess

import pytest

import facegear
from conftest import ROOT, _binary

SEED = (ROOT / "geometry" / "face-gear-seed.toml").read_text()


def test_out_of_domain_field_is_named(tmp_path):
    bad = SEED.replace("pressure_angle_deg = 25.0", "pressure_angle_deg = 40.0")
    with pytest.raises(facegear.PairError) as e:
        facegear.Pair.from_toml(bad)
    assert isinstance(e.value, ValueError)
    assert e.value.field == "pair.pressure_angle_deg"
    assert e.value.value == "40"
    # The command line refuses the same file with the same words.
    path = tmp_path / "bad.toml"
    path.write_text(bad)
    if _binary().exists():
        run = subprocess.run([str(_binary()), "tca", str(path), "--out", str(tmp_path / "o")],
                             capture_output=True, text=True)
        assert run.returncode != 0
        assert str(e.value) in run.stderr
    with pytest.raises(facegear.PairError) as f:
        facegear.Pair.from_file(path)
    assert f.value.field == "pair.pressure_angle_deg"


def test_with_fields_names_the_dotted_field():
    pair = facegear.Pair.default()
    with pytest.raises(facegear.PairError) as e:
        pair.with_fields({"operating.pinion_torque_nm": 0.0})
    assert e.value.field == "operating.pinion_torque_nm"
    with pytest.raises(facegear.PairError) as e:
        pair.with_fields({"pair.pressure_angle": 20.0})
    assert e.value.field == "pair.pressure_angle" and "unknown field" in str(e.value)
    with pytest.raises(facegear.PairError) as e:
        pair.with_fields({"pinion.teeth": 25.5})
    assert "teeth" in str(e.value)
    # A good edit is applied and checked: the module changes the pitch radius m N / 2.
    g = pair.with_fields({"pair.module_mm": 2.5, "face_gear.inner_radius_mm": 185.0,
                          "face_gear.outer_radius_mm": 222.0}).geometry().to_dict()
    assert g["r_p2_mm"] == pytest.approx(2.5 * 160 / 2, rel=1e-12)


def test_cylindrical_field_and_missing_file(tmp_path):
    text = (ROOT / "geometry" / "spur-28-56-seed.toml").read_text()
    with pytest.raises(facegear.PairError) as e:
        facegear.Pair.from_toml(text.replace("bore_radius_mm = 30.0", "bore_radius_mm = 2.0"))
    assert e.value.field == "gear1.bore_radius_mm"
    with pytest.raises(facegear.PairError, match="cannot read gear-pair file"):
        facegear.Pair.from_file(tmp_path / "missing.toml")


def test_options_are_checked_as_on_the_command_line():
    pair = facegear.Pair.default()
    with pytest.raises(facegear.OptionError, match="positions must be between 2 and"):
        pair.tca(positions=1)
    with pytest.raises(facegear.OptionError, match="cycles must be ascending"):
        pair.wear(cycles=[2e6, 1e6])
    with pytest.raises(facegear.OptionError, match="invalid value 'plastic'"):
        pair.wear(cycles=[1e6], contact="plastic")
    with pytest.raises(TypeError):
        pair.tca(misalignment=0.1)
    with pytest.raises(facegear.StageError, match="needs a cylindrical pair"):
        pair.hunting()
    with pytest.raises(facegear.StageError, match="needs a face-gear pair"):
        facegear.Pair.spur_default().tca()


def test_sdof_options_name_the_keyword_and_the_limit():
    spur = facegear.Pair.spur_default()
    with pytest.raises(facegear.OptionError,
                       match=r"^backlash must be a finite number between 0 and 100, got 1e12$"):
        spur.sdof(backlash=1e12)
    with pytest.raises(facegear.OptionError, match=r"^periods must be between 1 and 1000000"):
        spur.sdof(periods=0)
    with pytest.raises(facegear.OptionError, match=r"^box needs starts$"):
        spur.sdof(box="x=0:1,v=0:1")
    with pytest.raises(facegear.OptionError, match=r"^stiffness and pair both given: use one$"):
        spur.sdof(stiffness=[1.0, 0.1])
    with pytest.raises(facegear.OptionError, match=r"^sweep: `omega=1:2`: 2 fields"):
        spur.sdof(sweep="omega=1:2")
    with pytest.raises(facegear.OptionError, match=r"^initial: needs \[x, v\]"):
        spur.sdof(initial=[0.0])
    with pytest.raises(facegear.StageError, match="needs a cylindrical pair"):
        facegear.Pair.default().sdof()


def test_limits_of_the_drive_name_the_field():
    # At 22 deg the undercut limit L1 moves outside the default inner radius 222 mm.
    with pytest.raises(facegear.PairError, match="below the undercut limit") as e:
        facegear.Pair.default().with_fields({"pair.pressure_angle_deg": 22.0})
    assert e.value.field == "face_gear.inner_radius_mm"


def test_the_memory_budget_is_the_command_lines(tmp_path):
    """`set_max_memory_gb` is `--max-memory-gb`: a geometry grid estimated above the
    budget (401 x (321 + 128 + 6) points at 1500 bytes, 274 MB, against 10 MB) is refused
    before any work with the command line's words; the default grid (about 5 MB) runs."""
    pair = facegear.Pair.default()
    with pytest.raises(facegear.OptionError) as bad:
        facegear.set_max_memory_gb(0.0)
    assert "max_memory_gb" in str(bad.value)
    facegear.set_max_memory_gb(0.01)
    try:
        assert abs(facegear.max_memory_gb() - 0.01) < 1e-15
        with pytest.raises(facegear.OptionError) as e:
            pair.geometry(across=401, flank_points=321, fillet_points=128)
        message = str(e.value)
        assert "max_memory_gb" in message and "10.0 MB" in message, message
        pair.geometry()
    finally:
        facegear.set_max_memory_gb(None)
    assert facegear.max_memory_gb() > 0.01
    if _binary().exists():
        run = subprocess.run(
            [str(_binary()), "geometry", "--across", "401", "--flank-points", "321",
             "--fillet-points", "128", "--max-memory-gb", "0.01", "--out", str(tmp_path / "o")],
            capture_output=True, text=True)
        assert run.returncode != 0
        assert "274 MB" in run.stderr and "10.0 MB" in run.stderr, run.stderr
        assert not (tmp_path / "o").exists()
