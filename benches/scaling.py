"""Scaling of `facegear stiffness` and `facegear ltca` with the FE density and the
tooth count: wall time and peak resident memory (sampled from /proc outside the
process by `benches/peak_memory.py`), the equations each run solved, and the
exponents of a least-squares fit of log(time) and log(memory) against log(elements per
member), elements = face width x height x thickness x teeth.

    python3 benches/scaling.py [--quick] [--out scaling.json] [--binary target/release/facegear]

Run it on a quiet machine (nothing else running): the figures are wall times. The
largest model that fits 24 GB is extrapolated from the memory law of `stiffness`
between its two finest densities at 5 teeth. `--quick` runs the two coarsest densities only
(a check of the script).
"""

import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DENSITIES = ["8x14x2", "12x21x3", "17x27x3", "24x40x3", "34x54x4", "51x81x4"]
TEETH = [3, 5, 7]
TEETH_DENSITY = "24x40x3"


def measure(binary: str, command: str, density: str, teeth: int) -> dict:
    with tempfile.TemporaryDirectory() as out:
        args = [sys.executable, os.path.join(HERE, "peak_memory.py"), "--", binary, command,
                "--density", density, "--teeth", str(teeth), "--out", out]
        done = subprocess.run(args, capture_output=True, text=True)
        last = done.stdout.strip().splitlines()[-1]
        figures = json.loads(last)
        if figures["exit_code"] != 0:
            raise SystemExit(f"{command} {density} {teeth}: {done.stderr.strip()}")
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    w, h, t = (int(x) for x in density.split("x"))
    row = {"command": command, "density": density, "teeth": teeth,
           "elements": w * h * t * teeth, "equations": summary.get("equations"),
           "wall_seconds": figures["wall_seconds"], "peak_rss_mb": figures["peak_rss_mb"]}
    print(json.dumps(row), flush=True)
    return row


def fit(rows: list[dict], key: str) -> float:
    """Slope of log(key) against log(elements per member), least squares."""
    xs = [math.log(r["elements"]) for r in rows]
    ys = [math.log(r[key]) for r in rows]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def largest_elements(rows: list[dict], limit_mb: float) -> float:
    """Elements per member at which the fitted memory law log(m) = a + b log(n), fitted
    on the two finest rows (the coarse ones are dominated by the fixed footprint),
    reaches `limit_mb`."""
    top = rows[-2:]
    b = fit(top, "peak_rss_mb")
    a = sum(math.log(r["peak_rss_mb"]) - b * math.log(r["elements"]) for r in top) / 2
    return math.exp((math.log(limit_mb) - a) / b)


def main() -> None:
    args = sys.argv[1:]
    quick = "--quick" in args
    out = args[args.index("--out") + 1] if "--out" in args else None
    binary = args[args.index("--binary") + 1] if "--binary" in args else "target/release/facegear"
    densities = DENSITIES[:2] if quick else DENSITIES
    teeth = TEETH[:2] if quick else TEETH
    teeth_density = DENSITIES[0] if quick else TEETH_DENSITY
    result = {"rows": [], "fits": {}}
    for command in ["stiffness", "ltca"]:
        by_density = [measure(binary, command, d, 5 if command == "stiffness" else 3)
                      for d in densities]
        by_teeth = [measure(binary, command, teeth_density, t) for t in teeth]
        result["rows"] += by_density + by_teeth
        for name, rows in [("density", by_density), ("teeth", by_teeth)]:
            result["fits"][f"{command}_{name}"] = {
                "time_exponent": fit(rows, "wall_seconds"),
                "memory_exponent": fit(rows, "peak_rss_mb"),
            }
        if command == "stiffness":
            n = largest_elements(by_density, 24 * 1024.0)
            last = by_density[-1]
            result["fits"]["stiffness_largest_elements_per_member_in_24_gb"] = n
            result["fits"]["stiffness_largest_equations_in_24_gb"] = (
                n * last["equations"] / last["elements"])
    print(json.dumps(result["fits"], indent=1))
    if out:
        with open(out, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
